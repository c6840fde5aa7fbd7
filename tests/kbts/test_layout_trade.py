"""Issue 15: rules of the trade a site engineer checks (lintels, junctions, cuts, gauge, laps).

The three plans of the issue are used verbatim; the rest are hand-made for one rule each, plus
property tests over random plans (no overlaps across walls, no piece under the minimum cut,
EN 1996-1-1 laps met or warned with the figure)."""
from __future__ import annotations

import json
import math
import sys
from pathlib import Path

import numpy as np
import pytest
import shapely
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

sys.path.insert(0, str(Path(__file__).resolve().parent))
from test_layout_invariants import catalog, check_no_overlap, lay  # noqa: E402

from kbts.errors import LayoutError, PlanError  # noqa: E402

TOL_LEN = 1e-4  # 0.1 mm [m]
TOL_AREA = 1e-8  # 0.01 cm^2 [m^2]

PLAN_LINTELS = '{"units":"mm","defaults":{"brick":"block-440x215x100","mortar":"m4","thickness":100},"walls":[{"id":"W1","start":[0,0],"end":[4490,0],"height":2250,"openings":[{"id":"O1","offset":890,"width":910,"sill":900,"head":2025},{"id":"O2","offset":2050,"width":910,"sill":900,"head":2025}]}]}'  # noqa: E501
PLAN_CROSSING = '{"units":"mm","defaults":{"brick":"uk-215x102.5x65","mortar":"m4","thickness":102.5},"walls":[{"id":"W1","start":[0,0],"end":[3000,0],"height":450},{"id":"W2","start":[1000,-1000],"end":[2250,1165.064],"height":450}]}'  # noqa: E501
PLAN_SLIVERS = '{"units":"mm","defaults":{"brick":"uk-215x102.5x65","mortar":"m4","thickness":215,"bond":"english"},"walls":[{"id":"W1","start":[0,0],"end":[3000,0],"height":1200,"openings":[{"id":"D1","kind":"door","offset":1050,"width":900,"head":900}]}]}'  # noqa: E501


def _doc(walls, brick="uk-215x102.5x65", thickness=102.5, bond="stretcher"):
    return {"units": "mm", "defaults": {"brick": brick, "mortar": "m4", "thickness": thickness, "bond": bond},
            "walls": walls}


def footprints_overlap(layout) -> list[tuple[str, str]]:
    """Pairs of bricks of different walls whose boxes intersect (any orientation), by course
    height: each brick's plan rectangle from its centre, yaw and extents (a piece cut on the
    skew: its outline)."""
    t = layout.bricks
    out = []
    ext = np.where(t.header, t.across, t.along), np.where(t.header, t.along, t.across)
    c, s = np.cos(t.yaw), np.sin(t.yaw)
    from kbts.skew import is_cut, outlines

    skew = is_cut(t.cut, len(t))
    zr = np.round(t.z, 5)  # course levels (the gauge rod's are not whole mm)
    for z in np.unique(zr):
        idx = np.flatnonzero(zr == z)
        polys = []
        for i in idx:
            if skew[i]:  # a piece cut on the skew (an oblique junction): its true outline
                polys.append(shapely.Polygon(outlines(t, [i])[0]))
                continue
            hx, hy = ext[0][i] / 2, ext[1][i] / 2
            pts = [(t.x[i] + c[i] * a - s[i] * b, t.y[i] + s[i] * a + c[i] * b)
                   for a, b in ((-hx, -hy), (hx, -hy), (hx, hy), (-hx, hy))]
            polys.append(shapely.Polygon(pts))
        tree = shapely.STRtree(polys)
        for a, b in zip(*tree.query(polys, predicate="intersects")):
            if a < b and t.wall[idx[a]] != t.wall[idx[b]] and polys[a].intersection(polys[b]).area > TOL_AREA:
                out.append((t.id[idx[a]], t.id[idx[b]]))
    return out


