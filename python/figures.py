"""The paper's pictures for one mesh, rendered by ParaView (run under scripts/with-xvfb or xvfb-run: there is no
EGL or OSMesa build here). For each method: the offset surface with a checkerboard of the
texture coordinates (Figures 8-9), and a cut through the shell coloured by L2 stretch; for all
methods together: their stretch histograms in one plot; and a geometric texture (by default
../shared/data/meshes/lion_8k.off) tiled over the mesh's atlas and mapped into the Poisson
shell (Figure 10). PNGs go to --out; the script prints each file it wrote.

usage: scripts/with-xvfb pvpython python/figures.py MESH [--out DIR] [--methods a,b] [--height-fraction F]
                                              [--tile MESH] [--tile-size S] [--cell-size C] [--size WxH]
                                              [--plugin PATH]
"""
import argparse
import math
import os
import sys

from paraview.simple import *  # noqa: F401,F403
from paraview import servermanager

from shellmaps_pv import METHODS, load_plugin, open_mesh

HERE = os.path.dirname(os.path.abspath(__file__))


def shell_of(mesh, method, fraction, texture=-1):
    gen = ShellGenerator(Input=mesh)
    gen.Method = METHODS[method]
    gen.Height = fraction
    gen.TextureSpace = texture
    return gen


_VIEW = []


def the_view(size):
    """One render view for every picture (one X connection for the whole run)."""
    if not _VIEW:
        view = CreateView("RenderView")
        if hasattr(view, "UseColorPaletteForBackground"):
            view.UseColorPaletteForBackground = 0
        view.Background = [1.0, 1.0, 1.0]
        view.OrientationAxesVisibility = 0
        _VIEW.append(view)
    _VIEW[0].ViewSize = size
    return _VIEW[0]


def render(sources, path, size, array=None, association="POINTS", categorical=False):
    """Shows only `sources`, from a fixed three-quarter angle, and saves a PNG."""
    view = the_view(size)
    for d in view.Representations:
        d.Visibility = 0
    for src in sources:
        d = Show(src, view)
        if array:
            ColorBy(d, (association, array))
            lut = GetColorTransferFunction(array)
            if categorical:
                lut.ApplyPreset("Black, Orange and White", True)
            else:
                lut.ApplyPreset("Turbo", True)
                d.SetScalarBarVisibility(view, True)
            d.RescaleTransferFunctionToDataRange(True, False)
        else:
            d.ColorArrayName = ["POINTS", ""]  # solid colour
    view.ResetCamera()
    cam = view.GetActiveCamera()
    cam.SetPosition(0.0, 0.0, 1.0)
    cam.SetFocalPoint(0.0, 0.0, 0.0)
    cam.SetViewUp(0.0, 1.0, 0.0)
    cam.Azimuth(35)
    cam.Elevation(20)
    view.ResetCamera()
    SaveScreenshot(path, view, ImageResolution=size)
    for src in sources:
        Hide(src, view)
    for bar in [r for r in view.Representations if r.GetXMLName() == "ScalarBarWidgetRepresentation"]:
        bar.Visibility = 0
    print("wrote", path)
    return path


def unit_tile(reader):
    """The tile mesh scaled into [0,1]^3 (the mapper's tile units), z becoming w."""
    b = servermanager.Fetch(reader).GetBounds()
    size = [b[1] - b[0], b[3] - b[2], b[5] - b[4]]
    ext = [e if e > 1e-9 * max(size) else 1.0 for e in size]  # a flat tile stays flat
    t = Transform(Input=reader)
    t.Transform = "Transform"
    t.Transform.Translate = [-b[0] / ext[0], -b[2] / ext[1], -b[4] / ext[2]]
    t.Transform.Scale = [1.0 / ext[0], 1.0 / ext[1], 1.0 / ext[2]]
    return t


