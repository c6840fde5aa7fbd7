"""English and Flemish bond set out from the openings' reveals (issue 15 item 6, kbts.layout_setout).

A bricklayer sets out each pier from the opening and plumbs the perpends through the courses
under the sill and over the lintel, so that no joint of a course falls a few millimetres off the
reveal of the course next to it; the broken bond goes to the middle of the pier. The layout lays
such a run both ways (the grid from the wall's ends, and from the reveals) and keeps the reveals'
set-out where it laps better by EN 1996-1-1 8.1.4 (max(0.4 h, 40 mm)).
"""
from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

sys.path.insert(0, str(Path(__file__).resolve().parent))
from test_layout_invariants import (EN_LAP, check_cuts, check_en_laps_warned, check_no_overlap, check_supported,  # noqa: E402
                                    check_trade, lay)

from kbts import run_context  # noqa: E402
from kbts.laps import measure_laps  # noqa: E402

TOL = 1.5e-3  # [m] a piece this close to a whole unit is one (the wall's joints are adjusted)
DOOR_WINDOW = [{"id": "D", "kind": "door", "offset": 800, "width": 900, "sill": 0, "head": 2000},
               {"id": "W1", "kind": "window", "offset": 3000, "width": 1200, "sill": 900, "head": 2100}]


def _plan(length, height, openings, bond="english"):
    return {"units": "mm", "defaults": {"brick": "uk-215x102.5x65", "mortar": "m4", "bond": bond, "thickness": 215,
                                        "bed_joint": 10, "head_joint": 10, "head_joint_tolerance": 2},
            "walls": [{"id": "W", "start": [0, 0], "end": [length, 0], "height": height, "openings": openings}]}


def _under_en(layout) -> int:
    rep = measure_laps(layout.bricks, layout.lintels, 0.010)
    return int(np.sum(rep.lap < EN_LAP - 1e-6))


def test_english_window_reveals_are_stop_ends_over_a_sill_course_that_laps_them(monkeypatch):
    """Hand check, 7013 mm English wall, window 3000-4200 mm with its sill on course line 12
    (900 mm = 12 x 75). Set out from the wall's ends, the stretcher course over the sill
    (course 13) ended at the reveal with a 54 mm cut whose face stood 3.4 mm off a header joint
    of the sill course (2996.6 mm): course 12 cannot lap both that face and the stretcher joint
    of course 11 at 2940 mm (headers are 112.5 mm a pitch, the two need 40 mm either side: an
    80 + 60 mm gap no header bridges). Set out from the reveals, every course beside the window
    ends at each reveal in the bond's stop end: a whole stretcher (215 mm) in the stretcher
    courses, a whole header with the queen closer next to it in the header courses, and the
    sill course (headers) has a header across each reveal line (its joints 51 and 62 mm off
    3000 mm), so every perpend laps the course below by at least 40 mm; the broken bond is
    mid-pier."""
    doc = _plan(7013, 2600, DOOR_WINDOW)
    with monkeypatch.context() as m:
        m.setattr(run_context, "REVEAL_BONDS", ())
        _, before = lay(doc)
    plan, layout = lay(doc)
    assert _under_en(before) == 2 and measure_laps(before.bricks, before.lintels, 0.010).min < 0.004
    assert _under_en(layout) == 0
    assert measure_laps(layout.bricks, layout.lintels, 0.010).min >= EN_LAP - 1e-6
    t = layout.bricks
    for k in range(13, 28):  # the courses beside the window (sill 900 mm, head 2100 mm)
        sel = t.course == k
        left = sel & np.isclose(t.s1, 3.000, atol=1e-6)
        right = sel & np.isclose(t.s0, 4.200, atol=1e-6)
        assert left.any() and right.any(), k
        full = 0.102 if k % 2 == 0 else 0.215  # headers in even courses, stretchers in odd
        assert np.all(np.abs(t.along[left] - full) <= TOL) and np.all(np.abs(t.along[right] - full) <= TOL), k
        if k % 2 == 0:  # the queen closer next to the header, not at the arris
            nxt = sel & (t.s1 < 3.000 - 0.05) & (t.s1 > 2.85)
            assert np.any(np.abs(t.along[nxt] - 0.046) <= 3e-3), k
    sill = (t.course == 12) & (t.s0 < 3.000) & (t.s1 > 3.000)
    assert sill.sum() == 1 and t.header[sill].all()  # a header across the reveal line
    check_no_overlap(plan, layout)
    check_supported(plan, layout)
    check_cuts(plan, layout)
    check_en_laps_warned(plan, layout)


@st.composite
def walls_with_openings(draw):
    bond = draw(st.sampled_from(["english", "flemish"]))
    length = round(draw(st.floats(3000, 8000)), 1)
    height = round(draw(st.floats(1500, 2700)), 1)
    ops, pos = [], round(draw(st.floats(450, 1200)), 1)
    for i in range(draw(st.integers(1, 2))):
        width = round(draw(st.floats(500, 1300)), 1)
        if pos + width > length - 450:
            break
        door = draw(st.booleans())
        sill = 0.0 if door else round(draw(st.floats(300, 900)), 1)
        head = round(draw(st.floats(sill + 500, height - 300)), 1)
        ops.append({"id": f"O{i}", "kind": "door" if door else "window", "offset": pos, "width": width,
                    "sill": sill, "head": head})
        pos += width + round(draw(st.floats(450, 1500)), 1)
    return _plan(length, height, ops, bond)


@settings(max_examples=8, deadline=None, derandomize=True,
          suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])
@given(walls_with_openings())
def test_set_out_never_laps_worse_and_keeps_the_rules(doc):
    """Over random English and Flemish walls with doors and windows: no more perpends under the
    EN lap than the grid from the ends alone gives, and no overlaps, nothing in an opening,
    supports, no piece under the minimum cut, every short lap warned with its figure."""
    import kbts.run_context as rc

    saved = rc.REVEAL_BONDS
    rc.REVEAL_BONDS = ()
    try:
        _, before = lay(doc)
    finally:
        rc.REVEAL_BONDS = saved
    plan, layout = lay(doc)
    assert _under_en(layout) <= _under_en(before)
    check_trade(plan, layout)
