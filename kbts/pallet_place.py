"""Pallets on site: checking a given pallet list and placing auto pallets beside a stop
(:mod:`kbts.site` §5). Frames: site frame [m, rad]."""
from __future__ import annotations

import math

import numpy as np
import shapely

from kbts.errors import CatalogError
from kbts.reach import reach_matrix
from kbts.site_types import SiteError
from kbts.site_world import wall_footprint
from kbts.stack import PlacedPallet, slot_poses
from motion.site_map import Footprint, SiteMap

PALLET_GAP = 0.10  # [m] vehicle side to pallet deck; also pallet to pallet
PALLET_SIDE_GAPS = (PALLET_GAP, 0.30, 0.50)  # [m] tried vehicle side -> pallet deck gaps
PALLET_RINGS = (1.1, 1.3, 1.5, 1.7)  # [m] further pallet spots: centre distance from the arm axis
PALLET_RING_DIRECTIONS = 24


def _pallet_type_for(catalog, brick_id: str):
    exact = [p for p in catalog.pallets.values() if getattr(p, "brick", None) == brick_id]
    if exact:
        return sorted(exact, key=lambda p: p.id)[0]
    brick = catalog.brick(brick_id)
    generic = [p for p in catalog.pallets.values() if getattr(p, "brick", None) is None
               and p.slot_pitch_x >= (brick.length if p.brick_orientation == "length_x" else brick.width)
               and p.slot_pitch_y >= (brick.width if p.brick_orientation == "length_x" else brick.length)]
    if not generic:
        raise SiteError(f"no pallet type in the catalogue holds brick {brick_id!r}", code="no_pallet_type")
    return sorted(generic, key=lambda p: p.id)[0]


def validate_pallets(plan, catalog, brick_types: set[str]) -> list[PlacedPallet]:
    """Check a given pallet list: known type, the right brick, inside the boundary, no overlap
    with walls, obstacles or other pallets. Errors name the pallet (path ``pallets[i]``)."""
    out: list[PlacedPallet] = []
    walls = [(w.id, shapely.Polygon(wall_footprint(w, 0.0).polygon)) for w in plan.walls]
    obst = [(o.id, shapely.Polygon(o.polygon)) for o in plan.site.obstacles]
    boundary = shapely.Polygon(plan.site.boundary) if plan.site.boundary else None
    seen: list[tuple[str, shapely.Polygon]] = []
    for i, ps in enumerate(plan.pallets):
        path = f"pallets[{i}]"
        try:
            ptype = catalog.pallet(ps.type)
        except CatalogError as exc:
            raise SiteError(f"pallet {ps.id}: {exc.message}", code="unknown_pallet_type", path=f"{path}.type") from None
        try:
            catalog.brick(ps.brick)
        except CatalogError as exc:
            raise SiteError(f"pallet {ps.id}: {exc.message}", code="unknown_brick", path=f"{path}.brick") from None
        if getattr(ptype, "brick", None) not in (None, ps.brick):
            raise SiteError(f"pallet {ps.id}: type {ptype.id} is stacked with {ptype.brick}, not {ps.brick}",
                            code="wrong_brick", path=f"{path}.brick")
        if ps.brick not in brick_types:
            raise SiteError(f"pallet {ps.id}: brick {ps.brick} is not used by any wall "
                            f"(the walls use {', '.join(sorted(brick_types))})", code="wrong_brick", path=f"{path}.brick")
        pp = PlacedPallet(ps.id, ptype, ps.brick, float(ps.position[0]), float(ps.position[1]), float(ps.yaw))
        poly = shapely.Polygon(pp.footprint())
        if any(ps.id == sid for sid, _ in seen):
            raise SiteError(f"pallet {ps.id}: duplicate id", code="duplicate_pallet", path=f"{path}.id")
        if boundary is not None and not boundary.contains(poly):
            raise SiteError(f"pallet {ps.id} at ({pp.x:.3f}, {pp.y:.3f}) m lies outside the site boundary",
                            code="pallet_outside", path=f"{path}.position")
        for kind, items in (("wall", walls), ("obstacle", obst), ("pallet", seen)):
            for oid, opoly in items:
                if poly.intersection(opoly).area > 1e-9:
                    raise SiteError(f"pallet {ps.id} at ({pp.x:.3f}, {pp.y:.3f}) m overlaps {kind} {oid}",
                                    code="pallet_overlap", path=f"{path}.position")
        seen.append((ps.id, poly))
        out.append(pp)
    return out



