"""Issue 15: a bricklayer lays any wall length within the head-joint tolerance and cuts: walls
of any length with an opening near their ends are laid (no refusal), with no piece under the
catalogue's minimum cut, no gap left open, no overlaps, and every perpend at the EN 1996-1-1
8.1.4 lap or warned with the figure (the independent checks of test_layout_invariants)."""
from __future__ import annotations

import sys
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

sys.path.insert(0, str(Path(__file__).resolve().parent))
from test_layout_invariants import check_all, lay  # noqa: E402

from tests.slow_properties import examples  # noqa: E402

UK = "uk-215x102.5x65"
THICK = {"header": 215, "english": 215, "flemish": 215, "stretcher": 102.5}


def one(bond, length, opening=None, height=1300):
    ops = [] if opening is None else [opening]
    return {"units": "mm", "defaults": {"brick": UK, "mortar": "m4", "thickness": THICK[bond], "bond": bond},
            "walls": [{"id": "W1", "start": [0, 0], "end": [length, 0], "height": height, "openings": ops}]}


def window(offset, width):
    return {"id": "O1", "kind": "window", "offset": offset, "width": width, "sill": 450, "head": 1050}


def door(offset, width):
    return {"id": "O1", "kind": "door", "offset": offset, "width": width, "head": 1050}


@pytest.mark.parametrize("bond,length,opening", [
    # before: refused, "lintel 'uk-pc-215x65-900' over opening 'N1' needs 145 mm of bearing on each
    # side but the masonry beside the opening is shorter" (placed on the joints' scores alone the
    # lintel ran past the wall end, where an off-centre bearing fits)
    ("header", 2444, window(250, 500)),
    ("header", 1654, window(629, 744)),
    ("header", 1994, door(281, 1350)),
    ("english", 2903, door(1624, 1005)),
    ("english", 1019, window(348, 413)),
    ("english", 4039, door(2418, 1316)),
])
def test_a_lintel_near_the_wall_end_bears_within_the_wall(bond, length, opening):
    plan, layout = lay(one(bond, length, opening))
    check_all(plan, layout)
    (lt,) = layout.lintels
    a, b = opening["offset"] / 1e3, (opening["offset"] + opening["width"]) / 1e3
    assert lt.s0 >= -1e-9 and lt.s1 <= length / 1e3 + 1e-9
    assert min(a - lt.s0, lt.s1 - b) >= 0.100 - 1e-9  # the catalogue's bearing


def test_no_gap_is_left_open_beside_a_lintel_at_the_wall_end():
    # before: the 900 mm lintel of a 1038 mm header wall's door ended on a grid joint 35.5 mm from
    # the wall end: "course 15: 25 mm gap too short for a brick (minimum cut 46 mm), left open"
    plan, layout = lay(one("header", 1038, door(266, 522)))
    check_all(plan, layout)
    assert not [w for w in layout.warnings if "left open" in w]


@pytest.mark.parametrize("length,opening", [(3057, door(861, 1334)), (3330, window(1885, 1013))])
def test_a_header_pier_laid_as_a_pair_of_courses_is_warned_with_its_lap(length, opening):
    # before: the pier's pair of courses put perpends 44.5 mm (51.3 mm) apart, the EN lap but
    # not a quarter brick, without a word
    plan, layout = lay(one("header", length, opening))
    check_all(plan, layout)


@st.composite
def walls(draw):
    bond = draw(st.sampled_from(sorted(THICK)))
    length = draw(st.integers(1000, 6000))
    if draw(st.booleans()):
        return one(bond, length, height=draw(st.sampled_from([450, 600, 900])))
    w = draw(st.integers(400, min(1500, length - 500)))
    off = draw(st.integers(250, length - w - 250))
    return one(bond, length, (door if draw(st.booleans()) else window)(off, w))


@settings(max_examples=examples(suite=10, full=25), deadline=None, derandomize=True,
          suppress_health_check=[HealthCheck.too_slow])
@given(walls())
def test_any_length_is_laid(doc):
    """Any length 1000 to 6000 mm, plain or with an opening 250 mm or more from its ends: laid,
    no piece under the minimum cut, no overlaps, EN laps or a warning with the figure."""
    plan, layout = lay(doc)
    check_all(plan, layout)


@pytest.mark.parametrize("length,width0,offset1,width1", [(2444, 500, 1363.8, 500), (3336, 773.9, 1637.7, 500)])
def test_a_lintel_keeps_off_the_lintel_in_the_course_it_bears_on(length, width0, offset1, width1):
    # before: refused, "the pier between openings 'O0' and 'O1' of wall 'W' is 350 mm wide, too
    # narrow for the bearing of lintel 'uk-pc-215x65-900' over 'O0' (100 mm), and the heads are in
    # different courses": the door's lintel, a course higher, ran onto the window's lintel, where
    # a bearing of 100 to 140 mm on the pier fits
    from test_layout_invariants import check_trade

    doc = {"units": "mm", "defaults": {"brick": UK, "mortar": "m4", "thickness": 215, "bond": "header"},
           "walls": [{"id": "W", "start": [0, 0], "end": [length, 0], "height": 2177.2, "openings": [
               {"id": "O0", "kind": "door", "offset": 513.8, "width": width0, "sill": 0.0, "head": 1001.2},
               {"id": "O1", "kind": "window", "offset": offset1, "width": width1, "sill": 150.0, "head": 923.9}]}]}
    plan, layout = lay(doc)
    check_trade(plan, layout)
    a, b = sorted(layout.lintels, key=lambda lt: lt.s0)
    assert a.course == b.course + 1 and a.s1 + 0.008 <= b.s0 + 1e-9  # a head joint (10 mm, 2 mm tolerance) apart
