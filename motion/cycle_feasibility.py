"""The best brick cycle any layout allows: is a bricks-per-hour target reachable at all within
the robot's limits and the technology rules (issue 18)?

A cycle is fixed work plus three free transfers (:mod:`motion.pickplace`). This module bounds
both from below, so ``3600 / best_cycle`` is a ceiling on bricks per hour that no layout, laying
order or trajectory generator under the same limits and rules can beat.

Fixed work (:func:`fixed_phases`), from the cycle parameters the technology rules give:

- pick approach and grip: the approach line covers the clearance band at most at the approach
  speed, and the gripper, which may start closing ``grip_overlap`` above the brick, needs
  ``grip_time`` after that: ``(band - grip_overlap) / v_approach + grip_time``;
- pick and place retract: the band from rest (the grip, the release) at most at the retract
  speed with the lines' acceleration: ``band / v + v / (2 a)`` (or ``sqrt(2 band / a)``);
- mortar pass: its length at the mortar rule's speed, ``pass_length / mortar_speed``;
- place approach and placement: ``(band - place_distance) / v_approach + place_distance /
  place_speed``; release: the dwell ``release_time`` less what overlaps the retract's first
  ``release_overlap`` (:attr:`motion.pickplace.CycleParams.release_dwell`, exact).

Transfers (:func:`leg_bound`): return (place band top, at rest: the cycle ends there -> pick band
top, moving down at the approach speed), transfer (pick band top moving up at the retract speed
-> mortar pass start, moving at the pass speed), transfer_place (pass end -> place band top,
moving down). Each leg is at least its slowest joint's least time: a joint at rest at both ends
(theta1, d3 and the roll stand still on the vertical lines) needs the jerk-limited rest-to-rest
time (:func:`motion.profiles.rest_to_rest_duration`, exact for one axis); a joint moving at an
end (d2 and the pitch on the vertical lines, every joint on the pass) needs at least the
time-optimal double-integrator time between its end velocities (:func:`_moving_time`, jerk
ignored: still a lower bound). Limits: the description's v_max, a_max, j_max scaled by the
rules' transfer fractions (``scales``).

Three searches, each a bound of what its layouts allow:

- :func:`best_layout`: a pick point per brick anywhere (below);
- :func:`best_pallet_layout`: one real pallet whose every slot is used, its deck kept off the
  vehicle and the applicator's body (the figure a target is held against);
- :func:`best_picks`: the places of a planned stop fixed, the best pick point per brick and the
  best of the mounts clear there (what pallet and applicator choices can still give at that stop).

The best layout (:func:`best_layout`): for every applicator mount of the description (its pass
fixed) and every pair (pallet layer height, wall course height), the pick and place points on a
horizontal grid (``GRID`` [m]) of the arm's reach that give the least transfers, subject only to
what any layout must keep (arm base frame, plan view):

- the pick ``pick_clear`` outside the vehicle's footprint and the applicator body (the pallet
  deck's gap and half a slot), the place ``place_clear`` outside both (the wall's gap to the
  vehicle and half its thickness);
- pick and place at least ``separation`` apart (half a slot, the wall's margin and half its
  thickness: pallet and wall cannot overlap);
- both reachable with the gripper vertical, including the band above them.

Everything else is assumed in the layout's favour: the pallet's and the wall's yaw free (the
roll need not turn between pick, pass and place), each brick laid where it suits best (a station
lays a stretch of wall, so real bricks spread around it), no swing lifted over built masonry or
the stack, no drives, localisation or levelling between stations. A grid optimum is at most a
grid step from the true one: the figure is a ceiling up to ``GRID``.
Units: m, rad, s; poses (x, y, z, yaw) in the arm base frame.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from motion.arm import Arm
from motion.profiles import rest_to_rest_duration

GRID = 0.10  # [m] pick / place grid step
WINDOW = 1.6  # [m] grid points kept within this of the mount's mid-pass point (plan view)
RATE_STEP = 1e-4  # [m] finite-difference step of the joint rates at a line's end
AT_REST = 1e-9  # [joint units/s] a joint slower than this at a leg's end is at rest


@dataclass(frozen=True)
class CycleWork:
    """What the technology rules fix in a cycle (SI): from :func:`work_of` a
    :class:`motion.pickplace.CycleParams`."""

    band: float  # [m] clearance band: the vertical lines above pick and place
    approach_speed: float  # [m/s]
    retract_speed: float  # [m/s]
    line_acceleration: float  # [m/s^2] of the straight lines
    place_distance: float  # [m] the last part of the descent, at place_speed
    place_speed: float  # [m/s]
    mortar_speed: float  # [m/s]
    pass_length: float  # [m]
    grip_time: float  # [s]
    release_time: float  # [s] the release dwell (the jaws' opening less its overlap with the retract)
    grip_overlap: float  # [m]
    scales: tuple[float, float, float]  # transfer fractions of the joints' v, a, j limits


def work_of(params, scales=None) -> CycleWork:
    """:class:`CycleWork` of cycle parameters (:class:`motion.pickplace.CycleParams`);
    ``scales`` (v, a, j fractions) overrides the rules' transfer fractions (e.g. (1, 1, 1): the
    description's limits themselves)."""
    return CycleWork(params.band, params.linear.v, params.retract_limits.v, params.linear.a,
                     params.settle_height, params.placement_speed, params.mortar_speed, params.mortar_pass_length,
                     params.grip_time, params.release_dwell, params.grip_overlap,
                     tuple(params.transfer_scales if scales is None else scales))


