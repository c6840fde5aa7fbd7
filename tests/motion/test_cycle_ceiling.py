"""The slew ceiling beside a wall (motion.cycle_ceiling): its pieces rest on properties of the
arm and the least times, and the bound never exceeds a blended cycle at an admissible station."""
from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

from motion import cycle_ceiling as cc
from motion import cycle_feasibility as cf
from motion.pickplace import CycleParams, brick_cycle
from motion.robot import load_robot

ROBOT = load_robot()
ARM = ROBOT.arm
MOUNT = ROBOT.mortar_applicator.in_arm_frame("front_right", ROBOT.platform.arm_base)
BLEND = replace(CycleParams(), transfer_method="blend", clearance_band=0.08, grip_overlap=0.005,
                mortar_station=MOUNT, mortar_pass_length=0.215, approach_height=0.10, retract_height=0.10)
TOL_TIME = 2e-3  # [s] two servo periods
PL, APP = ROBOT.platform, ROBOT.mortar_applicator
GEO = cc.CeilingGeometry((0.0, 4.49), 0.1025, 0.9, 0.10, PL.width, (PL.arm_base[0], PL.arm_base[1]), PL.arm_base[2],
                         APP.body, APP.body_gap, 0.065, 0.002)


@settings(max_examples=80, deadline=None, derandomize=True)
@given(st.floats(0.0, 3.0), st.floats(0.0, 0.5), st.floats(-0.45, 0.45), st.floats(0.1, 2.0), st.floats(0.1, 3.0))
def test_least_time_either_sense_grows_with_the_travel(d, extra, w, v, a) -> None:
    """What the cells rest on: a smaller travel never takes longer (either sense, a moving end)."""
    w = max(min(w, v), -v)

    def t(x):
        return min(float(cf._moving_time(x, 0.0, w, v, a)), float(cf._moving_time(-x, 0.0, w, v, a)))
    assert t(d) <= t(d + extra) + 1e-9


def test_the_joints_split_by_plan_angle_radius_and_height() -> None:
    """theta1 is the brick's plan angle, d3 depends on its radius alone, d2 on its height alone
    (gripper vertical): the bound's places need no inverse kinematics per station."""
    P = np.array([[0.9, -0.4, 0.1, 0.3], [0.9, -0.4, -0.3, 1.3], [0.4, 0.9, 0.1, 0.0]])
    q, ok = ARM.inverse_batch(ARM.brick_tool_pose_batch(P))
    assert ok.all()
    assert np.allclose(q[:, 0], np.arctan2(P[:, 1], P[:, 0]), atol=1e-9)
    assert q[0, 2] == pytest.approx(q[1, 2], abs=1e-9) and q[0, 2] == pytest.approx(q[2, 2], abs=1e-4)
    assert q[0, 1] == pytest.approx(q[2, 1], abs=1e-9) and abs(q[0, 1] - q[1, 1]) > 0.01
    assert np.allclose(np.remainder(q[:, 4] - (q[:, 0] - P[:, 3]) + math.pi / 2, math.pi), math.pi / 2, atol=1e-6)


def _station_cycle(s: float, gap: float, a: float, z: float, pick):
    """The blended cycle for the vehicle at along s [m], ``gap`` from the wall's margin on the wall's
    right (the wall on its left, heading 0), laying the brick at a [m] along the wall at arm-frame
    height z, picked at ``pick`` (x, y, z, yaw arm frame)."""
    off = GEO.thickness / 2 + GEO.margin + gap + GEO.width / 2
    place = (a - s - GEO.arm_xy[0], off, z, 0.0)
    q0 = ARM.inverse(ARM.brick_tool_pose(place[0], place[1], place[2] + BLEND.band, place[3]))
    c = brick_cycle(ARM, ARM.brick_tool_pose(*pick), ARM.brick_tool_pose(*place), BLEND, start_q=q0)
    return sum(c.breakdown().values())


@pytest.mark.parametrize("s,a,z,pick", [(1.0, 1.5, -0.25, (0.9, -1.0, 0.15, 0.3)),
                                        (2.0, 2.2, 0.05, (1.1, -0.3, 0.05, 1.2)),
                                        (0.5, 0.3, -0.45, (-0.2, -1.1, -0.05, 0.0))])
def test_the_ceiling_is_below_a_blended_cycle_at_an_admissible_station(s, a, z, pick) -> None:
    """A station beside the wall with the front-right mount (its body on the far side of the
    vehicle, clear of the wall): the bound of that brick over every station is at most the
    simulated cycle there, whatever the pick."""
    work = cf.work_of(BLEND)
    assert cc._body_clear(np.array([[s + GEO.arm_xy[0], -(GEO.thickness / 2 + GEO.margin + 0.05 + GEO.width / 2)]]),
                          0.0, MOUNT, work, GEO, np.array([[0, -0.05], [4.49, -0.05], [4.49, 0.05], [0, 0.05]]))[0]
    f = cc.wall_ceiling(ARM, {"front_right": MOUNT}, work, GEO, [[a, z]], [pick[2]], step=0.05, max_gap=0.3,
                        headings=(0.0,))
    sim = _station_cycle(s, 0.05, a, z, pick)
    assert f.cycle_s <= sim + TOL_TIME, (f.cycle_s, sim)
    assert f.cycle_s > f.fixed_s  # the two swings take time


def test_more_headings_and_mounts_never_raise_the_ceiling_and_a_blocked_mount_is_not_used() -> None:
    work = cf.work_of(BLEND)
    mounts = {n: APP.in_arm_frame(n, PL.arm_base) for n in ("front_right", "front_left")}
    bricks = [[1.5, -0.25], [2.0, 0.05]]
    one = cc.wall_ceiling(ARM, {"front_right": MOUNT}, work, GEO, bricks, [0.15], step=0.05, max_gap=0.3,
                          headings=(0.0,))
    more = cc.wall_ceiling(ARM, mounts, work, GEO, bricks, [0.15], step=0.05, max_gap=0.3, headings=(0.0, math.pi / 4))
    assert more.cycle_s <= one.cycle_s + 1e-9
    # the wall-side mount at a heading-0 stop with the wall on the left: its body meets the wall
    left = APP.in_arm_frame("left", PL.arm_base)
    base = np.array([[1.3, -(GEO.thickness / 2 + GEO.margin + 0.05 + GEO.width / 2)]])
    wall = np.array([[0, -0.05], [4.49, -0.05], [4.49, 0.05], [0, 0.05]])
    assert not cc._body_clear(base, 0.0, left, work, GEO, wall)[0]
    assert cc._body_clear(base, 0.0, MOUNT, work, GEO, wall)[0]
