"""Courses of a run: segments between ends, openings, lintels and junction gaps, then filled.

:func:`plan_courses` places each opening's lintel and cuts every course of the run into
segments (a, b, fixed_a, fixed_b, leaf) [m along the run]; :func:`fill_run` fills each segment
from the bond grid (:mod:`kbts.fill`) and repairs what the grid cannot guarantee.
"""
from __future__ import annotations

from dataclasses import replace

import numpy as np

from kbts import bond as bondmod
from kbts import stop_ends
from kbts.errors import CatalogError, LayoutError
from kbts.fill import _clear, closer_inside, fill_segment, repair
from kbts.layout_header import bearing_settable, faces_over, lapped, predict_down, relay_header
from kbts.layout_lintel_ends import course_rules, laid_joints, longer_if_unlapped
from kbts.layout_model import LayoutOptions
from kbts.movement import ease_ends, place_joints
from kbts.openings import LintelPlacement, OpeningSpan, choose_lintel, lintel_slots, place_lintel
from kbts.run_context import (EPS, RunCtx, check_clear, course_extent, opening_spans, set_out_from_reveals,
                               subtract)
from kbts.run_corners import quoin_split


def _lintel_pmin(ctx: RunCtx, kl: int) -> float:
    # the shortest piece the fill lays beside it: of a mixed course's repair element (Flemish
    # cuts are stretchers; a 48 mm piece there was under the minimum cut), never under the rule
    pat = ctx.pattern(kl)
    e = pat.elements[0] if pat.single else "S"
    return max(bondmod.min_piece(e, ctx.l, ctx.w, pat.joint, ctx.min_cut), ctx.min_cut_length)


def _within_masonry(ctx: RunCtx, op: OpeningSpan, kl: int, nc: int, lo: float, hi: float) -> tuple[float, float]:
    """``lo``, ``hi`` [m along the run] narrowed to the masonry a lintel over ``op`` in courses
    ``kl`` .. ``kl + nc - 1`` may reach: the extent of the course it bears on (``kl - 1``) and of
    its own courses that holds the opening (a wall end, a junction's face)."""
    for k in range(max(1, kl - 1), min(ctx.n_courses, kl + nc - 1) + 1):
        for a, b, _, _ in course_extent(ctx, k):
            if a - EPS <= op.s0 and op.s1 <= b + EPS:
                lo, hi = max(lo, a), min(hi, b)
    return lo, hi


def _choose(catalog, ctx: RunCtx, op: OpeningSpan, path: str):
    try:
        return choose_lintel(catalog, op.s1 - op.s0, ctx.thickness, ctx.h, ctx.bed)
    except CatalogError as exc:
        raise LayoutError(exc.message, code="no_lintel", path=path) from None


