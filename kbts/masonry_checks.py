"""The masonry rules checked on a finished layout, each named by its catalogue rule
(:class:`kbts.catalog.rules.MasonryRules`, ``data/materials/masonry_rules.yaml``):

- laps: every perpend laps the course below by the EN 1996-1-1 8.1.4 minimum
  (:mod:`kbts.laps`), or a warning gives the figure, the course and the place;
- gauge: each opening's built sill and head (the course lines it lands on, as the gauge rod of
  :mod:`kbts.gauge` set them out) beside the drawn ones; a warning with the difference where
  no bed joint in the rule's range could bring them together;
- lift per day: each brick's and lintel's lift (day of work, 1 = first) from the height of its
  top, the build order laid lift by lift, and the day boundaries of the order;
- movement joints: a run longer than the rule's spacing gets joints laid through its courses
  (:mod:`kbts.movement`), reported with their positions;
- slenderness: a free-standing wall (free at both ends, no junctions) whose effective height
  over thickness exceeds the limit gets a warning (add piers or thicken it).

All lengths [m] inside; messages in mm. The results go into ``Layout.masonry`` and its
``warnings``; warnings about the plan rather than the layout start with one of
:data:`PLAN_NOTICES` ("gauge: ", "movement joints: ", "slenderness: ", and "wall ties: " of
:mod:`kbts.wall_ties`).
"""
from __future__ import annotations

import math

import numpy as np

from kbts.laps import measure_laps

PLAN_NOTICES = ("gauge: ", "movement joints: ", "slenderness: ", "wall ties: ")
TOL_GAUGE = 1e-3  # 1 mm: a built sill or head this close to the drawn one is on it [m]


def _wall_at(ctx, s: float) -> int:
    for rw in ctx.run.walls:
        if s <= rw.s1 + 1e-7:
            return rw.index
    return ctx.run.walls[-1].index


def check_laps(plan, ctxs, table, lintels, warnings: list[str]) -> dict:
    """Laps of the layout against each run's EN 1996-1-1 minimum; warnings per wall."""
    joint = max((c.j for c in ctxs), default=0.01)
    rep = measure_laps(table, lintels, joint, [(c.index, mj.s0, mj.s1) for c in ctxs for mj in c.movement])
    required = {}
    worst: dict[int, list] = {}
    for ctx in ctxs:
        if ctx.rules is None or not ctx.pattern(1).staggered:
            continue  # stack bond lines its perpends up by design
        need, rid = ctx.rules.lap_min(ctx.h)
        if rid is None:
            continue
        required[ctx.index] = (need, rid)
        sel = (rep.run == ctx.index) & (rep.lap < need - 1e-6)
        for i in np.flatnonzero(sel):
            wi = _wall_at(ctx, float(rep.s[i]))
            w = worst.setdefault(wi, [0, np.inf, 0, 0.0, need, rid, ctx])
            w[0] += 1
            if rep.lap[i] < w[1]:
                w[1], w[2], w[3] = float(rep.lap[i]), int(rep.course[i]), float(rep.s[i])
    for wi, (n, lap, k, s, need, rid, ctx) in sorted(worst.items()):
        warnings.append(
            f"wall {plan.walls[wi].id!r}: {n} perpend(s) lap the course below by less than {need * 1e3:.0f} mm "
            f"(rule {rid}, EN 1996-1-1 8.1.4); the smallest, {lap * 1e3:.1f} mm, in course {k} at {s:.3f} m along its run"
            + _searched(ctx, k, s))
    needs = [v[0] for v in required.values()]
    return {"min_lap_mm": None if not len(rep) else round(rep.min * 1e3, 1),
            "lap_required_mm": round(max(needs) * 1e3, 1) if needs else None,
            "lap_rule": sorted({v[1] for v in required.values()})}


def _searched(ctx, k: int, s: float) -> str:
    """What the last search for the lap (:mod:`kbts.layout_lap_search`) tried for the perpend
    of course k at s [m], for the lap warning: the geometry allows no better within it."""
    for t in getattr(ctx, "lap_search", ()) or ():
        if t.course == k and abs(t.s - s) < 2e-3:
            return f"; the geometry allows no better within the search: {t.describe()}"
    return ""


