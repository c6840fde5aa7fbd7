"""The laying order within a station (kbts.program_order): the loaded swing from the mortar
applicator to each place never passes over a brick already built on its level or higher,
and the order keeps every brick after its supports (test_program.py checks the supports on
the room, the house and random walls)."""
from __future__ import annotations

import math

import numpy as np
import pytest

from kbts.program import Place
from kbts.program_order import RADIAL_MARGIN, RULE_ORDER
from motion.arm import Arm
from motion.robot import load_robot

ROBOT = load_robot()


@pytest.fixture(scope="module")
def garden(garden_for_robot):
    """The garden wall planned for the robot (the session's PlanOutput, shared: read only)."""
    return garden_for_robot


def _arm_frame(st, pose):
    """(x, y, z, yaw) site -> the arm base frame of the vehicle at station st (x, y, yaw)."""
    ax, ay, az, ayaw = ROBOT.platform.arm_base
    c, s = math.cos(st.yaw), math.sin(st.yaw)
    bx, by = st.x + c * ax - s * ay, st.y + s * ax + c * ay
    cb, sb = math.cos(st.yaw + ayaw), math.sin(st.yaw + ayaw)
    dx, dy = pose[0] - bx, pose[1] - by
    return cb * dx + sb * dy, -sb * dx + cb * dy, pose[2] - az, pose[3] - st.yaw - ayaw


def _theta1(x, y, z, yaw):
    """The slew theta1 [rad] holding a brick there (either half turn: the same tool point)."""
    for yy in (yaw, yaw + math.pi):
        try:
            return float(ROBOT.arm.inverse(Arm.brick_tool_pose(x, y, z, yy))[0])
        except Exception:  # noqa: BLE001 (the other half turn may reach)
            continue
    raise AssertionError("not reachable")


def test_loaded_swings_do_not_pass_over_built_bricks_of_their_level(garden):
    o = garden
    b = o.layout.bricks
    index = {str(x): i for i, x in enumerate(b.id)}
    orders = {d["station"]: d for d in o.document["brick_order"]}
    before = 0
    for st in o.site.stations:
        assert orders[st.id]["rule"] == RULE_ORDER
        before += orders[st.id]["swings_over_built"]["build_order"]["loaded"]
        places = [t for t in o.program.of_station(st.id) if isinstance(t, Place)]
        mortar = next(t for t in o.program.of_station(st.id) if t.task == "mortar").applicator
        mx, my, mz, myaw = mortar.station
        h = 0.5 * places[0].parameters.cycle.mortar_pass_length
        band = places[0].parameters.cycle.band
        end = (mx + h * math.cos(myaw), my + h * math.sin(myaw), mz)
        th_m, r_m = _theta1(*end, myaw), math.hypot(end[0], end[1])
        built: list[tuple[float, float, float]] = []  # (theta1, radius, top z) of the bricks laid here
        for t in places:
            i = index[t.brick]
            x, y, z, yaw = _arm_frame(st, t.pose)
            th, r = _theta1(x, y, z + band, yaw), math.hypot(x, y)
            bottom = z - 0.5 * float(b.height[i])
            lo, hi = min(th, th_m), max(th, th_m)
            rlo, rhi = min(r, r_m) - RADIAL_MARGIN, max(r, r_m) + RADIAL_MARGIN
            over = [tb for tb in built if lo < tb[0] < hi and rlo <= tb[1] <= rhi and tb[2] > bottom + 1e-3]
            assert not over, (st.id, t.brick, over)
            built.append((th, r, z + 0.5 * float(b.height[i])))
    assert before > 0  # the build order did swing over built bricks: the test tells the orders apart


def test_the_order_is_reported_with_the_swings_it_saves(garden):
    for d in garden.document["brick_order"]:
        s = d["swings_over_built"]
        assert s["laid"]["loaded"] <= s["build_order"]["loaded"]
        assert (s["laid"]["loaded"], s["laid"]["empty"]) <= (s["build_order"]["loaded"], s["build_order"]["empty"])
    assert np.sum([d["swings_over_built"]["laid"]["loaded"] for d in garden.document["brick_order"]]) == 0
