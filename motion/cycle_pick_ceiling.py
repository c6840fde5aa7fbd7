"""The admissible-pick ceiling beside a straight wall: a true lower bound of the mean brick cycle
over every station beside the wall, every pallet spot the site planner may choose and every
applicator mount clear of the masonry (issue 18: is 300 bricks/h reachable on the garden wall?).

:mod:`motion.cycle_ceiling` splices the pick out of the slew's moves, so its pallet may stand
anywhere, also on the wall or on the vehicle, between the place and the mortar pass. Here the
pick is a point of the plan (arm base frame, a grid of ``pick_step`` [m]) that a pallet's slot
may hold: its deck holds the disc of radius ``pallet_inset`` [m] about every slot centre (the
least distance of a slot centre from the deck's edges), so the disc must keep

- ``vehicle_gap`` [m] from the vehicle's footprint (the planner's 0.9 ``PALLET_GAP`` buffer);
- ``body_gap_pallet`` [m] from the body of the mount the cycle uses (the applicator and the
  held brick at mid-pass stand lower than the full stack: rule ``pallet-clear-of-applicator``);
- ``wall_margin`` [m] from the wall's footprint (the planner's statics are the walls inflated by
  ``WALL_MARGIN``); beyond the wall's ends the pallet may stand in line with it;
- with ``same_side`` also on the vehicle's side of the wall (or beyond its ends): the planner
  takes a pallet across the wall by rule ``pallet-across-wall`` only for the bricks whose free
  motions over the masonry built by then clear it (:mod:`kbts.transfer_clearance`; the mortar
  pass at 0.75 m keeps the garden's courses above about 0.6 m from it), which this bound does
  not model, so both figures are given.

What the pallet's yaw gives is left free (the roll at the pick is not bounded per leg; the roll's
move from the place to the pass is spliced over the pick, as in :mod:`motion.cycle_ceiling`).

Per brick, the least over the stations (cells as in :mod:`motion.cycle_ceiling`: the brick's
along position relative to the station ``u`` and the gap at cell centres, slack ``delta`` their
half diagonal), the mounts, the pass's sense and the picks (slack ``pd`` the pick grid's half
diagonal) of

    fixed - place_retract + max(place_retract + max(R + Tr, S5), LIFT) + max(TP, tp2)

with, each a least time under the joint limits scaled by the rules' transfer fractions (theta1,
d3 and the roll stand still on the vertical lines of the clearance band: theta1 is the plan angle,
d3 a function of the plan radius alone, d2 of the height alone, the roll theta1 less the brick's
yaw):

- R: the return's theta1 and d3, rest to rest from the place's band top to the pick's
  (:func:`motion.profiles.rest_to_rest_duration`, jerk-limited, exact for one axis);
- Tr: the transfer's theta1 and d3 from rest at the pick to the pass start at the pass's rates
  (double integrator, :func:`motion.cycle_feasibility._moving_time`, jerk ignored);
- S5: theta1, d3 and the roll from the place (rest) to the pass start, spliced over the pick
  (they rest there: a bound of return + transfer however coarse the pick grid);
- LIFT: d2 over the place retract and the return, from the release (rest at the brick's height)
  to a pallet layer's band top moving down at the approach speed (spliced; or the retract's least
  time and a move from the band top at most at the retract's rate, whichever is larger), then from
  the layer's band top moving up at the retract speed to the pass (at rest on it), the least over
  the layers: it holds whether or not the place retract blends into the return;
- TP: theta1, d3 and the roll from the pass end to the place's band top (rest there), tp2 d2's.

Each travel is shortened by the slacks (a smaller travel never takes longer), the picks' and
places' reach widened by them, and the clearances shrunk by them: every station in a cell and every
slot in a pick cell is covered. Each brick has its own best station and pallet (a real station
lays many from one pallet), so the mean over the bricks bounds the mean cycle. The pitch, the
arm's links against the stack and the stack's height over the swings are not used (each only
weakens the bound). Units: m, rad, s; arm base frame unless said.

Result on the garden wall (``benchmarks/bench_cycle.py --feasibility-only``; 246 bricks, m4
mortar, the rules' transfer fractions v 0.8, a 1.0, j 0.512 of the description's limits):

- over every station beside the wall the mean cycle is at least 8.40 s (429 bricks/h; pallets on
  the vehicle's side 8.41 s, and at the planner's station gaps 8.52 s, 423/h); the slew ceiling's
  8.50 s rested on the arm at rest at the place's band top, which this bound does not need. Fixed
  work is 6.00 s of it (the mortar pass 2.15 s at the rule's 0.10 m/s, the lines at the rules'
  speeds, the grip and the release); the transfers 2.40 s are the lift d2 alone on 11 of the 12
  courses (the wrist's vertical travel between the course, the pallet layer and the pass's height
  at 0.48 m/s and 0.75 m/s^2 at the wrist: 3.90 s a brick on the first course, 0.79 s on the
  ninth, where the slew and the radial bind at 1.00 s). So 300 bricks/h (11.8 s a cycle with
  the ~2 % of drives, localisation and levelling) is NOT excluded by this robot's limits, the
  technology rules and the planner's pallet rules: admissible pallet spots lie on the slew's path
  (ahead of the vehicle, between it and a far wall, across the wall);
- at the garden's stops as the planner set them before the rule ``station-shortest-cycles``
  (S1 0.05 m from the wall's margin, S2 0.45 m) it was at least 13.13 s with their pallets and
  mounts (274/h), 12.37 s with any pallet spot (291/h): the stops' gap to the wall, which keeps
  the wall-side mounts off, bound. With that rule (both stops 0.25 m from the margin, every
  mount clear) the bound with a pallet point per brick is 11.13 s (323/h); with each stop's
  planned pallet and each slot used once (``benchmarks/bench_pallets_per_stop.py --bound``)
  12.45 s as the planner deals the slots (289/h), 12.08 s with the best dealing within each
  layer (298/h), and two pallets a stop 12.05 s (299/h): at these stops 300/h with drives
  (about 2 % of the run) is out of reach by the bound with the planner's candidate spots (decks
  anywhere the pallet rules admit, on a 0.1 m grid, do better: ``bench_run_ceiling.py``);
- the planner's pallet spot is also this bound's best of its admissible spots at both stops (rank
  correlation of estimate and bound 0.98 / 0.95); the simulated cycle (14.6 s) is some 1.2 x this
  bound: the rest of the gap is in the transfers as executed.

Per station, per layer (session 10, ``benchmarks/bench_run_ceiling.py``):
:func:`motion.cycle_stop_ceiling.station_bounds` gives each brick's bound at each station of a grid
(exact stations, no cell slack: what a stop that lays it there allows),
:func:`motion.cycle_stop_ceiling.stop_layouts` the best k stops each laying one stretch of the
wall from the table (a design, not a bound), and ``by_layer`` / :func:`layer_dealing` the bound
with the bricks dealt to P pallets' layers, each slot once (8.45 s with one pallet: the layers
cost 0.05 s over the ceiling's 8.40 s). At today's stops (S1 1.99 m heading 180 deg, S2 2.75 m
heading 0, both 0.25 m from the margin) the bound with a pick point per brick is 9.72 s; with
each brick's own dealt slot 12.47 s (:mod:`motion.cycle_station_bound`), which the simulated
14.59 s cycle exceeds 1.17 x.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from motion.arm import Arm
from motion.cycle_ceiling import HEADINGS, CeilingGeometry, _d3_table, _wrap, radial_envelope
from motion.cycle_feasibility import CycleWork, _moving_time, _pass_states, fixed_phases, line_rates
from motion.profiles import rest_to_rest_duration


@dataclass(frozen=True)
class PalletClearance:
    """Where a pallet's slot may be (SI, module docstring): ``pallet_inset`` [m] a slot centre's
    least distance from its deck's edges; ``vehicle_gap``, ``body_gap_pallet``, ``wall_margin`` [m]
    the deck's least distances from the vehicle, the applicator's body and the wall; ``same_side``
    the pallet on the vehicle's side of the wall (or beyond its ends)."""

    pallet_inset: float
    vehicle_gap: float
    body_gap_pallet: float
    wall_margin: float
    same_side: bool = False


