"""The admissible-pick bound at a given station with a real pallet's slots (issue 18: what a
planner with real pallets could reach at chosen stops).

:mod:`motion.cycle_pick_ceiling` gives each brick its own pick point; a real pallet has its
slots on one deck, each slot holds one brick a layer. Here, at one station (side, heading
[rad], gap [m] from the wall's margin, the arm base's coordinate ``s`` [m] along the wall):

- :func:`pick_table`: each brick's bound (the same terms as
  :func:`motion.cycle_pick_ceiling.wall_pick_ceiling`, exact station, exact picks: no slack)
  picked at each of given points on each pallet layer: (N, P, L) [s];
- :func:`best_deck`: the pallet deck (its slot pattern, centred on a grid point of the arm frame,
  turned 0 or 90 deg) whose slots, each used once on each layer, give the stop's bricks the least
  summed bound (the bricks dealt to the slots at the least sum: the stack's order relaxed, so a
  bound for that deck); kept ``vehicle_gap`` off the vehicle and ``wall_margin`` off the wall as
  the planner keeps pallets (``clear.same_side``: and on the vehicle's side of the wall or beyond
  its ends), every slot in reach. A grid optimum over the decks (not a bound over
  every spot); other stops' pallets and the drives are not checked.

Units: m, rad, s; arm base frame unless said.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from motion.arm import Arm
from motion.cycle_ceiling import CeilingGeometry, _wrap, radial_envelope
from motion.cycle_feasibility import CycleWork, _corners, _separated, fixed_phases
from motion.cycle_pick_ceiling import PalletClearance, _body_sep, _prepare, place_terms
from motion.profiles import rest_to_rest_duration


def footprint(geo: CeilingGeometry, station, grow: float = 0.0) -> np.ndarray:
    """(4, 2) [m] the vehicle's footprint at ``station`` (side, heading, gap, s) in the wall
    frame, grown by ``grow`` [m] each side."""
    side, h, gap, s_al = station
    b0 = _base0(geo, side, h, gap)
    c, sn = math.cos(h), math.sin(h)
    ax_, ay_ = geo.arm_xy
    centre = (s_al - b0[0], b0[1] - (sn * ax_ + c * ay_))
    return _corners(centre, (geo.length / 2 + grow, geo.width / 2 + grow), h)


def _base0(geo: CeilingGeometry, side: float, h: float, gap: float) -> tuple[float, float]:
    """The arm base (wall frame) with the vehicle's centre at along 0, ``gap`` from the margin."""
    c, sn = math.cos(h), math.sin(h)
    ax_, ay_ = geo.arm_xy
    off = side * (geo.thickness / 2 + geo.margin + gap + geo.width / 2)
    return c * ax_ - sn * ay_, off + sn * ax_ + c * ay_


def pick_table(arm: Arm, mounts: dict, work: CycleWork, geo: CeilingGeometry, bricks, picks, pick_heights,
               station) -> np.ndarray:
    """(N, P, L) [s] the least transfers of each of ``bricks`` ((N, 2): along the wall, arm-frame z
    [m]) picked at each of ``picks`` ((P, 2) arm frame [m], taken as admissible) on each layer of
    ``pick_heights`` [m], from ``station`` (side, heading, gap, s) with the best of ``mounts``
    whose body clears the wall there; inf out of reach or with no clear mount."""
    side, h, gap, s_al = station
    pp = _prepare(arm, mounts, work, geo, PalletClearance(0.0, -np.inf, -np.inf, -np.inf), bricks, pick_heights,
                  0.1, picks)
    V, A, J, mt = pp.V, pp.A, pp.J, pp.mt
    B = np.atleast_2d(np.asarray(bricks, float))
    c, sn = math.cos(h), math.sin(h)
    base0 = _base0(geo, side, h, gap)
    dx, dy = B[:, 0] - s_al, -base0[1]
    px, py = c * dx + sn * dy, -sn * dx + c * dy
    r = np.hypot(px, py)
    env = pp.env[pp.course]
    reach = (r >= env[:, 0]) & (r <= env[:, 1])
    th = np.arctan2(py, px)
    roll = th + h
    d3 = np.interp(r, pp.rt, pp.d3t)
    slack3 = np.where((r < pp.rt[0]) | (r > pp.rt[-1]), np.inf, 0.0)
    R = np.maximum(rest_to_rest_duration(_wrap(th[:, None] - pp.thg[None, :], 2 * math.pi), V[0], A[0], J[0]),
                   rest_to_rest_duration(np.maximum(np.abs(d3[:, None] - pp.d3g[None, :]) - slack3[:, None], 0.0),
                                         V[2], A[2], J[2]))  # (N, P)
    t2 = geo.thickness / 2
    x0, x1 = geo.wall_x
    wall_rect = (x0 + geo.shrink, x1 - geo.shrink, -t2 + geo.shrink, t2 - geo.shrink)
    retract = fixed_phases(work)["place_retract"]
    out = np.full((len(B), len(pp.G), len(pick_heights)), np.inf)
    for name, (dirs, _, lt, lr_layers) in pp.per_mount.items():
        if not _body_sep(np.array([s_al - base0[0]]), base0, h, mounts[name], work, geo, wall_rect)[0]:
            continue
        for qa, va, qb, vb, Tr in dirs:
            S5, TP = place_terms(mt, qa, va, qb, vb, th, roll, d3, 0.0, slack3)
            first = retract + np.maximum(R + Tr[None, :], S5[:, None])  # (N, P)
            last = np.maximum(TP, lt[pp.course])  # (N,)
            for li in range(len(pick_heights)):
                T = np.maximum(first, lr_layers[pp.course, li][:, None]) - retract + last[:, None]
                out[:, :, li] = np.minimum(out[:, :, li], np.where(reach[:, None], T, np.inf))
    return out


