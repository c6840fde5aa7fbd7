"""Checks of a parsed plan: the structural ones that need no catalogue
(:func:`check_structure`: magnitudes, ids, wall lengths, openings inside their walls and
apart, near-linear) and those that need the materials catalogue (:func:`check_plan`). Each
raises :class:`kbts.errors.PlanError` with the offending field's JSON path. Lengths [m].
"""
from __future__ import annotations

import bisect
import heapq
from typing import TYPE_CHECKING, Any

from kbts.bond_bands import is_one_and_half, one_and_half_thickness
from kbts.errors import PlanError, did_you_mean
from kbts.spec_errors import _fmt_len
from kbts.spec_model import MAX_COORD, TOL_LENGTH, TOL_THICKNESS, Wall, WallPlan
from kbts.spec_units import _is_num
from kbts.site_floor import check_floor
from kbts.wall_tie_pairs import check_ties

if TYPE_CHECKING:  # pragma: no cover
    from kbts.catalog import Catalog

def _check_unique(ids: list[str], where: str, field: str = "id", what: str = "id", where_text: str = "") -> None:
    seen: dict[str, int] = {}
    for i, ident in enumerate(ids):
        if ident in seen:
            raise PlanError(
                f"duplicate {what} {ident!r}{where_text} (also at {where}[{seen[ident]}])",
                code="duplicate_id",
                path=f"{where}[{i}].{field}",
            )
        seen[ident] = i


def _check_magnitudes(doc: Any, units: str, path: str = "") -> None:
    """Every number of a dumped plan within :data:`MAX_COORD` (lengths [m], angles [rad])."""
    if isinstance(doc, dict):
        for k, v in doc.items():
            _check_magnitudes(v, units, f"{path}.{k}" if path else k)
    elif isinstance(doc, (list, tuple)):
        for i, v in enumerate(doc):
            _check_magnitudes(v, units, f"{path}[{i}]")
    elif _is_num(doc) and abs(doc) > MAX_COORD:
        angle = path.endswith("yaw") or path == "site.start[2]"
        size = f"{abs(doc):.6g} rad" if angle else _fmt_len(abs(doc), units)
        limit = f"{MAX_COORD:g} rad" if angle else f"{_fmt_len(MAX_COORD, units)} (1000 km)"
        raise PlanError(f"{size} is too large: numbers in a plan must stay within {limit}",
                        code="invalid_dimension", path=path)