def _place_one(ctx: RunCtx, op: OpeningSpan, lt, kl: int, options: LayoutOptions, wall_id: str,
               lo: float, hi: float, blocked: list | None = None,
               prev_end: float | None = None) -> LintelPlacement | None:
    if ctx.lintels_centred:
        # equal bearings (within [lo, hi]): the alternative a wall one and a half bricks thick is
        # laid with too (kbts.layout_setout.lay_and_search), where the grid's joints put a
        # lintel end where its own course's bands beside it cannot lap the courses next to it
        return place_lintel(op, lt, kl, ctx.h, ctx.bed, f"{wall_id}-L-{op.id}", lo=lo, hi=hi)
    nc = lintel_slots(lt.height, ctx.h, ctx.bed)
    near, own = [], []
    pmin = _lintel_pmin(ctx, kl)
    # header bond: the course over the lintel is re-laid to its ends where its grid does not
    # lap them (fill_run, kbts.layout_header.relay_header), so that grid does not fix where its ends may go (it
    # put an end 17 mm off the bearing course's joint: header 4210 mm)
    header = ctx.relay and stop_ends.applies(ctx.bond, ctx.bands, ctx.pattern(kl))
    for k in range(kl - 1, kl + nc + 1):
        if header and k == kl + nc:
            continue
        if 1 <= k <= ctx.n_courses:
            g = ctx.joints(k, op.s0 - lt.length, op.s1 + lt.length)
            if k == kl - 1:
                # the course it bears on as the fill will lay it: at the reveals the grid's
                # joint moves where it would leave a sliver (placed on the grid, a lintel end
                # fell over the moved joint's only lapping place: a 13.7 mm lap)
                g = laid_joints(ctx, k, blocked, op.s0 - lt.length, op.s1 + lt.length,
                                options.perpend_lap_fraction * ctx.l)
                near.append(g[(g < op.s0) | (g > op.s1)])
            elif k == kl + nc:
                near.append(g)
            else:
                # the course's ends (wall ends, other openings' reveals) bound the piece beside
                # the lintel as a joint would: a brick face at b is a joint centre half a joint out
                ends = [(a, b) for a, b, _, _ in course_extent(ctx, k)]
                ends += [(b1, b0) for b0, b1, _ in (blocked[k] if blocked is not None else [])]
                stops = [x for a, b in ends for x in (a - ctx.j / 2, b + ctx.j / 2)]
                # (a wall one and a half bricks thick: not the grid's joints, only the course's
                # ends; each band's pieces beside the lintel are its repair's to split, and held to
                # the grid the lintel end sat 13.7 mm off the joint under it, the 1200 mm lintel
                # of the 3000 mm wall's door, where a place 42 mm clear of both courses was free)
                # a grid joint nearer a course end than a piece (the minimum one and a joint) is
                # no place for a lintel end: the 900 mm lintel of a 1038 mm header wall's door
                # ended on one 35.5 mm from the wall end, a 25 mm gap left open
                st_ = np.asarray(stops, float)
                if len(st_) and len(g):
                    d = np.min(np.abs(g[:, None] - st_[None, :]), axis=1)
                    g = g[(d < 1e-4) | (d - ctx.j >= pmin - 1e-9)]
                own.append(np.sort(np.concatenate((g[:0] if ctx.bands else g, stops))))
    joints = np.sort(np.concatenate(near)) if near else np.empty(0)
    q = options.perpend_lap_fraction * ctx.l
    if header and kl > 1:
        # within the masonry it bears on (the grid over it no longer keeps it from running past
        # a wall end, where no joint of the course below is)
        lo, hi = _within_masonry(ctx, op, kl, nc, lo, hi)
    accept = bearing_settable(ctx, kl, blocked, prev_end) if header and kl > 1 else None
    return place_lintel(op, lt, kl, ctx.h, ctx.bed, f"{wall_id}-L-{op.id}", joints, ctx.j,
                        q, own, pmin, lo=lo, hi=hi, accept=accept)