def _from_rest(d: float, v: float, a: float) -> float:
    """[s] least time over d [m] from rest at most at speed v [m/s] with acceleration a [m/s^2]."""
    return d / v + v / (2 * a) if d >= v * v / (2 * a) else math.sqrt(2 * d / a)


def fixed_phases(w: CycleWork) -> dict[str, float]:
    """Phase -> least duration [s] of the cycle's fixed work (module docstring)."""
    return {
        "pick_approach+grip": max(w.band - w.grip_overlap, 0.0) / w.approach_speed + w.grip_time,
        "pick_retract": _from_rest(w.band, w.retract_speed, w.line_acceleration),
        "mortar_pass": w.pass_length / w.mortar_speed,
        "place_approach+placement": max(w.band - w.place_distance, 0.0) / w.approach_speed
        + w.place_distance / w.place_speed,
        "release": w.release_time,
        "place_retract": _from_rest(w.band, w.retract_speed, w.line_acceleration),
    }


def _moving_time(d, v0, v1, V, A) -> np.ndarray:
    """Least time [s] to move d with |v| <= V, |a| <= A from velocity v0 to v1 (double
    integrator, no jerk limit; arrays broadcast). Where the accelerate-then-decelerate profile
    does not apply (an end speed that must overshoot), the weaker max(|d| / V, |v1 - v0| / A)."""
    d, v0, v1, V, A = np.broadcast_arrays(*(np.asarray(x, float) for x in (d, v0, v1, V, A)))
    sgn = np.where(d < 0, -1.0, 1.0)
    D, u0, u1 = np.abs(d), v0 * sgn, v1 * sgn
    weak = np.maximum(D / V, np.abs(u1 - u0) / A)
    vp = np.sqrt(np.maximum(A * D + 0.5 * (u0 * u0 + u1 * u1), 0.0))
    ok = (vp >= u0 - 1e-12) & (vp >= u1 - 1e-12) & (np.abs(u0) <= V + 1e-12) & (np.abs(u1) <= V + 1e-12)
    t_peak = (2 * vp - u0 - u1) / A
    t_cruise = (V - u0) / A + (V - u1) / A + (D - (2 * V * V - u0 * u0 - u1 * u1) / (2 * A)) / V
    t = np.where(vp > V, t_cruise, t_peak)
    return np.where(ok, np.maximum(t, weak), weak)


def leg_bound(arm: Arm, qa, va, qb, vb, scales=(1.0, 1.0, 1.0)) -> np.ndarray:
    """(...) [s] least time of a free transfer from joints qa with rates va to qb with rates vb
    ((..., 5) each, broadcast): its slowest joint (module docstring)."""
    sv, sa, sj = scales
    V, A, J = arm.v_max * sv, arm.a_max * sa, arm.j_max * sj
    qa, va, qb, vb = np.broadcast_arrays(*(np.asarray(x, float) for x in (qa, va, qb, vb)))
    d = qb - qa
    rest = (np.abs(va) < AT_REST) & (np.abs(vb) < AT_REST)
    t = np.where(rest, rest_to_rest_duration(np.abs(d), V, A, J), _moving_time(d, va, vb, V, A))
    return t.max(axis=-1)


