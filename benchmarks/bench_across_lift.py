"""What a pallet across the wall would cost the courses above the mortar pass (issue 18's 300/h).

The garden's stop with a pallet across the wall (rule pallet-across-wall) lays its low courses
from it and its top courses from a pallet on the vehicle's side: their transfers from the pallet
across to the mortar pass (0.75 m) would cross the wall built above it. With the free motions
kept above the masonry (:mod:`motion.blend_clear`: the lift rises first to above everything the
motion passes over, holds, descends last: the "via point above the wall"), such a transfer is
clear whatever the wall's height the lift reaches. Here every brick that stop picks from the
vehicle's side is built again, chained as the simulation runs it, with its pick moved to the
pallet across (the last slot picked there: its lowest layer reached), and the two compared:
cycle [s], its time-optimal bound [s] (:func:`motion.cycle_bound.cycle_bound`), the lift's
held-height motions, and the exact check of the moved cycles (held brick, open jaws).

Run: ``PYTHONPATH=$PWD .venv/bin/python benchmarks/bench_across_lift.py`` (~30 s). Prints, no
assertions.

Measured (session 12, this 2-core machine loaded): S2's 68 bricks picked from the vehicle's side
(courses 9-12): today cycle mean 15.32 s (p95 17.72), bound 14.54 s (ratio 1.054); moved to the
pallet across 14.79 s (p95 17.53), bound 13.42 s (ratio 1.102), 155 held-height motions, 0
contacts: -0.54 s a cycle (bound -1.12 s: the lift's rise to rest over the wall and its late
descent are not time-optimal, ~0.6 s of the gain). Over the run that is 68 x 0.54 = 37 s of
3619 s: 245 -> ~248 bricks/h, not 300 (300/h is 12.0 s a brick of run; the cycles' own bound
is 13.48 s a brick today).

Session 13 (the lift phase-synchronised to the swing, :mod:`motion.blend_phase`; "held-height
motions" counts every free motion kept above the masonry, phased or held): on the session's
main (before) across 14.32 s (p95 15.87), bound 13.46 s, ratio 1.064, -1.00 s a cycle; after
14.22 s (p95 15.78), bound 13.40 s, ratio 1.061, -1.10 s a cycle, 0 contacts
(``benchmarks/bench_clearing_motions.py``: the transfers over the wall 2.83 -> 2.67 s, plain
2.45 s).

Session 14 (rule free-motion-rises-over-masonry: S2's pallet across serves 135 of its 156
bricks, the 20 left on the vehicle's side are the top course and part of course 11, their rise
estimated to cost more than the pallet saves): today 16.17 s (p95 17.67), bound 15.37 s; moved
across 14.48 s (p95 15.36), bound 13.67 s, 0 contacts: -1.69 s a cycle (the planner's
rest-to-rest estimate is pessimistic for them).

Session 15 (the clearing estimate times the lift as motion.blend_phase moves it): S2's pallet
across serves 155 of its 156 bricks, none left to move. The last section prints the rise of the
free legs to the pallet across as estimated (motion.cycle_estimate.clearing_time, what the rule
and the schedule weigh) and as built (motion.blend_clear.clear_segment), both rest to rest:
13 transfers rise, estimated 0.042 s against 0.108 s built (mean |diff| 0.068 s, worst -0.32 s);
session 13's estimate on the same picks: 28 transfers, 0.232 s against 0.050 s (|diff| 0.182 s,
worst +0.37 s). The one brick left on the vehicle's side (course 1): -0.46 s a cycle across.
"""
from __future__ import annotations

import json
import sys
import time
from dataclasses import replace
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from kbts.catalog import Catalog  # noqa: E402
from kbts.layout import layout_plan  # noqa: E402
from kbts.program import ParameterSets  # noqa: E402
from kbts.site import plan_site_work  # noqa: E402
from kbts.spec import check_plan, parse_plan  # noqa: E402
from kbts.station_work import brick_index, work_of  # noqa: E402
import kbts.transfer_clearance as tc  # noqa: E402
import motion.blend_clear as bc  # noqa: E402
from motion.cycle_bound import cycle_bound  # noqa: E402
from motion.robot import load_robot  # noqa: E402


