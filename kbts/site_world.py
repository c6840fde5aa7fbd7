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


COMPONENTS_MEMO = 512  # free-space components kept across maps (by geometry, yaw and frame)
_COMPONENTS: dict = {}


def _free_components(site: SiteMap, yaw: float, frame, pad: float = 0.0) -> list:
    """The free configuration space's components at ``yaw`` inside ``frame``, worked out once
    per map geometry (:func:`motion.route_turns.geometry_key`: maps of different worlds as
    built often share their pieces), yaw and frame (the union of every C-obstacle is the
    costly part, and the access checks ask the same worlds again and again). ``pad`` [m]: the
    footprint grown so on every side (a clearance kept, :func:`motion.visibility.c_obstacles`)."""
    from motion.route_turns import geometry_key
    from motion.visibility import c_obstacle_polygons

    key = (round(float(yaw), 12), tuple(frame.bounds), float(pad))
    cache = site.__dict__.setdefault("_free_components_cache", {})
    if key not in cache:
        gkey = (geometry_key(site), float(yaw), key[1], float(pad))  # the exact yaw: as worked out afresh
        comps = _COMPONENTS.get(gkey)
        if comps is None:
            obst = shapely.union_all(c_obstacle_polygons(site, yaw, pad))
            free = frame.difference(obst)
            comps = [g for g in getattr(free, "geoms", [free]) if g.area > 0]
            if len(_COMPONENTS) >= COMPONENTS_MEMO:
                del _COMPONENTS[next(iter(_COMPONENTS))]
            _COMPONENTS[gkey] = comps
        if len(cache) > 16:
            cache.clear()
        cache[key] = comps
    return cache[key]


def connected_to(site: SiteMap, ref: np.ndarray, poses: np.ndarray, pad: float = 0.0) -> np.ndarray:
    """(M,) bool: can the vehicle drive from ``ref`` (x, y, yaw) to each pose (x, y, yaw)?

    Straight drives keep the yaw, turns happen on the spot. At a fixed yaw the free
    configuration space is the plane minus the C-obstacles of :mod:`motion.visibility` (the
    same at yaw + pi: the footprint is symmetric). A pose at ref's yaw (mod 2 pi) is reachable
    when it lies in ref's component. Any other pose, the half turn included (the arm sits off
    the vehicle's centre: yaw + pi is another stop), needs a turn on the spot: reachable when
    its component at its yaw and ref's share a point of :func:`motion.route.turn_free_zone`
    (the footprint's circumscribed disc touches nothing: conservative, and the zone
    :func:`motion.route.plan_route` turns in, so what this calls reachable the route planner
    can drive). ``pad`` [m]: drives that keep this clearance (the footprint grown so); 0: any
    gap the footprint fits, however tight."""
    from motion.route import turn_free_zone

    out = np.zeros(len(poses), bool)
    if len(poses) == 0:
        return out
    xmin, ymin, xmax, ymax = site.bounds
    frame = shapely.box(xmin - 10, ymin - 10, xmax + 10, ymax + 10)
    ref_yaw = float(ref[2]) if len(ref) > 2 else float(poses[0, 2])
    pt = shapely.Point(ref[0], ref[1])
    comp_ref = next((g for g in _free_components(site, ref_yaw, frame, pad) if g.covers(pt)), None)
    if comp_ref is None:
        return out
    same = np.abs(np.remainder(poses[:, 2] - ref_yaw + math.pi, 2 * math.pi) - math.pi) < 1e-9
    if same.any():
        out[same] = shapely.contains_xy(comp_ref, poses[same, 0], poses[same, 1])
    if same.all():
        return out
    rot_zone = comp_ref.intersection(turn_free_zone(site))
    if rot_zone.is_empty:
        return out
    keys = np.round(np.remainder(poses[:, 2], math.pi), 9)
    for key in np.unique(keys[~same]):
        m = (keys == key) & ~same
        yaw = float(poses[np.flatnonzero(m)[0], 2])
        comps = [comp_ref] if abs(math.remainder(yaw - ref_yaw, math.pi)) < 1e-9 else \
            _free_components(site, yaw, frame, pad)
        for g in comps:
            if g.intersects(rot_zone):
                out[m] |= shapely.contains_xy(g, poses[m, 0], poses[m, 1])
    return out


def _clear(site: SiteMap, pose: np.ndarray, pad: float) -> bool:
    """True when the vehicle at ``pose`` keeps ``pad`` [m] from everything (its footprint grown
    so is free)."""
    xmin, ymin, xmax, ymax = site.bounds
    frame = shapely.box(xmin - 10, ymin - 10, xmax + 10, ymax + 10)
    pt = shapely.Point(pose[0], pose[1])
    return any(g.covers(pt) for g in _free_components(site, float(pose[2]), frame, pad))


def drivable(site: SiteMap, a: np.ndarray, c: np.ndarray, ref: np.ndarray | None = None, pad: float = 0.0) -> bool:
    """Can the vehicle drive from pose a to pose c (x, y, yaw)? Directly (at most one turn,
    :func:`connected_to`), or, given the open site's ``ref`` pose, by way of ref's free
    component: both connected to ref (two turns, at ref's yaw in between; what
    :func:`motion.route.plan_route` tries with ``via_yaws=(ref yaw,)``). ``pad`` [m]: keeping
    that clearance on the way (see :func:`connected_to`); where an end (or ``ref``) has less
    itself, any way the footprint fits (0)."""
    a, c = np.asarray(a, float), np.asarray(c, float)
    if site.collides(*a) or site.collides(*c):
        return False
    if pad and not all(_clear(site, p, pad) for p in ([a, c] if ref is None else [a, c, np.asarray(ref, float)])):
        pad = 0.0
    if bool(connected_to(site, a, c[None], pad)[0]):
        return True
    return ref is not None and bool(connected_to(site, np.asarray(ref, float), np.array([a, c]), pad).all())


