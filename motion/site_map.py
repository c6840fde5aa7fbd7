"""The vehicle's collision world on the building site (issue 4 §1).

Frames and units: site frame, x/y on the floor [m], yaw about z [rad]. A vehicle pose
``(x, y, yaw)`` is the centre of its rectangular footprint (length along the platform's x
axis, width along its y axis) and its heading.

Everything the vehicle must not touch is a :class:`SiteObject`: a 2-D polygon (wall
footprints inflated by a safety margin, obstacles, pallets, the outside of the site
boundary) with an id and a kind. Each polygon is split into convex pieces (itself when it is
convex, a constrained Delaunay triangulation otherwise) and each piece becomes an FCL
``Convex`` prism (z in [0, 1] m: the floor plan is 2-D; heights are kept for the laser's
line of sight, not for driving). All pieces live in one FCL broad-phase manager
(``DynamicAABBTreeCollisionManager``), so a query against hundreds of pallets costs a few
microseconds of tree traversal rather than a loop.

The site boundary is represented by its complement: the ring between the boundary polygon
and a box 5 m larger, triangulated, so "inside the site" is just "not colliding".

Queries:

* :meth:`SiteMap.is_free` / :meth:`SiteMap.is_free_batch`: the footprint at a pose, with the
  clearance (FCL distance to the nearest object [m], 0 when colliding).
* :meth:`SiteMap.segment_free`: the exact swept area of a pure translation (the convex hull
  of the footprint at both ends, as one FCL ``Convex``), which is how the platform drives.
  Answers are kept per map; a drive whose end or middle footprint collides is refused on the
  footprint's reused FCL box before the hull is built (issue 17: OMPL's motion checks were
  most of the route planner's CPU, the hull's construction most of a check's).
* :meth:`SiteMap.rotation_free`: a turn on the spot, checked at yaw steps with the footprint
  padded by the largest chord a corner travels between steps (conservative).
* :meth:`SiteMap.blockers`: the ids of the objects a pose or segment hits (for errors).

No kbts import: inputs are plain arrays (the kbts layer converts walls/pallets/obstacles).

Why no trimesh here: every piece is a convex prism whose faces are known, and the swept
hull of a translating rectangle is built directly (:meth:`SiteMap._swept`); building the same
shapes with ``trimesh.convex.convex_hull`` cost about 3 ms per query against 12 us for
``fcl.Convex`` from our own vertex/face arrays (measured here), and a route plan makes
thousands of such queries.
"""
from __future__ import annotations

import logging
import math
from dataclasses import dataclass, field
from typing import Iterable, Sequence

import fcl
import numpy as np
import shapely
from shapely.geometry import Polygon, box as shapely_box

from motion.angles import wrap_angle
from motion.errors import MotionError

# segment_free answers kept per map (cleared when full; a house route asks ~2-3k distinct drives)
SEGMENT_MEMO = 50_000
BATCH_MIN = 16  # poses from which is_free_batch (without clearance) tests them at once in shapely
log = logging.getLogger(__name__)

Z_LOW, Z_HIGH = 0.0, 1.0  # [m] extrusion of every 2-D piece (the plan view is what matters)
ROTATION_PAD = 0.002  # [m] max corner chord between two yaw samples of a turn on the spot
ROTATION_CLEAR = 1e-3  # [m] a turn whose disc is this far from every piece is free without sampling
BOUNDARY_RING = 5.0  # [m] width of the "outside the site" ring around the boundary


class SiteMapError(MotionError):
    """Bad geometry given to the site map (degenerate polygon, bad footprint)."""

    code = "site_map_error"


@dataclass(frozen=True)
class Footprint:
    """The vehicle's rectangular footprint [m], centred on the pose, plus a padding [m] added
    on every side (a clearance the planner keeps)."""

    length: float
    width: float
    padding: float = 0.0

    def __post_init__(self) -> None:
        if not (self.length > 0 and self.width > 0 and self.padding >= 0):
            raise SiteMapError(f"vehicle footprint must have positive size, got {self}")

    @property
    def half_extents(self) -> tuple[float, float]:
        """Half length and half width including padding [m]."""
        return self.length / 2 + self.padding, self.width / 2 + self.padding

    @property
    def radius(self) -> float:
        """Half diagonal including padding [m]: the disc a turn on the spot sweeps."""
        a, b = self.half_extents
        return math.hypot(a, b)

    def corners(self, x: float, y: float, yaw: float) -> np.ndarray:
        """(4, 2) corners [m] in the site frame, counter-clockwise."""
        return box_corners(x, y, 2 * self.half_extents[0], 2 * self.half_extents[1], yaw)


