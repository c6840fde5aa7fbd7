"""The set-cover lower bound on a site's stops (:mod:`kbts.stations`, :mod:`kbts.site_stops`): every
plan's stops, as a set, cover every brick, so the minimum cover of the bricks by the candidates'
reach bounds the stops from below whatever the build order (a MILP, ``scipy.optimize.milp`` with
HiGHS, on a subset of the bricks when there are many: still a bound), and so does a packing of
bricks no two of which one candidate reaches. ``reach``: sparse (candidates, bricks) bool.
"""
from __future__ import annotations

import math
import time

import numpy as np


def packing_lower_bound(reach, rt=None) -> int:
    """A valid lower bound on the stops: bricks no two of which any one candidate reaches
    (each needs a stop of its own), chosen greedily, rarest-reached first. ``rt``: ``reach.T``
    as CSR when the caller has it."""
    rt = reach.T.tocsr() if rt is None else rt
    counts = np.diff(rt.indptr)
    used = np.zeros(reach.shape[0], bool)
    k = 0
    for i in np.argsort(counts, kind="stable"):
        cs = rt.indices[rt.indptr[i]:rt.indptr[i + 1]]
        if len(cs) and not used[cs].any():
            used[cs] = True
            k += 1
    return k


MILP_MAX_BRICKS = 300  # bricks in the set-cover MILP of the bound (a subset above it: still a bound)
BOUND_NODES = 500  # branch-and-bound nodes per cover MILP: its work budget (the same bound on a loaded machine)
BOUND_TIME_CAP = 120.0  # [s] the cover MILP's safety cap on the clock when ``time_limit`` is lower: only a last
# resort, named "time cap" in how the bound was found when it bites (observed: with 5 s shared by its three MILPs the
# room's lift bound came out 3 + 2 - 1 = 4 at a load of 16, 3 + 4 - 1 = 6 at 10; the nodes decide, not the clock)


def cover_lower_bound(reach, time_limit: float = 10.0, restrict=None) -> tuple[int, str]:
    """(lower bound on the number of stops, how it was found), honest whatever the build order:
    every plan's stops, as a set, cover every brick, so the minimum set cover of the bricks by
    the candidates' reach (a MILP, ``scipy.optimize.milp`` with HiGHS, within ``BOUND_NODES``
    nodes, and ``time_limit`` [s] but at least ``BOUND_TIME_CAP`` on the clock: its dual bound; the
    nodes are the budget, so a loaded machine gives the same bound; when the clock stops the MILP
    first, how it was found says "time cap": the bound is still valid, only weaker)
    bounds every plan from below; the build order and access only add stops.
    The brick packing (:func:`packing_lower_bound`) is a bound too; the larger is returned.

    ``restrict(rows, rt) -> (rt, pairs dropped)``: the candidates that can lay each brick of
    ``rows`` (``rt``: (len(rows), M) CSR) once access is counted
    (:func:`kbts.station_bounds.access_restricted`); the bound is then one on every plan that
    keeps the planner's access rule (named ``access`` in how it was found)."""
    from scipy.optimize import Bounds, LinearConstraint, milp

    rt = reach.T.tocsr()  # (bricks, candidates)
    pack = packing_lower_bound(reach, rt)
    what = "set cover"
    if rt.shape[0] > MILP_MAX_BRICKS:
        # covering a subset of the bricks needs no more stops than covering all: the bricks the
        # fewest candidates reach (corners, ends, the courses at the arm's limits: they decide
        # the cover) and every k-th of the rest (in build order: spread over the walls and
        # courses) keep the MILP small (a house's 10,900 bricks x 9,000 candidates did not
        # finish its root LP in 30 s) and the bound valid. House: 10 stops, optimal in 2 s;
        # every 37th brick alone: a dual bound of 10 after 8 s.
        counts = np.diff(rt.indptr)
        rare = np.argsort(counts, kind="stable")[:MILP_MAX_BRICKS // 2]
        k = int(math.ceil(rt.shape[0] / (MILP_MAX_BRICKS - len(rare))))
        rows = np.union1d(rare, np.arange(0, rt.shape[0], k))
        rt = rt[rows]
        what = f"set cover of {len(rows)} of {reach.shape[1]} bricks"
    else:
        rows = np.arange(rt.shape[0])
    if restrict is not None:
        rt, dropped = restrict(rows, rt)
        if dropped:
            what += f", access ({dropped} reach pairs not accessible)"
        rt = rt[rt.getnnz(axis=1) > 0]  # (a brick no accessible stop lays: the plan fails on it, not the bound)
    cols = np.flatnonzero(rt.getnnz(axis=0) > 0)
    a = rt[:, cols].tocsc()
    # identical candidate columns are one variable (the optimum is the same)
    first: dict[bytes, int] = {}
    for j in range(a.shape[1]):
        first.setdefault(a.indices[a.indptr[j]:a.indptr[j + 1]].tobytes(), j)
    a = a[:, np.array(sorted(first.values()), int)].tocsr().astype(np.float64)
    cap = max(float(time_limit), BOUND_TIME_CAP)
    t0 = time.monotonic()
    res = milp(c=np.ones(a.shape[1]), constraints=LinearConstraint(a, lb=1.0, ub=np.inf),
               integrality=np.ones(a.shape[1]), bounds=Bounds(0.0, 1.0),
               options={"time_limit": cap, "node_limit": BOUND_NODES, "disp": False})
    capped = res.status == 1 and time.monotonic() - t0 >= 0.95 * cap  # (status 1: node or time limit)
    dual = getattr(res, "mip_dual_bound", None)
    if res.status == 0 and res.fun is not None:
        got, how = int(round(res.fun)), f"{what} (optimal)"
    elif dual is not None and np.isfinite(dual):
        got, how = int(math.ceil(dual - 1e-6)), f"{what} (dual bound{', time cap' if capped else ''})"
    else:
        return pack, "packing, time cap" if capped else "packing"
    return (got, how) if got >= pack else (pack, "packing, time cap" if capped else "packing")
