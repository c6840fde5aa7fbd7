"""The dependency order of the items (bricks, then lintels) between stops and the latest fit of
a fixed sequence of stops (:mod:`kbts.station_search`, :mod:`kbts.station_order`). Counts, no
units."""
from __future__ import annotations

import numpy as np

from kbts.site_types import SiteError
from kbts.stations import _dependent_levels, _support_matrix


class _Levels:
    """The dependency order of the items (bricks 0..n-1, then lintels, then the lift gates of
    :func:`kbts.stations._lift_gates`: every item of lift k before any of lift k + 1) once per layout: level 0
    items have nothing resting on them (or laid after them), level l + 1 items only dependents
    of level <= l. ``dep`` CSR: dep[s, i] = 1 when s must be laid before i."""

    def __init__(self, layout):
        sup, _ = _support_matrix(layout)
        self.n = len(layout.bricks)
        self.n_lint = len(layout.lintels)  # items n + n_lint.. are the lift gates (kbts.stations._lift_gates)
        self.dep = sup.T.tocsr()
        self.items = sup.shape[0]
        dep = self.dep
        level = _dependent_levels(sup)
        lv = int(level.max()) + 1 if len(level) else 0
        if (level < 0).any():
            raise SiteError("the build order has a cycle (an item rests on itself through others)",
                            code="unreachable_bricks")
        self.level = level
        self.by_level = [np.flatnonzero(level == k) for k in range(lv)]
        # the fit's per-level work, fixed by the layout, worked out once (the search runs ~10,000
        # fits on the house): the items in level order (``perm``: each level a contiguous slice
        # of a stop row gathered once per fit) and per level the positions, in that order, of
        # each item's dependents, as one segmented gather (``has``: the level's items with
        # dependents; ``seg``, ``offs``: their dependents' positions and segment starts)
        self.perm = np.concatenate(self.by_level) if self.by_level else np.zeros(0, np.int64)
        pos = np.empty(self.items, np.int64)
        pos[self.perm] = np.arange(self.items)
        self.slices = []
        a = 0
        for items in self.by_level:
            starts, ends = dep.indptr[items], dep.indptr[items + 1]
            has = np.flatnonzero(ends > starts)
            s_, lens = starts[has], ends[has] - starts[has]
            offs = np.cumsum(lens) - lens
            seg = pos[dep.indices[np.arange(int(lens.sum())) - np.repeat(offs - s_, lens)]]
            self.slices.append((a, a + len(items), has, seg, offs))
            a += len(items)


def _latest_fit(lv: _Levels, allowed: np.ndarray) -> np.ndarray | None:
    """(items,) the latest stop per item (module docstring), or None when no assignment exists.
    ``allowed`` (K, items) bool: stop k may lay the item."""
    out, failed = _fit(lv, allowed, go_on=False)
    return None if len(failed) else out


