"""The examples installed beside the plugin (one per filter, paraview_plugin/ShellMaps/examples) run in
pvpython on the sample data the build made (<plugin dir>/data, no ../shared), and each saves a ParaView
state holding its filter. All run in this one pvpython process (one start-up, one session reset
between examples)."""
import os
import runpy
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import shellmaps_test_util as u  # noqa: E402

plugin_dir = os.path.dirname(os.environ["SHELLMAPS_PLUGIN"])
examples = os.path.join(plugin_dir, "examples")
for mesh in ("bumpy-sphere.obj", "tile-weave.obj"):
    u.check(os.path.getsize(os.path.join(plugin_dir, "data", mesh)) > 0, "the build made the sample " + mesh)
scratch = u.scratch("plugin_examples")
# example -> the proxy its state must hold
expect = {"shell_generator": "ShellMapsShellGenerator", "tet_stretch": "ShellMapsTetStretch",
          "shell_validity": "ShellMapsShellValidity", "shell_checkerboard": "ShellMapsShellCheckerboard",
          "shell_mapper": "ShellMapsShellMapper", "shell_texture_optimizer": "ShellMapsShellTextureOptimizer",
          "texture_atlas": "ShellMapsTextureAtlas"}
found = sorted(f[:-3] for f in os.listdir(examples) if f.endswith(".py") and f != "sample.py")
u.check(found == sorted(expect), "one example per filter (%s)" % ", ".join(found))
from paraview.simple import ResetSession  # noqa: E402
for name, proxy in expect.items():
    state = os.path.join(scratch, name + ".pvsm")
    if os.path.exists(state):
        os.remove(state)
    sys.argv = [name + ".py", scratch]
    runpy.run_path(os.path.join(examples, name + ".py"), run_name="__main__")
    u.check(os.path.exists(state), "%s runs and saves %s" % (name, state))
    u.check('type="%s"' % proxy in open(state).read(), "%s's state holds a %s" % (name, proxy))
    ResetSession()