def main() -> None:
    cat, robot = Catalog.from_seed(), load_robot()
    plan = parse_plan(json.loads((ROOT / "data/walls/garden-wall.json").read_text()))
    check_plan(plan, cat)
    layout = layout_plan(plan, cat)
    t0 = time.time()
    sp = plan_site_work(plan, layout, cat, robot)
    across = {p.id for p in sp.pallets if p.rule == tc.RULE_ACROSS}
    if not across:
        print("no pallet across the wall in this plan")
        return
    picks = {p.brick_index: p for p in sp.picks}
    index = brick_index(layout)
    params_of = ParameterSets(cat, plan, layout)
    boxes = tc.brick_boxes(plan, layout)
    b = layout.bricks
    laid = np.zeros(len(b), bool)
    held_count = {"n": 0}
    import motion.cycle_blend as cb  # noqa: PLC0415

    orig = cb.clear_segment

    def counting(*a, **k):  # the free motions kept above the masonry (phased or held)
        tr = orig(*a, **k)
        held_count["n"] += tr.kind == bc.HELD_KIND
        return tr

    cb.clear_segment = counting
    rows = []
    for st in sp.stations:
        idx = [index[bid] for bid in st.bricks]
        work = work_of(sp, st, robot, layout, picks, params_of, index)
        order = [int(i) for i in work.order.bricks]
        base_laid = laid.copy()
        laid[order] = True
        mine = [t for t, i in enumerate(order) if picks[i].pallet in across]
        if not mine or not idx:
            continue
        last_across = picks[order[mine[-1]]]
        moved = {i: (replace(picks[i], pallet=last_across.pallet, pick_pose=last_across.pick_pose)
                     if picks[i].pallet not in across else picks[i]) for i in order}
        for label, pk in (("today", picks), ("across", {**picks, **moved})):
            cyc_of = tc._Cycler(robot, plan, layout, pk, params_of, cat)
            for t, i in enumerate(order):
                if picks[i].pallet in across:
                    continue
                built = base_laid.copy()
                built[order[:t]] = True
                held_count["n"] = 0
                got = cyc_of.cycle(st, work, order, t, built, boxes)
                if got is None:
                    rows.append((st.id, label, i, np.nan, np.nan, 0, None))
                    continue
                cyc, base, clearance = got
                size = (float(b.along[i]), float(b.across[i]), float(b.height[i]))
                hit = tc.free_motion_hit(robot.arm, base, cyc, size, boxes, built, clearance)
                bound = cycle_bound(robot.arm, cyc, cyc_of._params(work, i))
                rows.append((st.id, label, i, cyc.duration, bound, held_count["n"], hit))
    cb.clear_segment = orig
    print(f"garden: plan {time.time() - t0:.1f} s; bricks of the stop(s) with a pallet across picked from the "
          "vehicle's side, today and moved to the pallet across")
    for label in ("today", "across"):
        r = [x for x in rows if x[1] == label]
        d = np.array([x[3] for x in r], float)
        bd = np.array([x[4] for x in r], float)
        ok = np.isfinite(d)
        hits = sum(1 for x in r if x[6] is not None)
        held = sum(x[5] for x in r)
        print(f"  {label:7s} {ok.sum():3d}/{len(r)} built  cycle mean {np.nanmean(d):6.2f} s  p95 "
              f"{np.nanpercentile(d, 95):6.2f} s  bound mean {np.nanmean(bd):6.2f} s  ratio "
              f"{np.nanmean(d) / np.nanmean(bd):5.3f}  held-height motions {held:3d}  contacts {hits}")
    a = {x[2]: x for x in rows if x[1] == "today"}
    m = {x[2]: x for x in rows if x[1] == "across"}
    both = [i for i in a if np.isfinite(a[i][3]) and i in m and np.isfinite(m[i][3])]
    if both:
        dd = np.array([m[i][3] - a[i][3] for i in both])
        db = np.array([m[i][4] - a[i][4] for i in both])
        print(f"  moved - today over {len(both)} bricks: cycle {dd.mean():+.2f} s (min {dd.min():+.2f}, max "
              f"{dd.max():+.2f}), bound {db.mean():+.2f} s")
    rise_vs_built(robot, plan, layout, sp, cat, params_of, index, boxes, across)


