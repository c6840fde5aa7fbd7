"""A part-used pallet kept for the next stop passes there the checks of a new pallet
(:mod:`kbts.pallet_reuse`, rule ``pallet-kept-if-valid-at-next-stop``): off the vehicle, off the
other pallets, clear of the arm placing the stop's bricks, its next slot in reach, the next drive
possible. A pallet that fails is not kept: a new one continues it and the decision names the
rule and the failed check; a pallet that passes is kept."""
from __future__ import annotations

import numpy as np
import pytest
import shapely

from kbts.catalog import Catalog
from kbts.layout import layout_plan
from kbts.pallet_place import arm_clear_of, arm_points
from kbts.pallet_reuse import RULE_PALLET_KEPT, reuse_failure
from kbts.reach import reach_matrix
from kbts.site import plan_site_work
from kbts.spec import check_plan, parse_plan
from kbts.stack import PlacedPallet, layer_height, slot_poses
from motion.robot import load_robot
from motion.site_map import Footprint

CAT = Catalog.from_seed()
ROBOT = load_robot()
FOOT = Footprint(ROBOT.platform.length, ROBOT.platform.width)
FAST = {"collisions": "off", "optimise_seconds": 0, "bound_seconds": 1}


def _site(walls, options=FAST):
    doc = {"schema": "wallbuilder/plan@1", "units": "mm", "name": "reuse",
           "defaults": {"brick": "uk-215x102.5x65", "mortar": "m4", "thickness": 102.5},
           "site": {"boundary": [[-4000, -4000], [14000, -4000], [14000, 4000], [-4000, 4000]],
                    "reflectors": [[-3000, -3000, 500], [13000, -3000, 500], [5000, 3500, 500], [-3000, 3000, 500]]},
           "walls": walls}
    plan = parse_plan(doc)
    check_plan(plan, CAT)
    layout = layout_plan(plan, CAT)
    return plan, layout, plan_site_work(plan, layout, CAT, ROBOT, options=options)


@pytest.fixture(scope="module")
def apart():
    """Two short walls 8 m apart: one stop each, the first stop's pallet out of reach of the second."""
    return _site([{"id": "A", "start": [0, 0], "end": [800, 0], "height": 200},
                  {"id": "B", "start": [8000, 0], "end": [8800, 0], "height": 200}])


def _pose(st):
    return np.array([st.x, st.y, st.yaw])


def _work(layout, st):
    b = layout.bricks
    idx = [int(np.flatnonzero(b.id == bid)[0]) for bid in st.bricks]
    return np.c_[b.x[idx], b.y[idx], b.z[idx], b.yaw[idx]].astype(float)


def _decisions(sp, **match):
    return [d for d in sp.pallet_reuse if all(getattr(d, k) == v for k, v in match.items())]


def test_a_pallet_out_of_reach_of_the_next_stop_is_not_kept(apart):
    plan, layout, sp = apart
    assert len(sp.stations) == 2
    s1, s2 = sp.stations
    first = next(p for p in sp.pallets if p.id in s1.pallets)
    (d,) = _decisions(sp, pallet=first.id, station=s2.id)
    assert not d.kept and d.why == "slots out of reach" and d.rule == RULE_PALLET_KEPT
    # independently: its slots are out of the arm's reach from the second stop
    slots = slot_poses(first, CAT.brick(first.brick).height, np.arange(first.capacity))
    assert not reach_matrix(ROBOT.arm, ROBOT.platform, _pose(s2)[None], slots)[0].any()
    # a new pallet instead, carrying on what was left, and nothing picked from the old one there
    assert first.id not in s2.pallets and d.instead in s2.pallets and d.instead != first.id
    assert sp.pallet_moved_from[d.instead] == first.id
    assert sp.pallet_life[first.id] == (s1.id, s1.id)
    js = sp.to_json()
    entry = next(p for p in js["pallets"] if p["id"] == first.id)["kept_for_next_stop"]
    assert entry == [{"pallet": first.id, "station": s2.id, "kept": False, "rule": RULE_PALLET_KEPT,
                      "why": "slots out of reach", "instead": d.instead}]
    assert js["site_summary"]["pallet_reuse"] == {"rule": RULE_PALLET_KEPT, "kept": 0, "not_kept": 1}


