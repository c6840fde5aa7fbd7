"""The walls' build-order bounds added up with each candidate's unit split among the walls it
reaches (issue 17 §1; the slices :mod:`kbts.station_slices`, their packing
:mod:`kbts.station_packing`). Counts, no units.

**Why the packing stalls.** :func:`kbts.station_packing.packing_bound` weighs whole slices so that
no candidate that can lay a brick of several slices carries more than 1: one candidate that lays
a few bricks of two walls ties their weights together (w_A + w_B <= 1). In the house's rooms
(4.1 m x 4.4 m, the arm's reach 2.35 m) most candidates reach three or four walls, so only the
four outer walls carry weight and the bound is 13, where the walls' own build-order bounds
(12.5 m walls 5 stops, 8.9 m walls 4, the inner walls 1 to 4) add up to 29.

**The bound.** Split each candidate's one stop among the slices: weights w[j, c] >= 0 with
sum_j w[j, c] <= 1 for every candidate c. Let V_j be the least *weighted* number of stops of any
sequence of the relaxation of :mod:`kbts.station_exact` that lays the slice S_j in the build
order, a stop at c costing w[j, c]. Then every plan has K >= sum_j V_j stops.

*Proof.* With T_j the plan's stops that lay a brick of S_j (at candidates c_k),
K = sum_k 1 >= sum_k sum_j w[j, c_k] >= sum_j sum_{k in T_j} w[j, c_k] >= sum_j V_j: the plan's
stops restricted to S_j are a sequence of the relaxation that lays S_j (the access the planner
checks only takes pairs away), so their cost is at least the least cost V_j. K is whole:
K >= ceil(sum_j V_j). With w[j, c] = w_j for all c it is the packing's bound; here w[j, c] is the
share of candidate c's bricks (those it reaches) that lie on slice j's wall (a segment as
:func:`kbts.station_slices.wall_slices` names it), which sums to 1 over the walls, and each wall
counts one of its slices (the largest V_j: they share the wall's weights). The weights are a
choice and do not affect validity, only strength.

*V_j* (:func:`cheapest_stops`): iterative deepening on the cost (IDA*) over the search of
:func:`kbts.station_exact.fewest_stops` (earliest fit per stop, a stop that lays nothing left
out, independent swaps, states met before at no lower cost), with the cost so far plus a
packing (bricks with pairwise disjoint candidate sets need a stop each, each at least its
cheapest candidate's cost) as the estimate. A pass at threshold t that ends without a sequence
proves every sequence costs more than t: at least the least estimate it cut off. The answer is
the last such proven value (a bound in any node budget; deterministic, no clock).

**Measured, and not in the planner** (``benchmarks/bench_site.py --only shares``): where walls
share a candidate that both need (two walls, one candidate reaching the middle course of each:
the optimum 5, the packing 4, this 5) the split counts what the packing cannot. On the example
sites it is far below the packing: house 1.96 proven in the budget (the packing 13), and no search
could prove more than the weighted greedy's 15.77 with these weights; room 0.49 (its bound 8). A
room's half-width is inside the arm's reach, so the candidates that reach two walls of a room reach
all of one of them or more (the house's S and SPINE: all of both): the walls have few candidates of
their own, and the cheap shared ones lay each wall for a fraction of a stop.
"""
from __future__ import annotations

import math

import numpy as np
from scipy.sparse import csr_matrix

from kbts.station_bounds import support_closure
from kbts.station_exact import _Sequences
from kbts.station_order import _reduced_precedence

SHARE_NODES = 5000  # search nodes per slice (as kbts.station_slices.PACK_NODES)
SHARE_WORK = 200_000  # search nodes over all slices (as kbts.station_slices.PACK_WORK)
SHARE_STEP = 0.02  # a pass's threshold rises at least this much (fewer passes; the bound stays proven)
SHARE_EPS = 1e-6  # floating point: the sum is rounded up past this


