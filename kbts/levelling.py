"""Levelling courses: a wall another stands on reaches it with units cut to height.

A storey height is rarely whole courses (FZK-Haus: 2.7 m of 250 mm courses). Where a wall
stands on another (:func:`kbts.storeys.cap_stacked` finds them), the lower wall's whole
courses stop short of the upper wall's base by a strip less than one course. A bricklayer
finishes such a wall with a *levelling course* (rule ``levelling-course``, parameter
``levelling_course_min_height``): the last course's units cut to the height left, so the wall
reaches the wall (or slab) on it. No unit is cut lower than the rule's minimum: where the
strip is thinner than that plus a bed joint, the last two (or more) courses share the strip
and the height of the courses they replace, all cut alike (:func:`choose`).

:func:`choose` decides the courses and their cut height before the layout (the wall is then
laid with those courses at full height, so its bond, junctions and build order are those of
whole courses); :func:`apply` cuts the laid units of those courses to reach the top exactly,
from where the layout put them (the gauge rod may have moved them a few mm), and lists them in
the quantities' cut list (``cuts.heights_mm``) and the masonry report (``masonry.levelling``).

Heights [m] above the wall's ``base_z`` unless said otherwise; z up, site frame.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np
from pydantic import Field

from kbts.spec_model import Wall

EPS = 1e-9


class LevelledWall(Wall):
    """A plan wall that must reach its ``height`` exactly: laid with ``courses`` courses (the
    whole courses and the levelling course(s) above them, :func:`kbts.run_context.n_courses`),
    the last cut by :func:`apply`. Only inside the pipeline; never read from a plan file."""

    courses: int = Field(ge=1)

    def plain(self) -> Wall:
        return Wall(**self.model_dump(exclude={"courses"}))


@dataclass(frozen=True)
class Levelling:
    """The levelling of one wall: ``courses`` (1-based, the last one or two) are cut so the
    wall's top is ``top`` [m above base_z], the base of wall ``above`` standing on it; ``unit``:
    the planned cut height of their units [m]; ``rule``: the rule's id."""

    wall: str
    top: float
    courses: tuple[int, ...]
    unit: float
    rule: str
    above: str
    min_height: float = 0.0  # [m] the rule's lowest cut unit

    @property
    def n_courses(self) -> int:
        return self.courses[-1]


def choose(top: float, pitch: float, h: float, bed: float, min_height: float) -> tuple[tuple[int, ...], float] | None:
    """The courses to cut and their unit height [m] for a wall of courses ``pitch`` apart (``h``
    unit height, ``bed`` bed joint) that must end at ``top`` [m above base]: with n whole
    courses under the top, ``((n + 1,), top - n pitch - bed)``, a levelling course; where that
    unit would be lower than ``min_height``, the last k courses share the strip and k - 1
    courses' height, all cut alike (the fewest k that gives units of ``min_height``): ``((n - k
    + 2, ..., n + 1), ((k - 1) pitch + strip) / k - bed)``. None when the top is whole courses
    (nothing to level) or no cut unit fits (a wall too low)."""
    n = int(math.floor(top / pitch + 1e-9))
    strip = top - n * pitch
    if strip < 1e-6:
        return None
    for k in range(1, n + 2):
        unit = ((k - 1) * pitch + strip) / k - bed
        if unit >= min_height - EPS:
            return tuple(range(n - k + 2, n + 2)), min(unit, h)
    return None


