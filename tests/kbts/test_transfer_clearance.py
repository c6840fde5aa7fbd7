"""Rule ``pallet-across-wall`` (:mod:`kbts.transfer_clearance`, :mod:`kbts.site_pallets`): a stop's
pallet may stand across the wall it builds only where the arm's free motions over the masonry
clear it, or rise over it where that pays (rule ``free-motion-rises-over-masonry``,
:mod:`kbts.site_pallets_across`); such a pallet names the rules; the plan's exact check of the
sampled cycles finds no contact; a spot whose transfer would cross built masonry is refused
where the rise does not pay."""
from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as hst
import shapely

from kbts.catalog import Catalog
from kbts.site import plan_site_work
from kbts.site_world import wall_footprint
from kbts.transfer_clearance import RULE_ACROSS, _sat_overlap, across_rule, check_transfers, crossing_clear
from motion.robot import load_robot
from tests.kbts.test_station_cycles import _garden  # (the garden plan and its layout)

CAT = Catalog.from_seed()
ROBOT = load_robot()


@pytest.fixture(scope="module")
def garden_plan(garden_for_robot):
    """The garden's plan, layout and site plan (plan_site_work, default options): the session's
    (tests/conftest.py, planned once per worker). Read them, do not change them."""
    return garden_for_robot.plan, garden_for_robot.layout, garden_for_robot.site


def _across(plan, robot, st, p) -> bool:
    from kbts.reach import arm_base_pose

    base = arm_base_pose(robot.platform, np.array([[st.x, st.y, st.yaw]], float))[0]
    line = shapely.LineString([(base[0], base[1]), (p.x, p.y)])
    return any(line.intersects(shapely.Polygon(wall_footprint(w, 0.0).polygon)) for w in plan.walls)


def test_the_rule_is_in_the_catalogue():
    r = across_rule(CAT, "uk-215x102.5x65", "m4", 0.08)
    assert r is not None and 0 < r.clearance < 0.015 and r.max_wall_height > 0.9


def test_a_pallet_across_the_wall_is_chosen_and_named_by_its_rule(garden_plan):
    plan, layout, sp = garden_plan
    across = [p for p in sp.pallets if p.rule == RULE_ACROSS]
    assert across, [(p.id, p.rule) for p in sp.pallets]
    stations = {st.id: st for st in sp.stations}
    for p in across:
        first = sp.pallet_life[p.id][0]
        assert _across(plan, ROBOT, stations[first], p)  # the arm reaches it over the wall
        assert "across the wall" in p.note and RULE_ACROSS in p.note
        assert any(pk.pallet == p.id for pk in sp.picks)
    js = sp.to_json()
    assert any(q["placed_by"]["rule"] == RULE_ACROSS for q in js["pallets"] if "placed_by" in q)
    summary = js["site_summary"]["arm_collision"]
    assert 0 < summary["transfers_checked"] <= summary["bricks_picked_across"]
    assert summary["transfers_colliding"] == 0


def test_no_pallet_stands_across_a_wall_unless_the_rule_set_it(garden_plan):
    # before the rule a pallet across the wall was taken by the transfers estimate alone, its
    # transfers over the masonry unchecked (the garden's S2 picked 155 bricks so)
    plan, layout, sp = garden_plan
    stations = {st.id: st for st in sp.stations}
    for p in sp.pallets:
        for sid in {pk.station for pk in sp.picks if pk.pallet == p.id}:
            if _across(plan, ROBOT, stations[sid], p):
                assert p.rule == RULE_ACROSS, (p.id, sid, p.rule)


def test_the_sampled_free_motions_to_the_pallet_across_clear_the_masonry(garden_plan):
    plan, layout, sp = garden_plan
    cols, n, total = check_transfers(plan, layout, sp, ROBOT, CAT, max_cycles=None)
    assert n == total == sum(1 for pk in sp.picks if pk.pallet in {p.id for p in sp.pallets if p.rule == RULE_ACROSS})
    assert cols == []


def test_every_garden_cycle_keeps_its_free_motions_above_the_masonry(garden_plan):
    # session 12: the blends ran down from a line's top at once, into the masonry they passed
    # over: of the garden's 246 cycles the exact check (held brick or open jaws, the rule's 10 mm)
    # found 24 touching (S2's top-course returns in the course below, transfers into a place
    # low over its neighbours, transfers to the mortar pass over S1's finished stretch)
    plan, layout, sp = garden_plan
    cols, n, total = check_transfers(plan, layout, sp, ROBOT, CAT, max_cycles=None, scope="all")
    assert n == total == len(sp.picks)
    assert cols == []


