"""Lintels placed again against the course they bear on as laid (issue 15 item 6).

A lintel is placed before the courses are filled (:func:`kbts.courses._place_lintels`), its end
joints set clear of the perpends of the course it bears on as :func:`kbts.layout_lintel_ends.laid_joints`
predicts the fill will lay them. The fill and the lap search do not always lay them so (a
header-bond stop end's make-up cut, a course re-laid by :mod:`kbts.layout_lap_search`), and an
end then stands over a joint: a lap of 13 mm where EN 1996-1-1 8.1.4 asks for max(0.4 x unit
height, 40 mm). Here, once the run is laid and searched (:func:`relay_lintels`, called by
:func:`kbts.layout_setout.lay_and_search`), each lintel with a perpend under that lap within a
brick of its ends, in the course it bears on, its own courses or the course over them, is
placed again against the course under it *as laid*: up to :data:`CANDIDATES` bearings (:func:`placements`) whose end
joints lap that course's joints by the EN lap (or no less than now), the pieces beside it in its
own courses none or no shorter than the minimum cut (no gap left open), clear of its neighbours,
junctions and the masonry's ends. For each, the courses from the one the lintel bears on up
are laid again one at a time (:func:`_lay_up`): filled (:func:`kbts.courses.fill_run`), each
stretch the search had laid put back where the course then laps no worse, up to the first course
over the lintel laid as it was (it and those over it stay; those under the bearing course are
never touched). The bearing course is laid again too: the fill sets its joints clear of the
lintel's end joints, and where the lintel moves, the joints it was laid to keep clear of move
with it; the lintel where it is is tried first, only those courses laid again (measured, the
property sweep's header-bond wall p091: 22 perpends under the lap, 21 in the courses at its
lintels, where only the courses from the lintel's up were laid again; 8 with the bearing
course, 7 with the lintel as placed tried too). Where a lintel can move only a few millimetres
(its length the opening's and two minimum bearings, to within a joint), no bearing of it may
lap, and the next :data:`kbts.layout_lintel_ends.LONGER_LINTELS` catalogue lengths (same width,
height, material) are tried too, as :func:`kbts.layout_lintel_ends.longer_if_unlapped` does
when the lintels are first placed: bearings of at most the minimum and a brick each side (the
brick's reach takes the end joint to any place in the bond's joints; a longer bearing would be
lintel where bricks do), kept as any placement is, only where the run laps better, the shorter
first (measured, p091: 7 -> 5 under the lap, the 1200 mm lintel over A0 a 1500 mm one bearing
308 and 197 mm). Then the lap search's
re-lays run for the perpends short in those courses only (:func:`_search_near`); on the
placement kept, its cut pass (:func:`kbts.layout_lap_search._fewer_cuts`) over the courses laid
again, the laps no worse: each segment put
back as it was where its course has the same segments and the laps hold, else re-laid with the
fewest cuts that lap (measured, p133, a header-bond L whose 900 mm door lintel is placed again
as a 1200 mm one: 16 -> 0 under the lap with 154 cuts for 88, 137 with the cut pass; the fill lays the
courses over a lintel end that moved each against the one under it, so the bond's shift runs up
the wall; the cut pass run on each placement before choosing chose other lintels in p125, 9 ->
6 under the lap there but two at a lintel end that lapped). In header bond, up to
:data:`MODULE` placements more are tried whose pieces beside the lintel, to the stop end next
to it, are whole headers with head joints in the mortar's range (:func:`_on_module`,
:func:`kbts.stop_ends.module_joint`; the fill lays such a pier whole), the most sides so
first; these are not held to the joints of the course it bears on as laid now, which is laid
again with them (measured, p091: 5 -> 4 under the lap, the 1500 mm lintel over A0 moved 94.5 mm
right so that course 15 from it to A1's reveal is 7 headers with 8.1 mm joints; with whole
headers on both sides, 12 mm joints left of it drift 2.7 mm a header off the 9.3 mm joints of
the course over them, and that placement laps worse). A placement is
kept only where the run laps better (:func:`kbts.layout_lap_score._better`: fewer perpends under
the lap and a smallest lap no smaller, or as many short by less) and the fill notes no gap open
and no bond rule unmet that were not there. Lintels one at a time, the lowest first. The CPU is
spent only on runs with a lintel end short, and the work of the courses kept is not redone.
Positions along the run [m] (:mod:`kbts.run_context`).
"""
from __future__ import annotations

