"""How the controller reacts to what its monitor sees: following-error trips (stop the group,
cut an axis without position), limit switches (latched, emergency deceleration), holding tripped
axes, encoder zero shifts from homing. A mixin of :class:`~motion.control.api.MotionController`
(the :class:`~motion.control.state.ServoEvents` callbacks). Units: joint units [rad | m], s."""
from __future__ import annotations

import logging
import math

import numpy as np

from motion.control.group import BUSY_STATES, ESTOP, HOMING, IDLE, MOVING, STOPPED_FAULT, STOPPING, AxisGroup
from motion.control.monitor import Fault
from motion.control.servo import INTEG, E

log = logging.getLogger("motion.control.api")


class FaultReactions:
    """The monitor's reactions (uses the controller's ``monitor``, ``servo``, ``groups``,
    ``state``, ``pos``, ``pos_prev``, ``offset``, ``time``)."""

    def on_fault(self, fault: Fault) -> Fault:
        """(:class:`ServoEvents`) record a fault."""
        log.warning("fault %s: %s", fault.code, fault.message)
        return self.monitor.record(fault)

    def _group_of(self, col: int) -> tuple[AxisGroup, int]:
        for g in self.groups.values():
            if g.sl.start <= col < g.sl.stop:
                return g, col - g.sl.start
        raise IndexError(col)

    def _on_following_error(self) -> None:
        mon = self.monitor
        for col in mon.following_trips():
            g, i = self._group_of(int(col))
            ax = g.spec.axes[i]
            self.on_fault(Fault("following_error", g.name, ax.name, i, self.time, float(self.servo.X[E, col]),
                              float(mon.fe_limit[col]),
                              f"{g.name}.{ax.name}: following error {self.servo.X[E, col]:.6g} exceeds "
                              f"{mon.fe_limit[col]:.6g}"))
            mon.fe_eff[col] = math.inf          # suspended on this axis until reset
            if not np.isfinite(self.pos[col]):   # no position: cut this axis' drive (category 0)
                dead = {int(col)} | (set() if self.state.dead_cols is None else set(self.state.dead_cols.tolist()))
                self.state.dead_cols = np.array(sorted(dead), dtype=int)
                self.servo.X[INTEG, col] = 0.0
            if g.state in (IDLE, MOVING, HOMING):
                g.begin_stop(g.decel, ESTOP if mon.estop_latched else STOPPED_FAULT)
            elif g.state == STOPPING and g._next_state == IDLE:
                g._next_state = STOPPED_FAULT

    def _on_switches(self, sw: np.ndarray) -> None:
        mon = self.monitor
        for col, side in mon.new_switches(sw, self.pos):
            g, i = self._group_of(int(col))
            ax = g.spec.axes[i]
            self.on_fault(Fault("hard_limit", g.name, ax.name, i, self.time, float(self.pos[col]), None,
                              f"{g.name}.{ax.name}: {'lower' if side == 0 else 'upper'} limit switch"))
            mon.latch_switch(int(col), int(side), float(self.pos[col]))
            if g.state in BUSY_STATES or g.state == IDLE:
                g.begin_stop(g.edecel, ESTOP if mon.estop_latched else STOPPED_FAULT)

    def on_hold_tripped(self, g: AxisGroup) -> None:
        """(:class:`ServoEvents`) entering stopped_fault: axes whose monitoring tripped hold where they stand."""
        cols = g.cols[~np.isfinite(self.monitor.fe_eff[g.sl])]
        if cols.size:
            self.servo.reset_axes(cols, self.pos)

    def on_zero_shift(self, g: AxisGroup, i: int, delta: float) -> None:
        """(:class:`ServoEvents`) new encoder zero of axis i: positions and references shift by -delta (bumpless)."""
        col = g.cols[i]
        self.offset[col] += delta
        self.pos[col] -= delta
        self.pos_prev[col] -= delta
        self.servo.shift(col, delta)
