"""Issue 15, defects 4, 5, 8: slivers, closers and cuts. No piece under the minimum cut (the
issue's English wall with a door verbatim, and a property over random walls with openings in
every bond, laps met or warned with the figure), closers next to the stop end's header, at
most one cut a course, English bond off its module with closers only at the ends, and the
EN 1996-1-1 lap in the examples."""
from __future__ import annotations

import json
import sys
from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

sys.path.insert(0, str(Path(__file__).resolve().parent))
from test_layout_invariants import catalog, check_no_overlap, lay  # noqa: E402
from trade_plans import CLOSER, J, L_BRICK, TOL_LEN, W_BRICK, plan_doc  # noqa: E402

from kbts.errors import LayoutError, PlanError  # noqa: E402
from tests.slow_properties import examples  # noqa: E402


PLAN_SLIVERS = '{"units":"mm","defaults":{"brick":"uk-215x102.5x65","mortar":"m4","thickness":215,"bond":"english"},"walls":[{"id":"W1","start":[0,0],"end":[3000,0],"height":1200,"openings":[{"id":"D1","kind":"door","offset":1050,"width":900,"head":900}]}]}'  # noqa: E501


def _min_piece(layout):
    """Shortest piece along its wall [m], and the shortest stretcher piece [m]."""
    t = layout.bricks
    return float(t.along.min()), float(t.along[~t.header].min()) if np.any(~t.header) else np.inf


def _course(layout, k, leaf_side=True):
    t = layout.bricks
    sel = (t.course == k) & ((t.o0 < 1e-4) if leaf_side else True)
    o = np.argsort(t.s0[sel])
    return t.along[sel][o], t.kind_name[sel][o]


def test_issue_plan_english_wall_with_door_has_no_slivers():
    plan, layout = lay(json.loads(PLAN_SLIVERS))
    shortest, shortest_stretcher = _min_piece(layout)
    assert shortest >= CLOSER - TOL_LEN  # nothing shorter than a queen closer (46.25 mm), not 8.75 mm
    assert shortest_stretcher >= 0.25 * L_BRICK - TOL_LEN
    assert not [w for w in layout.warnings if "bond rule not met" in w]
    # the cut list gives the real size: header cuts are a brick long and as wide as cut
    sizes = layout.quantities["cuts"]["sizes_mm"]
    for key in sizes:
        long_, short = (float(v) for v in key.split(" x "))
        assert long_ >= short and short >= 40.0
    assert all(float(k) < 215 for k in layout.quantities["cuts"]["lengths_mm"])  # "215" read before


@pytest.mark.parametrize("bond,length", [("english", 2240), ("english", 3000), ("flemish", 1002.5),
                                         ("flemish", 1227.5), ("header", 1115)])
def test_header_courses_start_with_a_header_and_put_the_closer_next_to_it(bond, length):
    plan, layout = lay(plan_doc([{"id": "W", "start": [0, 0], "end": [length, 0], "height": 300}],
                            thickness=215 if bond != "header" else 215, bond=bond))
    for k in (1, 2, 3, 4):
        along, kinds = _course(layout, k)
        for a0, a1 in ((along[0], along[1]), (along[-1], along[-2])):
            if abs(a0 - CLOSER) < TOL_LEN:  # a closer at the arris ...
                assert bond == "header" and k % 2 == 0  # ... only where header bond laps a header below
            if abs(a1 - CLOSER) < TOL_LEN and bond != "header":
                assert abs(a0 - W_BRICK) < TOL_LEN  # header, then closer