import re
from dataclasses import replace

import numpy as np

from kbts import stop_ends
from kbts.courses import (_bears_on, _en_lap, _lintel_pmin, _within_masonry, block, course_joints, fill_run,
                          lay_bats, lay_segments)
from kbts.laps import course_laps
from kbts.layout_lap_score import RunRows, _better
from kbts.layout_lap_search import _fewer_cuts, _greedy
from kbts.layout_lap_score import _measure as score_of
from kbts.layout_lintel_ends import LONGER_LINTELS, _fits
from kbts.openings import LintelPlacement, _dist, _dist_side, lintel_slots
from kbts.run_context import EPS, RunCtx, course_extent, opening_spans

TOL_LAP = 1e-6  # [m]
STEP = 5e-4  # bearings tried 0.5 mm apart [m]
MOVED = 2.5e-4  # a lintel placed again this close to where it was is where it was [m]
TRIES = 200  # best-scored bearings checked in turn against the junctions and openings [count]
CANDIDATES = 4  # placements of a lintel laid and measured [count]
MODULE = 2  # header bond: placements more whose pieces beside them are whole headers [count]
MOD_APART = 5e-3  # such placements at least this far from the others [m]
BAD_NOTES = ("left open", "bond rule not met")  # fill notes a kept re-lay may not add to


def _first(lp: LintelPlacement) -> int:
    """The first course laid again for ``lp``: the course it bears on (course 1 stays)."""
    return max(2, lp.course - 1)


def short_at(ctx: RunCtx, rep, lp: LintelPlacement) -> bool:
    """Whether a perpend of ``rep`` under the EN lap is within a brick of an end of ``lp``, in
    the course it bears on, its courses or the course over them."""
    if rep is None:
        return False
    sel = ((rep.lap < _en_lap(ctx) - TOL_LAP) & (rep.course >= _first(lp)) & (rep.course <= lp.course + lp.courses)
           & (np.minimum(np.abs(rep.s - lp.s0), np.abs(rep.s - lp.s1)) < ctx.l + ctx.j))
    return bool(np.any(sel))


def _blocked(ctx: RunCtx, spans, lts: list[LintelPlacement]) -> list[list]:
    """Per course, the openings and lintels cut out of it ((s0, s1, fixed) [m]), as
    :func:`kbts.courses.plan_courses` cuts them."""
    out: list[list] = [[] for _ in range(ctx.n_courses + 2)]
    for op in spans:
        block(ctx, out, op)
    for lp in lts:
        block(ctx, out, lp)
    return out


def _stops(ctx: RunCtx, k: int, blocked: list) -> np.ndarray:
    """Where the pieces beside a lintel in course k end: the joint centres half a joint out
    of the course's ends and of what is cut out of it (openings, other lintels) [m]."""
    ends = [(a, b) for a, b, _, _ in course_extent(ctx, k)] + [(b1, b0) for b0, b1, _ in blocked[k]]
    return np.sort(np.array([x for a, b in ends for x in (a - ctx.j / 2, b + ctx.j / 2)], float))


