"""Shell Mapper: the sample woven tile (in the unit box) repeated over the sample mesh's atlas
and mapped into its shell (the paper's Figure 10), over the base mesh."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from paraview.simple import *  # noqa: E402,F401,F403
import sample  # noqa: E402

data = sample.load(globals())
mesh = ShellMapsOBJMeshReader(FileName=os.path.join(data, "bumpy-sphere.obj"))
shell = ShellGenerator(Input=mesh)
shell.Method = "Poisson (Ye et al. 2007)"
shell.TextureSpace = 3  # the stretch-driven atlas: one texture domain over the whole mesh
mapped = ShellMapper(Shell=shell, Geometry=ShellMapsOBJMeshReader(FileName=os.path.join(data, "tile-weave.obj")))
mapped.TileSize = 0.1
view = GetActiveViewOrCreate("RenderView")
Show(mesh, view)
Show(mapped, view).DiffuseColor = [0.85, 0.45, 0.15]
sample.save_state(__file__)
