"""Helpers shared by the pvpython/pvbatch tests: plugin loading and array access."""
import os
import sys

from paraview import servermanager
from paraview.simple import LoadPlugin


# The global figures of Tet Stretch (field data), reduced across ranks in parallel runs.
GLOBAL_FIGURES = ["GlobalL2Stretch", "GlobalL2StretchRaw", "GlobalLinfStretch", "InvertedTetCount", "TetCount"]


def load_plugin(ns):
    """Loads the built ShellMaps plugin (path from SHELLMAPS_PLUGIN) into namespace ns."""
    path = os.environ["SHELLMAPS_PLUGIN"]
    if not os.path.exists(path):
        sys.exit("plugin not found: " + path)
    LoadPlugin(path, remote=False, ns=ns)


def has_proxy(group, name):
    pdm = servermanager.ProxyManager().SMProxyManager.GetProxyDefinitionManager()
    return bool(pdm.HasDefinition(group, name))


def field_value(data, name):
    arr = data.GetFieldData().GetArray(name)
    if arr is None:
        raise AssertionError("field data array %s missing" % name)
    return arr.GetValue(0)


def check(condition, message):
    if not condition:
        raise AssertionError(message)
    print("ok:", message)


def scratch(name):
    root = os.environ.get("SHELLMAPS_TEST_TMP", "/tmp/shellmaps_tests")
    d = os.path.join(root, name)
    os.makedirs(d, exist_ok=True)
    return d
