"""The search over the greedy's stations (:mod:`kbts.stations`, issue 17 §1): fewer stops by
eliminating stops from the sequence (exact per try), a large-neighbourhood search, rollouts over
the unbuilding, and on small sites the build-order MILP. Frames: site frame [m, rad]; counts, no
units.

**Why not one MILP over the whole problem.** The build order (a brick after the bricks and
lintels it rests on, bonded corners), the vehicle's access (never walled in: the world changes
as the walls rise) and localisation (reflectors hidden as the walls rise) make the exact model
time-indexed (stop k x candidate x brick): a house's 10,900 bricks x 9,000 candidates x 30
stops is far too large for a minute, and even the room's (1,920 bricks) LP relaxation is too
weak to close in minutes. HiGHS gives the honest lower bound instead
(:func:`kbts.stations.cover_lower_bound`), and on sites up to ``ORDER_MAX_BRICKS`` bricks the
time-indexed model over a subset of the bricks (:mod:`kbts.station_order`), whose plan, checked
exactly on every item, replaces the search's when it has fewer stops.

**Stop elimination** (:func:`kbts.station_elimination.eliminate_stops`), what removes stops.
For a *fixed* sequence of stops (candidate per stop) the question "can every item (brick or
lintel) be laid without stop k" is exact and cheap: each item may go to any stop of the sequence whose candidate reaches it
(lintels: any stop), and an item's supports must go to the same or an earlier stop. Those
constraints are monotone, so if any assignment exists, the *latest fit* (items taken from the
top of the dependency order, each to the latest allowed stop not after any of its dependents)
exists too, and it is the pointwise latest of all assignments: at every stop the walls are as low
as any assignment could leave them. So the access and localisation checks of the stops whose
walls grew (free, connected to the open site, :func:`kbts.site_world.connected_to`, and
``admissible``, in the world of the items laid up to and at the stop: the unbuilding's
conservative world) decide the deletion for every assignment at once: if the latest fit fails
them, every assignment does. A stop is dropped when its deletion passes; consecutive stops at
the same candidate become one. Besides single stops, two neighbouring stops replaced by one
candidate (``PAIR_SPAN``, the ``MERGE_CANDIDATES`` reaching most of their bricks), two stops
anywhere replaced by one candidate put just before the first stop that needs their bricks
(:func:`eliminate_stops` ``far_pairs``: from the bricks the latest fit could not place when
each is dropped alone, and the stop each was needed by), and ``WINDOW`` consecutive stops by
two new candidates are tried the same way. Tried fewest bricks first, until no stop can go
(each try is an O(reach pairs of the stops) sweep plus a few access checks: milliseconds to a
second). A stop is checked again when it is new or when some item it now lays was laid after
its old stop (its walls may be higher). Measured: the room 8 -> 7 stops, the greedy trap of the
tests 3 -> 2; on the house the greedy's 32 -> 31 (a far pair; 667 tries, 7 s CPU; single drops:
570 of 572 fail on the build order itself, the bricks being reachable from other stops but only
from stops after those that lay what rests on them).

**Large-neighbourhood search** (:func:`optimise_stations`): destroy = drop one stop of the
incumbent from the pool of stops (fewest bricks first: those are the ones another stop can most
likely absorb), repair = rerun the unbuilding restricted to the pool, falling back to any
candidate only where no pool stop can take bricks away (the unbuilding's trace is replayed up
to where the dropped stop was first chosen). It can change the sequence, which the
elimination cannot; each repair costs about a greedy's tail (about a second on the house).

**Rollouts** (:func:`pilot_stations`, the pilot method): at each of the unbuilding's last
``PILOT_STEPS`` steps (the build's first stops: where the greedy, having taken the big
stretches first, is left with scraps of the low courses) each of ``PILOT_ALTERNATIVES`` other
candidates is taken first and the rest completed greedily; a completion with fewer stops wins.
It changes which stop lays which brick and when, which the elimination cannot. Measured: the
room 7 -> 5 stops (25 rollouts, 7 s CPU); on the house 40 rollouts (112 s CPU) found none,
so it runs on sites up to ``PILOT_MAX_BRICKS`` bricks, and within ``PILOT_WORK`` bricks
re-planned.

**Regions re-planned** (:func:`region_stations`, session 10): the stops grouped by the region
of the finished site they stand in (:func:`stop_regions`: the open site, or a room the finished
walls enclose), and every stop of one region dropped from the pool at once, the unbuilding
planned again on the rest (falling back to any candidate where none of them can take bricks)
and the elimination run on it. It re-plans a room's passes as a whole, the entry gap and
which stops lay its cone with them, which neither a single drop (the pool keeps the room's other
stops, so the repair keeps their passes) nor a merge (the stops around stay) can. Each room
alone, fewest stops first, then the open site, then the open site with each room, most stops
first; a result with fewer stops (or as many and a shorter drive) replaces the incumbent and
the regions are formed again, within ``REGION_REPAIRS`` re-plans. It runs last, where the
search ends above the bounds it knows. Measured on the house: 31 -> 29 stops at the 2nd re-plan
(the smallest room's gives 31 with a shorter drive, the next 29), 28 at the 11th (the open site
with the room of seven stops); from 28, 45 re-plans more (every room, pairs of rooms) give
none fewer; ~1-2 s CPU a re-plan (session 10; ~1 s since session 11, below), mostly the elimination of the
31-47 stops it gives. (The house's 28 stops here and in the sessions below were read where numpy's
default argsort ordered the merge moves' equal reach counts one way; its order of ties depends on
the CPU's instruction set, and the house read 29 on another machine. Since the elimination's sorts
are stable (session 19) the search gives the house 29 stops on every machine, bound 13.) Replaying
the unbuilding up to the region's first stop instead (as the LNS repair does) finds none (31).
Garden, room, crowded yard: at their bounds, not run.
Session 20, *round the groups*: after a gain the re-plans went back to the first group (the
smallest room), which had just been tried on a plan differing in one region; they now go on
with the group after the one that gained (the groups formed again on the new plan) and end
once every group of the incumbent has been tried without a gain. The house 29 -> 27 stops
(31 -> 29 at the 2nd re-plan, 28 at the 11th, 27 at the 13th of ``REGION_REPAIRS`` 16; with a
budget of 48 it ends at 27 after 47 re-plans), drive 228 -> 212 m, every stop localising, no
arm collision, 24 build days (26); the house's plan CPU 57.3 / 63.1 -> 58.9 / 66.7 s (two
interleaved pairs on the 2-core machine loaded ~4x; optimise 19.9 -> 24.6 s, 4 re-plans more,
the phases after it lighter with fewer stops); the other sites are at their bounds and run
none (``benchmarks/bench_site.py --only examples``). Measured with it and
not kept: the restart order with 40 re-plans 28 (the 27th); the re-plans' unbuilding weighted by
rarity (``_plan_stations`` ``weight``, ``(mean reach / its reach) ** a``) 27 in the restart order
(a = 0.25, 0.5, 1 at the 30th-39th re-plan: over the minute) and 27, 28, 28 round the groups
(a = 0.25 at the 16th), weighted and plain alternating 28; pairs of rooms as further groups 27
(70 re-plans). The candidates themselves (session 20, ``kbts.stations`` ``STATION_GAPS``,
``CANDIDATE_HEADINGS``, ``ALONG_STEP``, the search before the round): of the plan's 29 stops,
9 stand at the farthest gap (0.45 m), 17 at the nearest (0.05 m), 24 parallel to the wall (25 candidates, 4 twice);
a gap of 0.65 m more (12,096 candidates) 29 stops, 0.65 and 0.85 m (15,120) 31, headings
+-135 deg more (13,608) 29, half the spacing along (0.125 m, 17,976) 31, each with more reach
CPU (4.8 -> 7-9 s) and a lower set cover (13 -> 11-12): what one stop reaches is not what
keeps the stops (the build order and access are), so the candidates stay.

**Why the house keeps its stops** (measured, sessions 7-9 on its 31-stop plan, before the
region re-plans; ``bench_site.py --regions``). The
vehicle (1.20 m wide) passes no door (1.135 m outside, 0.91 m inside), so each of the six rooms
it must enter is entered through a gap in a wall that is still low, and the gap is laid after
the vehicle has left: in a half-brick bond that is the gap's whole upward support cone (every
brick over it, widening half a brick a course each side: about 1.4 m at the floor and 9 m at
the 36th course, cut by the wall ends and carried over lintels), laid from outside or from a
neighbouring room still open. Inside, one stop does not lay a room's four walls to the top:
the walls run on past the room's corners (the spine and cross walls are shared by two rooms
and bonded at every T-junction), so what a stop can lay between neighbours is a pyramid racked
back from what they lay, and each room takes 2-5 stops in passes (the house's 31 before the
collision repair: 19 in rooms, 12 outside; the last room, south-middle, 5 in it, its gap in
the south wall closed by the last stop). So a stop's bricks can move only to stops that reach
them *and* come after what they rest on and before what rests on them: 570 of 572 single drops
fail on the build order itself. Nor can a window of consecutive stops be laid by fewer (session
8, :func:`kbts.station_exact.fewest_stops` on the bricks of each window of the house's 31
stops, the build order and reach only, no access, every candidate allowed): every window of 3
(29) and of 4 (28) stops needs as many stops as it has, nearly all proven at the search's root
by a packing (that many of its bricks no candidate reaches two of); of 5 stops, 23 of 27 (the
other 4 undecided in 20,000 nodes each, one of them also in 100,000). So a saving must move
bricks between stops far apart in the sequence (another pass), not within a stretch of the
route; the elimination with wider moves (``FAR_PAIRS`` 400, ``MERGE_CANDIDATES`` 8,
``FAR_SHIFT`` 2; or ``PAIR_SPAN`` 3) drops none of the 31 either (860 and 1,122 tries, 2-3 s
CPU). Nor two stops anywhere in the sequence (session 9, ``benchmarks/bench_site.py --only
merges``): of the 465 pairs of the 31 stops, 2 have their bricks within one candidate's reach
(ignoring the order); replacing each pair by one new stop (4 candidates a pair, reaching what
only the pair reaches, most of both first; every place in the sequence: 55,800 tries, the
latest fit) keeps the build order for 2 pairs (35 tries), and none of those passes access: a
stop that must take more bricks (a gap stop, or the merged stop itself) is walled in or cannot
localise once they stand (also, on 12 of the 35 tries, with each failing stop moved to any of
the 30 candidates reaching its new bricks best, up to four such moves). The set cover (10) counts none of this; the order MILP of
:mod:`kbts.station_order`, the honest bound of that kind, is far too large for the house, and
on the room (1,920 bricks, 157 in the model) its dual bound within the time cap is 5, while
the exact search per lift (:func:`kbts.station_order.lift_order_bound`, :mod:`kbts.station_exact`)
proves 3 + 6 - 1 = 8: the room's 8 stops are optimal. Where the search ends above its bound
it takes the caps' cover (:func:`kbts.station_bounds.cap_cover_bound`: the top course, access
restricted on every brick of it): the house 10 -> 11 (measured, session 9: the cover of the top
two or three courses, all access restricted, is 11 too; a stop laying several caps must also get
out with all their closures standing, which 349 of the 932 undominated cap columns cannot, but
even with those columns dropped, not a bound, the cover is only 12; the exact search on 441
bricks with access does not get past 10 in 100,000 nodes; regions (one column per room) give
2, every brick being reachable from two regions). Then (session 13) the build order's packing
(:func:`kbts.station_slices.build_order_bound`: each wall whole and sampled, its fewest stops in
the build order by the exact search, and the caps, weighted by an LP so that no candidate
carries more than 1, :mod:`kbts.station_packing`): the house 11 -> 13. Keeping the lifts site-wide or wall by
wall is impossible here (the same 1,703 lift-2 bricks, the lowest lift-2 course at the
T-junctions and along the spine, are reachable only from rooms that lift 1 closes): the house
is planned on the support cone (:mod:`kbts.station_lifts`), and 26 of its 31 stops lay a column
through both lifts, each waiting a night for the mortar under its upper lift (27 build days
against 59 robot hours). Session 11, on the 28 stops (site 6; rooms 5, 1, 2, 4, 3, 3, 4): S2
lays one brick, S-c01-013 (the south wall's first course at x 2.76 m), which only the
candidates of S2 (in the south-west strip) and of S24 (outside) reach, and two bricks resting
on it are laid at S3 (the room north of the strip): it needs a stop before S3, and S2 is the
only one that reaches it. Absorbing any of the 8 smallest stops into any other stop (both
dropped, one candidate reaching both stops' bricks put at either place: 16 tries) breaks the
build order 14 times, and the other 2 fail access at the new stop.
Session 12 (``bench_site.py --only relaxation``): the same search with the access rule dropped
(the vehicle drives through the walls, every stop localises: reach and build order only) still
gives 26 stops (greedy 28, 2.7 s CPU) against 28 with it, so the entry gaps cost about 2 stops
and the build order with the arm's reach the rest: a plan of 22 needs a search that does better
on that relaxation itself. Whether the search is short of that relaxation's optimum is open: on
three slices of the house (each with every brick it rests on: x < 1 m, 3,223 bricks; x > 11.5 m,
2,943; x 5.5-7 m, 2,481) the search lays them in 8, 8, 7 stops and a forward beam search of 30
states (:class:`kbts.station_exact._Sequences`) in 8, 8, 7, while the exact search proves 6, 6,
6 at least, the gap undecided (:func:`kbts.station_slices.slice_bound`; x < 1 m: 5 stops
impossible in 48,737 nodes, 6 undecided in 150,000 (244 s CPU); the other two undecided at 6 in
150,000 and 60,000 nodes; they share candidates, so they do not add up to a bound on the house).
Perturbed searches, measured (an experiment, not kept): the greedy and elimination with random
brick weights in the unbuilding's gain (1 + 0.3 or 0.6 x U(0, 1), 24 draws) 31-34 stops
(unweighted 31); the whole search with three such draws 27, 29, 29 (unweighted 28, the same
CPU); from the 28 stops, region re-plans weighting the dropped region's bricks x2 or x4 (15
regions each) none below 28, and 80 re-plans with random weights one of 27; ``NEAR_BEST`` 0.95
and 0.9: 33 and 34 after the elimination. None of that is a method (a draw, not a reason), so
none is kept.
Session 14 (``bench_site.py --only passes``), the whole-sequence ideas of issue 17 measured on
the relaxation and with access, none planned: (c) *two passes* (every brick above a height line
after every brick below, site-wide) need more stops, not fewer: 38 at 1.0 m, 36 at 1.35 m
without access (26 without the line): a stop in a room lays its walls from the floor to the top
(of the 28 stops, 8 lay from the first course to the top one, 19 start at the floor and 17
reach the top), so a pass line brings it twice. The
unbuilding's gain weighted by rarity (``_plan_stations`` ``weight``, each brick ``(mean reach /
its reach) ** a``) gives the relaxation 24 stops at a = 0.5 (26 at 0.25, 27 at 1; 25 at 0.4,
0.6, 0.75 in a first run): the search was 2 short of the relaxation's optimum, which is <= 24.
With access the same weights give 30 (greedy 33; a = 0.25 31, a = 1 30), the relaxed 24 stops as the unbuilding's pool 32 (16 of the
24 are shut in by the walls they leave); the access rule in parts: pose free and localising
without connectivity 25, connected without localising 31 (with both 28). So the stops go on
getting into and out of the rooms, which only a plan that keeps each room's entry gap open
until its last inside stop (and lays the gap's cone from the next region) can change; the
greedy and its repairs move by +-3 stops under such changes (a ranking of all candidates,
``top_k`` 3,000: greedy 30, search 29; rollouts over the whole relaxed house, 60: 26).

Session 19: the bound side of the gap, measured (``bench_site.py --only timeindexed``). The
time-indexed model's LP relaxation equals the fractional set cover on every site whatever the
order (proved in :mod:`kbts.station_order`: house first-round bricks 8.714 both), so no LP of a
time-indexed model or its aggregations bounds above the cover; its MILP on samples is weak and
slow (the house's x < 1 m slice sampled 413 bricks: dual 5 after ~250 s CPU); the packing's
integer program is 13 with every weighted slice value proved (:mod:`kbts.station_packing`). So
27 (session 20) against 13 stays undecided: no known bound exceeds 13, and no plan below 27
with access (24 without it) has been found.

**Cost** (session 11, measured on the house, same stations): the search's CPU is the
elimination's ~9,100 latest fits and the unbuilding's re-plans. A fit runs on each item's
allowed stops as a bit mask in level order (:func:`kbts.station_levels._fit_masks`: a level
costs O(its items), not O(stops x items)), the moves are edits of one base sequence's masks
(:class:`kbts.station_levels.EditedRows`: no (stops, items) array a try), the eliminations of
one search share their stop checks and reach counts (``memo``), and the unbuilding's
take-away is one pass over the dependency levels (:func:`kbts.stations._remove_now`). The
house's optimise phase 39.6 -> 18.9 s CPU, its whole plan 69.8 -> 40.8 s (one loaded 2-core
machine, both runs under the same load). Session 16 (same stations on the four example sites):
the take-away's level pass on bit words (:mod:`kbts.station_takeaway`), the candidates' checks
kept per world across the unbuildings (:func:`kbts.stations._plan_stations` ``checks``), the
exact search's packing from ranks: the house's optimise 43.7 -> 35.9 s CPU, the room's 10.7 -> 7.2
(``benchmarks/bench_site.py --only examples``, both runs side by side on a loaded machine); what
is left is the elimination (~9,500 fits, ~6 s; its checks of ~1,100 new worlds, ~8 s: building
the world, connectivity, localisation, ~3 s each), the region re-plans and the caps' bounds.
Session 17 (same stations and search figures on the four example sites; the shortcuts each
tested against the plain computation): the elimination fits its moves a batch at a time
(:meth:`kbts.station_levels.EditedRows.fit_many`: one pass over the levels for up to 64 moves;
a level is a few hundred items, so a fit alone was mostly numpy's per-call overhead), checks a
move's grown stops known answers first, then its new stops, then the latest first (the move
passes only when all pass, so the order changes no answer; those are the stops that fail most:
the house's new worlds checked 996 -> 757), and finds the candidates reaching a set of bricks
from the rarest bricks' columns and the pairs' and windows' counts as sums of per-stop counts
kept across sweeps (reach counts 674 -> 459); the exact search of the build-order bound takes a
node's independence test from its parent's adds and its packing from a presence array. The
house's elimination ~30 % less CPU, its optimise phase ~15 % (``bench_station_phases.py``,
interleaved runs on a loaded machine). What is left: the worlds' checks (building the map, its
free space, the laser's view: ~3 ms a world, ~1,800 worlds in the search: the elimination's
757, the unbuildings' ~500, the caps' 346) and the unbuilding's re-plans (:mod:`kbts.stations`).

**Work budget, not the clock.** The search stops at the lower bound, when nothing improves, or
after ``max_repairs`` repairs, the rollouts after their steps and bricks, the MILP after its
rounds and nodes: the same plan gives the same stations on any machine. The time
cap (``time_budget`` [s]) is only a safety net; when it is hit, ``info["time_capped"]`` says so
(and the site plan warns: the result then depends on the machine's speed).
"""
from __future__ import annotations