@dataclass(frozen=True)
class PickCeiling:
    """The bound: ``fixed_s`` [s] the fixed work, ``per_brick`` (N,) [s] each brick's least
    transfers, ``cycle_s`` [s] the mean cycle bound, ``best`` the least brick's station, mount and
    pick (dict), ``delta`` and ``pd`` [m] the cells' slacks; ``per_layer`` (N, L) [s] each
    brick's least transfers picked from each pallet layer (``by_layer``, else None)."""

    fixed_s: float
    per_brick: np.ndarray
    cycle_s: float
    best: dict
    delta: float
    pd: float
    per_layer: np.ndarray | None = None

    @property
    def bricks_per_hour(self) -> float:
        return 3600.0 / self.cycle_s


def _rect_distance(P: np.ndarray, centre, half, yaw: float) -> np.ndarray:
    """(N,) [m] plan-view distance of points P (N, 2) from a box (centre, half sizes, yaw); 0 inside."""
    c, s = math.cos(yaw), math.sin(yaw)
    x, y = P[:, 0] - centre[0], P[:, 1] - centre[1]
    u, v = np.abs(c * x + s * y) - half[0], np.abs(-s * x + c * y) - half[1]
    return np.hypot(np.maximum(u, 0.0), np.maximum(v, 0.0))


