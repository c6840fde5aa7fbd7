"""English bond one and a half bricks thick (issue 14 item 1): 327.5 mm UK and 365 mm NF walls
laid in two bands per course (kbts.bond_bands), hand-checked golden walls, properties over
lengths, heights and openings, L corners and T-junctions, the refusal of other junctions, and
the IFC path choosing the bond."""
from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

sys.path.insert(0, str(Path(__file__).resolve().parent))
from test_layout_invariants import (catalog, check_cuts, check_en_laps_warned, check_envelope, check_no_intrusion,  # noqa: E402
                                    check_no_overlap, check_supported, lay)

from kbts import bond_bands  # noqa: E402
from kbts.errors import LayoutError, PlanError  # noqa: E402
from kbts.masonry_checks import PLAN_NOTICES  # noqa: E402
from kbts.masonry_choice import choose_masonry  # noqa: E402
from kbts.spec import check_plan, parse_plan  # noqa: E402
from tests.slow_properties import examples  # noqa: E402

TOL_MM = 1e-3  # [mm] lengths compared in millimetres
TOL_M = 1e-6  # [m]
UK = ("uk-215x102.5x65", 215.0, 102.5, 65.0, 10.0, 327.5)  # id, l, w, h, bed joint, thickness [mm]
DE = ("de-nf-240x115x71", 240.0, 115.0, 71.0, 12.0, 365.0)
SETTINGS = dict(max_examples=20, deadline=None, derandomize=True,
                suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])
# the properties that lay walls with openings, rooms and T-junctions (up to ~5 s an example on
# the CI machine): fewer examples in the suite, the 20 in benchmarks/bench_properties.py
SLOW = {**SETTINGS, "max_examples": examples(suite=6, full=20)}
SLOWER = {**SETTINGS, "max_examples": examples(suite=4, full=20)}  # rooms and T-junctions


def _plan(length, height, brick=UK, openings=(), walls=None):
    bid, _, _, _, bed, t = brick
    return {"schema": "wallbuilder/plan@1", "name": "one and a half", "units": "mm",
            "defaults": {"brick": bid, "mortar": "m4", "bond": "english", "thickness": t,
                         "bed_joint": bed, "head_joint": 10, "head_joint_tolerance": 2},
            "walls": walls or [{"id": "W", "start": [0, 0], "end": [length, 0], "height": height,
                                "openings": list(openings)}]}


def _bands(layout, course):
    """{across centre [mm]: sorted piece lengths along [mm]} of one course."""
    t = layout.bricks
    sel = t.course == course
    oc = np.round((t.o0 + t.o1) / 2 * 1e3, 2)
    out = {}
    for o in np.unique(oc[sel]):
        s = sel & (oc == o)
        out[float(o)] = [round(float(x), 2) for x in ((t.s1 - t.s0)[s] * 1e3)[np.argsort(t.s0[s])]]
    return out


def check_collar_joints(plan, layout) -> None:
    """Each course has two bands across the wall whose depths add up to the thickness with one
    joint between them, and consecutive courses have their collar joints in different places."""
    t = layout.bricks
    w = plan.walls[0]
    collars = {}
    for k in np.unique(t.course):
        sel = t.course == k
        o0 = np.unique(np.round(t.o0[sel], 6))
        o1 = np.unique(np.round(t.o1[sel], 6))
        assert len(o0) == 2 and len(o1) == 2, f"course {k}: not two bands"
        assert o0[0] == pytest.approx(-w.thickness / 2, abs=TOL_M) and o1[1] == pytest.approx(w.thickness / 2, abs=TOL_M)
        assert o0[1] - o1[0] == pytest.approx(w.head_joint, abs=TOL_M)  # the collar joint
        collars[int(k)] = (o1[0] + o0[1]) / 2
    for k in collars:
        if k + 1 in collars:
            assert abs(collars[k] - collars[k + 1]) > w.head_joint, f"collar joint through courses {k} and {k + 1}"