def weighted_columns(rt: csr_matrix, w: np.ndarray) -> tuple[csr_matrix, np.ndarray, np.ndarray]:
    """(A (S, C') the columns kept, their costs, their index in ``rt``'s columns): of identical
    columns the cheapest; a column inside another that costs no more is dropped (any sequence can
    use the other instead: the least cost is unchanged)."""
    a = csr_matrix(rt, dtype=bool).tocsc()
    w = np.asarray(w, np.float64)
    cols = np.flatnonzero(np.diff(a.indptr) > 0)
    groups: dict[bytes, int] = {}
    for j in cols:
        key = a.indices[a.indptr[j]:a.indptr[j + 1]].tobytes()
        g = groups.get(key)
        if g is None or w[j] < w[g]:
            groups[key] = int(j)
    keep = np.array(sorted(groups.values()), np.int64)
    b = a[:, keep].astype(np.float32).tocsc()
    size = np.diff(b.indptr).astype(np.float32)
    inter = (b.T @ b).toarray()
    wk = w[keep]
    covers = inter >= size[:, None] - 0.5  # covers[c, d]: column d holds all of c
    np.fill_diagonal(covers, False)
    dominated = (covers & (wk[None, :] <= wk[:, None])
                 & ((size[None, :] > size[:, None] + 0.5) | (wk[None, :] < wk[:, None]))).any(axis=1)
    return b[:, ~dominated].tocsr(), wk[~dominated], keep[~dominated]


def cheapest_stops(rt: csr_matrix, w: np.ndarray, before: np.ndarray, after: np.ndarray,
                   node_limit: int = SHARE_NODES, step: float = SHARE_STEP) -> tuple[float, bool, int]:
    """(a lower bound on the least cost of a sequence that lays every row, whether it is the
    least (a sequence of that cost found, within ``step``), nodes used) on ``rt`` ((S, C) bool CSR:
    column c lays row i), ``w`` ((C,) costs >= 0), the precedence pairs (``before`` laid before
    ``after``, local rows); module docstring. ``inf`` when a row no column lays."""
    a, cost, _ = weighted_columns(rt, w)
    sq = _Sequences(a, np.asarray(before, np.int64), np.asarray(after, np.int64))
    if sq.s_n == 0:
        return 0.0, True, 0
    if not sq.lays.any(axis=0).all():
        return math.inf, True, 0
    cheap = []  # per distinct candidate mask: its cheapest column's cost
    for m in sq.pack_masks:
        m, best, c = int(m), math.inf, 0
        while m:
            if m & 1:
                best = min(best, float(cost[c]))
            m >>= 1
            c += 1
        cheap.append(best)

    def estimate(unlaid: np.ndarray) -> float:
        used, total = 0, 0.0
        for r in np.unique(sq.pack_rank[unlaid]).tolist():
            m = int(sq.pack_masks[r])
            if m & used == 0:
                used |= m
                total += cheap[r]
        return total

    nodes, spent = 0, False
    proven = estimate(np.arange(sq.s_n))
    t = proven
    while True:
        seen: dict = {}
        cut = math.inf

        def dfs(laid, paid, last, last_add):
            nonlocal nodes, spent, cut
            nodes += 1
            if nodes > node_limit:
                spent = True
                return False
            if laid.all():
                return True
            f = paid + estimate(np.flatnonzero(~laid))
            if f > t + 1e-12:
                cut = min(cut, f)
                return False
            key = (laid.tobytes(), last, None if last_add is None else last_add.tobytes())
            if seen.get(key, math.inf) <= paid:
                return False
            seen[key] = paid
            news = sq.lay_all(laid)
            adds = news & ~laid[None, :]
            useful = adds.any(axis=1)
            if last is not None:
                useful[last] = False
                before_last = laid & ~last_add
                alone = sq.lay_all(before_last) & ~before_last[None, :]
                same = (alone == adds).all(axis=1)
                useful[:last] &= ~same[:last]
            gain = adds.sum(axis=1) / np.maximum(cost, 1e-9)
            for c in np.flatnonzero(useful)[np.argsort(-gain[useful], kind="stable")]:
                c = int(c)
                if dfs(news[c], paid + float(cost[c]), c, adds[c]):
                    return True
                if spent:
                    return False
            return False

        if dfs(np.zeros(sq.s_n, bool), 0.0, None, None):
            return proven, True, nodes
        if spent or not math.isfinite(cut):
            return proven, False, nodes
        proven = max(proven, cut)
        t = max(cut, t + step)


