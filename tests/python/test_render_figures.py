"""Under Xvfb (scripts/with-xvfb): python/figures.py on a generated icosphere, with nothing but what the
project makes itself (the tile is the built-in tile-weave), writes the montage (PNG, PDF), the histograms
(PNG, PDF), the multi-layer picture and every panel, and their content is what the figures claim:
  - a checkerboard panel is two-coloured (orange and blue squares, both well represented) with sharp
    edges (few pixels of an in-between colour);
  - the montage's colour bar has dark tick labels beside it and a dark label; every method's column
    title is drawn in dark text; the histogram legend names every method with its L2n;
  - the mapped-tile panels exist and show the tile's colour;
  - the multi-layer close-up is filled by its layers, each in its colour."""
import json
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from paraview.vtk.vtkIOImage import vtkPNGReader  # noqa: E402
from paraview.vtk.util import numpy_support as ns  # noqa: E402
import numpy as np  # noqa: E402
import shellmaps_test_util as u  # noqa: E402

scratch = u.scratch("figures")
mesh = os.path.join(scratch, "ball.off")
out = os.path.join(scratch, "out")
subprocess.run([os.environ["SHELLMAP_EXE"], "make-mesh", "icosphere", "-o", mesh], check=True)
methods = ["normal", "poisson"]
# The poisson shell on disk (as `shellmap demo` writes it): figures.py --shells reads it, not regenerates it.
shells = os.path.join(scratch, "shells")
os.makedirs(shells, exist_ok=True)
on_disk = os.path.join(shells, "ball_poisson.vtu")
subprocess.run([os.environ["SHELLMAP_EXE"], "generate", mesh, "--method", "poisson", "-o", on_disk], check=True,
               stdout=subprocess.DEVNULL)
run = subprocess.run([os.environ["SHELLMAPS_PVPYTHON"], os.path.join(os.environ["SHELLMAPS_SOURCE_DIR"], "python", "figures.py"),
                      mesh, "--out", out, "--methods", ",".join(methods), "--size", "320x280", "--layers", "2",
                      "--shells", shells,
                      "--plugin", os.environ["SHELLMAPS_PLUGIN"], "--shellmap", os.environ["SHELLMAP_EXE"]],
                     stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, timeout=600)
print(run.stdout)
u.check(run.returncode == 0, "figures.py exits 0")


def pixels(path):
    """The PNG as an h x w x 3 uint8 array, first row at the top."""
    r = vtkPNGReader()
    r.SetFileName(path)
    r.Update()
    img = r.GetOutput()
    w, h, _ = img.GetDimensions()
    a = ns.vtk_to_numpy(img.GetPointData().GetScalars()).reshape(h, w, -1)[::-1, :, :3]
    return a.astype(np.int32)


expected = ["ball.%s.%s.png" % (m, kind) for m in methods for kind in ("checkerboard", "stretch_cut", "tiled")]
expected += ["ball.montage.png", "ball.montage.pdf", "ball.stretch_histograms.png", "ball.stretch_histograms.pdf",
             "ball.layers.png", "ball.layers.pdf"]
for name in expected:
    path = os.path.join(out, name)
    u.check(os.path.exists(path) and os.path.getsize(path) > 0 and ("wrote " + path) in run.stdout,
            name + " written and reported")

# Two colours, sharp: classify covered pixels by hue (orange: r >> b, blue: b >> r).
for m in methods:
    a = pixels(os.path.join(out, "ball.%s.checkerboard.png" % m))
    covered = a[(a < 235).any(axis=2)]
    r, b = covered[:, 0], covered[:, 2]
    orange, blue = (r > 1.5 * b + 10).mean(), (b > 1.5 * r + 10).mean()
    between = 1.0 - orange - blue
    u.check(len(covered) > 0.1 * a.shape[0] * a.shape[1], "%s checkerboard covers the panel" % m)
    u.check(orange > 0.25 and blue > 0.25, "%s checkerboard is two-coloured (orange %.2f, blue %.2f)" % (m, orange, blue))
    u.check(between < 0.08, "%s checkerboard edges are sharp (%.3f in-between pixels)" % (m, between))
    t = pixels(os.path.join(out, "ball.%s.tiled.png" % m))
    tile = ((t[:, :, 0] > t[:, :, 2] + 60) & (t[:, :, 0] > 120)).mean()
    u.check(tile > 0.03, "%s mapped tile is drawn (%.2f of the panel in its colour)" % (m, tile))