def check_structure(plan: WallPlan) -> None:
    """Checks that need no catalogue: magnitudes, ids, wall lengths, openings inside walls
    and apart.

    Called by :func:`parse_plan`; call it yourself on a :class:`WallPlan` built in code.
    """
    u = plan.units
    # Openings are most of a big plan: their numbers (all >= 0) are checked at once, and only if
    # one is too large does the walk cover them too (to name the first, in document order).
    big_opening = any(max(o.offset, o.width, o.sill, o.head) > MAX_COORD for w in plan.walls for o in w.openings)
    exclude = None if big_opening else {"walls": {"__all__": {"openings"}}}
    _check_magnitudes(plan.model_dump(by_alias=True, include={"defaults", "site", "walls", "pallets"},
                                      exclude=exclude), u)
    _check_unique([w.id for w in plan.walls], "walls", what="wall id")
    if isinstance(plan.pallets, list):
        _check_unique([p.id for p in plan.pallets], "pallets", what="pallet id")
    _check_unique([o.id for o in plan.site.obstacles], "site.obstacles", what="obstacle id")
    check_floor(plan)
    for i, w in enumerate(plan.walls):
        wp = f"walls[{i}]"
        length = w.length
        if length <= TOL_LENGTH:
            raise PlanError(f"wall {w.id!r} has zero length: end equals start", code="zero_length_wall", path=f"{wp}.end")
        _check_unique([o.id for o in w.openings], f"{wp}.openings", what="opening id", where_text=f" in wall {w.id!r}")
        rects = []  # (offset, end, sill, head) [m] of each opening
        height = w.height
        for j, o in enumerate(w.openings):
            off, sill, head = o.offset, o.sill, o.head
            end = off + o.width
            rects.append((off, end, sill, head))
            if (off < length - TOL_LENGTH and end <= length + TOL_LENGTH and head > sill + TOL_LENGTH
                    and head <= height + TOL_LENGTH and (sill <= TOL_LENGTH or o.kind != "door")):
                continue  # the common case, without building the path
            op = f"{wp}.openings[{j}]"
            if off >= length - TOL_LENGTH:
                raise PlanError(
                    f"opening {o.id!r} starts at {_fmt_len(off, u)}, beyond the end of wall {w.id!r} "
                    f"({_fmt_len(length, u)} long)", code="opening_outside_wall", path=f"{op}.offset")
            if end > length + TOL_LENGTH:
                raise PlanError(
                    f"opening {o.id!r} runs past the end of wall {w.id!r}: offset + width = "
                    f"{_fmt_len(end, u)} > wall length {_fmt_len(length, u)}",
                    code="opening_outside_wall", path=f"{op}.width")
            if o.kind == "door" and sill > TOL_LENGTH:
                raise PlanError(f"door {o.id!r} must have sill 0 (got {_fmt_len(sill, u)})",
                                code="invalid_value", path=f"{op}.sill")
            if head <= sill + TOL_LENGTH:
                raise PlanError(
                    f"opening {o.id!r}: head {_fmt_len(head, u)} must be above sill {_fmt_len(sill, u)}",
                    code="invalid_dimension", path=f"{op}.head")
            if head > height + TOL_LENGTH:
                raise PlanError(
                    f"opening {o.id!r} reaches {_fmt_len(head, u)}, above the height of wall {w.id!r} "
                    f"({_fmt_len(height, u)})", code="opening_outside_wall", path=f"{op}.head")
        _check_overlaps(w, wp, u, rects)
    if any(w.ties is not None for w in plan.walls):
        check_ties(plan)


def _overlap(a: tuple[float, float, float, float], b: tuple[float, float, float, float]) -> float:
    """How far two openings ``(offset, end, sill, head)`` [m] overlap along the wall [m] if they
    also overlap in height, each by more than :data:`TOL_LENGTH`; else 0."""
    horiz = min(a[1], b[1]) - max(a[0], b[0])
    vert = min(a[3], b[3]) - max(a[2], b[2])
    return horiz if (horiz > TOL_LENGTH and vert > TOL_LENGTH) else 0.0


def _first_overlap(rects: list[tuple[float, float, float, float]], n: int) -> tuple[int, int] | None:
    """Some pair ``(j, k)`` of the first ``n`` rectangles ``(offset, end, sill, head)`` [m] that
    overlap by more than :data:`TOL_LENGTH` both ways (``j > k``), or None. Every rectangle must be
    taller than the tolerance (``head > sill + TOL_LENGTH``). O(n log n): a sweep along the
    wall (by offset) keeping the rectangles that reach past the sweep line in a list sorted by
    sill. Those all overlap each other along the wall, so (no overlap found yet) they overlap
    each other by at most the tolerance in height, and every one is taller than the tolerance
    (the head > sill check): none holds another, so sorted by sill they are sorted by head too,
    and a newcomer overlaps one of them iff it overlaps the nearest one below its head.
    """
    order = sorted(range(n), key=lambda i: rects[i][0])
    expiry: list[tuple[float, int]] = []  # (end, index) heap of the active rectangles
    sills: list[tuple[float, int]] = []  # (sill, index) of the active rectangles, sorted
    tol = TOL_LENGTH
    for i in order:
        off, end, sill, head = rects[i]
        if end - off <= tol:  # narrower than the tolerance: overlaps nothing along the wall
            continue
        while expiry and expiry[0][0] - off <= tol:  # no longer overlapping along the wall
            _, gone = heapq.heappop(expiry)
            del sills[bisect.bisect_left(sills, (rects[gone][2], gone))]
        pos = bisect.bisect_left(sills, (head - tol, -1))  # sills at or above head - tol: clear
        if pos:
            k = sills[pos - 1][1]
            if _overlap(rects[i], rects[k]):  # (its head reaches above our sill)
                return (max(i, k), min(i, k))
        bisect.insort(sills, (sill, i))
        heapq.heappush(expiry, (end, i))
    return None


