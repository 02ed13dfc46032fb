"""pvbatch over MPI (2 ranks) gives the serial figures. The generator gathers distributed
input on rank 0 (renumbered by global ids when present, so the shell is the serial one) and
Tet Stretch reduces its sums across ranks when the shell is spread over them."""
import json
import math
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from paraview.simple import *  # noqa: F401,F403
from paraview import servermanager
import shellmaps_test_util as u

here = os.path.dirname(os.path.abspath(__file__))
scratch = u.scratch("mpi")
mesh = os.path.join(scratch, "blob.off")
result = os.path.join(scratch, "figures.json")
for f in (mesh, result):
    if os.path.exists(f):
        os.remove(f)
subprocess.run([os.environ["SHELLMAP_EXE"], "make-mesh", "blob", "-o", mesh], check=True)
run = u.run_mpi([os.environ["SHELLMAPS_PVBATCH"], os.path.join(here, "mpi_case.py"), mesh, result])
u.check(run.returncode == 0, "mpiexec -np 2 pvbatch exits 0")
with open(result) as f:
    mpi = json.load(f)
u.check(mpi["ranks"] == 2, "the MPI run had 2 ranks")

u.load_plugin(globals())


def serial_figures(source):
    gen = ShellGenerator(Input=source)
    gen.Height = 0.05
    stretch = TetStretch(Input=gen)
    out = servermanager.Fetch(stretch)
    return {name: u.field_value(out, name) for name in u.GLOBAL_FIGURES}, servermanager.Fetch(gen)


def same_figures(case, serial):
    for name in u.GLOBAL_FIGURES:
        u.check(math.isclose(mpi[case][name], serial[name], rel_tol=1e-9, abs_tol=1e-12),
                "%s %s: MPI %.12g equals serial %.12g" % (case, name, mpi[case][name], serial[name]))


reader = mpi["reader"]
u.check(reader["input_ranks"] == [0, 1], "reader case: the input lay on ranks %s" % reader["input_ranks"])
figures, _ = serial_figures(ShellMapsOFFMeshReader(FileName=mesh))
u.check(0 < reader["rank0_shell_tets"] < figures["TetCount"],
        "reader case: the shell was spread (rank 0 held %d of %d tets)" % (reader["rank0_shell_tets"], figures["TetCount"]))
# TetCount reduced over the ranks equals serial: the shell was built once, on rank 0.
same_figures("reader", figures)

sphere = mpi["sphere"]
u.check(sphere["input_ranks"] == [0, 1], "sphere case: the source was split over ranks %s" % sphere["input_ranks"])
figures, shell = serial_figures(Sphere(ThetaResolution=40, PhiResolution=20, Radius=1.0))
u.check(sphere["points"] == shell.GetNumberOfPoints() and sphere["tets"] == shell.GetNumberOfCells(),
        "sphere case: the pieces merged into the serial mesh (%d points, %d tets)" % (sphere["points"], sphere["tets"]))
# Without global ids the numbering (hence the consistent split, spec §2) is the pieces':
# the tet count and inversions agree exactly, the stretch to a few parts in 10^4.
u.check(sphere["TetCount"] == figures["TetCount"] and sphere["InvertedTetCount"] == figures["InvertedTetCount"],
        "sphere case: tet and inverted counts equal serial")
u.check(math.isclose(sphere["GlobalL2Stretch"], figures["GlobalL2Stretch"], rel_tol=1e-3),
        "sphere case: L2n %.6f close to serial %.6f" % (sphere["GlobalL2Stretch"], figures["GlobalL2Stretch"]))