def _place_lintels(plan, catalog, ctx: RunCtx, tops: list, options: LayoutOptions,
                   blocked: list | None = None) -> list[LintelPlacement]:
    """Lintels over the openings ``tops`` [(span, lintel course)] of one run, in order along it.

    Lintels in the same courses never overlap: each keeps a joint, a piece no shorter than the
    minimum cut and another joint from its neighbour. Where the pier between two openings is
    too narrow for that (two bearings, the piece and two joints), one lintel spans both
    openings (the shortest catalogue lintel that covers both with its bearing at each end);
    if the openings' lintels sit in different courses, or no lintel is long enough, the plan is
    refused naming the pier (``lintel_pier``)."""
    tops = sorted(tops, key=lambda t: (round(t[0].s0, 9), round(t[0].s1, 9)))
    groups: list[list] = []  # [span, kl, members]
    for op, kl in tops:
        groups.append([op, kl, [op]])
    placed: list[LintelPlacement] = []
    i = 0
    while i < len(groups):
        op, kl, members = groups[i]
        w = plan.walls[op.wall_index]
        path = f"walls[{op.wall_index}].openings[{op.opening_index}].width"
        lt = _choose(catalog, ctx, op, path)
        lo = -np.inf
        nc = lintel_slots(lt.height, ctx.h, ctx.bed)
        prev = placed[-1] if placed else None
        if prev is not None and _shares_courses(prev, kl, lt, ctx):
            lo = prev.s1 + 2 * ctx.j + _lintel_pmin(ctx, kl)
        elif prev is not None and _bears_on(prev.course, prev.courses, kl, nc):
            # one bears on the course the other lies in: not on it (a 900 mm lintel over a door
            # ran onto the lintel of a window 350 mm beside it, one course lower: a refusal),
            # and their end joints the EN lap apart (not one straight joint through both)
            lo = prev.s1 + ctx.j + _en_lap(ctx)
        hi = np.inf
        if i + 1 < len(groups):
            nop, nkl, _ = groups[i + 1]
            nlt = _choose(catalog, ctx, nop, f"walls[{nop.wall_index}].openings[{nop.opening_index}].width")
            nnc = lintel_slots(nlt.height, ctx.h, ctx.bed)
            if abs(nkl - kl) < max(nc, nnc):
                hi = nop.s0 - nlt.min_bearing - 2 * ctx.j - _lintel_pmin(ctx, nkl)
            elif _bears_on(nkl, nnc, kl, nc):
                hi = nop.s0 - nlt.min_bearing - ctx.j - _en_lap(ctx)  # (its lintel may reach that far at least)
        pe = prev.s1 if prev is not None and _shares_courses(prev, kl, lt, ctx) else None
        # any bond: first within the masonry beside the opening (placed on the joints' scores
        # alone, the 900 mm lintel of a 2444 mm header wall's window 250 mm from its end ran
        # 4.5 mm past the wall end, and a 1500 mm one over a door 274 mm from an English wall's
        # end 121 mm past it: refusals, where an off-centre bearing fits); where it cannot fit
        # there, between its neighbours alone (the merge below, or the bearing check's refusal)
        wlo, whi = _within_masonry(ctx, op, kl, lintel_slots(lt.height, ctx.h, ctx.bed), lo, hi)
        lp = _place_one(ctx, op, lt, kl, options, w.id, wlo, whi, blocked, pe)
        if lp is None:
            wlo, whi = lo, hi
            lp = _place_one(ctx, op, lt, kl, options, w.id, lo, hi, blocked, pe)
        lp = longer_if_unlapped(catalog, plan, ctx, lt, lp, blocked, options.perpend_lap_fraction * ctx.l,
                                lambda c: _place_one(ctx, op, c, kl, options, w.id, wlo, whi, blocked, pe))
        if lp is None:
            # merge with the neighbour it cannot share the pier with (the previous one first)
            j = i - 1 if prev is not None and lo > op.s0 - lt.min_bearing - 1e-9 else i + 1
            a, b = sorted((i, j))
            if j < 0 or j >= len(groups):
                raise LayoutError(f"lintel of opening {op.id!r} in wall {w.id!r} does not fit between its neighbours",
                                  code="lintel_pier", path=path)
            ga, gb = groups[a], groups[b]
            wa = plan.walls[ga[0].wall_index]
            pier = gb[0].s0 - ga[0].s1
            names = f"openings {ga[0].id!r} and {gb[0].id!r} of wall {wa.id!r}"
            if ga[1] != gb[1]:
                raise LayoutError(
                    f"the pier between {names} is {pier * 1e3:.0f} mm wide, too narrow for two lintel bearings, and "
                    "their heads are in different courses, so one lintel cannot span both: widen the pier or align "
                    "the heads", code="lintel_pier", path=f"walls[{gb[0].wall_index}].openings[{gb[0].opening_index}].offset")
            span = OpeningSpan(ga[0].wall_index, ga[0].opening_index, f"{ga[0].id}+{gb[0].id}", ga[0].s0, gb[0].s1,
                               min(ga[0].sill, gb[0].sill), max(ga[0].head, gb[0].head))
            try:
                choose_lintel(catalog, span.s1 - span.s0, ctx.thickness, ctx.h, ctx.bed)
            except CatalogError as exc:
                raise LayoutError(
                    f"the pier between {names} is {pier * 1e3:.0f} mm wide, too narrow for two lintel bearings, and "
                    f"one lintel over both would span {(span.s1 - span.s0) * 1e3:.0f} mm: {exc.message}",
                    code="lintel_pier", path=f"walls[{gb[0].wall_index}].openings[{gb[0].opening_index}].offset") from None
            groups[a:b + 1] = [[span, ga[1], ga[2] + gb[2]]]
            if a < i:
                placed.pop()
            i = a
            continue
        placed.append(replace(lp, openings=tuple(m.id for m in members)))
        i += 1
    return placed


def _pier_pair_notice(ctx: RunCtx, k: int, st, en, forb, reach, wall_at) -> list[str]:
    """The warning of a header-bond pier laid as a pair of courses (:func:`kbts.stop_ends.pier_courses`)
    whose joints keep the EN 1996-1-1 lap but not a quarter brick of the perpends around them
    (an 861 mm pier beside a door: joints 44.5 mm apart, laid without a word), as the other
    relaxations are warned; empty where it keeps the quarter brick."""
    if len(st) < 2 or not len(forb):
        return []
    y = (np.asarray(en)[:-1] + np.asarray(st)[1:]) / 2
    near = y[_clear(y, forb, np.minimum(reach, ctx.l / 4)) < -EPS]
    if not len(near):
        return []
    return [f"wall {wall_at(float(near[0]))!r} course {k}: perpends less than a quarter brick apart near "
            f"{near[0]:.3f} m along the run (a pier between stop ends laid as a pair of courses: kept the minimum "
            "cut and the EN 1996-1-1 lap)"]


