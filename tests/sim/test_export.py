"""The standalone MJCF export loads in MuJoCo and has the simulation's kinematics."""
from __future__ import annotations

import mujoco
import numpy as np
import pytest

from motion.robot import load_robot
from sim.export import robot_mjcf
from sim.model import Scene, build_model

POS_TOL = 1e-6  # [m] tool point, file vs in-memory model
MASS_TOL = 1e-9  # [kg]


@pytest.fixture(scope="module")
def models():
    robot = load_robot()
    m = mujoco.MjModel.from_xml_string(robot_mjcf(robot))
    return robot, m, build_model(robot, Scene(), pool_size=0)


def test_mjcf_loads_with_the_same_structure(models):
    _, m, sm = models
    for attr in ("nbody", "njnt", "neq", "nu", "ntendon"):
        assert getattr(m, attr) == getattr(sm.model, attr), attr
    assert abs(m.body_mass.sum() - sm.model.body_mass.sum()) < MASS_TOL
    assert np.all(m.body_mass[1:] > 0)


def test_mjcf_tool_point_matches_the_simulation_and_the_arm(models):
    robot, m, sm = models
    d = mujoco.MjData(m)
    site = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_SITE, "tool")
    lim = robot.arm.joint_limits
    for q in np.random.default_rng(7).uniform(lim[:, 0], lim[:, 1], size=(20, 5)):
        sm.set_arm(q)
        mujoco.mj_forward(sm.model, sm.data)
        d.qpos[:] = sm.data.qpos
        mujoco.mj_forward(m, d)
        assert np.linalg.norm(d.site_xpos[site] - sm.data.site_xpos[sm.site_tool]) < POS_TOL
        assert np.linalg.norm(sm.tool_pose_arm()[:3, 3] - robot.arm.forward(q)[:3, 3]) < POS_TOL