def check_rules(plan, layout) -> None:
    check_no_overlap(plan, layout)
    check_no_intrusion(plan, layout)
    check_supported(plan, layout)
    check_envelope(plan, layout)
    check_cuts(plan, layout)
    check_en_laps_warned(plan, layout)
    check_collar_joints(plan, layout)
    broken = [m for m in layout.warnings if not m.startswith(PLAN_NOTICES)
              and "perpends less than a quarter brick apart" not in m and "lap the course below by less than" not in m]
    assert not broken, broken


# ------------------------------------------------------------------ golden, hand-checked walls

def test_uk_wall_of_ten_modules_is_laid_as_counted_by_hand():
    """2240 mm = 10 x 225 - 10, 600 mm = 8 courses of 75 mm. Per two courses by hand: course A
    front: 3/4 bat, 8 whole, a half bat where the grids from both ends meet, 3/4 bat (11);
    back: closer, 19 headers, closer (21); course B front: 20 headers; back: 10 whole. 62 per
    two courses, 248 in all; no cut, every perpend a quarter brick (56.25 mm) from the next."""
    plan, layout = lay(_plan(2240, 600))
    check_rules(plan, layout)
    q = layout.quantities["bricks"]["uk-215x102.5x65"]
    assert q == {"full": 72, "half": 4, "three_quarter": 8, "quarter": 8, "header": 156, "cut": 0, "total": 248}
    assert layout.quantities["cuts"]["count"] == 0
    assert layout.warnings == []
    a, b = _bands(layout, 1), _bands(layout, 2)
    front_a, back_a = a[-112.5], a[56.25]  # centres across: -327.5/2 + 102.5/2, 327.5/2 - 215/2
    front_b, back_b = b[-56.25], b[112.5]
    assert front_a[0] == pytest.approx(158.75) and front_a[-1] == pytest.approx(158.75)  # three-quarter bats
    assert sorted(front_a).count(102.5) == 1 and len(front_a) == 11
    assert back_a[0] == pytest.approx(46.25) and back_a[-1] == pytest.approx(46.25) and len(back_a) == 21
    assert front_b == [102.5] * 20 and back_b == [215.0] * 10
    assert layout.masonry["min_lap_mm"] == pytest.approx(56.2, abs=0.1)


def test_german_nf_wall_of_fifteen_modules_is_laid_as_counted_by_hand():
    """3740 mm = 15 x 250 - 10, 1000 mm with 12 mm beds = 12 courses of 83 mm. Per two courses:
    3/4 + 13 whole + half + 3/4 (16), 2 closers + 29 headers (31), 30 headers, 15 whole: 92;
    552 in all, no cut."""
    plan, layout = lay(_plan(3740, 1000, DE))
    check_rules(plan, layout)
    q = layout.quantities["bricks"]["de-nf-240x115x71"]
    assert q == {"full": 168, "half": 6, "three_quarter": 12, "quarter": 12, "header": 354, "cut": 0, "total": 552}
    assert layout.masonry["min_lap_mm"] == pytest.approx(62.5, abs=0.1)  # (240 + 10) / 4


@pytest.mark.parametrize("brick,per_m2", [(UK, 177.78), (DE, 144.58)])
def test_bricks_per_square_metre_match_the_hand_count(brick, per_m2):
    """3 / ((l + j)(h + bed)): UK 3 / (0.225 x 0.075) = 177.8, NF 3 / (0.25 x 0.083) = 144.6
    whole-brick equivalents per m^2 of wall face (the pieces' volume over a brick's)."""
    _, l, w, h, bed, _ = brick
    assert bond_bands.bricks_per_m2(l * 1e-3, w * 1e-3, h * 1e-3, bed * 1e-3, 0.010) == pytest.approx(per_m2, rel=1e-3)
    n = 16
    length = n * (l + 10) - 10
    plan, layout = lay(_plan(length, 1200, brick))
    t = layout.bricks
    equiv = float(np.sum(t.along * t.across) / (l * w * 1e-6))
    area = length * 1e-3 * layout.walls[0].built_height
    assert equiv / area == pytest.approx(per_m2, rel=0.01)


