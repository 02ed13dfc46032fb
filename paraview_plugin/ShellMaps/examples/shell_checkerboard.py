"""Shell Checkerboard: the volumetric checkerboard of texture space on the sample shell's offset
surface, drawn in the plugin's two-colour default map (the paper's Figures 8-9)."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from paraview.simple import *  # noqa: E402,F401,F403
import sample  # noqa: E402

data = sample.load(globals())
shell = ShellGenerator(Input=ShellMapsOBJMeshReader(FileName=os.path.join(data, "bumpy-sphere.obj")))
shell.Method = "Poisson (Ye et al. 2007)"
board = ShellCheckerboard(Input=OutputPort(shell, 1), Shell=shell)
view = GetActiveViewOrCreate("RenderView")
shown = Show(board, view)
# coloured by the active Checkerboard array in the plugin's default map (two colours, grey outside
# the shell); ColorBy would rescale that map to the data's range
shown.SetScalarBarVisibility(view, True)
sample.save_state(__file__)
