"""Issue 15: wall ties of cavity walls and veneers, set by the catalogue's rules
(wall-ties-cavity, wall-ties-veneer), in bed joints of both leaves at the same height."""
from __future__ import annotations

import copy
import json
import sys
from pathlib import Path

import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent))
from test_layout_invariants import catalog, check_no_overlap, lay  # noqa: E402
from trade_plans import plan_doc  # noqa: E402

from kbts.errors import PlanError
from kbts.spec import check_plan, parse_plan

UK, BLOCK = "uk-215x102.5x65", "block-440x215x100"


def cavity_doc(length=3000, height=1200, centres=177.5, openings=(), brick_b=UK, thick_b=102.5):
    """Two leaves of a free-standing cavity wall (mm): A on y = 0, B ``centres`` mm to its left."""
    ops = [dict(o) for o in openings]
    return plan_doc([
        {"id": "A", "start": [0, 0], "end": [length, 0], "height": height, "openings": ops, "ties": {"to": "B"}},
        {"id": "B", "start": [0, centres], "end": [length, centres], "height": height, "brick": brick_b,
         "thickness": thick_b, "openings": copy.deepcopy(ops)}])


def by_row(ties):
    rows: dict[float, list] = {}
    for t in ties:
        rows.setdefault(round(t.z, 4), []).append(t)
    return {z: sorted(ts, key=lambda t: t.s) for z, ts in sorted(rows.items())}


def test_cavity_wall_ties_by_hand():
    """3.0 x 1.2 m, 75 mm cavity of two 102.5 mm brick leaves, free at both ends. Bed joints (of
    both leaves, 75 mm courses) at 75 k + 5 mm. General rows (450 mm): the lowest joint, 80 mm
    (course 1), then 530 (7), 980 (13); 1200 - 980 < 450. Ties 900 mm apart, staggered: rows 0
    and 2 at 225, 1125, 2025, 2925 mm, row 1 at 675, 1575, 2475 mm. Free ends: columns 112.5 mm
    in at 80, 380, 680, 980 mm (300 mm rows); general ties within 225 mm of an edge tie of their
    row give way (225 and 2925 in rows 0 and 2). 8 edge + 2 + 3 + 2 general = 15 ties, 200 mm
    long (75 + 2 x 62.5 mm)."""
    plan, layout = lay(cavity_doc())
    rows = by_row(layout.ties)
    assert list(rows) == pytest.approx([0.080, 0.380, 0.530, 0.680, 0.980])
    want = {0.080: [0.1125, 1.125, 2.025, 2.8875], 0.380: [0.1125, 2.8875], 0.530: [0.675, 1.575, 2.475],
            0.680: [0.1125, 2.8875], 0.980: [0.1125, 1.125, 2.025, 2.8875]}
    for z, xs in want.items():
        assert [t.s for t in rows[z]] == pytest.approx(xs)
    assert len(layout.ties) == 15
    edge = [t for t in layout.ties if t.kind == "edge"]
    assert len(edge) == 8 and {t.edge for t in edge} == {"free end"}
    for t in layout.ties:
        k = round((t.z - 0.005) / 0.075)
        assert t.courses == (k, k) and t.walls == ("A", "B")  # in both leaves' bed joint on course k
        assert t.x == pytest.approx(t.s) and t.y == pytest.approx(0.05125 + 0.0375)  # mid-cavity
        assert t.length == pytest.approx(0.200) and t.rule == "wall-ties-cavity"
    rep = layout.masonry["wall_ties"][0]
    assert rep["ties"] == 15 and rep["cavity_mm"] == pytest.approx(75.0) and rep["tie_length_mm"] == pytest.approx(200)
    assert rep["per_m2"] == pytest.approx(15 / 3.6, abs=1e-3) and rep["rule"] == "wall-ties-cavity"
    assert layout.quantities["wall_ties"] == {"total": 15, "by_length_mm": {"200": 15}, "by_wall": {"A": 15}}
    doc = layout.to_json()
    assert len(doc["wall_ties"]) == 15 and doc["wall_ties"][0]["rule"] == "wall-ties-cavity"
    assert not [w for w in layout.warnings if w.startswith("wall ties")]
    check_no_overlap(plan, layout)


