"""Synchronised multi-axis point-to-point profiles, sampled at the servo period.

Two profile kinds, both from rest to rest:

- ``"scurve"``: jerk-limited (7-segment S-curve), from ``ruckig``.
- ``"trapezoid"``: acceleration-limited (trapezoidal velocity; the paper's robot uses it because
  high accelerations make the structure vibrate), also from ``ruckig`` with infinite jerk (its
  second-order mode).

Synchronisation: ``"phase"`` (every axis follows the same normalised profile, so the move is a
straight line in joint space: the paper's coordinated vector move / electronic gear) or
``"time"`` (all axes finish together, each with its own profile shape).

What is written here rather than taken from ruckig, and why: ruckig computes the profile (a
piecewise polynomial per axis) in microseconds, but its ``Trajectory.at_time`` samples one
instant per Python call (~1 us each), so a 3 s move at 1 kHz costs milliseconds. :class:`Profile`
copies ruckig's segment table (start state and jerk of each of the 7 segments) and evaluates it
for all samples at once with numpy. Phase synchronisation is planned as a
one-axis ruckig problem on the path parameter (ruckig's own phase mode falls back to time
synchronisation when the axes' limit ratios differ). A closed-form phase-synchronised trapezoid
(:func:`trapezoid_line`, a dozen lines) is the independent reference the tests compare ruckig's
second-order result and :mod:`motion.gear` against.

Units: joint units (rad or m), per second, per second^2, per second^3; times in [s].
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from ruckig import InputParameter, Result, Ruckig, RuckigError, Synchronization, Trajectory

from motion.errors import MotionError

DEFAULT_DT = 0.001  # [s] servo period
MAX_SAMPLES = 10_000_000  # samples in one trajectory: 2.8 h at 1 kHz (q of 5 axes: 400 MB)
MIN_MOVE = 1e-12  # [rad | m] smaller phase-synchronised moves take zero time (the normalised
#                   path limits would overflow; far below one encoder count)
LIMIT_SLACK = 1e-9  # [relative] accepted overshoot of a limit by a sample (rounding)


class ProfileError(MotionError):
    """A profile cannot be planned (bad input or limits); the message names the axis."""

    code = "profile_error"


@dataclass(frozen=True, eq=False)
class JointTrajectory:
    """A trajectory sampled at a fixed period: ``t`` (N,) [s] from 0, ``q``, ``qd``, ``qdd``
    (N, n) [joint units, /s, /s^2]. The last sample is exactly at ``duration``."""

    t: np.ndarray
    q: np.ndarray
    qd: np.ndarray
    qdd: np.ndarray
    kind: str = ""
    support: "SplineSupport | None" = None  # the support points it was interpolated from, if any

    @property
    def duration(self) -> float:
        return float(self.t[-1]) if len(self.t) else 0.0

    @property
    def n_axes(self) -> int:
        return self.q.shape[1]

    def __len__(self) -> int:
        return len(self.t)

    def split(self, k: int) -> tuple["JointTrajectory", "JointTrajectory"]:
        """The samples up to ``k`` and from ``k`` (the second from t = 0), each keeping the
        part of the support that interpolates it (:meth:`SplineSupport.window`)."""
        k = int(k)
        if not 0 < k < len(self.t) - 1:
            raise ProfileError(f"split index {k} outside 1..{len(self.t) - 2}", path="split")
        tk = float(self.t[k])
        sa = sb = None
        if self.support is not None:
            sa, sb = self.support.window(0.0, tk), self.support.window(tk, self.duration)
        a = JointTrajectory(self.t[:k + 1], self.q[:k + 1], self.qd[:k + 1], self.qdd[:k + 1], self.kind, sa)
        b = JointTrajectory(self.t[k:] - tk, self.q[k:], self.qd[k:], self.qdd[k:], self.kind, sb)
        return a, b


@dataclass(frozen=True, eq=False)
class SplineSupport:
    """A cubic spline by its definition: support times ``t`` (M,) [s] from 0, joint support
    points ``q`` (M, n) [rad | m] and the end velocities ``qd0``, ``qd1`` (n,) [/s] (zero:
    clamped at rest). What a contour buffer takes (relative to ``q[0]``) to interpolate it."""

    t: np.ndarray
    q: np.ndarray
    qd0: np.ndarray
    qd1: np.ndarray

    def spline(self):
        """The scipy ``CubicSpline`` it defines."""
        from scipy.interpolate import CubicSpline  # noqa: PLC0415 (profiles needs no scipy otherwise)

        return CubicSpline(self.t, self.q, axis=0, bc_type=((1, self.qd0), (1, self.qd1)))

    def window(self, t0: float, t1: float) -> "SplineSupport":
        """The support of the same curve restricted to [t0, t1] [s] (times from t0): the knots
        inside, the ends evaluated on the spline, the end velocities its derivative there. A
        clamped cubic spline is unique, so the window's spline is the restriction exactly."""
        cs = self.spline()
        inner = (self.t > t0 + 1e-9) & (self.t < t1 - 1e-9)
        t = np.concatenate([[t0], self.t[inner], [t1]])
        q = cs(t)
        if t0 <= self.t[0] + 1e-12:
            q[0] = self.q[0]
        if t1 >= self.t[-1] - 1e-12:
            q[-1] = self.q[-1]
        return SplineSupport(t - t0, q, cs(t0, 1), cs(t1, 1))