def dark(a, box, level=90):
    x0, y0, x1, y1 = box
    region = a[max(0, y0):y1, max(0, x0):x1]
    return int(((region < level).all(axis=2)).sum())


montage = pixels(os.path.join(out, "ball.montage.png"))
layout = json.load(open(os.path.join(out, "ball.montage.json")))
u.check(list(montage.shape[:2]) == layout["size"][::-1], "montage layout matches the PNG size")
u.check([t["method"] for t in layout["titles"]] == methods, "one column title per method, in order")
for t in layout["titles"]:
    u.check(t["method"] in t["text"] and "L2n" in t["text"] and "offset/h" in t["text"], "title says " + t["text"].replace("\n", " "))
    u.check(dark(montage, t["box"]) > 30, "title of %s is dark text on white" % t["method"])
bar = layout["colorbar"]["bar"]
beside = [bar[2] + 1, bar[1] - 6, bar[2] + 45, bar[3] + 6]  # where the tick labels are
u.check(dark(montage, beside) > 40, "dark tick labels beside the colour bar (%d dark pixels)" % dark(montage, beside))
u.check(dark(montage, layout["colorbar"]["label"]) > 20, "the colour bar's label is dark text")
hist = pixels(os.path.join(out, "ball.stretch_histograms.png"))
legend = json.load(open(os.path.join(out, "ball.stretch_histograms.json")))["legend"]
for m in methods:
    entries = [e for e in legend if e["text"].startswith(m + " (L2n ")]
    u.check(len(entries) == 1 and dark(hist, entries[0]["box"]) > 20, "histogram legend names %s with its L2n" % m)
hist_layout = json.load(open(os.path.join(out, "ball.stretch_histograms.json")))
axes = hist_layout["axes"]
u.check(all(e["box"][1] >= axes[3] for e in hist_layout["legend"]), "the histogram legend lies below the plot, clear of the curves")

# The multi-layer picture: titled, and its legend names each layer (the first on the base surface).
layers_png = pixels(os.path.join(out, "ball.layers.png"))
layers = json.load(open(os.path.join(out, "ball.layers.json")))
u.check([e["text"].split(" (")[0] for e in layers["legend"]] == ["layer 1", "layer 2"], "the layers legend names each layer")
u.check("base surface" in layers["legend"][0]["text"] and "offset surface" in layers["legend"][-1]["text"],
        "the layers legend says which layer is on the base and which ends at the offset surface")
for e in layers["legend"]:
    u.check(dark(layers_png, e["box"]) > 15, "%s is dark text" % e["text"])
u.check(dark(layers_png, layers["title_box"]) > 30 and "2-layer" in layers["title"], "the layers picture is titled")
# The close-up is framed on the stack of layers: each layer's colour covers a real share of the panel, and
# together they fill most of it (a frame pulled away by a far piece of the cut leaves a layer cut off).
sys.path.insert(0, os.path.join(os.environ["SHELLMAPS_SOURCE_DIR"], "python"))
from figure_panels import LAYER_COLOURS  # noqa: E402
panel = pixels(os.path.join(out, "ball.layers_panel.png"))
shares = [float((np.abs(panel - np.array(c) * 255).max(axis=2) < 40).mean()) for c in LAYER_COLOURS[:2]]
u.check(min(shares) > 0.2 and sum(shares) > 0.42,
        "every layer fills the close-up (shares of the panel %s)" % ", ".join("%.2f" % s for s in shares))

# The poisson column measures the shell read from disk: its title's L2n is that file's, recomputed here.
u.check(("the shell on disk, " + on_disk) in run.stdout, "figures.py read the poisson shell from --shells")
from paraview.simple import XMLUnstructuredGridReader  # noqa: E402
from paraview import servermanager  # noqa: E402
u.load_plugin(globals())  # defines TetStretch here
stretch = TetStretch(Input=XMLUnstructuredGridReader(FileName=on_disk))  # noqa: F821
l2n = u.field_value(servermanager.Fetch(stretch), "GlobalL2Stretch")
title = [t["text"] for t in layout["titles"] if t["method"] == "poisson"][0]
u.check(("L2n %.4f" % l2n) in title, "the poisson title (%s) carries the L2n of the file (%.4f)" % (title.replace("\n", " "), l2n))
