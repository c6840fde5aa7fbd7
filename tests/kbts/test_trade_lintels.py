"""Issue 15, defect 2 and item 6: lintels over openings. Two windows on a narrow pier share one
lintel (the issue's plan verbatim), wider piers keep theirs apart, heads in different courses
over a narrow pier are refused naming it; a lintel leaves no short piece beside it, and its
ends lap the courses they bear on."""
from __future__ import annotations

import json
import sys
from pathlib import Path

import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent))
from test_layout_invariants import catalog, check_no_overlap, lay  # noqa: E402
from trade_plans import CLOSER, L_BRICK, TOL_LEN, plan_doc  # noqa: E402

from kbts.errors import LayoutError  # noqa: E402


PLAN_LINTELS = '{"units":"mm","defaults":{"brick":"block-440x215x100","mortar":"m4","thickness":100},"walls":[{"id":"W1","start":[0,0],"end":[4490,0],"height":2250,"openings":[{"id":"O1","offset":890,"width":910,"sill":900,"head":2025},{"id":"O2","offset":2050,"width":910,"sill":900,"head":2025}]}]}'  # noqa: E501


def _lintel_overlaps(layout):
    out = []
    ls = layout.lintels
    for i, a in enumerate(ls):
        for b in ls[i + 1:]:
            if a.run != b.run:
                continue
            same_courses = a.course <= b.course + b.courses - 1 and b.course <= a.course + a.courses - 1
            if same_courses and min(a.s1, b.s1) - max(a.s0, b.s0) > TOL_LEN:
                out.append((a.id, b.id))
    return out


def test_issue_plan_two_windows_on_a_narrow_pier_get_one_lintel():
    plan, layout = lay(json.loads(PLAN_LINTELS))
    assert not _lintel_overlaps(layout)
    assert len(layout.lintels) == 1
    lt = layout.lintels[0]
    assert lt.openings == ("O1", "O2")
    lt_type = catalog().lintel(lt.type)
    # bearing at both ends of the span from O1's left reveal to O2's right reveal
    assert lt.s0 <= 0.890 - lt_type.min_bearing + TOL_LEN and lt.s1 >= 2.960 + lt_type.min_bearing - TOL_LEN
    check_no_overlap(plan, layout)


@pytest.mark.parametrize("offset2", [2150, 2400, 3000])
def test_openings_on_wider_piers_keep_their_own_lintels_apart(offset2):
    doc = json.loads(PLAN_LINTELS)
    doc["walls"][0]["openings"][1]["offset"] = offset2
    doc["walls"][0]["end"] = [max(4490, offset2 + 910 + 900), 0]
    plan, layout = lay(doc)
    assert len(layout.lintels) == 2 and not _lintel_overlaps(layout)
    a, b = sorted(layout.lintels, key=lambda x: x.s0)
    assert b.s0 - a.s1 >= 2 * 0.010 + 0.25 * 0.440 - TOL_LEN  # two joints and a minimum cut between them
    check_no_overlap(plan, layout)


def test_narrow_pier_with_heads_in_different_courses_is_refused_naming_the_pier():
    doc = json.loads(PLAN_LINTELS)
    doc["walls"][0]["openings"][1]["head"] = 1800
    with pytest.raises(LayoutError) as e:
        lay(doc)
    assert e.value.code == "lintel_pier" and "'O1' and 'O2'" in e.value.message and "250 mm" in e.value.message


def test_flemish_lintel_beside_a_tall_opening_leaves_no_short_stretcher():
    """Found by the trade property's strategy with more draws: the lintel over O0 ended 58 mm
    from the reveal of the taller O1 in its own course, which the lintel did not see (it kept
    clear of the wall ends only) and judged by a header's minimum (a queen closer), while the
    Flemish fill cuts stretchers: a 48.1 mm stretcher was laid (minimum 53.75 mm)."""
    doc = plan_doc([{"id": "W", "start": [0, 0], "end": [5564.885659854597, 0], "height": 1565.5445206497939,
                 "openings": [{"id": "O0", "offset": 733.7498563195459, "width": 883.795146403404, "sill": 0.0,
                               "head": 799.8394492351044},
                              {"id": "O1", "offset": 1847.8809213932796, "width": 587.2739849402282, "sill": 0.0,
                               "head": 1223.9829320965378}]}], thickness=215, bond="flemish")
    plan, layout = lay(doc)
    t = layout.bricks
    assert np.all(t.along[~t.header] >= 0.25 * L_BRICK - TOL_LEN)
    assert np.all(t.along[t.header] >= CLOSER - TOL_LEN)
    assert not [w for w in layout.warnings if "bond rule not met" in w]
    check_no_overlap(plan, layout)


def test_english_lintel_ends_lap_the_courses_they_bear_on():
    """Issue 15 item 6: a 9.37 m English-bond wall with a door and a window (the brick
    estimate's wall). The window lintel's end was set clear of the grid joints of the course it
    bears on, but at the reveal that course cannot keep its grid joint (it would leave a 34 mm
    sliver): its joint moves to the one place that laps the header course below, and the
    lintel end sat over that place, so course 29 lapped course 28 by 13.7 mm (and the door
    lintel's end lapped course 27 by 20.6 mm). Lintel ends are now set against the courses as
    the fill lays them, and where the shortest lintel has no bearing that laps, the next
    catalogue length is taken: every perpend within a brick of a lintel end keeps the
    EN 1996-1-1 lap (40 mm for 65 mm bricks)."""
    from test_brick_estimate import OPENINGS
    from test_layout_props import _plan

    from kbts.laps import measure_laps

    doc = _plan([{"id": "W", "start": [0, 0], "end": [9370, 0], "height": 2600, "openings": OPENINGS}],
                bond="english")
    plan, layout = lay(doc)
    check_no_overlap(plan, layout)
    laps = measure_laps(layout.bricks, layout.lintels, 0.010)
    assert len(layout.lintels) == 2
    for lt in layout.lintels:
        assert lt.bearing >= lt_min_bearing(lt) - TOL_LEN
        near = ((laps.course >= lt.course - 1) & (laps.course <= lt.course + lt.courses)
                & (np.minimum(np.abs(laps.s - lt.s0), np.abs(laps.s - lt.s1)) < L_BRICK))
        assert np.any(near)
        assert laps.lap[near].min() >= 0.040 - TOL_LEN, (lt.id, laps.course[near], laps.lap[near])
    for w in layout.warnings:
        if "lap the course below" in w:
            course = int(w.split(" in course ")[1].split()[0])
            assert not any(lt.course - 1 <= course <= lt.course + lt.courses for lt in layout.lintels), w


def lt_min_bearing(lt) -> float:
    """The catalogue's minimum bearing of a layout lintel [m]."""
    return catalog().lintels[lt.type].min_bearing