def test_mortar_counts_one_collar_joint_per_course():
    plan, layout = lay(_plan(2240, 600))
    t = layout.bricks
    j, bed = 0.010, 0.010
    beds_and_heads = float(np.sum((t.along + j) * t.across * (t.height + bed) - t.along * t.across * t.height))
    collar = float(np.sum(t.along[~t.header])) * j * (0.065 + bed)
    assert layout.quantities["mortar_m3"] == pytest.approx(beds_and_heads + collar, abs=1e-6)


def test_door_in_a_uk_wall_gets_the_lintel_pair_and_keeps_the_rules():
    doc = _plan(3000, 1200, openings=[{"id": "D1", "kind": "door", "offset": 1050, "width": 900, "head": 975}])
    plan, layout = lay(doc)
    check_rules(plan, layout)
    ((lid, n),) = layout.quantities["lintels"].items()
    assert n == 1 and lid.startswith("uk-pc-pair-327x65-")  # 215 x 65 and 100 x 65 side by side
    lt = layout.lintels[0]
    assert lt.width == pytest.approx(0.3275)


def test_window_in_a_german_wall_gets_two_flachstuerze_side_by_side():
    doc = _plan(3740, 1500, DE, openings=[{"id": "F1", "offset": 1245, "width": 1010, "sill": 415, "head": 1162}])
    plan, layout = lay(doc)
    check_rules(plan, layout)
    ((lid, n),) = layout.quantities["lintels"].items()
    assert n == 1 and lid.startswith("de-flachsturz-pair-365x71-")
    assert "side by side" in catalog().lintels[lid].name


# ------------------------------------------------------------------ properties

@st.composite
def banded_walls(draw):
    brick = draw(st.sampled_from([UK, DE]))
    _, l, w, h, bed, t = brick
    m = l + 10
    if draw(st.booleans()):
        length = draw(st.integers(5, 24)) * m / 2 - 10  # on the header module
    else:
        length = round(draw(st.floats(1200, 6000)), 1)
    height = round(draw(st.floats(300, 2400)), 1)
    ops = []
    pos = 650.0
    for i in range(draw(st.integers(0, 2))):
        width = round(draw(st.floats(450, 1300)), 1)
        gap = round(draw(st.floats(0, 1200)), 1)
        if pos + gap + width > length - 650 or height < 1100:
            break
        door = draw(st.booleans())
        sill = 0.0 if door else round(draw(st.floats(150, 600)), 1)
        head = round(draw(st.floats(sill + 400, height - 350)), 1)
        ops.append({"id": f"O{i}", "kind": "door" if door else "window", "offset": pos + gap, "width": width,
                    "sill": sill, "head": head})
        pos += gap + width + 900
    return _plan(length, height, brick, ops)


@settings(**SLOW)
@given(banded_walls())
def test_one_and_a_half_brick_walls_obey_the_rules(doc):
    plan, layout = lay(doc)
    check_rules(plan, layout)
    w = plan.walls[0]
    b = catalog().brick(w.brick)
    # every brick is one of the two bands' units: stretchers w deep, headers l deep
    t = layout.bricks
    assert np.allclose(t.across[~t.header], b.width) and np.allclose(t.across[t.header], b.length)


@settings(**SETTINGS)
@given(st.integers(5, 20), st.sampled_from([UK, DE]))
def test_walls_on_the_module_meet_the_quarter_lap_everywhere(n, brick):
    _, l, _, _, _, _ = brick
    plan, layout = lay(_plan(n * (l + 10) / 2 - 10, 900, brick))
    check_rules(plan, layout)
    assert layout.warnings == []
    assert layout.masonry["min_lap_mm"] >= (l + 10) / 4 - 1.0  # within the fitted joint's millimetre
    assert layout.quantities["cuts"]["count"] == 0