def test_the_exact_check_finds_the_blends_planned_without_the_masonry(monkeypatch, garden_plan):
    # the same cycles planned as before (the free motions weighing the band tops alone): the
    # check finds their contacts (it is not vacuous), in the free motions only; on the garden's
    # fewest stops (2: S2's top-course returns among them; the default's 3 stops touch in the
    # transfers only)
    import kbts.transfer_clearance as tc
    from kbts.site import plan_site_work

    plan, layout, _ = garden_plan
    sp = plan_site_work(plan, layout, CAT, ROBOT, options={"stops": "fewest"})
    monkeypatch.setattr(tc._Cycler, "masonry", lambda self, *a: None)
    cols, n, total = check_transfers(plan, layout, sp, ROBOT, CAT, max_cycles=None, scope="all")
    assert n == total and cols
    assert {c.phase for c in cols} <= {"return", "transfer", "transfer_place"}
    assert "return" in {c.phase for c in cols}


def test_the_check_names_its_scope():
    with pytest.raises(ValueError, match="scope"):
        check_transfers(None, None, None, ROBOT, CAT, scope="some")


def test_bricks_over_built_masonry_are_picked_across_where_their_rise_pays(garden_plan):
    # rule free-motion-rises-over-masonry: the pallet across serves the courses whose free
    # motions must rise over the wall built by then where the rise's estimate (the schedule's,
    # motion.cycle_estimate.clearing_extras) is less than what picking there saves on the
    # transfers; the others (upper courses only) come from a pallet on the vehicle's side (since
    # session 15's phased estimate of the rise, none on the garden: its top courses pay too)
    from kbts.site_pallets_across import RULE_RISE

    plan, layout, sp = garden_plan
    across = {p.id for p in sp.pallets if p.rule == RULE_ACROSS}
    b = layout.bricks
    st = next(s for s in sp.stations if any(pk.station == s.id and pk.pallet in across for pk in sp.picks))
    side = [pk for pk in sp.picks if pk.station == st.id and pk.pallet not in across
            and sp.pallet_life[pk.pallet][0] == st.id]  # (not what is left on the last stop's pallet)
    assert all(float(b.z[pk.brick_index]) > 0.6 for pk in side)
    rise = sp.to_json()["site_summary"]["free_motion_rise"]
    assert rise["rule"] == RULE_RISE and rise["bricks"] > 0
    assert set(rise["pallets"]) <= across
    assert 0 < rise["mean_extra_s"] and rise["estimated_extra_s"] == pytest.approx(
        rise["mean_extra_s"] * rise["bricks"], abs=0.001 * rise["bricks"])  # (each rounded to the ms)
    saving = max(r["saving_s_per_brick"] for r in rise["pallets"].values())
    assert rise["mean_extra_s"] <= saving  # (each brick's rise is, and they are averaged)
    # courses above the mortar pass (0.75 m: their transfers cross the wall built above it) are
    # picked across now, each rising one named
    rising = [pk for pk in sp.picks if pk.pallet in across and float(b.z[pk.brick_index]) > 0.75]
    assert rising and set(rise["first_bricks"]) <= {pk.brick for pk in sp.picks if pk.pallet in across}
    for p in sp.pallets:
        if p.id in rise["pallets"]:
            assert RULE_RISE in p.note


def test_a_spot_across_whose_transfer_would_collide_is_refused():
    # the planner's own check on a pallet across the garden wall: the first course's brick is
    # clear, a top-course brick (the wall built below it to 0.825 m) is not
    from kbts.site_context import site_context, site_world
    from kbts.site_options import SiteOptions
    from kbts.site_pallets import SitePallets
    from kbts.site_stops import choose_stops, stop_bound
    from kbts.stack import PlacedPallet

    plan, layout = _garden()
    ctx = site_world(plan, layout, CAT, ROBOT, SiteOptions())
    site_context(ctx)
    choice = choose_stops(ctx, stop_bound(ctx))
    spp = SitePallets(ctx, choice.seq, choice.sets, choice.lintel_at)
    b = layout.bricks
    k = int(np.argmax([len(s) for s in choice.sets]))
    st = ctx.cands.poses[choice.seq[k]]
    ptype = CAT.pallet("euro-1200x800")
    # straight across the wall (y = 0) from the arm base, the deck 0.11 m beyond the margin
    ax = st[0] + math.cos(st[2]) * ROBOT.platform.arm_base[0]
    p = PlacedPallet("PX", ptype, "uk-215x102.5x65", float(ax), -(0.05125 + 0.11 + 0.40), 0.0)
    own = np.asarray(choice.sets[k])
    def facing(z):  # the stop's brick of that course nearest the arm's foot on the wall
        row = own[np.abs(b.z[own] - z) < 1e-3]
        return row[np.argmin(np.abs(b.x[row] - ax))]
    lowest, highest = facing(b.z[own].min()), facing(b.z[own].max())
    assert spp.across_clear(k, p, int(lowest), 0) is None
    why = spp.across_clear(k, p, int(highest), p.capacity - 1)
    assert why is not None and "not clear of the masonry" in why
    # rule free-motion-rises-over-masonry: the rise over the wall takes time (the schedule's
    # estimate), none for the first course; taken where the pallet saves more than that
    rise = spp.rise_extra(k, p, int(highest), p.capacity - 1, None)
    assert 0.05 < rise < 3.0
    assert spp.rise_extra(k, p, int(lowest), 0, None) == pytest.approx(0.0, abs=1e-9)
    assert spp.across_clear(k, p, int(highest), p.capacity - 1, saving=rise + 0.01) is None
    why = spp.across_clear(k, p, int(highest), p.capacity - 1, saving=rise - 0.01)
    assert why is not None and "does not pay" in why


