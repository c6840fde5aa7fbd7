"""A course's segment re-laid whole for the lap (the lap search's step, :mod:`kbts.layout_lap_search`).

:func:`_relay_segment` re-lays one segment of a laid course (between fixed faces: run ends,
reveals, lintel ends, junction gaps) against the perpends of the courses under and over it by
:func:`kbts.fill.relay` (or, for a Flemish course of headers and stretchers, keeping their order by
:func:`kbts.fill.relay_sequence`), optionally lined up with the fixed perpends of courses further
away, with a pair of bats at a header-bond stop end where that laps better
(:func:`_bat_options`, :func:`_relay_with_bats`). Positions along the run [m]
(:mod:`kbts.run_context`).
"""
from __future__ import annotations

import numpy as np

from kbts import bond as bondmod
from kbts import stop_ends
from kbts.courses import stop_end_flags
from kbts.fill import RELAY_SPARE, relay, relay_sequence
from kbts.layout_lintel_ends import course_rules
from kbts.layout_lap_score import NEAR, RunRows, _course_perpends, _fixed_perpends
from kbts.run_context import EPS, RunCtx

SLACK = 3e-3  # an inner piece this much over 2 x lap - j (kbts.layout_header.SLACK) [m]
BAT_STEP = 2e-3  # lengths of a pair of bats tried at a stop end, this far apart [m]
FACES = "faces"  # a course of which only the faces count (it is re-laid after) [marker]


def _relay_segment(rr: RunRows, k: int, i: int, lap: float,
                   free: tuple = (None, None), inner_lappable: bool = False, align: int | None = None,
                   step: int = 1, force_at: tuple = ()):
    """Course k's segment i re-laid whole against the perpends of courses k - 1 and k + 1,
    not those inside ``free`` (per course below and above: a span re-laid after it, or None;
    :data:`FACES`: only its fixed perpends, the rest re-laid after it) [m]; ``align``: the
    first of the courses align, align + step, ... whose fixed perpends inside the segment are
    lined up with (an even number of courses away: a joint of course k at each) or kept clear
    of (an odd number); ``inner_lappable``: inner pieces long enough for the next course to lap
    both their joints (2 x lap - j and a slack, :func:`kbts.layout_header._piece_mins`).
    ``force_at``: joints laid at these places too, where they are inside the segment with room
    for its end pieces and clear of the courses next to it by the lap (a pier's arrangement
    carried into the courses under and over it, :mod:`kbts.layout_lap_column`) [m].
    Returns ((st, en, el), the tried record) or (None, the record); the record None where the
    segment cannot be re-laid (two elements other than Flemish headers and stretchers, or lined up
    with other courses; nothing to line up with)."""
    ctx = rr.ctx
    st, en, el, leaf = ctx.pieces[k - 1][0][i]
    pat, j, bounds, _, std = course_rules(ctx, k, leaf)
    # a course of two elements (Flemish bond: headers and stretchers alternating) is re-laid
    # keeping its pieces' order (kbts.fill.relay_sequence), not split afresh by length
    two = not pat.single and set(pat.elements) == {"H", "S"} and len(st) >= 2 and align is None and not len(force_at)
    if (not pat.single and not two) or len(st) < 1 or not pat.staggered:
        return None, None
    a, b = float(st[0]), float(en[-1])
    pend, pmax = bounds[0]
    pin = min(pmax, max(pend, 2 * lap - j + SLACK)) if inner_lappable else pend
    uk = rr.rows(k)
    mine = (uk[:, 2] >= a - EPS) & (uk[:, 3] <= b + EPS)
    if not np.any(mine):
        return None, None
    o0, o1 = float(uk[mine, 4].min()), float(uk[mine, 5].max())
    jg = 3 * ctx.j
    near = []
    for kk, span in zip((k - 1, k + 1), free):
        if span is FACES:
            p = _fixed_perpends(ctx, rr.rows(kk), kk, o0, o1, jg)
        else:
            p = _course_perpends(rr.rows(kk), kk, o0, o1, jg)
        if span is not None and span is not FACES:
            p = p[(p <= span[0] + NEAR) | (p >= span[1] - NEAR)]
        near.append(p)
    f = np.concatenate(near)
    f = np.unique(np.round(f[(f > a + NEAR) & (f < b - NEAR)], 9))
    if two:
        el = np.asarray(el)
        lo = np.array([bounds[int(e)][0] for e in el])
        hi = np.array([bounds[int(e)][1] for e in el])
        stds = [_element_std(ctx, pat.elements[int(e)], j) for e in el]
        rec = (k, a, b, len(st), len(st), float(lo.min()), float(hi.max()))
        got = relay_sequence(a, b, lo, hi, stds, j, f, lap, (np.asarray(en[:-1]) + np.asarray(st[1:])) / 2)
        return (None, rec) if got is None else ((got[0], got[1], el.copy()), rec)
    n0 = max(1, int(np.ceil((b - a + j) / (pmax + j) - 1e-9)))
    rec = (k, a, b, n0, n0 + RELAY_SPARE, pin, pmax)
    force = []
    if align is not None:
        # the fixed perpends inside the segment of the courses align, align + step, ... (the
        # nearer course's first, none over a pier of a course between: the pier takes them,
        # kbts.layout_pier_search): an even number of courses away, a joint of course k at each
        # (alternate courses lined up); an odd number, none near it (the course between lines up)
        clear: list[float] = []
        seen: list[float] = []
        shadow: list[tuple[float, float]] = []  # piers on the way: they take what is over them
        widest = 2 * bondmod.fraction_length(0.75, ctx.l, ctx.j_nominal) + pmax + 2 * j
        for ka in range(k + step, len(ctx.pieces) + 1 if step > 0 else 0, step):
            if (ka - align) * step >= 0:
                fc = _fixed_perpends(ctx, rr.rows(ka), ka, o0, o1, jg)
                for x in fc[(fc > a + NEAR) & (fc < b - NEAR)]:
                    if any(lo + NEAR < x < hi - NEAR for lo, hi in shadow) or any(abs(x - y) < lap for y in seen):
                        continue
                    seen.append(float(x))
                    (clear if (ka - k) % 2 else force).append(float(x))
            shadow += [(float(c[0][0]), float(c[1][-1])) for c in ctx.pieces[ka - 1][0]
                       if c[1][-1] - c[0][0] <= widest and (c[0][0] > a + NEAR or c[1][-1] < b - NEAR)]
        if clear:
            f = np.unique(np.concatenate((f, np.round(clear, 9))))
        # (not where the courses next to it have a perpend: a face of the course over it at the same reveal)
        force = sorted(x for x in force if a + pend + j - EPS < x < b - pend - j + EPS
                       and not (len(f) and np.min(np.abs(f - x)) < lap - 1e-9))
        if not force and not clear:
            return None, None
        rec = rec + (("at", tuple(force), "clear of", tuple(clear)),)
    if len(force_at):
        force = sorted(set(force) | {float(x) for x in force_at if a + pend + j / 2 - EPS < x < b - pend - j / 2 + EPS
                                     and not (len(f) and np.min(np.abs(f - x)) < lap - 1e-9)})
        rec = rec + (("at", tuple(force)),)
    got = None
    for ba, bb in _bat_options(ctx, k, i, pat, a, b, j, f, lap):
        got = _relay_with_bats(a, b, ba, bb, pin, pend, pmax, j, f, lap, std, force)
        if got is not None:
            break
    if got is None:
        return None, rec
    return (got[0], got[1], np.zeros(len(got[0]), dtype=np.int64)), rec


