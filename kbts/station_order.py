"""Stations with the build order as a constraint: a time-indexed MILP over a subset of the
bricks (issue 17 §1), giving a lower bound on the stops of every plan that keeps the build order
and, on small sites, the plan itself. Frames: site frame [m, rad]; counts, no units.

**Why the set cover is weak.** A stop lays a brick only once the bricks and lintels it rests on
stand. In a running bond each course rests on the one below half a brick to either side, so
what one stop can lay between stops standing on either side is a pyramid racked back half a
brick per course; a 2.4 m wall (32 courses) racks back 3.6 m on each side, more than the
arm's stretch along the wall. So a wall is laid in passes (low courses round the building,
then the high ones) and the set cover, which lets any stop lay any brick it reaches at any
time, counts one pass: the room's cover is 3, its plans 7.

**The model** (``scipy.optimize.milp``, HiGHS). K ordered slots (K: the stops of a known
plan, so the optimum fits); ``y[c, k]`` = 1 when slot k is a stop at candidate c (at most one
per slot; used slots first); ``z[i, k]`` = 1 when brick i is laid at slot k or before (z
non-decreasing in k, 1 at the last slot). Brick i is laid at slot k (``z[i, k] - z[i, k-1]``)
only if the slot's candidate reaches it; ``z[i, k] <= z[s, k]`` for every s that must be
laid before i. Minimise the slots used. Only ``y`` is integer: for integral y, any fractional
z gives an integral one (each brick at the first slot where its z is positive: a slot whose
candidate reaches it, not before its predecessors), so relaxing z loses nothing.

**Its LP relaxation is the set cover's, whatever the order** (session 19; ``relax`` of
:func:`solve_order_model`, measured by ``benchmarks/bench_site.py --only timeindexed``). With
y relaxed to [0, 1] as well, the optimum equals V*, the fractional set cover's optimum
(min sum_c u_c, sum over the candidates reaching i of u_c >= 1 for every brick i, u >= 0),
whenever K >= V* and every candidate may be last. (>=): u_c = sum_k y[c, k] is a fractional
cover of the same cost, since 1 = z[i, K] = sum_k (z[i, k] - z[i, k-1]) <= sum_k sum_{c reaching i}
y[c, k]. (<=): y[c, k] = u*_c / K and z[i, k] = k / K (slots 1..K) keep every row: a slot holds
V* / K <= 1, every brick rises by 1 / K <= sum_{c reaching i} u*_c / K in every slot, the
precedence rows hold with equality (every brick at the same height), the used-slots-first rows
too (with columns that may not be last, the same spread over slots 1..K-1 when K - 1 >= V*). So
the order constrains only through the integrality of y: every bound from the LP of this model,
or of any aggregation of it whose rows are sums of its rows or weaker (groups of bricks laid by
fractions, candidates merged into zones), is at most ceil(V*) <= the set cover's bound; cuts
that hold only for integral y are what an LP would need, and the order counts only where
the branch and bound closes the gap (measured: the LP equals the fractional cover on the
garden, room and yard; the room's first 157 bricks, reach and order only, MILP 3, its plan 8; the
house's x < 1 m slice sampled every 3rd course and brick, 413 bricks, 279 columns: dual bound 5
after ~250 s CPU, a 7-stop solution on the sample; ``benchmarks/bench_site_search.py`` section 12).

**A subset of the bricks, and the order between them.** The model is solved for a subset S of
the bricks; precedence between two bricks of S is the transitive one (s is in the support
*closure* of i, :func:`kbts.station_bounds.support_closure`: through bricks and lintels not in
S as well). Every plan, restricted to S, satisfies this model, so its optimum (or HiGHS's
dual bound) is a lower bound on the stops of every plan that keeps the build order
(supports, the courses under a lintel before it: :func:`kbts.stations._support_matrix`), the
same order the planner keeps. Access is counted as in :mod:`kbts.station_bounds` (a candidate
not free, cut off from the open site or not localising in the world of a brick's closure
cannot lay it: the pair is dropped); and the last stop of every plan is checked in the world
of the finished walls, so a candidate that is not free, connected or admissible then
(:func:`last_stop_candidates`) needs a used slot after it. Candidates with the same reach on S
(and the same say on being last) are one column, and a candidate whose reach on S is inside
another's that may be last wherever it may be is dropped (any solution can use the other):
the optimum is unchanged.

**Lazy rows: bound and plan.** The slots of the optimum give a sequence of candidates, which
is checked on every item exactly (:func:`kbts.station_search.check_sequence`: the latest fit,
and access and localisation at each stop in the world it leaves). If it passes, it is a plan
with as many stops as the bound: optimal. If not, the bricks the check could not place join
S and the model is solved again (each round's optimum is still a bound, and never lower than
the last). ``rounds`` and HiGHS's ``node_limit`` bound the work (deterministic); the time
limit is a safety cap.

**The lift order is in the build order.** The stops lay lift by lift (the masonry
``lift_per_day`` rule, ``masonry-lift``): the support matrix carries a gate item per boundary
between lifts (:func:`kbts.stations._lift_gates`), so a brick's support closure holds every
item of the lifts below it and the precedence pairs of the model include the lift order; the
bound is one on the plans the planner makes (lift by lift). :func:`kbts.station_bounds.lift_cover_bound`
gives the set cover's counterpart (each lift's cover, summed, less one per boundary), and
:func:`lift_order_bound` the two together: each lift's cover raised to the fewest stops that lay
all that lift's bricks in the build order (:func:`kbts.station_exact.fewest_stops`, an exact
search over stop sequences; this model on a subset where its node budget runs out). Room: lift
2's cover 4 -> 6 (this model on 149 of its bricks said 5), so the bound 3 + 4 - 1 = 6 ->
3 + 6 - 1 = 8, the room's plan (~2 s CPU; the 149-brick model took 16 s and the time-indexed
model on all 700 lift-2 bricks 120 s to say 6). Run on sites up to ``LIFT_ORDER_MAX_BRICKS`` bricks.
"""
from __future__ import annotations

