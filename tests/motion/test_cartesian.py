"""Linear Cartesian paths: FK deviation bound at the servo rate, RMRC vs closed-form IK, limits."""
from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

from motion.cartesian import (
    DEFAULT_SUPPORT_DT,
    CartesianLimits,
    interpolate_poses,
    linear_move,
    path_deviation,
    support_points,
    to_joints_ik,
    to_joints_rmrc,
)
from motion.errors import UnreachableError
from motion.profiles import check_limits
from motion.robot import load_robot

ARM = load_robot().arm
TOL_DEVIATION = 5e-5  # [m] 0.05 mm: issue 3 section 4, at the default support spacing
TOL_ENDPOINT = 1e-9  # [m]
TOL_RMRC_JOINT = 1e-4  # [rad | m] RMRC (first order, drift-corrected) vs exact IK


def brick_pose() -> st.SearchStrategy:
    return st.tuples(st.floats(0.9, 2.2), st.floats(-2.5, 2.5), st.floats(-0.6, 2.5), st.floats(-math.pi, math.pi)).map(
        lambda b: ARM.brick_tool_pose(b[0] * math.cos(b[1]), b[0] * math.sin(b[1]), b[2], ARM.brick_yaw_for(
            b[0] * math.cos(b[1]), b[0] * math.sin(b[1]), b[3])))


def lines() -> st.SearchStrategy:
    """Vertical-gripper lines of up to ~0.8 m whose ends are reachable (filtered)."""
    return st.tuples(brick_pose(), st.tuples(st.floats(-0.5, 0.5), st.floats(-0.5, 0.5), st.floats(-0.4, 0.4),
                                             st.floats(-0.5, 0.5)))


def _end(T0: np.ndarray, d) -> np.ndarray | None:
    x, y, z, yaw = ARM.tool_to_brick(T0)
    T1 = ARM.brick_tool_pose(x + d[0], y + d[1], z + d[2], yaw + d[3])
    return T1


@settings(max_examples=25, deadline=None, derandomize=True)
@given(lines())
def test_ik_contour_deviation_below_bound(case) -> None:
    T0, d = case
    T1 = _end(T0, d)
    try:
        mv = linear_move(ARM, T0, T1)
    except UnreachableError:
        return  # the line leaves the workspace: raised, never garbage
    dev = path_deviation(ARM, mv.trajectory, mv.support)
    assert dev["line"] < TOL_DEVIATION and dev["tracking"] < TOL_DEVIATION
    assert dev["orientation"] < 1e-4
    assert check_limits(mv.trajectory, ARM.v_max, ARM.a_max, ARM.joint_limits[:, 0], ARM.joint_limits[:, 1]) == []
    Te = ARM.forward(mv.trajectory.q[-1])
    assert np.linalg.norm(Te[:3, 3] - T1[:3, 3]) < TOL_ENDPOINT
    assert np.all(np.diff(mv.trajectory.t) > 0)


def test_rmrc_agrees_with_ik_and_correction_prevents_drift() -> None:
    T0 = ARM.brick_tool_pose(1.2, 0.8, 0.3, 0.2)
    T1 = ARM.brick_tool_pose(1.8, -0.5, 1.4, -0.6)
    sp = support_points(T0, T1)
    q_ik = to_joints_ik(ARM, sp)
    q_rmrc = to_joints_rmrc(ARM, sp)
    q_open = to_joints_rmrc(ARM, sp, correct=False)
    err_rmrc = np.max(np.abs(q_rmrc - q_ik))
    err_open = np.max(np.abs(q_open - q_ik))
    assert err_rmrc < TOL_RMRC_JOINT
    assert err_open > 10 * err_rmrc  # without the correction term the error accumulates
    mv = linear_move(ARM, T0, T1, method="rmrc")
    assert path_deviation(ARM, mv.trajectory, mv.support)["line"] < TOL_DEVIATION
    # end point error of corrected RMRC stays at first-order level, not accumulated
    end = np.linalg.norm(ARM.forward(q_rmrc[-1])[:3, 3] - T1[:3, 3])
    end_open = np.linalg.norm(ARM.forward(q_open[-1])[:3, 3] - T1[:3, 3])
    assert end < 1e-5 and end_open > end


