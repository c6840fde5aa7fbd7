"""The embedded motion-control core (no simulator imports): see :mod:`motion.control.api`.

``MotionController`` runs the servo loop of the axis groups (arm 5, vehicle 3, leveling 4)
against a :class:`~motion.control.plant.Plant` (the MuJoCo model in ``sim/``, real hardware,
or :class:`~motion.control.plant.SimplePlant` in tests). A chain of moves joined without
stopping (the brick cycle) goes in as a contour-buffer program of segments
(:mod:`motion.control.program`: ``Contour``, ``Blend``, ``PTP``, ``Gear``, ``Dwell``).
"""
from motion.control.api import GroupStatus, MotionController, MoveRequest, WaitResult
from motion.control.config import AxisSpec, ControlSpec, GroupSpec, control_spec_from_robot, group_spec
from motion.control.errors import ControlConfigError, ControlError, SoftLimitError, StateError, TrajectoryError
from motion.control.monitor import Fault
from motion.control.plant import Plant, SimplePlant
from motion.control.program import PTP, Blend, Contour, Dwell, Gear, Span

__all__ = ["MotionController", "MoveRequest", "WaitResult", "GroupStatus", "AxisSpec", "ControlSpec",
           "GroupSpec", "control_spec_from_robot", "group_spec", "ControlError", "ControlConfigError",
           "SoftLimitError", "StateError", "TrajectoryError", "Fault", "Plant", "SimplePlant",
           "Contour", "Blend", "PTP", "Gear", "Dwell", "Span"]
