"""Oblique junctions (issue 14): butts and L corners at any angle are laid on the skew.

The walls must fill their real footprint (the butting wall up to the other's face, the mitred L
of two walls) with no overlapping bricks, across walls too; no piece shorter than the minimum
cut; every brick above the first course resting on bricks under it. The true footprints are
built here independently of the layout (from the drawn centre lines and thicknesses), with
shapely. Plans are JSON documents, and one IFC model read by the importer.
"""
from __future__ import annotations

import math

import numpy as np
import pytest
import shapely
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from kbts.catalog import Catalog
from kbts.errors import PlanError
from kbts.importers.layout_check import laid_volume, overlapping_pairs
from kbts.layout import layout_plan
from kbts.skew import is_cut, outlines
from kbts.spec import check_plan, parse_plan

TOL_OUTSIDE = 1.5e-3  # [m] a brick may stand this far past the true footprint (rounding, joints)
# laid volume (bricks with their head and bed joints) against footprint x built height: the
# butt joint and a half-brick wall's end joints are within 2 %; one-brick walls lose their
# 10 mm collar joint in the stretcher courses (about 2.3 %) besides
TOL_VOLUME = {"stretcher": 0.02, "english": 0.045}


@pytest.fixture(scope="module")
def catalog():
    return Catalog.from_seed()


_CAT = Catalog.from_seed()


def _plan(walls, bond="stretcher"):
    t = 102.5 if bond == "stretcher" else 215
    for w in walls:
        w.setdefault("base_z", 0)
        w.setdefault("height", 600)
    return parse_plan({"schema": "wallbuilder/plan@1", "name": "skew", "units": "mm",
                       "defaults": {"brick": "uk-215x102.5x65", "mortar": "m4", "bond": bond, "thickness": t,
                                    "bed_joint": 10, "head_joint": 10, "head_joint_tolerance": 2},
                       "walls": walls})


def _strip(p, q, t):
    """A wall's rectangle from centre line p -> q [mm], thickness t [mm], in m."""
    return shapely.LineString([np.asarray(p, float) / 1e3, np.asarray(q, float) / 1e3]).buffer(
        t / 2e3, cap_style="flat")


def _lines_meet(p, u, q, v):
    s = np.linalg.solve(np.array([u, -v]).T, q - p)
    return p + s[0] * u


def _mitred_l(a0, x, b1, t):
    """The mitred L of walls a0 -> x -> b1 (m), both t thick (m): a polygon."""
    a0, x, b1 = (np.asarray(p, float) for p in (a0, x, b1))
    ua, ub = (x - a0) / np.linalg.norm(x - a0), (b1 - x) / np.linalg.norm(b1 - x)
    na, nb = np.array([-ua[1], ua[0]]), np.array([-ub[1], ub[0]])
    h = t / 2
    left = _lines_meet(a0 + na * h, ua, x + nb * h, ub)
    right = _lines_meet(a0 - na * h, ua, x - nb * h, ub)
    return shapely.Polygon([a0 + na * h, left, b1 + nb * h, b1 - nb * h, right, a0 - na * h])


def _check(plan, layout, footprint, bond):
    t = layout.bricks
    assert overlapping_pairs(t) == 0
    polys = [shapely.Polygon(p) for p in outlines(t, range(len(t)))]
    grown = footprint.buffer(TOL_OUTSIDE)
    outside = [t.id[i] for i, p in enumerate(polys) if not grown.contains(p)]
    assert not outside, outside[:5]
    height = max(layout.built_height.values())
    ratio = laid_volume(t, plan) / (footprint.area * height)
    assert abs(ratio - 1) <= TOL_VOLUME[bond], ratio
    skew = is_cut(t.cut, len(t))
    assert skew.any()
    # the minimum cut: every skew piece keeps a side at least the brick's shortest cut
    b = _CAT.brick("uk-215x102.5x65")
    long_side = np.maximum(t.along, t.across)
    assert np.all(long_side[skew] >= b.min_cut_fraction * b.length - 1e-6)
    # supports: every brick above course 1 rests on what is under it
    assert np.all(t.support_fraction[t.course > 1] > 0)
    return ratio


@settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(angle=st.floats(12, 88), length=st.floats(700, 2500), bond=st.sampled_from(["stretcher", "english"]),
       flip=st.booleans())
