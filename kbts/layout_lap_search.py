"""A last search for EN 1996-1-1 8.1.4 laps a laid run still misses (issue 15 item 6).

After a run is laid (:func:`kbts.layout_setout.lay_run`, its stop ends' bat pairs included)
some perpends may still lap the course below by less than max(0.4 x unit height, 40 mm): the
fill lays courses bottom up against the course below with a windowed repair, and a face
fixed above (a reveal, a lintel's end) can leave the courses under it no place. Here the
courses that can move such a perpend are re-laid whole, a segment (between fixed faces: run
ends, reveals, lintel ends, junction gaps) at a time (:mod:`kbts.layout_lap_relay`), by
:func:`kbts.fill.relay`: the fewest cuts among the splits into the fewest pieces that fill it and :data:`kbts.fill.RELAY_SPARE`
more, pieces of the course's own element (headers, closers and, at a header-bond stop end, a
pair of bats up to three-quarter length; or stretchers and bats) within the bond's bounds
(never under the minimum cut), every new joint at least the lap from the perpends (joints,
and faces of reveals, stop ends and lintel ends) of the courses next to it. Per perpend
(course k at s, the nearest perpend of course k - 1 at s'), in turn (:func:`_greedy`):

1. course k's segment holding s, against the courses k - 1 and k + 1 as laid;
2. course k - 1's segment holding s', against the courses k - 2 and k as laid;
3. course k - 2 with joints at course k's fixed perpends (alternate courses lined up), then
   course k - 1 between them;
4. the pier holding s (or s'): every arrangement of all its courses at once
   (:mod:`kbts.layout_pier_search`), against the courses under and over it as laid.

Where perpends are still short, the whole run is re-laid course by course from the bottom up,
and then from the top down (:func:`_whole_run`: each course against the one just re-laid and
the fixed perpends of the next, its joints at the fixed perpends an even number of courses
away, clear of those an odd number away, piers by :mod:`kbts.layout_pier_search`), and the
per-perpend search runs again; the whole run is first re-set keeping each course as laid where
it laps the course just re-laid (:func:`_fits`), and only where that leaves laps short with every
course re-laid. Each re-lay is kept only where the run is better (:func:`_better`): laps first
(fewer perpends under the lap and no smaller least lap), so no lap elsewhere is traded for it;
with the laps the same, fewer cut pieces, then fewer cut to no standard length. The re-lays split
cut-first (:func:`kbts.fill.relay` ``flat``: standard pieces before clearance beyond the lap),
and after the search each course re-laid is put back as it was laid, or re-laid again against
the courses next to it, where that cuts fewer and the laps hold (:func:`_fewer_cuts`). In a wall
one and a half bricks thick each band's segment is tried on its own too. Perpends still short are returned with what was tried
(:class:`Tried`): the layout's lap warning says the geometry allows no better within this
search and names it (within it, not a proof over every arrangement of the run: for a pier the
search is every arrangement of its courses between the courses under and over it). Courses of
two elements (Flemish bond) are re-laid keeping their headers and stretchers in the order laid,
each joint moved at most :data:`kbts.fill.MAX_SHIFT` (:func:`kbts.fill.relay_sequence`: a split by
length alone would break the bond's alternation); a course of two bands (one and a half bricks thick) is re-laid band by band, and a
pier of such courses with both bands of both course types at once (:mod:`kbts.layout_band_pier`). Positions along the run [m]
(:mod:`kbts.run_context`).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from kbts import bond as bondmod
from kbts import stop_ends
from kbts.courses import stop_end_flags, wall_at
from kbts import layout_band_pier as band_pier
from kbts import layout_pier_search as pier_search
from kbts.layout_lap_relay import FACES, _relay_segment
from kbts.layout_lintel_ends import course_rules
from kbts.layout_lap_score import (NEAR, TOL_LAP, _WHOLE, _better, _course_perpends, _fixed_perpends,  # noqa: F401
                                   RunRows, _measure, _no_worse, _same, _seg_cuts, _segment)
from kbts.run_context import EPS, RunCtx

MAX_TRIES = 200  # re-lays tried per run (each re-measures the run): the search stays bounded [count]


@dataclass(frozen=True)
class Tried:
    """A perpend the search could not bring to the lap: its course, place along the run [m],
    its lap [m], the re-lays tried (per segment: course, start and end [m], piece counts,
    piece bounds [m]; per pier: ``("pier", first and last course, start, end, arrangements
    per course, piece bounds)``) and whether the whole run was re-laid too (both ways)."""

    course: int
    s: float
    lap: float
    tried: tuple
    whole: bool = False

    def describe(self) -> str:
        """The arrangements searched, for the layout's lap warning."""
        parts = []
        for r in self.tried:
            if r[0] == "column":
                _, k0, k1, a, b = r
                parts.append(f"the pier from {a:.3f} to {b:.3f} m, courses {k0} to {k1}, laid in both bands at once "
                             "with the courses under and over it re-laid whole in turn (kbts.layout_lap_column)")
            elif r[0] == "bandpier":
                _, k0, k1, a, b = r
                parts.append(f"the pier from {a:.3f} to {b:.3f} m, courses {k0} to {k1}, laid in both bands of both "
                             f"course types at once (kbts.layout_band_pier, joints on a {band_pier.RES * 1e3:.0f} mm lattice)")
            elif r[0] == "pier":
                _, k0, k1, a, b, n, pmin, pmax = r
                parts.append(f"every one of the {n} arrangements per course (pieces of {pmin * 1e3:.0f} to "
                             f"{pmax * 1e3:.0f} mm, joints on a {pier_search.RES * 1e3:.0f} mm lattice) of the pier "
                             f"from {a:.3f} to {b:.3f} m, courses {k0} to {k1}")
            else:
                c, a, b, n0, n1, pmin, pmax = r[:7]
                parts.append(f"course {c} from {a:.3f} to {b:.3f} m re-laid whole in {n0} to {n1} pieces of "
                             f"{pmin * 1e3:.0f} to {pmax * 1e3:.0f} mm")
        if self.whole:
            parts.append("the whole run re-laid course by course from the bottom up and from the top down, "
                         "set out to its reveals and lintel ends")
        if not parts:
            return "no course next to it can be re-laid (a lintel, or a course of two bands)"
        return "; ".join(parts) + ": none laps the courses next to it by the minimum"


