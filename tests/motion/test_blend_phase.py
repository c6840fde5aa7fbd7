"""Clearing free motions with the lift phase-synchronised to the swing (:mod:`motion.blend_phase`,
issue 18): over a wall the swing crosses early or late, the motion is faster than the lift's
rise-hold-descend (:func:`motion.blend_clear.clear_segment` with ``phased=False``, the session 12
motion), within a ratio of the time-optimal duration of its own path, and (property) within the
joint limits, continuous in position, velocity and acceleration, and clear of the masonry at
every servo sample."""
from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

from motion.blend import State
from motion.blend_clear import HELD_KIND, Masonry, clear_segment
from motion.cycle_bound import free_motion_bound
from motion.profiles import ProfileError
from motion.robot import load_robot

ARM = load_robot().arm
LO, HI = ARM.joint_limits[:, 0], ARM.joint_limits[:, 1]
DT = 0.001  # [s]
SIZE = (0.215, 0.1025, 0.065)  # [m] a UK brick
JUMP = 5.0  # [-] a step of qdd over one tick may be this many times j_max dt (no jumps)
BOUND_RATIO = 1.10  # [-] the phased motion within this of its own path's time-optimal duration


def _wall_across(a_xy, b_xy, frac: float, top: float) -> Masonry:
    """A radial wall of bricks (top at ``top`` [m]) across the swing from ``a_xy`` to ``b_xy``,
    at the fraction ``frac`` of the swing's angle."""
    a0, a1 = math.atan2(a_xy[1], a_xy[0]), math.atan2(b_xy[1], b_xy[0])
    aw = a0 + frac * (a1 - a0)
    C = np.array([[r * math.cos(aw), r * math.sin(aw), top - 0.5 * SIZE[2]] for r in np.arange(0.3, 1.3, 0.225)])
    return Masonry(C, np.tile(0.5 * np.array(SIZE), (len(C), 1)), np.full(len(C), aw), SIZE)


def _ends(a_xyz, b_xyz) -> tuple[State, State]:
    qa = ARM.inverse(ARM.brick_tool_pose(*a_xyz, 0.0))
    qb = ARM.inverse(ARM.brick_tool_pose(*b_xyz, 0.0))
    return State.rest(qa), State.rest(qb)


def _clear(a, b, wall, phased=True):
    return clear_segment(ARM, a, b, ARM.v_max, ARM.a_max, ARM.j_max, dt=DT, masonry=wall, phased=phased)


def _sound(tr, a: State, b: State, wall: Masonry) -> None:
    assert np.all(np.abs(tr.qd) <= ARM.v_max * (1 + 1e-6)) and np.all(np.abs(tr.qdd) <= ARM.a_max * (1 + 1e-6))
    assert np.all(tr.q >= LO - 1e-9) and np.all(tr.q <= HI + 1e-9)
    assert np.all(np.abs(np.diff(tr.q, axis=0)) <= ARM.v_max * DT * (1 + 1e-3) + 1e-9)
    assert np.all(np.abs(np.diff(tr.qd, axis=0)) <= ARM.a_max * DT * (1 + 1e-3) + 1e-9)
    assert np.all(np.abs(np.diff(tr.qdd, axis=0)) <= JUMP * ARM.j_max * DT + 1e-9)
    assert np.allclose(tr.q[0], a.q) and np.allclose(tr.qd[0], a.qd) and np.allclose(tr.q[-1], b.q)
    assert np.allclose(tr.qd[-1], b.qd, atol=1e-9)
    assert wall.violation(ARM, tr, 1)[0] <= 0.0


@pytest.mark.parametrize("frac", [0.15, 0.85])
def test_the_lift_overlaps_the_swing_faster_than_rise_hold_descend(frac):
    # a wall 0.35 m high near the start (the lift must be up early) or near the end (it may go
    # down late) of a swing between two low states: the held lift made the whole swing slower
    a, b = _ends((0.9, -0.6, 0.05), (0.2, 1.0, 0.05))
    wall = _wall_across((0.9, -0.6), (0.2, 1.0), frac, 0.35)
    old = _clear(a, b, wall, phased=False)
    new = _clear(a, b, wall)
    _sound(new, a, b, wall)
    assert new.kind == HELD_KIND  # the controller runs its samples (a contour)
    assert new.duration < old.duration - 0.2
    assert new.duration <= BOUND_RATIO * free_motion_bound(new, ARM.v_max, ARM.a_max)


@settings(max_examples=8, deadline=None, derandomize=True)
@given(st.floats(-1.2, -0.2), st.floats(0.2, 1.4), st.floats(0.7, 1.0), st.floats(0.6, 1.0),
       st.floats(0.0, 0.2), st.floats(0.0, 0.2), st.floats(0.1, 0.9), st.floats(0.2, 0.45))
def test_phased_clearing_motions_keep_limits_continuity_and_clear(ang_a, ang_b, r_a, r_b, z_a, z_b, frac, top):
    A, B = (r_a * math.cos(ang_a), r_a * math.sin(ang_a), z_a), (r_b * math.cos(ang_b), r_b * math.sin(ang_b), z_b)
    try:
        a, b = _ends(A, B)
    except Exception as exc:  # out of reach for this arm: nothing to check
        from motion.errors import MotionError

        assert isinstance(exc, MotionError), exc
        return
    wall = _wall_across(A[:2], B[:2], frac, top)
    try:
        old = _clear(a, b, wall, phased=False)
    except ProfileError:
        old = None
    try:
        new = _clear(a, b, wall)
    except ProfileError:
        assert old is None  # the phased motion refuses only where the held one does too
        return
    _sound(new, a, b, wall)
    plain = _clear(a, b, None)
    if old is not None:  # never slower than the held lift (beyond the plain blend's time)
        assert new.duration <= max(old.duration, plain.duration * 1.002) + 1e-9
    assert new.duration <= 1.25 * free_motion_bound(new, ARM.v_max, ARM.a_max)
