"""The arm never touches what is built (issue 17 §3): a brick that can only be reached over a
built wall is reported, naming the brick, the part of the arm and what it touches; the same
brick laid before the wall rises is not."""
from __future__ import annotations

import json
from types import SimpleNamespace

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as hst

from kbts.arm_collision import check_place_moves
from kbts.catalog import Catalog
from kbts.layout import layout_plan
from kbts.site import SiteError, plan_site_work
from kbts.site_types import Station
from kbts.spec import check_plan, parse_plan
from motion.robot import load_robot

CAT = Catalog.from_seed()
ROBOT = load_robot()


@pytest.fixture(scope="module")
def two_walls():
    """Wall A, 2.4 m high (taller than the arm passes over it: its link O-E crosses the wall
    line about 1.9 m up), and 0.35 m behind it a low wall B; the vehicle stands in front of A."""
    doc = {"schema": "wallbuilder/plan@1", "units": "mm", "name": "over",
           "defaults": {"brick": "uk-215x102.5x65", "mortar": "m4", "thickness": 102.5},
           "walls": [{"id": "A", "start": [0, 0], "end": [2000, 0], "height": 2400},
                     {"id": "B", "start": [0, 350], "end": [2000, 350], "height": 150}]}
    plan = parse_plan(doc)
    check_plan(plan, CAT)
    return plan, layout_plan(plan, CAT)


@pytest.fixture(scope="module")
def a_and_b(two_walls):
    """The ids of wall A's bricks and of wall B's, in the layout's order."""
    b = two_walls[1].bricks
    return tuple(tuple(str(i) for i, w in zip(b.id, b.wall) if w == name) for name in ("A", "B"))


POSE = (1.0, -0.95, 0.0)  # [m, m, rad] the vehicle in front of wall A, facing along it


def _two_stops(first, then):
    """A site of two stops at POSE: ``first`` laid from S1, then ``then`` from S2."""
    x, y, yaw = POSE
    stations = [Station(sid, x=x, y=y, yaw=yaw, bricks=ids, pallets=()) for sid, ids in (("S1", first), ("S2", then))]
    return SimpleNamespace(stations=stations, pallets=[], pallet_life={})


def _laid(data_dir, name):
    """The example plan ``data/walls/<name>`` checked and laid out: (plan, layout)."""
    plan = parse_plan(json.loads((data_dir / "walls" / name).read_text()))
    check_plan(plan, CAT)
    return plan, layout_plan(plan, CAT)


def test_a_brick_reached_over_a_built_wall_is_reported(two_walls, a_and_b):
    plan, layout = two_walls
    a_ids, b_ids = a_and_b
    # wall A all the way up first, then B's courses from the same stop: the arm reaches down
    # behind A
    late = _two_stops(a_ids, b_ids)
    col, checked = check_place_moves(plan, layout, late, ROBOT, CAT)
    assert checked > 0
    hit = {c.brick for c in col}
    assert hit and hit <= set(b_ids)  # only B's bricks, behind the built wall
    assert all("brick A-" in c.with_ for c in col)
    # B first, then A: nothing stands in the way
    early = _two_stops(b_ids, a_ids)
    col2, _ = check_place_moves(plan, layout, early, ROBOT, CAT)
    assert not any(c.brick in b_ids for c in col2)


def test_the_garden_plan_is_checked_and_clear(garden_for_robot):
    """The garden as planned by default (the session's plan, tests/conftest.py: planned once per
    test process for the many modules that read it, where this test planned it again without the
    search): every place move checked, none touching (collisions 'warn', the default: a touching
    brick would be in ``collisions``; 'error' raising instead is test_collisions_as_errors_name_the_brick's)."""
    layout, sp = garden_for_robot.layout, garden_for_robot.site
    assert sp.collision_checks >= len(layout.bricks)
    assert sp.collisions == []
    # (with the transfers to the pallet across the wall, rule pallet-across-wall: kbts.transfer_clearance)
    assert sp.to_json()["site_summary"]["arm_collision"] == {"samples_checked": sp.collision_checks,
                                                             "bricks_colliding": 0,
                                                             "bricks_picked_across": sp.transfer_bricks,
                                                             "transfers_checked": sp.transfer_checks,
                                                             "transfers_colliding": 0}
    assert sp.transfer_checks > 0


