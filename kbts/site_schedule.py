"""The day's work (issue 17 §4): robot hours of a site plan and the days it takes on the
site's work calendar.

Robot time [s] = the brick cycles + per stop its drive and set-up (:func:`stop_times`: the
route's steers, rolls and turns on the spot, localising twice, the fine-positioning correction and
levelling, timed from the robot description as the simulation runs them, :mod:`motion.stop_time`;
until session 16 a flat 60 s a stop and the route at ``v_max``, against 5-39 s simulated).

The brick cycles are timed as the program runs them (:func:`station_cycles`): every brick from
its pallet slot to its place, in the program's laying order (:mod:`kbts.station_work`,
:mod:`kbts.program_order`), in the arm base frame of its stop
at the nominal levelling stroke, with the cycle parameters its technology rules give
(:class:`kbts.program.ParameterSets`) and the mortar applicator on the mount the program
clamps it to (:func:`kbts.station_work.station_mount`); the arm's joints carry over from one brick
to the next and from one stop to the next (it does not park to drive), starting from its home
pose. Blended cycles (the rules' ``trajectory_transfer: blend``) are timed as
:func:`motion.cycle_estimate.blended_cycle_times` does, with the blend calibrated on
``CALIBRATION_BRICKS`` cycles per parameter set spread over the whole plan (and apart for the
stops whose mortar pass runs against its mount's yaw, rule ``mortar-pass-either-way``; built and
measured: about a second for the whole plan, not per stop), as the executor chains them
(:mod:`sim.execute.phases.brick`): every cycle at a stop after the first begins with the previous
brick's place retract blended into its return, the calibration builds such chained cycles, and
the stop's last brick (and one before a lintel, :func:`kbts.program.lintel_positions`) retracts
on its own, from rest to rest. A free leg that must keep above the masonry laid before its
brick (the bricks before it in the laying order, the lintels set after their last support, as
the simulation gives them: :class:`_LaidMasonry`) over a wall higher than both its ends takes
the clearing motion's extra time (:func:`motion.cycle_estimate.clearing_extras`). Without a catalogue (no rules) the cycles
are timed with :class:`motion.pickplace.CycleParams`' defaults, stopping at every phase end,
and the summary says so (``cycle_parameters``).

Days: work days = robot hours / ``hours_per_day``; the masonry lift-per-day rule
(``lift_per_day`` [m]: fresh mortar carries only so many courses a day) needs at least
ceil(tallest wall / lift_per_day) days; and no brick loads fresh mortar of a lower lift: a brick
of lift k + 1 is laid on a later work day than the lift-k items it rests on (its support cone,
bonded junctions included; rule ``masonry-lift``, :mod:`kbts.station_lifts`), so it waits for the
next work day where they were laid today (:func:`_timeline`: the robot's time laid out stop by
stop and brick by brick on the work days in the program's laying order, the rest of a day waited
out where the cone's mortar is fresh). The stops keep the lifts site-wide or wall by wall
(:func:`kbts.station_lifts.plan_by_lifts`), so such waits come where a lift ends. The build takes
the largest. Each stop gets the day its work starts on (1-based, work days), each lift the day
it starts on; calendar days count the days off of ``days_per_week``. The summary says what sets
the pace (the lift rule when it makes the build longer than the robot's hours alone).
"""
from __future__ import annotations

import math
from dataclasses import replace

import numpy as np

from kbts.reach import arm_base_pose

CALIBRATION_BRICKS = 3  # blended cycles built per parameter set to calibrate the blend


def stop_times(site_plan, robot) -> list:
    """Per station of ``site_plan`` its :class:`motion.stop_time.StopTime` (the drive along its
    route and the set-up with the program's sweeps a localisation, :data:`kbts.program.LOCALIZE_TIME`)."""
    from kbts.program import LOCALIZE_TIME
    from motion.stop_time import stop_times as times

    sweeps = max(1, int(round(LOCALIZE_TIME * robot.sensors.laser.scan_rate)))
    return times(robot, site_plan.stations, site_plan.routes, sweeps)


