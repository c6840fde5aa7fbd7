"""Each noise source of the plant draws from its own stream of the seed (sim.plant, sim.sensors):
a read more or fewer of one source (a levelling pass, a fine-positioning correction, a homing loop
that reads its switches one tick longer on another CPU) leaves the other sources' draws and every
later stop's draws as they were. Sensors read in place (no stepping, no simulation run)."""
from __future__ import annotations

import numpy as np
import pytest

from motion.control import control_spec_from_robot
from motion.control.plant import SimplePlant
from motion.robot import load_robot
from sim.model import Scene, build_model
from sim.plant import MujocoPlant
from sim.sensors import STREAM_LASER, noise_stream

REFLECTORS = np.array([[-4, -4, 0.5], [7, -4, 0.5], [0, 4.5, 0.5], [6, 5, 0.5]])


@pytest.fixture(scope="module")
def robot():
    return load_robot()


def _plant(robot, seed: int = 11) -> MujocoPlant:
    sim = build_model(robot, Scene(reflectors=REFLECTORS))
    return MujocoPlant(sim, control_spec_from_robot(robot), seed=seed)


def _two_stops(plant: MujocoPlant, extra_at_first: int) -> tuple[np.ndarray, np.ndarray, tuple]:
    """Laser reads at two stops; at the first, ``extra_at_first`` more inclinometer reads before
    the laser and as many more laser reads and drives after it. The first stop's read, the second
    stop's read and its first drive's (slip, drift)."""
    plant.set_floor(0.001, -0.002)
    for _ in range(extra_at_first):
        plant.read_inclinometers()
    first = plant.read_laser().copy()
    for _ in range(extra_at_first):
        plant.read_laser()
        plant.start_driving()
        plant.stop_driving()
    plant.set_floor(-0.001, 0.001)
    plant.read_inclinometers()
    second = plant.read_laser().copy()
    plant.start_driving()
    slip = (plant._slip, plant._drift)
    plant.stop_driving()
    return first, second, slip


def test_the_laser_noise_at_a_stop_does_not_depend_on_other_reads(robot):
    a_first, a_second, a_slip = _two_stops(_plant(robot), 0)
    b_first, b_second, b_slip = _two_stops(_plant(robot), 3)
    assert len(a_first) >= 3 and len(a_second) == len(a_first)
    # the inclinometer reads before it leave the stop's laser noise
    np.testing.assert_allclose(b_first, a_first, rtol=0, atol=1e-12)
    # the extra laser reads and drives at the first stop leave the next stop's draws
    np.testing.assert_allclose(b_second, a_second, rtol=0, atol=1e-12)
    np.testing.assert_allclose(b_slip, a_slip, rtol=0, atol=1e-15)
    # and the noise is there: the two stops (same place, same reflectors) read differently
    assert np.max(np.abs(a_second[:, 0] - a_first[:, 0])) > 1e-5


def test_the_streams_differ_by_seed_and_stop_and_keep_the_noise_magnitude(robot):
    p, q = _plant(robot, seed=11), _plant(robot, seed=12)
    assert not np.allclose(p.encoders.offset, q.encoders.offset)
    sens = robot.sensors.laser
    # the laser's range noise over many stops: the configured standard deviation
    draws = np.concatenate([noise_stream(11, STREAM_LASER, k).normal(0.0, sens.range_noise_std, 4)
                            for k in range(1, 501)])
    assert np.std(draws) == pytest.approx(sens.range_noise_std, rel=0.1)
    assert abs(np.mean(draws)) < 0.2 * sens.range_noise_std
    # and the plant's laser at stop k is that stream
    p.set_floor(0.0, 0.0)
    p.set_floor(0.0, 0.0)
    assert p.stop_index == 2
    want = noise_stream(11, STREAM_LASER, 2).normal(0.0, p.laser.range_noise, 4)
    got = p.laser.rng.normal(0.0, p.laser.range_noise, 4)
    np.testing.assert_allclose(got, want, rtol=0, atol=1e-15)


def test_the_simple_plants_laser_does_not_depend_on_switch_reads():
    def run(read_switches: bool) -> np.ndarray:
        plant = SimplePlant([("arm", 2)], reflectors=REFLECTORS, range_noise=0.002, bearing_noise=0.001,
                            switch_noise=1e-4, switch_lower=-1.0, switch_upper=1.0, seed=4)
        for _ in range(5):
            if read_switches:
                plant.read_all_limit_switches()
            plant.step()
        return plant.read_laser()

    a, b = run(False), run(True)
    np.testing.assert_allclose(b, a, rtol=0, atol=1e-12)
    assert np.max(np.abs(a[:, 0] - np.hypot(REFLECTORS[:, 0], REFLECTORS[:, 1]))) > 1e-5