def _place_pallet(k: int, brick_type: str, catalog, st_poses, st_side, footprint: Footprint,
                  base_map: SiteMap, pallets: list[PlacedPallet], arm, platform,
                  brick_height: float, number: int, drivable=None) -> tuple[PlacedPallet, bool]:
    """A new full pallet of ``brick_type`` beside station k (see the module docstring):
    inside the boundary, off every wall footprint (with margin) and obstacle, ``PALLET_GAP``
    from the pallets then on site and from the vehicle at stop k, every slot within the arm's
    reach from stop k, and ``drivable(pallet)`` (the drives into and out of stop k stay
    possible with it). Returns (pallet, True); when only the last condition fails everywhere,
    (pallet, False): it is set down after the vehicle has arrived and taken away before it
    leaves (the crew brings it; e.g. inside a room)."""
    ptype = _pallet_type_for(catalog, brick_type)
    x, y, yaw = st_poses[k]
    side = -st_side[k]  # away from the wall
    c, s = math.cos(yaw), math.sin(yaw)
    ax = platform.arm_base[0]
    spots = []
    for pyaw in (0.0, math.pi / 2):
        half_w = (ptype.width if pyaw == 0.0 else ptype.length) / 2
        half_l = (ptype.length if pyaw == 0.0 else ptype.width) / 2
        for gap in PALLET_SIDE_GAPS:
            lateral = side * (footprint.width / 2 + gap + half_w)
            for along in (ax, ax - half_l, ax + half_l, ax - 2 * half_l, ax + 2 * half_l):
                spots.append((along, lateral, pyaw))
        # in front of / behind the vehicle
        for sign in (1.0, -1.0):
            spots.append((sign * (footprint.length / 2 + PALLET_GAP + half_l), 0.0, pyaw))
    # then anywhere around the arm: rings about the arm axis, radial and tangential
    for r in PALLET_RINGS:
        for kk in range(PALLET_RING_DIRECTIONS):
            phi = 2 * math.pi * kk / PALLET_RING_DIRECTIONS
            for pyaw in (phi, phi + math.pi / 2):
                spots.append((ax + r * math.cos(phi), r * math.sin(phi), pyaw))
    boundary = shapely.Polygon(base_map.boundary) if base_map.boundary is not None else None
    others = [shapely.Polygon(p.footprint()).buffer(0.9 * PALLET_GAP) for p in pallets]
    statics = [shapely.Polygon(o.polygon) for o in base_map.objects.values() if o.kind != "boundary"]
    here = shapely.Polygon(footprint.corners(x, y, yaw)).buffer(0.9 * PALLET_GAP)

    def _slots_ok(cand: PlacedPallet) -> bool:
        slots = slot_poses(cand, brick_height, np.arange(cand.capacity))
        return bool(reach_matrix(arm, platform, st_poses[k:k + 1], slots)[0].all())

    why: dict[str, int] = {}
    fallback = None
    for along, lateral, pyaw in spots:
        px, py = x + c * along - s * lateral, y + s * along + c * lateral
        cand = PlacedPallet(f"P{number}", ptype, brick_type, float(px), float(py),
                            float(math.remainder(yaw + pyaw, 2 * math.pi)))
        poly = shapely.Polygon(cand.footprint())
        reason = None
        if boundary is not None and not boundary.contains(poly):
            reason = "outside the boundary"
        elif any(poly.intersects(o) for o in statics):
            reason = "on a wall or obstacle"
        elif any(poly.intersects(o) for o in others):
            reason = "on another pallet"
        elif poly.intersects(here):
            reason = "on the station"
        elif not _slots_ok(cand):
            reason = "slots out of reach"
        elif drivable is not None and not drivable(cand):
            reason = "blocking a drive between stations"
            if fallback is None:
                fallback = cand
        if reason is None:
            return cand, True
        why[reason] = why.get(reason, 0) + 1
    if fallback is not None:
        return fallback, False
    raise SiteError(f"no free spot for a pallet of {brick_type} within reach of the station at "
                    f"({x:.2f}, {y:.2f}) m; tried {len(spots)} spots: "
                    + ", ".join(f"{v} {k}" for k, v in why.items()), code="no_pallet_spot")
