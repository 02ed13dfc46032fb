"""Shell Validity: the exact check of the sample shell (offset self-intersections, offset-base
intersections, inverted tets); the counts are field data, offending cells are flagged."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from paraview.simple import *  # noqa: E402,F401,F403
from paraview import servermanager  # noqa: E402
import sample  # noqa: E402

data = sample.load(globals())
shell = ShellGenerator(Input=ShellMapsOBJMeshReader(FileName=os.path.join(data, "bumpy-sphere.obj")))
shell.Method = "Normal offset (Cohen et al. 1996)"
validity = ShellValidity(Input=shell)
fd = servermanager.Fetch(validity).GetFieldData()
for name in ("OffsetSelfIntersections", "OffsetBaseIntersections", "InvertedTets"):
    print(name, int(fd.GetArray(name).GetTuple1(0)))
Show(validity, GetActiveViewOrCreate("RenderView"))
sample.save_state(__file__)
