"""Shell Texture Optimizer: texture-space optimization of the sample shell (spec §7); its L2
before and after are field data."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from paraview.simple import *  # noqa: E402,F401,F403
from paraview import servermanager  # noqa: E402
import sample  # noqa: E402

data = sample.load(globals())
shell = ShellGenerator(Input=ShellMapsOBJMeshReader(FileName=os.path.join(data, "bumpy-sphere.obj")))
shell.Method = "Normal offset (Cohen et al. 1996)"
optimized = ShellTextureOptimizer(Input=shell)
optimized.Iterations = 2
stretch = TetStretch(Input=optimized)
print("L2n after", servermanager.Fetch(stretch).GetFieldData().GetArray("GlobalL2Stretch").GetValue(0))
Show(stretch, GetActiveViewOrCreate("RenderView"))  # coloured by NormalizedL2Stretch, the plugin's default map
sample.save_state(__file__)
