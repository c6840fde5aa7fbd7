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

**Lifts.** The stops lay lift by lift (the masonry ``lift_per_day`` rule, ``masonry-lift``:
every item of lift k before any item of lift k + 1 across the site, the gates of
:func:`kbts.stations._lift_gates`), and :func:`lift_cover_bound` counts it: with B_k a lower
bound on the stops that cover the bricks of lift k alone (the set cover of those bricks, access
restricted as above), every plan has at least sum_k B_k - (L - 1) stops, L the lifts that have
bricks. Proof: let S_k be the stops that lay a brick of lift k; they cover lift k, so
|S_k| >= B_k. Summed over the lifts, sum_k |S_k| = sum over stops s of (the lifts s lays
bricks of). A stop laying bricks of several lifts lays them from a contiguous range of lifts
(within a stop the bricks go in build order; all of lift k + 1 comes between its lift-k and
lift-(k + 2) bricks, and no other stop can lay a lift-(k + 1) brick in that time), so it
counts 1 + (the boundaries between consecutive lifts it crosses). Two stops cannot cross the
same boundary: if s < t both laid bricks of lifts k and k + 1, s's lift-(k + 1) brick would come
before t's lift-k brick. So sum_k |S_k| <= K + (L - 1), K the stops: K >= sum_k B_k - (L - 1).
The whole site's cover is a bound too; the larger is returned. The proof needs the lifts
kept site-wide; where the vehicle cannot keep them so and the stops keep them wall by wall or
on the support cone only (:func:`kbts.station_lifts.plan_by_lifts`), the site planner takes the
whole site's cover, access judged in the world of the order those stops keep. The build order
between stops (including the lift order, through the gates in the support closure) is
counted by the time-indexed model of :mod:`kbts.station_order`.

**The caps** (:func:`cap_cover_bound`). The access rule binds hardest on the bricks laid last:
a brick nothing rests on (a *cap*: the top course of every wall, what nothing must follow in
the support order) is laid with almost its whole wall standing, so most stops inside the
rooms are cut off by then. Every plan's stops cover the caps, each cap from a stop that can
lay it in the world of its closure (as above), so the set cover of the caps alone, access
restricted on *every* cap (``CAP_ROWS`` at most, largest closures first), is a lower bound too
(any scope: the closure is the support order the stops keep). House (cone scope, 346 caps):
10 -> 11 (the whole site's cover, access on its 60 largest closures, stays 10; the top two or
three courses, all access restricted, also give 11).

