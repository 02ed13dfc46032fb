"""The panels of python/figures.py, rendered by ParaView: the offset surface with an image-texture
checkerboard on its texture coordinates, a cut through the shell coloured by L2 stretch on a fixed
clamped range, the mapped tile over the base mesh, and a cut through a multi-layer shell. Every
panel of one mesh is framed by the same camera, so that columns of a montage line up."""
import math
import os

from paraview.simple import (ColorBy, CreateView, Delete, GetColorTransferFunction, Hide, SaveScreenshot, Show,
                             Threshold, Slice, PVTrivialProducer)
from paraview import servermanager
from paraview.vtk.util import numpy_support as ns
import numpy as np

# Two colours of the checkerboard (orange and blue: far apart in hue, so that a shaded square
# still reads as one of the two) and the stretch colour map (the same in ParaView and matplotlib).
BOARD_COLOURS = ((235, 130, 35), (35, 90, 175))
STRETCH_PRESET, STRETCH_CMAP = "Viridis (matplotlib)", "viridis"
TILE_COLOUR, BASE_COLOUR = [0.85, 0.45, 0.15], [0.78, 0.78, 0.8]
# One colour per layer of the multi-layer picture (layer 0 on the base surface), repeated past five.
LAYER_COLOURS = ((0.21, 0.42, 0.72), (0.93, 0.58, 0.18), (0.33, 0.66, 0.37), (0.78, 0.27, 0.32), (0.58, 0.44, 0.74))

_VIEW = []


def view(size):
    """One render view for every picture (one X connection for the whole run)."""
    if not _VIEW:
        v = CreateView("RenderView")
        if hasattr(v, "UseColorPaletteForBackground"):
            v.UseColorPaletteForBackground = 0
        v.Background = [1.0, 1.0, 1.0]
        v.OrientationAxesVisibility = 0
        if hasattr(v, "UseFXAA"):
            v.UseFXAA = 0  # FXAA blurs the texture's square edges into in-between colours
        _VIEW.append(v)
    _VIEW[0].ViewSize = size
    return _VIEW[0]


def release_view():
    if _VIEW:  # release the render window while the X connection is still up
        Delete(_VIEW.pop())


class Camera:
    """A fixed three-quarter view of the box `bounds` (the base mesh grown by the height); cuts
    are made by the plane x = cut_x, a little off the centre (a symmetric model's centre plane
    would be a mirror plane, its least telling section)."""

    def __init__(self, bounds, azimuth=35.0, elevation=20.0):
        self.centre = [0.5 * (bounds[2 * a] + bounds[2 * a + 1]) for a in range(3)]
        self.cut_x = self.centre[0] + 0.08 * (bounds[1] - bounds[0])
        self.radius = 0.5 * math.sqrt(sum((bounds[2 * a + 1] - bounds[2 * a]) ** 2 for a in range(3)))
        az, el = math.radians(azimuth), math.radians(elevation)
        self.direction = [math.sin(az) * math.cos(el), math.sin(el), math.cos(az) * math.cos(el)]

    def apply(self, v, direction=None, focus=None, zoom=1.0):
        d = direction or self.direction
        f = focus or self.centre
        cam = v.GetActiveCamera()
        cam.SetFocalPoint(*f)
        dist = 0.8 * self.radius / math.tan(math.radians(15.0)) / zoom  # view angle 30 degrees
        cam.SetPosition(*[c + dist * x for c, x in zip(f, d)])
        cam.SetViewUp(0.0, 1.0, 0.0)
        cam.SetViewAngle(30.0)
        v.CenterOfRotation = self.centre


def _save(v, path, size):
    SaveScreenshot(path, v, ImageResolution=size, TransparentBackground=0)
    print("wrote", path)
    return path


def _hide_all(v):
    for d in v.Representations:
        d.Visibility = 0


