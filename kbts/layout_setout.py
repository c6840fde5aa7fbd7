"""Where a run's bond is set out from: its ends, or its openings' reveals (issue 15 item 6).

A run with openings is laid both ways, with the bond's grid from the run's ends (as always) and
set out from the reveals (:func:`kbts.run_context.set_out_from_reveals`: every course anchored
at each reveal as a stop end, broken bond mid-pier and mid-opening), and the reveals' set-out
is kept only where it laps better by EN 1996-1-1 8.1.4 (max(0.4 x unit height, 40 mm)): where
it meets the lap everywhere and the ends' grid does not, or where it has fewer perpends under the
lap (or as many with a larger smallest lap) and no more cuts. The set-out
from the reveals costs cuts (a make-up piece in every course at every break, where the grid
from the ends cut only the courses beside the openings), so it is not taken where the ends'
grid already laps as well. Laps are measured on the run's own pieces with
:func:`kbts.laps.measure_laps`, as the layout's lap check measures them.
"""
from __future__ import annotations

from types import SimpleNamespace

import numpy as np

from kbts import band_tee
from kbts import bond as bondmod
from kbts.band_free_end import relay_free_ends
from kbts.courses import fill_run, lay_bats, plan_courses
from kbts.errors import LayoutError
from kbts.laps import measure_laps
from kbts.layout_band_joint import set_joints, unfit_band_joint
from kbts.layout_lap_column import relay_columns
from kbts.layout_lap_search import search_laps
from kbts.layout_lintel_replace import relay_lintels
from kbts.layout_tables import bricks_table, placed_lintels
from kbts.run_context import opening_spans, reveal_set_out_applies

TOL_LAP = 1e-6  # [m]
BETTER_LAP = 1e-3  # 1 mm: a smallest lap this much larger is better [m]


def figures(plan, ctx, placements, junc) -> tuple[int, float, int]:
    """(perpends under the EN 1996-1-1 lap, smallest lap [m], cut pieces) of one laid run."""
    cols = bricks_table(plan, [ctx], junc)
    if not len(cols["s0"]):
        return 0, np.inf, 0
    t = SimpleNamespace(**{k: np.asarray(cols[k]) for k in ("run", "course", "s0", "s1", "o0", "o1")})
    rep = measure_laps(t, placed_lintels(plan, [ctx], placements), ctx.j_nominal)
    need = ctx.lap_min if ctx.lap_min > 0 else max(0.4 * ctx.h, 0.040)
    cuts = int(np.sum(np.asarray(cols["kind"]) == bondmod.KIND_CODE["cut"]))
    return int(np.sum(rep.lap < need - TOL_LAP)), rep.min, cuts


def lay_run(plan, catalog, ctx, options, junc, fresh) -> tuple[object, list, list[str]]:
    """Lay run ``ctx`` as :func:`lay_run_set_out`, with a header-bond run's piers laid as
    pairs of courses (:func:`kbts.stop_ends.pier_pair`) and, where it has openings, without
    them too; the pairs are kept where they leave fewer perpends under the EN 1996-1-1 lap and
    a smallest lap no smaller (the courses they meet, over a sill or at a lintel's bearing, may
    lap worse: header 3000 mm, 19 -> 9 under the lap but 6.4 -> 0.4 mm over the lintel). Where
    perpends are still under the lap, the run is laid again with the courses under faces set out
    from the top down and re-laid whole (:mod:`kbts.layout_header`), and that is kept where it
    laps better (header 3000 mm: 19 -> 0 under the lap)."""
    res = lay_run_set_out(plan, catalog, ctx, options, junc, fresh)
    if not (ctx.bond == "header" and not ctx.bands and (opening_spans(plan, ctx) or _bonded_both(ctx))):
        return res
    best = _pairs_or_not(plan, catalog, res, options, junc, fresh)
    n0, m0, _ = figures(plan, best[0], best[1], junc)
    if n0 == 0:
        return best  # (every perpend laps already: no second lay)
    # the courses over lintels and sills set out from their faces down and re-laid whole
    # (kbts.layout_header.relay_header), kept where they leave fewer perpends under the EN lap and a
    # smallest lap no smaller, or as many and a smallest lap larger by BETTER_LAP
    rfresh = (lambda: _with(fresh(), relay=True))
    try:
        alt = _pairs_or_not(plan, catalog, lay_run_set_out(plan, catalog, rfresh(), options, junc, rfresh),
                            options, junc, rfresh)
    except LayoutError:
        return best  # (its lintels placed for the re-laid courses do not fit: the plain set-out stands)
    n1, m1, _ = figures(plan, alt[0], alt[1], junc)
    if (n1 < n0 and m1 >= m0 - TOL_LAP) or (n1 == n0 and m1 > m0 + BETTER_LAP):
        return alt
    return best