def test_long_cavity_wall_is_near_the_rules_ties_per_m2():
    """Far from ends and openings a cavity wall has one tie per 0.9 x 0.45 m (2.47 per m2)."""
    plan, layout = lay(cavity_doc(length=12000, height=2700))
    rep = layout.masonry["wall_ties"][0]
    general = [t for t in layout.ties if t.kind == "general"]
    assert len(general) / (12.0 * 2.7) == pytest.approx(1 / (0.9 * 0.45), rel=0.12)
    assert 2.4 <= rep["per_m2"] <= 3.2  # with the free ends' columns


def test_ties_give_way_to_openings_and_double_at_reveals():
    """A 900 mm window (sill 600, head 1500) in both leaves: columns 112.5 mm outside each reveal
    at joints from the sill to the head at most 300 mm apart (about 605, 905, 1205 mm: courses 8,
    12, 16, as the gauge rod sets the joints out; then 1430, course 19, the highest with masonry
    over it: the lintel bears on course 20 there); no tie inside the opening between sill and head; every tie has masonry under and over
    it in both leaves."""
    o = {"id": "O", "kind": "window", "offset": 2000, "width": 900, "sill": 600, "head": 1500}
    plan, layout = lay(cavity_doc(length=6000, height=2100, openings=[o]))
    reveal = [t for t in layout.ties if t.edge == "reveal of O"]
    for x in (2.0 - 0.1125, 2.9 + 0.1125):
        col = sorted(t.z for t in reveal if abs(t.s - x) < 1e-6)
        assert col == pytest.approx([0.605, 0.905, 1.205, 1.430], abs=0.01)  # the gauge rod's joints
        assert 0.6 < col[0] < 0.6 + 0.02 and max(np.diff(col)) <= 0.3 + 1e-6 and 1.5 - col[-1] <= 0.3
    for t in layout.ties:
        assert not (2.0 < t.s < 2.9 and 0.6 < t.z < 1.5)
    t_ = layout.bricks
    for tie in layout.ties:
        for wall, k in zip(tie.walls, tie.courses):
            sel = (t_.wall == wall) & (np.abs(t_.x - tie.s) <= t_.along / 2 + 0.011)
            assert np.any(sel & (t_.course == k)) and np.any(sel & (t_.course == k + 1))
            top = t_.z[sel & (t_.course == k)] + t_.height[sel & (t_.course == k)] / 2
            assert np.all(np.abs(top - (tie.z - 0.005)) < 1e-3)  # on that course, in its bed joint
    check_no_overlap(plan, layout)


def test_narrow_pier_gets_one_column_of_ties():
    """Two windows 300 mm apart: the pier's two edge columns (112.5 mm from each reveal, 75 mm
    apart) are one tie a row, never two side by side; no two ties of a row nearer than 225 mm."""
    ops = [{"id": "O1", "kind": "window", "offset": 1000, "width": 900, "sill": 600, "head": 1500},
           {"id": "O2", "kind": "window", "offset": 2200, "width": 900, "sill": 600, "head": 1500}]
    plan, layout = lay(cavity_doc(length=4500, height=2100, openings=ops))
    for z, ts in by_row(layout.ties).items():
        xs = [t.s for t in ts]
        assert all(b - a >= 0.225 - 1e-6 for a, b in zip(xs, xs[1:]))
    pier = [t for t in layout.ties if 1.9 < t.s < 2.2]
    for z, ts in by_row(pier).items():
        assert len(ts) == 1  # one tie a row in the pier
    edge = [t for t in pier if t.kind == "edge"]
    assert len(by_row(edge)) >= 3  # the columns of both reveals, one tie a row


def test_brick_on_block_ties_where_bed_joints_coincide():
    """Brick (75 mm courses) on block (225 mm): every block bed joint meets every third brick
    joint; ties only there, and the report says so."""
    plan, layout = lay(cavity_doc(length=4400, height=2250, centres=51.25 + 75 + 50, brick_b=BLOCK, thick_b=100))
    assert layout.ties
    for t in layout.ties:
        ka, kb = t.courses
        assert ka == 3 * kb  # brick course 3k and block course k
        assert t.z == pytest.approx(0.225 * kb + 0.005, abs=1e-3)
    rep = layout.masonry["wall_ties"][0]
    assert "courses differ" in rep["note"] and "75 mm" in rep["note"] and "225 mm" in rep["note"]
    assert all(t.length == pytest.approx(0.200) for t in layout.ties)


