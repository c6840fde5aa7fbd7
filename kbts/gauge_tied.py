"""One gauge rod for both leaves of a cavity wall, so that their bed joints meet at the ties.

A wall tie lies in a bed joint of *both* leaves (:mod:`kbts.wall_ties`). Set out each on its
own rod (:func:`kbts.gauge.group_levels`), leaves of different units drift apart: the duplex's
brick leaf (57 mm bricks, 3 courses 199.8 mm) against its block leaf (194 mm blocks, one
course 201.7 mm) have coinciding joints up to 1.41 m only, and the ties stop there. A
bricklayer sets both leaves out to one rod: every ``m``-th joint of the finer leaf (``m`` its
courses per course of the coarser, the nearest whole number to the ratio of their pitches) at
a joint of the coarser, every bed joint within the mortar's range (the catalogue's
``masonry-gauge``: ``gauge_bed_joint_min`` to ``gauge_bed_joint_max``).

:func:`common_gauge` does this after the bonded groups' rods are set out: for each pair of
groups tied to each other (their walls' ``ties``) whose rods differ, the finer group's rod is
set out again (its sills, heads and tops as before) with its bed joints held to the range in
which any ``m`` consecutive courses span one coarse course with a joint inside the range:
``[(H + lo) / m - h, (H + hi) / m - h]`` within ``[lo, hi]`` (h, H the finer and coarser units'
heights [m]), its nominal joint the one nearest both leaves' nominal joints; the coarser
group's courses then follow it, the top of its course k at the top of the finer's course
``m * k``. Where that range is empty (units whose pitches no joint in the range reconciles) or
the leaves stand on different bases, both rods stay as they were and the ties' report says
where the joints meet (:func:`kbts.wall_ties.lay_ties`). Levels are above each wall's
``base_z`` [m].
"""
from __future__ import annotations

from types import SimpleNamespace

import numpy as np

from kbts.gauge import CourseLevels, group_levels

TOL = 1e-6  # [m]


def _groups(junc, levels: dict[int, CourseLevels]) -> tuple[dict[int, int], dict[int, list[int]]]:
    """(plan wall index -> its bonded group, group -> its runs): the runs of a bonded group
    share one :class:`CourseLevels` (:func:`kbts.gauge.plan_levels`); a group is named by its
    first run."""
    first: dict[int, int] = {}
    members: dict[int, list[int]] = {}
    out = {}
    for r, run in enumerate(junc.runs):
        g = first.setdefault(id(levels[r]), r)
        members.setdefault(g, []).append(r)
        for rw in run.walls:
            out[rw.index] = g
    return out, members


