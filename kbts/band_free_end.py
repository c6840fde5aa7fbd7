"""The free end of a wall one and a half bricks thick laid for EN 1996-1-1 8.1.4 laps (issue 15 item 6).

A run of such a wall set out from a fixed point (an L corner, a T-junction's stem, or the
stem's faces of a through wall, :mod:`kbts.band_tee`) whose grid does not meet its free end's
stop end (no head joint in the range brings them together, :mod:`kbts.layout_band_joint`)
runs its grid on to the free end, and each band's last pieces are cut to the length left. The
two course types' header bands (each over the other, :mod:`kbts.layout_band_pier`) then end
with joints that need not keep the lap: 1.5-brick T 2246.8 mm with its stem at 1057.1 mm, the
free end's last header-band joints 13 mm apart in every course (the lap search, course by
course against the courses next to it as laid, finds no better: every course of a type is
laid alike and each holds the other in place). Here the last few pitches of every course at a
free end are laid again: the longest stack of courses whose courses of a type are laid alike
there at once, both bands of both course types (:func:`kbts.layout_band_pier.solve` from each
band's joint a few header pitches from the end, the pieces before it kept, to the end face):
the joints of the two types' header bands alternating at least the lap apart, the pieces within
their bounds (closers, three-quarter bats, cut headers), the fewest cut to no standard length;
then outwards from it (the bottom course, laid with none under it, and the courses the search
re-laid apart) the next such stacks against the course just re-laid, or a course at a time.
Courses "laid alike" may stand up to :data:`TOL_ALIKE` apart, the difference taken up in a
head joint (sweep p043's far free end: 14 perpends at 4 mm -> 0; the plan 26 -> 12, cuts 121 -> 155).
Kept where the run laps better (:func:`kbts.layout_lap_score._better`: fewer perpends under
the lap, no smaller least lap), at the price of cuts (sweep p014, p035, p056, p067 of
``benchmarks/bench_masonry_sweep.py``: 56, 8, 11, 26 perpends under 40 mm -> 0; cuts 176 -> 275,
32 -> 41, 0 -> 36, 54 -> 135). Tried only for perpends the search left short near a free end.
Positions along the run [m] (:mod:`kbts.run_context`).
"""
from __future__ import annotations

import numpy as np

from kbts import layout_band_pier as band_pier
from kbts.layout_lap_score import NEAR, TOL_LAP, RunRows, _better, _measure, _same
from kbts.layout_lap_search import Tried, _put, band_rows

PITCHES = (2, 3, 4, 5)  # header pitches back from the free end re-laid, tried in turn [count]
REACH = 0.6  # a perpend left short this near a free end is tried for [m]
MORE = 3  # header pitches farther back a course laid apart from the stack may be re-laid from [count]
KEEP = 0.35  # joints kept this far before the re-laid stretch the new joints keep clear of [m]
# Courses of a type whose kept joints (where the re-laid stretch begins) stand up to this far apart
# are laid as one arrangement, the difference taken up in the head joint before the first re-laid
# piece, held in the wall's head-joint range (``RunCtx.head_range``, 8 to 12 mm for 10 +- 2 mm): a
# bricklayer keeps a perpend plumb by eye to about this, well inside the joint's tolerance. The lap
# search and the lintel re-lay leave a course's joints 0.4 to 1.1 mm from the same joints of the
# course two under it (sweep p043's far free end: the odd courses' stretcher band at 3.7798 /
# 3.7805 / 3.7808 m), which held exactly alike no stack of more than 4 courses [m].
TOL_ALIKE = 0.0015


def _frame(seg, sign: int):
    """(starts, ends, kinds) of segment ``seg`` in the end's frame u = sign * s, in order of u."""
    st, en, el = np.asarray(seg[0], float), np.asarray(seg[1], float), np.asarray(seg[2])
    if sign > 0:
        return st, en, el
    return -en[::-1], -st[::-1], el[::-1]


def _back(st, en, el, sign: int):
    """The inverse of :func:`_frame`."""
    if sign > 0:
        return st, en, el
    return -en[::-1], -st[::-1], el[::-1]