def _tool_poses(arm, base: np.ndarray, poses: np.ndarray) -> np.ndarray:
    """(N, 4, 4) vertical-gripper tool poses in the arm base frame (base (N, 4), poses (N, 4))."""
    dx, dy = poses[:, 0] - base[:, 0], poses[:, 1] - base[:, 1]
    c, s = np.cos(base[:, 3]), np.sin(base[:, 3])
    lx, ly = c * dx + s * dy, -s * dx + c * dy
    return arm.brick_tool_pose_batch(np.c_[lx, ly, poses[:, 2] - base[:, 2], poses[:, 3] - base[:, 3]])


def station_cycles(plan, layout, site_plan, robot, catalog=None,
                   orders: list | None = None) -> tuple[list[np.ndarray], list[np.ndarray], dict]:
    """The brick cycles of ``site_plan`` as the program runs them (module docstring), each
    station's mount and laying order as the site planner handed them on
    (``site_plan.station_work``, :mod:`kbts.station_work`; worked out here when missing):
    (per station the (n,) cycle durations [s] in laying order, per station (n,) bool timed
    (reachable), {phase: mean [s]} over the timed cycles). ``orders`` (a list) gets each
    station's brick indices in that laying order."""
    from motion.cycle_estimate import (add_extras, apply_ratios, band_top_joints, blend_ratios, calibration_rows,
                                       chained_case, clearing_extras, stop_params)
    from motion.pickplace import CycleParams, cycle_times, tool_target

    b = layout.bricks
    arm, platform = robot.arm, robot.platform
    picks = {p.brick_index: p for p in site_plan.picks}
    index = {str(bid): i for i, bid in enumerate(b.id)}
    if catalog is not None:
        from kbts.program import ParameterSets, lintel_positions
        from kbts.station_work import work_of

        params_of = ParameterSets(catalog, plan, layout)
    q = None if arm.home is None else np.asarray(arm.home, float)
    # runs of consecutive bricks with one parameter set at one stop: (station k, rows, params, ct,
    # pick_T, place_T, start_q)
    runs: list[tuple] = []
    for k, st in enumerate(site_plan.stations):
        idx = [index[bid] for bid in st.bricks]
        if not idx:
            continue
        base = arm_base_pose(platform, np.array([[st.x, st.y, st.yaw]]))
        pk_of = [picks[i] for i in idx]
        lintel_at = None
        if catalog is not None:
            work = work_of(site_plan, st, robot, layout, picks, params_of, index)
            mount, so = work.mount, work.order
            idx, pk_of = list(so.bricks), list(so.picks)
            sets = [params_of(i) for i in idx]
            keys = [ps.key for ps in sets]
            if st.lintels:
                lintels = {lt.id: lt for lt in layout.lintels}
                lintel_at = lintel_positions([str(b.id[i]) for i in idx], [lintels[lid] for lid in st.lintels], b.id)
        else:
            mount, sets, keys = None, [None] * len(idx), [""] * len(idx)
        if orders is not None:
            orders.extend([np.zeros(0, np.int64)] * (k - len(orders)))
            orders.append(np.asarray(idx, np.int64))
        start = 0
        for n in range(1, len(idx) + 1):
            if n < len(idx) and keys[n] == keys[start]:
                continue
            rows = idx[start:n]
            params = CycleParams() if sets[start] is None else sets[start].cycle
            if mount is not None:
                params = replace(params, mortar_station=tuple(mount.station))
            timed = stop_params(params) if params.transfer_method == "blend" else params
            pick = np.array([tool_target(p.pick_pose, params.pick_offset) for p in pk_of[start:n]], float)
            place = np.array([tool_target((b.x[i], b.y[i], b.z[i], b.yaw[i]), params.place_offset) for i in rows],
                             float)
            bb = np.repeat(base, len(rows), axis=0)
            pick_T, place_T = _tool_poses(arm, bb, pick), _tool_poses(arm, bb, place)
            ct = cycle_times(arm, pick_T, place_T, timed, start_q=q, chain=True)
            # the bricks whose retract runs on its own: before a lintel (the stop's last: below)
            alone = np.zeros(len(rows), bool)
            for at in (lintel_at or {}):
                if start < at <= n and at < len(idx):
                    alone[at - 1 - start] = True
            # calibrated apart: a pass run against its mount's yaw (rule mortar-pass-either-way)
            # enters and leaves the swings the other way, and its shorter swings save another share
            group = keys[start] + ("|against" if getattr(mount, "pass_reversed", False) else "")
            runs.append((k, group, params, ct, pick_T, place_T, q, alone, rows, base[0]))
            good = np.flatnonzero(ct.ok)
            if good.size:
                q = band_top_joints(arm, place_T[good[-1]], params, pick_T[good[-1]])
            start = n
        last = next((r for r in reversed(runs) if r[0] == k and r[3].ok.any()), None)
        if last is not None:  # the stop's last brick retracts before the vehicle moves
            last[7][np.flatnonzero(last[3].ok)[-1]] = True
    # the blend, calibrated per parameter set on cycles spread over the plan, built as the executor
    # chains them (each after the first at a stop begins with the previous brick's retract)
    ratios: dict[str, dict] = {}
    for key in dict.fromkeys(r[1] for r in runs if r[2].transfer_method == "blend"):
        rows = [(r, i, p) for r in runs if r[1] == key
                for good in [np.flatnonzero(r[3].ok)] for i, p in zip(good, np.r_[-1, good[:-1]])]
        cases = []
        for j in calibration_rows(len(rows), [p >= 0 for _, _, p in rows], CALIBRATION_BRICKS):
            r, i, p = rows[j]
            _, _, params, ct, pick_T, place_T, q0 = r[:7]
            stop = {name: v[i] for name, v in ct.phases.items()}
            if p >= 0:
                stop["place_retract"] = ct.phases["place_retract"][p]  # the previous brick's, run here
                cases.append(chained_case(arm, pick_T[i], place_T[i], pick_T[p], place_T[p], stop, params))
            else:
                cases.append((pick_T[i], place_T[i], q0 if i == 0 else band_top_joints(arm, place_T[i - 1], params,
                                                                                         pick_T[i - 1]), stop, params))
        ratios[key] = blend_ratios(arm, cases) if cases else {}
    per_station: list[list[np.ndarray]] = [[] for _ in site_plan.stations]
    ok_station: list[list[np.ndarray]] = [[] for _ in site_plan.stations]
    phases: dict[str, list] = {}
    laid = _LaidMasonry(layout, [i for r in runs for i in r[8]])
    for k, key, params, ct, pick_T, place_T, q0, alone, rows, base in runs:
        if key in ratios:
            ct = apply_ratios(ct, ratios[key], alone)
            # the free legs that keep above the masonry laid before them take longer (issue 18)
            ct = add_extras(ct, clearing_extras(arm, pick_T, place_T, params, laid.of(rows, base, arm.tool_reach), q0), ratios[key])
        per_station[k].append(ct.duration)
        ok_station[k].append(ct.ok)
        for name, v in ct.phases.items():
            phases.setdefault(name, []).extend(v[ct.ok].tolist())
    cat = lambda xs, dt: np.concatenate(xs) if xs else np.zeros(0, dt)  # noqa: E731
    return ([cat(x, float) for x in per_station], [cat(x, bool) for x in ok_station],
            {name: float(np.mean(v)) for name, v in phases.items() if v})


