"""Shell Generator: the shell of the sample bumpy sphere at 10% of its diagonal by the Poisson
method, coloured by layer, with its offset surface (output port 1) as a wireframe."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from paraview.simple import *  # noqa: E402,F401,F403
import sample  # noqa: E402

data = sample.load(globals())
mesh = ShellMapsOBJMeshReader(FileName=os.path.join(data, "bumpy-sphere.obj"))
shell = ShellGenerator(Input=mesh)
shell.Method = "Poisson (Ye et al. 2007)"
shell.Height = 0.1
view = GetActiveViewOrCreate("RenderView")
ColorBy(Show(shell, view), ("CELLS", "Layer"))
offset = Show(OutputPort(shell, 1), view)
offset.SetRepresentationType("Wireframe")
sample.save_state(__file__)