def test_each_check_of_a_new_pallet_refuses_a_kept_one(apart):
    """The pallet set for stop 1 passes every check there (it was placed by them); moved or
    crowded, each check names itself."""
    plan, layout, sp = apart
    s1 = sp.stations[0]
    p = next(q for q in sp.pallets if q.id in s1.pallets)
    h = CAT.brick(p.brick).height
    work = _work(layout, s1)
    here = _pose(s1)

    def why(pallet, station=here, others=(), work=work):
        def slots_ok():
            nxt = slot_poses(pallet, h, [0])
            return bool(reach_matrix(ROBOT.arm, ROBOT.platform, station[None], nxt)[0].all())
        return reuse_failure(pallet, station, FOOT, list(others), ROBOT.arm, ROBOT.platform, work, h, slots_ok,
                             lambda: True)

    assert why(p) is None
    # the vehicle standing on it
    assert why(p, station=np.array([p.x, p.y, s1.yaw])) == "on the station"
    # another pallet set down on it at that stop
    other = PlacedPallet("PX", p.type, p.brick, p.x + 0.3, p.y, p.yaw)
    assert why(p, others=[other]) == "on another pallet"
    assert why(p, others=[p]) is None  # itself is no obstacle
    # the arm placing a brick just above its stack
    top = slot_poses(p, h, [0])[0]
    stack_h = p.type.height + p.type.layers * layer_height(p.type, h)
    over = np.array([[top[0], top[1], stack_h + 0.05, top[3]]])
    assert not arm_clear_of(arm_points(ROBOT.arm, ROBOT.platform, here, over), p, stack_h)
    assert why(p, work=over) == "in the arm's way"
    # the vehicle 8 m on: out of reach
    far = here + np.array([8.0, 0.0, 0.0])
    assert why(p, station=far) == "slots out of reach"
    # the next drive blocked
    assert reuse_failure(p, here, FOOT, [], ROBOT.arm, ROBOT.platform, work, h, lambda: True,
                         lambda: False) == "blocking the drive to the next stop"


def test_a_pallet_in_the_arms_way_at_the_next_stop_is_not_kept():
    """A 4.5 m wall: the second stop turns the vehicle about on the spot, and the first stop's
    pallet, still in reach and off the vehicle (what was checked before), stands where the arm
    places the second stop's bricks."""
    plan, layout, sp = _site([{"id": "A", "start": [0, 0], "end": [4500, 0], "height": 150}])
    refused = _decisions(sp, kept=False, why="in the arm's way")
    assert refused
    by_id = {p.id: p for p in sp.pallets}
    k_of = {s.id: k for k, s in enumerate(sp.stations)}
    for d in refused:
        p, st = by_id[d.pallet], sp.stations[k_of[d.station]]
        h = CAT.brick(p.brick).height
        stack_h = p.type.height + p.type.layers * layer_height(p.type, h)
        assert not arm_clear_of(arm_points(ROBOT.arm, ROBOT.platform, _pose(st), _work(layout, st)), p, stack_h)
        assert p.id not in st.pallets and d.instead in st.pallets
        assert sp.pallet_life[p.id][1] != st.id


@pytest.fixture(scope="module")
def garden(garden_for_robot):
    """The garden's plan, layout and site plan (plan_site_work, default options): the session's
    (tests/conftest.py, planned once per worker). Read them, do not change them."""
    return garden_for_robot.plan, garden_for_robot.layout, garden_for_robot.site


def test_a_valid_pallet_is_kept_and_passes_the_checks_there(garden):
    plan, layout, sp = garden
    kept = _decisions(sp, kept=True)
    assert kept and all(d.rule == RULE_PALLET_KEPT and d.why is None for d in kept)
    by_id = {p.id: p for p in sp.pallets}
    k_of = {s.id: k for k, s in enumerate(sp.stations)}
    for d in kept:
        p, st = by_id[d.pallet], sp.stations[k_of[d.station]]
        assert p.id in st.pallets and k_of[sp.pallet_life[p.id][1]] >= k_of[st.id]
        poly = shapely.Polygon(p.footprint())
        assert not poly.intersects(shapely.Polygon(FOOT.corners(st.x, st.y, st.yaw)))
        h = CAT.brick(p.brick).height
        stack_h = p.type.height + p.type.layers * layer_height(p.type, h)
        assert arm_clear_of(arm_points(ROBOT.arm, ROBOT.platform, _pose(st), _work(layout, st)), p, stack_h)
        picks = np.array([pk.pick_pose for pk in sp.picks if pk.pallet == p.id and pk.station == st.id])
        assert len(picks) and reach_matrix(ROBOT.arm, ROBOT.platform, _pose(st)[None], picks)[0].all()
    assert not sp.collisions
    assert sp.to_json()["site_summary"]["pallet_reuse"]["kept"] == len(kept)
