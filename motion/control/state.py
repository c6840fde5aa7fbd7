"""The servo state a controller shares with its axis groups and the compiled tick, and the
events a group raises to its controller.

:class:`ServoState` is the one place the per-tick state lives: the servo bank (references,
errors, gains: :class:`motion.control.servo.ServoBank`), the monitor, positions [rad | m]
(``pos``, ``pos_prev``, encoder ``offset``), the limit switches read this tick, the tick count,
the state generation (bumped on every group state change: the compiled tick's eligibility), the
drive cut-off and the trace. The groups (:class:`motion.control.group.AxisGroup`) and the
compiled tick (:class:`motion.control.fast.NativeServo`) are handed this object and the
controller's :class:`ServoEvents` instead of reaching into the controller's private fields.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Callable, NamedTuple, Protocol

import numpy as np

from motion.control.monitor import Fault, Monitor
from motion.control.servo import ServoBank


@dataclass(eq=False)
class ServoState:
    """The controller's servo state (arrays updated in place; the scalars by the tick)."""

    period: float  # [s] servo period
    servo: ServoBank
    monitor: Monitor
    pos: np.ndarray  # (N,) positions [rad | m] (encoder minus offset)
    pos_prev: np.ndarray  # (N,) last tick's
    offset: np.ndarray  # (N,) encoder zero
    sw_now: np.ndarray  # (N, 2) bool: the limit switches read this tick
    clock: Callable[[], float]  # plant time [s]
    ticks: int = 0  # servo ticks run
    gen: int = 0  # bumped on every group state change
    drives_off: bool = False  # the emergency stop cut every drive
    dead_cols: np.ndarray | None = None  # axes with no valid position: no drive command
    trace: Any = None  # the controller's trace (motion.control.trace._Trace) or None

    @property
    def N(self) -> int:
        return len(self.pos)

    @property
    def time(self) -> float:
        """Plant time [s]."""
        return float(self.clock())


class PlantIO(NamedTuple):
    """The plant bound for the tick: all encoders (N,), all switches (N, 2), all commands, one step."""

    read_enc: Callable[[], np.ndarray]
    read_sw: Callable[[], np.ndarray]
    write: Callable[[np.ndarray], None]
    step: Callable[[], None]


class ServoEvents(Protocol):
    """What a group tells its controller."""

    def on_state_change(self) -> None:
        """A group changed state (the busy groups' per-tick steps change)."""

    def on_fault(self, fault: Fault) -> Fault:
        """Record a fault."""

    def on_hold_tripped(self, group) -> None:
        """The group entered stopped_fault: its tripped axes hold where they stand."""

    def on_zero_shift(self, group, i: int, delta: float) -> None:
        """Axis i of the group has a new encoder zero (``delta`` [rad | m])."""
