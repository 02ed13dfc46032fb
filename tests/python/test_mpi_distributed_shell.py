"""Shell Generator with Solver distributed on 2 ranks (python/generate_distributed.py under
`mpiexec -np 2 pvbatch --symmetric`) gives the serial direct shell: every point within 1e-8 h
of the serial point of the same global id, the same tets (cell GlobalIds -> the serial tet's
points, in order, each serial tet exactly once), the same reduced Tet Stretch figures, and
both ranks hold part of it; its validity checked across the ranks equals Shell Validity's. With
Prevent Intersections (the U-channel, whose plain offset crosses itself): the same rounds, lowered
vertices and heights as the direct loop, points within 1e-8 h, valid."""
import json
import math
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from paraview.simple import *  # noqa: F401,F403
from paraview import servermanager
import shellmaps_test_util as u

script = os.path.join(os.environ["SHELLMAPS_SOURCE_DIR"], "python", "generate_distributed.py")
scratch = u.scratch("mpi_distributed")
figures_path = os.path.join(scratch, "figures.json")


def run_distributed(name, *options):
    """Makes built-in mesh `name`, runs generate_distributed.py on 2 ranks, checks that every
    rank's piece is non-empty; returns the mesh path, the .pvtu path and the figures."""
    mesh, out = os.path.join(scratch, name + ".off"), os.path.join(scratch, name + ".pvtu")
    for f in (mesh, out, figures_path):
        if os.path.exists(f):
            os.remove(f)
    subprocess.run([os.environ["SHELLMAP_EXE"], "make-mesh", name, "-o", mesh], check=True)
    run = u.run_mpi([os.environ["SHELLMAPS_PVBATCH"], "--symmetric", script, mesh, "-o", out, "--json", figures_path,
                     "--plugin", os.environ["SHELLMAPS_PLUGIN"]] + list(options))
    u.check(run.returncode == 0, "mpiexec -np 2 pvbatch generate_distributed.py %s %s exits 0" % (name, " ".join(options)))
    with open(figures_path) as f:
        figures = json.load(f)
    u.check(figures["SolverRanks"] == 2 and len(figures["ranks"]) == 2, "the distributed solve ran on 2 ranks")
    u.check(all(r["tets"] > 0 for r in figures["ranks"]),
            "every rank's piece is non-empty: %s" % [r["tets"] for r in figures["ranks"]])
    return mesh, out, figures


mesh, out, mpi = run_distributed("blob", "--height-fraction", "0.05", "--layers", "2")

u.load_plugin(globals())


def direct_generator(mesh, prevent, layers):
    """Shell Generator of the direct serial run the distributed one must equal: poisson, intrinsic, h 0.05."""
    return ShellGenerator(Input=ShellMapsOFFMeshReader(FileName=mesh), Method=0, Solver=0, PreventIntersections=prevent,
                          TextureSpace=0, Height=0.05, Layers=layers)


gen = direct_generator(mesh, 0, 2)
serial_stretch = servermanager.Fetch(TetStretch(Input=gen))
serial = servermanager.Fetch(gen)
h = u.field_value(serial, "HeightAbsolute")

for name in u.GLOBAL_FIGURES:
    if name in mpi:
        u.check(math.isclose(mpi[name], u.field_value(serial_stretch, name), rel_tol=1e-9, abs_tol=1e-12),
                "%s: distributed %.12g equals serial %.12g" % (name, mpi[name], u.field_value(serial_stretch, name)))

validity = servermanager.Fetch(ShellValidity(Input=gen))
for name in ["OffsetSelfIntersections", "OffsetBaseIntersections", "InvertedTets", "DegenerateFaces"]:
    u.check(mpi[name] == u.field_value(validity, name),
            "%s across ranks: %d equals serial %d" % (name, mpi[name], u.field_value(validity, name)))

dist = servermanager.Fetch(XMLPartitionedUnstructuredGridReader(FileName=out))
pg = dist.GetPointData().GetGlobalIds()
cg = dist.GetCellData().GetGlobalIds()
u.check(pg is not None and cg is not None, "the .pvtu carries point and cell GlobalIds")
worst = 0.0
for p in range(dist.GetNumberOfPoints()):
    a, b = dist.GetPoint(p), serial.GetPoint(int(pg.GetValue(p)))
    worst = max(worst, math.sqrt(sum((a[c] - b[c]) ** 2 for c in range(3))))
