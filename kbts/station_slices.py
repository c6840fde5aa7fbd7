"""The slices' lower bound on the stops (issue 17 §1, session 12; the other bounds are
:mod:`kbts.station_bounds`). The build order is counted exactly on a few slices of the site: any
sets of bricks S_j (stronger when closed downward: with every brick they rest on) such that no
candidate reaches bricks of two of them. Every plan's stops that lay bricks of S_j form a
sequence that lays S_j in the build order (restricted to S_j, the precedence between its bricks
is the support closure's, which the plan keeps), so they are at least F(S_j), the fewest stops
of the relaxation of :mod:`kbts.station_exact` on S_j (its search's bound: the first K it did
not prove impossible); a stop lays bricks of one slice at most, so K >= sum_j F(S_j). Measured
on the house (reach and order only, no access), it does not beat the caps' 11: the slice x < 1 m
with all it rests on (3,223 bricks) needs 6 stops at least (5 proven impossible in 48,737 nodes,
92 s CPU; 6 undecided in 150,000, 244 s; the search and a forward beam search of 30 states lay
it in 8), x > 11.5 m (2,943) 6 at least (undecided at 6 in 150,000 nodes, 203 s; search and beam
8), but the two share 892 candidates (the support cone reaches 4 m in), so they do not add up;
clipped to what they rest on within 3 m (no candidate shared) they give 4 and 5 at least (budget
of 100,000 nodes each spent, 390 s CPU in all): 9; with ``SLICE_NODES`` (the bench's) 4 + 4 = 8
(211 s). Too slow for the planner's minute, and not above its bound, so the planner does not run
it; ``benchmarks/bench_site.py --only relaxation`` measures it.
Counts, no units.
"""
from __future__ import annotations

import numpy as np

from kbts.station_bounds import support_closure
from kbts.station_exact import fewest_stops
from kbts.station_order import _columns, _reduced_precedence

SLICE_NODES = 60_000  # exact-search nodes per slice of slice_bound (house, x < 1 m with what it rests on: 5 stops proven impossible in 48,737)


def slice_bound(layout, reach, masks, k_max: int, node_limit: int = SLICE_NODES,
                restrict=None) -> tuple[int, str, list[tuple[int, int, bool]]]:
    """(lower bound on the stops, how it was found, per slice counted (its index in ``masks``,
    its bound, whether the search proved it optimal)): the
    build order counted on slices of the site (module docstring).

    ``masks``: (n,) bool brick masks, any subsets (the precedence between a slice's bricks is
    their support closure's, through bricks outside it too; closing a slice downward makes its
    bound stronger and its candidates more); a slice whose candidates (those reaching one of its
    bricks) meet those of a slice before it is left out. Each slice's fewest stops in the build order
    (:func:`kbts.station_exact.fewest_stops`, ``node_limit`` nodes, K up to ``k_max``:
    the first K not proven impossible); ``restrict(rows, rt) -> (rt, pairs dropped)`` as in
    :func:`kbts.station_cover.cover_lower_bound` (access) on each slice's rows."""
    n = len(layout.bricks)
    rt_all = reach.T.tocsr()
    full_count = np.asarray(reach.getnnz(axis=1))
    taken = np.zeros(reach.shape[0], bool)
    parts: list[tuple[int, int, bool]] = []
    for j, m in enumerate(masks):
        rows = np.flatnonzero(np.asarray(m, bool))
        if len(rows) == 0:
            continue
        cands = np.unique(rt_all[rows].indices)
        if taken[cands].any():
            continue
        taken[cands] = True
        got, ok, _, _ = slice_value(layout, rt_all, full_count, rows, k_max, node_limit, restrict)
        parts.append((j, got, ok))
    total = sum(p for _, p, _ in parts)
    how = (f"slices ({' + '.join(f'{p}' + ('' if ok else '+') for _, p, ok in parts)}: the build order on "
           f"{len(parts)} slices no candidate reaches two of)")
    return total, how, parts