def latest_fit_failures(lv, allowed: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """:func:`_latest_fit` that goes on past a failure: ((items,) the latest stop per item, (F,)
    the items no allowed stop could take, each then put at the latest stop its dependents allow
    as if it could, to find the failures further down too)."""
    return _fit(lv, allowed, go_on=True)


MASK_STOPS = 52  # sequences up to this many stops take the fit on bit masks (exact in float64: < 2**53)


def _stop_masks(allowed: np.ndarray, perm: np.ndarray) -> np.ndarray:
    """(items,) uint64 in level order: bit k set when stop k may lay the item."""
    k_stops, items = allowed.shape
    packed = np.zeros((8, items), np.uint8)
    packed[:(k_stops + 7) // 8] = np.packbits(allowed[:, perm], axis=0, bitorder="little")
    return np.ascontiguousarray(packed.T).view("<u8").ravel()


def _fit(lv: _Levels, allowed: np.ndarray, go_on: bool) -> tuple[np.ndarray, np.ndarray]:
    """The latest fit level by level; at the first level with an item no stop can take, stop
    there (``go_on`` False) or put it where its dependents allow and go on. Works on the items
    in level order (``lv.perm``, ``lv.slices``: the rows gathered once, each level a slice)
    and, up to ``MASK_STOPS`` stops, on each item's allowed stops as a bit mask: the latest
    allowed stop <= ub is the highest bit of mask & (2**(ub + 1) - 1), found exactly as the
    float64 exponent (the masks < 2**53), so a level costs O(its items), not O(K x items)."""
    k_stops = allowed.shape[0]
    if k_stops > MASK_STOPS:
        return _fit_rows(lv, allowed, go_on)
    return _fit_masks(lv, _stop_masks(allowed, lv.perm), k_stops, go_on)


def _fit_masks(lv: _Levels, masks: np.ndarray, k_stops: int, go_on: bool) -> tuple[np.ndarray, np.ndarray]:
    """:func:`_fit` on the stop masks in level order (:func:`_stop_masks`, ``k_stops`` <=
    ``MASK_STOPS``)."""
    perm = lv.perm
    below = (np.uint64(2) << np.arange(k_stops, dtype=np.uint64)) - np.uint64(1)  # bits 0..ub
    outp = np.full(lv.items, -1, np.int64)
    failed = []
    top = k_stops - 1
    for a, b, has, seg, offs in lv.slices:
        if len(has) == b - a:  # (every item of the level has dependents)
            ub = np.minimum.reduceat(outp[seg], offs)
            np.maximum(ub, 0, out=ub)
        else:
            ub = np.full(b - a, top, np.int64)
            if len(has):
                ub[has] = np.minimum.reduceat(outp[seg], offs)
                np.maximum(ub, 0, out=ub)
        m = masks[a:b] & below[ub]
        # the highest bit: the exponent of m as float64 (exact, m < 2**53); negative where none
        got = (m.astype(np.float64).view(np.int64) >> 52) - 1023
        bad = got < 0
        if bad.any():
            failed.append(perm[a:b][bad])
            if not go_on:
                break
            got[bad] = ub[bad]
        outp[a:b] = got
    return _in_item_order(lv, perm, outp, failed, go_on)


class EditedRows:
    """The allowed rows (stop k may lay item i) of sequences made from one base sequence by
    deleting stops and inserting new ones (the elimination's moves, :mod:`kbts.station_search`),
    fitted without building each new (K, items) array: up to ``MASK_STOPS`` stops as the base's
    level-order bit masks edited by shifts (deleting bit k: the bits above move down one;
    inserting at p: the bits from p move up one and the new row's bit goes in), else as rows.
    ``allowed``: (K, items) bool, the base."""

    def __init__(self, lv: _Levels, allowed: np.ndarray):
        self.lv, self.allowed = lv, allowed
        self.masks = _stop_masks(allowed, lv.perm) if allowed.shape[0] <= MASK_STOPS + 2 else None

    def fit(self, dels, ins, go_on: bool = False) -> tuple[np.ndarray, np.ndarray]:
        """:func:`_fit` of the base without the stops ``dels`` (base indices), then with each
        (position in the new sequence, (items,) bool row) of ``ins`` inserted, ascending."""
        k_new = self.allowed.shape[0] - len(set(dels)) + len(ins)
        if self.masks is None or k_new > MASK_STOPS:
            a = np.delete(self.allowed, list(dels), axis=0)
            for pos, row in ins:
                a = np.insert(a, pos, row, axis=0)
            return _fit_rows(self.lv, a, go_on)
        return _fit_masks(self.lv, self._edited(dels, ins), k_new, go_on)

    def _edited(self, dels, ins) -> np.ndarray:
        """The base's masks with the stops ``dels`` deleted and the rows ``ins`` inserted."""
        m = self.masks
        one = np.uint64(1)
        for d in sorted(set(dels), reverse=True):
            low = (one << np.uint64(d)) - one
            m = (m & low) | ((m >> np.uint64(d + 1)) << np.uint64(d))
        for pos, row in ins:
            low = (one << np.uint64(pos)) - one
            m = (m & low) | ((m >> np.uint64(pos)) << np.uint64(pos + 1)) | \
                (row[self.lv.perm].astype(np.uint64) << np.uint64(pos))
        return m

    def fit_many(self, edits, go_on: bool = False) -> list[tuple[np.ndarray | None, np.ndarray]]:
        """:meth:`fit` of each (dels, ins) of ``edits``, the mask fits of as many stops at once
        (:func:`_fit_masks_many`: one pass over the levels for all, not one each: a level's
        work is a few hundred items, so a fit alone is mostly numpy's call overhead). The same
        (fit, failed) as :meth:`fit` gives, except that a failed fit's stops are None without
        ``go_on`` (the elimination only asks whether it failed)."""
        out: list = [None] * len(edits)
        groups: dict[int, list[int]] = {}
        for t, (dels, ins) in enumerate(edits):
            k_new = self.allowed.shape[0] - len(set(dels)) + len(ins)
            if self.masks is None or k_new > MASK_STOPS:
                got = self.fit(dels, ins, go_on)
                out[t] = got if go_on or len(got[1]) == 0 else (None, got[1])
            else:
                groups.setdefault(k_new, []).append(t)
        for k_new, ts in groups.items():
            masks = np.stack([self._edited(*edits[t]) for t in ts])
            for t, got in zip(ts, _fit_masks_many(self.lv, masks, k_new, go_on)):
                out[t] = got
        return out


def _fit_masks_many(lv: _Levels, masks: np.ndarray, k_stops: int, go_on: bool) -> list:
    """:func:`_fit_masks` of each row of ``masks`` ((B, items) uint64, level order, ``k_stops``
    stops each), level by level for all rows at once (the same operations on each row, so the
    same fits). Without ``go_on`` a row is done at its first level with a failure (its stops
    then None) and the rows done are dropped once they are half of those left; with it, every
    row goes on. Returns [(stops per item or None, the failed items)] per row."""
    perm = lv.perm
    b_n = masks.shape[0]
    below = (np.uint64(2) << np.arange(k_stops, dtype=np.uint64)) - np.uint64(1)
    outp = np.full((b_n, lv.items), -1, np.int64)
    rows = np.arange(b_n)  # the rows still fitted (their index in masks)
    dead = np.zeros(b_n, bool)  # (of those) failed, without go_on
    failed: list[list[np.ndarray]] = [[] for _ in range(b_n)]
    top = k_stops - 1
    for a, b, has, seg, offs in lv.slices:
        if len(has) == b - a:
            ub = np.minimum.reduceat(outp[:, seg], offs, axis=1)
            np.maximum(ub, 0, out=ub)
        else:
            ub = np.full((len(rows), b - a), top, np.int64)
            if len(has):
                ub[:, has] = np.minimum.reduceat(outp[:, seg], offs, axis=1)
                np.maximum(ub, 0, out=ub)
        m = masks[:, a:b] & below[ub]
        got = (m.astype(np.float64).view(np.int64) >> 52) - 1023
        bad = got < 0
        if bad.any():
            for r in np.flatnonzero(bad.any(axis=1) & ~dead).tolist():
                failed[rows[r]].append(perm[a:b][bad[r]])
            if not go_on:
                dead |= bad.any(axis=1)
            got[bad] = ub[bad]
        outp[:, a:b] = got
        if not go_on and dead.any() and 2 * dead.sum() >= len(rows):
            keep = np.flatnonzero(~dead)
            if len(keep) == 0:
                break
            rows, outp, masks, dead = rows[keep], outp[keep], masks[keep], dead[keep]
    res: list = []
    at = {int(r): k for k, r in enumerate(rows.tolist())}
    for r in range(b_n):
        f = np.concatenate(failed[r]) if failed[r] else np.zeros(0, np.int64)
        if not go_on and len(f):
            res.append((None, failed[r][0]))
            continue
        o = np.empty(lv.items, np.int64)
        o[perm] = outp[at[r]]
        res.append((o, f))
    return res


def _fit_rows(lv: _Levels, allowed: np.ndarray, go_on: bool) -> tuple[np.ndarray, np.ndarray]:
    """:func:`_fit` on the (K, items) rows (any number of stops)."""
    k_stops = allowed.shape[0]
    perm = lv.perm
    ap = allowed[:, perm]
    outp = np.full(lv.items, -1, np.int64)
    kcol = np.arange(k_stops)[:, None]
    failed = []
    for a, b, has, seg, offs in lv.slices:
        ub = np.full(b - a, k_stops - 1, np.int64)
        if len(has):
            ub[has] = np.minimum.reduceat(outp[seg], offs)
            np.maximum(ub, 0, out=ub)
        m = ap[:, a:b] & (kcol <= ub)
        ok = m.any(axis=0)
        got = k_stops - 1 - np.argmax(m[::-1], axis=0)
        if not ok.all():
            failed.append(perm[a:b][~ok])
            if not go_on:
                break
            got[~ok] = ub[~ok]
        outp[a:b] = got
    return _in_item_order(lv, perm, outp, failed, go_on)


def _in_item_order(lv, perm, outp, failed: list, go_on: bool):
    """(stop per item in item order, the items that failed: the first level's alone unless
    ``go_on``) from a fit's stops ``outp`` in level order (``perm``)."""
    out = np.empty(lv.items, np.int64)
    out[perm] = outp
    if failed and not go_on:
        return out, failed[0]
    return out, np.concatenate(failed) if failed else np.zeros(0, np.int64)