u.check(worst <= 1e-8 * h, "every point within 1e-8 h of the serial point of its global id (%.3g h)" % (worst / h))
seen = set()
same = True
for t in range(dist.GetNumberOfCells()):
    c = int(cg.GetValue(t))
    seen.add(c)
    mine = [int(pg.GetValue(dist.GetCell(t).GetPointId(j))) for j in range(4)]
    theirs = [serial.GetCell(c).GetPointId(j) for j in range(4)]
    same = same and mine == theirs
u.check(same, "every tet has the serial tet's points, in order")
u.check(len(seen) == dist.GetNumberOfCells() == serial.GetNumberOfCells(),
        "each of the %d serial tets appears exactly once" % serial.GetNumberOfCells())

# Prevent Intersections across the ranks (spec §5): the U-channel's walls, closer than 2h, make
# the plain Poisson offset cross itself; the distributed loop lowers the same vertices to the
# same heights in the same rounds as the direct one, and its shell is valid.
channel, out, mpi = run_distributed("u-channel", "--height-fraction", "0.05", "--prevent")
gen = direct_generator(channel, 1, 1)
serial = servermanager.Fetch(gen)
h = u.field_value(serial, "HeightAbsolute")
n = serial.GetNumberOfPoints() // 2
achieved = serial.GetPointData().GetArray("AchievedHeight")
lowered = sum(1 for i in range(n) if achieved.GetValue(i) < h)
u.check(mpi["InitialOffsetSelfIntersections"] > 0 and lowered > 0, "the plain offset crosses itself (%d pairs), %d vertices lowered"
        % (mpi["InitialOffsetSelfIntersections"], lowered))
u.check(mpi["Valid"] == 1, "the distributed shell with prevention is valid across the ranks")
u.check(mpi["LoweredVertices"] == lowered, "lowered vertices: distributed %d, direct %d" % (mpi["LoweredVertices"], lowered))
for name in ["PreventionIterations", "MinAchievedHeightFraction", "RedirectedVertices"]:
    u.check(mpi[name] == u.field_value(serial, name), "%s: distributed %s, direct %s" % (name, mpi[name], u.field_value(serial, name)))
u.check(mpi["PreventionStop"] == "converged", "the loop converged (%s)" % mpi["PreventionStop"])
dist = servermanager.Fetch(XMLPartitionedUnstructuredGridReader(FileName=out))
pg = dist.GetPointData().GetGlobalIds()
dach = dist.GetPointData().GetArray("AchievedHeight")
worst, same_height = 0.0, True
for p in range(dist.GetNumberOfPoints()):
    g = int(pg.GetValue(p))
    a, b = dist.GetPoint(p), serial.GetPoint(g)
    worst = max(worst, math.sqrt(sum((a[c] - b[c]) ** 2 for c in range(3))))
    same_height = same_height and dach.GetValue(p) == achieved.GetValue(g)
u.check(worst <= 1e-8 * h, "with prevention, every point within 1e-8 h of the direct one (%.3g h)" % (worst / h))
u.check(same_height, "every point's AchievedHeight equals the direct one")
validity = servermanager.Fetch(ShellValidity(Input=gen))
u.check(u.field_value(validity, "Valid") == 1, "Shell Validity finds the direct shell, which the distributed one equals, valid")

# Without --symmetric only rank 0 runs the script, and the other ranks would wait for it forever:
# the script says how to run it and ends every rank.
plain_mesh = os.path.join(scratch, "blob.off")
run = u.run_mpi([os.environ["SHELLMAPS_PVBATCH"], script, plain_mesh, "-o", os.path.join(scratch, "nosym.pvtu"),
                 "--plugin", os.environ["SHELLMAPS_PLUGIN"]])
u.check(run.returncode != 0 and "--symmetric" in run.stdout,
        "without --symmetric the script refuses, naming the option (exit %d)" % run.returncode)
u.check(not os.path.exists(os.path.join(scratch, "nosym.pvtu")), "nothing is written without --symmetric")