def line_rates(arm: Arm, poses, direction, speed: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(q (N, 5), qd (N, 5) [joint units/s], ok (N,)) holding bricks at the (N, 4) arm-frame
    ``poses`` (gripper vertical, the yaw as given) while the tool moves along the unit vector
    ``direction`` (3,) at ``speed`` [m/s]; the rates by a finite difference of the inverse
    kinematics."""
    p = np.atleast_2d(np.asarray(poses, float))
    q, ok = arm.inverse_batch(arm.brick_tool_pose_batch(p))
    p2 = p.copy()
    p2[:, :3] += RATE_STEP * np.asarray(direction, float)
    q2, ok2 = arm.inverse_batch(arm.brick_tool_pose_batch(p2))
    return q, (q2 - q) / RATE_STEP * speed, ok & ok2


@dataclass(frozen=True)
class Feasibility:
    """The best cycle: ``fixed`` phase -> [s], ``transfers`` (return, transfer, transfer_place)
    mean [s] over the (layer, course) pairs, ``mount`` the mount it takes, ``cycle_s`` [s] and
    ``bricks_per_hour``; ``worst_pair_s`` the slowest pair's transfers [s]."""

    fixed: dict
    transfers: dict
    mount: str
    cycle_s: float
    worst_pair_s: float

    @property
    def bricks_per_hour(self) -> float:
        return 3600.0 / self.cycle_s


def _grid(centre: np.ndarray) -> np.ndarray:
    n = int(math.ceil(WINDOW / GRID))
    ax = np.arange(-n, n + 1) * GRID
    X, Y = np.meshgrid(centre[0] + ax, centre[1] + ax)
    P = np.c_[X.ravel(), Y.ravel()]
    return P[np.hypot(P[:, 0] - centre[0], P[:, 1] - centre[1]) <= WINDOW]


def _box_distance(P: np.ndarray, centre, half, yaw: float) -> np.ndarray:
    """(N,) [m] plan-view distance of points P (N, 2) from a box (centre (2,), half sizes (2,),
    yaw [rad]); 0 inside."""
    c, s = math.cos(yaw), math.sin(yaw)
    x, y = P[:, 0] - centre[0], P[:, 1] - centre[1]
    u, v = np.abs(c * x + s * y) - half[0], np.abs(-s * x + c * y) - half[1]
    return np.hypot(np.maximum(u, 0.0), np.maximum(v, 0.0))


def best_layout(arm: Arm, mounts: dict, pick_heights, place_heights, work: CycleWork, footprint,
                body=(0.10, 0.20), pick_clear: float = 0.15, place_clear: float = 0.20,
                separation: float = 0.20) -> Feasibility:
    """The least mean cycle [s] over the description's applicator ``mounts`` (name -> (x, y, z,
    pass yaw), arm frame) for picks at ``pick_heights`` (the pallet's layers) and places at
    ``place_heights`` (the wall's courses), z of the brick centres [m] in the arm frame, every
    (layer, course) pair weighed alike; ``footprint`` (x_min, x_max, y_min, y_max) [m] the
    vehicle in the arm frame; ``body`` (along beyond the pass, across) [m] the applicator's
    body; the clearances as in the module docstring."""
    fixed = fixed_phases(work)
    fp_c, fp_h = _centre_half(footprint)
    best: Feasibility | None = None
    for name, (mx, my, mz, myaw) in mounts.items():
        qm, vm = _pass_states(arm, (mx, my, mz, myaw), work)
        if qm is None:
            continue
        grid = _grid(np.array([mx, my]))
        outside = _box_distance(grid, fp_c, fp_h, 0.0)
        body_d = _box_distance(grid, (mx, my), (0.5 * (work.pass_length + body[0]), 0.5 * body[1]), myaw)
        P = grid[(outside >= pick_clear) & (body_d >= pick_clear)]
        L = grid[(outside >= place_clear) & (body_d >= place_clear)]
        if not len(P) or not len(L):
            continue
        far = np.hypot(L[:, None, 0] - P[None, :, 0], L[:, None, 1] - P[None, :, 1]) >= separation
        legs = {"return": [], "transfer": [], "transfer_place": []}
        totals = []
        ret = _ReturnLegs(arm, work.scales)
        for zp in pick_heights:
            t_tr, qpd, vpd = _pick_legs(arm, P, zp, work, qm, vm)
            for zl in place_heights:
                ql, vl, okl = _band_top(arm, L, zl, work, up=False)
                ql[:, 4] = qm[1, 4]  # the wall's direction free: no roll from pass to place
                okl &= _reach(arm, L, zl)
                t_tp = np.where(okl, leg_bound(arm, qm[1], vm[1], ql, vl, work.scales), np.inf)
                # return: from the place band top at rest (the cycle's end) to the pick band top
                t_ret = ret(ql, qpd, vpd)
                tot = t_ret + t_tr[None, :] + t_tp[:, None]
                tot = np.where(far & np.isfinite(tot), tot, np.inf)  # NaN: a pose out of reach
                k = np.unravel_index(int(np.argmin(tot)), tot.shape)
                if not math.isfinite(tot[k]):
                    totals.append(math.inf)
                    continue
                totals.append(float(tot[k]))
                legs["return"].append(float(t_ret[k]))
                legs["transfer"].append(float(t_tr[k[1]]))
                legs["transfer_place"].append(float(t_tp[k[0]]))
        if not totals or not all(math.isfinite(t) for t in totals):
            continue
        best = _better(best, fixed, legs, name, totals)
    if best is None:
        raise ValueError("no applicator mount has a reachable pass with picks and places around it")
    return best


def _better(best, fixed: dict, legs: dict, name: str, totals) -> "Feasibility":
    """The candidate of mount ``name`` (its ``legs``' mean times and the cycles' transfer
    ``totals`` [s] beside the ``fixed`` phases) where it beats ``best`` (None: none yet), else ``best``."""
    cand = Feasibility(fixed, {k: float(np.mean(v)) for k, v in legs.items()}, name,
                       sum(fixed.values()) + float(np.mean(totals)), float(np.max(totals)))
    return cand if best is None or cand.cycle_s < best.cycle_s else best


def _centre_half(footprint) -> tuple[np.ndarray, np.ndarray]:
    """The box (x_min, x_max, y_min, y_max) [m] as its centre and half sizes [m]."""
    x0, x1, y0, y1 = footprint
    return np.array([(x0 + x1) / 2, (y0 + y1) / 2]), np.array([(x1 - x0) / 2, (y1 - y0) / 2])


def _pass_states(arm: Arm, mount, work: CycleWork):
    """The mortar pass over the applicator at ``mount`` (x, y, z [m], yaw [rad], arm frame): the
    joint positions and rates at its two ends ((2, 5) each) at the rule's pass speed, or
    (None, None) where the arm cannot run the line."""
    mx, my, mz, myaw = mount
    h = 0.5 * work.pass_length
    dirn = np.array([math.cos(myaw), math.sin(myaw), 0.0])
    ends = np.array([[mx - h * dirn[0], my - h * dirn[1], mz, myaw], [mx + h * dirn[0], my + h * dirn[1], mz, myaw]])
    qm, vm, okm = line_rates(arm, ends, dirn, work.mortar_speed)
    return (qm, vm) if okm.all() else (None, None)


def _pick_legs(arm: Arm, P: np.ndarray, zp: float, work: CycleWork, qm: np.ndarray, vm: np.ndarray):
    """At pick points ``P`` (N, 2) [m] with the brick's top at ``zp`` [m]: the transfer's bound
    [s] from each pick's band top (rising) to the mortar pass's start (``qm[0]``, ``vm[0]``; inf
    out of reach), and the band tops the empty return comes down to (joints [rad/m], joint
    speeds). The pallet's yaw is free, so the wrist keeps the pass's roll from pick to pass."""
    qp, vp, okp = _band_top(arm, P, zp, work, up=True)
    qp[:, 4] = qm[0, 4]
    okp &= _reach(arm, P, zp)
    t_tr = np.where(okp, leg_bound(arm, qp, vp, qm[0], vm[0], work.scales), np.inf)
    qpd, vpd, _ = _band_top(arm, P, zp, work, up=False)
    qpd[:, 4] = qm[0, 4]
    return t_tr, qpd, vpd


def _place_tops(arm: Arm, places: np.ndarray, work: CycleWork, roll: float):
    """(q, qd) (N, 5) at the band tops above the (N, 4) arm-frame ``places`` moving down at the
    approach speed, each in the half-turn whose roll is nearer ``roll`` [rad] (the pass's: the
    brick is symmetric); (None, None) when one is out of reach."""
    lifted = places.copy()
    lifted[:, 2] += work.band
    ql, vl, okl = line_rates(arm, lifted, [0.0, 0.0, -1.0], work.approach_speed)
    flip = lifted.copy()
    flip[:, 3] += math.pi
    qf, vf, okf = line_rates(arm, flip, [0.0, 0.0, -1.0], work.approach_speed)
    use = okf & (~okl | (np.abs(qf[:, 4] - roll) < np.abs(ql[:, 4] - roll)))
    if not (okl | okf).all():
        return None, None
    return np.where(use[:, None], qf, ql), np.where(use[:, None], vf, vl)


class _ReturnLegs:
    """:func:`leg_bound` of every (place, pick) pair of the return, from rest (L, 5) to the
    pick band tops (P, 5) moving at rates (P, 5), joint by joint: a joint whose values at the
    places and picks are those of the last call (theta1, d3 and the roll do not depend on the
    heights) reuses its (L, P) matrix."""

    def __init__(self, arm: Arm, scales) -> None:
        sv, sa, sj = scales
        self.V, self.A, self.J = arm.v_max * sv, arm.a_max * sa, arm.j_max * sj
        self.cache: dict[int, tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]] = {}

    def __call__(self, ql: np.ndarray, qp: np.ndarray, vp: np.ndarray) -> np.ndarray:
        out = None
        for j in range(ql.shape[1]):
            a, b, v = ql[:, j], qp[:, j], vp[:, j]
            hit = self.cache.get(j)
            if hit is not None and _same(hit[0], a) and _same(hit[1], b) and _same(hit[2], v):
                t = hit[3]
            else:
                d = b[None, :] - a[:, None]
                if np.all(np.abs(v[np.isfinite(v)]) < AT_REST):
                    t = rest_to_rest_duration(np.abs(d), self.V[j], self.A[j], self.J[j])
                else:
                    t = _moving_time(d, 0.0, v[None, :], self.V[j], self.A[j])
                self.cache[j] = (a, b, v, t)
            out = t if out is None else np.maximum(out, t)
        return out


