"""The station phase of site planning (:mod:`kbts.site` §4 and the lower bound): the bound on
the stop count with access counted (:func:`kbts.station_bounds.lift_cover_bound`), the greedy
stops lift by lift (site-wide, else wall by wall, else on each brick's support cone:
:func:`kbts.station_lifts.plan_by_lifts`),
then the search over them (:func:`kbts.station_search.optimise_stations`). Reads a
:class:`kbts.site_context.SiteContext`; gives the stops as :class:`StopChoice`."""
from __future__ import annotations

import logging
from dataclasses import dataclass, field

import numpy as np

from kbts.site_context import SiteContext
from kbts.site_localization import MIN_REFLECTORS, POSTS_WARNING, post_candidates, propose_posts
from kbts.site_types import SiteError
from kbts.site_world import wall_occluders
from kbts.station_bounds import access_restricted, lift_cover_bound
from kbts.station_cycles import reseat_stops
from kbts.station_search import optimise_stations
from kbts.station_lifts import lift_scope, plan_by_lifts
from kbts.station_cover import BOUND_NODES, BOUND_TIME_CAP
from kbts.stations import _plan_stations, cover_lower_bound
from motion.progress import report

log = logging.getLogger(__name__)


@dataclass
class StopBound:
    """The lower bound on the stop count and the build order the stops keep: ``lay`` is the
    layout lift by lift, or (the fallback) without lifts; ``base_warnings`` every plan built
    from these stops carries."""

    ctx: SiteContext
    lay: object
    lower: int = 0
    bound_how: str = ""
    lower_stretch: int = 0  # the wall-over-stretch estimate
    lift_covers: list[int] = field(default_factory=list)  # each lift's set cover (site-wide lifts)
    base_warnings: list[str] = field(default_factory=list)

    def accessible(self, rows, rt):
        """The bound counts only stops the vehicle can get to (kbts.station_bounds), in the
        world as built before each brick under the order the stops keep (``lay``): in the
        fallback without lifts, a lift-2 brick may come before lift-1 walls elsewhere."""
        c = self.ctx
        return access_restricted(self.lay, rt, rows, c.cands.poses, c.ref, c.world_at, c.adm)


@dataclass
class StopChoice:
    """The chosen stops: candidate index per stop (``seq``), the bricks each lays (``sets``,
    build order), stop -> the lintels it sets (``lintel_at``) and the search's figures."""

    seq: list[int]
    sets: list[np.ndarray]
    lintel_at: dict[int, list[int]]
    search: dict
    searched: list[int] | None = None  # the search's stops before rule station-shortest-cycles moved them


def stop_bound(ctx: SiteContext) -> StopBound:
    """The bound's record; :func:`choose_stops` sets the bound (:func:`_set_bound`) once the
    greedy has found the scope the stops keep the lifts in."""
    sb = StopBound(ctx, ctx.layout, lower=ctx.lower, lower_stretch=ctx.lower)
    sb.base_warnings = list(ctx.warnings)
    return sb


def _set_bound(ctx: SiteContext, sb: StopBound) -> None:
    """The lower bound with access counted: lift by lift (:func:`lift_cover_bound`) where the
    stops keep the lifts site-wide, else the whole site's cover (the lift bound holds for the
    site-wide lifts only; computed after the greedy, so that a site planned on the support cone,
    the house, does not pay for the lift bound it cannot use: ~4 s CPU)."""
    t0 = ctx.clock()
    if sb.lay is ctx.layout:
        sb.lift_covers.clear()
        sb.lower, sb.bound_how = lift_cover_bound(ctx.layout, ctx.reach, ctx.opts.bound_seconds,
                                                  restrict=sb.accessible, covers=sb.lift_covers)
    else:
        sb.lower, sb.bound_how = cover_lower_bound(ctx.reach, ctx.opts.bound_seconds, restrict=sb.accessible)
    ctx.lap("bound", t0)


def _unlocalisable(ctx: SiteContext, exc: SiteError) -> SiteError:
    """The error for stops that cannot localise, with the reflector posts that would help."""
    loc, opts = ctx.loc, ctx.opts
    hint = ""
    if opts.reflector_mode == "given":
        more, left = propose_posts(loc, ctx.cands.poses, ctx.reach,
                                   wall_occluders(ctx.plan, ctx.layout, np.ones(ctx.n, bool)),
                                   post_candidates(ctx.plan, loc.mount[2]))
        if len(more):
            hint = (f"; with these {len(more)} reflector posts (x, y, z m) it would"
                    + (f" (but for {left} bricks)" if left else "") + ": "
                    + ", ".join(f"({x:.2f}, {y:.2f}, {z:.2f})" for x, y, z in more)
                    + " (or use the site option reflectors: \"auto\")")
    return SiteError(exc.message + f" (every stop must see {MIN_REFLECTORS} reflectors with a GDOP under "
                     f"{loc.limit:.2f}, the error budget's limit){hint}", code="stations_cannot_localise",
                     path="site.reflectors")


