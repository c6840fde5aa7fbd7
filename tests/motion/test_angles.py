"""wrap_angle: into [-pi, pi), the same angle, scalars and arrays alike."""
from __future__ import annotations

import math

import numpy as np
from hypothesis import given
from hypothesis import strategies as st

from motion.angles import wrap_angle

TOL_ANGLE = 1e-9  # [rad]


@given(st.floats(-1e4, 1e4, allow_nan=False))
def test_wraps_into_the_half_open_interval_and_keeps_the_angle(a):
    w = wrap_angle(a)
    assert isinstance(w, float)
    assert -math.pi <= w < math.pi
    assert abs(math.sin(w) - math.sin(a)) < TOL_ANGLE and abs(math.cos(w) - math.cos(a)) < TOL_ANGLE


def test_arrays_wrap_elementwise_like_scalars():
    a = np.linspace(-20.0, 20.0, 101)
    w = wrap_angle(a)
    assert isinstance(w, np.ndarray) and w.shape == a.shape
    assert np.allclose(w, [wrap_angle(float(x)) for x in a], atol=TOL_ANGLE)
