"""Synchronised point-to-point profiles: limits at every sample, synchronisation, agreement with ruckig."""
from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st
from ruckig import InputParameter, Ruckig, Synchronization, Trajectory

from motion.profiles import ProfileError, check_limits, concatenate, plan, ptp, ptp_arm, trapezoid_line
from motion.robot import load_robot

ARM = load_robot().arm
LO, HI = ARM.joint_limits[:, 0], ARM.joint_limits[:, 1]
DT = load_robot().control.servo_period
TOL_JOINT = 1e-9  # [rad | m]
TOL_TIME = 1e-9  # [s]
SETTINGS = settings(max_examples=60, deadline=None, derandomize=True)


def configs() -> st.SearchStrategy:
    return st.tuples(*[st.floats(float(lo), float(hi)) for lo, hi in ARM.joint_limits]).map(np.array)


@SETTINGS
@given(configs(), configs(), st.sampled_from(["scurve", "trapezoid"]), st.sampled_from(["phase", "time"]))
def test_every_sample_within_limits_and_reaches_target(q0, q1, kind, sync) -> None:
    tr = ptp(q0, q1, ARM.v_max, ARM.a_max, ARM.j_max, kind=kind, sync=sync, dt=DT)
    assert check_limits(tr, ARM.v_max, ARM.a_max, LO, HI) == []
    assert np.all(np.diff(tr.t) <= DT + 1e-12) and np.all(np.diff(tr.t) > 0)
    assert np.max(np.abs(tr.q[0] - q0)) <= TOL_JOINT and np.max(np.abs(tr.q[-1] - q1)) <= TOL_JOINT
    assert np.all(tr.qd[[0, -1]] == 0.0)
    if kind == "scurve":  # jerk bounded: finite differences of qdd
        jerk = np.abs(np.diff(tr.qdd, axis=0)) / np.diff(tr.t)[:, None]
        assert np.all(jerk <= ARM.j_max * (1 + 1e-6) + 1e-9)
    # velocities integrate to positions (the sampled arrays are consistent)
    q_int = q0 + np.concatenate([np.zeros((1, 5)), np.cumsum(0.5 * (tr.qd[1:] + tr.qd[:-1]) * np.diff(tr.t)[:, None], 0)])
    assert np.max(np.abs(q_int - tr.q)) < 1e-5


@SETTINGS
@given(configs(), configs(), st.sampled_from(["scurve", "trapezoid"]))
def test_phase_sync_is_a_joint_space_line(q0, q1, kind) -> None:
    tr = ptp(q0, q1, ARM.v_max, ARM.a_max, ARM.j_max, kind=kind, sync="phase", dt=DT)
    d = q1 - q0
    if not np.any(d):
        assert len(tr) == 1
        return
    i = int(np.argmax(np.abs(d)))
    s = (tr.q[:, i] - q0[i]) / d[i]
    assert np.max(np.abs(tr.q - (q0 + s[:, None] * d))) <= 1e-9
    assert np.all(np.diff(s) >= -1e-12)  # monotone along the line


@SETTINGS
@given(configs(), configs(), st.sampled_from(["scurve", "trapezoid"]))
def test_time_sync_matches_ruckig_directly(q0, q1, kind) -> None:
    """Our profile (vectorised sampling) equals ruckig's at_time on the same move."""
    p = plan(q0, q1, ARM.v_max, ARM.a_max, ARM.j_max, kind=kind, sync="time")
    inp = InputParameter(5)
    inp.current_position, inp.target_position = list(q0), list(q1)
    inp.max_velocity, inp.max_acceleration = list(ARM.v_max), list(ARM.a_max)
    inp.max_jerk = list(ARM.j_max) if kind == "scurve" else [float("inf")] * 5
    inp.synchronization = Synchronization.Time
    traj = Trajectory(5)
    Ruckig(5).calculate(inp, traj)
    assert p.duration == pytest.approx(traj.duration, abs=TOL_TIME)
    ts = np.linspace(0, p.duration, 37)
    q, qd, qdd = p.evaluate(ts)
    for k, t in enumerate(ts):
        pos, vel, acc = traj.at_time(t)
        assert np.allclose(q[k], pos, atol=1e-9) and np.allclose(qd[k], vel, atol=1e-9)
        if kind == "scurve":
            assert np.allclose(qdd[k], acc, atol=1e-9)


