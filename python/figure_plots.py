"""The matplotlib half of python/figures.py: the montage (rendered panels in a grid, one column per
method titled with its figures, one labelled colour bar for the stretch row) and the stretch
histograms of all methods in one plot. Dark text on white, sized for a column of a paper; each
figure is saved as PNG and PDF. montage() also returns where it drew its titles and colour bar
(pixels of the PNG, origin top left) so that a test can look for text there."""
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import matplotlib.image as mpimg  # noqa: E402
from matplotlib import cm, colors  # noqa: E402
import numpy as np  # noqa: E402

TEXT = "#111111"
plt.rcParams.update({"font.size": 9, "text.color": TEXT, "axes.labelcolor": TEXT, "xtick.color": TEXT,
                     "ytick.color": TEXT, "axes.edgecolor": "#333333", "figure.facecolor": "white",
                     "savefig.facecolor": "white", "font.family": "DejaVu Sans"})
DPI = 150


def _box(fig, artist):
    """Pixel box [x0, y0, x1, y1] of an artist in the saved PNG (origin top left)."""
    r = fig.canvas.get_renderer()
    e = artist.get_window_extent(renderer=r)
    h = fig.bbox.height
    return [int(e.x0), int(h - e.y1), int(e.x1 + 0.999), int(h - e.y0 + 0.999)]


def _save(fig, stem):
    """Saves fig as stem.png and stem.pdf, prints each, closes fig; returns the files."""
    files = []
    for ext in (".png", ".pdf"):
        fig.savefig(stem + ext, dpi=DPI)
        print("wrote", stem + ext)
        files.append(stem + ext)
    plt.close(fig)
    return files


def _common_crop(images, margin=6):
    """One crop box (rows y0:y1, columns x0:x1) holding every non-white pixel of all images, square
    enough to keep the panels' proportions alike."""
    mask = np.zeros(images[0].shape[:2], dtype=bool)
    for img in images:
        mask |= (img < 0.97).any(axis=2)
    ys, xs = np.nonzero(mask)
    if len(ys) == 0:
        return 0, mask.shape[0], 0, mask.shape[1]
    y0, y1 = max(0, ys.min() - margin), min(mask.shape[0], ys.max() + 1 + margin)
    x0, x1 = max(0, xs.min() - margin), min(mask.shape[1], xs.max() + 1 + margin)
    return int(y0), int(y1), int(x0), int(x1)


def montage(columns, row_names, title, cmap_range, stem):
    """columns: [{"method", "L2n", "offset_over_h", "panels": [png per row]}]; the second row is
    the stretch cut, coloured by cmap_range = (matplotlib colour map, lo, hi)."""
    ncol, nrow = len(columns), len(row_names)
    width = 1.55 * ncol + 1.3  # inches: the panels, the row labels, the colour bar and its labels
    fig = plt.figure(figsize=(width, 1.45 * nrow + 0.55), dpi=DPI)
    grid = fig.add_gridspec(nrow, ncol + 1, width_ratios=[1] * ncol + [0.09], left=0.3 / width,
                            right=1 - 0.68 / width,
                            top=1 - 0.5 / (1.45 * nrow + 0.55), bottom=0.02, wspace=0.03, hspace=0.04)
    layout = {"titles": [], "row_labels": [], "colorbar": None, "files": []}
    images = [[mpimg.imread(png)[:, :, :3] for png in col["panels"]] for col in columns]
    crops = [_common_crop([images[c][r] for c in range(ncol)]) for r in range(nrow)]
    for c, col in enumerate(columns):
        for r, png in enumerate(col["panels"]):
            ax = fig.add_subplot(grid[r, c])
            y0, y1, x0, x1 = crops[r]
            ax.imshow(images[c][r][y0:y1, x0:x1], interpolation="lanczos")
            ax.set_xticks([])
            ax.set_yticks([])
            for s in ax.spines.values():
                s.set_visible(False)
            if r == 0:
                t = ax.set_title("%s\nL2n %.4f, offset/h %.3f" % (col["method"], col["L2n"], col["offset_over_h"]),
                                 fontsize=7.5, pad=3)
                layout["titles"].append({"method": col["method"], "text": t.get_text(), "artist": t})
            if c == 0:
                lab = ax.set_ylabel(row_names[r], fontsize=6.5, labelpad=3)
                layout["row_labels"].append({"text": row_names[r], "artist": lab})
    name, lo, hi = cmap_range
    cax = fig.add_subplot(grid[1 if nrow > 1 else 0, ncol])
    bar = fig.colorbar(cm.ScalarMappable(norm=colors.Normalize(lo, hi), cmap=name), cax=cax, extend="max")
    bar.set_label("normalized L2 stretch (clamped)", fontsize=7)
    bar.ax.tick_params(labelsize=6.5)
    sup = fig.suptitle(title, fontsize=8.5, y=0.995)
    fig.canvas.draw()
    for entry in layout["titles"] + layout["row_labels"]:
        entry["box"] = _box(fig, entry.pop("artist"))
    layout["colorbar"] = {"bar": _box(fig, cax), "label": _box(fig, bar.ax.yaxis.label),
                          "range": [lo, hi]}
    layout["suptitle"] = {"text": sup.get_text(), "box": _box(fig, sup)}
    layout["size"] = [int(fig.bbox.width), int(fig.bbox.height)]
    layout["files"] = _save(fig, stem)
    return layout


