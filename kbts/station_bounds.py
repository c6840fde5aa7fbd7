"""The lower bound on the stops made honest about access (issue 17 §1, :mod:`kbts.stations`).
Frames: site frame [m, rad].

The set cover bound (:func:`kbts.stations.cover_lower_bound`) lets any candidate that the arm
reaches a brick from lay it. A stop the vehicle cannot get to (and out of) then does not lay
it: the room's bound was 2 with both stops inside the room, which the vehicle cannot reach
through the 0.91 m door once the walls stand. Made honest here:

Whatever the plan, when brick i is laid every item it rests on (transitively: its support
*closure*, the bricks and lintels below it, and the bricks under a lintel it rests on) is
already built, and the walls only grow from then on. A stop the vehicle stands at to lay i must
be free and connected to the open site (``ref``; the site planner's access rule,
:func:`kbts.site_world.connected_to`: the vehicle is never walled in) in the world then, which
contains the closure's walls; and, with localisation, must localise (``admissible``), which
the closure's walls can only make harder. So a candidate that is not free, not connected to
``ref`` or not admissible in the world of i's closure alone can never lay i, in any plan the
planner's rules allow: dropping that (candidate, brick) pair from the reach keeps the set cover
a lower bound. It is applied to the bricks of the cover's MILP rows (a few hundred at most);
``ACCESS_ROWS`` of them, the bricks with the largest closures first (those the access rule
binds most), to keep the cost to seconds.

**Lifts.** The layout's build order (``seq``) lays lift by lift (the masonry ``lift_per_day``
rule), but the stations keep only the supports and the courses under a lintel between stops
(:func:`kbts.stations._support_matrix`): a stop may lay bricks of two lifts (the house's stops
lay from the footing to the top), and the lift rule is met by the days of the schedule
(:mod:`kbts.site_schedule`), not by the stops' order. So no plan the planner makes is forced
to revisit a station once per lift, and the bound is over all lifts at once. (Were the stops
to lay lift by lift, the lifts' own bounds, summed, less one per boundary between lifts, where
one stop can end a lift and begin the next, would be the bound.) The build order between
stops is counted by the time-indexed model of :mod:`kbts.station_order`.
"""
from __future__ import annotations

import numpy as np
from scipy.sparse import csr_matrix

from kbts.site_world import connected_to

ACCESS_ROWS = 60  # bricks of the bound's MILP whose reach is restricted to accessible stops (room: 40, 120 and all 289 give 3)


def support_closure(layout, rows: np.ndarray) -> csr_matrix:
    """(len(rows), items) bool CSR: every item (bricks, then lintels) that must be laid before
    each brick of ``rows``, transitively (:func:`kbts.stations._support_matrix`)."""
    from kbts.stations import _support_matrix

    sup, _ = _support_matrix(layout)
    sup = (sup > 0).astype(np.float32).tocsr()
    x = csr_matrix((np.ones(len(rows), np.float32), (np.arange(len(rows)), rows)), shape=(len(rows), sup.shape[0]))
    closure = csr_matrix(x.shape, dtype=np.float32)
    front = x
    while front.nnz:
        nxt = (front @ sup)
        nxt.data[:] = 1.0
        nxt = nxt - nxt.multiply(closure)  # new items only
        nxt.eliminate_zeros()
        nxt.data[:] = 1.0
        closure = closure + nxt
        closure.data[:] = 1.0
        front = nxt
    return closure.astype(bool).tocsr()


def access_restricted(layout, rt, rows: np.ndarray, poses: np.ndarray, ref: np.ndarray, world_at,
                      admissible=None, max_rows: int = ACCESS_ROWS):
    """``rt`` ((len(rows), M) CSR: the candidates reaching each brick of ``rows``) without the
    candidates that cannot lay it (module docstring), for up to ``max_rows`` of the rows
    (largest closures first). Returns (the restricted rt, pairs dropped)."""
    n = len(layout.bricks)
    clo = support_closure(layout, np.asarray(rows, np.int64))
    sizes = np.diff(clo.indptr)
    pick = np.argsort(-sizes, kind="stable")[:max_rows]
    rt = rt.tolil(copy=True)
    dropped = 0
    seen: dict[bytes, dict[int, bool]] = {}
    for r in pick:
        cands = np.asarray(rt.rows[r], np.int64)
        if len(cands) == 0:
            continue
        laid = np.zeros(n, bool)
        items = clo.indices[clo.indptr[r]:clo.indptr[r + 1]]
        laid[items[items < n]] = True
        key = np.packbits(laid).tobytes()
        known = seen.setdefault(key, {})
        todo = np.array([c for c in cands if c not in known], np.int64)
        if len(todo):
            world = world_at(laid)
            ok, _ = world.is_free_batch(poses[todo], with_clearance=False)
            sel = todo[ok]
            if len(sel):
                conn = connected_to(world, ref, poses[sel])
                if admissible is not None and conn.any():
                    conn[conn] = admissible(world, laid, sel[conn])
                ok[ok] = conn
            known.update({int(c): bool(v) for c, v in zip(todo, ok)})
        keep = [int(c) for c in cands if known[int(c)]]
        dropped += len(cands) - len(keep)
        rt.rows[r] = keep
        rt.data[r] = [True] * len(keep)
    return rt.tocsr(), dropped
