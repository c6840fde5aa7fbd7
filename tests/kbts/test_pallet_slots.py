"""Which pallet slot feeds which brick (kbts.pallet_slots, rule pallet-slot-shortest-transfers):
the dealt slots are the stack's own, layer by layer (top layer first, each pallet), the estimated
swings never grow, the assignment is the optimum of its estimate (checked against every
permutation of small groups), and the program lays the dealt slots and names the rule."""
from __future__ import annotations

import itertools
import math
from types import SimpleNamespace

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from kbts.applicator import to_arm_frame
from kbts.catalog import Catalog
from kbts.pallet_slots import RULE_SLOTS, DealtOrder, deal_slots, groups, swing_costs
from kbts.program import Pick as PickTask
from kbts.program_order import StationOrder
from kbts.site_types import Pick
from kbts.stack import PlacedPallet, slot_poses
from motion.cycle_estimate import line_top_joints, mortar_joints
from motion.robot import load_robot

CAT = Catalog.from_seed()
ROBOT = load_robot()
STATION = (0.0, 0.0, 0.0)
BAND, PASS = 0.08, 0.215
MOUNT = ROBOT.mortar_applicator.in_arm_frame("front_right", ROBOT.platform.arm_base)
PTYPE = CAT.pallet("euro-1200x800")
BRICK_H = 0.065


def _case(n_bricks: int, first_slot: int, seed: int, pallet_at=(1.7, -0.6), course=None):
    """A station at the origin laying ``n_bricks`` along a wall 0.8 m to its left (site frame),
    in a shuffled order (random courses, or all at height ``course`` [m]), picking slots
    ``first_slot``.. of one pallet in front of it."""
    rng = np.random.default_rng(seed)
    pal = PlacedPallet("P1", PTYPE, "uk-215x102.5x65", pallet_at[0], pallet_at[1], 0.0)
    slots = np.arange(first_slot, first_slot + n_bricks)
    poses = slot_poses(pal, BRICK_H, slots)
    x = rng.uniform(-0.6, 1.2, n_bricks)
    z = 0.0325 + 0.075 * rng.integers(0, 8, n_bricks) if course is None else np.full(n_bricks, course)
    bricks = SimpleNamespace(x=x, y=np.full(n_bricks, 0.85), z=z, yaw=np.zeros(n_bricks))
    layout = SimpleNamespace(bricks=bricks)
    picks = tuple(Pick(i, f"B{i}", "S1", "P1", int(s), tuple(float(v) for v in p))
                  for i, (s, p) in enumerate(zip(slots, poses)))
    order = StationOrder(tuple(int(i) for i in rng.permutation(n_bricks)), picks, "station-order-clear-swings",
                         (0, 0), (0, 0))
    return layout, order


def _costs(layout, order, picks) -> float:
    """The estimate's summed pallet swings of ``picks`` dealt to ``order``'s bricks."""
    b = layout.bricks
    idx = np.asarray(order.bricks)
    ql, _ = line_top_joints(ROBOT.arm, to_arm_frame(ROBOT.platform, STATION, np.c_[b.x[idx], b.y[idx], b.z[idx],
                                                                                   b.yaw[idx]]), BAND)
    qp, _ = line_top_joints(ROBOT.arm, to_arm_frame(ROBOT.platform, STATION, np.array([p.pick_pose for p in picks])),
                            BAND)
    m = mortar_joints(ROBOT.arm, MOUNT, PASS)
    q_from = np.r_[ql[:1], ql[:-1]]
    return float(sum(swing_costs(ROBOT.arm, q_from[i:i + 1], qp[i:i + 1], m[0][None], (0.8, 0.8, 0.8))[0, 0]
                     for i in range(len(picks))))


