"""One site plan for chosen stops (:mod:`kbts.site` §5-7): the pallets and picks
(:class:`kbts.site_pallets.SitePallets`), the routes from the start through the stops around
the walls as built and the pallets on site (:func:`motion.route.plan_route`), each stop's
localisation on arrival, its mount and laying order (:mod:`kbts.station_work`) and the
schedule: the :class:`kbts.site_plan.SitePlan`, not yet checked for arm collisions (that and
the repair are :func:`kbts.site.plan_site_work`'s). Site frame, [m], [rad]."""
from __future__ import annotations

import logging
from dataclasses import replace

import numpy as np

from kbts.program import ParameterSets
from kbts.site_context import SiteContext
from kbts.site_localization import MIN_REFLECTORS
from kbts.site_pallets import SitePallets
from kbts.site_plan import SitePlan
from kbts.site_schedule import plan_schedule
from kbts.site_stops import StopBound
from kbts.site_types import SiteError
from kbts.site_world import wall_occluders
from kbts.station_work import brick_index, station_work
from motion.progress import check_cancel, report
from motion.route import Route, RouteError, plan_route

log = logging.getLogger(__name__)


def _routes(ctx: SiteContext, sp: SitePallets, route_time_limit: float) -> list[Route]:
    """The drives from the start (if any) through the stops, each in the world before the stop
    it goes to, with the pallets on site at both ends."""
    routes: list[Route] = []
    stations = sp.stations
    for k, st_ in enumerate(stations):
        check_cancel(ctx.cancel, "route planning")
        report(ctx.progress, "site: routes", k, len(stations))
        if k == 0 and ctx.start is None:
            continue
        a = sp.stops[k - 1 + sp.off]
        pose = np.array([st_.x, st_.y, st_.yaw])
        if np.allclose(a, pose):
            continue
        present = {p.id: p for p in sp.alive(max(k - 1, 0)) + sp.alive(k)}
        from_id = "start" if k == 0 else stations[k - 1].id
        # a route is a function of the world's geometry and its ends (OMPL on an iteration
        # budget, seeded): the plans the collision repair rebuilds drive mostly the same legs
        key = (np.asarray(a, float).tobytes(), pose.tobytes(), sp.world_key(k, list(present.values())),
               route_time_limit, float(ctx.ref[2]))
        memo = ctx.memo.setdefault("route", {})
        if key in memo:
            routes.append(replace(memo[key], from_id=from_id, to_id=st_.id))
            continue
        world = sp.world_before(k, sp.objs(present.values()))
        try:
            memo[key] = plan_route(world, a, pose, from_id=from_id, to_id=st_.id, time_limit=route_time_limit,
                                   via_yaws=(float(ctx.ref[2]),))
        except RouteError as exc:
            raise SiteError(exc.message, code=exc.code, path="site") from None
        routes.append(memo[key])
    return routes


def _localisation(ctx: SiteContext, sp: SitePallets) -> list[dict]:
    """Each stop's localisation on arrival (the walls built before it): reflectors visible,
    GDOP, ok."""
    out: list[dict] = []
    loc = ctx.loc
    if loc is None:
        return out
    for k, st_ in enumerate(sp.stations):
        nv, g = loc.quality(np.array([[st_.x, st_.y, st_.yaw]]), wall_occluders(ctx.plan, ctx.layout, sp.laid_before(k)))
        ok = bool(nv[0] >= MIN_REFLECTORS and g[0] <= loc.limit)
        out.append({"visible": int(nv[0]), "gdop": float(g[0]) if np.isfinite(g[0]) else None, "ok": ok})
    return out