def slice_value(layout, rt_all, full_count, rows: np.ndarray, k_max: int, node_limit: int = SLICE_NODES,
                restrict=None) -> tuple[int, bool, np.ndarray, int]:
    """(the fewest stops that lay the bricks ``rows`` in the build order, or a lower bound on it;
    whether the search proved it; the candidates that can lay one of them; search nodes used): the exact search of
    :func:`kbts.station_exact.fewest_stops` (``node_limit`` nodes, K up to ``k_max``) on the
    rows' reach (``rt_all``: (bricks, candidates) CSR; ``full_count``: each candidate's bricks
    on the whole site), access restricted by ``restrict`` as in :func:`slice_bound`."""
    n = len(layout.bricks)
    rows = np.asarray(rows, np.int64)
    rt = rt_all[rows]
    if restrict is not None:
        rt, _ = restrict(rows, rt)
        rt = rt.tocsr()
        has = rt.getnnz(axis=1) > 0  # (a brick no accessible stop lays: the plan fails on it, not the bound)
        rows, rt = rows[has], rt[has]
    cands = np.unique(rt.indices)
    if len(rows) == 0:
        return 0, True, cands, 0
    a, _ = _columns(rt.tocsr(), full_count)
    before, after = _reduced_precedence(support_closure(layout, rows)[:, :n], rows)
    got, seq, used = fewest_stops(a, before, after, k_max=k_max, node_limit=node_limit)
    return int(got), seq is not None, cands, int(used)


def slice_packing_bound(layout, reach, masks, k_max: int, node_limit: int = SLICE_NODES, restrict=None,
                        singles=None, work: int | None = None, max_cands: int | None = None) -> tuple[int, str, dict]:
    """(lower bound on the stops, how it was found, the figures): the slices' packing
    (:func:`kbts.station_packing.packing_bound`): each slice of ``masks`` ((n,) bool brick masks)
    with its fewest stops in the build order (:func:`slice_value`) and the candidates that can
    lay one of its bricks, and optionally ``singles`` ((rows, rt): bricks, and the (len(rows), M)
    CSR of the candidates that can lay each, e.g. access restricted) each a slice of one stop;
    weighted by the LP so that no candidate carries more than 1. Slices may share candidates
    (then they share their weight). ``work``: search nodes over all slices (then the slices left
    are left out: still a bound); ``max_cands``: a slice more candidates reach is left out (its
    column reduction is quadratic in them). The figures: ``values`` (each slice's bound, 0 where
    left out), ``proved``, ``weights``, ``singles_weight`` (the singles' weight in all),
    ``value`` (the weighted sum), ``nodes`` (used in all), ``left_out``."""
    from kbts.station_packing import packing_bound

    rt_all = reach.T.tocsr()
    full_count = np.asarray(reach.getnnz(axis=1))
    cands, values, proved = [], [], []
    spent, left_out = 0, 0
    for m in masks:
        rows = np.flatnonzero(np.asarray(m, bool))
        budget = node_limit if work is None else min(node_limit, work - spent)
        wide = max_cands is not None and len(np.unique(rt_all[rows].indices)) > max_cands
        if budget <= 0 or wide:
            cands.append(np.zeros(0, np.int64))
            values.append(0)
            proved.append(False)
            left_out += 1
            continue
        got, ok, cs, used = slice_value(layout, rt_all, full_count, rows, k_max, budget, restrict)
        spent += used
        cands.append(cs)
        values.append(got)
        proved.append(ok)
    k = len(cands)
    if singles is not None:
        _, srt = singles
        srt = srt.tocsr()
        cands += [srt.indices[srt.indptr[i]:srt.indptr[i + 1]] for i in range(srt.shape[0])]
        values += [1] * srt.shape[0]
    bound, w, value = packing_bound(cands, values, reach.shape[0])
    fig = {"values": values[:k], "proved": proved, "weights": [float(x) for x in w[:k]],
           "singles_weight": float(w[k:].sum()), "value": value, "nodes": spent, "left_out": left_out}
    used = [f"{values[j]}{'' if proved[j] else '+'} x {w[j]:.2f}" for j in range(k) if w[j] > 1e-9]
    how = (f"slices packed ({' + '.join(used) or 'none'}"
           + (f" + {fig['singles_weight']:.2f} of {len(values) - k} single bricks" if singles is not None else "")
           + f" = {value:.2f}: no candidate weighs more than 1)")
    return bound, how, fig


