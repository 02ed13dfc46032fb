"""The Poisson shell of a mesh spread over MPI ranks, solved where it lies (Shell Generator,
Solver distributed: PETSc CG + algebraic multigrid), written as one parallel .pvtu.

usage: mpiexec -np N pvbatch --symmetric python/generate_distributed.py MESH -o OUT.pvtu
           [--height-fraction F] [--layers K] [--prevent] [--json FIGURES.json] [--plugin PATH]
Pipeline on every rank: read -> Triangulate -> Generate Global Ids -> Redistribute DataSet ->
Extract Surface -> Shell Generator (poisson, distributed) -> Tet Stretch (figures reduced over
the ranks) -> the rank's piece of OUT.pvtu. Points and tets carry GlobalIds numbering the serial
shell. Rank 0 prints the figures (and writes them to --json): stretch, inverted tets, the exact
validity of the whole shell across ranks (offset self- and base intersections, also between
triangles of different ranks), CG iterations, times, and per rank its tets and peak memory.
--prevent turns Prevent Intersections on (spec §5 across the ranks: the serial loop's rounds and
lowered vertices); without it the heights are not lowered where the check finds a problem."""
import argparse
import json
import os
import resource
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from paraview.simple import *  # noqa: F401,F403,E402

from shellmaps_pv import load_plugin, open_mesh  # noqa: E402

FIGURES = ["GlobalL2Stretch", "GlobalLinfStretch", "InvertedTetCount", "TetCount"]
TIMES = ["TimeAssemble", "TimeFactor", "TimeSolve", "TimeTotal"]


def field(data, name):
    a = data.GetFieldData().GetAbstractArray(name)
    if a is None or a.GetNumberOfTuples() == 0:
        return None
    return a.GetValue(0)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("mesh")
    ap.add_argument("-o", "--output", required=True, help="the parallel unstructured grid to write (.pvtu)")
    ap.add_argument("--height-fraction", type=float, default=0.1, help="h as a fraction of the bounding-box diagonal")
    ap.add_argument("--layers", type=int, default=1)
    ap.add_argument("--prevent", action="store_true", help="lower the heights where the shell would intersect itself")
    ap.add_argument("--json", help="write the figures here (rank 0)")
    ap.add_argument("--plugin")
    args = ap.parse_args()
    if not args.output.endswith(".pvtu"):
        sys.exit("generate_distributed.py: the output must be a .pvtu file, got %s" % args.output)
    if not os.path.exists(args.mesh):
        sys.exit("generate_distributed.py: no such mesh file: %s" % args.mesh)
    try:
        from mpi4py import MPI
        comm = MPI.COMM_WORLD
    except ImportError:
        comm = None
    rank = comm.Get_rank() if comm else 0
    from paraview import servermanager
    if comm and comm.Get_size() > 1 and not servermanager.vtkProcessModule.GetProcessModule().GetSymmetricMPIMode():
        # Without --symmetric only rank 0 runs this script: the others would wait for it forever.
        sys.exit("generate_distributed.py: run it as `mpiexec -np N pvbatch --symmetric generate_distributed.py ...`"
                 " (without --symmetric only rank 0 runs the script)")

    load_plugin(args.plugin, globals(), "generate_distributed.py")
    reader = open_mesh(args.mesh, globals(), "generate_distributed.py")
    # Triangulate first: it drops cell global ids, which number the serial shell's tets.
    spread = ExtractSurface(Input=RedistributeDataSet(Input=GenerateGlobalIds(Input=Triangulate(Input=reader))))
    gen = ShellGenerator(Input=spread)
    gen.Method = 0  # poisson
    gen.Solver = 1  # distributed
    gen.PreventIntersections = 1 if args.prevent else 0
    gen.TextureSpace = 0  # intrinsic
    gen.Height = args.height_fraction
    gen.Layers = args.layers
    stretch = TetStretch(Input=gen)
    stretch.UpdatePipeline()
    shell = stretch.GetClientSideObject().GetOutputDataObject(0)
    if shell is None or field(shell, "Solver") != "distributed":
        sys.exit("generate_distributed.py: the Shell Generator failed (see its error above)")
    # Written before the figures are gathered, so a failed write fails every rank alike.
    SaveData(args.output, proxy=stretch)

    mine = {"rank": rank, "tets": shell.GetNumberOfCells(), "points": shell.GetNumberOfPoints(),
            "peak_memory_mb": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0}
    mine.update({name: field(shell, name) for name in TIMES})
    ranks = comm.gather(mine, root=0) if comm else [mine]
    if rank != 0:
        return
    out = {name: field(shell, name) for name in FIGURES}
    out.update({name: field(shell, name) for name in
                ["SolverRanks", "CGIterations", "GhostValuesPerMatVec", "GlobalBaseVertices", "GlobalBaseFaces",
                 "HeightAbsolute", "OffsetSelfIntersections", "OffsetBaseIntersections", "InvertedTets",
                 "DegenerateFaces", "Valid", "CrossRankPairs", "DetectionSeconds", "PreventionIterations",
                 "PreventionStop", "LoweredVertices", "MinAchievedHeightFraction", "RedirectedVertices",
                 "InitialOffsetSelfIntersections", "InitialInvertedTets", "MultigridSetups", "ReorientedFaces"] + TIMES})
    out["ranks"] = ranks
    print(json.dumps(out, indent=1))
    if args.json:
        with open(args.json, "w") as f:
            json.dump(out, f)


if __name__ == "__main__":
    main()