def lift_splice(arm: Arm, work: CycleWork, mount_z: float, pick_heights,
                place_heights, per_layer: bool = False) -> tuple[np.ndarray, np.ndarray]:
    """d2 (a function of the height alone): (place retract + return + transfer [s] per place
    height, the least over the pick layers: from rest at the brick's height to the layer's band
    top moving down at the approach speed, then from it moving up at the retract speed to the
    pass at rest; transfer_place [s] per place height: from the pass to the place's band top
    moving down), double-integrator least times under the scaled limits. ``per_layer``: the
    first (place heights, pick layers) [s], each layer's own."""
    sv, sa, _ = work.scales
    V, A = float(arm.v_max[1] * sv), float(arm.a_max[1] * sa)
    r0 = 0.9  # [m] any radius in reach: d2 does not depend on it

    def d2(z, up, speed):
        z = np.asarray(z, float)
        q, qd, ok = line_rates(arm, np.c_[np.full(len(z), r0), np.zeros(len(z)), z, np.zeros(len(z))],
                               [0.0, 0.0, 1.0 if up else -1.0], speed)
        if not ok.all():
            raise ValueError(f"a height is out of reach at r = {r0} m: {z[~ok]}")
        return q[:, 1], qd[:, 1]

    zl = np.asarray(place_heights, float)
    zp = np.asarray(pick_heights, float) + work.band
    q_rel, _ = d2(zl, True, work.retract_speed)
    ql, vl = d2(zl + work.band, False, work.approach_speed)
    qpd, vpd = d2(zp, False, work.approach_speed)
    qpu, vpu = d2(zp, True, work.retract_speed)
    qm, _ = d2(np.array([mount_z]), False, work.approach_speed)
    spliced = _moving_time(qpd[None, :] - q_rel[:, None], 0.0, vpd[None, :], V, A)
    # or the band at the retract's least time, then from its top at most at the retract's rate w:
    # a move starting at w is one from rest less the w / A it takes to reach w (towards the pick;
    # away from it, rest is the better start)
    qlt, w = d2(zl + work.band, True, work.retract_speed)
    d = qpd[None, :] - qlt[:, None]
    from_top = _moving_time(d, 0.0, vpd[None, :], V, A) - np.where(d * w[:, None] > 0, np.abs(w)[:, None] / A, 0.0)
    ret = np.maximum(spliced, fixed_phases(work)["place_retract"] + np.maximum(from_top, 0.0))
    tr = _moving_time(qm[0] - qpu, vpu, 0.0, V, A)
    tp = _moving_time(ql - qm[0], 0.0, vl, V, A)
    full = ret + tr[None, :]
    return (full if per_layer else full.min(axis=1)), tp