def choose_stops(ctx: SiteContext, sb: StopBound) -> StopChoice:
    """Stations (greedy, then the search, then each stop at the candidate nearby with the
    shortest cycles: :func:`kbts.station_cycles.reseat_stops`, rule ``station-shortest-cycles``);
    ``sb`` updated where the lift order falls back or the build-order MILP raises the bound."""
    layout, opts, reach, cands = ctx.layout, ctx.opts, ctx.reach, ctx.cands
    t0 = ctx.clock()
    trace: list = []
    checks: dict = {}  # the candidates' checks per world, shared by every unbuilding (kbts.stations._plan_stations)
    def greedy_for(lay_):  # site-wide lifts, else wall by wall, else on the cone (kbts.station_lifts)
        trace.clear()
        return _plan_stations(lay_, reach, cands.poses, ctx.ref, ctx.world_at, admissible=ctx.adm,
                              cancel=ctx.cancel, progress=ctx.progress, trace=trace, checks=checks)
    while True:
        checks.clear()  # (new reflector posts: other answers)
        try:
            sb.lay, greedy, note = plan_by_lifts(layout, greedy_for)
            break
        except SiteError as exc:
            if ctx.loc is None or exc.code != "unreachable_bricks":
                raise
            if not ctx.repropose_posts():  # posts for the stops usable once the walls stand
                raise _unlocalisable(ctx, exc) from None
            sb.base_warnings[:] = [w for w in sb.base_warnings if POSTS_WARNING not in w] + \
                [w for w in ctx.warnings if POSTS_WARNING in w]
    if note:
        sb.base_warnings.append(note)
    ctx.lap("stations", t0)
    _set_bound(ctx, sb)
    t0 = ctx.clock()
    report(ctx.progress, "site: stations (optimising)", 2, 5)
    info: dict = {"time_capped": False, "eliminated": 0, "elimination_tries": 0,
                  "lift_covers": sb.lift_covers if sb.lay is layout else None,
                  "bound_time_capped": "time cap" in sb.bound_how}  # (the cover MILPs' clock cap, kbts.station_cover)
    if opts.optimise_seconds > 0 and len(greedy[0]) > sb.lower:
        best, tried = optimise_stations(sb.lay, reach, cands.poses, ctx.ref, ctx.world_at, ctx.adm, (*greedy, trace),
                                        opts.optimise_seconds, sb.lower, ctx.cancel, max_repairs=opts.optimise_repairs,
                                        info=info, checks=checks)
    else:
        best, tried = greedy, 0
    ctx.lap("optimise", t0)
    t0 = ctx.clock()  # among stop sets of this count, the stations with the shortest cycles (issue 18 §3)
    seq, cycles = reseat_stops(ctx, best[0], best[1])
    ctx.lap("station_cycles", t0)
    if info.get("order_bound", 0) > sb.lower:  # the build-order MILP of a small site (kbts.station_order)
        sb.lower, sb.bound_how = info["order_bound"], info["order_bound_by"]
    if info["bound_time_capped"]:
        sb.base_warnings.append(f"a lower bound's MILP stopped at its clock cap (kbts.station_cover.BOUND_TIME_CAP = "
                                f"{BOUND_TIME_CAP:g} s) before its {BOUND_NODES} nodes: the bound is still valid, but "
                                "weaker, and where the search stops at it these stations depend on this machine's speed")
    if info["time_capped"]:
        sb.base_warnings.append(f"the station search stopped at its time cap (options.site.optimise_seconds = "
                                f"{opts.optimise_seconds:g} s) before its work budget ({opts.optimise_repairs} "
                                "repairs): these stations depend on this machine's speed")
    search = {"greedy_stations": len(greedy[0]), "stations": len(best[0]), "repairs_tried": tried,
              "eliminated": info["eliminated"], "elimination_tries": info["elimination_tries"],
              "time_capped": info["time_capped"], "rollouts": info.get("rollouts", 0),
              "region_repairs": info.get("region_repairs", 0), "lift_scope": lift_scope(sb.lay),
              "lower_bound": sb.lower, "lower_bound_by": sb.bound_how, "wall_over_stretch": sb.lower_stretch,
              "station_cycles": cycles}
    if info.get("build_order_bound"):  # the walls' slices in the build order and the caps, packed (kbts.station_slices)
        search["build_order_bound"] = info["build_order_bound"]
    log.info("stations: greedy %d, after the search %d (%d repairs), lower bound %d (%s)",
             len(greedy[0]), len(best[0]), tried, sb.lower, sb.bound_how)
    return StopChoice(seq, best[1], best[2], search, [int(c) for c in best[0]])