def _element_std(ctx: RunCtx, e: str, j: float) -> np.ndarray:
    """The standard lengths of element ``e``'s pieces [m]: a stretcher's whole, half and
    three-quarter bats; a header's whole and queen closer (as :func:`kbts.layout_lintel_ends.course_rules`)."""
    if e == "S":
        return np.array([ctx.l, bondmod.fraction_length(0.5, ctx.l, ctx.j), bondmod.fraction_length(0.75, ctx.l, ctx.j)])
    return np.array([ctx.w, (ctx.w - j) / 2])


def _bat_options(ctx: RunCtx, k: int, i: int, pat, a: float, b: float, j: float, forb: np.ndarray, lap: float):
    """Per end of course k's segment [a, b], the lengths of a pair of bats laid there [m]
    (0: none), in the order tried: none first, then a few whose joint clears ``forb`` by
    ``lap`` (the shortest, the middle and the longest such, up to a three-quarter bat). Only at
    the stop ends of a header-bond course (:func:`kbts.stop_ends.bat_ends`: a pair of bats
    side by side is a unit of the stop end, longer than a header)."""
    none = [(0.0, 0.0)]
    if ctx.bands or not stop_ends.applies(ctx.bond, ctx.bands, pat):
        return none
    seg = next((sg for sg in ctx.courses[k - 1] if abs(sg[0] - a) < 1e-6 and abs(sg[1] - b) < 1e-6), None)
    if seg is None or seg[1] - seg[0] < ctx.l - EPS:
        return none
    stops = stop_end_flags(ctx, k, *seg[:4])
    bat = bondmod.fraction_length(0.75, ctx.l, ctx.j_nominal)
    lens = np.arange(ctx.w + BAT_STEP, bat + 1e-9, BAT_STEP)
    per_end = []
    for e, at in enumerate((a, b)):
        opts = [0.0]
        if stops[e] and len(lens):
            y = at + lens + j / 2 if e == 0 else at - lens - j / 2
            ok = lens[np.all(np.abs(y[:, None] - forb[None, :]) >= lap - 1e-9, axis=1)] if len(forb) else lens
            if len(ok):
                opts += sorted({float(ok[0]), float(ok[len(ok) // 2]), float(ok[-1])})
        per_end.append(opts)
    return [(x, y) for x in per_end[0] for y in per_end[1]]


def _relay_with_bats(a: float, b: float, ba: float, bb: float, pin: float, pend: float, pmax: float, j: float,
                     forb: np.ndarray, lap: float, std: np.ndarray, force=()):
    """:func:`kbts.fill.relay` of [a, b] with a pair of bats ``ba`` long at its start and ``bb``
    at its end (0: none) and a joint at each ``force`` position [m]: the rest re-laid between
    them. (starts, ends) or None."""
    a2 = a + ba + j if ba else a
    b2 = b - bb - j if bb else b
    cuts = [a2] + [x for y in force for x in (y - j / 2, y + j / 2)] + [b2]
    parts_st, parts_en = [], []
    n = len(cuts) // 2
    for m in range(n):
        x0, x1 = cuts[2 * m], cuts[2 * m + 1]
        # a piece next to a pair of bats or a forced joint is an inner piece of the course
        e0 = pend if (m == 0 and not ba) else pin
        e1 = pend if (m == n - 1 and not bb) else pin
        if x1 - x0 < min(e0, e1) - EPS:
            return None
        got = relay(x0, x1, pin, (e0, e1), pmax, j, forb, lap, std, flat=True)
        if got is None:
            return None
        parts_st.append(got[0])
        parts_en.append(got[1])
    st, en = np.concatenate(parts_st), np.concatenate(parts_en)
    if ba:
        st, en = np.concatenate(([a], st)), np.concatenate(([a + ba], en))
    if bb:
        st, en = np.concatenate((st, [b - bb])), np.concatenate((en, [b]))
    return st, en


__all__ = ["BAT_STEP", "FACES", "SLACK"]
