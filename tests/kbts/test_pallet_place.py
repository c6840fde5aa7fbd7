"""Pallets and the mortar applicator placed for time (issue 18, item 3): a pallet spot among
the admissible ones with the shortest estimated transfers, the applicator on the deck mount
between pallet and wall, each named by its rule; every validity check of the reach-only
placement still holds."""
from __future__ import annotations

import json
import math

import numpy as np
import pytest
import shapely

import kbts.site as site_mod
import kbts.site_pallets as site_pallets_mod  # where the site planner calls _place_pallet
from kbts.applicator import RULE_MOUNT, RULE_PALLET, RULE_PALLET_REACH, choose_mount, mount_costs, to_arm_frame
from kbts.catalog import Catalog
from kbts.layout import layout_plan
from kbts.program import MortarPass, build_program
from kbts.reach import reach_matrix
from kbts.site import plan_site_work, wall_footprint
from kbts.spec import check_plan, parse_plan
from kbts.stack import slot_poses
from motion.robot import load_robot

CAT = Catalog.from_seed()
ROBOT = load_robot()


def _small_wall():
    doc = {"schema": "wallbuilder/plan@1", "units": "mm", "name": "short",
           "defaults": {"brick": "uk-215x102.5x65", "mortar": "m4", "thickness": 102.5},
           "site": {"boundary": [[-3000, -3000], [5000, -3000], [5000, 3000], [-3000, 3000]],
                    "reflectors": [[-2000, -2000, 500], [4000, -2000, 500], [1000, 2500, 500]]},
           "walls": [{"id": "W", "start": [0, 0], "end": [1800, 0], "height": 300}]}
    plan = parse_plan(doc)
    check_plan(plan, CAT)
    return plan, layout_plan(plan, CAT)


def _swing(sp, layout) -> float:
    """Mean slew [rad] between a brick's pick and its place about the arm axis of its station."""
    b = layout.bricks
    picks = {p.brick: p for p in sp.picks}
    out = []
    for st in sp.stations:
        for bid in st.bricks:
            i = int(np.flatnonzero(b.id == bid)[0])
            pk = to_arm_frame(ROBOT.platform, (st.x, st.y, st.yaw), [picks[bid].pick_pose])[0]
            pl = to_arm_frame(ROBOT.platform, (st.x, st.y, st.yaw), [[b.x[i], b.y[i], b.z[i], b.yaw[i]]])[0]
            out.append(abs(math.remainder(math.atan2(pk[1], pk[0]) - math.atan2(pl[1], pl[0]), 2 * math.pi)))
    return float(np.mean(out))


def _transfers(sp, layout) -> float:
    """Estimated transfers per brick [s] with each station's best applicator mount."""
    b = layout.bricks
    picks = {p.brick: p for p in sp.picks}
    tot = []
    for st in sp.stations:
        idx = [int(np.flatnonzero(b.id == bid)[0]) for bid in st.bricks]
        pk = np.array([picks[bid].pick_pose for bid in st.bricks])
        pl = np.c_[b.x[idx], b.y[idx], b.z[idx], b.yaw[idx]]
        tot.append(min(mount_costs(ROBOT, (st.x, st.y, st.yaw), pk, pl).values()))
    return float(np.mean(tot))


@pytest.fixture(scope="module")
def both():
    plan, layout = _small_wall()
    timed = plan_site_work(plan, layout, CAT, ROBOT)
    orig = site_pallets_mod._place_pallet

    def reach_only(*a, work=None, robot=None, **kw):
        return orig(*a, **kw)
    mp = pytest.MonkeyPatch()
    mp.setattr(site_pallets_mod, "_place_pallet", reach_only)
    try:
        reach = plan_site_work(plan, layout, CAT, ROBOT)
    finally:
        mp.undo()
    return plan, layout, timed, reach


def test_pallet_spot_shortens_the_swing_and_the_transfers(both):
    plan, layout, timed, reach = both
    assert [p.rule for p in timed.pallets] == [RULE_PALLET] * len(timed.pallets)
    assert [p.rule for p in reach.pallets] == [RULE_PALLET_REACH] * len(reach.pallets)
    # (since the estimate's mortar pass keeps one half turn end to end, the planner stands this
    # wall's stop turned 45 deg, where even the first spot in reach is nearer the work: swing
    # 0.95 -> 0.64 rad, transfers 7.64 -> 6.89 s; at the old stop 2.81 -> 0.59 rad, 13.3 -> 6.7 s)
    assert _swing(timed, layout) < 0.75 * _swing(reach, layout)
    assert _transfers(timed, layout) < _transfers(reach, layout) - 0.5
    d = timed.to_json()["pallets"][0]["placed_by"]
    assert d["rule"] == RULE_PALLET and "estimated transfers" in d["why"]