class _LaidMasonry:
    """The masonry each brick's cycle keeps its free motions above, as the simulation gives it
    (:func:`sim.execute.phases.brick.laid_masonry`): the bricks laid before it in ``order`` (the
    program's laying order over all stops) and the lintels set after their last support."""

    def __init__(self, layout, order: list[int]) -> None:
        b = layout.bricks
        n = len(b)
        self.pos = np.full(n, np.iinfo(np.int64).max, np.int64)
        self.pos[np.asarray(order, np.int64)] = np.arange(len(order))
        C = [np.c_[b.x, b.y, b.z]]
        H = [0.5 * np.c_[b.along, b.across, b.height]]
        Y = [np.asarray(b.yaw, float)]
        at = [self.pos.astype(float)]
        for lt in layout.lintels:  # set right after its last support (never, where one is not laid)
            sup = np.asarray(list(lt.supports), np.int64)
            C.append(np.array([[lt.x, lt.y, lt.z]]))
            H.append(0.5 * np.array([[lt.length, lt.width, lt.height]]))
            Y.append(np.array([lt.yaw]))
            at.append(np.array([float(self.pos[sup].max()) + 0.5 if len(sup) else np.inf]))
        self.C, self.H, self.Y, self.at = np.concatenate(C), np.concatenate(H), np.concatenate(Y), np.concatenate(at)
        self.size = np.c_[b.along, b.across, b.height]

    def of(self, rows: list[int], base: np.ndarray, tool_reach: float = math.inf):
        """row j of ``rows`` -> the :class:`motion.blend_clear.Masonry` laid before brick
        ``rows[j]`` in the arm base frame at ``base`` (x, y, z, yaw); None before the first.
        Only the boxes the tool can be over are kept: the tool's points lie within
        ``tool_reach`` [m] of the base axis (:attr:`motion.arm.Arm.tool_reach`), and
        :meth:`motion.blend_clear.Masonry.floor` weighs a box only where its centre lies within
        the held box's and its own half-diagonals (and the clearance) of the points' bounding box:
        the same floors, from a few hundred boxes where the site has thousands (the house)."""
        from motion.blend_clear import HELD_CLEARANCE

        c, s_ = math.cos(base[3]), math.sin(base[3])
        d = self.C - np.asarray(base[:3], float)
        C = np.c_[c * d[:, 0] + s_ * d[:, 1], -s_ * d[:, 0] + c * d[:, 1], d[:, 2]]
        Y = self.Y - base[3]
        held = self.size[np.asarray(rows, np.int64)] if len(rows) else np.zeros((1, 3))
        margin = (float(np.hypot(0.5 * held[:, 0], 0.5 * held[:, 1]).max()) + 2.0 * HELD_CLEARANCE
                  + float(np.hypot(self.H[:, 0], self.H[:, 1]).max(initial=0.0)))
        near = np.flatnonzero(np.abs(C[:, :2]).max(axis=1) <= tool_reach + margin)
        return _RunMasonry(C[near], self.H[near], Y[near], self.at[near], self.pos[np.asarray(rows, np.int64)],
                           self.size[np.asarray(rows, np.int64)] if len(rows) else np.zeros((0, 3)))


