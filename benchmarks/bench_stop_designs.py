"""Hand-made stop designs through the planner (issue 18): what would given stops give on a wall,
with the planner's own pallets, routes, schedule (and, with ``--sim``, the simulation)?

The station search is replaced by the stops given (``--stop X,Y,YAW_DEG``, repeatable, in visiting
order: X, Y the arm base in the site frame [m], each taken as the nearest candidate station of that
heading, printed with how far it is); the bricks are dealt to them in build order, each to the
nearest stop (by its arm base) that reaches it and is not before the stop of anything it rests on
(a rake: the later stops take the boundary bricks). Lintels are not dealt (a plan with lintels is
refused). Everything after the stops is the planner's (:func:`kbts.site._plan_stops`: pallets by
their rules, routes, collision repair, the schedule). Without ``--stop`` the planner's own stops
(and ``--site-option stops=fastest`` its time rule) are used: the same figures for them.

Printed: the stops, the pallets (rule and note), the schedule's robot time and mean cycle, each
stop's mean estimated cycle and the phases; with ``--sim`` the simulation's bricks/h (cycles /
whole run), cycle mean / p95, bound, accuracy, each stop's mean simulated cycle and the time
between two stops' cycles (drive, localisation, levelling: what a stop costs).

Measured (session 15, this 2-core machine loaded to ~9; garden, 246 bricks):

- planner, ``stops: "fewest"``: 2 stops (S1 yaw pi 90 bricks, S2 yaw 0 156), schedule cycle 14.49 s;
  simulated 256/249 bricks/h, cycle 14.05 s; ``stops: "fastest"``: 4 stops (yaw pi, 0, pi, 0),
  schedule 13.46 s; simulated 271/257 bricks/h, cycle 13.29 / p95 15.01 s, bound 12.47 s; per stop
  13.63 / 13.69 / 13.10 / 12.96 s; a stop with a half turn on the spot costs 33.5-38.8 s between
  cycles, a straight drive 12.4-20.6 s, the first stop (from homing) 58 s;
- ``--stop 0.6,1.001,0 --stop 2.2,1.001,0 --stop 3.8,1.001,0`` (three stops in a line, 0.25 m
  from the wall's margin, the ceiling study's design of benchmarks/bench_run_ceiling.py): dealt
  42 / 96 / 108, pallets across the wall at each arm base's foot, schedule cycle 14.41 s (no
  better than the two stops: transfers 2.75 / 2.61 / 2.59 s as today); at 0.05 m from the margin
  20.41 s (the mounts on the wall side no longer clear the masonry, pallets pushed off); heading
  pi 17.13 s (the pallets behind the vehicle, the drive corridor takes the spots across).
  The ceiling's 10.24 s a cycle assumes each brick its own best stop and pallet point; the
  planner's pallet spots, one deck per stop and the build-order rake are what stand between.

Run: ``PYTHONPATH=$PWD .venv/bin/python benchmarks/bench_stop_designs.py [PLAN] [--stop X,Y,YAW_DEG ...]
[--site-option NAME=VALUE ...] [--sim] [-o sim.json]`` (plan ~10-50 s CPU; ``--sim`` ~4-12 min).
"""
from __future__ import annotations

import argparse
import collections
import json
import math
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))


def _designed(stops):
    """A stand-in for :func:`kbts.site_stops.choose_stops` laying from ``stops`` ((x, y, yaw) of
    the arm base [m, m, rad]): the planner's choice with its stops and sets replaced (module
    docstring)."""
    import kbts.site as site
    from kbts.reach import arm_base_pose
    from kbts.site_stops import StopChoice
    from kbts.station_time import _levels

    real = site.choose_stops

    def choose(ctx, sb):
        ch = real(ctx, sb)
        if len(ctx.layout.lintels):
            raise SystemExit("bench_stop_designs: the plan has lintels; designs deal bricks only")
        poses = ctx.cands.poses
        base = arm_base_pose(ctx.robot.platform, poses)[:, :2]
        seq = []
        for x, y, yaw in stops:
            off = np.abs(np.remainder(poses[:, 2] - yaw + math.pi, 2 * math.pi) - math.pi) > 1e-3
            d = np.hypot(base[:, 0] - x, base[:, 1] - y) + 1e3 * off
            c = int(np.argmin(d))
            seq.append(c)
            print(f"stop at arm base ({x:.3f}, {y:.3f}) yaw {math.degrees(yaw):.0f} deg -> candidate {c} "
                  f"{np.round(poses[c], 3).tolist()} ({d[c]:.3f} m off)")
        sup = _levels(ctx.layout).sup
        n = ctx.n
        to = np.full(n, -1)
        bxy = base[seq]
        for i in range(n):  # the layout's bricks are in build order
            rests = sup.indices[sup.indptr[i]:sup.indptr[i + 1]]
            rests = rests[rests < n]
            lo = max(0, int(to[rests].max())) if len(rests) else 0
            for j in np.argsort(np.hypot(*(ctx.poses[i, :2] - bxy).T), kind="stable"):
                if j >= lo and ctx.reach[seq[j], i]:
                    to[i] = j
                    break
            else:
                raise SystemExit(f"bench_stop_designs: brick {ctx.layout.bricks.id[i]} no stop of the design lays")
        sets = [np.flatnonzero(to == j) for j in range(len(seq))]
        print("bricks dealt", [len(s) for s in sets])
        return StopChoice(seq, sets, {}, ch.search, seq)

    site.choose_stops = choose


