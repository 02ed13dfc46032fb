"""What the examples share: the plugin and the sample data installed beside them
(<plugin dir>/ShellMaps.so, <plugin dir>/data/*.obj, made by the build with `shellmap make-mesh`).
Each example runs as `pvpython EXAMPLE.py [OUT_DIR]` and saves its pipeline as a ParaView state
(OUT_DIR/<example>.pvsm, default: the current folder) that File > Load State opens."""
import os
import sys

from paraview.simple import LoadPlugin, SaveState

PLUGIN_DIR = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def load(ns):
    """Loads the plugin into namespace ns; returns the sample data folder."""
    LoadPlugin(os.path.join(PLUGIN_DIR, "ShellMaps.so"), remote=False, ns=ns)
    return os.path.join(PLUGIN_DIR, "data")


def save_state(example):
    """Saves the pipeline as OUT_DIR/<example>.pvsm (OUT_DIR: argv[1] or the current folder)."""
    out = sys.argv[1] if len(sys.argv) > 1 else os.getcwd()
    path = os.path.join(out, os.path.splitext(os.path.basename(example))[0] + ".pvsm")
    SaveState(path)
    print("wrote", path)
    return path