def deal(C: np.ndarray) -> np.ndarray:
    """(N,) [s] each brick's bound when the N bricks are dealt to the (P, L) slots of ``C``
    ((N, P, L) [s]) each at most once, at the least sum (inf where no dealing reaches all)."""
    from scipy.optimize import linear_sum_assignment

    N = C.shape[0]
    flat = C.reshape(N, -1)
    ok = np.isfinite(flat)
    if flat.shape[1] < N or not ok.any(axis=1).all():
        return np.full(N, np.inf)
    rows, cols = linear_sum_assignment(np.where(ok, flat, 1e9))
    out = np.empty(N)
    out[rows] = flat[rows, cols]
    return out


@dataclass(frozen=True)
class Deck:
    """The best deck(s) at a station (:func:`best_deck`): ``cycle_s`` [s] the stop's mean cycle
    bound, ``centres`` ((2,) [m] each) and ``yaws`` [rad] the decks in the arm frame, ``decks``
    the number of admissible decks weighed."""

    cycle_s: float
    centres: tuple
    yaws: tuple
    decks: int

    @property
    def bricks_per_hour(self) -> float:
        return 3600.0 / self.cycle_s


def best_deck(arm: Arm, mounts: dict, work: CycleWork, geo: CeilingGeometry, clear: PalletClearance, bricks,
              slots_xy, deck_half, pick_heights, station, step: float = 0.10, yaws=(0.0, math.pi / 2),
              pallets: int = 1, keep_out=()) -> Deck:
    """The deck (module docstring) for the station's ``bricks`` ((N, 2) as :func:`pick_table`):
    ``slots_xy`` (S, 2) [m] the slot centres in the deck frame, ``deck_half`` (2,) [m] its half
    sizes, ``pick_heights`` its layers (brick centres, arm frame) [m]; centres on a ``step`` grid.
    ``pallets`` > 1: that many decks, not overlapping, the bricks dealt over all their slots,
    taken greedily (each the best beside those before, then each re-taken once beside the others):
    a design, not the best set. ``keep_out``: convex quadrilaterals ((4, 2) [m], wall frame) no deck
    may overlap (other stops' footprints, the vehicle's way between them)."""
    side, h, gap, s_al = station
    S = np.asarray(slots_xy, float)
    hx, hy = (float(v) for v in deck_half)
    base0 = _base0(geo, side, h, gap)
    c, sn = math.cos(h), math.sin(h)
    # the vehicle and the wall (grown by the planner's gaps) in the arm frame
    ax_, ay_ = geo.arm_xy
    vehicle = _corners((-ax_, -ay_), (geo.length / 2 + clear.vehicle_gap, geo.width / 2 + clear.vehicle_gap), 0.0)
    x0, x1 = geo.wall_x
    wc = np.array([(x0 + x1) / 2 - s_al, -base0[1]])  # the wall's centre relative to the arm base (wall frame)
    wall = _corners((c * wc[0] + sn * wc[1], -sn * wc[0] + c * wc[1]),
                    ((x1 - x0) / 2 + clear.wall_margin, geo.thickness / 2 + clear.wall_margin), -h)
    # with clear.same_side, also off the wall's far side (within its ends grown by the margin)
    far_c = wc + (0.0, -side * 5.0)
    far = _corners((c * far_c[0] + sn * far_c[1], -sn * far_c[0] + c * far_c[1]),
                   ((x1 - x0) / 2 + clear.wall_margin, 5.0), -h)
    others = [np.c_[c * (q[:, 0] - s_al) + sn * (q[:, 1] - base0[1]), -sn * (q[:, 0] - s_al) + c * (q[:, 1] - base0[1])]
              for q in (np.asarray(k, float) for k in keep_out)]  # in the arm frame
    lo, hi = zip(*(radial_envelope(arm, [z], work.band) for z in pick_heights))
    r_in, r_out = max(lo), min(hi)  # every slot in reach on every layer
    ax = np.arange(-r_out, r_out + step / 2, step)
    cands = []
    for yaw in yaws:
        cy, sy = math.cos(yaw), math.sin(yaw)
        rot = np.array([[cy, -sy], [sy, cy]])
        off = S @ rot.T
        deck0 = np.array([[hx, hy], [hx, -hy], [-hx, -hy], [-hx, hy]]) @ rot.T
        for X in ax:
            for Y in ax:
                pts = off + (X, Y)
                rr = np.hypot(pts[:, 0], pts[:, 1])
                if rr.min() < r_in or rr.max() > r_out:
                    continue
                deck = deck0 + (X, Y)
                if _separated(deck, vehicle) and _separated(deck, wall) and \
                        (not clear.same_side or _separated(deck, far)) and all(_separated(deck, q) for q in others):
                    cands.append((X, Y, yaw, pts))
    if not cands:
        raise ValueError("no admissible deck in reach at this station")
    P = np.concatenate([cd[3] for cd in cands])
    C = pick_table(arm, mounts, work, geo, bricks, P, pick_heights, station).reshape(
        len(np.atleast_2d(bricks)), len(cands), len(S), len(pick_heights))
    shared = np.where(np.isfinite(C), C, np.inf).min(axis=(2, 3))  # (N, decks): each brick's best slot of a deck
    chosen: list[int] = []
    best = math.inf
    for _ in range(pallets):  # greedy: each further deck the best beside those taken (then each re-taken once)
        got = _next_deck(C, shared, chosen, cands, hx, hy)
        if got is None:
            break
        best, k = got
        chosen.append(k)
    if not chosen:
        raise ValueError("no deck lets every brick of the stop be picked")
    for i in range(len(chosen) if len(chosen) > 1 else 0):
        rest = chosen[:i] + chosen[i + 1:]
        got = _next_deck(C, shared, rest, cands, hx, hy)
        if got is not None and got[0] < best - 1e-12:
            best, chosen[i] = got
    return Deck(sum(fixed_phases(work).values()) + best, tuple((float(cands[k][0]), float(cands[k][1]))
                                                               for k in chosen),
                tuple(float(cands[k][2]) for k in chosen), len(cands))


