"""simulate_plan end to end on a few bricks of the garden wall, and the injected faults
(issue 5 section 5): each is reported, none crashes the run or loses the record."""
from __future__ import annotations

import json

import numpy as np
import pytest

from kbts.catalog import Catalog
from kbts.spec import parse_plan
from motion.robot import load_robot
from sim.run import FaultSpec, SimOptions, _seg_distance, _seg_distance_xyz, run_simulation, simulate_plan
from tests.plans import short_wall

TOL_PLACEMENT_MM = 2.0  # site frame, 1 mm range noise (issue 5 section 6)
TOL_ARM_MM = 0.2  # relative to the arm base (the paper's 0.2 mm)
TOL_PATH_MM = 1.0  # linear Cartesian moves (the paper's 1 mm)
# [rad | m] axes only settle at the stop point while latched: the elastic transmissions ring out
# after the stop from a full-speed swing (measured 0.8e-6 to 1.1e-4 over stop times 3-9 s into the
# garden's first cycle); an axis still driven would move by tenths of a radian in the 1 s hold
TOL_STILL = 3e-4

KEYS = {"schema", "bricks_planned", "bricks_placed", "placement_error_mm", "arm_positioning_error_mm",
        "path_error_mm", "cycle_time_s", "bricks_per_hour", "sim_time_s", "wall_time_s",
        "realtime_factor", "faults", "bricks"}


@pytest.fixture(scope="module")
def setup(data_dir):
    plan = parse_plan(json.loads((data_dir / "walls" / "garden-wall.json").read_text()))
    return plan, Catalog.from_seed(), load_robot()


@pytest.fixture(scope="module")
def garden_program(garden_for_robot):
    """The garden wall's program for the robot (a frozen :class:`kbts.program.Program`: each
    simulation runs it, none changes it): the session's
    garden_for_robot (tests/conftest.py: run_plan for the default robot, once per test process),
    the same as ``plan_program``."""
    return garden_for_robot.program


def test_builds_bricks_measured_against_the_plan(setup, garden_program):
    plan, catalog, robot = setup
    program = garden_program
    res = run_simulation(program, robot,
                         SimOptions(drive="keb", max_bricks=2, range_noise=0.001, trace=True, seed=1))
    doc = res.document
    assert KEYS <= set(doc)
    assert doc["schema"] == "wallbuilder/simulation@1"
    assert doc["bricks_planned"] == 2 and doc["bricks_placed"] == 2
    assert doc["faults"] == []
    # the first two of the program's placing order (the station's order, kbts.program_order), course 1
    assert [b["id"] for b in doc["bricks"]] == program.bricks[:2]
    assert all(b["id"].startswith("W1-c01-") for b in doc["bricks"])
    assert all(b["placed"] and b["station"] == "S1" for b in doc["bricks"])
    assert 0 < doc["placement_error_mm"]["max"] < TOL_PLACEMENT_MM
    assert 0 < doc["arm_positioning_error_mm"]["max"] < TOL_ARM_MM
    # the arm error is the worst over each placement's settle window; where it ended is no worse
    assert doc["arm_positioning_error_mm"]["final_max"] <= doc["arm_positioning_error_mm"]["max"]
    placed = [b for b in doc["bricks"] if b["placed"]]
    assert placed and all(b["arm_error_final_mm"] <= b["arm_error_mm"] for b in placed)
    # the dynamic parts (vibration without the static offset) are measured, and bounded by twice the worst
    ae = doc["arm_positioning_error_mm"]
    assert 0 < ae["dynamic_max"] <= 2 * ae["max"]
    assert 0 < doc["path_error_mm"]["dynamic_max"] <= 2 * doc["path_error_mm"]["max"]
    assert all(0 < b["arm_dynamic_mm"] and 0 < b["path_dynamic_mm"] for b in placed)
    # the transfers wind the compliant transmissions up: the tool leaves the motor sides' kinematics
    assert 0 < doc["transfer_windup_mm"]["max"] < 10 and all(b["transfer_windup_mm"] > 0 for b in placed)
    # the controller ran the cycle from its contour buffer: the phases and methods are its spans
    assert {b["phases"]["mortar_pass"]["method"] for b in placed} == {"linear"}
    # blended cycles chained (issue 18): every brick's retract counted once, in its own record;
    # the first brick's ran blended into the second's return (no stop at its top), the last's
    # on its own from rest to rest before the run ends
    for b in placed:
        assert list(b["phases"]).count("place_retract") == 1
        assert sum(p["duration_s"] for p in b["phases"].values()) == pytest.approx(b["cycle_time_s"], abs=2e-3)
    r0, r1 = (placed[k]["phases"]["place_retract"]["duration_s"] for k in (0, 1))
    assert r0 < r1 - 0.1, (r0, r1)
    assert 0 < doc["path_error_mm"]["max"] < TOL_PATH_MM
    assert doc["cycle_time_s"]["mean"] > 0 and doc["bricks_per_hour"] == pytest.approx(
        3600 / doc["cycle_time_s"]["mean"], rel=1e-3)
    assert doc["sim_time_s"] > 0 and doc["realtime_factor"] > 0
    assert 0 < doc["loop_cpu_time_s"] and doc["cpu_realtime_factor"] == pytest.approx(
        doc["sim_time_s"] / doc["loop_cpu_time_s"], rel=1e-2)
    json.dumps(doc)  # serialisable as is
    tr = res.trace
    t = np.array([f[0] for f in tr["frames"]])
    assert np.allclose(np.diff(t), 1 / 25, atol=2e-3)  # 25 Hz of simulated time
    assert [p["id"] for p in tr["placed"]] == program.bricks[:2]
    col = {c: i for i, c in enumerate(tr["columns"])}
    assert tr["columns"][:14] == ["t", "x", "y", "yaw", "theta1", "d2", "d3", "theta4", "theta5",
                                  "lev_fl", "lev_fr", "lev_rl", "lev_rr", "brick_in_hand"]  # order kept
    assert tr["columns"][14:] == ["tool_x", "tool_y", "tool_z"]
    assert all(len(f) == len(tr["columns"]) for f in tr["frames"])
    assert any(f[col["brick_in_hand"]] == program.bricks[0] for f in tr["frames"])  # the brick in hand is traced
    _check_tool_point(robot, tr, col)


