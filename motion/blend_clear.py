"""Free motions that keep clear of the masonry: the held brick (or the open jaws) above every
laid brick it passes over (issue 18's safety fix).

A blended free motion (:func:`motion.blend.segment`, time-synchronised over all five joints)
starts moving down as soon as it leaves a line's top: a return from the place's band top to a
lower pick runs its jaws down into the course just laid beside the place, a transfer from the
mortar pass into a place above it comes in low over the place's neighbours (the garden wall's
exact check found 24 of its 246 cycles so, session 12). :func:`clear_segment` keeps the segment
where it clears the masonry; where it does not, the lift axis (d2: the tool's height is
``pivot_z + k d2`` plus the wrist's, the gripper vertical) gets its own profile within the
segment's time: up from the start state to rest at a height above everything the motion passes
over, held there, and down to the end state as late as the end allows (both jerk-limited,
ruckig, rest at the junctions), while the other four joints run their own time-synchronised
segment over the same duration (ruckig's ``minimum_duration``). The motion stays continuous in
position, velocity and acceleration, within the limits given. Where the lift's up and down do
not fit in the horizontal motion's time, or the sampled motion still dips below the masonry on
its way up or down, the duration grows (``GROW``) up to ``MAX_TRIES`` times; then ProfileError.

The held box is level, turned with the tool's yaw (:func:`motion.pickplace.tool_yaw`), its
centre the tool point (the held brick's centre; open jaws reach the brick's bed):
:meth:`Masonry.floor` is the least tool height at each sample, the highest top among the boxes
whose plan rectangle overlaps the held box's (grown by ``clearance``) plus the clearance and the
box's half height. Units: m, rad, s; arm base frame.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from motion.blend import State, segment
from motion.profiles import JointTrajectory, ProfileError

LIFT = 1  # the lift joint d2 (the tool's height rises with it, k > 0)
GROW = 1.15  # [-] duration factor per retry of a held-height motion
MAX_TRIES = 6
FLOOR_STEP = 5  # check every 5th servo sample (5 ms)
CLEAR_MARGIN = 0.002  # [m] held height above the highest floor the motion passes


def plan_overlap(P: np.ndarray, yaw: np.ndarray, h: np.ndarray, C: np.ndarray, E: np.ndarray,
                 Y: np.ndarray) -> np.ndarray:
    """(M, n) bool: the plan rectangles about ``P`` (M, >= 2), turned by ``yaw`` (M,), half
    extents ``h`` (>= 2,) overlap those about ``C`` (n, >= 2), ``Y`` (n,), ``E`` (n, >= 2)
    (separating axes)."""
    d = C[None, :, :2] - P[:, None, :2]  # (M, n, 2)
    ua = np.stack([np.cos(yaw), np.sin(yaw)], -1)[:, None, :]
    va = np.stack([-np.sin(yaw), np.cos(yaw)], -1)[:, None, :]
    ub = np.stack([np.cos(Y), np.sin(Y)], -1)[None]
    vb = np.stack([-np.sin(Y), np.cos(Y)], -1)[None]
    eb0, eb1 = E[None, :, 0], E[None, :, 1]
    hit = np.ones(d.shape[:2], bool)
    for ax in (ua, va, ub, vb):
        proj_d = np.abs((d * ax).sum(-1))
        ra = h[0] * np.abs((ua * ax).sum(-1)) + h[1] * np.abs((va * ax).sum(-1))
        rb = eb0 * np.abs((ub * ax).sum(-1)) + eb1 * np.abs((vb * ax).sum(-1))
        hit &= proj_d < ra + rb
    return hit


@dataclass(frozen=True, eq=False)
class Masonry:
    """The laid bricks a cycle's free motions keep above: box ``centres`` (n, 3), ``half``
    extents (n, 3), ``yaw`` (n,) in the arm base frame [m, rad]; ``held`` (along, across,
    height) [m] the brick in the gripper (the open jaws weighed as it); ``clearance`` [m] of the
    held box's bed and sides over the boxes."""

    centres: np.ndarray
    half: np.ndarray
    yaw: np.ndarray
    held: tuple[float, float, float]
    clearance: float = 0.010

    @staticmethod
    def in_frame(T_inv: np.ndarray, base_yaw: float, centres, half, yaw, held, clearance: float = 0.010
                 ) -> "Masonry":
        """The boxes given in the site frame (``centres`` (n, 3), ``half`` (n, 3), ``yaw`` (n,))
        turned into the arm base frame by ``T_inv`` (4, 4; site -> arm base) whose yaw in the
        site frame is ``base_yaw`` [rad]."""
        c = np.asarray(centres, float).reshape(-1, 3)
        ch = np.c_[c, np.ones(len(c))] @ np.asarray(T_inv, float).T
        return Masonry(ch[:, :3], np.asarray(half, float).reshape(-1, 3),
                       np.asarray(yaw, float).reshape(-1) - base_yaw, tuple(float(v) for v in held), float(clearance))

    def floor(self, P: np.ndarray, yaw: np.ndarray) -> np.ndarray:
        """(M,) the least tool height [m] at the tool points ``P`` (M, 3) with the held box's yaw
        ``yaw`` (M,) (-inf where no box is under it)."""
        out = np.full(len(P), -np.inf)
        if len(self.centres) == 0 or len(P) == 0:
            return out
        h = 0.5 * np.asarray(self.held, float) + self.clearance
        reach = float(np.hypot(h[0], h[1]) + np.hypot(self.half[:, 0], self.half[:, 1]).max())
        lo, hi = P[:, :2].min(axis=0) - reach, P[:, :2].max(axis=0) + reach
        near = np.flatnonzero(np.all((self.centres[:, :2] >= lo) & (self.centres[:, :2] <= hi), axis=1))
        if near.size == 0:
            return out
        C, E, Y = self.centres[near], self.half[near], self.yaw[near]
        hit = plan_overlap(P, yaw, h, C, E, Y)
        top = C[:, 2] + E[:, 2] + self.clearance + 0.5 * float(self.held[2])  # the held box's centre over a top
        return np.where(hit, top[None, :], -np.inf).max(axis=1, initial=-np.inf)

    def violation(self, arm, tr: JointTrajectory, step: int = FLOOR_STEP) -> tuple[float, np.ndarray, np.ndarray]:
        """(worst depth [m] of the tool below the floor (<= 0 where clear), the sampled times
        (M,) [s], the floor there (M,)) along ``tr``."""
        from motion.pickplace import tool_yaw  # noqa: PLC0415 (pickplace imports the blends)

        k = np.r_[np.arange(0, len(tr.t), step), len(tr.t) - 1]
        T = arm.forward_batch(tr.q[k])
        g = self.floor(T[:, :3, 3], tool_yaw(T))
        depth = g - T[:, 2, 3]
        return float(depth.max()), tr.t[k], g


