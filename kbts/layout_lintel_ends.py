"""Lintel ends against the courses as the fill lays them (issue 15 item 6, EN 1996-1-1 8.1.4).

A lintel's end joints must lap the perpends of the course it bears on and of the courses above
by max(0.4 x unit height, 40 mm). The bond grid alone does not say where those perpends are:
at a reveal the grid's joint would leave a sliver, so the fill moves it (:func:`kbts.fill.repair`)
to a place that laps the course below; a lintel end set clear of the grid joint can fall right
over the moved one (a 9.37 m English-bond wall: 13.7 mm in course 29). :func:`laid_joints`
predicts a course's joints near a lintel as :func:`kbts.courses.fill_run` will lay them, and
:func:`longer_if_unlapped` takes the next catalogue length where no bearing of the shortest
lintel laps (its length a fraction of the bond's module off, the pieces beside it in its own
course fix one end and the other falls over a joint), as a bricklayer would.
All positions are along the run [m] (:mod:`kbts.run_context`).
"""
from __future__ import annotations

import numpy as np

from kbts import bond as bondmod
from kbts import stop_ends
from kbts.errors import LayoutError
from kbts.fill import fill_segment, repair
from kbts.openings import LintelPlacement, lintel_slots
from kbts.run_context import EPS, RunCtx, check_clear, course_extent, subtract

LONGER_LINTELS = 2  # catalogue lengths tried beyond the shortest where its ends cannot lap


def course_rules(ctx: RunCtx, k: int, leaf: int | None = None):
    """Course ``k``'s pattern (of band ``leaf`` in a wall one and a half bricks thick), head
    joint [m], piece bounds per element [m], repaired element and standard lengths of that
    element (whole, half and three-quarter bats, or closers) [m]."""
    pat = ctx.pattern(k, leaf)
    j = pat.joint  # the course's head joint (English header courses: kbts.bond.english_header_joint)
    bounds = {i: (max(bondmod.min_piece(e, ctx.l, ctx.w, j, ctx.min_cut), ctx.min_cut_length),
                  bondmod.max_piece(e, ctx.l, ctx.w))
              for i, e in enumerate(pat.elements)}
    repair_el = 0 if pat.single else pat.elements.index("S")
    if pat.elements[repair_el] == "S":
        std = np.array([ctx.l, bondmod.fraction_length(0.5, ctx.l, ctx.j), bondmod.fraction_length(0.75, ctx.l, ctx.j)])
    else:
        std = np.array([ctx.w, (ctx.w - j) / 2])
    return pat, j, bounds, repair_el, std


def laid_joints(ctx: RunCtx, k: int, blocked: list | None, x0: float, x1: float, q: float,
                depth: int = 1, above: np.ndarray = np.empty(0)) -> np.ndarray:
    """Head-joint centres [m] that course ``k`` will have between ``x0`` and ``x1``: its
    segments (``blocked[k]``: the openings, cut out) filled from the grid and repaired as the
    fill does, against the joints of the course below (kept ``q``, then the EN lap, then none):
    those ``depth`` courses further down are predicted the same way, the rest are the grid's;
    ``above``: fixed perpends of the course above (lintel ends) the joints keep clear of too."""

    pat, j, bounds, repair_el, std = course_rules(ctx, k)
    below = np.empty(0)
    if k > 1 and pat.staggered:
        m = ctx.pattern(k - 1).period + pat.period
        below = (laid_joints(ctx, k - 1, blocked, x0 - m, x1 + m, q, depth - 1) if depth > 0
                 else ctx.joints(k - 1, x0 - m, x1 + m))
        below = np.unique(np.round(np.concatenate((below, above)), 9))
    out = [np.empty(0)]
    for a, b, fa, fb in course_extent(ctx, k):
        for sa, sb, fsa, fsb in subtract(a, b, fa, fb, blocked[k] if blocked is not None else []):
            if sb < x0 or sa > x1 or sb - sa < bounds[repair_el][0] - EPS:
                continue
            if stop_ends.applies(ctx.bond, ctx.bands, pat):
                st, en, el = stop_ends.fill_with_stop_ends(sa, sb, *ctx.reveal_ends(k, sa, sb, fsa, fsb), pat, ctx.g0,
                                                           j, ctx.w, below, zones=ctx.grid_zones(k),
                                                           stops=(not fsa, not fsb), head_range=ctx.head_range,
                                                           pmin=max(ctx.min_cut_length, bondmod.min_piece(
                                                               "H", ctx.l, ctx.w, ctx.j_nominal, ctx.min_cut)))
            else:
                st, en, el = fill_segment(sa, sb, pat, ctx.g0, j, zones=ctx.grid_zones(k))
            for q2 in ((q, min(ctx.lap_min, q), 0.0) if len(below) else (0.0,)):
                st2, en2, _, bad = repair(st, en, el, bounds, repair_el, below, q2, j, std=std)
                if not bad:
                    break
            out.append((en2[:-1] + st2[1:]) / 2)
    return np.sort(np.concatenate(out))


