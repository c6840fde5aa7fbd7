"""Wheel odometry with a slip model (issue 4 §5; the paper §2).

The paper: "due to positioning errors of the robot vehicle (wheel slipping, different friction
coefficients of the four omni directional wheels), an accurate auto locating procedure is
started once the platform stops". Here:

* :func:`integrate` composes a body-frame displacement (dx, dy [m], dyaw [rad]) onto a
  site-frame pose (x, y, yaw) — dead reckoning from :func:`motion.platform.body_motion`.
* :class:`SlipModel` perturbs each commanded move into what really happens: the distance
  rolled differs by a relative error (driven-wheel slip), the direction by a small steering
  error, and the body yaws by a drift proportional to the distance (unequal friction on the
  two driven wheels); turns on the spot over/undershoot by a relative error.
* :func:`drive` runs a sequence of commanded body moves and returns the true pose and what
  odometry believes. The loose encoder wheel does not slip, so odometry sees the true
  distance (to its encoder resolution) but not the direction or yaw errors: the pose drifts,
  and localisation (:mod:`motion.localization`) corrects it at the stop.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Iterable, Sequence

import numpy as np

from motion.angles import wrap_angle


@dataclass(frozen=True)
class SlipModel:
    """Standard deviations: distance (relative [-]), steering direction [rad], yaw drift
    per metre driven [rad/m], turn (relative [-]), encoder-wheel distance (relative [-])."""

    distance_rel: float = 0.01
    direction: float = 0.003
    yaw_per_m: float = 0.002
    turn_rel: float = 0.005
    encoder_rel: float = 0.0005


def integrate(pose: Sequence[float], body: Sequence[float]) -> np.ndarray:
    """Pose (x, y, yaw) [m, m, rad] after a body-frame displacement (dx, dy, dyaw); the
    translation is taken in the frame at the start of the move."""
    x, y, yaw = pose
    c, s = math.cos(yaw), math.sin(yaw)
    return np.array([x + c * body[0] - s * body[1], y + s * body[0] + c * body[1],
                     wrap_angle(yaw + body[2])])


def slip(body: Sequence[float], model: SlipModel, rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
    """(true body move, odometry-measured body move) for a commanded body move."""
    dx, dy, dyaw = map(float, body)
    dist = math.hypot(dx, dy)
    if dist > 0:
        d_true = dist * (1 + rng.normal(0, model.distance_rel))
        ang = math.atan2(dy, dx) + rng.normal(0, model.direction)
        yaw_drift = rng.normal(0, model.yaw_per_m) * dist
        true = np.array([d_true * math.cos(ang), d_true * math.sin(ang), dyaw + yaw_drift])
        d_meas = d_true * (1 + rng.normal(0, model.encoder_rel))
        meas = np.array([d_meas * dx / dist, d_meas * dy / dist, dyaw])
    else:
        true = np.array([0.0, 0.0, dyaw * (1 + rng.normal(0, model.turn_rel))])
        meas = np.array([0.0, 0.0, dyaw])
    return true, meas


def drive(start: Sequence[float], moves: Iterable[Sequence[float]], model: SlipModel,
          rng: np.random.Generator | None = None) -> tuple[np.ndarray, np.ndarray]:
    """Run commanded body moves from ``start``; returns (true pose, odometry pose)."""
    rng = rng or np.random.default_rng()
    true = np.asarray(start, float)
    odo = true.copy()
    for m in moves:
        t, o = slip(m, model, rng)
        true = integrate(true, t)
        odo = integrate(odo, o)
    return true, odo


def route_moves(steps, yaw0: float) -> list[np.ndarray]:
    """Body-frame moves (dx, dy, dyaw) for the steps of a :class:`motion.route.Route`
    (Segments and Rotations), starting at yaw ``yaw0`` [rad]."""
    out = []
    yaw = yaw0
    for st in steps:
        if hasattr(st, "heading"):
            dxs, dys = st.end[0] - st.start[0], st.end[1] - st.start[1]
            c, s = math.cos(yaw), math.sin(yaw)
            out.append(np.array([c * dxs + s * dys, -s * dxs + c * dys, 0.0]))
        else:
            d = wrap_angle(st.yaw_to - st.yaw_from)
            out.append(np.array([0.0, 0.0, d]))
            yaw = st.yaw_to
    return out