def test_collisions_as_errors_name_the_brick(two_walls, monkeypatch):
    plan, layout = two_walls
    import kbts.site as site

    def fake(plan_, layout_, sp, robot, catalog, prober=None):
        from kbts.arm_collision import Collision
        return [Collision(sp.stations[0].bricks[0], sp.stations[0].id, "link E-G touches brick X", 0.0)], 1

    monkeypatch.setattr(site, "check_place_moves", fake)
    with pytest.raises(SiteError) as exc:
        plan_site_work(plan, layout, CAT, ROBOT, options={"optimise_seconds": 0, "collisions": "error",
                                                          "reflectors": "off"})
    assert exc.value.code == "arm_collision"
    assert "link E-G touches brick X" in exc.value.message


def test_sills_are_laid_before_the_lintel_over_them(room_for_robot):
    """Room (a door, two windows), as planned by default (the session's plan): every brick under
    a lintel is laid at a stop no later than the lintel's, so the arm never reaches through an
    opening under built masonry; the room's place moves are then clear."""
    from kbts.stations import _under_lintels

    layout, sp = room_for_robot.layout, room_for_robot.site
    stop = {bid: k for k, st in enumerate(sp.stations) for bid in st.bricks}
    lintel_stop = {lid: k for k, st in enumerate(sp.stations) for lid in st.lintels}
    rows, cols = _under_lintels(layout)
    n = len(layout.bricks)
    assert len(rows) > 0
    for li, bi in zip(rows, cols):
        lt = layout.lintels[li - n]
        assert stop[str(layout.bricks.id[bi])] <= lintel_stop[lt.id]
    assert sp.collision_checks > 0 and sp.collisions == []


