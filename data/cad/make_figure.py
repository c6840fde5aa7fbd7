#!/usr/bin/env python3
"""Draw docs/cad-dxf-convention.png: the two DXF forms of docs/cad.md, read back by the importer.

    .venv/bin/python data/cad/make_figure.py

Left: the centre-line form (data/cad/angled.dxf): wall centre lines on layer WALLS drawn with
their width, DOOR/WINDOW inserts with their attributes. Right: the face-line form
(data/cad/angled-faces.dxf): the face lines with their gaps and jambs, the wall labels, and
what kbts.importers.dxf derives from them (centre lines, ends, openings).
"""
from __future__ import annotations

import os
from pathlib import Path

os.environ.setdefault("MPLBACKEND", "Agg")

import ezdxf  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from kbts.importers.dxf import read_dxf_file  # noqa: E402

HERE = Path(__file__).resolve().parent
OUT = HERE.parents[1] / "docs" / "cad-dxf-convention.png"
OUT_HOUSE = HERE.parents[1] / "docs" / "cad-house-faces.png"


def _walls_and_openings(ax, plan: dict, colour: str, label: str) -> None:
    for i, w in enumerate(plan["walls"]):
        a, b = np.array(w["start"]), np.array(w["end"])
        u = (b - a) / np.linalg.norm(b - a)
        ax.plot(*zip(a, b), ls="--", color=colour, lw=1.2, label=label if i == 0 else None)
        ax.plot(*a, "o", color=colour, ms=4)
        ax.annotate("", b, b - u * 0.25, arrowprops={"arrowstyle": "->", "color": colour})
        for o in w["openings"]:
            p0, p1 = a + u * o["offset"], a + u * (o["offset"] + o["width"])
            ax.plot(*zip(p0, p1), color="tab:red", lw=4, alpha=0.6, solid_capstyle="butt")
            mid = (p0 + p1) / 2
            ax.text(*(mid + np.array([-u[1], u[0]]) * 0.25), f"{o['id']} {o['kind']}\n"
                    f"w={o['width']:.3f} sill={o['sill']:.2f} head={o['head']:.2f} m",
                    fontsize=6.5, ha="center", va="center", color="tab:red")


def centre_panel(ax) -> None:
    src = HERE / "angled.dxf"
    doc = ezdxf.readfile(src)
    s = 0.001
    for e in doc.modelspace():
        if e.dxftype() == "LWPOLYLINE":
            pts = np.array([p[:2] for p in e.get_points("xy")]) * s
            ax.plot(*pts.T, color="0.75", lw=10, solid_capstyle="butt")
            ax.text(*(pts.mean(axis=0) + [0.25, -0.35]), "LWPOLYLINE on WALLS\nconst_width = thickness\n"
                    "DXF thickness = height\nXDATA id=A1 bond=...", fontsize=6.5, color="0.3")
        elif e.dxftype() == "LINE":
            a, b = np.array(e.dxf.start)[:2] * s, np.array(e.dxf.end)[:2] * s
            ax.plot(*zip(a, b), color="0.85", lw=10, solid_capstyle="butt")
            ax.plot(*zip(a, b), color="0.55", lw=1.5)
            ax.text(*((a + b) / 2 + [0.3, 0.1]), "LINE on WALLS\nXDATA thickness=102.5", fontsize=6.5,
                    color="0.3")
        elif e.dxftype() == "INSERT":
            p = np.array(e.dxf.insert)[:2] * s
            ax.plot(*p, "s", color="tab:green", ms=6)
            att = {a.dxf.tag: a.dxf.text for a in e.attribs}
            ax.text(*(p + [-0.2, 0.3]), f"INSERT {e.dxf.name}\nWIDTH={float(att['WIDTH']):g} "
                    f"SILL={float(att['SILL']):g}\nHEAD={float(att['HEAD']):g} ID={att['ID']}",
                    fontsize=6.5, color="tab:green", ha="right")
    plan, _ = read_dxf_file(src)
    _walls_and_openings(ax, plan, "tab:blue", "imported centre line (start o, end ->)")
    ax.set_title("centre-line form (angled.dxf, $INSUNITS = mm)", fontsize=9)


