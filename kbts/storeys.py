"""Storeys of a plan: walls standing on walls, laid as one plan bottom up.

A multi-storey plan (a CAD import keeps each wall's ``storey``; any plan may stack walls by
``base_z``) is laid as one plan: the junction finder (:mod:`kbts.junctions`) never joins walls
whose vertical extents do not overlap, and the build order sorts every item by the height of
its underside, so each storey is built after the one below it. This module adds what stacking
needs beyond that:

- :func:`cap_stacked`: a wall's course count is its height over the course pitch, rounded, so
  its last course may end up to half a course above its drawn top. Where another wall stands on
  it (their footprints overlap in plan and the upper wall's base lies inside the lower wall's
  courses), that would put bricks of both into the same space: the lower wall is laid with the
  whole courses that fit under the upper wall's base and, where the catalogue's rule
  ``levelling-course`` applies, a levelling course of units cut to height that reaches it
  (:mod:`kbts.levelling`); without that rule, or where no cut unit fits, a warning says how
  much is left to fill.
- :func:`storey_groups` and :func:`storeys_doc`: each storey's walls, bottom up, for the output
  document (``walls[i].storey`` and ``storeys``), the plots and the summaries.

Lengths [m], site frame (z up).
"""
from __future__ import annotations

import math

import numpy as np
import shapely

TOL_Z = 1e-3  # [m] bases and tops closer than this are level
MIN_AREA = 1e-6  # [m^2] footprints overlapping less than this only touch


def storey_groups(plan) -> list[tuple[str | None, list[int]]]:
    """Wall indices of each storey, bottom up by the lowest base (walls without a storey form
    one group, named None)."""
    groups: dict = {}
    for i, w in enumerate(plan.walls):
        groups.setdefault(w.storey, []).append(i)
    return sorted(groups.items(), key=lambda kv: (min(plan.walls[i].base_z for i in kv[1]), str(kv[0])))


def _pitch(w, catalog) -> float:
    return catalog.brick(w.brick).height + w.bed_joint


def _courses(height: float, pitch: float) -> int:
    """As the layout counts them (:func:`kbts.run_context.n_courses`)."""
    return max(1, int(math.floor(height / pitch + 0.5 + 1e-9)))


