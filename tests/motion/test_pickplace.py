"""The brick cycle: phases, poses reached, limits at every sample, batch timing agreement."""
from __future__ import annotations

import math

import numpy as np
import pytest

from motion.errors import UnreachableError
from motion.pickplace import CycleParams, brick_cycle, cycle_times
from motion.profiles import ProfileError, check_limits
from motion.robot import load_robot

ARM = load_robot().arm
TOL_POSE = 1e-9  # [m] pick / place reached exactly (closed-form IK at the line ends)
TOL_LINE = 5e-5  # [m] straight Cartesian phases
TOL_TIME = 1e-9  # [s]
TOL_VERTICAL = 1e-5  # [-] tool axis off vertical on the lines (RMRC + cubic spline: ~2e-6 here)


def pose(r, phi, z, yaw):
    return ARM.brick_tool_pose(r * math.cos(phi), r * math.sin(phi), z, yaw)


PICK = pose(1.1, -0.9, 0.1, 0.3)
PLACE = pose(1.7, 0.4, 1.2, 1.0)


@pytest.fixture(scope="module")
def cycle():
    return brick_cycle(ARM, PICK, PLACE, CycleParams(), start_q=ARM.home)


def test_phases_contiguous_and_ordered(cycle) -> None:
    names = [p.name for p in cycle.phases]
    assert names == ["return", "pick_approach", "grip", "pick_retract", "transfer", "mortar_pass",
                     "transfer_place", "place_approach", "placement", "release", "place_retract"]
    assert cycle.phases[0].t0 == 0.0
    for a, b in zip(cycle.phases, cycle.phases[1:]):
        assert a.t1 == pytest.approx(b.t0, abs=TOL_TIME)
    assert cycle.phases[-1].t1 == pytest.approx(cycle.duration, abs=TOL_TIME)
    assert sum(cycle.breakdown().values()) == pytest.approx(cycle.duration)
    assert {p.kind for p in cycle.phases} == {"joint", "linear", "dwell"}
    assert cycle.phase("grip").duration == pytest.approx(CycleParams().grip_time)


def test_samples_within_limits(cycle) -> None:
    assert check_limits(cycle, ARM.v_max, ARM.a_max, ARM.joint_limits[:, 0], ARM.joint_limits[:, 1]) == []
    dt = np.diff(cycle.t)
    assert np.all(dt > 0) and np.all(dt <= CycleParams().dt + 1e-12)
    assert np.all(cycle.qd[0] == 0) and np.all(cycle.qd[-1] == 0)


def _q_at(cycle, t):
    return cycle.q[int(np.argmin(np.abs(cycle.t - t)))]


def test_pick_and_place_poses_reached(cycle) -> None:
    T_pick = ARM.forward(_q_at(cycle, cycle.phase("grip").t0))
    T_place = ARM.forward(_q_at(cycle, cycle.phase("release").t0))
    for T, want in ((T_pick, cycle.poses["pick"]), (T_place, cycle.poses["place"])):
        assert np.linalg.norm(T[:3, 3] - want[:3, 3]) < TOL_POSE
        assert np.allclose(T[:3, :3], want[:3, :3], atol=1e-9)
    # the brick in hand is the one asked for (yaw up to the brick's half-turn symmetry)
    for got, asked in ((cycle.poses["pick"], PICK), (cycle.poses["place"], PLACE)):
        dyaw = ARM.tool_to_brick(got)[3] - ARM.tool_to_brick(asked)[3]
        assert abs(math.remainder(dyaw, math.pi)) < 1e-12
        assert np.allclose(got[:3, 3], asked[:3, 3])
    # gripper holds the brick from grip to release
    g = cycle.gripper
    assert not g[cycle.t < cycle.phase("grip").t0 - 1e-9].any()
    assert g[(cycle.t > cycle.phase("pick_retract").t0) & (cycle.t < cycle.phase("release").t0)].all()
    assert not g[cycle.t > cycle.phase("release").t1 + 1e-9].any()


def test_linear_phases_are_straight(cycle) -> None:
    for ph in cycle.phases:
        if ph.kind != "linear":
            continue
        sel = (cycle.t >= ph.t0 - 1e-9) & (cycle.t <= ph.t1 + 1e-9)
        P = ARM.forward_batch(cycle.q[sel])[:, :3, 3]
        d = P[-1] - P[0]
        s = np.clip((P - P[0]) @ d / (d @ d), 0, 1)
        assert np.max(np.linalg.norm(P - (P[0] + s[:, None] * d), axis=1)) < TOL_LINE, ph.name
        # vertical gripper throughout (to TOL_VERTICAL: RMRC support points, spline between)
        n = ARM.forward_batch(cycle.q[sel])[:, :3, 0]
        assert np.allclose(n, [0, 0, -1], atol=TOL_VERTICAL)