def _en_lap(ctx: RunCtx) -> float:
    """The EN 1996-1-1 8.1.4 lap of the run's units [m] (the rule's, else max(0.4 h, 40 mm))."""
    return ctx.lap_min if ctx.lap_min > 0 else max(0.4 * ctx.h, 0.040)


def _bears_on(k1: int, n1: int, k2: int, n2: int) -> bool:
    """Whether of two lintels in courses k1 .. k1 + n1 - 1 and k2 .. k2 + n2 - 1 one lies in the
    course the other bears on (the course under its first)."""
    return k1 - 1 <= k2 + n2 - 1 and k2 - 1 <= k1 + n1 - 1


def _shares_courses(prev: LintelPlacement, kl: int, lt, ctx: RunCtx) -> bool:
    nc = lintel_slots(lt.height, ctx.h, ctx.bed)
    return prev.course <= kl + nc - 1 and kl <= prev.course + prev.courses - 1


def plan_courses(plan, catalog, ctx: RunCtx, warnings: list[str], options: LayoutOptions,
                 from_reveals: bool = False) -> list[LintelPlacement]:
    """Segments of every course of the run (openings, lintels, T-junction gaps cut out);
    ``from_reveals``: the bond set out from the openings' reveals
    (:func:`kbts.run_context.set_out_from_reveals`), else from the run's ends."""
    spans = opening_spans(plan, ctx)
    lintels: list[LintelPlacement] = []
    blocked: list[list] = [[] for _ in range(ctx.n_courses + 2)]
    tops = []  # (opening, lintel course) of the openings that get a lintel, along the run
    for op in spans:
        check_clear(ctx, op, op.s0, op.s1, "the side", plan)
        for k in block(ctx, blocked, op):
            ctx.reveals.setdefault(k, []).extend((op.s0, op.s1))
        kl = ctx.levels.lintel_course(op.head)
        if kl > ctx.n_courses:
            wall = plan.walls[op.wall_index]
            warnings.append(f"opening {op.id!r} of wall {wall.id!r} reaches the top of the wall: no lintel")
            continue
        tops.append((op, kl))
    if from_reveals:
        set_out_from_reveals(ctx, spans)
    for lp in _place_lintels(plan, catalog, ctx, tops, options, blocked):
        op = lp.opening
        wall = plan.walls[op.wall_index]
        check_clear(ctx, op, lp.s0, lp.s1, "the lintel", plan)
        if lp.course + lp.courses - 1 > ctx.n_courses:
            warnings.append(f"lintel of opening {op.id!r} in wall {wall.id!r} rises above the built height")
        lintels.append(lp)
        block(ctx, blocked, lp)
    # lintel bearings must rest on masonry of the course below
    for lp in lintels:
        k = lp.course - 1
        if k < 1:
            continue
        ext = course_extent(ctx, k)
        ok = any(a - EPS <= lp.s0 and lp.s1 <= b + EPS for a, b, _, _ in ext)  # (a, b, fa, fb)
        op = lp.opening
        for b0, b1, _ in blocked[k]:
            if abs(b0 - op.s0) < EPS and abs(b1 - op.s1) < EPS:
                continue  # the opening itself
            if (b1 > lp.s0 + EPS and b0 < op.s0 - EPS) or (b0 < lp.s1 - EPS and b1 > op.s1 + EPS):
                ok = False
        if not ok:
            op = lp.opening
            reach = {o: (lq.s0, lq.s1) for lq in lintels for o in lq.openings}
            nb = [o for o in spans if o.id not in lp.openings
                  and min(o.s0, reach.get(o.id, (o.s0, o.s1))[0]) < lp.s1
                  and max(o.s1, reach.get(o.id, (o.s0, o.s1))[1]) > lp.s0]
            if nb:
                o = nb[0]
                a, b = (o, op) if o.s0 < op.s0 else (op, o)
                wid = plan.walls[op.wall_index].id
                raise LayoutError(
                    f"the pier between openings {a.id!r} and {b.id!r} of wall {wid!r} is {(b.s0 - a.s1) * 1e3:.0f} mm "
                    f"wide, too narrow for the bearing of lintel {lp.type.id!r} over {op.id!r} "
                    f"({lp.type.min_bearing * 1e3:.0f} mm), and the heads are in different courses, so one lintel "
                    "cannot span both: widen the pier or align the heads", code="lintel_pier",
                    path=f"walls[{b.wall_index}].openings[{b.opening_index}].offset")
            raise LayoutError(
                f"lintel {lp.type.id!r} over opening {op.id!r} needs {lp.bearing * 1e3:.0f} mm of bearing on each "
                "side but the masonry beside the opening is shorter", code="lintel_bearing",
                path=f"walls[{op.wall_index}].openings[{op.opening_index}].offset")
    ids = ", ".join(plan.walls[rw.index].id for rw in ctx.run.walls)
    ctx.movement = place_joints(ctx, spans, lintels, warnings, ids)
    lay_segments(ctx, blocked)
    return lintels