def _course_run(k: int, match) -> list:
    """(course, ``match(course)``) of the courses down and up from course k for which ``match``
    gives something (not None), bottom up: k itself is taken as matching."""
    lo, hi = k, k
    while match(lo - 1) is not None:
        lo -= 1
    while match(hi + 1) is not None:
        hi += 1
    return [(kk, match(kk)) for kk in range(lo, hi + 1)]


def _pier_courses(ctx: RunCtx, k: int, i: int) -> list[tuple[int, int]]:
    """(course, segment index) of the pier holding course k's segment i: the courses down and
    up from k whose segment spans the same [a, b], bottom up."""
    seg = ctx.pieces[k - 1][0][i]
    a, b = float(seg[0][0]), float(seg[1][-1])

    def same(kk):
        if not 1 <= kk <= len(ctx.pieces):
            return None
        return next((n for n, c in enumerate(ctx.pieces[kk - 1][0])
                     if abs(c[0][0] - a) < NEAR and abs(c[1][-1] - b) < NEAR and c[3] == seg[3]), None)
    return _course_run(k, same)


def _pier(rr: RunRows, k: int, i: int, lap: float, free: tuple = (None, None)):
    """The pier holding course k's segment i (:func:`_pier_courses`) laid by
    :func:`kbts.layout_pier_search.solve` against the perpends of the courses under and over it
    (``free``: per side, :data:`FACES` for its fixed perpends only, or None for all). Returns
    (steps [(course, segment index, pieces)] or None, the tried record) or (None, None) where the
    pier is not one :mod:`kbts.layout_pier_search` enumerates."""
    ctx = rr.ctx
    stack = _pier_courses(ctx, k, i)
    k0, i0 = stack[0]
    st, en, el, leaf = ctx.pieces[k0 - 1][0][i0]
    pat, j, bounds, _, std = course_rules(ctx, k0, leaf)
    if ctx.bands or not pat.single or not pat.staggered or len(stack) < 2:
        return None, None
    a, b = float(st[0]), float(en[-1])
    pend, pmax = bounds[0]
    end_max = (pmax, pmax)
    stds = list(std)
    if stop_ends.applies(ctx.bond, ctx.bands, pat):
        seg = next((sg for sg in ctx.courses[k0 - 1] if abs(sg[0] - a) < 1e-6 and abs(sg[1] - b) < 1e-6), None)
        if seg is not None:
            bat = bondmod.fraction_length(0.75, ctx.l, ctx.j_nominal)
            stops = stop_end_flags(ctx, k0, *seg[:4])
            end_max = tuple(bat if stops[e] else pmax for e in (0, 1))
            stds.append(bat)
    if not pier_search.fits(b, a, pend, pmax, j, end_max):
        return None, None
    uk = rr.rows(k0)
    mine = (uk[:, 2] >= a - EPS) & (uk[:, 3] <= b + EPS)
    o0, o1 = float(uk[mine, 4].min()), float(uk[mine, 5].max())
    jg = 3 * ctx.j
    k1 = stack[-1][0]
    sides = []
    for kk, mode in ((k0 - 1, free[0]), (k1 + 1, free[1])):
        sides.append(_fixed_perpends(ctx, rr.rows(kk), kk, o0, o1, jg) if mode is FACES else _course_perpends(rr.rows(kk), kk, o0, o1, jg))
    pier = pier_search.arrangements(a, b, pend, pmax, j, end_max, np.asarray(stds))
    rec = ("pier", k0, k1, a, b, len(pier), pend, max(end_max))
    got = pier_search.solve(pier, len(stack), sides[0], sides[1], lap)
    if got is None:
        return None, rec
    steps = []
    for (kk, ii), n in zip(stack, got):
        ps, pe = pier.split(n)
        steps.append((kk, ii, (ps, pe, np.zeros(len(ps), dtype=np.int64))))
    return steps, rec


