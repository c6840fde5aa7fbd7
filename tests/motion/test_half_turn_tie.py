"""A pick straight across the column (theta5 = +-pi/2 either half turn: a tie) takes the half turn
whose roll is nearer the mortar pass's, whatever the base's few milliradians of yaw error: the
schedule's estimate (planned base) and the built cycle the simulation runs (measured base) then
agree. The garden's brick W1-c06-012 at its second stop (session 16: the planned base took the
other half turn, 1.8 s longer on the return and 1.5 s on the transfer to the place, and the
simulation's measured base either)."""
from __future__ import annotations

import math

import numpy as np
import pytest

from motion.arm import Arm
from motion.pickplace import CycleParams, brick_cycle, cycle_times
from motion.robot import load_robot
from motion.cycle_estimate import release_pose

ARM = load_robot().arm
PARAMS = CycleParams(approach_height=0.1, retract_height=0.1, settle_height=0.01, mortar=True,
                     mortar_station=(-0.2, -0.75, 0.2, 0.0), mortar_pass_length=0.215, mortar_speed=0.1,
                     transfer_method="blend", clearance_band=0.08, grip_overlap=0.005, place_turn_limit=1.5708)
# arm base frame (x, y, z [m], brick yaw [rad]): the previous brick's place, the pick (x = 0: the
# column straight across), the place
PREV_PLACE = (0.3175, -1.00125, -0.1325, 0.0)
PICK = (0.0, -1.37, 0.1465, 0.0)
PLACE = (-0.5825, -1.00125, -0.1325, 0.0)
LEGS = ("return", "transfer", "transfer_place")


def _seen(pose, eps: float) -> np.ndarray:
    """The tool pose of ``pose`` seen from a base ``eps`` [m] off along its x axis (a measured
    base within the stop tolerance: the column's angle to the brick changes, the brick's yaw
    does not)."""
    x, y, z, yaw = pose
    return Arm.brick_tool_pose(x - eps, y, z, yaw)


def _built(eps: float) -> dict:
    prev_pick = _seen(PICK, eps)  # (the previous brick came from the same pallet column)
    after = release_pose(ARM, _seen(PREV_PLACE, eps), PARAMS, prev_pick)
    cyc = brick_cycle(ARM, _seen(PICK, eps), _seen(PLACE, eps), PARAMS, start_q=ARM.inverse(after),
                      after=after, retract=False)
    return cyc.breakdown()


def test_the_tie_takes_the_roll_nearer_the_pass_whatever_the_yaw_error():
    q = ARM.inverse(_seen(PICK, 0.0))
    assert abs(abs(q[4]) - math.pi / 2) < 1e-6  # a tie indeed
    a, b = _built(-0.002), _built(0.002)  # [m]
    for leg in LEGS:
        assert a[leg] == pytest.approx(b[leg], abs=0.1), (leg, a, b)


@pytest.mark.parametrize("eps", [-0.002, 0.002])  # [m]
def test_the_estimate_at_the_planned_base_is_the_cycle_built_at_a_measured_one(eps):
    pick = np.stack([_seen(PICK, 0.0)] * 2)
    place = np.stack([_seen(PREV_PLACE, 0.0), _seen(PLACE, 0.0)])
    est = cycle_times(ARM, pick, place, PARAMS, start_q=ARM.inverse(pick[0]), chain=True)
    built = _built(eps)
    for leg in LEGS:
        assert est.phases[leg][1] == pytest.approx(built[leg], rel=0.05, abs=0.05), (leg, est.phases, built)
