"""Reference generators: everything a group follows, precomputed as a buffer sampled at the
servo period.

A buffer is an array ``(K, 3, n)``: for tick k the rows q [rad | m], qd [/s], qdd [/s^2] of the
group's n axes. The servo tick copies ``buf[k]`` into the servo state (one numpy call), so the
cost per tick does not depend on the mode. Builders:

- :func:`profile_buffer` - coordinated (vector) point-to-point move, jerk-limited S-curve or
  trapezoidal velocity, from :mod:`motion.profiles` (ruckig-based, sampled vectorised):
  ``sync="phase"`` (default) is a straight line in joint space, ``"time"`` finishes together.
  With a ``duration`` the move is stretched by ruckig's minimum duration (time-synchronised)
  and sampled by :func:`sample_ruckig`.
- :func:`trajectory_buffer` - an externally sampled trajectory (t, q, qd, qdd), e.g. a brick
  cycle; resampled onto the servo grid when its spacing differs.
- :func:`contour_buffer` - the paper's contouring mode: joint support points relative to the
  start point, a cubic spline through them, time-scaled so that the v and a limits hold.
- :func:`gear_buffer` - the paper's electronic gear (section 4, steps 1-5, eq. 3 master,
  eq. 4 increments), from :func:`motion.gear.gear_trajectory`.

A chain of such motions joined without stopping (the brick cycle) is a program of segments:
:mod:`motion.control.program`.
"""
from __future__ import annotations

import math

import numpy as np

from motion.control.errors import TrajectoryError

PROFILE_KINDS = ("scurve", "trapezoid")


def _vec(x, n: int, what: str) -> np.ndarray:
    a = np.broadcast_to(np.asarray(x, dtype=float), (n,)).copy()
    if not np.all(np.isfinite(a)) and what.startswith("position"):
        raise TrajectoryError(f"{what} must be finite")
    return a


def sample_ruckig(traj, period: float, n: int) -> np.ndarray:
    """Sample a single-section ruckig ``Trajectory`` (from rest) at ``period``: buffer (K, 3, n).

    Each dof's profile is 7 phases of constant jerk (``t`` durations, ``p, v, a`` at the phase
    starts, ``j``); the samples are the exact polynomials. The last sample is the end state."""
    T = float(traj.duration)
    K = int(math.ceil(T / period - 1e-9)) + 1
    t = np.arange(K) * period
    t[-1] = T
    buf = np.empty((K, 3, n))
    for d, prof in enumerate(traj.profiles[0]):
        if getattr(prof.brake, "duration", 0.0) > 0:
            raise TrajectoryError("braking pre-profile not supported (moves start at rest)")
        dur = np.asarray(prof.t, dtype=float)
        cum = np.concatenate([[0.0], np.cumsum(dur)])
        i = np.clip(np.searchsorted(cum, t, side="right") - 1, 0, 6)
        tau = t - cum[i]
        p, v, a, j = (np.asarray(x, dtype=float) for x in (prof.p, prof.v, prof.a, prof.j))
        jj = j[i]
        ai = a[i]
        vi = v[i]
        buf[:, 0, d] = p[i] + tau * (vi + tau * (ai / 2 + tau * jj / 6))
        buf[:, 1, d] = vi + tau * (ai + tau * jj / 2)
        buf[:, 2, d] = ai + tau * jj
        # the end state exactly (guards against float drift in the last phase)
        buf[-1, 0, d] = p[-1]
        buf[-1, 1, d] = 0.0
        buf[-1, 2, d] = 0.0
    return buf


def _jt_buffer(jt) -> np.ndarray:
    return np.ascontiguousarray(np.stack([jt.q, jt.qd, jt.qdd], axis=1))


def profile_buffer(start, target, v_max, a_max, j_max, period: float, kind: str = "scurve",
                   duration: float | None = None, sync: str = "phase") -> np.ndarray:
    """Coordinated point-to-point move from rest to rest: buffer (K, 3, n).

    ``kind``: "scurve" (jerk-limited) or "trapezoid" (infinite jerk); ``sync``: "phase"
    (straight joint-space line) or "time" (finish together). ``duration`` [s] optionally
    stretches the move (time-synchronised)."""
    if kind not in PROFILE_KINDS:
        raise TrajectoryError(f"profile must be one of {PROFILE_KINDS}, got {kind!r}")
    start = np.asarray(start, dtype=float)
    n = start.size
    target = _vec(target, n, "position target")
    v_max, a_max, j_max = (_vec(x, n, w) for x, w in ((v_max, "v_max"), (a_max, "a_max"), (j_max, "j_max")))
    if np.any(v_max <= 0) or np.any(a_max <= 0) or np.any(j_max <= 0):
        raise TrajectoryError("v_max, a_max and j_max must be > 0")
    if np.all(np.abs(target - start) < 1e-12):
        b = np.zeros((1, 3, n))
        b[0, 0] = target
        return b
    if duration is None:
        from motion.profiles import ProfileError, plan

        try:
            return _jt_buffer(plan(start, target, v_max, a_max, j_max, kind=kind, sync=sync).sample(period))
        except ProfileError as exc:
            raise TrajectoryError(f"profile: {exc.message}", path=exc.path) from exc
    import ruckig

    otg = ruckig.Ruckig(n)
    inp = ruckig.InputParameter(n)
    inp.current_position = start.tolist()
    inp.target_position = target.tolist()
    inp.max_velocity = v_max.tolist()
    inp.max_acceleration = a_max.tolist()
    inp.max_jerk = (j_max if kind == "scurve" else np.full(n, math.inf)).tolist()
    if duration is not None:
        inp.minimum_duration = float(duration)
    traj = ruckig.Trajectory(n)
    res = otg.calculate(inp, traj)
    if res not in (ruckig.Result.Working, ruckig.Result.Finished):
        raise TrajectoryError(f"ruckig could not compute the move: {res}")
    return sample_ruckig(traj, period, n)


