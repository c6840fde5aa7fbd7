"""A free motion over the masonry with the lift phase-synchronised to the swing (issue 18).

:func:`motion.blend_clear.held_segment` keeps the masonry clear by giving the lift (d2) its own
profile (up to rest at a clear height, held, down) over the other joints' time-synchronised
segment; where the other joints reach the masonry before the lift is up, or are still over it
when the lift must start down, the whole motion is made longer (all joints slower) until they
are not. That is not time-optimal: the swing is slowed everywhere to wait for the lift at one
place.

:func:`phased_segment` keeps the other four joints on their own time-optimal segment (ruckig,
time-synchronised among themselves) and moves the lift over it as early (up) and as late
(down) as its limits allow; only where the swing would reach the masonry before the lift is
above it does the swing wait, and only there: the four joints' segment is split at a via state
(their own state on the fast segment, moving) just before the masonry, the part before it
given the time the lift needs to be up (ruckig's ``minimum_duration``), the part after it run
as fast as before. Likewise at the end: the lift starts down as soon as every floor still ahead
is below its descent (it may start down while still over the masonry where the floor under the
rest of the path is low enough), and the four joints' tail after the masonry is stretched to
the end of the lift's descent only where the descent is the longer. The motion is continuous
in position, velocity and acceleration (each piece is a ruckig segment starting in the state
the previous one ends in; the lift's pieces meet at rest), within the limits given. It is
checked against the masonry along its samples by the caller (:meth:`Masonry.violation`), so the
guarantee is the one of :func:`motion.blend_clear.clear_segment`; where it does not clear, the
caller falls back to the held-height motion.

The floor is taken along the four joints' path with the lift at its held height (the plan
position hardly depends on d2: the gripper stays near vertical), and turned into the least lift
position at each sample through the pantograph's gain k (tool height = pivot_z + k d2 + the
wrist's). Units: m, rad, s; arm base frame.
"""
from __future__ import annotations

import numpy as np

from motion.blend import State, segment
from motion.profiles import JointTrajectory, ProfileError, concatenate

LIFT = 1  # the lift joint d2
LEAD = 0.02  # [s] the swing's via state this far before the first (after the last) floor sample


def lift_requirement(arm, masonry, hs: JointTrajectory, d2_hold: float, margin: float,
                     step: int = 5) -> tuple[np.ndarray, np.ndarray]:
    """(times (M,) [s], the least lift position (M,) [m], -inf where no masonry is under the
    held box) along the four joints' segment ``hs`` (its columns the joints other than the lift)
    with the lift at ``d2_hold``."""
    from motion.pickplace import tool_yaw  # noqa: PLC0415 (pickplace imports the blends)

    k = np.r_[np.arange(0, len(hs.t), step), len(hs.t) - 1]
    n = hs.q.shape[1] + 1
    H = [i for i in range(n) if i != LIFT]
    q = np.empty((k.size, n))
    q[:, H] = hs.q[k]
    q[:, LIFT] = d2_hold
    T = arm.forward_batch(q)
    g = masonry.floor(T[:, :3, 3], tool_yaw(T), floor_below=1.0)
    req = np.where(np.isfinite(g), d2_hold + (g + margin - T[:, 2, 3]) / arm.k, -np.inf)
    return hs.t[k], req


def _rise_time(up: JointTrajectory, x: np.ndarray) -> np.ndarray:
    """(M,) the first time [s] from which the rising lift ``up`` stays at or above ``x`` (M,)."""
    u = up.q[:, 0]
    tail_min = np.minimum.accumulate(u[::-1])[::-1]  # the least position from each sample on
    i = np.searchsorted(tail_min, x - 1e-12, side="left")  # tail_min is non-decreasing
    return up.t[np.minimum(i, len(up.t) - 1)] + np.where(i >= len(up.t), np.inf, 0.0)