def test_crossing_clear_against_a_box_wall():
    # a wall of boxes 0.9 m high along y = 0 between an arm at y = 1 and a pick at y = -0.7
    xs = np.arange(-1.0, 1.01, 0.225)
    C = np.c_[xs, np.zeros_like(xs), np.full_like(xs, 0.45)]
    E = np.tile([0.11, 0.05, 0.45], (len(xs), 1))
    boxes = (C, E, np.zeros(len(xs)))
    base = (0.0, 1.0, 0.55, 0.0)
    everything = np.ones(len(xs), bool)
    assert not crossing_clear(base, (0.0, 0.3), (0.0, -0.7), 0.70, boxes, everything, 0.15)
    assert crossing_clear(base, (0.0, 0.3), (0.0, -0.7), 0.95, boxes, everything, 0.15)
    assert crossing_clear(base, (0.0, 0.3), (0.0, -0.7), 0.70, boxes, np.zeros(len(xs), bool), 0.15)
    # a motion on the arm's side, away from the wall's stretch
    assert crossing_clear(base, (0.0, 1.6), (0.6, 1.8), 0.70, boxes, everything, 0.15)


def test_the_box_overlap_is_the_separating_axes_one():
    h = np.array([0.11, 0.05, 0.03])
    C = np.array([[0.0, 0.0, 0.0]])
    E = np.array([[0.11, 0.05, 0.03]])
    Y = np.array([0.0])
    # side by side along x with a 1 mm gap: apart; turned a quarter, the same centres: apart / overlapping
    P = np.array([[0.221, 0.0, 0.0], [0.219, 0.0, 0.0], [0.0, 0.0, 0.061], [0.0, 0.0, 0.059], [0.0, 0.161, 0.0]])
    got = _sat_overlap(P, np.array([0.0, 0.0, 0.0, 0.0, math.pi / 2]), h, C, E, Y)[:, 0]
    assert got.tolist() == [False, True, False, True, False]
    got = _sat_overlap(np.array([[0.0, 0.159, 0.0]]), np.array([math.pi / 2]), h, C, E, Y)[:, 0]
    assert got.tolist() == [True]


def test_without_the_rule_no_pallet_stands_across_a_wall():
    # the catalogue without rule pallet-across-wall: every spot across the wall refused (before
    # the rule the garden's S2 picked from a pallet across it regardless)
    plan, layout = _garden()
    cat = replace(CAT, rules={k: v for k, v in CAT.rules.items() if k != RULE_ACROSS})
    sp = plan_site_work(plan, layout, cat, ROBOT, options={"stops": "fewest"})  # the pallets checked, not a split
    stations = {st.id: st for st in sp.stations}
    assert not any(_across(plan, ROBOT, stations[pk.station], p) for p in sp.pallets for pk in sp.picks
                   if pk.pallet == p.id)
    assert sp.transfer_bricks == 0


@given(hst.lists(hst.integers(1, 60), min_size=1, max_size=6), hst.integers(9, 120))
@settings(max_examples=60, deadline=None)
def test_the_sampled_check_builds_no_more_cycles_than_its_limit(stops, limit):
    # the check's sample (runs of consecutive cycles of one stop): the cycles built (those
    # checked and the one before each run's first, which it chains on) never exceed the limit,
    # and every cycle checked is in scope
    from kbts.transfer_clearance import _sample_runs

    todo = [(r, t) for r, n in enumerate(stops) for t in range(n)]
    if len(todo) <= limit:
        return
    got = _sample_runs(todo, limit)
    assert len(got) and len(set(got.tolist())) == len(got)
    built = len(got) + sum(1 for j in got if todo[j][1] > 0 and (j - 1) not in set(got.tolist()))
    assert built <= limit
    assert got.min() >= 0 and got.max() < len(todo)
