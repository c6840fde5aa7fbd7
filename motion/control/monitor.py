"""Monitoring: following-error limits, soft limits, hard limit switches, emergency stop.

- Following error ``|q_ref - q| > fe_limit`` on any axis: a **category 1 stop** of its group
  (the reference decelerates to rest *along the path* within the group's controlled-stop
  deceleration, see :meth:`motion.control.group.AxisGroup.begin_stop`), then the group holds in
  ``stopped_fault``; the tripped axis' reference is set to where it stands so it does not fight
  (a jammed axis), the others hold the stop point.
- Soft limits: a loaded move whose reference leaves ``[soft_min, soft_max]`` is rejected
  (:class:`~motion.control.errors.SoftLimitError`); velocity-mode references (jog) brake to
  stop at them.
- Hard limit switches active outside homing: a stop at the emergency deceleration, fault
  ``hard_limit``; the switch is then ignored until it is released (so the axis can be moved off).
- Emergency stop: takes priority over everything, latched until :meth:`MotionController.reset`.
  Category 1 (default): every group decelerates along its path at the emergency deceleration
  and holds; category 0: drive commands are zeroed at once.

Every event is a :class:`Fault` record: code, group, axis, time [s], value, limit, message.
The per-tick checks are vectorised over all axes (``|e| > fe_eff`` as one comparison; the
switch word as one ``any``); the Python handling runs only when something tripped.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from motion.control.config import GroupSpec
from motion.control.errors import SoftLimitError

FAULT_CODES = ("following_error", "hard_limit", "soft_limit", "estop", "home_not_found")


@dataclass(frozen=True)
class Fault:
    """One monitoring event. ``value``/``limit`` in the axis' unit [rad | m] (following error,
    position) or None; ``time`` is the plant time [s]."""

    code: str
    group: str
    axis: str | None
    axis_index: int | None
    time: float
    value: float | None
    limit: float | None
    message: str

    def to_dict(self) -> dict:
        return {"code": self.code, "group": self.group, "axis": self.axis, "axis_index": self.axis_index,
                "time": self.time, "value": self.value, "limit": self.limit, "message": self.message}


def check_soft_limits(spec: GroupSpec, q: np.ndarray) -> None:
    """Raise :class:`SoftLimitError` if any sample of ``q`` (K, n) leaves the group's soft limits."""
    lo = spec.column("soft_min")
    hi = spec.column("soft_max")
    qmin = q.min(axis=0)
    qmax = q.max(axis=0)
    tol = 1e-9
    for i, ax in enumerate(spec.axes):
        if qmin[i] < lo[i] - tol:
            raise SoftLimitError(f"reference {qmin[i]:.6g} below soft limit {lo[i]:.6g}",
                                 path=f"{spec.name}.{ax.name}")
        if qmax[i] > hi[i] + tol:
            raise SoftLimitError(f"reference {qmax[i]:.6g} above soft limit {hi[i]:.6g}",
                                 path=f"{spec.name}.{ax.name}")


class Monitor:
    """Per-axis monitoring state over all N axes of the controller."""

    def __init__(self, fe_limit: np.ndarray, release_distance: np.ndarray | None = None) -> None:
        self.fe_limit = np.asarray(fe_limit, dtype=float).copy()
        self.fe_eff = self.fe_limit.copy()       # inf where monitoring is suspended
        N = self.fe_limit.size
        self.abs_e = np.zeros(N)
        # within = |e| <= fe_eff (False for NaN too: a plant that returns NaN trips the monitor)
        self.within = np.ones(N, dtype=bool)
        self.all_within = self.within.tobytes()  # bytes comparison is the cheapest all() (~50 ns)
        self.max_abs_e = np.zeros(N)             # since each group's last start
        self.no_switch = np.zeros((N, 2), dtype=bool).tobytes()
        self.sw_homing = np.zeros((N, 2), dtype=bool)   # switches a breakpoint move is looking for
        self.sw_latched = np.zeros((N, 2), dtype=bool)  # handled; ignored until released
        self.sw_release = np.zeros((N, 2), dtype=np.int64)  # ticks inactive since latched
        self.release_ticks = 20                          # debounce [ticks]
        self.latch_pos = np.zeros((N, 2))
        # [rad | m] how far back inside a latched switch's axis must come before it is re-armed
        self.release_distance = (np.full(N, 1e-3) if release_distance is None
                                 else np.asarray(release_distance, dtype=float).copy())
        self.any_latched = False
        self._wk = None                          # work buffers of new_switches
        self._ign = np.zeros((N, 2), dtype=bool)
        self._act = np.zeros((N, 2), dtype=bool)
        self.estop_latched = False
        self.estop_category = 1
        self.faults: list[Fault] = []            # active (since the last reset)
        self.log: list[Fault] = []               # everything, never cleared

    def record(self, fault: Fault) -> Fault:
        self.faults.append(fault)
        self.log.append(fault)
        return fault

    def following_trips(self) -> np.ndarray:
        """Indices of axes whose |e| exceeds their effective limit (call after the tick's check)."""
        return np.flatnonzero(~(self.abs_e <= self.fe_eff))

    def latch_switch(self, col: int, side: int, pos: float) -> None:
        """Ignore this switch until released: inactive for ``release_ticks`` ticks *and* the axis
        ``release_distance`` [rad | m] back inside from where it was latched (a switch chatters
        within its repeatability band, and a servo holding at the trip point dithers across it)."""
        self.sw_latched[col, side] = True
        self.sw_release[col, side] = 0
        self.latch_pos[col, side] = pos
        self.any_latched = True

    def new_switches(self, sw: np.ndarray, pos: np.ndarray) -> np.ndarray:
        """(k, 2) [axis, side] of active switches not expected by homing and not yet handled;
        releases latched switches (see :meth:`latch_switch`)."""
        if self.any_latched:
            # the same updates as ``rel[latched & ~sw] += 1; rel[sw] = 0``, ``inside = [pos > lo +
            # d, pos < hi - d]``, ``done = (rel >= ticks) & inside`` with preallocated buffers and
            # no boolean indexing: a held switch (homing) runs this every tick (~12 -> ~4 us)
            if self._wk is None:
                N = len(pos)
                self._wk = (np.zeros((N, 2), dtype=bool), np.zeros((N, 2), dtype=bool),
                            np.zeros((N, 2), dtype=bool), np.zeros(N))
            off, inside, done, thr = self._wk
            rel = self.sw_release
            np.greater(self.sw_latched, sw, out=off)           # latched and not pressed
            np.add(rel, off, out=rel)
            np.copyto(rel, 0, where=sw)
            np.add(self.latch_pos[:, 0], self.release_distance, out=thr)
            np.greater(pos, thr, out=inside[:, 0])
            np.subtract(self.latch_pos[:, 1], self.release_distance, out=thr)
            np.less(pos, thr, out=inside[:, 1])
            np.greater_equal(rel, self.release_ticks, out=done)
            np.logical_and(done, inside, out=done)
            if np.count_nonzero(done):
                self.sw_latched[done] = False
                rel[done] = 0
            self.any_latched = bool(np.count_nonzero(self.sw_latched))
        ign = np.bitwise_or(self.sw_homing, self.sw_latched, out=self._ign)
        act = np.greater(sw, ign, out=self._act)            # sw and not ignored
        if act.tobytes() == self.no_switch:
            return ()
        return np.argwhere(act)
