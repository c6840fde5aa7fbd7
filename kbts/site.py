"""Site planning: pallets, vehicle stations, laying order per station, routes (issue 4 §2-4,
issue 17, issue 19 §2).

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
   given pallet of that type (auto pallets are placed beside the station, see 5). Reach is
   a sparse matrix of the (stop, brick) pairs within ``MAX_REACH_PREFILTER`` of the arm axis,
   found with a k-d tree (:func:`kbts.reach.reach_sets`): memory and time near-linear in the
   bricks; a plan whose estimated peak exceeds ``options.memory_limit`` is refused first.
4. **Stations** (:mod:`kbts.stations`): the build planned backwards as unbuilding the
   finished walls, with the vehicle on the open site: each step the stop, free and drivable
   in the world as it then stands (walls as built, :func:`built_walls`), that takes away the
   most bricks (those nothing rests on any more); ties (``NEAR_BEST``) to the nearest. Reversed,
   this keeps the build order and never walls the vehicle in (obstacles only grow during the
   build, so a stop reachable in the taller world is reachable when the vehicle goes there).
   Fewest stops first (greedy), then driving distance (nearest). Lintels are set at the stop
   that lays their last support. A stop must also localise (:mod:`kbts.site_localization`:
   >= 3 reflectors visible past the walls standing then, GDOP within the error budget's
   limit), with reflector posts proposed where the plan's do not suffice
   (``options.reflectors``). Then the search over the greedy's stops
   (:mod:`kbts.station_search`: stop elimination, exact per try, a large-neighbourhood
   search, rollouts over the unbuilding; on small sites the build-order MILP of
   :mod:`kbts.station_order`, whose bound raises the site's when higher), bounded by a work budget (``options.optimise_repairs``: the same stations on any
   machine) with ``options.optimise_seconds`` only a safety cap, warned about when hit.
5. **Pallets** (``"auto"``): when a stop needs bricks of a type and no pallet of that type with
   bricks left is reachable, a full pallet is put beside the vehicle, in front of or behind it
   or around the arm, at the spot whose every slot the arm reaches from that stop, whose deck
   overlaps no wall (with margin), obstacle, other pallet, station footprint or driving
   corridor (the straight drives between consecutive stops) and is clear of the arm placing the
   stop's bricks, with the shortest estimated transfers to the mortar applicator and the wall
   (rule ``pallet-spot-shortest-transfers``, :mod:`kbts.pallet_place`, :mod:`kbts.applicator`;
   named in the output's ``placed_by``). Depletion: slots are taken top layer first
   (:mod:`kbts.stack`). A part-used pallet stays for the next stop only when it passes there the
   same checks (rule ``pallet-kept-if-valid-at-next-stop``, :mod:`kbts.pallet_reuse`); else a
   new one continues it, and the decision is listed (``kept_for_next_stop``).
6. **Routes** (:func:`motion.route.plan_route`) from the start (``site.start``; none when it is
   not given: the vehicle starts at the first stop) through the stops, around pallets too.

7. **Schedule** (:mod:`kbts.site_schedule`): robot hours and days on the work calendar.
8. **Arm collisions** (:mod:`kbts.arm_collision`): every brick's place move checked with FCL
   against what is built, the pallets and the vehicle; a colliding brick is moved locally
   (:mod:`kbts.site_repair`: to another stop of the plan, the brick it touches laid later, or a
   new stop after its own), and pallets, routes and the check are redone, up to
   ``COLLISION_REPAIRS`` rounds; what still collides is a warning or (``collisions: "error"``)
   an error naming the bricks. ``station_search.seconds``: wall time per phase.

Lower bound on the stop count (:func:`kbts.stations.cover_lower_bound`): the minimum set cover
of the bricks by the candidates' reach (HiGHS MILP, its dual bound when time runs out; above
``MILP_MAX_BRICKS`` of the rarest-reached bricks and a spread of the rest, still a bound), or a
brick packing: no plan can beat it, whatever the build order. Access is counted
(:mod:`kbts.station_bounds`): a candidate cut off from the open site, not free or not localising
once the bricks a brick rests on stand cannot lay that brick in any plan that keeps the access
rule, so it is left out of that brick's cover (the room: 2 -> 3; two stops inside the room reach
every brick, but the vehicle cannot get out of the room once the walls stand, its
door, 0.91 m, is narrower than the vehicle). The stops lay lift by lift (the masonry
``lift_per_day`` rule, ``masonry-lift``), and the bound counts it: each lift's cover, summed,
less one per boundary between lifts (:func:`kbts.station_bounds.lift_cover_bound`). ``station_search`` in the summary
also gives the old estimate, total wall length over the longest stretch one stop covers
(``wall_over_stretch``), which a stop at a corner can beat.

Outputs for the program (:func:`kbts.program.build_program` and so the simulator use them): the
reflectors a stop was checked against are ``SitePlan.reflectors`` (the plan's, then the
proposed posts ``SitePlan.reflector_posts``), each stop's check on arrival is
``SitePlan.localisation``, each stop's work day is ``SitePlan.schedule["station_day"]``, and
each stop's applicator mount and laying order, worked out once per plan built
(:mod:`kbts.station_work`), is ``SitePlan.station_work``: the schedule, the collision check and
the program run the stop's bricks so.
"""
from __future__ import annotations

