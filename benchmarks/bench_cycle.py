"""Brick-cycle benchmark on the garden wall (issue 18): the simulation before and after placing
pallets and the mortar applicator for time and moving the arm while levelling.

before: pallets at the first admissible spot (reach only), the applicator on the description's
default mount at every station, the arm waiting for levelling; after: the KBTS's choices
(``pallet-spot-shortest-transfers``, ``applicator-mount-shortest-transfers``) and the levelling
overlap. Both run the same plan through ``wallbuilder simulate``'s path (plan, program, MuJoCo
with the control core at 1 kHz). Prints bricks per hour (cycles alone / the whole run with
drives, localisation and levelling), cycle mean and p95, the time-optimal bound and the ratio,
the accuracy figures and the phase breakdown.

Run: ``.venv/bin/python benchmarks/bench_cycle.py [--bricks-per-station N | --all] [--floor-tilt RAD]``
(the whole garden, 246 bricks, takes some minutes per configuration on 2 cores).
"""
from __future__ import annotations

import argparse
import json
import sys
import time
from dataclasses import replace
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

import kbts.site as site_mod  # noqa: E402
from kbts.catalog import Catalog  # noqa: E402
from kbts.spec import parse_plan  # noqa: E402
from motion.robot import load_robot  # noqa: E402
from motion.robot_applicator import MortarApplicatorSpec  # noqa: E402
from sim.run import SimOptions, plan_program, run_simulation  # noqa: E402


def _before(robot):
    """The robot as before issue 18 item 2/3: one applicator mount, no levelling overlap."""
    app = robot.mortar_applicator
    one = MortarApplicatorSpec({app.default: app.mounts[app.default]}, app.default)
    return replace(robot, mortar_applicator=one, leveling=replace(robot.leveling, arm_may_move=False))


def run(label: str, plan, catalog, robot, opts: SimOptions, reach_only: bool) -> dict:
    orig = site_mod._place_pallet
    if reach_only:
        site_mod._place_pallet = lambda *a, work=None, robot=None, **kw: orig(*a, **kw)
    try:
        t0 = time.perf_counter()
        out = plan_program(plan, catalog, robot)
        t_plan = time.perf_counter() - t0
    finally:
        site_mod._place_pallet = orig
    t0 = time.perf_counter()
    doc = run_simulation(out.program, robot, opts).document
    t_sim = time.perf_counter() - t0
    ct, b = doc["cycle_time_s"], doc.get("cycle_bound_s") or {}
    print(f"{label}")
    print(f"  bricks placed / planned               {doc['bricks_placed']} / {doc['bricks_planned']}")
    print(f"  bricks per hour (cycles / whole run)  {doc['bricks_per_hour']:.0f} / {doc['bricks_per_hour_overall']:.0f}"
          "   (target >= 300 whole run)")
    print(f"  cycle time mean / p95 [s]             {ct['mean']:.2f} / {ct['p95']:.2f}")
    if b:
        print(f"  time-optimal bound mean, cycle/bound  {b.get('mean', float('nan')):.2f} s, "
              f"{b.get('cycle_ratio', float('nan')):.3f}   (target <= 1.15)")
    print(f"  arm positioning error max [mm]        {doc['arm_positioning_error_mm']['max']:.3f}   (<= 0.2)")
    print(f"  path error max [mm]                   {doc['path_error_mm']['max']:.3f}   (<= 1)")
    print(f"  placement error p95 [mm]              {doc['placement_error_mm']['p95']:.3f}   (<= 2)")
    print(f"  simulated {doc['sim_time_s']:.0f} s; planning {t_plan:.1f} s, simulation {t_sim:.0f} s wall")
    print("  phases [s]: " + ", ".join(f"{k} {v['mean_s']:.2f}" for k, v in doc["cycle_phases"].items()))
    for st in doc["stations"]:
        extra = {k: st[k] for k in ("levelling_s", "arm_premove_s") if k in st}
        print(f"  station {st['id']}: {st.get('bricks', 0)} bricks {json.dumps(extra)}")
    return doc


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--bricks-per-station", type=int, default=12)
    ap.add_argument("--all", action="store_true", help="every brick of the garden wall")
    ap.add_argument("--floor-tilt", type=float, default=SimOptions.floor_tilt, help="[rad] local floor tilt")
    a = ap.parse_args(argv)
    plan = parse_plan(json.loads((ROOT / "data" / "walls" / "garden-wall.json").read_text()))
    catalog, robot = Catalog.from_seed(), load_robot()
    opts = SimOptions(bricks_per_station=None if a.all else a.bricks_per_station, floor_tilt=a.floor_tilt)
    print(f"garden wall, {'all bricks' if a.all else f'{a.bricks_per_station} bricks per station'}, "
          f"floor tilt {a.floor_tilt * 1e3:.0f} mrad")
    run("before: pallets for reach, the default applicator mount, the arm waits for levelling", plan, catalog,
        _before(robot), opts, reach_only=True)
    run("after: pallets and applicator placed for time, the arm moves while levelling", plan, catalog, robot, opts,
        reach_only=False)
    return 0


if __name__ == "__main__":
    sys.exit(main())