def test_oblique_butt_fills_the_wedge(angle, length, bond, flip):
    """A wall butting at ``angle`` degrees against another's side (its centre line drawn to
    the other's): it ends a joint off the face, its units cut on the skew to it."""
    a = math.radians(180 - angle if flip else angle)
    t = 102.5 if bond == "stretcher" else 215
    foot = (1500, 0)
    far = (foot[0] + length * math.cos(a), length * math.sin(a))
    plan = _plan([{"id": "A", "start": [0, 0], "end": [4000, 0]}, {"id": "B", "start": list(far), "end": list(foot)}],
                 bond)
    layout = layout_plan(plan, _CAT)
    wall_a = _strip((0, 0), (4000, 0), t)
    wall_b = _strip(far, foot, t).difference(_strip((-10000, 0), (10000, 0), t))  # up to A's face
    _check(plan, layout, wall_a.union(wall_b), bond)


@settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(angle=st.floats(15, 88), length=st.floats(700, 2500), bond=st.sampled_from(["stretcher", "english"]),
       left=st.booleans())
def test_oblique_l_corner_fills_the_mitred_footprint(angle, length, bond, left):
    """Two walls meeting end to end at ``angle`` degrees off straight on: together they fill
    the mitred L of their centre lines."""
    a = math.radians(angle if left else -angle)
    t = 102.5 if bond == "stretcher" else 215
    end = (length * math.cos(a), length * math.sin(a))
    plan = _plan([{"id": "A", "start": [-3000, 0], "end": [0, 0]}, {"id": "B", "start": [0, 0], "end": list(end)}],
                 bond)
    layout = layout_plan(plan, _CAT)
    _check(plan, layout, _mitred_l((-3.0, 0.0), (0.0, 0.0), (end[0] / 1e3, end[1] / 1e3), t / 1e3), bond)


@pytest.mark.parametrize("angle", [30, 45, 60, 75])
def test_butt_drawn_to_the_face_is_cut_on_the_skew(angle):
    """A wall drawn to the other's face (as an importer leaves a butt joint) ends on a line
    parallel to that face, not square: the wedge is laid."""
    a = math.radians(angle)
    t = 102.5
    d = (t / 2 + 10) / math.sin(a)  # from the axis crossing back to the face + joint, along B
    foot = (1500 + d * math.cos(a), d * math.sin(a))
    far = (1500 + 1500 * math.cos(a), 1500 * math.sin(a))
    plan = _plan([{"id": "A", "start": [0, 0], "end": [4000, 0]}, {"id": "B", "start": list(far), "end": list(foot)}])
    layout = layout_plan(plan, _CAT)
    (sk,) = [e.skew for r in layout.runs for e in r.ends if e.skew is not None]
    assert abs(abs(sk.k) - 1 / math.tan(a)) < 1e-6
    wall_b = _strip(far, (1500, 0), t).difference(_strip((-10000, 0), (10000, 0), t))
    _check(plan, layout, _strip((0, 0), (4000, 0), t).union(wall_b), "stretcher")


def test_oblique_crossing_is_still_refused():
    plan = _plan([{"id": "A", "start": [0, 0], "end": [3000, 0]}, {"id": "B", "start": [1000, -1000], "end": [2000, 1000]}])
    with pytest.raises(Exception) as e:
        layout_plan(plan, _CAT)
    assert getattr(e.value, "code", "") == "walls_cross"


def test_skew_cuts_go_to_the_cut_list_with_their_angle():
    a = math.radians(45)
    plan = _plan([{"id": "A", "start": [-3000, 0], "end": [0, 0]},
                  {"id": "B", "start": [0, 0], "end": [2000 * math.cos(a), 2000 * math.sin(a)]}])
    layout = layout_plan(plan, _CAT)
    skew = layout.quantities["cuts"]["skew"]
    assert skew["count"] == int(is_cut(layout.bricks.cut, len(layout.bricks)).sum()) > 0
    assert all(abs(float(k.split("deg")[0].split("@")[-1]) - 45) < 0.6 for k in skew["sizes_mm"])


# ---------------------------------------------------------------------------------------------
# short walls (a pier, a short return): laid with cut units down to the minimum cut


def _wall_bricks(layout, wid):
    t = layout.bricks
    return t.along[np.asarray(t.wall) == wid], t.course[np.asarray(t.wall) == wid]