def _band_stack(ctx: RunCtx, k: int, a: float, b: float) -> list[tuple[int, dict]]:
    """(course, {band: segment index}) of the pier of a wall one and a half bricks thick holding
    course k's [a, b]: the courses down and up from k with a segment [a, b] in both bands, bottom up."""
    def both(kk):
        if not 1 <= kk <= len(ctx.pieces):
            return None
        got = {c[3]: n for n, c in enumerate(ctx.pieces[kk - 1][0])
               if abs(c[0][0] - a) < NEAR and abs(c[1][-1] - b) < NEAR}
        return got if set(got) == {0, 1} else None
    if both(k) is None:
        return []
    return _course_run(k, both)


def band_rows(ctx: RunCtx, k0: int) -> dict | None:
    """{"H": header band's, "S": stretcher band's :class:`kbts.layout_band_pier.Rows`} of the
    two course types k0 and k0 + 1 of a wall one and a half bricks thick; None where a band is
    not of one element or the two types' bands differ (not one pier of two types)."""
    rows: dict = {}
    for t in (0, 1):
        for leaf in (0, 1):
            pat, j, bounds, _, std = course_rules(ctx, k0 + t, leaf)
            if not pat.single:
                return None
            r = band_pier.Rows(bounds[0][0], bounds[0][1], j, tuple(float(x) for x in std))
            if rows.setdefault(pat.elements[0], r) != r:
                return None
        if set(rows) != {"H", "S"}:
            return None
    return rows