def cap_stacked(plan, catalog):
    """``(plan, warnings, levelling)``: ``plan`` with each wall that another wall stands on cut
    to the whole courses below that wall's base, plus the course(s) its levelling course takes
    (``levelling``: the :class:`kbts.levelling.Levelling` of each, for
    :func:`kbts.levelling.apply` after the layout); see the module docstring. The same plan
    object when no wall stands on another. Walls whose base lies below the lower wall's first
    course cannot be stacked: left as they are (the layout judges them)."""
    from kbts.catalog.rules import resolve_masonry
    from kbts.levelling import LevelledWall, Levelling, choose

    walls = plan.walls
    if len(walls) < 2 or max(w.base_z for w in walls) - min(w.base_z for w in walls) <= TOL_Z:
        return plan, [], []  # one level: no wall can stand on another
    pitch = [_pitch(w, catalog) for w in walls]
    top = [w.base_z + _courses(w.height, p) * p for w, p in zip(walls, pitch)]
    polys = [shapely.LineString([w.start, w.end]).buffer(w.thickness / 2, cap_style="flat") if w.length > 0
             else shapely.Point(w.start).buffer(w.thickness / 2) for w in walls]
    tree = shapely.STRtree(polys)
    lid: dict[int, tuple[float, str]] = {}  # lower wall -> (lowest base standing on it, that wall's id)
    for i, k in zip(*tree.query(polys, predicate="intersects")):
        lo, up = walls[i], walls[k]
        # the upper wall stands in the lower's courses, or on its drawn top above its last whole course
        if i == k or not (lo.base_z + TOL_Z < up.base_z < max(top[i] - TOL_Z, lo.base_z + lo.height + TOL_Z)):
            continue
        if polys[i].intersection(polys[k]).area < MIN_AREA:
            continue
        if i not in lid or up.base_z < lid[i][0]:
            lid[i] = (up.base_z, up.id)
    if not lid:
        return plan, [], []
    warnings = []
    levelling = []
    new = list(walls)
    for i, (z, above) in sorted(lid.items()):
        w = walls[i]
        rel = z - w.base_z
        n = int(math.floor(rel / pitch[i] + 1e-9))
        if rel - n * pitch[i] < TOL_Z:
            continue  # whole courses reach it
        rule = resolve_masonry(catalog, w.brick, w.mortar).levelling_course_min_height
        b = catalog.brick(w.brick)
        pick = choose(rel, pitch[i], b.height, w.bed_joint, float(rule.value)) if rule is not None else None
        if pick is not None:
            courses, unit = pick
            # an opening whose lintel would sit in the levelling course is left open up to the
            # wall's top (no lintel: what stands on it needs the slab or a beam over it)
            clash = _lintels_in(w, b, catalog, pitch[i], courses[0])
            ops = [o.model_copy(update={"head": rel}) if o.id in clash else o for o in w.openings]
            if clash:
                warnings.append(
                    f"wall {w.id!r}: the lintel over opening(s) {', '.join(map(repr, clash))} would sit in the levelling "
                    f"course under wall {above!r}: left open up to the wall's top ({rel:.3f} m above its base), no lintel; "
                    f"wall {above!r} needs the slab or a beam to span it")
            levelling.append(Levelling(w.id, rel, courses, unit, rule.rule, above, float(rule.value)))
            new[i] = LevelledWall(**w.model_copy(update={"height": rel, "openings": ops}).model_dump(), courses=courses[-1])
            continue
        if n < 1:
            continue  # not even one course fits under it: left to the layout's checks
        h = n * pitch[i]
        new[i] = w.model_copy(update={"height": h})
        # openings with no whole course left above them for a lintel
        bare = [o.id for o in w.openings if o.head > h - pitch[i] + 1e-9]
        warnings.append(
            f"wall {w.id!r}: {n} courses ({h:.3f} m) under wall {above!r} standing on it at {rel:.3f} m "
            f"above its base; {rel - h:.3f} m left to fill ("
            + ("no levelling-course rule in the catalogue" if rule is None else "no unit cut to height fits")
            + ", not laid)"
            + (f"; no course is left above opening(s) {', '.join(map(repr, bare))} for a lintel: it belongs in "
               "that strip" if bare else ""))
    return plan.model_copy(update={"walls": new}), warnings, levelling


def _lintels_in(w, b, catalog, pitch: float, first: int) -> list[str]:
    """The openings of ``w`` whose lintel takes a course from ``first`` up (on nominal course
    levels, as :func:`kbts.gauge.group_levels` places them; a lintel the catalogue lacks is the
    layout's to refuse)."""
    out = []
    from kbts.errors import CatalogError
    from kbts.openings import choose_lintel, lintel_slots

    for o in w.openings:
        if o.head >= w.height - 1e-9:
            continue
        try:
            lt = choose_lintel(catalog, o.width, w.thickness, b.height, w.bed_joint)
        except CatalogError:
            continue
        kl = max(1, math.ceil((o.head - 5e-3 - w.bed_joint) / pitch - 1e-6) + 1)
        if kl + lintel_slots(lt.height, b.height, w.bed_joint) - 1 >= first:
            out.append(o.id)
    return out


def storeys_doc(plan, layout) -> list[dict]:
    """The output's ``storeys``: per storey bottom up, its name, lowest base [m], walls and
    bricks."""
    t = layout.bricks
    counts: dict[str, int] = {}
    if len(t):
        ids, n = np.unique(np.asarray(t.wall), return_counts=True)
        counts = dict(zip(ids.tolist(), n.tolist()))
    out = []
    for name, idx in storey_groups(plan):
        out.append({"name": name, "base_z": round(min(plan.walls[i].base_z for i in idx), 6),
                    "walls": [plan.walls[i].id for i in idx],
                    "bricks": int(sum(counts.get(plan.walls[i].id, 0) for i in idx))})
    return out


__all__ = ["cap_stacked", "storey_groups", "storeys_doc"]