class _RunMasonry:
    """:meth:`_LaidMasonry.of`'s answer: called with row j, the
    :class:`motion.blend_clear.Masonry` laid before the run's brick j (None before the first);
    :meth:`floors` gives the floors of many legs of the run's bricks at once (what
    :func:`motion.cycle_estimate.clearing_extras` asks for, the same floors as each brick's
    Masonry gives)."""

    def __init__(self, C, H, Y, at, pos, size) -> None:
        self.C, self.H, self.Y, self.at, self.pos, self.size = C, H, Y, at, pos, size

    def __call__(self, j: int):
        from motion.blend_clear import HELD_CLEARANCE, Masonry

        keep = self.at < self.pos[j]
        if not keep.any():
            return None
        return Masonry(self.C[keep], self.H[keep], self.Y[keep], tuple(float(v) for v in self.size[j]), HELD_CLEARANCE)

    def any_laid(self, j: int) -> bool:
        """Whether anything is laid before the run's brick j (its Masonry is not None)."""
        return bool((self.at < self.pos[j]).any())

    def floors(self, js, P, yaw, floor_below: float, above=None):
        """(L, S) :meth:`motion.blend_clear.Masonry.floor` of leg l's points ``P[l]`` (S, 3), yaws
        ``yaw[l]`` over the masonry of the run's brick ``js[l]``
        (:func:`motion.blend_clear.leg_floors`; ``above``: its cull of the legs under no floor
        higher than that)."""
        from motion.blend_clear import HELD_CLEARANCE, leg_floors

        js = np.asarray(js, np.int64)
        return leg_floors(P, yaw, self.C, self.H, self.Y, self.size[js], HELD_CLEARANCE, floor_below,
                          laid=self.at[None, :] < self.pos[js][:, None], above=above)