PACK_SAMPLES = ((4, 4), (3, 4), (3, 3), (6, 2), (5, 5))  # (every k-th course, every j-th brick along a course) of
# each wall's sampled slices (house, cone scope: 4x4 and 6x3 alone pack to 11.99 -> 12; these five 12.14 -> 13, ~6 s
# CPU loaded; adding the big walls in pairs, 6x6 or 8x4, or access on 600 of the slices' bricks: still 12.14)
PACK_NODES = 5000  # exact-search nodes per slice of build_order_bound (house: 0.1-0.5 s CPU a sampled wall)
PACK_WORK = 200_000  # exact-search nodes over all slices of build_order_bound (house: 55 slices, all evaluated)
PACK_WHOLE = 800  # walls up to this many bricks are a slice whole too (the house's cross walls: 3 stops, proved in < 20 nodes)
PACK_SEGMENT = 15.0  # [m] a longer wall is sliced in segments of at most this length (a slice's candidates stay local)
PACK_MAX_CANDS = 4000  # a slice more candidates reach is left out (the column reduction is quadratic in them)


def wall_slices(layout, samples=PACK_SAMPLES, whole: int = PACK_WHOLE,
                segment: float = PACK_SEGMENT) -> list[tuple[str, np.ndarray]]:
    """(name, (n,) bool brick mask) per slice of :func:`build_order_bound`: each wall (in
    segments of at most ``segment`` [m] along it), largest first, whole (up to ``whole`` bricks)
    and sampled, every k-th of its courses (and its top course) and every j-th brick along each
    of them, for each (k, j) of ``samples``. A sample keeps the build order between its bricks
    (through the bricks left out: their support closure) with far fewer bricks and candidate
    columns, so the exact search proves more stops on it in its budget."""
    b = layout.bricks
    course = np.asarray(b.course)
    along = (np.asarray(b.s0) + np.asarray(b.s1)) / 2
    parts = []
    for w in sorted(set(b.wall.tolist())):
        on = np.flatnonzero(b.wall == w)
        lo = float(along[on].min())
        seg = np.floor((along[on] - lo) / segment).astype(np.int64)
        for g in np.unique(seg):
            parts.append((f"{w}" if seg.max() == 0 else f"{w}[{g}]", on[seg == g]))
    parts.sort(key=lambda p: -len(p[1]))
    out = []
    for name, on in parts:
        if len(on) <= whole:
            m = np.zeros(len(b), bool)
            m[on] = True
            out.append((name, m))
        cs = np.unique(course[on])
        for k, j in samples:
            m = np.zeros(len(b), bool)
            for c in cs:
                if (c - cs[0]) % k and c != cs[-1]:
                    continue
                r = on[course[on] == c]
                m[r[np.argsort(along[r], kind="stable")][::j]] = True
            out.append((f"{name}/{k}x{j}", m))
    return out


def build_order_bound(layout, reach, k_max: int, singles=None, restrict=None,
                      node_limit: int = PACK_NODES, work: int = PACK_WORK) -> tuple[int, str, dict]:
    """The plan's build-order bound (issue 17 §1): the slices of :func:`wall_slices` and the
    ``singles`` (e.g. the caps with the candidates that can lay each, access counted:
    :func:`kbts.station_bounds.cap_reach`) packed by :func:`slice_packing_bound`. Returns
    (bound, how, figures with ``names`` of the slices). ``work``: search nodes over all slices
    (deterministic: no clock; the slices past it are left out, still a bound)."""
    named = wall_slices(layout)
    bound, how, fig = slice_packing_bound(layout, reach, [m for _, m in named], k_max, node_limit,
                                          restrict=restrict, singles=singles, work=work, max_cands=PACK_MAX_CANDS)
    fig["names"] = [nm for nm, _ in named]
    used = [f"{nm} {v}{'' if ok else '+'} x {w:.2f}" for nm, v, ok, w in
            zip(fig["names"], fig["values"], fig["proved"], fig["weights"]) if w > 1e-9]
    how = (f"build order on slices packed ({', '.join(used) or 'no slice'}"
           + (f"; {fig['singles_weight']:.2f} of {singles[1].shape[0]} caps" if singles is not None else "")
           + f": {fig['value']:.2f}, no candidate over 1)")
    return bound, how, fig