def _station_work(ctx: SiteContext, out: SitePlan) -> dict:
    """:func:`kbts.station_work.plan_station_work` of ``out``, a stop's work worked out once per
    plan_site_work: a :class:`kbts.station_work.StationWork` depends only on the station (its
    id, pose and bricks) and its bricks' picks, which the plans the collision repair rebuilds
    mostly keep."""
    memo = ctx.memo.setdefault("station_work", {})
    if "params" not in ctx.memo:
        ctx.memo["params"] = ParameterSets(ctx.catalog, ctx.plan, ctx.layout)
        ctx.memo["index_of"] = brick_index(ctx.layout)
    picks = {p.brick_index: p for p in out.picks}
    index_of = ctx.memo["index_of"]
    work = {}
    for st in out.stations:
        key = (st.id, st.x, st.y, st.yaw, tuple(st.bricks), tuple(picks[index_of[bid]] for bid in st.bricks))
        if key not in memo:
            memo[key] = station_work(ctx.robot, st, ctx.layout, picks, ctx.memo["params"], index_of,
                                     None if ctx.prober is None else ctx.prober())
        work[st.id] = memo[key]
    return work


def build_site_plan(ctx: SiteContext, sb: StopBound, seq_stations, lay_sets, lintel_at, search: dict,
                    route_time_limit: float = 0.25) -> SitePlan:
    """Pallets, picks, routes, localisation and station work for these stops (see
    :mod:`kbts.site`; the schedule: :func:`scheduled`); ``sb``: the bound and the warnings every
    plan of these stops carries."""
    warnings = list(sb.base_warnings)
    search = dict(search, stations=len(seq_stations))
    t_build = ctx.clock()
    report(ctx.progress, "site: pallets", 3, 5)
    sp = SitePallets(ctx, seq_stations, lay_sets, lintel_at)
    log.debug("stations in order: %s", np.round(sp.st_poses, 2).tolist())
    sp.plan(warnings)
    ctx.lap("pallets_routes.pallets", t_build, wall=False)
    t0 = ctx.clock()

    report(ctx.progress, "site: routes", 4, 5)
    routes = _routes(ctx, sp, route_time_limit)
    ctx.lap("pallets_routes.routes", t0, wall=False)
    t0 = ctx.clock()
    stations = sp.stations
    world = ctx.world_at(np.ones(ctx.n, bool), sp.objs(sp.alive(len(stations) - 1)))
    report(ctx.progress, "site: done", 5, 5)
    localisation = _localisation(ctx, sp)
    loc, start = ctx.loc, ctx.start
    out = SitePlan(sp.pallets, sp.pallet_bricks, stations, sp.picks, routes,
                   None if start is None else tuple(map(float, start)), sb.lower, ctx.stretch, world,
                   sp.lintel_station, warnings,
                   {pid: (stations[a].id, stations[b_].id) for pid, (a, b_) in sp.life.items()},
                   sp.replaces, sorted(sp.at_stop), sp.moved_from,
                   reflectors=None if loc is None else loc.reflectors, reflector_posts=ctx.posts,
                   localisation=localisation, gdop_limit=None if loc is None else loc.limit, options=ctx.opts,
                   search=search)
    out.station_candidates = [int(c) for c in seq_stations]
    out.pallet_reuse = list(sp.reuse)
    out.free_motion_rise = sp.rise_record() if sp.across_saving else {}
    # each stop's mount and laying order, once: the schedule, the collision check and the
    # program run the stop's bricks so (kbts.station_work)
    out.station_work = _station_work(ctx, out)
    ctx.lap("pallets_routes.station_work", t0, wall=False)
    ctx.lap("pallets_routes", t_build)
    return out


def scheduled(ctx: SiteContext, out: SitePlan) -> SitePlan:
    """``out`` with its schedule (:func:`kbts.site_schedule.plan_schedule`), worked out once: the
    site planner schedules the plan it hands on and the plans it compares by robot time
    (``stops: "fastest"``), not every plan it builds (the collision repair rebuilds the house)."""
    if not out.schedule:
        t0 = ctx.clock()
        out.schedule = plan_schedule(ctx.plan, ctx.layout, out, ctx.robot, ctx.opts, ctx.catalog)
        ctx.lap("schedule", t0)
    return out
