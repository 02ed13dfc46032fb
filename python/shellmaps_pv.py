"""What the pvpython scripts of python/ share: the method labels of the Shell Generator proxy,
finding and loading the ShellMaps plugin, and opening a mesh with the plugin's readers."""
import os
import sys

from paraview.simple import LoadPlugin, OpenDataFile

# Command-line method names -> the Shell Generator's Method enumeration texts.
METHODS = {
    "poisson": "Poisson (Ye et al. 2007)",
    "poisson-lsq": "Poisson, literal least squares",
    "normal": "Normal offset (Cohen et al. 1996)",
    "distance-gradient": "Distance gradient (Peng et al. 2004)",
    "barrier": "Barrier (inversion-free, full thickness)",
}


def load_plugin(explicit, ns, who):
    """Loads the plugin into namespace ns: from `explicit`, else $SHELLMAPS_PLUGIN, else the
    build tree next to python/ (build/lib/paraview-plugins/ShellMaps/ShellMaps.so)."""
    here = os.path.dirname(os.path.abspath(__file__))
    for path in [explicit, os.environ.get("SHELLMAPS_PLUGIN"),
                 os.path.join(here, "..", "build", "lib", "paraview-plugins", "ShellMaps", "ShellMaps.so")]:
        if path and os.path.exists(path):
            LoadPlugin(os.path.abspath(path), remote=False, ns=ns)
            return
    sys.exit("%s: the ShellMaps plugin was not found; build it or pass --plugin PATH" % who)


def open_mesh(path, ns, who):
    """A reader proxy for path: the plugin's OFF / OBJ readers (UV seams kept), else ParaView's."""
    ext = os.path.splitext(path)[1].lower()
    if ext == ".off":
        return ns["ShellMapsOFFMeshReader"](FileName=path)
    if ext == ".obj":
        return ns["ShellMapsOBJMeshReader"](FileName=path)
    reader = OpenDataFile(path)
    if reader is None:
        sys.exit("%s: cannot read %s" % (who, path))
    return reader