def _pick_grid(r_lo: float, r_hi: float, step: float) -> np.ndarray:
    """(G, 2) the centres of a ``step`` grid in the plan whose cells meet the annulus."""
    pd = step / math.sqrt(2.0)
    ax = np.arange(-r_hi - step, r_hi + step, step) + step / 2
    X, Y = np.meshgrid(ax, ax)
    P = np.c_[X.ravel(), Y.ravel()]
    r = np.hypot(P[:, 0], P[:, 1])
    return P[(r >= r_lo - pd) & (r <= r_hi + pd)]


def _body_sep(s: np.ndarray, base0, h: float, mount, work: CycleWork, geo: CeilingGeometry,
              wall_rect) -> np.ndarray:
    """(...) bool: the applicator's body on ``mount`` misses the wall rectangle ``wall_rect``
    (x0, x1, y0, y1 in the wall frame, already shrunk) for the arm base at (s + base0[0],
    base0[1]), the vehicle at yaw ``h`` to the wall; or stands above or below the wall. The
    separating-axis test over the four axes, linear in s."""
    mx, my, mz, myaw = mount
    L, W, H = geo.body
    top = geo.base_z + mz - 0.5 * geo.brick_height - geo.body_gap
    if top - H >= geo.height - geo.shrink or top <= geo.shrink:
        return np.ones(np.shape(s), bool)
    c, sn = math.cos(h), math.sin(h)
    cx0, cy = base0[0] + c * mx - sn * my, base0[1] + sn * mx + c * my
    yaw = h + myaw
    hb = np.array([0.5 * (work.pass_length + L), 0.5 * W])
    cc, ss = math.cos(yaw), math.sin(yaw)
    loc = np.array([[1, 1], [1, -1], [-1, -1], [-1, 1]]) * hb @ np.array([[cc, -ss], [ss, cc]]).T
    body0 = np.array([cx0, cy]) + loc  # at s = 0
    x0, x1, y0, y1 = wall_rect
    wall = np.array([[x0, y0], [x1, y0], [x1, y1], [x0, y1]])
    out = np.zeros(np.shape(s), bool)
    for axis in (np.array([1.0, 0.0]), np.array([0.0, 1.0]), np.array([cc, ss]), np.array([-ss, cc])):
        pb, pw = body0 @ axis, wall @ axis
        shift = np.asarray(s) * axis[0]  # the body moves by s along the wall's x
        out |= (pb.max() + shift <= pw.min()) | (pb.min() + shift >= pw.max())
    return out



@dataclass(frozen=True)
class _Prep:
    """What every station of the bound shares (:func:`_prepare`): the joint limits, the bricks'
    distinct x and heights, the reach tables, the picks and the per-mount pieces."""

    V: np.ndarray
    A: np.ndarray
    J: np.ndarray
    heights: np.ndarray
    bx: np.ndarray
    inverse: np.ndarray
    course: np.ndarray
    env: np.ndarray
    r_hi: float
    rt: np.ndarray
    d3t: np.ndarray
    d3_slope: float
    pd: float
    clear: PalletClearance
    G: np.ndarray
    thg: np.ndarray
    d3g: np.ndarray
    slack_g: np.ndarray
    slack3g: np.ndarray
    per_mount: dict
    mt: object