def lay_and_search(plan, catalog, ctx, options, junc, fresh) -> tuple[object, list, list[str], set[int]]:
    """:func:`_lay_and_search`, and where perpends are still short in a pier of a wall one and a
    half bricks thick, the pier re-laid with the courses under and over it
    (:func:`kbts.layout_lap_column.relay_columns`; once, on the lay kept). Returns (context,
    lintel placements, warnings, courses re-laid)."""
    ctx, lts, warns, relaid = _lay_and_search(plan, catalog, ctx, options, junc, fresh)
    ctx.lap_search, relaid = relay_columns(plan, ctx, lts, junc, ctx.lap_search, relaid)
    # (perpends short near a free end: its last pitches re-laid in every course at once, kbts.band_free_end)
    ctx.lap_search, relaid = relay_free_ends(plan, ctx, lts, junc, ctx.lap_search, relaid)
    # (lintel ends still short: placed against the course under them as laid, kbts.layout_lintel_replace)
    lts, warns, relaid = relay_lintels(plan, ctx, lts, warns, relaid, options, junc, catalog)
    return ctx, lts, warns, relaid


def lay_with_tees(plan, catalog, ctx, options, junc, fresh) -> tuple[object, list, list[str], set[int]]:
    """:func:`lay_and_search`, and for a run free at both ends with T-junctions, the run laid
    again with its bond's grid moved so that a head joint of a course stands at a joint beside a
    stem's gap (:func:`tee_shifts`), kept where it laps better (:func:`_laps_better`). From a
    free end the grid puts the gap's faces wherever the stem's offset falls, and a face next to
    a joint of the course over or under it breaks the lap through every course the stem passes
    (English 3839.5 mm with a stem at 1183.1 mm: 1.9 mm in every other course; the search,
    course by course, cannot move a whole course's grid). The free ends take up the shift, as
    stop ends do. Only English one-brick tees (``Tee.english_leaf``: the stem's header course
    runs into the far leaf and the near leaf's gap faces are the run's own perpends): elsewhere
    the run measured alone (:func:`figures`) reads short laps beside the stem that the laid
    wall does not have (header bond 3000 mm with a stem: 4 under 40 mm alone, none in the
    layout; moved, 36 -> 54 cuts for nothing). Returns (context, lintel placements, warnings,
    courses re-laid)."""
    best = lay_and_search(plan, catalog, ctx, options, junc, fresh)
    if ctx.joint_unfitted is not None or ctx.joint_alts:
        # (a 1.5-brick run with its joint fitted to bring its ends' grids together,
        # kbts.layout_band_joint: laid with the joint as it was too where perpends are short)
        return _fitted_or_not(plan, catalog, best, options, junc, fresh)
    if ctx.tee_set_out:  # (set out from its T-junction, kbts.band_tee: from its ends too)
        return _fitted_or_not(plan, catalog, best, options, junc, fresh, list(ctx.tee_alts) + [band_tee.clear])
    if not tee_shifts(ctx) or ctx.bands or any(e.kind != "free" for e in ctx.run.ends):
        return best
    def shift(d):
        def move(c):
            c.g0 = round(c.g0 + d, 9)
        return move
    return _best_lay(plan, catalog, best, options, junc, fresh, [shift(d) for d in tee_shifts(ctx)],
                     until_lapped=True)


def _fitted_or_not(plan, catalog, best, options, junc, fresh, alts=None):
    """``best`` (laid with the head joint fitted, :func:`kbts.layout_band_joint.fit_band_joint`)
    or the run laid with the joint as it was, where that laps better (:func:`_laps_better`; both
    at the lap, sweep p143: fitted 62 -> 242 cuts, least lap 48 -> 40 mm). Runs without openings
    only (kbts.run_context.make_ctx): a second lay of theirs is cheap."""
    # (at a corner or a stem's end, the other fits of kbts.layout_band_joint.fit_bonded_joints too;
    # ``alts``: changes of a fresh context to lay instead)
    if alts is None:
        alts = [(lambda c, a=a: set_joints(c, *a)) for a in best[0].joint_alts] + \
            ([unfit_band_joint] if best[0].joint_unfitted is not None else [])
    # (a run with openings, its lintel and pier searches dear: no more lays once every perpend
    # laps, kbts.layout_band_joint.run_on)
    return _best_lay(plan, catalog, best, options, junc, fresh, alts, until_lapped=bool(opening_spans(plan, best[0])))


