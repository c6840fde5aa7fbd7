"""Angle helpers [rad]."""
from __future__ import annotations

import math

import numpy as np


def wrap_angle(a):
    """``a`` wrapped to [-pi, pi) [rad]: a float for a float, an array for an array."""
    if isinstance(a, np.ndarray):
        return (a + np.pi) % (2 * np.pi) - np.pi
    return (a + math.pi) % (2 * math.pi) - math.pi