def _prepare(arm: Arm, mounts: dict, work: CycleWork, geo: CeilingGeometry, clear: PalletClearance, bricks,
             pick_heights, pick_step: float, picks) -> _Prep:
    """The station-independent part of :func:`wall_pick_ceiling` (its arguments)."""
    sv, sa, sj = work.scales
    V, A, J = arm.v_max * sv, arm.a_max * sa, arm.j_max * sj
    B = np.atleast_2d(np.asarray(bricks, float))
    heights = np.unique(np.round(B[:, 1], 6))
    bx, inverse = np.unique(np.round(B[:, 0], 6), return_inverse=True)
    course = np.searchsorted(heights, np.round(B[:, 1], 6))
    env = np.array([radial_envelope(arm, [z], work.band) for z in heights])  # (C, 2) per course
    p_lo, p_hi = radial_envelope(arm, pick_heights, work.band)
    r_lo, r_hi = float(min(env[:, 0].min(), p_lo)), float(max(env[:, 1].max(), p_hi))
    rt, d3t, d3_slope = _d3_table(arm, float(heights.mean()), r_lo, r_hi)
    pd = pick_step / math.sqrt(2.0)
    # the picks (arm frame): in the pallets' reach, the deck's disc off the vehicle
    ax_, ay_ = geo.arm_xy
    if picks is not None:
        G, pd = np.atleast_2d(np.asarray(picks, float))[:, :2], 0.0
        clear = PalletClearance(0.0, -np.inf, -np.inf, -np.inf)
    else:
        G = _pick_grid(p_lo, p_hi, pick_step)
    fp_c = (-ax_, -ay_)  # the vehicle's centre in the arm frame (yaw 0)
    if geo.length <= 0:
        raise ValueError("the pick ceiling needs the vehicle's length (CeilingGeometry.length)")
    fp_h = (geo.length / 2, geo.width / 2)
    keep = _rect_distance(G, fp_c, fp_h, 0.0) >= clear.vehicle_gap + clear.pallet_inset - pd
    G = G[keep]
    rg = np.hypot(G[:, 0], G[:, 1])
    thg = np.arctan2(G[:, 1], G[:, 0])
    d3g = np.interp(rg, rt, d3t)
    slack_g = np.arcsin(np.clip(pd / np.maximum(rg, 1e-9), 0.0, 1.0))
    slack3g = 1.01 * d3_slope * pd + np.where((rg < rt[0] - pd) | (rg > rt[-1] + pd), np.inf, 0.0)

    def mt(d, w0, w1, j):  # either sense, nondecreasing in |d|
        d = np.abs(d)
        return np.minimum(_moving_time(d, w0, w1, V[j], A[j]), _moving_time(-d, w0, w1, V[j], A[j]))

    per_mount = {}
    for name, m in mounts.items():
        qm, vm = _pass_states(arm, m, work)
        if qm is None:
            continue
        body_ok = _rect_distance(G, m[:2], (0.5 * (work.pass_length + geo.body[0]), 0.5 * geo.body[1]), m[3]) \
            >= clear.body_gap_pallet + clear.pallet_inset - pd
        dirs = []
        for qa, va, qb, vb in [(qm[0], vm[0], qm[1], vm[1]), (qm[1], -vm[1], qm[0], -vm[0])]:
            # the transfer's theta1 and d3: from rest at the pick to the pass start
            t1 = mt(np.maximum(_wrap(qa[0] - thg, 2 * math.pi) - slack_g, 0.0), 0.0, va[0], 0)
            t3 = mt(np.maximum(np.abs(qa[2] - d3g) - slack3g, 0.0), 0.0, va[2], 2)
            dirs.append((qa, va, qb, vb, np.where(body_ok, np.maximum(t1, t3), np.inf)))
        lr_layers, lt = lift_splice(arm, work, m[2], pick_heights, heights, per_layer=True)
        per_mount[name] = (dirs, lr_layers.min(axis=1), lt, lr_layers)
    if not per_mount:
        raise ValueError("no applicator mount has a reachable pass")
    return _Prep(V, A, J, heights, bx, inverse, course, env, r_hi, rt, d3t, d3_slope, pd, clear, G, thg, d3g,
                 slack_g, slack3g, per_mount, mt)


def place_terms(mt, qa, va, qb, vb, th, roll, d3, slack, slack3):
    """(S5, TP) [s] of the bound (module docstring) for places at plan angle ``th``, roll ``roll``
    [rad] and d3 ``d3`` [m] (arrays), the pass run from (qa, va) to (qb, vb): theta1, d3 and the
    roll from the place (rest) to the pass start, spliced over the pick; and from the pass end to
    the place (rest). ``slack`` [rad] and ``slack3`` [m] shorten the travels (cells); ``mt`` the
    least time of a joint's travel between end rates (``mt(d, w0, w1, joint)``)."""
    S5 = np.maximum(np.maximum(mt(np.maximum(_wrap(qa[4] - roll, math.pi) - slack, 0.0), 0.0, va[4], 4),
                               mt(np.maximum(_wrap(qa[0] - th, 2 * math.pi) - slack, 0.0), 0.0, va[0], 0)),
                    mt(np.maximum(np.abs(qa[2] - d3) - slack3, 0.0), 0.0, va[2], 2))
    TP = np.maximum(np.maximum(mt(np.maximum(_wrap(th - qb[0], 2 * math.pi) - slack, 0.0), vb[0], 0.0, 0),
                               mt(np.maximum(np.abs(d3 - qb[2]) - slack3, 0.0), vb[2], 0.0, 2)),
                    mt(np.maximum(_wrap(roll - qb[4], math.pi) - slack, 0.0), vb[4], 0.0, 4))
    return S5, TP


