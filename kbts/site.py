"""Site planning: pallets, vehicle stations, laying order per station, routes (issue 4 §2-4).

Input: a validated plan, its layout (bricks in build order with their supports), the catalogue
and the robot. Output: a :class:`SitePlan`.

1. **Static world**: wall footprints (extended by half a thickness at both ends for the corner
   bond, inflated by ``WALL_MARGIN``), site obstacles, the boundary, given pallets
   (:mod:`motion.site_map`).
2. **Candidate stations**: along every wall, on both sides, the vehicle parallel to the wall
   (both headings) or at 45 deg to it (``CANDIDATE_HEADINGS``; room.json: 7 -> 6 stops), its side ``STATION_GAPS`` from the wall's margin, every ``ALONG_STEP``
   [m] from half a vehicle length before the wall's start to after its end; kept when the
   footprint is free and the vehicle can drive there from the start (exact visibility graph;
   without ``site.start`` from the candidate farthest from the walls, i.e. the open site: a
   closed house is built from outside).
3. **Reach**: brick i is reachable from candidate c when the arm's closed-form batch IK
   (:meth:`motion.arm.Arm.inverse_batch`) solves the vertical-gripper tool pose of its
   centre, in the arm base frame of the platform at c (deck at the nominal levelling stroke),
   with every joint inside its limits by the margins a stop within the platform's stop
   tolerance needs (:func:`reach_margins`: the vehicle never stops exactly on its pose);
   a brick is symmetric, so the yaw (or yaw + pi) with the smaller wrist roll is used. With a
   given pallet list a candidate serves a brick type only if it also reaches every slot of a
   given pallet of that type (auto pallets are placed beside the station, see 5).
4. **Stations** (:func:`_plan_stations`): the build planned backwards as unbuilding the
   finished walls, with the vehicle on the open site: each step the stop, free and drivable
   in the world as it then stands (walls as built, :func:`built_walls`), that takes away the
   most bricks (those nothing rests on any more); ties (``NEAR_BEST``) to the nearest. Reversed,
   this keeps the build order and never walls the vehicle in (obstacles only grow during the
   build, so a stop reachable in the taller world is reachable when the vehicle goes there).
   Fewest stops first (greedy), then driving distance (nearest). Lintels are set at the stop
   that lays their last support.
5. **Pallets** (``"auto"``): when a stop needs bricks of a type and no pallet of that type with
   bricks left is reachable, a full pallet is put beside the vehicle on the side away from the
   wall (or in front / behind), at the first spot whose every slot the arm reaches from that
   stop and whose deck overlaps no wall (with margin), obstacle, other pallet, station
   footprint or driving corridor (the straight drives between consecutive stops). Depletion:
   slots are taken top layer first (:mod:`kbts.stack`).
6. **Routes** (:func:`motion.route.plan_route`) from the start (``site.start``; none when it is
   not given: the vehicle starts at the first stop) through the stops, around pallets too.

Lower bound on the stop count: total wall length over the longest stretch of wall one stop
covers (the largest along-wall extent of the bricks any candidate reaches).
"""
from __future__ import annotations

import logging
import math
from dataclasses import dataclass, field
from typing import Sequence

import numpy as np
import shapely

from kbts.errors import CatalogError, KbtsError
from kbts.stack import PlacedPallet, StackState, slot_poses
from motion.progress import check_cancel, report
from motion.route import Route, RouteError, plan_route
from motion.site_map import (Footprint, SiteMap, SiteObject, box_corners, obstacle_object,
                             pallet_object, wall_object)

log = logging.getLogger(__name__)

WALL_MARGIN = 0.10  # [m] the vehicle keeps this from a wall's footprint
STATION_GAPS = (0.05, 0.25, 0.45)  # [m] vehicle side to the wall's margin
ALONG_STEP = 0.25  # [m] candidate spacing along a wall
CANDIDATE_HEADINGS = (0.0, math.pi, math.pi / 4, -math.pi / 4)  # [rad] vehicle yaw relative to the wall
PALLET_GAP = 0.10  # [m] vehicle side to pallet deck; also pallet to pallet
PALLET_SIDE_GAPS = (PALLET_GAP, 0.30, 0.50)  # [m] tried vehicle side -> pallet deck gaps
PALLET_RINGS = (1.1, 1.3, 1.5, 1.7)  # [m] further pallet spots: centre distance from the arm axis
PALLET_RING_DIRECTIONS = 24
CORRIDOR_MARGIN = 0.05  # [m] pallets keep this from the straight drives between stops
MAX_REACH_PREFILTER = 2.6  # [m] bricks farther than this from the arm axis are not tried
NEAR_BEST = 1.0  # stops laying at least this share of the best count are ties (the nearest wins); measured: 0.98 gave 47 stops on house.json, 1.0 gives 35


class SiteError(KbtsError):
    """Pallets, stations or routes cannot be planned; the message names what and why."""

    code = "site_error"