def _check_overlaps(w: Wall, wp: str, u: str, rects: list[tuple[float, float, float, float]]) -> None:
    """No two openings of wall ``w`` overlap (both along the wall and in height, beyond
    :data:`TOL_LENGTH`). Near-linear; the error names the first opening (in the plan's order)
    that overlaps an earlier one, and the first such earlier one, as a pairwise scan would."""
    ops = w.openings
    if len(ops) < 2:
        return
    found = _first_overlap(rects, len(rects))
    if found is None:
        return
    # the shortest prefix holding an overlap ends with the opening to report (binary search;
    # a pair found in a prefix bounds it: the prefix up to the pair's later opening has it too)
    lo, hi, best = 2, found[0] + 1, found
    while lo < hi:
        mid = (lo + hi) // 2
        pair = _first_overlap(rects, mid)
        if pair is None:
            lo = mid + 1
        else:
            hi, best = pair[0] + 1, pair
    j = best[0]
    k = next((k for k in range(j) if _overlap(rects[j], rects[k])), best[1])
    o = ops[j]
    raise PlanError(
        f"opening {o.id!r} overlaps opening {ops[k].id!r} ({wp}.openings[{k}]) by "
        f"{_fmt_len(_overlap(rects[j], rects[k]), u)} along the wall", code="opening_overlap",
        path=f"{wp}.openings[{j}].offset")


def _min_cut(catalog, b, mortar: str) -> float:
    """The shortest piece of brick type ``b`` that may be cut [m]: its ``min_cut_fraction`` of its
    length, or the masonry rule ``min_cut_length`` of its family and mortar where longer. A wall
    shorter than one unit (a pier, a short return) is laid with cut units down to this."""
    from kbts.catalog.rules import resolve_masonry

    rule = resolve_masonry(catalog, b.id, mortar).value("min_cut_length", 0.0)
    return max(b.min_cut_fraction * b.length, float(rule or 0.0))


def _bond_fits(bond: str, thickness: float, brick_length: float, brick_width: float,
               joint: float = 0.0) -> tuple[bool, str, float]:
    """(fits, which dimension it needs, needed thickness [m]); English bond also fits a wall one
    and a half bricks thick (length + ``joint`` + width, :mod:`kbts.bond_bands`)."""
    if bond == "english" and is_one_and_half(bond, thickness, brick_length, brick_width, joint):
        return True, "the brick's length", brick_length
    if bond in ("english", "flemish", "header"):
        return abs(thickness - brick_length) <= TOL_THICKNESS, "the brick's length", brick_length
    return abs(thickness - brick_width) <= TOL_THICKNESS, "the brick's width", brick_width