def wall_pick_ceiling(arm: Arm, mounts: dict, work: CycleWork, geo: CeilingGeometry, clear: PalletClearance,
                      bricks, pick_heights, step: float = 0.05, gap_step: float = 0.03, pick_step: float = 0.08,
                      max_gap: float | None = None, headings=HEADINGS, picks=None,
                      station_s: float | None = None, sides=(1.0, -1.0), by_layer: bool = False) -> PickCeiling:
    """The admissible-pick ceiling (module docstring) for ``bricks`` ((N, 2): x along the wall
    [m], wall frame; z of the centre, arm frame [m]) picked from pallet layers at
    ``pick_heights`` (brick centres, arm frame [m]), the applicator on any of ``mounts`` (name ->
    (x, y, z, pass yaw) arm frame) whose body clears the wall there; station gaps up to
    ``max_gap`` [m] (None: as far as any brick is in reach). ``picks`` ((P, 2) arm frame [m]):
    the picks are these points (a given pallet's slots, taken as admissible; no pick slack)
    instead of the grid: the bound of a stop with its pallet where it is. ``station_s`` [m]: the
    arm base's coordinate along the wall is this (a planned stop: every brick at its own place
    relative to it, no slack along) instead of any; ``sides``: the wall-frame sides (+1: the
    vehicle's centre at +y) the stations stand on. ``by_layer``: also each brick's bound with
    its pick on each layer of ``pick_heights`` (:attr:`PickCeiling.per_layer`; a pallet's
    layers hold a number of slots each, :func:`layer_dealing`)."""
    pp = _prepare(arm, mounts, work, geo, clear, bricks, pick_heights, pick_step, picks)
    V, A, J, heights, bx, inverse, course, env, r_hi = pp.V, pp.A, pp.J, pp.heights, pp.bx, pp.inverse, pp.course, \
        pp.env, pp.r_hi
    rt, d3t, d3_slope, pd, clear, G, thg, d3g = pp.rt, pp.d3t, pp.d3_slope, pp.pd, pp.clear, pp.G, pp.thg, pp.d3g
    slack_g, slack3g, per_mount, mt = pp.slack_g, pp.slack3g, pp.per_mount, pp.mt
    delta = math.hypot(0.0 if station_s is not None else step / 2, gap_step / 2)
    x0, x1 = geo.wall_x
    t2 = geo.thickness / 2
    ax_, ay_ = geo.arm_xy
    retract = fixed_phases(work)["place_retract"]
    fixed_s = sum(fixed_phases(work).values())
    per = np.full((len(bx), len(heights)), np.inf)
    per_l = np.full((len(bx), len(heights), len(pick_heights)), np.inf) if by_layer else None
    best = {"transfers": math.inf}
    wall_rect = (x0 + step / 2 + geo.shrink, x1 - step / 2 - geo.shrink, -t2 + gap_step / 2 + geo.shrink,
                 t2 - gap_step / 2 - geo.shrink)
    R_eff = clear.wall_margin + clear.pallet_inset - delta - pd  # the pick's least distance from the wall
    gaps = np.arange(0.0, r_hi + delta if max_gap is None else max_gap, gap_step) + gap_step / 2
    rh_c = env[:, 1][None, :] + delta
    rl_c = env[:, 0][None, :] - delta
    for side in sides:
        for h in headings:
            c, sn = math.cos(h), math.sin(h)
            for gap in gaps:
                off = side * (t2 + geo.margin + gap + geo.width / 2)
                base0 = (c * ax_ - sn * ay_, off + sn * ax_ + c * ay_)  # the arm base at s = 0 (wall frame)
                if abs(base0[1]) - t2 > r_hi + delta:
                    continue
                # places: u = brick x - station s on a step grid; arm frame R(-h) (u - base0x, -base0y)
                span = math.sqrt(max((r_hi + delta) ** 2 - (abs(base0[1]) - t2) ** 2, 0.0)) + step
                if station_s is None:
                    u = np.arange(base0[0] - span, base0[0] + span, step)
                else:  # the arm base at station_s: base0[0] + s
                    u = bx - (station_s - base0[0])
                dx, dy = u - base0[0], -base0[1]
                px, py = c * dx + sn * dy, -sn * dx + c * dy
                r = np.hypot(px, py)
                reach = (r[:, None] >= rl_c) & (r[:, None] <= rh_c) & (r[:, None] > delta)  # (U, C)
                if not reach.any():
                    continue
                th = np.arctan2(py, px)
                roll = th + h
                d3 = np.interp(r, rt, d3t)
                slack = np.arcsin(np.clip(delta / np.maximum(r, 1e-9), 0.0, 1.0))
                slack3 = 1.01 * d3_slope * delta + np.where((r < rt[0]) | (r > rt[-1]), np.inf, 0.0)
                # the return's theta1 and d3, rest to rest (U, G)
                R1 = rest_to_rest_duration(np.maximum(_wrap(th[:, None] - thg[None, :], 2 * math.pi)
                                                      - slack[:, None] - slack_g[None, :], 0.0), V[0], A[0], J[0])
                R3 = rest_to_rest_duration(np.maximum(np.abs(d3[:, None] - d3g[None, :])
                                                      - slack3[:, None] - slack3g[None, :], 0.0), V[2], A[2], J[2])
                R = np.maximum(R1, R3)
                # the picks in the wall frame at s = 0: (a, b); the wall across them
                a_g = base0[0] + c * G[:, 0] - sn * G[:, 1]
                b_g = base0[1] + sn * G[:, 0] + c * G[:, 1]
                dyg = np.maximum(np.abs(b_g) - t2, 0.0)
                free = dyg >= R_eff  # clear of the wall wherever the station stands along it
                if clear.same_side:
                    free &= np.sign(b_g) == np.sign(off)
                w_g = np.where(dyg < R_eff, np.sqrt(np.maximum(R_eff ** 2 - dyg ** 2, 0.0)), max(R_eff, 0.0))
                # a strip pick is clear where the station puts it beyond an end:
                # x_b - u + a_g <= x0 - w_g or >= x1 + w_g
                strip = np.flatnonzero(~free & np.isfinite(slack3g))
                s_b = bx[:, None] - u[None, :]  # (X, U) the stations
                for name, (dirs, lr, lt, lr_layers) in per_mount.items():
                    body = _body_sep(s_b, base0, h, mounts[name], work, geo, wall_rect)  # (X, U)
                    if not body.any():
                        continue
                    for qa, va, qb, vb, Tr in dirs:
                        Atot = R + Tr[None, :]  # (U, G)
                        M = np.where(free[None, :], Atot, np.inf).min(axis=1)  # (U,)
                        MX = np.broadcast_to(M, s_b.shape).copy()
                        if len(strip):
                            As = Atot[:, strip]  # (U, Gs)
                            lo = x0 - w_g[strip][None, :] - a_g[strip][None, :] + u[:, None]  # x_b <= lo
                            hi = x1 + w_g[strip][None, :] - a_g[strip][None, :] + u[:, None]  # x_b >= hi
                            MX = np.minimum(MX, _threshold_min(As, lo, bx, below=True))
                            MX = np.minimum(MX, _threshold_min(As, hi, bx, below=False))
                        # theta1, d3 and the roll spliced over the pick (:mod:`motion.cycle_ceiling`)
                        S5, TP = place_terms(mt, qa, va, qb, vb, th, roll, d3, slack, slack3)  # (U,) each
                        first = np.maximum(retract + np.maximum(MX, S5[None, :])[:, :, None], lr[None, None, :])
                        T = first - retract + np.maximum(TP[None, :, None], lt[None, None, :])  # (X, U, C)
                        T = np.where(body[:, :, None] & reach[None, :, :], T, np.inf)
                        if station_s is not None:  # brick i at its own u_i only
                            T = np.where(np.eye(len(bx), dtype=bool)[:, :, None], T, np.inf)
                        per = np.minimum(per, T.min(axis=1))
                        if by_layer:  # the same with each layer's own lift
                            ok = body[:, :, None] & reach[None, :, :]
                            if station_s is not None:
                                ok = ok & np.eye(len(bx), dtype=bool)[:, :, None]
                            lastp = np.maximum(TP[None, :, None], lt[None, None, :])  # (1, U, C)
                            for li in range(lr_layers.shape[1]):
                                TL = np.maximum(retract + np.maximum(MX, S5[None, :])[:, :, None],
                                                lr_layers[None, None, :, li]) - retract + lastp
                                per_l[:, :, li] = np.minimum(per_l[:, :, li], np.where(ok, TL, np.inf).min(axis=1))
                        i, j, k = np.unravel_index(int(T.argmin()), T.shape)
                        if T[i, j, k] < best["transfers"]:
                            best = {"transfers": float(T[i, j, k]), "side": side, "heading": h, "gap": float(gap),
                                    "s": float(bx[i] - u[j]), "mount": name, "brick_x": float(bx[i]),
                                    "brick_z": float(heights[k])}
    pb = per[inverse, course]
    if not np.isfinite(pb).all():
        raise ValueError("a brick is out of reach of every station with a clear mount and a pallet spot")
    return PickCeiling(fixed_s, pb, fixed_s + float(pb.mean()), best, delta, pd,
                       None if per_l is None else per_l[inverse, course])


