"""The site planner's fixed inputs (:mod:`kbts.site` §1-3): the world before the build (walls,
obstacles, given pallets), the world as built after any set of bricks, the candidate stations
and which bricks each reaches, the localiser and which stops it admits. Made once per plan by
:func:`site_context`; every later phase (:mod:`kbts.site_stops`, :mod:`kbts.site_build`)
reads it. Site frame, [m], [rad]."""
from __future__ import annotations

import time
from dataclasses import dataclass, field
from typing import Callable, Sequence

import numpy as np
from scipy.sparse import csr_matrix

from kbts.pallet_place import validate_pallets
from kbts.reach import estimate_peak_memory, reach_pair_count, reach_sets
from kbts.site_localization import POSTS_WARNING, site_localiser
from kbts.site_options import SiteOptions
from kbts.site_types import SiteError
from kbts.site_world import built_walls, static_objects, wall_occluders
from kbts.stack import PlacedPallet, slot_poses
from kbts.stations import _Candidates, _candidates, _lower_bound, _outside_reference, _unreachable_error
from motion.progress import check_cancel, report
from motion.site_map import Footprint, SiteMap, SiteObject, pallet_object


WORLD_MEMO = 48  # worlds as built kept by world_at
MAP_MEMO = 96  # site maps kept by world_with, by their objects' geometry
ADMISSIBLE_MEMO = 256  # walls as built whose stops' localisation answers _admissible keeps


