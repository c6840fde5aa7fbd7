"""Build order and supports.

Every brick above course 1 rests on the bricks (of its own wall and of the walls bonded to it
at corners and T-junctions) and lintels directly under it; each lintel rests on the bricks under
its bearings. The build order sorts all items by their day's lift (the masonry rule
``lift_per_day``, :func:`kbts.masonry_checks.lifts`), then by the height of their underside (then
by run and position along it), so every item comes after everything that supports it: a
supporter's top is below the supported item's underside, hence so is its own underside, and a
supporter is never in a later lift (lifts are raised along the supports where walls on
different bases are bonded).

Supports are found without pairwise search: per run, candidates (in the run's frame, partner
walls' bricks rotated into it) are sorted by (course, start along the run) and each brick looks
up the few candidates of the course below that can overlap it with ``searchsorted``.
O(n log n) overall.
"""
from __future__ import annotations

from dataclasses import replace

import numpy as np

from kbts.junctions import Junctions
from kbts.layout_model import BrickTable

EPS_OVERLAP = 1e-6  # 1 um: overlaps smaller than this do not support [m]
LEVEL_STRIDE = 1.0e4  # separates courses in the sort key; larger than any run [m]


def _order(cols: dict, lintels: list, lift: np.ndarray | None = None) -> np.ndarray:
    """Ranks (seq) of bricks (first) and lintels (after) in build order: by ``lift`` (the day's
    work, per item; None: one), then by the height of the underside."""
    zb = np.concatenate((cols["z"] - cols["height"] / 2, [lt.z - lt.height / 2 for lt in lintels]))
    flag = np.concatenate((np.ones(len(cols["z"])), np.zeros(len(lintels))))
    run = np.concatenate((cols["run"], [lt.run for lt in lintels])).astype(float)
    sc = np.concatenate(((cols["s0"] + cols["s1"]) / 2, [(lt.s0 + lt.s1) / 2 for lt in lintels]))
    oc = np.concatenate(((cols["o0"] + cols["o1"]) / 2, np.zeros(len(lintels))))
    day = np.ones(len(zb)) if lift is None else np.asarray(lift, dtype=float)
    order = np.lexsort((oc, sc, run, flag, np.round(zb, 5), day))
    seq = np.empty(len(order), dtype=np.int64)
    seq[order] = np.arange(len(order))
    return seq


def _frame(run, x, y, s0, s1, o0, o1, own_u):
    """Footprints of bricks (centre x, y; extents in a run with axis own_u) in ``run``'s frame."""
    dx, dy = x - run.origin[0], y - run.origin[1]
    sc = dx * run.u[0] + dy * run.u[1]
    oc = dx * run.n[0] + dy * run.n[1]
    hs, ho = (s1 - s0) / 2, (o1 - o0) / 2
    if abs(float(own_u @ run.u)) < 0.5:
        hs, ho = ho, hs
    return sc - hs, sc + hs, oc - ho, oc + ho