# ------------------------------------------------------------------ plan checks, junctions

def test_thickness_check_names_one_and_a_half_bricks():
    doc = _plan(2240, 600)
    doc["defaults"]["thickness"] = 300
    with pytest.raises(PlanError) as ei:
        check_plan(parse_plan(doc), catalog())
    assert ei.value.code == "bond_thickness" and "327.5 mm" in ei.value.message


@pytest.mark.parametrize("walls,kind", [
    ([{"id": "A", "start": [0, 0], "end": [3000, 0], "height": 600},
      {"id": "B", "start": [1500, 0], "end": [1500, 2000], "height": 600, "thickness": 215}], "T-junction"),
    ([{"id": "A", "start": [0, 0], "end": [3000, 0], "height": 600},
      {"id": "B", "start": [1500, -1500], "end": [1500, 1500], "height": 600}], "crossing"),
    ([{"id": "A", "start": [0, 0], "end": [3000, 0], "height": 600},
      {"id": "B", "start": [3000, 0], "end": [3000, 2000], "height": 600, "bond": "stretcher",
       "thickness": 102.5}], "corner"),
])
def test_junctions_of_the_bond_are_refused_naming_both_walls(walls, kind):
    plan = parse_plan(_plan(0, 0, walls=walls))
    check_plan(plan, catalog())
    from kbts.layout import layout_plan
    with pytest.raises(LayoutError) as ei:
        layout_plan(plan, catalog())
    msg = ei.value.message
    assert ei.value.code == "bond_junction" and "'A'" in msg and "'B'" in msg and kind in msg
    assert "one and a half bricks" in msg


def _room(x, y, height, brick=UK, walls="ABCD"):
    pts = [(0, 0), (x, 0), (x, y), (0, y)]
    ws = [{"id": n, "start": list(pts[i]), "end": list(pts[(i + 1) % 4]), "height": height}
          for i, n in enumerate("ABCD") if n in walls]
    return _plan(0, 0, brick, walls=ws)


def check_junction_rules(plan, layout) -> None:
    check_no_overlap(plan, layout)
    check_supported(plan, layout)
    check_cuts(plan, layout)
    check_en_laps_warned(plan, layout)
    broken = [m for m in layout.warnings if not m.startswith(PLAN_NOTICES)
              and "perpends less than a quarter brick apart" not in m and "lap the course below by less than" not in m]
    assert not broken, broken


def test_l_corner_on_the_module_is_laid_without_cuts_or_warnings():
    """Centre lines 2976.25 and 1963.75 mm: from each free end to the other wall's outer face
    plus a joint, 28 and 19 header pitches (112.5 mm). Each wall passes through the corner in
    its front-stretcher courses (three-quarter bat and closer at the quoin) and stops a joint
    short of the other's inner face in the others (whole header and half bat)."""
    doc = _plan(0, 0, walls=[{"id": "A", "start": [0, 0], "end": [2976.25, 0], "height": 600},
                             {"id": "B", "start": [2976.25, 0], "end": [2976.25, 1963.75], "height": 600}])
    plan, layout = lay(doc)
    check_junction_rules(plan, layout)
    assert layout.warnings == [] and layout.quantities["cuts"]["count"] == 0
    assert layout.masonry["min_lap_mm"] >= 40.0
    t = layout.bricks
    a1 = (t.wall == "A") & (t.course == 1)
    a2 = (t.wall == "A") & (t.course == 2)
    assert np.max(t.s1[a1]) == pytest.approx(2.976250 + 0.16375)  # through to B's outer face
    assert np.max(t.s1[a2]) == pytest.approx(2.976250 - 0.16375 - 0.010)  # a joint short of B's inner face
    quoin = a1 & np.isclose(t.s1, 3.14, atol=TOL_M)
    assert sorted(np.round(t.along[quoin] * 1e3, 2).tolist()) == [46.25, 158.75]  # closer, three-quarter bat


