"""The vehicle's world during the build: wall footprints as built, static objects, and which
poses the vehicle can drive to (:mod:`kbts.site` §1). Frames: site frame [m, rad]."""
from __future__ import annotations

import math

import numpy as np
import shapely

from motion.site_map import SiteMap, SiteObject, obstacle_object, wall_object

WALL_MARGIN = 0.10  # [m] the vehicle keeps this from a wall's footprint


def wall_footprint(wall, margin: float) -> SiteObject:
    """A wall's footprint for the vehicle: centre line extended by half the thickness at both
    ends (corner bonds), inflated by ``margin`` [m]."""
    ux, uy = wall.direction
    h = wall.thickness / 2
    start = (wall.start[0] - ux * h, wall.start[1] - uy * h)
    end = (wall.end[0] + ux * h, wall.end[1] + uy * h)
    return wall_object(wall.id, start, end, wall.thickness, margin, wall.base_z + wall.height)


def static_objects(plan, margin: float = WALL_MARGIN) -> list[SiteObject]:
    """Walls (inflated) and the site's obstacles."""
    objs = [wall_footprint(w, margin) for w in plan.walls]
    objs += [obstacle_object(o.id, o.polygon, o.height) for o in plan.site.obstacles]
    return objs


def _free_components(site: SiteMap, yaw: float, frame) -> list:
    from motion.visibility import c_obstacles

    obst = shapely.union_all([shapely.Polygon(p) for p in c_obstacles(site, yaw)])
    free = frame.difference(obst)
    return [g for g in getattr(free, "geoms", [free]) if g.area > 0]


def connected_to(site: SiteMap, ref: np.ndarray, poses: np.ndarray) -> np.ndarray:
    """(M,) bool: can the vehicle drive from ``ref`` (x, y, yaw) to each pose (x, y, yaw)?

    Straight drives keep the yaw, turns happen on the spot. At a fixed yaw the free
    configuration space is the plane minus the C-obstacles of :mod:`motion.visibility`; a pose
    at the same yaw (mod pi: the footprint is symmetric) is reachable when it lies in ref's
    component; at another yaw, when its component and ref's share a point where a turn on the
    spot is free (the footprint's circumscribed disc touches nothing: conservative)."""
    out = np.zeros(len(poses), bool)
    if len(poses) == 0:
        return out
    xmin, ymin, xmax, ymax = site.bounds
    frame = shapely.box(xmin - 10, ymin - 10, xmax + 10, ymax + 10)
    ref_yaw = float(ref[2]) if len(ref) > 2 else float(poses[0, 2])
    pt = shapely.Point(ref[0], ref[1])
    comp_ref = next((g for g in _free_components(site, ref_yaw, frame) if g.covers(pt)), None)
    if comp_ref is None:
        return out
    rot_zone = None
    keys = np.round(np.remainder(poses[:, 2], math.pi), 9)
    for key in np.unique(keys):
        m = keys == key
        yaw = float(poses[np.flatnonzero(m)[0], 2])
        if abs(math.remainder(yaw - ref_yaw, math.pi)) < 1e-9:
            good = [comp_ref]
        else:
            if rot_zone is None:
                raw = shapely.union_all([shapely.Polygon(pc.polygon) for pc in site.pieces])
                rot_free = frame.difference(raw.buffer(site.footprint.radius)) if not raw.is_empty else frame
                rot_zone = comp_ref.intersection(rot_free)
            if rot_zone.is_empty:
                continue
            good = [g for g in _free_components(site, yaw, frame) if g.intersects(rot_zone)]
        for g in good:
            out[m] |= shapely.contains_xy(g, poses[m, 0], poses[m, 1])
    return out


def built_walls(plan, layout, laid: np.ndarray, margin: float = WALL_MARGIN) -> list[SiteObject]:
    """The walls as far as they are built: per wall, the along-wall intervals covered by laid
    bricks (any course) as footprints inflated by ``margin`` [m] (ids: the wall id, then
    ``<id>#2``, ...). Unbuilt stretches are free for the vehicle."""
    b = layout.bricks
    out: list[SiteObject] = []
    for w in plan.walls:
        m = laid & (b.wall == w.id)
        if not m.any():
            continue
        ux, uy = w.direction
        a = (b.x[m] - w.start[0]) * ux + (b.y[m] - w.start[1]) * uy
        half = np.maximum(b.along[m], b.across[m]) / 2
        iv = sorted(zip(a - half, a + half))
        merged = [list(iv[0])]
        for lo, hi in iv[1:]:
            if lo <= merged[-1][1] + 1e-3:
                merged[-1][1] = max(merged[-1][1], hi)
            else:
                merged.append([lo, hi])
        top = float(np.max(b.z[m] + b.height[m] / 2))  # [m] as built so far
        for k, (lo, hi) in enumerate(merged):
            p0 = (w.start[0] + ux * lo, w.start[1] + uy * lo)
            p1 = (w.start[0] + ux * hi, w.start[1] + uy * hi)
            out.append(wall_object(w.id if k == 0 else f"{w.id}#{k + 1}", p0, p1, w.thickness, margin, top))
    return out



def wall_occluders(plan, layout, laid: np.ndarray) -> list:
    """The walls as built (``laid`` bricks) as laser occluders (:class:`motion.localization.Occluder`:
    footprint without margin, built height [m])."""
    from motion.localization import Occluder

    return [Occluder(o.id, np.asarray(o.polygon, float), o.height) for o in built_walls(plan, layout, laid, margin=0.0)]
