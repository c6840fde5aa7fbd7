"""The contour buffer: a group's motion as a chain of segments interpolated in the controller.

The paper's motion controller takes the trajectory planner's output as a buffer of support
points relative to the start and interpolates them by cubic splines at the servo rate, under
its speed and acceleration limits. Here a *program* is a sequence of segments, each relative to
where the previous one ends and continuing from the state it ends in (position, velocity and,
for a blend, acceleration), so segments that end moving are joined without stopping:

- :class:`Contour` - support points (M, n) relative to the segment's start, their times (M,)
  [s] from the start, the end velocity (n,) [/s]: a cubic spline whose start velocity is the
  previous segment's end velocity (continuation) and whose end velocity is ``v_end`` (zero: it
  stops). RMRC support points of a Cartesian line go in as one (``method="linear"``).
- :class:`Blend` - a time-synchronised jerk-limited move (ruckig) from the previous end state to
  ``start + delta`` reached at velocity ``v_end`` and acceleration ``a_end``.
- :class:`PTP` - the phase-synchronised point-to-point profile, rest to rest (S-curve or
  trapezoid, :func:`motion.profiles.plan`).
- :class:`Gear` - the paper's electronic gear, rest to rest (:func:`motion.gear.gear_trajectory`).
- :class:`Dwell` - stand still for ``duration`` [s].

:func:`program_buffer` interpolates the whole program onto the servo grid (one precomputed
buffer, so the servo tick is the same as for any other motion) and returns the time span of
every segment as it will run (:class:`Span`): each begins at the previous one's exact end time,
evaluated between the servo ticks where that falls between them (a gear segment, which steps
whole encoder counts per tick, begins on the next tick instead).
A program that would exceed the axes' speed or acceleration limits (105 %) is refused, naming
the segment; a rest-to-rest segment after one that ends moving is refused too.

Units: joint units (rad | m), per second, per second^2; times [s]; positions relative to the
segment start.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from motion.control.errors import TrajectoryError

REST_V = 1e-9  # [unit/s] an end velocity below this is at rest
SLACK = 1.05  # accepted overshoot of the v / a limits by the interpolated reference
V_JOIN_TOL = 1e-6  # [unit/s] a contour's stated start velocity against the continuation


@dataclass(frozen=True, eq=False)
class Contour:
    """Support points ``points`` (M, n) relative to the segment start (a zero first row at
    time 0 is prepended when missing), ``times`` (M,) [s] from the start, ``v_end`` (n,)
    [/s] (None: stop). ``v_start`` (n,), if given, is checked against the continuation."""

    name: str
    points: np.ndarray
    times: np.ndarray
    v_end: np.ndarray | None = None
    v_start: np.ndarray | None = None
    method: str = "contour"


@dataclass(frozen=True, eq=False)
class Blend:
    """Jerk-limited, time-synchronised move to ``start + delta`` (n,), arriving at ``v_end``
    and ``a_end`` (n,); limits (n,) capped at the axes'."""

    name: str
    delta: np.ndarray
    v_end: np.ndarray
    a_end: np.ndarray
    v_max: np.ndarray
    a_max: np.ndarray
    j_max: np.ndarray
    method: str = "blend"


@dataclass(frozen=True, eq=False)
class PTP:
    """Phase-synchronised rest-to-rest move by ``delta`` (n,); ``profile`` scurve | trapezoid."""

    name: str
    delta: np.ndarray
    v_max: np.ndarray
    a_max: np.ndarray
    j_max: np.ndarray
    profile: str = "scurve"
    method: str = "ptp"


@dataclass(frozen=True, eq=False)
class Gear:
    """The electronic gear by ``delta`` (n,), rest to rest (master = largest path difference)."""

    name: str
    delta: np.ndarray
    v_max: np.ndarray
    a_max: np.ndarray
    j_max: np.ndarray
    profile: str = "trapezoid"
    method: str = "gear"


@dataclass(frozen=True, eq=False)
class Dwell:
    """Stand still for ``duration`` [s] (starts at rest)."""

    name: str
    duration: float
    method: str = "dwell"


SEGMENT_TYPES = (Contour, Blend, PTP, Gear, Dwell)


@dataclass(frozen=True)
class Span:
    """One segment as it runs: ``t0``, ``t1`` [s] from the program's start."""

    name: str
    method: str
    t0: float
    t1: float

    @property
    def duration(self) -> float:
        return self.t1 - self.t0


@dataclass(frozen=True, eq=False)
class _Piece:
    t0: float
    duration: float
    evaluate: object  # t_local (k,) -> (q, qd, qdd) each (k, n)
    end: tuple  # (q, qd, qdd) at the end