import logging
import math
import time

import numpy as np
from scipy.sparse import coo_matrix, csr_matrix

from kbts.station_exact import EXACT_NODES
from kbts.station_levels import _Levels, latest_fit_failures

log = logging.getLogger(__name__)

ORDER_BRICKS = 160  # bricks of the first round's model (the rarest reached and a spread over the walls and courses)
ORDER_ADD = 150  # bricks a failed check adds per round
ORDER_ROUNDS = 6  # rounds of the lazy rows
ORDER_NODES = 2000  # HiGHS branch-and-bound nodes per solve (the work bound)


def _reduced_precedence(clo: csr_matrix, rows: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(before, after) local index pairs among ``rows``: ``before`` must be laid before ``after``,
    transitively reduced (a pair implied through a third brick of the subset is left out)."""
    sub = clo[:, rows].tocsr().astype(np.float32)  # sub[a, b]: rows[b] before rows[a]
    sub.setdiag(0)
    sub.eliminate_zeros()
    two = (sub @ sub).tocsr()
    red = sub - sub.multiply(two > 0)
    red.eliminate_zeros()
    coo = red.tocoo()
    return coo.col.astype(np.int64), coo.row.astype(np.int64)


def _columns(rt: csr_matrix, full_count: np.ndarray, final: np.ndarray | None = None) -> tuple[csr_matrix, np.ndarray]:
    """(A (len(rows), C') the distinct undominated candidate columns, their candidate index):
    identical columns are one (the candidate reaching the most bricks of the whole site stands
    for them), columns inside another are dropped. ``final`` ((M,) bool, the candidates that
    may be the last stop): a column only stands for, or dominates, one that may be last when
    it may be last too."""
    final = np.ones(rt.shape[1], bool) if final is None else final
    a = rt.tocsc()
    a.data[:] = 1
    cols = np.flatnonzero(np.diff(a.indptr) > 0)
    groups: dict[bytes, int] = {}
    for j in cols:
        key = a.indices[a.indptr[j]:a.indptr[j + 1]].tobytes() + bytes([int(final[j])])
        g = groups.get(key)
        if g is None or full_count[j] > full_count[g]:
            groups[key] = int(j)
    keep = np.array(sorted(groups.values()), np.int64)
    a = a[:, keep].astype(np.float32).tocsc()
    size = np.diff(a.indptr).astype(np.float32)
    inter = (a.T @ a).toarray()
    # c is dominated when another column holds all of it and is larger (equal ones are merged above)
    fin = final[keep]
    covers = (inter >= size[:, None] - 0.5) & (fin[None, :] | ~fin[:, None])
    # strictly larger, or as large and the other may be last where this may not
    dominated = (covers & ((size[None, :] > size[:, None] + 0.5) | (fin[None, :] & ~fin[:, None]))).any(axis=1)
    return a[:, ~dominated].tocsr(), keep[~dominated]


def solve_order_model(rt: csr_matrix, before: np.ndarray, after: np.ndarray, slots: int,
                      node_limit: int = ORDER_NODES, time_limit: float = 30.0, final: np.ndarray | None = None,
                      relax: bool = False):
    """The time-indexed model (module docstring) on ``rt`` ((S, C) bool: column c lays row i)
    with the precedence pairs (``before``, ``after``) and ``slots`` slots; ``final`` ((C,) bool):
    the columns that may be the last stop (the others need a used slot after them). Returns
    (lower bound, column per used slot of the best solution found or None, status text).
    ``relax``: y continuous too (the LP relaxation, module docstring: its optimum is the
    fractional set cover's); returns (its optimum as a float, None, status text)."""
    from scipy.optimize import Bounds, LinearConstraint, milp

    s_n, c_n = rt.shape
    k_n = int(slots)
    nz = s_n * k_n  # z[i, k] at i * K + k
    ny = c_n * k_n  # y[c, k] at nz + c * K + k
    nv = nz + ny
    rows, cols, vals, lo, hi = [], [], [], [], []
    r = 0

    def add(rr, cc, vv, lb, ub):
        nonlocal r
        rows.append(rr + r)
        cols.append(cc)
        vals.append(vv)
        m = int(rr.max()) + 1 if len(rr) else 0
        lo.append(np.full(m, lb, float))
        hi.append(np.full(m, ub, float))
        r += m

    zi = lambda i, k: np.asarray(i) * k_n + np.asarray(k)  # noqa: E731
    yi = lambda c, k: nz + np.asarray(c) * k_n + np.asarray(k)  # noqa: E731
    ii, kk = np.meshgrid(np.arange(s_n), np.arange(1, k_n), indexing="ij")
    ii, kk = ii.ravel(), kk.ravel()
    m = np.arange(len(ii))
    if len(ii):  # z non-decreasing
        add(np.r_[m, m], np.r_[zi(ii, kk - 1), zi(ii, kk)], np.r_[np.ones(len(m)), -np.ones(len(m))], -np.inf, 0.0)
    if len(before):  # z[after, k] <= z[before, k]
        pa, kk2 = np.meshgrid(np.arange(len(before)), np.arange(k_n), indexing="ij")
        pa, kk2 = pa.ravel(), kk2.ravel()
        m = np.arange(len(pa))
        add(np.r_[m, m], np.r_[zi(after[pa], kk2), zi(before[pa], kk2)],
            np.r_[np.ones(len(m)), -np.ones(len(m))], -np.inf, 0.0)
    # laid at slot k only where the slot's candidate reaches it
    coo = rt.tocoo()
    for k in range(k_n):
        rr = [np.arange(s_n)]
        cc = [zi(np.arange(s_n), k)]
        vv = [np.ones(s_n)]
        if k > 0:
            rr.append(np.arange(s_n))
            cc.append(zi(np.arange(s_n), k - 1))
            vv.append(-np.ones(s_n))
        rr.append(coo.row.astype(np.int64))
        cc.append(yi(coo.col, k))
        vv.append(-np.ones(coo.nnz))
        add(np.concatenate(rr), np.concatenate(cc), np.concatenate(vv), -np.inf, 0.0)
    # one candidate per slot, used slots first
    kk3, cc3 = np.meshgrid(np.arange(k_n), np.arange(c_n), indexing="ij")
    add(kk3.ravel(), yi(cc3.ravel(), kk3.ravel()), np.ones(kk3.size), -np.inf, 1.0)
    if k_n > 1:
        kk4, cc4 = np.meshgrid(np.arange(k_n - 1), np.arange(c_n), indexing="ij")
        kk4, cc4 = kk4.ravel(), cc4.ravel()
        add(np.r_[kk4, kk4], np.r_[yi(cc4, kk4 + 1), yi(cc4, kk4)],
            np.r_[np.ones(len(kk4)), -np.ones(len(kk4))], -np.inf, 0.0)
    notlast = np.flatnonzero(~final) if final is not None else np.zeros(0, np.int64)
    if len(notlast) and k_n > 1:  # y[c, k] <= sum_c' y[c', k + 1] for a column that may not be last
        for k in range(k_n - 1):
            m = len(notlast)
            add(np.r_[np.arange(m), np.repeat(np.arange(m), c_n)],
                np.r_[yi(notlast, k), np.tile(yi(np.arange(c_n), k + 1), m)],
                np.r_[np.ones(m), -np.ones(m * c_n)], -np.inf, 0.0)
    a = coo_matrix((np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))), shape=(r, nv)).tocsr()
    lb = np.zeros(nv)
    ub = np.ones(nv)
    ub[yi(notlast, k_n - 1)] = 0.0
    lb[zi(np.arange(s_n), k_n - 1)] = 1.0
    cost = np.r_[np.zeros(nz), np.ones(ny)]
    integ = np.r_[np.zeros(nz), np.zeros(ny) if relax else np.ones(ny)]
    t0 = time.monotonic()
    res = milp(c=cost, constraints=LinearConstraint(a, np.concatenate(lo), np.concatenate(hi)),
               integrality=integ, bounds=Bounds(lb, ub),
               options={"time_limit": float(time_limit), "node_limit": int(node_limit), "disp": False})
    timed_out = res.status == 1 and time.monotonic() - t0 >= 0.95 * time_limit
    dual = getattr(res, "mip_dual_bound", None)
    seq = None
    if relax:
        return (float(res.fun) if res.status == 0 and res.fun is not None else math.nan), None, \
            "LP optimal" if res.status == 0 else str(res.message)
    if res.x is not None:
        y = res.x[nz:].reshape(c_n, k_n)
        seq = [int(np.argmax(y[:, k])) for k in range(k_n) if y[:, k].max() > 0.5]
    if res.status == 0 and res.fun is not None:
        return int(round(res.fun)), seq, "optimal"
    if dual is not None and np.isfinite(dual):
        return int(math.ceil(dual - 1e-6)), seq, "dual bound, time cap" if timed_out else "dual bound"
    return 0, seq, "time cap" if timed_out else str(res.message)


def initial_rows(reach, count: int = ORDER_BRICKS) -> np.ndarray:
    """The first round's bricks: half the rarest reached (they decide the cover), half a spread
    over the build order (walls and courses)."""
    n = reach.shape[1]
    if n <= count:
        return np.arange(n)
    counts = np.asarray(reach.getnnz(axis=0))
    rare = np.argsort(counts, kind="stable")[:count // 2]
    step = int(math.ceil(n / (count - len(rare))))
    return np.union1d(rare, np.arange(0, n, step))


def last_stop_candidates(reach, poses, ref, world_at, admissible, n: int) -> np.ndarray:
    """(M,) bool: the candidates that can be a plan's last stop: free, connected to the open
    site and admissible with every brick laid (the planner checks each stop in the world it
    leaves, and the last one leaves the finished walls)."""
    laid = np.ones(n, bool)
    used = np.flatnonzero(np.diff(reach.indptr) > 0)
    out = np.zeros(reach.shape[0], bool)
    out[_stops_in(world_at(laid), laid, used, poses, ref, admissible)] = True
    return out


def _stops_in(world, laid: np.ndarray, cand: np.ndarray, poses, ref, admissible) -> np.ndarray:
    """The candidates of ``cand`` the vehicle can stop at in ``world`` (the site with ``laid``
    built): free of the built work, connected to the open site at ``ref`` and ``admissible``
    (localisation, where given)."""
    from kbts.site_world import connected_to

    ok, _ = world.is_free_batch(poses[cand], with_clearance=False)
    sel = cand[ok]
    if len(sel):
        sel = sel[connected_to(world, ref, poses[sel])]
    if len(sel) and admissible is not None:
        sel = sel[admissible(world, laid, sel)]
    return sel


def check_sequence(lv, reach, poses, ref, world_at, admissible, seq: list[int], stop_ok=None):
    """Every item laid from the stops ``seq`` (candidate per stop) keeping the build order, and
    every stop free, connected to the open site and admissible in the world it leaves (the
    latest fit's: the lowest walls any assignment leaves, :mod:`kbts.station_search`).
    Returns ((sets, lintels dict) or None, the bricks that could not be placed, the stop
    whose check failed or -1)."""
    from kbts.site_world import connected_to

    n = lv.n
    k_n = len(seq)
    allowed = np.ones((k_n, lv.items), bool)
    allowed[:, :n] = reach[seq].toarray() > 0
    fit, failed = latest_fit_failures(lv, allowed)
    failed = failed[failed < n]
    if len(failed):
        return None, failed, -1
    for k, c in enumerate(seq):
        laid = fit[:n] <= k
        if stop_ok is not None:
            ok = stop_ok(int(c), laid)
        else:
            world = world_at(laid)
            ok = not world.collides(*poses[c]) and bool(connected_to(world, ref, poses[c][None])[0])
            if ok and admissible is not None:
                ok = bool(admissible(world, laid, np.array([c]))[0])
        if not ok:
            return None, np.flatnonzero(fit[:n] == k), k
    sets = [np.flatnonzero(fit[:n] == k) for k in range(k_n)]
    lints = {k: sorted(np.flatnonzero(fit[n:n + lv.n_lint] == k).tolist()) for k in range(k_n)}  # (not the lift gates)
    return (sets, {k: v for k, v in lints.items() if v}), np.zeros(0, np.int64), -1


def order_search(layout, reach, poses, ref, world_at, admissible, slots: int, restrict=None,
                 rounds: int = ORDER_ROUNDS, node_limit: int = ORDER_NODES, time_limit: float = 60.0,
                 first_rows: np.ndarray | None = None, info: dict | None = None, last_stop: bool = True):
    """The lazy-row loop of the module docstring. ``slots``: the stops of a known plan (the
    optimum fits in them); ``restrict(rows, rt) -> (rt, dropped)``: access
    (:func:`kbts.station_bounds.access_restricted`). Returns (lower bound, how it was found,
    (order, sets, lintels dict) of a plan with that many stops or None). ``last_stop`` False:
    without the rule on the last stop (any candidate may end), for a bound on the stops that lay
    a part of the bricks (:func:`lift_order_bound`)."""
    from kbts.station_bounds import support_closure

    if int(slots) < 1:
        raise ValueError(f"slots must be at least 1 (the stops of a known plan), got {slots}")
    info = info if info is not None else {}
    t_end = time.monotonic() + time_limit
    lv = _Levels(layout)
    n = lv.n
    rows = initial_rows(reach) if first_rows is None else np.asarray(first_rows, np.int64)
    rt_all = reach.T.tocsr()
    full_count = np.asarray(reach.getnnz(axis=1))
    best_lb, how, plan = 0, "", None
    final = last_stop_candidates(reach, poses, ref, world_at, admissible, n) if last_stop \
        else np.ones(reach.shape[0], bool)
    restricted: dict[int, np.ndarray] = {}  # brick -> its accessible candidates (restrict's answer, once)
    for rnd in range(rounds):
        todo = np.array([i for i in rows if i not in restricted], np.int64)
        if len(todo):
            rt_new = rt_all[todo]
            if restrict is not None:
                rt_new, _ = restrict(todo, rt_new)
            rt_new = rt_new.tocsr()
            for j, i in enumerate(todo):
                restricted[int(i)] = rt_new.indices[rt_new.indptr[j]:rt_new.indptr[j + 1]].copy()
        rows = rows[[len(restricted[int(i)]) > 0 for i in rows]]
        indptr = np.r_[0, np.cumsum([len(restricted[int(i)]) for i in rows])]
        ind = np.concatenate([restricted[int(i)] for i in rows]) if len(rows) else np.zeros(0, np.int64)
        rt = csr_matrix((np.ones(len(ind), np.float32), ind, indptr), shape=(len(rows), reach.shape[0]))
        a, cand = _columns(rt, full_count, final)
        clo = support_closure(layout, rows)
        before, after = _reduced_precedence(clo[:, :n], rows)
        left = t_end - time.monotonic()
        if left <= 0:
            info["time_capped"] = True
            break
        lb, cols, status = solve_order_model(a, before, after, slots, node_limit, left, final=final[cand])
        if "time cap" in status:
            info["time_capped"] = True
        log.debug("order model round %d: %d bricks, %d columns, %d pairs: %d stops (%s)", rnd, len(rows),
                  a.shape[1], len(before), lb, status)
        if lb > best_lb:
            best_lb = lb
        how = f"build-order MILP of {len(rows)} of {n} bricks ({status}, round {rnd + 1})"
        info["rounds"] = rnd + 1
        if cols is None:
            break
        seq = [int(cand[c]) for c in cols]
        got, failed, bad = check_sequence(lv, reach, poses, ref, world_at, admissible, seq)
        log.debug("  sequence %s: %s, %d bricks not placed, stop %d fails its check", seq,
                  "valid" if got is not None else "invalid", len(failed), bad)
        if got is not None:
            plan = (seq, got[0], got[1])
            if status == "optimal":
                break
        if len(failed) == 0:
            break
        new = np.setdiff1d(failed, rows)
        if len(new) == 0:
            break
        pick = new[np.linspace(0, len(new) - 1, min(ORDER_ADD, len(new))).round().astype(int)]
        rows = np.union1d(rows, pick)
    return best_lb, how, plan


LIFT_ORDER_MAX_BRICKS = 3000  # sites up to this many bricks get the per-lift build-order bound (room: 1,920, ~2 s CPU)


def _lift_rows(layout, reach, poses, ref, world_at, admissible, cols: np.ndarray, restrict=None):
    """The exact search's input for the bricks ``cols`` of one lift: ((len(cols), C') the distinct
    undominated candidate columns, their candidates, (before, after) local precedence pairs).
    A candidate lays a brick only where it is free, connected to the open site and admissible
    in the world of the items *every* brick of ``cols`` rests on (their support closures'
    common part: with the lifts site-wide, every item of the lifts below), which each brick's
    own closure only makes harder (:mod:`kbts.station_bounds`); ``restrict`` then drops more pairs
    on the bricks with the largest closures (:func:`kbts.station_bounds.access_restricted`)."""
    from kbts.station_bounds import support_closure

    n = len(layout.bricks)
    clo = support_closure(layout, cols)
    common = np.asarray(clo[:, :n].sum(axis=0)).ravel() >= len(cols) - 0.5
    rt = reach.T.tocsr()[cols]
    used = np.unique(rt.indices)
    if common.any() and len(used):
        sel = _stops_in(world_at(common), common, used, poses, ref, admissible)
        good = np.zeros(reach.shape[0], np.float32)
        good[sel] = 1.0
        rt = rt.multiply(good[None, :]).tocsr()
        rt.eliminate_zeros()
    if restrict is not None:
        rt, _ = restrict(cols, rt)
    a, cand = _columns(rt.tocsr(), np.asarray(reach.getnnz(axis=1)), None)
    before, after = _reduced_precedence(clo[:, :n], cols)
    return a, cand, before, after


def lift_order_bound(layout, reach, poses, ref, world_at, admissible, slots: int, covers: list[int] | None = None,
                     restrict=None, node_limit: int = ORDER_NODES, time_limit: float = 60.0,
                     exact_nodes: int = EXACT_NODES) -> tuple[int, str]:
    """The lift bound of :func:`kbts.station_bounds.lift_cover_bound` with each lift's set cover
    B_k (``covers``, per lift in order) raised to the fewest stops that lay all that lift's
    bricks in the build order with access (:func:`kbts.station_exact.fewest_stops`, exact within
    ``exact_nodes`` search nodes; where the budget is spent first, also the build-order MILP's
    optimum on a subset of the lift, one round of :func:`order_search`, no rule on the last
    stop): the stops laying a brick of lift k lay those bricks in the build order with access,
    so they are at least that many, which is all the proof needs (every plan keeping the lifts
    site-wide has at least sum_k B_k - (lifts - 1) stops). Returns (bound, how)."""
    from kbts.station_exact import fewest_stops
    from kbts.station_lifts import item_lifts

    n = len(layout.bricks)
    lift = item_lifts(layout)[:n]
    levels = [d for d in np.unique(lift) if np.any(lift == d)]
    t_end = time.monotonic() + time_limit
    parts, ways = [], set()
    for d, cov in zip(levels, covers if covers is not None else [0] * len(levels)):
        cols = np.flatnonzero(lift == d)
        a, _, before, after = _lift_rows(layout, reach, poses, ref, world_at, admissible, cols, restrict)
        got, seq, nodes = fewest_stops(a, before, after, k_max=slots, k_from=max(int(cov), 1), node_limit=exact_nodes)
        log.debug("lift %s: %d bricks, %d columns, exact search %d stops (%s, %d nodes)", d, len(cols), a.shape[1],
                  got, "a sequence" if seq is not None else "budget" if got <= slots else "impossible", nodes)
        if seq is None and got <= slots:  # the budget was spent: the MILP on a subset may prove more
            left = t_end - time.monotonic()
            if left > 0:
                rows = cols[initial_rows(reach[:, cols].tocsr())]
                milp_lb, _, _ = order_search(layout, reach, poses, ref, world_at, admissible, slots, restrict=restrict,
                                             rounds=1, node_limit=node_limit, time_limit=left, first_rows=rows,
                                             last_stop=False)
                got = max(got, int(milp_lb))
                ways.add("MILP")
        parts.append(max(int(got), int(cov)))
        ways.add("exact")
    total = sum(parts) - (len(parts) - 1)
    return total, (f"lift by lift, build order ({' + '.join(map(str, parts))} - {len(parts) - 1}, "
                   f"{' + '.join(sorted(ways))}, rule masonry-lift)")