def test_the_timed_pallet_keeps_every_validity_check(both):
    plan, layout, timed, _ = both
    walls = [shapely.Polygon(wall_footprint(w, 0.0).polygon) for w in plan.walls]
    boundary = shapely.Polygon(plan.site.boundary)
    for p in timed.pallets:
        poly = shapely.Polygon(p.footprint())
        assert boundary.contains(poly)
        assert all(poly.intersection(w).area < 1e-9 for w in walls)
        first = next(s for s in timed.stations if s.id == timed.pallet_life[p.id][0])
        slots = slot_poses(p, CAT.brick(p.brick).height, np.arange(p.capacity))
        assert reach_matrix(ROBOT.arm, ROBOT.platform, np.array([[first.x, first.y, first.yaw]]), slots)[0].all()
        for s in timed.stations:  # off the vehicle
            assert not poly.intersects(shapely.Polygon(site_mod.Footprint(ROBOT.platform.length, ROBOT.platform.width)
                                                       .corners(s.x, s.y, s.yaw)))
    assert not timed.collisions  # the arm placing the bricks keeps clear of the pallet


def test_applicator_mount_between_pallet_and_wall(both):
    plan, layout, timed, _ = both
    prog = build_program(plan, layout, timed, CAT, ROBOT)
    mortars = [t for t in prog.tasks if isinstance(t, MortarPass)]
    assert mortars and all(t.applicator is not None and t.applicator.rule == RULE_MOUNT for t in mortars)
    for a in prog.applicators:
        # null: the default mount's applicator would meet the masonry there (never chosen)
        assert a["default_mount_transfers_s"] is None or a["estimated_transfers_s"] <= a["default_mount_transfers_s"] + 1e-9
        assert a["estimated_transfers_s"] is not None
    json.dumps(prog.to_json(), allow_nan=False)  # JSON as the service stores it: no infinity
    doc = prog.to_json()
    assert doc["mortar_applicator"][0]["rule"] == RULE_MOUNT
    assert next(t for t in doc["program"] if t["task"] == "mortar")["applicator"]["rule"] == RULE_MOUNT


def test_choose_mount_on_the_wall_side():
    """A wall on the vehicle's left, the picks ahead: the applicator goes on a left mount, and a
    wall on the right puts it on a right one."""
    st = (0.0, 0.0, 0.0)
    ax = ROBOT.platform.arm_base[0]
    picks = np.array([[ax + 1.4, 0.0, 0.8, 0.0]] * 6)
    for side in (1.0, -1.0):
        places = np.array([[ax + x, side * 0.85, 0.05, 0.0] for x in np.linspace(-0.4, 1.2, 6)])
        ch = choose_mount(ROBOT, st, picks, places, 0.215, 0.08, (0.8, 1.0, 0.512))
        assert math.copysign(1.0, ch.station[1]) == side, ch
        assert ch.transfers_s < ch.default_transfers_s or ch.name == ROBOT.mortar_applicator.default


def test_a_pallet_under_the_arm_reaching_the_first_course_is_not_clear():
    """The arm reaching a first-course brick 2 m ahead comes down low over the ground before it:
    a full pallet there is in the way of its links (held brick aside), the same pallet nearer
    the column or behind the vehicle is not."""
    from kbts.pallet_place import arm_clear_of, arm_points
    from kbts.stack import PlacedPallet

    ptype = CAT.pallet("euro-1200x800")
    ax = ROBOT.platform.arm_base[0]
    work = np.array([[ax + 2.0, 0.0, 0.0325, 0.0]])
    links, held = arm_points(ROBOT.arm, ROBOT.platform, (0.0, 0.0, 0.0), work)
    assert len(links) and len(held) == 2  # at the place pose and above it
    h = ptype.height + ptype.layers * 0.065

    def clear(x):
        return arm_clear_of((links, held[:0]), PlacedPallet("A", ptype, "uk-215x102.5x65", x, 0.0, 0.0), h)
    assert not clear(ax + 1.4)  # deck 0.8 .. 2.0 m ahead of the column, under the link E-G
    assert clear(ax + 1.0) and clear(-1.6)
    assert not arm_clear_of((links, held), PlacedPallet("B", ptype, "uk-215x102.5x65", ax + 1.9, 0.0, 0.0), h)


