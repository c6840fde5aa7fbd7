"""Pallets on site: checking a given pallet list and placing auto pallets beside a stop
(:mod:`kbts.site` §5). Frames: site frame [m, rad].

An auto pallet's spot is chosen for time (issue 18, item 3): of the candidate spots (beside the
vehicle, ahead of and behind it, rings about the arm) those that are admissible (inside the
boundary, off walls, obstacles, other pallets and the vehicle, every slot in reach, clear of
the arm placing the stop's bricks, the drives still possible) are ranked by the estimated
transfers of the stop's cycles with the best mortar applicator mount of those whose body is
clear of the masonry there (:class:`kbts.applicator.StationEstimate`,
:func:`kbts.applicator_body.mount_clearance`: the mounts the program may clamp on), and the
shortest is taken; the pallet names the
rule and the estimate (``PlacedPallet.rule``, ``note``; ``placed_by`` in the plan output).

A spot across a wall from the arm (the deck's centre reached over a wall's footprint: the ring
spots may fall there, and :func:`across_spots` adds spots just beyond the wall's margin facing
the arm) is weighed the same way but taken only by rule ``pallet-across-wall``
(:mod:`kbts.transfer_clearance`): where the finished wall is no higher than the rule allows and
the arm's free motions to it over the masonry built by then clear it; it then names that rule.
Without the rule in the catalogue no pallet stands across a wall."""
from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import shapely

from kbts.applicator import RULE_PALLET, RULE_PALLET_REACH, StationEstimate, to_arm_frame
from kbts.errors import CatalogError
from kbts.reach import arm_base_pose, reach_matrix
from kbts.site_floor import floor_level
from kbts.site_types import SiteError
from kbts.site_world import wall_footprint
from kbts.stack import PlacedPallet, layer_height, slot_poses
from kbts.transfer_clearance import RULE_ACROSS
from motion.cycle_estimate import brick_joints
from motion.site_map import Footprint, SiteMap

PALLET_GAP = 0.10  # [m] vehicle side to pallet deck; also pallet to pallet
PALLET_SIDE_GAPS = (PALLET_GAP, 0.30, 0.50)  # [m] tried vehicle side -> pallet deck gaps
PALLET_RINGS = (1.1, 1.3, 1.5, 1.7)  # [m] further pallet spots: centre distance from the arm axis
PALLET_RING_DIRECTIONS = 24
PALLET_END_SHIFTS = (0.0, 0.2, 0.4, -0.2)  # [m] spots ahead of / behind the vehicle, towards the wall side (+)
# the arm against a candidate pallet (arm_clear_of)
ARM_CHECK_SAMPLES = 400  # bricks of the station checked (evenly spread when more; a sample misses the far first course)
APPROACH_CHECK = 0.10  # [m] also checked this far above each place pose
ARM_POINT_STEP = 0.05  # [m] points along the links
ARM_CLEARANCE = 0.06  # [m] link radius (kbts.arm_collision's 0.04) and a margin
HELD_CLEARANCE = 0.15  # [m] the held brick about its centre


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
        pp = PlacedPallet(ps.id, ptype, ps.brick, float(ps.position[0]), float(ps.position[1]), float(ps.yaw),
                          z=floor_level(plan))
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



