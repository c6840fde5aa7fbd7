"""What stops can take away now in the unbuilding of :func:`kbts.stations._plan_stations` (the
build planned backwards, :mod:`kbts.site` §4): reachable, standing, and nothing left standing that
rests on it. Counts, no units; items: bricks 0..n-1, then lintels, then the lift gates
(:func:`kbts.stations._support_matrix`)."""
from __future__ import annotations

import numpy as np


def _remove_now(dep, reach_rows, present: np.ndarray, n: int,
                level: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
    """What each of C stops could take away now in the reverse (unbuilding) view: reachable,
    present, and every item it supports gone before or at the stop (fixpoint). Items: bricks
    0..n-1, then lintels (which go with the last brick they rest on: every stop "reaches"
    them).

    ``reach_rows``: sparse (C, n) brick reach of the C stops. Works only on the items some stop
    can reach (dependents outside them count as standing), so the dense work is C x (bricks
    near the stops), not C x bricks. With ``level`` (:func:`kbts.stations._dependent_levels`, no cycle) the
    fixpoint is one pass over the levels, lowest first (an item's dependents are all decided
    before it: the same items, without a product of the whole sub-matrix per round).
    Returns (cols (K,) item indices, gone (K, C) bool)."""
    c = reach_rows.shape[0]
    near = np.zeros(n, bool)  # (a mask, not np.unique: the same sorted columns, without the sort)
    near[reach_rows.indices] = True
    bcols = np.flatnonzero(near & present[:n])
    lcols = n + np.flatnonzero(present[n:])
    cols = np.r_[bcols, lcols].astype(np.int64)
    if len(cols) == 0:
        return cols, np.zeros((0, c), bool)
    r = np.ones((len(cols), c), bool)
    # reach_rows[:, bcols].T as dense, scattered from the CSR entries (no column slicing)
    pos = np.full(n, -1, np.int64)
    pos[bcols] = np.arange(len(bcols))
    rr = np.repeat(np.arange(c), np.diff(reach_rows.indptr))
    pc = pos[reach_rows.indices]
    on = (pc >= 0) & (reach_rows.data != 0)
    r[:len(bcols)] = False
    r[pc[on], rr[on]] = True
    others = present.copy()
    others[cols] = False
    # each column item's dependents, gathered from the CSR (no sparse slicing: ~40 levels a call)
    starts = dep.indptr[cols]
    lens = dep.indptr[cols + 1] - starts
    offs = np.cumsum(lens) - lens
    flat = dep.indices[np.arange(int(lens.sum())) - np.repeat(offs - starts, lens)]
    erow = np.repeat(np.arange(len(cols)), lens)
    # something the stops cannot reach still rests on it
    r[np.bincount(erow[others[flat]], minlength=len(cols)) > 0] = False
    at = np.full(dep.shape[0], -1, np.int64)
    at[cols] = np.arange(len(cols))
    ecol = at[flat]
    keep = ecol >= 0
    erow, ecol = erow[keep], ecol[keep]  # sub[erow, ecol] = 1: the dependents among the columns
    gone = np.zeros_like(r)
    if level is not None:
        return cols, _take_by_levels(level[cols], erow, ecol, r)
    from scipy.sparse import csr_matrix

    sub = csr_matrix((np.ones(len(erow), np.float32), (erow, ecol)), shape=(len(cols), len(cols)))
    still = np.ones(r.shape, np.float32)
    while True:
        dep_left = sub @ still  # (K, C) dependents still standing
        nxt = r & ~gone & (dep_left < 0.5)
        if not nxt.any():
            break
        gone |= nxt
        still[nxt] = 0.0
    return cols, gone


def _take_by_levels(lc: np.ndarray, erow: np.ndarray, ecol: np.ndarray, r: np.ndarray) -> np.ndarray:
    """:func:`_remove_now`'s fixpoint in one pass over the levels ``lc`` (K,), lowest first: row
    i goes where ``r[i]`` and none of its dependents (entries ``erow`` -> ``ecol``, all of lower
    levels) still stands. Returns gone (K, C) bool. What ``sub[idx] @ still`` gave per level,
    without a sparse row selection and product: the entries grouped by their row's place in
    level order once (a level is a slice), and up to 64 stops each row's stops as the bits of
    one word (a level is then one OR-reduction over its entries)."""
    k_n, c = r.shape
    by = np.argsort(lc, kind="stable")
    rank = np.empty(k_n, np.int64)
    rank[by] = np.arange(k_n)
    er = rank[erow]
    o = np.argsort(er, kind="stable")
    ec = ecol[o]
    rptr = np.zeros(k_n + 1, np.int64)
    np.cumsum(np.bincount(er, minlength=k_n), out=rptr[1:])
    cuts = np.r_[0, np.flatnonzero(np.diff(lc[by])) + 1, k_n]
    ne = np.flatnonzero(rptr[1:] > rptr[:-1])  # rows (level order) with dependents among the columns
    ne_cut = np.searchsorted(ne, cuts)
    if c <= 64:
        packed = np.zeros((k_n, 8), np.uint8)
        packed[:, :(c + 7) // 8] = np.packbits(r[by], axis=1, bitorder="little")
        rb = packed.view("<u8").ravel()  # level order: bit j = stop j reaches the row
        gone_b = np.zeros(k_n, np.uint64)
        stand = np.full(k_n, ~np.uint64(0))  # by column (item) index: bit j = standing at stop j
        for lv in range(len(cuts) - 1):
            a, b = cuts[lv], cuts[lv + 1]
            nxt = rb[a:b].copy()
            hs = ne[ne_cut[lv]:ne_cut[lv + 1]]
            if len(hs):
                s = rptr[hs[0]]
                nxt[hs - a] &= ~np.bitwise_or.reduceat(stand[ec[s:rptr[b]]], rptr[hs] - s)
            gone_b[a:b] = nxt
            stand[by[a:b]] = ~nxt
        bits = np.unpackbits(gone_b.view(np.uint8).reshape(k_n, 8), axis=1, bitorder="little")[:, :c].astype(bool)
        gone = np.empty_like(r)
        gone[by] = bits
        return gone
    gone = np.zeros_like(r)
    stand = np.ones(r.shape, bool)
    for lv in range(len(cuts) - 1):
        a, b = cuts[lv], cuts[lv + 1]
        idx = by[a:b]
        nxt = r[idx]
        hs = ne[ne_cut[lv]:ne_cut[lv + 1]]
        if len(hs):
            s = rptr[hs[0]]
            nxt[hs - a] &= ~np.logical_or.reduceat(stand[ec[s:rptr[b]]], rptr[hs] - s, axis=0)
        gone[idx] = nxt
        stand[idx] = ~nxt
    return gone
