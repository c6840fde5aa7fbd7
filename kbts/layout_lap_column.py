"""A pier of a wall one and a half bricks thick re-laid with the courses under and over it (issue 15 item 6).

The lap search (:mod:`kbts.layout_lap_search`) lays a pier of such a wall (both bands of both
course types at once, :mod:`kbts.layout_band_pier`) between the course under it and the course
over it as laid; where those courses are laid on the bond's grid from a stop end and the pier's
length is off that grid, no arrangement of the pier laps them (1.5-brick NF 3740 mm: the
1245 mm pier beside the window over course 5, the full course under the sill, 5.0 mm;
``tests/kbts/test_lap_search.py::test_nf_pier_cannot_lap_the_course_under_its_sill``). Here the
pier is laid first (its fewest cuts, clear of the course over it where it can be, else of
neither), and then the courses under it, down, and over it, up, are re-laid whole one after
the other (:func:`kbts.layout_lap_relay._relay_segment`, each band's segment over the pier's
length, the whole course where it runs on under an opening: its make-up pieces where the pier
does not stand), each against the course just re-laid and the course beyond it as laid, until
a course laps both; where it does not, against the fixed perpends only of the course beyond
(faces, lintel ends), which is re-laid next. Kept where the run laps better
(:func:`kbts.layout_lap_score._better`); the cuts are then reduced where the laps allow, as
after the search (:func:`kbts.layout_lap_search._fewer_cuts`). A column re-lay costs cuts
(make-up pieces in the courses under the opening) and is tried only for the perpends the
search left short. Positions along the run [m] (:mod:`kbts.run_context`).
"""
from __future__ import annotations

import numpy as np

from kbts import layout_band_pier as band_pier
from kbts.layout_lap_relay import FACES, _relay_segment
from kbts.layout_lap_score import (NEAR, TOL_LAP, RunRows, _better, _course_perpends, _fixed_perpends, _measure,
                                   _same, _segment)
from kbts.layout_lap_search import Tried, _band_stack, _fewer_cuts, _fits, _put, band_rows

MAX_COLUMNS = 6  # piers re-laid with their columns per run [count]
MAX_RUN = 4.0  # longest run of full courses laid at once under or over a pier [m]


def _lay_pier(ctx, stack: list, lo: int, got, rows: dict, undo: list) -> None:
    """The band pier ``got`` laid in the courses of ``stack`` ((course, {band: segment})),
    type 0 the course ``lo``'s; ``undo`` gets (course, segment, pieces replaced)."""
    for kk, idx in stack:
        t = (kk - lo) % 2
        for leaf, i in idx.items():
            e = ctx.pattern(kk, leaf).elements[0]
            st, en = got.pieces(t, e, rows["H"].j, rows["S"].j)
            undo.append((kk, i, _put(ctx, kk, i, (st, en, np.zeros(len(st), dtype=np.int64)))))


def _stack_beyond(rr: RunRows, k: int, step: int, need: float, a: float, b: float, undo: list):
    """Where course k's two bands over [a, b] are one segment [a2, b2] shared by the courses
    from k on away from the pier (a run of full courses under a sill, over a lintel), those
    courses laid at once as a band pier (:func:`kbts.layout_band_pier.solve`) against the
    course before k (just re-laid) and the course beyond them as laid, or its fixed perpends
    only. Returns the course to go on with (0: done), or None where there is no such stack or
    no arrangement."""
    ctx = rr.ctx
    segs = [c for c in ctx.pieces[k - 1][0] if c[0][0] < b - NEAR and c[1][-1] > a + NEAR]
    if len(segs) != 2:
        return None
    a2, b2 = float(segs[0][0][0]), float(segs[0][1][-1])
    stack = [x for x in _band_stack(ctx, k, a2, b2) if (x[0] - k) * step >= 0]
    if len(stack) < 2 or band_rows(ctx, stack[0][0]) is None:
        return None
    lo, hi = stack[0][0], stack[-1][0]
    rows = band_rows(ctx, lo)
    jg = 3 * ctx.j
    near, far = (hi + 1, lo - 1) if step < 0 else (lo - 1, hi + 1)
    t_near, t_far = (near - step - lo) % 2, (far + step - lo) % 2
    inside = (lambda p: np.asarray([float(x) for x in p if a2 + NEAR < x < b2 - NEAR]))  # noqa: E731
    p_near = inside(_course_perpends(rr.rows(near), near, -np.inf, np.inf, jg))
    for p_far, nxt in ((_course_perpends(rr.rows(far), far, -np.inf, np.inf, jg), 0),
                       (_fixed_perpends(ctx, rr.rows(far), far, -np.inf, np.inf, jg), far)):
        forb = [np.empty(0), np.empty(0)]
        forb[t_near] = np.concatenate((forb[t_near], p_near))
        forb[t_far] = np.concatenate((forb[t_far], inside(p_far)))
        got = band_pier.solve(a2, b2, rows["H"], rows["S"], need, tuple(forb), max_len=MAX_RUN)
        if got is not None:
            _lay_pier(ctx, stack, lo, got, rows, undo)
            return nxt if 1 <= nxt <= len(ctx.pieces) else 0
        if not 1 <= far <= len(ctx.pieces):
            break
    return None