def _best_lay(plan, catalog, best, options, junc, fresh, changes, until_lapped: bool = False):
    """``best`` (a :func:`lay_and_search` result) or the run laid again from a fresh context
    changed by each of ``changes`` (context -> None) in turn, the one that laps best kept
    (:func:`figures`: fewer perpends under the lap first, then :func:`_laps_better`); a change
    whose lay fails is passed over. ``until_lapped``: no more lays once no perpend is short."""
    fig = figures(plan, best[0], best[1], junc)
    for change in changes:
        if until_lapped and fig[0] == 0:
            break
        def changed(change=change):
            c = fresh()
            change(c)
            return c
        try:
            got = lay_and_search(plan, catalog, changed(), options, junc, changed)
        except LayoutError:
            continue
        f2 = figures(plan, got[0], got[1], junc)
        if f2[0] < fig[0] or _laps_better(f2, fig):
            best, fig = got, f2
    return best


def tee_shifts(ctx) -> list[float]:
    """Moves of the run's grid anchor [m] that put a head joint of course 1's or course 2's grid
    at the joint beside a face of an English tee's gap (``s -+ (stem thickness / 2 + j / 2)``), nearest
    first, none under a millimetre or within a millimetre of another."""
    out: list[float] = []
    for t in ctx.run.tees:
        if getattr(t, "english_leaf", None) is None:
            continue  # (English tees only: lay_with_tees)
        for q in (t.s - t.stem_thickness / 2 - ctx.j / 2, t.s + t.stem_thickness / 2 + ctx.j / 2):
            for k in (1, 2):
                g, _ = bondmod.grid_joints(ctx.pattern(k), ctx.g0, q - 2 * ctx.l, q + 2 * ctx.l)
                if not len(g):
                    continue
                d = float(q - g[np.argmin(np.abs(g - q))])
                if abs(d) > 1e-3 and all(abs(d - x) > 1e-3 for x in out):
                    out.append(d)
    return sorted(out, key=abs)


def _lay_and_search(plan, catalog, ctx, options, junc, fresh) -> tuple[object, list, list[str], set[int]]:
    """Lay run ``ctx`` (:func:`lay_run`, header-bond bats :func:`kbts.courses.lay_bats`) and
    re-lay its courses where perpends miss the EN 1996-1-1 lap (:func:`kbts.layout_lap_search.search_laps`).
    Returns (context, lintel placements, warnings, courses re-laid).

    A wall one and a half bricks thick whose search leaves a perpend short within a brick of a
    lintel's end (in the lintel's courses or the course over them) is laid again with
    its lintels centred over their openings (equal bearings, ``lintels_centred``: the lintels
    are otherwise placed on the predicted joints of the courses next to them, and a prediction
    off the courses as laid put an end where the bands beside it in its own course have no
    lapping place: 1.5-brick 3000 mm, a 1200 mm lintel over a 900 mm door 13.5 mm off centre,
    least lap 13.0 mm, where centred every band laps by 42 mm and the courses beside it take
    whole headers), and that is kept where it laps better (:func:`_laps_better`). The centred
    lay is searched only where, as laid, it has no more perpends under the lap than the first
    had before its search (1.5-brick 7013 mm: 59 against 50, and 13 against 9 after the search:
    the CPU of a second search is not spent on it)."""
    ctx, lts, warns = lay_run(plan, catalog, ctx, options, junc, fresh)
    lay_bats(ctx)
    pre = figures(plan, ctx, lts, junc) if ctx.bands and lts else None
    ctx.lap_search, relaid = search_laps(plan, ctx, lts, junc)
    if pre is None or not _short_at_lintel(ctx, lts):
        return ctx, lts, warns, relaid
    cfresh = (lambda: _with(fresh(), lintels_centred=True))
    try:
        actx, alts, awarns = lay_run(plan, catalog, cfresh(), options, junc, cfresh)
    except LayoutError:
        return ctx, lts, warns, relaid  # (centred, a lintel does not fit: as placed)
    if all(abs(a.s0 - b.s0) < 1e-6 for a, b in zip(alts, lts)) and len(alts) == len(lts):
        return ctx, lts, warns, relaid  # (they are centred already)
    lay_bats(actx)
    if figures(plan, actx, alts, junc)[0] > pre[0]:
        return ctx, lts, warns, relaid  # (more perpends short as laid: not searched, CPU kept)
    actx.lap_search, arelaid = search_laps(plan, actx, alts, junc)
    if _laps_better(figures(plan, actx, alts, junc), figures(plan, ctx, lts, junc)):
        return actx, alts, awarns, arelaid
    return ctx, lts, warns, relaid