def supports(cols: dict, lintels: list, junc: Junctions):
    """(support_ptr, support_idx, support_fraction, lintel_supports) for bricks in ``cols``
    (items numbered bricks first, then lintels)."""
    n = len(cols["z"])
    pairs_q, pairs_c, pairs_a = [], [], []
    lint_pairs_q, lint_pairs_c = [], []
    course = cols["course"]
    run_of = cols["run"]
    lint_run = np.array([lt.run for lt in lintels], dtype=np.int64)
    # bricks grouped by run once (a scan of all bricks per run was quadratic on large plans)
    by_run = np.argsort(run_of, kind="stable")
    bounds = np.searchsorted(run_of[by_run], np.arange(len(junc.runs) + 1))
    for r, run in enumerate(junc.runs):
        mine = by_run[bounds[r]:bounds[r + 1]]
        partners = sorted(junc.partners(r))
        cand_b = np.sort(np.concatenate([by_run[bounds[q]:bounds[q + 1]] for q in [r] + partners]))
        if len(cand_b) == 0:
            continue
        cs0 = np.empty(len(cand_b))
        cs1, co0, co1 = cs0.copy(), cs0.copy(), cs0.copy()
        for q in [r] + partners:
            sel = run_of[cand_b] == q
            idx = cand_b[sel]
            a = _frame(run, cols["x"][idx], cols["y"][idx], cols["s0"][idx], cols["s1"][idx],
                       cols["o0"][idx], cols["o1"][idx], junc.runs[q].u)
            cs0[sel], cs1[sel], co0[sel], co1[sel] = a
        near = (cs1 > -2.0) & (cs0 < run.length + 2.0) & (np.abs((co0 + co1) / 2) < run.thickness + 1.0)
        cand_b = cand_b[near]
        cs0, cs1, co0, co1 = cs0[near], cs1[near], co0[near], co1[near]
        clevel = course[cand_b].astype(float)
        cid = cand_b.copy()
        my_l = np.flatnonzero(lint_run == r)
        if len(my_l):
            ls0 = np.array([lintels[i].s0 for i in my_l])
            ls1 = np.array([lintels[i].s1 for i in my_l])
            lw = np.array([lintels[i].width for i in my_l])
            cs0 = np.concatenate((cs0, ls0))
            cs1 = np.concatenate((cs1, ls1))
            co0 = np.concatenate((co0, -lw / 2))
            co1 = np.concatenate((co1, lw / 2))
            clevel = np.concatenate((clevel, [lintels[i].course + lintels[i].courses - 1 for i in my_l]))
            cid = np.concatenate((cid, n + my_l))
        key = clevel * LEVEL_STRIDE + cs0
        srt = np.argsort(key, kind="stable")
        key, cs0, cs1, co0, co1, cid = key[srt], cs0[srt], cs1[srt], co0[srt], co1[srt], cid[srt]
        maxlen = float(np.max(cs1 - cs0))
        # queries: my bricks above course 1, then my lintels
        qb = mine[course[mine] > 1]
        qs0 = np.concatenate((cols["s0"][qb], [lintels[i].s0 for i in my_l]))
        qs1 = np.concatenate((cols["s1"][qb], [lintels[i].s1 for i in my_l]))
        qo0 = np.concatenate((cols["o0"][qb], [-lintels[i].width / 2 for i in my_l]))
        qo1 = np.concatenate((cols["o1"][qb], [lintels[i].width / 2 for i in my_l]))
        qlev = np.concatenate((course[qb] - 1, [lintels[i].course - 1 for i in my_l])).astype(float)
        qid = np.concatenate((qb, n + my_l))
        lo = np.searchsorted(key, qlev * LEVEL_STRIDE + qs0 - maxlen - EPS_OVERLAP, "left")
        hi = np.searchsorted(key, qlev * LEVEL_STRIDE + qs1, "left")
        cnt = np.maximum(hi - lo, 0)
        total = int(cnt.sum())
        if total == 0:
            continue
        qi = np.repeat(np.arange(len(qid)), cnt)
        ci = np.repeat(lo, cnt) + (np.arange(total) - np.repeat(np.cumsum(cnt) - cnt, cnt))
        ds = np.minimum(qs1[qi], cs1[ci]) - np.maximum(qs0[qi], cs0[ci])
        do = np.minimum(qo1[qi], co1[ci]) - np.maximum(qo0[qi], co0[ci])
        ok = (ds > EPS_OVERLAP) & (do > EPS_OVERLAP)
        qi, ci, area = qi[ok], ci[ok], (ds * do)[ok]
        is_brick_q = qid[qi] < n
        pairs_q.append(qid[qi][is_brick_q])
        pairs_c.append(cid[ci][is_brick_q])
        pairs_a.append(area[is_brick_q])
        lint_pairs_q.append(qid[qi][~is_brick_q] - n)
        lint_pairs_c.append(cid[ci][~is_brick_q])
    pq = np.concatenate(pairs_q) if pairs_q else np.empty(0, np.int64)
    pc = np.concatenate(pairs_c) if pairs_c else np.empty(0, np.int64)
    pa = np.concatenate(pairs_a) if pairs_a else np.empty(0)
    order = np.lexsort((pc, pq))
    pq, pc, pa = pq[order], pc[order], pa[order]
    ptr = np.zeros(n + 1, dtype=np.int64)
    np.add.at(ptr, pq + 1, 1)
    ptr = np.cumsum(ptr)
    bed = (cols["s1"] - cols["s0"]) * (cols["o1"] - cols["o0"])
    frac = np.ones(n)
    above = course > 1
    frac[above] = 0.0
    if len(pq):
        sums = np.bincount(pq, weights=pa, minlength=n)
        frac[above] = sums[above] / bed[above]
    lq = np.concatenate(lint_pairs_q) if lint_pairs_q else np.empty(0, np.int64)
    lc = np.concatenate(lint_pairs_c) if lint_pairs_c else np.empty(0, np.int64)
    lint_sup = [tuple(sorted(int(c) for c in lc[lq == i])) for i in range(len(lintels))]
    return ptr, pc.astype(np.int64), np.minimum(frac, 1.0), lint_sup


