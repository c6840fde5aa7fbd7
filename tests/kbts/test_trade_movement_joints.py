"""Issue 15: movement joints laid through every course at the rule's spacing, clear of openings
and lintels, with whole units or standard bats each side."""
from __future__ import annotations

import math
import sys
from pathlib import Path

import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent))
from test_layout_invariants import check_no_overlap, lay  # noqa: E402
from trade_plans import plan_doc  # noqa: E402


@pytest.mark.parametrize("brick,thickness,length,width,rule", [
    ("uk-215x102.5x65", 102.5, 13000, 0.016, "movement-joints-clay"),
    ("uk-215x102.5x65", 102.5, 26000, 0.016, "movement-joints-clay"),
    ("block-440x215x100", 100, 7000, 0.010, "movement-joints-block")])
def test_movement_joints_are_laid_through_every_course_with_whole_units_each_side(brick, thickness, length, width, rule):
    # before: only a warning with where the joints belong ("not laid: the layout bonds through")
    doc = plan_doc([{"id": "W", "start": [0, 0], "end": [length, 0], "height": 900,
                 "openings": [{"id": "O", "offset": length / 2 - 700, "width": 900, "sill": 300, "head": 700}]}],
               brick=brick, thickness=thickness)
    plan, layout = lay(doc)
    mj = layout.masonry["movement_joints"][0]
    spacing = 12.0 if "clay" in rule else 6.0
    assert mj["laid"] and mj["rule"] == rule and mj["width"] == pytest.approx(width)
    assert len(mj["at"]) == math.ceil(length / 1e3 / spacing) - 1
    assert not [w for w in layout.warnings if w.startswith("movement joints:")]
    t = layout.bricks
    n = int(t.course.max())
    ops = [(o.offset, o.offset + o.width) for o in plan.walls[0].openings]
    for s in mj["at"]:
        assert all(s < a - 0.2 or s > b + 0.2 for a, b in ops)  # clear of the opening and its lintel
        for lt in layout.lintels:
            assert s < lt.s0 or s > lt.s1
        for k in range(1, n + 1):
            sel = t.course == k
            left = np.flatnonzero(sel & (t.s1 <= s + 1e-9))
            right = np.flatnonzero(sel & (t.s0 >= s - 1e-9))
            assert len(left) + len(right) == int(sel.sum())  # no unit bridges the joint
            a_, b_ = left[np.argmax(t.s1[left])], right[np.argmin(t.s0[right])]
            assert t.s0[b_] - t.s1[a_] == pytest.approx(width, abs=1e-6)  # the gap, in every course
            assert t.kind_name[a_] != "cut" and t.kind_name[b_] != "cut"  # whole units or standard bats
    check_no_overlap(plan, layout)
    from test_layout_invariants import check_en_laps_warned, check_supported

    check_supported(plan, layout)
    check_en_laps_warned(plan, layout)
    assert not [w for w in layout.warnings if "lap the course below" in w]