@pytest.mark.parametrize("length", [60, 100, 150, 200])
def test_free_short_wall_is_laid_with_cut_units(length):
    plan = _plan([{"id": "P", "start": [0, 0], "end": [length, 0]}])
    check_plan(plan, _CAT)
    layout = layout_plan(plan, _CAT)
    along, course = _wall_bricks(layout, "P")
    assert len(np.unique(course)) == max(layout.walls[0].courses, 1) and np.allclose(along, length / 1e3, atol=1e-6)


def test_wall_below_the_minimum_cut_is_refused_naming_the_wall_and_figures():
    plan = _plan([{"id": "P", "start": [0, 0], "end": [40, 0]}])
    with pytest.raises(PlanError) as e:
        check_plan(plan, _CAT)
    assert e.value.code == "wall_too_short" and e.value.path == "walls[0].end"
    assert "'P'" in str(e.value) and "40 mm" in str(e.value) and "53.75 mm" in str(e.value)


@pytest.mark.parametrize("shape", ["U", "Z", "H"])
@pytest.mark.parametrize("length", [150, 180, 200])
def test_short_return_between_two_walls_is_bonded_and_fills_every_course(shape, length):
    """A short wall between two others, shorter than a brick: at corners (U, Z) or as a stem
    between two walls (H), every course is laid, with no gap and no overlap."""
    if shape == "U":
        walls = [{"id": "A", "start": [0, 2000], "end": [0, 0]}, {"id": "P", "start": [0, 0], "end": [length, 0]},
                 {"id": "C", "start": [length, 0], "end": [length, 2000]}]
    elif shape == "Z":
        walls = [{"id": "A", "start": [-2000, 0], "end": [0, 0]}, {"id": "P", "start": [0, 0], "end": [0, length]},
                 {"id": "C", "start": [0, length], "end": [2000, length]}]
    else:
        walls = [{"id": "A", "start": [0, -1000], "end": [0, 1000]}, {"id": "P", "start": [0, 0], "end": [length, 0]},
                 {"id": "C", "start": [length, -1000], "end": [length, 1000]}]
    if shape == "U" and length < 102.5 + 10:
        pytest.skip("the two returns' faces would touch: not a wall between them")
    plan = _plan(walls)
    check_plan(plan, _CAT)
    layout = layout_plan(plan, _CAT)
    assert overlapping_pairs(layout.bricks) == 0
    assert not [w for w in layout.warnings if "left open" in w], layout.warnings
    along, course = _wall_bricks(layout, "P")
    info = next(w for w in layout.walls if w.id == "P")
    assert sorted(np.unique(course).tolist()) == list(range(1, info.courses + 1))
    b = _CAT.brick("uk-215x102.5x65")
    assert np.all(along >= b.min_cut_fraction * b.length - 1e-6)


# ---------------------------------------------------------------------------------------------
# through the IFC importer: its butt joints and L corners are laid on the skew


@pytest.mark.parametrize("angle", [30, 45, 60, 75])
@pytest.mark.parametrize("kind", ["butt", "corner"])
def test_imported_oblique_junction_fills_the_footprint(angle, kind):
    from kbts.importers.ifc import read_ifc_full
    from kbts.pipeline import run_plan
    from tests.kbts.ifc_models import Model

    a = math.radians(angle)
    t = 0.1025
    m = Model()
    if kind == "butt":
        far = (1.5 + 1.5 * math.cos(a), 1.5 * math.sin(a))
        m.wall("A", (0, 0), (4, 0), 1.0, [("Brick", t)])
        m.wall("B", far, (1.5, 0), 1.0, [("Brick", t)])
        # the bodies as drawn: B's reaches into A; the masonry is their union
        foot = _strip((0, 0), (4000, 0), t * 1e3).union(_strip(np.multiply(far, 1e3), (1500, 0), t * 1e3))
    else:
        end = (1.5 * math.cos(a), 1.5 * math.sin(a))
        m.wall("A", (-3, 0), (0, 0), 1.0, [("Brick", t)])
        m.wall("B", (0, 0), end, 1.0, [("Brick", t)])
        foot = _mitred_l((-3.0, 0.0), (0.0, 0.0), end, t)
    doc, warnings, summary = read_ifc_full(m.bytes(), "t.ifc")
    assert any("cut on the skew" in w for w in warnings), warnings
    plan = parse_plan(doc)
    check_plan(plan, _CAT)
    layout = run_plan(plan, _CAT).layout
    assert sum(e.skew is not None for r in layout.runs for e in r.ends) == (1 if kind == "butt" else 2)
    _check(plan, layout, foot, "stretcher")
