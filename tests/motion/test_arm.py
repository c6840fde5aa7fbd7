"""Arm kinematics: exact closed-form round trips, Jacobian, workspace, unreachable poses."""
from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st
from scipy.spatial.transform import Rotation

from motion.arm import Arm
from motion.errors import MotionError, UnreachableError
from motion.robot import load_robot

TOL_POSITION = 1e-9  # [m]
TOL_ANGLE = 1e-9  # [rad]
TOL_JOINT = 1e-9  # [rad | m]
TOL_JACOBIAN = 1e-6  # [m/rad, -] central differences with eps 1e-6
WORKSPACE_HEIGHT = 3.5  # [m] the paper's workspace

ARM: Arm = load_robot().arm
LO, HI = ARM.joint_limits[:, 0], ARM.joint_limits[:, 1]
SETTINGS = settings(max_examples=300, deadline=None, derandomize=True)


def joints() -> st.SearchStrategy:
    return st.tuples(*[st.floats(float(lo), float(hi)) for lo, hi in ARM.joint_limits]).map(np.array)


def rot_err(A: np.ndarray, B: np.ndarray) -> float:
    """Angle [rad] of A^T B."""
    return float(np.linalg.norm(Rotation.from_matrix(A[:3, :3].T @ B[:3, :3]).as_rotvec()))


@SETTINGS
@given(joints())
def test_inverse_of_forward_is_identity_on_joints(q) -> None:
    T = ARM.forward(q)
    assert np.allclose(T[:3, :3] @ T[:3, :3].T, np.eye(3), atol=1e-12)
    assert np.linalg.det(T[:3, :3]) == pytest.approx(1.0, abs=1e-12)
    q2 = ARM.inverse(T)
    assert np.max(np.abs(q2 - q)) <= TOL_JOINT


@SETTINGS
@given(joints())
def test_forward_of_inverse_reproduces_pose(q) -> None:
    T = ARM.forward(q)
    T2 = ARM.forward(ARM.inverse(T))
    assert np.linalg.norm(T2[:3, 3] - T[:3, 3]) <= TOL_POSITION
    assert rot_err(T, T2) <= TOL_ANGLE


@settings(max_examples=300, deadline=None, derandomize=True)
@given(st.floats(0.7, 2.4), st.floats(-math.pi, math.pi), st.floats(-0.9, 2.8), st.floats(-math.pi, math.pi))
def test_brick_poses_round_trip_or_raise(r, phi, z, yaw) -> None:
    T = ARM.brick_tool_pose(r * math.cos(phi), r * math.sin(phi), z, yaw)
    try:
        q = ARM.inverse(T)
    except UnreachableError as exc:
        assert exc.reason in {"outside_reach", "joint_limit", "singular"}
        return
    assert ARM.within_limits(q)
    T2 = ARM.forward(q)
    assert np.linalg.norm(T2[:3, 3] - T[:3, 3]) <= TOL_POSITION
    assert rot_err(T, T2) <= TOL_ANGLE
    assert ARM.tool_to_brick(T2) == pytest.approx((T[0, 3], T[1, 3], T[2, 3], math.atan2(math.sin(yaw), math.cos(yaw))), abs=1e-9)


def test_beta_is_tool_pitch_in_space() -> None:
    rng = np.random.default_rng(1)
    for q in LO + (HI - LO) * rng.random((200, 5)):
        a1, a2 = ARM.linkage_angles(q[1], q[2])
        beta = math.pi / 2 - a1 + a2 + q[3]
        n = ARM.forward(q)[:3, 0]
        assert n[2] == pytest.approx(math.cos(beta), abs=1e-12)
        u = np.array([math.cos(q[0]), math.sin(q[0]), 0.0])
        assert n @ u == pytest.approx(math.sin(beta), abs=1e-12)


