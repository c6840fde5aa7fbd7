"""The floor the vehicle stands on: the site's ground, or an upper storey's slab.

A plan is built from one floor. On the site's ground (z = 0) the vehicle drives inside the
site's ``boundary``. The walls of an upper storey stand on a slab: the vehicle is lifted onto it
and builds from there, so its wheels, arm base, laser, pallets and reflector posts stand at the
slab's level, and it must not drive off the slab's edge. ``site.floor`` of a plan says so
(``{"z": level, "outline": [[x, y], ...]}``, docs/plan-format.md); the IFC importer writes it
when a storey is imported on its own (:mod:`kbts.importers.ifc_floor`: the level from the walls'
base on the storey, the outline from the ``IfcSlab`` bodies there). Without it:

- the walls' lowest base at least ``AUTO_RISE`` above the ground: they stand on a floor at that
  level (a storey planned on its own), outlined by the outer hull of the walls
  (:func:`walls_outline`);
- else the site's ground (z = 0, the site's ``boundary``), as before.

:func:`resolve_floor` gives the :class:`SiteFloor`; :func:`plan_on_floor` the plan the site
planner works on (``site.floor`` set, ``site.boundary`` the floor's outline); :func:`check_floor`
refuses a floor the walls do not stand on, naming the field (``site.floor.z``,
``site.floor.outline``). Lengths [m], site frame (z up).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import shapely

from kbts.errors import PlanError

AUTO_RISE = 1.0  # [m] walls whose lowest base is this far above the ground stand on a floor (a storey)
FLOOR_TOL = 0.05  # [m] a wall's base may lie this far below its floor (screed, a levelling bed)
OUTLINE_TOL = 0.05  # [m] a wall's centre line may reach this far past the floor's edge (beyond half its thickness)
MIN_ENCLOSED = 1.5  # a walls' hull enclosing less than this times their own footprint encloses nothing


@dataclass(frozen=True)
class SiteFloor:
    """``z`` [m] the floor's level; ``outline`` (N, 2) [m] the polygon the vehicle stays inside
    (None: unbounded or the site's boundary); ``source``: "ground", "plan" (``site.floor``) or
    "walls" (the walls' base and hull)."""

    z: float
    outline: np.ndarray | None
    source: str

    @property
    def raised(self) -> bool:
        """The vehicle stands on a floor of its own (not the site's ground, or outlined)."""
        return self.source != "ground" and (self.z != 0 or self.outline is not None)

    def to_json(self) -> dict:
        """The output document's ``floor``: level [m], outline [m], where they come from."""
        return {"z": round(float(self.z), 6), "source": self.source,
                "outline": None if self.outline is None else np.round(self.outline, 6).tolist()}


def _footprints(plan) -> list:
    out = []
    for w in plan.walls:
        ux, uy = w.direction
        h = w.thickness / 2
        out.append(shapely.LineString([(w.start[0] - ux * h, w.start[1] - uy * h),
                                       (w.end[0] + ux * h, w.end[1] + uy * h)]).buffer(h, cap_style="flat",
                                                                                         join_style="mitre"))
    return out


def walls_outline(plan) -> np.ndarray:
    """(N, 2) [m] the outer hull of the walls: their footprints' union with what they enclose
    (the rooms); where they enclose nothing (an open run of walls), their convex hull."""
    feet = _footprints(plan)
    union = shapely.union_all(feet)
    parts = [shapely.Polygon(g.exterior) for g in getattr(union, "geoms", [union]) if g.area > 0]
    filled = shapely.union_all(parts) if parts else union
    if isinstance(filled, shapely.Polygon) and filled.area >= MIN_ENCLOSED * union.area:
        poly = filled
    else:
        poly = union.convex_hull
    poly = shapely.simplify(poly, 1e-4)
    return np.asarray(poly.exterior.coords, float)[:-1]


def resolve_floor(plan) -> SiteFloor:
    """The floor the vehicle builds ``plan`` from (module docstring)."""
    f = plan.site.floor
    if f is not None:
        if f.outline is not None:
            return SiteFloor(float(f.z), np.asarray(f.outline, float), "plan")
        # a raised floor without its edge: the walls' hull (the vehicle must not drive off it)
        return SiteFloor(float(f.z), walls_outline(plan) if f.z != 0 else None, "plan")
    base = min(w.base_z for w in plan.walls)
    if base >= AUTO_RISE:
        return SiteFloor(float(base), walls_outline(plan), "walls")
    return SiteFloor(0.0, None, "ground")


def plan_on_floor(plan, floor: SiteFloor | None = None):
    """``plan`` as the site planner takes it: ``site.floor`` the resolved floor and, on a raised
    floor, ``site.boundary`` its outline (the vehicle must not drive off the slab). The same
    plan on the ground."""
    from kbts.spec_model import Floor

    floor = resolve_floor(plan) if floor is None else floor
    if not floor.raised:
        return plan
    outline = None if floor.outline is None else [tuple(float(v) for v in p) for p in floor.outline]
    site = plan.site.model_copy(update={"floor": Floor(z=float(floor.z), outline=outline),
                                        "boundary": outline if outline is not None else plan.site.boundary})
    return plan.model_copy(update={"site": site})


def floor_level(plan) -> float:
    """[m] the level of ``plan.site.floor`` (0: the ground); the site planner's plan has it
    resolved (:func:`plan_on_floor`)."""
    f = plan.site.floor
    return 0.0 if f is None else float(f.z)


def check_floor(plan) -> None:
    """``site.floor`` of ``plan`` against its walls: the outline a simple polygon of some area,
    every wall standing on the floor (its base no more than ``FLOOR_TOL`` below it) and inside
    its outline (the centre line within half the thickness and ``OUTLINE_TOL`` of it). Raises
    :class:`kbts.errors.PlanError` naming ``site.floor.z`` or ``site.floor.outline``."""
    f = plan.site.floor
    if f is None:
        return
    z = float(f.z)
    low = min(plan.walls, key=lambda w: w.base_z)
    if low.base_z < z - FLOOR_TOL:
        raise PlanError(f"the floor at {z:.3f} m is above wall {low.id!r}, whose base is at {low.base_z:.3f} m: "
                        "the vehicle's floor must be the one the walls stand on (at or below their bases)",
                        code="invalid_value", path="site.floor.z")
    if f.outline is None:
        return
    poly = shapely.Polygon(f.outline)
    if not poly.is_valid or poly.area <= 1e-6:
        raise PlanError("the floor's outline must be a simple polygon with an area (its edges may not cross)",
                        code="invalid_value", path="site.floor.outline")
    for i, w in enumerate(plan.walls):
        zone = poly.buffer(w.thickness / 2 + OUTLINE_TOL, join_style="mitre")
        for end, pt in (("start", w.start), ("end", w.end)):
            if not zone.covers(shapely.Point(pt)):
                raise PlanError(f"wall {w.id!r} ({end} ({pt[0]:.3f}, {pt[1]:.3f}) m) stands outside the floor's "
                                "outline: the outline is the edge of the slab the walls stand on",
                                code="invalid_value", path="site.floor.outline")


__all__ = ["AUTO_RISE", "SiteFloor", "check_floor", "floor_level", "plan_on_floor", "resolve_floor", "walls_outline"]