def block(ctx: RunCtx, blocked: list, item) -> range:
    """Cut an opening (:class:`OpeningSpan`: the courses it interrupts) or a lintel
    (:class:`LintelPlacement`: its courses, a joint each side) out of ``blocked`` (per course:
    (s0, s1, fixed) [m]); returns the courses."""
    if isinstance(item, LintelPlacement):
        ks = range(item.course, min(ctx.n_courses, item.course + item.courses - 1) + 1)
        for k in ks:
            # bricks stop a joint short of the lintel; that joint is not a brick perpend
            blocked[k].append((item.s0 - ctx.j, item.s1 + ctx.j, False))
        return ks
    ks = ctx.levels.blocked(item.sill, item.head, ctx.n_courses)
    for k in ks:
        blocked[k].append((item.s0, item.s1, False))
    return ks


def lay_segments(ctx: RunCtx, blocked: list) -> None:
    """``ctx.courses`` (each course's segments: ``blocked``, movement joints and T-junction
    gaps cut out of its extent, quoins split) and ``ctx.fixed`` (their fixed faces' joints) [m]."""
    ctx.courses, ctx.fixed = [], []
    for k in range(1, ctx.n_courses + 1):
        bl = list(blocked[k]) + [(mj.s0, mj.s1, False) for mj in ctx.movement]
        leaf_bl: dict[int, list] = {0: [], 1: []}
        for ti, t in enumerate(ctx.run.tees):
            if k > ctx.tee_courses[ti]:
                continue
            half = t.stem_thickness / 2 + ctx.j
            near = getattr(t, "english_leaf", None)
            if near is not None:
                if ctx.pattern(k).elements == ("S",):
                    leaf_bl[near].append((t.s - half, t.s + half, True))
            elif (k % 2 == 1) == t.stem_through_odd:
                bl.append((t.s - half, t.s + half, True))
        segs = []
        for leaf in ((0, 1) if ctx.per_leaf(k) else (None,)):
            blk = bl + (leaf_bl[leaf] if leaf is not None else [])
            for a, b, fa, fb in course_extent(ctx, k, leaf):
                segs.extend((*sg, leaf) for sg in subtract(a, b, fa, fb, blk))
        segs = quoin_split(ctx, k, segs)
        ctx.courses.append(segs)
        fixed = [sg[0] - ctx.j / 2 for sg in segs if sg[2]] + [sg[1] + ctx.j / 2 for sg in segs if sg[3]]
        ctx.fixed.append(np.unique(np.round(np.array(fixed), 9)))


