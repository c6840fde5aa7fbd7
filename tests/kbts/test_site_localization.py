"""Every stop localises (issue 17 §2): stops see at least 3 reflectors with a GDOP within the
error budget's limit, in the world as built when the vehicle arrives; posts are proposed where
the plan's reflectors do not suffice; the batch visibility is the scalar one."""
from __future__ import annotations

import math

import numpy as np
import pytest

from kbts.catalog import Catalog
from kbts.layout import layout_plan
from kbts.site import SiteError, built_walls, plan_site_work
from kbts.site_localization import P95_RADIAL, gdop_limit
from kbts.site_options import SiteOptions
from kbts.spec import check_plan, parse_plan
from motion.localization import (Occluder, gdop, gdop_batch, laser_position, visible_batch,
                                 visible_reflectors)
from motion.robot import load_robot

CAT = Catalog.from_seed()
ROBOT = load_robot()
LASER = ROBOT.sensors.laser
TOL_GDOP = 1e-9  # [-]
# what these tests do not look at (the split for robot time: tests/kbts/test_station_time.py)
FAST = {"optimise_seconds": 0, "collisions": "off", "stops": "fewest"}


def _plan(doc):
    p = parse_plan(doc)
    check_plan(p, CAT)
    return p


def _two_sided_doc():
    """A 6 m wall, 1.2 m high, with three reflectors south of it and two north: once the wall is
    above the beam, a stop on the north side sees only two."""
    return {"schema": "wallbuilder/plan@1", "units": "mm", "name": "two-sided",
            "defaults": {"brick": "uk-215x102.5x65", "mortar": "m4", "thickness": 102.5},
            "site": {"boundary": [[-5000, -5000], [11000, -5000], [11000, 5000], [-5000, 5000]],
                     "reflectors": [[-4000, -4500, 500], [10000, -4500, 500], [3000, -4800, 500],
                                    [-4000, 4500, 500], [10000, 4500, 500]]},
            "walls": [{"id": "A", "start": [0, 0], "end": [6000, 0], "height": 1200}]}


def _visible_on_arrival(plan, layout, sp):
    """Per station: reflectors seen (scalar shapely check) with the walls built before it."""
    b = layout.bricks
    index = {str(bid): i for i, bid in enumerate(b.id)}
    laid = np.zeros(len(b), bool)
    refl = np.asarray(plan.site.reflectors, float)
    out = []
    for st in sp.stations:
        occ = [Occluder(o.id, np.asarray(o.polygon), o.height) for o in built_walls(plan, layout, laid, margin=0.0)]
        out.append(visible_reflectors((st.x, st.y, st.yaw), refl, LASER.mount, occ, LASER.max_range))
        for bid in st.bricks:
            laid[index[bid]] = True
    return out


@pytest.fixture(scope="module")
def two_sided():
    plan = _plan(_two_sided_doc())
    return plan, layout_plan(plan, CAT)


def test_a_stop_with_two_visible_reflectors_is_never_chosen(two_sided):
    plan, layout = two_sided
    opts = {"reflectors": "given", "laser_range_noise": 0.001, **FAST}
    sp = plan_site_work(plan, layout, CAT, ROBOT, options=opts)
    seen = _visible_on_arrival(plan, layout, sp)
    refl = np.asarray(plan.site.reflectors, float)
    for st, vis in zip(sp.stations, seen):
        assert vis.sum() >= 3, f"{st.id} sees {int(vis.sum())} reflectors"
        lp = laser_position((st.x, st.y, st.yaw), LASER.mount)
        assert gdop(lp, refl[vis]) <= sp.gdop_limit + TOL_GDOP
    assert sp.stations_localising == len(sp.stations)
    # the check matters here: the north side of the finished wall sees only the two north reflectors
    north = (3.0, 1.0, 0.0)
    occ = [Occluder(o.id, np.asarray(o.polygon), o.height)
           for o in built_walls(plan, layout, np.ones(len(layout.bricks), bool), margin=0.0)]
    assert visible_reflectors(north, refl, LASER.mount, occ, LASER.max_range).sum() == 2