def _threshold_min(A: np.ndarray, lim: np.ndarray, xs: np.ndarray, below: bool) -> np.ndarray:
    """(X, U): for each x of ``xs`` (X,) and row u, the least A[u, g] (U, G) over the g with
    x <= lim[u, g] (``below``) or x >= lim[u, g]; inf where none."""
    U, Gs = A.shape
    order = np.argsort(lim, axis=1, kind="stable")
    L = np.take_along_axis(lim, order, axis=1)
    As = np.take_along_axis(A, order, axis=1)
    out = np.full((len(xs), U), np.inf)
    for k in range(U):
        if below:  # suffix minima: the g with lim >= x
            suf = np.minimum.accumulate(As[k, ::-1])[::-1]
            idx = np.searchsorted(L[k], xs, side="left")
            ok = idx < Gs
            out[ok, k] = suf[idx[ok]]
        else:  # prefix minima: the g with lim <= x
            pre = np.minimum.accumulate(As[k])
            idx = np.searchsorted(L[k], xs, side="right") - 1
            ok = idx >= 0
            out[ok, k] = pre[idx[ok]]
    return out


def layer_dealing(per_layer: np.ndarray, slots_per_layer: int, pallets: int) -> np.ndarray:
    """(N,) [s] each brick's bound when the bricks are dealt to the layers of ``pallets`` pallets
    of ``slots_per_layer`` slots a layer at the least summed bound (``per_layer`` (N, L) [s], as
    :attr:`PickCeiling.per_layer`): every slot holds one brick, so a layer feeds at most
    ``pallets * slots_per_layer`` bricks. The stack's order (a layer after the one above it) and
    the slots' places on the deck are relaxed: a bound of any dealing from that many pallets,
    wherever they and the stations stand."""
    from scipy.optimize import linear_sum_assignment

    cap = pallets * slots_per_layer
    N, L = per_layer.shape
    if cap * L < N:
        raise ValueError(f"pallets: {pallets} pallets of {cap // max(pallets, 1)} slots a layer hold fewer than "
                         f"{N} bricks")
    big = np.where(np.isfinite(per_layer), per_layer, 1e9)
    cost = np.repeat(big, min(cap, N), axis=1)  # (N, L * min(cap, N)): layer l's slots side by side
    rows, cols = linear_sum_assignment(cost)
    out = np.empty(N)
    out[rows] = per_layer[rows, cols // min(cap, N)]
    return out
