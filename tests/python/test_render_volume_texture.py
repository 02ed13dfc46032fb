"""Under Xvfb (scripts/with-xvfb): Shell Volume Texture on the shell of a sphere (auto texture space:
the atlas, as the sphere has no UVs) volume-renders straight from the pipeline, without any
further filter: its image covers a good part of the view in more than one colour, its blank
points carry vtkGhostType, and the shell output carries VolumeTexture at its points."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from paraview.simple import *  # noqa: F401,F403
from paraview import servermanager
import shellmaps_test_util as u

u.load_plugin(globals())
sphere = Sphere(ThetaResolution=32, PhiResolution=16, Radius=1.0)
gen = ShellGenerator(Input=sphere)
gen.Method = "Normal offset (Cohen et al. 1996)"
gen.Height = 0.15
vol = ShellVolumeTexture(Shell=gen)
vol.ProceduralTexture = "Rings"
vol.TileSize = 0.25
vol.SamplingDimensions = [40, 40, 40]
vol.UpdatePipeline()
image = servermanager.Fetch(vol)
ghost = image.GetPointData().GetArray("vtkGhostType")
u.check(ghost is not None, "vtkGhostType present")
hidden = sum(1 for i in range(ghost.GetNumberOfTuples()) if ghost.GetValue(i) != 0)
u.check(0 < hidden < image.GetNumberOfPoints(), "%d of %d points blank" % (hidden, image.GetNumberOfPoints()))
u.check(u.field_value(image, "InsideVoxels") == image.GetNumberOfPoints() - hidden, "InsideVoxels counts the rest")
shell = servermanager.Fetch(vol, idx=1)
u.check(shell.GetPointData().GetArray("VolumeTexture") is not None, "the shell output carries VolumeTexture")

view = u.white_view()
display = Show(vol, view)
display.Representation = "Volume"
ColorBy(display, ("POINTS", "VolumeTexture"))
display.RescaleTransferFunctionToDataRange(True, False)
view.ResetCamera()
Render(view)
path = os.path.join(u.scratch("render_volume"), "volume.png")
if os.path.exists(path):
    os.remove(path)
SaveScreenshot(path, view, ImageResolution=[400, 300])
u.check(os.path.exists(path), "screenshot written: " + path)
covered, colours = u.screenshot_coverage(path)
u.check(covered > 0.1, "the volume covers %.0f%% of the image" % (100 * covered))
u.check(colours >= 5, "%d distinct colours" % colours)