@pytest.mark.parametrize("x,y,brick,clean", [(3150, 2025, UK, True), (3100, 2000, UK, False), (3750, 2500, DE, True),
                                             (4000, 3000, DE, False)])
def test_rooms_of_the_bond_interlock_at_their_corners(x, y, brick, clean):
    """Four walls, bonded at four L corners: no overlaps, supported, no piece under the minimum
    cut, laps met or warned; on the module (centre-line lengths a whole number of header
    pitches) with no cut and no warning."""
    plan, layout = lay(_room(x, y, 600, brick))
    check_junction_rules(plan, layout)
    if clean:
        assert layout.warnings == [] and layout.quantities["cuts"]["count"] == 0


@settings(**SLOWER)
@given(st.floats(1500, 5000), st.floats(1500, 4000), st.floats(300, 1500), st.sampled_from([UK, DE]),
       st.sampled_from(["AB", "ABC", "ABCD"]))
def test_corners_of_the_bond_obey_the_rules(x, y, h, brick, walls):
    plan, layout = lay(_room(round(x, 1), round(y, 1), round(h, 1), brick, walls))
    check_junction_rules(plan, layout)


def test_t_junction_on_the_module_is_laid_without_cuts_or_warnings():
    """Through wall 3927.5 mm (35 header pitches less a joint), stem at 2020 mm so the faces of
    its gap (2020 -+ 168.75) lie a quarter brick from the joints of the courses above and below;
    stem 1963.75 mm set out from the through wall's far face like a corner."""
    doc = _plan(0, 0, walls=[{"id": "A", "start": [0, 0], "end": [3927.5, 0], "height": 600},
                             {"id": "B", "start": [2020, 0], "end": [2020, 1963.75], "height": 600}])
    plan, layout = lay(doc)
    check_junction_rules(plan, layout)
    assert layout.warnings == [] and layout.quantities["cuts"]["count"] == 0
    assert layout.masonry["min_lap_mm"] >= 40.0
    t = layout.bricks
    stem = t.wall == "B"
    reach = [float(np.min(t.s0[stem & (t.course == k)])) for k in (1, 2)]
    assert sorted(reach) == pytest.approx([-0.16375, 0.16375 + 0.010])  # to A's far face, or a joint off its near face


@settings(**SLOWER)
@given(st.floats(3000, 6000), st.floats(0.3, 0.7), st.floats(1200, 3000), st.floats(300, 1500), st.sampled_from([UK, DE]))
def test_t_junctions_of_the_bond_obey_the_rules(x, f, y, h, brick):
    s = round(x * f, 1)
    doc = _plan(0, 0, brick, walls=[{"id": "A", "start": [0, 0], "end": [round(x, 1), 0], "height": round(h, 1)},
                                    {"id": "B", "start": [s, 0], "end": [s, round(y, 1)], "height": round(h, 1)}])
    plan, layout = lay(doc)
    check_junction_rules(plan, layout)


def test_a_one_brick_wall_meeting_a_thick_one_is_refused_too():
    doc = _plan(0, 0, walls=[{"id": "A", "start": [0, 0], "end": [3000, 0], "height": 600},
                             {"id": "B", "start": [3000, 0], "end": [3000, 2000], "height": 600, "thickness": 215}])
    plan = parse_plan(doc)
    check_plan(plan, catalog())
    from kbts.layout import layout_plan
    with pytest.raises(LayoutError) as ei:
        layout_plan(plan, catalog())
    assert ei.value.code == "bond_junction" and "'A'" in ei.value.message


# ------------------------------------------------------------------ choice and import