import logging
import time

import numpy as np

from kbts.site_types import SiteError
from kbts.site_world import connected_to
from kbts.station_elimination import (  # noqa: F401 (re-exported)
    FAR_PAIRS, MERGE_CANDIDATES, PAIR_SPAN, WINDOW, _reach_count, eliminate_stops)
from kbts.station_levels import _latest_fit, _Levels, latest_fit_failures  # noqa: F401 (re-exported)
from kbts.stations import _drive_length, _plan_stations
from motion.progress import check_cancel

log = logging.getLogger(__name__)

ORDER_MAX_BRICKS = 600  # sites up to this many bricks also get the build-order MILP (kbts.station_order)
from kbts.station_order import LIFT_ORDER_MAX_BRICKS  # noqa: E402 (sites up to it: the per-lift order bound)


def optimise_stations(layout, reach, poses: np.ndarray, ref: np.ndarray, world_at, admissible, first,
                      time_budget: float, lower: int = 0, cancel=None, max_repairs: int = 10_000,
                      info: dict | None = None, eliminate: bool = True, checks: dict | None = None):
    """Stations chosen as a whole (module docstring): the stop elimination over the greedy's
    sequence (``eliminate``), then the large-neighbourhood search, each result eliminated again.

    ``first``: (order, sets, lintels dict) of the greedy, and optionally its unbuilding trace
    (:func:`kbts.stations._plan_stations` ``trace``): then a repair replays the unbuilding up to
    where the dropped stop was first chosen and only plans the rest again. A result is kept
    when it has fewer stops, or as many and a shorter drive. ``max_repairs``: the work budget
    (repairs of the search); ``time_budget`` [s]: the safety cap (``info["time_capped"]``).
    ``info`` (a dict) gets ``eliminated`` (stops the elimination dropped), ``elimination_tries``
    and ``time_capped``. ``checks``: the candidate checks per world the unbuilding's calls share
    (:func:`kbts.stations._plan_stations`; a new dict when None). Returns the best (order, sets,
    lintels dict) and the repairs tried."""
    checks = {} if checks is None else checks
    t_end = time.monotonic() + time_budget
    info = info if info is not None else {}
    info.setdefault("time_capped", False)
    info.setdefault("eliminated", 0)
    info.setdefault("elimination_tries", 0)
    best = first[:3]
    best_trace = first[3] if len(first) > 3 else None
    memo: dict = {}  # shared by the eliminations (eliminate_stops: no result changes, no work repeated)

    def elim(sol):
        if not eliminate:
            return sol
        o, s_, l_, t = eliminate_stops(layout, reach, poses, ref, world_at, admissible, *sol[:3], lower=lower,
                                       cancel=cancel, t_end=t_end, info=info, memo=memo)
        info["elimination_tries"] += t
        info["eliminated"] += len(sol[0]) - len(o)
        return o, s_, l_

    best = elim(best)  # (a trace stays a valid unbuilding prefix to replay whatever the elimination did)
    best_key = (len(best[0]), _drive_length(poses, best[0]))
    tried = 0
    improved = True
    while improved and best_key[0] > lower and tried < max_repairs:
        improved = False
        order, sets = best[0], best[1]
        uses = {}
        for c, s_ in zip(order, sets):
            uses[c] = uses.get(c, 0) + len(s_)
        for c in sorted(uses, key=lambda c: (uses[c], c)):
            if tried >= max_repairs:
                break
            if time.monotonic() >= t_end:
                info["time_capped"] = True
                break
            check_cancel(cancel, "station optimisation")
            pool = np.zeros(len(poses), bool)
            pool[list(uses)] = True
            pool[c] = False
            tried += 1
            replay = None
            if best_trace is not None:  # the unbuilding up to where c was first chosen stays
                upto = next((k for k, st in enumerate(best_trace) if st[0] == c), None)
                replay = None if upto is None else (best_trace, upto)
            tr: list = []
            try:
                sol = _plan_stations(layout, reach, poses, ref, world_at, admissible=admissible, pool=pool,
                                     trace=tr, replay=replay, checks=checks)
            except SiteError:
                continue
            key = (len(sol[0]), _drive_length(poses, sol[0]))
            if key < best_key:
                sol = elim(sol)
                key = (len(sol[0]), _drive_length(poses, sol[0]))
                log.debug("LNS: dropping candidate %d gives %d stops (was %d)", c, key[0], best_key[0])
                best, best_key = sol, key
                best_trace = tr
                improved = True
                break
        if info["time_capped"]:
            break
    info.setdefault("rollouts", 0)
    if best_trace is not None and len(best[0]) > lower and not info["time_capped"] \
            and len(layout.bricks) <= PILOT_MAX_BRICKS:
        best, best_trace, rolled = pilot_stations(layout, reach, poses, ref, world_at, admissible, best, best_trace,
                                                  elim, t_end, info=info, cancel=cancel, checks=checks)
        info["rollouts"] = rolled
    if len(layout.bricks) <= ORDER_MAX_BRICKS and len(best[0]) > lower and not info["time_capped"]:
        best = _order_model(layout, reach, poses, ref, world_at, admissible, best, t_end, info, elim)
    if len(layout.bricks) <= LIFT_ORDER_MAX_BRICKS and len(best[0]) > max(lower, info.get("order_bound", 0)) \
            and not info["time_capped"]:
        _lift_order(layout, reach, poses, ref, world_at, admissible, best, t_end, info)
    if len(best[0]) > max(lower, info.get("order_bound", 0)) and not info["time_capped"]:
        _cap_bound(layout, reach, poses, ref, world_at, admissible, info, len(best[0]))
    info.setdefault("region_repairs", 0)
    proven = max(lower, info.get("order_bound", 0))  # (the room: at its lift-order bound, 8)
    if len(best[0]) > proven and not info["time_capped"] and max_repairs > 0:
        best, best_trace, info["region_repairs"] = region_stations(
            layout, reach, poses, ref, world_at, admissible, best, best_trace, elim, t_end, proven, info, cancel,
            checks=checks)
    return best, tried


