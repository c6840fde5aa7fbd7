"""Blended cycles chained brick to brick (issue 18, item 1): the place retract of brick i blended
through its band's top into the return to the pick of brick i+1 -- within every joint limit,
continuous in position, velocity and acceleration, the retract line straight, and no stop at
the boundary (planned, and as the controller's contour buffer runs it)."""
from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from motion.cycle_blend import BAND_TOL
from motion.pickplace import CycleParams, brick_cycle, retract_cycle
from motion.profiles import ProfileError
from motion.robot import load_robot
from tests.motion.control_rig import robot, setup  # noqa: F401 (fixture)

ARM = load_robot().arm
LO, HI = ARM.joint_limits[:, 0], ARM.joint_limits[:, 1]
DT = 0.001  # [s] servo period
LIMIT_SLACK = 1e-6  # [-] relative overshoot of a sampled limit accepted (rounding)
LINE_TOL = 5e-5  # [m] straight lines: 0.05 mm, well inside the band's BAND_TOL
JUMP = 5.0  # [-] a step of qdd over one tick may be this many times j_max dt (no jumps)
MOVING = 0.05  # [-] of the retract speed: the tool's least speed across the boundary
BLEND = replace(CycleParams(), transfer_method="blend", clearance_band=0.08, grip_overlap=0.005)

# two consecutive bricks (pick, place) in the arm base frame, as a station lays them
BRICKS = [((0.3, 0.7, 0.10, 0.0), (0.9, 0.0, 0.30, 0.3)),
          ((0.3, 0.75, 0.10, 0.0), (0.9, 0.22, 0.30, 0.3)),
          ((-0.6, 0.5, 0.05, 1.2), (0.8, -0.3, 0.45, -0.4))]


def _pose(x):
    return ARM.brick_tool_pose(*x)


def _chain(i: int, j: int, params=BLEND):
    """(first, second) cycles: brick i from the start pose, ending at its release; brick j after it."""
    q0 = ARM.inverse(ARM.brick_tool_pose(0.5, 0.5, 0.35, 0.0))
    c1 = brick_cycle(ARM, _pose(BRICKS[i][0]), _pose(BRICKS[i][1]), params, start_q=q0, retract=False)
    c2 = brick_cycle(ARM, _pose(BRICKS[j][0]), _pose(BRICKS[j][1]), params, start_q=c1.q[-1],
                     after=c1.poses["place"], retract=False)
    return c1, c2


def _idx(c, name: str) -> tuple[int, int]:
    ph = c.phase(name)
    return int(round(ph.t0 / DT)), int(round(ph.t1 / DT))


@pytest.mark.parametrize("i,j", [(0, 1), (1, 2)])
def test_retract_blended_into_the_return(i, j) -> None:
    c1, c2 = _chain(i, j)
    assert [p.name for p in c1.phases][-1] == "release"  # the first ends at rest at its release
    assert [p.name for p in c2.phases][:2] == ["place_retract", "return"]
    assert "place_retract" not in [p.name for p in c2.phases][2:]  # counted once
    # it starts where the first ended, at rest
    assert np.allclose(c2.q[0], c1.q[-1], atol=1e-9) and np.allclose(c2.qd[0], 0.0, atol=1e-9)
    # every joint limit, sampled: range, velocity, acceleration; the blend within the transfer fractions
    assert np.all(c2.q >= LO - 1e-9) and np.all(c2.q <= HI + 1e-9)
    assert np.all(np.abs(c2.qd) <= ARM.v_max * (1 + LIMIT_SLACK))
    assert np.all(np.abs(c2.qdd) <= ARM.a_max * (1 + LIMIT_SLACK))
    sv, sa, sj = BLEND.transfer_scales
    r0, r1 = _idx(c2, "return")
    seg = slice(r0, r1 + 1)
    assert np.all(np.abs(c2.qd[seg]) <= sv * ARM.v_max * (1 + LIMIT_SLACK) + 1e-12)
    assert np.all(np.abs(c2.qdd[seg]) <= sa * ARM.a_max * (1 + LIMIT_SLACK) + 1e-12)
    jerk = np.abs(np.diff(c2.qdd[r0 + 1:r1], axis=0)) / DT
    assert np.all(jerk <= sj * ARM.j_max * (1 + 1e-3) + 1e-9)
    # continuous in position, velocity and acceleration, the boundary included
    assert np.all(np.abs(np.diff(c2.q, axis=0)) <= ARM.v_max * DT * (1 + 1e-3) + 1e-9)
    assert np.all(np.abs(np.diff(c2.qd, axis=0)) <= ARM.a_max * DT * (1 + 1e-3) + 1e-9)
    assert np.all(np.abs(np.diff(c2.qdd, axis=0)) <= JUMP * ARM.j_max * DT + 1e-9)
    # the retract is the first brick's: straight up from its place pose to its band's top
    a0, a1 = _idx(c2, "place_retract")
    T = ARM.forward_batch(c2.q)
    p = T[a0:a1 + 1, :3, 3]
    a, b = c1.poses["place"][:3, 3], c2.poses["after_retract"][:3, 3]
    assert np.linalg.norm(p[0] - a) < 1e-6 and b[2] - a[2] == pytest.approx(BLEND.band)
    ab = b - a
    s = np.clip((p - a) @ ab / (ab @ ab), 0, 1)
    assert np.linalg.norm(p - (a + s[:, None] * ab), axis=1).max() <= LINE_TOL
    # the return never cuts into the bands it joins
    z = T[r0:r1 + 1, 2, 3]
    assert z.min() >= min(b[2], c2.poses["pick_above"][2, 3]) - BAND_TOL - 1e-9
    # no stop at the boundary: the tool keeps moving from the retract's middle into the return
    v = np.linalg.norm(np.diff(T[:, :3, 3], axis=0), axis=1) / DT
    mid = (a0 + a1) // 2
    assert v[a1 - 1] > 0.3 * BLEND.retract_limits.v  # at the top: the via speed (the band limits it)
    assert v[mid:r1].min() > MOVING * BLEND.retract_limits.v, v[mid:r1].min()


