"""Turns of a route (:mod:`motion.route`): where the vehicle can turn on the spot
(:func:`turn_free_zone`, :func:`turn_zone`), the free configuration-space components per yaw
(:class:`_FreeSpace`), and routes that turn once between two legs (:func:`_intermediate_turn`)
or twice by way of a third yaw (:func:`_two_turns`). Each leg is planned by
:func:`motion.route_legs._plan_leg`. Site frame, [m], [rad].
"""
from __future__ import annotations

import math
from typing import Sequence

import numpy as np

from motion.angles import wrap_angle
from motion.route_legs import _plan_leg
from motion.site_map import SiteMap

TURN_RADII = (0.5, 1.0, 1.5, 2.0, 3.0, 4.0)  # [m] where an intermediate turn is tried
TURN_DIRECTIONS = 16


class _FreeSpace:
    """Free configuration-space components per yaw (exact, from motion.visibility's
    C-obstacles; shapely), computed lazily and cached for one plan_route call."""

    def __init__(self, site: SiteMap) -> None:
        self.site = site
        self._comps: dict[float, list] = {}
        self._rot = None

    def components(self, yaw: float) -> list:
        key = round(float(np.remainder(yaw, math.pi)), 9)  # the footprint is symmetric under pi
        if key not in self._comps:
            self._comps[key] = _components(self.site, yaw)
        return self._comps[key]

    def component_of(self, p, yaw: float):
        import shapely

        pt = shapely.Point(p[0], p[1])
        return next((c for c in self.components(yaw) if c.covers(pt)), None)

    def turn_free(self):
        if self._rot is None:
            self._rot = turn_free_zone(self.site)
        return self._rot


def _intermediate_turn(site: SiteMap, s: np.ndarray, g: np.ndarray, time_limit: float, restarts: int,
                       refine: str, seed: int | None, stats: dict, free: "_FreeSpace | None" = None) -> list:
    """Routes that turn on the spot at a free point X between two legs: X lies in s's free
    component at s's yaw and in g's at g's yaw (exact component test, so no leg handed to OMPL
    is disconnected) and the turn there is free. Points near s or g with the shortest
    straight-line detour are tried first, then the points of the whole turn zone nearest to s,
    g and the line between them."""
    import shapely
    from shapely.ops import nearest_points

    free = free or _FreeSpace(site)
    ys, yg = float(s[2]), float(g[2])
    cs, cg = free.component_of(s, ys), free.component_of(g, yg)
    if cs is None or cg is None:
        return []
    both = cs.intersection(cg)
    if both.is_empty:
        return []
    pts = []
    for centre in (s, g):
        for r in TURN_RADII:
            for k in range(TURN_DIRECTIONS):
                a = 2 * math.pi * k / TURN_DIRECTIONS
                pts.append((centre[0] + r * math.cos(a), centre[1] + r * math.sin(a)))
    pts = np.array(pts)
    inside = shapely.contains_xy(both, pts[:, 0], pts[:, 1])
    pts = pts[inside]
    detour = np.linalg.norm(pts - s[:2], axis=1) + np.linalg.norm(pts - g[:2], axis=1)
    cands = [pts[i] for i in np.argsort(detour, kind="stable")]  # (equal detours: in the order made, on any machine)
    zone = both.intersection(free.turn_free())
    if not zone.is_empty:
        inner = zone.buffer(-0.05)
        zone = inner if not inner.is_empty else zone
        for ref in (shapely.Point(s[0], s[1]), shapely.Point(g[0], g[1]), shapely.LineString([s[:2], g[:2]])):
            cands.append(np.array(nearest_points(zone, ref)[0].coords[0]))
    out = []
    tried = 0
    for x in cands:
        if site.collides(x[0], x[1], ys) or site.collides(x[0], x[1], yg):
            continue
        if not site.rotation_free(x[0], x[1], ys, yg):
            continue
        tried += 1
        l1 = _plan_leg(site, s[:2], x, ys, time_limit, restarts, refine, seed, stats, free)
        l2 = _plan_leg(site, x, g[:2], yg, time_limit, restarts, refine, seed, stats, free) if l1 else None
        if l1 and l2:
            out.append(([(l1[0], ys), (l2[0], yg)], "turn-between:" + "+".join(sorted({l1[1], l2[1]})),
                        l1[2] + l2[2]))
            if len(out) >= 2:
                break
        if tried >= 4:
            break
    return out