def test_given_reflectors_that_cannot_localise_are_an_error_with_posts_to_set_up(two_sided):
    plan, layout = two_sided
    doc = _two_sided_doc()
    doc["site"]["reflectors"] = doc["site"]["reflectors"][3:]  # only the two north ones
    plan = _plan(doc)
    with pytest.raises(SiteError) as exc:
        plan_site_work(plan, layout, CAT, ROBOT, options={"reflectors": "given", **FAST})
    assert exc.value.code == "stations_cannot_localise"
    assert exc.value.path == "site.reflectors"
    assert "reflector posts" in exc.value.message


def test_auto_reflectors_make_every_stop_localise(two_sided):
    doc = _two_sided_doc()
    doc["site"]["reflectors"] = doc["site"]["reflectors"][3:]
    plan = _plan(doc)
    layout = layout_plan(plan, CAT)
    sp = plan_site_work(plan, layout, CAT, ROBOT, options={"reflectors": "auto", "laser_range_noise": 0.001, **FAST})
    assert len(sp.reflector_posts) >= 1
    assert sp.stations_localising == len(sp.stations)
    out = sp.to_json()
    assert len(out["reflector_posts"]) == len(sp.reflector_posts)
    assert out["site_summary"]["stations_localising"] == len(sp.stations)
    # posts are never where the vehicle stands: outside the site or inside a wall's margin
    import shapely

    for p in sp.reflector_posts:
        for st in sp.stations:
            assert not shapely.Polygon(sp.site_map.footprint.corners(st.x, st.y, st.yaw)).contains(
                shapely.Point(p[0], p[1]))


def test_a_plan_without_reflectors_gets_posts_its_stops_can_localise_from():
    # A plain wall with no reflectors at all (as every CAD import comes): the posts were chosen
    # counting stops that the finished wall boxes in (its ends), three posts "covered" every
    # brick, and the stops the search could take then did not localise: the plan was refused
    # ("site.reflectors: 170 brick(s) cannot be laid ...").
    doc = {"schema": "wallbuilder/plan@1", "units": "mm", "name": "no reflectors",
           "defaults": {"brick": "de-nf-240x115x71", "mortar": "m4", "bond": "english", "thickness": 240},
           "walls": [{"id": "W1", "start": [0, 0], "end": [5462, 0], "height": 1400}]}
    plan = _plan(doc)
    layout = layout_plan(plan, CAT)
    sp = plan_site_work(plan, layout, CAT, ROBOT, options=FAST)
    assert len(sp.reflector_posts) >= 3
    assert sp.stations_localising == len(sp.stations)


def test_posts_are_chosen_for_stops_usable_in_the_finished_world():
    from scipy.sparse import csr_matrix

    from kbts.site_localization import usable_reach

    # stops 0-2 x bricks 0-3: brick 0 only from the boxed-in stop 0, brick 1 from 0 and 1,
    # brick 2 from 1 and 2, brick 3 from stop 2 only
    reach = csr_matrix(np.array([[1, 1, 0, 0], [0, 1, 1, 0], [0, 0, 1, 1]], bool))
    out = usable_reach(reach, np.array([False, True, True])).toarray()
    assert out.tolist() == [[True, False, False, False], [False, True, True, False], [False, False, True, True]]
    assert usable_reach(reach, np.ones(3, bool)).toarray().tolist() == reach.toarray().tolist()


def test_gdop_limit_follows_the_error_budget():
    opts = SiteOptions()
    g = gdop_limit(opts, 0.001)
    s_loc = 0.002 * math.sqrt(opts.share_localisation) / P95_RADIAL
    # per-axis std of the fix at the limit is the budget's share
    assert 0.001 * g / math.sqrt(2 * opts.localise_sweeps) == pytest.approx(s_loc, rel=1e-12)
    assert gdop_limit(opts, 0.003) == pytest.approx(g / 3, rel=1e-12)