**Regions, tried** (session 10, measured on the house). With the candidates split by the region
of the finished site they stand in (the open site or a room; :func:`kbts.station_search.stop_regions`),
the bricks S_R that only region R's candidates can lay need R's own stops, and the regions'
candidates are disjoint, so K >= sum_R LB(S_R) for any per-set bound LB (the set cover, or the
exact search in build order of :mod:`kbts.station_exact`, which could count a room's passes).
But no brick is in any S_R: of 1,796 bricks (the 346 caps and 1,500 drawn at random), access
restricted as above, every one has accessible candidates in two regions or more, even leaving
out the 5,672 of the 9,072 candidates that are not free once the walls stand (poses in a wall's
line, free only while a gap there is open; 1,647 of the 1,796 bricks have such candidates too).
What forces the rooms' stops is the timing of each entry gap (the gap and its support cone laid
after the room's last stop, from elsewhere), which a test of one brick's closure cannot see: a
bound above the caps' 11 needs a model of the passes, not of single bricks.

**Slices** (session 12): the build order counted exactly on slices of the site no candidate
reaches two of, :mod:`kbts.station_slices` (measured on the house: 9, not above the caps' 11).
**Slices packed** (session 13, :mod:`kbts.station_packing`): slices that share candidates count
too, weighted by an LP so that no candidate carries more than 1, the caps (access restricted as
above) among them as slices of one stop; each wall whole and sampled (every k-th course, every
j-th brick) in the build order (:func:`kbts.station_slices.build_order_bound`): house 11 -> 13.
"""
from __future__ import annotations

import numpy as np
from scipy.sparse import csr_matrix

from kbts.site_world import connected_to

CAP_ROWS = 400  # caps whose reach is access restricted for cap_cover_bound (house: 346, all of them; ~4 s)
ACCESS_ROWS = 60  # bricks of the bound's MILP whose reach is restricted to accessible stops (room: 40, 120 and all 289 give 3; house: 60, 150, 400 give 10)


CLOSURE_BITS_MAX_ITEMS = 20_000  # support_closure keeps the predecessors as bits up to this many items (50 MB)


def support_closure(layout, rows: np.ndarray) -> csr_matrix:
    """(len(rows), items) bool CSR: every item (bricks, then lintels) that must be laid before
    each brick of ``rows``, transitively (:func:`kbts.stations._support_matrix`). From each item's
    predecessors as a bit row, worked out once per layout (:func:`_predecessor_bits`); on a cycle
    or a larger layout, by the frontier's products (:func:`_closure_by_products`)."""
    bits = _predecessor_bits(layout)
    if bits is None:
        return _closure_by_products(layout, rows)
    rows = np.asarray(rows, np.int64)
    items = layout.__dict__["_predecessor_bits"][2]
    return csr_matrix(np.unpackbits(bits[rows], axis=1, count=items, bitorder="little").astype(bool))


def _predecessor_bits(layout) -> np.ndarray | None:
    """(items, ceil(items / 8)) uint8, bit j of row i (little-endian) set when item j must be
    laid before item i, transitively; None when the order has a cycle or has more than
    ``CLOSURE_BITS_MAX_ITEMS`` items (the bits grow with their square). Level by level from the
    items nothing is laid before (:func:`kbts.stations._dependent_levels`, highest level first):
    an item's row is the OR of its direct predecessors' rows and their own bits. Kept in the
    layout (as :func:`kbts.site_world._wall_rows` keeps its rows), by its bricks and lintels."""
    from kbts.stations import _dependent_levels, _support_matrix

    memo = layout.__dict__.get("_predecessor_bits")
    if memo is not None and memo[0] is layout.bricks and memo[1] is layout.lintels:
        return memo[3]
    sup, _ = _support_matrix(layout)
    sup = (sup > 0).tocsr()
    level = _dependent_levels(sup)
    items = sup.shape[0]
    bits = None
    if (level >= 0).all() and items <= CLOSURE_BITS_MAX_ITEMS:
        bits = np.zeros((items, (items + 7) // 8), np.uint8)
        for lv in range(int(level.max()) if items else -1, -1, -1):
            idx = np.flatnonzero(level == lv)
            starts, ends = sup.indptr[idx], sup.indptr[idx + 1]
            has = np.flatnonzero(ends > starts)
            if len(has) == 0:
                continue
            s_, lens = starts[has], ends[has] - starts[has]
            offs = np.cumsum(lens) - lens
            pre = sup.indices[np.arange(int(lens.sum())) - np.repeat(offs - s_, lens)]
            got = bits[pre]
            got[np.arange(len(pre)), pre // 8] |= (1 << (pre % 8)).astype(np.uint8)  # (and the predecessor itself)
            bits[idx[has]] = np.bitwise_or.reduceat(got, offs, axis=0)
    layout.__dict__["_predecessor_bits"] = (layout.bricks, layout.lintels, items, bits)
    return bits


def _closure_by_products(layout, rows: np.ndarray) -> csr_matrix:
    """:func:`support_closure` by the frontier's sparse products (any order, cycles too)."""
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


def lift_cover_bound(layout, reach, time_limit: float = 10.0, restrict=None,
                     covers: list[int] | None = None) -> tuple[int, str]:
    """(lower bound on the stops, how it was found) that counts the lift order (module
    docstring, **Lifts**): max(the whole site's set cover, sum over the lifts of each lift's
    set cover - (lifts - 1)), each by :func:`kbts.stations.cover_lower_bound` (``time_limit``
    [s] shared among the covers; ``restrict`` as there, on the whole site's brick indices).
    ``covers`` (a list) gets each lift's cover, in lift order (empty with one lift)."""
    from kbts.station_cover import cover_lower_bound
    from kbts.station_lifts import item_lifts

    n = len(layout.bricks)
    lift = item_lifts(layout)[:n]
    levels = [d for d in np.unique(lift) if np.any(lift == d)]
    share = float(time_limit) / (1 + len(levels)) if len(levels) > 1 else float(time_limit)
    whole, how = cover_lower_bound(reach, share, restrict=restrict)
    if len(levels) < 2:
        return whole, how
    total = 0
    parts = []
    for d in levels:
        cols = np.flatnonzero(lift == d)

        def sub_restrict(rows, rt, _cols=cols):
            return restrict(_cols[np.asarray(rows, np.int64)], rt)

        got, _ = cover_lower_bound(reach[:, cols].tocsr(), share, restrict=sub_restrict if restrict else None)
        total += got
        parts.append(str(got))
        if covers is not None:
            covers.append(int(got))
    by_lift = total - (len(levels) - 1)
    if by_lift > whole:
        return by_lift, f"lift by lift ({' + '.join(parts)} - {len(levels) - 1}, rule masonry-lift)"
    return whole, how


def cap_rows(layout) -> np.ndarray:
    """The caps (module docstring): the bricks no item must be laid after (nothing rests on
    them, no lintel over them, no lift gate after them), by brick index."""
    from kbts.stations import _support_matrix

    n = len(layout.bricks)
    sup, _ = _support_matrix(layout)
    return np.flatnonzero(sup.getnnz(axis=0)[:n] == 0)


def cap_reach(layout, reach, poses: np.ndarray, ref: np.ndarray, world_at, admissible=None,
              max_rows: int = CAP_ROWS) -> tuple[np.ndarray, csr_matrix]:
    """(the caps by brick index, (caps, M) CSR of the candidates that can lay each in the world
    of its support closure): :func:`access_restricted` on every cap, up to ``max_rows``."""
    rows = cap_rows(layout)
    rt = reach[:, rows].T.tocsr()
    if len(rows):
        rt, _ = access_restricted(layout, rt, rows, poses, ref, world_at, admissible, max_rows=max_rows)
    return rows, rt.tocsr()


def cap_cover_bound(layout, reach, poses: np.ndarray, ref: np.ndarray, world_at, admissible=None,
                    time_limit: float = 10.0, max_rows: int = CAP_ROWS, caps=None) -> tuple[int, str]:
    """(lower bound on the stops, how it was found): the set cover of the caps
    (:func:`cap_rows`) by the candidates that can lay each in the world of its support closure
    (:func:`cap_reach`; module docstring, **The caps**), by
    :func:`kbts.stations.cover_lower_bound` (``time_limit`` [s] as there). ``caps``: what
    :func:`cap_reach` gave, when the caller has it."""
    from kbts.station_cover import cover_lower_bound

    rows, crt = caps if caps is not None else cap_reach(layout, reach, poses, ref, world_at, admissible, max_rows)
    if len(rows) == 0:
        return 0, "no caps"
    sub = reach[:, rows].tocsr()

    def restrict(local, rt):  # (the cover MILP's rows: all caps, or a subset above MILP_MAX_BRICKS)
        got = crt[np.asarray(local, np.int64)]
        return got, int(rt.nnz - got.nnz)

    got, how = cover_lower_bound(sub, time_limit, restrict=restrict)
    return got, f"caps ({len(rows)} bricks nothing rests on): {how}"
