"""The URDF export: loads with a real URDF parser (yourdfpy) and its forward kinematics equal
motion.arm's over random configurations; the open tree closes the pantograph when its passive
joints take urdf_joint_positions' values."""
from __future__ import annotations

import numpy as np
import pytest

from motion.export_urdf import (ARM_BASE_LINK, BASE_LINK, TOOL_LINK, URDF_JOINTS, robot_urdf,
                                urdf_joint_positions)
from motion.robot import load_robot

yourdfpy = pytest.importorskip("yourdfpy", reason="yourdfpy (URDF parser) is not installed")

POS_TOL = 1e-4  # [m] tool point, the 0.1 mm
ROT_TOL = 1e-9  # [-] rotation matrix entries
N_CONFIGS = 300


@pytest.fixture(scope="module")
def robot():
    return load_robot()


@pytest.fixture(scope="module")
def urdf(robot, tmp_path_factory):
    path = tmp_path_factory.mktemp("urdf") / "robot.urdf"
    path.write_text(robot_urdf(robot))
    return yourdfpy.URDF.load(str(path), load_meshes=False, build_collision_scene_graph=False)


def _random_q(arm, n, seed):
    lim = arm.joint_limits
    return np.random.default_rng(seed).uniform(lim[:, 0], lim[:, 1], size=(n, 5))


def test_urdf_validates_and_lists_the_joints(urdf, robot):
    assert urdf.validate()
    assert tuple(urdf.actuated_joint_names) == URDF_JOINTS
    for i, name in enumerate(("theta1", "d2", "d3", "theta4", "theta5")):
        j = urdf.joint_map[name]
        assert j.limit.lower == pytest.approx(robot.arm.joint_limits[i, 0], abs=1e-12)
        assert j.limit.upper == pytest.approx(robot.arm.joint_limits[i, 1], abs=1e-12)
        assert j.limit.velocity == pytest.approx(robot.arm.v_max[i], rel=1e-12)
    masses = {lk.name: lk.inertial.mass for lk in urdf.robot.links}
    assert masses["column"] == pytest.approx(140.0)
    assert masses[BASE_LINK] == pytest.approx(robot.platform.mass)


def test_forward_kinematics_match_motion_arm(urdf, robot):
    arm = robot.arm
    worst_p, worst_r = 0.0, 0.0
    for q in _random_q(arm, N_CONFIGS, seed=20):
        urdf.update_cfg(dict(zip(URDF_JOINTS, urdf_joint_positions(arm, q))))
        T = urdf.get_transform(TOOL_LINK, ARM_BASE_LINK)
        Tr = arm.forward(q)
        worst_p = max(worst_p, float(np.linalg.norm(T[:3, 3] - Tr[:3, 3])))
        worst_r = max(worst_r, float(np.abs(T[:3, :3] - Tr[:3, :3]).max()))
    assert worst_p < POS_TOL
    assert worst_r < ROT_TOL


def test_platform_frame_places_the_arm_base(urdf, robot):
    arm = robot.arm
    q = _random_q(arm, 1, seed=3)[0]
    urdf.update_cfg(dict(zip(URDF_JOINTS, urdf_joint_positions(arm, q))))
    T = urdf.get_transform(TOOL_LINK, BASE_LINK)
    Tr = robot.platform.arm_base_matrix @ arm.forward(q)
    assert np.linalg.norm(T[:3, 3] - Tr[:3, 3]) < POS_TOL


def test_open_tree_closes_the_pantograph(urdf, robot):
    """With the passive joints at their computed values the linkage's loop closes: link DC's
    end is the slides' point C, and link EG's end is motion.arm's wrist point G."""
    arm = robot.arm
    for q in _random_q(arm, 50, seed=4):
        urdf.update_cfg(dict(zip(URDF_JOINTS, urdf_joint_positions(arm, q))))
        c_slide = urdf.get_transform("slider", ARM_BASE_LINK)[:3, 3]
        c_link = (urdf.get_transform("link_DC", ARM_BASE_LINK) @ np.array([arm.l, 0, 0, 1.0]))[:3]
        g_link = urdf.get_transform("wrist_coupling", ARM_BASE_LINK)[:3, 3]
        pts = arm.linkage_points(q)
        assert np.linalg.norm(c_slide - c_link) < POS_TOL
        assert np.linalg.norm(c_slide - pts["C"]) < POS_TOL
        assert np.linalg.norm(g_link - pts["G"]) < POS_TOL


def test_passive_joint_values_stay_inside_their_limits(urdf, robot):
    P = urdf_joint_positions(robot.arm, _random_q(robot.arm, 500, seed=5))
    for i, name in enumerate(URDF_JOINTS):
        lim = urdf.joint_map[name].limit
        assert np.all(P[:, i] >= lim.lower - 1e-12) and np.all(P[:, i] <= lim.upper + 1e-12), name
