"""The arm's zero calibration runs while the jacks still home (issue 18, item 2: overlap what can
overlap), where the robot description lets the arm move while the jacks run
(sim.execute.phases.home): homing ends sooner, and the calibration finds the same offsets."""
from __future__ import annotations

from dataclasses import replace

import pytest

from motion.robot import load_robot
from sim.run import SimOptions, run_simulation


@pytest.fixture(scope="module")
def runs(garden_for_robot):
    robot = load_robot()
    assert robot.leveling.arm_may_move  # the repo's description allows it
    program = garden_for_robot.program  # the garden planned once per process (tests/conftest.py)
    opts = SimOptions(drive="keb", max_bricks=1)  # homing, calibration, the first stop and its brick
    fixed = replace(robot, leveling=replace(robot.leveling, arm_may_move=False))
    return run_simulation(program, robot, opts).document, run_simulation(program, fixed, opts).document


def test_calibration_overlaps_the_jacks_homing(runs):
    over, seq = runs
    h_o, h_s = over["homing"], seq["homing"]
    cal_o = over["zero_calibration"]
    # the calibration starts before the jacks have homed, and the whole of it ends sooner
    assert h_o["arm_calibrated_s"] - cal_o["time_s"] < h_o["leveling_homed_s"]
    assert h_s["arm_calibrated_s"] - seq["zero_calibration"]["time_s"] >= h_s["home_pose_s"] - 1e-6
    assert max(h_o["arm_calibrated_s"], h_o["home_pose_s"]) < h_s["arm_calibrated_s"] - 5.0
    assert over["bricks"][0]["time_s"] < seq["bricks"][0]["time_s"] - 5.0


def test_the_overlapped_calibration_finds_the_same_offsets(runs):
    over, seq = runs
    a = over["zero_calibration"]["offsets_um_or_urad"]
    b = seq["zero_calibration"]["offsets_um_or_urad"]
    assert a == pytest.approx(b, abs=5.0)  # [um | urad]: the tracker's noise, not the deck's motion
    for doc in runs:
        brick = doc["bricks"][0]
        assert brick["placed"] and brick["arm_error_mm"] < 0.2 and brick["error_mm"] < 2.0