def _per_stop(doc) -> None:
    """Each stop's mean simulated cycle and the time between two stops' cycles."""
    by = collections.defaultdict(list)
    for b in doc["bricks"]:
        if b.get("cycle_time_s") is not None:
            by[b["station"]].append(b["cycle_time_s"])
    at = {s["id"]: s for s in doc.get("stations", [])}
    for sid, v in by.items():
        s = at.get(sid, {})
        print(f"  {sid} ({s.get('x', math.nan):.3f}, {s.get('y', math.nan):.3f}, yaw {s.get('yaw', math.nan):.2f}): "
              f"{len(v)} bricks, mean cycle {np.mean(v):.2f} s")
    prev = None
    for b in doc["bricks"]:
        if b.get("time_s") is None:
            continue
        if prev is None:
            print(f"  first stop: {b['time_s'] - b['cycle_time_s']:.1f} s before its first cycle")
        elif b["station"] != prev["station"]:
            print(f"  {prev['station']} -> {b['station']}: {b['time_s'] - prev['time_s'] - b['cycle_time_s']:.1f} s "
                  "between the cycles")
        prev = b


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("plan", nargs="?", default=str(ROOT / "data" / "walls" / "garden-wall.json"))
    ap.add_argument("--stop", action="append", default=[], help="X,Y,YAW_DEG of a stop's arm base (site frame)")
    ap.add_argument("--site-option", action="append", default=[], help="NAME=VALUE (JSON value or a string)")
    ap.add_argument("--sim", action="store_true", help="also simulate the plan")
    ap.add_argument("-o", "--output", type=Path, help="write the simulation document here")
    args = ap.parse_args()

    from kbts.catalog import Catalog
    from kbts.pipeline import run_plan
    from kbts.site_schedule import station_cycles
    from kbts.spec import check_plan, parse_plan
    from motion.robot import load_robot

    opts = {}
    for kv in args.site_option:
        k, _, v = kv.partition("=")
        try:
            opts[k] = json.loads(v)
        except json.JSONDecodeError:
            opts[k] = v
    if args.stop:
        stops = []
        for s in args.stop:
            try:
                x, y, yaw = (float(v) for v in s.split(","))
            except ValueError:
                ap.error(f"--stop {s!r}: give X,Y,YAW_DEG")
            stops.append((x, y, math.radians(yaw)))
        _designed(stops)
    cat = Catalog.from_seed()
    plan = parse_plan(json.loads(Path(args.plan).read_text()))
    check_plan(plan, cat)
    robot = load_robot()
    c0 = time.process_time()
    out = run_plan(plan, cat, robot=robot, site_options=opts or None)
    print(f"planning CPU {time.process_time() - c0:.1f} s")
    sp = out.site
    for s in sp.stations:
        print(f"{s.id} ({s.x:.3f}, {s.y:.3f}, yaw {s.yaw:.3f}): {len(s.bricks)} bricks, pallets {', '.join(s.pallets)}")
    for p in sp.pallets:
        print(f"{p.id} ({p.x:.3f}, {p.y:.3f}, yaw {p.yaw:.3f}) {p.rule}: {(p.note or '')[:100]}")
    sch = sp.schedule
    print(f"schedule: robot time {sch['robot_hours'] * 3600:.1f} s, mean cycle {sch['cycle_s_mean']:.3f} s")
    durations, _, phases = station_cycles(out.plan, sp.layout or out.layout, sp, robot, cat)
    print("  estimated mean cycle per stop", [round(float(np.mean(d)), 2) for d in durations if len(d)])
    print("  phases", {k: round(v, 2) for k, v in phases.items()})
    if sp.search.get("station_time"):
        print("  station_time", json.dumps(sp.search["station_time"])[:600])
    if args.sim:
        from sim.run import SimOptions, run_simulation

        t0 = time.perf_counter()
        doc = run_simulation(out.program, robot, SimOptions()).document
        print(f"simulated in {time.perf_counter() - t0:.0f} s wall")
        print(json.dumps({k: doc[k] for k in ("bricks_per_hour", "bricks_per_hour_overall", "cycle_time_s",
                                             "cycle_bound_s", "placement_error_mm", "arm_positioning_error_mm",
                                             "path_error_mm", "sim_time_s") if k in doc}))
        _per_stop(doc)
        if args.output:
            args.output.write_text(json.dumps(doc))
    return 0


if __name__ == "__main__":
    sys.exit(main())