BUILT_MEMO = 128  # answers of built_walls kept per plan and layout (laid bricks, margin)


def _wall_rows(plan, layout) -> tuple[list[tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]], dict, dict, dict]:
    """Per wall of the plan: its bricks' rows (ascending), their centres along the wall from its
    start [m], half their longer side [m] and their tops [m]; and the memos of built_walls
    (whole answers; single walls) and wall_occluders; worked out once per layout and plan
    (built_walls runs for every world the station search asks about)."""
    cache = layout.__dict__.setdefault("_built_wall_rows", {})
    key = id(plan)
    b = layout.bricks
    if key not in cache or cache[key][0] is not plan or cache[key][1] is not b:
        rows = []
        for w in plan.walls:
            idx = np.flatnonzero(b.wall == w.id)
            ux, uy = w.direction
            rows.append((idx, (b.x[idx] - w.start[0]) * ux + (b.y[idx] - w.start[1]) * uy,
                         np.maximum(b.along[idx], b.across[idx]) / 2, b.z[idx] + b.height[idx] / 2))
        cache.clear()
        cache[key] = (plan, b, rows, {}, {}, {})
    return cache[key][2:]


def built_walls(plan, layout, laid: np.ndarray, margin: float = WALL_MARGIN) -> list[SiteObject]:
    """The walls as far as they are built: per wall, the along-wall intervals covered by laid
    bricks (any course) as footprints inflated by ``margin`` [m] (ids: the wall id, then
    ``<id>#2``, ...). Unbuilt stretches are free for the vehicle. The last ``BUILT_MEMO``
    answers are kept (the station search asks the world and the laser's occluders of the
    same laid bricks: a new list of the same objects each time)."""
    laid = np.asarray(laid, bool)
    rows, memo, wall_memo, _ = _wall_rows(plan, layout)
    key = (laid.tobytes(), laid.shape, float(margin))
    if key in memo:
        memo[key] = memo.pop(key)  # the most recent last
        return list(memo[key])
    out = memo[key] = _built_walls(plan, rows, laid, margin, wall_memo)
    if len(memo) > BUILT_MEMO:
        del memo[next(iter(memo))]
    return list(out)


WALL_MEMO = 4096  # one wall's footprints as built kept per its laid bricks (built_walls)


def _built_walls(plan, rows, laid: np.ndarray, margin: float, wall_memo: dict | None = None) -> list[SiteObject]:
    """built_walls' answer worked out wall by wall; ``wall_memo``: each wall's objects kept by
    (wall, its laid bricks, margin): the worlds the station search asks about differ from one
    another in a few walls, and a wall's footprints are a function of its own laid bricks."""
    out: list[SiteObject] = []
    for j, (w, (idx, a_w, half_w, top_w)) in enumerate(zip(plan.walls, rows)):
        m = laid[idx]
        if not m.any():
            continue
        if wall_memo is None:
            out += _wall_built(w, a_w, half_w, top_w, m, margin)
            continue
        key = (j, np.packbits(m).tobytes(), len(m), float(margin))
        got = wall_memo.get(key)
        if got is None:
            if len(wall_memo) >= WALL_MEMO:
                wall_memo.clear()
            got = wall_memo[key] = _wall_built(w, a_w, half_w, top_w, m, margin)
        out += got
    return out


def _wall_built(w, a_w, half_w, top_w, m: np.ndarray, margin: float) -> list[SiteObject]:
    """One wall's footprints as built (``m``: its laid bricks, some), see built_walls."""
    out: list[SiteObject] = []
    ux, uy = w.direction
    a, half = a_w[m], half_w[m]
    order = np.argsort(a - half, kind="stable")
    lo, hi = (a - half)[order], (a + half)[order]
    reach = np.maximum.accumulate(hi)  # the merged interval's end so far
    new = np.concatenate(([True], lo[1:] > reach[:-1] + 1e-3))  # a gap before this one: a new interval
    starts = np.flatnonzero(new)
    ends = np.concatenate((starts[1:], [len(lo)])) - 1
    top = float(np.max(top_w[m]))  # [m] as built so far
    for k, (lo_k, hi_k) in enumerate(zip(lo[starts], reach[ends])):
        p0 = (w.start[0] + ux * lo_k, w.start[1] + uy * lo_k)
        p1 = (w.start[0] + ux * hi_k, w.start[1] + uy * hi_k)
        out.append(wall_object(w.id if k == 0 else f"{w.id}#{k + 1}", p0, p1, w.thickness, margin, top))
    return out


def wall_occluders(plan, layout, laid: np.ndarray) -> list:
    """The walls as built (``laid`` bricks) as laser occluders (:class:`motion.localization.Occluder`:
    footprint without margin, built height [m])."""
    from motion.localization import Occluder

    laid = np.asarray(laid, bool)
    occ = _wall_rows(plan, layout)[3]  # (laid bricks) -> occluders, the last BUILT_MEMO
    key = (laid.tobytes(), laid.shape)
    got = occ.get(key)
    if got is None:
        got = [Occluder(o.id, np.asarray(o.polygon, float), o.height) for o in built_walls(plan, layout, laid, margin=0.0)]
        if len(occ) >= BUILT_MEMO:
            del occ[next(iter(occ))]
        occ[key] = got
    return list(got)
