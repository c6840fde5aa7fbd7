"""Injected faults (issue 5 section 5) as events of the run: a reflector lost from the start or
before a station, an axis jam and an emergency stop at a given time into a brick's cycle. None
raises out of the run; each is in the document's ``faults``."""
from __future__ import annotations

import numpy as np

from motion.errors import WallbuilderError
from sim.execute.clock import Wait
from sim.execute.options import FaultSpec

ESTOP_SETTLE_TIMEOUT = 10.0  # [s] for the arm to stop after the emergency stop
HOME_TIMEOUT = 60.0  # [s] back to the home pose after the reset


class FaultPlan:
    """The faults of the options, looked up by when they happen."""

    def __init__(self, faults: tuple[FaultSpec, ...]) -> None:
        self.faults = faults

    def _at_brick(self, kind: str, n: int) -> FaultSpec | None:
        return next((f for f in self.faults if f.kind == kind and f.brick == n), None)

    def cycle_events(self, n: int) -> list[tuple[float, str, FaultSpec]]:
        """(time into the cycle [s], "jam" | "estop", spec) of brick number ``n`` of the run."""
        return [(f.at, kind, f) for kind in ("jam", "estop") if (f := self._at_brick(kind, n)) is not None]

    def at_start(self, ex) -> None:
        for f in self.faults:
            if f.kind == "lost_reflector" and f.station is None:
                ex.rig.plant.lose_reflector(f.reflector)
                ex.fault("lost_reflector", f"reflector {f.reflector} lost from the start", None)

    def before_station(self, ex, sid: str) -> None:
        for f in self.faults:
            if f.kind == "lost_reflector" and f.station == sid:
                ex.rig.plant.lose_reflector(f.reflector)
                ex.fault("lost_reflector", f"reflector {f.reflector} lost before station {sid}", sid)


def emergency_stop(ex, f: FaultSpec, bid: str, sid: str) -> None:
    """The emergency stop at brick ``bid``: latch, check that nothing moves and no move is
    accepted for ``f.hold`` [s], record it, reset and take the arm home."""
    mc, plant, clock = ex.rig.mc, ex.rig.plant, ex.clock
    arm = ex.robot.arm
    mc.estop()
    clock.wait("arm", ESTOP_SETTLE_TIMEOUT)
    q_stop = plant.true_positions()[:5].copy()
    r_stop = mc.reference("arm").copy()
    try:  # no motion until reset: a new move is refused while latched
        mc.load_move("arm", arm.home)
        refused = False
    except WallbuilderError:
        refused = True
    clock.ticks(int(round(f.hold / clock.period)))
    moved = float(np.abs(plant.true_positions()[:5] - q_stop).max())
    ref_moved = float(np.abs(mc.reference("arm") - r_stop).max())
    ex.fault("estop", f"emergency stop at brick {bid}, {f.at:.2f} s into its cycle; "
             f"latched: reference moved {ref_moved:.1e}, axes settled by {moved:.1e} (rad | m) "
             f"in {f.hold:.1f} s, new moves refused: {refused}", sid,
             brick=bid, moved_while_latched=moved, reference_moved_while_latched=ref_moved,
             motion_refused_while_latched=refused, latched=mc.estop_latched)
    mc.reset()


def go_home(ex) -> Wait:
    mc = ex.rig.mc
    mc.load_move("arm", ex.robot.arm.home)
    mc.start("arm")
    return ex.clock.wait("arm", HOME_TIMEOUT)
