"""A finished job's files: the report (JSON), brick placements (CSV), a plan-view plot and the
wall elevations (PNG), and for simulations the per-brick placement errors (CSV). (A simulate
job's renders, ``render_NN.png``, come from :mod:`service.jobs.render`; ``report.json`` lists
them under ``renders``.)

Built from the job's result document only (no recomputation); each is ``(name, media type,
bytes)``.
"""
from __future__ import annotations

import csv
import io
import json
import logging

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
    """Plan view of the placed bricks (site frame, metres), coloured by wall (seen from above
    only the top course shows, so a colour per course was one colour)."""
    import matplotlib
    import numpy as np

    matplotlib.use("Agg")
    from matplotlib.collections import PolyCollection
    from matplotlib.figure import Figure

    n = len(bricks)
    num = lambda key, default: np.array([float(b.get(key, default) or default) for b in bricks])  # noqa: E731
    x, y, yaw = num("x", 0.0), num("y", 0.0), num("yaw", 0.0)
    half_l, half_w = num("length", 0.2) / 2, num("width", 0.1) / 2
    walls = [str(b.get("wall", "")) for b in bricks]
    names = sorted(set(walls))
    c, s = np.cos(yaw), np.sin(yaw)
    corners = np.empty((n, 4, 2))
    for k, (sx, sy) in enumerate(((-1, -1), (1, -1), (1, 1), (-1, 1))):
        dx, dy = sx * half_l, sy * half_w
        corners[:, k, 0] = x + c * dx - s * dy
        corners[:, k, 1] = y + s * dx + c * dy
    fig = Figure(figsize=(7, 6), dpi=100)
    ax = fig.add_subplot(1, 1, 1)
    from matplotlib import colormaps
    from matplotlib.patches import Patch

    palette = colormaps["tab10"] if len(names) <= 10 else colormaps["tab20"]
    colour = {w: palette(i % palette.N) for i, w in enumerate(names)}
    coll = PolyCollection(corners, facecolors=[colour[w] for w in walls], edgecolors="k", linewidths=0.2)
    ax.add_collection(coll)
    ax.autoscale_view()
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.legend(handles=[Patch(facecolor=colour[w], edgecolor="k", label=f"wall {w}") for w in names[:20]],
              loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=7)
    ax.set_title(f"{title}: {n} bricks, plan view")
    buf = io.BytesIO()
    fig.savefig(buf, format="png", bbox_inches="tight")
    return buf.getvalue()


def report(result: dict) -> dict:
    """A short report of the job's output: counts, quantities, heights, warnings, and the
    simulation's figures (the full documents are the job's result)."""
    plan_doc = result.get("plan") or {}
    bricks = _bricks(plan_doc)
    by_kind: dict[str, int] = {}
    by_wall: dict[str, int] = {}
    for b in bricks:
        by_kind[str(b.get("kind"))] = by_kind.get(str(b.get("kind")), 0) + 1
        by_wall[str(b.get("wall"))] = by_wall.get(str(b.get("wall")), 0) + 1
    out = {
        "kind": result.get("kind"),
        "plan_schema": plan_doc.get("schema"),
        "bricks": len(bricks),
        "bricks_by_kind": by_kind,
        "bricks_by_wall": by_wall,
        "lintels": len(plan_doc.get("lintels") or []),
        "quantities": plan_doc.get("quantities"),
        "built_height": plan_doc.get("built_height"),
        "warnings": plan_doc.get("warnings", []),
    }
    sim_doc = result.get("simulation")
    if isinstance(sim_doc, dict):
        out["simulation"] = {k: v for k, v in sim_doc.items() if k not in ("bricks", "trace")}
    if isinstance(result.get("renders"), dict):  # the render_NN.png artifacts, or why there are none
        out["renders"] = result["renders"]
    return out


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
        fig = plot_elevations(layout, path, label=False, dpi=100)  # seq labels cost ~0.5 s a wall
        plt.close(fig)
        return path.read_bytes()