def _spots(ptype, st_side_k: float, footprint: Footprint, ax: float) -> list[tuple[float, float, float]]:
    """Candidate pallet spots (along, lateral [m], yaw [rad]) in the vehicle frame: beside the
    vehicle away from the wall, in front of and behind it (also shifted towards the wall side,
    next to the work), then rings about the arm axis."""
    side = -st_side_k  # away from the wall
    spots = []
    for pyaw in (0.0, math.pi / 2):
        half_w = (ptype.width if pyaw == 0.0 else ptype.length) / 2
        half_l = (ptype.length if pyaw == 0.0 else ptype.width) / 2
        for gap in PALLET_SIDE_GAPS:
            lateral = side * (footprint.width / 2 + gap + half_w)
            for along in (ax, ax - half_l, ax + half_l, ax - 2 * half_l, ax + 2 * half_l):
                spots.append((along, lateral, pyaw))
        # in front of / behind the vehicle, centred and shifted to either side
        for sign in (1.0, -1.0):
            for gap in (PALLET_GAP, PALLET_GAP + 0.2):
                for shift in PALLET_END_SHIFTS:
                    spots.append((sign * (footprint.length / 2 + gap + half_l), shift * st_side_k, pyaw))
    # then anywhere around the arm: rings about the arm axis, radial and tangential
    for r in PALLET_RINGS:
        for kk in range(PALLET_RING_DIRECTIONS):
            phi = 2 * math.pi * kk / PALLET_RING_DIRECTIONS
            for pyaw in (phi, phi + math.pi / 2):
                spots.append((ax + r * math.cos(phi), r * math.sin(phi), pyaw))
    return spots


ACROSS_ALONG = (0.0, -0.3, 0.3, -0.6, 0.6, -0.9, 0.9)  # [m] across spots: along the wall from the arm base's foot
ACROSS_GAPS = (0.01, 0.2)  # [m] across spots: deck beyond the wall's margin


def across_spots(ptype, walls, arm_xy, margin: float, max_height: float) -> list[tuple[float, float, float]]:
    """Candidate spots (x, y, yaw) site frame [m, rad] for a pallet of ``ptype`` across each
    wall of ``walls`` (``kbts.spec`` walls: ``start``, ``end``, ``thickness`` [m], ``height``)
    from the arm base at ``arm_xy``: on the wall's far side, the deck ``margin`` + a gap from
    its footprint, along it about the arm base's foot (:data:`ACROSS_ALONG`), the pallet's
    length along or across the wall. Walls finished higher than ``max_height`` [m], or whose
    line the arm base's foot misses, give none (rule ``pallet-across-wall``)."""
    out = []
    ax, ay = float(arm_xy[0]), float(arm_xy[1])
    for w in walls:
        (x0, y0), (x1, y1) = (float(v) for v in w.start[:2]), (float(v) for v in w.end[:2])
        L = math.hypot(x1 - x0, y1 - y0)
        if L <= 0 or float(w.height) > max_height:
            continue
        ux, uy = (x1 - x0) / L, (y1 - y0) / L
        nx, ny = -uy, ux
        s_ = (ax - x0) * ux + (ay - y0) * uy
        off = (ax - x0) * nx + (ay - y0) * ny
        if not (0.0 <= s_ <= L) or abs(off) < 1e-6:
            continue
        far = -1.0 if off > 0 else 1.0
        wyaw = math.atan2(uy, ux)
        for pyaw, half in ((wyaw, ptype.width / 2), (wyaw + math.pi / 2, ptype.length / 2)):
            for gap in ACROSS_GAPS:
                d = float(w.thickness) / 2 + margin + gap + half
                for da in ACROSS_ALONG:
                    sa = s_ + da
                    out.append((x0 + ux * sa + far * nx * d, y0 + uy * sa + far * ny * d,
                                float(math.remainder(pyaw, 2 * math.pi))))
    return out


_ARM_SEGMENTS = (("O", "E"), ("E", "G"), ("C", "F"), ("G", "H"), ("H", "P"))  # the links arm_points samples


