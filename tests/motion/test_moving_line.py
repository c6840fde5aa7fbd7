"""The blended cycle's straight lines (motion.cartesian.moving_line) entered or left at speed:
their RMRC support points lie on the path from the first step on, their knots sit at the arc
profile's jerk switches, and so the cubic spline through them keeps every joint within its
jerk limit, sampled at the servo rate as the cycle tests measure it (|delta qdd| per tick)."""
from __future__ import annotations

import numpy as np
import pytest
from scipy.interpolate import CubicSpline

from motion.cartesian import CartesianLimits, arc_knots, interpolate_poses, moving_line, path_deviation, \
    reachable_speed, to_joints_ik
from motion.robot import load_robot

ARM = load_robot().arm
DT = 0.001  # [s] servo period
SD = 0.01  # [s] support interval (CycleParams.support_dt)
BAND = 0.08  # [m] the clearance band's lines
# the lines-at-lift-limits rule's dynamics (the tool's; the lift d2 sees 1/5 of them)
FAST = CartesianLimits(v=0.30, a=0.7, j=4.5)
SLOW = CartesianLimits(v=0.02, a=0.7, j=4.5)  # the placement stroke's
TOL_LINE = 5e-5  # [m] the straight lines (as tests/motion/test_blend.py)
TOL_ON_PATH = 1e-7  # [rad | m] RMRC support point vs exact IK (the lag the refinement removes: ~6e-6)
PLACES = [(0.9, 0.0, 0.30, 0.3), (0.8, -0.3, 0.45, -0.4), (0.3, 0.7, 0.10, 0.0), (-0.6, 0.5, 0.05, 1.2)]
NEAR_COLUMN = (0.7, 0.0, 0.62, 0.0)  # (x, y, z, yaw) of a place whose band's lines ask too much of the wrist


def _band(place) -> tuple[np.ndarray, np.ndarray]:
    bottom = ARM.brick_tool_pose(*place)
    top = bottom.copy()
    top[2, 3] += BAND
    return top, bottom


def _lines(place):
    """The band's three kinds of line: down from speed to rest, up from rest to speed, and down
    from speed into the placement stroke's last 10 mm at 0.02 m/s (one profile)."""
    top, bottom = _band(place)
    v = min(FAST.v, 0.9 * reachable_speed(BAND, FAST.a, FAST.j))
    down, _ = moving_line(ARM, top, bottom, v, 0.0, FAST, q0=ARM.inverse(top), support_dt=SD, dt=DT)
    up, _ = moving_line(ARM, bottom, top, 0.0, v, FAST, q0=ARM.inverse(bottom), support_dt=SD, dt=DT)
    v_l = min(FAST.v, 0.9 * reachable_speed(BAND - 0.01, FAST.a, FAST.j) + SLOW.v)
    settle, _ = moving_line(ARM, top, bottom, v_l, 0.0, FAST, q0=ARM.inverse(top), support_dt=SD, dt=DT,
                            settle=(0.01, SLOW.v, SLOW))
    return {"down": down, "up": up, "settle": settle}


@pytest.mark.parametrize("place", PLACES)
def test_band_lines_keep_every_joint_within_its_jerk_and_straight(place) -> None:
    for name, mv in _lines(place).items():
        tr = mv.trajectory
        assert mv.time_scale == pytest.approx(1.0), name  # as planned: not slowed for the joints
        jump = np.abs(np.diff(tr.qdd, axis=0)).max(axis=0)
        # within the limit itself (the lift's 0.9 m/s^3 of 1.0 here), not only the cycle tests' 5 x
        assert np.all(jump <= ARM.j_max * DT), (name, jump / (ARM.j_max * DT))
        assert np.all(np.abs(tr.qdd) <= ARM.a_max) and np.all(np.abs(tr.qd) <= ARM.v_max), name
        assert path_deviation(ARM, tr, mv.support)["line"] <= TOL_LINE, name


def test_a_line_whose_wrist_would_exceed_its_jerk_is_slowed_to_it() -> None:
    """Close to the column and high the tool's 4.5 m/s^3 asks the wrist pitch some 1.3 x its
    jerk limit on the path itself (not the spline's doing): the line is slowed uniformly."""
    for name, mv in _lines(NEAR_COLUMN).items():
        assert mv.time_scale > 1.03, name
        jump = np.abs(np.diff(mv.trajectory.qdd, axis=0)).max(axis=0)
        assert np.all(jump <= ARM.j_max * DT), (name, jump / (ARM.j_max * DT))


@pytest.mark.parametrize("place", PLACES[:2])
def test_rmrc_support_points_are_on_the_path_from_the_first_step(place) -> None:
    mv = _lines(place)["down"]  # entered at 0.26 m/s: the first step is 2.6 mm
    assert mv.method == "rmrc"
    assert np.abs(mv.q_support - to_joints_ik(ARM, mv.support)).max() <= TOL_ON_PATH
    # ... so the line starts with the path's own joint acceleration (the blend before it ends
    # in it): the exact joints at 1 ms, differenced, near t = 0
    top, bottom = _band(place)
    ts = mv.support.t
    u = np.interp(np.arange(4) * DT, ts, mv.support.u)  # (the profile's first 3 ms: jerk phase)
    q = to_joints_ik(ARM, type("S", (), {"T": interpolate_poses(top, bottom, u), "t": None})())
    qdd_path = (q[2] - 2 * q[1] + q[0]) / DT ** 2
    assert mv.trajectory.qdd[1] == pytest.approx(qdd_path, abs=0.02)


def test_arc_knots_hold_the_profile_switches_and_a_spline_through_them_is_the_profile() -> None:
    t, s = arc_knots(0.0, BAND, 0.25, 0.0, FAST.v, FAST.a, FAST.j, SD)
    assert s[0] == 0.0 and s[-1] == BAND and np.all(np.diff(t) >= 0.5 * SD - 1e-12)
    assert np.all(np.diff(t) <= 1.5 * SD + 1e-12)
    assert t.size > BAND / 0.25 / SD  # about one a support interval
    off_grid = t[np.abs(t / SD - np.round(t / SD)) > 1e-6]
    assert 2 <= off_grid.size <= 5  # the jerk switches (and the end)
    cs = CubicSpline(t, s, bc_type=((1, 0.25), (1, 0.0)))
    tt = np.arange(0.0, t[-1], DT)
    jerk = np.diff(cs(tt, 2)) / DT
    assert np.abs(jerk).max() <= FAST.j * (1 + 1e-6)  # no ringing over the profile's jerk
    assert cs(tt, 1).max() <= FAST.v * (1 + 1e-6) and np.all(cs(tt, 1) >= -1e-9)