REGION_REPAIRS = 16  # re-plans of a region's stops (house, session 20, round the groups: 28 at the 11th, 27 at the 13th; 24 give 27)


def stop_regions(world, ref: np.ndarray, stop_poses: np.ndarray) -> list[list[int]]:
    """The stops grouped by the region of the finished site they stand in (``world``: every
    brick laid): first the stops connected to the open site (``ref``; the group may be empty),
    then each room's (connected to each other, not to ``ref``), in the order of their first stop;
    a stop whose pose the finished walls cover (it stands in a wall's line) is a group alone."""
    k_n = len(stop_poses)
    label = np.full(k_n, -1, np.int64)
    label[connected_to(world, ref, stop_poses)] = 0
    groups = [list(np.flatnonzero(label == 0))]
    for k in range(k_n):
        if label[k] < 0:
            same = connected_to(world, stop_poses[k], stop_poses) & (label < 0)
            same[k] = True
            label[same] = len(groups)
            groups.append(list(np.flatnonzero(same)))
    return [[int(k) for k in g] for g in groups]


def _region_groups(full, ref, poses, seq: list[int]) -> list[list[int]]:
    """The groups of stops (indices into ``seq``) a region re-plan drops, in the order tried:
    each room (:func:`stop_regions`), fewest stops first, then the open site, then the open site
    with each room, the room with most stops first."""
    site, *rooms = stop_regions(full, ref, poses[seq])
    groups = sorted(rooms, key=lambda g: (len(g), g[0])) + ([site] if site else [])
    if site:
        groups += [sorted(site + g) for g in sorted(rooms, key=lambda g: (-len(g), g[0]))]
    return groups