def trajectory_buffer(q, qd=None, qdd=None, t=None, period: float = 0.001) -> np.ndarray:
    """A sampled joint trajectory as a buffer (K, 3, n); missing derivatives by finite
    differences; resampled (linear interpolation) onto the servo grid when ``t`` has another
    spacing [s]."""
    q = np.asarray(q, dtype=float)
    if q.ndim != 2 or q.shape[0] < 1:
        raise TrajectoryError(f"q must be (K, n), got shape {q.shape}")
    K, n = q.shape
    if not np.all(np.isfinite(q)):
        raise TrajectoryError("q has non-finite samples")
    if t is not None:
        t = np.asarray(t, dtype=float)
        if t.shape != (K,) or (K > 1 and np.any(np.diff(t) <= 0)):
            raise TrajectoryError("t must be (K,) strictly increasing [s]")
    if qd is None:
        dt_s = np.gradient(t) if t is not None and K > 1 else np.full(K, period)
        qd = np.gradient(q, axis=0) / dt_s[:, None] if K > 1 else np.zeros_like(q)
    if qdd is None:
        dt_s = np.gradient(t) if t is not None and K > 1 else np.full(K, period)
        qdd = np.gradient(np.asarray(qd, dtype=float), axis=0) / dt_s[:, None] if K > 1 else np.zeros_like(q)
    qd = np.asarray(qd, dtype=float).reshape(K, n)
    qdd = np.asarray(qdd, dtype=float).reshape(K, n)
    dts = np.diff(t) if t is not None and K > 1 else None
    # on the servo grid already (a last, shorter interval to the exact end time is accepted:
    # the end state is applied on the next tick)
    on_grid = dts is None or (np.allclose(dts[:-1], period, rtol=1e-6, atol=1e-9)
                              and dts[-1] <= period * (1 + 1e-6))
    if not on_grid:
        tt = np.arange(t[0], t[-1], period)
        if t[-1] - tt[-1] > 1e-9:
            tt = np.append(tt, t[-1])
        else:
            tt[-1] = t[-1]
        out = np.empty((len(tt), 3, n))
        for i, a in enumerate((q, qd, qdd)):
            for d in range(n):
                out[:, i, d] = np.interp(tt, t, a[:, d])
        return out
    return np.ascontiguousarray(np.stack([q, qd, qdd], axis=1))


def _trapezoid_law(U: float, vm: float, am: float, t: np.ndarray):
    """Rest-to-rest trapezoidal time law over distance U with |ud| <= vm, |udd| <= am."""
    if U * am < vm * vm:            # triangular
        vp = math.sqrt(U * am)
        ta = vp / am
        T = 2 * ta
    else:
        vp = vm
        ta = vm / am
        T = U / vm + ta
    t = np.clip(t, 0.0, T)
    td = T - t
    u = np.where(t < ta, 0.5 * am * t * t, np.where(td < ta, U - 0.5 * am * td * td, 0.5 * am * ta * ta + vp * (t - ta)))
    ud = np.where(t < ta, am * t, np.where(td < ta, am * td, vp))
    udd = np.where(t < ta, am, np.where(td < ta, -am, 0.0))
    return u, ud, udd, T


