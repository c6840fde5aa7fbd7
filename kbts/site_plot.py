"""``wallbuilder plan --plot-site site.png``: the site plan drawn with matplotlib.

Walls (footprints), obstacles, the boundary, pallets (with their ids), stations (the vehicle
footprint, its heading, and the arm's reach: the ring between the smallest and largest radius
the arm reaches bricks at from that stop), routes (straight segments; turns marked), and the
laser reflectors. Site frame, metres. The walls are drawn finished; a route may cross a wall's
footprint where that wall is not built yet when the vehicle drives there.
"""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from kbts.site import arm_base_pose, wall_footprint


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
    seen = set()
    for p in site_plan.pallets:
        key = (round(p.x, 3), round(p.y, 3), round(p.yaw, 3))
        ax.add_patch(MplPolygon(p.footprint(), closed=True, fc="burlywood", ec="saddlebrown", lw=0.6, alpha=0.8))
        if key not in seen:
            ax.annotate(p.id, (p.x, p.y), fontsize=5, ha="center", va="center")
            seen.add(key)
    fp_l, fp_w = robot.platform.length, robot.platform.width
    from motion.site_map import box_corners

    r_min = robot.arm.pivot_r + robot.arm.k * robot.arm.joint_limits[2, 0]
    r_max = robot.arm.pivot_r + robot.arm.k * robot.arm.joint_limits[2, 1]
    poses = np.array([[s.x, s.y, s.yaw] for s in site_plan.stations]) if site_plan.stations else np.zeros((0, 3))
    bases = arm_base_pose(robot.platform, poses) if len(poses) else np.zeros((0, 4))
    for s, base in zip(site_plan.stations, bases):
        ax.add_patch(Wedge((base[0], base[1]), r_max, 0, 360, width=r_max - r_min, fc="tab:blue", alpha=0.04,
                           ec="none"))
        ax.add_patch(MplPolygon(box_corners(s.x, s.y, fp_l, fp_w, s.yaw), closed=True, fc="none",
                                ec="tab:blue", lw=0.8))
        ax.arrow(s.x, s.y, 0.5 * math.cos(s.yaw), 0.5 * math.sin(s.yaw), head_width=0.12, color="tab:blue", lw=0.6)
        ax.annotate(s.id, (s.x, s.y), fontsize=6, color="navy", ha="center", va="bottom")
    for r in site_plan.routes:
        for seg in r.segments:
            ax.plot([seg.start[0], seg.end[0]], [seg.start[1], seg.end[1]], color="tab:green", lw=1.0)
        for rot in r.rotations:
            ax.add_patch(Circle(rot.at, 0.1, fc="none", ec="tab:green", lw=0.6))
    if site_plan.start is not None:
        ax.plot(site_plan.start[0], site_plan.start[1], marker="*", color="tab:green", ms=10, label="start")
    refl = np.asarray(plan.site.reflectors, float).reshape(-1, 3) if plan.site.reflectors else np.zeros((0, 3))
    if len(refl):
        ax.plot(refl[:, 0], refl[:, 1], "^", color="gold", mec="k", ms=8, label="reflectors")
    ax.plot([], [], color="tab:green", label="routes")
    ax.plot([], [], color="tab:blue", label=f"stations ({len(site_plan.stations)}; lower bound {site_plan.lower_bound})")
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_title(f"{plan.name or 'site'}: {len(layout.bricks)} bricks, {len(site_plan.pallets)} pallet placements, "
                 f"driving {sum(r.length for r in site_plan.routes):.1f} m")
    ax.legend(loc="upper right", fontsize=7)
    ax.autoscale_view()
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=dpi, bbox_inches="tight")
    plt.close(fig)
    return path
