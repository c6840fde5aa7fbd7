"""Free motions kept above the masonry (:mod:`motion.blend_clear`, issue 18's safety fix): a
chained cycle's return from the band top over the course just laid to a lower pick no longer
runs its open jaws into that course; blended cycles given the masonry stay within the joint
limits, continuous in position, velocity and acceleration, and rise straight up the place's
band to its top before the return moves off it."""
from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

from motion.blend_clear import Masonry, clear_segment, plan_overlap
from motion.blend import State
from motion.cycle_blend import BAND_TOL
from motion.pickplace import CycleParams, brick_cycle
from motion.profiles import JointTrajectory
from motion.robot import load_robot
from tests.slow_properties import examples

ARM = load_robot().arm
LO, HI = ARM.joint_limits[:, 0], ARM.joint_limits[:, 1]
DT = 0.001  # [s]
SIZE = (0.215, 0.1025, 0.065)  # [m] a UK brick
PITCH = 0.225  # [m] brick + joint along the course
LIFT = 0.075  # [m] course height
BLEND = replace(CycleParams(), transfer_method="blend", clearance_band=0.08, grip_overlap=0.005)
JUMP = 5.0  # [-] a step of qdd over one tick may be this many times j_max dt (no jumps)


def _course(x, y, z, yaw, n=3) -> Masonry:
    """The course just laid up to and around the brick at (x, y, z, yaw) (arm base frame) and
    the course below it, half-bond."""
    c, s = math.cos(yaw), math.sin(yaw)
    C = [(x + k * PITCH * c, y + k * PITCH * s, z) for k in range(-n, n + 1)]
    C += [(x + (k + 0.5) * PITCH * c, y + (k + 0.5) * PITCH * s, z - LIFT) for k in range(-n, n + 1)]
    C = np.array(C)
    return Masonry(C, np.tile(0.5 * np.array(SIZE), (len(C), 1)), np.full(len(C), yaw), SIZE)


def _phase(c, name: str) -> JointTrajectory:
    ph = c.phase(name)
    k = (c.t >= ph.t0 - 1e-9) & (c.t <= ph.t1 + 1e-9)
    return JointTrajectory(c.t[k], c.q[k], c.qd[k], c.qdd[k])


def _next(prev):
    x, y, z, yaw = prev
    return (x + PITCH * math.cos(yaw), y + PITCH * math.sin(yaw), z, yaw)


# (the brick just laid, the pick) in the arm base frame: the place is the next one along the course
CASES = [((0.9, 0.0, 0.45, 0.3), (0.3, 0.7, 0.05, 0.0)),
         ((0.2, 0.9, 0.50, 1.4), (0.7, -0.2, 0.10, 0.0)),
         ((-0.5, 0.7, 0.60, 2.0), (0.6, 0.4, 0.05, 0.5))]


@pytest.mark.parametrize("prev,pick", CASES)
def test_the_return_keeps_above_the_course_just_laid(prev, pick):
    A, L, P = ARM.brick_tool_pose(*prev), ARM.brick_tool_pose(*_next(prev)), ARM.brick_tool_pose(*pick)
    wall = _course(*prev)
    q0 = ARM.inverse(A)
    old = brick_cycle(ARM, P, L, BLEND, start_q=q0, after=A, retract=False)
    # the blend weighing the band tops alone runs down into the course at once (> 15 mm deep)
    assert wall.violation(ARM, _phase(old, "return"), 1)[0] > 0.015 + wall.clearance
    new = brick_cycle(ARM, P, L, BLEND, start_q=q0, after=A, retract=False, masonry=wall)
    for name in ("return", "transfer", "transfer_place"):
        assert wall.violation(ARM, _phase(new, name), 1)[0] <= 0.0, name
    # no slower here: the lift's rise and descent fit in the time the other joints take
    assert new.duration <= old.duration * 1.05
    # the controller runs the held return as its samples (a contour), not a ruckig blend it would
    # plan again from the end state (the old path); the plain one stays a blend
    from motion.control.program import Blend, Contour

    seg = {sp.name: sp for sp in new.program}
    assert isinstance(seg["return"], Contour) and seg["return"].method == "blend"
    assert isinstance({sp.name: sp for sp in old.program}["return"], Blend)


def test_a_motion_that_cannot_clear_the_masonry_is_refused():
    # a wall higher than the lift reaches stands between two low states
    qa = ARM.inverse(ARM.brick_tool_pose(0.8, -0.3, 0.10, 0.0))
    qb = ARM.inverse(ARM.brick_tool_pose(0.3, 0.8, 0.10, 0.0))
    C = np.array([[0.6 * math.cos(a), 0.6 * math.sin(a), 0.0] for a in np.linspace(-0.6, 1.3, 40)])
    tower = Masonry(C, np.tile([0.1, 0.1, 5.0], (len(C), 1)), np.zeros(len(C)), SIZE)
    from motion.profiles import ProfileError

    with pytest.raises(ProfileError, match="masonry"):
        clear_segment(ARM, State.rest(qa), State.rest(qb), ARM.v_max, ARM.a_max, ARM.j_max, dt=DT, masonry=tower)


