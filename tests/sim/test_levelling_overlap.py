"""The arm moves to its first pick while the vehicle levels (issue 18, item 2), where the robot
description allows it and the levelling pass is long enough to gain (what the pass hides against
the settle and the stop above the pick line); levelling is finished with the arm at rest, to the
same tolerance."""
from __future__ import annotations

from dataclasses import replace

import pytest

from motion.robot import load_robot
from sim.execute.phases.station import ARM_SETTLE, premove_gain
from sim.run import SimOptions, run_simulation


@pytest.fixture(scope="module")
def runs(garden_for_robot):
    robot = load_robot()
    assert robot.leveling.arm_may_move  # the repo's description allows it
    program = garden_for_robot.program  # the garden planned for it once per process (tests/conftest.py)
    # a rough floor (30 mrad): the jacks' first pass takes over a second, long enough to gain
    opts = SimOptions(drive="keb", max_bricks=1, home=False, encoder_offsets=False, range_noise=0.001,
                      floor_tilt=0.03)
    fixed = replace(robot, leveling=replace(robot.leveling, arm_may_move=False))
    return run_simulation(program, robot, opts).document, run_simulation(program, fixed, opts).document


def test_first_return_overlaps_levelling_and_the_deck_is_levelled_still(runs):
    over, wait = runs
    st_o, st_w = over["stations"][0], wait["stations"][0]
    assert st_o["arm_premove_s"] > 0.5 and "arm_premove_s" not in st_w
    assert st_o["arm_still_when_levelled"] and st_w["arm_still_when_levelled"]
    tol_mrad = load_robot().leveling.tolerance * 1e3
    assert st_o["level_tilt_mrad"] < tol_mrad and st_w["level_tilt_mrad"] < tol_mrad
    b_o, b_w = over["bricks"][0], wait["bricks"][0]
    assert b_o["placed"] and b_w["placed"]
    # the cycle's return only corrects the last centimetres: the brick is laid sooner
    assert b_o["phases"]["return"]["duration_s"] < 0.5 * b_w["phases"]["return"]["duration_s"]
    assert b_o["time_s"] < b_w["time_s"] - 0.3
    assert b_o["arm_error_mm"] < 0.2 and b_o["error_mm"] < 2.0


def test_premove_gain_counts_the_settle_and_the_drop():
    """The garden's floor (first pass 0.58 s, a 2.10 s move, a 0.58 s drop onto the band): the
    overlap loses (simulated: 0.04 s later) and the arm waits; the 30 mrad floor's 1.72 s pass
    gains ~0.94 s (simulated: the brick 1.06 s sooner); a move the pass outlasts by the settle
    hides the settle too."""
    assert premove_gain(2.10, 0.58, 0.58) < 0.0
    assert premove_gain(2.10, 1.72, 0.58) == pytest.approx(1.72 - ARM_SETTLE - 0.58)
    assert premove_gain(0.5, 0.5 + ARM_SETTLE + 0.1, 0.1) == pytest.approx(0.5 - 0.1)
    assert premove_gain(0.5, 0.6, 0.1) == pytest.approx(0.5 - 0.1 - 0.1)  # half the settle hidden