def _stack(ctx, face: float, sign: int) -> dict:
    """{course: {leaf: segment index}} of the courses whose two bands both end at the free end
    ``face`` [m]."""
    out = {}
    for k in range(1, len(ctx.pieces) + 1):
        got = {}
        for i, c in enumerate(ctx.pieces[k - 1][0]):
            edge = c[1][-1] if sign > 0 else c[0][0]
            if abs(edge - face) < NEAR:
                got[c[3]] = i
        if set(got) == {0, 1}:
            out[k] = got
    return out


def _joints(ctx, k: int, sign: int, lo: float) -> list[float]:
    """Course k's joints past ``lo`` in the end's frame (every band's; none where there is no
    course k) [m]."""
    out: list[float] = []
    if not 1 <= k <= len(ctx.pieces):
        return out
    for c in ctx.pieces[k - 1][0]:
        st, en, _ = _frame(c, sign)
        out.extend(float(x) for x in (en[:-1] + st[1:]) / 2 if x > lo)
    return out


def _entries(ctx, full: dict, sign: int, xc: float) -> dict:
    """{course: {band element: where its first piece after its last joint at or before ``xc``
    starts}} (in the end's frame) of the courses of ``full`` that have such a joint in both
    bands [m]."""
    out = {}
    for k, idx in full.items():
        got = {}
        for leaf, i in idx.items():
            st, en, _ = _frame(ctx.pieces[k - 1][0][i], sign)
            n = int(np.searchsorted(en, xc + 1e-9, side="right"))
            if 1 <= n < len(st):
                got[ctx.pattern(k, leaf).elements[0]] = float(st[n])
        if len(got) == 2:
            out[k] = got
    return out


def _consistent(ent: dict, ks: list[int]) -> bool:
    """Whether the courses ``ks`` (consecutive) of ``ent`` (:func:`_entries`) of each type start
    alike (each band's starts within :data:`TOL_ALIKE` of one another)."""
    if not all(k in ent for k in ks):
        return False
    for t in (0, 1):
        kt = ks[t::2]
        for e in (ent[kt[0]] if kt else ()):
            x = [ent[k][e] for k in kt]
            if max(x) - min(x) > TOL_ALIKE + 1e-9:
                return False
    return True


def _common_start(xs: list[float], prev_ends: list[float], head_range: tuple) -> float | None:
    """Where one band's first re-laid piece starts in every course of a type: the middle of the
    courses' starts ``xs`` [m] (within :data:`TOL_ALIKE`), moved as little as needed so that every
    course's head joint before it (from its kept piece's end ``prev_ends`` [m]) stays in
    ``head_range`` [m]; None where no such place is (the end's frame)."""
    spread = max(xs) - min(xs)
    if spread > TOL_ALIKE + 1e-9:
        return None
    if spread <= 1e-4:
        return float(xs[-1])  # (alike to 0.1 mm: the top course's, whatever its joints)
    lo = max(e + head_range[0] for e in prev_ends)
    hi = min(e + head_range[1] for e in prev_ends)
    if lo > hi + 1e-9:
        return None
    return float(min(max((max(xs) + min(xs)) / 2, lo), hi))


def _longest(ent: dict, n: int) -> tuple[int, int] | None:
    """The longest run of consecutive courses (lo, hi) of ``ent`` (:func:`_entries`) whose
    courses two apart start alike (one arrangement per course type); the lowest of equals."""
    best = None
    for lo in range(1, n + 1):
        hi = lo
        while hi + 1 <= n and _consistent(ent, list(range(lo, hi + 2))):
            hi += 1
        if hi > lo and _consistent(ent, list(range(lo, hi + 1))) and (best is None or hi - lo > best[1] - best[0]):
            best = (lo, hi)
    return best