def _band_pier(rr: RunRows, k: int, s: float, lap: float):
    """The pier of a wall one and a half bricks thick holding course k at s laid in both bands
    of both course types at once (:func:`kbts.layout_band_pier.solve`), against the perpends of
    the courses under and over it as laid. Returns (steps [(course, segment index, pieces)] or
    None, the tried record) or (None, None) where there is no such pier."""
    ctx = rr.ctx
    segs = _segment(ctx, k, s)
    if not ctx.bands or not segs:
        return None, None
    seg = segs[0][1]
    a, b = float(seg[0][0]), float(seg[1][-1])
    stack = _band_stack(ctx, k, a, b)
    if len(stack) < 2:
        return None, None
    k0, k1 = stack[0][0], stack[-1][0]
    rows = band_rows(ctx, k0)
    if rows is None:
        return None, None
    jg = 3 * ctx.j
    # the perpends of the courses under and over the pier (every course of a type is laid alike:
    # where no arrangement keeps clear of both, of the one under it, of the one over it, then of
    # neither; the pier's end course next to one left out re-laid between the two)
    side = []
    for kk in (k0 - 1, k1 + 1):
        p = _course_perpends(rr.rows(kk), kk, -np.inf, np.inf, jg)
        side.append([float(x) for x in p if a + NEAR < x < b - NEAR])
    rec = ("bandpier", k0, k1, a, b)
    got = None
    for use in ((True, True), (True, False), (False, True), (False, False)):
        forb: list[list[float]] = [[], []]
        for (t, ps), on in zip(((0, side[0]), ((k1 - k0) % 2, side[1])), use):
            if on:
                forb[t] += ps
        got = band_pier.solve(a, b, rows["H"], rows["S"], lap, (np.asarray(forb[0]), np.asarray(forb[1])))
        if got is not None:
            break
    if got is None:
        return None, rec
    steps = []
    for kk, idx in stack:
        t = (kk - k0) % 2
        for leaf, i in idx.items():
            e = ctx.pattern(kk, leaf).elements[0]
            st, en = got.pieces(t, e, rows["H"].j, rows["S"].j)
            steps.append((kk, i, (st, en, np.zeros(len(st), dtype=np.int64))))
    ends = [(e, kk) for e, kk in ((0, k0), (1, k1)) if not use[e] and side[e]]
    if ends:
        # laid without regard to the course under (over) it: the pier's bottom (top) course
        # re-laid band by band between the pier and that course (where a band can: else as
        # the pier lays it)
        undo = [(kk, i, _put(ctx, kk, i, pieces)) for kk, i, pieces in steps]
        for e, kk in ends:
            for i in stack[-1 if e else 0][1].values():
                end, _ = _relay_segment(rr, kk, i, lap)
                if end is not None:
                    undo.append((kk, i, _put(ctx, kk, i, end)))
        steps = [(kk, i, ctx.pieces[kk - 1][0][i][:3]) for kk, i, _ in steps]
        for kk, i, old in reversed(undo):
            ctx.pieces[kk - 1][0][i] = old
    return steps, rec


def _fits(rr: RunRows, k: int, i: int, lap: float, free: tuple) -> bool:
    """Whether course k's segment i as laid laps the courses next to it (``free`` as in
    :func:`_relay_segment`: :data:`FACES` for a course re-laid after it) by ``lap``."""
    ctx = rr.ctx
    st, en = ctx.pieces[k - 1][0][i][:2]
    st, en = np.asarray(st, float), np.asarray(en, float)
    if len(st) < 2:
        return True
    joints = ((en[:-1] + st[1:]) / 2)[st[1:] - en[:-1] < 3 * ctx.j]
    if not len(joints):
        return True
    a, b = float(st[0]), float(en[-1])
    uk = rr.rows(k)
    mine = (uk[:, 2] >= a - EPS) & (uk[:, 3] <= b + EPS)
    if not np.any(mine):
        return True
    o0, o1 = float(uk[mine, 4].min()), float(uk[mine, 5].max())
    for kk, span in zip((k - 1, k + 1), free):
        p = _fixed_perpends(ctx, rr.rows(kk), kk, o0, o1, 3 * ctx.j) if span is FACES else _course_perpends(rr.rows(kk), kk, o0, o1, 3 * ctx.j)
        p = p[(p > a + NEAR) & (p < b - NEAR)]
        if len(p) and np.min(np.abs(joints[:, None] - p[None, :])) < lap - 1e-9:
            return False
    return True