@settings(max_examples=12, deadline=None)
@given(n=st.integers(2, 40), first=st.integers(0, 60), seed=st.integers(0, 10_000))
def test_dealt_slots_are_the_stacks_own_layer_by_layer_and_never_slower(n, first, seed):
    layout, order = _case(n, first, seed)
    out = deal_slots(ROBOT, STATION, order, layout, BAND, MOUNT, PASS, (0.8, 0.8, 0.8))
    assert out.bricks == order.bricks
    assert sorted(p.slot for p in out.picks) == sorted(p.slot for p in order.picks)
    per_layer = PTYPE.rows * PTYPE.columns
    layers = [p.slot // per_layer for p in out.picks]
    assert layers == [p.slot // per_layer for p in order.picks]  # each brick stays on its layer: top first
    assert [p.pallet for p in out.picks] == [p.pallet for p in order.picks]
    # the assignment is taken on costs rounded to 1 us (COST_DECIMALS): at most that a brick off
    assert _costs(layout, out, out.picks) <= _costs(layout, order, order.picks) + n * 1e-6
    if isinstance(out, DealtOrder):
        assert out.swings_dealt_s <= out.swings_in_stack_order_s + 1e-6
        assert math.isclose(out.swings_dealt_s * n, _costs(layout, out, out.picks), rel_tol=1e-9)
        assert out.to_json()["slots"]["rule"] == RULE_SLOTS


@pytest.mark.parametrize("seed", [1, 2, 3])
def test_the_assignment_is_the_estimates_optimum(seed):
    # The stack straddles the places (the pallet's slots on both sides of the bricks in slew): where
    # every slot lies on one side of every place and pass in each joint (a pallet in front, as at
    # (1.5, -1.0)), cruising swings sum to the same time whatever the dealing, the permutations tie
    # to the last bit, and the stack's order "loses" only by rounding, on some CPUs.
    layout, order = _case(5, 3, seed, pallet_at=(0.3, 1.0), course=0.7575)
    out = deal_slots(ROBOT, STATION, order, layout, BAND, MOUNT, PASS, (0.8, 0.8, 0.8))
    best = min(_costs(layout, order, perm) for perm in itertools.permutations(order.picks))
    assert math.isclose(_costs(layout, out, out.picks), best, rel_tol=1e-9, abs_tol=5e-6)  # rounded to 1 us
    assert best < _costs(layout, order, order.picks) - 0.1  # [s]: the case tells dealt from the stack's order


def test_the_dealing_does_not_follow_the_last_bits_of_tied_costs(monkeypatch):
    # Dealings that tie in exact arithmetic (cruising swings sum alike) came out different on
    # CPUs whose numpy computes sin/cos with other last bits (AVX-512 vs AVX2 loops): the same
    # plan got other slots, the simulated cycle 0.07 s longer. The last bits must not decide.
    import kbts.pallet_slots as ps

    layout, order = _case(6, 0, 4)

    def tied(rng):  # a swing in + a swing out: dealings that sum to the same, up to the last bits
        def costs(arm, q_from, q_pick, q_to, scales):
            n = len(q_from)
            # each brick's own stack slot 0.3 s worse: every derangement is optimal
            exact = np.add.outer(np.linspace(1.0, 2.0, n), np.linspace(0.5, 0.9, n)) + 0.3 * np.eye(n)
            return exact * (1.0 + 1e-15 * rng.standard_normal((n, n)))
        return costs

    dealt = set()
    for seed in range(6):
        monkeypatch.setattr(ps, "swing_costs", tied(np.random.default_rng(seed)))
        dealt.add(tuple(p.slot for p in deal_slots(ROBOT, STATION, order, layout, BAND, MOUNT, PASS).picks))
    assert len(dealt) == 1 and dealt != {tuple(p.slot for p in order.picks)}


def test_groups_split_by_pallet_and_layer():
    poses = [(0, 0, 0.1, 0), (0, 0, 0.165, 0), (0, 0, 0.1, 0), (0, 0, 0.1, 0)]
    picks = [Pick(i, f"B{i}", "S1", pal, i, p) for i, (pal, p) in enumerate(zip(["P1", "P1", "P1", "P2"], poses))]
    assert sorted(map(tuple, groups(picks))) == [(0, 2), (1,), (3,)]


def test_out_of_reach_or_a_single_brick_keeps_the_order():
    layout, order = _case(1, 0, 0)
    assert deal_slots(ROBOT, STATION, order, layout, BAND, MOUNT, PASS) is order
    layout, order = _case(4, 0, 0, pallet_at=(6.0, 0.0))  # the pallet out of reach
    assert deal_slots(ROBOT, STATION, order, layout, BAND, MOUNT, PASS) is order


@pytest.fixture(scope="module")
def garden(garden_for_robot):
    """The garden wall checked and planned for the robot: the session's garden_for_robot
    (tests/conftest.py: run_plan for the default robot, planned once per test process)."""
    return garden_for_robot


def test_the_program_lays_the_dealt_slots_top_layer_first_and_names_the_rule(garden):
    o = garden
    orders = {d["station"]: d for d in o.document["brick_order"]}
    per_layer = {p.id: p.type.rows * p.type.columns for p in o.site.pallets}
    site_slots: dict[tuple[str, str], list[int]] = {}
    for p in o.site.picks:
        site_slots.setdefault((p.station, p.pallet), []).append(p.slot)
    gained = 0.0
    for stn in o.site.stations:
        s = orders[stn.id]["slots"]
        assert s["rule"] == RULE_SLOTS
        est = s["estimated_pallet_swings_s"]
        assert est["dealt"] <= est["stack_order"]
        gained += est["stack_order"] - est["dealt"]
        picks = [t for t in o.program.of_station(stn.id) if isinstance(t, PickTask)]
        by_pallet: dict[str, list[int]] = {}
        for t in picks:
            by_pallet.setdefault(t.pallet, []).append(t.slot)
        for pal, slots in by_pallet.items():
            assert sorted(slots) == sorted(site_slots[(stn.id, pal)])  # the same slots, only dealt again
            layer = [sl // per_layer[pal] for sl in slots]
            assert layer == sorted(layer)  # a layer emptied before the one below
    assert gained > 0.1  # the garden's pallets lie beside the work: dealing them saves swings


def test_the_place_turn_rule_reaches_the_program_and_the_cycle(garden):
    """Rule place-turn-least sets the place's place_turn_limit (a quarter turn) in the parameter
    set the program names, and the cycle the simulator runs takes it."""
    sets = garden.document["parameter_sets"]
    got = sets["uk-215x102.5x65/m4"]["place"]["place_turn_limit"]
    assert got["rule"] == "place-turn-least" and got["unit"] == "rad"
    assert math.isclose(got["value"], math.pi / 2, rel_tol=1e-4)
    place = next(t for t in garden.program.tasks if t.task == "place")
    assert math.isclose(place.parameters.cycle.place_turn_limit, got["value"])