def _lay_end(ctx, full: dict, sign: int, face: float, xc: float, need: float, undo: list) -> bool:
    """Re-lay every course of ``full`` (course -> {leaf: segment index}, all the run's) from each
    band's last joint at or before ``xc`` (in the end's frame) to the free end (module
    docstring): the longest stack whose courses of a type are laid alike there at once, then
    outwards from it the next such stacks, each against the course just re-laid, or a course at
    a time; ``undo`` gets (course, segment, pieces replaced). False where no arrangement exists
    (the caller undoes)."""
    n = len(ctx.pieces)
    if len(full) != n:
        return False
    ent = _entries(ctx, full, sign, xc)
    got = _longest(ent, n)
    if got is None:
        return False
    lo, hi = got
    rows = band_rows(ctx, lo)
    if rows is None or not _stack_end(ctx, full, list(range(lo, hi + 1)), None, sign, face, xc, need, rows, undo):
        return False
    pitch = rows["H"].pmax + rows["H"].j
    for step in (1, -1):
        k, x = (hi + 1, xc) if step > 0 else (lo - 1, xc)
        while 1 <= k <= n:
            # the longest stack on from k laid alike, against course k - step
            ks = [k]
            while 1 <= ks[-1] + step <= n and _consistent(ent, sorted(ks + [ks[-1] + step])):
                ks.append(ks[-1] + step)
            if len(ks) > 1 and band_rows(ctx, min(ks)) == rows and \
                    _stack_end(ctx, full, sorted(ks), k - step, sign, face, x, need, rows, undo):
                k = ks[-1] + step
                continue
            # else course k alone, from the same place back or farther back where its joints
            # there cannot follow (never from nearer the end than the course before it in the
            # walk, whose new joints its kept ones were not laid against)
            for m in range(MORE + 1):
                if _relay_course(ctx, k, k - step, sign, face, x - m * pitch, need, rows, undo):
                    x -= m * pitch
                    break
            else:
                return False
            k += step
    return True


def _stack_end(ctx, full: dict, ks: list[int], prev: int | None, sign: int, face: float, xc: float,
               need: float, rows: dict, undo: list) -> bool:
    """The courses ``ks`` (consecutive, bottom up) re-laid at once from each band's last joint
    at or before ``xc`` to the free end (:func:`kbts.layout_band_pier.solve`), against course
    ``prev`` (just re-laid; None: none) beside them; False (nothing changed) where the courses
    of a type differ there or no arrangement exists."""
    F = sign * face
    lo = ks[0]
    stack = {k: full[k] for k in ks}
    xs: dict = {}
    ends: dict = {}
    keep: dict = {}
    near: list = [[], []]
    for k in ks:
        t = (k - lo) % 2
        for leaf, i in stack[k].items():
            e = ctx.pattern(k, leaf).elements[0]
            st, en, el = _frame(ctx.pieces[k - 1][0][i], sign)
            n = int(np.searchsorted(en, xc + 1e-9, side="right"))  # pieces ending at or before xc kept
            if n < 1 or n >= len(st):
                return False
            xs.setdefault((t, e), []).append(float(st[n]))
            ends.setdefault((t, e), []).append(float(en[n - 1]))
            keep[(k, leaf)] = n
            j = (en[:n - 1] + st[1:n]) / 2
            near[t].extend(float(x) for x in j if x > xc - KEEP)
    starts: dict = {}
    for key in xs:
        c = _common_start(xs[key], ends[key], ctx.head_range)
        if c is None:
            return False  # (the courses of a type differ: not one arrangement)
        starts[key] = c
        near[key[0]].extend((x + c) / 2 for x in ends[key])
    # (each type's new joints clear of the other type's kept ones, its header band lying over
    # both bands of the other, and of the course just re-laid beside the stack)
    forb = [near[1], near[0]]
    if prev is not None:
        t = 0 if prev == lo - 1 else (len(ks) - 1) % 2  # (the type of the stack's course next to prev)
        forb[t] = forb[t] + _joints(ctx, prev, sign, xc - KEEP)
    forb = tuple(np.asarray(sorted(set(f))) for f in forb)
    a = min(starts.values())
    got = band_pier.solve(a, F, rows["H"], rows["S"], need, forb,
                          starts=tuple((starts[(t, "H")], starts[(t, "S")]) for t in (0, 1)))
    if got is None:
        return False
    for k in ks:
        t = (k - lo) % 2
        for leaf, i in stack[k].items():
            e = ctx.pattern(k, leaf).elements[0]
            st, en, el = _frame(ctx.pieces[k - 1][0][i], sign)
            n = keep[(k, leaf)]
            y = np.asarray(got.header[t] if e == "H" else got.stretcher[t], float)
            j = rows[e].j
            nst = np.concatenate((st[:n], [starts[(t, e)]], y + j / 2))
            nen = np.concatenate((en[:n], y - j / 2, [F]))
            nel = np.concatenate((el[:n], np.zeros(len(y) + 1, dtype=np.asarray(el).dtype)))
            undo.append((k, i, _put(ctx, k, i, _back(nst, nen, nel, sign))))
    return True