def _fall_time(down: JointTrajectory, x: np.ndarray) -> np.ndarray:
    """(M,) the last time [s] up to which the descending lift ``down`` stays at or above ``x``."""
    w = down.q[:, 0]
    head_min = np.minimum.accumulate(w)  # non-increasing
    i = np.searchsorted(-head_min, -x + 1e-12, side="right")  # samples with head_min >= x
    return np.where(i <= 0, -np.inf, down.t[np.maximum(i - 1, 0)])


def _piece(a: State, b: State, v, am, jm, dt: float, min_T: float | None = None) -> JointTrajectory:
    return segment(a, b, v, am, jm, dt=dt, min_duration=min_T)


def _state(tr: JointTrajectory, i: int) -> State:
    return State(tr.q[i].copy(), tr.qd[i].copy(), tr.qdd[i].copy())


VIA_CANDIDATES = 5  # via states tried for a split (ruckig's minimum duration may land in a blocked interval)


def _candidates(i0: int, i1: int) -> list[int]:
    """Up to VIA_CANDIDATES sample indices from ``i1`` back to ``i0`` (the nearest to the
    masonry first) for the tail, or from ``i0`` on for the head: evenly spread, distinct."""
    if i1 <= i0:
        return [i0]
    return sorted({int(round(x)) for x in np.linspace(i0, i1, VIA_CANDIDATES)})


def _best(options: list[JointTrajectory | None]) -> JointTrajectory:
    ok = [o for o in options if o is not None]
    if not ok:
        raise ProfileError("no via state splits the swing", path="lift")
    return min(ok, key=lambda o: o.duration)


def _head_wait(hs, i, aH, bH, vh, ah, jh, dt, late) -> JointTrajectory | None:
    """``hs`` split at sample ``i``: the part before it ``late`` [s] longer, the rest as fast."""
    try:
        mid = _state(hs, i)
        head = _piece(aH, mid, vh, ah, jh, dt, min_T=float(hs.t[i]) + late)
        return concatenate([head, _piece(mid, bH, vh, ah, jh, dt)], dt)
    except ProfileError:
        return None


def _tail_wait(hs, i, bH, vh, ah, jh, dt, T) -> JointTrajectory | None:
    """``hs`` kept up to sample ``i``, its rest taking what is left of ``T`` [s] (at least)."""
    try:
        mid = _state(hs, i)
        head = JointTrajectory(hs.t[:i + 1], hs.q[:i + 1], hs.qd[:i + 1], hs.qdd[:i + 1])
        return concatenate([head, _piece(mid, bH, vh, ah, jh, dt, min_T=T - float(hs.t[i]))], dt)
    except ProfileError:
        return None