def _spread(rr: RunRows, k: int, step: int, need: float, pier, k0: int, undo: list) -> bool:
    """Courses k, k + step, ... re-laid (module docstring) over the pier's length (their
    segments that overlap it, whole), each against the course before it in the walk and the
    course after it as laid, or only that one's fixed perpends (then that one is re-laid next);
    first with the joints of ``pier`` (a :class:`kbts.layout_band_pier.BandPier` whose first
    type is course k0's) for the course's type and band, then split afresh; a run of full
    courses laid at once (:func:`_stack_beyond`) where a course does not lap as laid. ``undo``
    gets (course, segment, pieces replaced). False where a course has no such arrangement."""
    ctx = rr.ctx
    n = len(ctx.pieces)
    a, b = pier.a, pier.b
    while 1 <= k <= n:
        segs = [i for i, c in enumerate(ctx.pieces[k - 1][0]) if c[0][0] < b - NEAR and c[1][-1] > a + NEAR]
        if all(_fits(rr, k, i, need, (None, None)) for i in segs):
            return True
        nxt = _stack_beyond(rr, k, step, need, a, b, undo)
        if nxt is not None:
            if not nxt:
                return True
            k = nxt
            continue
        more = False
        t = (k - k0) % 2
        for i in segs:
            if _fits(rr, k, i, need, (None, None)):
                continue
            e = ctx.pattern(k, ctx.pieces[k - 1][0][i][3]).elements[0]
            at = tuple(pier.header[t] if e == "H" else pier.stretcher[t])
            far = (FACES, None) if step < 0 else (None, FACES)
            got = None
            for free, force in (((None, None), at), ((None, None), ()), (far, at), (far, ())):
                if free is far and not 1 <= k + step <= n:
                    continue
                got, _ = _relay_segment(rr, k, i, need, free, False, None, 1, force)
                if got is not None:
                    more = more or free is far
                    break
            if got is None:
                return False
            undo.append((k, i, _put(ctx, k, i, got)))
        if not more:
            return True
        k += step
    return True


def _crossing_bans(ctx, k: int, a: float, b: float, rows: dict, need: float) -> list:
    """Where the pier's joints of course k's type (k: the course under or over the pier)
    may not stand for course k to carry the pier's arrangement on past a face of the pier it
    runs across (a reveal, a stop end of the pier's courses, not of course k): the last joint
    before such a face, a piece of at most the longest from the joint after it, which keeps
    the lap from the face; per band ("H", "S"), the interval [lo, hi) [m] (as
    :func:`kbts.layout_band_pier.solve` takes ``bans``)."""
    if not 1 <= k <= len(ctx.pieces):
        return []
    out = []
    for e, inward in ((a, 1), (b, -1)):
        if not any(c[0][0] < e - NEAR and c[1][-1] > e + NEAR for c in ctx.pieces[k - 1][0]):
            continue  # (course k ends there too)
        for band, r in rows.items():
            reach = r.pmax + r.j  # the farthest the joint after the last can be
            far = e + inward * (r.pmax + r.j / 2)  # the last joint no farther than this
            near = e + inward * (reach - need)  # and at least this near, for the next to clear e
            out.append((band, min(far, near), max(far, near)))
    return out


def _pier_at(ctx, k: int, s: float):
    """(stack, the tried record) of the band pier holding course k at s
    (:func:`kbts.layout_lap_search._band_stack`), or None where there is none."""
    segs = _segment(ctx, k, s)
    if not ctx.bands or not segs:
        return None
    seg = segs[0][1]
    a, b = float(seg[0][0]), float(seg[1][-1])
    stack = _band_stack(ctx, k, a, b)
    if len(stack) < 2 or band_rows(ctx, stack[0][0]) is None:
        return None
    return stack, ("column", stack[0][0], stack[-1][0], a, b)