def test_the_simulated_cycle_passes_over_the_stations_mount(both):
    """The executor builds each cycle with the applicator where the mortar task's mount puts it
    (a job's own mortar_station override still wins)."""
    from types import SimpleNamespace

    from kbts.program import Place
    from sim.execute.phases.brick import plan_params

    plan, layout, timed, _ = both
    prog = build_program(plan, layout, timed, CAT, ROBOT)
    mortar = next(t for t in prog.tasks if isinstance(t, MortarPass))
    place = next(t for t in prog.tasks if isinstance(t, Place))
    ex = SimpleNamespace(opt=SimpleNamespace(params=None))
    assert plan_params(ex, place, mortar).mortar_station == pytest.approx(mortar.applicator.station)
    assert plan_params(ex, place).mortar_station == place.parameters.cycle.mortar_station
    ex.opt.params = {"mortar_station": (-0.2, -0.75, 0.2, 0.0)}
    assert plan_params(ex, place, mortar).mortar_station == (-0.2, -0.75, 0.2, 0.0)


def test_the_estimate_weighs_only_mounts_the_program_may_clamp_on():
    """A mount ruled out (its applicator body would meet the masonry) costs inf in the pallet
    spot's estimate: the best of the others is taken, never cheaper than with every mount."""
    from kbts.applicator import StationEstimate

    st = (0.0, 0.0, 0.0)
    ax = ROBOT.platform.arm_base[0]
    places = np.array([[ax + x, 0.85, 0.05, 0.0] for x in np.linspace(-0.4, 1.2, 6)])
    picks = np.array([[ax + 1.4, 0.0, 0.8, 0.0]] * 6)
    est = StationEstimate(ROBOT, st, places)
    free_cost, free_mount = est.best(picks[est.index])
    cost, mount = est.best(picks[est.index], lambda name: name != free_mount)
    assert mount != free_mount and cost >= free_cost - 1e-9
    assert math.isinf(est.best(picks[est.index], lambda name: False)[0])


def test_the_estimate_of_many_spots_at_once_is_each_spots():
    """StationEstimate.best_many (the pallet spots' estimates in one batch) gives each spot's
    best, spots out of reach (inf) among them, the mounts ruled out as in best."""
    from kbts.applicator import StationEstimate

    st = (0.0, 0.0, 0.0)
    ax = ROBOT.platform.arm_base[0]
    places = np.array([[ax + x, 0.85, 0.05, 0.0] for x in np.linspace(-0.4, 1.2, 6)])
    est = StationEstimate(ROBOT, st, places)
    spots = [np.array([[ax + dx, dy, 0.8, 0.0]] * len(est.index))
             for dx, dy in ((1.4, 0.0), (1.0, -0.6), (9.0, 0.0), (0.6, -1.0))]  # (9 m: out of reach)
    for allowed in (None, lambda name: name != "front_left"):
        many = est.best_many(spots, allowed)
        one = [est.best(p, allowed) for p in spots]
        assert [m for _, m in many] == [m for _, m in one]
        assert np.allclose([c for c, _ in many], [c for c, _ in one], rtol=1e-12, atol=0)
        assert math.isinf(many[2][0]) and math.isfinite(many[0][0])
    assert est.best_many([]) == []


def test_the_pallet_is_placed_for_the_mount_the_program_clamps_on(garden_for_robot):
    """The pallet's note names the mount its estimate assumed: the one the program then
    chooses at that station (site planning weighs only mounts clear of the masonry). On the
    garden wall the front-left mount at S1 would meet the wall: the pallet was placed for it and
    the program clamped on front-right, with the pallet in the wrong spot for that. (The garden
    as planned for the robot: the session's garden_for_robot, tests/conftest.py.)"""
    out = garden_for_robot
    chosen = {a["station"]: a["mount"] for a in out.program.applicators}
    timed = [p for p in out.site.pallets if p.rule == RULE_PALLET]
    assert timed
    for p in timed:
        first = out.site.pallet_life[p.id][0]
        assert f"on mount {chosen[first]}," in p.note, (p.id, p.note, chosen)


def test_mount_clearance_agrees_with_the_body_check(both):
    from kbts.applicator_body import applicator_hits, mount_clearance

    plan, layout, timed, _ = both
    st = timed.stations[0]
    pose = (st.x, st.y, st.yaw)
    app = ROBOT.mortar_applicator
    clear = mount_clearance(layout, plan, ROBOT, pose, 0.215, 0.065)
    for name in app.mounts:
        hit = applicator_hits(layout, plan, ROBOT.platform, pose, app.in_arm_frame(name, ROBOT.platform.arm_base),
                              0.215, 0.065, app.body, app.body_gap)
        assert clear(name) == (hit is None)
