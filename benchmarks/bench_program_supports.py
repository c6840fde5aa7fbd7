"""Support order of the example sites' programs (issue 15 defect 1), run as
``python benchmarks/bench_program_supports.py [--sites garden,room,house,house-greedy]``.

Each example is planned for the default robot and its program checked: every brick and lintel
comes after everything it rests on (:func:`tests.kbts.support_order.support_violations`).
``garden``, ``room``, ``house``: the default site options (the stop search included); the house's
searched plan takes ~30 s of CPU. ``house-greedy``: the house from the greedy's stops (no stop
search: ``optimise_seconds`` 0, ~70 % of the default plan's CPU): its layout, lifts, contact-aware
stop orders and program as planned, with the checks the suite made of it until session 14 (it
took 95 s of the suite's wall time): collision checks made, lintels to set, at least 20 stops
(rooms entered through low walls, laid in passes), no violation. The suite checks the room's
default plan (tests/kbts/test_program.py) and random walls with openings. Prints stops, tasks,
lintels, collision checks, violations and the planning CPU [s]; exits 1 when any program lays
something before its support or the greedy house misses a check.
"""
from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from kbts.catalog import Catalog  # noqa: E402
from kbts.pipeline import run_plan  # noqa: E402
from kbts.spec import check_plan, parse_plan  # noqa: E402
from motion.robot import load_robot  # noqa: E402
from tests.kbts.support_order import support_violations  # noqa: E402

# name: (plan file, site options)
SITES = {"garden": ("garden-wall.json", None), "room": ("room.json", None), "house": ("house.json", None),
         "house-greedy": ("house.json", {"optimise_seconds": 0})}
GREEDY_MIN_STOPS = 20  # the greedy house: rooms entered through low walls, laid in passes


def main(argv: list[str]) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--sites", default=",".join(SITES), help="comma-separated: " + ", ".join(SITES))
    args = ap.parse_args(argv)
    catalog, robot = Catalog.from_seed(), load_robot()
    print(f"{'site':<13} {'stops':>5} {'tasks':>6} {'lintels':>7} {'coll.checks':>11} {'violations':>10} "
          f"{'plan CPU s':>10}")
    bad = 0
    for name in args.sites.split(","):
        file, options = SITES[name]
        plan = parse_plan(json.loads((ROOT / "data" / "walls" / file).read_text()))
        check_plan(plan, catalog)
        cpu = time.process_time()
        out = run_plan(plan, catalog, robot=robot, site_options=options)
        cpu = time.process_time() - cpu
        violations = support_violations(out.layout, out.program)
        bad += len(violations)
        print(f"{name:<13} {len(out.site.stations):>5} {len(out.program.tasks):>6} {len(out.layout.lintels):>7} "
              f"{out.site.collision_checks:>11} {len(violations):>10} {cpu:>10.1f}", flush=True)
        for v in violations[:10]:
            print(f"  {v}")
        if len(out.document["program"]) != len(out.program.tasks):
            print(f"  {name}: the document's program has {len(out.document['program'])} tasks, "
                  f"the program {len(out.program.tasks)}")
            bad += 1
        if name == "house-greedy":
            misses = [what for what, ok in (("no collision checks", out.site.collision_checks > 0),
                                            ("no lintels", bool(out.layout.lintels)),
                                            (f"under {GREEDY_MIN_STOPS} stops",
                                             len(out.site.stations) >= GREEDY_MIN_STOPS)) if not ok]
            for what in misses:
                print(f"  {name}: {what}")
            bad += len(misses)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
