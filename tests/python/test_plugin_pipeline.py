"""pvpython: every proxy the plugin's XML declares is registered; Shell Generator -> Tet
Stretch on a sphere gives a GlobalL2Stretch equal to an independent recomputation from the
per-tet arrays; Shell Validity finds a valid shell; Shell Texture Optimizer lowers L2; the
readers open what `shellmap make-mesh` writes."""
import glob
import math
import os
import subprocess
import sys
import xml.etree.ElementTree as ET

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from paraview.simple import *  # noqa: F401,F403
from paraview import servermanager
import shellmaps_test_util as u

u.load_plugin(globals())

declared = []
for xml in sorted(glob.glob(os.path.join(os.environ["SHELLMAPS_SOURCE_DIR"], "paraview_plugin", "ShellMaps", "xml", "*.xml"))):
    for group in ET.parse(xml).getroot().iter("ProxyGroup"):
        declared += [(group.get("name"), p.get("name")) for p in group.iter("SourceProxy")]
u.check(len(declared) >= 6, "%d proxies declared" % len(declared))
for group, name in declared:
    u.check(u.has_proxy(group, name), "proxy %s/%s is registered" % (group, name))

sphere = Sphere(ThetaResolution=40, PhiResolution=20, Radius=1.0)
gen = ShellGenerator(Input=sphere)
gen.Method = "Poisson (Ye et al. 2007)"
gen.Height = 0.05
stretch = TetStretch(Input=gen)
stretch.UpdatePipeline()
out = servermanager.Fetch(stretch)

n_in = servermanager.Fetch(sphere).GetNumberOfPolys()
u.check(out.GetNumberOfCells() == 3 * n_in, "3F tets (%d for %d faces)" % (out.GetNumberOfCells(), n_in))
for name in ["TextureCorners", "PrismId", "Layer", "L2Stretch", "LinfStretch", "JacobianDeterminant",
             "ShellVolume", "TextureVolume"]:
    u.check(out.GetCellData().GetArray(name) is not None, "cell array %s present" % name)

l2n = u.field_value(out, "GlobalL2Stretch")
cd = out.GetCellData()
l2, vs, vt = cd.GetArray("L2Stretch"), cd.GetArray("ShellVolume"), cd.GetArray("TextureVolume")
s_l2v = s_v = s_vt = 0.0
for t in range(out.GetNumberOfCells()):
    s_l2v += l2.GetValue(t) ** 2 * vs.GetValue(t)
    s_v += vs.GetValue(t)
    s_vt += vt.GetValue(t)
recomputed = math.sqrt(s_l2v / s_v) * (s_vt / s_v) ** (1.0 / 3.0)
u.check(abs(l2n - recomputed) <= 1e-9 * recomputed, "GlobalL2Stretch %.6f equals recomputation %.6f" % (l2n, recomputed))
u.check(l2n >= 1.0 - 1e-12, "L2n >= 1 (lower bound)")
u.check(u.field_value(out, "InvertedTetCount") == 0, "no inverted tets on a sphere at 5%")

offset = servermanager.Fetch(gen, idx=1)
n_pts = servermanager.Fetch(sphere).GetNumberOfPoints()
u.check(offset.GetNumberOfPoints() == n_pts and offset.GetNumberOfPolys() == n_in,
        "offset surface port has the base connectivity")
print("GlobalL2Stretch", l2n)

valid = servermanager.Fetch(ShellValidity(Input=gen))
u.check(u.field_value(valid, "Valid") == 1 and u.field_value(valid, "OffsetSelfIntersections") == 0,
        "Shell Validity: the sphere shell is valid")
u.check(valid.GetCellData().GetArray("Offending") is not None, "Shell Validity marks cells (Offending)")

# The optimizer moves the top layer within w = H of a layered (UV) texture space: a plane
# source has point texture coordinates, bent by a warp so that there is stretch to lower.
plane = Plane(XResolution=12, YResolution=12)
bent = Calculator(Input=plane, ResultArrayName="bent", CoordinateResults=1,
                  Function="coordsX*iHat + coordsY*jHat + 0.3*sin(3*coordsX)*cos(2*coordsY)*kHat")
uv_gen = ShellGenerator(Input=bent)
uv_gen.Height = 0.05
opt = ShellTextureOptimizer(Input=uv_gen)
opt.Iterations = 2
after = servermanager.Fetch(opt)
u.check(u.field_value(after, "L2After") <= u.field_value(after, "L2Before"), "Shell Texture Optimizer does not raise L2")

for ext, reader in [("off", ShellMapsOFFMeshReader), ("obj", ShellMapsOBJMeshReader)]:
    path = os.path.join(u.scratch("readers"), "torus." + ext)
    subprocess.run([os.environ["SHELLMAP_EXE"], "make-mesh", "torus", "-o", path], check=True)
    mesh = servermanager.Fetch(reader(FileName=path))
    u.check(mesh.GetNumberOfPolys() > 0 and mesh.GetNumberOfPoints() * 2 == mesh.GetNumberOfPolys(),
            "%s reader: a closed torus (F = 2V: %d faces)" % (ext, mesh.GetNumberOfPolys()))
