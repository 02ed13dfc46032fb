"""pvpython: Texture Atlas on a closed sphere gives per-corner UVs (CornerUV) in [0,1]^2 with
every triangle positively oriented, ChartId matching the Charts figure, and a GlobalL2Stretch2D
equal to an independent recomputation (Sander et al. 2001) under MaxStretch; Shell Generator
with the Atlas texture space equals Shell Generator with the UV texture space on the filter's
UVs, with no inverted tets."""
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from paraview.simple import *  # noqa: F401,F403
from paraview import servermanager
import shellmaps_test_util as u

u.load_plugin(globals())

sphere = Clean(Input=Sphere(ThetaResolution=40, PhiResolution=20, Radius=1.0))
atlas = TextureAtlas(Input=sphere)
atlas.MaxStretch = 1.1
atlas.UpdatePipeline()
out = servermanager.Fetch(atlas)
uv = out.GetCellData().GetArray("CornerUV")
chart = out.GetCellData().GetArray("ChartId")
u.check(uv is not None and uv.GetNumberOfComponents() == 6, "CornerUV has 6 components per triangle")
u.check(chart is not None, "ChartId present")
n = out.GetNumberOfCells()
u.check(n == servermanager.Fetch(sphere).GetNumberOfCells(), "one output triangle per input triangle")

s3 = s2 = acc = 0.0
flipped = []
lo, hi = 1.0, 0.0
for c in range(n):
    ids = out.GetCell(c).GetPointIds()
    q = [out.GetPoint(ids.GetId(k)) for k in range(3)]
    t = uv.GetTuple(c)
    s = [t[0], t[2], t[4]]
    tt = [t[1], t[3], t[5]]
    lo, hi = min(lo, min(t)), max(hi, max(t))
    a2 = 0.5 * ((s[1] - s[0]) * (tt[2] - tt[0]) - (s[2] - s[0]) * (tt[1] - tt[0]))
    if not a2 > 0:
        flipped.append(c)
        continue
    # Sander 2001: S_s = dq/ds, S_t = dq/dt of the affine map uv -> surface.
    Ss = [(q[0][d] * (tt[1] - tt[2]) + q[1][d] * (tt[2] - tt[0]) + q[2][d] * (tt[0] - tt[1])) / (2 * a2) for d in range(3)]
    St = [(q[0][d] * (s[2] - s[1]) + q[1][d] * (s[0] - s[2]) + q[2][d] * (s[1] - s[0])) / (2 * a2) for d in range(3)]
    e1 = [q[1][d] - q[0][d] for d in range(3)]
    e2 = [q[2][d] - q[0][d] for d in range(3)]
    cr = [e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]]
    a3 = 0.5 * math.sqrt(sum(x * x for x in cr))
    l2sq = 0.5 * (sum(x * x for x in Ss) + sum(x * x for x in St))
    s3 += a3
    s2 += a2
    acc += a3 * l2sq
u.check(not flipped, "every triangle positively oriented in UV (flipped: %s)" % flipped[:5])
u.check(lo >= 0.0 and hi <= 1.0, "UVs in [0,1]^2 (%.4f .. %.4f)" % (lo, hi))
l2 = math.sqrt(acc / s3) * math.sqrt(s2 / s3)
reported = u.field_value(out, "GlobalL2Stretch2D")
u.check(abs(l2 - reported) <= 1e-9 * l2, "GlobalL2Stretch2D %.6f equals recomputation %.6f" % (reported, l2))
u.check(1.0 - 1e-12 <= l2 <= 1.1, "2D L2 stretch within [1, MaxStretch]")
charts = set(int(chart.GetValue(c)) for c in range(n))
u.check(len(charts) == int(u.field_value(out, "Charts")) and len(charts) > 1,
        "%d distinct ChartId values = Charts" % len(charts))
u.check(0 < u.field_value(out, "PackingEfficiency") <= 1, "packing efficiency in (0, 1]")

# The Atlas texture space is the UV texture space of the atlas.
by_atlas = ShellGenerator(Input=sphere)
by_atlas.TextureSpace = "Atlas (a multi-chart texture atlas of any mesh)"
by_atlas.Height = 0.05
by_uv = ShellGenerator(Input=atlas)
by_uv.TextureSpace = "UV (the mesh's texture coordinates)"
by_uv.Height = 0.05
a = servermanager.Fetch(TetStretch(Input=by_atlas))
b = servermanager.Fetch(TetStretch(Input=by_uv))
la, lb = u.field_value(a, "GlobalL2Stretch"), u.field_value(b, "GlobalL2Stretch")
u.check(a.GetNumberOfCells() == 3 * n, "3F tets")
u.check(abs(la - lb) <= 1e-12 * la, "atlas texture space L2n %.6f equals uv on the atlas %.6f" % (la, lb))
u.check(u.field_value(a, "InvertedTetCount") == 0, "no inverted tets")
print("texture atlas: %d charts, 2D L2 %.4f, shell L2n %.4f" % (len(charts), l2, la))