@SETTINGS
@given(configs(), configs())
def test_closed_form_trapezoid_equals_ruckig_second_order(q0, q1) -> None:
    a = plan(q0, q1, ARM.v_max, ARM.a_max, kind="trapezoid", sync="phase")
    b = trapezoid_line(q0, q1, ARM.v_max, ARM.a_max)
    assert a.duration == pytest.approx(b.duration, abs=TOL_TIME)
    ts = np.linspace(0, a.duration, 51)
    assert np.max(np.abs(a.evaluate(ts)[0] - b.evaluate(ts)[0])) <= 1e-9


def test_phase_sync_takes_no_less_time_than_time_sync() -> None:
    rng = np.random.default_rng(4)
    for _ in range(50):
        q0, q1 = LO + (HI - LO) * rng.random(5), LO + (HI - LO) * rng.random(5)
        for kind in ("scurve", "trapezoid"):
            tp = plan(q0, q1, ARM.v_max, ARM.a_max, ARM.j_max, kind=kind, sync="phase").duration
            tt = plan(q0, q1, ARM.v_max, ARM.a_max, ARM.j_max, kind=kind, sync="time").duration
            assert tp >= tt - 1e-9
        assert plan(q0, q1, ARM.v_max, ARM.a_max, ARM.j_max).duration >= plan(
            q0, q1, ARM.v_max, ARM.a_max, kind="trapezoid").duration - 1e-9  # jerk limit costs time


def test_speed_scaling_and_concatenation() -> None:
    q0, q1 = ARM.home, ARM.home + np.array([0.5, 0.1, 0.1, 0.3, -0.4])
    full = ptp_arm(ARM, q0, q1)
    half = ptp_arm(ARM, q0, q1, speed=0.5)
    assert half.duration == pytest.approx(2 * full.duration, rel=1e-6)
    both = concatenate([full, ptp_arm(ARM, q1, q0)], DT)
    assert both.duration == pytest.approx(2 * full.duration)
    assert np.allclose(both.q[-1], q0) and np.all(np.diff(both.t) > 0)
    assert check_limits(both, ARM.v_max, ARM.a_max) == []


def test_zero_move_and_bad_input() -> None:
    tr = ptp(ARM.home, ARM.home, ARM.v_max, ARM.a_max, ARM.j_max)
    assert tr.duration == 0.0 and len(tr) == 1
    with pytest.raises(ProfileError, match="axis 2"):
        plan(ARM.home, ARM.home + 0.1, [1, 1, 0, 1, 1], ARM.a_max, ARM.j_max)
    with pytest.raises(ProfileError):
        plan(ARM.home, ARM.home[:3], ARM.v_max, ARM.a_max, ARM.j_max)
    with pytest.raises(ProfileError):
        plan(ARM.home, ARM.home + 0.1, ARM.v_max, ARM.a_max, None, kind="scurve")


@pytest.mark.parametrize("call", [
    lambda: plan([0.0], [1.0], [1.0], [1.0], [1.0]).sample(float("nan")),  # was a ValueError
    lambda: plan([0.0], [1e3], [1.0], [1.0], [1.0]).sample(1e-9),  # 1e12 samples: was a MemoryError
    lambda: plan([0.0], [1e300], [1.0], [1.0], [1.0]),  # ruckig's RuckigError is not a RuntimeError
], ids=["nan-dt", "too-many-samples", "ruckig-rejects"])
def test_bad_sampling_and_moves_are_profile_errors(call) -> None:
    with pytest.raises(ProfileError) as info:
        call()
    assert "\n" not in str(info.value)
