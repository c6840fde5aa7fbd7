"""The controller's trace: every ``decimate``-th servo tick (t, q, qd, q_ref, qd_ref, e, u of
all N axes) in preallocated rows, optionally thinned to keep a whole job in bounded memory.
:class:`TraceRecording` is the :class:`~motion.control.api.MotionController` side (enable,
record, read). Units: s, joint units [rad | m] and per second, drive command units."""
from __future__ import annotations

import numpy as np

from motion.control.errors import ControlConfigError, StateError
from motion.control.servo import QREF, VREF, E


class _Trace:
    """Preallocated rows of every ``decimate``-th tick. ``thin``: when full, keep every other row
    after the first ``head`` rows and double ``decimate`` (a whole long job at a coarser, uniform
    rate, in bounded memory, its beginning at the full rate); otherwise recording stops when
    full. ``tick0``: the controller tick of row 0."""

    def __init__(self, N: int, decimate: int, capacity: int, tick0: int = 0, thin: bool = False,
                 head: int = 0) -> None:
        self.decimate = max(1, int(decimate))
        self.cap = int(capacity)
        self.thin = bool(thin) and self.cap >= 2
        self.head = max(0, min(int(head), self.cap // 2))
        self.tick0 = -(-int(tick0) // self.decimate) * self.decimate  # the first multiple of decimate
        self.tail_tick0 = self.tick0 + self.head * self.decimate     # the tick of row ``head``
        self.thinned = False
        self.count = 0
        self.t = np.zeros(self.cap)
        self.q = np.zeros((self.cap, N))
        self.qd = np.zeros((self.cap, N))
        self.q_ref = np.zeros((self.cap, N))
        self.qd_ref = np.zeros((self.cap, N))
        self.e = np.zeros((self.cap, N))
        self.u = np.zeros((self.cap, N))

    @property
    def arrays(self) -> tuple[np.ndarray, ...]:
        return self.t, self.q, self.qd, self.q_ref, self.qd_ref, self.e, self.u

    @property
    def full_rate_rows(self) -> int:
        """Leading rows at the first rate (all of them until the trace was thinned)."""
        return min(self.head, self.count) if self.thinned else self.count

    def halve(self) -> None:
        """Keep the head and, after it, the rows at multiples of 2 decimate (in place); double
        decimate."""
        h = min(self.head, self.count)
        start = (self.tail_tick0 // self.decimate) % 2   # row h at an odd multiple: keep from h + 1
        keep = np.arange(h + start, self.count, 2)
        for a in self.arrays:
            a[h:h + len(keep)] = a[keep]
        self.count = h + len(keep)
        self.tail_tick0 += start * self.decimate
        self.decimate *= 2
        self.thinned = True


class TraceRecording:
    """Recording and reading the trace (a mixin of the controller: uses its ``state``,
    ``servo``, ``pos``, ``pos_prev``, ``period``, ``N``, ``_native``)."""

    def _record(self, tr: _Trace, u: np.ndarray) -> None:
        if self.state.ticks % tr.decimate:
            return
        if tr.count >= tr.cap:
            if not tr.thin:
                return
            self._thin_trace()
            if self.state.ticks % tr.decimate:
                return
        i = tr.count
        X = self.servo.X
        tr.t[i] = self.time
        tr.q[i] = self.pos
        np.subtract(self.pos, self.pos_prev, out=tr.qd[i])
        tr.qd[i] /= self.period
        tr.q_ref[i] = X[QREF]
        tr.qd_ref[i] = X[VREF]
        tr.e[i] = X[E]
        tr.u[i] = u
        tr.count = i + 1

    def enable_trace(self, decimate: int = 1, capacity: int = 200_000, thin: bool = False,
                     head: int = 0) -> None:
        """Record every ``decimate``-th tick (t, q, qd, q_ref, qd_ref, e, u for all N axes) into
        preallocated arrays of ``capacity`` rows; costs ~1 us per recorded tick (a few ns in the
        compiled tick). When the rows are full, recording stops, or with ``thin`` every other
        row after the first ``head`` (at most capacity / 2) is dropped and ``decimate`` doubles,
        as often as needed: a job of any length is recorded whole at a uniform rate in at most
        ``capacity`` rows, its first ``head`` rows at the full rate
        (:attr:`trace_full_rate_rows`)."""
        if int(decimate) < 1 or int(capacity) < 1 or int(head) < 0:
            raise ControlConfigError(f"decimate and capacity must be >= 1 and head >= 0, got {decimate}, "
                                     f"{capacity} and {head}",
                                     path="decimate" if int(decimate) < 1 else "capacity" if int(capacity) < 1
                                     else "head")
        self.state.trace = _Trace(self.N, int(decimate), int(capacity), tick0=self.state.ticks, thin=thin, head=int(head))
        if self._native is not None:
            self._native.bind()

    def _thin_trace(self) -> None:
        self.state.trace.halve()
        if self._native is not None:
            self._native.bind()

    @property
    def trace_full_rate_rows(self) -> int:
        """Leading rows of :meth:`trace` at the first rate (all of them unless it was thinned)."""
        if self.state.trace is None:
            raise StateError("trace not enabled (enable_trace first)", code="no_trace")
        return self.state.trace.full_rate_rows

    @property
    def trace_decimate(self) -> int:
        """Ticks between recorded rows now (doubles each time a thinning trace fills)."""
        if self.state.trace is None:
            raise StateError("trace not enabled (enable_trace first)", code="no_trace")
        return self.state.trace.decimate

    def trace(self, group: str | None = None) -> dict[str, np.ndarray]:
        """The recorded samples: ``t`` (k,) [s] and ``q`` (measured), ``qd`` (measured, encoder
        difference), ``q_ref, qd_ref, e`` (following error), ``u`` (command), each (k, n) for the
        group's columns (all N axes without a group)."""
        tr = self.state.trace
        if tr is None:
            raise StateError("trace not enabled (enable_trace first)", code="no_trace")
        c = slice(None) if group is None else self.group(group).sl
        k = tr.count
        return {"t": tr.t[:k].copy(), "q": tr.q[:k, c].copy(), "qd": tr.qd[:k, c].copy(),
                "q_ref": tr.q_ref[:k, c].copy(),
                "qd_ref": tr.qd_ref[:k, c].copy(), "e": tr.e[:k, c].copy(), "u": tr.u[:k, c].copy()}