@dataclass(frozen=True)
class Station:
    """A vehicle stop: pose (x, y [m], yaw [rad]), the bricks laid from it (ids, in laying
    order), the pallets it picks from, ``revisit_of`` (an earlier station at the same pose)."""

    id: str
    x: float
    y: float
    yaw: float
    bricks: tuple[str, ...]
    pallets: tuple[str, ...]
    lintels: tuple[str, ...] = ()
    revisit_of: str | None = None

    def to_json(self) -> dict:
        d = {"id": self.id, "x": self.x, "y": self.y, "yaw": self.yaw, "bricks": list(self.bricks),
             "pallets": list(self.pallets)}
        if self.lintels:
            d["lintels"] = list(self.lintels)
        if self.revisit_of:
            d["revisit_of"] = self.revisit_of
        return d


@dataclass(frozen=True)
class Pick:
    """One brick's journey: index into the layout's brick table, station, pallet, slot, and the
    pick pose (x, y, z [m], yaw [rad], site frame)."""

    brick_index: int
    brick: str
    station: str
    pallet: str
    slot: int
    pick_pose: tuple[float, float, float, float]


@dataclass
class SitePlan:
    """What :func:`plan_site_work` returns."""

    pallets: list[PlacedPallet]
    pallet_bricks: dict[str, list[str]]
    stations: list[Station]
    picks: list[Pick]
    routes: list[Route]
    start: tuple[float, float, float] | None
    lower_bound: int
    stretch: float
    site_map: SiteMap
    lintel_station: dict[str, str] = field(default_factory=dict)
    warnings: list[str] = field(default_factory=list)
    pallet_life: dict[str, tuple[str, str]] = field(default_factory=dict)
    pallet_replaces: dict[str, str] = field(default_factory=dict)
    pallets_at_stop: list[str] = field(default_factory=list)
    pallet_moved_from: dict[str, str] = field(default_factory=dict)

    def to_json(self) -> dict:
        """``pallets``, ``stations``, ``routes`` of the plan output (issue 4 §7)."""
        return {
            "pallets": [{"id": p.id, "type": p.type.id, "brick": p.brick, "x": p.x, "y": p.y, "yaw": p.yaw,
                         "bricks": self.pallet_bricks.get(p.id, []),
                         "on_site": list(self.pallet_life.get(p.id, ())),
                         **({"replaces": self.pallet_replaces[p.id]} if p.id in self.pallet_replaces else {}),
                         **({"set_down": "while the vehicle stands at its stop"} if p.id in self.pallets_at_stop
                            else {}),
                         **({"continues": self.pallet_moved_from[p.id]} if p.id in self.pallet_moved_from else {})}
                        for p in self.pallets],
            "stations": [s.to_json() for s in self.stations],
            "routes": [r.to_json() for r in self.routes],
            **({"start": list(self.start)} if self.start is not None else {}),
            "site_summary": {"stations": len(self.stations), "lower_bound": self.lower_bound,
                             "stretch_per_station": self.stretch,
                             "driving_length": float(sum(r.length for r in self.routes))},
        }


# ------------------------------------------------------------------------------ geometry
def arm_base_pose(platform, stations: np.ndarray) -> np.ndarray:
    """(M, 4) arm base (x, y, z [m], yaw [rad]) in the site frame for (M, 3) vehicle poses,
    the deck at the nominal levelling stroke (where the platform frame is defined)."""
    ax, ay, az, ayaw = platform.arm_base
    st = np.atleast_2d(stations)
    c, s = np.cos(st[:, 2]), np.sin(st[:, 2])
    return np.c_[st[:, 0] + c * ax - s * ay, st[:, 1] + s * ax + c * ay, np.full(len(st), az), st[:, 2] + ayaw]


LEVEL_TOLERANCE = 0.003  # [m] height of the arm base after levelling, and localisation, at a stop
TILT_TOLERANCE = 0.005   # [rad] residual platform tilt after levelling


def reach_margins(arm, platform) -> np.ndarray:
    """(5,) joint margins [rad | m] that keep a brick reachable when the vehicle stops anywhere
    within its stop tolerance (``platform.stop_tolerance``, ``stop_yaw_tolerance``) of the
    planned pose: a horizontal offset e moves the wrist radius by up to e, i.e. d3 by e / k
    (the pantograph), and the slew by up to e / r at the smallest wrist radius r; the yaw
    tolerance adds to the slew and the roll; levelling leaves ``LEVEL_TOLERANCE`` in height
    (d2 by / k) and ``TILT_TOLERANCE`` of tilt (the wrist pitch)."""
    e = float(getattr(platform, "stop_tolerance", 0.0)) + LEVEL_TOLERANCE
    yaw = float(getattr(platform, "stop_yaw_tolerance", 0.0))
    k = arm.k
    r_min = max(arm.pivot_r + k * float(arm.joint_limits[2, 0]), 0.1)
    slew = yaw + e / r_min
    return np.array([slew, LEVEL_TOLERANCE / k, e / k, TILT_TOLERANCE, slew])


