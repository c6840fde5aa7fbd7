"""Courses of a run: segments between ends, openings, lintels and junction gaps, then filled.

:func:`plan_courses` places each opening's lintel and cuts every course of the run into
segments (a, b, fixed_a, fixed_b, leaf) [m along the run]; :func:`fill_run` fills each segment
from the bond grid (:mod:`kbts.fill`) and repairs what the grid cannot guarantee.
"""
from __future__ import annotations

import numpy as np

from kbts import bond as bondmod
from kbts.errors import CatalogError, LayoutError
from kbts.fill import fill_segment, repair
from kbts.layout_model import LayoutOptions
from kbts.openings import LintelPlacement, blocked_courses, choose_lintel, lintel_course, lintel_slots, place_lintel
from kbts.run_context import EPS, RunCtx, check_clear, course_extent, opening_spans


def subtract(a: float, b: float, fa: bool, fb: bool, blocked: list[tuple[float, float, bool]]):
    """[a, b] minus blocked intervals (b0, b1, fixed) -> segments (a, b, fa, fb)."""
    segs = []
    cur, fcur = a, fa
    for b0, b1, fixed in sorted(blocked):
        if b1 <= cur + EPS or b0 >= b - EPS:
            continue
        if b0 > cur + EPS:
            segs.append((cur, b0, fcur, fixed))
        if b1 > cur:
            cur, fcur = b1, fixed
    if b > cur + EPS:
        segs.append((cur, b, fcur, fb))
    return segs


def plan_courses(plan, catalog, ctx: RunCtx, warnings: list[str], options: LayoutOptions) -> list[LintelPlacement]:
    """Segments of every course of the run (openings, lintels, T-junction gaps cut out)."""
    spans = opening_spans(plan, ctx)
    lintels: list[LintelPlacement] = []
    blocked: list[list] = [[] for _ in range(ctx.n_courses + 2)]
    for op in spans:
        check_clear(ctx, op, op.s0, op.s1, "the side", plan)
        for k in blocked_courses(op.sill, op.head, ctx.h, ctx.bed, ctx.n_courses):
            blocked[k].append((op.s0, op.s1, False))
        wall = plan.walls[op.wall_index]
        path = f"walls[{op.wall_index}].openings[{op.opening_index}]"
        kl = lintel_course(op.head, ctx.h, ctx.bed)
        if kl > ctx.n_courses:
            warnings.append(f"opening {op.id!r} of wall {wall.id!r} reaches the top of the wall: no lintel")
            continue
        try:
            lt = choose_lintel(catalog, op.s1 - op.s0, ctx.thickness, ctx.h, ctx.bed)
        except CatalogError as exc:
            raise LayoutError(exc.message, code="no_lintel", path=f"{path}.width") from None
        nc = lintel_slots(lt.height, ctx.h, ctx.bed)
        near, own = [], []
        for k in range(kl - 1, kl + nc + 1):
            if 1 <= k <= ctx.n_courses:
                g, _ = bondmod.grid_joints(ctx.pattern(k), ctx.g0, op.s0 - lt.length, op.s1 + lt.length)
                if k == kl - 1:
                    near.append(g[(g < op.s0) | (g > op.s1)])
                elif k == kl + nc:
                    near.append(g)
                else:
                    own.append(g)
        joints = np.sort(np.concatenate(near)) if near else np.empty(0)
        pmin = min(bondmod.min_piece(e, ctx.l, ctx.w, ctx.j, ctx.min_cut) for e in ctx.pattern(kl).elements)
        lp = place_lintel(op, lt, ctx.h, ctx.bed, f"{wall.id}-L-{op.id}", joints, ctx.j,
                          options.perpend_lap_fraction * ctx.l, own, pmin)
        check_clear(ctx, op, lp.s0, lp.s1, "the lintel", plan)
        if kl + lp.courses - 1 > ctx.n_courses:
            warnings.append(f"lintel of opening {op.id!r} in wall {wall.id!r} rises above the built height")
        lintels.append(lp)
        for k in range(kl, min(ctx.n_courses, kl + lp.courses - 1) + 1):
            # bricks stop a joint short of the lintel; that joint is not a brick perpend
            blocked[k].append((lp.s0 - ctx.j, lp.s1 + ctx.j, False))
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
            raise LayoutError(
                f"lintel {lp.type.id!r} over opening {op.id!r} needs {lp.bearing * 1e3:.0f} mm of bearing on each "
                "side but the masonry beside the opening is shorter", code="lintel_bearing",
                path=f"walls[{op.wall_index}].openings[{op.opening_index}].offset")
    for k in range(1, ctx.n_courses + 1):
        bl = list(blocked[k])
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
        ctx.courses.append(segs)
        fixed = [sg[0] - ctx.j / 2 for sg in segs if sg[2]] + [sg[1] + ctx.j / 2 for sg in segs if sg[3]]
        ctx.fixed.append(np.unique(np.round(np.array(fixed), 9)))
    return lintels


def fill_run(ctx: RunCtx, options: LayoutOptions, warnings: list[str], plan) -> None:
    q = options.perpend_lap_fraction * ctx.l
    below = np.empty(0)
    for k in range(1, ctx.n_courses + 1):
        pat = ctx.pattern(k)
        bounds = {i: (bondmod.min_piece(e, ctx.l, ctx.w, ctx.j, ctx.min_cut), bondmod.max_piece(e, ctx.l, ctx.w))
                  for i, e in enumerate(pat.elements)}
        repair_el = 0 if pat.single else pat.elements.index("S")
        above_fixed = ctx.fixed[k] if k < ctx.n_courses else np.empty(0)
        forb = np.sort(np.concatenate((below, above_fixed))) if pat.staggered else np.empty(0)
        qq = q if pat.staggered else 0.0
        course_pieces = []
        joints = [ctx.fixed[k - 1]]
        for a, b, fa, fb, leaf in ctx.courses[k - 1]:
            length = b - a
            pmin = min(bd[0] for bd in bounds.values())
            if length < pmin - EPS:
                if length > 1e-4:
                    wid = wall_at(plan, ctx, (a + b) / 2)
                    warnings.append(f"wall {wid!r} course {k}: {length * 1e3:.0f} mm gap too short for a brick, left open")
                continue
            st, en, el = fill_segment(a, b, pat, ctx.g0, ctx.j, ctx.g1, ctx.cut_at)
            st, en, el, bad = repair(st, en, el, bounds, repair_el, forb, qq, ctx.j)
            for s in bad:
                wid = wall_at(plan, ctx, s)
                warnings.append(f"wall {wid!r} course {k}: bond rule not met near {s:.3f} m along the run "
                                "(a cut shorter than allowed or perpends less than a quarter brick apart)")
            course_pieces.append((st, en, el, leaf))
            joints.append((en[:-1] + st[1:]) / 2)
        ctx.pieces.append((course_pieces, pat))
        below = np.unique(np.round(np.concatenate(joints), 9)) if joints else np.empty(0)


def wall_at(plan, ctx: RunCtx, s: float) -> str:
    for rw in ctx.run.walls:
        if s <= rw.s1 + EPS:
            return plan.walls[rw.index].id
    return plan.walls[ctx.run.walls[-1].index].id
