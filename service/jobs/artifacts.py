"""A finished job's files: the report (JSON), brick placements (CSV), a plan-view plot and the
wall elevations (PNG), and for simulations the per-brick placement errors (CSV).

Built from the job's result document only (no recomputation); each is ``(name, media type,
bytes)``.
"""
from __future__ import annotations

import csv
import io
import json
import logging
import math

log = logging.getLogger(__name__)

BRICK_COLUMNS = ("id", "wall", "course", "kind", "brick", "length", "x", "y", "z", "yaw", "seq")


def _bricks(plan_doc: dict) -> list[dict]:
    bricks = plan_doc.get("bricks")
    if bricks is None and isinstance(plan_doc.get("layout"), dict):
        bricks = plan_doc["layout"].get("bricks")
    return list(bricks or [])


def bricks_csv(bricks: list[dict]) -> bytes:
    """Brick placements, one row per brick, site frame [m, rad]."""
    out = io.StringIO()
    w = csv.writer(out, lineterminator="\n")
    w.writerow(BRICK_COLUMNS)
    for b in bricks:
        w.writerow([b.get(c, "") for c in BRICK_COLUMNS])
    return out.getvalue().encode()


def layout_png(bricks: list[dict], title: str) -> bytes:
    """Plan view of the placed bricks (site frame, metres), coloured by course."""
    import matplotlib

    matplotlib.use("Agg")
    from matplotlib.figure import Figure
    from matplotlib.patches import Polygon

    fig = Figure(figsize=(7, 6), dpi=100)
    ax = fig.add_subplot(1, 1, 1)
    courses = [int(b.get("course", 0) or 0) for b in bricks] or [0]
    top = max(courses) or 1
    cmap = matplotlib.colormaps["viridis"]
    for b, course in zip(bricks, courses):
        length = float(b.get("length", 0.2) or 0.2)
        width = float(b.get("width", 0.1) or 0.1)
        yaw = float(b.get("yaw", 0.0) or 0.0)
        c, s = math.cos(yaw), math.sin(yaw)
        x, y = float(b.get("x", 0.0)), float(b.get("y", 0.0))
        pts = [(x + c * dx - s * dy, y + s * dx + c * dy)
               for dx, dy in ((-length / 2, -width / 2), (length / 2, -width / 2),
                              (length / 2, width / 2), (-length / 2, width / 2))]
        ax.add_patch(Polygon(pts, closed=True, facecolor=cmap(course / top), edgecolor="k", linewidth=0.2))
    ax.autoscale_view()
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_title(f"{title}: {len(bricks)} bricks (colour: course)")
    buf = io.BytesIO()
    fig.savefig(buf, format="png")
    return buf.getvalue()


def placement_errors_csv(sim_doc: dict) -> bytes:
    out = io.StringIO()
    w = csv.writer(out, lineterminator="\n")
    cols = ("id", "placed", "error_mm", "station")
    w.writerow(cols)
    for b in sim_doc.get("bricks", []) or []:
        w.writerow([b.get(c, "") for c in cols])
    return out.getvalue().encode()


def elevation_png(layout) -> bytes | None:
    """The wall elevations as ``wallbuilder plan --plot`` draws them (``kbts.plot``), if present."""
    try:
        from kbts.plot import plot_elevations
    except ImportError:
        return None
    import tempfile
    from pathlib import Path

    import matplotlib.pyplot as plt

    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "elevation.png"
        fig = plot_elevations(layout, path)
        plt.close(fig)
        return path.read_bytes()


def build(result: dict, layout=None) -> list[tuple[str, str, bytes]]:
    files: list[tuple[str, str, bytes]] = [
        ("report.json", "application/json", json.dumps(result, indent=1, sort_keys=True).encode())
    ]
    plan_doc = result.get("plan") or {}
    bricks = _bricks(plan_doc)
    files.append(("bricks.csv", "text/csv", bricks_csv(bricks)))
    if bricks:
        try:
            files.append(("layout.png", "image/png", layout_png(bricks, str(plan_doc.get("name", "layout")))))
        except Exception:  # a plot failure must not fail a computed job
            log.warning("layout plot failed", exc_info=True)
    if layout is not None:
        try:
            png = elevation_png(layout)
            if png:
                files.append(("elevation.png", "image/png", png))
        except Exception:  # a plot failure must not fail a computed job
            log.warning("elevation plot failed", exc_info=True)
    sim_doc = result.get("simulation")
    if isinstance(sim_doc, dict):
        files.append(("placement_errors.csv", "text/csv", placement_errors_csv(sim_doc)))
    return files
