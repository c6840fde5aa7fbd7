"""Elevation drawings of a layout (matplotlib): one panel per wall, seen from its left side.

Each brick of the wall's face is drawn as a rectangle coloured by kind and labelled with its
build-order number ``seq``; openings are dashed outlines with their sill and head heights,
lintels hatched grey; the wall's length and top are dimensioned, and every panel has the same
scale (the longest wall's length across). The horizontal
axis is the distance from the wall's start [m] (bricks that reach past a corner show at negative
distances or beyond the length), the vertical axis the height above the site origin [m].
"""
from __future__ import annotations

from pathlib import Path

import numpy as np

KIND_COLOURS = {
    "full": "#c8553d", "half": "#f28f3b", "three_quarter": "#e0a458", "quarter": "#ffd5c2",
    "header": "#8c5e58", "cut": "#588b8b",
}


_GLYPHS: dict = {}


def check_plot_path(path: Path | str) -> None:
    """Raise :class:`kbts.errors.KbtsError` (code ``unsupported_plot_format``) when matplotlib
    cannot write a drawing with ``path``'s suffix; call it before the work the drawing shows."""
    from matplotlib.backend_bases import FigureCanvasBase

    from kbts.errors import KbtsError

    suffix = Path(path).suffix.lower().lstrip(".")
    formats = FigureCanvasBase.get_supported_filetypes()
    if suffix and suffix not in formats:
        raise KbtsError(f"cannot draw to {str(path)!r}: unsupported format {suffix!r} (use png, svg or pdf)",
                        code="unsupported_plot_format")


def _label_paths(xc, yc, numbers, height, max_width):
    """Numbers as filled glyph outlines centred at (xc, yc), ``height`` high in data units
    (shrunk to fit ``max_width``). Drawing thousands of labels as one path collection is two
    orders of magnitude faster than as matplotlib text objects."""
    from matplotlib.path import Path as MPath
    from matplotlib.textpath import TextPath

    if not _GLYPHS:
        for d in "0123456789":
            tp = TextPath((0, 0), d, size=1.0)
            _GLYPHS[d] = (tp.vertices.copy(), tp.codes.copy())
    adv = 0.62  # glyph advance / height of DejaVu Sans digits [-]
    out = []
    for x, y, n, mw in zip(xc, yc, numbers, max_width):
        s = str(int(n))
        h = min(height, mw / (adv * len(s))) if mw > 0 else height
        x0 = x - adv * h * len(s) / 2
        y0 = y - 0.36 * h
        vs = [_GLYPHS[c][0] * h + (x0 + i * adv * h, y0) for i, c in enumerate(s)]
        cs = [_GLYPHS[c][1] for c in s]
        out.append(MPath(np.concatenate(vs), np.concatenate(cs)))
    return out