def region_stations(layout, reach, poses, ref, world_at, admissible, best, trace, elim, t_end: float, lower: int,
                    info: dict, cancel=None, max_repairs: int | None = None, checks: dict | None = None):
    """Re-plan a whole region's stops at once (module docstring, **Regions re-planned**): destroy
    = drop every stop of one region (:func:`_region_groups`: each room, fewest stops first, then
    the open site, then the open site with each room, most stops first) from the pool, repair =
    the whole unbuilding restricted to the pool, then the elimination (``elim``). A result with
    fewer stops, or as many and a shorter drive, replaces the incumbent; the regions are formed
    again and the re-plans go on *round the groups* from the one after the group that gave it
    (the groups before it were just tried on a plan that differs in one region), until every
    group of the incumbent has been tried without a gain. Bounded by ``max_repairs`` re-plans
    (``REGION_REPAIRS`` when None; ``t_end`` only the safety cap; the search runs none when its
    ``max_repairs``, the site option ``optimise_repairs``, is 0). ``checks``: as
    :func:`kbts.stations._plan_stations`'s. Returns (best, its trace, re-plans tried)."""
    max_repairs = REGION_REPAIRS if max_repairs is None else max_repairs
    n = len(layout.bricks)
    full = world_at(np.ones(n, bool))
    tried = 0
    at = 0  # the next group's place in the round (the groups formed again after a gain)
    idle = 0  # groups tried since the last gain
    formed: tuple = (None, [])  # (the stops the groups were formed on, the groups)
    while len(best[0]) > max(lower, 1) and tried < max_repairs:
        seq = [int(c) for c in best[0]]
        if formed[0] != seq:
            formed = (seq, _region_groups(full, ref, poses, seq))
        groups = formed[1]
        if not groups or idle >= len(groups):
            break
        g = groups[at % len(groups)]
        at, idle = at % len(groups) + 1, idle + 1
        if time.monotonic() >= t_end:
            info["time_capped"] = True
            return best, trace, tried
        check_cancel(cancel, "station optimisation")
        drop = {seq[k] for k in g}
        pool = np.zeros(len(poses), bool)
        pool[seq] = True
        pool[list(drop)] = False
        tried += 1
        tr: list = []
        try:  # the whole unbuilding again (replaying the trace up to the region's first stop: 31 -> 31)
            sol = _plan_stations(layout, reach, poses, ref, world_at, admissible=admissible, pool=pool, trace=tr,
                                 checks=checks)
        except SiteError:
            continue
        sol = elim(sol)
        if (len(sol[0]), _drive_length(poses, sol[0])) < (len(seq), _drive_length(poses, seq)):
            log.debug("regions: re-planning %d stops of a region gives %d stops (was %d)", len(g), len(sol[0]),
                      len(seq))
            best, trace = sol, tr
            idle = 0
    return best, trace, tried


