"""Build step: runs every example of EXAMPLES_DIR (one per filter, each saving its pipeline as a
ParaView state) in this one pvpython process, writing OUT_DIR/<example>.pvsm; the build installs
them beside the plugin (<plugin dir>/states). The states name the sample data by the build tree's
paths: File > Load State > "Search files under specified directory" (pvpython: LoadState(path,
data_directory=<plugin dir>/data)) points them at the installed copy.

usage: pvpython --force-offscreen-rendering make_states.py EXAMPLES_DIR OUT_DIR"""
import os
import runpy
import sys

from paraview.simple import ResetSession, SetActiveSource, SetActiveView


def main():
    examples, out = (os.path.abspath(a) for a in sys.argv[1:3])
    os.makedirs(out, exist_ok=True)
    sys.path.insert(0, examples)
    names = sorted(f for f in os.listdir(examples) if f.endswith(".py") and f != "sample.py")
    for name in names:
        sys.argv = [name, out]
        runpy.run_path(os.path.join(examples, name), run_name="__main__")
        ResetSession()
        SetActiveView(None)  # or the next GetActiveViewOrCreate returns the reset session's view
        SetActiveSource(None)
    missing = [n for n in names if not os.path.exists(os.path.join(out, n[:-3] + ".pvsm"))]
    if missing:
        sys.exit("make_states: no state written by " + ", ".join(missing))
    return 0


if __name__ == "__main__":
    sys.exit(main())