def apply(layout, plan, levelling: list[Levelling], catalog):
    """``(layout, warnings)``: ``layout`` with the units of each levelling's courses cut to
    reach its top (z and height of those bricks), the built heights, the quantities (mass,
    mortar, ``cuts.count`` and ``cuts.heights_mm``) and ``masonry.levelling`` and
    ``masonry.rules`` updated. Where the layout's gauge rod set the courses below higher than
    planned, more of the top courses share the height left (so no unit is cut below the rule's
    minimum). A lintel that reaches into a levelled course is not cut: the wall is then left
    with its whole courses and warned (the lintel belongs under the levelling course)."""
    if not levelling:
        return layout, []
    t = layout.bricks
    walls = {w.id: w for w in plan.walls}
    z = np.array(t.z, dtype=float)
    hgt = np.array(t.height, dtype=float)
    wall = np.asarray(t.wall)
    course = np.asarray(t.course)
    warnings: list[str] = []
    report: list[dict] = []
    built = dict(layout.built_height)
    cut_heights: dict[str, int] = {}
    n_cut = 0
    d_mass = d_mortar = 0.0
    for lv in levelling:
        w = walls[lv.wall]
        top = w.base_z + lv.top
        h_unit = catalog.brick(w.brick).height
        # the courses cut as planned, or more of the top ones where the gauge rod set the
        # courses below higher than planned (each unit at least the rule's minimum): from where
        # the layout put the first of them
        pick = None
        for k in range(len(lv.courses), lv.n_courses + 1):
            ks = list(range(lv.n_courses - k + 1, lv.n_courses + 1))
            first = np.flatnonzero((wall == lv.wall) & (course == ks[0]))
            if not len(first):
                break
            under = float(np.min(z[first] - hgt[first] / 2))
            u = (top - under - (k - 1) * w.bed_joint) / k  # each unit, each course above the first on its joint
            if u > h_unit + 1e-9:
                break  # the courses end lower than planned: whole units leave a gap (warned)
            if u >= lv.min_height - 1e-9:
                pick = (ks, u, under)
                break
        if pick is None:
            warnings.append(f"wall {lv.wall!r}: its courses as laid leave no levelling course of units "
                            f"{lv.min_height * 1e3:.0f} mm to {h_unit * 1e3:.0f} mm high under wall {lv.above!r}: "
                            "its top courses are laid whole")
            continue
        ks, u, under = pick
        blocked = [lt.id for lt in layout.lintels if lt.wall == lv.wall and lt.course + lt.courses - 1 >= ks[0]]
        if blocked:  # (cap_stacked leaves such walls whole; the gauge rod can move a lintel up a course)
            warnings.append(f"wall {lv.wall!r}: lintel(s) {', '.join(map(repr, blocked))} reach into the levelling "
                            f"course {ks[0]} under wall {lv.above!r}: not levelled (the lintel belongs under it)")
            continue
        sel = [np.flatnonzero((wall == lv.wall) & (course == k)) for k in ks]
        heights = [u] * len(ks)
        unders = [under + c * (u + w.bed_joint) for c in range(len(ks))]
        b = catalog.brick(w.brick)
        sizes = []
        for s, hn, zb in zip(sel, heights, unders):
            if not len(s):
                continue
            full = hgt[s].copy()
            hgt[s] = hn
            z[s] = zb + hn / 2
            frac = np.asarray(t.along)[s] * np.asarray(t.across)[s] / (b.length * b.width)
            d_mass -= float(b.mass * np.sum(frac * (1 - hn / full)))
            d_mortar += float(np.sum(w.head_joint * np.asarray(t.across)[s] * (hn - full)))
            key = f"{round(hn * 1e3, 1):g}"
            cut_heights[key] = cut_heights.get(key, 0) + len(s)
            n_cut += int(np.sum(np.asarray(t.kind)[s] != _cut_code()))  # a unit cut in length is on the list already
            sizes.append(round(hn * 1e3, 1))
        built[lv.wall] = round(lv.top, 6)
        report.append({"wall": lv.wall, "above": lv.above, "rule": lv.rule, "courses": ks,
                       "unit_height_mm": sizes, "units": int(sum(len(s) for s in sel)), "top": round(lv.top, 6)})
    if not report:
        return layout, warnings
    q = dict(layout.quantities)
    cuts = dict(q.get("cuts", {}))
    cuts["count"] = int(cuts.get("count", 0)) + n_cut
    hm = dict(cuts.get("heights_mm", {}))
    for k, v in cut_heights.items():
        hm[k] = hm.get(k, 0) + v
    cuts["heights_mm"] = dict(sorted(hm.items(), key=lambda kv: float(kv[0])))
    q["cuts"] = cuts
    rho = _mortar_density(plan, catalog)
    if "mortar_m3" in q:
        q["mortar_m3"] = round(q["mortar_m3"] + d_mortar, 6)
    if "mass_kg" in q:
        q["mass_kg"] = round(q["mass_kg"] + d_mass + d_mortar * rho, 3)
    if "mass_breakdown_kg" in q:
        mb = dict(q["mass_breakdown_kg"])
        mb["bricks"] = round(mb.get("bricks", 0.0) + d_mass, 3)
        if "mortar" in mb:
            mb["mortar"] = round(mb["mortar"] + d_mortar * rho, 3)
        q["mass_breakdown_kg"] = mb
    masonry = dict(layout.masonry)
    masonry["levelling"] = report
    masonry["rules"] = sorted(set(masonry.get("rules", [])) | {r["rule"] for r in report})
    infos = [replace(wi, built_height=built[wi.id]) if wi.id in built and any(r["wall"] == wi.id for r in report)
             else wi for wi in layout.walls]
    bricks = replace(t, z=z, height=hgt)
    return replace(layout, bricks=bricks, quantities=q, built_height=built, masonry=masonry, walls=infos), warnings


def _cut_code() -> int:
    from kbts.bond import KIND_CODE

    return KIND_CODE["cut"]


def _mortar_density(plan, catalog) -> float:
    from kbts.errors import CatalogError

    vals = []
    for w in plan.walls:
        try:
            vals.append(catalog.mortar(w.mortar).density)
        except CatalogError:
            vals.append(0.0)
    return float(np.mean(vals)) if vals else 0.0


__all__ = ["LevelledWall", "Levelling", "apply", "choose"]
