"""The site schedule's stop times (motion.stop_time: the drive and the set-up from the robot
description) against the simulation's stops: the garden's two stops, the second reached by a
route with a half turn on the spot and a fine-positioning correction."""
from __future__ import annotations

import pytest

from motion.robot import load_robot
from motion.stop_time import setup_time, stop_times
from sim.run import SimOptions, run_simulation

# the model takes the floor's tilt and the correction's size and directions by their expectation
# (motion.stop_time); on the garden it is within 0.4 s of the simulated stops (4.88 / 33.3 s)
TOL = 0.05


def _simulated_stops(doc) -> dict[str, float]:
    """Per station [s]: from the end of the stop before's last cycle (its release and lone
    retract; the run's start for the first) to the start of the stop's first cycle: the drive
    and the set-up. One brick a stop (``bricks_per_station=1``): each is its stop's last, its
    retract run on its own after the release, its ``time_s`` the release's start."""
    out, end = {}, 0.0
    for b in doc["bricks"]:
        ph = {k: v["duration_s"] for k, v in b["phases"].items()}
        tail = ph["release"] + ph["place_retract"]
        start = b["time_s"] - (b["cycle_time_s"] - tail)
        out[b["station"]] = start - end
        end = b["time_s"] + tail
    return out


@pytest.fixture(scope="module")
def run(garden_for_robot):
    robot = load_robot()
    doc = run_simulation(garden_for_robot.program, robot,
                         SimOptions(bricks_per_station=1, home=False, encoder_offsets=False)).document
    assert all(b["placed"] for b in doc["bricks"])
    return robot, garden_for_robot, doc


def test_the_schedules_stop_times_are_the_simulated_stops(run):
    robot, out, doc = run
    sim = _simulated_stops(doc)
    sched = out.site.schedule["stop_s"]
    assert set(sched) == set(sim) and len(sim) >= 2
    for sid, t in sim.items():
        assert sched[sid] == pytest.approx(t, rel=TOL, abs=0.3), (sid, sched, sim)
    # the second stop is driven to (a half turn on the spot): it costs far more than its set-up
    first, second = out.site.stations[0].id, out.site.stations[1].id
    assert sim[second] > 3 * sim[first]
    stations = {s["id"]: s for s in doc["stations"]}
    assert stations[second]["corrections"] >= 1 and stations[first]["corrections"] == 0


def test_a_stop_not_driven_to_costs_its_set_up_alone(run):
    robot, out, _ = run
    st = stop_times(robot, out.site.stations[:1], [], 20)[0]
    assert st.drive == 0.0
    assert st.setup == pytest.approx(setup_time(robot, 20))
    # each correction adds its moves, a settle and a localisation
    assert setup_time(robot, 20, 1) > setup_time(robot, 20) + 19 / robot.sensors.laser.scan_rate


def test_a_short_straight_drive_takes_no_correction_a_half_turn_one(run):
    """The wheels' slip (1 %) leaves 5 mm after the garden's 0.5 m drive between two stops of one
    heading (simulated 11.7 s, no correction: session 16's forced 3-stop split) and 31 mrad after a
    half turn, beyond the 4 mrad yaw tolerance (the second stop above, one correction)."""
    from motion.stop_time import _direct, _Vehicle

    robot = run[0]
    straight, turn = _Vehicle(robot.platform), _Vehicle(robot.platform)
    _direct(straight, (2.752, 1.001, 0.0), (3.26, 1.001, 0.0))
    _direct(turn, (2.0, 1.0, 0.0), (2.0, 1.0, 3.14159))
    assert straight.corrections() == 0 and turn.corrections() == 1
    assert straight.t + setup_time(robot, 20) == pytest.approx(11.72, rel=TOL)
