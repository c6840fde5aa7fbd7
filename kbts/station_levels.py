"""The dependency order of the items (bricks, then lintels) between stops and the latest fit of
a fixed sequence of stops (:mod:`kbts.station_search`, :mod:`kbts.station_order`). Counts, no
units."""
from __future__ import annotations

import numpy as np

from kbts.site_types import SiteError
from kbts.stations import _support_matrix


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
        ndep = np.diff(dep.indptr)
        level = np.full(self.items, -1, np.int64)
        left = ndep.copy()
        sup_c = sup.tocsr()
        frontier = np.flatnonzero(left == 0)
        lv = 0
        while len(frontier):
            level[frontier] = lv
            # each frontier item is one dependent fewer left for the items it rests on
            rows = sup_c[frontier]
            left -= np.bincount(rows.indices, minlength=len(left))
            cand = np.unique(rows.indices)
            frontier = cand[(left[cand] == 0) & (level[cand] < 0)]
            lv += 1
        if (level < 0).any():
            raise SiteError("the build order has a cycle (an item rests on itself through others)",
                            code="unreachable_bricks")
        self.level = level
        self.by_level = [np.flatnonzero(level == k) for k in range(lv)]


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


def _fit(lv: _Levels, allowed: np.ndarray, go_on: bool) -> tuple[np.ndarray, np.ndarray]:
    """The latest fit level by level; at the first level with an item no stop can take, stop
    there (``go_on`` False) or put it where its dependents allow and go on."""
    k_stops = allowed.shape[0]
    out = np.full(lv.items, -1, np.int64)
    dep = lv.dep
    ks = np.arange(k_stops)[:, None]
    failed = []
    for items in lv.by_level:
        ub = np.full(len(items), k_stops - 1, np.int64)
        starts, ends = dep.indptr[items], dep.indptr[items + 1]
        has = ends > starts
        if has.any():
            s_, lens = starts[has], ends[has] - starts[has]
            offs = np.cumsum(lens) - lens  # each item's dependents, gathered in one go
            seg = dep.indices[np.arange(int(lens.sum())) - np.repeat(offs - s_, lens)]
            ub[has] = np.minimum.reduceat(out[seg], offs)
        ub = np.maximum(ub, 0)
        m = allowed[:, items] & (ks <= ub[None, :])
        ok = m.any(axis=0)
        got = k_stops - 1 - np.argmax(m[::-1], axis=0)
        if not ok.all():
            failed.append(items[~ok])
            if not go_on:
                return out, failed[0]
            got[~ok] = ub[~ok]
        out[items] = got
    return out, np.concatenate(failed) if failed else np.zeros(0, np.int64)
