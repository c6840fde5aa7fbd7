"""Per-cycle joint trajectories out (CSV and ROS 2 JointTrajectory-shaped JSON), from the
program (kbts.program_trajectories) and from a simulation's control series."""
from __future__ import annotations

import csv
import io
import math
from pathlib import Path

import numpy as np
import pytest

from motion.export_urdf import URDF_JOINTS, urdf_joint_positions
from motion.robot import load_robot
from motion.trajectory_io import (SCHEMA, Cycle, cycles_from_series, decimate, trajectories_csv, trajectories_json,
                                  with_passive)

ROOT = Path(__file__).resolve().parents[2]
PLACE_TOL = 1e-4  # [m] the cycle passes through the brick's place pose
CONT_TOL = 1e-9  # [rad | m] one cycle starts where the previous ended
N_CYCLES = 3


@pytest.fixture(scope="module")
def robot():
    return load_robot()


@pytest.fixture(scope="module")
def program(robot, garden_for_robot):
    """The garden's plan document for the robot (a copy of the session's garden_for_robot,
    tests/conftest.py: the same plan as read_plan_file gives of the JSON file) and its first
    cycles."""
    import copy

    from kbts.program_trajectories import program_cycles

    doc = copy.deepcopy(garden_for_robot.document)
    cycles, warnings = program_cycles(doc, robot, max_cycles=N_CYCLES)
    return doc, cycles, warnings


def test_program_cycles_reach_their_place_poses_and_chain(program, robot):
    doc, cycles, warnings = program
    assert len(cycles) == N_CYCLES and not warnings
    stations = {s["id"]: s for s in doc["stations"]}
    places = {t["brick"]: t["pose"] for t in doc["program"] if t["task"] == "place"}
    A = robot.platform.arm_base_matrix
    for k, c in enumerate(cycles):
        st = stations[c.station]
        cy, sy = math.cos(st["yaw"]), math.sin(st["yaw"])
        T = np.array([[cy, -sy, 0, st["x"]], [sy, cy, 0, st["y"]], [0, 0, 1, 0], [0, 0, 0, 1.0]]) @ A
        p = np.linalg.inv(T) @ np.array([*places[c.brick][:3], 1.0])
        tool = robot.arm.forward_batch(c.q)[:, :3, 3]
        assert np.min(np.linalg.norm(tool - p[:3], axis=1)) < PLACE_TOL, c.brick
        assert np.all(np.diff(c.t) > 0)
        if k:
            assert np.abs(c.q[0] - cycles[k - 1].q[-1]).max() < CONT_TOL
            assert c.t0 == pytest.approx(cycles[k - 1].t0 + cycles[k - 1].t[-1])


def test_json_is_shaped_like_ros2_joint_trajectory(program):
    _, cycles, _ = program
    small = [decimate(c, 20.0) for c in cycles]
    doc = trajectories_json(small, "program")
    assert doc["schema"] == SCHEMA and doc["joint_names"] == ["theta1", "d2", "d3", "theta4", "theta5"]
    for entry, c in zip(doc["cycles"], small):
        msg = entry["trajectory"]
        assert set(msg) == {"header", "joint_names", "points"}
        assert set(msg["header"]) == {"stamp", "frame_id"} and set(msg["header"]["stamp"]) == {"sec", "nanosec"}
        assert len(msg["points"]) == len(c.t)
        last = -1.0
        for pt, t in zip(msg["points"], c.t):
            assert set(pt) == {"positions", "velocities", "accelerations", "effort", "time_from_start"}
            assert len(pt["positions"]) == len(pt["velocities"]) == len(pt["accelerations"]) == 5
            d = pt["time_from_start"]
            assert isinstance(d["sec"], int) and isinstance(d["nanosec"], int) and 0 <= d["nanosec"] < 10**9
            ts = d["sec"] + d["nanosec"] * 1e-9
            assert ts == pytest.approx(t, abs=1e-9) and ts > last
            last = ts


def test_csv_holds_the_same_samples(program):
    _, cycles, _ = program
    small = [decimate(c, 10.0) for c in cycles]
    rows = list(csv.DictReader(io.StringIO(trajectories_csv(small))))
    assert len(rows) == sum(len(c.t) for c in small)
    first = [r for r in rows if r["cycle"] == "1"]
    c = small[1]
    assert first[0]["brick"] == c.brick and first[0]["station"] == c.station
    got = np.array([[float(r[n]) for n in c.names] for r in first])
    assert np.allclose(got, c.q, atol=1e-6)
    assert np.allclose([float(r["t"]) for r in first], c.t0 + c.t, atol=1e-6)


