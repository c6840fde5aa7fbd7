"""The compiled servo tick: runs blocks of plain ticks of a :class:`MotionController` in C.

A *plain* tick is one where the controller only does arithmetic: every busy group follows a
buffered reference with rows left (a move, a trajectory, a contour, a gear move) or drives a
homing search at its speed, no limit switch is pressed that is not expected (by a search) or
latched (already handled; the kernel also does the monitor's release of latched switches), no
drive is cut, and the following error stays within its limits.
Those are nearly all ticks of a job, and for them :mod:`motion.control._servo` (C, built with
the package) does exactly what :meth:`MotionController.tick` does, in the same order, then calls
the plant's *native step*. Every other tick - a following-error trip, a limit switch, the
settling at the end of a move, the switch events of homing, jogs, stops - runs in Python as before: the kernel stops
before such a tick (and undoes one whose following error tripped), so the Python tick handles
the event with the state it expects (a homing search's trip, an axis past its search travel,
the end of a search). The servo still runs every period (1 kHz): the block only moves the loop
over ticks from Python into C.

The plant side is optional (see :mod:`motion.control.plant`): a plant offering
``native_step(u)`` -> ``(function address, context address)`` of a C function
``int step(void *ctx)`` that does one servo period with the command buffer ``u``,
``native_budget()`` -> how many native steps it can do from now (after syncing its state into
the context), and ``native_done(n)`` (n native steps ran: sync back). :class:`sim.plant.MujocoPlant`
offers it; other plants run the Python tick.

``WALLBUILDER_NATIVE_TICK=0`` in the environment turns the compiled path off (the Python tick
runs every period), e.g. to compare the two; :func:`available` tells whether it was built.
"""
from __future__ import annotations

import enum
import os

import numpy as np

from motion.control.state import PlantIO, ServoState

try:
    from motion.control import _servo
except ImportError:  # not built (no compiler at install): the Python tick runs every period
    _servo = None

MAX_GROUPS = 8


class StopCode(enum.IntEnum):
    """Why ``_servo.run`` ended a block (the kernel's ``stop``, see ``run`` in _servo.c)."""

    DONE = 0  # the n ticks ran
    SWITCH = 1  # a switch needs Python (a hard limit, or the one a homing search looks for)
    BUFFER_END = 2  # a buffered reference ended: the settling runs in Python
    FOLLOWING_ERROR = 3  # a following-error trip (that tick was undone)
    PLANT_REFUSED = 4  # the plant's native step refused a tick
    TRACE_FULL = 5  # this tick filled the trace (a thinning trace: halve it and carry on)
    HOMING_DECISION = 6  # a homing search needs Python (past its travel, or over and at rest)


class Rec(enum.IntEnum):
    """Fields of a group's int64 record in the kernel's group table (``REC`` in _servo.c)."""

    KIND = 0  # 0: buffered reference, 1: homing search velocity reference
    BUF = 1  # kind 0: address of the (K, 3, n) buffer | kind 1: address of q
    K_END = 2  # kind 0: K rows | kind 1: address of v
    K = 3  # kind 0: the next row (in/out) | kind 1: address of v_target
    COL0 = 4  # the group's first column
    N = 5  # the group's axes
    ACC = 6  # kind 1: address of acc
    ORIGIN = 7  # kind 1: address of the search origin
    MAX_TRAVEL = 8  # kind 1: address of the search travel
    SEARCHING = 9  # kind 1: address of the searching mask (bool)
    SWITCH = 10  # kind 1: address of each axis' searched switch (flat index into (N, 2))


REC_FIELDS = len(Rec)
KIND_BUFFERED, KIND_SEARCH = 0, 1


def available() -> bool:
    """True when the compiled kernel is built and not switched off by the environment."""
    return _servo is not None and os.environ.get("WALLBUILDER_NATIVE_TICK", "1") != "0"


def _addr(a: np.ndarray) -> int:
    if not (isinstance(a, np.ndarray) and a.flags.c_contiguous):
        raise TypeError("native servo: buffers must be C-contiguous numpy arrays")
    return int(a.ctypes.data)