def _cross_lift_supports(layout) -> list[np.ndarray]:
    """Per item (bricks, then lintels) the items it rests on directly that are of a lower lift
    (rule ``masonry-lift``: the fresh mortar of those it must not load on their own day)."""
    from kbts.station_lifts import item_lifts

    b = layout.bricks
    n = len(b)
    lift = item_lifts(layout)
    out = [np.zeros(0, np.int64)] * (n + len(layout.lintels))
    for i in range(n):
        s_ = np.asarray(b.supports_of(i), np.int64)
        if len(s_):
            out[i] = s_[lift[s_] < lift[i]]
    for li, lt in enumerate(layout.lintels):
        s_ = np.asarray(list(lt.supports), np.int64)
        if len(s_):
            out[n + li] = s_[lift[s_] < lift[n + li]]
    return out


def _timeline(layout, site_plan, durations: list[np.ndarray], before_stop: np.ndarray,
              day_s: float, orders: list[np.ndarray] | None = None,
              item_days: np.ndarray | None = None) -> tuple[float, list[float], dict[int, float]]:
    """(end [s], start [s] of each stop, start [s] of each lift) of the robot's work laid out on
    work days of ``day_s`` [s]: each stop's ``before_stop`` [s] (drive, overhead), then its
    brick cycles (``durations``, in the laying order ``orders``: per stop the brick indices; by
    default the stop's bricks lift by lift, as :mod:`kbts.program_order` lays them).

    The lift rule on the support cone (:mod:`kbts.station_lifts`): a brick (or lintel) waits for
    the next work day while an item of a lower lift it rests on was laid today, bonded
    junctions included (a junction brick rests on the other wall's courses). A lintel is set
    right after its last support. A stop whose first brick must wait starts the next work day
    (the drive and levelling in the morning). ``item_days`` ((n + L,) int, optional) gets each
    item's work day (0-based; -1: not laid)."""
    b = layout.bricks
    n = len(b)
    lift = np.ones(len(b), np.int64) if b.lift is None else np.asarray(b.lift, np.int64)
    index = {str(bid): i for i, bid in enumerate(b.id)}
    cross = _cross_lift_supports(layout)
    lint_on: dict[int, list[int]] = {}
    for li, lt in enumerate(layout.lintels):
        for s_ in set(int(x) for x in lt.supports):
            lint_on.setdefault(s_, []).append(li)
    lint_left = np.array([len(set(int(x) for x in lt.supports)) for lt in layout.lintels], np.int64)
    day = np.full(n + len(layout.lintels), -1, np.int64)  # 0-based work day each item is laid on

    def earliest(i: int) -> float:
        c = cross[i]
        return float((day[c].max() + 1) * day_s) if len(c) else 0.0

    def day_of(t: float) -> int:
        return int(math.floor(t / day_s + 1e-9))

    t = 0.0
    starts: list[float] = []
    lift_start: dict[int, float] = {}
    for k, st in enumerate(site_plan.stations):
        if orders is not None:
            idx = np.asarray(orders[k], np.int64)
        else:
            idx = np.asarray([index[str(bid)] for bid in st.bricks], np.int64)
            idx = idx[np.argsort(lift[idx], kind="stable")]
        d = np.asarray(durations[k], float)
        if len(d) != len(idx):  # (durations not per brick: spread evenly)
            d = np.full(len(idx), float(d.sum()) / max(len(idx), 1))
        if len(idx):
            t = max(t, earliest(int(idx[0])))  # the stop begins on the day its first brick may be laid
        starts.append(t)
        t += float(before_stop[k])
        for j, i in enumerate(idx.tolist()):
            t = max(t, earliest(i))  # waits for the next work day (the cone's mortar)
            lift_start[int(lift[i])] = min(lift_start.get(int(lift[i]), t), t)
            day[i] = day_of(t)
            t += float(d[j])
            for li in lint_on.get(i, ()):
                lint_left[li] -= 1
                if lint_left[li] == 0:
                    day[n + li] = day_of(max(t, earliest(n + li)))
    if item_days is not None:
        item_days[:] = day
    return t, starts, lift_start


