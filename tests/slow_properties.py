"""How many examples a slow property test draws: a smaller case in the suite, the full count in
``benchmarks/bench_properties.py``.

A property whose examples each lay or plan a wall takes a minute or more at its full count on
the CI machine (2 shared cores); the suite's guideline is ~10 min for everything. Such a test
says both counts in its own settings, ``@settings(max_examples=examples(suite=5, full=20), ...)``:
the suite draws ``suite`` examples, the benchmark (``WALLBUILDER_FULL_PROPERTIES=1``) the ``full``
count the test was written with. The strategies, the derandomised draws and the other settings
of tests/conftest.py's profile are the same in both, so the benchmark runs exactly the test as
it was before it was cut. Tests that use it are listed in :data:`SLOW_PROPERTIES`.
"""
from __future__ import annotations

import os

ENV = "WALLBUILDER_FULL_PROPERTIES"

# the property tests whose suite count is cut (pytest node ids); benchmarks/bench_properties.py
# runs them at their full count
SLOW_PROPERTIES = (
    "tests/kbts/test_header_reveals.py::test_header_bond_walls_with_openings_obey_the_rules",
    "tests/kbts/test_bond_bands.py::test_one_and_a_half_brick_walls_obey_the_rules",
    "tests/kbts/test_bond_bands.py::test_corners_of_the_bond_obey_the_rules",
    "tests/kbts/test_bond_bands.py::test_t_junctions_of_the_bond_obey_the_rules",
    "tests/kbts/test_program.py::test_every_task_comes_after_its_supports_on_random_walls",
    "tests/kbts/test_any_length.py::test_any_length_is_laid",
    "tests/kbts/test_robustness.py::test_layout_of_valid_plans_raises_only_wallbuilder_errors",
    "tests/kbts/test_trade_cuts.py::test_no_piece_under_the_minimum_cut_and_laps_met_or_warned",
    "tests/motion/test_blend_clear.py::"
    "test_blended_cycles_over_masonry_keep_limits_continuity_and_the_straight_retract",
)


def full_counts() -> bool:
    """Whether the full counts are asked for (``WALLBUILDER_FULL_PROPERTIES=1``)."""
    return os.environ.get(ENV, "") not in ("", "0")


def examples(suite: int, full: int) -> int:
    """``max_examples`` of a slow property: ``suite`` in the suite, ``full`` for the benchmark."""
    if not 0 < suite <= full:
        raise ValueError(f"suite count {suite} must be in 1..{full}")
    return full if full_counts() else suite