def _short_at_lintel(ctx, lts) -> bool:
    """Whether a perpend the lap search left short (``ctx.lap_search``) is within a brick of a
    lintel's end, in its courses or the course over them (under them: the pier's own courses,
    which the search lays with the pier, :mod:`kbts.layout_band_pier`)."""
    for t in ctx.lap_search:
        for lt in lts:
            if lt.course <= t.course <= lt.course + lt.courses and \
                    min(abs(t.s - lt.s0), abs(t.s - lt.s1)) < ctx.l:
                return True
    return False


def _laps_better(new: tuple, old: tuple) -> bool:
    """Whether :func:`figures` ``new`` lap better than ``old``: fewer perpends under the lap and
    a smallest lap no smaller, or as many and a smallest lap larger by :data:`BETTER_LAP`, or
    as many, the smallest lap the same and fewer cuts."""
    (n1, m1, c1), (n0, m0, c0) = new, old
    return (n1 < n0 and m1 >= m0 - TOL_LAP) or (n1 == n0 and m1 > m0 + BETTER_LAP) or \
        (n1 == n0 and m1 >= m0 - TOL_LAP and c1 < c0)


def _bonded_both(ctx) -> bool:
    """A run bonded at both ends (its two grids meet mid-run, one make-up piece a course: the
    relay may spread it where the grids' mismatch leaves no lap; header room 3000 mm: 19 mm) or
    with a T-junction (the courses beside the stem's gap: 0.8-13.8 mm in a 3000 mm wall)."""
    return all(e.kind != "free" for e in ctx.run.ends) or bool(ctx.run.tees)


def _pairs_or_not(plan, catalog, res, options, junc, fresh):
    """``res`` (laid with pier pairs) or the run laid without them, whichever laps better."""
    plain = _with(fresh(), pier_pairs=False)
    res2 = lay_run_set_out(plan, catalog, plain, options, junc, lambda: _with(fresh(), pier_pairs=False))
    n1, m1, _ = figures(plan, res[0], res[1], junc)
    n0, m0, _ = figures(plan, res2[0], res2[1], junc)
    return res if (n1 < n0 and m1 >= m0 - TOL_LAP) or (n1 == n0 and m1 >= m0 - TOL_LAP and len(res[2]) <= len(res2[2])) else res2


def _with(ctx, **flags):
    for k, v in flags.items():
        setattr(ctx, k, v)
    return ctx


def lay_run_set_out(plan, catalog, ctx, options, junc, fresh) -> tuple[object, list, list[str]]:
    """Lay run ``ctx`` (courses and fill) from its ends and, where it has openings, from their
    reveals too, and return the better (module docstring): (context, lintel placements,
    warnings). ``fresh()``: a new context of the same run (the laying fills its context)."""
    warns: list[str] = []
    lts = plan_courses(plan, catalog, ctx, warns, options)
    fill_run(ctx, options, warns, plan)
    alt = fresh()
    if not reveal_set_out_applies(alt, opening_spans(plan, alt)):
        return ctx, lts, warns
    warns2: list[str] = []
    try:
        lts2 = plan_courses(plan, catalog, alt, warns2, options, from_reveals=True)
    except LayoutError:
        return ctx, lts, warns  # (its lintels do not fit the reveals' set-out: the ends' grid stands)
    fill_run(alt, options, warns2, plan)
    n0, m0, c0 = figures(plan, ctx, lts, junc)
    n1, m1, c1 = figures(plan, alt, lts2, junc)
    if (n1 == 0 < n0) or (n1 < n0 and c1 <= c0) or (n1 == n0 and m1 > m0 + BETTER_LAP and c1 <= c0):
        return alt, lts2, warns2
    return ctx, lts, warns
