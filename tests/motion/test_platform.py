"""Wheel kinematics: wheel commands from segments; platform motion back from encoders."""
from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

from motion.platform import (PlatformError, WheelGeometry, body_motion, rotation, segment_moves,
                             steering_for, translation)
from motion.robot import load_robot

GEOM = WheelGeometry.from_spec(load_robot().platform)
TOL_M = 1e-9  # [m]


@settings(max_examples=80, deadline=None)
@given(dx=st.floats(-5, 5), dy=st.floats(-5, 5))
def test_translation_round_trip(dx, dy):
    m = translation(GEOM, dx, dy)
    assert GEOM.steer_min <= m.steering <= GEOM.steer_max
    assert m.driven[0] == m.driven[1]  # identical signals -> straight drive
    assert body_motion(GEOM, m.steering, m.driven, m.encoder) == pytest.approx([dx, dy, 0.0], abs=TOL_M)


@settings(max_examples=40, deadline=None)
@given(dyaw=st.floats(-3, 3))
def test_rotation_round_trip_uses_opposite_signals(dyaw):
    m = rotation(GEOM, dyaw)
    assert m.driven[0] == pytest.approx(-m.driven[1])
    assert body_motion(GEOM, m.steering, m.driven, m.encoder) == pytest.approx([0, 0, dyaw], abs=TOL_M)


def test_segment_in_site_frame_and_backwards_steering():
    m = segment_moves(GEOM, (1, 1), (1, 3), math.pi / 2)  # body faces +y: drive forward
    assert m.steering == pytest.approx(0.0) and m.driven[0] > 0
    m = segment_moves(GEOM, (1, 1), (1, 3), -math.pi / 2)  # body faces -y: reverse
    assert m.steering == pytest.approx(0.0) and m.driven[0] < 0
    assert m.driven[0] == pytest.approx(-2.0 / GEOM.radius)
    phi, sign = steering_for(GEOM, math.radians(120))
    assert sign == -1 and phi == pytest.approx(math.radians(-60))


def test_encoder_wheel_reveals_slip():
    m = translation(GEOM, 1.0, 0.0)
    # driven wheels slip 5 %: the loose encoder wheel (no drive torque) still measures 1 m
    est = body_motion(GEOM, m.steering, m.driven * 1.05, m.encoder)
    assert est == pytest.approx([1.0, 0.0, 0.0], abs=TOL_M)


def test_bad_wheel_layout():
    g = WheelGeometry(np.array([[0.6, 0.4], [-0.3, -0.4]]), np.array([0.6, -0.4]), 0.1, -1.6, 1.6)
    with pytest.raises(PlatformError):
        rotation(g, 0.3)