CAP_BOUND_SECONDS = 5.0  # [s] the caps' cover MILP (its work budget: kbts.station_cover.BOUND_NODES nodes)


def _cap_bound(layout, reach, poses, ref, world_at, admissible, info, stops: int):
    """The caps' bound (:func:`kbts.station_bounds.cap_cover_bound`: the top courses' set cover,
    access restricted on every cap) and the build order's (:func:`kbts.station_slices.build_order_bound`:
    the walls' slices in the build order and the caps, packed) into ``info["order_bound"]`` when
    higher: where the search ends above the bound it was given (the house: 10 -> 11 -> 13).
    ``info["build_order_bound"]``: the packing's figures. ``stops``: a plan's (the slices' K cap)."""
    from kbts.station_bounds import cap_cover_bound, cap_reach
    from kbts.station_slices import build_order_bound

    caps = cap_reach(layout, reach, poses, ref, world_at, admissible)
    lb, how = cap_cover_bound(layout, reach, poses, ref, world_at, admissible, CAP_BOUND_SECONDS, caps=caps)
    if "time cap" in how:  # (the MILP's clock cap bit before its nodes: a weaker bound, still valid)
        info["bound_time_capped"] = True
    if lb > info.get("order_bound", 0):
        info["order_bound"], info["order_bound_by"] = lb, how
    t0 = time.process_time()
    lb, how, fig = build_order_bound(layout, reach, stops, singles=caps if len(caps[0]) else None)
    info["build_order_bound"] = {"bound": lb, "value": round(fig["value"], 3), "by": how,
                                 "slices": len(fig["values"]), "left_out": fig["left_out"], "nodes": fig["nodes"],
                                 "cpu_s": round(time.process_time() - t0, 2)}
    if lb > info.get("order_bound", 0):
        info["order_bound"], info["order_bound_by"] = lb, how


