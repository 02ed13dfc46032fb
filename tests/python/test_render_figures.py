"""Under Xvfb (scripts/with-xvfb): python/figures.py on a generated bumpy sphere writes, per method, the
checkerboard and stretch-cut pictures, the histogram plot and the tiled picture; none blank."""
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from paraview.vtk.vtkIOImage import vtkPNGReader  # noqa: E402
import shellmaps_test_util as u  # noqa: E402

scratch = u.scratch("figures")
mesh = os.path.join(scratch, "bumpy.off")
tile = os.path.join(scratch, "tile.obj")
out = os.path.join(scratch, "out")
subprocess.run([os.environ["SHELLMAP_EXE"], "make-mesh", "bumpy-sphere", "-o", mesh], check=True)
subprocess.run([os.environ["SHELLMAP_EXE"], "make-mesh", "plane", "-o", tile], check=True)
methods = ["normal", "poisson"]
run = subprocess.run([os.environ["SHELLMAPS_PVPYTHON"], os.path.join(os.environ["SHELLMAPS_SOURCE_DIR"], "python", "figures.py"),
                      mesh, "--out", out, "--methods", ",".join(methods), "--tile", tile, "--tile-size", "0.25",
                      "--size", "320x240", "--plugin", os.environ["SHELLMAPS_PLUGIN"]],
                     stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, timeout=600)
print(run.stdout)
u.check(run.returncode == 0, "figures.py exits 0")
expected = ["bumpy.%s.%s.png" % (m, kind) for m in methods for kind in ("checkerboard", "stretch_cut")]
expected += ["bumpy.stretch_histograms.png", "bumpy.tiled.png"]
for name in expected:
    path = os.path.join(out, name)
    u.check(os.path.exists(path) and ("wrote " + path) in run.stdout, name + " written and reported")
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    img = reader.GetOutput()
    s = img.GetPointData().GetScalars()
    n = img.GetNumberOfPoints()
    step = max(1, n // 5000)
    px = [tuple(int(s.GetComponent(i, c)) for c in range(3)) for i in range(0, n, step)]
    covered = sum(1 for p in px if not all(c >= 250 for c in p)) / len(px)
    u.check(covered > 0.05 and len(set(p[0] // 32 for p in px)) >= 2, "%s is not blank (%.0f%% covered)" % (name, 100 * covered))
