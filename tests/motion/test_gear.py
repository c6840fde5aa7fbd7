"""The paper's electronic gear: straight joint-space line, reaches p_f within one count,
agrees with the phase-synchronised profile."""
from __future__ import annotations

import numpy as np
from hypothesis import given, settings, strategies as st

from motion.gear import gear_path, gear_plan, gear_trajectory
from motion.profiles import check_limits, ptp
from motion.robot import load_robot

ARM = load_robot().arm
RES = ARM.resolution  # [rad | m] per encoder count
SETTINGS = settings(max_examples=25, deadline=None, derandomize=True)


def configs() -> st.SearchStrategy:
    return st.tuples(*[st.floats(float(lo), float(hi)) for lo, hi in ARM.joint_limits]).map(np.array)


def moves() -> st.SearchStrategy:
    """Moves of up to ~0.3 rad / 0.06 m per axis (kept short so the count-level path stays small)."""
    return st.tuples(configs(), st.tuples(*[st.floats(-1, 1)] * 5).map(np.array)).map(
        lambda a: (a[0], np.clip(a[0] + a[1] * np.array([0.3, 0.06, 0.06, 0.3, 0.3]), ARM.joint_limits[:, 0], ARM.joint_limits[:, 1])))


@SETTINGS
@given(moves())
def test_gear_array_and_straight_path(move) -> None:
    p_i, p_f = move
    gp = gear_plan(p_i, p_f, RES)
    assert gp.gear[gp.master] == 1.0
    assert np.all(np.abs(gp.gear) <= 1.0)
    path = gear_path(gp)
    assert np.array_equal(path[0], p_i) and np.array_equal(path[-1], p_f)
    # straight line in joint space: every point within one encoder count of the line
    d = p_f - p_i
    s = (path[:, gp.master] - p_i[gp.master]) / d[gp.master] if d[gp.master] else np.zeros(len(path))
    line = p_i + s[:, None] * d
    assert np.all(np.abs(path - line) <= RES * (1 + 1e-9))
    # the master moves exactly one count per increment; a slave |GA_i| res_MA of its joint
    # units, i.e. that many of its own counts rounded (eq. 4)
    steps = np.abs(np.diff(path[:-1], axis=0)) / RES
    assert np.allclose(steps[:, gp.master], 1.0)
    assert np.all(steps <= np.abs(gp.gear) * RES[gp.master] / RES + 1.0 + 1e-6)
    # after the n master increments every axis is within one count of p_f, its own or one
    # master count along the line (then p_f is commanded)
    assert np.all(np.abs(path[-2] - p_f) <= np.maximum(RES, np.abs(gp.gear) * RES[gp.master]) * (1 + 1e-9))
    assert len(path) == gp.n_steps + 2


@SETTINGS
@given(moves(), st.sampled_from(["trapezoid", "scurve"]))
def test_gear_trajectory_agrees_with_phase_sync_profile(move, kind) -> None:
    p_i, p_f = move
    g = gear_trajectory(p_i, p_f, RES, ARM.v_max, ARM.a_max, ARM.j_max, kind=kind)
    assert np.array_equal(g.q[-1], p_f)
    assert check_limits(g, ARM.v_max, ARM.a_max * (1 + 1e-6)) == []
    ref = ptp(p_i, p_f, ARM.v_max, ARM.a_max, ARM.j_max, kind=kind, sync="phase")
    # durations differ only by rounding the master path to whole counts
    assert abs(g.duration - ref.duration) <= 0.01 * ref.duration + 2e-3
    n = min(len(g), len(ref))
    # same path: each gear sample lies within ~one count of the profile's line at that time
    # (plus the small time-scale difference from the rounding)
    # (the master's whole counts quantise the slaves by |GA_i| res_MA as well: eq. 3's master
    # may have a coarser encoder than a slave)
    v_err = np.abs(ref.qd[:n]) * abs(g.duration - ref.duration)
    gp = gear_plan(p_i, p_f, RES)
    quant = np.maximum(RES, np.abs(gp.gear) * RES[gp.master])
    assert np.all(np.abs(g.q[:n] - ref.q[:n]) <= 1.5 * quant + v_err + 1e-12)


