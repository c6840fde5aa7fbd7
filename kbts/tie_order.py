"""The leaves of a tied cavity wall rise together: the build-order pairs its ties add.

A tie (:class:`kbts.wall_ties.WallTie`) lies in a bed joint of both leaves. A crew raises the
leaves tie row by tie row: no brick over a tie, in either leaf, before the bricks under it in
both leaves. Without this the stops could raise one leaf a metre and more ahead of the other
(xbim SampleHouse: the inner block leaf's first courses laid after the brick leaf stood 0.7 m
high), and the arm laying the low leaf reaches over the high one: 76 place moves touched it.
:func:`tie_order_pairs` gives these pairs for the stations' precedence
(:func:`kbts.stations._support_matrix`); a veneer's ties (one leaf of the plan) add none.
"""
from __future__ import annotations

import numpy as np


def tie_order_pairs(layout) -> tuple[np.ndarray, np.ndarray]:
    """(rows, cols) brick indices of ``layout``: brick ``rows[j]`` is laid after brick
    ``cols[j]`` (over a tie, and under it in the other leaf). A pair against the lifts (the
    brick over in an earlier day's lift than the one under: rule ``masonry-lift``) is left out,
    the lift keeps its order."""
    ties = getattr(layout, "ties", None) or []
    b = layout.bricks
    index = {str(i): k for k, i in enumerate(b.id)}
    rows: list[int] = []
    cols: list[int] = []
    for t in ties:
        if len(t.under) < 2 or len(t.over) < 2:
            continue
        under = [[index[i] for i in g if i in index] for g in t.under]
        over = [[index[i] for i in g if i in index] for g in t.over]
        for leaf, ov in enumerate(over):
            for other, un in enumerate(under):
                if other == leaf:
                    continue  # (its own leaf: the supports)
                for o in ov:
                    rows.extend([o] * len(un))
                    cols.extend(un)
    r, c = np.asarray(rows, np.int64), np.asarray(cols, np.int64)
    if b.lift is not None and len(r):
        lift = np.asarray(b.lift)
        keep = lift[r] >= lift[c]
        r, c = r[keep], c[keep]
    return r, c


__all__ = ["tie_order_pairs"]