def rise_vs_built(robot, plan, layout, sp, cat, params_of, index, boxes, across) -> None:
    """The clearing estimate (:func:`motion.cycle_estimate.clearing_time`, what rule
    free-motion-rises-over-masonry and the schedule weigh) against the built clearing motion
    (:func:`motion.blend_clear.clear_segment`, what the simulation runs), both from rest to rest,
    over the free legs of every brick picked across that rise over the masonry laid before it."""
    from kbts.reach import arm_base_pose  # noqa: PLC0415
    from motion.blend import State, segment  # noqa: PLC0415
    from motion.cycle_estimate import clearing_time  # noqa: PLC0415
    from motion.pickplace import _choose_batch, _mortar_poses, tool_target  # noqa: PLC0415

    arm, b = robot.arm, layout.bricks
    picks = {p.brick_index: p for p in sp.picks}
    laid = np.zeros(len(b), bool)
    rows = []
    for st in sp.stations:
        work = work_of(sp, st, robot, layout, picks, params_of, index)
        order = [int(i) for i in work.order.bricks]
        base = arm_base_pose(robot.platform, np.array([[st.x, st.y, st.yaw]], float))[0]
        cb_, sb_ = np.cos(base[3]), np.sin(base[3])
        cyc_of = tc._Cycler(robot, plan, layout, picks, params_of, cat)

        def in_arm(pose, offset):
            x, y, z, yaw = tool_target(pose, offset)
            dx, dy = x - base[0], y - base[1]
            return arm.brick_tool_pose(cb_ * dx + sb_ * dy, -sb_ * dx + cb_ * dy, z - base[2], yaw - base[3])

        prev_q = None
        for t, i in enumerate(order):
            params = cyc_of._params(work, i)
            band = params.band
            pick, _, _ = _choose_batch(arm, in_arm(picks[i].pick_pose, params.pick_offset)[None], params, (band,))
            place, _, _ = _choose_batch(arm, in_arm((b.x[i], b.y[i], b.z[i], b.yaw[i]), params.place_offset)[None],
                                        params, (band,), ref=pick)
            pick[:, 2, 3] += band
            place[:, 2, 3] += band
            qp, ql = arm.inverse(pick[0]), arm.inverse(place[0])
            if picks[i].pallet in across:
                built = laid.copy()
                built[order[:t]] = True
                m = cyc_of.masonry(base, built, boxes, i)
                A, B = _mortar_poses(arm, params)
                sv, sa, sj = params.transfer_scales
                v, a, j = arm.v_max * sv, arm.a_max * sa, arm.j_max * sj
                for name, qa, qb in (("return", prev_q, qp), ("transfer", qp, arm.inverse(A))):
                    if qa is None:
                        continue
                    plain_e, clear_e = clearing_time(arm, qa, qb, m, params.transfer_scales)
                    S, E = State.rest(qa), State.rest(qb)
                    plain = segment(S, E, v, a, j, dt=0.001).duration
                    try:
                        built_t = bc.clear_segment(arm, S, E, v, a, j, dt=0.001, masonry=m).duration
                    except Exception:  # noqa: BLE001 (not buildable: left out)
                        continue
                    if clear_e - plain_e > 1e-3 or built_t - plain > 1e-3:
                        rows.append((name, clear_e - plain_e, built_t - plain))
            prev_q = ql
        laid[order] = True
    print("the rise over the masonry of the free legs to the pallet across, estimated and built (rest to rest) [s]")
    for name in ("return", "transfer", "all"):
        r = np.array([x[1:] for x in rows if name in ("all", x[0])], float)
        if len(r):
            d = r[:, 0] - r[:, 1]
            print(f"  {name:9s} {len(r):3d} legs  estimated {r[:, 0].mean():.3f}  built {r[:, 1].mean():.3f}  "
                  f"mean |diff| {np.abs(d).mean():.3f}  diff min {d.min():+.3f} max {d.max():+.3f}")


if __name__ == "__main__":
    main()