def arm_points(arm, platform, station, work: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Where the arm is while it places the bricks ``work`` ((N, 4) site frame; up to
    :data:`ARM_CHECK_SAMPLES` of them, evenly spread) from the vehicle at ``station``, at each
    place pose and the top of its approach: (points along its links, wrist and gripper every
    ``ARM_POINT_STEP`` (M, 3), the held brick's centres (K, 3)), site frame [m]."""
    if len(work) == 0:
        return np.zeros((0, 3)), np.zeros((0, 3))
    k = np.unique(np.linspace(0, len(work) - 1, min(len(work), ARM_CHECK_SAMPLES)).round().astype(int))
    loc = to_arm_frame(platform, station, work[k])
    loc = np.r_[loc, loc + np.array([0.0, 0.0, APPROACH_CHECK, 0.0])]
    q, ok = brick_joints(arm, loc)
    q = q[ok]
    if len(q) == 0:
        return np.zeros((0, 3)), np.zeros((0, 3))
    pts = arm.linkage_points_batch(q)  # {point: (N, 3)}, one batch for every configuration
    segs = [(pts[a], pts[b] - pts[a]) for a, b in _ARM_SEGMENTS]  # (start, direction) (N, 3) each
    # points per link and configuration: max(2, int(|d| / ARM_POINT_STEP) + 1), as one (N, 5) array
    n = np.maximum(2, (np.sqrt(np.stack([(d * d).sum(axis=1) for _, d in segs], axis=1)) / ARM_POINT_STEP)
                   .astype(int) + 1)
    # the points in the order (configuration, link, fraction along it) of one link at a time
    counts = n.ravel()
    row = np.repeat(np.arange(counts.size), counts)  # (configuration * 5 + link) of each point
    first = np.cumsum(counts) - counts
    j = np.arange(counts.sum()) - first[row]  # the point's index along its link
    f = (j * (1.0 / (counts - 1.0))[row])[:, None]  # (as np.linspace: index times step)
    f[j == counts[row] - 1] = 1.0  # (np.linspace ends on 1 exactly)
    A = np.stack([a for a, _ in segs], axis=1).reshape(-1, 3)[row]
    D = np.stack([d for _, d in segs], axis=1).reshape(-1, 3)[row]
    links, held = A + f * D, pts["P"]
    base = arm_base_pose(platform, np.asarray(station, float)[None])[0]
    cb, sb = math.cos(base[3]), math.sin(base[3])

    def site(P):
        return np.c_[base[0] + cb * P[:, 0] - sb * P[:, 1], base[1] + sb * P[:, 0] + cb * P[:, 1], P[:, 2] + base[2]]
    return site(links), site(held)


X_SLACK = 1e-6  # [m] per metre of |x| (and 1e-6 m): arm_clear_of's x window beyond the box's extent
_BY_X: dict[int, tuple] = {}  # id(points) -> (points, their x ascending, their rows in that order)
BY_X_MEMO = 64


def _by_x(P: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(x ascending, the rows of ``P`` in that order) of an (M, 3) point array, kept for the
    last ``BY_X_MEMO`` arrays (:func:`arm_points` answers are kept and asked about many spots;
    the memo holds the array, so its id is not reused while kept)."""
    got = _BY_X.get(id(P))
    if got is None or got[0] is not P:
        order = np.argsort(P[:, 0], kind="stable")
        got = (P, P[order, 0], P[order])
        if len(_BY_X) >= BY_X_MEMO:
            del _BY_X[next(iter(_BY_X))]
        _BY_X[id(P)] = got
    return got[1], got[2]


def arm_clear_of(points: tuple[np.ndarray, np.ndarray], pallet: PlacedPallet, stack_height: float) -> bool:
    """True when the arm at ``points`` (:func:`arm_points`) keeps clear of the pallet's deck and
    full stack (a box ``stack_height`` [m] tall): its links ``ARM_CLEARANCE`` from the box, the
    held brick's centre ``HELD_CLEARANCE``. The FCL check of the whole plan
    (:mod:`kbts.arm_collision`) follows; this keeps a pallet out of the arm's way so that check
    need not move stations."""
    cp, sp = math.cos(pallet.yaw), math.sin(pallet.yaw)
    hx, hy = pallet.type.length / 2, pallet.type.width / 2
    for P, margin in zip(points, (ARM_CLEARANCE, HELD_CLEARANCE)):
        # only the points whose x lies within the box's x extent (grown by a slack far above the
        # rounding of u, v) can pass the test below: the same test on them, the same answer
        ex = abs(cp) * (hx + margin) + abs(sp) * (hy + margin) + X_SLACK * (1.0 + abs(pallet.x))
        xs, P = _by_x(P)
        P = P[np.searchsorted(xs, pallet.x - ex, side="left"):np.searchsorted(xs, pallet.x + ex, side="right")]
        x, y = P[:, 0] - pallet.x, P[:, 1] - pallet.y
        u, v = cp * x + sp * y, -sp * x + cp * y
        if np.any((np.abs(u) < hx + margin) & (np.abs(v) < hy + margin) & (P[:, 2] < pallet.z + stack_height + margin)):
            return False
    return True


SPOT_CLASHES = ("outside the boundary", "on a wall or obstacle", "on another pallet", "on the station")


def _unique_spots(spots, x: float, y: float, yaw: float, c: float, s: float, proto: PlacedPallet) -> list[PlacedPallet]:
    """The pallets (``proto`` moved) at the vehicle-frame ``spots`` (along, lateral, yaw) of the
    vehicle at (x, y, yaw) (c, s: cos, sin of yaw), site frame, in order; a spot within a
    centimetre and a degree-ish of an earlier one (rounded to 1 cm, 0.01 rad mod pi) left out."""
    seen: set[tuple[int, int, int]] = set()
    out = []
    for along, lateral, pyaw in spots:
        px, py = x + c * along - s * lateral, y + s * along + c * lateral
        pyaw_site = float(math.remainder(yaw + pyaw, 2 * math.pi))
        key = (round(px * 100), round(py * 100), round(math.remainder(pyaw_site, math.pi) * 100))
        if key in seen:
            continue
        seen.add(key)
        out.append(PlacedPallet(proto.id, proto.type, proto.brick, float(px), float(py), pyaw_site, z=proto.z))
    return out


def _spot_clashes(cands: list[PlacedPallet], boundary, statics: list, others: list, here) -> np.ndarray:
    """Per pallet of ``cands``, the first of :data:`SPOT_CLASHES` its deck meets (its index; len(SPOT_CLASHES)
    for none): not inside ``boundary`` (a shapely polygon, or None), intersecting one of
    ``statics`` or ``others`` (shapely polygons), intersecting ``here``. Every deck and
    predicate at once (shapely's vectorised predicates: the functions a polygon's own
    ``contains`` / ``intersects`` call, so the same answers as one spot at a time)."""
    out = np.full(len(cands), len(SPOT_CLASHES), np.int64)
    if not cands:
        return out
    polys = shapely.polygons(np.array([cd.footprint() for cd in cands]))
    tests = [None if boundary is None else ~shapely.contains(boundary, polys)]
    for group in (statics, others):
        tests.append(shapely.intersects(polys[:, None], np.array(group, dtype=object)[None, :]).any(axis=1)
                     if group else None)
    tests.append(shapely.intersects(polys, here))
    for i in range(len(tests) - 1, -1, -1):  # the first clash wins: set the last first
        if tests[i] is not None:
            out[np.asarray(tests[i], bool)] = i
    return out


def _place_pallet(k: int, brick_type: str, catalog, st_poses, st_side, footprint: Footprint,
                  base_map: SiteMap, pallets: list[PlacedPallet], arm, platform,
                  brick_height: float, number: int, drivable=None, work: np.ndarray | None = None,
                  robot=None, mount_clear=None, arm_at=None, in_sight=None, across=None,
                  after=None) -> tuple[PlacedPallet, bool]:
    """A new full pallet of ``brick_type`` beside station k (see the module docstring):
    inside the boundary, off every wall footprint (with margin) and obstacle, ``PALLET_GAP``
    from the pallets then on site and from the vehicle at stop k, every slot within the arm's
    reach from stop k, and ``drivable(pallet)`` (the drives into and out of stop k stay
    possible with it). With ``work`` (the (N, 4) site-frame poses of the bricks stop k lays
    from it) and ``robot``, also clear of the arm placing them (:func:`arm_clear_of`), and of
    the admissible spots the one with the shortest estimated transfers
    (:data:`kbts.applicator.RULE_PALLET`: pallet, applicator mount and wall close together
    around the column), over the mounts ``mount_clear`` (name -> bool,
    :func:`kbts.applicator_body.mount_clearance`; None: every mount) allows; without, the first
    admissible spot (:data:`RULE_PALLET_REACH`). ``arm_at``: :func:`arm_points` of ``work``
    from station k when the caller has them already (None: worked out here). ``in_sight(pallet)``:
    False where the pallet's stack would hide a reflector stop k localises from; such spots are
    taken only when every other admissible one fails too (None: not checked).
    Returns (pallet, True); when only the drive condition fails everywhere, (pallet, False): it
    is set down after the vehicle has arrived and taken away before it leaves (the crew brings
    it; e.g. inside a room).

    ``across``: rule :data:`kbts.transfer_clearance.RULE_ACROSS` at this stop, a triple
    (spots, ok, crosses): further candidate spots (x, y, yaw) in the site frame across the wall
    the stop builds (:func:`across_spots`), weighed as every other spot; ``crosses(pallet)``:
    True for any spot (of these or the others) across a wall from the arm; such a spot is taken
    only where ``ok(pallet)`` is None (else why not: the arm's transfers over the wall to it
    would not clear the masonry, :func:`kbts.transfer_clearance.crossing_clear`, or no rule) and
    names that rule. An :class:`kbts.site_pallets_across.AcrossSpots` with ``extra`` also weighs
    rule ``free-motion-rises-over-masonry``: an across spot cheaper than the best spot on the
    vehicle's side costs ``extra(pallet, mount)`` more (the mean rise of its bricks' free motions
    over the masonry), ``ok(pallet, mount, saving)`` gets what it saves per brick [s] on the
    transfers against that side spot, and ``across.chosen`` the id, saving and mount of the
    across spot taken. ``after``: rule ``pallet-spot-serves-next-stop`` (:mod:`kbts.pallet_next`),
    ``after(cands)`` -> per weighed spot (a term [s per brick] added to its rank, the note
    naming the rule or None): the next stop's bricks the spot would serve too (None: not weighed)."""
    ptype = _pallet_type_for(catalog, brick_type)
    x, y, yaw = st_poses[k]
    c, s = math.cos(yaw), math.sin(yaw)
    spots = _spots(ptype, float(st_side[k]), footprint, platform.arm_base[0])
    if across is not None:  # the site-frame spots across the wall, as vehicle-frame ones
        for sx, sy, syaw in across[0]:
            dx, dy = sx - x, sy - y
            spots.append((c * dx + s * dy, -s * dx + c * dy, float(syaw - yaw)))
    boundary = shapely.Polygon(base_map.boundary) if base_map.boundary is not None else None
    others = [shapely.Polygon(p.footprint()).buffer(0.9 * PALLET_GAP) for p in pallets]
    statics = [shapely.Polygon(o.polygon) for o in base_map.objects.values() if o.kind != "boundary"]
    here = shapely.Polygon(footprint.corners(x, y, yaw)).buffer(0.9 * PALLET_GAP)
    weigh = work is not None and robot is not None and len(work) > 0
    stack_h = ptype.height + ptype.layers * layer_height(ptype, brick_height)
    if weigh:
        est = StationEstimate(robot, st_poses[k], work)
        kw = est.index
        arm_at = arm_points(arm, platform, st_poses[k], work) if arm_at is None else arm_at

    per_layer = ptype.rows * ptype.columns
    corners = np.unique([layer * per_layer + i for layer in (0, ptype.layers - 1)
                         for i in (0, ptype.columns - 1, per_layer - ptype.columns, per_layer - 1)])

    def _corners_ok(cand: PlacedPallet) -> bool:
        # the stack's corner slots: most spots out of reach fail there (all slots: _slots_ok)
        return bool(reach_matrix(arm, platform, st_poses[k:k + 1], slot_poses(cand, brick_height, corners))[0].all())

    def _slots_ok(cand: PlacedPallet) -> bool:
        slots = slot_poses(cand, brick_height, np.arange(cand.capacity))
        return bool(reach_matrix(arm, platform, st_poses[k:k + 1], slots)[0].all())

    why: dict[str, int] = {}
    shared: dict[int, tuple[float, str]] = {}  # spot order -> (rank term [s], note): rule pallet-spot-serves-next-stop
    hidden = None  # the first admissible spot that hides a reflector (taken only if nothing else will do)
    admissible: list[tuple[float, int, PlacedPallet, str]] = []  # (cost, order, pallet, mount) before the drive check
    geometric: list[PlacedPallet] = []  # clear of everything, slots not yet checked (weighed spots)
    cands = _unique_spots(spots, x, y, yaw, c, s, PlacedPallet(f"P{number}", ptype, brick_type, 0.0, 0.0, 0.0,
                                                               z=float(getattr(platform, "floor_z", 0.0))))
    first_clash = _spot_clashes(cands, boundary, statics, others, here)
    for cand, clash in zip(cands, first_clash):
        reason = SPOT_CLASHES[clash] if clash < len(SPOT_CLASHES) else None  # (the checks in this order)
        if reason is None and weigh and not arm_clear_of(arm_at, cand, stack_h):
            reason = "in the arm's way"
        elif reason is None and not weigh and not (_corners_ok(cand) and _slots_ok(cand)):
            reason = "slots out of reach"
        if reason is not None:
            why[reason] = why.get(reason, 0) + 1
            continue
        if not weigh:  # the reach-only rule: the first admissible spot the drives allow
            if in_sight is not None and not in_sight(cand):
                why["hiding a reflector"] = why.get("hiding a reflector", 0) + 1
                hidden = hidden or (cand, drivable is None or drivable(cand))
                continue
            if drivable is None or drivable(cand):
                return replace(cand, rule=RULE_PALLET_REACH), True
            why["blocking a drive between stations"] = why.get("blocking a drive between stations", 0) + 1
            admissible.append((0.0, len(admissible), cand, ""))
            continue
        geometric.append(cand)
    if weigh and geometric:  # the stacks' corner slots in reach (one batch), then the estimate
        ok = reach_matrix(arm, platform, st_poses[k:k + 1],
                          np.concatenate([slot_poses(cd, brick_height, corners) for cd in geometric]))[0]
        good = ok.reshape(len(geometric), len(corners)).all(axis=1)
        why_n = int((~good).sum())
        if why_n:
            why["slots out of reach"] = why.get("slots out of reach", 0) + why_n
        reached = [cand for cand, g in zip(geometric, good) if g]
        # the estimate of every spot in one batch (StationEstimate.best_many: the same numbers)
        best = est.best_many([slot_poses(cd, brick_height, np.minimum(kw, cd.capacity - 1)) for cd in reached],
                             mount_clear)
        for cand, (cost, mount) in zip(reached, best):
            admissible.append((cost, len(admissible), cand, mount))
        if after is not None and reached:  # rule pallet-spot-serves-next-stop (kbts.pallet_next)
            for (_, order, _, _), (term, note) in zip(admissible[-len(reached):], after(reached)):
                if term:
                    shared[order] = (term, note)
    if not weigh and not admissible and hidden is not None:  # only spots in the beam: the least bad
        return replace(hidden[0], rule=RULE_PALLET_REACH), hidden[1]
    if not admissible:
        raise SiteError(f"no free spot for a pallet of {brick_type} within reach of the station at "
                        f"({x:.2f}, {y:.2f}) m; tried {len(spots)} spots: "
                        + ", ".join(f"{v} {k}" for k, v in why.items()), code="no_pallet_spot")
    if not weigh:
        return replace(admissible[0][2], rule=RULE_PALLET_REACH), False
    first = admissible[0]  # where the reach-only rule would have looked first

    def _across(cand) -> bool:
        return across is not None and bool(across[2](cand))

    ranked = sorted(admissible, key=lambda a: (a[0] + shared.get(a[1], (0.0,))[0], a[1]))
    # rule free-motion-rises-over-masonry (kbts.site_pallets_across): a spot across the wall costs
    # its transfers and the mean rise of the free motions over the masonry of the bricks it would
    # serve; it saves (per brick, on the transfers) against the best spot on the vehicle's side
    side = min((a[0] for a in admissible if not _across(a[2])), default=math.inf)
    saving: dict[int, float] = {}
    extra = getattr(across, "extra", None)
    if extra is not None and any(_across(a[2]) for a in ranked):
        weighed = []
        for cost, order, cand, mount in ranked:
            if _across(cand):
                saving[order] = side - cost
                if cost < side:  # (a spot costlier than the side's loses whatever its rise)
                    cost = cost + extra(cand, mount)
            weighed.append((cost, order, cand, mount))
        ranked = sorted(weighed, key=lambda a: (a[0] + shared.get(a[1], (0.0,))[0], a[1]))
    blocked = None

    def _named(cand, cost, mount, order):
        got = _named_for(cand, cost, mount)
        return got if order not in shared else replace(got, note=got.note + "; " + shared[order][1])

    def _named_for(cand, cost, mount):
        if _across(cand):
            return replace(cand, rule=RULE_ACROSS, note=_note(cost, mount, first[0], len(admissible))
                           + "; across the wall: set by the crew before the wall rises there, the transfers over "
                             "the masonry clear by rule " + RULE_ACROSS
                           + ("" if extra is None else "; where they do not, they rise over it where that pays (rule "
                              "free-motion-rises-over-masonry)"))
        return replace(cand, rule=RULE_PALLET, note=_note(cost, mount, first[0], len(admissible)))

    def _chosen(cand, order, mount):
        if extra is not None and _across(cand):
            across.chosen.update(id=cand.id, saving=saving.get(order, math.inf), mount=mount)

    for cost, order, cand, mount in ranked:  # every slot's reach and the drives are the costly checks: best first
        if not _slots_ok(cand):
            why["slots out of reach"] = why.get("slots out of reach", 0) + 1
            continue
        if _across(cand):
            bad = across[1](cand, mount, saving.get(order, math.inf)) if extra is not None else across[1](cand)
            if bad is not None:
                why[bad] = why.get(bad, 0) + 1
                continue
        if in_sight is not None and not in_sight(cand):
            why["hiding a reflector"] = why.get("hiding a reflector", 0) + 1
            if hidden is None:
                hidden = (cost, cand, mount, drivable is None or drivable(cand), order)
            continue
        if drivable is None or drivable(cand):
            _chosen(cand, order, mount)
            return _named(cand, cost, mount, order), True
        if blocked is None:
            blocked = (cost, cand, mount, order)
    if blocked is None and hidden is not None:  # every spot left hides a reflector: the best of them
        cost, cand, mount, stays, order = hidden
        _chosen(cand, order, mount)
        return _named(cand, cost, mount, order), stays
    if blocked is None:
        raise SiteError(f"no free spot for a pallet of {brick_type} within reach of the station at "
                        f"({x:.2f}, {y:.2f}) m; tried {len(spots)} spots: "
                        + ", ".join(f"{v} {k}" for k, v in why.items()), code="no_pallet_spot")
    cost, cand, mount, order = blocked
    _chosen(cand, order, mount)
    return _named(cand, cost, mount, order), False


def _note(cost: float, mount: str, first: float, n: int) -> str:
    return (f"estimated transfers {cost:.1f} s per brick with the mortar applicator on mount {mount}, the "
            f"shortest of {n} admissible spots (the first spot in reach: {first:.1f} s)")