def placements(plan, ctx: RunCtx, lp: LintelPlacement, others: list[LintelPlacement], blocked: list,
               n: int, most: float = np.inf) -> list[LintelPlacement]:
    """Up to ``n`` other placements of ``lp`` over its opening, best first, a quarter brick or more
    apart: bearings (at least the lintel's minimum each side) whose end joints lap the joints of
    the course it bears on as laid (``ctx.pieces``) by the EN lap, or as much as they do now where
    that is less, scored by that lap up to a quarter brick, then by the lap of the grid joints of
    the course over it, then by the nearness to where it is; the pieces beside it in its own
    courses none or no shorter than the minimum cut; clear of ``others`` (a joint, a piece and a
    joint in the same courses, the EN lap where one bears on the course the other lies in),
    within the masonry it bears on and clear of junctions and of other openings (``blocked``:
    per course, without ``lp``); ``most``: the longest bearing either side [m]. In header bond,
    then up to :data:`MODULE` more whose pieces beside it are whole headers (:func:`_on_module`),
    the most sides and courses so first, held to all of that but the lap of the course it bears
    on as laid now (it is laid again with them)."""
    op, lt, kl, nc, j = lp.opening, lp.type, lp.course, lp.courses, ctx.j
    if kl < 2:
        return []
    spare = lt.length - (op.s1 - op.s0)
    pmin = _lintel_pmin(ctx, kl)
    lo, hi = -np.inf, np.inf
    for o in others:
        if o.course <= kl + nc - 1 and kl <= o.course + o.courses - 1:
            gap = 2 * j + pmin
        elif _bears_on(o.course, o.courses, kl, nc):
            gap = j + _en_lap(ctx)
        else:
            continue
        if o.s0 < op.s0:
            lo = max(lo, o.s1 + gap)
        else:
            hi = min(hi, o.s0 - gap)
    lo, hi = _within_masonry(ctx, op, kl, nc, lo, hi)
    b_lo, b_hi = max(lt.min_bearing, op.s1 + spare - hi, spare - most), min(spare - lt.min_bearing, op.s0 - lo, most)
    if b_lo > b_hi + 1e-9:
        return []
    cand = np.arange(b_lo, b_hi + 1e-9, STEP)
    yl = op.s0 - cand - j / 2
    yr = op.s1 + spare - cand + j / 2
    q = ctx.l / 4
    under = course_joints(ctx, kl - 1)[0]
    near = under[(under > op.s0 - lt.length) & (under < op.s1 + lt.length)]
    near = near[(near < op.s0) | (near > op.s1)]
    lap = np.minimum(_dist(yl, near), _dist(yr, near)) if len(near) else np.full(len(cand), q)
    now = op.s0 - lp.s0
    fit = np.abs(cand - now) > MOVED  # (the pieces beside it, below)
    ok = lap >= min(_en_lap(ctx), lp_lap(ctx, lp, near)) - TOL_LAP
    mod = np.zeros(len(cand), int)  # (the lintel's sides and courses whose pieces beside it are on the module)
    header = stop_ends.applies(ctx.bond, ctx.bands, ctx.pattern(kl))
    for k in range(kl, min(ctx.n_courses, kl + nc - 1) + 1):
        stops = _stops(ctx, k, blocked)
        for y, outward in ((yl, -1.0), (yr, 1.0)):
            d = _dist_side(y, stops, outward)
            fit &= (d < 1e-4) | (d - j >= pmin - 1e-9)
            if header:
                mod += _on_module(ctx, d - j, pmin)
    over = np.empty(0)
    if kl + nc <= ctx.n_courses:
        over = ctx.joints(kl + nc, op.s0 - lt.length, op.s1 + lt.length)
    above = np.minimum(_dist(yl, over), _dist(yr, over)) if len(over) else np.full(len(cand), q)
    ok &= fit
    key = np.where(ok, np.minimum(lap, q) + 1e-2 * np.minimum(above, q) - 1e-4 * np.abs(cand - now), -np.inf)
    out: list[LintelPlacement] = []

    def take(idx: np.ndarray, limit: int, apart: float) -> None:
        """Up to ``limit`` of the bearings ``idx`` (best first, the first :data:`TRIES`) that fit,
        each at least ``apart`` [m] from those taken, added to ``out``."""
        found = 0
        for i in idx[:TRIES]:
            if found >= limit:
                break
            if any(abs(op.s0 - float(cand[i]) - o.s0) < apart - 1e-9 for o in out):
                continue
            got = _placed(lp, op, cand[i], spare, lap[i], q)
            if _fits(ctx, got, blocked, plan):
                out.append(got)
                found += 1

    order = np.argsort(-key, kind="stable")
    take(order[np.isfinite(key[order])], n, q)
    # then up to MODULE more whose pieces beside them are whole headers on the module, most sides first
    # (the course it bears on is laid again with it: these are not held to its joints as laid now)
    k2 = np.where(fit, np.minimum(lap, q) - 1e-4 * np.abs(cand - now), -np.inf)
    by_mod = np.lexsort((-k2, -mod))
    take(by_mod[(mod[by_mod] > 0) & np.isfinite(k2[by_mod])], MODULE, MOD_APART)
    return out


def _placed(lp: LintelPlacement, op, b: float, spare: float, lap: float, q: float) -> LintelPlacement:
    """``lp`` bearing ``b`` [m] on its opening's start side (``spare`` [m]: its length over the opening's)."""
    b = float(b)
    return replace(lp, s0=op.s0 - b, s1=op.s1 + spare - b, bearing=float(min(b, spare - b)),
                   clearance=float(min(lap, q)))


