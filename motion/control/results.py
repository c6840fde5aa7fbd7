"""What the motion-control API answers with: a profile request (:class:`MoveRequest`), the
outcome of a wait (:class:`WaitResult`) and a group's snapshot (:class:`GroupStatus`). Arrays in
joint units [rad | m], velocities per second, times [s]."""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Sequence

import numpy as np

from motion.control.monitor import Fault


@dataclass(frozen=True)
class MoveRequest:
    """A profile request for :meth:`MotionController.load_trajectory`: point-to-point to
    ``target`` (n,) [rad | m]; limits default to the axes' (scalars or (n,))."""

    target: Sequence[float]
    profile: str = "scurve"
    v_max: Any = None
    a_max: Any = None
    j_max: Any = None
    duration: float | None = None


@dataclass(frozen=True)
class WaitResult:
    """Outcome of :meth:`MotionController.wait`. ``reason``: done | fault | estop | timeout."""

    ok: bool
    reason: str
    time: float                    # plant time at return [s]
    ticks: int                     # ticks run by this wait
    states: dict[str, str]
    faults: tuple[Fault, ...] = ()


@dataclass(frozen=True)
class GroupStatus:
    """Snapshot of a group. Arrays (n,) in joint units [rad | m], velocities per second."""

    group: str
    state: str
    mode: str | None
    time: float
    axes: tuple[str, ...]
    position: np.ndarray
    velocity: np.ndarray
    reference: np.ndarray
    reference_velocity: np.ndarray
    following_error: np.ndarray
    max_following_error: np.ndarray    # max |e| per axis since the group's last start
    command: np.ndarray
    in_position: bool
    homed: np.ndarray
    progress: float                    # 0..1 of the buffered reference (1 when idle)
    loaded: str | None                 # mode of a loaded, not yet started motion
    faults: tuple[Fault, ...]

    def to_dict(self) -> dict:
        d = {k: (v.tolist() if isinstance(v, np.ndarray) else v) for k, v in self.__dict__.items()}
        d["faults"] = [f.to_dict() for f in self.faults]
        return d