def built_openings(plan, ctxs, warnings: list[str]) -> list[dict]:
    """Each opening as built (sill: top of the course under it; head: underside of its lintel
    course, above ``base_z`` [m]) beside the drawn one; a warning with the difference where the
    gauge rod (:mod:`kbts.gauge`) could not bring them onto course lines."""
    by_wall = {rw.index: ctx for ctx in ctxs for rw in ctx.run.walls}
    out = []
    for wi, w in enumerate(plan.walls):
        ctx = by_wall.get(wi)
        if ctx is None:
            continue
        lv = ctx.levels
        for o in w.openings:
            rng = lv.blocked(o.sill, o.head, ctx.n_courses)
            sill = lv.top(rng.start - 1) if len(rng) else o.sill
            kl = lv.lintel_course(o.head)
            head = lv.under(kl) if kl <= ctx.n_courses else min(o.head, lv.top(ctx.n_courses))
            d_sill, d_head = sill - o.sill, head - o.head
            out.append({"wall": w.id, "opening": o.id, "sill": round(o.sill, 6), "head": round(o.head, 6),
                        "built_sill": round(sill, 6), "built_head": round(head, 6)})
            if abs(d_sill) > TOL_GAUGE or abs(d_head) > TOL_GAUGE:
                rule = ""
                if ctx.rules is not None and ctx.rules.gauge_bed_joint_min is not None:
                    g = ctx.rules
                    rule = (f"; no bed joint within {g.value('gauge_bed_joint_min', 0) * 1e3:.0f} to "
                            f"{g.value('gauge_bed_joint_max', 0) * 1e3:.0f} mm brings it onto a course line of "
                            f"{ctx.h * 1e3:.0f} mm units (rule {g.gauge_bed_joint_min.rule})")
                warnings.append(
                    f"gauge: opening {o.id!r} of wall {w.id!r} is built {sill * 1e3:.0f} to {head * 1e3:.0f} mm, drawn "
                    f"{o.sill * 1e3:.0f} to {o.head * 1e3:.0f} mm (sill {d_sill * 1e3:+.0f} mm, head {d_head * 1e3:+.0f} mm)"
                    f"{rule}")
    return out


def lifts(run: np.ndarray, bottom: np.ndarray, top: np.ndarray, ctxs) -> tuple[np.ndarray, dict]:
    """Per item (bricks, then lintels: their ``run``, the height of their underside and top in
    the site frame [m]) its day's lift (1 = the first day's work) under each run's
    ``lift_per_day`` rule, so no day lays more than the rule's height of any wall: each day ends
    at the highest course top within the rule's height of the previous day's (the gauge rod's
    course lines; fixed bands of the rule's height let a day lay 1.507 m). A run standing on a
    higher base (an upper storey) starts after the days of everything below its base. Returns
    (lifts, ``{"rule", "lift_per_day_m"}``); without the rule every item is lift 1.
    :func:`kbts.sequence.build_sequence` orders the build by lift first, then keeps every item
    after its supports."""
    lift = np.ones(len(run), dtype=np.int64)
    info = {}
    for ctx in sorted(ctxs, key=lambda c: c.base_z):
        if ctx.rules is None or ctx.rules.lift_per_day is None:
            continue
        per = float(ctx.rules.lift_per_day.value)
        sel = np.flatnonzero(run == ctx.index)
        below = (run != ctx.index) & (bottom < ctx.base_z - 1e-6)
        offset = int(lift[below].max()) if np.any(below) else 0
        levels = np.unique(np.round(top[sel], 6))
        day, start = np.empty(len(levels), dtype=np.int64), ctx.base_z
        d, prev = 1, ctx.base_z
        for i, lv in enumerate(levels):  # a new day where this level would take the day past the rule
            if lv - start > per + 1e-9 and prev > start:
                d, start = d + 1, prev
            day[i], prev = d, lv
        lift[sel] = offset + day[np.searchsorted(levels, np.round(top[sel], 6))]
        info = {"rule": ctx.rules.lift_per_day.rule, "lift_per_day_m": per}
    return lift, info