def _on_module(ctx: RunCtx, length: np.ndarray, pmin: float) -> np.ndarray:
    """Whether each pier ``length`` [m] (the pieces beside a lintel end, joint to joint) is a
    whole number of headers with head joints within ``ctx.head_range``
    (:func:`kbts.stop_ends.module_joint`)."""
    return np.array([np.isfinite(x) and x > 0 and
                     stop_ends.module_joint(float(x), ctx.w, ctx.j, ctx.head_range, pmin) is not None
                     for x in length], bool)


def lp_lap(ctx: RunCtx, lp: LintelPlacement, near: np.ndarray) -> float:
    """The lap [m] of ``lp``'s end joints over the joints ``near`` (inf where there are none)."""
    if not len(near):
        return np.inf
    y = np.array([lp.s0 - ctx.j / 2, lp.s1 + ctx.j / 2])
    return float(np.min(_dist(y, near)))


def _bad(notes: list[str]) -> int:
    return sum(any(b in m for b in BAD_NOTES) for m in notes)


def _longer(catalog, ctx: RunCtx, lt) -> list:
    """The next :data:`kbts.layout_lintel_ends.LONGER_LINTELS` catalogue lintels longer than
    ``lt`` of its width, height, material and course slots (none without ``catalog``)."""
    if catalog is None:
        return []
    nc = lintel_slots(lt.height, ctx.h, ctx.bed)
    return sorted((c for c in catalog.lintels.values()
                   if c.id != lt.id and abs(c.width - lt.width) <= 1e-6 and abs(c.height - lt.height) <= 1e-6
                   and c.material == lt.material and c.length > lt.length + 1e-6
                   and lintel_slots(c.height, ctx.h, ctx.bed) == nc),
                  key=lambda c: (round(c.length, 6), c.id))[:LONGER_LINTELS]


def relay_lintels(plan, ctx: RunCtx, lts: list[LintelPlacement], warns: list[str], relaid: set[int],
                  options, junc, catalog=None):
    """Place the lintels of the laid run ``ctx`` again where a perpend near their ends misses
    the EN 1996-1-1 lap, and lay the courses over them again, where that laps better (module
    docstring); ``ctx`` changes in place. ``relaid``: the courses the lap search re-laid;
    ``catalog``: where the longer lintels tried come from (None: none tried).
    Returns (lintel placements, warnings, courses the search re-laid that stand)."""
    if not lts or ctx.movement or not ctx.pieces or not ctx.pattern(1).staggered:
        return lts, warns, relaid
    need = _en_lap(ctx)
    rr = RunRows(plan, ctx, lts, junc)
    rep, score = score_of(rr, need)
    if rep is None or score[0] == 0:
        return lts, warns, relaid
    spans = opening_spans(plan, ctx)
    walls = {plan.walls[rw.index].id for rw in ctx.run.walls}
    done: set[str] = set()
    while True:
        todo = sorted((lp for lp in lts if lp.id not in done and short_at(ctx, rep, lp)),
                      key=lambda lp: (lp.course, lp.s0))
        if not todo:
            return lts, warns, relaid
        lp = todo[0]
        done.add(lp.id)
        i = lts.index(lp)
        others = lts[:i] + lts[i + 1:]
        best = None
        old = (ctx.courses, ctx.fixed, list(ctx.pieces))
        # (first where it is: only the courses from its bearing course up laid again)
        blk = _blocked(ctx, spans, others)
        cands = [lp] + placements(plan, ctx, lp, others, blk, CANDIDATES)
        for lt in _longer(catalog, ctx, lp.type):
            spare = lt.length - (lp.opening.s1 - lp.opening.s0)
            wide = replace(lp, type=lt, s0=lp.opening.s0 - spare / 2, s1=lp.opening.s1 + spare / 2)
            cands += placements(plan, ctx, wide, others, blk, CANDIDATES, lt.min_bearing + ctx.l + ctx.j)
        for got in cands:
            new = lts[:i] + [got] + lts[i + 1:]
            lay_segments(ctx, _blocked(ctx, spans, new))
            rr.set_lintels(new)
            notes: list[str] = []
            laid, kept = _lay_up(plan, ctx, rr, got, old[2], options, notes, need)
            ctx.pieces = [(list(c[0]), c[1]) for c in ctx.pieces]  # (the search below re-lays in place)
            rep2, score2, searched, failed = _search_near(rr, need, laid)
            keys = _keys(walls, laid)
            if _better(score2, score if best is None else best[2]) and \
                    _bad(notes) <= _bad([m for m in warns if m.startswith(keys)]):
                best = (new, notes, score2, rep2, laid, kept, (ctx.courses, ctx.fixed, list(ctx.pieces)),
                        searched, failed)
            ctx.courses, ctx.fixed, ctx.pieces = old[0], old[1], list(old[2])
            rr.set_lintels(lts)
        if best is not None:
            lts, notes, score, rep, laid, kept, state, searched, failed = best
            ctx.courses, ctx.fixed, ctx.pieces = state
            rr.set_lintels(lts)
            # the placement chosen by its laps, then fewer cuts in the courses laid again
            rep, score = _fewer_cuts(rr, need, rep, score, _as_was(old[2], ctx.pieces), laid | searched)
            keys = _keys(walls, laid)
            # the notes on the segments kept stay (the gaps' notes are the fill's again)
            warns = [m for m in warns if not m.startswith(keys) or _near(m, kept[_course_of(m)])] + notes
            relaid = (relaid - {k for k in laid if not kept[k]}) | searched
            # (what the search tried for perpends of the courses laid again no longer stands)
            moved = laid | searched
            short = {(int(k), round(float(s_), 4)) for k, s_, lap in zip(rep.course, rep.s, rep.lap)
                     if lap < need - TOL_LAP}
            ctx.lap_search = [t for t in ctx.lap_search if t.course not in moved and t.course - 1 not in moved] + \
                [t for key, t in failed.items() if t is not None and key in short]