def test_veneer_to_a_frame_by_hand():
    """A 3.0 x 1.2 m veneer, its frame 50 mm behind it on the left: frame ties at the studs (600
    mm from half a spacing: 300, 900, 1500, 2100, 2700 mm, not staggered) in rows at 80, 530,
    980 mm; free-end columns at 80, 380, 680, 980 mm; 300 and 2700 give way in the edge rows:
    8 edge + 3 + 5 + 3 = 19 ties, 50 + 102.5 / 2 mm ... at mid-cavity 76.25 mm left of the axis."""
    doc = plan_doc([{"id": "V", "start": [0, 0], "end": [3000, 0], "height": 1200,
                     "ties": {"kind": "veneer", "cavity": 50, "side": "left"}}])
    plan, layout = lay(doc)
    rows = by_row(layout.ties)
    assert [t.s for t in rows[0.530]] == pytest.approx([0.3, 0.9, 1.5, 2.1, 2.7])
    assert [t.s for t in rows[0.080]] == pytest.approx([0.1125, 0.9, 1.5, 2.1, 2.8875])
    assert len(layout.ties) == 19
    assert all(t.y == pytest.approx(0.07625) and t.length is None and t.walls == ("V",) for t in layout.ties)
    assert {t.rule for t in layout.ties} == {"wall-ties-veneer"}
    assert layout.quantities["wall_ties"]["by_length_mm"] == {"frame tie": 19}


def test_a_cavity_wider_than_the_ties_allow_is_warned():
    """A 200 mm cavity: the longest tie (300 mm) keeps 62.5 mm in each leaf only up to 175 mm."""
    plan, layout = lay(cavity_doc(centres=302.5))
    assert not layout.ties
    w = [w for w in layout.warnings if w.startswith("wall ties")]
    assert len(w) == 1 and "200 mm" in w[0] and "175 mm" in w[0] and "wall-ties-cavity" in w[0]
    assert layout.masonry["wall_ties"][0]["laid"] is False


def _err(doc, catalogue=True) -> PlanError:
    with pytest.raises(PlanError) as ei:
        plan = parse_plan(doc)
        if catalogue:
            check_plan(plan, catalog())
    return ei.value


def test_bad_ties_are_refused_naming_the_field():
    doc = cavity_doc()
    doc["walls"][0]["ties"] = {"to": "C"}
    e = _err(doc)
    assert e.code == "unknown_tie_partner" and e.path == "walls[0].ties.to[0]" and "'C'" in e.message
    doc = cavity_doc()
    doc["walls"][1]["end"] = [3000, 700]
    e = _err(doc)
    assert e.code == "tie_not_parallel" and e.path == "walls[0].ties.to[0]" and "not parallel" in e.message
    doc = cavity_doc()
    doc["walls"][1]["start"], doc["walls"][1]["end"] = [4000, 177.5], [6000, 177.5]
    assert _err(doc).code == "tie_not_facing"
    doc = cavity_doc(centres=80)
    assert _err(doc).code == "tie_leaves_intersect"
    e = _err(cavity_doc(centres=500))
    assert e.code == "tie_cavity_too_wide" and "300 mm" in e.message and e.path == "walls[0].ties.to[0]"
    doc = cavity_doc()
    doc["walls"][0]["ties"] = {"to": "A"}
    assert _err(doc).path == "walls[0].ties.to[0]"
    doc = plan_doc([{"id": "V", "start": [0, 0], "end": [3000, 0], "height": 1200, "ties": {"kind": "veneer", "side": "left"}}])
    e = _err(doc)
    assert e.code == "missing_field" and e.path == "walls[0].ties.cavity"
    doc["walls"][0]["ties"] = {"kind": "veneer", "cavity": 50, "side": "left", "to": ["V"]}
    assert _err(doc).path == "walls[0].ties.to"
    doc["walls"][0]["ties"] = {"kind": "veneer", "cavity": 50, "side": "up"}
    assert _err(doc).path == "walls[0].ties.side"
    doc["walls"][0]["ties"] = {"kind": "cavity"}
    assert _err(doc).path == "walls[0].ties.to"
    doc["walls"][0]["ties"] = {"to": ["B"], "gap": 3}
    assert _err(doc).path == "walls[0].ties.gap"
    doc = cavity_doc()
    doc["walls"].append({"id": "C", "start": [0, -177.5], "end": [3000, -177.5], "height": 1200})
    doc["walls"][0]["ties"] = {"to": ["B", "C"]}  # B on the left, C on the right: three leaves
    e = _err(doc)
    assert e.path == "walls[0].ties.to[1]" and "two leaves" in e.message
    doc["walls"][0]["ties"] = {"to": ["B"]}
    doc["walls"][2]["ties"] = {"to": ["A"]}  # C tied to A, A to B: chained across three lines
    e = _err(doc)
    assert e.path.endswith(".ties") and "two leaves" in e.message


