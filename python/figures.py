"""The paper's pictures for one mesh, rendered by ParaView (run under scripts/with-xvfb or xvfb-run: there
is no EGL or OSMesa build here), in one montage with a column per method and a row per kind:
  1. the offset surface with a checkerboard image texture on its atlas texture coordinates (Figures
     8-9): sharp two-coloured squares, about --squares across the model, squashed where the map stretches;
  2. a cut through the shell coloured by L2 stretch on one shared clamped range (--range) with one
     labelled colour bar;
  3. a tile (default: the built-in woven tile, `shellmap make-mesh tile-weave`) repeated over the
     atlas and mapped into the shell (Figures 10-11).
Each column is titled with the method, its L2n and its mean offset / h, measured on the shell its
panels show (texture space --texture, default auto as `shellmap generate` and `shellmap demo`; with
--shells DIR the shells DIR/<mesh>_<method>.vtu that `shellmap demo` wrote are read, not regenerated,
so the montage and the demo's table describe the same files). Also: the volume-weighted L2 histograms of all methods in
one plot (mesh, height and each L2n in the legend), and a cut through a --layers layer shell. The
montage and the histogram are written as PNG and PDF; every file written is printed.

usage: scripts/with-xvfb pvpython python/figures.py MESH [--out DIR] [--methods a,b] [--height-fraction F]
                                              [--tile MESH|tile-NAME] [--tile-size S] [--squares N]
                                              [--range LO,HI] [--layers K] [--size WxH] [--plugin PATH]
                                              [--texture auto|intrinsic|uv|lscm|atlas] [--shells DIR]
"""
import argparse
import json
import math
import os
import subprocess
import sys

from paraview.simple import *  # noqa: F401,F403
from paraview import servermanager

from shellmaps_pv import METHODS, load_plugin, open_mesh
import figure_panels as panels
import figure_plots as plots

HERE = os.path.dirname(os.path.abspath(__file__))
ALL = "normal,distance-gradient,poisson,poisson-lsq,barrier"  # the paper's order, then ours
TEXTURES = {"auto": -1, "intrinsic": 0, "uv": 1, "lscm": 2, "atlas": 3}  # ShellGenerator.TextureSpace


def shell_of(mesh, method, fraction, texture, layers=1):
    gen = ShellGenerator(Input=mesh)
    gen.Method = METHODS[method]
    gen.Height = fraction
    gen.TextureSpace = texture
    gen.Layers = layers
    return gen


def field(grid, name):
    a = grid.GetFieldData().GetArray(name)
    return a.GetTuple1(0) if a is not None and a.GetNumberOfTuples() else float("nan")


def field_text(grid, name):
    a = grid.GetFieldData().GetAbstractArray(name)
    return a.GetVariantValue(0).ToString() if a is not None and a.GetNumberOfTuples() else "?"


def method_shell(mesh, method, args, base):
    """The shell of one method: read from --shells DIR when it holds DIR/<base>_<method>.vtu, else generated."""
    if args.shells:
        path = os.path.join(args.shells, "%s_%s.vtu" % (base, method))
        if os.path.exists(path):
            print("figures: %s: the shell on disk, %s" % (method, path))
            return XMLUnstructuredGridReader(FileName=path)
        print("figures: %s: no %s, generated" % (method, path))
    return shell_of(mesh, method, args.height_fraction, TEXTURES[args.texture])


def mean_offset_over_h(grid):
    """Mean over base vertices of |x_k - x_0| / h (points are layer-major, spec §1)."""
    n, k, h = int(field(grid, "BaseVertices")), int(field(grid, "Layers")), field(grid, "Height")
    pts = grid.GetPoints()
    total = 0.0
    for i in range(n):
        a, b = pts.GetPoint(i), pts.GetPoint(k * n + i)
        total += math.sqrt(sum((x - y) ** 2 for x, y in zip(a, b)))
    return total / (n * h) if n and h > 0 else float("nan")