def _as_was(old: list, now: list) -> list[list]:
    """Per course, its segments as laid before (``old``: ``ctx.pieces`` then) where the course
    has the same segments now (``now``), else as now (a lintel moved cuts it elsewhere)."""
    out = []
    for (o, _), (c, _) in zip(old, now):
        same = len(o) == len(c) and all(abs(float(a[0][0]) - float(b[0][0])) < EPS and
                                        abs(float(a[1][-1]) - float(b[1][-1])) < EPS and a[3] == b[3]
                                        for a, b in zip(o, c))
        out.append(list(o) if same else list(c))
    return out


def _search_near(rr: RunRows, need: float, laid: set[int]):
    """The lap search's re-lays (:func:`kbts.layout_lap_search._greedy`) for the perpends under
    the lap in the courses ``laid`` again and the course over them, the others left as they are
    (the search has tried them). Returns (report, score, courses re-laid, what was tried per
    perpend still short: (course, s) -> :class:`kbts.layout_lap_search.Tried`, None where not
    tried here)."""
    rep, score = score_of(rr, need)
    searched: set[int] = set()
    if rep is None or not score[0]:
        return rep, score, searched, {}
    near = laid | {max(laid) + 1}
    failed = {(int(k), round(float(s_), 4)): None for k, s_, lap in zip(rep.course, rep.s, rep.lap)
              if lap < need - TOL_LAP and int(k) not in near}
    rep, score = _greedy(rr, need, rep, score, failed, searched)
    return rep, score, searched, failed


def _keys(walls, courses) -> tuple[str, ...]:
    """The prefixes of the fill's notes on ``courses`` of the run's walls."""
    return tuple(f"wall {w!r} course {k}: " for w in sorted(walls) for k in sorted(courses))