def common_gauge(plan, catalog, bricks: list, junc, masonry, n_courses, levels: dict[int, CourseLevels]) -> list[dict]:
    """Set the tied groups' rods to a common gauge (see the module docstring), in place in
    ``levels`` (run -> :class:`CourseLevels`, as :func:`kbts.gauge.plan_levels` gives them);
    ``masonry(brick, mortar)`` the :class:`kbts.catalog.rules.MasonryRules`, ``n_courses(wall,
    brick)`` a wall's courses. Returns a report per pair of groups set out together:
    ``{"walls", "tied_to", "courses_per_course", "rule", "bed_joint_min_mm", "bed_joint_max_mm",
    "tied_bed_joint_min_mm", "tied_bed_joint_max_mm"}`` (the finer leaf's walls and joints, the
    coarser's walls and joints)."""
    from kbts.wall_tie_pairs import pairs

    group, members = _groups(junc, levels)
    done: set[int] = set()
    out: list[dict] = []
    seen: set[frozenset] = set()
    for i, j in pairs(plan):
        if j is None or i not in group or j not in group:
            continue
        ga, gb = group[i], group[j]
        key = frozenset((ga, gb))
        if ga == gb or key in seen:
            continue
        seen.add(key)
        wa, wb = plan.walls[i], plan.walls[j]
        pa, pb = bricks[i].height + wa.bed_joint, bricks[j].height + wb.bed_joint
        (gf, wf, bf, pf), (gc, wc, bc, pc) = sorted(((ga, wa, bricks[i], pa), (gb, wb, bricks[j], pb)),
                                                     key=lambda t: t[3])
        if gf in done or gc in done or abs(wf.base_z - wc.base_z) > TOL:
            continue
        lf, lc = levels[members[gf][0]], levels[members[gc][0]]
        m = max(1, int(round(pc / pf)))
        if _meets(lf, lc, m):
            continue  # the rods already agree
        rf, rc = masonry(wf.brick, wf.mortar), masonry(wc.brick, wc.mortar)
        rng = [(r.gauge_bed_joint_min, r.gauge_bed_joint_max) for r in (rf, rc) if r is not None]
        if len(rng) < 2 or any(lo is None or hi is None for lo, hi in rng):
            continue  # no gauge rule: not applied (as every masonry rule)
        (flo, fhi), (clo, chi) = [(float(lo.value), float(hi.value)) for lo, hi in rng]
        h, hc = bf.height, bc.height
        lo, hi = max(flo, (hc + clo) / m - h), min(fhi, (hc + chi) / m - h)
        if lo > hi + TOL:
            continue
        # the finer joint nearest both nominal joints (least squares over the two), in the range
        bed = (wf.bed_joint + m * (hc + wc.bed_joint - m * h)) / (1 + m * m)
        bed = min(max(bed, lo), hi)
        f_idx = [rw.index for r in members[gf] for rw in junc.runs[r].walls]
        rule = SimpleNamespace(gauge_bed_joint_min=SimpleNamespace(value=lo, rule=rf.gauge_bed_joint_min.rule),
                               gauge_bed_joint_max=SimpleNamespace(value=hi, rule=rf.gauge_bed_joint_max.rule))
        walls_f = [plan.walls[k].model_copy(update={"bed_joint": bed}) for k in f_idx]
        new_f, _ = group_levels(walls_f, [bricks[k] for k in f_idx], catalog, rule, n_courses)
        new_f = CourseLevels(new_f.level, new_f.h, bed)
        n_c = lc.n
        lv = np.zeros(n_c + 1)
        ks = np.arange(1, n_c + 1)
        lv[1:] = np.asarray(new_f.under(m * ks)) + h - hc
        # (the coarse courses beyond n continue at m finer courses: its nominal pitch is theirs)
        new_c = CourseLevels(lv, hc, m * (h + bed) - hc)
        for r in members[gf]:
            levels[r] = new_f
        for r in members[gc]:
            levels[r] = new_c
        done |= {gf, gc}
        c_idx = [rw.index for r in members[gc] for rw in junc.runs[r].walls]
        bmin, bmax = new_f.bed_range()
        cmin, cmax = new_c.bed_range()
        out.append({"walls": sorted(plan.walls[k].id for k in f_idx), "tied_to": sorted(plan.walls[k].id for k in c_idx),
                    "courses_per_course": m, "rule": rf.gauge_bed_joint_min.rule,
                    "bed_joint_min_mm": round(bmin * 1e3, 2), "bed_joint_max_mm": round(bmax * 1e3, 2),
                    "tied_bed_joint_min_mm": round(cmin * 1e3, 2), "tied_bed_joint_max_mm": round(cmax * 1e3, 2)})
    return out


def _meets(lf: CourseLevels, lc: CourseLevels, m: int) -> bool:
    """Whether every course top of ``lc`` lies at the top of course m * k of ``lf`` (1 mm)."""
    ks = np.arange(1, lc.n + 1)
    return bool(np.all(np.abs(np.asarray(lf.under(m * ks)) + lf.h - (np.asarray(lc.under(ks)) + lc.h)) <= 1e-3))


__all__ = ["common_gauge"]
