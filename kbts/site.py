"""Site planning: pallets, vehicle stations, laying order per station, routes (issue 4 §2-4,
issue 17, issue 19 §2).

Input: a validated plan, its layout (bricks in build order with their supports), the catalogue
and the robot. Output: a :class:`SitePlan`. :func:`plan_site_work` runs the phases, each in
its own module: the world, candidates, reach and localiser (:mod:`kbts.site_context`, §1-3), the
bound and the stops (:mod:`kbts.site_stops`, §4), the pallets and picks
(:mod:`kbts.site_pallets`, §5), the routes, localisation, station work and schedule that make
the plan (:mod:`kbts.site_build`, §6-7), then the arm check and its repair rounds
(:mod:`kbts.site_arm_repair`, §8).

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
   machine) with ``options.optimise_seconds`` only a safety cap, warned about when hit. Of the
   stop sets with the search's count, each stop at the nearby candidate (its wall's) with the
   shortest estimated transfers for its bricks (rule ``station-shortest-cycles``,
   :mod:`kbts.station_cycles`; ``station_search.station_cycles`` in the output); should those
   stations need a collision-repair stop the search's own do not, the search's are kept. With
   ``options.stops: "fastest"`` (the default) a stop is then split in two wherever the schedule's
   robot time falls (rule ``stations-shortest-robot-time``, :mod:`kbts.station_time`;
   ``station_search.station_time`` in the output).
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
   an error naming the bricks. ``station_search.phase_time_s``: wall time per phase, ``phase_cpu_s``: CPU time
   per phase (``pallets_routes.*`` its parts).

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
less one per boundary between lifts (:func:`kbts.station_bounds.lift_cover_bound`); where the
vehicle cannot keep the lifts site-wide, wall by wall or, last, on each brick's support cone
(:func:`kbts.station_lifts.plan_by_lifts`, the schedule keeping the day rule), with the whole
site's cover as the bound. ``station_search`` in the summary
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

import numpy as np

from kbts.arm_collision import check_place_moves
from kbts.transfer_clearance import check_transfers, report_transfer_collisions
from kbts.pallet_place import validate_pallets
from kbts.pallet_reuse import RULE_PALLET_KEPT, ReuseDecision, reuse_failure  # noqa: F401
from kbts.reach import (arm_base_pose, estimate_peak_memory, reach_margins, reach_matrix,  # noqa: F401
                        reach_pair_count, reach_pairs, reach_sets)
from kbts.site_arm_repair import repair_round, report_collisions
from kbts.site_build import build_site_plan, scheduled
from kbts.site_context import SiteContext, site_context, site_world
from kbts.site_crew import collided, crew_can_take, for_the_crew
from kbts.site_pallet_posts import posts_for_pallets
from kbts.site_floor import plan_on_floor, resolve_floor
from kbts.site_options import SiteOptions
from kbts.site_plan import SitePlan  # noqa: F401 (re-exported: kbts.site.SitePlan)
from kbts.site_stops import choose_stops, stop_bound
from kbts.station_time import fastest_stops
from kbts.site_types import Pick, SiteError, Station
from kbts.site_world import (WALL_MARGIN, built_walls, connected_to, drivable, static_objects,  # noqa: F401
                             wall_footprint, wall_occluders)
from motion.progress import check_cancel, report
from motion.route import RouteError
from motion.site_map import Footprint, SiteMap, SiteObject, box_corners, pallet_object  # noqa: F401

ACROSS_FALLBACK_CODES = ("no_pallet_spot", "route_infeasible", "pose_in_collision")  # plans rebuilt without pallet-across-wall's refusals
COLLISION_REPAIRS = 3  # rounds of moving bricks whose place move collides to another stop


def _check(ctx: SiteContext, out: SitePlan, prober) -> SitePlan:
    """§8: every place move of ``out`` checked with FCL (unless ``collisions: "off"``)."""
    if ctx.opts.collisions != "off":
        t0 = ctx.clock()
        check_cancel(ctx.cancel, "arm collision check")
        report(ctx.progress, "site: arm collision check", 5, 5)
        out.collisions, out.collision_checks = check_place_moves(ctx.plan, ctx.layout, out, ctx.robot, ctx.catalog,
                                                                 prober=prober())
        ctx.lap("collisions", t0)
    return out


def plan_site_work(plan, layout, catalog, robot, progress=None, cancel=None,
                   route_time_limit: float = 0.25, options: SiteOptions | dict | None = None) -> SitePlan:
    """Pallets, stations, laying order and routes for a laid-out plan (module docstring);
    ``options``: :class:`kbts.site_options.SiteOptions` (or its dict)."""
    opts = SiteOptions.from_dict(options).for_plan(plan)
    # the floor the vehicle stands on (kbts.site_floor): an upper storey's slab raises its wheels,
    # arm base, laser and pallets, and its outline bounds where it drives
    floor = resolve_floor(plan)
    plan = plan_on_floor(plan, floor)
    robot = robot.on_floor(floor.z) if floor.z else robot

    def plan_once(lay):
        return _plan_site_work(plan, lay, catalog, robot, progress, cancel, route_time_limit, opts)

    first = None
    try:
        out = first = plan_once(layout)
        exc = collided(out, layout) if opts.unreachable == "crew" else None
    except SiteError as exc_:
        if opts.unreachable != "crew" or not crew_can_take(exc_):
            raise
        exc = exc_
    if exc is not None:  # unreachable=crew (kbts.site_crew): what the robot cannot lay, to the crew
        out = for_the_crew(layout, plan_once, exc, first)
    out.floor = floor
    return out


def _plan_site_work(plan, layout, catalog, robot, progress, cancel, route_time_limit: float,
                    opts: SiteOptions) -> SitePlan:
    ctx = site_world(plan, layout, catalog, robot, opts, progress, cancel)  # §1
    if ctx.n == 0:
        return SitePlan([], {}, [], [], [], None, 0, 0.0, ctx.base_map, {}, ["no bricks to lay"])
    site_context(ctx)  # §2-3: candidates, reach, localiser
    moved_for_spots: list[str] = []
    for round_ in range(SPOT_ROUNDS + 1):
        try:
            out = _plan_stops(ctx, plan, layout, catalog, robot, route_time_limit, opts)
            break
        except SiteError as exc:
            # a stop with no free spot for a pallet: its bricks of that type are laid from other
            # stops (the stop and the candidates about it no longer serve them), the stops chosen
            # again; what no other stop reaches is refused naming those bricks (unreachable=crew)
            if exc.code != "no_pallet_spot" or getattr(exc, "candidate", None) is None or round_ == SPOT_ROUNDS:
                raise
            moved_for_spots.append(forbid_spotless(ctx, exc))
            ctx.memo.pop("across_strict", None)
            ctx.memo.pop("across_fallback", None)
            ctx.memo.pop("place_pallet", None)
    posts_for_pallets(ctx, out)  # a stop whose pallets hide its reflectors: one post more
    if moved_for_spots:
        out.warnings.append(f"{len(moved_for_spots)} time(s) a stop had no free spot for a pallet: its bricks laid "
                            "from other stops (" + "; ".join(moved_for_spots) + ")")
        out.search["stops_without_spot"] = len(moved_for_spots)
    return out


SPOT_ROUNDS = 2  # stop choices tried again without the stops that had no free pallet spot
SPOT_RADIUS = 0.5  # [m] candidates this near a stop with no free spot no longer serve its bricks


def forbid_spotless(ctx: SiteContext, exc: SiteError) -> str:
    """Take out of ``ctx.reach`` the pairs of ``exc.bricks`` (of one type, no free spot for
    their pallet at the stop of candidate ``exc.candidate``) with that candidate and every one
    within :data:`SPOT_RADIUS` of it; a brick no other candidate reaches then is refused, naming
    it (code ``no_pallet_spot``, ``bricks``: site option unreachable=crew leaves it to the crew).
    Returns what was done, for the warning."""
    from scipy.sparse import csr_matrix

    poses = ctx.cands.poses
    near = np.flatnonzero(np.hypot(*(poses[:, :2] - poses[exc.candidate, :2]).T) <= SPOT_RADIUS)
    bricks = np.asarray(exc.bricks, np.int64)
    coo = ctx.reach.tocoo()
    drop = np.isin(coo.row, near) & np.isin(coo.col, bricks)
    reach = csr_matrix((coo.data[~drop], (coo.row[~drop], coo.col[~drop])), shape=ctx.reach.shape)
    left = bricks[reach[:, bricks].getnnz(axis=0) == 0]
    if len(left):
        err = SiteError(exc.message + f"; {len(left)} of those bricks no other stop reaches", code="no_pallet_spot",
                        path=exc.path)
        err.bricks = left
        raise err
    ctx.reach = reach
    x, y = poses[exc.candidate, :2]
    return f"{len(bricks)} brick(s) from the stop at ({x:.2f}, {y:.2f}) m"


def _plan_stops(ctx: SiteContext, plan, layout, catalog, robot, route_time_limit: float,
                opts: SiteOptions) -> SitePlan:
    """§4-8 on ``ctx`` (its candidates and reach): the bound, the stops, the plan built, checked
    and repaired."""
    sb = stop_bound(ctx)  # the lower bound
    choice = choose_stops(ctx, sb)  # §4: greedy stops, then the search
    probers: list = []  # one _Prober for every check: it keeps the place moves it has solved

    def prober():
        from kbts.arm_collision import _Prober
        if not probers:
            probers.append(_Prober(plan, layout, robot))
        return probers[0]

    ctx.prober = prober if opts.collisions != "off" else None

    def build(seq, sets, lintel_at) -> SitePlan:  # §5-8
        try:
            return _check(ctx, build_site_plan(ctx, sb, seq, sets, lintel_at, choice.search, route_time_limit), prober)
        except (SiteError, RouteError) as exc:
            # rule pallet-across-wall's refusals add pallets beside the vehicle; where they leave no
            # spot or block a drive, the plan is built as before the rule: the pallets across serve
            # every brick, and the exact check (kbts.transfer_clearance) names the transfers that touch
            if not ctx.memo.get("across_strict", True) or (isinstance(exc, SiteError) and exc.code not in ACROSS_FALLBACK_CODES):
                raise
            ctx.memo["across_strict"] = False
            ctx.memo.pop("place_pallet", None)
            ctx.memo["across_fallback"] = str(exc)
            return build(seq, sets, lintel_at)

    stops_of: dict[int, tuple] = {}  # id of a built plan -> the stops it was built from (after its repair)

    def build_repaired(seq, sets, lintel_at):
        out = build(seq, sets, lintel_at)
        # a brick whose place move collides is moved (with what must move along) to another stop it
        # is clear from (kbts.site_repair), and the plan is rebuilt: up to COLLISION_REPAIRS rounds
        bad_pairs: set[tuple[int, int]] = set()
        rounds, moved = 0, 0
        best = (out, (seq, sets, lintel_at), 0, 0)  # the plan with the fewest collisions, then stops
        while out.collisions and rounds < COLLISION_REPAIRS:
            t0 = ctx.clock()
            rounds += 1
            seq, sets, lintel_at, colliding, stuck = repair_round(ctx, sb, out, seq, sets, lintel_at, bad_pairs,
                                                                  prober())
            ctx.lap("collision_repair", t0)
            moved += colliding - stuck
            if stuck == colliding:
                break  # nothing could move: report them
            out = build(seq, sets, lintel_at)
            if (len(out.collisions), len(out.stations)) < (len(best[0].collisions), len(best[0].stations)):
                best = (out, (seq, sets, lintel_at), rounds, moved)
        if (len(best[0].collisions), len(best[0].stations)) < (len(out.collisions), len(out.stations)):
            out, (seq, sets, lintel_at), rounds, moved = best  # a later round made it worse (a stop moved whole, say)
        stops_of[id(out)] = (seq, sets, lintel_at)
        return out, rounds, moved

    out, rounds, moved = build_repaired(choice.seq, choice.sets, choice.lintel_at)
    if len(out.stations) > len(choice.seq) and choice.searched != choice.seq:
        # never a stop for time: the stations rule station-shortest-cycles chose needed a repair
        # stop; the search's own stations, when their repair needs fewer, are kept instead
        alt = build_repaired(choice.searched, choice.sets, choice.lintel_at)
        if len(alt[0].stations) < len(out.stations):
            out, rounds, moved = alt
            out.search.setdefault("station_cycles", {})["kept_search_stations"] = True
    if opts.stops == "fastest":  # more stops where they save robot time (kbts.station_time)
        repaired: dict[int, tuple[int, int]] = {}

        def build_timed(seq, sets, lintel_at):
            plan_, r_, m_ = build_repaired(seq, sets, lintel_at)
            repaired[id(plan_)] = (r_, m_)
            return scheduled(ctx, plan_)

        fewest = scheduled(ctx, out)
        out, record = fastest_stops(ctx, *stops_of[id(out)], out, build_timed)
        if out is not fewest:
            rounds, moved = repaired[id(out)]
        out.search["station_time"] = record
    scheduled(ctx, out)
    report_collisions(out, rounds, opts.collisions)
    if "across_fallback" in ctx.memo:
        out.warnings.append(f"rule pallet-across-wall: with its refusals no plan ({ctx.memo['across_fallback']}); "
                            "bricks are picked from pallets across the wall without the planner's check (the exact "
                            "check samples them: arm_collision.transfers_colliding)")
    if opts.collisions != "off":  # the free motions over the wall to pallets across it (rule pallet-across-wall)
        t0 = ctx.clock()
        out.transfer_collisions, out.transfer_checks, out.transfer_bricks = check_transfers(plan, layout, out, robot,
                                                                                            catalog)
        ctx.lap("transfer_check", t0)
        report_transfer_collisions(out, opts.collisions)
    out.search["collision_repairs"] = rounds
    out.search["bricks_moved"] = moved
    out.search["phase_time_s"] = {k: round(v, 2) for k, v in ctx.phase.items()}
    out.search["phase_cpu_s"] = {k: round(v, 2) for k, v in ctx.phase_cpu.items()}
    return out


__all__ = ["Pick", "SiteError", "SiteOptions", "SitePlan", "Station", "plan_site_work", "reach_matrix", "reach_pairs",
           "reach_sets", "static_objects", "validate_pallets", "wall_footprint", "arm_base_pose", "box_corners",
           "built_walls", "connected_to"]