def _one(x0: float, v0: float, a0: float, x1: float, v1: float, a1: float, vm, am, jm, dt: float,
         min_T: float | None = None) -> JointTrajectory:
    return segment(State(np.array([x0]), np.array([v0]), np.array([a0])),
                   State(np.array([x1]), np.array([v1]), np.array([a1])), vm, am, jm, dt=dt, min_duration=min_T)


def _stop(x: float, v: float, a: float, vm, am, jm, dt: float) -> float:
    """Where the axis comes to rest from (x, v, a) braking at once (the time-optimal rest target
    beyond x in v's direction)."""
    if abs(v) < 1e-9 and abs(a) < 1e-9:
        return x
    # the time-optimal profile to rest at x itself overshoots to the braking point and back:
    # its extreme is where braking alone would stop
    tr = _one(x, v, a, x, 0.0, 0.0, vm, am, jm, dt)
    return float(tr.q[:, 0].max() if v > 0 or (v == 0 and a > 0) else tr.q[:, 0].min())


def held_segment(arm, a: State, b: State, v_max, a_max, j_max, *, dt: float, z_hold: float,
                 min_T: float = 0.0) -> JointTrajectory:
    """The segment a -> b with the lift rising first to rest at the tool height ``z_hold`` [m]
    (or higher: where the start's and the end's motion stop), held, and descending last; the
    other joints time-synchronised over the same duration (at least ``min_T`` [s])."""
    v = np.broadcast_to(np.asarray(v_max, float), a.q.shape)
    am = np.broadcast_to(np.asarray(a_max, float), a.q.shape)
    jm = np.broadcast_to(np.asarray(j_max, float), a.q.shape)
    L = LIFT
    H = [i for i in range(a.q.size) if i != L]
    za = float(arm.forward(a.q)[2, 3])
    d2_hold = a.q[L] + (z_hold - za) / arm.k
    lv, la, lj = v[L], am[L], jm[L]
    up_stop = _stop(a.q[L], a.qd[L], a.qdd[L], lv, la, lj, dt)
    down_stop = _stop(b.q[L], -b.qd[L], b.qdd[L], lv, la, lj, dt)  # the end reversed in time
    d2_hold = max(d2_hold, a.q[L], b.q[L], up_stop, down_stop)
    lo, hi = arm.joint_limits[L]
    if d2_hold > hi:
        raise ProfileError("the lift cannot hold the height the masonry needs", path="lift")
    up = _one(a.q[L], a.qd[L], a.qdd[L], d2_hold, 0.0, 0.0, lv, la, lj, dt)
    down = _one(d2_hold, 0.0, 0.0, b.q[L], b.qd[L], b.qdd[L], lv, la, lj, dt)
    hs = segment(State(a.q[H], a.qd[H], a.qdd[H]), State(b.q[H], b.qd[H], b.qdd[H]), v[H], am[H], jm[H], dt=dt,
                 min_duration=max(min_T, up.duration + down.duration))
    T = hs.duration
    t = hs.t
    q = np.empty((t.size, a.q.size))
    qd, qdd = np.empty_like(q), np.empty_like(q)
    q[:, H], qd[:, H], qdd[:, H] = hs.q, hs.qd, hs.qdd
    t_down = T - down.duration
    lift = np.empty((t.size, 3))
    for k, tk in enumerate(t):
        if tk <= up.duration:
            lift[k] = _at(up, tk)
        elif tk >= t_down:
            lift[k] = _at(down, tk - t_down)
        else:
            lift[k] = (d2_hold, 0.0, 0.0)
    q[:, L], qd[:, L], qdd[:, L] = lift[:, 0], lift[:, 1], lift[:, 2]
    q[0], qd[0], qdd[0] = a.q, a.qd, a.qdd
    q[-1], qd[-1], qdd[-1] = b.q, b.qd, b.qdd
    return JointTrajectory(t, q, qd, qdd, kind="blend")


