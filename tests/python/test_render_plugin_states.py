"""Under Xvfb: the example states the build installs beside the plugin (<plugin dir>/states, one per
example, made by paraview_plugin/ShellMaps/make_states.py) load with LoadState against a copy of
the sample data the build made (data_directory: the states' file names are relocated into it), and
every view they hold renders the pipeline (not a blank background). The default colour maps of the
plugin hold in the loaded states: Checkerboard in two colours on 0 to 1 (annotated even cube, odd cube),
NormalizedL2Stretch on the fixed range 1 to 1.5; and the plugin's OBJ reader is the default reader of *.obj
(ParaView's ReaderDetails setting, so File > Open does not ask)."""
import os
import shutil
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import shellmaps_test_util as u  # noqa: E402
from paraview.simple import (GetColorTransferFunction, GetRenderViews, GetSources, LoadState,  # noqa: E402
                             ResetSession, SaveScreenshot)

plugin_dir = os.path.dirname(os.environ["SHELLMAPS_PLUGIN"])
states = os.path.join(plugin_dir, "states")
examples = sorted(f[:-3] for f in os.listdir(os.path.join(plugin_dir, "examples")) if f.endswith(".py") and f != "sample.py")
found = sorted(f[:-5] for f in os.listdir(states) if f.endswith(".pvsm"))
u.check(found == examples, "one state per example (%s)" % ", ".join(found))
scratch = u.scratch("plugin_states")
data = os.path.join(scratch, "data")
shutil.rmtree(data, ignore_errors=True)
shutil.copytree(os.path.join(plugin_dir, "data"), data)
from paraview import servermanager  # noqa: E402
u.load_plugin(globals())
settings = servermanager.ProxyManager().GetProxy("settings", "RepresentedArrayListSettings")
prop = settings.SMProxy.GetProperty("ReaderDetails")
details = [prop.GetElement(i) for i in range(prop.GetNumberOfElements())]
u.check(details[:3] == ["*.obj", "ShellMaps OBJ mesh", "ShellMapsOBJMeshReader"],
        "the plugin's OBJ reader is the default reader of *.obj (%s)" % details)
for name in found:
    ResetSession()
    u.load_plugin(globals())
    LoadState(os.path.join(states, name + ".pvsm"), data_directory=data)
    readers = [s for s in GetSources().values() if hasattr(s, "FileName")]
    u.check(readers and all(os.path.dirname(str(r.FileName)) == data for r in readers),
            "%s reads the sample data from the data directory given" % name)
    views = GetRenderViews()
    u.check(len(views) > 0, "%s holds a render view" % name)
    for i, view in enumerate(views):
        view.ViewSize = [320, 240]
        if hasattr(view, "UseColorPaletteForBackground"):
            view.UseColorPaletteForBackground = 0
        view.Background = [1.0, 1.0, 1.0]
        view.OrientationAxesVisibility = 0
        view.ResetCamera()
        png = os.path.join(scratch, "%s.%d.png" % (name, i))
        SaveScreenshot(png, view, ImageResolution=[320, 240])
        covered, colours = u.screenshot_coverage(png)
        u.check(covered > 0.05 and colours >= 3, "%s renders its pipeline (%.2f of the view covered, %d colours)"
                % (name, covered, colours))
    if name == "shell_checkerboard":
        lut = GetColorTransferFunction("Checkerboard")
        u.check(lut.Discretize == 1 and lut.NumberOfTableValues == 2 and list(lut.RGBPoints[::4]) == [0.0, 1.0],
                "the checkerboard is drawn in two colours on 0 to 1")
        u.check(list(lut.Annotations) == ["0", "even cube", "1", "odd cube"], "the checkerboard's two values are named")
    if name == "tet_stretch":
        pts = GetColorTransferFunction("NormalizedL2Stretch").RGBPoints
        u.check((pts[0], pts[-4]) == (1.0, 1.5), "normalized L2 stretch on the fixed range 1 to 1.5 (%g to %g)" % (pts[0], pts[-4]))