# -- defect 3: walls that cross or butt without a shared point ------------------------------------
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
    plan, layout = lay(_doc([{"id": "A", "start": [0, 0], "end": [3000, 0], "height": 450},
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
    return _doc([{"id": "A", "start": [0, 0], "end": [L1, 0], "height": 300},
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


# -- defect 2: two lintels in one place ----------------------------------------------------------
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


# -- defects 4, 5, 8: slivers, closers, cuts -----------------------------------------------------
L_BRICK, W_BRICK, J = 0.215, 0.1025, 0.010  # [m]
CLOSER = (W_BRICK - J) / 2  # queen closer along the wall [m]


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
    plan, layout = lay(_doc([{"id": "W", "start": [0, 0], "end": [length, 0], "height": 300}],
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
    plan, layout = lay(_doc([{"id": "W", "start": [0, 0], "end": [2070, 0], "height": 675}]))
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
    plan, layout = lay(_doc([{"id": "W", "start": [0, 0], "end": [length, 0], "height": 450}]))
    t = layout.bricks
    for k in (1, 2):
        assert np.sum((t.course == k) & (t.kind_name == "cut")) <= 1


# -- defect 6, 7 and the rules beyond the defects -------------------------------------------------
def test_issue_window_off_the_course_lines_is_set_out_by_the_gauge_rod():
    # drawn 800 to 1800 mm; before, 75 mm courses built it 750 to 1810 mm. With bed joints of
    # 8 to 12 mm, 10 courses reach at most 770 mm and 11 at least 803 mm, so the sill can only
    # come within 3 mm (reported); the 14 courses from there to the head take 10.86 mm joints
    doc = _doc([{"id": "W", "start": [0, 0], "end": [3365, 0], "height": 2400,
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
    doc = _doc([{"id": "W", "start": [0, 0], "end": [4000, 0], "height": 2400,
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
    doc = _doc([{"id": "A", "start": [0, 0], "end": [4000, 0], "height": 2400,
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


def test_lap_rule_is_named_and_met_in_the_examples():
    from test_layout_invariants import load_example

    for name in ("room.json", "house.json"):
        plan, layout = lay(load_example(name))
        m = layout.masonry
        assert m["lap_rule"] == ["en1996-lap"] and m["lap_required_mm"] == pytest.approx(40.0)
        assert m["min_lap_mm"] >= 40.0  # 5 mm at the reveals of the sill courses before issue 15
        assert not [w for w in layout.warnings if "lap the course below" in w]


def test_lift_per_day_movement_joints_and_slenderness_are_named_rules():
    doc = _doc([{"id": "LONG", "start": [0, 0], "end": [13000, 0], "height": 600},
                {"id": "TALL", "start": [0, 3000], "end": [2000, 3000], "height": 1800}])
    plan, layout = lay(doc)
    m = layout.masonry
    assert m["movement_joints"][0]["walls"] == ["LONG"] and m["movement_joints"][0]["rule"] == "movement-joints-clay"
    assert m["movement_joints"][0]["at"] == [pytest.approx(6.5, abs=0.25)]  # on a perpend of course 1
    assert m["movement_joints"][0]["laid"] is True
    assert [s["wall"] for s in m["slenderness"]] == ["TALL"]  # 2 x 1800 / 102.5 = 35 > 27
    assert any(w.startswith("slenderness: wall 'TALL'") and "free-standing-slenderness" in w for w in layout.warnings)
    t = layout.bricks
    top = t.z + t.height / 2
    assert m["lift"]["rule"] == "masonry-lift" and m["lift"]["lift_per_day_m"] == 1.5
    assert set(t.lift[t.wall == "LONG"].tolist()) == {1}
    assert np.all(t.lift[(t.wall == "TALL") & (top > 1.5 + 1e-6)] == 2)
    assert np.all(t.lift[(t.wall == "TALL") & (top <= 1.5)] == 1)
    assert {b["lift"] for b in layout.to_json()["bricks"]} == {1, 2}


def _check_lifts(layout, per=1.5):
    """The build order lays lift by lift (seq non-decreasing in lift, bricks and lintels), each
    item after its supports, the day boundaries in ``masonry['lift']['days']`` are the order's,
    and no day raises any wall by more than ``per`` [m]."""
    from kbts.sequence import check_order

    t = layout.bricks
    items = [(int(s), int(d)) for s, d in zip(t.seq, t.lift)] + [(lt.seq, lt.lift) for lt in layout.lintels]
    items.sort()
    lifts_in_order = [d for _, d in items]
    assert lifts_in_order == sorted(lifts_in_order)
    assert check_order(t, layout.lintels) == []
    days = layout.masonry["lift"]["days"]
    assert [d["lift"] for d in days] == sorted(set(lifts_in_order))
    assert days[0]["first_seq"] == 0 and days[-1]["last_seq"] == len(items) - 1
    for a, b in zip(days[:-1], days[1:]):
        assert b["first_seq"] == a["last_seq"] + 1
    assert sum(d["bricks"] for d in days) == len(t) and sum(d["lintels"] for d in days) == len(layout.lintels)
    top = t.z + t.height / 2
    for wall in np.unique(t.wall):
        reached = min(t.z[t.wall == wall] - t.height[t.wall == wall] / 2) - 0.010  # the wall's base (a bed below)
        for d in sorted(set(t.lift[t.wall == wall].tolist())):
            sel = (t.wall == wall) & (t.lift == d)
            assert top[sel].max() - reached <= per + 1e-6
            reached = top[sel].max()


def test_build_order_lays_lift_by_lift_with_day_boundaries():
    """Lift per day (issue 15, beyond the defects): a wall 3 m high and one standing on a
    1.6 m base (a plinth or an upper floor). The order used to sort by height only, so the
    first wall's second lift (from 1.5 m) was laid before the raised wall's first courses and
    lifts did not follow the order; lintels had no lift; a day could lay more than 1.5 m. Now
    each day ends at the highest course within 1.5 m of the last, the raised wall starts after
    the days that built what is below its base, the order lays lift by lift and the layout
    gives each day's first and last seq."""
    doc = _doc([{"id": "A", "start": [0, 0], "end": [2000, 0], "height": 3000,
                 "openings": [{"id": "D", "kind": "door", "offset": 500, "width": 900, "head": 2100}]},
                {"id": "B", "start": [0, 2000], "end": [2000, 2000], "height": 1200, "base_z": 1600}])
    plan, layout = lay(doc)
    _check_lifts(layout)
    t = layout.bricks
    # the course tops nearest under 1.5 m are at 1.493 m: a fixed 1.5 m band would lay 1.507 m
    # on day 2; 3.0 m takes three days
    assert set(t.lift[t.wall == "A"].tolist()) == {1, 2, 3}
    assert set(t.lift[t.wall == "B"].tolist()) == {3}  # after the days of A below 1.6 m; 1.2 m in one day
    assert layout.lintels[0].lift == 2 and layout.to_json()["lintels"][0]["lift"] == 2
    days = layout.masonry["lift"]["days"]
    assert [d["lift"] for d in days] == [1, 2, 3] and days[1]["lintels"] == 1


def test_house_build_order_keeps_the_lift_rule():
    plan, layout = lay(json.loads((Path(__file__).resolve().parents[2] / "data" / "walls" / "house.json").read_text()))
    _check_lifts(layout)
    assert [d["lift"] for d in layout.masonry["lift"]["days"]] == [1, 2]  # 2.7 m: two days


def test_header_bond_pier_between_two_openings_has_no_sliver():
    # the property test's counterexample: where the EN-lap relaxation fixed one place of a
    # segment but not the reveal's, the 21.8 mm header piece at the reveal was kept (and
    # reported as "kept the minimum cut"); the no-lap relaxation now gets its turn
    doc = _doc([{"id": "W", "start": [0, 0], "end": [5057, 0], "height": 600,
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
    return _doc([{"id": "W", "start": [0, 0], "end": [length, 0], "height": height, "openings": ops}],
                thickness=102.5 if bond == "stretcher" else 215, bond=bond)


@settings(max_examples=40, deadline=None, derandomize=True, suppress_health_check=[HealthCheck.too_slow])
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
    doc = _doc([{"id": "W", "start": [0, 0], "end": [case["end"], 0], "height": case["height"],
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
    doc = _doc([{"id": "W", "start": [0, 0], "end": [3107.4821397768183, 0], "height": 1388.6882633218295,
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


def test_flemish_lintel_beside_a_tall_opening_leaves_no_short_stretcher():
    """Found by the trade property's strategy with more draws: the lintel over O0 ended 58 mm
    from the reveal of the taller O1 in its own course, which the lintel did not see (it kept
    clear of the wall ends only) and judged by a header's minimum (a queen closer), while the
    Flemish fill cuts stretchers: a 48.1 mm stretcher was laid (minimum 53.75 mm)."""
    doc = _doc([{"id": "W", "start": [0, 0], "end": [5564.885659854597, 0], "height": 1565.5445206497939,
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
    plan, layout = lay(_doc([{"id": "W", "start": [0, 0], "end": [length, 0], "height": 900}],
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


# -- defect 5: Flemish-bond quoins ---------------------------------------------------------------
def _face_joints(layout, k, axis, value, lo, hi):
    """Perpends [m] on the face of course k that lies on the line ``axis`` = ``value`` (0: x,
    1: y; the face of the bricks whose footprint has an edge there), between ``lo`` and ``hi``
    along it; and the units' lengths on the face in order [m]."""
    t = layout.bricks
    ext = np.where(t.header, t.across, t.along), np.where(t.header, t.along, t.across)
    c, s = np.abs(np.cos(t.yaw)), np.abs(np.sin(t.yaw))
    hx, hy = (ext[0] * c + ext[1] * s) / 2, (ext[0] * s + ext[1] * c) / 2
    ctr = (t.x, t.y)
    half = (hx, hy)
    other = 1 - axis
    on = (t.course == k) & ((np.abs(ctr[axis] - half[axis] - value) < 1e-4) | (np.abs(ctr[axis] + half[axis] - value) < 1e-4))
    a = ctr[other][on] - half[other][on]
    b = ctr[other][on] + half[other][on]
    o = np.argsort(a)
    a, b = a[o], b[o]
    joints = (b[:-1] + a[1:]) / 2
    keep = (joints > lo) & (joints < hi) & (a[1:] - b[:-1] < 0.03)
    return joints[keep], b - a


FLEMISH_L = _doc([{"id": "A", "start": [0, 0], "end": [2000, 0], "height": 450},
                  {"id": "B", "start": [0, 0], "end": [0, 2000], "height": 450}], thickness=215, bond="flemish")


@pytest.mark.parametrize("closed", [False, True])
def test_flemish_corner_has_a_quoin_and_a_closer_not_a_straight_joint(closed):
    # before: both leaves of the through wall ran to the arris with half bats, so a perpend
    # 107.5 mm from the arris ran up every course (2.4 mm lap); now the quoin is a stretcher of
    # the outer leaf, showing its header on the return face, with a queen closer beside it
    doc = json.loads(json.dumps(FLEMISH_L))
    if closed:  # a closed rectangle: every run bonded at both ends
        doc["walls"] = [{"id": "A", "start": [0, 0], "end": [2000, 0], "height": 450},
                        {"id": "C", "start": [2000, 0], "end": [2000, 2000], "height": 450},
                        {"id": "D", "start": [2000, 2000], "end": [0, 2000], "height": 450},
                        {"id": "B", "start": [0, 2000], "end": [0, 0], "height": 450}]
    plan, layout = lay(doc)
    check_no_overlap(plan, layout)
    assert not footprints_overlap(layout)
    from test_layout_invariants import check_supported

    check_supported(plan, layout)
    n = int(layout.bricks.course.max())
    for axis, value, arris in ((1, -0.1075, -0.1075), (0, -0.1075, -0.1075)):
        lo, hi = arris, arris + 0.6
        prev = None
        starts = set()
        for k in range(1, n + 1):
            joints, lens = _face_joints(layout, k, axis, value, lo - 0.2, hi)
            first = tuple(np.round(lens[:2] * 1e3, 1))
            starts.add(first[0])
            if first[0] == pytest.approx(102.5, abs=0.2):
                assert first[1] == pytest.approx(46.25, abs=0.2)  # the quoin header, then the queen closer
            else:
                assert first[0] == pytest.approx(215.0, abs=0.2)  # the quoin's stretcher face
            if prev is not None:
                laps = np.abs(joints[:, None] - prev[None, :]).min(axis=1)
                assert laps.min() >= 0.040, (axis, k, laps.min())
            prev = joints
        assert starts == {102.5, 215.0}  # alternating


# -- movement joints laid ------------------------------------------------------------------------
@pytest.mark.parametrize("brick,thickness,length,width,rule", [
    ("uk-215x102.5x65", 102.5, 13000, 0.016, "movement-joints-clay"),
    ("uk-215x102.5x65", 102.5, 26000, 0.016, "movement-joints-clay"),
    ("block-440x215x100", 100, 7000, 0.010, "movement-joints-block")])
def test_movement_joints_are_laid_through_every_course_with_whole_units_each_side(brick, thickness, length, width, rule):
    # before: only a warning with where the joints belong ("not laid: the layout bonds through")
    doc = _doc([{"id": "W", "start": [0, 0], "end": [length, 0], "height": 900,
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