def _lift_order(layout, reach, poses, ref, world_at, admissible, best, t_end, info):
    """The lift bound with each lift's build-order MILP (:func:`kbts.station_order.lift_order_bound`)
    when the stops keep the lifts site-wide: into ``info["order_bound"]`` when higher."""
    from kbts.station_bounds import access_restricted
    from kbts.station_lifts import item_lifts, lift_scope
    from kbts.station_order import lift_order_bound

    if lift_scope(layout) != "site" or len(set(item_lifts(layout)[:len(layout.bricks)].tolist())) < 2:
        return

    def restrict(rows, rt):
        return access_restricted(layout, rt, rows, poses, ref, world_at, admissible)

    covers = info.get("lift_covers") or None  # each lift's set cover (kbts.station_bounds.lift_cover_bound)
    lb, how = lift_order_bound(layout, reach, poses, ref, world_at, admissible, len(best[0]), covers=covers,
                               restrict=restrict, time_limit=max(t_end - time.monotonic(), 0.0))
    if lb > info.get("order_bound", 0):
        info["order_bound"], info["order_bound_by"] = lb, how


def _order_model(layout, reach, poses, ref, world_at, admissible, best, t_end, info, elim):
    """The build-order MILP (:mod:`kbts.station_order`) on a small site: its bound
    (``info["order_bound"]``, ``info["order_bound_by"]``) and its plan when it has fewer stops."""
    from kbts.station_bounds import access_restricted
    from kbts.station_order import order_search

    def restrict(rows, rt):
        return access_restricted(layout, rt, rows, poses, ref, world_at, admissible)

    lb, how, plan = order_search(layout, reach, poses, ref, world_at, admissible, len(best[0]), restrict=restrict,
                                 time_limit=max(t_end - time.monotonic(), 0.0), info=info)
    info["order_bound"], info["order_bound_by"] = lb, how
    if plan is not None and len(plan[0]) < len(best[0]):
        log.debug("build-order MILP: %d stops (was %d)", len(plan[0]), len(best[0]))
        best = elim(plan)
    return best


