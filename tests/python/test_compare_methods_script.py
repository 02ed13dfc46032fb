"""python/compare_methods.py on a generated torus: one table row and one .vtu per method, a
state file, figures that agree with an independent pipeline run here."""
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import shellmaps_test_util as u

scratch = u.scratch("compare_methods")
mesh = os.path.join(scratch, "torus.obj")
subprocess.run([os.environ["SHELLMAP_EXE"], "make-mesh", "torus", "-o", mesh], check=True)
out = os.path.join(scratch, "out")
script = os.path.join(os.environ["SHELLMAPS_SOURCE_DIR"], "python", "compare_methods.py")
methods = ["poisson", "normal", "distance-gradient"]
run = subprocess.run([os.environ["SHELLMAPS_PVPYTHON"], "--force-offscreen-rendering", script, mesh, "--height-fraction", "0.05", "--methods", ",".join(methods),
                      "--out", out, "--plugin", os.environ["SHELLMAPS_PLUGIN"]],
                     stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, timeout=600)
print(run.stdout)
u.check(run.returncode == 0, "compare_methods.py exits 0")
rows = {line.split()[0]: line.split() for line in run.stdout.splitlines() if line.split() and line.split()[0] in methods}
u.check(sorted(rows) == sorted(methods), "one table row per method")
for m in methods:
    u.check(os.path.getsize(os.path.join(out, "torus.%s.vtu" % m)) > 0, "torus.%s.vtu written" % m)
u.check(os.path.getsize(os.path.join(out, "torus.pvsm")) > 0, "state written")

from paraview.simple import *  # noqa: F401,F403,E402
from paraview import servermanager  # noqa: E402
u.load_plugin(globals())
gen = ShellGenerator(Input=ShellMapsOBJMeshReader(FileName=mesh))
gen.Method = "Normal offset (Cohen et al. 1996)"
gen.Height = 0.05
l2n = u.field_value(servermanager.Fetch(TetStretch(Input=gen)), "GlobalL2Stretch")
u.check(abs(float(rows["normal"][1]) - l2n) < 1e-4, "normal L2n %s equals an independent run %.4f" % (rows["normal"][1], l2n))
bad = subprocess.run([os.environ["SHELLMAPS_PVPYTHON"], "--force-offscreen-rendering", script, mesh, "--methods", "nope", "--plugin", os.environ["SHELLMAPS_PLUGIN"]],
                     stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
u.check(bad.returncode != 0 and "nope" in bad.stdout, "an unknown method is refused by name")
