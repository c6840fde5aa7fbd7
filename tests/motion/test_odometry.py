"""Odometry with slip: drifts with distance; exact without slip; localisation corrects it."""
from __future__ import annotations

import math

import numpy as np
import pytest

from motion.localization import localize, simulate_scan
from motion.odometry import SlipModel, drive, integrate, route_moves
from motion.route import plan_route
from motion.site_map import Footprint, SiteMap

TOL_M = 1e-9  # [m]
NO_SLIP = SlipModel(0, 0, 0, 0, 0)


def test_integrate_composes_in_the_body_frame():
    p = integrate((1.0, 2.0, math.pi / 2), (1.0, 0.0, 0.1))
    assert p == pytest.approx([1.0, 3.0, math.pi / 2 + 0.1], abs=TOL_M)


def test_no_slip_is_exact_along_a_route():
    site = SiteMap([], Footprint(1.6, 1.2))
    r = plan_route(site, (0, 0, 0), (6, 4, math.pi / 2))
    true, odo = drive(r.start, route_moves(r.steps, r.start[2]), NO_SLIP)
    assert true == pytest.approx(list(r.goal), abs=TOL_M) and odo == pytest.approx(true, abs=TOL_M)


def test_drift_grows_with_distance_and_localisation_corrects_it():
    rng = np.random.default_rng(5)
    model = SlipModel()
    errs = {}
    for dist in (2.0, 20.0):
        e = []
        for _ in range(200):
            moves = [np.array([dist / 4, 0.0, 0.0])] * 4
            true, odo = drive((0, 0, 0), moves, model, rng)
            e.append(np.hypot(*(true[:2] - odo[:2])))
        errs[dist] = np.median(e)
    assert errs[20.0] > 3 * errs[2.0] > 0
    # at the stop: laser localisation, started from the odometry pose, recovers the truth
    refl = np.array([[-5, -5], [30, -5], [30, 10], [-5, 12]], float)
    mount = (-0.7, 0.0, 1.0)
    true, odo = drive((0, 0, 0), [np.array([5.0, 0, 0])] * 4, model, rng)
    scan = simulate_scan(true, refl, mount, range_std=0.001, rng=rng)
    est = localize(scan, refl, mount, range_std=0.001, initial=odo)
    assert np.hypot(*(est.pose[:2] - true[:2])) < 0.005 < np.hypot(*(odo[:2] - true[:2]))
