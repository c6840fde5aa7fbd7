"""Site option ``unreachable: "crew"`` (kbts.site_crew) for what the robot cannot lay besides
the bricks out of reach: a brick whose place move still touches the masonry after the collision
repair, and bricks for whose pallet a stop has no free spot, go to the crew with their reason
(and what rests on them) instead of a plan that collides or no plan at all; a stop short of
room first has the pallets it no longer picks from taken away (kbts.site_pallets.clear_dead)."""
from __future__ import annotations

import numpy as np
import pytest

from kbts.arm_collision import Collision
from kbts.catalog import Catalog
from kbts.layout import layout_plan
from kbts.site import SiteError, plan_site_work
from kbts.spec import check_plan, parse_plan
from motion.robot import load_robot

CAT = Catalog.from_seed()
ROBOT = load_robot()
# (stops "fewest": no split for robot time weighed, tests/kbts/test_station_time.py's; these check the crew's bricks)
FAST = {"optimise_seconds": 0, "reflectors": "off", "optimise_repairs": 0, "bound_seconds": 1.0, "stops": "fewest"}


def _laid(walls, brick="uk-215x102.5x65"):
    doc = {"schema": "wallbuilder/plan@1", "units": "mm", "name": "crew",
           "defaults": {"brick": brick, "mortar": "m4", "thickness": 102.5}, "walls": walls}
    plan = parse_plan(doc)
    check_plan(plan, CAT)
    return plan, layout_plan(plan, CAT)


@pytest.fixture(scope="module")
def wall():
    return _laid([{"id": "A", "start": [0, 0], "end": [1800, 0], "height": 300}])


def _always_colliding(target: str):
    """A check_place_moves that finds ``target``'s place move touching built masonry from
    whatever stop lays it (and nothing else): the repair cannot move it clear."""
    def fake(plan_, layout_, sp, robot, catalog, prober=None):
        for st in sp.stations:
            if target in st.bricks:
                return [Collision(target, st.id, "link E-G touches brick A-c09-001", 0.0)], 1
        return [], 1
    return fake


def test_a_brick_still_colliding_after_the_repair_goes_to_the_crew(wall, monkeypatch):
    import kbts.site as site

    plan, layout = wall
    b = layout.bricks
    target = str(b.id[np.flatnonzero(np.asarray(b.z) == np.min(b.z))[2]])  # a first-course brick
    monkeypatch.setattr(site, "check_place_moves", _always_colliding(target))
    # by default the collision is a warning (or, collisions=error, a refusal): the plan as before
    plain = plan_site_work(plan, layout, CAT, ROBOT, options=FAST)
    assert [c.brick for c in plain.collisions] == [target] and not plain.unreachable
    out = plan_site_work(plan, layout, CAT, ROBOT, options={**FAST, "unreachable": "crew"})
    # old code: the same plan, its collision a warning, nothing for the crew
    assert out.collisions == []
    crew = {c["brick"]: c["why"] for c in out.unreachable}
    assert "arm touches" in crew[target]
    assert len(crew) > 1 and all(w == "rests on a brick the robot cannot lay" for i, w in crew.items() if i != target)
    laid = {i for st in out.stations for i in st.bricks}
    assert target not in laid and not (laid & set(crew))
    assert laid | set(crew) == set(map(str, b.id))  # every brick: the robot's or the crew's
    assert any("for the crew" in w and "arm touches" in w for w in out.warnings)


@pytest.fixture(scope="module")
def two_bricks():
    """Two short walls side by side, of two brick types, one course each: one stop lays both,
    from a pallet of each."""
    return _laid([{"id": "A", "start": [0, 0], "end": [900, 0], "height": 75},
                  {"id": "B", "start": [1200, 0], "end": [2100, 0], "height": 75, "brick": "de-df-240x115x52",
                   "thickness": 115}])