def _relay_course(ctx, k: int, prev: int, sign: int, face: float, xc: float, need: float, rows: dict,
                  undo: list) -> bool:
    """Course k's bands re-laid from their last joints at or before ``xc`` (in the end's frame)
    to the free end, each joint at least ``need`` from the joints of course ``prev`` (the one
    just re-laid; the course beyond is re-laid next, against this one) by
    :func:`kbts.layout_band_pier._stretchers` (the fewest cuts); False where a band has no such
    arrangement."""
    F = sign * face
    avoid = np.asarray(sorted(set(_joints(ctx, prev, sign, xc - KEEP))))
    for i, c in enumerate(ctx.pieces[k - 1][0]):
        edge = c[1][-1] if sign > 0 else c[0][0]
        if abs(edge - face) >= NEAR:
            continue
        e = ctx.pattern(k, c[3]).elements[0]
        if e not in rows:
            return False
        st, en, el = _frame(c, sign)
        n = int(np.searchsorted(en, xc + 1e-9, side="right"))
        if n < 1 or n >= len(st):
            return False
        got = band_pier._stretchers(float(st[n]), F, avoid, rows[e], need)
        if got is None:
            return False
        y, j = np.asarray(got[0], float), rows[e].j
        nst = np.concatenate((st[:n + 1], y + j / 2))
        nen = np.concatenate((en[:n], y - j / 2, [F]))
        nel = np.concatenate((el[:n], np.zeros(len(y) + 1, dtype=np.asarray(el).dtype)))
        undo.append((k, i, _put(ctx, k, i, _back(nst, nen, nel, sign))))
    return True


def relay_free_ends(plan, ctx, placements, junc, short: list[Tried], relaid: set[int]) -> tuple[list[Tried], set[int]]:
    """After the lap search (``short``: the perpends it left short, ``relaid``: the courses it
    re-laid), the free ends of a wall one and a half bricks thick near which perpends are short
    re-laid (module docstring), in place. Returns what is still short and the courses re-laid."""
    if not short or not ctx.bands:
        return short, relaid
    need = ctx.lap_min if ctx.lap_min > 0 else max(0.4 * ctx.h, 0.040)
    rows = band_rows(ctx, 1)
    if rows is None:
        return short, relaid
    rr = RunRows(plan, ctx, placements, junc)
    rep, score = _measure(rr, need)
    orig = [list(c[0]) for c in ctx.pieces]
    changed = False
    pitch = rows["H"].pmax + rows["H"].j
    for e, sign in ((1, 1), (0, -1)):
        if ctx.run.ends[e].kind != "free" or not score[0]:
            continue
        low = rep.s[rep.lap < need - TOL_LAP]
        ends = [c[1][-1] if sign > 0 else c[0][0] for row in ctx.pieces for c in row[0]]
        if not ends:
            continue
        face = float(max(ends)) if sign > 0 else float(min(ends))
        if not np.any(np.abs(low - face) < REACH):
            continue
        full = _stack(ctx, face, sign)
        for n in PITCHES:
            undo: list = []
            if _lay_end(ctx, full, sign, face, sign * face - n * pitch, need, undo):
                rep2, score2 = _measure(rr, need)
                if _better(score2, score):
                    rep, score, changed = rep2, score2, True
                    break
            for kk, i, old in reversed(undo):
                ctx.pieces[kk - 1][0][i] = old
    if not changed:
        return short, relaid
    now = {k for k in range(1, len(ctx.pieces) + 1)
           if not all(_same(c, o) for c, o in zip(ctx.pieces[k - 1][0], orig[k - 1]))}
    old = {(t.course, round(t.s, 4)): t for t in short}
    out = []
    for p in np.flatnonzero(rep.lap < need - TOL_LAP):
        key = (int(rep.course[p]), round(float(rep.s[p]), 4))
        t = old.get(key, Tried(key[0], key[1], float(rep.lap[p]), (), True))
        out.append(Tried(t.course, t.s, float(rep.lap[p]), t.tried, t.whole))
    return out, relaid | now


__all__ = ["relay_free_ends"]
