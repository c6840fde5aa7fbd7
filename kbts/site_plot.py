"""``wallbuilder plan --plot-site site.png``: the site plan drawn with matplotlib.

Walls (footprints), obstacles, the boundary, pallets (labelled with ids, type and brick), stations (the vehicle
footprint, its heading, and the arm's reach: the ring between the smallest and largest radius
the arm reaches bricks at from that stop), routes (straight segments; turns marked), and the
laser reflectors; a scale bar, the site frame marker, a grid and a legend. Labels that would
cover each other move down. Site frame, metres. The walls are drawn finished; a route may cross a wall's
footprint where that wall is not built yet when the vehicle drives there.
"""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from kbts.site import arm_base_pose, wall_footprint


class _Labels:
    """Text labels that move down past the ones already placed instead of covering them."""

    def __init__(self, ax) -> None:
        self.ax, self.boxes = ax, []

    def add(self, x: float, y: float, text: str, fontsize: float = 6, **kw) -> None:
        lines = text.split("\n")
        h = 0.028 * fontsize * len(lines)  # [m] at this figure's scale: a rough text box
        w = 0.016 * fontsize * max(len(s) for s in lines)
        for _ in range(10):
            if not any(abs(x - bx) < (w + bw) / 2 and abs(y - by) < (h + bh) / 2 for bx, by, bw, bh in self.boxes):
                break
            y -= h
        self.boxes.append((x, y, w, h))
        self.ax.annotate(text, (x, y), fontsize=fontsize, ha="center", va="center", **kw)


def _scale_and_frame(ax) -> None:
    """A scale bar (a round number of metres) and the site frame marker (x, y) in the corners."""
    from matplotlib.patches import FancyArrow

    x0, x1 = ax.get_xlim()
    y0, y1 = ax.get_ylim()
    span = x1 - x0
    bar = next(v for v in (0.5, 1, 2, 5, 10, 20, 50, 100, 200) if v >= span / 8)
    bx, by = x0 + 0.04 * span, y0 + 0.025 * (y1 - y0)
    ax.plot([bx, bx + bar], [by, by], color="k", lw=3, solid_capstyle="butt")
    ax.text(bx + bar / 2, by + 0.015 * (y1 - y0), f"{bar:g} m", ha="center", va="bottom", fontsize=7)
    fx, fy, L = x1 - 0.12 * span, y0 + 0.025 * (y1 - y0), 0.05 * span
    ax.add_patch(FancyArrow(fx, fy, L, 0, width=L * 0.04, color="darkred"))
    ax.add_patch(FancyArrow(fx, fy, 0, L, width=L * 0.04, color="darkgreen"))
    ax.text(fx + L * 1.1, fy, "x", fontsize=7, va="center")
    ax.text(fx, fy + L * 1.1, "y (site north)", fontsize=7, ha="center")