def bearing_lap(ctx: RunCtx, lp: LintelPlacement, blocked: list | None, q: float) -> float:
    """The smallest lap [m] within a brick of the ends of ``lp`` between the course it bears
    on, laid as the fill will lay it (its joints kept clear of the lintel's end joints too),
    and both the course under that and the lintel's end joints; inf where there is none."""
    k = lp.course - 1
    if k < 2 or not ctx.pattern(k).staggered:
        return np.inf
    ends = np.array([lp.s0 - ctx.j / 2, lp.s1 + ctx.j / 2])
    x0, x1 = lp.s0 - 2 * ctx.l, lp.s1 + 2 * ctx.l
    laid = laid_joints(ctx, k, blocked, x0, x1, q, above=ends)
    below = laid_joints(ctx, k - 1, blocked, x0 - ctx.l, x1 + ctx.l, q, depth=0)
    near = laid[np.min(np.abs(laid[:, None] - ends[None, :]), axis=1) < ctx.l] if len(laid) else laid
    if not len(near):
        return np.inf
    ref = np.concatenate((below, ends))
    return float(np.min(np.abs(near[:, None] - ref[None, :])))


def longer_if_unlapped(catalog, plan, ctx: RunCtx, lt, lp: LintelPlacement | None, blocked: list | None,
                       q: float, place) -> LintelPlacement | None:
    """``lp`` (the shortest lintel ``lt``, placed), unless neither its end joints keep the
    EN 1996-1-1 lap (``ctx.lap_min``, at most ``q``) from the perpends below and above
    (:attr:`LintelPlacement.clearance`) nor the course it bears on can be laid to lap them
    (:func:`bearing_lap`): then the first of the next ``LONGER_LINTELS`` catalogue lengths (same
    width, height and material) that ``place`` (lintel type -> placement or None) gets to lap
    and that fits where the shortest did (:func:`_fits`); ``lp`` when none does."""
    need = min(ctx.lap_min, q) - 1e-4
    if lp is None or lp.clearance >= need or bearing_lap(ctx, lp, blocked, q) >= need:
        return lp
    nc = lintel_slots(lt.height, ctx.h, ctx.bed)
    longer = sorted((c for c in catalog.lintels.values()
                     if c.id != lt.id and abs(c.width - lt.width) <= 1e-6 and abs(c.height - lt.height) <= 1e-6
                     and c.material == lt.material and c.length > lt.length + 1e-6
                     and lintel_slots(c.height, ctx.h, ctx.bed) == nc),
                    key=lambda c: (round(c.length, 6), c.id))[:LONGER_LINTELS]
    for c in longer:
        cp = place(c)
        if (cp is not None and cp.clearance >= 0 and _fits(ctx, cp, blocked, plan)
                and (cp.clearance >= need or bearing_lap(ctx, cp, blocked, q) >= need)):
            return cp
    return lp


def _fits(ctx: RunCtx, lp: LintelPlacement, blocked: list | None, plan) -> bool:
    """A longer lintel is taken only where the shortest's checks hold for it too: clear of
    junctions, within the masonry of the course it bears on and of its own courses, and clear
    of every other opening there."""
    op = lp.opening
    try:
        check_clear(ctx, op, lp.s0, lp.s1, "the lintel", plan)
    except LayoutError:
        return False
    for k in range(max(1, lp.course - 1), min(ctx.n_courses, lp.course + lp.courses - 1) + 1):
        if not any(a - EPS <= lp.s0 and lp.s1 <= b + EPS for a, b, _, _ in course_extent(ctx, k)):
            return False
        for b0, b1, _ in (blocked[k] if blocked is not None else []):
            if abs(b0 - op.s0) < EPS and abs(b1 - op.s1) < EPS:
                continue  # its own opening
            if b0 < lp.s1 + ctx.j and b1 > lp.s0 - ctx.j:
                return False
    return True
