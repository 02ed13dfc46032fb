"""Texture Atlas: a multi-chart atlas of the sample mesh (which has no UVs), coloured by chart."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from paraview.simple import *  # noqa: E402,F401,F403
import sample  # noqa: E402

data = sample.load(globals())
atlas = TextureAtlas(Input=ShellMapsOBJMeshReader(FileName=os.path.join(data, "bumpy-sphere.obj")))
atlas.MaxStretch = 1.1
shown = Show(atlas, GetActiveViewOrCreate("RenderView"))
ColorBy(shown, ("CELLS", "ChartId"))
sample.save_state(__file__)