def _same(x: np.ndarray, y: np.ndarray) -> bool:
    return x.shape == y.shape and bool(np.allclose(x, y, rtol=0.0, atol=1e-12, equal_nan=True))


def _band_top(arm: Arm, P: np.ndarray, z: float, work: CycleWork, up: bool):
    """Joints and rates at the band top above points P (N, 2) at brick height z: moving up at
    the retract speed (``up``) or down at the approach speed; the yaw radial."""
    yaw = np.arctan2(P[:, 1], P[:, 0])
    poses = np.c_[P, np.full(len(P), z + work.band), yaw]
    d = np.array([0.0, 0.0, 1.0 if up else -1.0])
    return line_rates(arm, poses, d, work.retract_speed if up else work.approach_speed)


def _reach(arm: Arm, P: np.ndarray, z: float) -> np.ndarray:
    """(N,) the brick at points P (N, 2) at height z is reachable (the band top is checked by
    :func:`_band_top`)."""
    poses = np.c_[P, np.full(len(P), z), np.arctan2(P[:, 1], P[:, 0])]
    return arm.inverse_batch(arm.brick_tool_pose_batch(poses))[1]


def best_picks(arm: Arm, mounts: dict, places, pick_heights, work: CycleWork, footprint,
               body=(0.10, 0.20), pick_clear: float = 0.15, separation: float = 0.10) -> Feasibility:
    """The least mean cycle [s] at a given stop: its bricks' ``places`` ((N, 4) arm frame, their
    own yaw) fixed, the applicator on the best of ``mounts`` (those it may clamp on there), and
    for every brick and pallet layer the best pick point on the grid (kept as in
    :func:`best_layout`, and ``separation`` from every place of the stop: the pallet is not on the
    wall). What pallet spots and mounts can still give at that stop; each brick's pick is chosen
    for it alone (one pallet serves them all), so it is a bound."""
    fixed = fixed_phases(work)
    fp_c, fp_h = _centre_half(footprint)
    L = np.atleast_2d(np.asarray(places, float))
    best: Feasibility | None = None
    for name, (mx, my, mz, myaw) in mounts.items():
        qm, vm = _pass_states(arm, (mx, my, mz, myaw), work)
        if qm is None:
            continue
        grid = _grid(np.array([mx, my]))
        keep = (_box_distance(grid, fp_c, fp_h, 0.0) >= pick_clear) & \
            (_box_distance(grid, (mx, my), (0.5 * (work.pass_length + body[0]), 0.5 * body[1]), myaw) >= pick_clear)
        d = np.hypot(grid[:, None, 0] - L[None, :, 0], grid[:, None, 1] - L[None, :, 1]).min(axis=1)
        P = grid[keep & (d >= separation)]
        if not len(P):
            continue
        ql, vl = _place_tops(arm, L, work, qm[1, 4])
        if ql is None:
            continue
        t_tp = leg_bound(arm, qm[1], vm[1], ql, vl, work.scales)
        legs = {"return": [], "transfer": [], "transfer_place": []}
        totals = []
        ret = _ReturnLegs(arm, work.scales)
        for zp in pick_heights:
            t_tr, qpd, vpd = _pick_legs(arm, P, zp, work, qm, vm)
            t_ret = ret(ql, qpd, vpd)  # (N, P): from each place's band top at rest
            tot = t_ret + t_tr[None, :]
            tot = np.where(np.isfinite(tot), tot, np.inf)
            k = np.argmin(tot, axis=1)
            rows = np.arange(len(L))
            if not np.isfinite(tot[rows, k]).all():
                totals = []
                break
            totals.extend((tot[rows, k] + t_tp).tolist())
            legs["return"].extend(t_ret[rows, k].tolist())
            legs["transfer"].extend(t_tr[k].tolist())
            legs["transfer_place"].extend(t_tp.tolist())
        if not totals:
            continue
        best = _better(best, fixed, legs, name, totals)
    if best is None:
        raise ValueError("no applicator mount has a reachable pass with picks around it for these places")
    return best


