"""Layout benchmark: the example house (>= 10,000 bricks) laid out, sequenced and written.

Target (issue 2 §8): the 10,000-brick house laid out, sequenced and written in under 1 s on this
machine. Prints bricks per second and the ratio of the best time to that target (< 1 meets it).
Run: ``.venv/bin/python benchmarks/bench_layout.py`` (or ``make bench``).
"""
from __future__ import annotations

import json
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from kbts.catalog import Catalog  # noqa: E402
from kbts.layout_io import write_layout  # noqa: E402
from kbts.pipeline import run_plan  # noqa: E402
from kbts.spec import check_plan, parse_plan  # noqa: E402

TARGET_S = 1.0  # [s] for the 10,000-brick house
REPEATS = 7


def main() -> int:
    catalog = Catalog.from_seed()
    plan = parse_plan(json.loads((ROOT / "data" / "walls" / "house.json").read_text()))
    check_plan(plan, catalog)
    times, stages = [], []
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "house-layout.json"
        run_plan(plan, catalog)  # warm-up (imports, caches)
        for _ in range(REPEATS):
            t0 = time.perf_counter()
            result = run_plan(plan, catalog)  # layout, supports, sequence, JSON document
            t1 = time.perf_counter()
            write_layout(result.document, out)
            t2 = time.perf_counter()
            times.append(t2 - t0)
            stages.append((t1 - t0, t2 - t1))
        size = out.stat().st_size
    n = len(result.layout.bricks)
    best = min(times)
    i = times.index(best)
    print(f"house.json: {n} bricks, {len(result.layout.lintels)} lintels, {len(plan.walls)} walls")
    print(f"laid out + sequenced + document: {stages[i][0] * 1e3:.0f} ms; written ({size / 1e6:.1f} MB): "
          f"{stages[i][1] * 1e3:.0f} ms")
    print(f"best {best * 1e3:.0f} ms, median {sorted(times)[len(times) // 2] * 1e3:.0f} ms over {REPEATS} runs")
    print(f"bricks per second: {n / best:,.0f}")
    print(f"ratio to target ({TARGET_S:.1f} s for the >= 10,000-brick house): {best / TARGET_S:.2f}  (< 1 meets it)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