def plot_site(plan, layout, site_plan, robot, path: Path | str, dpi: int = 150) -> Path:
    """Draw the site plan to ``path`` (PNG, SVG or PDF by suffix)."""
    import matplotlib

    matplotlib.use("Agg", force=False)
    import matplotlib.pyplot as plt
    from matplotlib.patches import Circle, Polygon as MplPolygon, Wedge

    fig, ax = plt.subplots(figsize=(11, 8.5))
    if plan.site.boundary:
        bnd = np.asarray(plan.site.boundary + [plan.site.boundary[0]])
        ax.plot(bnd[:, 0], bnd[:, 1], color="0.4", lw=1, ls="--", label="site boundary")
    for w in plan.walls:
        ax.add_patch(MplPolygon(wall_footprint(w, 0.0).polygon, closed=True, fc="firebrick", ec="darkred",
                                lw=0.5, alpha=0.9))
        mx, my = (w.start[0] + w.end[0]) / 2, (w.start[1] + w.end[1]) / 2
        ax.annotate(w.id, (mx, my), fontsize=6, color="darkred", ha="center", va="center")
    for o in plan.site.obstacles:
        ax.add_patch(MplPolygon(np.asarray(o.polygon), closed=True, fc="0.6", ec="0.3", lw=0.5))
        ax.annotate(o.id, np.asarray(o.polygon).mean(axis=0), fontsize=6, ha="center")
    seen: dict = {}
    for p in site_plan.pallets:
        key = (round(p.x, 3), round(p.y, 3), round(p.yaw, 3))
        ax.add_patch(MplPolygon(p.footprint(), closed=True, fc="burlywood", ec="saddlebrown", lw=0.6, alpha=0.8))
        seen.setdefault(key, []).append(p)
    labels = _Labels(ax)
    for (x, y, _), ps in seen.items():  # one label per place: the pallets delivered there, type and brick
        ptype = getattr(ps[0].type, "id", None) or str(ps[0].type)
        labels.add(x, y, f"{'/'.join(p.id for p in ps)}\n{ptype}\n{ps[0].brick}", fontsize=5, color="saddlebrown")
    fp_l, fp_w = robot.platform.length, robot.platform.width
    from motion.site_map import box_corners

    r_min = robot.arm.pivot_r + robot.arm.k * robot.arm.joint_limits[2, 0]
    r_max = robot.arm.pivot_r + robot.arm.k * robot.arm.joint_limits[2, 1]
    poses = np.array([[s.x, s.y, s.yaw] for s in site_plan.stations]) if site_plan.stations else np.zeros((0, 3))
    bases = arm_base_pose(robot.platform, poses) if len(poses) else np.zeros((0, 4))
    for s, base in zip(site_plan.stations, bases):
        ax.add_patch(Wedge((base[0], base[1]), r_max, 0, 360, width=r_max - r_min, fc="tab:blue", alpha=0.07,
                           ec="none"))
        ax.add_patch(Circle((base[0], base[1]), r_max, fc="none", ec="tab:blue", lw=0.5, ls=":", alpha=0.6))
        ax.add_patch(MplPolygon(box_corners(s.x, s.y, fp_l, fp_w, s.yaw), closed=True, fc="none",
                                ec="tab:blue", lw=0.8))
        ax.arrow(s.x, s.y, 0.5 * math.cos(s.yaw), 0.5 * math.sin(s.yaw), head_width=0.12, color="tab:blue", lw=0.6)
        # the label behind the vehicle (away from the wall it builds), moved on where it would collide
        labels.add(s.x - 0.3 * math.cos(s.yaw) - 0.25 * math.sin(s.yaw), s.y - 0.3 * math.sin(s.yaw) + 0.25 * math.cos(s.yaw), s.id, fontsize=7, color="navy",
                   weight="bold")
    for r in site_plan.routes:
        for seg in r.segments:
            ax.plot([seg.start[0], seg.end[0]], [seg.start[1], seg.end[1]], color="tab:green", lw=1.0)
        for rot in r.rotations:
            ax.add_patch(Circle(rot.at, 0.1, fc="none", ec="tab:green", lw=0.6))
    if site_plan.start is not None:
        ax.plot(site_plan.start[0], site_plan.start[1], marker="*", color="tab:green", ms=10, label="start")
    refl = np.asarray(plan.site.reflector_points, float).reshape(-1, 3) if plan.site.reflector_points else np.zeros((0, 3))
    if len(refl):
        ax.plot(refl[:, 0], refl[:, 1], "^", color="gold", mec="k", ms=8, label="reflectors")
    ax.plot([], [], color="tab:green", label="routes")
    ax.add_patch(Wedge((0, 0), 0, 0, 360, fc="tab:blue", alpha=0.2, ec="none", label="arm reach of a station"))
    ax.add_patch(MplPolygon(np.zeros((3, 2)), fc="burlywood", ec="saddlebrown", label="pallet (ids, type, brick)"))
    ax.add_patch(MplPolygon(np.zeros((3, 2)), fc="firebrick", ec="darkred", label="wall"))
    ax.plot([], [], color="tab:blue", label=f"stations ({len(site_plan.stations)}; lower bound {site_plan.lower_bound})")
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_title(f"{plan.name or 'site'}: {len(layout.bricks)} bricks, {len(site_plan.pallets)} pallet placements, "
                 f"driving {sum(r.length for r in site_plan.routes):.1f} m")
    ax.legend(loc="upper right", fontsize=7)
    ax.autoscale_view()
    ax.grid(True, color="0.9", lw=0.5)
    ax.set_axisbelow(True)
    _scale_and_frame(ax)
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=dpi, bbox_inches="tight")
    plt.close(fig)
    return path