@dataclass
class SiteContext:
    """What every phase of :func:`kbts.site.plan_site_work` reads: the plan, its layout (bricks
    in build order), catalogue, robot and options; the static world; and, after
    :func:`site_context` (unless the plan has no bricks), the candidate stations, their reach,
    the set-cover figures, the reference pose on the open site and the localiser."""

    plan: object
    layout: object
    catalog: object
    robot: object
    opts: SiteOptions
    footprint: Footprint
    given_pallets: list[PlacedPallet]
    fixed: list[SiteObject]  # obstacles and given pallets: never move during the build
    base_map: SiteMap  # the finished walls, obstacles and given pallets
    open_map: SiteMap  # before any brick is laid
    progress: object = None
    cancel: object = None
    warnings: list[str] = field(default_factory=list)
    phase: dict[str, float] = field(default_factory=dict)  # [s] wall time per phase
    phase_cpu: dict[str, float] = field(default_factory=dict)  # [s] CPU time per phase (and part)
    brick_h: dict[str, float] = field(default_factory=dict)  # brick type -> height [m]
    poses: np.ndarray | None = None  # (n, 4) brick centres (x, y, z, yaw)
    start: np.ndarray | None = None  # (3,) the vehicle's start, or None
    cands: _Candidates | None = None
    reach: csr_matrix | None = None  # (candidates, bricks) reachable pairs
    lower: int = 0  # the wall-over-stretch estimate (kbts.stations._lower_bound)
    stretch: float = 0.0
    ref: np.ndarray | None = None  # a pose on the open site (access is judged from it)
    loc: object = None  # kbts.site_localization.Localiser, or None: not checked
    posts: np.ndarray | None = None  # (K, 3) proposed reflector posts [m]
    # the plan's kbts.arm_probes._Prober (made on first use), or None: the collision check is off;
    # the stops' laying order weighs the place moves with it (kbts.station_work)
    prober: Callable[[], object] | None = None
    # answers that depend only on the geometry asked about, kept across the plans built for the
    # collision repair (kbts.site_pallets.SitePallets.drive_ok, kbts.site_build's routes)
    memo: dict = field(default_factory=dict)
    _worlds: dict = field(default_factory=dict, repr=False)  # laid bricks -> world (world_at)
    _maps: dict = field(default_factory=dict, repr=False)  # objects' geometry -> map (world_with)
    _adm_memo: dict = field(default_factory=dict, repr=False)  # occluders -> (known, admissible) per candidate

    def repropose_posts(self) -> bool:
        """With ``reflectors: "auto"``, once: the reflector posts chosen again counting only
        the stops usable with every wall finished (:func:`kbts.site_localization.usable_reach`),
        for when the station search could not lay every brick from stops that localise; the
        localiser, posts and the posts' warning replaced. False when not tried or no other posts."""
        if self.loc is None or self.opts.reflector_mode != "auto" or self.memo.get("reproposed"):
            return False
        self.memo["reproposed"] = True
        warnings = [w for w in self.warnings if POSTS_WARNING not in w]
        loc, posts = site_localiser(self.plan, self.layout, self.robot, self.opts, self.cands, self.reach, warnings,
                                    usable=_usable_when_built(self))
        if len(posts) == len(self.posts) and np.allclose(posts, self.posts):
            return False
        self.warnings[:] = warnings
        self.loc, self.posts = loc, posts
        self._adm_memo.clear()
        return True

    @staticmethod
    def clock() -> tuple[float, float]:
        """(wall, CPU) now [s], for :meth:`lap`."""
        return time.perf_counter(), time.process_time()

    def lap(self, name: str, t0: tuple[float, float], wall: bool = True) -> None:
        """Add the wall and CPU time since ``t0`` (:meth:`clock`) to phase ``name``; ``wall``
        False: CPU only (a part of a phase)."""
        if wall:
            self.phase[name] = self.phase.get(name, 0.0) + time.perf_counter() - t0[0]
        self.phase_cpu[name] = self.phase_cpu.get(name, 0.0) + time.process_time() - t0[1]

    @property
    def given(self) -> bool:
        """The plan gives its pallets (not ``"auto"``)."""
        return self.plan.pallets != "auto"

    @property
    def n(self) -> int:
        return len(self.layout.bricks)

    def world_at(self, laid_bricks: np.ndarray, extra: Sequence[SiteObject] = ()) -> SiteMap:
        """The vehicle's world once ``laid_bricks`` ((n,) bool) are laid: the built parts of the
        walls, the fixed objects, plus ``extra``. Without ``extra`` the last ``WORLD_MEMO``
        worlds are kept by their laid bricks (the station search asks the same world again and
        again; a map does not change once built, and it keeps what it has worked out, e.g. its
        free space per yaw)."""
        if len(extra):
            return self.world_with(built_walls(self.plan, self.layout, laid_bricks), extra)
        laid = np.asarray(laid_bricks, bool)
        key = laid.tobytes()
        memo = self._worlds
        if key in memo:
            memo[key] = memo.pop(key)  # the most recent last
            return memo[key]
        world = memo[key] = self.world_with(built_walls(self.plan, self.layout, laid), ())
        if len(memo) > WORLD_MEMO:
            del memo[next(iter(memo))]
        return world

    def world_with(self, walls: list[SiteObject], extra: Sequence[SiteObject] = ()) -> SiteMap:
        """The vehicle's world with these built ``walls`` (:func:`kbts.site_world.built_walls`).
        The last ``MAP_MEMO`` maps are kept by their objects (ids, kinds, polygons, heights):
        different laid sets often build the same walls (a stretch's footprint is that of its
        laid bricks in any course), and a map, with all it works out (free space per yaw, turn
        zone), is a function of its objects alone."""
        objs = walls + list(extra)
        key = tuple((o.id, o.kind, np.asarray(o.polygon, float).tobytes(), np.shape(o.polygon), float(o.height))
                    for o in objs)
        memo = self._maps
        if key in memo:
            memo[key] = memo.pop(key)  # the most recent last
            return memo[key]
        world = memo[key] = SiteMap(self.fixed + objs, self.footprint, boundary=self.plan.site.boundary,
                                    bounds=self.open_map.bounds)
        if len(memo) > MAP_MEMO:
            del memo[next(iter(memo))]
        return world

    def _admissible(self, world, present: np.ndarray, sel: np.ndarray) -> np.ndarray:
        """Stops that localise with the walls standing in the unbuilding (conservative: the
        stop's own bricks are counted as built when the vehicle arrives). A stop's answer
        depends only on its pose and the occluders (each stop is judged on its own), so the
        answers are kept per set of walls as built (``ADMISSIBLE_MEMO`` of them): the search
        asks the same candidates against the same walls again and again."""
        rows = np.arange(len(self.cands.poses))[sel]
        occ = wall_occluders(self.plan, self.layout, present)
        key = tuple((o.polygon.tobytes(), o.polygon.shape, float(o.height)) for o in occ)
        memo = self._adm_memo
        if key in memo:
            known, value = memo[key] = memo.pop(key)  # the most recent last
        else:
            known, value = memo[key] = np.zeros(len(self.cands.poses), bool), np.zeros(len(self.cands.poses), bool)
            if len(memo) > ADMISSIBLE_MEMO:
                del memo[next(iter(memo))]
        todo = np.unique(rows[~known[rows]])
        if len(todo):
            value[todo] = self.loc.admissible(self.cands.poses[todo], occ)
            known[todo] = True
        return value[rows]

    @property
    def adm(self):
        """The localisation filter of stops (``admissible(world, present, rows)``), or None."""
        return self._admissible if self.loc is not None else None


