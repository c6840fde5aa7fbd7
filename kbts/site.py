"""Site planning: pallets, vehicle stations, laying order per station, routes (issue 4 §2-4).

Input: a validated plan, its layout (bricks in build order with their supports), the catalogue
and the robot. Output: a :class:`SitePlan`.

1. **Static world**: wall footprints (extended by half a thickness at both ends for the corner
   bond, inflated by ``WALL_MARGIN``), site obstacles, the boundary, given pallets
   (:mod:`motion.site_map`).
2. **Candidate stations**: along every wall, on both sides, the vehicle parallel to the wall
   (both headings), its side ``STATION_GAPS`` from the wall's margin, every ``ALONG_STEP``
   [m] from half a vehicle length before the wall's start to after its end; kept when the
   footprint is free and the vehicle can drive there from the start (exact visibility graph;
   without ``site.start`` from the candidate farthest from the walls, i.e. the open site: a
   closed house is built from outside).
3. **Reach**: brick i is reachable from candidate c when the arm's closed-form batch IK
   (:meth:`motion.arm.Arm.inverse_batch`) solves the vertical-gripper tool pose of its
   centre, in the arm base frame of the platform at c (deck at the nominal levelling stroke);
   a brick is symmetric, so the yaw (or yaw + pi) with the smaller wrist roll is used. With a
   given pallet list a candidate serves a brick type only if it also reaches every slot of a
   given pallet of that type (auto pallets are placed beside the station, see 5).
4. **Stations**: fewest stops first: greedy set cover of the bricks, then redundant stops
   removed; driving distance second: the stops ordered as an open tour from the start
   (nearest neighbour + 2-opt). Then the laying order: at each stop, in build sequence, every
   reachable brick whose supports are laid; a brick whose supports come from a later stop is
   laid on a second round (a revisit, reported as its own station). Lintels are set at the stop
   where their last support is laid.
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
PALLET_GAP = 0.10  # [m] vehicle side to pallet deck; also pallet to pallet
PALLET_SIDE_GAPS = (PALLET_GAP, 0.30, 0.50)  # [m] tried vehicle side -> pallet deck gaps
CORRIDOR_MARGIN = 0.05  # [m] pallets keep this from the straight drives between stops
MAX_REACH_PREFILTER = 2.6  # [m] bricks farther than this from the arm axis are not tried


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

    def to_json(self) -> dict:
        """``pallets``, ``stations``, ``routes`` of the plan output (issue 4 §7)."""
        return {
            "pallets": [{"id": p.id, "type": p.type.id, "brick": p.brick, "x": p.x, "y": p.y, "yaw": p.yaw,
                         "bricks": self.pallet_bricks.get(p.id, [])} for p in self.pallets],
            "stations": [s.to_json() for s in self.stations],
            "routes": [r.to_json() for r in self.routes],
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


def reach_pairs(arm, platform, stations: np.ndarray, poses: np.ndarray,
                si: np.ndarray, pi: np.ndarray) -> np.ndarray:
    """IK reachability of pose pi[k] (rows of (N, 4) ``poses``: x, y, z, yaw site frame) from
    station si[k] (rows of (M, 3)). Returns (K,) bool."""
    if len(si) == 0:
        return np.zeros(0, bool)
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
    d = np.hypot(poses[None, :, 0] - base[:, None, 0], poses[None, :, 1] - base[:, None, 1])
    si, pi = np.nonzero(d <= MAX_REACH_PREFILTER)
    out = np.zeros((len(stations), len(poses)), bool)
    chunk = 200_000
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
                for heading in (0.0, math.pi):
                    yaw = math.remainder(w.yaw + heading, 2 * math.pi)
                    # which side of the vehicle is the wall on: left when (wall - vehicle) . left > 0
                    left = (-math.sin(yaw), math.cos(yaw))
                    wall_side = 1.0 if (-sgn * nx) * left[0] + (-sgn * ny) * left[1] > 0 else -1.0
                    poses.append(np.c_[cx, cy, np.full(len(cx), yaw)])
                    side.append(np.full(len(cx), wall_side))
                    wall.append(np.full(len(cx), wi))
    return _Candidates(np.vstack(poses), np.concatenate(side), np.concatenate(wall))


def _set_cover(reach: np.ndarray, must: np.ndarray) -> list[int]:
    """Greedy set cover of the columns ``must`` by rows of ``reach``, then redundant rows
    removed (last chosen first)."""
    uncovered = must.copy()
    chosen: list[int] = []
    r = reach.astype(np.int32)
    while uncovered.any():
        gain = r @ uncovered.astype(np.int32)
        best = int(np.argmax(gain))
        if gain[best] == 0:
            break
        chosen.append(best)
        uncovered &= ~reach[best]
    for c in list(reversed(chosen)):
        others = [k for k in chosen if k != c]
        if others and not (must & ~reach[others].any(axis=0)).any():
            chosen.remove(c)
    return chosen


def _tour(points: np.ndarray, start: np.ndarray | None) -> list[int]:
    """Open tour over ``points`` (K, 2) [m] from ``start`` (or from the best end): nearest
    neighbour, then 2-opt on straight-line distance."""
    k = len(points)
    if k <= 1:
        return list(range(k))
    d = np.linalg.norm(points[:, None] - points[None], axis=2)
    if start is not None:
        first = int(np.argmin(np.linalg.norm(points - start, axis=1)))
    else:
        first = int(np.argmax(d.sum(axis=1)))  # an extreme stop
    order = [first]
    left = set(range(k)) - {first}
    while left:
        nxt = min(left, key=lambda j: d[order[-1], j])
        order.append(nxt)
        left.remove(nxt)

    def length(o):
        s = sum(d[o[i], o[i + 1]] for i in range(len(o) - 1))
        return s + (np.linalg.norm(points[o[0]] - start) if start is not None else 0.0)

    improved = True
    while improved:
        improved = False
        for i in range(0 if start is None else 0, k - 1):
            for j in range(i + 1, k):
                cand = order[:i] + order[i:j + 1][::-1] + order[j + 1:]
                if length(cand) < length(order) - 1e-9:
                    order, improved = cand, True
    return order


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


def _lay_now(sup, nsup, reach_items: np.ndarray, laid: np.ndarray) -> np.ndarray:
    """(C, items) what each of C stops would lay now: reachable, not laid, every support laid
    before or at the stop (fixpoint over the support chains)."""
    r = reach_items & ~laid[None]
    new = np.zeros_like(r)
    while True:
        done = (laid[None] | new).astype(np.float32)
        sat = (sup @ done.T).T  # (C, items) satisfied supports
        nxt = r & ~new & (sat >= nsup[None] - 0.5)
        if not nxt.any():
            return new
        new |= nxt


def _simulate(sup, nsup, reach_items: np.ndarray, seq: list[int], n: int):
    """Lay along a fixed stop sequence; (brick sets, lintel sets) or None if bricks remain."""
    laid = np.zeros(reach_items.shape[1], bool)
    sets, lints = [], []
    for c in seq:
        new = _lay_now(sup, nsup, reach_items[c:c + 1], laid)[0]
        laid |= new
        sets.append(np.flatnonzero(new[:n]))
        lints.append(np.flatnonzero(new[n:]).tolist())
    return (sets, lints) if laid[:n].all() else None


def _improve_sequence(layout, reach: np.ndarray, poses: np.ndarray, seq: list[int],
                      start: np.ndarray | None, cancel=None) -> list[int]:
    """Drop stops the others can do without (smallest first), then shorten the straight-line
    tour by 2-opt reversals, keeping only sequences that still lay every brick in a valid
    order."""
    n = len(layout.bricks)
    sup, nsup = _support_matrix(layout)
    reach_items = np.zeros((len(poses), sup.shape[0]), bool)
    reach_items[:, :n] = reach
    reach_items[:, n:] = True
    base = _simulate(sup, nsup, reach_items, seq, n)
    if base is None:
        return seq
    sizes = [len(x) for x in base[0]]
    for k in sorted(range(len(seq)), key=lambda k: sizes[k]):
        check_cancel(cancel, "station selection")
        if seq[k] is None:
            continue
        trial = [c for j, c in enumerate(seq) if j != k and c is not None]
        if _simulate(sup, nsup, reach_items, trial, n) is not None:
            seq = seq[:k] + [None] + seq[k + 1:]
    seq = [c for c in seq if c is not None]

    def tour_len(o):
        pts = ([start[:2]] if start is not None else []) + [poses[c, :2] for c in o]
        return sum(float(np.hypot(*(q - p))) for p, q in zip(pts[:-1], pts[1:]))

    best = tour_len(seq)
    improved = True
    while improved:
        improved = False
        for i in range(len(seq) - 1):
            for j in range(i + 1, len(seq)):
                cand = seq[:i] + seq[i:j + 1][::-1] + seq[j + 1:]
                length = tour_len(cand)
                if length < best - 1e-6 and _simulate(sup, nsup, reach_items, cand, n) is not None:
                    seq, best, improved = cand, length, True
    return seq


def _greedy_stations(layout, reach: np.ndarray, poses: np.ndarray, start: np.ndarray | None,
                     ref: np.ndarray, world_at, cancel=None, progress=None,
                     top_k: int = 150) -> tuple[list[int], list[np.ndarray], dict[int, list[int]]]:
    """Choose stops one after another (the walls grow between them).

    Each step: among the candidates that are free and that the vehicle can drive to in the
    world as built so far (``world_at(laid)``), the one that can lay the most bricks now
    (reachable, not laid, supports laid before or at this stop); among those within 2 % of the
    best, the nearest to the previous stop (fewest stops first, then driving distance). A stop
    is accepted only if, after its bricks are laid, the vehicle can still drive out to the open
    site (``ref``): it never walls itself in. Lintels are set as soon as their supports are laid.
    Returns (candidate index per stop, brick indices per stop in build order, stop -> lintels)."""
    b = layout.bricks
    n = len(b)
    sup, nsup = _support_matrix(layout)
    items = sup.shape[0]
    laid = np.zeros(items, bool)
    prev = start
    order: list[int] = []
    lay_sets: list[np.ndarray] = []
    lintel_at: dict[int, list[int]] = {}
    while not laid[:n].all():
        check_cancel(cancel, "station selection")
        report(progress, "site: stations", int(laid[:n].sum()), n)
        world = world_at(laid[:n])
        upper = (reach & ~laid[None, :n]).sum(axis=1)
        cand = np.flatnonzero(upper > 0)
        if len(cand) == 0:
            break
        free, _ = world.is_free_batch(poses[cand], with_clearance=False)
        cand = cand[free]
        if len(cand):
            # drive there: out to the open site and on, or directly from the previous stop
            ok = connected_to(world, ref, poses[cand])
            if prev is not None:
                ok |= connected_to(world, prev, poses[cand])
            cand = cand[ok]
        if len(cand) == 0:
            break
        cand = cand[np.argsort(-upper[cand], kind="stable")[:top_k]]
        r_items = np.zeros((len(cand), items), bool)
        r_items[:, :n] = reach[cand]
        r_items[:, n:] = True  # lintels are set where their supports are complete
        new = _lay_now(sup, nsup, r_items, laid)
        gain = new[:, :n].sum(axis=1)
        best = gain.max()
        if best == 0:
            break
        d = (np.hypot(poses[cand, 0] - prev[0], poses[cand, 1] - prev[1]) if prev is not None
             else np.zeros(len(cand)))
        near_best = gain >= 0.98 * best
        ranking = np.lexsort((d, -gain, ~near_best))  # near-best by distance, then by gain
        pick = None
        for j in ranking[:12]:
            if gain[j] == 0:
                break
            after = world_at((laid | new[j])[:n])
            c = int(cand[j])
            if not after.collides(*poses[c]) and connected_to(after, ref, poses[c:c + 1])[0]:
                pick = j
                break
        if pick is None:
            break
        c = int(cand[pick])
        lints = np.flatnonzero(new[pick, n:]).tolist()
        if lints:
            lintel_at[len(order)] = lints
        order.append(c)
        lay_sets.append(np.flatnonzero(new[pick, :n]))
        laid |= new[pick]
        prev = poses[c]
    if not laid[:n].all():
        stuck = b.id[~laid[:n]][:20]
        raise SiteError(f"{int((~laid[:n]).sum())} brick(s) cannot be laid from any station the vehicle can "
                        "drive to (and leave again) while keeping the build order: " + ", ".join(map(str, stuck)),
                        code="unreachable_bricks")
    return order, lay_sets, lintel_at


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
        for k, (lo, hi) in enumerate(merged):
            p0 = (w.start[0] + ux * lo, w.start[1] + uy * lo)
            p1 = (w.start[0] + ux * hi, w.start[1] + uy * hi)
            out.append(wall_object(w.id if k == 0 else f"{w.id}#{k + 1}", p0, p1, w.thickness, margin,
                                   w.base_z + w.height))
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
    seq_stations, lay_sets, lintel_at = _greedy_stations(layout, reach, cands.poses, start, ref, world_at,
                                                         cancel, progress)
    st_poses = cands.poses[seq_stations]
    st_side = cands.side[seq_stations]

    # pallets and slots along the laying order --------------------------------------------
    report(progress, "site: pallets", 3, 5)
    pallets: list[PlacedPallet] = list(given_pallets)
    stock = StackState({p.id: p for p in pallets})
    pallet_bricks: dict[str, list[str]] = {p.id: [] for p in pallets}
    slot_reach: dict[tuple[int, str], np.ndarray] = {}
    corridors = _corridors(st_poses, start, footprint)
    log.debug("stations in order: %s", np.round(st_poses, 2).tolist())
    picks: list[Pick] = []
    stations: list[Station] = []
    first_visit: dict[int, str] = {}

    def reachable_slots(k: int, p: PlacedPallet) -> np.ndarray:
        key = (k, p.id)
        if key not in slot_reach:
            slots = slot_poses(p, brick_h[p.brick], np.arange(p.capacity))
            slot_reach[key] = reach_matrix(arm, platform, st_poses[k:k + 1], slots)[0]
        return slot_reach[key]

    # laid bricks before each stop (the walls the vehicle drives around on its way there)
    laid_before = []
    acc = np.zeros(n, bool)
    for got in lay_sets:
        laid_before.append(acc.copy())
        acc[got] = True
    stops = ([start] if start is not None else []) + list(st_poses)
    off = 1 if start is not None else 0  # pair j drives stops[j] -> stops[j + 1] = station j + 1 - off

    def drivable(cand: PlacedPallet, pair_ids: list[int]) -> bool:
        extra = [pallet_object(p.id, p.x, p.y, p.yaw, p.type.length, p.type.width)
                 for p in pallets if p not in given_pallets]
        extra.append(pallet_object(cand.id, cand.x, cand.y, cand.yaw, cand.type.length, cand.type.width))
        for j in pair_ids:
            a, c = stops[j], stops[j + 1]
            world = world_at(laid_before[j + 1 - off], extra)
            if world.collides(*a) or world.collides(*c):
                log.debug("pallet %s at (%.2f, %.2f): stop of pair %d collides (%s / %s)", cand.id, cand.x,
                          cand.y, j, world.blockers(*a), world.blockers(*c))
                return False
            if not connected_to(world, a, np.array([c]))[0]:
                return False
        return True

    def pallet_for(k: int, t: str) -> PlacedPallet:
        for p in pallets:
            if p.brick == t and stock.remaining(p.id) > 0 and reachable_slots(k, p)[stock.peek(p.id)]:
                return p
        if given:
            raise SiteError(f"station at ({st_poses[k][0]:.2f}, {st_poses[k][1]:.2f}) m needs brick {t} but no "
                            f"given pallet of it with bricks left is within reach", code="pallets_exhausted",
                            path="pallets")
        p = _place_pallet(k, t, catalog, st_poses, st_side, footprint, base_map, pallets, corridors,
                          arm, platform, brick_h[t], len(pallets) + 1, drivable)
        pallets.append(p)
        stock.pallets[p.id] = p
        pallet_bricks[p.id] = []
        return p

    lintel_station: dict[str, str] = {}
    for k, (cidx, got) in enumerate(zip(seq_stations, lay_sets)):
        check_cancel(cancel, "site planning")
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

    # routes -----------------------------------------------------------------------------
    report(progress, "site: routes", 4, 5)
    auto_objs = [pallet_object(p.id, p.x, p.y, p.yaw, p.type.length, p.type.width)
                 for p in pallets if p not in given_pallets]
    routes: list[Route] = []
    prev_id, prev_pose = ("start", start) if start is not None else (None, None)
    laid_so_far = np.zeros(n, bool)
    for k, st_ in enumerate(stations):
        check_cancel(cancel, "route planning")
        report(progress, "site: routes", k, len(stations))
        pose = np.array([st_.x, st_.y, st_.yaw])
        if prev_pose is not None and not np.allclose(prev_pose, pose):
            world = world_at(laid_so_far, auto_objs)
            try:
                routes.append(plan_route(world, prev_pose, pose, from_id=prev_id, to_id=st_.id,
                                         time_limit=route_time_limit))
            except RouteError as exc:
                raise SiteError(exc.message, code=exc.code, path="site") from None
        laid_so_far[lay_sets[k]] = True
        prev_id, prev_pose = st_.id, pose
    world = world_at(laid_so_far, auto_objs)
    report(progress, "site: done", 5, 5)
    return SitePlan(pallets, pallet_bricks, stations, picks, routes,
                    None if start is None else tuple(map(float, start)), lower, stretch, world,
                    lintel_station, warnings)


def _corridors(st_poses: np.ndarray, start: np.ndarray | None, footprint: Footprint) -> list:
    """What pallets must keep clear of: each station's footprint (grown by 0.9 PALLET_GAP)
    and, per consecutive pair of stops, the straight drive between them at either stop's yaw
    (swept hull). A pallet is acceptable when, for every pair, at least one of the two stays
    clear. Turns are left to the route planner (it turns at a stop or between stops, or
    detours); a route it cannot find is an error then."""
    pts = ([start] if start is not None else []) + list(st_poses)
    out: list = []
    for p in pts:
        out.append(shapely.Polygon(footprint.corners(*p)).buffer(0.9 * PALLET_GAP))
    for a, c in zip(pts[:-1], pts[1:]):
        ways = []
        for yaw in (c[2], a[2]):
            hull = shapely.MultiPoint(np.vstack([footprint.corners(a[0], a[1], yaw),
                                                 footprint.corners(c[0], c[1], yaw)])).convex_hull
            ways.append(hull.buffer(CORRIDOR_MARGIN))
        out.append(ways)
    return out


def _blocks(poly, corridors) -> bool:
    """Does a pallet polygon block a station, or every remaining way between a pair?"""
    for cor in corridors:
        if isinstance(cor, list):
            if all(poly.intersects(w) for w in cor):
                return True
        elif poly.intersects(cor):
            return True
    return False


def _blocks_station(poly, corridors) -> bool:
    return any(not isinstance(c, list) and poly.intersects(c) for c in corridors)


def _crossed_pairs(poly, corridors) -> list[int]:
    """Indices (into the list of consecutive stop pairs) whose straight drives the pallet crosses."""
    pairs = [c for c in corridors if isinstance(c, list)]
    return [k for k, ways in enumerate(pairs) if any(poly.intersects(w) for w in ways)]


def _commit(poly, corridors) -> None:
    """A pallet was placed: the ways between stops it blocks are no longer available."""
    for cor in corridors:
        if isinstance(cor, list):
            cor[:] = [w for w in cor if not poly.intersects(w)]


def _place_pallet(k: int, brick_type: str, catalog, st_poses, st_side, footprint: Footprint,
                  base_map: SiteMap, pallets: list[PlacedPallet], corridors, arm, platform,
                  brick_height: float, number: int, drivable=None) -> PlacedPallet:
    """A new full pallet of ``brick_type`` beside station k (see the module docstring).
    ``drivable(pallet, pairs)``: are the drives of the given stop pairs still possible with this
    pallet on site (checked for the pairs whose straight drives it would cross)."""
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
    boundary = shapely.Polygon(base_map.boundary) if base_map.boundary is not None else None
    others = [shapely.Polygon(p.footprint()).buffer(0.9 * PALLET_GAP) for p in pallets]
    statics = [shapely.Polygon(o.polygon) for o in base_map.objects.values() if o.kind != "boundary"]
    why: dict[str, int] = {}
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
        elif _blocks_station(poly, corridors):
            reason = "on a station"
        elif drivable is not None and not drivable(cand, _crossed_pairs(poly, corridors)):
            reason = "blocking a drive between stations"
        else:
            slots = slot_poses(cand, brick_height, np.arange(cand.capacity))
            if not reach_matrix(arm, platform, st_poses[k:k + 1], slots)[0].all():
                reason = "slots out of reach"
        if reason is None:
            return cand
        why[reason] = why.get(reason, 0) + 1
    raise SiteError(f"no free spot for a pallet of {brick_type} within reach of the station at "
                    f"({x:.2f}, {y:.2f}) m; tried {len(spots)} spots: "
                    + ", ".join(f"{v} {k}" for k, v in why.items()), code="no_pallet_spot")


__all__ = ["Pick", "SiteError", "SitePlan", "Station", "plan_site_work", "reach_matrix", "reach_pairs",
           "static_objects", "validate_pallets", "wall_footprint", "arm_base_pose", "box_corners"]
