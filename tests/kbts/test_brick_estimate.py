"""The brick estimate behind the 1M-brick cap (kbts.brick_estimate) against real layouts of small
plans, and the cap itself on the issue's 20 km wall (issue 19 item 3)."""
from __future__ import annotations

import json
import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent))
from test_layout_invariants import DATA, catalog  # noqa: E402
from test_layout_props import _plan  # noqa: E402

from kbts.brick_estimate import estimate_plan  # noqa: E402
from kbts.errors import LayoutError  # noqa: E402
from kbts.layout import layout_plan  # noqa: E402
from kbts.spec import check_plan, parse_plan  # noqa: E402

OPENINGS = [{"id": "D", "kind": "door", "offset": 800, "width": 900, "sill": 0, "head": 2000},
            {"id": "W1", "kind": "window", "offset": 3000, "width": 1200, "sill": 900, "head": 2100}]


def _wall(length, height, openings=()):
    return {"id": "W", "start": [0, 0], "end": [length, 0], "height": height, "openings": list(openings)}


def _compare(doc) -> tuple[int, float]:
    cat = catalog()
    plan = parse_plan(doc)
    check_plan(plan, cat)
    est = sum(estimate_plan(plan, cat, [cat.brick(w.brick) for w in plan.walls]))
    return len(layout_plan(plan, cat).bricks), est


CASES = [
    # (bond, wall length [mm], height [mm], openings, relative tolerance)
    ("stretcher", 4490, 900, False, 0.01), ("stretcher", 7013, 900, False, 0.01),
    ("stretcher", 6000, 2600, True, 0.015), ("stretcher", 9370, 2600, True, 0.01),
    ("header", 4490, 900, False, 0.01), ("header", 12345, 900, False, 0.01),
    # (header with openings: the lap search lays a pier's courses as bat pairs where a lap under
    # EN 1996-1-1 8.1.4 is left, more pieces than the estimate's units per m^2: 1536 laid, 1516
    # estimated; with the cut-first search (session 13, courses kept or put back as laid where they
    # lap, fewer odd cuts) 1541 laid: 1.7 %)
    ("header", 6000, 2600, True, 0.02), ("header", 9370, 2600, True, 0.012),
    ("flemish", 4490, 900, False, 0.01), ("flemish", 12345, 900, False, 0.01),
    ("flemish", 2240, 900, False, 0.015), ("flemish", 6000, 2600, True, 0.01),
    ("flemish", 9370, 2600, True, 0.01), ("flemish", 7013, 900, False, 0.03),
    ("english", 2240, 900, False, 0.01), ("english", 4490, 2400, False, 0.01),
    # a movement joint (clay: 12 m) through every course, the head joint kept nominal
    ("english", 12345, 900, False, 0.01),
]


@pytest.mark.parametrize("bond, length, height, with_openings, tol", CASES)
def test_estimate_is_close_to_the_laid_count(bond, length, height, with_openings, tol):
    laid, est = _compare(_plan([_wall(length, height, OPENINGS if with_openings else ())], bond=bond))
    assert est == pytest.approx(laid, rel=tol), (laid, est)


@pytest.mark.parametrize("length, with_openings", [(7013, False), (9370, True)])
def test_estimate_of_english_bond_off_its_module(length, with_openings):
    """Off its module (the stretchers' joint adjusted to fit), English bond's header courses
    got a queen closer every two or three headers (7.013 m: 43 headers, 18 closers and 10 cut
    headers a header course; laid 798 vs 750 estimated, 9.37 m with openings 3169 vs 2615).
    The header courses now take the joint that keeps two headers to a stretcher
    (kbts.bond.english_header_joint), in the layout and the estimate alike."""
    laid, est = _compare(_plan([_wall(length, 2600 if with_openings else 900, OPENINGS if with_openings else ())],
                               bond="english"))
    assert est == pytest.approx(laid, rel=0.01), (laid, est)


@pytest.mark.parametrize("name, tol", [("garden-wall.json", 0.01), ("room.json", 0.025), ("house.json", 0.03)])
def test_estimate_of_the_example_plans(name, tol):
    """Walls meeting at corners and tees, with doors and windows."""
    laid, est = _compare(json.loads((DATA / "walls" / name).read_text()))
    assert est == pytest.approx(laid, rel=tol), (laid, est)


def test_estimate_counts_movement_joints():
    """30 m of clay: two movement joints on course 1's perpends, each splitting a stretcher of
    every shifted course into two bats; the head joint stays nominal (no adjustment to a whole
    number of bricks). Without them the estimate was 1.5 % low."""
    laid, est = _compare(_plan([_wall(30_000, 900)]))
    assert est == pytest.approx(laid, rel=0.01), (laid, est)


def test_estimate_follows_the_gauge_rods_course_lines():
    """Two storeys of windows whose sills and heads are off the nominal course lines: the
    gauge rod moves each onto a course line (a course more under each lintel than nominal
    joints would give); counted on the nominal lines the estimate was 2.1 % low. The tolerance
    is the stretcher-bond-with-openings case's of CASES (1.5 %): with the lintel ends set
    against the courses as laid (issue 15 item 6) the courses over the lintels keep the grid
    (1601 -> 1570 bricks, the cuts unchanged), which leaves the estimate's half piece at each
    end beside an opening (1.4 % high over the storey of windows alone) uncompensated."""
    wins = [{"id": f"W{i}", "kind": "window", "offset": off, "width": 1500, "sill": sill, "head": sill + 1200}
            for i, (off, sill) in enumerate([(600, 930), (3300, 930), (600, 3630), (3300, 3630)])]
    laid, est = _compare(_plan([_wall(6000, 5400, wins)]))
    assert est == pytest.approx(laid, rel=0.015), (laid, est)


def test_the_cap_refuses_the_issues_20_km_wall():
    """20 km x 0.9 m of stretcher bond (1,066,674 bricks before movement joints, under a
    1,000,000 cap; the first estimate was 10 % low) is counted within a brick a course, movement
    joints included, without laying it, and the plan is refused before the layout starts."""
    cat = catalog()
    plan = parse_plan(_plan([_wall(20_000_000, 900)]))
    (est,) = estimate_plan(plan, cat, [cat.brick(plan.walls[0].brick)])
    # 12 courses of (20 m + j) / (l + j) stretchers, half a brick more a course; a 16 mm
    # movement joint every 12 m (1666), in place of a 10 mm head joint, a stretcher of each of
    # the 6 shifted courses laid as two bats
    per_course = (20_000 + 0.010) / 0.225
    joints = 1666 * (6 - 12 * (0.016 - 0.010) / 0.225)
    assert est == pytest.approx(12 * per_course + 6 + joints, abs=12)
    assert est > 1_000_000
    with pytest.raises(LayoutError) as e:
        layout_plan(plan, cat)
    assert e.value.code == "plan_too_large" and "1,076," in e.value.message


def test_estimate_of_a_very_tall_wall_is_computed_by_bands():
    """13 million courses with a door: a handful of bands of like courses, not a loop over each."""
    cat = catalog()
    plan = parse_plan(_plan([_wall(4490, 1_000_000_000, OPENINGS[:1])]))
    (est,) = estimate_plan(plan, cat, [cat.brick(plan.walls[0].brick)])
    assert est == pytest.approx(13_333_333 * 20.5, rel=0.01)  # 20 bricks in odd courses, 19 and two halves in even