def test_batch_times_agree_with_sampled_cycles() -> None:
    rng = np.random.default_rng(7)
    picks, places, cyc = [], [], []
    q_prev = ARM.home
    for _ in range(4):
        pk = pose(rng.uniform(1.0, 1.3), rng.uniform(-1.2, -0.6), rng.uniform(0.0, 0.6), rng.uniform(-3, 3))
        pl = pose(rng.uniform(1.2, 2.1), rng.uniform(-0.5, 0.8), rng.uniform(-0.4, 2.0), rng.uniform(-3, 3))
        c = brick_cycle(ARM, pk, pl, CycleParams(), start_q=q_prev)
        q_prev = c.q[-1]
        picks.append(pk), places.append(pl), cyc.append(c)
    ct = cycle_times(ARM, np.stack(picks), np.stack(places), CycleParams(), start_q=ARM.home, chain=True)
    assert ct.ok.all()
    for i, c in enumerate(cyc):
        assert ct.duration[i] == pytest.approx(c.duration, abs=1e-6)
        for name, d in c.breakdown().items():
            assert ct.phases[name][i] == pytest.approx(d, abs=1e-6), name
    assert ct.mean == pytest.approx(np.mean([c.duration for c in cyc]), abs=1e-6)


def test_trapezoid_transfer_and_no_mortar() -> None:
    p = CycleParams(mortar=False, transfer_profile="trapezoid", transfer_speed=0.5)
    c = brick_cycle(ARM, PICK, PLACE, p)
    assert [ph.name for ph in c.phases][:3] == ["pick_approach", "grip", "pick_retract"]
    assert "mortar_pass" not in c.breakdown()
    ph = c.phase("transfer")
    sel = (c.t >= ph.t0) & (c.t <= ph.t1)
    assert np.max(np.abs(c.qd[sel]) / ARM.v_max) <= 0.5 * (1 + 1e-9)
    assert np.max(np.abs(c.qdd[sel]) / ARM.a_max) <= 0.25 * (1 + 1e-9)
    assert check_limits(c, ARM.v_max, ARM.a_max) == []
    ct = cycle_times(ARM, PICK[None], PLACE[None], p)
    assert ct.duration[0] == pytest.approx(c.duration, abs=1e-6)


def test_unreachable_and_invalid() -> None:
    far = pose(3.5, 0.0, 0.5, 0.0)
    with pytest.raises(UnreachableError):
        brick_cycle(ARM, PICK, far)
    ct = cycle_times(ARM, np.stack([PICK, PICK]), np.stack([PLACE, far]))
    assert ct.ok.tolist() == [True, False]
    assert ct.reason[1] in {"outside_reach", "joint_limit"} and np.isnan(ct.duration[1])
    with pytest.raises(ProfileError):
        brick_cycle(ARM, PICK, PLACE, CycleParams(settle_height=0.5))


@pytest.mark.parametrize("field, value", [
    ("approach_height", float("inf")), ("mortar_speed", float("nan")), ("grip_time", float("inf")),
    ("support_dt", "fast"), ("mortar_station", (0.0, 0.0, float("nan"), 0.0)), ("mortar_station", (0.0,)),
])
def test_non_finite_cycle_parameters_are_named(field, value) -> None:
    import dataclasses

    from motion.pickplace import CycleParams
    from motion.profiles import ProfileError

    with pytest.raises(ProfileError) as info:
        dataclasses.replace(CycleParams(), **{field: value}).validate()
    assert info.value.path == field


def test_transfer_jerk_fraction_follows_the_acceleration_fraction() -> None:
    """Jerk scaled as a time scaling scales it (a^1.5): s^3 when the acceleration fraction is
    s^2; the full jerk when a rule gives the full acceleration (issue 18: it was s^3 whatever
    the acceleration, half the description's jerk for a standard brick at the rules' 0.8)."""
    from dataclasses import replace as _replace

    p = _replace(CycleParams(), transfer_speed=0.8)
    assert p.transfer_scales == pytest.approx((0.8, 0.64, 0.8 ** 3))
    full = _replace(p, transfer_acceleration=1.0)
    assert full.transfer_scales == pytest.approx((0.8, 1.0, 1.0))
    low = _replace(p, transfer_acceleration=0.25)
    assert low.transfer_scales[2] == pytest.approx(0.125)