def _deck_poly(cand, hx: float, hy: float) -> np.ndarray:
    X, Y, yaw, _ = cand
    cy, sy = math.cos(yaw), math.sin(yaw)
    return np.array([[hx, hy], [hx, -hy], [-hx, -hy], [-hx, hy]]) @ np.array([[cy, -sy], [sy, cy]]).T + (X, Y)


def _next_deck(C: np.ndarray, shared: np.ndarray, chosen: list, cands: list, hx: float, hy: float):
    """(mean bound [s], deck index) of the best deck to add to ``chosen`` (the dealing over all
    their slots, each once; decks not overlapping), or None."""
    have = shared[:, chosen].min(axis=1) if chosen else np.full(len(shared), np.inf)
    lower = np.minimum(have[:, None], shared).mean(axis=0)  # slots shared: a bound of the dealing
    polys = [_deck_poly(cands[k], hx, hy) for k in chosen]
    best, arg = math.inf, None
    for k in np.argsort(lower, kind="stable"):  # (equal bounds: the lower index first, on any machine)
        if not math.isfinite(lower[k]) or lower[k] >= best:
            break
        if k in chosen or not all(_separated(_deck_poly(cands[k], hx, hy), q) for q in polys):
            continue
        v = float(deal(np.concatenate([C[:, j] for j in chosen + [int(k)]], axis=1)).mean())
        if v < best:
            best, arg = v, int(k)
    return None if arg is None else (best, arg)