TOL_TOOL_XY = 0.005  # [m] the traced pose is planar (x, y, yaw): the levelled tilt moves the tool ~mm
TOL_TOOL_Z = 0.10  # [m] ... and the levelling lift (the chassis height) is not in it either


def _check_tool_point(robot, tr, col) -> None:
    """The traced tool point is the MuJoCo tool site: arm.forward of the traced joints composed
    with the traced platform pose gives it, up to the platform's tilt and lift."""
    A = robot.platform.arm_base_matrix
    F = tr["frames"]
    moved = np.ptp([[f[col["tool_x"]], f[col["tool_y"]], f[col["tool_z"]]] for f in F], axis=0)
    assert moved.max() > 0.2  # the arm really moves between pick and place
    for f in F[:: max(1, len(F) // 200)]:
        yaw = f[col["yaw"]]
        c, s = np.cos(yaw), np.sin(yaw)
        Tp = np.array([[c, -s, 0, f[col["x"]]], [s, c, 0, f[col["y"]]], [0, 0, 1, 0], [0, 0, 0, 1.0]])
        q = [f[col[n]] for n in ("theta1", "d2", "d3", "theta4", "theta5")]
        p = (Tp @ A @ robot.arm.forward(q))[:3, 3]
        tool = np.array([f[col["tool_x"]], f[col["tool_y"]], f[col["tool_z"]]])
        assert np.abs(tool[:2] - p[:2]).max() < TOL_TOOL_XY
        assert abs(tool[2] - p[2]) < TOL_TOOL_Z


def test_jammed_axis_stops_the_group_and_keeps_the_record(setup, garden_program):
    robot = setup[2]
    opts = SimOptions(drive="keb", max_bricks=2, home=False, encoder_offsets=False,
                      faults=(FaultSpec("jam", axis="d3", brick=1, at=3.0),))
    # simulate_plan(plan, catalog, robot, opts) without planning the garden again: its program is
    # the session's (run_plan for this robot and the seed catalogue); simulate_plan end to end is
    # test_a_stop_that_cannot_be_reached_is_a_fault_not_a_crash's (another robot, another plan)
    doc = run_simulation(garden_program, robot, opts).document
    assert doc["bricks_placed"] == 1
    kinds = [f["kind"] for f in doc["faults"]]
    assert "following_error" in kinds
    fe = next(f for f in doc["faults"] if f["kind"] == "following_error")
    assert any(c["code"] == "following_error" and c["axis"] == "d3" for c in fe["control"])
    assert [b["placed"] for b in doc["bricks"]] == [True, False]


def test_lost_reflector_refuses_the_station(setup, garden_program):
    plan, catalog, robot = setup
    # the garden's three reflectors and the post the planner proposed: two lost leave two
    opts = SimOptions(drive="keb", max_bricks=1, home=False, encoder_offsets=False,
                      faults=(FaultSpec("lost_reflector", reflector=2, station="S1"),
                              FaultSpec("lost_reflector", reflector=3, station="S1")))
    doc = run_simulation(garden_program, robot, opts).document
    assert doc["bricks_placed"] == 0
    refused = [f for f in doc["faults"] if f["kind"] == "localisation_refused"]
    assert refused and refused[0]["station"] == "S1" and refused[0]["code"] == "too_few_reflectors"
    assert doc["bricks"][0]["reason"].startswith("station refused")


def test_estop_mid_move_latches_then_resumes(setup, garden_program):
    plan, catalog, robot = setup
    opts = SimOptions(drive="keb", max_bricks=2, home=False, encoder_offsets=False,
                      faults=(FaultSpec("estop", brick=0, at=6.0, hold=1.0),))
    doc = run_simulation(garden_program, robot, opts).document
    est = [f for f in doc["faults"] if f["kind"] == "estop"]
    assert len(est) == 1
    assert est[0]["reference_moved_while_latched"] == 0.0
    assert est[0]["moved_while_latched"] < TOL_STILL  # only the servo settling at the stop point
    assert est[0]["motion_refused_while_latched"] is True
    assert est[0]["latched"] is True
    assert [b["placed"] for b in doc["bricks"]] == [False, True]
    assert doc["bricks"][0]["reason"] == "aborted by the emergency stop"


def test_fault_spec_parsing():
    f = FaultSpec.parse("jam:axis=d3,brick=2,at=3.5")
    assert (f.kind, f.axis, f.brick, f.at) == ("jam", "d3", 2, 3.5)
    from sim.errors import SimOptionsError

    with pytest.raises(SimOptionsError):
        FaultSpec.parse("meltdown:brick=1")
    with pytest.raises(SimOptionsError):
        FaultSpec.parse("jam:brick=1")


def test_drives_between_stations(setup, garden_program):
    """Garden wall: S1 then S2 (a drive and a turn between the two stops), localised again (and
    S3, a straight drive on from S2: rule stations-shortest-robot-time, the default)."""
    plan, catalog, robot = setup
    res = run_simulation(garden_program, robot,
                         SimOptions(drive="keb", bricks_per_station=1, home=False, encoder_offsets=False,
                                    range_noise=0.001))
    doc = res.document
    assert [b["station"] for b in doc["bricks"]] == list(garden_program.stations)
    assert [b["station"] for b in doc["bricks"]][:2] == ["S1", "S2"]
    assert doc["bricks_placed"] == len(doc["bricks"]), doc["bricks"]
    assert doc["placement_error_mm"]["max"] < TOL_PLACEMENT_MM
    s1, s2 = doc["stations"][0], doc["stations"][1]
    turn = (s1["yaw"] - s2["yaw"] + np.pi) % (2 * np.pi) - np.pi
    assert abs(turn) > 0.5  # the vehicle turns between the stops (the planner's stops differ in yaw)
    yaw = res.sim.data.qpos[res.sim.base_qpos[2]]
    err = (yaw - s2["yaw"] + np.pi) % (2 * np.pi) - np.pi
    assert abs(err) < 0.1  # turned; the wheel slip leaves a small error that localisation measures


def test_scalar_segment_distance_matches_the_vector_one():
    """The path sampling's scalar distance equals the numpy one: before, along and past the
    segment, and on a degenerate (zero-length) segment."""
    rng = np.random.default_rng(3)
    for k in range(200):
        a, b, p = rng.normal(size=3), rng.normal(size=3), rng.normal(size=3) * 2
        if k % 50 == 0:
            b = a.copy()
        ab = b - a
        got = _seg_distance_xyz(tuple(p), tuple(a), tuple(ab), float(ab @ ab))
        assert got == pytest.approx(_seg_distance(p, a, b), abs=1e-12)


def test_path_sampling_stays_inside_each_line():
    """The path is sampled on a line's ticks only: every ``sample`` ticks from where the
    cycle's time enters it, the last at or before its end (a line ending at speed runs on into a
    blend that leaves it), none skipped at a line's start; off the lines up to the next start."""
    from sim.execute.phases.brick import next_step

    dt = 1e-3
    lines = [(0.0, 0.0437, None, None, None, 1.0, "place_retract"), (0.2, 0.3, None, None, None, 1.0, "pick_approach"),
             (0.3, 0.3051, None, None, None, 1.0, "placement")]
    tick, on = 0, []
    while tick < 400:
        n, line = next_step(tick * dt, 0.35, lines, 10, dt)
        assert n >= 1
        tick += n
        if line is not None:
            assert line[0] < tick * dt <= line[1] + 1e-9, (line, tick)
            on.append((line[6], tick))
    ret = [t for name, t in on if name == "place_retract"]
    assert ret == [10, 20, 30, 40, 43]  # up to its last tick, not 7 ticks into the blend
    assert [t for name, t in on if name == "pick_approach"][:2] == [210, 220]  # from its first tick
    assert [t for name, t in on if name == "placement"] == [305]
    assert tick == 350 or next_step(0.349, 0.35, lines, 10, dt)[0] == 1  # stops at the event


def test_a_coarse_path_sampling_finds_no_more_error_than_every_tick(garden_program):
    """Chained cycles: the previous brick's place retract ends at speed at its band's top and
    runs on into the return. Sampled every 37 ticks, the worst path error of each brick is no
    more than sampled on every tick (a subset of the same window); before, the sample after the
    line's end measured the blend against the line (3.3 mm here, 1.7 mm on the room's top
    courses at 10 ticks)."""
    robot = load_robot()
    docs = [run_simulation(garden_program, robot, SimOptions(max_bricks=3, seed=1,
                                                             path_sample_ticks=k)).document for k in (1, 37)]
    fine, coarse = ({b["id"]: b["path_error_mm"] for b in d["bricks"]} for d in docs)
    assert len(fine) == 3 and fine.keys() == coarse.keys()
    for bid in fine:
        assert 0 < coarse[bid] <= fine[bid] + 0.01, (bid, coarse[bid], fine[bid])
    assert 0 < docs[1]["path_error_mm"]["max"] < TOL_PATH_MM


def test_dynamic_part_removes_each_lines_static_offset():
    from sim.execute.phases.brick import dynamic_part

    t = np.linspace(0.0, 1.0, 101)
    ring = 2e-5 * np.sin(2 * np.pi * 7 * t)            # 20 um of vibration
    line1 = np.stack([1.5e-4 + ring, np.full_like(t, -1e-4), np.zeros_like(t)], axis=1)  # on a 0.18 mm offset
    line2 = np.stack([np.zeros_like(t), 5e-5 + 0.5 * ring, np.zeros_like(t)], axis=1)
    d = dynamic_part({0.0: [tuple(r) for r in line1], 2.0: [tuple(r) for r in line2]})
    assert d == pytest.approx(2e-5, rel=0.05)
    assert np.linalg.norm(line1, axis=1).max() > 9 * d       # the static offset dominates the path error
    assert dynamic_part({}) == 0.0 and dynamic_part({0.0: [(1e-4, 0.0, 0.0)]}) == 0.0


def test_stops_are_corrected_to_the_stop_tolerance(turned_u_for_robot):
    """The turned U (tests/plans.py: three low walls off the site's axes, 4 stops, 3 drives
    that each turn; the session's plan, tests/conftest.py): the wheels slip and drift on every route, so the vehicle parks off its
    station; it localises, drives corrections until it is within the platform's stop tolerance,
    and every brick stays within reach (the site planner kept that much in hand). (Before: the
    room's 8 stops, planned for it alone in this module: the same check on 7 drives for ~2x the CPU.)"""
    robot = load_robot()
    doc = run_simulation(turned_u_for_robot.program, robot,
                         SimOptions(drive="keb", bricks_per_station=1, home=False, encoder_offsets=False,
                                    range_noise=0.001, slip=0.02, seed=4)).document
    assert doc["faults"] == []
    assert doc["bricks_placed"] == doc["bricks_planned"] == len(doc["stations"]) >= 4
    tol = robot.platform.stop_tolerance * 1e3
    assert all(s["offset_mm"] <= tol for s in doc["stations"])
    assert sum(s["corrections"] for s in doc["stations"]) >= len(doc["stations"]) - 1  # each drive needed one


def test_a_stop_that_cannot_be_reached_is_a_fault_not_a_crash(data_dir, setup):
    """A tolerance tighter than localisation can resolve: the corrections give up, the station
    is reported, nothing raises, the record of the run is kept."""
    from dataclasses import replace

    catalog, robot = setup[1:]
    # a short wall (tests/plans.py, one stop): simulate_plan plans it for the tight robot in
    # under a second, where the garden was planned again (its program is for the default robot)
    plan = parse_plan(short_wall("short wall", 665))
    tight = replace(robot, platform=replace(robot.platform, stop_tolerance=1e-6, stop_yaw_tolerance=1e-7))
    doc = simulate_plan(plan, catalog, tight, SimOptions(drive="keb", max_bricks=1, home=False,
                                                         encoder_offsets=False, range_noise=0.001))
    pos = [f for f in doc["faults"] if f["kind"] == "positioning"]
    assert pos and pos[0]["station"] == "S1" and "corrections" in pos[0]["message"]
    assert doc["bricks_placed"] == 0 and doc["bricks"][0]["placed"] is False