def _column(rr: RunRows, stack: list, rec: tuple, need: float, score):
    """The pier ``stack`` (:func:`_pier_at`) re-laid with its column (module docstring).
    Returns the run's (report, score) where it laps better, else None (the run as it was)."""
    ctx = rr.ctx
    _, k0, k1, a, b = rec
    rows = band_rows(ctx, k0)
    jg = 3 * ctx.j
    tops = [_course_perpends(rr.rows(k1 + 1), k1 + 1, -np.inf, np.inf, jg),
            _fixed_perpends(ctx, rr.rows(k1 + 1), k1 + 1, -np.inf, np.inf, jg), np.empty(0)]
    bottom = _fixed_perpends(ctx, rr.rows(k0 - 1), k0 - 1, -np.inf, np.inf, jg)
    inside = (lambda p: np.asarray([float(x) for x in p if a + NEAR < x < b - NEAR]))  # noqa: E731
    bans: tuple = ([], [])
    for kk in (k0 - 1, k1 + 1):
        bans[(kk - k0) % 2].extend(_crossing_bans(ctx, kk, a, b, rows, need))
    tried = set()
    for top in tops:
        # clear of the course over it (as laid, or its fixed perpends), and of the fixed
        # perpends of the course under it (a reveal's face, a lintel's end, which no re-lay moves)
        forb = [inside(bottom), np.empty(0)]
        t1 = (k1 - k0) % 2
        forb[t1] = np.concatenate((forb[t1], inside(top)))
        got = band_pier.solve(a, b, rows["H"], rows["S"], need, tuple(forb), bans)
        if got is None:
            continue
        gk = tuple(tuple(np.round(x, 6)) for x in got.header + got.stretcher)
        if gk in tried:
            continue
        tried.add(gk)
        undo: list = []
        _lay_pier(ctx, stack, k0, got, rows, undo)
        if _spread(rr, k0 - 1, -1, need, got, k0, undo) and _spread(rr, k1 + 1, 1, need, got, k0, undo):
            rep2, score2 = _measure(rr, need)
            if _better(score2, score):
                return rep2, score2
        for kk, i, old in reversed(undo):
            ctx.pieces[kk - 1][0][i] = old
    return None


def relay_columns(plan, ctx, placements, junc, short: list[Tried], relaid: set[int]) -> tuple[list[Tried], set[int]]:
    """After :func:`kbts.layout_lap_search.search_laps` (``short``: the perpends it left
    short, ``relaid``: the courses it re-laid), the piers of a wall one and a half bricks
    thick holding those perpends re-laid with their columns (module docstring), in place.
    Returns what was tried for each perpend still short, and the courses re-laid."""
    if not short or not ctx.bands:
        return short, relaid
    need = ctx.lap_min if ctx.lap_min > 0 else max(0.4 * ctx.h, 0.040)
    rr = RunRows(plan, ctx, placements, junc)
    rep, score = _measure(rr, need)
    orig = [list(c[0]) for c in ctx.pieces]
    recs: dict[tuple, tuple] = {}
    done: set = set()
    changed = False
    for t in short:
        if len(done) >= MAX_COLUMNS or not score[0]:
            break
        for kk, ss in ((t.course, t.s), (t.course - 1, t.s)):
            pier = _pier_at(ctx, kk, ss)
            if pier is None:
                continue
            stack, rec = pier
            recs[(t.course, round(t.s, 4))] = rec
            key = tuple(np.round(rec[1:], 4))
            if key in done:
                continue  # (each pier tried once)
            done.add(key)
            got = _column(rr, stack, rec, need, score)
            if got is not None:
                (rep, score), changed = got, True
                break
    if not changed:
        return [Tried(t.course, t.s, t.lap, t.tried + ((recs[(t.course, round(t.s, 4))],)
                                                       if (t.course, round(t.s, 4)) in recs else ()), t.whole)
                for t in short], relaid
    now = {k for k in range(1, len(ctx.pieces) + 1) if not all(_same(c, o) for c, o in zip(ctx.pieces[k - 1][0], orig[k - 1]))}
    rep, score = _fewer_cuts(rr, need, rep, score, orig, now)
    relaid = relaid | {k for k in now if not all(_same(c, o) for c, o in zip(ctx.pieces[k - 1][0], orig[k - 1]))}
    old = {(t.course, round(t.s, 4)): t for t in short}
    out = []
    for p in np.flatnonzero(rep.lap < need - TOL_LAP):
        key = (int(rep.course[p]), round(float(rep.s[p]), 4))
        t = old.get(key, Tried(key[0], key[1], float(rep.lap[p]), (), True))
        out.append(Tried(t.course, t.s, float(rep.lap[p]), t.tried + ((recs[key],) if key in recs else ()), t.whole))
    return out, relaid


__all__ = ["relay_columns"]
