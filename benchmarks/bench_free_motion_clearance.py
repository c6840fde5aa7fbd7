"""The exact check of every cycle's free motions against the masonry laid before it (issue 18's
safety fix, :mod:`motion.blend_clear`, :func:`kbts.transfer_clearance.check_transfers` with
``scope="all"``), planned as before (the blends weighing the band tops alone) and as now (given
the masonry), for the examples named on the command line (default: the garden wall and the room).

Prints per example: cycles checked, cycles touching (held brick or open jaws, the rule's 10 mm
clearance) by station and phase, and the sum of the cycles' durations, before and after.

Run: ``PYTHONPATH=$PWD .venv/bin/python benchmarks/bench_free_motion_clearance.py [walls...]``
(garden ~40 s, room ~5 min on this 2-core machine). No assertions.
"""
from __future__ import annotations

import collections
import json
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

import kbts.transfer_clearance as tc  # noqa: E402
from kbts.catalog import Catalog  # noqa: E402
from kbts.layout import layout_plan  # noqa: E402
from kbts.site import plan_site_work  # noqa: E402
from kbts.spec import check_plan, parse_plan  # noqa: E402
from motion.robot import load_robot  # noqa: E402


def main(paths: list[str]) -> None:
    cat, robot = Catalog.from_seed(), load_robot()
    durations: list[float] = []
    hit = tc.free_motion_hit

    def timed(arm, base, cyc, *a, **k):
        durations.append(cyc.duration)
        return hit(arm, base, cyc, *a, **k)

    tc.free_motion_hit = timed
    for path in paths or ["data/walls/garden-wall.json", "data/walls/room.json"]:
        plan = parse_plan(json.loads((ROOT / path).read_text()))
        check_plan(plan, cat)
        layout = layout_plan(plan, cat)
        sp = plan_site_work(plan, layout, cat, robot)
        for label in ("before (band tops alone)", "after (the masonry)"):
            keep = tc._Cycler.masonry
            if label.startswith("before"):
                tc._Cycler.masonry = lambda self, *a: None
            durations.clear()
            t0 = time.time()
            try:
                cols, n, total = tc.check_transfers(plan, layout, sp, robot, cat, max_cycles=None, scope="all")
            finally:
                tc._Cycler.masonry = keep
            by = collections.Counter(f"{c.station}/{c.phase}" for c in cols)
            print(f"{path}: {label}: {n}/{total} cycles checked, {len(cols)} touching, cycles sum "
                  f"{sum(durations):.1f} s ({time.time() - t0:.0f} s)")
            if by:
                print("   ", ", ".join(f"{k} {v}" for k, v in sorted(by.items())))
    tc.free_motion_hit = hit


if __name__ == "__main__":
    main(sys.argv[1:])