PALLET_YAWS = (0.0, math.pi / 4, math.pi / 2, 3 * math.pi / 4)  # [rad] pallet orientations tried (arm frame)


def best_pallet_layout(arm: Arm, mounts: dict, pick_heights, place_heights, work: CycleWork, footprint,
                       slots_xy, deck_half, body=(0.10, 0.20), pick_clear: float = 0.10,
                       place_clear: float = 0.20, separation: float = 0.10, places=None) -> Feasibility:
    """:func:`best_layout` with one pallet for every pick: its slots ``slots_xy`` ((S, 2) [m] in
    the deck frame, every layer alike) all used, so the cycle is the mean over its slots, layers
    and the courses. The deck (half sizes ``deck_half`` (2,) [m]) is centred on a grid point,
    turned by one of :data:`PALLET_YAWS`, kept ``pick_clear`` (the pallet gap) outside the
    vehicle's footprint and the applicator's body; for every slot and course the best place on
    the grid (``separation`` from that slot's point, looser than from the deck: still a bound).
    A slot's transfers are those of the grid point nearest it (within half a grid step). With
    ``places`` ((N, 4) arm frame, their own yaw: a planned stop's bricks) those are the places
    (``place_heights`` unused), every slot ``separation`` from each."""
    fixed = fixed_phases(work)
    fixed_s = sum(fixed.values())
    fp_c, fp_h = _centre_half(footprint)
    S = np.asarray(slots_xy, float)
    hx, hy = (float(v) for v in deck_half)
    corners = np.array([[hx, hy], [hx, -hy], [-hx, hy], [-hx, -hy]])
    best: Feasibility | None = None
    for name, (mx, my, mz, myaw) in mounts.items():
        qm, vm = _pass_states(arm, (mx, my, mz, myaw), work)
        if qm is None:
            continue
        grid = _grid(np.array([mx, my]))
        body_half = (0.5 * (work.pass_length + body[0]), 0.5 * body[1])
        P = grid  # any grid point may hold a slot; the deck's admissibility is checked per pallet pose
        acc = np.zeros(len(P))  # per grid point: the mean over the cycles of its transfers as a pick
        n = 0
        ret = _ReturnLegs(arm, work.scales)
        if places is not None:
            Lp = np.atleast_2d(np.asarray(places, float))
            ql, vl = _place_tops(arm, Lp, work, qm[1, 4])
            if ql is None:
                continue
            t_tp = leg_bound(arm, qm[1], vm[1], ql, vl, work.scales)
            near = np.hypot(Lp[:, None, 0] - P[None, :, 0], Lp[:, None, 1] - P[None, :, 1]).min(axis=0) < separation
        else:
            L = grid[(_box_distance(grid, fp_c, fp_h, 0.0) >= place_clear)
                     & (_box_distance(grid, (mx, my), body_half, myaw) >= place_clear)]
            far = np.hypot(L[:, None, 0] - P[None, :, 0], L[:, None, 1] - P[None, :, 1]) >= separation
        for zp in pick_heights:
            t_tr, qpd, vpd = _pick_legs(arm, P, zp, work, qm, vm)
            if places is not None:
                tot = ret(ql, qpd, vpd) + t_tp[:, None]
                acc += np.where(near, np.inf, np.mean(tot, axis=0)) + t_tr
                n += 1
                continue
            for zl in place_heights:
                ql, vl, okl = _band_top(arm, L, zl, work, up=False)
                ql[:, 4] = qm[1, 4]
                okl &= _reach(arm, L, zl)
                t_tp = np.where(okl, leg_bound(arm, qm[1], vm[1], ql, vl, work.scales), np.inf)
                tot = ret(ql, qpd, vpd) + t_tp[:, None]
                tot = np.where(far & np.isfinite(tot), tot, np.inf)
                acc += tot.min(axis=0) + t_tr
                n += 1
        acc /= max(n, 1)
        acc = np.where(np.isfinite(acc), acc, np.inf)  # NaN: a pose out of reach
        # every pallet pose: centre on a grid point, a yaw; its slots looked up on the grid
        index = {(int(round(x / GRID)), int(round(y / GRID))): i for i, (x, y) in enumerate(P)}
        for yaw in PALLET_YAWS:
            c, s = math.cos(yaw), math.sin(yaw)
            rot = np.array([[c, -s], [s, c]])
            off, cor = S @ rot.T, corners @ rot.T
            for ci, cen in enumerate(P):
                deck = cen + cor
                # the deck outside the vehicle and the applicator's body by the gap (plan view)
                if not _deck_clear(deck, fp_c, fp_h, (mx, my), body_half, myaw, pick_clear):
                    continue
                pts = cen + off
                keys = np.round(pts / GRID).astype(int)
                ids = [index.get((int(a), int(b))) for a, b in keys]
                if any(i is None for i in ids):
                    continue
                vals = acc[ids]
                if not np.all(np.isfinite(vals)):
                    continue
                cyc = fixed_s + float(np.mean(vals))
                if best is None or cyc < best.cycle_s:
                    best = Feasibility(fixed, {"transfers (all three)": float(np.mean(vals))}, name, cyc,
                                       fixed_s + float(np.max(vals)))
    if best is None:
        raise ValueError("no pallet pose keeps every slot in reach around any applicator mount")
    return best