@dataclass
class _State:
    q: np.ndarray
    qd: np.ndarray
    qdd: np.ndarray = field(default=None)  # type: ignore[assignment]

    def at_rest(self) -> bool:
        return bool(np.all(np.abs(self.qd) <= REST_V))


def _arr(x, n: int, what: str) -> np.ndarray:
    try:
        a = np.broadcast_to(np.asarray(x, dtype=float), (n,)).copy()
    except (TypeError, ValueError):
        raise TrajectoryError(f"{what} must be a number or {n} numbers", path=what) from None
    if not np.all(np.isfinite(a)):
        raise TrajectoryError(f"{what} must be finite", path=what)
    return a


def _limits(seg, n: int, v_max, a_max, path: str):
    v = np.minimum(_arr(seg.v_max, n, f"{path}.v_max"), v_max)
    a = np.minimum(_arr(seg.a_max, n, f"{path}.a_max"), a_max)
    j = _arr(seg.j_max, n, f"{path}.j_max")
    if np.any(v <= 0) or np.any(a <= 0) or np.any(j <= 0):
        raise TrajectoryError("v_max, a_max and j_max must be > 0", path=path)
    return v, a, j


def _contour(seg: Contour, st: _State, n: int, path: str) -> _Piece:
    from scipy.interpolate import CubicSpline

    P = np.asarray(seg.points, dtype=float)
    tk = np.asarray(seg.times, dtype=float)
    if P.ndim != 2 or P.shape[1] != n or tk.shape != (P.shape[0],):
        raise TrajectoryError(f"contour points must be (M, {n}) with times (M,), got {P.shape} and {tk.shape}",
                              path=path)
    if not (np.all(np.isfinite(P)) and np.all(np.isfinite(tk))):
        raise TrajectoryError("contour points and times must be finite", path=path)
    if not np.allclose(P[0], 0.0, atol=1e-12) or tk[0] > 1e-12:
        P = np.vstack([np.zeros(n), P])
        tk = np.concatenate([[0.0], tk])
    if tk.size < 2 or abs(tk[0]) > 1e-12 or np.any(np.diff(tk) <= 0):
        raise TrajectoryError("contour times must start at 0 and be strictly increasing [s]", path=f"{path}.times")
    v0 = st.qd
    if seg.v_start is not None:
        vs = _arr(seg.v_start, n, f"{path}.v_start")
        if np.any(np.abs(vs - v0) > V_JOIN_TOL + 1e-6 * np.abs(v0)):
            i = int(np.argmax(np.abs(vs - v0)))
            raise TrajectoryError(f"contour starts at velocity {vs[i]:.6g} on axis {i}, the previous segment ends "
                                  f"at {v0[i]:.6g}", code="segment_join", path=f"{path}.v_start")
    v1 = np.zeros(n) if seg.v_end is None else _arr(seg.v_end, n, f"{path}.v_end")
    Q = st.q + P
    cs = CubicSpline(tk, Q, axis=0, bc_type=((1, v0), (1, v1)))
    T = float(tk[-1])
    qT = Q[-1].copy()

    def ev(t):
        q, qd, qdd = cs(t), cs(t, 1), cs(t, 2)
        return q, qd, qdd

    return _Piece(0.0, T, ev, (qT, v1.copy(), np.asarray(cs(T, 2), dtype=float)))


def _blend(seg: Blend, st: _State, n: int, v_max, a_max, path: str) -> _Piece:
    import ruckig

    v, a, j = _limits(seg, n, v_max, a_max, path)
    target = st.q + _arr(seg.delta, n, f"{path}.delta")
    v1 = _arr(seg.v_end, n, f"{path}.v_end")
    a1 = _arr(seg.a_end, n, f"{path}.a_end")
    a0 = np.zeros(n) if st.qdd is None else st.qdd
    for what, x, lim in (("start velocity", st.qd, v), ("v_end", v1, v), ("start acceleration", a0, a),
                         ("a_end", a1, a)):
        if np.any(np.abs(x) > lim * (1 + 1e-3)):
            raise TrajectoryError(f"blend {what} exceeds the axes' limits", path=path)
    otg = ruckig.Ruckig(n)
    inp = ruckig.InputParameter(n)
    inp.current_position = st.q.tolist()
    inp.current_velocity = np.clip(st.qd, -v, v).tolist()
    inp.current_acceleration = np.clip(a0, -a, a).tolist()
    inp.target_position = target.tolist()
    inp.target_velocity = np.clip(v1, -v, v).tolist()
    inp.target_acceleration = np.clip(a1, -a, a).tolist()
    inp.max_velocity = v.tolist()
    inp.max_acceleration = a.tolist()
    inp.max_jerk = j.tolist()
    inp.synchronization = ruckig.Synchronization.Time
    traj = ruckig.Trajectory(n)
    try:
        res = otg.calculate(inp, traj)
    except (RuntimeError, ValueError) as exc:
        raise TrajectoryError(f"blend: ruckig rejected it: {' '.join(str(exc).split())[:200]}", path=path) from exc
    if res not in (ruckig.Result.Working, ruckig.Result.Finished):
        raise TrajectoryError(f"blend: ruckig could not plan it ({res})", path=path)
    T = float(traj.duration)
    end = (target, v1.copy(), a1.copy())

    def ev(t):
        q, qd, qdd = eval_ruckig(traj, t, n)
        last = t >= T - 1e-12
        if last.any():
            q[last], qd[last], qdd[last] = end
        return q, qd, qdd

    return _Piece(0.0, T, ev, end)