def histograms(rows, title, stem):
    """rows: [(method, L2n, values, volume weights)]: volume-weighted densities in one plot, the legend
    below the axes (clear of the curves).
    Returns the files written and the legend's entries with their pixel boxes."""
    ncol = 1 if len(rows) <= 3 else 2
    legend_h = 0.16 * ((len(rows) + ncol - 1) // ncol) + 0.1  # inches below the plot
    height = 2.4 + legend_h
    fig, ax = plt.subplots(figsize=(3.4, height), dpi=DPI)
    fig.subplots_adjust(left=0.16, right=0.97, top=1 - 0.42 / height, bottom=(legend_h + 0.42) / height)
    # The range holding 99.5% of every method's volume (a few slivers would squash the curves); the
    # tail beyond it is counted in the last bin.
    def quantile(values, weights, q):
        order = np.argsort(values)
        c = np.cumsum(np.asarray(weights, dtype=float)[order])
        return float(np.asarray(values)[order][min(len(c) - 1, np.searchsorted(c, q * c[-1]))])
    top = min(3.0, max(quantile(v, w, 0.995) for _, _, v, w in rows if v))
    low = max(0.5, min(quantile(v, w, 0.005) for _, _, v, w in rows if v))  # a tet may lie below 1
    top = max(top, low + 0.05)
    edges = [low + i * (top - low) / 40 for i in range(41)]
    for name, l2n, values, weights in rows:
        ax.hist(np.clip(values, low, top), bins=edges, weights=weights, histtype="step", linewidth=1.2, density=True,
                label="%s (L2n %.4f)" % (name, l2n))
    clipped = any(max(v) > top for _, _, v, _ in rows if v)
    ax.set_xlabel("normalized L2 stretch of a tet" + (" (last bin: > %.2f)" % top if clipped else ""),
                  fontsize=7.5 if clipped else None)
    ax.set_ylabel("share of shell volume (density)")
    ax.set_title(title.replace(", h =", "\nh =", 1), fontsize=8)  # the mesh name on a line of its own
    # Below the axes, clear of the curves whatever their shape.
    legend = fig.legend(*ax.get_legend_handles_labels(), loc="lower center", ncol=ncol, fontsize=6.5,
                        frameon=False, bbox_to_anchor=(0.5, 0.0), columnspacing=1.0, handlelength=1.5)
    fig.canvas.draw()
    entries = [{"text": t.get_text(), "box": _box(fig, t)} for t in legend.get_texts()]
    layout = {"legend": entries, "title": title, "axes": _box(fig, ax)}
    return _save(fig, stem), layout


def layers(panel_png, k, layer_colours, title, note, stem):
    """The multi-layer panel with its title, a note on what the cut is and a legend naming each
    layer by its colour (layer 1 on the base surface, layer k ending at the offset surface)."""
    from matplotlib.patches import Patch
    img = mpimg.imread(panel_png)[:, :, :3]
    y0, y1, x0, x1 = _common_crop([img])
    legend_h = 0.16 * k + 0.1
    height = 2.9 + legend_h
    fig = plt.figure(figsize=(3.4, height), dpi=DPI)
    ax = fig.add_axes([0.03, (legend_h + 0.3) / height, 0.94, 2.2 / height])
    ax.imshow(img[y0:y1, x0:x1], interpolation="lanczos")
    ax.set_axis_off()
    sup = fig.suptitle(title, fontsize=8, y=1 - 0.06 / height, va="top")
    fig.text(0.5, (legend_h + 0.12) / height, note, ha="center", fontsize=6.5)
    names = ["layer %d%s" % (i + 1, " (on the base surface)" if i == 0 else " (ends at the offset surface)"
                             if i == k - 1 else "") for i in range(k)]
    handles = [Patch(facecolor=layer_colours[i % len(layer_colours)], edgecolor="#222222", label=n)
               for i, n in enumerate(names)]
    legend = fig.legend(handles=handles, loc="lower center", ncol=1, fontsize=6.5, frameon=False,
                        bbox_to_anchor=(0.5, 0.0), handlelength=1.2)
    fig.canvas.draw()
    entries = [{"text": t.get_text(), "box": _box(fig, t)} for t in legend.get_texts()]
    layout = {"legend": entries, "title": title, "title_box": _box(fig, sup), "image": _box(fig, ax)}
    return _save(fig, stem), layout
