"""Executing a program: the run over one rig, station by station, task by task.

:class:`Execution` holds what the run knows as it goes (the rig, the clock, the report, the
controller's belief of the platform pose, the brick count, whether it stopped); the phases
(:mod:`sim.execute.phases`) act on it.
"""
from __future__ import annotations

import logging
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from kbts.program import Drive, Level, Localize, MortarPass, Pick, Place, Program, SetLintel
from motion.progress import Cancel, Progress, check_cancel, report
from sim.execute.clock import Clock
from sim.execute.faults import FaultPlan
from sim.execute.options import SimOptions
from sim.execute.phases.brick import PendingRetract, finish_retract, lay_brick
from sim.execute.phases.drive import drive
from sim.execute.phases.home import home
from sim.execute.phases.station import set_up
from sim.execute.report import Report
from sim.execute.rig import Rig

log = logging.getLogger(__name__)

FLOOR_SEED_OFFSET = 7919  # the floor tilts' random stream, apart from the plant's


@dataclass(eq=False)
class Execution:
    """One run of ``program`` on ``rig``."""

    program: Program
    robot: Any
    opt: SimOptions
    rig: Rig
    clock: Clock
    report: Report
    faults: FaultPlan
    progress: Progress | None = None
    cancel: Cancel | None = None
    frame_hook: Any = None
    belief: np.ndarray = field(default=None)  # (x, y, yaw) the controller's idea of the platform pose
    brick_counter: int = 0
    stopped: bool = False
    retract_from: PendingRetract | None = None  # the brick released whose place retract is still to run
    # the masonry so far, what the free motions keep above: the Place tasks of the bricks placed
    # and the SetLintel tasks of the lintels set (each with its centre ``pose`` and full ``size``)
    laid: list = field(default_factory=list)

    def __post_init__(self) -> None:
        self.rng = np.random.default_rng(self.opt.seed + FLOOR_SEED_OFFSET)
        if self.belief is None:
            self.belief = np.array(self.rig.start, dtype=float)

    def fault(self, kind: str, message: str, station: str | None, control: bool = False, **extra) -> dict:
        """Record a fault; ``control``: with the control core's own fault list."""
        if control:
            extra["control"] = [x.to_dict() for x in self.rig.mc.faults]
        return self.report.fault(kind, message, station, self.rig.plant.time, **extra)

    def hand(self, brick: str | None) -> None:
        """The brick in the gripper (for the trace)."""
        if self.clock.trace is not None:
            self.clock.trace.hand = brick

    # ------------------------------------------------------------ the program
    def run(self) -> None:
        self.faults.at_start(self)
        if self.opt.home and not home(self):
            self.stopped = True
        prev = None
        total = len(self.program.bricks)
        done = 0
        for sid in self.program.stations:
            if self.stopped:
                break
            check_cancel(self.cancel, "simulate")
            tasks = list(self.program.of_station(sid))
            stop = next(t for t in tasks if isinstance(t, Localize))
            if not drive(self, next((t for t in tasks if isinstance(t, Drive)), None), stop, prev):
                self.stopped = True
                break
            prev = sid
            self.rig.use_pallets(sid)
            T_base = set_up(self, stop, next((t for t in tasks if isinstance(t, Level)), None),
                            next((t for t in tasks if isinstance(t, Pick)), None))
            if T_base is None:
                for t in tasks:
                    if isinstance(t, Place):
                        self.report.brick(t.brick, sid, "station refused (localisation or levelling)")
                continue
            pick = mortar = None
            for t in tasks:
                if isinstance(t, Pick):
                    pick = t
                elif isinstance(t, MortarPass):
                    mortar = t
                elif isinstance(t, Place):
                    if self.stopped:
                        self.report.brick(t.brick, sid, "not reached: the run stopped")
                        continue
                    check_cancel(self.cancel, "simulate")
                    rec = lay_brick(self, pick, mortar, t, T_base)
                    if rec.path_error is not None:
                        self._frame(t.brick)
                    done += 1
                    report(self.progress, "simulate: bricks", done, total)
                elif isinstance(t, SetLintel):
                    finish_retract(self)  # the gripper out of the course before the crew sets it
                    self._set_lintel(t)
            finish_retract(self)  # before the vehicle moves
            self.rig.sim.flush()
        seen = {r.id for r in self.report.bricks}
        for bid in self.program.bricks:
            if bid not in seen:
                self.report.brick(bid, None, "not reached: the run stopped")

    def _set_lintel(self, t: SetLintel) -> None:
        """The crew sets the lintel: static geometry, when every brick it rests on was placed."""
        placed = {r.id for r in self.report.bricks if r.placed}
        missing = [s for s in t.supports if s not in placed]
        rec = {"id": t.lintel, "station": t.station, "set": not missing, "time_s": round(self.rig.plant.time, 3)}
        self.report.lintels.append(rec)
        if missing:
            rec["reason"] = f"{len(missing)} of its {len(t.supports)} supports not placed"
            self.report.warnings.append(f"lintel {t.lintel} not set: {rec['reason']}")
            return
        self.rig.sim.place_static(np.asarray(t.pose, dtype=float), np.asarray(t.size, dtype=float))
        self.laid.append(t)  # the free motions keep above it from now on

    def _frame(self, bid: str) -> None:
        every = self.opt.render_every
        if self.frame_hook is None or not every or self.brick_counter % every:
            return
        try:
            self.report.frames.append(self.frame_hook(self.rig.sim, bid))
        except Exception as exc:  # rendering must never break the run
            self.report.warnings.append(f"rendering stopped: {exc}")
            self.frame_hook = None
