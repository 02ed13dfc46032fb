"""Shell Checkerboard: the volumetric checkerboard of texture space on the sample shell's offset
surface, drawn in two colours (the paper's Figures 8-9)."""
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
ColorBy(shown, ("POINTS", "Checkerboard"))
lut = GetColorTransferFunction("Checkerboard")
lut.ApplyPreset("Black, Orange and White", True)
lut.Discretize, lut.NumberOfTableValues = 1, 2
lut.RescaleTransferFunction(0.0, 1.0)
sample.save_state(__file__)