def _at(tr: JointTrajectory, t: float) -> tuple[float, float, float]:
    """(q, qd, qdd) of the 1-axis trajectory ``tr`` at ``t`` [s] (linear between samples; the
    samples are the servo period apart, exact at the ends)."""
    t = min(max(t, 0.0), tr.duration)
    i = int(np.searchsorted(tr.t, t))
    if i <= 0:
        return float(tr.q[0, 0]), float(tr.qd[0, 0]), float(tr.qdd[0, 0])
    if i >= len(tr.t):
        return float(tr.q[-1, 0]), float(tr.qd[-1, 0]), float(tr.qdd[-1, 0])
    t0, t1 = tr.t[i - 1], tr.t[i]
    w = 0.0 if t1 <= t0 else (t - t0) / (t1 - t0)
    return tuple(float((1 - w) * x[i - 1, 0] + w * x[i, 0]) for x in (tr.q, tr.qd, tr.qdd))  # type: ignore[return-value]


def clear_segment(arm, a: State, b: State, v_max, a_max, j_max, *, dt: float, masonry: Masonry | None,
                  name: str = "blend") -> JointTrajectory:
    """The free motion a -> b (:func:`motion.blend.segment`) kept above ``masonry`` (module
    docstring; None: the plain segment). Raises ProfileError when it cannot be kept clear."""
    tr = segment(a, b, v_max, a_max, j_max, dt=dt, kind="blend")
    if masonry is None:
        return tr
    depth, _, g = masonry.violation(arm, tr)
    if depth <= 0:
        return tr
    z_hold = float(g.max()) + CLEAR_MARGIN
    min_T = 0.0
    for _ in range(MAX_TRIES):
        held = held_segment(arm, a, b, v_max, a_max, j_max, dt=dt, z_hold=z_hold, min_T=min_T)
        depth, _, g = masonry.violation(arm, held)
        if depth <= 0:
            return held
        if float(g.max()) + CLEAR_MARGIN > z_hold + 1e-4:  # its own path passes higher masonry
            z_hold = float(g.max()) + CLEAR_MARGIN
        else:  # it rises or descends over the masonry: give it more time
            min_T = GROW * held.duration
    raise ProfileError(f"{name}: the free motion cannot keep {1e3 * masonry.clearance:.0f} mm above the masonry "
                       f"({1e3 * depth:.1f} mm below it)", path=name)