def test_a_colliding_brick_is_planned_again_from_another_stop(data_dir, monkeypatch):
    """The planner avoids what the check reports: the brick is laid from another stop."""
    import kbts.site as site
    from kbts.arm_collision import Collision

    plan, layout = _laid(data_dir, "garden-wall.json")
    first: dict = {}

    def fake(plan_, layout_, sp, robot, catalog, prober=None):
        by_brick = {bid: (st.id, c) for st, c in zip(sp.stations, sp.station_candidates) for bid in st.bricks}
        target = str(layout.bricks.id[len(layout.bricks) // 2])
        sid, cand = by_brick[target]
        first.setdefault("cand", cand)
        hits = [Collision(target, sid, "gripper touches brick Y", 0.0)] if cand == first["cand"] else []
        return hits, len(by_brick)

    monkeypatch.setattr(site, "check_place_moves", fake)
    sp = plan_site_work(plan, layout, CAT, ROBOT, options={"optimise_seconds": 0, "reflectors": "off",
                                                             "stops": "fewest"})  # the repair, not a split, moves it
    assert sp.collisions == []
    # repaired; or, when the repair needed a stop the search's own stations do not (the stations
    # of rule station-shortest-cycles moved the brick's stop; kbts.site), those stations kept
    assert (sp.search["collision_repairs"] >= 1 and sp.search["bricks_moved"] >= 1) \
        or sp.search["station_cycles"].get("kept_search_stations") is True
    target = str(layout.bricks.id[len(layout.bricks) // 2])
    st = next(k for k, s in enumerate(sp.stations) if target in s.bricks)
    assert sp.station_candidates[st] != first["cand"]


def test_one_brick_probe_agrees_with_the_whole_check(two_walls, a_and_b):
    """kbts.arm_collision.probe_brick (the local repair's check: only what is near the probes is
    built into the FCL world) finds the same colliding bricks as check_place_moves."""
    from kbts.arm_collision import probe_brick

    plan, layout = two_walls
    a_ids, b_ids = a_and_b
    b = layout.bricks
    col, _ = check_place_moves(plan, layout, _two_stops(a_ids, b_ids), ROBOT, CAT)
    index = {str(x): k for k, x in enumerate(b.id)}
    built = np.zeros(len(b), bool)
    hit = set()
    for bid in a_ids + b_ids:
        i = index[bid]
        if probe_brick(plan, layout, ROBOT, POSE, i, built, np.zeros(len(layout.lintels), bool)):
            hit.add(bid)
        built[i] = True
    assert hit and hit == {c.brick for c in col}


def test_the_applicator_body_meets_a_wall_beside_the_deck_and_that_mount_is_not_chosen(two_walls):
    """The vehicle parked with its front-left corner against wall A: the front_left mount's
    applicator body (0.87, 0.63) m in the platform frame reaches into the wall; the right one
    is clear. The program's mount choice skips the blocked mount even where it is faster."""
    from kbts.applicator import choose_mount
    from kbts.arm_collision import applicator_hits

    plan, layout = two_walls
    app, pf = ROBOT.mortar_applicator, ROBOT.platform
    # wall A's face at y = -0.05125; the vehicle facing +x, its left side (0.6 m off its axis) 9 mm
    # clear of the face: the front_left mount's body, 0.63 m left of the axis, is in the wall
    pose = (1.0, -0.66, 0.0)
    h = float(layout.bricks.height[0])

    def hits(name):
        return applicator_hits(layout, plan, pf, pose, app.in_arm_frame(name, pf.arm_base), 0.215, h)

    assert hits("front_left") is not None and hits("front_left").startswith("brick A-")
    assert hits("right") is None
    b = layout.bricks
    a = [i for i, w in enumerate(b.wall) if w == "A"][:6]
    places = [[float(b.x[i]), float(b.y[i]), float(b.z[i]), float(b.yaw[i])] for i in a]
    picks = [[2.3, -0.35, 0.6, 0.0]] * len(a)  # a pallet ahead on the left: front_left is the fastest
    free = choose_mount(ROBOT, pose, picks, places, 0.215, 0.08, (0.8, 1.0, 0.512))
    chosen = choose_mount(ROBOT, pose, picks, places, 0.215, 0.08, (0.8, 1.0, 0.512), clear=lambda n: hits(n) is None)
    assert free.name == "front_left"
    assert hits(chosen.name) is None and chosen.name != "front_left"


def test_the_mount_is_one_whose_applicator_the_arm_clears_at_every_place_of_the_stop(turned_u_for_robot):
    """A U of low walls turned off the axes: the cheapest mount put the applicator where the
    arm's place moves at the end bricks touched it ("link E-G touches applicator"); the collision
    repair spread them over new stops and still left 10 touching (7 stops against 4). The mount is
    now chosen among those the stop's place moves clear. (The session's plan, tests/conftest.py:
    run_plan's plan_site_work(plan, layout, catalogue, robot) with the default options.)"""
    sp = turned_u_for_robot.site  # reflector posts proposed: the stops of the issue
    assert sp.collisions == []
    assert len(sp.stations) <= sp.lower_bound + 1
    assert not [w for w in sp.warnings if "touching" in w]


_coord = hst.floats(-0.4, 0.4)
_size = hst.floats(0.02, 0.3)
_yaw = hst.floats(-4.0, 4.0)


@settings(max_examples=300, deadline=None)
@given(box=hst.tuples(_size, _size, _size, _coord, _coord, _coord, _yaw),
       probe=hst.one_of(hst.tuples(hst.just("capsule"), _coord, _coord, _coord, _coord, _coord, _coord,
                                 hst.floats(0.005, 0.08)),
                       hst.tuples(hst.just("box"), _size, _size, _size, _coord, _coord, _coord, _yaw)))
def test_the_cull_never_hides_a_contact_fcl_finds(box, probe):
    """The numpy cull before FCL (kbts.arm_collision._may_touch) is conservative: whenever FCL
    finds a contact between a probe (capsule or held brick box) and a box, the cull says it
    may touch (else the collision check would miss it)."""
    import fcl
    import numpy as np

    from kbts.arm_collision import _box, _capsule, _half, _may_touch, _ProbeShapes

    size, centre, yaw = box[:3], box[3:6], box[6]
    if probe[0] == "capsule":
        a, b_, r = np.array(probe[1:4]), np.array(probe[4:7]), probe[7]
        sh = _ProbeShapes([(a, b_, r)], [], (0.1, 0.1, 0.1), 0.0)
        o1, _g1 = _capsule(a, b_, r)
    else:
        sh = _ProbeShapes([], [probe[4:7]], probe[1:4], probe[7])
        o1, _g1 = _box(probe[1:4], probe[4:7], probe[7])
    o2, _g2 = _box(size, centre, yaw)
    res = fcl.CollisionResult()
    touching = fcl.collide(o1, o2, fcl.CollisionRequest(num_max_contacts=8, enable_contact=True), res) > 0
    may = _may_touch(sh, np.array([centre], float), _half(size)[None], np.array([yaw]))
    assert may or not touching


def test_the_applicator_body_is_the_descriptions():
    """The body's box comes from the robot description (``mortar_applicator.body``, ``body_gap``):
    its size along the pass adds the pass length, and it hangs ``body_gap`` under the held brick."""
    from kbts.applicator_body import applicator_geometry
    from kbts.reach import arm_base_pose

    app, pf = ROBOT.mortar_applicator, ROBOT.platform
    station = app.in_arm_frame("right", pf.arm_base)
    pose = (1.0, 2.0, 0.3)
    size, centre, _ = applicator_geometry(pf, pose, station, 0.215, 0.065, app.body, app.body_gap)
    assert np.allclose(size, (0.215 + app.body[0], app.body[1], app.body[2]))
    base = arm_base_pose(pf, np.array([pose], float))[0]
    assert centre[2] == pytest.approx(base[2] + station[2] - 0.0325 - app.body_gap - 0.5 * app.body[2])
    size2, centre2, _ = applicator_geometry(pf, pose, station, 0.215, 0.065, (0.3, 0.4, 0.5), 0.01)
    assert np.allclose(size2, (0.515, 0.4, 0.5))
    assert centre2[2] == pytest.approx(base[2] + station[2] - 0.0325 - 0.01 - 0.25)


@settings(max_examples=60, deadline=None)
@given(boxes=hst.lists(hst.tuples(_size, _size, _size, _coord, _coord, _coord, _yaw), min_size=1, max_size=12),
       caps=hst.lists(hst.tuples(_coord, _coord, _coord, _coord, _coord, _coord, hst.floats(0.005, 0.08)),
                      max_size=12),
       held=hst.tuples(_size, _size, _size, _yaw), centres=hst.lists(hst.tuples(_coord, _coord, _coord), max_size=4))
def test_the_cull_of_many_probes_and_boxes_is_fcls_answer_or_more(boxes, caps, held, centres):
    """The cull over many (probe, box) pairs at once (past FEW_PAIRS it works in numpy, below in
    floats): wherever FCL finds a contact among the probes and the boxes, the cull says they may
    touch; and the plain-float and numpy paths agree."""
    import fcl
    import numpy as np

    import kbts.arm_probes as ac
    from kbts.arm_collision import _box, _capsule, _half, _may_touch, _ProbeShapes

    sh = _ProbeShapes([(np.array(c[:3]), np.array(c[3:6]), c[6]) for c in caps], [np.array(c) for c in centres],
                      held[:3], held[3])
    objs = [_capsule(np.array(c[:3]), np.array(c[3:6]), c[6])[0] for c in caps] + \
        [_box(held[:3], c, held[3])[0] for c in centres]
    worlds = [_box(bx[:3], bx[3:6], bx[6])[0] for bx in boxes]
    touching = any(fcl.collide(p, w, fcl.CollisionRequest(), fcl.CollisionResult()) > 0 for p in objs for w in worlds)
    args = (np.array([bx[3:6] for bx in boxes]), np.array([_half(bx[:3]) for bx in boxes]),
            np.array([bx[6] for bx in boxes]))
    may = _may_touch(sh, *args)
    assert may or not touching
    few = ac.FEW_PAIRS
    try:
        ac.FEW_PAIRS = -1  # every pair through the numpy path
        assert _may_touch(sh, *args) == may
    finally:
        ac.FEW_PAIRS = few


@settings(max_examples=60, deadline=None)
@given(boxes=hst.lists(hst.tuples(_size, _size, _size, _coord, _coord, _coord, _yaw), min_size=1, max_size=10),
       moves=hst.lists(hst.tuples(hst.lists(hst.tuples(_coord, _coord, _coord, _coord, _coord, _coord,
                                                      hst.floats(0.005, 0.08)), max_size=5),
                                  hst.lists(hst.tuples(_coord, _coord, _coord), max_size=3),
                                  hst.tuples(_size, _size, _size, _yaw), hst.integers(0, 10)), min_size=1, max_size=6))
def test_the_cull_of_a_whole_stop_is_each_moves_cull(boxes, moves):
    """The check's cull of all a stop's moves at once (kbts.arm_probes._may_touch_each, move a
    against the first limit[a] boxes) says for each move what _may_touch says of it alone, and
    so never hides a contact FCL finds among those boxes."""
    import fcl

    from kbts.arm_collision import _box, _capsule, _half, _may_touch, _ProbeShapes
    from kbts.arm_probes import _Boxes, _may_touch_each

    shapes = [_ProbeShapes([(np.array(c[:3]), np.array(c[3:6]), c[6]) for c in caps], [np.array(c) for c in centres],
                           held[:3], held[3]) for caps, centres, held, _ in moves]
    limit = np.array([min(m[3], len(boxes)) for m in moves])
    bx = _Boxes.of([b[3:6] for b in boxes], [_half(b[:3]) for b in boxes], [b[6] for b in boxes])
    each = _may_touch_each(shapes, bx, limit)
    worlds = [_box(b[:3], b[3:6], b[6])[0] for b in boxes]
    for (caps, centres, held, _), sh, lim, may in zip(moves, shapes, limit, each):
        assert bool(may) == _may_touch(sh, bx.first(int(lim)))
        objs = [_capsule(np.array(c[:3]), np.array(c[3:6]), c[6])[0] for c in caps] + \
            [_box(held[:3], c, held[3])[0] for c in centres]
        touching = any(fcl.collide(p, w, fcl.CollisionRequest(), fcl.CollisionResult()) > 0
                       for p in objs for w in worlds[:int(lim)])
        assert may or not touching


def test_the_cull_changes_no_answer_of_the_whole_check(two_walls, a_and_b, monkeypatch):
    """check_place_moves with the cull (only bricks it does not clear are asked of FCL) finds the
    same contacts, named alike, and counts the same samples as asking FCL for every brick."""
    import kbts.arm_collision as ac
    import kbts.arm_probes as ap

    plan, layout = two_walls
    late = _two_stops(*a_and_b)
    culled, n_culled = check_place_moves(plan, layout, late, ROBOT, CAT)
    monkeypatch.setattr(ac, "_may_touch_each", lambda shapes, *a: np.ones(len(shapes), bool))  # the stop's cull
    monkeypatch.setattr(ap, "_may_touch", lambda *a, **k: True)  # each world's (kbts.arm_probes._BoxWorld)
    asked, n_asked = check_place_moves(plan, layout, late, ROBOT, CAT)
    assert culled and [c.to_json() for c in culled] == [c.to_json() for c in asked]
    assert n_culled == n_asked > 0


def test_pieces_cut_on_the_skew_are_checked_as_cut_not_as_boxes():
    # An oblique corner (120 deg): the corner's pieces are cut on the skew (kbts.skew). Checked as
    # their boxes they reached into the piece they were cut against, and 12 place moves were
    # reported colliding ("held brick touches brick W1-c01-014"); the acad2010 IFC had 430.
    import math

    from kbts.catalog import Catalog
    from kbts.layout import layout_plan
    from kbts.site import plan_site_work
    from kbts.skew import is_cut
    from kbts.spec import check_plan, parse_plan
    from motion.robot import load_robot

    cat = Catalog.from_seed()
    a = math.radians(120)
    doc = {"units": "mm", "defaults": {"brick": "uk-215x102.5x65", "mortar": "m4", "thickness": 102.5},
           "walls": [{"id": "W1", "start": [0, 0], "end": [3000, 0], "height": 600},
                     {"id": "W2", "start": [3000, 0], "end": [3000 + 2000 * math.cos(a), 2000 * math.sin(a)],
                      "height": 600}]}
    plan = parse_plan(doc)
    check_plan(plan, cat)
    layout = layout_plan(plan, cat)
    assert is_cut(layout.bricks.cut, len(layout.bricks)).sum() >= 4
    sp = plan_site_work(plan, layout, cat, load_robot(), options={"optimise_seconds": 0})
    assert sp.collisions == []
    assert sp.to_json()["site_summary"]["arm_collision"]["samples_checked"] > 0