def _whole_run(rr: RunRows, need: float, score, down: bool = False,
               keep: bool = False) -> tuple | None:
    """Every segment of every course of the run re-laid from the bottom up (from the top down
    where ``down``), each against the new course under (over) it and only the fixed perpends of
    the course over (under) it, re-laid next (:func:`_fixed_perpends`: faces, joints with
    lintels), its joints at the fixed perpends of the courses two, four, ... up (down) where
    they have any inside (the bond set out from the reveals and lintel ends; without that
    where it cannot, as laid where no split can), the last course against the courses next to
    it as laid. Kept (in place) where the run then laps better (:func:`_better`): returns the
    new (report, score) then, else None (the run as it was)."""
    ctx = rr.ctx
    n = len(ctx.pieces)
    undo = []
    done: set[tuple[int, int]] = set()
    for k in (range(n, 0, -1) if down else range(1, n + 1)):
        last = k == (1 if down else n)
        nxt = k - 2 if down else k + 2
        free = (None, None) if last else ((FACES, None) if down else (None, FACES))
        for i in range(len(ctx.pieces[k - 1][0])):
            if (k, i) in done:
                continue
            if keep and _fits(rr, k, i, need, free):
                continue  # as laid where it laps the new course next to it: no cuts traded
            # a pier: all its courses at once, against the new course on one side and the fixed
            # perpends on the other
            steps, _ = _pier(rr, k, i, need, (FACES, None) if down else (None, FACES))
            if steps:
                for kk, ii, pieces in steps:
                    undo.append((kk, ii, _put(ctx, kk, ii, pieces)))
                    done.add((kk, ii))
                continue
            for align, inner in ((None if last else nxt, not last), (None, not last), (None, False)):
                if align is not None and not 1 <= align <= n:
                    continue
                got, _ = _relay_segment(rr, k, i, need, free, inner, align, -1 if down else 1)
                if got is not None:
                    undo.append((k, i, _put(ctx, k, i, got)))
                    break
    rep2, score2 = _measure(rr, need)
    if undo and _better(score2, score):
        return rep2, score2
    for k, i, old in reversed(undo):
        ctx.pieces[k - 1][0][i] = old
    return None


def _put(ctx: RunCtx, k: int, i: int, pieces) -> tuple:
    """Course k's segment i laid as ``pieces`` (st, en, el), with a header-bond stop end's
    two end pieces as a pair of bats where they make one (:func:`kbts.courses.lay_bats`, as
    the run was laid); returns the pieces it replaced."""
    old = ctx.pieces[k - 1][0][i]
    st, en, el = pieces
    pat = ctx.pieces[k - 1][1]
    if not ctx.bands and stop_ends.applies(ctx.bond, ctx.bands, pat):
        seg = next((sg for sg in ctx.courses[k - 1] if abs(sg[0] - st[0]) < 1e-6 and abs(sg[1] - en[-1]) < 1e-6), None)
        if seg is not None and seg[1] - seg[0] >= ctx.l - EPS:
            bat = bondmod.fraction_length(0.75, ctx.l, ctx.j_nominal)
            st, en, el = stop_ends.bat_ends(st, en, el, stop_end_flags(ctx, k, *seg[:4]), bat, ctx.w)
    ctx.pieces[k - 1][0][i] = (st, en, el, old[3])
    return old