def segment_masks(layout, segment: float | None = None) -> dict[str, np.ndarray]:
    """Each wall's segments as :func:`kbts.station_slices.wall_slices` names them (``w``, or
    ``w[g]`` for a wall longer than ``segment`` [m]): name -> (n,) bool brick mask, every brick."""
    from kbts.station_slices import PACK_SEGMENT

    segment = PACK_SEGMENT if segment is None else segment
    b = layout.bricks
    along = (np.asarray(b.s0) + np.asarray(b.s1)) / 2
    out = {}
    for wl in sorted(set(b.wall.tolist())):
        on = np.flatnonzero(b.wall == wl)
        seg = np.floor((along[on] - float(along[on].min())) / segment).astype(np.int64)
        for g in np.unique(seg):
            m = np.zeros(len(b), bool)
            m[on[seg == g]] = True
            out[f"{wl}" if seg.max() == 0 else f"{wl}[{g}]"] = m
    return out


def wall_shares(reach, masks: list[np.ndarray]) -> np.ndarray:
    """(M, len(masks)) the share of each candidate's bricks (those ``reach`` says it reaches) in
    each mask ((n,) bool; disjoint masks: a row sums to 1 at most), 0 for a candidate reaching none."""
    ind = np.stack([np.asarray(m, np.float32) for m in masks], axis=1)
    cnt = np.asarray(reach.astype(np.float32) @ ind, np.float64)
    tot = np.asarray(reach.getnnz(axis=1), np.float64)[:, None]
    return np.divide(cnt, tot, out=np.zeros_like(cnt), where=tot > 0)


def shares_bound(layout, reach, restrict=None, node_limit: int = SHARE_NODES,
                 work: int = SHARE_WORK) -> tuple[int, str, dict]:
    """(bound, how, figures): the slices of :func:`kbts.station_slices.wall_slices`, each at the
    least cost with its wall's shares as the candidates' costs (:func:`cheapest_stops`), the
    largest per wall summed (module docstring). ``restrict(rows, rt) -> (rt, pairs dropped)``
    (access, as in :func:`kbts.station_cover.cover_lower_bound`) on each slice's rows. ``work``:
    search nodes over all slices (the slices past it are left out: still a bound). Figures:
    ``walls`` (name -> (the slice counted, its V)), ``value`` (the sum), ``nodes``, ``left_out``."""
    from kbts.station_slices import wall_slices

    n = len(layout.bricks)
    parts = segment_masks(layout)
    names = sorted(parts)
    share = wall_shares(reach, [parts[k] for k in names])
    rt_all = reach.T.tocsr()
    best: dict[str, tuple[str, float, bool]] = {}
    spent, left_out = 0, 0
    for nm, m in wall_slices(layout):
        g = names.index(nm.split("/")[0])
        budget = min(node_limit, work - spent)
        if budget <= 0:
            left_out += 1
            continue
        rows = np.flatnonzero(m)
        rt = rt_all[rows]
        if restrict is not None:
            rt, _ = restrict(rows, rt)
            rt = csr_matrix(rt)
            has = rt.getnnz(axis=1) > 0  # (a brick no accessible stop lays: the plan fails on it, not the bound)
            rows, rt = rows[has], rt[has]
        if len(rows) == 0:
            continue
        cs = np.unique(rt.indices)
        before, after = _reduced_precedence(support_closure(layout, rows)[:, :n], rows)
        v, ok, used = cheapest_stops(rt[:, cs], share[cs, g], before, after, budget)
        spent += used
        base = nm.split("/")[0]
        if math.isfinite(v) and v > best.get(base, ("", -1.0, False))[1]:
            best[base] = (nm, v, ok)
    value = float(sum(v for _, v, _ in best.values()))
    bound = max(int(math.ceil(value - SHARE_EPS)), 0)
    how = ("walls' build order with each candidate split among the walls it reaches ("
           + " + ".join(f"{nm} {v:.2f}{'' if ok else '+'}" for nm, v, ok in sorted(best.values(), key=lambda x: -x[1]))
           + f" = {value:.2f})")
    return bound, how, {"walls": {k: (nm, v) for k, (nm, v, _) in best.items()}, "value": value,
                        "nodes": spent, "left_out": left_out}