def plan_schedule(plan, layout, site_plan, robot, options, catalog=None) -> dict:
    """Robot hours and days of ``site_plan`` (module docstring); a JSON-ready dict. ``catalog``:
    the materials catalogue whose technology rules time the cycles (None: the defaults)."""
    orders: list = []
    site_plan_cycles, timed, phases = station_cycles(plan, layout, site_plan, robot, catalog, orders=orders)
    orders.extend([np.zeros(0, np.int64)] * (len(site_plan.stations) - len(orders)))
    cycle_s = np.zeros(len(site_plan.stations))
    unreach = 0
    for k, (d, ok) in enumerate(zip(site_plan_cycles, timed)):
        unreach += int((~ok).sum())
        mean = float(np.mean(d[ok])) if ok.any() else 0.0
        cycle_s[k] = float(np.sum(np.where(ok, d, mean)))
    n_bricks = sum(len(d) for d in site_plan_cycles)
    stops = stop_times(site_plan, robot)
    per_stop = np.array([stops[k].total + cycle_s[k] for k in range(len(site_plan.stations))])
    total = float(per_stop.sum())
    day_s = options.hours_per_day * 3600.0
    filled = [np.where(ok, d, float(np.mean(d[ok])) if ok.any() else 0.0) for d, ok in zip(site_plan_cycles, timed)]
    end, starts, lift_start = _timeline(layout, site_plan, filled, per_stop - cycle_s, day_s, orders)
    work_days = max(1, math.ceil(total / day_s - 1e-9))
    tallest = max((w.height for w in plan.walls), default=0.0)
    lift_days = max(1, math.ceil(tallest / options.lift_per_day - 1e-9)) if tallest > 0 else 1
    lift_days = max(lift_days, math.ceil(end / day_s - 1e-9))
    days = max(work_days, lift_days)
    weeks, rest = divmod(days - 1, options.days_per_week)
    calendar = weeks * 7 + rest + 1
    return {"robot_hours": total / 3600.0, "brick_cycle_hours": float(cycle_s.sum()) / 3600.0,
            "cycle_s_mean": float(cycle_s.sum()) / n_bricks if n_bricks else 0.0,
            "cycle_phases_s": {k: round(v, 3) for k, v in phases.items()},
            "cycle_parameters": "technology rules" if catalog is not None else "defaults (no catalogue)",
            "driving_hours": float(sum(st.drive for st in stops)) / 3600.0,
            "stop_overhead_hours": float(sum(st.setup for st in stops)) / 3600.0,
            "stop_s": {st.id: round(stops[k].total, 2) for k, st in enumerate(site_plan.stations)},
            "hours_per_day": options.hours_per_day, "days_per_week": options.days_per_week,
            "lift_per_day_m": options.lift_per_day, "work_days": work_days, "lift_days": lift_days,
            "build_days": days, "calendar_days": calendar,
            "paced_by": "lift rule" if lift_days > work_days else "robot",
            "station_day": {st.id: int(starts[k] // day_s) + 1 for k, st in enumerate(site_plan.stations)},
            "lift_day": {str(v): int(t0 // day_s) + 1 for v, t0 in sorted(lift_start.items())},
            **({"cycles_not_timed": unreach} if unreach else {})}
