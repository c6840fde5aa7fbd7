"""The site schedule's brick cycles against the simulated ones (issue 18): what the planner
projects (``kbts.site_schedule.station_cycles``: the robot hours, ``cycle_s_mean``, and through
the same estimate the pallet, mount and slot choices) beside what ``wallbuilder simulate`` lays.

Plans the garden wall (or ``--plan``), simulates its first ``--max-bricks`` bricks (default 24,
~15 s; 0: all of them, minutes) or reads a simulation document (``--sim sim.json``, from
``wallbuilder simulate -o``; it must be of the same plan), and prints per stop and overall the
estimated and the simulated mean cycle [s] over the simulated bricks, the mean absolute and the
largest per-brick difference, the phase means side by side, and each stop's time (drive and
set-up: the schedule's ``stop_s``, :mod:`motion.stop_time`, against the simulated time from the
stop before's last cycle to the stop's first; the first stop's includes homing). With ``--max-bricks`` the run's
last brick retracts on its own where the plan's next brick would chain its retract (~0.3 s
more in the simulation): it is left out of the comparison unless it is a stop's last brick.
Run: ``.venv/bin/python benchmarks/bench_schedule_vs_sim.py [--max-bricks N | --sim F]``.
"""
from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from kbts.catalog import Catalog  # noqa: E402
from kbts.site_schedule import station_cycles  # noqa: E402
from kbts.spec import parse_plan  # noqa: E402
from motion.robot import load_robot  # noqa: E402
from sim.run import SimOptions, plan_program, run_simulation  # noqa: E402


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--plan", default=str(ROOT / "data" / "walls" / "garden-wall.json"))
    ap.add_argument("--max-bricks", type=int, default=24)
    ap.add_argument("--sim", help="a simulation document of the same plan (wallbuilder simulate -o)")
    ap.add_argument("--worst", type=int, default=0, help="also list the N bricks estimated worst, with their phases")
    a = ap.parse_args()
    plan = parse_plan(json.loads(Path(a.plan).read_text()))
    catalog, robot = Catalog.from_seed(), load_robot()
    out = plan_program(plan, catalog, robot)
    orders: list = []
    durations, timed, _ = station_cycles(plan, out.layout, out.site, robot, catalog, orders=orders)
    if a.sim:
        doc = json.loads(Path(a.sim).read_text())
        cut = False
    else:
        opts = SimOptions(max_bricks=a.max_bricks or None)
        doc = run_simulation(out.program, robot, opts).document
        cut = bool(a.max_bricks)
    est_of = {}
    for k, st in enumerate(out.site.stations):
        for j, i in enumerate(orders[k] if k < len(orders) else []):
            if timed[k][j]:
                est_of[str(out.layout.bricks.id[i])] = (st.id, float(durations[k][j]), j == len(orders[k]) - 1)
    rows = [b for b in doc["bricks"] if b.get("placed") and b.get("cycle_time_s") and b["id"] in est_of]
    if cut and rows and not est_of[rows[-1]["id"]][2]:
        rows = rows[:-1]
    sch = out.site.schedule
    print(f"plan {Path(a.plan).name}: schedule cycle_s_mean {sch['cycle_s_mean']:.3f} s over all "
          f"{sum(len(st.bricks) for st in out.site.stations)} bricks, robot hours {sch['robot_hours']:.4f}")
    print(f"{'stop':6s} {'bricks':>6s} {'estimate':>9s} {'simulated':>9s} {'diff':>7s} {'|diff|':>7s} {'max':>6s}")
    groups = {}
    for b in rows:
        groups.setdefault(est_of[b["id"]][0], []).append(b)
    for sid, bs in list(groups.items()) + [("all", rows)]:
        e = np.array([est_of[b["id"]][1] for b in bs])
        s = np.array([b["cycle_time_s"] for b in bs])
        if len(bs):
            print(f"{sid:6s} {len(bs):6d} {e.mean():9.3f} {s.mean():9.3f} {e.mean() - s.mean():+7.3f} "
                  f"{np.abs(e - s).mean():7.3f} {np.abs(e - s).max():6.2f}")
    if a.worst:
        worst = sorted(rows, key=lambda b: -abs(est_of[b["id"]][1] - b["cycle_time_s"]))[:a.worst]
        print(f"the {len(worst)} bricks estimated worst (estimate - simulated [s]; simulated free legs [s])")
        for b in worst:
            legs = " ".join(f"{k} {b['phases'][k]['duration_s']:.2f}" for k in ("return", "transfer", "transfer_place")
                            if k in b.get("phases", {}))
            print(f"  {b['id']:14s} {est_of[b['id']][0]:4s} {est_of[b['id']][1] - b['cycle_time_s']:+6.2f}  {legs}")
    print(f"simulated: mean cycle {doc['cycle_time_s']['mean']:.3f} s, {doc['bricks_per_hour']} bricks/h "
          f"(whole run {doc['bricks_per_hour_overall']})")
    print("stop times [s] (drive + set-up): schedule / simulated")
    end = 0.0
    seen = set()
    for b in doc["bricks"]:
        if not b.get("placed") or not b.get("phases") or b["station"] in seen:
            if b.get("placed") and b.get("phases"):
                last = b
            continue
        if seen:
            ph = {k: v["duration_s"] for k, v in last["phases"].items()}
            end = last["time_s"] + ph["release"] + ph.get("place_retract", 0.0)
        ph = {k: v["duration_s"] for k, v in b["phases"].items()}
        start = b["time_s"] - (b["cycle_time_s"] - ph["release"] - ph.get("place_retract", 0.0))
        seen.add(b["station"])
        last = b
        print(f"  {b['station']:6s} {sch.get('stop_s', {}).get(b['station'], float('nan')):7.2f} {start - end:7.2f}")
    phases = sch.get("cycle_phases_s", {})
    sim_ph = {k: np.mean([b["phases"][k]["duration_s"] for b in rows if k in b.get("phases", {})]) for k in phases}
    print("phase means [s] (schedule: all bricks; simulated: the bricks above)")
    for k, v in phases.items():
        print(f"  {k:15s} {v:7.3f} {sim_ph[k]:7.3f}")


if __name__ == "__main__":
    main()
