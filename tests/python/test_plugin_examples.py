"""The examples installed beside the plugin (one per filter, paraview_plugin/ShellMaps/examples) ran in
pvpython on the sample data the build made (<plugin dir>/data, no ../shared) when the build ran them
(paraview_plugin/ShellMaps/make_states.py): each left its state in <plugin dir>/states holding its
filter and a render view. (test_render_plugin_states loads and renders those states.)"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import shellmaps_test_util as u  # noqa: E402

plugin_dir = os.path.dirname(os.environ["SHELLMAPS_PLUGIN"])
examples = os.path.join(plugin_dir, "examples")
for mesh in ("bumpy-sphere.obj", "tile-weave.obj"):
    u.check(os.path.getsize(os.path.join(plugin_dir, "data", mesh)) > 0, "the build made the sample " + mesh)
# example -> the proxy its state must hold
expect = {"shell_generator": "ShellMapsShellGenerator", "tet_stretch": "ShellMapsTetStretch",
          "shell_validity": "ShellMapsShellValidity", "shell_checkerboard": "ShellMapsShellCheckerboard",
          "shell_mapper": "ShellMapsShellMapper", "shell_texture_optimizer": "ShellMapsShellTextureOptimizer",
          "texture_atlas": "ShellMapsTextureAtlas"}
found = sorted(f[:-3] for f in os.listdir(examples) if f.endswith(".py") and f != "sample.py")
u.check(found == sorted(expect), "one example per filter (%s)" % ", ".join(found))
for name, proxy in expect.items():
    state = os.path.join(plugin_dir, "states", name + ".pvsm")
    u.check(os.path.getmtime(state) >= os.path.getmtime(os.path.join(examples, name + ".py")),
            "%s's state is newer than the example" % name)
    text = open(state).read()
    u.check('type="%s"' % proxy in text, "%s's state holds a %s" % (name, proxy))
    u.check('<ProxyCollection name="views">' in text, "%s's state holds a view" % name)
