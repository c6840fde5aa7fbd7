"""RMRC's inner loop made cheaper (session 16: the pose forward kinematics gives is not worked
out again for the Jacobian, the 5 x 5 solve called as np.linalg.solve's gufunc; session 17: each
point refined by its own residual inside the same loop): the same joints, bit for bit, as the
loops written out plainly."""
from __future__ import annotations

import numpy as np
import pytest

from motion.cartesian import CartesianLimits, _solve, pose_error, support_points, to_joints_rmrc
from motion.robot import load_robot

ARM = load_robot().arm


def _plain_rmrc(sp, q0=None):
    K = len(sp.t)
    q = np.empty((K, 5))
    q[0] = ARM.inverse(sp.T[0]) if q0 is None else q0
    for k in range(K - 1):
        dx = pose_error(sp.T[k + 1], ARM.forward(q[k]))
        J = ARM.jacobian(q[k])
        q[k + 1] = q[k] + np.linalg.solve(J.T @ J, J.T @ dx)
    # each point after the start handed over with its own residual taken out (one Newton step)
    out = q.copy()
    for k in range(1, K):
        J = ARM.jacobian(q[k])
        out[k] = q[k] + np.linalg.solve(J.T @ J, J.T @ pose_error(sp.T[k], ARM.forward(q[k])))
    return out


@pytest.mark.parametrize("a, b", [((0.8, 0.2, 0.1, 0.3), (0.8, 0.2, 0.3, 0.3)),
                                  ((0.5, -0.6, 0.25, 1.2), (0.9, 0.1, 0.05, 1.2)),
                                  ((-0.3, 0.9, 0.0, -0.4), (-0.3, 0.7, 0.2, -0.4))])
def test_rmrc_gives_the_plain_loops_joints(a, b):
    sp = support_points(ARM.brick_tool_pose(*a), ARM.brick_tool_pose(*b), CartesianLimits(), support_dt=0.004)
    assert len(sp.t) > 20
    assert np.array_equal(to_joints_rmrc(ARM, sp), _plain_rmrc(sp))


def test_jacobian_at_and_solve_are_the_plain_ones():
    rng = np.random.default_rng(2)
    lo, hi = ARM.joint_limits.T
    for q in lo + (hi - lo) * (0.1 + 0.8 * rng.random((20, 5))):
        assert np.array_equal(ARM.jacobian_at(q.tolist(), ARM.forward(q)), ARM.jacobian(q))
        A, b = rng.random((5, 5)) + 2 * np.eye(5), rng.random(5)
        assert np.array_equal(_solve(A, b), np.linalg.solve(A, b))
    # a singular system still raises, as np.linalg.solve does (RMRC calls _solve under this errstate)
    with pytest.raises(np.linalg.LinAlgError), np.errstate(invalid="ignore", divide="ignore"):
        _solve(np.zeros((5, 5)), np.ones(5))


def test_a_cycle_with_the_kept_mortar_pass_is_the_cycle_built_afresh():
    """The mortar pass is built once per arm and mount (motion.cycle_blend._mortar_line): a
    cycle that takes it kept is the one built with it afresh, and changing the kept copy's
    arrays does not change the next cycle's."""
    from dataclasses import replace

    from motion.pickplace import CycleParams, brick_cycle

    arm = load_robot().arm
    params = replace(CycleParams(), transfer_method="blend")
    assert params.mortar
    pick_T, place_T = arm.brick_tool_pose(0.9, -0.5, 0.0, 0.2), arm.brick_tool_pose(0.3, 0.8, 0.2, 1.3)
    first = brick_cycle(arm, pick_T, place_T, params)
    assert arm.__dict__.get("_mortar_lines")
    first.q[:] = 0.0  # (a caller changing its cycle's arrays)
    again = brick_cycle(arm, pick_T, place_T, params)
    arm.__dict__["_mortar_lines"].clear()
    fresh = brick_cycle(arm, pick_T, place_T, params)
    assert np.array_equal(again.q, fresh.q) and np.array_equal(again.t, fresh.t)
    assert [(p.name, p.t0, p.t1) for p in again.phases] == [(p.name, p.t0, p.t1) for p in fresh.phases]