class NativeServo:
    """The kernel bound to one controller and its plant (made by the controller)."""

    def __init__(self, state: ServoState, groups: dict, io: PlantIO, plant, thin_trace) -> None:
        """For the controller's servo ``state``, its axis ``groups`` (name -> AxisGroup), the
        plant bound for the tick (``io``) and ``plant`` (its native step); ``thin_trace()``
        halves the controller's trace when a block fills it."""
        self.state = state
        self.groups = groups
        self.io = io
        self.plant = plant
        self.thin_trace = thin_trace
        addresses = plant.native_step(state.servo.u)
        if addresses is None:
            raise LookupError("the plant offers no native step (not built)")
        self._fn, self._pctx = (int(a) for a in addresses)
        self._groups = np.zeros((MAX_GROUPS, REC_FIELDS), dtype=np.int64)   # the kernel's group records
        self._gaddr = _addr(self._groups)
        self._gen = -1              # servo state generation the eligibility was computed for
        self._plan: list | None = None
        self.native_ticks = 0       # ticks run in C (for the benchmark and tests)
        self.bind()

    def bind(self) -> None:
        """(Re)bind the controller's buffers (again after ``enable_trace``)."""
        st = self.state
        sv, mon = st.servo, st.monitor
        self._enc = self.io.read_enc()
        self._sw = self.io.read_sw()
        if self._sw.dtype != bool or self._enc.dtype != np.float64:
            raise TypeError("native servo: plant buffers must be float64 encoders and bool switches")
        tr = st.trace
        trace = (None,) * 7 if tr is None else tuple(_addr(a) for a in tr.arrays)
        self._keep = (self._enc, self._sw, tr)
        self._ctx = _servo.bind(
            st.N, _addr(sv.X), _addr(sv.G), _addr(st.pos), _addr(st.pos_prev), _addr(st.offset), _addr(self._enc),
            _addr(self._sw), _addr(sv._i_lo), _addr(sv._i_hi), _addr(sv._u_lo), _addr(sv.u_max), _addr(sv.u),
            _addr(mon.abs_e), _addr(mon.max_abs_e), _addr(mon.fe_eff), _addr(mon.within), self._fn, self._pctx,
            float(st.period), 1 if tr is None else tr.decimate, 0 if tr is None else tr.cap,
            1 if tr is not None and tr.thin else 0, *trace)
        if mon.sw_release.dtype != np.int64 or mon.sw_latched.dtype != bool or mon.sw_homing.dtype != bool:
            raise TypeError("native servo: the monitor's switch arrays have unexpected types")
        _servo.bind_switches(self._ctx, _addr(mon.sw_homing), _addr(mon.sw_latched), _addr(mon.sw_release),
                             _addr(mon.latch_pos), _addr(mon.release_distance), int(mon.release_ticks))
        self._gen = -1

    def _eligible(self) -> list | None:
        """Records of the busy groups' reference generators for the kernel - ``(group, ref,
        record)``: a buffered reference with rows left (moving), or a homing search's velocity
        reference - or None when some busy group is doing anything else (stopping, jogging,
        settling at the end of a buffer)."""
        from motion.control.group import HOMING, MOVING, BufferedRef, VelocityRef

        plan = []
        for g in self.groups.values():
            if not g.busy:
                continue
            r = g.ref
            if g.state == MOVING and isinstance(r, BufferedRef) and r.k < r.K:
                plan.append((g, r, [KIND_BUFFERED, int(r.buf.ctypes.data), r.K, r.k, g.sl.start, g.n, 0, 0, 0, 0, 0]))
            elif g.state == HOMING and isinstance(r, VelocityRef) and g._home is not None:
                h = g._home
                arrays = (r.q, r.v, r.v_target, r.acc, r.origin, h["max_travel"], h["mask"], h["flat"])
                if not all(a.flags.c_contiguous for a in arrays) or any(a.shape != (g.n,) for a in arrays):
                    return None
                if (h["max_travel"].dtype != np.float64 or h["mask"].dtype != bool
                        or h["flat"].dtype != np.int64):
                    return None
                plan.append((g, r, [KIND_SEARCH, _addr(r.q), _addr(r.v), _addr(r.v_target), g.sl.start, g.n, _addr(r.acc),
                                    _addr(r.origin), _addr(h["max_travel"]), _addr(h["mask"]), _addr(h["flat"])]))
            else:
                return None
        if len(plan) > MAX_GROUPS:
            return None
        return plan

    def block(self, n: int) -> int:
        """Run up to ``n`` plain ticks in C; returns how many ran (0: run a Python tick now)."""
        st = self.state
        if st.gen != self._gen:
            self._gen = st.gen
            self._plan = self._eligible()
            if self._plan is not None:
                for i, (_, _, rec) in enumerate(self._plan):
                    self._groups[i] = rec
        plan = self._plan
        if plan is None or st.drives_off or st.dead_cols is not None:
            return 0
        budget = self.plant.native_budget()
        if budget <= 0:
            return 0
        n = min(n, budget)
        G = self._groups
        for i, (_, r, rec) in enumerate(plan):
            if rec[Rec.KIND] == KIND_BUFFERED:
                G[i, Rec.K] = r.k
        self.io.write(st.servo.u)
        tr = st.trace
        done, count, stop = _servo.run(self._ctx, self._gaddr, len(plan), n, st.ticks, st.time,
                                       0 if tr is None else tr.count)
        for i, (_, r, rec) in enumerate(plan):
            if rec[Rec.KIND] == KIND_BUFFERED:
                r.k = int(G[i, Rec.K])
        mon = st.monitor
        if mon.any_latched:          # the kernel may have released latched switches
            mon.any_latched = bool(np.count_nonzero(mon.sw_latched))
        if tr is not None:
            tr.count = count
        stop = StopCode(stop)
        if stop is StopCode.PLANT_REFUSED:
            raise RuntimeError("native plant step refused a tick inside its budget")
        if done:
            self.plant.native_done(done)
            st.ticks += done
            self.native_ticks += done
        if stop is StopCode.TRACE_FULL and tr is not None and tr.thin:   # the trace filled on the block's last tick
            self.thin_trace()
        if stop in (StopCode.BUFFER_END, StopCode.HOMING_DECISION):  # settling / a homing decision:
            self._plan = None   # Python until the next state change (a SWITCH is retried: homing presses them)
        return done
