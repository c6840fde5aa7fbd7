"""Issue 15, defect 3: walls that cross or butt without a shared point are refused naming both
walls and the point (the issue's 60-degree crossing verbatim), walls sharing masonry are
refused, and over random pairs of walls no two walls' bricks ever overlap."""
from __future__ import annotations

import json
import math
import sys
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

sys.path.insert(0, str(Path(__file__).resolve().parent))
from test_layout_invariants import lay  # noqa: E402
from trade_plans import footprints_overlap, plan_doc  # noqa: E402

from kbts.errors import LayoutError, PlanError  # noqa: E402


PLAN_CROSSING = '{"units":"mm","defaults":{"brick":"uk-215x102.5x65","mortar":"m4","thickness":102.5},"walls":[{"id":"W1","start":[0,0],"end":[3000,0],"height":450},{"id":"W2","start":[1000,-1000],"end":[2250,1165.064],"height":450}]}'  # noqa: E501


def test_issue_plan_crossing_at_60_degrees_is_refused_naming_both_walls_and_the_point():
    with pytest.raises(LayoutError) as e:
        lay(json.loads(PLAN_CROSSING))
    msg = e.value.message
    assert e.value.code == "walls_cross"
    assert "'W1'" in msg and "'W2'" in msg and "(1577, 0) mm" in msg and "60.0 degrees" in msg


def test_wall_butting_40_mm_off_the_centre_line_is_refused():
    doc = json.loads(PLAN_CROSSING)
    doc["walls"][1].update(start=[1000, 40], end=[1000, 2000])
    with pytest.raises(LayoutError) as e:
        lay(doc)
    assert e.value.code == "walls_cross" and e.value.path == "walls[1].start"
    assert "40 mm off its centre line" in e.value.message and "'W1'" in e.value.message


def test_collinear_overlap_is_reported_as_an_overlap_not_an_angle():
    doc = json.loads(PLAN_CROSSING)
    doc["walls"][1].update(start=[2000, 0], end=[5000, 0])
    with pytest.raises(LayoutError) as e:
        lay(doc)
    assert e.value.code == "walls_overlap" and "degrees" not in e.value.message
    assert "from (2000, 0) to (3000, 0) mm" in e.value.message


def test_parallel_walls_sharing_masonry_are_refused():
    doc = json.loads(PLAN_CROSSING)
    doc["walls"][1].update(start=[1000, 60], end=[5000, 60])
    with pytest.raises(LayoutError) as e:
        lay(doc)
    assert e.value.code == "walls_overlap" and "60 mm apart" in e.value.message


def test_square_crossing_without_a_shared_point_still_bonds():
    # a wall through another's interior at a right angle: a crossing the layout bonds
    plan, layout = lay(plan_doc([{"id": "A", "start": [0, 0], "end": [3000, 0], "height": 450},
                             {"id": "B", "start": [1500, -1000], "end": [1500, 1000], "height": 450}]))
    assert not footprints_overlap(layout)


@st.composite
def two_walls(draw):
    """Two walls placed at random: crossing, butting, apart, at any angle, or on one line."""
    L1 = draw(st.floats(1000, 4000))
    ang = draw(st.sampled_from([0.0, 90.0, 60.0, 45.0, 180.0, draw(st.floats(0, 180))]))
    x0 = draw(st.floats(-500, L1 + 500))
    y0 = draw(st.sampled_from([0.0, 40.0, -300.0, draw(st.floats(-1500, 1500))]))
    L2 = draw(st.floats(800, 3000))
    a = math.radians(ang)
    end = [x0 + L2 * math.cos(a), y0 + L2 * math.sin(a)]
    return plan_doc([{"id": "A", "start": [0, 0], "end": [L1, 0], "height": 300},
                 {"id": "B", "start": [x0, y0], "end": end, "height": 300}])


@settings(max_examples=60, deadline=None, derandomize=True, suppress_health_check=[HealthCheck.too_slow])
@given(two_walls())
def test_walls_never_share_masonry(doc):
    try:
        plan, layout = lay(doc)
    except PlanError:
        return
    except LayoutError as exc:
        assert exc.code and "walls[" in (exc.path or "")
        return
    assert not footprints_overlap(layout)