def lift_days(table, lintels) -> list[dict]:
    """The day boundaries of the build order: per lift, the first and last ``seq``, the bricks
    and lintels laid and the top reached (site frame [m])."""
    days = []
    lt_lift = np.array([lt.lift for lt in lintels], dtype=np.int64)
    lt_seq = np.array([lt.seq for lt in lintels], dtype=np.int64)
    lt_top = np.array([lt.z + lt.height / 2 for lt in lintels])
    for d in np.unique(np.concatenate((table.lift, lt_lift))).tolist():
        sb, sl = table.lift == d, lt_lift == d
        seqs = np.concatenate((table.seq[sb], lt_seq[sl]))
        tops = np.concatenate((table.z[sb] + table.height[sb] / 2, lt_top[sl]))
        days.append({"lift": int(d), "first_seq": int(seqs.min()), "last_seq": int(seqs.max()),
                     "bricks": int(sb.sum()), "lintels": int(sl.sum()), "top_z_m": round(float(tops.max()), 6)})
    return days


def movement_joints(plan, ctxs, warnings: list[str]) -> list[dict]:
    """Runs longer than the movement-joint spacing: the joints laid (:mod:`kbts.movement`), or,
    where the rule gives no joint width, where they belong (even spacing, with a warning)."""
    out = []
    for ctx in ctxs:
        r = ctx.rules
        if r is None or r.movement_joint_spacing is None:
            continue
        spacing = float(r.movement_joint_spacing.value)
        length = ctx.run.length
        if length <= spacing + 1e-9:
            continue
        ids = [plan.walls[rw.index].id for rw in ctx.run.walls]
        if r.movement_joint_width is not None:
            out.append({"walls": ids, "run": ctx.index, "length": round(length, 6), "spacing": spacing,
                        "at": [round(mj.s, 4) for mj in ctx.movement], "width": float(r.movement_joint_width.value),
                        "laid": True, "rule": r.movement_joint_spacing.rule})
            continue
        n = math.ceil(length / spacing) - 1
        at = [round(length * (i + 1) / (n + 1), 3) for i in range(n)]
        out.append({"walls": ids, "length": round(length, 6), "spacing": spacing, "at": at, "laid": False,
                    "rule": r.movement_joint_spacing.rule})
        warnings.append(
            f"movement joints: wall {', '.join(map(repr, ids))} runs {length:.2f} m without a movement joint, more than "
            f"{spacing:g} m (rule {r.movement_joint_spacing.rule}); {n} joint(s) belong at about "
            f"{', '.join(f'{a:.2f}' for a in at)} m along it (not laid: the rule gives no joint width)")
    return out


def slenderness(plan, ctxs, junc, warnings: list[str]) -> list[dict]:
    """Free-standing walls (runs free at both ends, with no junction) against the slenderness
    limit: factor * height / thickness."""
    out = []
    for ctx in ctxs:
        r = ctx.rules
        if r is None or r.slenderness_limit is None:
            continue
        run = ctx.run
        if any(e.kind != "free" for e in run.ends) or run.tees or junc.partners(ctx.index):
            continue
        factor = r.value("free_standing_effective_height_factor", 1.0)
        limit = float(r.slenderness_limit.value)
        for rw in run.walls:
            w = plan.walls[rw.index]
            ratio = factor * w.height / w.thickness
            if ratio > limit + 1e-9:
                out.append({"wall": w.id, "ratio": round(ratio, 2), "limit": limit, "rule": r.slenderness_limit.rule})
                warnings.append(
                    f"slenderness: wall {w.id!r} stands free: effective height {factor:g} x {w.height * 1e3:.0f} mm over thickness "
                    f"{w.thickness * 1e3:.1f} mm is {ratio:.1f}, above {limit:g} (rule {r.slenderness_limit.rule}): "
                    "add piers, thicken it or lower it")
    return out
