"""Localisation: recovers a known pose from noisy ranges; refuses bad geometry; occlusion."""
from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

from motion.localization import (LocalizationError, Occluder, average_scans, gdop, localize,
                                 simulate_scan, visible_reflectors)
from motion.robot import load_robot

ROBOT = load_robot()
MOUNT = ROBOT.sensors.laser.mount
REFLECTORS = np.array([[-5.0, -5.0, 1.0], [25.0, -4.0, 1.0], [24.0, 22.0, 1.0], [-4.0, 21.0, 1.0]])
TOL_POSITION = 0.005  # [m] with 1 mm range noise (p95 in the benchmark is well below)
TOL_YAW = 0.005  # [rad]
TOL_EXACT = 1e-6  # [m] noise-free


@settings(max_examples=30, deadline=None)
@given(x=st.floats(0, 20), y=st.floats(0, 16), yaw=st.floats(-3.1, 3.1), seed=st.integers(0, 10_000))
def test_recovers_known_pose_from_noisy_ranges(x, y, yaw, seed):
    rng = np.random.default_rng(seed)
    scan = simulate_scan((x, y, yaw), REFLECTORS, MOUNT, range_std=0.001, bearing_std=0.0017, rng=rng)
    est = localize(scan, REFLECTORS, MOUNT, range_std=0.001, bearing_std=0.0017)
    assert np.hypot(est.pose[0] - x, est.pose[1] - y) < TOL_POSITION
    assert abs((est.pose[2] - yaw + math.pi) % (2 * math.pi) - math.pi) < TOL_YAW
    assert est.covariance.shape == (3, 3) and np.all(np.linalg.eigvalsh(est.covariance) > 0)
    assert 0 < est.gdop < 5


def test_noise_free_is_exact_and_covariance_scales():
    pose = (7.0, 3.0, 0.7)
    scan = simulate_scan(pose, REFLECTORS, MOUNT)
    est = localize(scan, REFLECTORS, MOUNT, range_std=0.001)
    assert np.allclose(est.pose, pose, atol=TOL_EXACT)
    est10 = localize(scan, REFLECTORS, MOUNT, range_std=0.01)
    assert est10.std[0] > 5 * est.std[0]


def test_initial_guess_from_odometry_is_used():
    pose = (7.0, 3.0, 2.9)
    scan = simulate_scan(pose, REFLECTORS, MOUNT, range_std=0.001, rng=np.random.default_rng(1))
    est = localize(scan, REFLECTORS, MOUNT, range_std=0.001, initial=(7.2, 2.9, 2.95))
    assert np.hypot(est.pose[0] - 7, est.pose[1] - 3) < TOL_POSITION


def test_two_reflectors_refused():
    scan = simulate_scan((5, 5, 0), REFLECTORS[:2], MOUNT)
    with pytest.raises(LocalizationError) as exc:
        localize(scan, REFLECTORS[:2], MOUNT)
    assert exc.value.code == "too_few_reflectors"


def test_collinear_reflectors_refused():
    line = np.array([[0.0, -5.0], [10.0, -5.0], [20.0, -5.0], [30.0, -5.01]])
    scan = simulate_scan((5, 5, 0), line, MOUNT)
    with pytest.raises(LocalizationError) as exc:
        localize(scan, line, MOUNT)
    assert exc.value.code == "near_collinear"


def test_occluded_reflector_is_left_out_and_three_remain_enough():
    wall = Occluder("W1", np.array([[18, -6], [19, -6], [19, 0], [18, 0]], float), height=2.0)
    low = Occluder("P1", np.array([[18, -6], [19, -6], [19, 0], [18, 0]], float), height=0.5)
    pose = (5.0, 5.0, 0.0)
    vis = visible_reflectors(pose, REFLECTORS, MOUNT, [wall])
    assert vis.tolist() == [True, False, True, True]
    assert visible_reflectors(pose, REFLECTORS, MOUNT, [low]).all()  # below the beam
    scan = simulate_scan(pose, REFLECTORS, MOUNT, occluders=[wall], range_std=0.001,
                         rng=np.random.default_rng(2))
    est = localize(scan, REFLECTORS, MOUNT, range_std=0.001)
    assert est.used == (0, 2, 3)
    assert np.hypot(est.pose[0] - 5, est.pose[1] - 5) < TOL_POSITION
    # two walls: only two left -> error, not a wrong answer
    wall2 = Occluder("W2", np.array([[14, 10], [15, 10], [15, 30], [14, 30]], float), height=2.0)
    scan2 = simulate_scan(pose, REFLECTORS, MOUNT, occluders=[wall, wall2])
    with pytest.raises(LocalizationError):
        localize(scan2, REFLECTORS, MOUNT)


def test_max_range():
    vis = visible_reflectors((0, 0, 0), REFLECTORS, MOUNT, max_range=10.0)
    assert vis.tolist() == [True, False, False, False]


def test_gdop_geometry():
    good = gdop((10, 8), REFLECTORS)
    bad = gdop((10, 8), np.array([[0, 0], [1, 0.1], [2, 0.0]]))
    assert good < 1.5 < bad


def test_averaging_sweeps_reduces_the_error():
    rng = np.random.default_rng(11)
    e1, e4 = [], []
    for _ in range(150):
        pose = (rng.uniform(0, 20), rng.uniform(0, 16), rng.uniform(-3, 3))
        scans = [simulate_scan(pose, REFLECTORS, MOUNT, range_std=0.001, bearing_std=0.0017, rng=rng)
                 for _ in range(4)]
        one = localize(scans[0], REFLECTORS, MOUNT, range_std=0.001)
        avg = localize(average_scans(scans), REFLECTORS, MOUNT, range_std=0.001)
        assert avg.std[0] == pytest.approx(one.std[0] / 2, rel=0.05)
        e1.append(np.hypot(one.pose[0] - pose[0], one.pose[1] - pose[1]))
        e4.append(np.hypot(avg.pose[0] - pose[0], avg.pose[1] - pose[1]))
    assert np.percentile(e4, 95) < 0.7 * np.percentile(e1, 95)