def test_issue_stretcher_wall_2070_mm_needs_no_more_than_one_cut_a_course():
    # 2070 mm = 9 bricks and 45 mm: the bond takes it up in the middle with half and three-quarter
    # bats (within the kinds' 1.5 mm); before, odd courses ended with a 53.75 mm bat and a 206 mm cut
    plan, layout = lay(plan_doc([{"id": "W", "start": [0, 0], "end": [2070, 0], "height": 675}]))
    n_courses = int(layout.bricks.course.max())
    assert layout.quantities["cuts"]["count"] <= n_courses
    t = layout.bricks
    for k in range(1, n_courses + 1):
        assert np.sum((t.course == k) & (t.kind_name == "cut")) <= 1
    _, shortest = _min_piece(layout)
    assert shortest >= 0.5 * (L_BRICK - J) - 2e-3  # halves at the ends, no minimum-length bats
    along, kinds = _course(layout, 1)
    assert kinds[0] == "full" and kinds[-1] == "full"  # whole units at both stopped ends
    along, kinds = _course(layout, 2)
    assert kinds[0] == "half" and kinds[-1] == "half"


@pytest.mark.parametrize("length", [900, 1000, 1337.5, 2100])
def test_narrow_piers_and_short_walls_use_whole_and_half_units(length):
    plan, layout = lay(plan_doc([{"id": "W", "start": [0, 0], "end": [length, 0], "height": 450}]))
    t = layout.bricks
    for k in (1, 2):
        assert np.sum((t.course == k) & (t.kind_name == "cut")) <= 1


def test_lap_rule_is_named_and_met_in_the_examples():
    from test_layout_invariants import load_example

    for name in ("room.json", "house.json"):
        plan, layout = lay(load_example(name))
        m = layout.masonry
        assert m["lap_rule"] == ["en1996-lap"] and m["lap_required_mm"] == pytest.approx(40.0)
        assert m["min_lap_mm"] >= 40.0  # 5 mm at the reveals of the sill courses before issue 15
        assert not [w for w in layout.warnings if "lap the course below" in w]


def test_header_bond_pier_between_two_openings_has_no_sliver():
    # the property test's counterexample: where the EN-lap relaxation fixed one place of a
    # segment but not the reveal's, the 21.8 mm header piece at the reveal was kept (and
    # reported as "kept the minimum cut"); the no-lap relaxation now gets its turn
    doc = plan_doc([{"id": "W", "start": [0, 0], "end": [5057, 0], "height": 600,
                 "openings": [{"id": "O0", "offset": 300, "width": 400, "sill": 0, "head": 300},
                              {"id": "O1", "offset": 1213, "width": 400, "sill": 0, "head": 300}]}],
               thickness=215, bond="header")
    plan, layout = lay(doc)
    t = layout.bricks
    assert np.all(t.along >= (0.1025 - 0.010) / 2 - TOL_LEN)  # a queen closer is the shortest header piece
    assert not [w for w in layout.warnings if "bond rule not met" in w]
    check_no_overlap(plan, layout)


@st.composite
def walls_with_openings(draw):
    """A free wall in any bond with one or two openings anywhere (off the module, off gauge)."""
    bond = draw(st.sampled_from(["stretcher", "english", "flemish", "header"]))
    length = draw(st.floats(1500, 6000))
    height = draw(st.floats(600, 2400))
    ops, x = [], draw(st.floats(300, 900))
    for i in range(draw(st.integers(0, 2))):
        w = draw(st.floats(400, 1200))
        if x + w > length - 300:
            break
        sill = draw(st.sampled_from([0.0, draw(st.floats(0, height / 2))]))
        head = min(height, sill + draw(st.floats(300, 1500)))
        ops.append({"id": f"O{i}", "offset": x, "width": w, "sill": sill, "head": head})
        x += w + draw(st.floats(150, 900))
    return plan_doc([{"id": "W", "start": [0, 0], "end": [length, 0], "height": height, "openings": ops}],
                thickness=102.5 if bond == "stretcher" else 215, bond=bond)


@settings(max_examples=examples(suite=15, full=40), deadline=None, derandomize=True,
          suppress_health_check=[HealthCheck.too_slow])