def test_batch_visibility_and_gdop_equal_the_scalar_ones():
    rng = np.random.default_rng(3)
    occ = [Occluder(f"o{i}", np.array([[x, y], [x + 2, y], [x + 2, y + 0.2], [x, y + 0.2]]), h)
           for i, (x, y, h) in enumerate(rng.uniform([0, 0, 0.2], [10, 10, 1.5], (8, 3)))]
    refl = np.c_[rng.uniform(-2, 12, (7, 2)), rng.uniform(0.3, 1.5, 7)]
    poses = np.c_[rng.uniform(0, 10, (200, 2)), rng.uniform(-3, 3, 200)]
    lps = np.array([laser_position(p, LASER.mount) for p in poses])
    vb = visible_batch(lps, refl, LASER.mount[2], occ, 12.0)
    vs = np.array([visible_reflectors(p, refl, LASER.mount, occ, 12.0) for p in poses])
    assert np.array_equal(vb, vs)
    assert 0.1 < vb.mean() < 0.95  # the case has both
    g = gdop_batch(lps, refl, vb)
    for i in range(len(lps)):
        if vb[i].sum() >= 3:
            assert g[i] == pytest.approx(gdop(lps[i], refl[vb[i]]), rel=1e-9)
        else:
            assert math.isinf(g[i])


def test_room_stations_all_localise_with_proposed_posts(room_for_robot):
    """The room as planned with the default options (the session's plan, tests/conftest.py,
    shared with the modules that check its program; planning it here with FAST took ~11 s)."""
    sp = room_for_robot.site
    assert sp.stations_localising == len(sp.stations)
    assert all(d["visible"] >= 3 for d in sp.localisation)


def test_the_program_localises_with_the_posts_the_plan_proposed(two_sided):
    """The program (and so the simulator, which reads its scene) uses the reflectors the plan
    checked its stops against: the plan's and the proposed posts. With the plan's two alone,
    every stop would see at most two."""
    from kbts.program import Localize, build_program

    doc = _two_sided_doc()
    doc["site"]["reflectors"] = doc["site"]["reflectors"][3:]
    plan = _plan(doc)
    layout = layout_plan(plan, CAT)
    sp = plan_site_work(plan, layout, CAT, ROBOT, options={"reflectors": "auto", "laser_range_noise": 0.001, **FAST})
    assert len(sp.reflector_posts) >= 1
    prog = build_program(plan, layout, sp, CAT, ROBOT)
    assert np.allclose(prog.site.reflectors, sp.reflectors)
    assert len(prog.site.reflectors) == 2 + len(sp.reflector_posts)
    loc = [t for t in prog.tasks if isinstance(t, Localize)]
    assert loc and all(len(t.reflectors) >= 3 for t in loc)
    assert any(max(t.reflectors) >= 2 for t in loc)  # a proposed post is among those seen


def _short_wall_doc(site):
    return {"schema": "wallbuilder/plan@1", "units": "mm", "name": "short wall", "site": site,
            "defaults": {"brick": "uk-215x102.5x65", "mortar": "m4", "thickness": 102.5},
            "walls": [{"id": "W1", "start": [0, 0], "end": [2240, 0], "height": 450}]}


@pytest.mark.parametrize("word", ["auto", "given", "off"])
def test_a_plan_may_name_the_localisation_mode_instead_of_reflectors(word):
    # issue 17 writes `"reflectors": "auto"` in the plan; it was refused ("site.reflectors: must
    # be a list (got 'auto')")
    plan = _plan(_short_wall_doc({"reflectors": word}))
    assert plan.site.reflector_points == [] and plan.site.reflector_mode == word
    assert SiteOptions().for_plan(plan).reflector_mode == word
    assert SiteOptions(reflectors="off").for_plan(plan).reflectors == "off"  # a job's option overrides it
    sp = plan_site_work(plan, layout_plan(plan, CAT), CAT, ROBOT, options=FAST)
    if word == "auto":
        assert len(sp.reflector_posts) >= 3 and sp.stations_localising == len(sp.stations)
    else:
        assert len(sp.reflector_posts) == 0


def test_a_plan_with_reflector_points_keeps_the_default_mode():
    plan = _plan(_two_sided_doc())
    assert plan.site.reflector_mode is None and len(plan.site.reflector_points) == 5
    assert SiteOptions().for_plan(plan).reflectors == "auto"


def test_a_bad_localisation_word_is_refused_naming_the_field():
    from kbts.errors import PlanError

    with pytest.raises(PlanError) as e:
        _plan(_short_wall_doc({"reflectors": "automatic"}))
    assert e.value.path == "site.reflectors"