def site_world(plan, layout, catalog, robot, opts: SiteOptions, progress=None, cancel=None) -> SiteContext:
    """§1: the static world (given pallets validated). Nothing about stops yet."""
    b = layout.bricks
    footprint = Footprint(robot.platform.length, robot.platform.width)
    brick_types = set(map(str, np.unique(b.brick))) if len(b) else set()
    report(progress, "site: world", 0, 5)
    given_pallets = validate_pallets(plan, catalog, brick_types) if plan.pallets != "auto" else []
    static = static_objects(plan)
    boundary = plan.site.boundary
    fixed = [o for o in static if o.kind != "wall"] + [pallet_object(p.id, p.x, p.y, p.yaw, p.type.length,
                                                                       p.type.width) for p in given_pallets]
    base_map = SiteMap(static + fixed[len(plan.site.obstacles):], footprint, boundary=boundary)
    open_map = SiteMap(fixed, footprint, boundary=boundary)
    return SiteContext(plan, layout, catalog, robot, opts, footprint, given_pallets, fixed, base_map, open_map,
                       progress, cancel)


def site_context(ctx: SiteContext) -> SiteContext:
    """§2-3 on a world from :func:`site_world` of a plan with bricks: the start checked, the
    candidate stations (free on the open site), their reach (with given pallets: only stops
    that reach a whole pallet of the type), the set-cover estimate, the reference pose and
    the localiser (reflector posts proposed with ``reflectors: "auto"``)."""
    plan, layout, robot, opts = ctx.plan, ctx.layout, ctx.robot, ctx.opts
    b = layout.bricks
    n = len(b)
    arm, platform = robot.arm, robot.platform
    brick_types = set(map(str, np.unique(b.brick)))
    ctx.brick_h = {t: ctx.catalog.brick(t).height for t in brick_types}
    ctx.poses = poses = np.c_[b.x, b.y, b.z, b.yaw].astype(float)
    ctx.start = start = np.asarray(plan.site.start, float) if plan.site.start is not None else None
    if start is not None and ctx.base_map.collides(*start):
        raise SiteError(f"the vehicle start ({start[0]:.3f}, {start[1]:.3f}) m overlaps "
                        f"{', '.join(ctx.base_map.blockers(*start))}", code="start_in_collision", path="site.start")

    report(ctx.progress, "site: candidate stations", 1, 5)
    check_cancel(ctx.cancel, "site planning")
    t0 = ctx.clock()
    cands = _candidates(plan, ctx.footprint)
    free, _ = ctx.open_map.is_free_batch(cands.poses, with_clearance=False)
    ctx.cands = cands = _Candidates(cands.poses[free], cands.side[free], cands.wall[free])
    if len(cands.poses) == 0:
        if plan.site.floor is not None:
            raise SiteError(f"no vehicle station on the floor at {plan.site.floor.z:.3f} m beside any wall: its "
                            "outline (without site.floor.outline: the outer hull of the walls) leaves the vehicle "
                            "no room; give the slab's edge as site.floor.outline", code="no_stations",
                            path="site.floor.outline")
        raise SiteError("no collision-free vehicle station beside any wall", code="no_stations")
    pairs = reach_pair_count(platform, cands.poses, poses)
    need = estimate_peak_memory(n, len(cands.poses), pairs)
    if need > opts.memory_limit:
        raise SiteError(f"site planning of {n} bricks from {len(cands.poses)} candidate stops would need about "
                        f"{need / 1024 ** 3:.1f} GB, over the limit of {opts.memory_limit / 1024 ** 3:.1f} GB "
                        "(options.site.memory_limit): split the plan into shorter walls or plan without the site",
                        code="site_too_large", path="options.site.memory_limit")
    ctx.lap("candidates", t0)
    t0 = ctx.clock()
    reach = reach_sets(arm, platform, cands.poses, poses)
    if ctx.given:
        # a candidate serves a brick type only when it reaches every slot of a given pallet of it
        given_pallets = ctx.given_pallets
        serves = np.zeros((len(cands.poses), len(given_pallets)), bool)
        for k, p in enumerate(given_pallets):
            slots = slot_poses(p, ctx.brick_h[p.brick], np.arange(p.capacity))
            serves[:, k] = reach_sets(arm, platform, cands.poses, slots).getnnz(axis=1) == p.capacity
        coo = reach.tocoo()
        keep = np.ones(coo.nnz, bool)
        for t in brick_types:
            ok_t = serves[:, [k for k, p in enumerate(given_pallets) if p.brick == t]].any(axis=1)
            keep &= ~((b.brick[coo.col] == t) & ~ok_t[coo.row])
            if not np.any(ok_t):
                raise SiteError(f"no station reaches a whole given pallet of brick {t} and its bricks",
                                code="pallet_out_of_reach", path="pallets")
        reach = csr_matrix((coo.data[keep], (coo.row[keep], coo.col[keep])), shape=reach.shape)
    ctx.reach = reach
    ctx.lower, ctx.stretch = _lower_bound(plan, layout, reach)
    uncovered = reach.getnnz(axis=0) == 0
    if uncovered.any():
        raise _unreachable_error(layout, arm, platform, cands, poses, np.flatnonzero(uncovered))

    ctx.lap("reach", t0)
    report(ctx.progress, "site: stations", 2, 5)
    ctx.ref = _floor_reference(ctx) if plan.site.floor is not None else _outside_reference(plan, cands)
    t0 = ctx.clock()
    ctx.loc, ctx.posts = site_localiser(plan, layout, robot, opts, cands, reach, ctx.warnings)
    ctx.lap("reflectors", t0)
    return ctx