@pytest.mark.parametrize("thickness,family,brick,rule,laid", [
    (0.3275, "clay", None, "uk-clay-327-english-1.5", 0.3275),
    (0.330, None, None, "uk-clay-327-english-1.5", 0.3275),  # unknown material: the default family
    (0.365, "clay", "de-nf-240x115x71", "de-clay-365-nf-english-1.5", 0.365),
])
def test_leaf_rules_choose_the_bond(thickness, family, brick, rule, laid):
    choice, why = choose_masonry(thickness, family, catalog(), brick=brick)
    assert choice is not None and choice.rule == rule and rule in why
    assert choice.bond == "english" and choice.thickness == pytest.approx(laid)


def test_a_365_clay_leaf_without_a_named_brick_keeps_the_monolithic_block():
    choice, _ = choose_masonry(0.365, "clay", catalog())
    assert choice.rule == "de-clay-365-12df-stretcher"


def test_catalogue_units_of_brick_format_get_a_one_and_a_half_brick_rule():
    from kbts.masonry_choice import catalogue_rules, load_knowledge
    from dataclasses import replace
    cat = catalog()
    extra = replace(cat.brick("uk-215x102.5x65"), id="my-brick", name="My clay brick")
    small = type(cat)(bricks={"my-brick": extra}, mortars=cat.mortars, pallets={}, lintels={}, rules={})
    ids = {r.id: r for r in catalogue_rules(small, load_knowledge())}
    assert ids["catalogue:my-brick:english-1.5"].thickness == pytest.approx(0.3275)


@pytest.mark.parametrize("thickness,material,material_map,brick,rule", [
    (0.3275, "Brick, Common", None, "uk-215x102.5x65", "uk-clay-327-english-1.5"),
    (0.365, "Vollziegel NF", {"*vollziegel*": "de-nf-240x115x71"}, "de-nf-240x115x71", "de-clay-365-nf-english-1.5"),
])
def test_ifc_wall_of_that_thickness_is_laid_in_the_bond(thickness, material, material_map, brick, rule):
    from kbts.importers.ifc import read_ifc_full
    from tests.kbts.ifc_models import Model
    from kbts.layout import layout_plan

    m = Model()
    m.wall("Solid", (0, 0), (3.5, 0), 1.0, [(material, thickness)])
    options = {"material_map": material_map} if material_map else {}
    doc, warnings, summary = read_ifc_full(m.bytes(), "t.ifc", **options)
    (w,) = doc["walls"]
    assert w["bond"] == "english" and w["brick"] == brick
    assert w["thickness"] == pytest.approx(thickness * (1000.0 if doc.get("units") == "mm" else 1.0))
    assert rule in repr(summary) or rule in repr(doc) or any(rule in x for x in warnings)
    plan = parse_plan(doc)
    check_plan(plan, catalog())
    layout = layout_plan(plan, catalog())
    check_no_overlap(plan, layout)
    check_supported(plan, layout)
    assert len(np.unique(np.round(layout.bricks.across, 6))) == 2  # both bands' units


def test_window_set_out_on_the_bond_has_stop_end_reveals():
    """A window whose reveals fall where the bond's stop ends fall (left reveal 327.5 + 3 x 225,
    right reveal 9 x 225 from the wall's start) is built with the stop ends' own pieces in the
    piers; only the course under the sill, which runs on under the window, has perpends at the
    reveal lines (warned with the figure)."""
    doc = _plan(3590, 1800, openings=[{"id": "O", "offset": 1002.5, "width": 1022.5, "sill": 450, "head": 1200}])
    plan, layout = lay(doc)
    check_rules(plan, layout)
    assert layout.quantities["cuts"]["count"] <= 4
    courses = {int(m.split("course ")[1].split(":")[0]) for m in layout.warnings if "course " in m.split(":")[0]}
    assert courses <= {6}, layout.warnings  # course 6 is the last under the sill (450 / 75)
    t = layout.bricks
    pier = (t.course > 6) & (t.course < 17) & (t.s1 > 0.9) & (t.s0 < 2.2)
    assert np.all(np.isin(t.kind[pier], [0, 1, 2, 3, 4]))  # no cut in the piers beside the window