def checkerboard_image(path, squares=2, pixels=256):
    """A PNG of squares x squares two-coloured squares (repeated by the texture)."""
    from paraview.vtk.vtkIOImage import vtkPNGWriter
    from paraview.vtk.vtkCommonDataModel import vtkImageData
    img = vtkImageData()
    img.SetDimensions(pixels, pixels, 1)
    side = pixels // squares
    ij = np.indices((pixels, pixels))
    parity = ((ij[0] // side + ij[1] // side) % 2).ravel()
    rgb = np.array(BOARD_COLOURS, dtype=np.uint8)[parity]
    arr = ns.numpy_to_vtk(rgb, deep=1)
    arr.SetName("RGB")
    img.GetPointData().SetScalars(arr)
    w = vtkPNGWriter()
    w.SetFileName(path)
    w.SetInputData(img)
    w.Write()
    return path


def textured_offset_surface(grid, squares, across):
    """The offset surface (top layer) of a shell grid as triangles with their own corners, each
    corner carrying the (u, v) of its prism's top corner, scaled so that about `squares` squares
    of side across / squares cover a length `across` of the surface (the atlas's mean scale: its
    UV area against the surface's area). UV seams stay sharp: no corner is shared across one."""
    from paraview.vtk.vtkCommonDataModel import vtkPolyData, vtkCellArray
    from paraview.vtk.vtkCommonCore import vtkPoints
    fd = grid.GetFieldData()
    n = int(fd.GetArray("BaseVertices").GetTuple1(0))
    k = int(fd.GetArray("Layers").GetTuple1(0))
    nf = int(fd.GetArray("BaseFaces").GetTuple1(0))
    X = ns.vtk_to_numpy(grid.GetPoints().GetData())
    conn = ns.vtk_to_numpy(grid.GetCells().GetConnectivityArray()).reshape(-1, 4)
    corners = ns.vtk_to_numpy(grid.GetCellData().GetArray("TextureCorners")).reshape(-1, 4, 3)
    prism = ns.vtk_to_numpy(grid.GetCellData().GetArray("PrismId"))
    top = k * n
    uv_of = {}  # (prism, point) -> uv of that top corner
    sel = np.nonzero(prism >= (k - 1) * nf)[0]
    for t in sel:
        for c in range(4):
            p = int(conn[t, c])
            if p >= top:
                uv_of[(int(prism[t]), p)] = corners[t, c, :2]
    faces = {}
    for (pr, p) in uv_of:
        faces.setdefault(pr, []).append(p)
    pts, tc = [], []
    cells = vtkCellArray()
    for pr in sorted(faces):
        ids = sorted(faces[pr])
        if len(ids) != 3:
            continue
        a, b, c = (X[i] for i in ids)
        if np.dot(np.cross(b - a, c - a), a - X[ids[0] - top]) < 0:  # face away from the base
            ids = [ids[0], ids[2], ids[1]]
        cells.InsertNextCell(3)
        for i in ids:
            cells.InsertCellPoint(len(pts))
            pts.append(X[i])
            tc.append(uv_of[(pr, i)])
    pts, tc = np.array(pts, dtype=np.float64), np.array(tc, dtype=np.float64)
    def area(q):
        q = q.reshape(-1, 3, q.shape[1])
        e1, e2 = q[:, 1] - q[:, 0], q[:, 2] - q[:, 0]
        if q.shape[2] == 2:
            return np.abs(e1[:, 0] * e2[:, 1] - e1[:, 1] * e2[:, 0]).sum() / 2
        return np.linalg.norm(np.cross(e1, e2), axis=1).sum() / 2
    uv_per_length = math.sqrt(area(tc) / area(pts)) if area(pts) > 0 else 1.0
    tc *= 0.5 * squares / (across * uv_per_length)  # the texture image holds 2 x 2 squares
    poly = vtkPolyData()
    P = vtkPoints()
    P.SetData(ns.numpy_to_vtk(pts, deep=1))
    poly.SetPoints(P)
    poly.SetPolys(cells)
    t = ns.numpy_to_vtk(tc, deep=1)
    t.SetName("TextureCoordinates")
    poly.GetPointData().SetTCoords(t)
    return poly


def _producer(data):
    src = PVTrivialProducer()
    src.GetClientSideObject().SetOutput(data)
    return src


def render_checkerboard(poly, texture_png, camera, path, size):
    v = view(size)
    _hide_all(v)
    src = _producer(poly)
    d = Show(src, v)
    d.ColorArrayName = ["POINTS", ""]
    d.DiffuseColor = [1.0, 1.0, 1.0]
    tex = servermanager.rendering.ImageTexture()
    tex.FileName = texture_png
    vtk_tex = tex.GetClientSideObject()
    if vtk_tex is not None:  # nearest-texel lookup and no mipmaps: sharp square edges
        vtk_tex.InterpolateOff()
        vtk_tex.MipmapOff()
        vtk_tex.RepeatOn()
    d.Texture = tex
    d.Ambient, d.Diffuse = 0.35, 0.65
    camera.apply(v)
    out = _save(v, path, size)
    Hide(src, v)
    Delete(src)
    return out


def _slice(source, camera):
    cut = Slice(Input=source)
    cut.SliceType = "Plane"
    cut.SliceType.Origin = [camera.cut_x] + camera.centre[1:]
    cut.SliceType.Normal = [1.0, 0.0, 0.0]
    if hasattr(cut, "Triangulatetheslice"):
        cut.Triangulatetheslice = 0
    return cut


def render_stretch_cut(stretch_source, camera, path, size, value_range):
    """The slice of the shell by the plane x = camera.cut_x, seen face-on, each tet's cut coloured by its
    NormalizedL2Stretch on value_range (values outside are clamped to its ends), the base mesh's far half
    in light grey behind it for context."""
    v = view(size)
    _hide_all(v)
    cut = _slice(stretch_source, camera)
    d = Show(cut, v)
    ColorBy(d, ("CELLS", "NormalizedL2Stretch"))
    lut = GetColorTransferFunction("NormalizedL2Stretch")
    lut.ApplyPreset(STRETCH_PRESET, True)
    lut.AutomaticRescaleRangeMode = "Never"
    lut.RescaleTransferFunction(value_range[0], value_range[1])
    d.Ambient, d.Diffuse = 1.0, 0.0  # flat: the colour is the value
    d.SetScalarBarVisibility(v, False)
    camera.apply(v, [1.0, 0.0, 0.0])
    out = _save(v, path, size)
    Hide(cut, v)
    Delete(cut)
    return out


def render_tile(mesh, mapper, camera, path, size):
    """The mapped tile (triangles whose corners lie in one chart) over the base mesh in grey."""
    v = view(size)
    _hide_all(v)
    whole = Threshold(Input=mapper)
    whole.Scalars = ["CELLS", "SpansCharts"]
    whole.LowerThreshold = 0
    whole.UpperThreshold = 0
    db = Show(mesh, v)
    db.ColorArrayName = ["POINTS", ""]
    db.DiffuseColor = BASE_COLOUR
    dt = Show(whole, v)
    dt.ColorArrayName = ["POINTS", ""]
    dt.DiffuseColor = TILE_COLOUR
    dt.Specular = 0.3
    camera.apply(v)
    out = _save(v, path, size)
    Hide(whole, v)
    Hide(mesh, v)
    Delete(whole)
    return out


def layers_focus(cut, height):
    """Where the close-up of a multi-layer cut looks, and how far: the top point p of layer 0's cut (its
    cells by a Threshold on the cell array Layer, so that a far piece of the cut holding only outer
    layers, as a bunny's ear, does not pull the frame away), and over p the whole stack, from the base
    below p (the lowest layer-0 point near p) to the offset surface above it (the highest cut point
    near p). Returns (focus [x, y, z], half-height of the frame), the stack filling 0.6 of the frame."""
    low = Threshold(Input=cut)
    low.Scalars = ["CELLS", "Layer"]
    low.LowerThreshold = 0
    low.UpperThreshold = 0
    data0, data = servermanager.Fetch(low), servermanager.Fetch(cut)
    Delete(low)
    if data0.GetNumberOfPoints() == 0 or data.GetNumberOfPoints() == 0:
        return None, None
    P0 = ns.vtk_to_numpy(data0.GetPoints().GetData())
    P = ns.vtk_to_numpy(data.GetPoints().GetData())
    p = P0[np.argmax(P0[:, 1])]
    near = 0.25 * height  # a strip of the cut plane around p, across the layers
    base = P0[(np.abs(P0[:, 2] - p[2]) < near) & (P0[:, 1] > p[1] - height), 1].min()
    top = P[(np.abs(P[:, 2] - p[2]) < near) & (P[:, 1] >= p[1]) & (P[:, 1] < p[1] + 2 * height), 1].max()
    stack = max(top - base, 1e-9 * height)
    return [float(p[0]), float(0.5 * (base + top)), float(p[2])], stack / 1.2


def render_layers(layered_source, camera, path, size, layers, height):
    """A close-up of the slice x = camera.cut_x through a multi-layer shell of height `height`, layer i in
    LAYER_COLOURS[i] and every cut tet outlined, framed on the top of layer 0's cut (layers_focus) so that
    all layers fill the picture (figure_plots.layers labels it)."""
    v = view(size)
    _hide_all(v)
    cut = _slice(layered_source, camera)
    focus, half = layers_focus(cut, height)
    d = Show(cut, v)
    ColorBy(d, ("CELLS", "Layer"))
    lut = GetColorTransferFunction("Layer")
    lut.InterpretValuesAsCategories = 1  # layer i in LAYER_COLOURS[i], as the legend of layers() says
    lut.Annotations = [v for i in range(layers) for v in (str(i), "layer %d" % i)]
    lut.IndexedColors = [c for i in range(layers) for c in LAYER_COLOURS[i % len(LAYER_COLOURS)]]
    d.SetRepresentationType("Surface With Edges")
    d.EdgeColor = [0.1, 0.1, 0.1]
    d.Ambient, d.Diffuse = 1.0, 0.0
    d.SetScalarBarVisibility(v, False)
    if focus is None:  # the plane misses the shell: the whole slice
        camera.apply(v, [1.0, 0.0, 0.0])
    else:  # Camera.apply shows a half-height of 0.8 radius / zoom at the focus
        camera.apply(v, [1.0, 0.0, 0.0], focus=focus, zoom=0.8 * camera.radius / half)
    out = _save(v, path, size)
    Hide(cut, v)
    Delete(cut)
    return out
