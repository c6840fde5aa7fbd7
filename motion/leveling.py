"""Levelling the platform from two inclinometers with four actuators (issue 4 §5).

Frames and signs: platform frame x forward, y left, z up. The inclinometers read the slope
of the platform's x axis (``incl_x`` [rad], positive when the front is higher) and of its
y axis (``incl_y`` [rad], positive when the left side is higher). The four vertical
actuators (screw jacks) at ``positions`` (4, 2) [m] in the platform frame carry the deck;
their strokes s_i [m] lie in [stroke_min, stroke_max].

A rigid deck through the four jack heads is the plane z(x, y) = z0 + x tan(incl_x) +
y tan(incl_y). To make it horizontal, each jack changes its stroke by
-(x_i tan(incl_x) + y_i tan(incl_y)); a common offset (equal for all four) keeps the deck
centre at its height when the limits allow, else is shifted just enough to fit. A slope whose
correction needs more stroke spread than stroke_max - stroke_min is an error (``too_steep``).
The inverse (:func:`inclination_from_strokes`) gives the deck's inclinations from the floor
slope and the strokes (a least-squares plane through the four heads).
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Sequence

import numpy as np

from motion.errors import MotionError


class LevelingError(MotionError):
    """The floor slope cannot be corrected within the actuator strokes."""

    code = "too_steep"


@dataclass(frozen=True)
class LevelingGeometry:
    """Actuator positions (4, 2) [m] in the platform frame and stroke limits [m]."""

    positions: np.ndarray
    stroke_min: float
    stroke_max: float
    stroke_nominal: float

    @classmethod
    def from_spec(cls, spec) -> "LevelingGeometry":
        """From :class:`motion.robot.LevelingSpec` (duck-typed)."""
        return cls(np.asarray(spec.positions, float), float(spec.stroke_min),
                   float(spec.stroke_max), float(spec.stroke_nominal))


def level_strokes(geom: LevelingGeometry, incl_x: float, incl_y: float,
                  current: Sequence[float] | None = None) -> np.ndarray:
    """(4,) strokes [m] that make the deck horizontal, from the inclinometer readings [rad]
    taken with the jacks at ``current`` strokes (default: all nominal)."""
    cur = np.full(4, geom.stroke_nominal) if current is None else np.asarray(current, float)
    pos = geom.positions
    delta = -(pos[:, 0] * math.tan(incl_x) + pos[:, 1] * math.tan(incl_y))
    s = cur + delta
    span = geom.stroke_max - geom.stroke_min
    need = float(s.max() - s.min())
    if need > span + 1e-12:
        raise LevelingError(
            f"floor slope (incl_x {math.degrees(incl_x):.2f} deg, incl_y {math.degrees(incl_y):.2f} deg) "
            f"needs {need * 1e3:.1f} mm of stroke spread; the actuators have {span * 1e3:.1f} mm")
    # keep the mean height when possible, else shift into the limits
    shift = 0.0
    if s.min() < geom.stroke_min:
        shift = geom.stroke_min - s.min()
    elif s.max() > geom.stroke_max:
        shift = geom.stroke_max - s.max()
    return np.clip(s + shift, geom.stroke_min, geom.stroke_max)


def inclination_from_strokes(geom: LevelingGeometry, strokes: Sequence[float],
                             floor_x: float = 0.0, floor_y: float = 0.0) -> tuple[float, float]:
    """Deck inclinations (incl_x, incl_y) [rad] on a floor with slopes floor_x, floor_y [rad]
    (along the platform's x and y axes) with the jacks at ``strokes`` (4,) [m]."""
    pos = geom.positions
    z = pos[:, 0] * math.tan(floor_x) + pos[:, 1] * math.tan(floor_y) + np.asarray(strokes, float)
    a = np.c_[np.ones(len(pos)), pos]
    coef = np.linalg.lstsq(a, z, rcond=None)[0]
    return math.atan(coef[1]), math.atan(coef[2])


def max_correctable_slope(geom: LevelingGeometry) -> tuple[float, float]:
    """Largest floor slope [rad] correctable along x alone and along y alone."""
    span = geom.stroke_max - geom.stroke_min
    dx = np.ptp(geom.positions[:, 0])
    dy = np.ptp(geom.positions[:, 1])
    return math.atan(span / dx), math.atan(span / dy)