def test_linkage_is_a_pantograph() -> None:
    rng = np.random.default_rng(2)
    for q in LO + (HI - LO) * rng.random((100, 5)):
        p = ARM.linkage_points(q)
        dist = lambda a, b: float(np.linalg.norm(p[a] - p[b]))  # noqa: E731
        assert dist("C", "D") == pytest.approx(ARM.l) and dist("E", "F") == pytest.approx(ARM.l)
        assert dist("D", "E") == pytest.approx(ARM.L) and dist("C", "F") == pytest.approx(ARM.L)
        assert dist("O", "D") == pytest.approx(ARM.l) and dist("F", "G") == pytest.approx(ARM.L)
        assert np.allclose(p["G"] - p["O"], ARM.k * (p["C"] - p["O"]), atol=1e-12)
        u = np.array([math.cos(q[0]), math.sin(q[0]), 0.0])
        assert np.allclose(p["C"] - p["O"], q[2] * u + q[1] * np.array([0, 0, 1.0]), atol=1e-12)


def test_inverse_batch_matches_scalar() -> None:
    rng = np.random.default_rng(3)
    Q = LO + (HI - LO) * rng.random((2000, 5))
    T = ARM.forward_batch(Q)
    # add poses that must fail: far away, tilted out of the arm plane, behind the theta1 stop
    bad = T[:300].copy()
    bad[:100, 2, 3] += 8.0
    bad[100:200, :3, :3] = Rotation.from_rotvec([0.2, 0.1, 0.0]).as_matrix() @ bad[100:200, :3, :3]
    bad[200:300] = [ARM.brick_tool_pose(-1.5, 0.001 * i - 0.05, 0.5, 0.0) for i in range(100)]
    allT = np.concatenate([T, bad])
    q, ok = ARM.inverse_batch(allT)
    assert np.allclose(ARM.forward_batch(Q), np.stack([ARM.forward(x) for x in Q]), atol=1e-14)
    for i in range(len(allT)):
        reason = ARM.unreachable_reason(allT[i])
        assert ok[i] == (reason is None), i
        if ok[i]:
            assert np.max(np.abs(q[i] - ARM.inverse(allT[i]))) <= 1e-12
        else:
            assert np.all(np.isnan(q[i]))
    assert ok[:2000].all() and not ok[2000:].any()


def test_brick_reachable_batch_is_inverse_batch_of_the_brick_poses() -> None:
    """Arm.brick_reachable_batch (the planner's reach) answers exactly as inverse_batch on
    brick_tool_pose_batch, on the arm as loaded, with tool offsets, and with margins, over
    poses around the workspace's edges (chunks of BATCH_CHUNK included)."""
    from dataclasses import replace

    from motion.arm import BATCH_CHUNK

    rng = np.random.default_rng(11)
    m = 2 * BATCH_CHUNK + 77
    r = rng.uniform(0.0, 3.2, m)
    phi = rng.uniform(-math.pi, math.pi, m)
    X = np.c_[r * np.cos(phi), r * np.sin(phi), rng.uniform(-1.5, 3.5, m), rng.uniform(-7.0, 7.0, m)]
    arms = [ARM, ARM.with_margin(np.array([0.05, 0.01, 0.02, 0.005, 0.05])),
            replace(ARM, tool_offset=(ARM.tool_offset[0], 0.03, -0.02))]
    for arm in arms:
        want = arm.inverse_batch(arm.brick_tool_pose_batch(X))[1]
        got = arm.brick_reachable_batch(X)
        assert 0 < want.sum() < m and np.array_equal(got, want)


def test_linkage_points_batch_is_the_pantograph_and_ends_at_the_tool() -> None:
    """Arm.linkage_points_batch (the collision check's probes, a whole stop at once; the scalar
    linkage_points is one row of it) over the whole joint range: the pantograph's bar lengths,
    G = O + k (C - O), C - O = (d3, d2) in the arm plane, and H, P where the scalar closed-form
    forward puts the wrist and the tool point."""
    rng = np.random.default_rng(5)
    Q = LO + (HI - LO) * rng.random((500, 5))
    p = ARM.linkage_points_batch(Q)
    dist = lambda a, b: np.linalg.norm(p[a] - p[b], axis=1)  # noqa: E731
    for a, b, length in (("C", "D", ARM.l), ("E", "F", ARM.l), ("O", "D", ARM.l), ("D", "E", ARM.L),
                         ("C", "F", ARM.L), ("F", "G", ARM.L)):
        assert np.allclose(dist(a, b), length, rtol=0, atol=1e-12), (a, b)
    assert np.allclose(p["G"] - p["O"], ARM.k * (p["C"] - p["O"]), atol=1e-12)
    u = np.stack([np.cos(Q[:, 0]), np.sin(Q[:, 0]), np.zeros(len(Q))], axis=1)
    assert np.allclose(p["C"] - p["O"], Q[:, 2:3] * u + Q[:, 1:2] * np.array([0, 0, 1.0]), atol=1e-12)
    for k, q in enumerate(Q):
        T = ARM.forward(q)
        assert np.max(np.abs(p["P"][k] - T[:3, 3])) <= 1e-12, k  # 1 pm
        assert np.max(np.abs(p["H"][k] - (p["G"][k] + ARM.wrist_d * T[:3, 0]))) <= 1e-12, k
        one = ARM.linkage_points(q)
        assert all(np.array_equal(one[name], p[name][k]) for name in p)
    assert all(v.shape == (0, 3) for v in ARM.linkage_points_batch(np.zeros((0, 5))).values())
    with pytest.raises(MotionError):
        ARM.linkage_points([0.0, 0.5])


