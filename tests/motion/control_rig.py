"""The controller test rig shared by the control-core tests: the robot's control spec on a
SimplePlant with plausible physics, started at the arm's test home pose."""
from __future__ import annotations

import numpy as np
import pytest

from motion.control import MotionController, SimplePlant, control_spec_from_robot
from motion.robot import load_robot

ARM_HOME = np.array([0.0, 0.0, 0.2, 2.4, 0.0])  # [rad, m, m, rad, rad]
PHYS = dict(inertia={"arm": [60.0, 80.0, 60.0, 2.0, 1.0], "vehicle": [5.0, 5.0, 3.0], "leveling": 200.0},
            friction={"arm": [20.0, 50.0, 40.0, 1.0, 0.5], "vehicle": 2.0, "leveling": 100.0})


@pytest.fixture(scope="module")
def robot():
    return load_robot()


def setup(robot, **kw):
    """``(spec, plant, controller)`` for ``robot``; ``kw`` override the plant's physics."""
    spec = control_spec_from_robot(robot)
    plant = SimplePlant.for_spec(spec, **{**PHYS, "q0": {"arm": ARM_HOME, "leveling": 0.06}, **kw})
    return spec, plant, MotionController(spec, plant)