def test_plan_overlap_is_the_separating_axes_one():
    h = np.array([0.11, 0.05])
    E, C, Y = np.array([[0.11, 0.05]]), np.array([[0.0, 0.0]]), np.array([0.0])
    P = np.array([[0.221, 0.0], [0.219, 0.0], [0.0, 0.161], [0.0, 0.159]])
    got = plan_overlap(P, np.array([0.0, 0.0, math.pi / 2, math.pi / 2]), h, C, E, Y)[:, 0]
    assert got.tolist() == [False, True, False, True]


def _continuous(q, qd, qdd) -> None:
    assert np.all(np.abs(np.diff(q, axis=0)) <= ARM.v_max * DT * (1 + 1e-3) + 1e-9)
    assert np.all(np.abs(np.diff(qd, axis=0)) <= ARM.a_max * DT * (1 + 1e-3) + 1e-9)
    assert np.all(np.abs(np.diff(qdd, axis=0)) <= JUMP * ARM.j_max * DT + 1e-9)


# ~5 s an example on the CI machine: 4 in the suite, the 12 in benchmarks/bench_properties.py
@settings(max_examples=examples(suite=4, full=12), deadline=None, derandomize=True)
@given(st.floats(-0.6, 1.4), st.floats(0.75, 1.0), st.floats(0.1, 0.65), st.floats(-1.0, 1.0),
       st.floats(-1.2, 1.2), st.floats(0.6, 0.95), st.floats(0.0, 0.5))
def test_blended_cycles_over_masonry_keep_limits_continuity_and_the_straight_retract(
        ang_place, r_place, z_place, turn, ang_pick, r_pick, z_pick):
    prev = (r_place * math.cos(ang_place), r_place * math.sin(ang_place), z_place, ang_place + math.pi / 2 + turn)
    pick = (r_pick * math.cos(ang_pick), r_pick * math.sin(ang_pick), z_pick, 0.0)
    A, L, P = ARM.brick_tool_pose(*prev), ARM.brick_tool_pose(*_next(prev)), ARM.brick_tool_pose(*pick)
    wall = _course(*prev)
    try:
        q0 = ARM.inverse(A)
        c = brick_cycle(ARM, P, L, BLEND, start_q=q0, after=A, retract=False, masonry=wall)
    except Exception as exc:  # out of reach for this arm: nothing to check
        from motion.errors import MotionError

        assert isinstance(exc, MotionError), exc
        return
    # every joint limit (sampled) and continuity in position, velocity, acceleration
    assert np.all(np.abs(c.qd) <= ARM.v_max * (1 + 1e-6)) and np.all(np.abs(c.qdd) <= ARM.a_max * (1 + 1e-6))
    assert np.all(c.q >= LO - 1e-9) and np.all(c.q <= HI + 1e-9)
    _continuous(c.q, c.qd, c.qdd)
    # the free motions clear the masonry
    for name in ("return", "transfer", "transfer_place"):
        assert wall.violation(ARM, _phase(c, name), 1)[0] <= 0.0, name
    # the previous brick's retract runs straight up its band to the top before moving off it,
    # and the return stays at the band top while over the brick just laid
    X = ARM.forward_batch(c.q)[:, :3, 3]
    base, top = A[:3, 3], A[2, 3] + BLEND.band
    off = np.hypot(X[:, 0] - base[0], X[:, 1] - base[1])
    leave = int(np.argmax(off > BAND_TOL))
    assert leave > 0 and X[leave, 2] >= top - BAND_TOL
    end = int(np.searchsorted(c.t, c.phase("return").t1 - 1e-9))
    over = np.arange(leave, end)[off[leave:end] < 0.5 * math.hypot(SIZE[0], SIZE[1]) + wall.clearance]
    assert np.all(X[over, 2] >= top - BAND_TOL)


def test_a_drop_beyond_a_wall_near_its_end_waits_until_past_it():
    # the room's case: a return from a place on one wall swings over another wall close to a pick
    # far below its top: the lift may descend only once past it, so the motion takes longer
    qa = ARM.inverse(ARM.brick_tool_pose(0.9, -0.6, 0.35, 0.0))
    qb = ARM.inverse(ARM.brick_tool_pose(0.2, 1.0, -0.20, 0.0))
    a, b = State.rest(qa), State.rest(qb)
    xb, yb = 0.2, 1.0
    # a wall of bricks 0.25 m before the pick across the path, its top at 0.30 m
    ang = math.atan2(yb, xb)
    C = np.array([[(1.0 - 0.25) * xb + s * math.sin(ang), (1.0 - 0.25) * yb - s * math.cos(ang), 0.2675]
                  for s in np.arange(-0.45, 0.46, 0.225)])
    wall = Masonry(C, np.tile(0.5 * np.array(SIZE), (len(C), 1)), np.full(len(C), ang + math.pi / 2), SIZE)
    plain = clear_segment(ARM, a, b, ARM.v_max, ARM.a_max, ARM.j_max, dt=DT, masonry=None)
    assert wall.violation(ARM, plain, 1)[0] > 0.05
    held = clear_segment(ARM, a, b, ARM.v_max, ARM.a_max, ARM.j_max, dt=DT, masonry=wall)
    assert wall.violation(ARM, held, 1)[0] <= 0.0
    assert np.allclose(held.q[-1], qb) and np.allclose(held.qd[-1], 0.0, atol=1e-9)
    assert np.all(np.abs(held.qd) <= ARM.v_max * (1 + 1e-6)) and np.all(np.abs(held.qdd) <= ARM.a_max * (1 + 1e-6))
    _continuous(held.q, held.qd, held.qdd)