def fill_run(ctx: RunCtx, options: LayoutOptions, warnings: list[str], plan, start: int = 1,
             stop: int | None = None) -> None:
    """Fill every course segment of the run from the bond grid and repair it; ``start``,
    ``stop``: only those courses, the others kept as laid (``ctx.pieces``).

    No piece shorter than the minimum cut is laid: where the repair cannot also keep the
    perpends a quarter brick (``perpend_lap_fraction``) from those of the course below, it
    tries again keeping the EN 1996-1-1 lap (``ctx.lap_min``), then keeping only the piece
    lengths; each relaxation is a warning (the lap check names the laps that result). At stop
    ends (free wall ends, reveals) a header course starts with a header and its queen closer
    next to it (:func:`kbts.fill.closer_inside`)."""
    q = options.perpend_lap_fraction * ctx.l
    stop = ctx.n_courses if stop is None else stop
    below, below_h = course_joints(ctx, start - 1) if start > 1 else (np.empty(0), np.empty(0))
    relaid = ctx.relay and stop_ends.applies(ctx.bond, ctx.bands, ctx.pattern(1))

    def wid_at(s_: float) -> str:
        return wall_at(plan, ctx, s_)
    pred, pred_pieces = predict_down(ctx) if relaid else ({}, {})
    for k in range(start, stop + 1):
        pat, j, bounds, repair_el, std = course_rules(ctx, k)
        above_fixed = ctx.fixed[k] if k < ctx.n_courses else np.empty(0)
        # the faces of the courses above and below at reveals, lintel ends and gaps are perpends too
        # (they need only the EN 1996-1-1 lap: the quarter-brick bond rule is for joints)
        faces = [faces_over(ctx.courses[kk - 1], ctx.courses[k - 1], ctx.j, ctx.reveals.get(kk, ()))
                 for kk in (k - 1, k + 1) if 1 <= kk <= ctx.n_courses]
        if k + 1 in pred:  # header bond: the joints the course above is set out to (kbts.layout_header.predict_down)
            faces.append(pred[k + 1])

        def forbidden(below: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
            if not pat.staggered:
                return np.empty(0), np.empty(0)
            pos = np.concatenate((below, above_fixed, *faces))
            rch = np.concatenate((np.full(len(below) + len(above_fixed), q), np.full(sum(map(len, faces)),
                                                                                      min(q, ctx.lap_min or q))))
            pos = np.round(pos, 9)
            o = np.lexsort((-rch, pos))  # per position the largest reach first
            pos, rch = pos[o], rch[o]
            keep = np.concatenate(([True], pos[1:] != pos[:-1])) if len(pos) else np.empty(0, bool)
            return pos[keep], rch[keep]

        forb, reach = forbidden(below)
        if k + 1 in pred:
            # (and without the prediction above: where the course cannot lap both it and the
            # course below, the stack changes its alternation here, two courses of make-up cuts)
            faces, with_pred = faces[:-1], faces
            forb_np, reach_np = forbidden(below)
            faces = with_pred
        else:
            forb_np, reach_np = forb, reach
        # a wall one and a half bricks thick: a stretcher band's strip lies under (and over) the
        # header bands of the courses next to it only, so it laps their joints (kbts.bond_bands);
        # a header band spans two strips and laps every joint of the course below
        forb_s, reach_s = forbidden(below_h) if ctx.bands else (forb, reach)
        forb_h, reach_h = forb, reach
        qq = q if pat.staggered else 0.0
        course_pieces = []
        h_el = pat.elements.index("H") if "H" in pat.elements else None
        for a, b, fa, fb, leaf in ctx.courses[k - 1]:
            if ctx.bands:
                # a wall one and a half bricks thick: each band on its own pattern (kbts.bond_bands)
                pat, j, bounds, repair_el, std = course_rules(ctx, k, leaf)
                h_el = pat.elements.index("H") if "H" in pat.elements else None
                forb, reach = (forb_h, reach_h) if h_el is not None else (forb_s, reach_s)
            length = b - a
            pmin = min(bd[0] for bd in bounds.values())
            if length < pmin - EPS:
                if length > 1e-4:
                    wid = wall_at(plan, ctx, (a + b) / 2)
                    warnings.append(f"wall {wid!r} course {k}: {length * 1e3:.0f} mm gap too short for a brick "
                                    f"(minimum cut {pmin * 1e3:.0f} mm), left open")
                continue
            def lay(st, en, el, bounds=bounds):
                """Repair one fill of the segment: (starts, ends, elems, unresolved, warnings)."""
                msgs = []
                if h_el is not None:
                    # a piece a queen closer long at a segment end is a closer (a header cut lengthwise)
                    for i in {0, len(st) - 1}:
                        if abs(en[i] - st[i] - (ctx.w - j) / 2) <= bondmod.TOL_KIND:
                            el[i] = h_el
                st, en, el, bad = repair(st, en, el, bounds, repair_el, forb, qq, j, std=std, reach=reach)
                for q2, what in ((min(ctx.lap_min, qq), "the EN 1996-1-1 lap"), (0.0, "no lap")):
                    if not bad or q2 >= qq:
                        continue
                    # relax from what the stricter level left; a level that fixes only some places
                    # is kept and the next level tries the rest (a short piece is never kept because
                    # some other place of the segment was fixed)
                    st2, en2, el2, bad2 = repair(st, en, el, bounds, repair_el, forb, q2, j, std=std, reach=reach)
                    if len(bad2) < len(bad) or not _short(st2, en2, el2, bounds):
                        for s_ in bad:
                            if any(abs(s_ - b2) < 1e-3 for b2 in bad2):
                                continue
                            wid = wall_at(plan, ctx, s_)
                            msgs.append(f"wall {wid!r} course {k}: perpends less than a quarter brick apart near "
                                        f"{s_:.3f} m along the run (kept the minimum cut and {what})")
                        st, en, el, bad = st2, en2, el2, bad2
                return st, en, el, bad, msgs

            rev = ctx.reveal_ends(k, a, b, fa, fb) if stop_ends.applies(ctx.bond, ctx.bands, pat) else (False, False)
            if any(rev):
                # header bond: a reveal is a stop end, header and closer in turn, the chains from
                # the two ends meeting where the course laps the one below best (kbts.stop_ends)
                best = None
                # a closer is (w - j) / 2 of the nominal joint: one on the module with a joint a
                # little over the wall's adjusted one is still a closer, not a short cut
                bnd = {0: (min(bounds[0][0], max(ctx.min_cut_length, bondmod.min_piece(
                    "H", ctx.l, ctx.w, ctx.j_nominal, ctx.min_cut))), bounds[0][1])}
                lap = ctx.lap_min if ctx.lap_min > 0 else max(0.4 * ctx.h, 0.040)
                # a pier between two stop ends: the two courses whose joints keep the EN lap of
                # each other (kbts.stop_ends.pier_pair), the one that laps the course below best
                on_module = stop_ends.module_joint(b - a, ctx.w, j, ctx.head_range, bnd[0][0]) is not None
                pair = None if (fa or fb or on_module or b - a > stop_ends.PIER_MAX or not ctx.pier_pairs) else stop_ends.pier_courses(a, b, ctx.w, j, lap, bnd[0][0])
                for st, en in pair or []:
                    # (not repaired: its laps are the EN lap, not the quarter brick repair seeks)
                    el, bad, msgs = np.zeros(len(st), dtype=np.int64), [], []
                    score = stop_ends.score(st, en, el, bnd, bad, forb)
                    if best is None or score > best[0]:
                        best = (score, st, en, el, bad, msgs)
                if best is not None and not (best[0][0] and not best[4] and best[0][2] >= lap - 1e-6):
                    best = None  # (the course below keeps it from the lap: set out from each end as before)
                paired = best is not None
                for x in stop_ends.switch_points(a, b, pat.period) if best is None else []:
                    st, en, el, bad, msgs = lay(*stop_ends.fill_with_stop_ends(
                        a, b, *rev, pat, ctx.g0, j, ctx.w, forb, zones=ctx.grid_zones(k), switch=x,
                        stops=(not fa, not fb), head_range=ctx.head_range, pmin=bnd[0][0]), bnd)
                    score = stop_ends.score(st, en, el, bnd, bad, forb)
                    if best is None or score > best[0]:
                        best = (score, st, en, el, bad, msgs)
                _, st, en, el, bad, msgs = best
                if paired:
                    msgs = msgs + _pier_pair_notice(ctx, k, st, en, forb, reach, wid_at)
            else:
                paired = False
                st, en, el = fill_segment(a, b, pat, ctx.g0, j, zones=ctx.grid_zones(k, leaf))
                st, en, el, bad, msgs = lay(st, en, el)
            if relaid and stop_ends.applies(ctx.bond, ctx.bands, pat) and not (
                    (paired or not bad) and lapped(ctx, st, en, forb, reach, j, k)):
                pp = pred_pieces.get((k, round(a, 9), round(b, 9)))
                if pp is not None and lapped(ctx, pp[0], pp[1], forb, reach, j, k):
                    # set out from the faces above down to here (kbts.layout_header.predict_down), and it laps the course below
                    st, en, el, bad, msgs = pp[0], pp[1], np.zeros(len(pp[0]), dtype=np.int64), [], []
                    paired = True  # (kept as set out: no closer moved inside)
                elif not paired:
                    got = relay_header(ctx, k, a, b, st, en, el, bad, msgs, forb, reach, j, std, wid_at)
                    if (got[3] or not lapped(ctx, got[0], got[1], forb, reach, j, k)) and forb_np is not forb:
                        got = relay_header(ctx, k, a, b, st, en, el, bad, msgs, forb_np, reach_np, j, std, wid_at)
                    st, en, el, bad, msgs = got
            warnings.extend(msgs)
            for s_ in bad:
                wid = wall_at(plan, ctx, s_)
                warnings.append(f"wall {wid!r} course {k}: bond rule not met near {s_:.3f} m along the run "
                                "(a cut shorter than allowed or perpends less than a quarter brick apart)")
            if h_el is not None and not ctx.bands and not paired and not (
                    relaid and stop_ends.applies(ctx.bond, ctx.bands, pat) and k < ctx.n_courses):
                # (a header-bond pier's pair keeps its closer at the arris: moved inside, it would
                # sit over the header-first course's joint)
                # (two bands: the closer stays at the arris of the back face, kbts.bond_bands)
                # (header bond: a closer inside is a piece the course above cannot lap, its two
                # joints 56 mm apart against the 2 x 40 mm the EN lap needs, except in the top course)
                st, en, el = closer_inside(st, en, el, h_el, ctx.w, j, forb, qq, not fa, not fb, reach)
            st, en = ease_ends(st, en, a, b, ctx, np.concatenate((std, [ctx.w, (ctx.w - j) / 2])), bondmod.TOL_KIND)
            course_pieces.append((st, en, el, leaf))
        ctx.pieces[k - 1:k] = [(course_pieces, pat)]
        below, below_h = course_joints(ctx, k)


def course_joints(ctx: RunCtx, k: int) -> tuple[np.ndarray, np.ndarray]:
    """Head-joint centres [m] of course k as laid (``ctx.pieces``), its fixed faces' joints
    included: all of them, and those of its pieces whose pattern has headers (a wall one and a
    half bricks thick: its header band's)."""
    joints, joints_h = [ctx.fixed[k - 1]], [ctx.fixed[k - 1]]
    for st, en, _, leaf in ctx.pieces[k - 1][0]:
        joints.append((en[:-1] + st[1:]) / 2)
        if "H" in ctx.pattern(k, leaf).elements:
            joints_h.append(joints[-1])
    return np.unique(np.round(np.concatenate(joints), 9)), np.unique(np.round(np.concatenate(joints_h), 9))


def _short(st, en, el, bounds) -> bool:
    """Any piece outside its length bounds."""
    lo = np.array([bounds[int(e)][0] for e in el])
    hi = np.array([bounds[int(e)][1] for e in el])
    ln = en - st
    return bool(np.any((ln < lo - EPS) | (ln > hi + EPS)))


def wall_at(plan, ctx: RunCtx, s: float) -> str:
    for rw in ctx.run.walls:
        if s <= rw.s1 + EPS:
            return plan.walls[rw.index].id
    return plan.walls[ctx.run.walls[-1].index].id


def stop_end_flags(ctx: RunCtx, k: int, a: float, b: float, fa: bool, fb: bool) -> tuple[bool, bool]:
    """Whether each end of course k's segment [a, b] [m] is a stop end: an opening's reveal or a
    free wall end (not a joint fixed by a junction, not a corner's quoin)."""
    rev = ctx.reveal_ends(k, a, b, fa, fb)
    ext = course_extent(ctx, k)
    free = (not fa and bool(ext) and abs(a - ext[0][0]) < 1e-6 and ctx.run.ends[0].kind == "free",
            not fb and bool(ext) and abs(b - ext[-1][1]) < 1e-6 and ctx.run.ends[1].kind == "free")
    return rev[0] or free[0], rev[1] or free[1]


def lay_bats(ctx: RunCtx, courses=None) -> None:
    """Header bond: the two pieces at each stop end of every course of the run (of ``courses``), once it is laid
    (and chosen, :func:`kbts.layout_setout.lay_run`), laid as a pair of bats where they fit one
    (:func:`kbts.stop_ends.bat_ends`). Done last, it only takes joints away: every lap the run
    was laid and chosen for stays or grows."""
    if ctx.bands or not ctx.pieces:
        return
    bat = bondmod.fraction_length(0.75, ctx.l, ctx.j_nominal)
    for k, (course_pieces, pat) in enumerate(ctx.pieces, start=1):
        if not stop_ends.applies(ctx.bond, ctx.bands, pat) or (courses is not None and k not in courses):
            continue
        segs = ctx.courses[k - 1]
        out = []
        for st, en, el, leaf in course_pieces:
            seg = next((sg for sg in segs if abs(sg[0] - st[0]) < 1e-6 and abs(sg[1] - en[-1]) < 1e-6), None)
            if seg is not None and seg[1] - seg[0] >= ctx.l - EPS:
                # (a stub shorter than a stretcher stays in headers, kbts.importers' short walls)
                st, en, el = stop_ends.bat_ends(st, en, el, stop_end_flags(ctx, k, *seg[:4]), bat, ctx.w)
            out.append((st, en, el, leaf))
        course_pieces[:] = out
