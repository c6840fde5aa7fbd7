"""Support order of the example sites' programs as planned by default (issue 15 defect 1), run as
``python benchmarks/bench_program_supports.py [--sites garden,room,house]``.

Each example is planned for the default robot with the default site options (the stop search
included) and its program checked: every brick and lintel comes after everything it rests on
(:func:`tests.kbts.support_order.support_violations`). The suite checks the room's default plan
and the house from the greedy's stops (tests/kbts/test_program.py); the house's searched plan,
~30 s of CPU, is checked here. Prints stops, tasks, violations and the planning CPU [s]; exits 1
when any program lays something before its support.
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

SITES = {"garden": "garden-wall.json", "room": "room.json", "house": "house.json"}


def main(argv: list[str]) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--sites", default=",".join(SITES), help="comma-separated: " + ", ".join(SITES))
    args = ap.parse_args(argv)
    catalog, robot = Catalog.from_seed(), load_robot()
    print(f"{'site':<8} {'stops':>5} {'tasks':>6} {'lintels':>7} {'violations':>10} {'plan CPU s':>10}")
    bad = 0
    for name in args.sites.split(","):
        plan = parse_plan(json.loads((ROOT / "data" / "walls" / SITES[name]).read_text()))
        check_plan(plan, catalog)
        cpu = time.process_time()
        out = run_plan(plan, catalog, robot=robot)
        cpu = time.process_time() - cpu
        violations = support_violations(out.layout, out.program)
        bad += len(violations)
        print(f"{name:<8} {len(out.site.stations):>5} {len(out.program.tasks):>6} {len(out.layout.lintels):>7} "
              f"{len(violations):>10} {cpu:>10.1f}", flush=True)
        for v in violations[:10]:
            print(f"  {v}")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