def _room_for_one(real, refuse_type=None):
    """_place_pallet on a site with room for one pallet at a time (any other on site: no free
    spot), and none at all for ``refuse_type``."""
    def fake(k, brick_type, catalog, st_poses, st_side, footprint, base_map, pallets, *a, **kw):
        if pallets or brick_type == refuse_type:
            raise SiteError(f"no free spot for a pallet of {brick_type} (test: room for one)", code="no_pallet_spot")
        return real(k, brick_type, catalog, st_poses, st_side, footprint, base_map, pallets, *a, **kw)
    return fake


def test_a_stop_short_of_room_has_the_pallet_it_is_done_with_taken_away(two_bricks, monkeypatch):
    import kbts.site_pallets as site_pallets

    plan, layout = two_bricks
    monkeypatch.setattr(site_pallets, "_place_pallet", _room_for_one(site_pallets._place_pallet))
    # old code: no_pallet_spot (the first type's pallet still stands where the second needs room)
    out = plan_site_work(plan, layout, CAT, ROBOT, options={**FAST, "collisions": "off"})
    assert not out.unreachable
    by_type = {}
    for p in out.pallets:
        by_type.setdefault(p.brick, []).append(p.id)
    assert set(by_type) == {"uk-215x102.5x65", "de-df-240x115x52"}
    # the crew is told to take the first away at its stop before the next comes
    assert any("taken away during their stop" in w for w in out.warnings)


def test_bricks_without_a_pallet_spot_go_to_the_crew_on_request(two_bricks, monkeypatch):
    import kbts.site_pallets as site_pallets

    plan, layout = two_bricks
    monkeypatch.setattr(site_pallets, "_place_pallet", _room_for_one(site_pallets._place_pallet, "de-df-240x115x52"))
    with pytest.raises(SiteError) as ei:
        plan_site_work(plan, layout, CAT, ROBOT, options={**FAST, "collisions": "off"})
    assert ei.value.code == "no_pallet_spot" and "unreachable=crew" in ei.value.message
    # old code: the same refusal with unreachable=crew (only bricks out of reach went to the crew)
    out = plan_site_work(plan, layout, CAT, ROBOT, options={**FAST, "collisions": "off", "unreachable": "crew"})
    b = layout.bricks
    wall_b = {str(i) for i, w in zip(b.id, b.wall) if w == "B"}
    crew = {c["brick"]: c["why"] for c in out.unreachable}
    assert set(crew) == wall_b and all("no free spot for its pallet" in w for w in crew.values())
    assert {i for st in out.stations for i in st.bricks} == set(map(str, b.id)) - wall_b


def test_a_stop_with_no_spot_has_its_bricks_laid_from_other_stops(two_bricks, monkeypatch):
    import kbts.site_pallets as site_pallets

    plan, layout = two_bricks
    real = site_pallets._place_pallet
    refused: list[np.ndarray] = []  # the first stop B's pallet is placed for: no room there, nor 0.5 m about it

    def fake(k, brick_type, catalog, st_poses, st_side, footprint, base_map, pallets, *a, **kw):
        pose = np.asarray(st_poses[k], float)
        if brick_type == "de-df-240x115x52":
            if not refused:
                refused.append(pose)
            if np.hypot(*(pose[:2] - refused[0][:2])) <= 0.5:
                raise SiteError(f"no free spot for a pallet of {brick_type} (test)", code="no_pallet_spot")
        return real(k, brick_type, catalog, st_poses, st_side, footprint, base_map, pallets, *a, **kw)

    monkeypatch.setattr(site_pallets, "_place_pallet", fake)
    # old code: no_pallet_spot, no plan
    out = plan_site_work(plan, layout, CAT, ROBOT, options={**FAST, "collisions": "off"})
    assert not out.unreachable and out.search["stops_without_spot"] >= 1
    b = layout.bricks
    wall_b = {str(i) for i, w in zip(b.id, b.wall) if w == "B"}
    for st in out.stations:
        if set(st.bricks) & wall_b:
            assert np.hypot(st.x - refused[0][0], st.y - refused[0][1]) > 0.5
    assert any("no free spot for a pallet: its bricks laid from other stops" in w for w in out.warnings)


