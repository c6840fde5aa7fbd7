"""Vectorised PID + feed-forward servo for all axes of the controller at once.

Per axis (see :mod:`motion.control.config` for the law and units)::

    e  = q_ref - q
    u  = kvff*qd_ref + kaff*qdd_ref + kp*e + ki*dt*sum(e) + (kd/dt)*(e - e_prev)

with the integrator term clamped to +-i_limit (anti-windup: the stored sum is clamped so that
``ki*dt*sum`` never exceeds it) and ``u`` saturated to +-u_max. The derivative acts on the
following error, i.e. on the speed error ``qd_ref - qd`` ("PID on position and speed").

Layout for speed (one tick of 12 axes is ~10 numpy calls, no allocation, no per-axis Python):
the state is one (6, N) array ``X`` with rows E, E_PREV (last tick's error), I (sum of e), Q_REF,
QD_REF, QDD_REF and the gains one (6, N) array ``G`` with rows kp + kd/dt, -kd/dt, ki*dt, 0,
kvff, kaff, so ``u = sum(G * X, 0)`` (the derivative term kd (e - e_prev)/dt is split over the
two error rows: one subtraction less per tick). The reference generators write the three
reference rows of their group's columns directly (``X[3:6, group_slice] = buf[k]``: a sampled
(3, n) row of q, qd, qdd).
"""
from __future__ import annotations

import numpy as np

try:  # the clip ufunc itself: np.clip's Python wrapper costs ~1.5 us per call
    from numpy._core.umath import clip as _clip
except ImportError:  # numpy < 2
    from numpy.core.umath import clip as _clip  # type: ignore[no-redef]

E, EPREV, INTEG, QREF, VREF, AREF = range(6)
_add_reduce = np.add.reduce


class ServoBank:
    """PID + feed-forward over N axes. Arrays are (N,) float; ``period`` [s]."""

    def __init__(self, period: float, kp, ki, kd, kvff, kaff, u_max, i_limit) -> None:
        self.period = float(period)
        N = len(kp)
        self.N = N
        self.X = np.zeros((6, N))
        self.G = np.zeros((6, N))
        self.u = np.zeros(N)
        self._T = np.zeros((6, N))
        self._ones = np.ones(6)
        X = self.X   # row views, made once (a view costs ~0.1 us per tick)
        self._xe, self._xep, self._xi, self._xq = X[E], X[EPREV], X[INTEG], X[QREF]
        self.u_max = np.asarray(u_max, dtype=float).copy()
        self._u_lo = -self.u_max
        self.set_gains(kp, ki, kd, kvff, kaff, i_limit)

    def set_gains(self, kp, ki, kd, kvff, kaff, i_limit, cols: slice | np.ndarray | None = None) -> None:
        """Set gains (for all axes, or the columns ``cols``)."""
        c = slice(None) if cols is None else cols
        dt = self.period
        kp, ki, kd = (np.asarray(v, dtype=float) for v in (kp, ki, kd))
        self.G[E, c] = kp + kd / dt
        self.G[EPREV, c] = -kd / dt
        self.G[INTEG, c] = ki * dt
        self.G[VREF, c] = kvff
        self.G[AREF, c] = kaff
        il = np.broadcast_to(np.asarray(i_limit, dtype=float), np.shape(kp))
        kidt = ki * dt
        with np.errstate(divide="ignore", invalid="ignore"):
            lim = np.where(kidt > 0, il / np.where(kidt > 0, kidt, 1.0), 0.0)
        if not hasattr(self, "_i_hi"):
            self._i_hi = np.zeros(self.N)
            self._i_lo = np.zeros(self.N)
        self._i_hi[c] = lim
        np.negative(self._i_hi, out=self._i_lo)   # in place: the controller's tick holds these arrays

    def update(self, pos: np.ndarray) -> np.ndarray:
        """One servo tick from measured positions ``pos`` (N,); returns the command ``u`` (N,)
        (the same array every call: copy it to keep it)."""
        e = self._xe
        self._xep[...] = e
        np.subtract(self._xq, pos, out=e)
        ii = self._xi
        np.add(ii, e, out=ii)
        _clip(ii, self._i_lo, self._i_hi, out=ii)
        T = self._T
        np.multiply(self.X, self.G, out=T)
        u = self.u
        self._ones.dot(T, out=u)                  # column sums

        _clip(u, self._u_lo, self.u_max, out=u)
        return u

    def reset_axes(self, cols, pos: np.ndarray | None = None) -> None:
        """Zero the integrator and error history of ``cols``; with ``pos`` (N,) also set the
        position reference there (at rest): a bumpless restart from where the axes stand."""
        X = self.X
        X[INTEG, cols] = 0.0
        if pos is not None:
            X[QREF, cols] = pos[cols]
            X[VREF, cols] = 0.0
            X[AREF, cols] = 0.0
            X[E, cols] = 0.0
        X[EPREV, cols] = X[E, cols]

    def shift(self, cols, delta: np.ndarray) -> None:
        """Shift the position reference of ``cols`` by ``-delta`` (a new encoder zero): the
        following error is unchanged because the measured positions shift by the same."""
        self.X[QREF, cols] -= delta