@dataclass(frozen=True, eq=False)
class Profile:
    """Piecewise-cubic profile of n axes: per axis, 7 segments with start times ``t0`` (n, 8)
    (``t0[:, 7]`` = duration), start position/velocity/acceleration ``p0, v0, a0`` (n, 7) and
    constant jerk ``j`` (n, 7)."""

    t0: np.ndarray
    p0: np.ndarray
    v0: np.ndarray
    a0: np.ndarray
    j: np.ndarray
    q_end: np.ndarray
    duration: float
    kind: str
    sync: str

    def evaluate(self, t) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(q, qd, qdd), each (len(t), n), at times t [s]; clamped to [0, duration]."""
        t = np.clip(np.asarray(t, dtype=float), 0.0, self.duration)
        n = self.p0.shape[0]
        q = np.empty((t.size, n))
        qd = np.empty_like(q)
        qdd = np.empty_like(q)
        if self.sync == "phase" and n > 1:  # one shared segment table: evaluate all axes at once
            seg = np.clip(np.searchsorted(self.t0[0], t, side="right") - 1, 0, 6)
            tau = (t - self.t0[0, seg])[:, None]
            jj, aa, vv, pp = self.j[:, seg].T, self.a0[:, seg].T, self.v0[:, seg].T, self.p0[:, seg].T
            qdd[:] = aa + jj * tau
            qd[:] = vv + tau * (aa + 0.5 * jj * tau)
            q[:] = pp + tau * (vv + tau * (0.5 * aa + jj * tau / 6.0))
        else:
            for i in range(n):
                seg = np.clip(np.searchsorted(self.t0[i], t, side="right") - 1, 0, 6)
                tau = t - self.t0[i, seg]
                jj, aa, vv, pp = self.j[i, seg], self.a0[i, seg], self.v0[i, seg], self.p0[i, seg]
                qdd[:, i] = aa + jj * tau
                qd[:, i] = vv + tau * (aa + 0.5 * jj * tau)
                q[:, i] = pp + tau * (vv + tau * (0.5 * aa + jj * tau / 6.0))
        end = t >= self.duration
        if end.any():  # exact end state (rest at the target)
            q[end] = self.q_end
            qd[end] = 0.0
            qdd[end] = 0.0
        return q, qd, qdd

    def sample(self, dt: float = DEFAULT_DT) -> JointTrajectory:
        """Sample at period dt [s] from 0 to the duration (the last sample at the duration)."""
        t = sample_times(self.duration, dt)
        q, qd, qdd = self.evaluate(t)
        return JointTrajectory(t, q, qd, qdd, kind=f"{self.kind}/{self.sync}")


def sample_times(duration: float, dt: float = DEFAULT_DT) -> np.ndarray:
    """0, dt, 2 dt, ... and exactly ``duration`` last [s]; at most :data:`MAX_SAMPLES` samples."""
    if not dt > 0 or not math.isfinite(dt):  # NaN fails every comparison
        raise ProfileError(f"sample period must be > 0 and finite, got {dt}")
    if not math.isfinite(duration) or duration < 0:
        raise ProfileError(f"duration must be finite and >= 0, got {duration}")
    if duration / dt > MAX_SAMPLES:
        raise ProfileError(f"{duration:.6g} s sampled every {dt:.3g} s is more than {MAX_SAMPLES:,} samples")
    n = int(math.floor(duration / dt + 1e-9))
    t = np.arange(n + 1) * dt
    if duration - t[-1] > 1e-9 * max(1.0, duration):
        t = np.append(t, duration)
    else:
        t[-1] = duration
    return t


def _limits(name: str, x, n: int, *, allow_inf: bool = False) -> np.ndarray:
    a = np.broadcast_to(np.asarray(x, dtype=float), (n,)).copy()
    for i, v in enumerate(a):
        if not (v > 0) or (not allow_inf and not math.isfinite(v)):
            raise ProfileError(f"axis {i}: {name} must be > 0 and finite, got {v}", path=f"{name}[{i}]")
    return a


_OTG: dict[int, tuple[Ruckig, InputParameter, Trajectory]] = {}


def _ruckig(n: int) -> tuple[Ruckig, InputParameter, Trajectory]:
    if n not in _OTG:
        _OTG[n] = (Ruckig(n), InputParameter(n), Trajectory(n))
    return _OTG[n]


def plan(q0, q1, v_max, a_max, j_max=None, *, kind: str = "scurve", sync: str = "phase") -> Profile:
    """Plan a rest-to-rest move of n axes from q0 to q1 under per-axis limits.

    kind: ``"scurve"`` (needs j_max) or ``"trapezoid"``; sync: ``"phase"`` (straight line in
    joint space) or ``"time"`` (finish together). Raises :class:`ProfileError`.
    """
    q0 = np.asarray(q0, dtype=float).ravel()
    q1 = np.asarray(q1, dtype=float).ravel()
    n = q0.size
    if q1.size != n:
        raise ProfileError(f"q0 has {n} axes, q1 has {q1.size}")
    if not (np.all(np.isfinite(q0)) and np.all(np.isfinite(q1))):
        raise ProfileError("positions must be finite")
    if kind not in ("scurve", "trapezoid"):
        raise ProfileError(f"unknown profile kind {kind!r} (scurve or trapezoid)")
    if sync not in ("phase", "time"):
        raise ProfileError(f"unknown synchronisation {sync!r} (phase or time)")
    v = _limits("v_max", v_max, n)
    a = _limits("a_max", a_max, n)
    if kind == "scurve":
        if j_max is None:
            raise ProfileError("an S-curve needs j_max")
        jm = _limits("j_max", j_max, n)
    else:
        jm = np.full(n, math.inf)
    dmax = float(np.max(np.abs(q1 - q0)))
    if dmax == 0.0 or (sync == "phase" and dmax <= MIN_MOVE):  # nothing (meaningful) to move
        z = np.zeros((n, 7))
        t0 = np.zeros((n, 8))
        return Profile(t0, np.repeat(q0[:, None], 7, 1), z, z, z, q1, 0.0, kind, sync)
    if sync == "phase":
        # one normalised axis s in [0, 1]: q = q0 + s (q1 - q0) is a joint-space line; its
        # limits are the tightest of the axes' limits divided by their path differences. (Ruckig's
        # own phase synchronisation falls back to time synchronisation when the axes' v/a/j
        # ratios differ, so the line is planned as a 1-axis ruckig problem instead.)
        d = q1 - q0
        ad = np.abs(d)
        mv = ad > 0
        sv = float(np.min(v[mv] / ad[mv]))
        sa = float(np.min(a[mv] / ad[mv]))
        sj = float(np.min(jm[mv] / ad[mv])) if kind == "scurve" else math.inf
        traj = _solve(np.zeros(1), np.ones(1), np.array([sv]), np.array([sa]), np.array([sj]), True)
        s1 = _from_ruckig(traj, 1, np.ones(1), kind, sync)
        return Profile(
            np.repeat(s1.t0, n, 0), q0[:, None] + d[:, None] * s1.p0, d[:, None] * s1.v0,
            d[:, None] * s1.a0, d[:, None] * s1.j, q1.copy(), s1.duration, kind, sync,
        )
    traj = _solve(q0, q1, v, a, jm, False)
    return _from_ruckig(traj, n, q1, kind, sync)


def _solve(q0, q1, v, a, jm, phase: bool) -> Trajectory:
    n = q0.size
    otg, inp, traj = _ruckig(n)
    inp.current_position = q0.tolist()
    inp.current_velocity = [0.0] * n
    inp.current_acceleration = [0.0] * n
    inp.target_position = q1.tolist()
    inp.target_velocity = [0.0] * n
    inp.target_acceleration = [0.0] * n
    inp.max_velocity = v.tolist()
    inp.max_acceleration = a.tolist()
    inp.max_jerk = jm.tolist()
    inp.synchronization = Synchronization.Phase if phase else Synchronization.Time
    try:
        res = otg.calculate(inp, traj)
    except (RuckigError, RuntimeError, ValueError) as exc:  # ruckig rejects invalid input
        why = " ".join(str(exc).split())  # its message spans several lines
        raise ProfileError(f"ruckig rejected the move: {why[:300]}") from exc
    if res not in (Result.Working, Result.Finished):
        raise ProfileError(f"ruckig could not plan the move: {res}")
    return traj


def _from_ruckig(traj: Trajectory, n: int, q1: np.ndarray, kind: str, sync: str) -> Profile:
    t0 = np.empty((n, 8))
    p0 = np.empty((n, 7))
    v0 = np.empty((n, 7))
    a0 = np.empty((n, 7))
    j = np.empty((n, 7))
    for i, pr in enumerate(traj.profiles[0]):
        t0[i, 0] = 0.0
        t0[i, 1:] = np.cumsum(pr.t)
        p0[i] = pr.p[:7]
        v0[i] = pr.v[:7]
        a0[i] = pr.a[:7]
        j[i] = pr.j
    # second-order profiles: ruckig reports j = 0 and the segment's constant acceleration in a
    return Profile(t0, p0, v0, a0, j, q1.copy(), float(traj.duration), kind, sync)


def trapezoid_line(q0, q1, v_max, a_max) -> Profile:
    """Closed-form phase-synchronised trapezoid: the straight joint-space line q0 -> q1 in the
    least time under per-axis v_max, a_max (all axes share one normalised profile s(t))."""
    q0 = np.asarray(q0, dtype=float).ravel()
    q1 = np.asarray(q1, dtype=float).ravel()
    n = q0.size
    d = q1 - q0
    ad = np.abs(d)
    moving = ad > 0
    if float(ad.max(initial=0.0)) <= MIN_MOVE:  # as plan(): no meaningful move takes no time
        return plan(q0, q1, v_max, a_max, kind="trapezoid", sync="phase")
    v = _limits("v_max", v_max, n)
    a = _limits("a_max", a_max, n)
    # path parameter s in [0, 1]: s' <= min(v/|d|), s'' <= min(a/|d|)
    sv = float(np.min(v[moving] / ad[moving]))
    sa = float(np.min(a[moving] / ad[moving]))
    if sv * sv / sa >= 1.0:  # triangular: never reaches cruise
        ta = math.sqrt(1.0 / sa)
        tc = 0.0
        sv = sa * ta
    else:
        ta = sv / sa
        tc = 1.0 / sv - ta
    T = 2 * ta + tc
    # segments: accel, cruise, decel (+ 4 empty); per axis scaled by d
    seg_t = np.array([0.0, ta, ta + tc, T, T, T, T, T])
    s0 = np.array([0.0, 0.5 * sa * ta * ta, 0.5 * sa * ta * ta + sv * tc, 1.0, 1.0, 1.0, 1.0])
    sd0 = np.array([0.0, sv, sv, 0.0, 0.0, 0.0, 0.0])
    sdd = np.array([sa, 0.0, -sa, 0.0, 0.0, 0.0, 0.0])
    t0 = np.repeat(seg_t[None], n, 0)
    p0 = q0[:, None] + d[:, None] * s0[None]
    v0 = d[:, None] * sd0[None]
    a0 = d[:, None] * sdd[None]
    return Profile(t0, p0, v0, a0, np.zeros((n, 7)), q1.copy(), T, "trapezoid", "phase")


def ptp(q0, q1, v_max, a_max, j_max=None, *, kind: str = "scurve", sync: str = "phase",
        dt: float = DEFAULT_DT) -> JointTrajectory:
    """Plan (:func:`plan`) and sample (at dt [s]) a synchronised point-to-point move."""
    return plan(q0, q1, v_max, a_max, j_max, kind=kind, sync=sync).sample(dt)


def ptp_arm(arm, q0, q1, *, kind: str = "scurve", sync: str = "phase", speed: float = 1.0,
            dt: float = DEFAULT_DT) -> JointTrajectory:
    """:func:`ptp` with an :class:`motion.arm.Arm`'s limits scaled by ``speed`` in (0, 1]
    (velocity x speed, acceleration x speed^2, jerk x speed^3: same shape, slower)."""
    if not 0 < speed <= 1:
        raise ProfileError(f"speed must be in (0, 1], got {speed}", path="speed")
    return ptp(q0, q1, arm.v_max * speed, arm.a_max * speed ** 2, arm.j_max * speed ** 3,
               kind=kind, sync=sync, dt=dt)


def concatenate(parts: list[JointTrajectory], dt: float = DEFAULT_DT, kind: str = "") -> JointTrajectory:
    """Join trajectories end to start on one time axis (each part's first sample replaces the
    previous part's last: they must meet at the same state)."""
    parts = [p for p in parts if len(p)]
    if not parts:
        raise ProfileError("nothing to concatenate")
    ts, qs, qds, qdds = [], [], [], []
    t_off = 0.0
    for k, p in enumerate(parts):
        sl = slice(0, None) if k == 0 else slice(1, None)
        ts.append(p.t[sl] + t_off)
        qs.append(p.q[sl])
        qds.append(p.qd[sl])
        qdds.append(p.qdd[sl])
        t_off += p.duration
    return JointTrajectory(np.concatenate(ts), np.concatenate(qs), np.concatenate(qds),
                           np.concatenate(qdds), kind=kind)


def check_limits(traj: JointTrajectory, v_max, a_max, lower=None, upper=None,
                 slack: float = LIMIT_SLACK) -> list[str]:
    """The limit violations of a sampled trajectory (empty list = none), naming axis and limit."""
    out = []
    n = traj.q.shape[1]
    v_max = np.broadcast_to(np.asarray(v_max, float), (n,))
    a_max = np.broadcast_to(np.asarray(a_max, float), (n,))
    for i in range(n):
        vm = float(np.max(np.abs(traj.qd[:, i]))) if len(traj.t) else 0.0
        am = float(np.max(np.abs(traj.qdd[:, i]))) if len(traj.t) else 0.0
        if vm > v_max[i] * (1 + slack) + 1e-12:
            out.append(f"axis {i}: |qd| {vm:.6g} > v_max {v_max[i]:.6g}")
        if am > a_max[i] * (1 + slack) + 1e-12:
            out.append(f"axis {i}: |qdd| {am:.6g} > a_max {a_max[i]:.6g}")
        if lower is not None and float(np.min(traj.q[:, i])) < lower[i] - 1e-9:
            out.append(f"axis {i}: q below {lower[i]:.6g}")
        if upper is not None and float(np.max(traj.q[:, i])) > upper[i] + 1e-9:
            out.append(f"axis {i}: q above {upper[i]:.6g}")
    return out


def rest_to_rest_duration(D, v, a, j=np.inf) -> np.ndarray:
    """Minimum time [s] of a 1-axis rest-to-rest move of distance D >= 0 under v, a, j limits
    (j = inf: trapezoid), vectorised over any broadcastable arrays. The closed form of the
    profile ruckig computes (tests compare the two); used for fast batch cycle times."""
    D, v, a, j = np.broadcast_arrays(*(np.asarray(x, dtype=float) for x in (D, v, a, j)))
    D = np.abs(D)
    with np.errstate(divide="ignore", invalid="ignore"):
        aj = np.where(np.isinf(j), 0.0, a / j)  # [s] jerk ramp time to full acceleration
        vcrit = a * aj  # peak speed at which full acceleration is just reached
        # half-profile (accelerate from 0 to vp) time and rest-to-rest distance at peak vp
        t1v = np.where(v >= vcrit, v / a + aj, 2.0 * np.sqrt(v / j))
        Dv = v * t1v
        T_cruise = D / v + t1v
        # peak speed below v: solve D(vp) = D
        Dcrit = 2.0 * vcrit * aj  # distance at vp = vcrit
        vp_a = 0.5 * a * (-aj + np.sqrt(aj * aj + 4.0 * D / a))
        T_a = 2.0 * (vp_a / a + aj)
        T_j = 4.0 * np.cbrt(D / (2.0 * np.where(np.isinf(j), 1.0, j)))
        T_peak = np.where(D >= Dcrit, T_a, T_j)
        T = np.where(D >= Dv, T_cruise, T_peak)
    return np.where(D > 0, T, 0.0)


def profile_pieces(D: float, v: float, a: float, j: float) -> tuple:
    """The pieces of :func:`rest_to_rest_position`'s profile of ``D`` > 0 under v, a, j (j inf:
    trapezoid): the jerk time tj, constant-acceleration time ta, acceleration phase t1 [s], peak
    acceleration ap, jerk j1, the way and speed at the end of the first jerk (x1, v1) and of the
    constant acceleration (x2, v2), the way to the cruise half, the peak speed vp and the
    duration T (also :func:`motion.clear_lift.profile_positions`' columns)."""
    jerk = math.isfinite(j)
    aj = a / j if jerk else 0.0
    vcrit = a * aj
    t1v = (v / a + aj) if v >= vcrit else 2.0 * math.sqrt(v / j)
    if D >= v * t1v:  # cruises at v
        vp, tj = v, (aj if v >= vcrit else math.sqrt(v / j))
    elif D >= 2.0 * vcrit * aj:  # reaches a, not v
        vp, tj = 0.5 * a * (-aj + math.sqrt(aj * aj + 4.0 * D / a)), aj
    else:  # reaches neither
        tj = math.cbrt(D / (2.0 * j))
        vp = j * tj * tj
    ap = j * tj if jerk and tj > 0 else a
    ta = max(vp / ap - tj, 0.0)
    t1 = 2.0 * tj + ta
    x1, v1 = ap * tj * tj / 6.0, 0.5 * ap * tj
    x2 = x1 + v1 * ta + 0.5 * ap * ta * ta
    v2 = v1 + ap * ta
    half = x2 + v2 * tj + 0.5 * ap * tj * tj - ap * tj * tj / 6.0  # way to the cruise
    T = 2.0 * t1 + max(D - 2.0 * half, 0.0) / vp
    j1 = ap / tj if tj > 0 else 0.0
    return tj, ta, t1, ap, j1, x1, v1, x2, v2, half, vp, T


def pieces_position(pieces, D, t):
    """The way covered at the times ``t`` [s] by the rest-to-rest profile of ``D`` [m or rad]
    whose :func:`profile_pieces` are ``pieces`` (floats, or arrays that broadcast with ``t``:
    :func:`motion.clear_lift.profile_positions` hands columns of several profiles)."""
    tj, ta, t1, ap, j1, x1, v1, x2, v2, half, vp, T = pieces

    def accel(u):
        u = np.clip(u, 0.0, t1)
        w1 = np.minimum(u, tj)
        w2 = np.clip(u - tj, 0.0, ta)
        w3 = np.clip(u - tj - ta, 0.0, tj)
        return np.where(u <= tj, j1 * w1 ** 3 / 6.0,
                        np.where(u <= tj + ta, x1 + v1 * w2 + 0.5 * ap * w2 * w2,
                                 x2 + v2 * w3 + 0.5 * ap * w3 * w3 - j1 * w3 ** 3 / 6.0))

    tc = np.clip(t, 0.0, T)
    x = np.where(tc <= t1, accel(tc), np.where(tc >= T - t1, D - accel(T - tc), half + vp * (tc - t1)))
    return np.clip(x, 0.0, D)


def rest_to_rest_position(D: float, v: float, a: float, j: float, t: np.ndarray) -> np.ndarray:
    """(M,) [m or rad] the way covered at the times ``t`` (M,) [s] by the time-optimal
    rest-to-rest move of ``D`` >= 0 under v, a, j (j inf: trapezoid): the closed form
    :func:`rest_to_rest_duration` times (jerk, constant acceleration, jerk, cruise, and
    back); for the estimates that need where a move is at many times without building it
    (:func:`motion.cycle_estimate.clearing_time`)."""
    t = np.asarray(t, float)
    if D <= 0:
        return np.zeros_like(t)
    return pieces_position(profile_pieces(D, v, a, j), D, t)