def _greedy(rr: RunRows, need: float, rep, score, failed: dict, relaid: set):
    """Per perpend under the lap, the re-lays of the module docstring in turn, the first that
    laps better kept (in place); ``failed`` gets the perpends none helps, with what was tried,
    ``relaid`` the courses changed. Returns the run's (report, score)."""
    ctx = rr.ctx
    tries = 0
    while score[0] and tries < MAX_TRIES:
        low = np.flatnonzero(rep.lap < need - TOL_LAP)
        todo = [p for p in low if (int(rep.course[p]), round(float(rep.s[p]), 4)) not in failed]
        if not todo:
            break
        p = todo[0]
        k, s, lap0 = int(rep.course[p]), float(rep.s[p]), float(rep.lap[p])
        below = _course_perpends(rr.rows(k - 1), k - 1, -np.inf, np.inf, 3 * ctx.j)
        s_b = float(below[np.argmin(np.abs(below - s))]) if len(below) else s
        recs: list = []
        kept = False
        # each plan: its steps (course, a place in it, free, inner lappable, align), or "pier"
        plans = [[(k, s, (None, None), False, None)], [(k - 1, s_b, (None, None), False, None)],
                 # the course under the one below lined up with course k's faces, then the one below
                 [(k - 2, s_b, (None, FACES), False, k), (k - 1, s_b, (None, None), False, None)],
                 ("pier", k, s), ("pier", k - 1, s_b)]
        if ctx.bands:  # two bands: each band's segment on its own too (the short lap may be in either)
            plans[2:2] = [[(kk, ss, (None, None), False, None, i)] for kk, ss in ((k, s), (k - 1, s_b))
                          for i, _ in _segment(ctx, kk, ss)[1:]]
            plans += [("bandpier", k, s), ("bandpier", k - 1, s_b)]  # a pier: both bands of every course at once
        for steps in plans:
            if tries >= MAX_TRIES:
                break
            undo = []
            ok = True
            if steps[0] in ("pier", "bandpier"):
                segs = _segment(ctx, steps[1], steps[2])
                if steps[0] == "bandpier":
                    got, rec = _band_pier(rr, steps[1], steps[2], need)
                else:
                    got, rec = _pier(rr, steps[1], segs[0][0], need) if segs else (None, None)
                tries += 1
                if rec is not None and rec not in recs:
                    recs.append(rec)
                for kk, ii, pieces in got or []:
                    undo.append((kk, ii, _put(ctx, kk, ii, pieces)))
                ok = bool(got)
            else:
                for kk, ss, free, inner, align, *which in steps:
                    segs = [sg for sg in _segment(ctx, kk, ss) if not which or sg[0] == which[0]]
                    done = False
                    for i, _ in segs:
                        got, rec = _relay_segment(rr, kk, i, need, free, inner, align, 1)
                        tries += 1
                        if rec is not None and rec not in recs:
                            recs.append(rec)
                        if got is not None:
                            undo.append((kk, i, _put(ctx, kk, i, got)))
                            done = True
                            break
                    if not done:
                        ok = False
                        break
            if ok and undo:
                rep2, score2 = _measure(rr, need)
                if _better(score2, score):
                    rep, score, kept = rep2, score2, True
                    relaid.update(kk for kk, _, _ in undo)
                    break
            for kk, i, old in reversed(undo):
                ctx.pieces[kk - 1][0][i] = old
        if not kept:
            failed[(k, round(s, 4))] = Tried(k, s, lap0, tuple(recs))
    return rep, score


def _fewer_cuts(rr: RunRows, need: float, rep, score, orig: list, relaid: set):
    """After the search: fewer cut pieces where the laps allow (:func:`_no_worse`), in place.
    First each re-laid segment put back as the run was laid (``orig``: per course its
    segments), where its laps then hold; then each segment still holding cut pieces re-laid
    whole against the courses under and over it (:func:`_relay_segment`: the fewest cuts of
    the splits whose joints lap both by ``need``) and kept where that cuts fewer. Returns the
    run's (report, score)."""
    ctx = rr.ctx
    tries = 0
    for _ in range(2):  # a segment put back may let another go back too
        changed = False
        for k in range(1, len(ctx.pieces) + 1):
            for i, old in enumerate(orig[k - 1]):
                cur = ctx.pieces[k - 1][0][i]
                if tries >= MAX_TRIES or _same(cur, old) or _seg_cuts(ctx, old) > _seg_cuts(ctx, cur):
                    continue
                ctx.pieces[k - 1][0][i] = old
                tries += 1
                rep2, score2 = _measure(rr, need)
                if _no_worse(score2, score, need):
                    rep, score, changed = rep2, score2, True
                else:
                    ctx.pieces[k - 1][0][i] = cur
        if not changed:
            break
    cut_courses = rr.cut_courses()
    for k in sorted(cut_courses & relaid):
        for i in range(len(ctx.pieces[k - 1][0])):
            if tries >= MAX_TRIES:
                break
            if not _seg_cuts(ctx, ctx.pieces[k - 1][0][i]):
                continue
            got, _ = _relay_segment(rr, k, i, need)
            tries += 1
            if got is None or _seg_cuts(ctx, got) > _seg_cuts(ctx, ctx.pieces[k - 1][0][i]):
                continue
            old = _put(ctx, k, i, got)
            rep2, score2 = _measure(rr, need)
            if _no_worse(score2, score, need):
                rep, score = rep2, score2
            else:
                ctx.pieces[k - 1][0][i] = old
    return rep, score