@given(walls_with_openings())
def test_no_piece_under_the_minimum_cut_and_laps_met_or_warned(doc):
    from test_layout_invariants import check_en_laps_warned, check_supported

    try:
        plan, layout = lay(doc)
    except (PlanError, LayoutError):
        return
    t = layout.bricks
    b = catalog().brick("uk-215x102.5x65")
    closer = (b.width - 0.012) / 2  # a queen closer with the head joint adjusted up to 12 mm
    stretchers = ~t.header
    assert np.all(t.along[stretchers] >= b.min_cut_fraction * b.length - TOL_LEN)
    assert np.all(t.along[t.header] >= min(b.min_cut_fraction * b.length, closer) - TOL_LEN)
    assert np.all(t.along >= 0.040 - TOL_LEN)  # rule masonry-min-cut
    check_no_overlap(plan, layout)
    check_supported(plan, layout, warned=True)  # see test_short_english_pier_beside_a_door
    check_en_laps_warned(plan, layout)
    # the gauge rod: bed joints within 8 to 12 mm; an opening off its drawing is warned with both
    under = np.unique(np.round(t.z - t.height / 2, 9))
    beds = np.diff(np.concatenate(([-0.065], under))) - 0.065
    assert np.all((beds >= 0.008 - 1e-9) & (beds <= 0.012 + 1e-9))
    for o in layout.masonry["openings"]:
        if abs(o["built_sill"] - o["sill"]) > 1e-3 or abs(o["built_head"] - o["head"]) > 1e-3:
            assert any(w.startswith(f"gauge: opening {o['opening']!r}") and
                       f"built {o['built_sill'] * 1e3:.0f} to {o['built_head'] * 1e3:.0f} mm" in w for w in layout.warnings)


def test_short_english_pier_beside_a_door_is_bonded_without_holes():
    """Found by the property above once its draws no longer depend on test order: the wall is
    1509 mm, the door 751-1152 mm. The lintel was shifted so its end joints cleared the grid
    but it ended 41 mm short of the wall end: a gap too short for a brick left open in course
    5 and a header of course 6 on 0.495 of its bed. The lintel now treats the course's ends as
    joints (the piece beside it whole, flush, or no shorter than the minimum cut)."""
    from test_layout_invariants import check_supported

    doc = {"units": "mm", "defaults": {"brick": "uk-215x102.5x65", "mortar": "m4", "thickness": 215,
                                       "bond": "english"},
           "walls": [{"id": "W", "start": [0, 0], "end": [1509.0, 0], "height": 600.0,
                      "openings": [{"id": "O0", "offset": 751.0, "width": 401.0, "sill": 0.0, "head": 300.0}]}]}
    plan, layout = lay(doc)
    assert not [w for w in layout.warnings if "left open" in w or "less than half of their bed" in w]
    check_supported(plan, layout)
    t = layout.bricks
    lt = layout.lintels[0]
    beside = (t.course == lt.course) & (t.s0 > lt.s1)
    assert np.any(beside) and np.isclose(t.s1[beside].max(), 1.509, atol=TOL_LEN)  # course 5 reaches the end


# the trade property's counterexamples (English bond, the stretchers' head joint adjusted to
# 11.7 mm to fit 5657 mm): header pieces of 45.0 mm, under a queen closer of that joint
PROPERTY_ENGLISH = [
    {"end": 5656.866940355821, "height": 1169.128361781501,
     "openings": [{"id": "O0", "offset": 594.5367045154171, "width": 448.0357184964952, "sill": 299.0015387317834,
                   "head": 631.2575670217362}]},
    {"end": 5656.866940355821, "height": 1169.128361781501,
     "openings": [{"id": "O0", "offset": 400.0, "width": 400.0, "sill": 0.0, "head": 747.8217468780051}]},
]