def test_decimate_keeps_the_ends_at_about_the_rate(program):
    c = program[1][0]
    d = decimate(c, 50.0)
    assert d.t[0] == c.t[0] and d.t[-1] == c.t[-1]
    assert np.median(np.diff(d.t)) == pytest.approx(0.02, rel=0.05)


def test_with_passive_adds_the_urdf_joints(program, robot):
    c = decimate(program[1][0], 20.0)
    p = with_passive(c, robot.arm)
    assert p.names == URDF_JOINTS
    assert np.allclose(p.q, urdf_joint_positions(robot.arm, c.q))
    assert np.allclose(p.qd[:, URDF_JOINTS.index("d3")], c.qd[:, 2])


def test_series_split_at_placements():
    t = np.arange(0, 10.0, 0.01)
    n = len(t)
    axes = ["theta1", "d2", "d3", "theta4", "theta5", "wheel"]
    q = np.column_stack([np.sin(t * (i + 1)) for i in range(6)])
    qd = np.column_stack([(i + 1) * np.cos(t * (i + 1)) for i in range(6)])
    series = {"t": t, "axes": axes, "q": q + 1e-3, "qd": qd, "q_ref": q, "qd_ref": qd}
    cycles = cycles_from_series(series, [("b1", "S1", 3.0), ("b2", "S1", 7.5)])
    assert [c.brick for c in cycles] == ["b1", "b2"]
    assert cycles[0].t0 == 0.0 and cycles[0].t0 + cycles[0].t[-1] == pytest.approx(3.0, abs=0.011)
    assert cycles[1].t0 == pytest.approx(cycles[0].t0 + cycles[0].t[-1])
    assert np.allclose(cycles[1].q, q[(t >= cycles[1].t0 - 1e-9) & (t <= 7.5 + 1e-9), :5])
    meas = cycles_from_series(series, [("b1", "S1", 3.0)], signal="measured")
    assert np.allclose(meas[0].q - cycles[0].q, 1e-3)
    mid = len(cycles[0].t) // 2
    assert cycles[0].qdd[mid, 0] == pytest.approx(-np.sin(cycles[0].t[mid]), abs=1e-3)
    assert sum(len(c.t) for c in cycles) <= n + 1


def test_program_without_site_is_refused(robot):
    from kbts.errors import KbtsError
    from kbts.program_trajectories import program_cycles

    with pytest.raises(KbtsError) as err:
        program_cycles({"bricks": []}, robot)
    assert err.value.code == "no_program"


def test_cycle_rate_must_be_positive():
    from motion.errors import MotionError

    c = Cycle("b", None, 0.0, np.linspace(0, 1, 11), np.zeros((11, 5)), np.zeros((11, 5)), np.zeros((11, 5)))
    with pytest.raises(MotionError):
        decimate(c, 0.0)


def test_program_cycles_follow_the_documents_parameter_sets(program, robot):
    """The trajectories are the rules' cycle: a higher approach in the document's parameter set
    gives a longer first cycle, by the extra descent at the approach speed at least."""
    import copy

    from kbts.program_trajectories import program_cycles

    doc, _, _ = program
    key = next(t["parameters"] for t in doc["program"] if t["task"] == "place").split("#")[0]
    # transfers from rest to rest (ptp), so that the whole approach height is a straight line
    # (a blended cycle's lines span its clearance band only: tests/motion/test_blend.py)
    doc = copy.deepcopy(doc)
    for phase in doc["parameter_sets"][key].values():
        if "trajectory_transfer" in phase:
            phase["trajectory_transfer"]["value"] = "ptp"
    cycles, _ = program_cycles(doc, robot, max_cycles=1)
    edited = copy.deepcopy(doc)
    for phase in edited["parameter_sets"][key].values():
        if "approach_height" in phase:
            phase["approach_height"]["value"] += 0.05
    longer, warnings = program_cycles(edited, robot, max_cycles=1)
    assert not warnings
    speed = next(p["approach_speed"]["value"] for p in doc["parameter_sets"][key].values() if "approach_speed" in p)
    # the extra 50 mm is descended at the pick and at the place, and lifted after each
    assert longer[0].t[-1] - cycles[0].t[-1] > 2 * 0.05 / speed * 0.9