_REACH_ARMS: dict = {}


def reach_arm(arm, platform):
    """The arm the planner checks reach with: its joint ranges shrunk by :func:`reach_margins`."""
    key = (id(arm), id(platform))
    hit = _REACH_ARMS.get(key)
    if hit is None or hit[0] is not arm or hit[1] is not platform:
        hit = (arm, platform, arm.with_margin(reach_margins(arm, platform)))
        if len(_REACH_ARMS) > 16:
            _REACH_ARMS.clear()
        _REACH_ARMS[key] = hit
    return hit[2]


def reach_pairs(arm, platform, stations: np.ndarray, poses: np.ndarray,
                si: np.ndarray, pi: np.ndarray) -> np.ndarray:
    """IK reachability of pose pi[k] (rows of (N, 4) ``poses``: x, y, z, yaw site frame) from
    station si[k] (rows of (M, 3)), inside the stop-tolerance margins (:func:`reach_arm`).
    Returns (K,) bool."""
    if len(si) == 0:
        return np.zeros(0, bool)
    arm = reach_arm(arm, platform)
    base = arm_base_pose(platform, stations)[si]
    p = poses[pi]
    dx, dy = p[:, 0] - base[:, 0], p[:, 1] - base[:, 1]
    c, s = np.cos(base[:, 3]), np.sin(base[:, 3])
    lx, ly = c * dx + s * dy, -s * dx + c * dy
    lz = p[:, 2] - base[:, 2]
    lyaw = p[:, 3] - base[:, 3]
    # the symmetric brick: yaw or yaw + pi, whichever needs the smaller roll theta5 = theta1 - yaw
    t1 = np.arctan2(ly, lx)
    r1 = np.abs(np.remainder(t1 - lyaw + np.pi, 2 * np.pi) - np.pi)
    lyaw = np.where(r1 <= np.pi / 2, lyaw, lyaw + np.pi)
    T = arm.brick_tool_pose_batch(np.c_[lx, ly, lz, lyaw])
    _, ok = arm.inverse_batch(T)
    return ok