def test_the_program_counts_a_pallet_stack_of_its_own_brick_height():
    """The program's localisation check (kbts.program._occluders_at) stands each pallet's full
    stack as high as the planner placed it by (its brick's height: 57 mm US modular, 194 mm CMU),
    not 65 mm for every brick (duplex Level 2: a stop the planner saw localise saw 1 reflector
    in the program)."""
    from types import SimpleNamespace

    from kbts.pallet_place import _pallet_type_for
    from kbts.program import _occluders_at
    from kbts.stack import PlacedPallet, full_stack_height

    plan, layout = _laid([{"id": "A", "start": [0, 0], "end": [900, 0], "height": 150}])
    for brick in ("us-modular-194x92x57", "us-cmu-397x194x194"):
        ptype = _pallet_type_for(CAT, brick)
        p = PlacedPallet("P1", ptype, brick, 2.0, 2.0, 0.0)
        sp = SimpleNamespace(pallets=[p], pallet_life={"P1": ("S1", "S1")})
        occ = _occluders_at(plan, layout, sp, np.zeros(len(layout.bricks), bool), 0, {"S1": 0},
                            {brick: CAT.brick(brick).height})
        tall = [o.height for o in occ if o.id == "P1"]
        assert tall == [pytest.approx(full_stack_height(ptype, CAT.brick(brick).height))]



def test_a_stop_whose_pallets_hide_its_reflectors_gets_a_post_more():
    """reflectors auto: a stop that localises on arrival without its pallets but not with them
    (the spot that hides the beam taken for want of another) gets posts so that it localises as
    the program checks it, with the pallets (old code: the program's check failed, 'only 1
    reflector(s) visible', duplex Level 2's S31)."""
    from types import SimpleNamespace

    from kbts.pallet_place import _pallet_type_for
    from kbts.site_localization import Localiser
    from kbts.site_pallet_posts import _stops_occluders, posts_for_pallets
    from kbts.site_types import Station
    from kbts.stack import PlacedPallet

    plan, layout = _laid([{"id": "A", "start": [0, 0], "end": [1800, 0], "height": 150}])
    refl = np.array([[-3.0, -3.0, 0.2], [5.0, -3.0, 0.2], [0.9, -8.0, 0.2]])  # low posts
    loc = Localiser(refl, ROBOT.laser_mount_site, 30.0, (), 5.0)
    st = Station("S1", 0.9, -1.2, 0.0, tuple(map(str, layout.bricks.id)), ("P1",))
    ptype = _pallet_type_for(CAT, "uk-215x102.5x65")
    laser = np.array([st.x - 0.7, st.y])  # (the laser 0.7 m behind the vehicle's centre, 1 m up)
    # a full pallet in each beam, 85 % of the way to its reflector (the beam 0.32 m up there)
    wall_of_pallets = [PlacedPallet(f"P{j}", ptype, "uk-215x102.5x65", *(laser + 0.85 * (r[:2] - laser)), 0.0)
                       for j, r in enumerate(refl, start=1)]
    out = SimpleNamespace(stations=[st], pallets=wall_of_pallets, pallet_life={p.id: ("S1", "S1") for p in wall_of_pallets},
                          reflectors=refl, reflector_posts=None, warnings=[])
    ctx = SimpleNamespace(loc=loc, opts=SimpleNamespace(reflector_mode="auto"), plan=plan, layout=layout,
                          n=len(layout.bricks), catalog=CAT)
    pose = np.array([[st.x, st.y, st.yaw]])
    laid = np.zeros(len(layout.bricks), bool)
    assert loc.admissible(pose, [])[0] and not loc.admissible(pose, _stops_occluders(ctx, out, 0, laid))[0]
    added = posts_for_pallets(ctx, out)
    assert added > 0 and len(out.reflector_posts) == added and len(out.reflectors) == 3 + added
    assert ctx.loc.admissible(pose, _stops_occluders(ctx, out, 0, laid))[0]
    assert any("hide the laser's view" in w for w in out.warnings)