def fd_jacobian(q: np.ndarray, eps: float = 1e-6) -> np.ndarray:
    J = np.zeros((6, 5))
    for i in range(5):
        dq = np.zeros(5)
        dq[i] = eps
        Tp, Tm = ARM.forward(q + dq), ARM.forward(q - dq)
        J[:3, i] = (Tp[:3, 3] - Tm[:3, 3]) / (2 * eps)
        J[3:, i] = Rotation.from_matrix(Tp[:3, :3] @ Tm[:3, :3].T).as_rotvec() / (2 * eps)
    return J


@settings(max_examples=100, deadline=None, derandomize=True)
@given(joints())
def test_jacobian_matches_finite_differences(q) -> None:
    assert np.max(np.abs(ARM.jacobian(q) - fd_jacobian(q))) <= TOL_JACOBIAN
    assert ARM.manipulability(q) > 1e-3  # no singularity inside the joint range
    assert not ARM.is_singular(q)


def test_singularity_detection() -> None:
    q = np.array([0.0, 0.0, 2 * ARM.l - 1e-4, 1.0, 0.0])  # linkage stretched (beyond d3 range)
    assert ARM.singularity(q) == "linkage_stretched"
    assert ARM.singularity(np.array([0.0, 0.0, 1e-4, 1.0, 0.0])) == "linkage_folded"
    near = np.array([0.0, 0.0, 2 * ARM.l - 1e-6, 1.0, 0.0])
    assert ARM.manipulability(near) < 0.05 * ARM.manipulability(ARM.home)
    T = ARM.brick_tool_pose(0.0, 0.0, 1.0, 0.0)  # wrist on the column axis
    with pytest.raises(UnreachableError) as info:
        ARM.inverse(T)
    assert info.value.reason == "singular"


def test_workspace_spans_paper_height() -> None:
    """Vertical-gripper brick poses at 1.5 m radius are reachable over >= 3.5 m of height."""
    zs = np.arange(-2.0, 4.0, 0.005)
    T = ARM.brick_tool_pose_batch(np.stack([np.full_like(zs, 1.5), np.zeros_like(zs), zs, np.zeros_like(zs)], 1))
    _, ok = ARM.inverse_batch(T)
    idx = np.flatnonzero(ok)
    assert idx.size and np.all(np.diff(idx) == 1)  # one contiguous band
    assert zs[idx[-1]] - zs[idx[0]] >= WORKSPACE_HEIGHT


@pytest.mark.parametrize(
    "T, reason",
    [
        (Arm.brick_tool_pose(2.6, 0.0, 1.0, 0.0), "joint_limit"),  # d3 beyond its stroke
        (Arm.brick_tool_pose(4.0, 0.0, 1.0, 0.0), "outside_reach"),  # linkage would stretch
        (Arm.brick_tool_pose(0.0, 0.0, 1.0, 0.0), "singular"),
        (Arm.brick_tool_pose(-1.5, 0.0, 1.0, 0.0), "joint_limit"),  # behind the theta1 stop
        (Arm.brick_tool_pose(1.5, 0.0, 2.9, 0.0), "joint_limit"),  # above the d2 stroke
        (Arm.brick_tool_pose(1.5, 0.0, 1.0, 0.0) @ np.diag([1, 1, 1, 1.0]) @ np.block(
            [[Rotation.from_rotvec([0.0, 0.0, 0.3]).as_matrix(), np.zeros((3, 1))], [np.zeros((1, 3)), np.ones((1, 1))]]),
         "outside_reach"),  # roll axis tilted out of the arm's plane
    ],
)
def test_unreachable_poses_raise(T, reason) -> None:
    with pytest.raises(UnreachableError) as info:
        ARM.inverse(T)
    assert info.value.reason == reason


