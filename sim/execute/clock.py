"""Running the control core: servo ticks, the 25 Hz trace sampled on the way, and waits that
end in a typed :class:`Wait` result."""
from __future__ import annotations

import enum

from motion.stop_time import WAIT_CHUNK
from sim.execute.rig import Rig

TRACE_RATE = 25.0  # [Hz] of simulated time


class Wait(enum.Enum):
    """How a wait for an axis group ended."""

    DONE = "done"
    TIMEOUT = "timeout"
    ESTOP = "estop"
    FAULT = "fault"


class Trace:
    """The 25 Hz trace of the run: platform pose, joints, levelling strokes, the brick in hand
    and the tool point (site frame [m, rad])."""

    COLUMNS = ["t", "x", "y", "yaw", "theta1", "d2", "d3", "theta4", "theta5",
               "lev_fl", "lev_fr", "lev_rl", "lev_rr", "brick_in_hand", "tool_x", "tool_y", "tool_z"]

    def __init__(self, period: float) -> None:
        self.every = max(1, int(round(1.0 / (TRACE_RATE * period))))
        self.frames: list[list] = []
        self.placed: list[dict] = []
        self.hand: str | None = None

    def sample(self, plant) -> None:
        d = plant.d
        sim = plant.sim
        base = d.qpos[sim.base_qpos]
        q = plant.true_positions()
        tool = d.site_xpos[sim.site_tool]  # the gripper's tool point in the site frame [m]
        self.frames.append([round(plant.time, 3), round(float(base[0]), 4), round(float(base[1]), 4),
                            round(float(base[2]), 5)] + [round(float(v), 5) for v in q[:5]] +
                           [round(float(v), 5) for v in q[8:12]] + [self.hand] +
                           [round(float(v), 4) for v in tool])


class Clock:
    """Ticks of ``rig``'s control core, sampling ``trace`` (None: no trace)."""

    def __init__(self, rig: Rig, trace: Trace | None) -> None:
        self.rig = rig
        self.trace = trace
        self.period = rig.spec.period

    def ticks(self, n: int) -> None:
        """Run n servo ticks."""
        mc, tr = self.rig.mc, self.trace
        if tr is None:
            mc.run_ticks(n)
            return
        every = tr.every
        plant = self.rig.plant
        while n > 0:  # in runs that end on the trace's sampling ticks
            m = min(n, every - plant.tick % every)
            mc.run_ticks(m)
            n -= m
            if plant.tick % every == 0:
                tr.sample(plant)

    def run_for(self, seconds: float) -> None:
        self.ticks(int(round(seconds / self.period)))

    def wait(self, group: str, timeout: float) -> Wait:
        """Run until the group is at rest or ``timeout`` [s] has passed."""
        mc = self.rig.mc
        g = mc.group(group)
        limit = int(round(timeout / self.period))
        chunk = max(1, int(round(WAIT_CHUNK / self.period)))  # ticks run between checks (the schedule's model)
        k = 0
        while g.busy and k < limit:
            n = min(chunk, limit - k)
            self.ticks(n)
            k += n
        if g.busy:
            return Wait.TIMEOUT
        if mc.estop_latched:
            return Wait.ESTOP
        if g.state == "stopped_fault":
            return Wait.FAULT
        return Wait.DONE
