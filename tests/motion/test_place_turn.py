"""The held brick's turn between grip and release (CycleParams.place_turn_limit, rule
place-turn-least): the place's half turn keeps it within the limit where reachable, the batch
timing takes the same half turn as the sampled cycle, a blended cycle with it stays within every
joint limit and is continuous, and a rigid localisation offset then cancels instead of doubling."""
from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from motion.errors import UnreachableError
from motion.pickplace import CycleParams, _choose, brick_cycle, cycle_times, tool_yaw
from motion.profiles import check_limits
from motion.robot import load_robot

ARM = load_robot().arm
LIMIT = math.pi / 2
BLEND = CycleParams(transfer_method="blend", approach_height=0.10, retract_height=0.10, clearance_band=0.08,
                    place_turn_limit=LIMIT, mortar_station=(0.57, -0.63, 0.20, 0.733), mortar_pass_length=0.215)


def pose(r, phi, z, yaw):
    return ARM.brick_tool_pose(r * math.cos(phi), r * math.sin(phi), z, yaw)


def _turn(a, b) -> float:
    return abs(math.remainder(float(tool_yaw(b) - tool_yaw(a)), 2 * math.pi))


def _chosen(pick_T, place_T, params):
    lifts = (params.approach_height, params.retract_height)
    pick = _choose(ARM, pick_T, params, lifts)
    return pick, _choose(ARM, place_T, params, (*lifts, params.settle_height), ref=pick)


def _landing_error(pick, place, t) -> float:
    """[m] how far the brick lands off when the tool stands ``t`` (3,) off in the world at the
    grip and at the release (the vehicle's localisation offset): gripped t off, carried, let go."""
    E = np.eye(4)
    E[:3, 3] = t
    slot = pick.copy()  # the brick's frame where the arm was sent: the tool's there
    rel = np.linalg.inv(E @ pick) @ slot
    landed = E @ place @ rel
    return float(np.linalg.norm(landed[:3, 3] - place[:3, 3]))


@settings(max_examples=60, deadline=None)
@given(r1=st.floats(1.0, 1.9), p1=st.floats(-3.0, 3.0), z1=st.floats(0.0, 0.6), y1=st.floats(-3.1, 3.1),
       r2=st.floats(1.0, 1.9), p2=st.floats(-3.0, 3.0), z2=st.floats(-0.3, 1.2), y2=st.floats(-3.1, 3.1),
       tx=st.floats(-2e-3, 2e-3), ty=st.floats(-2e-3, 2e-3))
def test_the_place_half_turn_keeps_the_turn_within_the_limit_and_the_offset_from_doubling(
        r1, p1, z1, y1, r2, p2, z2, y2, tx, ty):
    pick_T, place_T = pose(r1, p1, z1, y1), pose(r2, p2, z2, y2)
    free = CycleParams()
    try:
        pick, place = _chosen(pick_T, place_T, CycleParams(place_turn_limit=LIMIT))
        _, place_free = _chosen(pick_T, place_T, free)
    except UnreachableError:
        return
    flipped_ok = True
    try:
        _choose(ARM, place_T, CycleParams(symmetric_brick=False), (0.15, 0.15, 0.02))
        from motion.pickplace import _flip
        _choose(ARM, _flip(place_T), CycleParams(symmetric_brick=False), (0.15, 0.15, 0.02))
    except UnreachableError:
        flipped_ok = False
    if flipped_ok:  # both half turns reachable: the limit holds
        assert _turn(pick, place) <= LIMIT + 1e-9
    t = np.array([tx, ty, 0.0])
    e = _landing_error(pick, place, t)
    assert e <= math.sqrt(2) * np.linalg.norm(t) + 1e-12 or not flipped_ok
    assert e == pytest.approx(2 * np.linalg.norm(t) * math.sin(_turn(pick, place) / 2), abs=1e-12)
    assert e <= _landing_error(pick, place_free, t) + 1e-12 or not flipped_ok


def test_batch_times_take_the_same_half_turn_as_the_sampled_cycle():
    rng = np.random.default_rng(11)
    params = CycleParams(place_turn_limit=LIMIT)
    picks, places, cyc = [], [], []
    q_prev = ARM.home
    turned = 0
    while len(cyc) < 4 or (turned == 0 and len(cyc) < 12):
        pk = pose(rng.uniform(1.0, 1.3), rng.uniform(-1.2, -0.6), rng.uniform(0.0, 0.6), rng.uniform(-3, 3))
        pl = pose(rng.uniform(1.2, 1.9), rng.uniform(0.3, 1.6), rng.uniform(-0.2, 1.0), rng.uniform(-3, 3))
        try:
            c = brick_cycle(ARM, pk, pl, params, start_q=q_prev)
        except UnreachableError:
            continue
        _, free = _chosen(pk, pl, CycleParams())
        turned += int(not np.allclose(free, c.poses["place"]))
        q_prev = c.q[-1]
        picks.append(pk), places.append(pl), cyc.append(c)
    ct = cycle_times(ARM, np.stack(picks), np.stack(places), params, start_q=ARM.home, chain=True)
    assert ct.ok.all()
    for i, c in enumerate(cyc):
        assert ct.duration[i] == pytest.approx(c.duration, abs=1e-6)
    assert turned > 0  # the limit changed some half turns: the test tells the rules apart


@pytest.mark.parametrize("yaw_pick", [0.0, math.pi / 2])
def test_a_blended_cycle_under_the_limit_is_within_every_joint_limit_and_continuous(yaw_pick):
    pick_T = pose(1.45, -0.25, 0.20, yaw_pick)  # a pallet in front of the column
    place_T = pose(1.05, 1.40, 0.40, 0.0)  # a wall on its left
    q0 = ARM.inverse(ARM.brick_tool_pose(0.5, 0.5, 0.35, 0.0))
    c = brick_cycle(ARM, pick_T, place_T, BLEND, start_q=q0)
    assert _turn(c.poses["pick"], c.poses["place"]) <= LIMIT + 1e-9
    assert check_limits(c, ARM.v_max, ARM.a_max, ARM.joint_limits[:, 0], ARM.joint_limits[:, 1]) == []
    dt = 0.001
    assert np.all(np.abs(np.diff(c.q, axis=0)) <= ARM.v_max * dt * (1 + 1e-3) + 1e-9)
    assert np.all(np.abs(np.diff(c.qd, axis=0)) <= ARM.a_max * dt * (1 + 1e-3) + 1e-9)
    assert np.all(np.abs(np.diff(c.qdd, axis=0)) <= 5.0 * ARM.j_max * dt + 1e-9)  # no jumps (as test_blend)
    assert c.methods()["transfer"] == "blend"