def search_laps(plan, ctx: RunCtx, placements, junc) -> tuple[list[Tried], set[int]]:
    """Re-lay course segments of the laid run ``ctx`` (in place) where that brings perpends
    to the EN 1996-1-1 lap (module docstring). Returns what was tried for each perpend still
    short, and the courses re-laid."""
    if not ctx.pieces or not ctx.pattern(1).staggered:
        return [], set()
    need = ctx.lap_min if ctx.lap_min > 0 else max(0.4 * ctx.h, 0.040)
    rr = RunRows(plan, ctx, placements, junc)
    rep, score = _measure(rr, need)
    if rep is None or score[0] == 0:
        return [], set()
    failed: dict[tuple, Tried] = {}
    relaid: set[int] = set()
    orig = [list(c[0]) for c in ctx.pieces]
    rep, score = _greedy(rr, need, rep, score, failed, relaid)
    whole = False
    if score[0]:
        for down in (False, True):
            if not score[0]:
                break
            # courses kept as laid where they lap the courses re-laid next to them, else (or
            # where that leaves laps short) every course re-laid: the better of the two
            start = [list(c[0]) for c in ctx.pieces]
            got = _whole_run(rr, need, score, down, keep=True)
            if got is None or got[1][0]:
                kept = [list(c[0]) for c in ctx.pieces]
                for k, segs in enumerate(start):
                    ctx.pieces[k][0][:] = segs
                got2 = _whole_run(rr, need, score, down)
                if got is not None and (got2 is None or not _better(got2[1], got[1])):
                    for k, segs in enumerate(kept):
                        ctx.pieces[k][0][:] = segs
                else:
                    got = got2
            whole = True
            if got is not None:
                rep, score = got
                relaid.update(range(1, len(ctx.pieces) + 1))
        if relaid and score[0]:
            failed = {}
            rep, score = _greedy(rr, need, rep, score, failed, relaid)
    if relaid:
        rep, score = _fewer_cuts(rr, need, rep, score, orig, relaid)
        relaid = {k for k in relaid if not all(_same(c, o) for c, o in zip(ctx.pieces[k - 1][0], orig[k - 1]))}
    out = []
    for p in np.flatnonzero(rep.lap < need - TOL_LAP):
        key = (int(rep.course[p]), round(float(rep.s[p]), 4))
        t = failed.get(key, Tried(key[0], key[1], float(rep.lap[p]), ()))
        out.append(Tried(t.course, t.s, float(rep.lap[p]), t.tried, whole))
    return out, relaid


def stale_notes(plan, ctx: RunCtx, relaid: set[int], warns: list[str], junc, placements,
                quarter: float) -> list[str]:
    """``warns`` (the run's fill warnings) without the fill's per-course notes on the courses
    the search re-laid (their pieces are no longer laid), and one note per wall of the run on
    the perpends of those courses now less than a quarter brick (``quarter`` [m]) from the
    course below (the EN lap kept, or the lap warning names them)."""
    walls = {plan.walls[rw.index].id for rw in ctx.run.walls}
    keys = tuple(f"wall {w!r} course {k}: " for w in walls for k in relaid)
    out = [m for m in warns if not (m.startswith(keys) and ("perpends less than a quarter brick apart" in m
                                                             or "bond rule not met" in m))]
    rep, _ = _measure(RunRows(plan, ctx, placements, junc), quarter)
    if rep is None:
        return out
    short: dict[str, int] = {}
    for k, s_, lap in zip(rep.course, rep.s, rep.lap):
        if int(k) in relaid and lap < quarter - TOL_LAP:
            w = wall_at(plan, ctx, float(s_))
            short[w] = short.get(w, 0) + 1
    ks = sorted(relaid)
    for w, n in sorted(short.items()):
        out.append(f"wall {w!r}: courses {ks[0]} to {ks[-1]} re-laid for the EN 1996-1-1 lap (kbts.layout_lap_search): "
                   f"{n} perpends less than a quarter brick apart (kept the minimum cut and the EN 1996-1-1 lap)")
    return out


__all__ = ["Tried", "search_laps", "stale_notes"]
