"""Tet Stretch: the normalized L2 stretch of every tet of the sample shell, shown on a clip through
it in the plugin's default colour map (fixed range 1 to 1.5); the global figures are field data
(GlobalL2Stretch is L2n)."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from paraview.simple import *  # noqa: E402,F401,F403
from paraview import servermanager  # noqa: E402
import sample  # noqa: E402

data = sample.load(globals())
shell = ShellGenerator(Input=ShellMapsOBJMeshReader(FileName=os.path.join(data, "bumpy-sphere.obj")))
shell.Method = "Poisson (Ye et al. 2007)"
stretch = TetStretch(Input=shell)
cut = Clip(Input=stretch)
cut.ClipType = "Plane"
cut.Crinkleclip = 1
view = GetActiveViewOrCreate("RenderView")
shown = Show(cut, view)  # coloured by the active NormalizedL2Stretch (ColorBy would rescale the map to the data)
shown.SetScalarBarVisibility(view, True)
print("L2n", servermanager.Fetch(stretch).GetFieldData().GetArray("GlobalL2Stretch").GetValue(0))
sample.save_state(__file__)
