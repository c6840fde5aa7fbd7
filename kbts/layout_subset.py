"""A layout without some bricks: what the robot lays when the crew lays the rest by hand
(site option ``unreachable: "crew"``, :mod:`kbts.site`).

:func:`resting_on` closes a set of bricks upward: every brick or lintel that rests, directly or
through others, on one of them goes with them (the robot cannot lay what stands on a brick not
yet there). :func:`subset_layout` keeps the rest: the brick table's columns, its supports and
the lintels' renumbered (what is kept rests only on what is kept), the ties whose bricks are all
kept. Items are numbered bricks first, then lintels (:class:`kbts.layout_model.BrickTable`).
"""
from __future__ import annotations

from dataclasses import fields, replace

import numpy as np


def resting_on(layout, bricks: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """((n,) bool bricks, (L,) bool lintels): ``bricks`` (indices) and every item resting on
    them, directly or not."""
    b = layout.bricks
    n, m = len(b), len(layout.lintels)
    gone = np.zeros(n + m, bool)
    gone[np.asarray(bricks, int)] = True
    ptr, idx = np.asarray(b.support_ptr), np.asarray(b.support_idx)
    owner = np.repeat(np.arange(n), np.diff(ptr))
    lint_sup = [np.asarray(lt.supports, int) for lt in layout.lintels]
    while True:
        hit = np.zeros(n, bool)
        if len(idx):
            hit[owner[gone[idx]]] = True
        lt_hit = np.array([bool(len(s)) and bool(gone[s].any()) for s in lint_sup], bool)
        new = np.r_[hit, lt_hit] & ~gone
        if not new.any():
            return gone[:n], gone[n:]
        gone |= new


def subset_layout(layout, keep: np.ndarray, keep_lintels: np.ndarray):
    """``layout`` with only the bricks ``keep`` ((n,) bool) and lintels ``keep_lintels`` ((L,)
    bool), closed downward (every support of what is kept is kept; :func:`resting_on` gives
    such a split)."""
    b = layout.bricks
    n, m = len(b), len(layout.lintels)
    keep, keep_lintels = np.asarray(keep, bool), np.asarray(keep_lintels, bool)
    new_of = np.full(n + m, -1, np.int64)
    new_of[np.flatnonzero(keep)] = np.arange(int(keep.sum()))
    new_of[n + np.flatnonzero(keep_lintels)] = int(keep.sum()) + np.arange(int(keep_lintels.sum()))
    ptr, idx = np.asarray(b.support_ptr), np.asarray(b.support_idx)
    sup = [new_of[idx[ptr[i]:ptr[i + 1]]] for i in np.flatnonzero(keep)]
    if any((s < 0).any() for s in sup):
        raise ValueError("a kept brick rests on one that is not kept")
    cols = {}
    for f in fields(b):
        v = getattr(b, f.name)
        if f.name in ("support_ptr", "support_idx") or v is None:
            continue
        if isinstance(v, np.ndarray) and v.shape[:1] == (n,):
            cols[f.name] = v[keep]
    cols["support_ptr"] = np.r_[0, np.cumsum([len(s) for s in sup])].astype(ptr.dtype)
    cols["support_idx"] = (np.concatenate(sup) if sup else np.zeros(0)).astype(idx.dtype)
    lintels = []
    for j, lt in enumerate(layout.lintels):
        if keep_lintels[j]:
            s = tuple(int(new_of[i]) for i in lt.supports)
            if any(i < 0 for i in s):
                raise ValueError(f"lintel {lt.id} rests on a brick that is not kept")
            lintels.append(replace(lt, supports=s))
    kept_ids = set(map(str, np.asarray(b.id)[keep]))
    ties = [t for t in (layout.ties or [])
            if all(str(i) in kept_ids for group in (*t.under, *t.over) for i in group)]
    return replace(layout, bricks=replace(b, **cols), lintels=lintels, ties=ties)


__all__ = ["resting_on", "subset_layout"]