def histogram_plot(rows, path):
    """Volume-weighted L2 stretch histograms of every method in one plot (matplotlib)."""
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("figures: matplotlib is missing, no histogram plot")
        return None
    fig, ax = plt.subplots(figsize=(6.4, 4.0), dpi=100)
    top = max(max(v) for _, v, _ in rows if v)
    edges = [1.0 + i * (min(top, 3.0) - 1.0) / 40 for i in range(41)]
    for name, values, weights in rows:
        ax.hist(values, bins=edges, weights=weights, histtype="step", linewidth=1.5, label=name, density=True)
    ax.set_xlabel("L2 stretch of a tet")
    ax.set_ylabel("share of the shell volume (density)")
    ax.legend()
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)
    print("wrote", path)
    return path


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("mesh")
    ap.add_argument("--out", default="figures")
    ap.add_argument("--methods", default="normal,distance-gradient,poisson")
    ap.add_argument("--height-fraction", type=float, default=0.05)
    ap.add_argument("--tile", default=os.path.join(HERE, "..", "..", "shared", "data", "meshes", "lion_8k.off"),
                    help="geometric texture mapped into the Poisson shell ('' to skip)")
    ap.add_argument("--tile-size", type=float, default=0.1, help="UV side of one tile copy")
    ap.add_argument("--cell-size", type=float, default=0.0, help="checkerboard cell (texture units; 0 = the filter's default)")
    ap.add_argument("--size", default="800x600")
    ap.add_argument("--plugin")
    args = ap.parse_args()
    methods = [m for m in args.methods.split(",") if m]
    bad = [m for m in methods if m not in METHODS]
    if bad:
        sys.exit("figures: unknown method(s) %s (one of %s)" % (", ".join(bad), ", ".join(METHODS)))
    if not os.path.exists(args.mesh):
        sys.exit("figures: no such mesh " + args.mesh)
    size = [int(v) for v in args.size.lower().split("x")]
    load_plugin(args.plugin, globals(), "figures")
    os.makedirs(args.out, exist_ok=True)
    base = os.path.splitext(os.path.basename(args.mesh))[0]
    mesh = open_mesh(os.path.abspath(args.mesh), globals(), "figures")
    written, rows = [], []
    for m in methods:
        gen = shell_of(mesh, m, args.height_fraction)
        stretch = TetStretch(Input=gen)
        grid = servermanager.Fetch(stretch)
        if grid.GetNumberOfCells() == 0:
            print("figures: %s failed (see the error above)" % m)
            continue
        # Offset surface S' (port 1) with the checkerboard of its texture coordinates.
        board = ShellCheckerboard(Input=OutputPort(gen, 1), Shell=gen)
        board.CellSize = args.cell_size
        written.append(render([board], os.path.join(args.out, "%s.%s.checkerboard.png" % (base, m)), size,
                              "Checkerboard", "POINTS", categorical=True))
        # A cut through the shell, coloured by the L2 stretch of each tet.
        b = grid.GetBounds()
        cut = Clip(Input=stretch)
        cut.ClipType = "Plane"
        cut.ClipType.Origin = [0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5])]
        cut.ClipType.Normal = [1.0, 0.0, 0.0]
        cut.Crinkleclip = 1
        written.append(render([cut], os.path.join(args.out, "%s.%s.stretch_cut.png" % (base, m)), size,
                              "L2Stretch", "CELLS"))
        cd = grid.GetCellData()
        l2, vol = cd.GetArray("L2Stretch"), cd.GetArray("ShellVolume")
        values = [l2.GetValue(t) for t in range(grid.GetNumberOfCells())]
        weights = [vol.GetValue(t) for t in range(grid.GetNumberOfCells())]
        finite = [(v, w) for v, w in zip(values, weights) if math.isfinite(v)]
        rows.append((m, [v for v, _ in finite], [w for _, w in finite]))
    if rows:
        p = histogram_plot(rows, os.path.join(args.out, "%s.stretch_histograms.png" % base))
        if p:
            written.append(p)
    if args.tile and os.path.exists(args.tile):
        # Figure 10: the tile repeated over the mesh's atlas, mapped into the Poisson shell.
        gen = shell_of(mesh, "poisson", args.height_fraction, texture=3)
        mapper = ShellMapper(Shell=gen, Geometry=unit_tile(open_mesh(os.path.abspath(args.tile), globals(), "figures")))
        mapper.TileSize = args.tile_size
        inside = Threshold(Input=mapper)  # only triangles mapped whole into one chart
        inside.Scalars = ["CELLS", "SpansCharts"]
        inside.LowerThreshold = 0
        inside.UpperThreshold = 0
        written.append(render([mesh, inside], os.path.join(args.out, "%s.tiled.png" % base), size))
    elif args.tile:
        print("figures: no tile mesh at %s, Figure 10 skipped" % args.tile)
    if _VIEW:  # release the render window while the X connection is still up
        Delete(_VIEW.pop())
    return 0 if written else 1


if __name__ == "__main__":
    sys.exit(main())