import logging
import time
from dataclasses import replace
from typing import Sequence

import numpy as np
from scipy.sparse import csr_matrix

from kbts.arm_collision import check_place_moves
from kbts.applicator_body import mount_clearance
from kbts.pallet_place import _place_pallet, arm_points, validate_pallets
from kbts.pallet_reuse import RULE_PALLET_KEPT, ReuseDecision, reuse_failure  # noqa: F401
from kbts.program import ParameterSets
from kbts.reach import (arm_base_pose, estimate_peak_memory, reach_margins, reach_matrix,  # noqa: F401
                        reach_pair_count, reach_pairs, reach_sets)
from kbts.site_localization import MIN_REFLECTORS, post_candidates, propose_posts, site_localiser
from kbts.site_options import SiteOptions
from kbts.site_plan import SitePlan  # noqa: F401 (re-exported: kbts.site.SitePlan)
from kbts.site_repair import repair_collisions
from kbts.site_schedule import plan_schedule
from kbts.site_types import Pick, SiteError, Station
from kbts.site_world import (WALL_MARGIN, built_walls, connected_to, drivable, static_objects,  # noqa: F401
                             wall_footprint, wall_occluders)
from kbts.stack import PlacedPallet, StackState, slot_poses
from kbts.station_bounds import access_restricted, lift_cover_bound
from kbts.stations import (RULE_LIFT, _Candidates, _candidates, _lower_bound, _outside_reference, _plan_stations,
                           _unreachable_error, cover_lower_bound, item_lifts, without_lifts)
from kbts.station_search import optimise_stations
from kbts.station_work import plan_station_work
from motion.progress import check_cancel, report
from motion.route import Route, RouteError, plan_route
from motion.site_map import Footprint, SiteMap, SiteObject, box_corners, pallet_object  # noqa: F401

log = logging.getLogger(__name__)

COLLISION_REPAIRS = 3  # rounds of moving bricks whose place move collides to another stop