def test_linkage_cannot_stretch() -> None:
    # with wider joint limits the linkage stop (|OC| >= 2l) is what fails
    wide = Arm(l=ARM.l, L=ARM.L, pivot_r=ARM.pivot_r, pivot_z=ARM.pivot_z, wrist_d=ARM.wrist_d,
               tool_offset=ARM.tool_offset, joint_limits=np.array([[-3, 3], [-5, 5], [-5, 5], [-7, -1e-3], [-3, 3]]),
               v_max=ARM.v_max, a_max=ARM.a_max, j_max=ARM.j_max, resolution=ARM.resolution)
    with pytest.raises(UnreachableError) as info:
        wide.inverse(Arm.brick_tool_pose(5.0, 0.0, 1.0, 0.0))
    assert info.value.reason == "outside_reach"


def test_brick_yaw_for_keeps_roll_small() -> None:
    rng = np.random.default_rng(5)
    for _ in range(200):
        r, phi, yaw = rng.uniform(0.9, 2.2), rng.uniform(-3.0, 3.0), rng.uniform(-6, 6)
        x, y = r * math.cos(phi), r * math.sin(phi)
        y2 = ARM.brick_yaw_for(x, y, yaw)
        assert abs(math.remainder(y2 - yaw, math.pi)) < 1e-12  # same brick (half-turn symmetric)
        q = ARM.inverse(ARM.brick_tool_pose(x, y, 0.5, y2))
        assert abs(q[4]) <= math.pi / 2 + 1e-9
        assert q[4] == pytest.approx(math.remainder(q[0] - y2, 2 * math.pi), abs=1e-9)  # theta5 = theta1 - yaw


_Q_MID = ARM.joint_limits.mean(axis=1)
_T_NAN = ARM.forward(_Q_MID)
_T_NAN[0, 3] = float("nan")


@pytest.mark.parametrize("call", [
    lambda: ARM.inverse(_T_NAN),  # NaN fails every comparison: it came back as a NaN "solution"
    lambda: ARM.inverse(np.eye(3)),
    lambda: ARM.inverse([[1, 2], [3, 4]]),
    lambda: ARM.inverse("T"),
    lambda: ARM.inverse_batch(np.zeros((3, 3))),
    lambda: ARM.forward([0.0, 0.0]),
    lambda: ARM.forward("q"),
    lambda: ARM.jacobian([0.0]),
], ids=["inverse-nan", "inverse-3x3", "inverse-2x2-list", "inverse-str", "batch-shape", "forward-short",
        "forward-str", "jacobian-short"])
def test_bad_arguments_are_motion_errors(call) -> None:
    from motion.errors import MotionError

    with pytest.raises(MotionError) as info:
        call()
    assert info.value.code == "invalid_argument"


def test_batch_marks_non_finite_poses_not_ok() -> None:
    q, ok = ARM.inverse_batch(np.stack([_T_NAN, ARM.forward(_Q_MID)]))
    assert ok.tolist() == [False, True] and np.isnan(q[0]).all()


def test_with_margin_shrinks_every_range():
    from motion.errors import MotionError

    arm = load_robot().arm
    m = np.array([0.01, 0.002, 0.003, 0.005, 0.01])
    a2 = arm.with_margin(m)
    assert np.allclose(a2.joint_limits[:, 0], arm.joint_limits[:, 0] + m)
    assert np.allclose(a2.joint_limits[:, 1], arm.joint_limits[:, 1] - m)
    q = arm.joint_limits[:, 0] + 0.5 * m          # inside the arm's range, outside the margin's
    T = arm.forward(q)
    assert np.array_equal(arm.inverse_batch(T[None])[1], [True])
    assert np.array_equal(a2.inverse_batch(T[None])[1], [False])
    with pytest.raises(MotionError):
        arm.with_margin(-0.1)
    with pytest.raises(MotionError):
        arm.with_margin(1.0)                        # no range left for d3