def _frame(site: SiteMap):
    import shapely

    xmin, ymin, xmax, ymax = site.bounds
    return shapely.box(xmin - 10, ymin - 10, xmax + 10, ymax + 10)


def _components(site: SiteMap, yaw: float) -> list:
    """Connected components (shapely polygons) of the free configuration space at ``yaw``."""
    import shapely

    from motion.visibility import c_obstacle_polygons

    key = (geometry_key(site), float(yaw))  # kept across maps of the same geometry
    comps = _COMPONENTS.get(key)
    if comps is None:
        obst = shapely.union_all(c_obstacle_polygons(site, float(yaw)))
        free = _frame(site).difference(obst)
        comps = [c for c in getattr(free, "geoms", [free]) if c.area > 0]
        if len(_COMPONENTS) >= GEOMETRY_MEMO:
            del _COMPONENTS[next(iter(_COMPONENTS))]
        _COMPONENTS[key] = comps
    return comps


GEOMETRY_MEMO = 256  # turn zones kept across maps by their geometry (geometry_key)
_ZONES: dict = {}  # geometry_key -> turn_free_zone
_COMPONENTS: dict = {}  # (geometry_key, yaw) -> _components


def geometry_key(site: SiteMap) -> tuple:
    """What a map's free space is a function of: its convex pieces' polygons in order, its
    bounds and the footprint (not the objects' ids, kinds or heights). Equal keys, equal free
    space, turn zone and C-obstacles: maps of different worlds as built often have the same
    pieces (a wall's footprint is that of its laid stretch, whatever its height). Kept on
    the map (a map does not change once built)."""
    key = site.__dict__.get("_geometry_key")
    if key is None:
        key = site.__dict__["_geometry_key"] = (
            tuple((pc.polygon.tobytes(), pc.polygon.shape) for pc in site.pieces), tuple(site.bounds),
            tuple(site.footprint.half_extents), float(site.footprint.radius))
    return key


PIECE_MEMO = 20_000  # pieces' shapely polygons kept by their vertices (_piece_polygons)
_PIECES: dict = {}


def _piece_polygons(site: SiteMap) -> list:
    """A shapely polygon per convex piece of ``site``, each made once per vertex array (maps of
    the worlds as built share most pieces; shapely geometries do not change, so they may share
    the polygon too: the same vertices, the same polygon)."""
    import shapely

    out = []
    for pc in site.pieces:
        key = (pc.polygon.tobytes(), pc.polygon.shape)
        poly = _PIECES.get(key)
        if poly is None:
            if len(_PIECES) >= PIECE_MEMO:
                _PIECES.clear()
            poly = _PIECES[key] = shapely.Polygon(pc.polygon)
        out.append(poly)
    return out


def turn_free_zone(site: SiteMap):
    """Points (a shapely geometry) where a turn on the spot is free: the footprint's
    circumscribed disc, 1 cm larger, touches nothing (conservative). The zone this module's
    turns are planned in (and :func:`kbts.site_world.connected_to` counts on). Worked out once
    per map geometry (:func:`geometry_key`; the buffered union is costly)."""
    import shapely

    zone = site.__dict__.get("_turn_free_zone")
    if zone is None:
        key = geometry_key(site)
        zone = _ZONES.get(key)
        if zone is None:
            raw = shapely.union_all(_piece_polygons(site))
            frame = _frame(site)
            zone = frame.difference(raw.buffer(site.footprint.radius + 0.01)) if not raw.is_empty else frame
            if len(_ZONES) >= GEOMETRY_MEMO:
                del _ZONES[next(iter(_ZONES))]
            _ZONES[key] = zone
        site.__dict__["_turn_free_zone"] = zone
    return zone


