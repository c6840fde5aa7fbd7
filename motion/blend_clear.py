"""Free motions that keep clear of the masonry: the held brick (or the open jaws) above every
laid brick it passes over (issue 18's safety fix).

A blended free motion (:func:`motion.blend.segment`, time-synchronised over all five joints)
starts moving down as soon as it leaves a line's top: a return from the place's band top to a
lower pick runs its jaws down into the course just laid beside the place, a transfer from the
mortar pass into a place above it comes in low over the place's neighbours (the garden wall's
exact check found 24 of its 246 cycles so, session 12). :func:`clear_segment` keeps the segment
where it clears the masonry; where it does not, it first tries the lift phase-synchronised to
the swing (:func:`motion.blend_phase.phased_segment`: the other joints on their own fast
segment, waiting at a via state only where they would reach the masonry before the lift is up,
the lift down as soon as every floor ahead is below its descent; held heights ``OVERSHOOTS``
above the floor tried so that it may pass the last edge already descending; checked at every
servo sample) and takes it where it is as fast as the plain blend or no longer than the
held-height motion below can be (:func:`_held_at_least`, the lift's rise and descent alone:
that motion is then not built), else the shorter of the two (session 12). In the held-height
motion the lift axis (d2: the tool's height is ``pivot_z + k d2`` plus the wrist's, the gripper
vertical) gets its own profile within the segment's time: up from the start state to rest at a height above everything the motion passes
over, held there, and down to the end state as late as the end allows (both jerk-limited,
ruckig, rest at the junctions), while the other four joints run their own time-synchronised
segment over the same duration (ruckig's ``minimum_duration``). The motion stays continuous in
position, velocity and acceleration, within the limits given. Where the lift's up and down do
not fit in the horizontal motion's time the motion takes the lift's; where the sampled motion
still dips below the masonry on its way down (up) near a low end (the room: a return swinging
over a wall close to a pallet on the floor), it runs through a via state just past the masonry
(:func:`_split`: the other joints' state there, the lift held at rest), at most ``MAX_SPLITS``
deep; failing that its duration grows (:func:`_longer`) up to ``MAX_TRIES`` times; then
ProfileError. A held-height motion (``kind`` :data:`HELD_KIND`) is no single ruckig segment the
controller could plan again from its end state: it goes into the contour buffer as its samples
(:func:`motion.contour_program.part_segment`).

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
from motion.blend_phase import LIFT, lift_over_swing, phased_segment  # LIFT: the lift d2 (tool height rises with it)
from motion.profiles import JointTrajectory, ProfileError

HELD_KIND = "blend_held"  # the trajectory kind of a held-height motion: the controller runs its samples
GROW = 1.15  # [-] duration factor per retry of a held-height motion
MAX_TRIES = 8
FLOOR_STEP = 5  # check every 5th servo sample (5 ms)
HELD_CLEARANCE = 0.010  # [m] of the held box's bed and sides over the laid boxes (Masonry's default)
CLEAR_MARGIN = 0.002  # [m] held height above the highest floor the motion passes


def plan_overlap(P: np.ndarray, yaw: np.ndarray, h: np.ndarray, C: np.ndarray, E: np.ndarray,
                 Y: np.ndarray) -> np.ndarray:
    """(M, n) bool: the plan rectangles about ``P`` (M, >= 2), turned by ``yaw`` (M,), half
    extents ``h`` (>= 2,) overlap those about ``C`` (n, >= 2), ``Y`` (n,), ``E`` (n, >= 2)
    (separating axes, on the pairs whose circumcircles meet)."""
    P, C, E = np.asarray(P, float), np.asarray(C, float), np.asarray(E, float)
    yaw, Y = np.asarray(yaw, float), np.asarray(Y, float)
    hit = np.zeros((len(P), len(C)), bool)
    if hit.size == 0:
        return hit
    ra_c = math.hypot(float(h[0]), float(h[1]))
    rb_c = np.hypot(E[:, 0], E[:, 1])
    dx = C[None, :, 0] - P[:, None, 0]
    dy = C[None, :, 1] - P[:, None, 1]
    m, j = np.nonzero(dx * dx + dy * dy < (ra_c + rb_c[None, :]) ** 2)
    if m.size == 0:
        return hit
    ok = _sat(dx[m, j], dy[m, j], yaw[m], h[0], h[1], Y[j], E[j, 0], E[j, 1])
    hit[m[ok], j[ok]] = True
    return hit


def _sat(dx, dy, yaw_a, h0, h1, yaw_b, e0, e1) -> np.ndarray:
    """(K,) bool: rectangle a (half extents ``h0``, ``h1``, turned by ``yaw_a``) overlaps
    rectangle b (``e0``, ``e1``, ``yaw_b``) whose centre lies at (``dx``, ``dy``) from a's (all
    (K,) or scalars): the separating axes of :func:`plan_overlap`."""
    d = np.stack([dx, dy], -1)  # (K, 2)
    ua = np.stack([np.cos(yaw_a), np.sin(yaw_a)], -1)
    va = np.stack([-ua[:, 1], ua[:, 0]], -1)
    ub = np.stack([np.cos(yaw_b), np.sin(yaw_b)], -1)
    vb = np.stack([-ub[:, 1], ub[:, 0]], -1)
    ok = np.ones(len(d), bool)
    for ax in (ua, va, ub, vb):
        proj_d = np.abs((d * ax).sum(-1))
        ra = h0 * np.abs((ua * ax).sum(-1)) + h1 * np.abs((va * ax).sum(-1))
        rb = e0 * np.abs((ub * ax).sum(-1)) + e1 * np.abs((vb * ax).sum(-1))
        ok &= proj_d < ra + rb
    return ok


def _sat_cs(dx, dy, ca, sa, ra_u, ra_v, h0, h1, cb, sb, rb_u, rb_v, e0, e1) -> np.ndarray:
    """:func:`_sat` from the yaws' cosines and sines (``ca``, ``sa`` of rectangle a, ``cb``,
    ``sb`` of b) and the terms of each rectangle on its own axes (``ra_u``, ``ra_v``: a's radius
    on its axes u and v, ``rb_u``, ``rb_v`` b's: :func:`_own_radii`): the same products and sums
    in the same order as :func:`_sat` (the same answers, bit for bit; ``tests/motion/
    test_clearing_batch.py``), each dot product of two axes taken once rather than per axis and
    each rectangle's own terms once per rectangle rather than per pair."""
    x1 = cb * ca + sb * sa  # ua.ub (= ub.ua)
    x2 = (-sb) * ca + cb * sa  # vb.ua (= ua.vb)
    x3 = cb * (-sa) + sb * ca  # ub.va (= va.ub)
    x4 = (-sb) * (-sa) + cb * ca  # vb.va (= va.vb)
    ok = np.abs(dx * ca + dy * sa) < ra_u + (e0 * np.abs(x1) + e1 * np.abs(x2))
    ok &= np.abs(dx * (-sa) + dy * ca) < ra_v + (e0 * np.abs(x3) + e1 * np.abs(x4))
    ok &= np.abs(dx * cb + dy * sb) < (h0 * np.abs(x1) + h1 * np.abs(x3)) + rb_u
    ok &= np.abs(dx * (-sb) + dy * cb) < (h0 * np.abs(x2) + h1 * np.abs(x4)) + rb_v
    return ok


def _own_radii(c, s, e0, e1) -> tuple[np.ndarray, np.ndarray]:
    """A rectangle's radius on its own axes u = (c, s) and v = (-s, c) (half extents ``e0``,
    ``e1``), as :func:`_sat` sums it: (e0 |u.u| + e1 |v.u|, e0 |u.v| + e1 |v.v|)."""
    return (e0 * np.abs(c * c + s * s) + e1 * np.abs((-s) * c + c * s),
            e0 * np.abs(c * (-s) + s * c) + e1 * np.abs((-s) * (-s) + c * c))


FLOORS_CHUNK = 200_000  # (leg, box) pairs weighed at once by leg_floors (bounds its memory)
FLOORS_LEGS = 512  # legs leg_floors weighs at once


def leg_floors(P: np.ndarray, yaw: np.ndarray, centres, half, box_yaw, held, clearance: float,
               floor_below: float = 0.0, laid: np.ndarray | None = None, above: np.ndarray | None = None
               ) -> np.ndarray:
    """(L, S) :meth:`Masonry.floor` of L legs at once: row l is
    ``Masonry(centres[laid[l]], half[laid[l]], box_yaw[laid[l]], held[l], clearance).floor(P[l],
    yaw[l], floor_below)`` (the same boxes weighed, the same tops: the same floors), for the
    tool points ``P`` (L, S, 3) with the held box's yaw ``yaw`` (L, S); ``held`` (L, 3) each
    leg's held brick (along, across, height) [m]; ``laid`` (L, n) bool the boxes of each leg's
    masonry (None: all of them). One overlap test over every (leg, sample, box) pair whose box
    may lie under the leg, rather than one :class:`Masonry` and one call per leg (the site
    schedule times some 35 000 legs on the house).

    ``above`` (L,) [m], optional: a leg under none of whose samples lies a floor higher than
    ``above[l]`` keeps -inf throughout (its floors are not weighed: what
    :func:`motion.cycle_estimate.clearing_times` asks, which times only the legs passing under a
    floor higher than both their ends; on the house 1585 of 32 793 legs pass under one, though
    most have some taller masonry laid within their reach); the other legs get their floors."""
    P, yaw = np.asarray(P, float), np.asarray(yaw, float)
    L, S = P.shape[:2]
    if L > FLOORS_LEGS:  # (in pieces: the (leg, box) tables grow with both)
        held = np.asarray(held, float).reshape(L, 3)
        return np.concatenate([leg_floors(P[a:a + FLOORS_LEGS], yaw[a:a + FLOORS_LEGS], centres, half, box_yaw,
                                          held[a:a + FLOORS_LEGS], clearance, floor_below,
                                          None if laid is None else laid[a:a + FLOORS_LEGS],
                                          None if above is None else above[a:a + FLOORS_LEGS])
                               for a in range(0, L, FLOORS_LEGS)])
    out = np.full((L, S), -np.inf)
    C, H, Yb = np.asarray(centres, float).reshape(-1, 3), np.asarray(half, float).reshape(-1, 3), np.asarray(box_yaw, float).reshape(-1)
    if len(C) == 0 or L == 0 or S == 0:
        return out
    held = np.asarray(held, float).reshape(L, 3)
    if above is not None:
        rows = _under_higher(P, yaw, C, H, Yb, held, clearance, floor_below, laid, np.asarray(above, float))
        if not rows.any():
            return out
        if not rows.all():
            out[rows] = leg_floors(P[rows], yaw[rows], C, H, Yb, held[rows], clearance, floor_below,
                                   None if laid is None else np.asarray(laid, bool)[rows])
            return out
    h = 0.5 * held + clearance  # (L, 3), as Masonry.floor's h
    # first the boxes that may lie under any of the legs (the cuts below, with the largest
    # held box): the per-leg tables then hold only those
    rb_all = np.hypot(H[:, 0], H[:, 1])
    r_all = float(np.hypot(h[:, 0], h[:, 1]).max() + rb_all.max())
    flat_p = P[:, :, :2].reshape(-1, 2)
    pre = np.flatnonzero(np.all((C[:, :2] >= flat_p.min(axis=0) - r_all) & (C[:, :2] <= flat_p.max(axis=0) + r_all), axis=1)
                         & (C[:, 2] + H[:, 2] + clearance + 0.5 * float(held[:, 2].max()) > float(P[:, :, 2].min()) - floor_below))
    if pre.size == 0:
        return out
    C, H, Yb = C[pre], H[pre], Yb[pre]
    if laid is not None:
        laid = np.asarray(laid, bool)[:, pre]
    top = (C[:, 2] + H[:, 2] + clearance)[None, :] + 0.5 * held[:, 2:3]  # (L, n), as Masonry.floor's top
    pmin = P[:, :, 2].min(axis=1)
    keep = top > (pmin - floor_below)[:, None]
    if laid is not None:
        keep &= laid
    li, bj = _plan_pairs(P, C, H, h, keep)
    flat = out.reshape(-1)
    for lk, s, jk, ok in _overlaps(P, yaw, C, H, Yb, h, li, bj):
        np.maximum.at(flat, lk[ok] * S + s[ok], top[lk[ok], jk[ok]])
    return out


def _plan_pairs(P, C, H, h, keep) -> tuple[np.ndarray, np.ndarray]:
    """The (leg, box) pairs of ``keep`` (L, n) bool whose box centre lies within the plan cull
    of the leg's samples (sound: a box whose centre lies farther than both radii from every
    sample overlaps none of them; Masonry.floor's reach is at most this one), as (legs, boxes)."""
    rb_c = np.hypot(H[:, 0], H[:, 1])
    ra_c = np.hypot(h[:, 0], h[:, 1])
    reach = ra_c + float(rb_c.max())
    lo, hi = P[:, :, :2].min(axis=1) - reach[:, None], P[:, :, :2].max(axis=1) + reach[:, None]
    li, bj = np.nonzero(keep)
    inside = np.all((C[bj, :2] >= lo[li]) & (C[bj, :2] <= hi[li]), axis=1)
    return li[inside], bj[inside]


def _overlaps(P, yaw, C, H, Yb, h, li, bj):
    """The overlaps of the pairs (legs ``li``, boxes ``bj``) at the legs' samples, in chunks of
    about :data:`FLOORS_CHUNK` samples: per chunk (legs, samples, boxes, ok) of the (leg, sample,
    box) triples whose circumcircles meet, ``ok`` where the rectangles overlap (separating axes,
    :func:`_sat_cs`)."""
    S = P.shape[1]
    rb_c = np.hypot(H[:, 0], H[:, 1])
    ra_c = np.hypot(h[:, 0], h[:, 1])
    ca, sa = np.cos(yaw), np.sin(yaw)  # (L, S)
    cb, sb = np.cos(Yb), np.sin(Yb)  # (n,)
    ra_u, ra_v = _own_radii(ca, sa, h[:, 0:1], h[:, 1:2])
    rb_u, rb_v = _own_radii(cb, sb, H[:, 0], H[:, 1])
    step = max(1, FLOORS_CHUNK // S)
    for c0 in range(0, len(li), step):
        l_, j_ = li[c0:c0 + step], bj[c0:c0 + step]
        dx = C[j_, 0][:, None] - P[l_, :, 0]  # (K, S)
        dy = C[j_, 1][:, None] - P[l_, :, 1]
        k, s = np.nonzero(dx * dx + dy * dy < (ra_c[l_] + rb_c[j_])[:, None] ** 2)
        if k.size == 0:
            continue
        lk, jk = l_[k], j_[k]
        ok = _sat_cs(dx[k, s], dy[k, s], ca[lk, s], sa[lk, s], ra_u[lk, s], ra_v[lk, s], h[lk, 0], h[lk, 1],
                     cb[jk], sb[jk], rb_u[jk], rb_v[jk], H[jk, 0], H[jk, 1])
        yield lk, s, jk, ok


def _under_higher(P, yaw, C, H, Yb, held, clearance, floor_below, laid, above) -> np.ndarray:
    """(L,) bool: the legs under one of whose samples lies a box of their masonry (``laid``, the
    ``floor_below`` cut-off) whose floor is higher than ``above[l]``: the pairs
    :func:`leg_floors` weighs, only those with such a top, the same overlap test (so a leg
    left out has no floor above ``above[l]`` in :func:`leg_floors`' answer)."""
    h = 0.5 * held + clearance
    top = (C[:, 2] + H[:, 2] + clearance)[None, :] + 0.5 * held[:, 2:3]
    pmin = P[:, :, 2].min(axis=1)
    keep = (top > above[:, None]) & (top > (pmin - floor_below)[:, None])
    if laid is not None:
        keep &= np.asarray(laid, bool)
    found = np.zeros(len(P), bool)
    li, bj = _plan_pairs(P, C, H, h, keep)
    for lk, _, _, ok in _overlaps(P, yaw, C, H, Yb, h, li, bj):
        found[lk[ok]] = True
    return found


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
    clearance: float = HELD_CLEARANCE

    @staticmethod
    def in_frame(T_inv: np.ndarray, base_yaw: float, centres, half, yaw, held, clearance: float = HELD_CLEARANCE
                 ) -> "Masonry":
        """The boxes given in the site frame (``centres`` (n, 3), ``half`` (n, 3), ``yaw`` (n,))
        turned into the arm base frame by ``T_inv`` (4, 4; site -> arm base) whose yaw in the
        site frame is ``base_yaw`` [rad]."""
        c = np.asarray(centres, float).reshape(-1, 3)
        ch = np.c_[c, np.ones(len(c))] @ np.asarray(T_inv, float).T
        return Masonry(ch[:, :3], np.asarray(half, float).reshape(-1, 3),
                       np.asarray(yaw, float).reshape(-1) - base_yaw, tuple(float(v) for v in held), float(clearance))

    def floor(self, P: np.ndarray, yaw: np.ndarray, floor_below: float = 0.0) -> np.ndarray:
        """(M,) the least tool height [m] at the tool points ``P`` (M, 3) with the held box's yaw
        ``yaw`` (M,) (-inf where no box is under it); boxes whose floor lies more than
        ``floor_below`` [m] below the lowest of ``P`` are not weighed (-inf there too)."""
        out = np.full(len(P), -np.inf)
        if len(self.centres) == 0 or len(P) == 0:
            return out
        h = 0.5 * np.asarray(self.held, float) + self.clearance
        reach = float(np.hypot(h[0], h[1]) + np.hypot(self.half[:, 0], self.half[:, 1]).max())
        lo, hi = P[:, :2].min(axis=0) - reach, P[:, :2].max(axis=0) + reach
        top = self.centres[:, 2] + self.half[:, 2] + self.clearance + 0.5 * float(self.held[2])
        # boxes below the lowest sample's floor need not be weighed (they bound nothing above it)
        near = np.flatnonzero(np.all((self.centres[:, :2] >= lo) & (self.centres[:, :2] <= hi), axis=1)
                              & (top > float(P[:, 2].min()) - floor_below))
        if near.size == 0:
            return out
        hit = plan_overlap(P, yaw, h, self.centres[near], self.half[near], self.yaw[near])
        return np.where(hit, top[near][None, :], -np.inf).max(axis=1, initial=-np.inf)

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


def lift_pieces(arm, a: State, b: State, v, am, jm, *, dt: float, z_hold: float
                ) -> tuple[float, JointTrajectory, JointTrajectory]:
    """(the lift's held position d2 [m], its rise from ``a`` to rest there, its descent from
    rest there to ``b``) for the tool height ``z_hold`` [m] (or higher: where the start's and
    the end's motion stop); ProfileError past the lift's range."""
    L = LIFT
    za = float(arm.forward(a.q)[2, 3])
    d2_hold = a.q[L] + (z_hold - za) / arm.k
    lv, la, lj = v[L], am[L], jm[L]
    up_stop = _stop(a.q[L], a.qd[L], a.qdd[L], lv, la, lj, dt)
    down_stop = _stop(b.q[L], -b.qd[L], b.qdd[L], lv, la, lj, dt)  # the end reversed in time
    d2_hold = float(max(d2_hold, a.q[L], b.q[L], up_stop, down_stop))
    lo, hi = arm.joint_limits[L]
    if d2_hold > hi:
        raise ProfileError("the lift cannot hold the height the masonry needs", path="lift")
    up = _one(a.q[L], a.qd[L], a.qdd[L], d2_hold, 0.0, 0.0, lv, la, lj, dt)
    down = _one(d2_hold, 0.0, 0.0, b.q[L], b.qd[L], b.qdd[L], lv, la, lj, dt)
    return d2_hold, up, down


def held_segment(arm, a: State, b: State, v_max, a_max, j_max, *, dt: float, z_hold: float,
                 min_T: float = 0.0) -> JointTrajectory:
    """The segment a -> b with the lift rising first to rest at the tool height ``z_hold`` [m]
    (or higher: where the start's and the end's motion stop), held, and descending last; the
    other joints time-synchronised over the same duration (at least ``min_T`` [s])."""
    v = np.broadcast_to(np.asarray(v_max, float), a.q.shape)
    am = np.broadcast_to(np.asarray(a_max, float), a.q.shape)
    jm = np.broadcast_to(np.asarray(j_max, float), a.q.shape)
    H = [i for i in range(a.q.size) if i != LIFT]
    d2_hold, up, down = lift_pieces(arm, a, b, v, am, jm, dt=dt, z_hold=z_hold)
    hs = segment(State(a.q[H], a.qd[H], a.qdd[H]), State(b.q[H], b.qd[H], b.qdd[H]), v[H], am[H], jm[H], dt=dt,
                 min_duration=max(min_T, up.duration + down.duration))
    return lift_over_swing(a, b, hs, up, down, d2_hold, HELD_KIND)


def _longer(held: JointTrajectory, t: np.ndarray, g: np.ndarray, masonry: Masonry, arm) -> float:
    """[-] how much longer the held-height motion ``held`` must take so that the other joints
    pass the masonry (the floor ``g`` at the sampled times ``t``) only while the lift is up: the
    lift rises in its first ``Tu`` and descends in its last ``Td`` seconds whatever the duration
    ``T``, the other joints' path is stretched in time about in proportion, so a floor passed at
    ``t_v`` above the lift's height then needs ``c t_v >= Tu`` (on the way up) or
    ``c (T - t_v) >= Td`` (on the way down)."""
    T = held.duration
    z = arm.forward_batch(held.q[np.searchsorted(held.t, t - 1e-12).clip(0, len(held.t) - 1)])[:, 2, 3]
    bad = np.flatnonzero(g > z)
    if bad.size == 0:
        return GROW
    lift = held.q[:, LIFT]
    top = np.flatnonzero(lift >= lift.max() - 1e-9)  # the lift held (its highest)
    tu, td = float(held.t[top[0]]), T - float(held.t[top[-1]])
    c = GROW
    for tv in t[bad]:
        if tv < tu:
            c = max(c, 1.05 * tu / max(tv, 1e-3))
        else:
            c = max(c, 1.05 * td / max(T - tv, 1e-3))
    return min(c, 4.0)


def clear_segment(arm, a: State, b: State, v_max, a_max, j_max, *, dt: float, masonry: Masonry | None,
                  name: str = "blend", _depth: int = 0, phased: bool = True) -> JointTrajectory:
    """The free motion a -> b (:func:`motion.blend.segment`) kept above ``masonry`` (module
    docstring; None: the plain segment). Raises ProfileError when it cannot be kept clear."""
    tr = segment(a, b, v_max, a_max, j_max, dt=dt, kind="blend")
    if masonry is None:
        return tr
    depth, _, g = masonry.violation(arm, tr)
    if depth <= 0:
        return tr
    z_hold = float(g.max()) + CLEAR_MARGIN
    fast = _phased(arm, a, b, v_max, a_max, j_max, dt, masonry, z_hold, tr.duration) if phased else None
    if fast is not None and fast.duration <= tr.duration * (1.0 + FAST_ENOUGH):
        return fast  # as long as the plain blend (that the masonry's floor would not let pass)
    if fast is not None and fast.duration <= _held_at_least(arm, a, b, v_max, a_max, j_max, dt, z_hold, tr.duration):
        return fast  # the held-height motion cannot be shorter: not built (issue 18: planning CPU)
    try:
        held = _held(arm, a, b, v_max, a_max, j_max, dt, masonry, name, z_hold, _depth, phased)
    except ProfileError:
        if fast is None:
            raise
        return fast
    # the phased motion's via states may fall in ruckig's blocked intervals: the shorter one
    return held if fast is None or held.duration < fast.duration else fast


FAST_ENOUGH = 0.002  # [-] a phased motion this close to the plain blend's time is not compared further


def _held_at_least(arm, a: State, b: State, v_max, a_max, j_max, dt: float, z_hold: float, plain_T: float) -> float:
    """[s] a lower bound of the held-height motion's duration (:func:`_held`), cheap (the lift's
    two single-axis pieces): its lift rises from ``a`` to rest at ``z_hold`` (or higher) and
    descends to ``b`` (``up + down``; the holds, retries and splits only add), and its other
    joints take at least their own time-optimal time, as does a lift going via a higher rest
    (so at least the plain blend's ``plain_T`` [s], ruckig's synchronised duration being the
    slowest joint's). inf where the lift cannot reach the height (the held motion fails too)."""
    n = a.q.shape
    v = np.broadcast_to(np.asarray(v_max, float), n)
    am = np.broadcast_to(np.asarray(a_max, float), n)
    jm = np.broadcast_to(np.asarray(j_max, float), n)
    try:
        _, up, down = lift_pieces(arm, a, b, v, am, jm, dt=dt, z_hold=z_hold)
    except ProfileError:
        return math.inf
    return max(up.duration + down.duration, plain_T)


def _held(arm, a, b, v_max, a_max, j_max, dt, masonry, name, z_hold, _depth, phased) -> JointTrajectory:
    """The held-height motion (the lift up first, held, down last; made longer or split at a
    via state where the swing passes the masonry before the lift is up or after it starts down)."""
    min_T = 0.0
    depth = 0.0
    for k in range(MAX_TRIES):
        held = held_segment(arm, a, b, v_max, a_max, j_max, dt=dt, z_hold=z_hold, min_T=min_T)
        depth, t, g = masonry.violation(arm, held)
        if depth <= 0:
            return held
        if float(g.max()) + CLEAR_MARGIN > z_hold + 1e-4:  # its own path passes higher masonry
            z_hold = float(g.max()) + CLEAR_MARGIN
            continue
        if k == 0 and _depth < MAX_SPLITS:
            split = _split(arm, a, b, v_max, a_max, j_max, dt, masonry, name, held, t, g, _depth, phased)
            if split is not None:
                return split
        min_T = _longer(held, t, g, masonry, arm) * held.duration
    raise ProfileError(f"{name}: the free motion cannot keep {1e3 * masonry.clearance:.0f} mm above the masonry "
                       f"({1e3 * depth:.1f} mm below it)", path=name)


MAX_SPLITS = 2  # via states a free motion is split at, at most (each halves the rest)
SPLIT_LEAD = 0.05  # [s] the via state this far past the masonry the lift went down (or up) over


def _split(arm, a, b, v_max, a_max, j_max, dt, masonry, name, held, t, g, depth, phased: bool = False
           ) -> JointTrajectory | None:
    """The free motion through a via state where the held-height motion ``held`` passed the
    masonry on the lift's way down (up): the other joints' state there, the lift at its held
    height at rest; the lift then descends (rises) over the rest only. None when that fails."""
    from motion.profiles import concatenate  # noqa: PLC0415

    z = arm.forward_batch(held.q[np.searchsorted(held.t, t - 1e-12).clip(0, len(held.t) - 1)])[:, 2, 3]
    bad = np.flatnonzero(g > z)
    if bad.size == 0:
        return None
    lift = held.q[:, LIFT]
    top = np.flatnonzero(lift >= lift.max() - 1e-9)
    t_up, t_dn = float(held.t[top[0]]), float(held.t[top[-1]])
    late = t[bad][t[bad] > t_dn]
    ts = float(late.max()) + SPLIT_LEAD if late.size else float(t[bad].min()) - SPLIT_LEAD
    if not dt < ts < held.duration - dt:
        return None
    i = int(np.searchsorted(held.t, ts))
    qv, qdv, qddv = held.q[i].copy(), held.qd[i].copy(), held.qdd[i].copy()
    qv[LIFT], qdv[LIFT], qddv[LIFT] = float(lift.max()), 0.0, 0.0
    v = State(qv, qdv, qddv)
    try:
        first = clear_segment(arm, a, v, v_max, a_max, j_max, dt=dt, masonry=masonry, name=name, _depth=depth + 1,
                              phased=phased)
        second = clear_segment(arm, v, b, v_max, a_max, j_max, dt=dt, masonry=masonry, name=name, _depth=depth + 1,
                               phased=phased)
    except ProfileError:
        return None
    out = concatenate([first, second], dt, kind=HELD_KIND)
    return out if masonry.violation(arm, out)[0] <= 0 else None


PHASE_TRIES = 3  # phased motions tried, each with the floor its own path passes


OVERSHOOTS = (0.0, 0.015, 0.04)  # [m] held heights tried above the floor: a higher hold lets the
# lift pass the masonry's last edge already descending (it need not start down from rest there)


def _phased(arm, a: State, b: State, v_max, a_max, j_max, dt: float, masonry: Masonry, z_hold: float,
            plain_T: float = 0.0) -> JointTrajectory | None:
    """The fastest phase-synchronised clearing motion (:func:`motion.blend_phase.phased_segment`)
    of those held at ``z_hold`` + each of OVERSHOOTS [m] that clear ``masonry`` along their
    samples; None when none does (the caller holds the height)."""
    best = None
    for rise in OVERSHOOTS:
        tr = _phased_at(arm, a, b, v_max, a_max, j_max, dt, masonry, z_hold + rise)
        if tr is not None and (best is None or tr.duration < best.duration):
            best = tr
        if best is not None and best.duration <= plain_T * (1.0 + FAST_ENOUGH):
            break
    return best


def _phased_at(arm, a: State, b: State, v_max, a_max, j_max, dt: float, masonry: Masonry, z_hold: float
               ) -> JointTrajectory | None:
    n = a.q.shape
    v = np.broadcast_to(np.asarray(v_max, float), n)
    am = np.broadcast_to(np.asarray(a_max, float), n)
    jm = np.broadcast_to(np.asarray(j_max, float), n)
    margin = 0.0  # the lift just at the floor (checked along the samples below), then more where it dips
    for _ in range(PHASE_TRIES):
        try:
            tr = phased_segment(arm, a, b, v, am, jm, dt=dt, masonry=masonry, z_hold=z_hold,
                                lift_pieces=lambda z: lift_pieces(arm, a, b, v, am, jm, dt=dt, z_hold=z),
                                margin=margin, kind=HELD_KIND)
        except ProfileError:
            return None
        depth, _, g = masonry.violation(arm, tr, step=1)  # every servo sample: the via states are new
        if depth <= 0:
            return tr
        # the lift's gain is not exactly k (the wrist tilts with d2): ask for more
        margin += depth + 0.0005
        z_hold = max(z_hold, float(g.max()) + margin)
    return None