def _lay_up(plan, ctx: RunCtx, rr: RunRows, lp: LintelPlacement, old: list, options, notes: list[str],
            need: float) -> tuple[set[int], dict[int, list]]:
    """Lay the courses from the one ``lp`` bears on up again, one at a time: each filled
    (:func:`kbts.courses.fill_run`), then each stretch of it between joints the fill and the
    course as it was laid (``old``: ``ctx.pieces`` before) have in common put back as it was
    laid (the lap search's work there stands) where the course then laps the one under it, as
    now laid, no worse (:func:`_no_worse`). Up to the first course over the lintel laid as it
    was: it and those over it stay. ``notes``: the fill's notes on the stretches laid new, and on
    gaps. Returns the courses laid again and, per course, the stretches kept ((a, b) [m])."""
    laid: set[int] = set()
    kept: dict[int, list] = {}
    top = lp.course + lp.courses
    for k in range(_first(lp), ctx.n_courses + 1):
        mine: list[str] = []
        fill_run(ctx, options, mine, plan, start=k, stop=k)
        lay_bats(ctx, {k})
        mixed, pat = list(ctx.pieces[k - 1][0]), ctx.pieces[k - 1][1]
        below = rr.rows(k - 1)

        def fig():
            ctx.pieces[k - 1] = (list(mixed), pat)
            lap = course_laps(rr.rows(k), below, ctx.j)[1]
            low = lap < need - TOL_LAP
            return int(low.sum()), float(np.sum(need - lap[low])), float(lap.min()) if len(lap) else np.inf
        cur = fig()
        spans: list = []
        same = len(mixed) == len(old[k - 1][0])
        for i, seg in enumerate(list(mixed)):
            prev = next((o for o in old[k - 1][0] if o[3] == seg[3] and abs(o[0][0] - seg[0][0]) < EPS
                         and abs(o[1][-1] - seg[1][-1]) < EPS), None)
            if prev is None:
                same = False
                continue
            use = [False] * len(_chunks(prev, seg))
            for c, (o0, o1, n0, n1) in enumerate(_chunks(prev, seg)):
                if o1 - o0 == n1 - n0 and np.allclose(prev[0][o0:o1], seg[0][n0:n1], atol=1e-9) and \
                        np.allclose(prev[1][o0:o1], seg[1][n0:n1], atol=1e-9):
                    use[c] = True  # (the same pieces: their notes stand)
                    spans.append((float(prev[0][o0]), float(prev[1][o1 - 1])))
                    continue
                use[c] = True
                mixed[i] = _compose(prev, seg, use)
                got = fig()
                if _no_worse(got, cur, need):
                    cur = got
                    spans.append((float(prev[0][o0]), float(prev[1][o1 - 1])))
                else:
                    use[c] = False
                    mixed[i] = _compose(prev, seg, use)
            same &= all(use)
            if all(use):
                mixed[i] = prev
        ctx.pieces[k - 1] = (mixed, pat)
        laid.add(k)
        kept[k] = spans
        notes.extend(m for m in mine if not _near(m, spans))
        if k >= top and same:
            ctx.pieces[k - 1:] = old[k - 1:]
            laid.discard(k)
            del kept[k]
            return laid, kept
    return laid, kept


def _chunks(o: tuple, n: tuple) -> list[tuple[int, int, int, int]]:
    """The stretches of a segment laid two ways (``o``, ``n``: (starts, ends, elements, leaf),
    same ends) between the joints both have (the same two faces): per stretch, the pieces of
    each ((o0, o1), (n0, n1) index ranges)."""
    at = {(round(float(e), 7), round(float(s_), 7)): i for i, (e, s_) in enumerate(zip(n[1][:-1], n[0][1:]))}
    cut = [(-1, -1)]
    for i, (e, s_) in enumerate(zip(o[1][:-1], o[0][1:])):
        j = at.get((round(float(e), 7), round(float(s_), 7)))
        if j is not None and j > cut[-1][1]:
            cut.append((i, j))
    cut.append((len(o[0]) - 1, len(n[0]) - 1))
    return [(a[0] + 1, b[0] + 1, a[1] + 1, b[1] + 1) for a, b in zip(cut[:-1], cut[1:])]


def _compose(o: tuple, n: tuple, use: list[bool]) -> tuple:
    """The segment laid as ``n`` with the stretches ``use`` marks (:func:`_chunks`) as ``o``."""
    st, en, el = [], [], []
    for u, (o0, o1, n0, n1) in zip(use, _chunks(o, n)):
        src, a, b = (o, o0, o1) if u else (n, n0, n1)
        st.append(np.asarray(src[0])[a:b])
        en.append(np.asarray(src[1])[a:b])
        el.append(np.asarray(src[2])[a:b])
    return np.concatenate(st), np.concatenate(en), np.concatenate(el), n[3]


def _no_worse(new: tuple, old: tuple, need: float) -> bool:
    """Whether course figures ``new`` (perpends under ``need``, their sum short of it, the
    smallest lap [m]) are no worse than ``old``."""
    return new[0] <= old[0] and new[1] <= old[1] + TOL_LAP and new[2] >= min(old[2], need) - TOL_LAP


def _course_of(note: str) -> int | None:
    """The course a fill note names (\"wall 'W' course 7: ...\")."""
    m = re.match(r"wall .+? course (\d+): ", note)
    return int(m.group(1)) if m else None


def _near(note: str, spans: list) -> bool:
    """Whether a fill note's place (\"near X m along the run\") is within one of ``spans``."""
    m = re.search(r"near (-?\d+\.\d+) m along the run", note)
    return m is not None and any(a - 1e-3 <= float(m.group(1)) <= b + 1e-3 for a, b in spans)