def _two_turns(site: SiteMap, s: np.ndarray, g: np.ndarray, time_limit: float, restarts: int,
               refine: str, seed: int | None, stats: dict, free: "_FreeSpace | None" = None,
               via_yaws: Sequence[float] = ()) -> list:
    """Routes with two turns: s's yaw -> an intermediate yaw psi at X1, psi -> g's yaw at X2
    (when no single turn point connects s's and g's free components); psi from ``via_yaws``
    first, then a few fixed ones."""
    import shapely
    from shapely.ops import nearest_points

    free = free or _FreeSpace(site)
    ys, yg = float(s[2]), float(g[2])
    pt_s, pt_g = shapely.Point(s[0], s[1]), shapely.Point(g[0], g[1])
    cs, cg = free.component_of(s, ys), free.component_of(g, yg)
    if cs is None or cg is None:
        return []
    rot = free.turn_free()
    z1, z2 = cs.intersection(rot), cg.intersection(rot)
    if z1.is_empty or z2.is_empty:
        return []
    out = []
    for psi in (*via_yaws, ys + math.pi / 2, yg + math.pi / 2, 0.0, math.pi / 2, math.pi / 4, -math.pi / 4):
        psi = float(wrap_angle(psi))
        for comp in free.components(psi):
            a1, a2 = comp.intersection(z1), comp.intersection(z2)
            if a1.is_empty or a2.is_empty:
                continue
            a1 = a1.buffer(-0.05) if not a1.buffer(-0.05).is_empty else a1
            a2 = a2.buffer(-0.05) if not a2.buffer(-0.05).is_empty else a2
            x1 = np.array(nearest_points(a1, pt_s)[0].coords[0])
            x2 = np.array(nearest_points(a2, pt_g)[0].coords[0])
            if not (site.rotation_free(x1[0], x1[1], ys, psi) and site.rotation_free(x2[0], x2[1], psi, yg)):
                continue
            legs = []
            for a, b, yaw in ((s[:2], x1, ys), (x1, x2, psi), (x2, g[:2], yg)):
                leg = _plan_leg(site, a, b, yaw, time_limit, restarts, refine, seed, stats, free)
                if leg is None:
                    break
                legs.append((leg[0], yaw, leg[1], leg[2]))
            if len(legs) == 3:
                out.append(([(p, y) for p, y, _, _ in legs], "two-turns:" + "+".join(sorted({m for *_, m, _ in legs})),
                            sum(o for *_, o in legs)))
                return out
    return out


def turn_zone(site: SiteMap, s: Sequence[float], g: Sequence[float]):
    """Where the vehicle can turn from s's yaw to g's yaw: points in s's free component at
    s's yaw and in g's at g's yaw whose circumscribed disc (the turn's swept area,
    conservative) touches nothing. A shapely geometry (possibly empty), None if s or g is not
    free. Built from the exact C-obstacles of :mod:`motion.visibility`."""
    import shapely

    from motion.visibility import c_obstacle_polygons

    xmin, ymin, xmax, ymax = site.bounds
    frame = shapely.box(xmin - 10, ymin - 10, xmax + 10, ymax + 10)

    def component(pose):
        obst = shapely.union_all(c_obstacle_polygons(site, float(pose[2])))
        free = frame.difference(obst)
        pt = shapely.Point(pose[0], pose[1])
        return next((c for c in getattr(free, "geoms", [free]) if c.covers(pt)), None)

    cs, cg = component(s), component(g)
    if cs is None or cg is None:
        return None
    raw = shapely.union_all([shapely.Polygon(pc.polygon) for pc in site.pieces])
    rot_free = frame.difference(raw.buffer(site.footprint.radius + 0.01)) if not raw.is_empty else frame
    return cs.intersection(cg).intersection(rot_free)