def test_chaining_is_faster_than_stopping_at_the_top() -> None:
    """The chained cycle beats the same two moves from rest to rest: the retract to rest at the
    top (:func:`retract_cycle`), then the cycle from there."""
    c1, c2 = _chain(0, 1)
    alone = retract_cycle(ARM, c1.poses["place"], BLEND, c1.q[-1])
    assert alone.phases[0].name == "place_retract" and np.allclose(alone.qd[-1], 0.0, atol=1e-9)
    rest = brick_cycle(ARM, _pose(BRICKS[1][0]), _pose(BRICKS[1][1]), BLEND, start_q=alone.q[-1], retract=False)
    assert c2.duration < alone.duration + rest.duration - 0.1
    assert c2.phase("place_retract").duration < alone.duration - 0.1


def test_only_blended_cycles_chain() -> None:
    with pytest.raises(ProfileError):
        brick_cycle(ARM, _pose(BRICKS[0][0]), _pose(BRICKS[0][1]), replace(BLEND, transfer_method="ptp"),
                    retract=False)


def test_the_controller_runs_the_chained_cycle_without_stopping(robot) -> None:  # noqa: F811
    """The contour-buffer program of the chained cycle, run by the control core: its reference
    follows the plan, continuous, and keeps moving across the retract's top."""
    spec, plant, mc = setup(robot)
    c1, c2 = _chain(0, 1)
    mc.load_move("arm", c2.q[0])
    mc.start("arm")
    assert mc.wait("arm", timeout=60).ok
    mc.enable_trace()
    spans = {sp.name: sp for sp in mc.load_program("arm", c2.program)}
    mc.start("arm")
    assert mc.wait("arm", timeout=60).ok
    tr = mc.trace("arm")
    t, q_ref, qd_ref = tr["t"] - tr["t"][0], tr["q_ref"], tr["qd_ref"]
    top = spans["place_retract"].t1
    assert spans["return"].t0 == pytest.approx(top)
    assert abs(top - c2.phase("place_retract").t1) < 0.01
    k = int(np.searchsorted(t, top))
    assert np.max(np.abs(qd_ref[k - 20:k + 20]) / ARM.v_max, axis=1).min() > 0.02  # moving through the top
    assert np.all(np.abs(np.diff(q_ref, axis=0)) <= ARM.v_max * DT * 1.01 + 1e-9)
    assert np.all(np.abs(np.diff(qd_ref, axis=0)) <= ARM.a_max * DT * 1.01 + 1e-9)
    # the reference on the retract stays on the planned line
    p = ARM.forward_batch(q_ref[:k])[:, :3, 3] - (ARM.forward(q_ref[0])[:3, 3] - c1.poses["place"][:3, 3])
    a, b = c1.poses["place"][:3, 3], c2.poses["after_retract"][:3, 3]
    ab = b - a
    s = np.clip((p - a) @ ab / (ab @ ab), 0, 1)
    assert np.linalg.norm(p - (a + s[:, None] * ab), axis=1).max() <= LINE_TOL
