"""Levelling: strokes from inclinometer angles and back; limits; too steep -> error."""
from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

from motion.leveling import (LevelingError, LevelingGeometry, inclination_from_strokes,
                             level_strokes, max_correctable_slope)
from motion.robot import load_robot

GEOM = LevelingGeometry.from_spec(load_robot().leveling)
LIM_X, LIM_Y = max_correctable_slope(GEOM)
TOL_ANGLE = 1e-9  # [rad]


@settings(max_examples=80, deadline=None)
@given(fx=st.floats(-0.9, 0.9), fy=st.floats(-0.9, 0.9))
def test_round_trip_levels_the_deck(fx, fy):
    # a floor slope at 90 % of the correctable range (combined within the stroke spread)
    ax, ay = fx * LIM_X / 2, fy * LIM_Y / 2
    incl = inclination_from_strokes(GEOM, np.full(4, GEOM.stroke_nominal), ax, ay)
    assert incl == pytest.approx((ax, ay), abs=TOL_ANGLE)
    s = level_strokes(GEOM, *incl)
    assert np.all(s >= GEOM.stroke_min) and np.all(s <= GEOM.stroke_max)
    after = inclination_from_strokes(GEOM, s, ax, ay)
    assert after == pytest.approx((0.0, 0.0), abs=TOL_ANGLE)
    # and back: re-levelling a level deck changes nothing
    assert level_strokes(GEOM, *after, current=s) == pytest.approx(s, abs=1e-12)


def test_small_slope_keeps_mean_height():
    s = level_strokes(GEOM, 0.01, -0.005)
    assert s.mean() == pytest.approx(GEOM.stroke_nominal)
    assert s[0] < GEOM.stroke_nominal  # front left is high on this slope: its jack retracts


def test_shift_into_limits():
    s = level_strokes(GEOM, 0.9 * LIM_X, 0.0, current=np.full(4, GEOM.stroke_nominal))
    assert s.min() >= GEOM.stroke_min - 1e-15 and s.max() <= GEOM.stroke_max + 1e-15
    assert inclination_from_strokes(GEOM, s, 0.9 * LIM_X, 0.0) == pytest.approx((0, 0), abs=TOL_ANGLE)


def test_too_steep_is_an_error():
    with pytest.raises(LevelingError) as exc:
        level_strokes(GEOM, 1.05 * LIM_X, 0.0)
    assert exc.value.code == "too_steep" and "mm" in exc.value.message
    with pytest.raises(LevelingError):
        level_strokes(GEOM, 0.7 * LIM_X, 0.7 * LIM_Y)
    assert math.degrees(LIM_X) > 3  # the robot handles a few degrees of floor slope
