"""Wheel kinematics of the paper's platform (issue 4 §5; the paper §2).

Four omnidirectional wheels, all turned by one steering motor through a common transmission
(steering angle phi [rad] in the platform frame, the wheels' rolling direction
u = (cos phi, sin phi)); two of them, diagonally opposite, are driven by asynchronous motors;
of the two loose wheels one carries an encoder. Identical drive signals translate the
platform along u; opposite signals turn it (when the wheels are steered perpendicular to the
driven diagonal, the driven wheels roll on a circle about the platform centre).

Rolling model: a wheel at r = (r_x, r_y) [m] in the platform frame rolls at
    s_dot = u . (v + omega x r) = u . v + omega * c(r),   c(r) = u . (-r_y, r_x)
for body velocity v [m/s] (platform frame) and yaw rate omega [rad/s]; its angle changes by
s / wheel_radius. Motion across u is not driven (the loose wheels' rollers allow it) and is
assumed zero (no lateral slip) when reconstructing motion from encoders.

Steering range: when the segment's direction is beyond the steering limits, the wheels are
steered to the opposite direction (phi - pi) and driven backwards.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Sequence

import numpy as np

from motion.angles import wrap_angle
from motion.errors import MotionError


class PlatformError(MotionError):
    code = "platform_error"


@dataclass(frozen=True)
class WheelGeometry:
    """Wheel layout: driven wheel positions (2, 2) [m], encoder wheel position (2,) [m],
    wheel radius [m], steering limits [rad]."""

    driven: np.ndarray
    encoder: np.ndarray
    radius: float
    steer_min: float
    steer_max: float

    @classmethod
    def from_spec(cls, spec) -> "WheelGeometry":
        """From :class:`motion.robot.PlatformSpec` (duck-typed)."""
        driven = np.array([w.position for w in spec.driven_wheels], float)
        return cls(driven, np.asarray(spec.encoder_wheel.position, float), float(spec.wheel_radius),
                   float(spec.steering.min), float(spec.steering.max))


@dataclass(frozen=True)
class WheelMove:
    """One platform move as wheel commands: steering angle [rad] (platform frame) held during
    the move, driven wheel angle increments (2,) [rad], the expected encoder-wheel increment
    [rad], and the body displacement it realises (dx, dy [m] platform frame, dyaw [rad])."""

    steering: float
    driven: np.ndarray
    encoder: float
    body: np.ndarray


def _c(u: np.ndarray, r: np.ndarray) -> np.ndarray:
    return u[0] * -r[..., 1] + u[1] * r[..., 0]


def steering_for(geom: WheelGeometry, direction: float) -> tuple[float, float]:
    """(steering angle [rad], sign) to roll along ``direction`` [rad, platform frame]."""
    phi = wrap_angle(direction)
    if geom.steer_min - 1e-12 <= phi <= geom.steer_max + 1e-12:
        return phi, 1.0
    alt = phi - math.pi if phi > 0 else phi + math.pi
    if geom.steer_min - 1e-12 <= alt <= geom.steer_max + 1e-12:
        return alt, -1.0
    raise PlatformError(f"direction {math.degrees(direction):.1f} deg outside the steering range")


def translation(geom: WheelGeometry, dx: float, dy: float) -> WheelMove:
    """Wheel commands for a straight drive by (dx, dy) [m] in the platform frame."""
    dist = math.hypot(dx, dy)
    phi, sign = steering_for(geom, math.atan2(dy, dx)) if dist > 0 else (0.0, 1.0)
    s = sign * dist
    return WheelMove(phi, np.full(2, s / geom.radius), s / geom.radius, np.array([dx, dy, 0.0]))


def rotation_steering(geom: WheelGeometry) -> tuple[float, float]:
    """Steering angle [rad] (and sign) that puts the driven wheels tangent to their circle."""
    r = geom.driven[0]
    return steering_for(geom, math.atan2(r[1], r[0]) + math.pi / 2)


def rotation(geom: WheelGeometry, dyaw: float) -> WheelMove:
    """Wheel commands for a turn on the spot by ``dyaw`` [rad] (opposite driven signals)."""
    phi, _ = rotation_steering(geom)
    u = np.array([math.cos(phi), math.sin(phi)])
    c = _c(u, geom.driven)
    if abs(c[0] + c[1]) > 1e-9 * max(abs(c[0]), 1.0):
        raise PlatformError("driven wheels are not diagonally opposite about the centre")
    return WheelMove(phi, c * dyaw / geom.radius, float(_c(u, geom.encoder) * dyaw / geom.radius),
                     np.array([0.0, 0.0, dyaw]))


def segment_moves(geom: WheelGeometry, start: Sequence[float], end: Sequence[float],
                  yaw: float) -> WheelMove:
    """Wheel commands for a route segment start -> end (x, y) [m, site frame] driven with the
    body at ``yaw`` [rad]: steer to the heading (in the platform frame), then drive."""
    dxs, dys = end[0] - start[0], end[1] - start[1]
    c, s = math.cos(yaw), math.sin(yaw)
    return translation(geom, c * dxs + s * dys, -s * dxs + c * dys)


def body_motion(geom: WheelGeometry, steering: float, driven: Sequence[float],
                encoder: float) -> np.ndarray:
    """Platform displacement (dx, dy [m] platform frame, dyaw [rad]) from the encoder
    increments [rad] of the two driven wheels and the loose encoder wheel, at a constant
    steering angle [rad], assuming no motion across u.

    The yaw comes from the driven wheels' difference, dyaw = (s_1 - s_2) / (c_1 - c_2); the
    distance along u from the loose encoder wheel, a = s_3 - c_3 dyaw (a loose wheel carries no
    drive torque, so it does not slip: this is why the paper measures it). When the wheels are
    steered along the driven diagonal (c_1 = c_2) the yaw is taken from the encoder wheel
    against the driven mean instead. Exact for a pure translation or turn."""
    u = np.array([math.cos(steering), math.sin(steering)])
    c1, c2 = _c(u, geom.driven)
    c3 = float(_c(u, geom.encoder))
    s1, s2 = geom.radius * np.asarray(driven, float)
    s3 = geom.radius * float(encoder)
    if abs(c1 - c2) > 1e-6:
        dyaw = (s1 - s2) / (c1 - c2)
    else:
        cm = 0.5 * (c1 + c2)
        dyaw = (s3 - 0.5 * (s1 + s2)) / (c3 - cm) if abs(c3 - cm) > 1e-6 else 0.0
    a = s3 - c3 * dyaw
    if abs(dyaw) > 1e-12:
        # constant-curvature arc in the body frame: chord of the translation part
        k = math.sin(dyaw / 2) / (dyaw / 2)
        ang = steering + dyaw / 2
        return np.array([a * k * math.cos(ang), a * k * math.sin(ang), dyaw])
    return np.array([a * u[0], a * u[1], 0.0])
