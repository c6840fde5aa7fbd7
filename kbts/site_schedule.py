"""The day's work (issue 17 §4): robot hours of a site plan and the days it takes on the
site's work calendar.

Robot time [s] = the brick cycles (:func:`motion.pickplace.cycle_times` of every brick from its
pallet slot to its place, chained within a stop, in the arm base frame of the stop at the
nominal levelling stroke) + the drives (route length at the platform's ``v_max``) + per stop
``STOP_OVERHEAD`` (localising twice, levelling, fine positioning).

Days: work days = robot hours / ``hours_per_day``; the masonry lift-per-day rule
(``lift_per_day`` [m]: fresh mortar carries only so many courses a day) needs at least
ceil(tallest wall / lift_per_day) days; the build takes the larger. Each stop gets the day
its work starts on (1-based, work days); calendar days count the days off of
``days_per_week``. The lift rule bounds the days from below; the order of the stops is not
changed for it (a stop's courses may rise more than the rule allows in one day when the
robot alone would be faster than the mortar: the summary then says the lift rule sets the
pace).
"""
from __future__ import annotations

import math

import numpy as np

from kbts.reach import arm_base_pose

STOP_OVERHEAD = 60.0  # [s] per stop: localise (2 x 2 s), level (~20 s at 10 mm/s), fine positioning, settle


def _tool_poses(arm, base: np.ndarray, poses: np.ndarray) -> np.ndarray:
    """(N, 4, 4) vertical-gripper tool poses in the arm base frame (base (N, 4), poses (N, 4))."""
    dx, dy = poses[:, 0] - base[:, 0], poses[:, 1] - base[:, 1]
    c, s = np.cos(base[:, 3]), np.sin(base[:, 3])
    lx, ly = c * dx + s * dy, -s * dx + c * dy
    return arm.brick_tool_pose_batch(np.c_[lx, ly, poses[:, 2] - base[:, 2], poses[:, 3] - base[:, 3]])


def plan_schedule(plan, layout, site_plan, robot, options) -> dict:
    """Robot hours and days of ``site_plan`` (module docstring); a JSON-ready dict."""
    from motion.pickplace import CycleParams, cycle_times

    b = layout.bricks
    arm, platform = robot.arm, robot.platform
    picks = {p.brick_index: p for p in site_plan.picks}
    index = {str(bid): i for i, bid in enumerate(b.id)}
    cycle_s = np.zeros(len(site_plan.stations))
    unreach = 0
    params = CycleParams()
    for k, st in enumerate(site_plan.stations):
        idx = np.array([index[bid] for bid in st.bricks], int)
        if len(idx) == 0:
            continue
        base = np.repeat(arm_base_pose(platform, np.array([[st.x, st.y, st.yaw]])), len(idx), axis=0)
        pick = np.array([picks[i].pick_pose for i in idx], float)
        place = np.c_[b.x[idx], b.y[idx], b.z[idx], b.yaw[idx]].astype(float)
        ct = cycle_times(arm, _tool_poses(arm, base, pick), _tool_poses(arm, base, place), params, chain=True)
        ok = ct.ok
        unreach += int((~ok).sum())
        mean = float(np.mean(ct.duration[ok])) if ok.any() else 0.0
        cycle_s[k] = float(np.sum(np.where(ok, ct.duration, mean)))
    v = float(getattr(platform, "v_max", 0.5))
    drive_s = {r.to_id: r.length / v for r in site_plan.routes}
    per_stop = np.array([drive_s.get(st.id, 0.0) + STOP_OVERHEAD + cycle_s[k]
                         for k, st in enumerate(site_plan.stations)])
    total = float(per_stop.sum())
    day_s = options.hours_per_day * 3600.0
    starts = np.r_[0.0, np.cumsum(per_stop)[:-1]]
    work_days = max(1, math.ceil(total / day_s - 1e-9))
    tallest = max((w.height for w in plan.walls), default=0.0)
    lift_days = max(1, math.ceil(tallest / options.lift_per_day - 1e-9)) if tallest > 0 else 1
    days = max(work_days, lift_days)
    weeks, rest = divmod(days - 1, options.days_per_week)
    calendar = weeks * 7 + rest + 1
    return {"robot_hours": total / 3600.0, "brick_cycle_hours": float(cycle_s.sum()) / 3600.0,
            "driving_hours": float(sum(drive_s.values())) / 3600.0,
            "stop_overhead_hours": len(site_plan.stations) * STOP_OVERHEAD / 3600.0,
            "hours_per_day": options.hours_per_day, "days_per_week": options.days_per_week,
            "lift_per_day_m": options.lift_per_day, "work_days": work_days, "lift_days": lift_days,
            "build_days": days, "calendar_days": calendar,
            "paced_by": "lift rule" if lift_days > work_days else "robot",
            "station_day": {st.id: int(starts[k] // day_s) + 1 for k, st in enumerate(site_plan.stations)},
            **({"cycles_not_timed": unreach} if unreach else {})}