def reach_matrix(arm, platform, stations: np.ndarray, poses: np.ndarray) -> np.ndarray:
    """(M, N) bool: pose n reachable from station m (pre-filtered by horizontal distance)."""
    base = arm_base_pose(platform, stations)
    out = np.zeros((len(stations), len(poses)), bool)
    # candidates in row blocks of ~2 M pairs: the (rows, N) distance temporaries stay ~16 MB
    # (all candidates x all bricks of a house at once were ~2 GB)
    rows = max(1, 2_000_000 // max(1, len(poses)))
    chunk = 200_000
    r2 = MAX_REACH_PREFILTER ** 2
    for m0 in range(0, len(stations), rows):
        b = base[m0:m0 + rows]
        dx = poses[None, :, 0] - b[:, None, 0]
        dy = poses[None, :, 1] - b[:, None, 1]
        si, pi = np.nonzero(dx * dx + dy * dy <= r2)
        si += m0
        for k in range(0, len(si), chunk):
            ok = reach_pairs(arm, platform, stations, poses, si[k:k + chunk], pi[k:k + chunk])
            out[si[k:k + chunk][ok], pi[k:k + chunk][ok]] = True
    return out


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


# ------------------------------------------------------------------------------ pallets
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


# ------------------------------------------------------------------------------ stations
@dataclass
class _Candidates:
    poses: np.ndarray  # (M, 3)
    side: np.ndarray  # (M,) +1: the wall is on the vehicle's left, -1: right
    wall: np.ndarray  # (M,) wall index


def _candidates(plan, footprint: Footprint) -> _Candidates:
    poses, side, wall = [], [], []
    hl = footprint.length / 2
    for wi, w in enumerate(plan.walls):
        ux, uy = w.direction
        nx, ny = -uy, ux
        n_along = int(math.floor((w.length + 2 * hl) / ALONG_STEP)) + 1
        along = np.linspace(-hl, w.length + hl, max(n_along, 2))
        for sgn in (1.0, -1.0):  # wall side: +1 vehicle on the wall's left (normal side)
            for gap in STATION_GAPS:
                off = w.thickness / 2 + WALL_MARGIN + gap + footprint.width / 2
                cx = w.start[0] + along * ux + sgn * off * nx
                cy = w.start[1] + along * uy + sgn * off * ny
                for heading in CANDIDATE_HEADINGS:
                    yaw = math.remainder(w.yaw + heading, 2 * math.pi)
                    # which side of the vehicle is the wall on: left when (wall - vehicle) . left > 0
                    left = (-math.sin(yaw), math.cos(yaw))
                    wall_side = 1.0 if (-sgn * nx) * left[0] + (-sgn * ny) * left[1] > 0 else -1.0
                    poses.append(np.c_[cx, cy, np.full(len(cx), yaw)])
                    side.append(np.full(len(cx), wall_side))
                    wall.append(np.full(len(cx), wi))
    return _Candidates(np.vstack(poses), np.concatenate(side), np.concatenate(wall))


def _lower_bound(plan, layout, reach: np.ndarray) -> tuple[int, float]:
    """(stations lower bound, longest stretch [m] one stop covers)."""
    b = layout.bricks
    walls = {w.id: w for w in plan.walls}
    # along-wall coordinate of each brick centre
    along = np.empty(len(b))
    for wid, w in walls.items():
        m = b.wall == wid
        ux, uy = w.direction
        along[m] = (b.x[m] - w.start[0]) * ux + (b.y[m] - w.start[1]) * uy
    stretch = 0.0
    for row in reach:
        idx = np.flatnonzero(row)
        if len(idx) == 0:
            continue
        for wid in np.unique(b.wall[idx]):
            a = along[idx[b.wall[idx] == wid]]
            stretch = max(stretch, float(a.max() - a.min()))
    total = sum(w.length for w in plan.walls)
    if stretch <= 0:
        return len(plan.walls), stretch
    return int(math.ceil(total / stretch - 1e-9)), stretch


def _unreachable_error(layout, arm, platform, cands: _Candidates, poses: np.ndarray, idx: np.ndarray) -> SiteError:
    b = layout.bricks
    base = arm_base_pose(platform, cands.poses)
    lines = []
    for i in idx[:20]:
        d = np.hypot(base[:, 0] - poses[i, 0], base[:, 1] - poses[i, 1])
        k = int(np.argmin(d)) if len(d) else -1
        if k < 0:
            lines.append(f"{b.id[i]}: no collision-free station")
            continue
        dz = poses[i, 2] - base[k, 2]
        why = []
        if d[k] > MAX_REACH_PREFILTER:
            why.append(f"nearest free station's arm axis {d[k]:.2f} m away")
        T = arm.brick_tool_pose(*_local(base[k], poses[i]))
        reason = arm.unreachable_reason(T)
        why.append(f"from the nearest station ({cands.poses[k][0]:.2f}, {cands.poses[k][1]:.2f}) m: "
                   f"{reason or 'pallet slot out of reach'} (height {dz:+.2f} m above the arm base)")
        lines.append(f"{b.id[i]}: " + "; ".join(why))
    more = f" (and {len(idx) - 20} more)" if len(idx) > 20 else ""
    return SiteError(f"{len(idx)} brick(s) cannot be reached from any station: " + " | ".join(lines) + more,
                     code="unreachable_bricks")


def _local(base: np.ndarray, pose: np.ndarray) -> tuple[float, float, float, float]:
    dx, dy = pose[0] - base[0], pose[1] - base[1]
    c, s = math.cos(base[3]), math.sin(base[3])
    lx, ly = c * dx + s * dy, -s * dx + c * dy
    return lx, ly, pose[2] - base[2], pose[3] - base[3]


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


def _support_matrix(layout):
    """Sparse S (items x items), S[i, s] = 1 when item s supports item i (items: bricks, then
    lintels), and the support count per item."""
    from scipy.sparse import csr_matrix

    b = layout.bricks
    n = len(b)
    items = n + len(layout.lintels)
    rows = np.repeat(np.arange(n), np.diff(b.support_ptr))
    cols = b.support_idx.astype(np.int64)
    lrows = [n + li for li, lt in enumerate(layout.lintels) for _ in lt.supports]
    lcols = [s_ for lt in layout.lintels for s_ in lt.supports]
    rr = np.r_[rows, np.asarray(lrows, np.int64)]
    cc = np.r_[cols, np.asarray(lcols, np.int64)]
    sup = csr_matrix((np.ones(len(rr), np.float32), (rr, cc)), shape=(items, items))
    return sup, np.asarray(sup.sum(axis=1)).ravel()


def _remove_now(dep, reach_items: np.ndarray, present: np.ndarray) -> np.ndarray:
    """(C, items) what each of C stops could take away now in the reverse (unbuilding) view:
    reachable, present, and every item it supports gone before or at the stop (fixpoint).

    Works on the items some stop can reach (dependents outside them count as standing), in
    items x stops layout so the sparse product needs no transposes."""
    r_any = (reach_items & present[None]).any(axis=0)
    cols = np.flatnonzero(r_any)
    out = np.zeros(reach_items.shape, bool)
    if len(cols) == 0:
        return out
    others = np.flatnonzero(present & ~r_any)
    dep_cols = dep[cols]
    fixed_left = np.asarray(dep_cols[:, others].sum(axis=1)).ravel() if len(others) else np.zeros(len(cols))
    blocked = fixed_left > 0.5  # something the stops cannot reach still rests on it
    sub = dep_cols[:, cols].tocsr()
    r = (reach_items[:, cols] & present[cols][None]).T.copy()  # (items', C)
    r[blocked] = False
    gone = np.zeros_like(r)
    still = np.broadcast_to(present[cols][:, None], r.shape).astype(np.float32)
    while True:
        dep_left = sub @ still  # (items', C) dependents still standing
        nxt = r & ~gone & (dep_left < 0.5)
        if not nxt.any():
            break
        gone |= nxt
        still[nxt] = 0.0
    out[:, cols] = gone.T
    return out


def _plan_stations(layout, reach: np.ndarray, poses: np.ndarray, ref: np.ndarray, world_at,
                   cancel=None, progress=None, top_k: int = 300) -> tuple[list[int], list[np.ndarray], dict[int, list[int]]]:
    """Choose the stops by planning the build backwards, as unbuilding the finished walls.

    Start from every brick laid and the vehicle on the open site (``ref``). Each step picks the
    stop that is free and drivable from the open site in the world as it stands
    (``world_at(present)``: the walls still standing) and can take away the most bricks now
    (reachable, and every brick or lintel resting on them already gone); among those laying at
    least ``NEAR_BEST`` of the best, the nearest to the previous pick. Reversed, this is the build: at every stop
    the walls are lower than in the world the stop was chosen in, so (obstacles only grow)
    each stop is reachable from the open site when the vehicle drives there and after its
    bricks are laid; the vehicle never walls itself in, and the build order is kept (a brick's
    supports are laid at an earlier stop or earlier at the same one). Fewest stops first
    (greedy), then driving distance (nearest). Returns (candidate index per stop, brick indices
    per stop in build order, stop -> lintel indices), in build order."""
    b = layout.bricks
    n = len(b)
    sup, _ = _support_matrix(layout)
    dep = sup.T.tocsr()  # dep[s, i] = 1 when s supports i
    items = sup.shape[0]
    present = np.ones(items, bool)
    prev = None
    order: list[int] = []
    sets: list[np.ndarray] = []
    lints: list[list[int]] = []
    while present[:n].any():
        check_cancel(cancel, "station selection")
        report(progress, "site: stations", int((~present[:n]).sum()), n)
        world = world_at(present[:n])
        upper = (reach & present[None, :n]).sum(axis=1)
        cand = np.flatnonzero(upper > 0)
        if len(cand):
            free, _ = world.is_free_batch(poses[cand], with_clearance=False)
            cand = cand[free]
        if len(cand):
            cand = cand[connected_to(world, ref, poses[cand])]
        if len(cand) == 0:
            break
        cand = cand[np.argsort(-upper[cand], kind="stable")[:top_k]]
        r_items = np.zeros((len(cand), items), bool)
        r_items[:, :n] = reach[cand]
        r_items[:, n:] = True  # lintels go with the last brick they rest on
        gone = _remove_now(dep, r_items, present)
        gain = gone[:, :n].sum(axis=1)
        best = gain.max()
        if best == 0:
            break
        top = np.flatnonzero(gain >= NEAR_BEST * best)
        if prev is not None:
            d = np.hypot(poses[cand[top], 0] - prev[0], poses[cand[top], 1] - prev[1])
            j = int(top[int(np.argmin(d))])
        else:
            j = int(top[int(np.argmax(gain[top]))])
        c = int(cand[j])
        log.debug("unbuilding: stop at %s takes %d bricks", np.round(poses[c], 2).tolist(), int(gain[j]))
        order.append(c)
        sets.append(np.flatnonzero(gone[j, :n]))
        lints.append(np.flatnonzero(gone[j, n:]).tolist())
        present &= ~gone[j]
        prev = poses[c]
    if present[:n].any():
        stuck = b.id[present[:n]][:20]
        raise SiteError(f"{int(present[:n].sum())} brick(s) cannot be laid from any station the vehicle can "
                        "drive to while keeping the build order: " + ", ".join(map(str, stuck)),
                        code="unreachable_bricks")
    order.reverse()
    sets.reverse()
    lints.reverse()
    order, sets, lints = _absorb_small_stops(dep, n, reach, order, sets, lints)
    return order, sets, {k: v for k, v in enumerate(lints) if v}


def _absorb_small_stops(dep, n: int, reach: np.ndarray, order: list[int], sets: list[np.ndarray],
                        lints: list[list[int]], small: float = 0.5, horizon: int = 12):
    """Fold stops that lay few bricks (under ``small`` of the largest) into one of the next
    ``horizon`` stops, moving along whatever rests on them and is laid in between, when the
    receiving stop reaches all of it. Laying bricks later keeps every guarantee of
    :func:`_plan_stations`: the world at the stops in between only gets smaller (the vehicle
    still gets through) and is unchanged from the receiving stop on; the build order holds
    (within a stop bricks go in build order)."""
    biggest = max((len(x) for x in sets), default=0)
    k = 0
    while k < len(order):
        if len(sets[k]) >= small * biggest or len(order) == 1:
            k += 1
            continue
        stop_of = np.full(dep.shape[0], -1, int)
        for j, (bs, ls) in enumerate(zip(sets, lints)):
            stop_of[bs] = j
            stop_of[np.asarray(ls, int) + n] = j
        done = False
        for j in range(k + 1, min(k + 1 + horizon, len(order))):
            moving = set(np.r_[sets[k], np.asarray(lints[k], int) + n].astype(int).tolist())
            frontier = list(moving)
            ok = True
            while frontier and ok:
                item = frontier.pop()
                for d in dep[item].indices:
                    sd = stop_of[d]
                    if k < sd < j and d not in moving:
                        moving.add(int(d))
                        frontier.append(int(d))
            mv = np.array(sorted(moving), int)
            bricks_mv = mv[mv < n]
            if not reach[order[j]][bricks_mv].all():
                continue
            for jj in range(k, j):
                sets[jj] = np.setdiff1d(sets[jj], bricks_mv)
                lints[jj] = [x for x in lints[jj] if x + n not in moving]
            sets[j] = np.union1d(sets[j], bricks_mv)
            lints[j] = sorted(set(lints[j]) | {int(x) - n for x in mv[mv >= n]})
            keep = [jj for jj in range(len(order)) if len(sets[jj]) or lints[jj]]
            order = [order[jj] for jj in keep]
            sets = [sets[jj] for jj in keep]
            lints = [lints[jj] for jj in keep]
            done = True
            break
        if not done:
            k += 1
    return order, sets, lints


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


def _outside_reference(plan, cands: _Candidates) -> np.ndarray:
    """Without a given start, stations must be reachable from the open site: the candidate
    farthest from the centroid of the walls' midpoints is taken to be outside."""
    mids = np.array([[(w.start[0] + w.end[0]) / 2, (w.start[1] + w.end[1]) / 2] for w in plan.walls])
    c = mids.mean(axis=0)
    return cands.poses[int(np.argmax(np.linalg.norm(cands.poses[:, :2] - c, axis=1)))]


# ------------------------------------------------------------------------------ main
def plan_site_work(plan, layout, catalog, robot, progress=None, cancel=None,
                   route_time_limit: float = 0.25) -> SitePlan:
    """Pallets, stations, laying order and routes for a laid-out plan (module docstring)."""
    b = layout.bricks
    n = len(b)
    arm, platform = robot.arm, robot.platform
    footprint = Footprint(platform.length, platform.width)
    brick_types = set(map(str, np.unique(b.brick))) if n else set()
    given = plan.pallets != "auto"
    warnings: list[str] = []
    report(progress, "site: world", 0, 5)
    given_pallets = validate_pallets(plan, catalog, brick_types) if given else []
    static = static_objects(plan)
    boundary = plan.site.boundary
    fixed = [o for o in static if o.kind != "wall"] + [pallet_object(p.id, p.x, p.y, p.yaw, p.type.length,
                                                                       p.type.width) for p in given_pallets]
    base_map = SiteMap(static + fixed[len(plan.site.obstacles):], footprint, boundary=boundary)
    open_map = SiteMap(fixed, footprint, boundary=boundary)  # before any brick is laid

    def world_at(laid_bricks: np.ndarray, extra: Sequence[SiteObject] = ()) -> SiteMap:
        """The vehicle's world once ``laid_bricks`` are laid: the built parts of the walls."""
        return SiteMap(fixed + built_walls(plan, layout, laid_bricks) + list(extra), footprint,
                       boundary=boundary, bounds=open_map.bounds)
    if n == 0:
        return SitePlan([], {}, [], [], [], None, 0, 0.0, base_map, {}, ["no bricks to lay"])
    brick_h = {t: catalog.brick(t).height for t in brick_types}
    poses = np.c_[b.x, b.y, b.z, b.yaw].astype(float)
    start = np.asarray(plan.site.start, float) if plan.site.start is not None else None
    if start is not None and base_map.collides(*start):
        raise SiteError(f"the vehicle start ({start[0]:.3f}, {start[1]:.3f}) m overlaps "
                        f"{', '.join(base_map.blockers(*start))}", code="start_in_collision", path="site.start")

    # candidates --------------------------------------------------------------------------
    report(progress, "site: candidate stations", 1, 5)
    check_cancel(cancel, "site planning")
    cands = _candidates(plan, footprint)
    free, _ = open_map.is_free_batch(cands.poses, with_clearance=False)
    cands = _Candidates(cands.poses[free], cands.side[free], cands.wall[free])
    if len(cands.poses) == 0:
        raise SiteError("no collision-free vehicle station beside any wall", code="no_stations")
    reach = reach_matrix(arm, platform, cands.poses, poses)
    if given:
        # a candidate serves a brick type only when it reaches every slot of a given pallet of it
        serves = np.zeros((len(cands.poses), len(given_pallets)), bool)
        for k, p in enumerate(given_pallets):
            slots = slot_poses(p, brick_h[p.brick], np.arange(p.capacity))
            serves[:, k] = reach_matrix(arm, platform, cands.poses, slots).all(axis=1)
        for t in brick_types:
            ok_t = serves[:, [k for k, p in enumerate(given_pallets) if p.brick == t]].any(axis=1)
            cols = b.brick == t
            reach[np.ix_(~ok_t, cols)] = False
            if not np.any(ok_t):
                raise SiteError(f"no station reaches a whole given pallet of brick {t} and its bricks",
                                code="pallet_out_of_reach", path="pallets")
    lower, stretch = _lower_bound(plan, layout, reach)
    must = np.ones(n, bool)
    uncovered = ~reach.any(axis=0)
    if uncovered.any():
        raise _unreachable_error(layout, arm, platform, cands, poses, np.flatnonzero(uncovered))

    # stations: cover, connectivity, order ------------------------------------------------
    report(progress, "site: stations", 2, 5)
    ref = _outside_reference(plan, cands)
    seq_stations, lay_sets, lintel_at = _plan_stations(layout, reach, cands.poses, ref, world_at,
                                                       cancel, progress)
    st_poses = cands.poses[seq_stations]
    st_side = cands.side[seq_stations]

    # pallets and slots along the laying order --------------------------------------------
    report(progress, "site: pallets", 3, 5)
    log.debug("stations in order: %s", np.round(st_poses, 2).tolist())
    pallets: list[PlacedPallet] = list(given_pallets)
    stock = StackState({p.id: p for p in pallets})
    pallet_bricks: dict[str, list[str]] = {p.id: [] for p in pallets}
    # auto pallets live from the stop they are set for to the last stop that picks from them
    life: dict[str, list[int]] = {p.id: [0, len(st_poses) - 1] for p in given_pallets}
    slot_reach: dict[tuple[int, str], np.ndarray] = {}
    replaces: dict[str, str] = {}  # a pallet set on the spot of an emptied one
    replaced: set[str] = set()
    moved_from: dict[str, str] = {}  # a placement continuing a pallet taken away part-used
    picks: list[Pick] = []
    stations: list[Station] = []
    first_visit: dict[int, str] = {}
    stops = ([start] if start is not None else []) + list(st_poses)
    off = 1 if start is not None else 0  # stop k is stops[k + off]
    laid_before = []
    acc = np.zeros(n, bool)
    for got in lay_sets:
        laid_before.append(acc.copy())
        acc[got] = True

    at_stop: set[str] = set()  # set down and taken away while the vehicle stands at its stop

    def alive(k: int, all_: bool = False) -> list[PlacedPallet]:
        """Pallets on site around stop k (for driving: without those set down at the stop)."""
        return [p for p in pallets if life[p.id][0] <= k <= life[p.id][1] and (all_ or p.id not in at_stop)]

    def objs(ps) -> list[SiteObject]:
        return [pallet_object(p.id, p.x, p.y, p.yaw, p.type.length, p.type.width) for p in ps
                if p not in given_pallets]

    def reachable_slots(k: int, p: PlacedPallet) -> np.ndarray:
        key = (k, p.id)
        if key not in slot_reach:
            slots = slot_poses(p, brick_h[p.brick], np.arange(p.capacity))
            slot_reach[key] = reach_matrix(arm, platform, st_poses[k:k + 1], slots)[0]
        return slot_reach[key]

    def drive_ok(k_from: int, k_to: int, extra: list[PlacedPallet]) -> bool:
        """Can the vehicle drive stop k_from -> k_to (k_from -1: the start) with the pallets
        alive then, plus ``extra``?"""
        if k_from < 0 and start is None:
            return True
        a, c = stops[k_from + off], stops[k_to + off]
        present = {p.id: p for p in alive(max(k_from, 0)) + alive(k_to) + extra}
        world = world_at(laid_before[k_to], objs(present.values()))
        return (not world.collides(*a) and not world.collides(*c)
                and bool(connected_to(world, a, np.array([c]))[0]))

    def continue_leftover(p: PlacedPallet, k: int) -> None:
        """The crew brings what is left on a pallet taken away earlier rather than a full one."""
        for q in pallets:
            if (q is not p and q.brick == p.brick and q not in given_pallets and life[q.id][1] < k
                    and q.type.id == p.type.id and 0 < stock.remaining(q.id) < q.capacity):
                stock.transfer(q.id, p.id)
                moved_from[p.id] = q.id
                return

    def pallet_for(k: int, t: str) -> PlacedPallet:
        for p in pallets:
            if p.brick != t or stock.remaining(p.id) <= 0 or not reachable_slots(k, p)[stock.peek(p.id)]:
                continue
            if life[p.id][1] >= k:
                return p
            if life[p.id][1] == k - 1 and p not in given_pallets and p.id not in at_stop:
                # keep it one stop longer if the vehicle can stand and drive there with it
                poly = shapely.Polygon(p.footprint())
                if not poly.intersects(shapely.Polygon(footprint.corners(*st_poses[k])).buffer(0.9 * PALLET_GAP)) \
                        and (k + 1 >= len(st_poses) or drive_ok(k, k + 1, [p])):
                    life[p.id][1] = k
                    return p
        if given:
            raise SiteError(f"station at ({st_poses[k][0]:.2f}, {st_poses[k][1]:.2f}) m needs brick {t} but no "
                            f"given pallet of it with bricks left is within reach", code="pallets_exhausted",
                            path="pallets")

        # an emptied pallet at this stop is swapped for a full one on the same spot
        for p in reversed(pallets):
            if (p.brick == t and life[p.id][1] == k and stock.remaining(p.id) == 0 and p not in given_pallets
                    and p.id not in replaced):
                q = PlacedPallet(f"P{len(pallets) + 1}", p.type, t, p.x, p.y, p.yaw)
                replaced.add(p.id)
                if not reachable_slots(k, q).all():
                    continue
                pallets.append(q)
                life[q.id] = [k, k]
                stock.pallets[q.id] = q
                pallet_bricks[q.id] = []
                replaces[q.id] = p.id
                if p.id in at_stop:
                    at_stop.add(q.id)
                continue_leftover(q, k)
                return q

        def drivable(cand: PlacedPallet) -> bool:
            return drive_ok(k - 1, k, [cand]) and (k + 1 >= len(st_poses) or drive_ok(k, k + 1, [cand]))

        p, stays = _place_pallet(k, t, catalog, st_poses, st_side, footprint, base_map, alive(k, True), arm,
                                 platform, brick_h[t], len(pallets) + 1, drivable)
        pallets.append(p)
        life[p.id] = [k, k]
        if not stays:
            at_stop.add(p.id)
        stock.pallets[p.id] = p
        pallet_bricks[p.id] = []
        continue_leftover(p, k)
        return p

    lintel_station: dict[str, str] = {}
    for k, (cidx, got) in enumerate(zip(seq_stations, lay_sets)):
        check_cancel(cancel, "site planning")
        report(progress, "site: pallets", k, len(st_poses))
        sid = f"S{k + 1}"
        used: list[str] = []
        for i in got:  # in build order
            t = str(b.brick[i])
            p = pallet_for(k, t)
            slot = stock.take(p.id)
            pose = slot_poses(p, brick_h[t], slot)[0]
            if p.id not in used:
                used.append(p.id)
            pallet_bricks[p.id].append(str(b.id[i]))
            picks.append(Pick(int(i), str(b.id[i]), sid, p.id, int(slot), tuple(float(v) for v in pose)))
        lints = tuple(layout.lintels[li].id for li in lintel_at.get(k, []))
        for lid in lints:
            lintel_station[lid] = sid
        stations.append(Station(sid, float(st_poses[k][0]), float(st_poses[k][1]), float(st_poses[k][2]),
                                tuple(str(b.id[i]) for i in got), tuple(used), lints,
                                first_visit.get(int(cidx))))
        first_visit.setdefault(int(cidx), sid)
    if any(s_.revisit_of for s_ in stations):
        warnings.append(f"{sum(1 for s_ in stations if s_.revisit_of)} station(s) revisited to keep the build order")
    left = {p.id: stock.remaining(p.id) for p in pallets if stock.remaining(p.id) and p not in given_pallets}
    if left:
        warnings.append(f"{len(left)} pallet(s) end with bricks left ({sum(left.values())} bricks)")

    # routes -----------------------------------------------------------------------------
    report(progress, "site: routes", 4, 5)
    routes: list[Route] = []
    for k, st_ in enumerate(stations):
        check_cancel(cancel, "route planning")
        report(progress, "site: routes", k, len(stations))
        if k == 0 and start is None:
            continue
        a = stops[k - 1 + off]
        pose = np.array([st_.x, st_.y, st_.yaw])
        if np.allclose(a, pose):
            continue
        present = {p.id: p for p in alive(max(k - 1, 0)) + alive(k)}
        world = world_at(laid_before[k], objs(present.values()))
        try:
            routes.append(plan_route(world, a, pose, from_id="start" if k == 0 else stations[k - 1].id,
                                     to_id=st_.id, time_limit=route_time_limit))
        except RouteError as exc:
            raise SiteError(exc.message, code=exc.code, path="site") from None
    world = world_at(acc, objs(alive(len(stations) - 1)))
    report(progress, "site: done", 5, 5)
    return SitePlan(pallets, pallet_bricks, stations, picks, routes,
                    None if start is None else tuple(map(float, start)), lower, stretch, world,
                    lintel_station, warnings, {pid: (stations[a].id, stations[b_].id) for pid, (a, b_) in life.items()},
                    replaces, sorted(at_stop), moved_from)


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


__all__ = ["Pick", "SiteError", "SitePlan", "Station", "plan_site_work", "reach_matrix", "reach_pairs",
           "static_objects", "validate_pallets", "wall_footprint", "arm_base_pose", "box_corners"]