def test_long_scurve_gear_move_plans() -> None:
    # a transfer of the brick cycle: ~240,000 master counts; ruckig's jerk-limited solver
    # refused it when planned in counts (the gear rule with the default S-curve profile failed)
    import math

    from motion.pickplace import CycleParams, brick_cycle

    def pose(r, phi, z, yaw):
        return ARM.brick_tool_pose(r * math.cos(phi), r * math.sin(phi), z, yaw)

    cyc = brick_cycle(ARM, pose(1.1, -0.9, 0.1, 0.3), pose(1.7, 0.4, 1.2, 1.0), CycleParams(transfer_method="ptp"))
    ph = cyc.phase("transfer")                             # pick retract -> mortar start
    p_i, p_f = (cyc.q[int(np.argmin(np.abs(cyc.t - x)))] for x in (ph.t0, ph.t1))
    g = gear_trajectory(p_i, p_f, RES, ARM.v_max, ARM.a_max, ARM.j_max, kind="scurve")
    assert gear_plan(p_i, p_f, RES).n_steps > 100_000
    assert np.array_equal(g.q[-1], p_f) and check_limits(g, ARM.v_max, ARM.a_max * (1 + 1e-6)) == []
    ref = ptp(p_i, p_f, ARM.v_max, ARM.a_max, ARM.j_max, kind="scurve", sync="phase")
    assert abs(g.duration - ref.duration) <= 0.01 * ref.duration + 2e-3


def test_zero_move() -> None:
    g = gear_trajectory(ARM.home, ARM.home, RES, ARM.v_max, ARM.a_max)
    assert len(g) == 1 and np.array_equal(g.q[0], ARM.home)


import pytest  # noqa: E402

from motion.profiles import ProfileError  # noqa: E402


@pytest.mark.parametrize("p_i, p_f, res", [
    ([float("nan"), 0.0], [1.0, 1.0], [1e-3, 1e-3]),  # was a ValueError (NaN to int)
    ([0.0, 0.0], [1e9, 1.0], [1e-9, 1e-9]),  # 1e18 counts: was a MemoryError
    ([0.0, 0.0], [1.0, 1.0], [float("nan"), 1e-3]),
])
def test_bad_gear_moves_are_profile_errors(p_i, p_f, res) -> None:
    with pytest.raises(ProfileError):
        gear_trajectory(p_i, p_f, res, [1.0, 1.0], [1.0, 1.0])


@SETTINGS
@given(moves())
def test_master_is_the_largest_path_difference(move) -> None:
    """The paper's eq. 3: the master is the axis of the largest path difference (joint units as
    the paper writes them, not encoder counts); its gear ratio 1, the others delta_i/delta_MA."""
    p_i, p_f = move
    gp = gear_plan(p_i, p_f, RES)
    d = p_f - p_i
    assert abs(d[gp.master]) >= np.max(np.abs(d)) - 1e-15
    if abs(d[gp.master]) > 0:
        assert np.allclose(gp.gear, d / d[gp.master], rtol=1e-12, atol=1e-15)


def test_master_choice_differs_from_counts() -> None:
    """A move where the counts and the path differences pick different masters: the paper's
    choice (eq. 3) wins. theta1 moves 0.05 rad, d2 0.04 m: d2 has more counts when its
    resolution is finer, theta1 has the larger path difference."""
    res = np.array([1e-4, 1e-6, 1e-6, 1e-4, 1e-4])  # [rad | m per count]
    p_i = np.zeros(5)
    p_f = np.array([0.05, 0.04, 0.0, 0.0, 0.0])
    gp = gear_plan(p_i, p_f, res)
    assert int(np.argmax(np.abs(gp.counts))) == 1  # counts would choose d2
    assert gp.master == 0
    assert np.isclose(gp.gear[1], 0.8)