# ------------------------------------------------------------------------------ main
def plan_site_work(plan, layout, catalog, robot, progress=None, cancel=None,
                   route_time_limit: float = 0.25, options: SiteOptions | dict | None = None) -> SitePlan:
    """Pallets, stations, laying order and routes for a laid-out plan (module docstring);
    ``options``: :class:`kbts.site_options.SiteOptions` (or its dict)."""
    opts = SiteOptions.from_dict(options)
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
    phase: dict[str, float] = {}  # [s] wall time per phase (search["phase_time_s"])
    t0 = time.perf_counter()
    cands = _candidates(plan, footprint)
    free, _ = open_map.is_free_batch(cands.poses, with_clearance=False)
    cands = _Candidates(cands.poses[free], cands.side[free], cands.wall[free])
    if len(cands.poses) == 0:
        raise SiteError("no collision-free vehicle station beside any wall", code="no_stations")
    pairs = reach_pair_count(platform, cands.poses, poses)
    need = estimate_peak_memory(n, len(cands.poses), pairs)
    if need > opts.memory_limit:
        raise SiteError(f"site planning of {n} bricks from {len(cands.poses)} candidate stops would need about "
                        f"{need / 1024 ** 3:.1f} GB, over the limit of {opts.memory_limit / 1024 ** 3:.1f} GB "
                        "(options.site.memory_limit): split the plan into shorter walls or plan without the site",
                        code="site_too_large", path="options.site.memory_limit")
    phase["candidates"] = time.perf_counter() - t0
    t0 = time.perf_counter()
    reach = reach_sets(arm, platform, cands.poses, poses)
    if given:
        # a candidate serves a brick type only when it reaches every slot of a given pallet of it
        serves = np.zeros((len(cands.poses), len(given_pallets)), bool)
        for k, p in enumerate(given_pallets):
            slots = slot_poses(p, brick_h[p.brick], np.arange(p.capacity))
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
    lower, stretch = _lower_bound(plan, layout, reach)
    uncovered = reach.getnnz(axis=0) == 0
    if uncovered.any():
        raise _unreachable_error(layout, arm, platform, cands, poses, np.flatnonzero(uncovered))

    # stations: cover, connectivity, order ------------------------------------------------
    phase["reach"] = time.perf_counter() - t0
    report(progress, "site: stations", 2, 5)
    ref = _outside_reference(plan, cands)
    t0 = time.perf_counter()
    loc, posts = site_localiser(plan, layout, robot, opts, cands, reach, warnings)
    phase["reflectors"] = time.perf_counter() - t0

    def admissible(world, present: np.ndarray, sel: np.ndarray) -> np.ndarray:
        """Stops that localise with the walls standing in the unbuilding (conservative: the
        stop's own bricks are counted as built when the vehicle arrives)."""
        return loc.admissible(cands.poses[sel], wall_occluders(plan, layout, present))

    adm = admissible if loc is not None else None
    lower_stretch = lower
    t0 = time.perf_counter()

    lay = layout  # the layout the stations keep the order of: lift by lift, or (fallback) without lifts

    def accessible(rows, rt):  # the bound counts only stops the vehicle can get to (kbts.station_bounds)
        # in the world as built before each brick under the order the stops keep (``lay``): in
        # the fallback without lifts, a lift-2 brick may come before lift-1 walls elsewhere
        return access_restricted(lay, rt, rows, cands.poses, ref, world_at, adm)

    lower, bound_how = lift_cover_bound(layout, reach, opts.bound_seconds, restrict=accessible)
    phase["bound"] = time.perf_counter() - t0
    base_warnings = list(warnings)

    def choose(reach) -> tuple[list[int], list[np.ndarray], dict[int, list[int]], dict]:
        """Stations (greedy, then the search): (candidate per stop, bricks per stop, stop ->
        lintels, the search's figures)."""
        nonlocal lower, bound_how, lay
        t0 = time.perf_counter()
        trace: list = []
        try:
            try:
                greedy = _plan_stations(lay, reach, cands.poses, ref, world_at, admissible=adm, cancel=cancel,
                                        progress=progress, trace=trace)
            except SiteError as exc:
                if exc.code != "unreachable_bricks" or lay is not layout or len(set(item_lifts(layout).tolist())) < 2:
                    raise
                # the vehicle cannot keep the lift order (e.g. rooms it can only enter while their
                # walls are lower than a lift): the supports alone, and the rule named in a warning
                lay = without_lifts(layout)
                trace = []
                greedy = _plan_stations(lay, reach, cands.poses, ref, world_at, admissible=adm, cancel=cancel,
                                        progress=progress, trace=trace)
                base_warnings.append(f"{RULE_LIFT}: the stops cannot lay lift by lift ({exc.message}); they keep "
                                     "the supports and lintels only, and the schedule's lift rule bounds the days")
                lower, bound_how = cover_lower_bound(reach, opts.bound_seconds, restrict=accessible)
        except SiteError as exc:
            if loc is None or exc.code != "unreachable_bricks":
                raise
            hint = ""
            if opts.reflectors == "given":
                more, left = propose_posts(loc, cands.poses, reach, wall_occluders(plan, layout, np.ones(n, bool)),
                                           post_candidates(plan, loc.mount[2]))
                if len(more):
                    hint = (f"; with these {len(more)} reflector posts (x, y, z m) it would"
                            + (f" (but for {left} bricks)" if left else "") + ": "
                            + ", ".join(f"({x:.2f}, {y:.2f}, {z:.2f})" for x, y, z in more)
                            + " (or use the site option reflectors: \"auto\")")
            raise SiteError(exc.message + f" (every stop must see {MIN_REFLECTORS} reflectors with a GDOP under "
                            f"{loc.limit:.2f}, the error budget's limit){hint}", code="stations_cannot_localise",
                            path="site.reflectors") from None
        phase["stations"] = time.perf_counter() - t0
        t0 = time.perf_counter()
        report(progress, "site: stations (optimising)", 2, 5)
        info: dict = {"time_capped": False, "eliminated": 0, "elimination_tries": 0}
        if opts.optimise_seconds > 0 and len(greedy[0]) > lower:
            best, tried = optimise_stations(lay, reach, cands.poses, ref, world_at, adm, (*greedy, trace),
                                            opts.optimise_seconds, lower, cancel, max_repairs=opts.optimise_repairs,
                                            info=info)
        else:
            best, tried = greedy, 0
        phase["optimise"] = time.perf_counter() - t0
        if info.get("order_bound", 0) > lower:  # the build-order MILP of a small site (kbts.station_order)
            lower, bound_how = info["order_bound"], info["order_bound_by"]
        if info["time_capped"]:
            base_warnings.append(f"the station search stopped at its time cap (options.site.optimise_seconds = "
                                 f"{opts.optimise_seconds:g} s) before its work budget ({opts.optimise_repairs} "
                                 "repairs): these stations depend on this machine's speed")
        search = {"greedy_stations": len(greedy[0]), "stations": len(best[0]), "repairs_tried": tried,
                  "eliminated": info["eliminated"], "elimination_tries": info["elimination_tries"],
                  "time_capped": info["time_capped"], "rollouts": info.get("rollouts", 0),
                  "lower_bound": lower, "lower_bound_by": bound_how, "wall_over_stretch": lower_stretch}
        log.info("stations: greedy %d, after the search %d (%d repairs), lower bound %d (%s)",
                 len(greedy[0]), len(best[0]), tried, lower, bound_how)
        return best[0], best[1], best[2], search

    def build(seq_stations, lay_sets, lintel_at, search) -> SitePlan:
        """Pallets, picks, routes and checks for these stops (see the module docstring)."""
        warnings = list(base_warnings)
        search = dict(search, stations=len(seq_stations))
        t_build = time.perf_counter()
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
        reuse: list[ReuseDecision] = []  # part-used pallets kept for the next stop, or not (and why)
        reuse_seen: dict[tuple[int, str], ReuseDecision] = {}
        picks: list[Pick] = []
        stations: list[Station] = []
        first_visit: dict[int, str] = {}
        stops = ([start] if start is not None else []) + list(st_poses)
        off = 1 if start is not None else 0  # stop k is stops[k + off]
        stop_of = np.full(n, len(lay_sets), np.int64)  # the stop that lays each brick
        for k, got in enumerate(lay_sets):
            stop_of[got] = k

        def laid_before(k: int) -> np.ndarray:
            """(n,) bool: laid before stop k (one (n,) array at a time, not one per stop)."""
            return stop_of < k

        walls_before: dict[int, list] = {}  # stop k -> the walls as built before it (built_walls)

        def world_before(k: int, extra: Sequence[SiteObject]) -> SiteMap:
            """``world_at(laid_before(k), extra)``, the stop's built walls worked out once."""
            if k not in walls_before:
                walls_before[k] = built_walls(plan, layout, laid_before(k))
            return SiteMap(fixed + walls_before[k] + list(extra), footprint, boundary=boundary, bounds=open_map.bounds)
        acc = np.ones(n, bool)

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
            world = world_before(k_to, objs(present.values()))
            return drivable(world, a, c, ref)

        def continue_leftover(p: PlacedPallet, k: int) -> None:
            """The crew brings what is left on a pallet taken away earlier rather than a full one."""
            for q in pallets:
                if (q is not p and q.brick == p.brick and q not in given_pallets and life[q.id][1] < k
                        and q.type.id == p.type.id and 0 < stock.remaining(q.id) < q.capacity):
                    stock.transfer(q.id, p.id)
                    moved_from[p.id] = q.id
                    return

        def work_of(k: int, t: str) -> np.ndarray:
            """(N, 4) site-frame poses of the bricks of type t stop k lays."""
            return poses[[i for i in lay_sets[k] if str(b.brick[i]) == t]]

        arm_seen: dict[tuple[int, str], tuple] = {}  # (stop, brick type) -> the arm placing them

        def arm_at(k: int, t: str) -> tuple:
            """Where the arm is placing stop k's bricks of type t (kbts.pallet_place.arm_points),
            worked out once for every pallet weighed there."""
            if (k, t) not in arm_seen:
                arm_seen[(k, t)] = arm_points(arm, platform, st_poses[k], work_of(k, t))
            return arm_seen[(k, t)]

        def keep_for(p: PlacedPallet, k: int) -> bool:
            """Rule RULE_PALLET_KEPT (kbts.pallet_reuse): pallet p, set for stop k - 1, stays for
            stop k only when it passes there the checks of a new pallet; decided once per stop.
            Its slots: the next one in reach (each pick is checked so, a new pallet follows when
            a slot further down is not)."""
            key = (k, p.id)
            if key not in reuse_seen:
                why = reuse_failure(p, st_poses[k], footprint, alive(k, True), arm, platform, work_of(k, p.brick),
                                    brick_h[p.brick], lambda: bool(reachable_slots(k, p)[stock.peek(p.id)]),
                                    lambda: k + 1 >= len(st_poses) or drive_ok(k, k + 1, [p]),
                                    lambda: arm_at(k, p.brick))
                reuse_seen[key] = ReuseDecision(p.id, f"S{k + 1}", why is None, why, p.brick)
                reuse.append(reuse_seen[key])
            return reuse_seen[key].kept

        def pallet_for(k: int, t: str) -> PlacedPallet:
            """The pallet stop k picks its next brick of type t from."""
            for p in pallets:
                if p.brick != t or stock.remaining(p.id) <= 0:
                    continue
                if life[p.id][1] >= k:
                    if reachable_slots(k, p)[stock.peek(p.id)]:
                        return p
                    continue
                if life[p.id][1] == k - 1 and p not in given_pallets and p.id not in at_stop \
                        and keep_for(p, k):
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
                    q = PlacedPallet(f"P{len(pallets) + 1}", p.type, t, p.x, p.y, p.yaw, p.rule, p.note)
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

            work = work_of(k, t)  # weighs the spots (issue 18), over the mounts clear of the masonry
            clear = mount_clearance(layout, plan, robot, st_poses[k], catalog.brick(t).length, brick_h[t])
            p, stays = _place_pallet(k, t, catalog, st_poses, st_side, footprint, base_map, alive(k, True), arm,
                                     platform, brick_h[t], len(pallets) + 1, drivable, work=work, robot=robot,
                                     mount_clear=clear)
            pallets.append(p)
            life[p.id] = [k, k]
            if not stays:
                at_stop.add(p.id)
            stock.pallets[p.id] = p
            pallet_bricks[p.id] = []
            continue_leftover(p, k)
            return p

        lintel_station: dict[str, str] = {}
        slot_table: dict[str, np.ndarray] = {}  # pallet id -> (capacity, 4) its slots' pick poses
        for k, (cidx, got) in enumerate(zip(seq_stations, lay_sets)):
            check_cancel(cancel, "site planning")
            report(progress, "site: pallets", k, len(st_poses))
            sid = f"S{k + 1}"
            used: list[str] = []
            for i in got:  # in build order
                t = str(b.brick[i])
                p = pallet_for(k, t)
                for j, d in enumerate(reuse):  # a pallet not kept: what the stop picks from instead
                    if d.station == sid and not d.kept and d.brick == t and d.instead is None:
                        reuse[j] = replace(d, instead=p.id)
                slot = stock.take(p.id)
                if p.id not in slot_table:  # every slot's pose of the pallet, once
                    slot_table[p.id] = slot_poses(p, brick_h[t], np.arange(p.capacity))
                pose = slot_table[p.id][slot]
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
            world = world_before(k, objs(present.values()))
            try:
                routes.append(plan_route(world, a, pose, from_id="start" if k == 0 else stations[k - 1].id,
                                         to_id=st_.id, time_limit=route_time_limit, via_yaws=(float(ref[2]),)))
            except RouteError as exc:
                raise SiteError(exc.message, code=exc.code, path="site") from None
        world = world_at(acc, objs(alive(len(stations) - 1)))
        report(progress, "site: done", 5, 5)
        localisation: list[dict] = []
        if loc is not None:
            for k, st_ in enumerate(stations):
                nv, g = loc.quality(np.array([[st_.x, st_.y, st_.yaw]]), wall_occluders(plan, layout, laid_before(k)))
                ok = bool(nv[0] >= MIN_REFLECTORS and g[0] <= loc.limit)
                localisation.append({"visible": int(nv[0]), "gdop": float(g[0]) if np.isfinite(g[0]) else None,
                                     "ok": ok})
        out = SitePlan(pallets, pallet_bricks, stations, picks, routes,
                        None if start is None else tuple(map(float, start)), lower, stretch, world,
                        lintel_station, warnings, {pid: (stations[a].id, stations[b_].id) for pid, (a, b_) in life.items()},
                        replaces, sorted(at_stop), moved_from,
                        reflectors=None if loc is None else loc.reflectors, reflector_posts=posts,
                        localisation=localisation, gdop_limit=None if loc is None else loc.limit, options=opts,
                        search=search)
        out.station_candidates = [int(c) for c in seq_stations]
        out.pallet_reuse = list(reuse)
        # each stop's mount and laying order, once: the schedule, the collision check and the
        # program run the stop's bricks so (kbts.station_work)
        out.station_work = plan_station_work(robot, out, layout, ParameterSets(catalog, plan, layout),
                                             the_prober() if opts.collisions != "off" else None)
        out.schedule = plan_schedule(plan, layout, out, robot, opts, catalog)
        phase["pallets_routes"] = phase.get("pallets_routes", 0.0) + time.perf_counter() - t_build
        if opts.collisions != "off":
            t0 = time.perf_counter()
            check_cancel(cancel, "arm collision check")
            report(progress, "site: arm collision check", 5, 5)
            out.collisions, out.collision_checks = check_place_moves(plan, layout, out, robot, catalog, prober=the_prober())
            phase["collisions"] = phase.get("collisions", 0.0) + time.perf_counter() - t0
        return out

    probers: list = []  # one _Prober for every check: it keeps the place moves it has solved

    def the_prober():
        from kbts.arm_collision import _Prober
        if not probers:
            probers.append(_Prober(plan, layout, robot))
        return probers[0]

    seq, sets, lintel_at, search = choose(reach)
    out = build(seq, sets, lintel_at, search)
    # a brick whose place move collides is moved (with what must move along) to another stop it
    # is clear from (kbts.site_repair), and the plan is rebuilt: up to COLLISION_REPAIRS rounds
    index = {str(bid): i for i, bid in enumerate(b.id)}
    bad_pairs: set[tuple[int, int]] = set()
    rounds, moved = 0, 0
    prober = None
    while out.collisions and rounds < COLLISION_REPAIRS:
        t0 = time.perf_counter()
        rounds += 1
        k_of = {st.id: k for k, st in enumerate(out.stations)}
        colliding = sorted(((k_of[c.station], index[c.brick]) for c in out.collisions), key=lambda t: t[1])
        bad_pairs |= {(out.station_candidates[k], i) for k, i in colliding}
        coo = reach.tocoo()
        bad_keys = np.array([r * n + c for r, c in bad_pairs], np.int64)
        drop = np.isin(coo.row.astype(np.int64) * n + coo.col, bad_keys)
        reach_ok = csr_matrix((coo.data[~drop], (coo.row[~drop], coo.col[~drop])), shape=reach.shape)
        order_ids = {st.id: k for k, st in enumerate(out.stations)}
        from kbts.arm_collision import _local_world, _Prober, probe_brick

        prober = prober or the_prober()

        def probe(pose, i, built, lset, j, _out=out):
            local = _local_world(prober, _out, catalog, order_ids, j, pose)
            return probe_brick(plan, layout, robot, pose, i, built, lset, local, prober)

        def stop_ok(c, laid):
            pose = cands.poses[c]
            world = world_at(laid)
            if world.collides(*pose) or not connected_to(world, ref, pose[None])[0]:
                return False
            return adm is None or bool(adm(world, laid, np.array([c]))[0])

        blockers = {index[c.brick]: index.get(c.with_.split(" touches brick ", 1)[1])
                    for c in out.collisions if " touches brick " in c.with_}
        seq, sets, lintel_at, stuck = repair_collisions(lay, reach_ok, cands.poses, list(seq), sets, lintel_at,
                                                        colliding, probe, stop_ok, blockers)
        phase["collision_repair"] = phase.get("collision_repair", 0.0) + time.perf_counter() - t0
        moved += len(colliding) - len(stuck)
        log.info("arm collisions at %d bricks: %d moved to another stop, %d not", len(colliding),
                 len(colliding) - len(stuck), len(stuck))
        if len(stuck) == len(colliding):
            break  # nothing could move: report them
        out = build(seq, sets, lintel_at, search)
    warnings = out.warnings
    if out.collisions:
        # every brick named, with the stop, what the arm touches and why it stays (the repair
        # could not move it: no stop of the plan lays it clear, the brick it touches cannot be
        # laid after it, and no new stop after its own reaches it clear)
        why = (f"not repaired in {rounds} round(s) of kbts.site_repair (no other or new stop lays it clear, and the "
               "brick it touches cannot be laid after it)")
        names = "; ".join(f"brick {c.brick} at station {c.station}: {c.with_}" for c in out.collisions)
        if opts.collisions == "error":
            raise SiteError(f"{len(out.collisions)} brick(s) cannot be placed without the arm touching what "
                            f"is built, a pallet or the vehicle ({why}): {names}", code="arm_collision")
        warnings.append(f"{len(out.collisions)} brick(s) placed with the arm touching what is built, a pallet "
                        f"or the vehicle ({why}): {names}")
    out.search["collision_repairs"] = rounds
    out.search["bricks_moved"] = moved
    out.search["phase_time_s"] = {k: round(v, 2) for k, v in phase.items()}
    return out


__all__ = ["Pick", "SiteError", "SiteOptions", "SitePlan", "Station", "plan_site_work", "reach_matrix", "reach_pairs",
           "reach_sets", "static_objects", "validate_pallets", "wall_footprint", "arm_base_pose", "box_corners",
           "built_walls", "connected_to"]