def eval_ruckig(traj, t: np.ndarray, n: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(q, qd, qdd) (k, n) of a single-section ruckig ``Trajectory`` at times ``t`` (k,) [s],
    from its per-dof table of 7 constant-jerk phases (``Trajectory.at_time`` per sample where
    a dof has a braking pre-profile)."""
    t = np.asarray(t, dtype=float)
    q = np.empty((t.size, n))
    qd = np.empty_like(q)
    qdd = np.empty_like(q)
    for d, prof in enumerate(traj.profiles[0]):
        if getattr(prof.brake, "duration", 0.0) > 0:
            for k, tk in enumerate(t.tolist()):
                p, vv, aa = traj.at_time(tk)
                q[k, d], qd[k, d], qdd[k, d] = p[d], vv[d], aa[d]
            continue
        cum = np.concatenate([[0.0], np.cumsum(np.asarray(prof.t, dtype=float))])
        i = np.clip(np.searchsorted(cum, t, side="right") - 1, 0, 6)
        tau = t - cum[i]
        p, v, a, j = (np.asarray(x, dtype=float) for x in (prof.p, prof.v, prof.a, prof.j))
        jj, ai, vi = j[i], a[i], v[i]
        q[:, d] = p[i] + tau * (vi + tau * (ai / 2 + tau * jj / 6))
        qd[:, d] = vi + tau * (ai + tau * jj / 2)
        qdd[:, d] = ai + tau * jj
    return q, qd, qdd


def _ptp(seg: PTP, st: _State, n: int, v_max, a_max, path: str) -> _Piece:
    from motion.profiles import ProfileError, plan

    v, a, j = _limits(seg, n, v_max, a_max, path)
    target = st.q + _arr(seg.delta, n, f"{path}.delta")
    try:
        prof = plan(st.q, target, v, a, j, kind=seg.profile, sync="phase")
    except ProfileError as exc:
        raise TrajectoryError(f"ptp: {exc.message}", path=path) from exc
    z = np.zeros(n)
    return _Piece(0.0, float(prof.duration), prof.evaluate, (target, z, z.copy()))


def _gear(seg: Gear, st: _State, n: int, v_max, a_max, resolution, period: float, path: str) -> _Piece:
    from motion.gear import gear_trajectory
    from motion.profiles import ProfileError

    v, a, j = _limits(seg, n, v_max, a_max, path)
    target = st.q + _arr(seg.delta, n, f"{path}.delta")
    try:
        jt = gear_trajectory(st.q, target, resolution, v, a, j, kind=seg.profile, dt=period)
    except ProfileError as exc:
        raise TrajectoryError(f"gear: {exc.message}", path=path) from exc
    z = np.zeros(n)

    def ev(t):  # the gear's own servo samples (a rest-started segment starts on the grid)
        k = np.clip(np.rint(np.asarray(t) / period).astype(int), 0, len(jt.t) - 1)
        return jt.q[k], jt.qd[k], jt.qdd[k]

    return _Piece(0.0, jt.duration, ev, (target, z, z.copy()))


def _dwell(seg: Dwell, st: _State, n: int, path: str) -> _Piece:
    d = float(seg.duration)
    if not (math.isfinite(d) and d >= 0):
        raise TrajectoryError(f"dwell duration must be >= 0 and finite [s], got {seg.duration}",
                              path=f"{path}.duration")
    q = st.q.copy()
    z = np.zeros(n)

    def ev(t):
        k = np.size(t)
        return np.repeat(q[None], k, 0), np.zeros((k, n)), np.zeros((k, n))

    return _Piece(0.0, d, ev, (q, z, z.copy()))


def program_buffer(start, segments, v_max, a_max, period: float, resolution=None,
                   start_velocity=None) -> tuple[np.ndarray, tuple[Span, ...]]:
    """Interpolate a program of segments from ``start`` (n,) [rad | m] (at rest unless
    ``start_velocity``) onto the servo grid: the buffer (K, 3, n) of absolute q, qd, qdd and
    the segments' spans. ``resolution`` (n,) encoder counts for :class:`Gear` segments."""
    start = np.asarray(start, dtype=float).ravel()
    n = start.size
    v_max = _arr(v_max, n, "v_max")
    a_max = _arr(a_max, n, "a_max")
    segs = list(segments)
    if not segs:
        raise TrajectoryError("the program has no segments", path="segments")
    st = _State(start.copy(), np.zeros(n) if start_velocity is None else _arr(start_velocity, n, "start_velocity"),
                np.zeros(n))
    T = 0.0
    pieces: list[_Piece] = []
    spans: list[Span] = []
    for i, seg in enumerate(segs):
        path = f"segments[{i}]"
        if not isinstance(seg, SEGMENT_TYPES):
            raise TrajectoryError(f"segment {i} is a {type(seg).__name__}, not one of "
                                  f"{', '.join(c.__name__ for c in SEGMENT_TYPES)}", path=path)
        path = f"segments[{i}] ({seg.name})"
        rest = st.at_rest()
        if isinstance(seg, (PTP, Gear, Dwell)) and not rest:
            raise TrajectoryError(f"segment {seg.name!r} ({seg.method}) starts at rest, but the one before it "
                                  "ends moving", code="segment_join", path=path)
        if rest:
            st.qd = np.zeros(n)
        if isinstance(seg, Gear):  # the gear steps in whole counts per servo tick: on the grid
            T = math.ceil(T / period - 1e-9) * period
        if isinstance(seg, Contour):
            pc = _contour(seg, st, n, path)
        elif isinstance(seg, Blend):
            pc = _blend(seg, st, n, v_max, a_max, path)
        elif isinstance(seg, PTP):
            pc = _ptp(seg, st, n, v_max, a_max, path)
        elif isinstance(seg, Gear):
            if resolution is None:
                raise TrajectoryError("a gear segment needs the encoder resolutions", path=path)
            pc = _gear(seg, st, n, v_max, a_max, np.asarray(resolution, float), period, path)
        else:
            pc = _dwell(seg, st, n, path)
        pieces.append(_Piece(T, pc.duration, pc.evaluate, pc.end))
        spans.append(Span(seg.name, seg.method, T, T + pc.duration))
        T += pc.duration
        st = _State(*(np.asarray(x, dtype=float).copy() for x in pc.end))
    if not st.at_rest():
        raise TrajectoryError(f"the program must end at rest; its last segment {spans[-1].name!r} ends moving",
                              code="segment_join", path=f"segments[{len(segs) - 1}] ({spans[-1].name})")
    K = int(math.ceil(T / period - 1e-9)) + 1
    t = np.arange(K) * period
    t[-1] = T
    buf = np.empty((K, 3, n))
    for i, pc in enumerate(pieces):
        k0 = int(math.ceil(pc.t0 / period - 1e-9))
        k1 = min(K - 1, int(math.ceil((pc.t0 + pc.duration) / period - 1e-9)))
        if k1 <= k0:
            continue
        tl = np.clip(t[k0:k1] - pc.t0, 0.0, pc.duration)
        q, qd, qdd = pc.evaluate(tl)
        buf[k0:k1, 0], buf[k0:k1, 1], buf[k0:k1, 2] = q, qd, qdd
        vpk = np.max(np.abs(qd), axis=0)
        apk = np.max(np.abs(qdd), axis=0)
        for ax in range(n):
            for kind, pk, lim in (("velocity", vpk[ax], v_max[ax]), ("acceleration", apk[ax], a_max[ax])):
                if pk > SLACK * lim:
                    raise TrajectoryError(f"segment {spans[i].name!r} ({spans[i].method}): {kind} {pk:.6g} on axis "
                                          f"{ax} exceeds the limit {lim:.6g}", code=f"{kind}_limit",
                                          path=f"segments[{i}] ({spans[i].name})")
    buf[K - 1, 0], buf[K - 1, 1], buf[K - 1, 2] = st.q, st.qd, st.qdd
    return buf, tuple(spans)