def faces_panel(ax) -> None:
    src = HERE / "angled-faces.dxf"
    doc = ezdxf.readfile(src)
    s = 0.001
    first = True
    for e in doc.modelspace():
        if e.dxftype() == "LINE":
            a, b = np.array(e.dxf.start)[:2] * s, np.array(e.dxf.end)[:2] * s
            ax.plot(*zip(a, b), color="k", lw=1.2, label="face / jamb LINEs on WALLS" if first else None)
            first = False
        elif e.dxftype() == "TEXT":
            _, p, _ = e.get_placement()
            ax.text(p.x * s, p.y * s, f"TEXT '{e.dxf.text}'", rotation=e.dxf.rotation, fontsize=7,
                    ha="center", va="center", color="tab:purple", rotation_mode="anchor",
                    bbox={"fc": "white", "ec": "tab:purple", "lw": 0.5, "pad": 1.0})
        elif e.dxftype() == "INSERT":
            p = np.array(e.dxf.insert)[:2] * s
            ax.plot(*p, "s", color="tab:green", ms=6)
    plan, _ = read_dxf_file(src)
    _walls_and_openings(ax, plan, "tab:blue", "derived centre line (start o, end ->)")
    ax.text(-0.7, 2.6, "TEXT label in the wall = id;\nits reading direction = start -> end\n"
            "gap in both faces = opening\n(kind/sill/head from the insert)", fontsize=6.5,
            color="tab:purple")
    ax.set_title("face-line form (angled-faces.dxf)", fontsize=9)


def house_figure() -> None:
    """house-faces.dxf (closed outline polylines) and the walls read from it: L corners,
    T-junctions (stems carried to the centre line), a crossing (C1/C3 split by their labels)."""
    src = HERE / "house-faces.dxf"
    doc = ezdxf.readfile(src)
    s = 0.001
    fig, ax = plt.subplots(figsize=(10, 7.5))
    first = True
    for e in doc.modelspace():
        if e.dxftype() == "LWPOLYLINE":
            pts = np.array([p[:2] for p in e.get_points("xy")] + [e.get_points("xy")[0][:2]]) * s
            ax.plot(*pts.T, color="k", lw=0.8, label="closed LWPOLYLINE outlines on WALLS" if first else None)
            first = False
        elif e.dxftype() == "TEXT":
            _, p, _ = e.get_placement()
            ax.text(p.x * s, p.y * s, e.dxf.text, rotation=e.dxf.rotation, fontsize=7, ha="center",
                    va="center", color="tab:purple", rotation_mode="anchor",
                    bbox={"fc": "white", "ec": "tab:purple", "lw": 0.5, "pad": 0.8})
        elif e.dxftype() == "INSERT":
            p = np.array(e.dxf.insert)[:2] * s
            ax.plot(*p, "s", color="tab:green", ms=4)
    plan, warnings = read_dxf_file(src)
    for i, w in enumerate(plan["walls"]):
        a, b = np.array(w["start"]), np.array(w["end"])
        ax.plot(*zip(a, b), ls="--", color="tab:blue", lw=1.0, label="derived centre lines" if i == 0 else None)
        ax.plot(*a, "o", color="tab:blue", ms=3)
        u = (b - a) / np.linalg.norm(b - a)
        for o in w["openings"]:
            p0, p1 = a + u * o["offset"], a + u * (o["offset"] + o["width"])
            ax.plot(*zip(p0, p1), color="tab:red", lw=4, alpha=0.5, solid_capstyle="butt",
                    label="openings (gap in both faces)" if i == 0 and o is w["openings"][0] else None)
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.grid(alpha=0.3)
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.08), ncol=3, fontsize=8)
    ax.set_title(f"house-faces.dxf read back: {len(plan['walls'])} walls, "
                 f"{sum(len(w['openings']) for w in plan['walls'])} openings, {len(warnings)} warnings", fontsize=10)
    fig.tight_layout()
    fig.savefig(OUT_HOUSE, dpi=120)
    print(f"wrote {OUT_HOUSE}")


def main() -> None:
    fig, axes = plt.subplots(1, 2, figsize=(11, 5.2))
    centre_panel(axes[0])
    faces_panel(axes[1])
    for ax in axes:
        ax.set_aspect("equal")
        ax.set_xlabel("x [m]")
        ax.set_ylabel("y [m]")
        ax.grid(alpha=0.3)
        ax.legend(loc="lower right", fontsize=7)
        ax.set_xlim(-0.8, 3.6)
        ax.set_ylim(-0.6, 3.6)
    fig.suptitle("Wallbuilder DXF wall-plan conventions (read back by kbts.importers.dxf)", fontsize=10)
    fig.tight_layout()
    OUT.parent.mkdir(exist_ok=True)
    fig.savefig(OUT, dpi=130)
    print(f"wrote {OUT}")
    house_figure()


if __name__ == "__main__":
    main()
