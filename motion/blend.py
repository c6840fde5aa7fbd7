"""Blended joint motion through via states: jerk-limited segments that need not stop.

A segment runs from one joint state (q, qd, qdd) to another under per-axis velocity,
acceleration and jerk limits, time-synchronised (every axis arrives together), planned by
ruckig with non-zero target velocity and acceleration (the community ruckig has no
intermediate waypoints, so a path through via points is a chain of such segments whose
boundary states are the via states). Chained segments are continuous in position, velocity and
acceleration by construction: each one starts exactly in the state the previous one ends in.

:func:`segment` plans and samples one segment at the servo period; it raises
:class:`~motion.profiles.ProfileError` when ruckig has no solution (for example a via velocity
that cannot be reached in the distance available) so the caller can lower the via speed.

Units: joint units (rad or m), per second, per second^2, per second^3; times in [s].
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from ruckig import InputParameter, Result, Ruckig, RuckigError, Synchronization, Trajectory

from motion.profiles import DEFAULT_DT, JointTrajectory, ProfileError, sample_times

LIMIT_SLACK = 1e-6  # [relative] accepted overshoot of a limit by a sampled value (ruckig rounding)


@dataclass(frozen=True, eq=False)
class State:
    """A joint state: position q (n,), velocity qd (n,), acceleration qdd (n,)."""

    q: np.ndarray
    qd: np.ndarray
    qdd: np.ndarray

    @staticmethod
    def rest(q) -> "State":
        q = np.asarray(q, dtype=float).ravel()
        return State(q, np.zeros_like(q), np.zeros_like(q))

    @staticmethod
    def first(tr: JointTrajectory) -> "State":
        return State(tr.q[0].copy(), tr.qd[0].copy(), tr.qdd[0].copy())

    @staticmethod
    def last(tr: JointTrajectory) -> "State":
        return State(tr.q[-1].copy(), tr.qd[-1].copy(), tr.qdd[-1].copy())


_OTG: dict[int, tuple[Ruckig, InputParameter, Trajectory]] = {}


def _ruckig(n: int):
    if n not in _OTG:
        _OTG[n] = (Ruckig(n), InputParameter(n), Trajectory(n))
    return _OTG[n]


def _clip(x: np.ndarray, lim: np.ndarray) -> list[float]:
    # boundary states computed from the Cartesian lines may sit a rounding above a limit
    return np.clip(x, -lim, lim).tolist()


def segment(a: State, b: State, v_max, a_max, j_max, *, dt: float = DEFAULT_DT,
            kind: str = "blend", min_duration: float | None = None) -> JointTrajectory:
    """The time-synchronised jerk-limited segment a -> b sampled at ``dt`` [s]: the first
    sample is ``a`` and the last exactly ``b``; it lasts at least ``min_duration`` [s] when
    given (ruckig's minimum duration). Raises ProfileError when there is none."""
    n = a.q.size
    v = np.broadcast_to(np.asarray(v_max, float), (n,))
    am = np.broadcast_to(np.asarray(a_max, float), (n,))
    jm = np.broadcast_to(np.asarray(j_max, float), (n,))
    if np.any(np.abs(a.qd) > v * (1 + 1e-3)) or np.any(np.abs(b.qd) > v * (1 + 1e-3)):
        raise ProfileError("a via velocity exceeds the joint velocity limits", path="via")
    if np.any(np.abs(a.qdd) > am * (1 + 1e-3)) or np.any(np.abs(b.qdd) > am * (1 + 1e-3)):
        raise ProfileError("a via acceleration exceeds the joint acceleration limits", path="via")
    otg, inp, traj = _ruckig(n)
    inp.current_position = a.q.tolist()
    inp.current_velocity = _clip(a.qd, v)
    inp.current_acceleration = _clip(a.qdd, am)
    inp.target_position = b.q.tolist()
    inp.target_velocity = _clip(b.qd, v)
    inp.target_acceleration = _clip(b.qdd, am)
    inp.max_velocity = v.tolist()
    inp.max_acceleration = am.tolist()
    inp.max_jerk = jm.tolist()
    inp.synchronization = Synchronization.Time
    inp.minimum_duration = None if not min_duration else float(min_duration)
    try:
        res = otg.calculate(inp, traj)
    except (RuckigError, RuntimeError, ValueError) as exc:
        raise ProfileError(f"ruckig rejected the blend: {' '.join(str(exc).split())[:200]}") from exc
    if res not in (Result.Working, Result.Finished):
        raise ProfileError(f"ruckig could not plan the blend: {res}")
    T = float(traj.duration)
    t = sample_times(T, dt)
    q = np.empty((t.size, n))
    qd = np.empty_like(q)
    qdd = np.empty_like(q)
    for k, tk in enumerate(t.tolist()):
        p, vv, aa = traj.at_time(tk)
        q[k], qd[k], qdd[k] = p, vv, aa
    # ruckig ends within ~1e-8 of the target: make the junction exact
    q[-1], qd[-1], qdd[-1] = b.q, b.qd, b.qdd
    q[0], qd[0], qdd[0] = a.q, a.qd, a.qdd
    return JointTrajectory(t, q, qd, qdd, kind=kind)


def within(tr: JointTrajectory, v_max, a_max, lower=None, upper=None, slack: float = LIMIT_SLACK) -> bool:
    """True when every sample of ``tr`` is inside the velocity and acceleration limits and
    (given) the position range [lower, upper]."""
    v = np.asarray(v_max, float)
    a = np.asarray(a_max, float)
    if np.any(np.abs(tr.qd) > v * (1 + slack) + 1e-12) or np.any(np.abs(tr.qdd) > a * (1 + slack) + 1e-12):
        return False
    if lower is not None and np.any(tr.q < np.asarray(lower) - 1e-9):
        return False
    if upper is not None and np.any(tr.q > np.asarray(upper) + 1e-9):
        return False
    return True