def check_plan(plan: WallPlan, catalog: "Catalog") -> None:
    """Catalogue-dependent checks; raises :class:`PlanError` with the field's path.

    Unknown brick, mortar, pallet type (with a "did you mean"), a bond that does not fit the
    wall's thickness (English, Flemish and header bond need thickness = brick length;
    stretcher and stack bond need thickness = brick width, within 2 mm), a wall shorter than
    the brick's minimum cut (:func:`_min_cut`; a wall shorter than one brick is laid with cut
    units) or lower than one course, joints outside the mortar's range, and a given pallet
    whose brick no wall uses or whose type is stacked for another brick.
    """
    u = plan.units
    d = plan.defaults
    if d.brick is not None and d.brick not in catalog.bricks:
        raise PlanError(f"unknown brick type {d.brick!r}{did_you_mean(d.brick, catalog.bricks)}",
                        code="unknown_brick", path="defaults.brick")
    if d.mortar is not None and d.mortar not in catalog.mortars:
        raise PlanError(f"unknown mortar type {d.mortar!r}{did_you_mean(d.mortar, catalog.mortars)}",
                        code="unknown_mortar", path="defaults.mortar")
    for i, w in enumerate(plan.walls):
        wp = f"walls[{i}]"
        if w.brick not in catalog.bricks:
            raise PlanError(f"unknown brick type {w.brick!r}{did_you_mean(w.brick, catalog.bricks)}",
                            code="unknown_brick", path=f"{wp}.brick")
        if w.mortar not in catalog.mortars:
            raise PlanError(f"unknown mortar type {w.mortar!r}{did_you_mean(w.mortar, catalog.mortars)}",
                            code="unknown_mortar", path=f"{wp}.mortar")
        b = catalog.bricks[w.brick]
        m = catalog.mortars[w.mortar]
        fits, needs, needed = _bond_fits(w.bond, w.thickness, b.length, b.width, w.head_joint)
        if not fits:
            also = (f" or one and a half bricks ({_fmt_len(one_and_half_thickness(b.length, b.width, w.head_joint), u)})"
                    if w.bond == "english" else "")
            raise PlanError(
                f"{w.bond} bond with brick {b.id!r} needs a wall as thick as {needs} "
                f"({_fmt_len(needed, u)}){also}; wall {w.id!r} is {_fmt_len(w.thickness, u)} thick",
                code="bond_thickness", path=f"{wp}.bond")
        unit = b.width if w.bond == "header" else b.length
        shortest = min(unit, _min_cut(catalog, b, w.mortar))
        if w.length < shortest - TOL_LENGTH:
            raise PlanError(
                f"wall {w.id!r} is {_fmt_len(w.length, u)} long, shorter than the shortest piece that may be cut "
                f"({_fmt_len(shortest, u)}: the minimum cut of {b.id!r}, whose whole unit is {_fmt_len(unit, u)} "
                f"in {w.bond} bond)", code="wall_too_short", path=f"{wp}.end")
        if w.height < b.height + w.bed_joint - TOL_LENGTH:
            raise PlanError(
                f"wall {w.id!r} is {_fmt_len(w.height, u)} high, lower than one course "
                f"({_fmt_len(b.height + w.bed_joint, u)})", code="wall_too_low", path=f"{wp}.height")
        if not (m.bed_joint_min - TOL_LENGTH <= w.bed_joint <= m.bed_joint_max + TOL_LENGTH):
            raise PlanError(
                f"bed joint {_fmt_len(w.bed_joint, u)} is outside mortar {m.id!r}'s range "
                f"{_fmt_len(m.bed_joint_min, u)} to {_fmt_len(m.bed_joint_max, u)}",
                code="joint_out_of_range", path=f"{wp}.bed_joint")
        if not (m.head_joint_min - TOL_LENGTH <= w.head_joint <= m.head_joint_max + TOL_LENGTH):
            raise PlanError(
                f"head joint {_fmt_len(w.head_joint, u)} is outside mortar {m.id!r}'s range "
                f"{_fmt_len(m.head_joint_min, u)} to {_fmt_len(m.head_joint_max, u)}",
                code="joint_out_of_range", path=f"{wp}.head_joint")
    if any(w.ties is not None for w in plan.walls):
        check_ties(plan, catalog)  # leaves nearer than the catalogue's longest tie
    if isinstance(plan.pallets, list):
        for k, p in enumerate(plan.pallets):
            pp = f"pallets[{k}]"
            if p.type not in catalog.pallets:
                raise PlanError(f"unknown pallet type {p.type!r}{did_you_mean(p.type, catalog.pallets)}",
                                code="unknown_pallet_type", path=f"{pp}.type")
            if p.brick not in catalog.bricks:
                raise PlanError(f"unknown brick type {p.brick!r}{did_you_mean(p.brick, catalog.bricks)}",
                                code="unknown_brick", path=f"{pp}.brick")
            used = sorted({w.brick for w in plan.walls})
            if p.brick not in used:
                raise PlanError(f"pallet {p.id!r} holds brick {p.brick!r}, which no wall uses (walls use "
                                f"{', '.join(repr(b) for b in used)})", code="pallet_brick_unused", path=f"{pp}.brick")
            pt = catalog.pallets[p.type]
            if pt.brick is not None and pt.brick != p.brick:
                raise PlanError(
                    f"pallet type {pt.id!r} is stacked for brick {pt.brick!r}, not {p.brick!r}",
                    code="pallet_brick_mismatch", path=f"{pp}.brick")

