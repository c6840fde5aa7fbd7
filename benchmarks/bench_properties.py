"""The slow property tests at their full example counts, run as
``python benchmarks/bench_properties.py [-k SUBSTRING]``.

The suite draws a smaller number of examples of each property in
:data:`tests.slow_properties.SLOW_PROPERTIES` (a room-sized case of the same strategies; the
suite's guideline is ~10 min on the 2-core CI machine); here each runs as it was written, with
``WALLBUILDER_FULL_PROPERTIES=1`` (:func:`tests.slow_properties.examples`): the same strategies,
the same derandomised draws of tests/conftest.py's profile, the full ``max_examples``. Prints per
property the outcome, its max_examples (the full count) and the wall time
[s] (one process, this machine's load included); exits 1 when any property fails.
"""
from __future__ import annotations

import argparse
import os
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from tests.slow_properties import ENV, SLOW_PROPERTIES  # noqa: E402


class _Collect:
    """A pytest plugin keeping each test's outcome, call duration and max_examples."""

    def __init__(self) -> None:
        self.rows: dict[str, dict] = {}

    def pytest_collection_modifyitems(self, items) -> None:
        for item in items:
            s = getattr(item.obj, "_hypothesis_internal_use_settings", None)
            self.rows[item.nodeid] = {"outcome": "not run", "seconds": 0.0,
                                      "examples": s.max_examples if s is not None else None}

    def pytest_runtest_logreport(self, report) -> None:
        row = self.rows.setdefault(report.nodeid, {"outcome": "not run", "seconds": 0.0, "examples": None})
        if report.when == "call" or report.failed:
            row["outcome"] = report.outcome
            row["seconds"] += report.duration


def main(argv: list[str]) -> int:
    import pytest

    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("-k", default="", help="only the properties whose id contains this")
    args = ap.parse_args(argv)
    ids = [i for i in SLOW_PROPERTIES if args.k in i]
    os.environ[ENV] = "1"
    os.chdir(ROOT)
    plugin = _Collect()
    t0 = time.perf_counter()
    code = pytest.main(["-q", "-p", "no:cacheprovider", "--no-header", "--timeout", "0", *ids],
                       plugins=[plugin])
    wall = time.perf_counter() - t0
    print(f"\n{'property':<96} {'outcome':>8} {'examples':>8} {'wall s':>7}")
    for nodeid, row in plugin.rows.items():
        print(f"{nodeid:<96} {row['outcome']:>8} {row['examples'] if row['examples'] else '-':>8} "
              f"{row['seconds']:>7.1f}")
    print(f"{len(plugin.rows)} properties at their full counts: {wall:.1f} s wall")
    return 0 if code == 0 else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