def test_program_sets_each_tie_after_its_course_before_the_next():
    """The site program: a set_tie task right after the bricks under it in the first leaf to
    reach it, before any brick over it in either leaf."""
    from motion.robot import load_robot

    from kbts.pipeline import run_plan
    from kbts.program import Place, SetTie

    plan = parse_plan(cavity_doc(length=2400, height=750))
    check_plan(plan, catalog())
    out = run_plan(plan, catalog(), robot=load_robot())
    at = {t.brick: k for k, t in enumerate(out.program.tasks) if isinstance(t, Place)}
    sets = {t.tie: k for k, t in enumerate(out.program.tasks) if isinstance(t, SetTie)}
    assert len(sets) == len(out.layout.ties) > 0
    for tie in out.layout.ties:
        k = sets[tie.id]
        done = [all(at[b] < k for b in under) for under in tie.under]
        assert any(done)  # one leaf's course under it is laid
        assert all(at[b] > k for over in tie.over for b in over)  # nothing laid over it yet
    doc = out.document
    tasks = [t for t in doc["program"] if t["task"] == "set_tie"]
    assert len(tasks) == len(sets) and tasks[0]["by"] == "crew" and len(tasks[0]["courses"]) == 2
    json.dumps(doc)


from hypothesis import HealthCheck, given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402


@st.composite
def cavity_plans(draw):
    """Random two-leaf cavity walls (brick-brick or brick-block, 50 to 150 mm cavities) with up
    to two openings in both leaves."""
    length = draw(st.integers(1500, 9000))
    height = draw(st.sampled_from([750, 1200, 1650, 2250, 2700]))
    block = draw(st.booleans())
    cavity = draw(st.integers(50, 150))
    thick_b = 100 if block else 102.5
    ops, at = [], 600
    for k in range(draw(st.integers(0, 2))):
        w = draw(st.integers(600, 1200))
        if at + w + 600 > length:
            break
        door = draw(st.booleans())
        sill = 0 if door else draw(st.sampled_from([450, 600, 900]))
        head = draw(st.sampled_from([h for h in (1350, 1500, 2100) if sill + 300 <= h <= height - 150] or [None]))
        if head is None:
            break
        ops.append({"id": f"O{k}", "kind": "door" if door else "window", "offset": at, "width": w, "sill": sill,
                    "head": head})
        at += w + draw(st.integers(300, 1500))
    return cavity_doc(length=length, height=height, centres=51.25 + cavity + thick_b / 2, openings=ops,
                      brick_b=BLOCK if block else UK, thick_b=thick_b)


@settings(max_examples=15, deadline=None, derandomize=True, suppress_health_check=[HealthCheck.too_slow])
@given(cavity_plans())
def test_every_tie_lies_in_both_leaves_bed_joints(doc):
    """Any cavity wall: each tie between a course and the next in both leaves, on masonry at its
    place in both (checked on the bricks, not through the module), the two leaves' joints at
    most the rule's 10 mm apart there; no two ties of a row nearer than 225 mm; within the leaves."""
    plan, layout = lay(doc)
    t = layout.bricks
    top, bot = t.z + t.height / 2, t.z - t.height / 2
    length = plan.walls[0].length
    for tie in layout.ties:
        assert -1e-9 <= tie.s <= length + 1e-9
        joints = []
        for wall, k in zip(tie.walls, tie.courses):
            near = (t.wall == wall) & (np.abs(t.x - tie.s) <= t.along / 2 + 0.011)
            under, over = near & (t.course == k), near & (t.course == k + 1)
            assert np.any(under) and np.any(over), (tie.id, wall, k)
            joints.append((top[under].max() + bot[over].min()) / 2)
        assert abs(joints[0] - joints[1]) <= 0.010 + 1e-6
    for z, ts in by_row(layout.ties).items():
        xs = [x.s for x in ts]
        assert all(b - a >= 0.225 - 1e-6 for a, b in zip(xs, xs[1:]))
    n, area = len(layout.ties), layout.masonry["wall_ties"][0]["area_m2"]
    assert n == layout.quantities.get("wall_ties", {}).get("total", 0)
    if n:
        assert n / area >= 1.0  # never far below the rule's 2.47 (the gauges may meet rarely)