def _deck_clear(deck: np.ndarray, fp_c, fp_h, body_c, body_half, body_yaw: float, gap: float) -> bool:
    """The deck (4 corners (4, 2)) at least ``gap`` from the vehicle's box and the applicator's
    body box (plan view): separating-axis test on the boxes grown by the gap."""
    return _separated(deck, _corners(fp_c, np.asarray(fp_h) + gap, 0.0)) and \
        _separated(deck, _corners(np.asarray(body_c, float), np.asarray(body_half) + gap, body_yaw))


def _corners(c, half, yaw: float) -> np.ndarray:
    cc, ss = math.cos(yaw), math.sin(yaw)
    loc = np.array([[1, 1], [1, -1], [-1, -1], [-1, 1]]) * np.asarray(half, float)
    return np.asarray(c, float) + loc @ np.array([[cc, -ss], [ss, cc]]).T


def _separated(a: np.ndarray, b: np.ndarray) -> bool:
    """Two convex quadrilaterals (4, 2) do not overlap (separating axis theorem)."""
    for poly in (a, b):
        for i in range(4):
            e = poly[(i + 1) % 4] - poly[i]
            ax = np.array([-e[1], e[0]])
            pa, pb = a @ ax, b @ ax
            if pa.max() <= pb.min() or pb.max() <= pa.min():
                return True
    return False