@pytest.mark.parametrize("case", PROPERTY_ENGLISH)
def test_english_property_counterexamples_have_no_piece_under_the_minimum_cut(case):
    doc = plan_doc([{"id": "W", "start": [0, 0], "end": [case["end"], 0], "height": case["height"],
                 "openings": case["openings"]}], thickness=215, bond="english")
    plan, layout = lay(doc)
    t = layout.bricks
    assert np.all(t.along[t.header] >= (W_BRICK - 0.012) / 2 - TOL_LEN)  # a queen closer at the widest joint
    assert np.all(t.along[~t.header] >= 0.25 * L_BRICK - TOL_LEN)
    assert not [w for w in layout.warnings if "bond rule not met" in w or "left open" in w]
    check_no_overlap(plan, layout)


def test_flemish_pier_of_closer_header_closer_is_not_swapped_twice():
    """The trade property's counterexample: a 215 mm Flemish header-course segment between a
    lintel end and the wall end is closer, header, closer; the stop-end swap (header first,
    closer next to it) moved the one header to both ends and laid a piece of -10 mm over
    its neighbours (a brick on 0.47 of its bed above)."""
    doc = plan_doc([{"id": "W", "start": [0, 0], "end": [3107.4821397768183, 0], "height": 1388.6882633218295,
                 "openings": [{"id": "O0", "offset": 455.9291519000341, "width": 532.018093410901, "sill": 0.0,
                               "head": 1154.2542037713974},
                              {"id": "O1", "offset": 1523.331441320154, "width": 1196.4677782249014, "sill": 0.0,
                               "head": 393.9127472657863}]}], thickness=215, bond="flemish")
    from test_layout_invariants import check_supported

    plan, layout = lay(doc)
    t = layout.bricks
    assert np.all(t.s1 - t.s0 >= CLOSER - TOL_LEN)
    check_no_overlap(plan, layout)
    check_supported(plan, layout)
    assert not [w for w in layout.warnings if "less than half of their bed" in w]


def _header_joints(layout, k):
    """Head joints between neighbouring pieces of course k on the leaf at o0 < 0 [m]."""
    t = layout.bricks
    sel = (t.course == k) & (t.o0 < 0)
    o = np.argsort(t.s0[sel])
    return t.s0[sel][o][1:] - t.s1[sel][o][:-1]


@pytest.mark.parametrize("length", [7013, 5657, 2706.5])
def test_english_bond_off_its_module_has_closers_only_at_the_ends(length):
    """7013 mm takes 31 stretchers with 11.6 mm joints; with the same joints 2 headers
    (2 x 114.1) outran a stretcher (226.6) by 1.6 mm, so the header courses' perpends drifted
    into the stretchers' and got a queen closer every 2-3 headers (43 headers, 18 closers and
    10 cut headers a course). A bricklayer keeps two headers to a stretcher: the header courses
    take joints of (215 + 11.6) / 2 - 102.5 = 10.8 mm, closers at the stop ends only."""
    plan, layout = lay(plan_doc([{"id": "W", "start": [0, 0], "end": [length, 0], "height": 900}],
                            thickness=215, bond="english"))
    t = layout.bricks
    n = int(t.course.max())
    for k in range(1, n + 1):
        along, kinds = _course(layout, k, leaf_side=False)
        if k % 2 == 1:
            assert set(kinds) <= {"full", "half", "three_quarter"}  # whole stretchers (the joint adjusted)
            continue
        assert list(kinds).count("quarter") == 2 and kinds[1] == "quarter" and kinds[-2] == "quarter"
        assert set(kinds[2:-2]) == {"header"} and kinds[0] == "header" and kinds[-1] == "header"
        jh = _header_joints(layout, k)
        assert np.all((jh >= 0.008 - 1e-9) & (jh <= 0.012 + 1e-9))  # the mortar's range
    assert layout.quantities["cuts"]["count"] == 0
    assert layout.masonry["min_lap_mm"] >= 0.25 * L_BRICK * 1e3 - 0.1  # a quarter brick everywhere
    assert not layout.warnings
