"""Helpers shared by the pvpython/pvbatch tests: plugin loading and array access."""
import os
import subprocess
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


def run_mpi(args, ranks=2):
    """Runs `mpiexec -np ranks ARGS` from pvpython and prints the end of its output. pvpython is
    an MPI singleton itself: its OMPI_/PMIX_ variables are dropped, or the child mpiexec takes
    itself for a nested launch and fails."""
    env = {k: v for k, v in os.environ.items() if not k.startswith(("OMPI_", "PMIX_", "PRTE_"))}
    env.update(OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    cmd = [os.environ["SHELLMAPS_MPIEXEC"], "--allow-run-as-root", "--oversubscribe", "-np", str(ranks)] + list(args)
    run = subprocess.run(cmd, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, timeout=600)
    print(run.stdout[-4000:])
    return run


def white_view(width=400, height=300):
    """A render view with a white background and no orientation axes (for coverage checks)."""
    from paraview.simple import CreateView
    view = CreateView("RenderView")
    view.ViewSize = [width, height]
    if hasattr(view, "UseColorPaletteForBackground"):
        view.UseColorPaletteForBackground = 0
    view.Background = [1.0, 1.0, 1.0]
    view.OrientationAxesVisibility = 0
    return view


def screenshot_coverage(path):
    """(share of the PNG's pixels that are not white background, number of distinct colours),
    over every 7th pixel, colours in steps of 16."""
    from paraview.vtk.vtkIOImage import vtkPNGReader
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    img = reader.GetOutput()
    scalars = img.GetPointData().GetScalars()
    nx, ny, _ = img.GetDimensions()
    comps = scalars.GetNumberOfComponents()
    background = 0
    colours = set()
    samples = range(0, nx * ny, 7)
    for i in samples:
        px = tuple(int(scalars.GetComponent(i, c)) for c in range(min(3, comps)))
        if all(c >= 250 for c in px):
            background += 1
        else:
            colours.add(tuple(c // 16 for c in px))
    return 1.0 - background / len(samples), len(colours)
