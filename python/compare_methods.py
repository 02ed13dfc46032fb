"""Every shell-generation method on one mesh, in ParaView: prints the comparison table
(normalized L2 and Linf stretch, inverted tets, validity, mean offset / h, time) and writes
one .vtu per method plus a ParaView state (.pvsm) with all of them loaded.

usage: pvpython python/compare_methods.py MESH [--height-fraction F] [--layers K]
                                               [--methods a,b,...] [--out DIR] [--plugin PATH]
The plugin is found from --plugin, then $SHELLMAPS_PLUGIN, then the build tree next to this
script (build/lib/paraview-plugins/ShellMaps/ShellMaps.so)."""
import argparse
import math
import os
import sys

from paraview.simple import *  # noqa: F401,F403
from paraview import servermanager

from shellmaps_pv import METHODS, load_plugin, open_mesh


def field(data, name):
    a = data.GetFieldData().GetArray(name)
    return a.GetValue(0) if a is not None and a.GetNumberOfTuples() > 0 else float("nan")


def mean_offset(grid, layers):
    """Mean distance of each top-layer vertex from its base vertex (points are layer-major)."""
    n = grid.GetNumberOfPoints() // (layers + 1)
    total = 0.0
    for i in range(n):
        a, b = grid.GetPoint(i), grid.GetPoint(layers * n + i)
        total += math.sqrt(sum((a[c] - b[c]) ** 2 for c in range(3)))
    return total / n if n else 0.0


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("mesh")
    ap.add_argument("--height-fraction", type=float, default=0.1, help="h as a fraction of the bounding-box diagonal")
    ap.add_argument("--layers", type=int, default=1)
    ap.add_argument("--methods", default="poisson,poisson-lsq,normal,distance-gradient,barrier")
    ap.add_argument("--out", default="compare_methods_out", help="folder for the .vtu files and the .pvsm state")
    ap.add_argument("--plugin")
    args = ap.parse_args()
    methods = [m for m in args.methods.split(",") if m]
    unknown = [m for m in methods if m not in METHODS]
    if unknown:
        sys.exit("compare_methods: unknown method(s) %s (one of %s)" % (", ".join(unknown), ", ".join(METHODS)))
    if not os.path.exists(args.mesh):
        sys.exit("compare_methods: no such mesh " + args.mesh)
    load_plugin(args.plugin, globals(), "compare_methods")
    os.makedirs(args.out, exist_ok=True)
    mesh = open_mesh(os.path.abspath(args.mesh), globals(), "compare_methods")
    base = os.path.splitext(os.path.basename(args.mesh))[0]
    rows, written = [], []
    for m in methods:
        gen = ShellGenerator(Input=mesh)
        gen.Method = METHODS[m]
        gen.Height = args.height_fraction
        gen.Layers = args.layers
        stretch = TetStretch(Input=gen)
        validity = ShellValidity(Input=stretch)
        validity.UpdatePipeline()
        grid = servermanager.Fetch(validity)
        if grid.GetNumberOfCells() == 0:
            print("%s: failed (see the error above)" % m)
            continue
        h = field(grid, "HeightAbsolute")
        rows.append((m, field(grid, "GlobalL2Stretch"), field(grid, "GlobalLinfStretch"), int(field(grid, "InvertedTetCount")),
                     int(field(grid, "OffsetSelfIntersections")), field(grid, "Valid") == 1,
                     mean_offset(grid, args.layers) / h if h > 0 else float("nan"), field(grid, "TimeTotal")))
        path = os.path.abspath(os.path.join(args.out, "%s.%s.vtu" % (base, m)))
        SaveData(path, proxy=validity)
        written.append(path)
        Show(validity)
        RenameSource("%s (%s)" % (base, m), validity)
    print("\n%s at h = %.3g of the diagonal, %d layer(s)" % (args.mesh, args.height_fraction, args.layers))
    print("%-18s %8s %8s %9s %9s %6s %9s %8s" % ("method", "L2n", "Linf", "inverted", "self-int", "valid", "offset/h", "time s"))
    for r in rows:
        print("%-18s %8.4f %8.4f %9d %9d %6s %9.3f %8.3f" % (r[0], r[1], r[2], r[3], r[4], "yes" if r[5] else "no", r[6], r[7]))
    state = os.path.abspath(os.path.join(args.out, base + ".pvsm"))
    SaveState(state)
    for p in written + [state]:
        print("wrote", p)
    return 0 if len(rows) == len(methods) else 1


if __name__ == "__main__":
    sys.exit(main())
