"""Under Xvfb (scripts/with-xvfb): the shell coloured by L2 stretch renders to a PNG that is not blank (the
shell covers a good part of the view and shows more than one colour)."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from paraview.simple import *  # noqa: F401,F403
from paraview.vtk.vtkIOImage import vtkPNGReader
import shellmaps_test_util as u

u.load_plugin(globals())
sphere = Sphere(ThetaResolution=40, PhiResolution=20, Radius=1.0)
gen = ShellGenerator(Input=sphere)
gen.Method = "Normal offset (Cohen et al. 1996)"
gen.Height = 0.1
stretch = TetStretch(Input=gen)
clip = Clip(Input=stretch)  # a cut through the shell shows its thickness
clip.ClipType = "Plane"
clip.ClipType.Normal = [1.0, 0.0, 0.0]
view = u.white_view(400, 300)
display = Show(clip, view)
ColorBy(display, ("CELLS", "L2Stretch"))
display.RescaleTransferFunctionToDataRange(True)
view.CameraPosition = [4.0, 2.0, 3.0]
view.CameraFocalPoint = [0.0, 0.0, 0.0]
view.CameraViewUp = [0.0, 0.0, 1.0]
view.ResetCamera()
path = os.path.join(u.scratch("render"), "shell.png")
if os.path.exists(path):
    os.remove(path)
SaveScreenshot(path, view, ImageResolution=[400, 300])
u.check(os.path.exists(path), "screenshot written: " + path)

reader = vtkPNGReader()
reader.SetFileName(path)
reader.Update()
nx, ny, _ = reader.GetOutput().GetDimensions()
u.check((nx, ny) == (400, 300), "image is 400 x 300")
covered, colours = u.screenshot_coverage(path)
u.check(covered > 0.1, "the shell covers %.0f%% of the image" % (100 * covered))
u.check(colours >= 5, "%d distinct colours (stretch is not uniform)" % colours)
