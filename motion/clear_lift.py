"""The lift's rest-to-rest profiles the clearing estimate times (:func:`motion.cycle_estimate.clearing_time`),
in closed form and batched: the time of one move without numpy's per-call overhead (:func:`r2r`),
the positions of several moves at once (:func:`profile_positions`, the expressions of
:func:`motion.profiles.rest_to_rest_position` on columns of the profiles' pieces) and the phased
clearing motion's time for every held height of a leg from one batch of profiles
(:func:`phased_times`). The same numbers as the per-call functions, bit for bit
(``tests/motion/test_clearing_batch.py``). Units: m or rad, s.
"""
from __future__ import annotations

import math

import numpy as np

from motion.profiles import pieces_position, profile_pieces, rest_to_rest_duration

PROFILE_SAMPLES = 65  # points a rest-to-rest profile's position is inverted over


def r2r(D: float, v: float, a: float, j: float) -> float:
    """:func:`motion.profiles.rest_to_rest_duration` of one move (floats; v, a, j > 0), the same
    number without numpy's per-call overhead (the clearing estimate asks it a few times per leg
    over the masonry, thousands of legs on the house); numpy's where a limit is not positive."""
    if not (v > 0 and a > 0 and j > 0):
        return float(rest_to_rest_duration(D, v, a, j))
    D = abs(float(D))
    aj = 0.0 if math.isinf(j) else a / j
    vcrit = a * aj
    t1v = v / a + aj if v >= vcrit else 2.0 * math.sqrt(v / j)
    if not D > 0:
        return 0.0
    if D >= v * t1v:
        return D / v + t1v
    if D >= 2.0 * vcrit * aj:
        vp_a = 0.5 * a * (-aj + math.sqrt(aj * aj + 4.0 * D / a))
        return 2.0 * (vp_a / a + aj)
    return 4.0 * float(np.cbrt(D / (2.0 * (1.0 if math.isinf(j) else j))))


def phased_times(qa: float, qb: float, holds, req: np.ndarray, t_swing: np.ndarray, T_swing: float,
                  v: float, a: float, j: float) -> list[float]:
    """:func:`motion.cycle_estimate._phased_time` of each held height of ``holds`` [m], the same numbers: the lift's
    rises and descents (:func:`motion.profiles.rest_to_rest_position` over their own 65 times)
    of all the heights taken in one batch (:func:`profile_positions`) rather than two calls each."""
    if not holds:
        return []
    moves, grids = [], []
    for hold in holds:
        up, dn = r2r(hold - qa, v, a, j), r2r(hold - qb, v, a, j)
        moves += [(hold - qa, up), (hold - qb, dn)]
        grids += [np.linspace(0.0, up, PROFILE_SAMPLES), np.linspace(0.0, dn, PROFILE_SAMPLES)]
    X = profile_positions([m[0] for m in moves], v, a, j, np.stack(grids))
    out = []
    for k, hold in enumerate(holds):
        (_, up), (_, dn) = moves[2 * k], moves[2 * k + 1]
        tt, td = grids[2 * k], grids[2 * k + 1]
        rise = np.interp(req - qa, X[2 * k], tt)  # the lift above req from then
        rise = np.where(req <= qa, 0.0, rise)
        late = np.maximum(rise - t_swing, 0.0)
        wait = float(late.max(initial=0.0))
        ts = t_swing
        if wait > 0:
            first = int(np.flatnonzero(late > 0)[0])
            ts = np.where(np.arange(len(ts)) >= first, ts + wait, ts)
        fall = np.interp(hold - req, X[2 * k + 1], td)
        fall = np.where(req <= qb, np.inf, fall)
        t_down = max(float((ts - fall).max(initial=-np.inf)), up)
        out.append(max(T_swing + wait, t_down + dn))
    return out


def profile_positions(Ds, v: float, a: float, j: float, t: np.ndarray) -> np.ndarray:
    """(K, M) :func:`motion.profiles.rest_to_rest_position` of the K moves ``Ds`` at their rows of
    times ``t`` (K, M), one limit set: the same numbers (its expressions on (K, 1) columns of
    the profiles' pieces, element by element the same operations; ``tests/motion/
    test_clearing_batch.py``)."""
    t = np.asarray(t, float)
    Ds = [float(D) for D in Ds]
    live = [k for k, D in enumerate(Ds) if D > 0]
    out = np.zeros_like(t)
    if not live:
        return out
    P = np.array([profile_pieces(Ds[k], v, a, j) for k in live], float)
    D = np.array([Ds[k] for k in live], float)[:, None]
    out[live] = pieces_position(tuple(P[:, c:c + 1] for c in range(12)), D, t[live])
    return out