def contour_buffer(points, v_max, a_max, period: float, times=None, start=None) -> np.ndarray:
    """The contouring mode: a cubic spline through joint support points, under v/a limits.

    ``points`` (M, n) are relative to the start point (the paper's reference buffer); an implicit
    zero point is prepended unless the first point is zero. Without ``times`` the spline is
    parameterised by u = the cumulative time each segment needs at full speed of its slowest
    axis [s], traversed with a trapezoidal law in u; with ``times`` (M,) [s] (or M+1 with the
    start's 0) the spline is in time. Either way the sampled trajectory is then uniformly
    time-scaled (t -> c t, c >= 1) until every sample respects ``v_max``/``a_max`` per axis.
    Returns the buffer (K, 3, n) of absolute positions if ``start`` (n,) is given, else relative.
    """
    from scipy.interpolate import CubicSpline  # here, not at import: motion.control loads without scipy

    P = np.asarray(points, dtype=float)
    if P.ndim != 2 or P.shape[0] < 1:
        raise TrajectoryError(f"contour points must be (M, n), got shape {P.shape}")
    if not np.all(np.isfinite(P)):
        raise TrajectoryError("contour points must be finite")
    n = P.shape[1]
    v_max = _vec(v_max, n, "v_max")
    a_max = _vec(a_max, n, "a_max")
    prepend = not np.allclose(P[0], 0.0, atol=1e-12)
    if prepend:
        P = np.vstack([np.zeros(n), P])
    if times is not None:
        tk = np.asarray(times, dtype=float)
        if prepend and tk.shape == (P.shape[0] - 1,):
            tk = np.concatenate([[0.0], tk])
        if tk.shape != (P.shape[0],) or np.any(np.diff(tk) <= 0):
            raise TrajectoryError("contour times must be strictly increasing, one per point [s]")
        tk = tk - tk[0]
        spline = CubicSpline(tk, P, axis=0, bc_type="clamped")
        c = 1.0
        for _ in range(4):
            T = tk[-1] * c
            K = int(math.ceil(T / period - 1e-9)) + 1
            tt = np.minimum(np.arange(K) * period, T) / c
            q = spline(tt)
            qd = spline(tt, 1) / c
            qdd = spline(tt, 2) / (c * c)
            r = max(float(np.max(np.abs(qd) / v_max)), math.sqrt(float(np.max(np.abs(qdd) / a_max))))
            if r <= 1.0 + 1e-9:
                break
            c *= r * 1.002
    else:
        seg = np.max(np.abs(np.diff(P, axis=0)) / v_max, axis=1)
        if np.any(seg <= 1e-12):
            raise TrajectoryError("contour has repeated support points")
        uk = np.concatenate([[0.0], np.cumsum(seg)])
        spline = CubicSpline(uk, P, axis=0, bc_type="natural")
        U = float(uk[-1])
        # |dq/du| <~ v_max, so du/dt <= 1 roughly respects v; d2u/dt2 from the a limits
        am0 = float(np.min(a_max / v_max))
        vm, am = 1.0, am0
        for _ in range(6):
            _, _, _, T = _trapezoid_law(U, vm, am, np.zeros(1))
            K = int(math.ceil(T / period - 1e-9)) + 1
            tt = np.arange(K) * period
            u, ud, udd, _ = _trapezoid_law(U, vm, am, tt)
            s1 = spline(u, 1)
            q = spline(u)
            qd = s1 * ud[:, None]
            qdd = spline(u, 2) * (ud * ud)[:, None] + s1 * udd[:, None]
            rv = float(np.max(np.abs(qd) / v_max))
            ra = float(np.max(np.abs(qdd) / a_max))
            r = max(rv, math.sqrt(ra))
            if r <= 1.0 + 1e-9:
                break
            c = r * 1.002       # uniform time scaling by c: v / c, a / c^2
            vm, am = vm / c, am / (c * c)
        q[-1] = P[-1]
    buf = np.empty((len(q), 3, n))
    buf[:, 0] = q
    buf[:, 1] = qd
    buf[:, 2] = qdd
    buf[-1, 1:] = 0.0
    if start is not None:
        buf[:, 0] += np.asarray(start, dtype=float)
    return buf


def gear_buffer(start, target, v_max, a_max, j_max, resolution, period: float,
                kind: str = "trapezoid") -> np.ndarray:
    """The paper's electronic gear (section 4, eq. 4) as a buffer (K, 3, n), from
    :func:`motion.gear.gear_trajectory`: master = the axis with the largest path difference in
    its joint units (eq. 3, rad and m side by side as the paper writes it, not encoder counts),
    slaves geared by the ratio array delta_i / delta_MA, the master advancing in whole counts of
    its own encoder along a 1-axis ``kind`` profile whose limits keep every slave inside its own,
    each slave rounded to whole counts of its encoder; the reference lies on the straight
    joint-space line (to the counts) and ends exactly at the target."""
    from motion.gear import gear_trajectory
    from motion.profiles import ProfileError

    try:
        jt = gear_trajectory(start, target, resolution, v_max, a_max, j_max, kind=kind, dt=period)
    except ProfileError as exc:
        raise TrajectoryError(f"gear: {exc.message}", path=exc.path) from exc
    return _jt_buffer(jt)


def check_buffer_limits(buf: np.ndarray, v_max, a_max, slack: float = 1.05) -> tuple[int, str, float, float] | None:
    """First (axis, kind, value, limit) where |qd| > slack v_max or |qdd| > slack a_max, else None."""
    n = buf.shape[2]
    v_max = _vec(v_max, n, "v_max")
    a_max = _vec(a_max, n, "a_max")
    vpk = np.max(np.abs(buf[:, 1]), axis=0)
    apk = np.max(np.abs(buf[:, 2]), axis=0)
    for i in range(n):
        if vpk[i] > slack * v_max[i]:
            return i, "velocity", float(vpk[i]), float(v_max[i])
        if apk[i] > slack * a_max[i]:
            return i, "acceleration", float(apk[i]), float(a_max[i])
    return None