def _settle_lifts(item_lift: np.ndarray, ptr: np.ndarray, idx: np.ndarray, lint_sup: list, n: int) -> np.ndarray:
    """Lifts (bricks, then lintels) raised until no item's lift is below one of its supports'
    (walls on different bases bonded together); at most one pass per course in practice."""
    owner = np.repeat(np.arange(n), np.diff(ptr))
    cur = item_lift.copy()
    for _ in range(len(cur) + 1):
        new = cur.copy()
        if len(idx):
            np.maximum.at(new, owner, cur[idx])
        for i, sup in enumerate(lint_sup):
            if sup:
                new[n + i] = max(new[n + i], int(cur[list(sup)].max()))
        if np.array_equal(new, cur):
            break
        cur = new
    return cur


def _ordered(cols: dict, lintels: list, junc: Junctions, lift):
    n = len(cols["z"])
    seq = _order(cols, lintels, lift)
    perm = np.argsort(seq[:n], kind="stable")  # bricks in build order
    cols = {k: (v[perm] if isinstance(v, np.ndarray) and len(v) == n else v) for k, v in cols.items()}
    return seq, perm, cols, supports(cols, lintels, junc)


def build_sequence(cols: dict, lintels: list, junc: Junctions, lift: np.ndarray | None = None):
    """Order bricks and lintels for building and find what supports each.

    ``lift``: per item (bricks in ``cols`` order, then lintels) its day's lift
    (:func:`kbts.masonry_checks.lifts`); the order lays lift by lift, each by height, and an
    item is never in an earlier lift than what it rests on (its lift is raised if need be).
    Returns (BrickTable in build order with ``lift``, lintels with ``seq``, ``supports`` (brick
    row indices of the returned table) and ``lift``)."""
    n = len(cols["z"])
    item_lift = np.ones(n + len(lintels), dtype=np.int64) if lift is None else np.asarray(lift, dtype=np.int64)
    seq, perm, pcols, (ptr, idx, frac, lint_sup) = _ordered(cols, lintels, junc, item_lift)
    mine = np.concatenate((item_lift[:n][perm], item_lift[n:]))  # in the ordered numbering
    settled = _settle_lifts(mine, ptr, idx, lint_sup, n)
    if not np.array_equal(settled, mine):
        item_lift = item_lift.copy()
        item_lift[perm] = settled[:n]
        item_lift[n:] = settled[n:]
        seq, perm, pcols, (ptr, idx, frac, lint_sup) = _ordered(cols, lintels, junc, item_lift)
    cols = pcols
    bseq = seq[:n][perm]
    table = BrickTable(
        id=cols["id"], wall=cols["wall"], wall_index=cols["wall_index"], run=cols["run"], course=cols["course"],
        kind=cols["kind"], brick=cols["brick"], length=cols["length"], along=cols["along"], across=cols["across"],
        header=cols["header"], s0=cols["s0"], s1=cols["s1"], o0=cols["o0"], o1=cols["o1"], x=cols["x"],
        y=cols["y"], z=cols["z"], yaw=cols["yaw"], height=cols["height"], seq=bseq, support_ptr=ptr,
        support_idx=idx, support_fraction=frac, lift=item_lift[:n][perm], cut=cols.get("cut"))
    out_l = [replace(lt, seq=int(seq[n + i]), supports=lint_sup[i], lift=int(item_lift[n + i]))
             for i, lt in enumerate(lintels)]
    return table, out_l


def check_order(table, lintels) -> list[str]:
    """Items that come before one of their supports (empty when the order is valid)."""
    n = len(table)
    item_seq = np.concatenate((table.seq, [lt.seq for lt in lintels])).astype(np.int64)
    owner = np.repeat(np.arange(n), np.diff(table.support_ptr))
    bad = np.flatnonzero(item_seq[table.support_idx] >= table.seq[owner])
    out = [f"{table.id[owner[i]]} before its support" for i in bad]
    for lt in lintels:
        if any(table.seq[b] >= lt.seq for b in lt.supports):
            out.append(f"{lt.id} before its support")
    return out
