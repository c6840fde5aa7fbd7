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


if __name__ == "__main__":
    main()
