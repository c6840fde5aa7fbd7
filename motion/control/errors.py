"""Errors of the motion-control core (below :class:`motion.errors.MotionError`).

Every command the controller refuses raises one of these with a stable ``code``; run-time
faults (following error, limit switch, emergency stop) are not exceptions but
:class:`motion.control.monitor.Fault` records, because the servo loop must keep running.
"""
from __future__ import annotations

from motion.errors import MotionError


class ControlError(MotionError):
    """Root of the control core's errors."""

    code = "control_error"


class ControlConfigError(ControlError):
    """The control section of the robot description (or an override) is invalid; ``path`` names the field."""

    code = "control_config"


class StateError(ControlError):
    """A command is not allowed in the group's current state (e.g. a load while moving, anything
    but reset while the emergency stop is latched)."""

    code = "invalid_state"


class SoftLimitError(ControlError):
    """A requested motion leaves the axis' soft limits; the message names the axis and the value."""

    code = "soft_limit"


class TrajectoryError(ControlError):
    """A trajectory, contour or gear move is malformed (shape, start point, velocity limit...)."""

    code = "bad_trajectory"