@dataclass(frozen=True)
class SiteObject:
    """Something the vehicle must not touch. ``polygon`` (N, 2) [m] in the site frame;
    ``kind`` one of wall, obstacle, pallet, boundary; ``height`` [m] above the floor
    (used for the laser's line of sight)."""

    id: str
    kind: str
    polygon: np.ndarray
    height: float = 1.0


def box_corners(cx: float, cy: float, length: float, width: float, yaw: float) -> np.ndarray:
    """(4, 2) corners [m] of a rectangle centred at (cx, cy), ``length`` along its yaw [rad]."""
    c, s = math.cos(yaw), math.sin(yaw)
    hl, hw = length / 2, width / 2
    local = np.array([[hl, hw], [-hl, hw], [-hl, -hw], [hl, -hw]])
    # counter-clockwise: (+,+) (-,+) (-,-) (+,-)
    rot = np.array([[c, -s], [s, c]])
    return local @ rot.T + np.array([cx, cy])


def wall_object(id: str, start: Sequence[float], end: Sequence[float], thickness: float,
                margin: float = 0.0, height: float = 1.0) -> SiteObject:
    """A wall's footprint (centre line ``start``->``end`` [m], ``thickness`` [m]) inflated by
    ``margin`` [m] on every side."""
    p, q = np.asarray(start, float), np.asarray(end, float)
    d = q - p
    length = float(np.hypot(*d))
    if length <= 0 or thickness <= 0:
        raise SiteMapError(f"wall {id}: zero length or thickness")
    mid = (p + q) / 2
    yaw = math.atan2(d[1], d[0])
    poly = box_corners(mid[0], mid[1], length + 2 * margin, thickness + 2 * margin, yaw)
    return SiteObject(id, "wall", poly, height)


def pallet_object(id: str, x: float, y: float, yaw: float, length: float, width: float,
                  height: float = 1.0) -> SiteObject:
    """A pallet (with its stack) as a box footprint centred at (x, y) [m], yaw [rad]."""
    return SiteObject(id, "pallet", box_corners(x, y, length, width, yaw), height)


def obstacle_object(id: str, polygon: Sequence[Sequence[float]], height: float = 1.0) -> SiteObject:
    """Any other obstacle (container, skip, scaffolding) as a polygon [m]."""
    return SiteObject(id, "obstacle", np.asarray(polygon, float), height)


def _convex_pieces(poly: Polygon) -> list[np.ndarray]:
    """Split a polygon into convex pieces, each (k, 2) counter-clockwise without repeat."""
    poly = shapely.make_valid(poly) if not poly.is_valid else poly
    geoms = list(getattr(poly, "geoms", [poly]))
    pieces: list[np.ndarray] = []
    for g in geoms:
        if not isinstance(g, Polygon) or g.area <= 1e-12:
            continue
        if abs(g.convex_hull.area - g.area) <= 1e-9 * max(g.area, 1.0):
            ring = shapely.geometry.polygon.orient(g.convex_hull, 1.0).exterior.coords
            pieces.append(np.asarray(ring)[:-1])
        else:
            tris = shapely.constrained_delaunay_triangles(g)
            for t in tris.geoms:
                if t.area > 1e-12:
                    ring = shapely.geometry.polygon.orient(t, 1.0).exterior.coords
                    pieces.append(np.asarray(ring)[:-1])
    return pieces


PIECES_MEMO = 20_000  # polygons whose convex pieces are kept (maps of the worlds as built share most objects)
_PIECES: dict[tuple, list[np.ndarray]] = {}
_RINGS: dict[tuple, tuple] = {}


def _keep_pieces(key: tuple, pieces: list[np.ndarray]) -> list[np.ndarray]:
    """Keep a polygon's convex pieces (:func:`_convex_pieces`, a function of its vertices) for
    the next map that holds the same polygon; read-only (shared by the maps)."""
    for pc in pieces:
        pc.flags.writeable = False
    if len(_PIECES) >= PIECES_MEMO:
        _PIECES.clear()
    _PIECES[key] = pieces
    return pieces