def tile_path(arg, out, shellmap):
    """The tile mesh: a file, or a built-in tile written by `shellmap make-mesh NAME`."""
    if not arg.startswith("tile-"):
        return arg
    if not os.path.exists(shellmap):
        print("figures: no shellmap executable at %s to make %s (pass --shellmap)" % (shellmap, arg))
        return ""
    path = os.path.join(out, arg + ".obj")
    subprocess.run([shellmap, "make-mesh", arg, "-o", path], check=True, stdout=subprocess.DEVNULL)
    return path


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("mesh")
    ap.add_argument("--out", default="figures")
    ap.add_argument("--methods", default=ALL)
    ap.add_argument("--height-fraction", type=float, default=0.1)
    ap.add_argument("--tile", default="tile-weave", help="tile mesh or built-in tile name ('' to skip the row)")
    ap.add_argument("--tile-size", type=float, default=0.1, help="UV side of one tile copy")
    ap.add_argument("--squares", type=float, default=20, help="checkerboard squares across the model")
    ap.add_argument("--range", default="1,1.5", help="L2 stretch colour range (clamped)")
    ap.add_argument("--layers", type=int, default=3, help="layers of the multi-layer picture (0 to skip)")
    ap.add_argument("--size", default="480x420", help="size of one panel")
    ap.add_argument("--texture", default="auto", choices=sorted(TEXTURES), help="texture space of the shells")
    ap.add_argument("--shells", help="folder of shells written by `shellmap demo` (<mesh>_<method>.vtu) to use")
    ap.add_argument("--plugin")
    ap.add_argument("--shellmap", help="the shellmap executable (default: next to the plugin's build)")
    args = ap.parse_args()
    methods = [m for m in args.methods.split(",") if m]
    bad = [m for m in methods if m not in METHODS]
    if bad:
        sys.exit("figures: unknown method(s) %s (one of %s)" % (", ".join(bad), ", ".join(METHODS)))
    if not os.path.exists(args.mesh):
        sys.exit("figures: no such mesh " + args.mesh)
    lo, hi = (float(x) for x in args.range.split(","))
    size = [int(v) for v in args.size.lower().split("x")]
    load_plugin(args.plugin, globals(), "figures")
    os.makedirs(args.out, exist_ok=True)
    plugin = args.plugin or os.environ.get("SHELLMAPS_PLUGIN")
    shellmap = args.shellmap or os.environ.get("SHELLMAP_EXE") or (
        os.path.join(os.path.dirname(os.path.abspath(plugin)), "..", "..", "..", "bin", "shellmap") if plugin
        else os.path.join(HERE, "..", "build", "bin", "shellmap"))
    base = os.path.splitext(os.path.basename(args.mesh))[0]
    mesh = open_mesh(os.path.abspath(args.mesh), globals(), "figures")
    b = servermanager.Fetch(mesh).GetBounds()
    diag = math.sqrt(sum((b[2 * a + 1] - b[2 * a]) ** 2 for a in range(3)))
    grow = args.height_fraction * diag
    camera = panels.Camera([b[a] + (grow if a % 2 else -grow) for a in range(6)])
    texture_png = panels.checkerboard_image(os.path.join(args.out, "checkerboard_texture.png"))
    tile = None
    if args.tile:
        tile_file = tile_path(args.tile, args.out, shellmap)
        if tile_file and os.path.exists(tile_file):
            tile = open_mesh(os.path.abspath(tile_file), globals(), "figures")
        else:
            print("figures: no tile mesh at %s, the mapped-tile row is skipped" % tile_file)

    written, columns, rows, spaces = [], [], [], set()
    for m in methods:
        shell = method_shell(mesh, m, args, base)
        stretch = TetStretch(Input=shell)
        grid = servermanager.Fetch(stretch)
        if grid.GetNumberOfCells() == 0:
            print("figures: %s failed (see the error above)" % m)
            continue
        col = {"method": m, "L2n": field(grid, "GlobalL2Stretch"), "offset_over_h": mean_offset_over_h(grid),
               "inverted": int(field(grid, "InvertedTetCount")), "texture": field_text(grid, "TextureSpace"),
               "panels": []}
        spaces.add(col["texture"])
        stem = os.path.join(args.out, "%s.%s" % (base, m))
        atlas, atlas_grid = shell, grid  # the checkerboard and the tile need a texture with charts
        if col["texture"] == "intrinsic":
            atlas = shell_of(mesh, m, args.height_fraction, TEXTURES["atlas"])
            atlas_grid = servermanager.Fetch(atlas)
        poly = panels.textured_offset_surface(atlas_grid, args.squares, diag / math.sqrt(3.0))
        col["panels"].append(panels.render_checkerboard(poly, texture_png, camera, stem + ".checkerboard.png", size))
        col["panels"].append(panels.render_stretch_cut(stretch, camera, stem + ".stretch_cut.png", size, (lo, hi)))
        if tile is not None:
            mapper = ShellMapper(Shell=atlas, Geometry=tile)
            mapper.TileSize = args.tile_size
            col["panels"].append(panels.render_tile(mesh, mapper, camera, stem + ".tiled.png", size))
        written += col["panels"]
        columns.append(col)
        cd = grid.GetCellData()
        l2, vol = cd.GetArray("NormalizedL2Stretch"), cd.GetArray("ShellVolume")
        pairs = [(l2.GetValue(t), vol.GetValue(t)) for t in range(grid.GetNumberOfCells())]
        pairs = [(v, w) for v, w in pairs if math.isfinite(v)]
        rows.append((m, col["L2n"], [v for v, _ in pairs], [w for _, w in pairs]))
    title = "%s, h = %g%% of the diagonal, k = 1, texture %s" % (base, 100 * args.height_fraction,
                                                                 "/".join(sorted(spaces)) or args.texture)
    if columns:
        row_names = ["checkerboard on the texture", "cut, normalized L2 stretch", "mapped tile"][:len(columns[0]["panels"])]
        layout = plots.montage(columns, row_names, title, (panels.STRETCH_CMAP, lo, hi), os.path.join(args.out, base + ".montage"))
        written += layout["files"]
        with open(os.path.join(args.out, base + ".montage.json"), "w") as f:
            json.dump(layout, f, indent=1)
        files, legend = plots.histograms(rows, title, os.path.join(args.out, base + ".stretch_histograms"))
        written += files
        with open(os.path.join(args.out, base + ".stretch_histograms.json"), "w") as f:
            json.dump(legend, f, indent=1)
    if args.layers > 1:
        layered = TetStretch(Input=shell_of(mesh, "poisson", args.height_fraction, TEXTURES["intrinsic"],
                                            layers=args.layers))
        panel = panels.render_layers(layered, camera, os.path.join(args.out, "%s.layers_panel.png" % base), size,
                                     args.layers, grow)
        files, legend = plots.layers(panel, args.layers, panels.LAYER_COLOURS,
                                     "%s: a %d-layer Poisson shell\nh = %g%% of the diagonal"
                                     % (base, args.layers, 100 * args.height_fraction),
                                     "close-up of the cut x = %.3g, every cut tet outlined" % camera.cut_x,
                                     os.path.join(args.out, base + ".layers"))
        written += [panel] + files
        with open(os.path.join(args.out, base + ".layers.json"), "w") as f:
            json.dump(legend, f, indent=1)
    panels.release_view()
    return 0 if written else 1


if __name__ == "__main__":
    sys.exit(main())