PILOT_STEPS = 10  # the last unbuilding steps (the build's first stops) the rollouts try again
PILOT_ALTERNATIVES = 6  # candidates tried per step (the later steps' stops, then those reaching the most bricks left)
PILOT_WORK = 30_000  # bricks re-planned by the rollouts in all (each costs the bricks still standing at its step)
PILOT_MAX_BRICKS = 5000  # rollouts on sites up to this many bricks (house, 10,933: 40 rollouts, 112 s CPU, no fewer stops)


def pilot_stations(layout, reach, poses, ref, world_at, admissible, best, trace, elim, t_end: float,
                   steps: int = PILOT_STEPS, alternatives: int = PILOT_ALTERNATIVES, info: dict | None = None,
                   cancel=None, max_work: int = PILOT_WORK, checks: dict | None = None):
    """Rollouts over the unbuilding (the pilot method): at each of its last ``steps`` steps (the
    build's first stops, where the greedy is left with scraps), each of ``alternatives`` other
    candidates is taken first (:func:`kbts.stations._plan_stations` ``force``, the steps before
    replayed from ``trace``) and the unbuilding completed greedily; a completion with fewer
    stops (after the elimination ``elim``) replaces the incumbent and its trace. Deterministic:
    bounded by the steps, the alternatives and ``max_work`` (bricks re-planned, summed over
    the rollouts), not the clock (``t_end`` is the safety cap). ``checks``: as
    :func:`kbts.stations._plan_stations`'s. Returns (best, trace, rollouts tried)."""
    info = info if info is not None else {}
    n = len(layout.bricks)
    tried = 0
    work = 0
    s = max(0, len(trace) - steps)
    while s < len(trace):
        removed = np.zeros(n, bool)
        for _, taken, _ in trace[:s]:
            removed[taken[taken < n]] = True
        upper = np.asarray(reach @ (~removed).astype(np.float32)).ravel()
        chosen = int(trace[s][0])
        cands: list[int] = []
        for c in [int(t[0]) for t in trace[s + 1:]] + np.argsort(-upper, kind="stable")[:4 * alternatives].tolist():
            if c != chosen and c not in cands and upper[c] > 0.5:
                cands.append(int(c))
        for c in cands[:alternatives]:
            if work + (~removed).sum() > max_work:
                info["pilot_work_spent"] = True
                return best, trace, tried
            work += int((~removed).sum())
            if time.monotonic() >= t_end:
                info["time_capped"] = True
                return best, trace, tried
            check_cancel(cancel, "station optimisation")
            tried += 1
            tr: list = []
            try:
                sol = _plan_stations(layout, reach, poses, ref, world_at, admissible=admissible, trace=tr,
                                     replay=(trace, s), force=c, checks=checks)
            except SiteError:
                continue
            if len(sol[0]) > len(best[0]):
                continue
            sol = elim(sol)
            if len(sol[0]) < len(best[0]):
                log.debug("pilot: step %d, candidate %d first: %d stops (was %d)", s, c, len(sol[0]), len(best[0]))
                best, trace = sol, tr
                break
        s += 1
    return best, trace, tried