def trajectories_csv(series: dict, max_rows: int = 20_000) -> bytes:
    """The control series as CSV: time [s], then per axis measured and reference position and
    following error (SI: m or rad), decimated evenly to at most ``max_rows`` rows."""
    import numpy as np

    t = np.asarray(series["t"])
    step = max(1, int(np.ceil(len(t) / max_rows)))
    names = list(series.get("axes") or [f"axis{i}" for i in range(np.asarray(series["q"]).shape[1])])
    cols = [("t", t)]
    for key in ("q", "q_ref", "e"):
        arr = np.asarray(series[key])
        cols += [(f"{key}_{n}", arr[:, i]) for i, n in enumerate(names)]
    out = io.StringIO()
    w = csv.writer(out, lineterminator="\n")
    w.writerow([c for c, _ in cols])
    data = np.column_stack([v for _, v in cols])[::step]
    for row in data:
        w.writerow([f"{x:.6g}" for x in row])
    return out.getvalue().encode()


def sim_plots(series: dict, title: str) -> list[tuple[str, str, bytes]]:
    """Position/speed per axis, following error, placement-error histogram (``sim.plots``)."""
    try:
        from sim.plots import write_plots
    except ImportError:
        return []
    import tempfile
    from pathlib import Path

    with tempfile.TemporaryDirectory() as tmp:
        return [(p.name, "image/png", p.read_bytes()) for p in write_plots(series, Path(tmp), title=title)]


def site_png(plan, layout, site_plan, robot) -> bytes | None:
    """The site: walls, pallets, stations and routes (``kbts.site_plot``, as ``plan --plot-site``)."""
    try:
        from kbts.site_plot import plot_site
    except ImportError:
        return None
    import tempfile
    from pathlib import Path

    import matplotlib.pyplot as plt

    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "site.png"
        plot_site(plan, layout, site_plan, robot, path)
        plt.close("all")
        return path.read_bytes()


def build(result: dict, layout=None, plots: bool = True, series: dict | None = None,
          trace: dict | None = None, site=None) -> list[tuple[str, str, bytes]]:
    """Every artifact of a result; ``plots=False`` leaves out the PNGs (~0.5 s of CPU a job)."""
    files: list[tuple[str, str, bytes]] = [
        ("report.json", "application/json", json.dumps(report(result), indent=1, sort_keys=True).encode())
    ]
    plan_doc = result.get("plan") or {}
    bricks = _bricks(plan_doc)
    files.append(("bricks.csv", "text/csv", bricks_csv(bricks)))
    if bricks and plots:
        try:
            files.append(("layout.png", "image/png", layout_png(bricks, str(plan_doc.get("name", "layout")))))
        except Exception:  # a plot failure must not fail a computed job
            log.warning("layout plot failed", exc_info=True)
    if layout is not None and plots:
        try:
            png = elevation_png(layout)
            if png:
                files.append(("elevation.png", "image/png", png))
        except Exception:  # a plot failure must not fail a computed job
            log.warning("elevation plot failed", exc_info=True)
    if site is not None and layout is not None and plots:
        try:
            png = site_png(site[0], layout, site[1], site[2])
            if png:
                files.append(("site.png", "image/png", png))
        except Exception:
            log.warning("site plot failed", exc_info=True)
    if bricks:  # the masonry as IFC (a new IFC4 model: the plan row keeps no source file)
        from kbts.export_ifc import layout_ifc

        files.append(("layout.ifc", "application/x-step", layout_ifc(plan_doc, plan=site[0] if site else None).encode()))
    sim_doc = result.get("simulation")
    if isinstance(sim_doc, dict):
        files.append(("placement_errors.csv", "text/csv", placement_errors_csv(sim_doc)))
    if series is not None:
        files.append(("trajectories.csv", "text/csv", trajectories_csv(series)))
        if plots:
            try:
                files += sim_plots(series, str(plan_doc.get("name", "")))
            except Exception:
                log.warning("simulation plots failed", exc_info=True)
    if trace is not None:
        files.append(("trace.json", "application/json", json.dumps(trace, separators=(",", ":")).encode()))
    return files
