"""The generated MuJoCo model: compiles, steps without warnings, and its tool point is the arm's
forward kinematics; placed bricks are batched so the step cost stays flat."""
from __future__ import annotations

import mujoco
import numpy as np
import pytest

from motion.robot import load_robot
from sim.drives import apply_drives, axis_drives
from sim.model import PalletScene, Scene, build_model

TOL_POSITION = 1e-4  # 0.1 mm
TOL_ANGLE = 1e-6  # [rad]


@pytest.fixture(scope="module")
def robot():
    return load_robot()


@pytest.fixture(scope="module")
def scene():
    slots = np.array([[2.0 + 0.22 * i, 1.5, 0.2, 0.0] for i in range(5)])
    return Scene(reflectors=np.array([[-4, -4, 0.5], [7, -4, 0.5], [0, 4.5, 0.5]]),
                 pallets=[PalletScene("P1", 2.4, 1.5, 0.0, (1.2, 0.8, 0.144), slots, (0.215, 0.1025, 0.065))])


def _warnings(d) -> list[str]:
    return [f"{mujoco.mjtWarning(i).name}: {w.number}" for i, w in enumerate(d.warning) if w.number]


def test_compiles_and_steps_one_second_without_warnings(robot, scene):
    sm = build_model(robot, scene)
    apply_drives(sm, axis_drives(sm, "keb"))
    m, d = sm.model, sm.data
    assert m.opt.timestep == pytest.approx(robot.control.servo_period)
    mujoco.mj_step(m, d, nstep=int(round(1.0 / m.opt.timestep)))
    assert d.time == pytest.approx(1.0)
    assert not _warnings(d), _warnings(d)
    assert np.all(np.isfinite(d.qpos))


def test_tool_site_matches_forward_kinematics(robot):
    sm = build_model(robot, Scene())
    rng = np.random.default_rng(5)
    arm = robot.arm
    lo, hi = arm.joint_limits[:, 0], arm.joint_limits[:, 1]
    worst_p = worst_r = 0.0
    n = 0
    while n < 200:
        q = rng.uniform(lo, hi)
        if arm.is_singular(q, 0.01):
            continue
        sm.set_base(*rng.uniform(-3, 3, size=3))
        sm.set_levelling(rng.uniform(robot.leveling.stroke_min, robot.leveling.stroke_max, 4))
        sm.set_arm(q)
        mujoco.mj_kinematics(sm.model, sm.data)
        T = sm.tool_pose_arm()
        F = arm.forward(q)
        # the path sampling's scalar tool point is the same point
        np.testing.assert_allclose(sm.tool_point_arm_xyz(), T[:3, 3], rtol=0, atol=1e-12)
        np.testing.assert_allclose(sm.tool_point_arm(), T[:3, 3], rtol=0, atol=1e-12)
        worst_p = max(worst_p, float(np.linalg.norm(T[:3, 3] - F[:3, 3])))
        worst_r = max(worst_r, float(np.abs(T[:3, :3] - F[:3, :3]).max()))
        n += 1
    assert worst_p < TOL_POSITION, worst_p
    assert worst_r < TOL_ANGLE, worst_r


def test_closed_chain_is_satisfied_by_the_passive_joints(robot):
    """The analytic passive angles close the loop: the equality residuals are ~0."""
    sm = build_model(robot, Scene())
    rng = np.random.default_rng(1)
    arm = robot.arm
    for _ in range(20):
        q = rng.uniform(arm.joint_limits[:, 0], arm.joint_limits[:, 1])
        sm.set_arm(q)
        mujoco.mj_forward(sm.model, sm.data)
        d = sm.data
        eq_rows = d.efc_type == mujoco.mjtConstraint.mjCNSTR_EQUALITY
        assert np.abs(d.efc_pos[eq_rows]).max() < 1e-9


def test_placed_bricks_are_batched_and_keep_state(robot, scene):
    sm = build_model(robot, scene, pool_size=8)
    apply_drives(sm, axis_drives(sm, "keb"))
    mujoco.mj_step(sm.model, sm.data, nstep=50)
    qpos = sm.data.qpos.copy()
    ngeom0 = sm.model.ngeom
    for i in range(30):
        sm.place_static([0.1 + 0.22 * i, 0.0, 0.05, 0.0], [0.215, 0.1025, 0.065])
    sm.take_from_pallet(0, 0)
    sm.flush()
    assert sm.placed_count == 30
    assert sm.model.ngeom <= ngeom0 + 4  # 30 bricks -> 4 batch meshes (not 30 geoms)
    np.testing.assert_array_equal(sm.data.qpos, qpos)
    # drives survived the recompile
    act = sm.actuator[0]
    assert sm.model.actuator_gainprm[act, 0] > 1.0


def test_geom_count_stays_bounded_as_the_wall_grows(robot):
    """1,000 placed bricks cost a bounded number of geoms (merged meshes), so the per-step
    cost does not grow with the wall (timed in benchmarks/bench_sim.py)."""
    from sim.model import MODEL_MAX_BATCHES

    sm = build_model(robot, Scene(), pool_size=16)
    ngeom0 = sm.model.ngeom
    for k in range(1000):
        sm.place_static([0.225 * (k % 40), 3.0, 0.0425 + 0.075 * (k // 40), 0.0], [0.215, 0.1025, 0.065])
    sm.flush()
    assert sm.placed_count == 1000
    assert sm.model.ngeom <= ngeom0 + MODEL_MAX_BATCHES + 1
