"""Issue 15, defects 6, 7: the gauge rod. Sills and heads off the course lines are set out with
bed joints within the mortar's range, bonded walls share one rod, and a mark the rod cannot
meet is reported with the figure."""
from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent))
from test_layout_invariants import check_no_overlap, lay  # noqa: E402
from trade_plans import plan_doc  # noqa: E402


def test_issue_window_off_the_course_lines_is_set_out_by_the_gauge_rod():
    # drawn 800 to 1800 mm; before, 75 mm courses built it 750 to 1810 mm. With bed joints of
    # 8 to 12 mm, 10 courses reach at most 770 mm and 11 at least 803 mm, so the sill can only
    # come within 3 mm (reported); the 14 courses from there to the head take 10.86 mm joints
    doc = plan_doc([{"id": "W", "start": [0, 0], "end": [3365, 0], "height": 2400,
                 "openings": [{"id": "O", "offset": 1000, "width": 910, "sill": 800, "head": 1800}]}])
    plan, layout = lay(doc)
    built = {o["opening"]: o for o in layout.to_json()["masonry"]["openings"]}["O"]
    assert built["sill"] == pytest.approx(0.8) and built["head"] == pytest.approx(1.8)
    assert built["built_sill"] == pytest.approx(0.803, abs=1e-6) and built["built_head"] == pytest.approx(1.8, abs=1e-6)
    gauge = [w for w in layout.warnings if w.startswith("gauge:")]
    assert len(gauge) == 1 and "sill +3 mm" in gauge[0] and "head +0 mm" in gauge[0] and "masonry-gauge" in gauge[0]
    assert "8 to 12 mm" in gauge[0]
    _check_gauge(plan, layout)


def _check_gauge(plan, layout, lo=0.008, hi=0.012):
    """Every bed joint within the gauge range, each lintel on its opening's built head, and the
    courses of all walls at one level per course (bonded walls share the rod)."""
    t = layout.bricks
    under = []
    for k in np.unique(t.course):
        z = t.z[t.course == k] - t.height[t.course == k] / 2
        assert np.ptp(z) < 1e-9
        under.append(z[0])
    beds = np.diff(np.concatenate(([-0.065], under))) - 0.065  # base_z 0, 65 mm bricks
    assert np.all((beds >= lo - 1e-9) & (beds <= hi + 1e-9)), (beds.min(), beds.max())
    built = {(o["wall"], o["opening"]): o for o in layout.masonry["openings"]}
    for lt in layout.lintels:
        o = built[(lt.wall, lt.opening.split("+")[0])]
        assert lt.z - lt.height / 2 == pytest.approx(o["built_head"], abs=1e-6)
    assert layout.masonry["gauge"] and layout.masonry["gauge"][0]["rule"] == "masonry-gauge"
    check_no_overlap(plan, layout)
    from test_layout_invariants import check_supported

    check_supported(plan, layout)


def test_sill_and_head_off_the_75_mm_courses_land_on_course_lines():
    # 810 mm = 11 courses with 8.64 mm joints; 1940 mm = 16 more with 9.69 mm joints
    # (before: built 750 to 1960 mm)
    doc = plan_doc([{"id": "W", "start": [0, 0], "end": [4000, 0], "height": 2400,
                 "openings": [{"id": "O", "offset": 1000, "width": 910, "sill": 810, "head": 1940}]}])
    plan, layout = lay(doc)
    built = layout.masonry["openings"][0]
    assert built["built_sill"] == pytest.approx(0.81, abs=1e-6) and built["built_head"] == pytest.approx(1.94, abs=1e-6)
    assert not [w for w in layout.warnings if w.startswith("gauge:")]
    g = layout.masonry["gauge"][0]
    assert g["walls"] == ["W"] and 8.0 <= g["bed_joint_min_mm"] < 10.0
    _check_gauge(plan, layout)


def test_bonded_walls_share_the_gauge_rod_and_a_mark_it_cannot_meet_is_reported():
    # an L: A's window sill at 810 mm, B's at 830 mm: one rod cannot put course tops 20 mm apart,
    # so one of them is built off its drawing, with the figure
    doc = plan_doc([{"id": "A", "start": [0, 0], "end": [4000, 0], "height": 2400,
                 "openings": [{"id": "OA", "offset": 1000, "width": 910, "sill": 810, "head": 1940}]},
                {"id": "B", "start": [0, 0], "end": [0, 4000], "height": 2400,
                 "openings": [{"id": "OB", "offset": 1000, "width": 910, "sill": 830, "head": 1940}]}])
    plan, layout = lay(doc)
    built = {o["opening"]: o for o in layout.masonry["openings"]}
    assert built["OA"]["built_sill"] == pytest.approx(0.81, abs=1e-6)
    assert built["OB"]["built_sill"] == pytest.approx(0.81, abs=1e-6)  # the course line it shares with OA
    assert built["OA"]["built_head"] == pytest.approx(1.94, abs=1e-6)
    gauge = [w for w in layout.warnings if w.startswith("gauge:")]
    assert len(gauge) == 1 and "'OB'" in gauge[0] and "sill -20 mm" in gauge[0]
    assert layout.masonry["gauge"][0]["walls"] == ["A", "B"]
    _check_gauge(plan, layout)