def _boundary_ring(boundary: np.ndarray) -> tuple:
    """(xmin, ymin, xmax, ymax [m], the ring's outer vertices, its convex pieces) of "outside
    the site": the ring between the boundary and a box ``BOUNDARY_RING`` larger; worked out
    once per boundary (every map of a site has the same)."""
    key = (boundary.tobytes(), boundary.shape)
    got = _RINGS.get(key)
    if got is None:
        outline = Polygon(boundary)
        if not outline.is_valid or outline.area <= 0:
            raise SiteMapError("site boundary is not a simple polygon")
        xmin, ymin, xmax, ymax = outline.bounds
        ring = shapely_box(xmin - BOUNDARY_RING, ymin - BOUNDARY_RING,
                           xmax + BOUNDARY_RING, ymax + BOUNDARY_RING).difference(outline)
        exterior = np.asarray(ring.exterior.coords)[:-1]
        exterior.flags.writeable = False
        pieces = _convex_pieces(ring)
        for pc in pieces:
            pc.flags.writeable = False
        if len(_RINGS) >= 64:
            _RINGS.clear()
        got = _RINGS[key] = (xmin, ymin, xmax, ymax, exterior, pieces)
    return got


_PRISM_FACES: dict[int, list[int]] = {}


def _prism_faces(n: int) -> list[int]:
    """The faces of an n-gon prism in fcl.Convex's form (a list of plain ints: the Convex
    constructor copies them one by one, and Python ints convert faster than numpy's)."""
    faces = _PRISM_FACES.get(n)
    if faces is None:
        f: list[int] = []
        for i in range(1, n - 1):
            f += [3, 0, i + 1, i, 3, n, n + i, n + i + 1]
        for i in range(n):
            j = (i + 1) % n
            f += [3, i, j, n + j, 3, i, n + j, n + i]
        faces = _PRISM_FACES[n] = f
    return faces


QUERY_VERTICES_MAX = 32  # a query prism of up to this many vertices may leave its faces out (see prism)


def prism(poly: np.ndarray, z0: float = Z_LOW, z1: float = Z_HIGH, faces: bool = True) -> fcl.Convex:
    """An FCL convex prism over a convex counter-clockwise polygon (k, 2) [m].

    ``faces=False`` (for a one-off query shape, e.g. the swept hull): the vertices only. FCL
    0.7's narrow phase (libccd GJK) takes a convex's support point by a scan of its vertices
    when it has at most 32 (:data:`QUERY_VERTICES_MAX`; the faces feed only the neighbour graph
    it walks above that, and mass properties); the faces are more than half of the Convex's
    construction (~20 of ~30 us). The same collision answers on 20,000 random house drives
    (tests/motion/test_site_map_fast.py checks some)."""
    n = len(poly)
    verts = np.empty((2 * n, 3))
    verts[:n, :2] = poly
    verts[n:, :2] = poly
    verts[:n, 2] = z0
    verts[n:, 2] = z1
    if not faces and 2 * n <= QUERY_VERTICES_MAX:
        return fcl.Convex(verts, 0, [])
    f = _prism_faces(n)
    return fcl.Convex(verts, len(f) // 4, f)


HULL_SNAP = 1e-9  # [m] convex_hull_2d's grid: far below any clearance, far above float noise


def convex_hull_2d(points: np.ndarray) -> np.ndarray:
    """Counter-clockwise convex hull (Andrew's monotone chain) of (N, 2) points [m].

    Hand-written because it runs once per swept-segment query (a few microseconds here,
    where a scipy/qhull call costs ~100 us of set-up). The points are first snapped to
    :data:`HULL_SNAP` [m]: sums such as a rotated pallet's corner plus the vehicle's offset give
    coordinates equal but for an ulp (a 90 deg pallet's corner x = -2.2445454545454546 and
    -2.244545454545454); the point one ulp further left sorts first, the chain starts mid-edge,
    and the collinear test (a cross product of the ulp's size) then dropped real corners (a
    1.2 x 0.8 m pallet's C-obstacle 4.8 m^2 instead of 5.76: the vehicle planned through a
    pallet, and the route planner found no way where the drive check saw one). Snapped, equal
    coordinates are equal, and a true offset is at least the snap, far above the test's noise."""
    pts = sorted(set(map(tuple, np.round(np.asarray(points, float) / HULL_SNAP) * HULL_SNAP)))
    if len(pts) <= 2:
        return np.asarray(pts)

    def cross(o, a, b):
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])

    lower: list = []
    for p in pts:
        while len(lower) >= 2 and cross(lower[-2], lower[-1], p) <= 1e-15:
            lower.pop()
        lower.append(p)
    upper: list = []
    for p in reversed(pts):
        while len(upper) >= 2 and cross(upper[-2], upper[-1], p) <= 1e-15:
            upper.pop()
        upper.append(p)
    return np.asarray(lower[:-1] + upper[:-1])