def _floor_reference(ctx: SiteContext) -> np.ndarray:
    """The open site's pose on a floor of its own (an upper storey's slab, :mod:`kbts.site_floor`):
    there is no outside to build from, the vehicle is set on the slab and stays inside its
    outline; access is judged from the candidate free with every wall finished (where the
    vehicle still stands when the storey is built) farthest from the walls (a room's middle,
    the widest room's when there are several)."""
    import shapely

    world = ctx.base_map
    poses = ctx.cands.poses
    free = ~world.collides_batch(poses)
    if not free.any():
        raise SiteError("no free vehicle station on the floor once its walls stand: the floor's outline "
                        "(site.floor.outline) leaves the vehicle no room beside the walls", code="no_stations",
                        path="site.floor.outline")
    walls = shapely.union_all([shapely.Polygon(o.polygon) for o in static_objects(ctx.plan)])
    idx = np.flatnonzero(free)
    d = shapely.distance(walls, shapely.points(poses[idx, :2]))
    return poses[idx[int(np.argmax(d))]]


def _usable_when_built(ctx: SiteContext) -> np.ndarray:
    """(M,) bool: the candidate stops free and connected to the open site with every wall
    finished (the world the reflector posts are chosen against, :mod:`kbts.site_localization`)."""
    from kbts.site_world import connected_to

    world = ctx.world_at(np.ones(ctx.n, bool))
    poses = ctx.cands.poses
    ok = ~world.collides_batch(poses)
    if ok.any():
        ok[ok] = connected_to(world, ctx.ref, poses[ok])
    return ok
