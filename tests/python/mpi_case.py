"""Run by test_mpi_matches_serial.py under `mpiexec -np 2 pvbatch MESH.off OUT.json`.
Case "reader": the mesh file -> global ids -> Redistribute DataSet (the input now lies on both
ranks) -> Shell Generator (gathers on rank 0) -> Redistribute DataSet (the shell on both
ranks) -> Tet Stretch (sums reduced across ranks). Case "sphere": a sphere source, split
over the ranks by the pipeline itself, without global ids. Writes the figures as JSON."""
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from paraview.simple import *  # noqa: F401,F403
from paraview import servermanager
import shellmaps_test_util as u

mesh_path, out_path = sys.argv[1], sys.argv[2]
u.load_plugin(globals())


def ranks_holding(source):
    """The ranks that hold points of a polydata source's output (Process Id Scalars; Fetch
    appends the pieces of polydata, but returns rank 0's piece alone for other types)."""
    ids = servermanager.Fetch(ProcessIdScalars(Input=source)).GetPointData().GetArray("ProcessId")
    return sorted({int(ids.GetValue(i)) for i in range(ids.GetNumberOfTuples())})


def figures_of(stretch):
    out = servermanager.Fetch(stretch)
    return {name: u.field_value(out, name) for name in u.GLOBAL_FIGURES}


result = {"ranks": servermanager.vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions()}

reader = ShellMapsOFFMeshReader(FileName=mesh_path)
spread = ExtractSurface(Input=RedistributeDataSet(Input=GenerateGlobalIds(Input=reader)))
gen = ShellGenerator(Input=spread)
gen.Height = 0.05
shell = RedistributeDataSet(Input=gen)
stretch = TetStretch(Input=shell)
result["reader"] = dict(figures_of(stretch), input_ranks=ranks_holding(spread),
                        rank0_shell_tets=servermanager.Fetch(shell).GetNumberOfCells())

sphere = Sphere(ThetaResolution=40, PhiResolution=20, Radius=1.0)
sgen = ShellGenerator(Input=sphere)
sgen.Height = 0.05
sout = servermanager.Fetch(sgen)
result["sphere"] = dict(figures_of(TetStretch(Input=sgen)), input_ranks=ranks_holding(sphere), points=sout.GetNumberOfPoints(),
                        tets=sout.GetNumberOfCells())
with open(out_path, "w") as f:
    json.dump(result, f)
print("wrote", out_path)
