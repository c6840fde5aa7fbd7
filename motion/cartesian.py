"""Linear Cartesian paths of the arm (the paper's trajectory planner, section 3.1).

1. Support points by linear interpolation along the operational path: position linear,
   orientation by slerp, timed by a speed profile along the path (a jerk-limited 1-axis
   ruckig profile of the path fraction u in [0, 1] under linear and angular speed,
   acceleration and jerk limits), one support point every ``support_dt`` [s].
2. Conversion to joint space either by the closed-form inverse kinematics at each support
   point (:func:`to_joints_ik`) or by RMRC (:func:`to_joints_rmrc`):
   ``dq = J^+(q_k) dx`` with the paper's drift correction ``dx = x_d(t_{k+1}) - dk(q_k)``
   (the error is taken against the forward kinematics of the current joints, not the
   previous desired point, so integration errors do not accumulate). J is the (6, 5) geometric
   Jacobian; J^+ its least-squares inverse (the paper's J^-1 for a 5-axis arm). Each point
   after the start is handed over with its own residual taken out (one Newton step), so the
   points lie on the path from the first step on (no lag that sets in there).
3. The joint support points are interpolated by a clamped cubic spline (scipy ``CubicSpline``:
   the controller's contouring mode) and sampled at the servo period. The blended cycle's
   lines (:func:`moving_line`) also put knots at their arc profile's jerk switches
   (:func:`arc_knots`), so the spline's jerk follows the profile's without ringing.
4. :func:`path_deviation` evaluates the executed path by forward kinematics at the servo rate:
   distance to the ideal straight line [m], to the ideal point at the same time [m], and the
   orientation error [rad].

A 5-axis arm reaches only orientations whose roll axis lies in the arm's vertical plane; a
line keeps them reachable when the gripper stays vertical (brick handling: orientation
Rz(yaw) M, slerp stays of that form) or when theta1 does not change. Other lines raise
``UnreachableError`` at the first support point that leaves the reachable set.

Units: m, rad, s; poses (4, 4) in the arm base frame. scipy (``CubicSpline``, ``Rotation``) is
imported where first used: a process that only checks cycle parameters (the batch's and the
API's job-option checks import :mod:`motion.pickplace`) does not pay its import (~0.5 s of CPU).
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from motion.arm import Arm
from motion.errors import UnreachableError
from motion.profiles import DEFAULT_DT, JointTrajectory, Profile, ProfileError, SplineSupport, plan, sample_times

try:  # the gufunc np.linalg.solve calls (numpy 2.x; private): see _solve
    from numpy.linalg._umath_linalg import solve1 as _solve1
except ImportError:  # a numpy without it: the public wrapper, same numbers, slower
    _solve1 = None

DEFAULT_SUPPORT_DT = 0.01  # [s] support-point interval (100 points per second of motion)
MAX_RETIME = 4  # slow-down iterations when a joint limit would be exceeded


@dataclass(frozen=True)
class CartesianLimits:
    """Speed limits along a Cartesian path."""

    v: float = 0.25  # [m/s] tool-point speed
    a: float = 0.5  # [m/s^2]
    j: float = 2.5  # [m/s^3]
    omega: float = 0.6  # [rad/s] tool angular speed
    alpha: float = 1.2  # [rad/s^2]
    zeta: float = 6.0  # [rad/s^3] angular jerk


@dataclass(frozen=True, eq=False)
class SupportPoints:
    """Timed poses along the line: ``t`` (K,) [s], ``u`` (K,) path fraction, ``T`` (K, 4, 4)."""

    t: np.ndarray
    u: np.ndarray
    T: np.ndarray
    T0: np.ndarray
    T1: np.ndarray
    profile: Profile | None = None  # u(t) as planned (None for a zero-length move)

    def u_at(self, t) -> np.ndarray:
        """Path fraction at times t [s] from the planned profile."""
        if self.profile is None:
            return np.zeros(np.size(t))
        return self.profile.evaluate(t)[0][:, 0]

    @property
    def duration(self) -> float:
        return float(self.t[-1])


@dataclass(frozen=True, eq=False)
class CartesianMove:
    """A linear move converted to joint space: the support points, their joint values
    (K, 5), the contouring trajectory at the servo rate, the method and the time scale applied
    to respect the joint limits (1 = the Cartesian profile as planned)."""

    support: SupportPoints
    q_support: np.ndarray
    trajectory: JointTrajectory
    method: str
    time_scale: float

    @property
    def duration(self) -> float:
        return self.trajectory.duration


def interpolate_poses(T0: np.ndarray, T1: np.ndarray, u: np.ndarray) -> np.ndarray:
    """Poses (len(u), 4, 4) along the line T0 -> T1: position linear, orientation slerp."""
    from scipy.spatial.transform import Rotation, Slerp  # scipy on first use (module docstring)

    u = np.asarray(u, dtype=float)
    rots = Rotation.from_matrix(np.stack([T0[:3, :3], T1[:3, :3]]))
    R = Slerp([0.0, 1.0], rots)(np.clip(u, 0.0, 1.0)).as_matrix()
    T = np.zeros((u.size, 4, 4))
    T[:, :3, :3] = R
    T[:, :3, 3] = T0[:3, 3] + u[:, None] * (T1[:3, 3] - T0[:3, 3])
    T[:, 3, 3] = 1.0
    return T


def _angle(T0: np.ndarray, T1: np.ndarray) -> float:
    from scipy.spatial.transform import Rotation

    return float(np.linalg.norm(Rotation.from_matrix(T1[:3, :3] @ T0[:3, :3].T).as_rotvec()))


def support_points(T0, T1, limits: CartesianLimits = CartesianLimits(), *,
                   support_dt: float = DEFAULT_SUPPORT_DT, time_scale: float = 1.0) -> SupportPoints:
    """Support points along the line T0 -> T1 every ``support_dt`` [s] (the last exactly at
    the end), timed by a jerk-limited profile under ``limits``, slowed by ``time_scale`` >= 1."""
    T0 = np.asarray(T0, dtype=float)
    T1 = np.asarray(T1, dtype=float)
    if T0.shape != (4, 4) or T1.shape != (4, 4):
        raise ProfileError(f"poses must be (4, 4) matrices, got {T0.shape} and {T1.shape}")
    if not (np.all(np.isfinite(T0)) and np.all(np.isfinite(T1))):
        raise ProfileError("poses must be finite")
    dist = float(np.linalg.norm(T1[:3, 3] - T0[:3, 3]))
    ang = _angle(T0, T1)
    if dist < 1e-12 and ang < 1e-12:
        return SupportPoints(np.zeros(1), np.zeros(1), T0[None].copy(), T0, T1)
    # path fraction u in [0, 1]: the tightest of the linear and angular limits
    cand = []
    for length, (v, a, j) in ((dist, (limits.v, limits.a, limits.j)), (ang, (limits.omega, limits.alpha, limits.zeta))):
        if length > 1e-12:
            cand.append((v / length, a / length, j / length))
    uv, ua, uj = (min(c[i] for c in cand) for i in range(3))
    s = time_scale
    prof = plan([0.0], [1.0], [uv / s], [ua / s ** 2], [uj / s ** 3], kind="scurve", sync="time")
    t = _knot_times(prof, support_dt)
    u = prof.evaluate(t)[0][:, 0]
    u[-1] = 1.0
    return SupportPoints(t, u, interpolate_poses(T0, T1, u), T0, T1, prof)


def _knot_times(prof: Profile, support_dt: float) -> np.ndarray:
    """Support times [s] of a 1-axis profile: every ``support_dt`` and at each jerk switch
    (grid points closer than half a ``support_dt`` to a switch or the end left out), as
    :func:`arc_knots` puts them: a spline with knots on the regular grid alone cuts across the
    jerk steps and its jerk rings there (~20 % over the profile's)."""
    T = float(prof.duration)
    sw = np.asarray(prof.t0[0, 1:7], dtype=float)
    sw = np.unique(sw[(sw > 1e-9) & (sw < T - 1e-9)])
    grid = sample_times(T, support_dt)
    inner = grid[1:-1]
    ends = np.append(sw, T)
    inner = inner[np.min(np.abs(inner[:, None] - ends[None, :]), axis=1) >= 0.5 * support_dt]
    sw = sw[np.concatenate([[True], np.diff(sw) >= 0.5 * support_dt])] if sw.size else sw
    sw = sw[(sw >= 0.5 * support_dt) & (sw <= T - 0.5 * support_dt)]
    return np.unique(np.concatenate([[0.0], inner, sw, [T]]))


def to_joints_ik(arm: Arm, sp: SupportPoints) -> np.ndarray:
    """Closed-form IK at every support point -> (K, 5). Raises UnreachableError naming the point."""
    q, ok = arm.inverse_batch(sp.T)
    if not ok.all():
        k = int(np.flatnonzero(~ok)[0])
        try:
            arm.inverse(sp.T[k])
        except UnreachableError as exc:
            raise UnreachableError(f"support point {k} (t = {sp.t[k]:.3f} s): {exc.message}",
                                   reason=exc.reason, path=f"support[{k}]") from exc
        raise UnreachableError(f"support point {k} unreachable", path=f"support[{k}]")
    return _unwrap(q)


def _unwrap(q: np.ndarray) -> np.ndarray:
    """Keep theta1/theta5 continuous along a path (no 2 pi jumps between support points)."""
    q = q.copy()
    for i in (0, 4):
        q[:, i] = np.unwrap(q[:, i])
    return q


def pose_error(T_d: np.ndarray, T: np.ndarray) -> np.ndarray:
    """6-vector [p_d - p; rotvec(R_d R^T)] [m, rad] in the base frame."""
    dx = np.empty(6)
    dx[:3] = T_d[:3, 3] - T[:3, 3]
    Em = T_d[:3, :3] @ T[:3, :3].T
    E = Em.tolist()  # (its elements as floats: the same arithmetic, without numpy's scalar indexing)
    w = 0.5 * np.array([E[2][1] - E[1][2], E[0][2] - E[2][0], E[1][0] - E[0][1]])
    sn = math.sqrt(float(w @ w))  # sin(angle)
    cs = 0.5 * (E[0][0] + E[1][1] + E[2][2] - 1.0)  # cos(angle)
    if cs < -0.9:  # near a half turn the skew part loses the axis: use scipy's robust log
        from scipy.spatial.transform import Rotation

        dx[3:] = Rotation.from_matrix(Em).as_rotvec()
    else:
        dx[3:] = w * (math.atan2(sn, cs) / sn if sn > 1e-12 else 1.0)
    return dx


def _solve(A: np.ndarray, b: np.ndarray) -> np.ndarray:
    """``np.linalg.solve(A, b)`` for a (n, n) float matrix and a (n,) vector: the same LAPACK
    gufunc called without the wrapper's checks (a quarter of the time, in RMRC's inner loop);
    where it gives no finite answer (singular A), ``np.linalg.solve`` itself (it raises). Call it
    under ``np.errstate(invalid="ignore", divide="ignore")`` (as :func:`to_joints_rmrc` does):
    the gufunc flags a singular A as numpy's floating-point errors."""
    if _solve1 is None:
        return np.linalg.solve(A, b)
    x = _solve1(A, b, signature="dd->d")
    if not np.isfinite(x).all():
        return np.linalg.solve(A, b)
    return x


def to_joints_rmrc(arm: Arm, sp: SupportPoints, q0=None, *, correct: bool = True) -> np.ndarray:
    """RMRC conversion -> (K, 5): q_{k+1} = q_k + J^+(q_k) dx_k.

    With ``correct`` (the paper's form) dx_k = x_d(t_{k+1}) - dk(q_k); without, the open-loop
    increment x_d(t_{k+1}) - x_d(t_k) (drifts; kept for comparison). q0 defaults to IK(T0).

    With ``correct``, the joints returned for support points 1..K-1 are the RMRC states with
    their own residual r_k = x_d(t_k) - dk(q_k) taken out, ``q_k + J^+(q_k) r_k`` (one Newton
    step, with the forward kinematics and Jacobian the next RMRC step evaluates at q_k anyway;
    the integration itself runs on as above). Without it the drift-corrected RMRC trails the
    path by its linearisation error, a bias of second order in the step (~6 urad of the wrist
    pitch at 0.26 m/s and 10 ms) that is zero at the exact start and there from the first step
    on: a line entered at speed got a kink at its first support point, which the cubic spline
    through the points turned into a jerk spike ~ bias / dt^3 over the first interval (5-6 x
    the wrist's jerk limit for the band's lines at 0.7 m/s^2, 4.5 m/s^3; growing as the
    support interval shrinks). The start ``q[0]`` is kept as given (the joints the line
    continues from).
    """
    K = len(sp.t)
    q = np.empty((K, 5))
    q[0] = arm.inverse(sp.T[0]) if q0 is None else np.asarray(q0, dtype=float)
    out = q.copy() if correct else q
    with np.errstate(invalid="ignore", divide="ignore", over="ignore", under="ignore"):
        for k in range(K):
            qk = q[k].tolist()  # (five floats: what forward and jacobian take q as)
            Fk = arm.forward(qk)
            J = arm.jacobian_at(qk, Fk)  # (the pose forward gave: not worked out twice)
            JT = J.T
            A = JT @ J  # least squares (J has full column rank 5)
            if correct and k > 0:
                out[k] = q[k] + _solve(A, JT @ pose_error(sp.T[k], Fk))
            if k == K - 1:
                break
            Tk = Fk if correct else sp.T[k]
            dx = pose_error(sp.T[k + 1], Tk)
            q[k + 1] = q[k] + _solve(A, JT @ dx)
    q = out
    lo, hi = arm.joint_limits[:, 0], arm.joint_limits[:, 1]
    bad = np.flatnonzero(np.any((q < lo - 1e-9) | (q > hi + 1e-9), axis=1))
    if bad.size:
        k = int(bad[0])
        raise UnreachableError(f"RMRC support point {k} leaves the joint range", reason="joint_limit",
                               path=f"support[{k}]")
    return q


def contour(t_support: np.ndarray, q_support: np.ndarray, dt: float = DEFAULT_DT,
            kind: str = "contour") -> JointTrajectory:
    """Clamped cubic spline (zero end velocities) through joint support points, sampled at dt."""
    t_support = np.asarray(t_support, dtype=float)
    q_support = np.asarray(q_support, dtype=float)
    if len(t_support) < 2:
        z = np.zeros_like(q_support[:1])
        return JointTrajectory(np.zeros(1), q_support[:1].copy(), z, z.copy(), kind=kind)
    from scipy.interpolate import CubicSpline

    cs = CubicSpline(t_support, q_support, axis=0, bc_type="clamped")
    t = sample_times(float(t_support[-1]), dt)
    q = cs(t)
    q[-1] = q_support[-1]
    qd = cs(t, 1)
    qdd = cs(t, 2)
    qd[-1] = 0.0
    z = np.zeros(q_support.shape[1])
    return JointTrajectory(t, q, qd, qdd, kind=kind, support=SplineSupport(t_support, q_support, z, z.copy()))


def joint_limit_ratio(arm: Arm, tr: JointTrajectory, dt: float) -> float:
    """The uniform time scale a sampled trajectory needs to keep every joint's speed,
    acceleration and jerk limits: max of |qd| / v_max, sqrt(|qdd| / a_max) and
    cbrt(|jerk| / j_max), the jerk sampled as the change of acceleration per ``dt`` [s]
    (the servo loop's view of it). <= 1 where the trajectory is within all three."""
    jerk = np.abs(np.diff(tr.qdd, axis=0)) / dt if len(tr.t) > 1 else np.zeros((1, tr.qdd.shape[1]))
    return max(float(np.max(np.abs(tr.qd) / arm.v_max)), math.sqrt(float(np.max(np.abs(tr.qdd) / arm.a_max))),
               float(np.max(jerk / arm.j_max)) ** (1.0 / 3.0))


def linear_move(arm: Arm, T0, T1, limits: CartesianLimits = CartesianLimits(), *, method: str = "ik",
                q0=None, support_dt: float = DEFAULT_SUPPORT_DT, dt: float = DEFAULT_DT) -> CartesianMove:
    """A linear Cartesian move T0 -> T1 as a contouring joint trajectory.

    method ``"ik"`` (closed form per support point) or ``"rmrc"``. The Cartesian profile is
    slowed (uniform time scaling) until every sample respects the arm's joint velocity,
    acceleration and jerk limits (:func:`joint_limit_ratio`). Raises UnreachableError / ProfileError.
    """
    if method not in ("ik", "rmrc"):
        raise ProfileError(f"unknown conversion method {method!r} (ik or rmrc)", path="method")
    scale = 1.0
    for _ in range(MAX_RETIME + 1):
        sp = support_points(T0, T1, limits, support_dt=support_dt, time_scale=scale)
        qs = to_joints_ik(arm, sp) if method == "ik" else to_joints_rmrc(arm, sp, q0)
        if q0 is not None and method == "ik":
            q0a = np.asarray(q0, dtype=float)
            for i in (0, 4):  # continue from the caller's branch of the angle
                qs[:, i] += 2 * math.pi * np.round((q0a[i] - qs[0, i]) / (2 * math.pi))
        tr = contour(sp.t, qs, dt, kind=f"linear/{method}")
        ratio = joint_limit_ratio(arm, tr, dt)
        if ratio <= 1.0:
            return CartesianMove(sp, qs, tr, method, scale)
        scale *= ratio * 1.02
    raise ProfileError("could not time the Cartesian move within the joint limits")


def path_deviation(arm: Arm, traj: JointTrajectory, sp: SupportPoints) -> dict[str, float]:
    """Evaluate the executed joint path by FK at every sample against the ideal line.

    Returns ``line`` [m] (max distance of the tool point from the straight segment),
    ``tracking`` [m] (max distance from the ideal point at the same time, the support profile
    interpolated in time), ``orientation`` [rad] (max angle from the ideal orientation).
    """
    T = arm.forward_batch(traj.q)
    P = T[:, :3, 3]
    p0, p1 = sp.T0[:3, 3], sp.T1[:3, 3]
    d = p1 - p0
    L2 = float(d @ d)
    if L2 > 0:
        s = np.clip((P - p0) @ d / L2, 0.0, 1.0)
        line = np.linalg.norm(P - (p0 + s[:, None] * d), axis=1)
    else:
        line = np.linalg.norm(P - p0, axis=1)
    u = sp.u_at(traj.t)
    Td = interpolate_poses(sp.T0, sp.T1, u)
    tracking = np.linalg.norm(P - Td[:, :3, 3], axis=1)
    Rerr = np.einsum("nij,nkj->nik", Td[:, :3, :3], T[:, :3, :3])
    cosang = np.clip((np.trace(Rerr, axis1=1, axis2=2) - 1.0) / 2.0, -1.0, 1.0)
    return {"line": float(line.max()), "tracking": float(tracking.max()),
            "orientation": float(np.arccos(cosang).max())}


# ------------------------------------------------------------------ lines with moving ends
def path_rate(arm: Arm, q: np.ndarray, xd: np.ndarray) -> np.ndarray:
    """Joint rates (5,) that give the tool twist ``xd`` (6,) [m/s; rad/s] at ``q``
    (least squares through the geometric Jacobian)."""
    J = arm.jacobian(q)
    return np.linalg.solve(J.T @ J, J.T @ np.asarray(xd, dtype=float))


def contour_between(t_support: np.ndarray, q_support: np.ndarray, qd0, qd1, dt: float = DEFAULT_DT,
                    kind: str = "contour") -> JointTrajectory:
    """Cubic spline through joint support points with the end velocities ``qd0``, ``qd1``
    (5,) [/s] (the clamped spline of :func:`contour` when both are zero), sampled at dt."""
    sup = SplineSupport(np.asarray(t_support, float), np.asarray(q_support, float), np.asarray(qd0, float),
                        np.asarray(qd1, float))
    cs = sup.spline()
    t = sample_times(float(t_support[-1]), dt)
    q, qd, qdd = cs(t), cs(t, 1), cs(t, 2)
    q[-1], qd[0], qd[-1] = q_support[-1], qd0, qd1
    return JointTrajectory(t, q, qd, qdd, kind=kind, support=sup)


def stopping_distance(v: float, a: float, j: float) -> float:
    """[m] the shortest jerk-limited stop from speed ``v`` [m/s] at zero acceleration under
    acceleration ``a`` [m/s^2] and jerk ``j`` [m/s^3] (also the shortest start to ``v``)."""
    if v <= a * a / j:
        return v * math.sqrt(v / j)
    return 0.5 * v * (v / a + a / j)


def start_time(d: float, v: float, a: float, j: float) -> float:
    """[s] the least time a line starting from rest (zero acceleration) under speed ``v``
    [m/s], acceleration ``a`` [m/s^2] and jerk ``j`` [m/s^3] needs to cover its first ``d``
    [m]: the fastest start (jerk ``j`` up to the acceleration, held, jerk down to ``v``, then
    ``v``). A line generated slower (:func:`moving_line` slowing for a joint's jerk) covers less
    in that time."""
    if d <= 0.0:
        return 0.0
    ap = min(a, math.sqrt(v * j))  # the peak acceleration (lower where v is reached first)
    t1 = ap / j
    t2 = max(v - ap * t1, 0.0) / ap  # at the peak acceleration
    v1 = 0.5 * j * t1 * t1
    s1 = j * t1 ** 3 / 6.0
    v2 = v1 + ap * t2
    s2 = s1 + v1 * t2 + 0.5 * ap * t2 * t2
    s3 = s2 + v2 * t1 + 0.5 * ap * t1 * t1 - j * t1 ** 3 / 6.0  # jerk down to v
    if d >= s3:
        return 2.0 * t1 + t2 + (d - s3) / v
    if d <= s1:
        return (6.0 * d / j) ** (1.0 / 3.0)

    def s_at(t: float) -> float:
        if t <= t1 + t2:
            u = t - t1
            return s1 + v1 * u + 0.5 * ap * u * u
        u = t - t1 - t2
        return s2 + v2 * u + 0.5 * ap * u * u - j * u ** 3 / 6.0

    lo, hi = t1, 2.0 * t1 + t2
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if s_at(mid) < d else (lo, mid)
    return hi


def reachable_speed(length: float, a: float, j: float) -> float:
    """[m/s] the highest speed from which a jerk-limited stop fits in ``length`` [m]."""
    lo, hi = 0.0, 1.0
    while stopping_distance(hi, a, j) < length:
        hi *= 2.0
    for _ in range(50):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if stopping_distance(mid, a, j) <= length else (lo, mid)
    return lo


def arc_knots(s0: float, s1: float, v0: float, v1: float, v_max: float, a_max: float, j_max: float,
              support_dt: float) -> tuple[np.ndarray, np.ndarray]:
    """The jerk-limited 1-axis (ruckig) profile of the arc length from ``s0`` [m] at ``v0``
    [m/s] to ``s1`` at ``v1`` (zero acceleration at both ends) under ``v_max``, ``a_max``
    [m/s^2], ``j_max`` [m/s^3], sampled as a line's support points: times (M,) [s] from 0 and
    arc lengths (M,) [m], one every ``support_dt`` [s] and one at each of the profile's jerk
    switches (the grid's points closer than half a ``support_dt`` to a switch or the end are
    left out).

    The arc length is piecewise cubic between the jerk switches and twice continuously
    differentiable, so a cubic spline with knots at the switches can follow it (exactly, with
    the exact end velocities); knots on the regular grid alone cut across the jerk steps, and
    the spline's third derivative rang there, some 20 % over the profile's jerk (the lift's
    jerk 1.1 x its limit where the line asks 0.9 x). Raises ProfileError when there is no
    profile (an end speed above ``v_max`` or that cannot be reached)."""
    from ruckig import InputParameter, Result, Ruckig, RuckigError, Trajectory  # noqa: PLC0415

    otg, inp, traj = Ruckig(1), InputParameter(1), Trajectory(1)
    inp.current_position, inp.current_velocity, inp.current_acceleration = [float(s0)], [float(v0)], [0.0]
    inp.target_position, inp.target_velocity, inp.target_acceleration = [float(s1)], [float(v1)], [0.0]
    inp.max_velocity, inp.max_acceleration, inp.max_jerk = [float(v_max)], [float(a_max)], [float(j_max)]
    if max(abs(v0), abs(v1)) > v_max * (1 + 1e-3):
        raise ProfileError("a line's end speed exceeds its speed limit", path="line")
    try:
        res = otg.calculate(inp, traj)
    except (RuckigError, RuntimeError, ValueError) as exc:
        raise ProfileError(f"ruckig rejected the line's profile: {' '.join(str(exc).split())[:200]}") from exc
    if res not in (Result.Working, Result.Finished):
        raise ProfileError(f"ruckig could not plan the line's profile: {res}")
    T = float(traj.duration)
    prof = traj.profiles[0][0]
    switches = np.cumsum([*prof.brake.t, *prof.t])
    switches = switches[(switches > 1e-9) & (switches < T - 1e-9)]
    inner = sample_times(T, support_dt)[1:-1]
    ends = np.append(switches, T)  # (and no sliver before the end)
    inner = inner[np.min(np.abs(inner[:, None] - ends[None, :]), axis=1) >= 0.5 * support_dt]
    t = np.unique(np.concatenate([[0.0], inner, switches, [T]]))
    sv = np.array([traj.at_time(tk)[0][0] for tk in t.tolist()])
    sv[0], sv[-1] = s0, s1
    return t, sv


def moving_line(arm: Arm, T0, T1, v0: float, v1: float, limits: CartesianLimits, *, q0=None,
                method: str = "rmrc", support_dt: float = DEFAULT_SUPPORT_DT, dt: float = DEFAULT_DT,
                settle: tuple[float, float, CartesianLimits] | None = None) -> tuple[CartesianMove, float]:
    """A straight line T0 -> T1 (translation; the orientation is T0's) entered at tool speed
    ``v0`` and left at ``v1`` [m/s] (0: at rest), speed along the line at most ``limits.v``,
    acceleration ``limits.a``, jerk ``limits.j`` (a jerk-limited 1-axis ruckig profile of the
    arc length). ``settle`` = (length [m], speed [m/s], limits): the line's last ``length``
    runs at that speed (it is reached at the start of the stretch, with zero acceleration there)
    and ends at ``v1`` under those limits: one profile, one spline, continuous in acceleration.

    Support points every ``support_dt`` are converted by RMRC (the paper's drift-corrected form;
    ``method="ik"``: closed form) and joined by a cubic spline whose end velocities are the
    joint rates of the end speeds, so the move can be chained into blended joint segments.
    Slowed uniformly (end speeds too) until the joint v/a/jerk limits hold (the jerk sampled as
    the change of acceleration per ``dt``: the tool's jerk maps onto the wrist pitch unevenly,
    up to ~1.3 x its limit at 4.5 m/s^3 close to the column). Returns the move and the
    time [s] at which the settle stretch begins (the duration without ``settle``)."""
    T0 = np.asarray(T0, dtype=float)
    T1 = np.asarray(T1, dtype=float).copy()
    T1[:3, :3] = T0[:3, :3]
    d = T1[:3, 3] - T0[:3, 3]
    L = float(np.linalg.norm(d))
    if L < 1e-9:
        raise ProfileError("a moving line needs a length > 0", path="line")
    e = d / L
    scale = 1.0
    for _ in range(MAX_RETIME + 2):
        c = scale

        def piece(s0, s1, va, vb, lim):
            vm = max(lim.v, va, vb) / c
            return arc_knots(s0, s1, va / c, vb / c, vm, lim.a / c ** 2, lim.j / c ** 3, support_dt)

        if settle is not None and 0 < settle[0] < L:
            ls, vs, lim_s = settle
            ta, sa = piece(0.0, L - ls, v0, vs, limits)
            tb, sb = piece(L - ls, L, vs, v1, lim_s)
            t_settle = float(ta[-1])
            ts = np.concatenate([ta, tb[1:] + t_settle])
            sv = np.concatenate([sa, sb[1:]])
        else:
            ts, sv = piece(0.0, L, v0, v1, limits)
            t_settle = float(ts[-1])
        if float(sv.min()) < -1e-7 or float(sv.max()) > L + 1e-7 or np.any(np.diff(sv) < -1e-9):
            raise ProfileError("the line's end speeds cannot be reached in its length without overshoot",
                               path="line")
        u = np.clip(sv / L, 0.0, 1.0)
        short = np.flatnonzero(np.diff(ts) < 0.5 * support_dt)  # no sliver intervals for the spline
        keep = np.ones(len(ts), dtype=bool)
        keep[short] = False
        keep[0] = keep[-1] = True
        ts, u = ts[keep], u[keep]
        u[-1] = 1.0
        Ts = interpolate_poses(T0, T1, u)
        sp = SupportPoints(ts, u, Ts, T0, T1)
        qs = to_joints_ik(arm, sp) if method == "ik" else to_joints_rmrc(arm, sp, q0)
        if q0 is not None and method == "ik":
            q0a = np.asarray(q0, dtype=float)
            for i in (0, 4):
                qs[:, i] += 2 * math.pi * np.round((q0a[i] - qs[0, i]) / (2 * math.pi))
        tw0 = np.concatenate([e * v0 / c, np.zeros(3)])
        tw1 = np.concatenate([e * v1 / c, np.zeros(3)])
        tr = contour_between(sp.t, qs, path_rate(arm, qs[0], tw0), path_rate(arm, qs[-1], tw1), dt,
                             kind=f"linear/{method}")
        ratio = joint_limit_ratio(arm, tr, dt)
        if ratio <= 1.0:
            return CartesianMove(sp, qs, tr, method, scale), t_settle
        scale *= ratio * 1.02
    raise ProfileError("could not time the line within the joint limits")