def plot_elevations(layout, path: Path | str | None = None, walls: list[str] | None = None,
                    label: bool = True, dpi: int = 150):
    """Draw the elevations of ``walls`` (default: all) of ``layout``; save to ``path`` if given.
    Returns the matplotlib figure."""
    import matplotlib

    if path is not None:
        check_plot_path(path)
        matplotlib.use("Agg", force=False)
    import matplotlib.pyplot as plt
    from matplotlib.collections import PatchCollection, PathCollection
    from matplotlib.patches import Patch, Rectangle

    t = layout.bricks
    infos = [w for w in layout.walls if walls is None or w.id in walls]
    if not infos:
        raise ValueError("no walls to plot")
    scale = 1.6  # [in/m]
    span = max(w.s1 - w.s0 for w in infos) + 0.6
    heights = [max(w.built_height, w.height) + 0.4 for w in infos]
    fig, axes = plt.subplots(len(infos), 1, figsize=(max(6.0, span * scale), sum(heights) * scale + 0.8 * len(infos)),
                             squeeze=False, gridspec_kw={"height_ratios": heights})
    kinds = t.kind_name
    for ax, w in zip(axes[:, 0], infos):
        sel = np.flatnonzero(t.wall == w.id)
        if len(sel):
            face = t.o1[sel].max() if not w.reversed else t.o0[sel].min()
            on_face = np.abs((t.o1[sel] if not w.reversed else t.o0[sel]) - face) < 1e-6
            sel = sel[on_face]
        a0 = w.along(t.s0[sel])
        a1 = w.along(t.s1[sel])
        left = np.minimum(a0, a1)
        zb = t.z[sel] - t.height[sel] / 2
        rects = [Rectangle((x, z), wd, h) for x, z, wd, h in zip(left, zb, np.abs(a1 - a0), t.height[sel])]
        cols = [KIND_COLOURS[k] for k in kinds[sel]]
        ax.add_collection(PatchCollection(rects, facecolor=cols, edgecolor="#333333", linewidth=0.2))
        if label and len(sel):
            text_h = 0.45 * float(np.min(t.height[sel]))
            paths = _label_paths(left + np.abs(a1 - a0) / 2, zb + t.height[sel] / 2, t.seq[sel], text_h,
                                 np.abs(a1 - a0) * 0.9)
            ax.add_collection(PathCollection(paths, facecolor="#111111", edgecolor="none", linewidth=0,
                                             transform=ax.transData))
        for oid, off, width, sill, head in w.openings:
            ax.add_patch(Rectangle((off, w.base_z + sill), width, head - sill, fill=False, linestyle="--",
                                   edgecolor="#1f3b73", linewidth=0.8))
            ax.text(off + width / 2, w.base_z + (sill + head) / 2, oid, ha="center", va="center", fontsize=6,
                    color="#1f3b73")
        for lt in layout.lintels:
            if lt.wall != w.id:
                continue
            a = sorted(w.along(np.array([lt.s0, lt.s1])))
            ax.add_patch(Rectangle((a[0], lt.z - lt.height / 2), a[1] - a[0], lt.height, facecolor="#9e9e9e",
                                   edgecolor="#333333", hatch="///", linewidth=0.4))
            ax.text((a[0] + a[1]) / 2, lt.z, f"{lt.seq}", ha="center", va="center", fontsize=4)
        length = w.s1 - w.s0
        for oid, off, width, sill, head in w.openings:  # sill and head heights beside the opening
            ax.text(off + 0.03, w.base_z + sill + 0.02, f"sill {sill:.3f} m", fontsize=5, va="bottom", color="#1f3b73")
            ax.text(off + 0.03, w.base_z + head - 0.02, f"head {head:.3f} m", fontsize=5, va="top", color="#1f3b73")
        top = w.base_z + max(w.built_height, w.height)
        ax.annotate("", (0, w.base_z - 0.06), (length, w.base_z - 0.06),
                    arrowprops={"arrowstyle": "<->", "lw": 0.6, "shrinkA": 0, "shrinkB": 0})
        ax.text(length / 2, w.base_z - 0.08, f"{length:.3f} m", ha="center", va="top", fontsize=6)
        ax.annotate("", (length + 0.12, w.base_z), (length + 0.12, top),
                    arrowprops={"arrowstyle": "<->", "lw": 0.6, "shrinkA": 0, "shrinkB": 0})
        ax.text(length + 0.15, (w.base_z + top) / 2, f"top {top - w.base_z:.3f} m", rotation=90, va="center", fontsize=6)
        # one scale for every wall of the plan: the same horizontal extent in each panel
        ax.set_xlim(-0.3, span + 0.1)
        ax.set_ylim(w.base_z - 0.2, w.base_z + max(w.built_height, w.height) + 0.2)
        ax.set_aspect("equal")
        ax.set_title(f"wall {w.id}: {w.s1 - w.s0:.3f} m long, {w.courses} courses, built height "
                     f"{w.built_height:.3f} m", fontsize=8)
        ax.tick_params(labelsize=6)
        ax.set_xlabel("along the wall [m]", fontsize=6)
        ax.set_ylabel("z [m]", fontsize=6)
    handles = [Patch(facecolor=c, edgecolor="#333333", label=k) for k, c in KIND_COLOURS.items()]
    handles.append(Patch(facecolor="#9e9e9e", hatch="///", label="lintel"))
    fig.legend(handles=handles, loc="upper right", fontsize=6, ncol=len(handles))
    fig.subplots_adjust(left=0.07, right=0.99, bottom=0.03, top=0.97, hspace=0.35)
    if path is not None:
        fig.savefig(path, dpi=dpi)
        plt.close(fig)
    return fig