_REQUEST = fcl.CollisionRequest()  # a yes/no query (1 contact, none computed); never modified


class _HitData:
    """What :func:`_first_hit` is handed per query: fcl's CollisionData, lighter."""

    __slots__ = ("request", "result", "hit")

    def __init__(self) -> None:
        self.request = _REQUEST
        self.result = fcl.CollisionResult()
        self.hit = False


def _first_hit(o1: fcl.CollisionObject, o2: fcl.CollisionObject, cd: _HitData) -> bool:
    """fcl broad-phase callback: the narrow phase on one candidate pair, True (stop) once a
    pair collides. A plain Python function: fcl checks its callback with inspect.isroutine,
    which is quick for a function and slow for fcl's own (Cython) default callback."""
    if cd.hit:
        return True
    fcl.collide(o1, o2, cd.request, cd.result)
    cd.hit = bool(cd.result.is_collision)
    return cd.hit


@dataclass
class _Piece:
    object_id: str
    kind: str
    polygon: np.ndarray  # convex, CCW (k, 2)
    obj: fcl.CollisionObject = field(repr=False)


class SiteMap:
    """The collision world: site objects in an FCL broad-phase manager and the vehicle
    footprint.

    ``boundary``: the site's outline (N, 2) [m] or None (unbounded site). ``bounds``
    (xmin, ymin, xmax, ymax) [m] for samplers: the boundary's box, else the objects' box
    grown by 5 m (or as given)."""

    def __reduce__(self):
        """Pickled as what it is built from (its FCL objects do not pickle; a map does not
        change once built: ``without`` / ``with_objects`` make new ones)."""
        return SiteMap, (self._given, self.footprint, self.boundary, self.bounds)

    def __init__(self, objects: Iterable[SiteObject], footprint: Footprint,
                 boundary: Sequence[Sequence[float]] | None = None,
                 bounds: tuple[float, float, float, float] | None = None) -> None:
        self.footprint = footprint
        self._given = list(objects)
        self.objects: dict[str, SiteObject] = {}
        self.pieces: list[_Piece] = []
        self._geom_owner: dict[int, int] = {}
        self.boundary = None if boundary is None else np.asarray(boundary, float)
        for ob in self._given:
            self._add(ob)
        if self.boundary is not None:
            xmin, ymin, xmax, ymax, exterior, pieces = _boundary_ring(self.boundary)
            self._add_polygon(SiteObject("boundary", "boundary", exterior, 0.0), pieces)
            self.bounds = (xmin, ymin, xmax, ymax) if bounds is None else bounds
        elif bounds is not None:
            self.bounds = bounds
        else:
            if self.pieces:
                allp = np.vstack([p.polygon for p in self.pieces])
                lo, hi = allp.min(axis=0) - 5.0, allp.max(axis=0) + 5.0
                self.bounds = (float(lo[0]), float(lo[1]), float(hi[0]), float(hi[1]))
            else:
                self.bounds = (-10.0, -10.0, 10.0, 10.0)
        self.manager = fcl.DynamicAABBTreeCollisionManager()
        if self.pieces:
            self.manager.registerObjects([p.obj for p in self.pieces])
        self.manager.setup()
        hl, hw = footprint.half_extents
        self._vehicle = fcl.CollisionObject(fcl.Box(2 * hl, 2 * hw, Z_HIGH - Z_LOW), fcl.Transform())
        # for turns on the spot: the footprint padded by ROTATION_PAD
        self._vehicle_rot = fcl.CollisionObject(
            fcl.Box(2 * hl + 2 * ROTATION_PAD, 2 * hw + 2 * ROTATION_PAD, Z_HIGH - Z_LOW), fcl.Transform())

    # ---------------------------------------------------------------- construction
    def _add(self, ob: SiteObject) -> None:
        poly = np.asarray(ob.polygon, float)
        if poly.ndim != 2 or poly.shape[1] != 2 or len(poly) < 3:
            raise SiteMapError(f"{ob.kind} {ob.id}: polygon needs >= 3 points (x, y)")
        key = (poly.tobytes(), poly.shape)
        pieces = _PIECES.get(key)
        if pieces is None:
            shp = Polygon(poly)
            if shp.area <= 1e-12:
                raise SiteMapError(f"{ob.kind} {ob.id}: polygon has no area")
            pieces = _keep_pieces(key, _convex_pieces(shp))
        self._add_polygon(SiteObject(ob.id, ob.kind, poly, ob.height), pieces)

    def _add_polygon(self, ob: SiteObject, pieces: list[np.ndarray]) -> None:
        if ob.id in self.objects:
            raise SiteMapError(f"duplicate site object id {ob.id!r}")
        self.objects[ob.id] = ob
        for piece in pieces:
            geom = prism(piece)
            obj = fcl.CollisionObject(geom, fcl.Transform())
            self._geom_owner[id(geom)] = len(self.pieces)
            self.pieces.append(_Piece(ob.id, ob.kind, piece, obj))

    def without(self, ids: Iterable[str]) -> "SiteMap":
        """A copy of this map without the given object ids ("boundary" drops the boundary)."""
        drop = set(ids)
        return SiteMap([o for o in self._given if o.id not in drop], self.footprint,
                       None if "boundary" in drop else self.boundary, self.bounds)

    def with_objects(self, extra: Iterable[SiteObject]) -> "SiteMap":
        """A copy of this map with more objects (e.g. pallets) added."""
        return SiteMap(self._given + list(extra), self.footprint, self.boundary, self.bounds)

    # ---------------------------------------------------------------- queries
    def _place(self, obj: fcl.CollisionObject, x: float, y: float, yaw: float) -> None:
        half = 0.5 * yaw
        obj.setTransform(fcl.Transform((math.cos(half), 0.0, 0.0, math.sin(half)),
                                       (x, y, 0.5 * (Z_LOW + Z_HIGH))))

    def _collides(self, obj: fcl.CollisionObject) -> bool:
        """Does ``obj`` touch any piece: FCL's broad phase, then the narrow phase on the pairs
        whose boxes overlap until one collides (:func:`_first_hit`; fcl's default callback
        goes on through every pair, the answer is the same)."""
        cd = _HitData()
        self.manager.collide(obj, cd, _first_hit)
        return cd.hit

    def _hits(self, obj: fcl.CollisionObject) -> list[str]:
        cd = fcl.CollisionData(request=fcl.CollisionRequest(num_max_contacts=100000, enable_contact=True))
        self.manager.collide(obj, cd, fcl.defaultCollisionCallback)
        ids: list[str] = []
        for c in cd.result.contacts:
            for g in (c.o1, c.o2):
                k = self._geom_owner.get(id(g))
                if k is not None and self.pieces[k].object_id not in ids:
                    ids.append(self.pieces[k].object_id)
        return ids

    def collides(self, x: float, y: float, yaw: float) -> bool:
        """True when the footprint at (x, y, yaw) overlaps any object (boundary included)."""
        self._place(self._vehicle, x, y, yaw)
        return self._collides(self._vehicle)

    def clearance(self, x: float, y: float, yaw: float) -> float:
        """FCL distance [m] from the footprint at the pose to the nearest object (inf when the
        site is empty); <= 0 when colliding."""
        if not self.pieces:
            return math.inf
        self._place(self._vehicle, x, y, yaw)
        dd = fcl.DistanceData(request=fcl.DistanceRequest())
        self.manager.distance(self._vehicle, dd, fcl.defaultDistanceCallback)
        return float(dd.result.min_distance)

    def is_free(self, x: float, y: float, yaw: float) -> tuple[bool, float]:
        """Is the vehicle at (x [m], y [m], yaw [rad]) collision-free, and its clearance [m]
        (distance to the nearest object; 0.0 when it collides)."""
        if self.collides(x, y, yaw):
            return False, 0.0
        return True, max(self.clearance(x, y, yaw), 0.0)

    def is_free_batch(self, poses: np.ndarray, with_clearance: bool = True) -> tuple[np.ndarray, np.ndarray]:
        """:meth:`is_free` over (N, 3) poses -> (ok (N,) bool, clearance (N,) [m]; NaN when
        ``with_clearance`` is False)."""
        poses = np.atleast_2d(np.asarray(poses, float))
        ok = np.zeros(len(poses), bool)
        clr = np.full(len(poses), np.nan)
        if not with_clearance and len(poses) >= BATCH_MIN:
            return ~self.collides_batch(poses), clr
        for i, (x, y, yaw) in enumerate(poses):
            ok[i] = not self.collides(x, y, yaw)
            if with_clearance:
                clr[i] = max(self.clearance(x, y, yaw), 0.0) if ok[i] else 0.0
        return ok, clr

    def collides_batch(self, poses: np.ndarray) -> np.ndarray:
        """(N,) bool: :meth:`collides` for (N, 3) poses at once: the footprints' rectangles
        against the objects' convex pieces (the polygons FCL's prisms are built from) in a
        shapely STRtree. The same test in the plane as FCL's; only exact touching (measure
        zero) may differ."""
        poses = np.atleast_2d(np.asarray(poses, float))
        if len(poses) == 0 or not self.pieces:
            return np.zeros(len(poses), bool)
        tree = self._piece_tree()
        hl, hw = self.footprint.half_extents
        c, s_ = np.cos(poses[:, 2]), np.sin(poses[:, 2])
        loc = np.array([(hl, hw), (-hl, hw), (-hl, -hw), (hl, -hw)])
        cx = poses[:, 0, None] + c[:, None] * loc[None, :, 0] - s_[:, None] * loc[None, :, 1]
        cy = poses[:, 1, None] + s_[:, None] * loc[None, :, 0] + c[:, None] * loc[None, :, 1]
        rects = shapely.polygons(np.stack([cx, cy], axis=2))
        hit = np.zeros(len(poses), bool)
        pairs = tree.query(rects, predicate="intersects")
        hit[pairs[0]] = True
        return hit

    def _piece_tree(self) -> shapely.STRtree:
        """The convex pieces' polygons in a shapely STRtree (built on first use)."""
        if getattr(self, "_tree", None) is None:
            self._tree = shapely.STRtree([Polygon(pc.polygon) for pc in self.pieces])
        return self._tree

    def _corners_at(self, yaw: float) -> tuple:
        """The footprint's corners relative to its centre at ``yaw`` [m], CCW from (+l, +w):
        kept for the last yaw asked (a leg's checks all share one)."""
        cached = self.__dict__.get("_corners_cache")
        if cached is not None and cached[0] == yaw:
            return cached[1]
        hl, hw = self.footprint.half_extents
        c, sn = math.cos(yaw), math.sin(yaw)
        corners = tuple((c * a - sn * b, sn * a + c * b) for a, b in ((hl, hw), (-hl, hw), (-hl, -hw), (hl, -hw)))
        self.__dict__["_corners_cache"] = (yaw, corners)
        return corners

    def _swept(self, p: Sequence[float], q: Sequence[float], yaw: float) -> fcl.CollisionObject:
        """FCL object of the area the footprint sweeps translating p -> q at ``yaw``
        (:meth:`_swept_polygon`'s prism, vertices only)."""
        return fcl.CollisionObject(prism(self._swept_polygon(p, q, yaw), faces=False))  # identity transform

    def _swept_polygon(self, p: Sequence[float], q: Sequence[float], yaw: float) -> np.ndarray:
        """(k, 2) [m] CCW: the area the footprint sweeps translating p -> q at ``yaw``.

        The hull of a rectangle and its translate by d, built directly: the rectangle's
        corners from the one extreme to the left of d to the one extreme to the right
        (counter-clockwise, the trailing side) at p, then the rest (the leading side) at q."""
        corners = self._corners_at(yaw)
        px, py, qx, qy = p[0], p[1], q[0], q[1]
        dx, dy = qx - px, qy - py
        side = [-dy * x + dx * y for x, y in corners]  # . left normal of d
        kmax = max(range(4), key=side.__getitem__)
        kmin = min(range(4), key=side.__getitem__)
        trail = [(kmax + i) % 4 for i in range((kmin - kmax) % 4 + 1)]  # kmax -> kmin at p
        lead = [(kmin + i) % 4 for i in range((kmax - kmin) % 4 + 1)]  # kmin -> kmax at q
        poly = [(px + corners[k][0], py + corners[k][1]) for k in trail] + \
               [(qx + corners[k][0], qy + corners[k][1]) for k in lead]
        return np.asarray(poly)

    def segment_free(self, p: Sequence[float], q: Sequence[float], yaw: float) -> bool:
        """Exact check of a straight drive from p to q [m] at constant yaw [rad]: the swept
        area (convex hull of the footprint at both ends) against every object.

        Answers are kept per map (:data:`SEGMENT_MEMO`; OMPL and the refinements ask the same
        drive again, about one query in four on the house), and a drive whose footprint at
        its end or half way collides is refused on the footprint's (cheap, reused) FCL box: it
        lies inside the swept area, so the hull collides too (the answer without building the
        hull, ~7 us against ~45; OMPL's colliding drives are three in four, and one end or the
        middle collides in two of those three on the house)."""
        key = (float(p[0]), float(p[1]), float(q[0]), float(q[1]), float(yaw))
        memo = self.__dict__.setdefault("_segment_memo", {})
        ok = memo.get(key)
        if ok is None:
            if math.hypot(q[0] - p[0], q[1] - p[1]) < 1e-12:
                ok = not self.collides(p[0], p[1], yaw)
            elif self.collides(q[0], q[1], yaw) or self.collides(0.5 * (p[0] + q[0]), 0.5 * (p[1] + q[1]), yaw):
                ok = False
            else:
                ok = not self._collides(self._swept(p, q, yaw))
            if len(memo) >= SEGMENT_MEMO:
                memo.clear()
            memo[key] = ok
        return ok

    def rotation_free(self, x: float, y: float, yaw0: float, yaw1: float) -> bool:
        """A turn on the spot at (x, y) from yaw0 to yaw1 [rad] (the short way) is free: the
        footprint padded by ROTATION_PAD is checked at yaw steps small enough that no corner
        moves more than 2*ROTATION_PAD between steps (so the padded samples cover the sweep)."""
        return not self.rotation_blockers(x, y, yaw0, yaw1, first_only=True)

    def rotation_blockers(self, x: float, y: float, yaw0: float, yaw1: float,
                          first_only: bool = False) -> list[str]:
        """Ids of the objects a turn on the spot hits (see :meth:`rotation_free`)."""
        hl, hw = self.footprint.half_extents
        reach = math.hypot(hl + ROTATION_PAD, hw + ROTATION_PAD) + ROTATION_CLEAR  # any padded sample's extent
        if not self.pieces or not len(self._piece_tree().query(shapely.Point(x, y), predicate="dwithin",
                                                                distance=reach)):
            return []  # nothing near: every sample is free (FCL's answer, without the ~400 queries)
        dyaw = wrap_angle(yaw1 - yaw0)
        step = 2 * ROTATION_PAD / max(self.footprint.radius, 1e-9)
        n = max(int(math.ceil(abs(dyaw) / step)), 1)
        hit: list[str] = []
        for k in range(n + 1):
            self._place(self._vehicle_rot, x, y, yaw0 + dyaw * k / n)
            if self._collides(self._vehicle_rot):
                for i in self._hits(self._vehicle_rot):
                    if i not in hit:
                        hit.append(i)
                if first_only:
                    return hit
        return hit

    def blockers(self, x: float, y: float, yaw: float) -> list[str]:
        """Ids of the objects the footprint at the pose overlaps."""
        self._place(self._vehicle, x, y, yaw)
        return self._hits(self._vehicle)

    def segment_blockers(self, p: Sequence[float], q: Sequence[float], yaw: float) -> list[str]:
        """Ids of the objects a straight drive p -> q at yaw hits."""
        return self._hits(fcl.CollisionObject(prism(self._swept_polygon(p, q, yaw))))  # with faces: contacts asked

    def nearest_object(self, x: float, y: float) -> str | None:
        """The id of the object whose polygon is nearest to the point (x, y) [m]."""
        if not self.objects:
            return None
        pt = shapely.Point(x, y)
        best = min(self.pieces, key=lambda pc: Polygon(pc.polygon).distance(pt))
        return best.object_id