def test_support_points_follow_the_line_and_profile() -> None:
    T0 = ARM.brick_tool_pose(1.0, 0.0, 0.5, 0.0)
    T1 = ARM.brick_tool_pose(1.5, 0.5, 0.5, 0.5)
    lim = CartesianLimits(v=0.2, a=0.4, j=2.0)
    sp = support_points(T0, T1, lim)
    # one point every support_dt, and one at each of the profile's jerk switches (no slivers)
    gaps = np.diff(sp.t)
    assert gaps.min() >= 0.5 * DEFAULT_SUPPORT_DT - 1e-12 and gaps.max() <= 1.5 * DEFAULT_SUPPORT_DT + 1e-12
    switches = sp.profile.t0[0, 1:7]
    inner = switches[(switches > 0.5 * DEFAULT_SUPPORT_DT) & (switches < sp.t[-1] - 0.5 * DEFAULT_SUPPORT_DT)]
    assert inner.size >= 2 and np.all(np.min(np.abs(inner[:, None] - sp.t[None, :]), axis=1) < 1e-12)
    assert sp.u[0] == 0.0 and sp.u[-1] == 1.0 and np.all(np.diff(sp.u) >= 0)
    P = sp.T[:, :3, 3]
    v = np.linalg.norm(np.diff(P, axis=0), axis=1) / np.diff(sp.t)
    assert v.max() <= lim.v * (1 + 1e-6)
    mid = interpolate_poses(T0, T1, np.array([0.5]))[0]
    assert np.allclose(mid[:3, 3], 0.5 * (T0[:3, 3] + T1[:3, 3]))
    assert ARM.tool_to_brick(mid)[3] == pytest.approx(0.25)  # slerp halfway in yaw


def test_slow_down_when_joints_would_exceed_limits() -> None:
    # a fast line close to the column makes theta1 fast: the move is retimed to the joint limits
    T0 = ARM.brick_tool_pose(0.75, -0.4, 0.5, 0.0)
    T1 = ARM.brick_tool_pose(0.75, 0.4, 0.5, 0.0)
    fast = CartesianLimits(v=1.5, a=3.0, j=20.0, omega=3.0, alpha=6.0, zeta=30.0)
    mv = linear_move(ARM, T0, T1, fast)
    assert mv.time_scale > 1.0
    assert check_limits(mv.trajectory, ARM.v_max, ARM.a_max) == []


def test_unreachable_line_raises_with_support_index() -> None:
    T0 = ARM.brick_tool_pose(1.5, 0.0, 0.5, 0.0)
    T1 = ARM.brick_tool_pose(1.5, 0.0, 3.5, 0.0)
    with pytest.raises(UnreachableError) as info:
        linear_move(ARM, T0, T1)
    assert info.value.path.startswith("support[")


def test_tilted_tool_line_in_the_arm_plane() -> None:
    """A line in the arm's vertical plane with a pitch change (theta1 constant) is reachable."""
    q0 = np.array([0.4, 0.05, 0.25, 2.0, 0.3])
    q1 = np.array([0.4, 0.15, 0.30, 1.6, 0.3])
    T0, T1 = ARM.forward(q0), ARM.forward(q1)
    # same theta1 and roll: slerp rotates about the pitch axis only, the position stays in-plane
    mv = linear_move(ARM, T0, T1)
    dev = path_deviation(ARM, mv.trajectory, mv.support)
    assert dev["line"] < TOL_DEVIATION and dev["orientation"] < 1e-4
    assert np.allclose(mv.trajectory.q[:, 0], 0.4, atol=1e-9)


def test_non_finite_or_misshapen_poses_are_profile_errors() -> None:
    from motion.profiles import ProfileError

    T = ARM.forward(ARM.joint_limits.mean(axis=1))
    bad = T.copy()
    bad[2, 3] = float("nan")
    for T0, T1 in ((T, bad), (T, np.eye(3))):
        with pytest.raises(ProfileError):
            support_points(T0, T1)


@pytest.mark.parametrize("start, shift", [
    ((-0.2978, 1.0331, 0.8100), (0.2191, 0.0234, 0.0893)),
    ((-0.2330, -1.0395, 0.3171), (-0.2897, 0.3870, -0.3978)),
])
def test_line_keeps_every_joint_jerk_limit(start, shift) -> None:
    """Lines near the column at the band rules' limits (0.30 m/s, 0.7 m/s^2, 4.5 m/s^3) asked
    the base 1.09 / 1.14 x its jerk limit before the jerk was part of the slow-down."""
    x, y, z = start
    T0 = ARM.brick_tool_pose(x, y, z, ARM.brick_yaw_for(x, y, 0.0))
    T1 = T0.copy()
    T1[:3, 3] += np.asarray(shift)
    mv = linear_move(ARM, T0, T1, CartesianLimits(v=0.3, a=0.7, j=4.5), method="rmrc")
    tr = mv.trajectory
    jerk = np.abs(np.diff(tr.qdd, axis=0)) / (tr.t[1] - tr.t[0])
    assert np.max(jerk / ARM.j_max) <= 1.0 + 1e-9
    assert np.max(np.abs(tr.qd) / ARM.v_max) <= 1.0 + 1e-9