def phased_segment(arm, a: State, b: State, v_max, a_max, j_max, *, dt: float, masonry, z_hold: float,
                   lift_pieces, margin: float, kind: str) -> JointTrajectory:
    """The free motion a -> b with the lift rising to rest at the tool height ``z_hold`` [m] (or
    higher, where the swing's own path passes higher masonry) and descending from it,
    phase-synchronised to the other joints' fast segment (module docstring); ``lift_pieces``
    (z_hold) -> (d2 held, rise, descent) (:func:`motion.blend_clear.lift_pieces`). Raises
    ProfileError where no such motion exists (the caller falls back)."""
    v = np.broadcast_to(np.asarray(v_max, float), a.q.shape)
    am = np.broadcast_to(np.asarray(a_max, float), a.q.shape)
    jm = np.broadcast_to(np.asarray(j_max, float), a.q.shape)
    L = LIFT
    H = [i for i in range(a.q.size) if i != L]
    vh, ah, jh = v[H], am[H], jm[H]
    aH, bH = State(a.q[H], a.qd[H], a.qdd[H]), State(b.q[H], b.qd[H], b.qdd[H])
    hs = _piece(aH, bH, vh, ah, jh, dt)
    d2_hold, up, down = lift_pieces(z_hold)
    t, req = lift_requirement(arm, masonry, hs, d2_hold, margin)
    top = float(req.max(initial=-np.inf))
    if top > d2_hold + 1e-9:  # the swing's own path passes higher masonry than the plain blend's
        d2_hold, up, down = lift_pieces(z_hold + arm.k * (top - d2_hold) + 1e-4)
        t, req = lift_requirement(arm, masonry, hs, d2_hold, margin)
        if float(req.max(initial=-np.inf)) > d2_hold + 1e-9:
            raise ProfileError("the held height is below the masonry's floor", path="lift")
    on = np.isfinite(req)
    # 1. the rise: where the swing reaches a floor before the lift is above it, it waits there
    wait = np.where(on, _rise_time(up, req) - t, -np.inf)
    late = float(wait.max(initial=-np.inf))
    if late > 0:
        first = int(np.flatnonzero(wait > 0)[0])
        tv = max(float(t[first]) - LEAD, 0.0)
        i = int(np.searchsorted(hs.t, tv))
        if i <= 1:  # over the masonry from the start: the swing starts when the lift is up
            hs = _piece(aH, bH, vh, ah, jh, dt, min_T=hs.duration + late)
        else:
            hs = _best([_head_wait(hs, j, aH, bH, vh, ah, jh, dt, late) for j in _candidates(1, i)])
        t, req = lift_requirement(arm, masonry, hs, d2_hold, margin)
        on = np.isfinite(req)
        if np.any(on & (_rise_time(up, req) > t + 1e-9)):
            raise ProfileError("the swing still reaches the masonry before the lift", path="lift")
    # 2. the descent: as soon as every floor ahead is below it, but not before the lift is up
    start = np.where(on, t - _fall_time(down, req), -np.inf)
    t_down = max(float(start.max(initial=-np.inf)), up.duration)
    T = t_down + down.duration
    if T > hs.duration + 1e-9:
        # the swing's tail after the masonry takes the time the lift's descent needs
        last = int(np.flatnonzero(on)[-1]) if on.any() else 0
        tv = min(float(t[last]) + LEAD, hs.duration)
        i = int(np.searchsorted(hs.t, tv))
        if i >= len(hs.t) - 2:
            raise ProfileError("the swing ends over the masonry", path="lift")
        hs = _best([_tail_wait(hs, j, bH, vh, ah, jh, dt, T) for j in _candidates(i, len(hs.t) - 2)])
    return lift_over_swing(a, b, hs, up, down, d2_hold, kind)


def lift_over_swing(a: State, b: State, hs: JointTrajectory, up: JointTrajectory, down: JointTrajectory,
                    d2_hold: float, kind: str) -> JointTrajectory:
    """The free motion a -> b whose other joints follow ``hs`` (their trajectory, the lift's column
    left out) while the lift follows ``up`` (from ``a``'s to ``d2_hold`` [m], at rest there) from
    the start, holds, and follows ``down`` (to ``b``'s) so as to end with ``hs``; the ends are
    ``a``'s and ``b``'s states exactly."""
    L, H = LIFT, [i for i in range(a.q.size) if i != LIFT]
    tt = hs.t
    t_down = hs.duration - down.duration
    q = np.empty((tt.size, a.q.size))
    qd, qdd = np.empty_like(q), np.empty_like(q)
    q[:, H], qd[:, H], qdd[:, H] = hs.q, hs.qd, hs.qdd
    for col, src in ((q, "q"), (qd, "qd"), (qdd, "qdd")):
        u, w = getattr(up, src)[:, 0], getattr(down, src)[:, 0]
        hold = d2_hold if src == "q" else 0.0
        col[:, L] = np.where(tt <= up.duration, np.interp(tt, up.t, u),
                             np.where(tt >= t_down, np.interp(tt - t_down, down.t, w), hold))
    q[0], qd[0], qdd[0] = a.q, a.qd, a.qdd
    q[-1], qd[-1], qdd[-1] = b.q, b.qd, b.qdd
    return JointTrajectory(tt, q, qd, qdd, kind=kind)
