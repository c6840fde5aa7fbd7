"""Site planning benchmark (issue 4 §8), run as ``python benchmarks/bench_site.py``.

1. Routes on generated 30 m x 30 m sites with 0, 10, 50, 200 pallets (random poses, seeded):
   median planning time and length over the exact visibility-graph optimum
   (:mod:`motion.visibility`), for the default pipeline (OMPL RRTConnect + simplification +
   visibility shortcut, all FCL-checked) and for OMPL alone (``refine="none"``).
   Targets: median < 50 ms with 50 pallets; length within 2 % of the optimum.
2. Localisation error (95th percentile) with 1 mm range noise: target < 2 mm.
3. Site plans of the example sites (garden, room, house, crowded yard; issue 17 "Measured"):
   stations against the lower bound (set cover, HiGHS; where the search ends above it, the caps'
   cover and the build order's packing of the walls' slices, :func:`kbts.station_slices.build_order_bound`,
   printed below the site's row) and the greedy's, driving length,
   planning time, stops that localise, reflector posts proposed, arm collision checks, robot
   hours and days. Targets: house <= 1.3 x the bound (<= 22), room at the bound, < 60 s each.
4. Peak memory of site planning against wall length (issue 19 §2), one process per length:
   near-linear; a 1 km wall under 2 GB. ``--lengths 75,150,300,600,1000`` for the long run.

5. Merges of two stops anywhere in the search's sequence (issue 17 §1, ``--only merges``; slow:
   ~3 min on the house): the pairs whose bricks one candidate reaches (ignoring the order), the
   pairs and (candidate, place) tries whose replacement by one new stop keeps the build order
   (reach and order only: the latest fit, :mod:`kbts.station_levels`), and of those the ones
   whose every stop is still free, connected and localising (:func:`kbts.station_order.check_sequence`).

6. The search without access (issue 17 §1, ``--only relaxation``; slow: ~3 min on the house): the
   same search (greedy, elimination, LNS, region re-plans) with the vehicle driving through the
   walls and every stop localising (the world of :func:`kbts.site_world.connected_to` kept empty,
   ``admissible`` off): what the build order and the arm's reach alone cost. Then, on the
   bricks of three slices across the site (the first and last metre in x and 1.5 m in the middle,
   each with every brick it rests on), that search, a forward beam search over the build
   (:class:`kbts.station_exact._Sequences`, ``BEAM`` states), reach and order only; and the
   slices' bound (:func:`kbts.station_slices.slice_bound`: each slice with what it rests on
   within ``CLIP`` of it, its exact search, summed over the slices no candidate reaches two of),
   and those three slices packed by the LP with the plan's slices (the walls whole and sampled)
   and the caps (:func:`kbts.station_slices.slice_packing_bound`: slices sharing candidates too).

7. Windows of the search's stops (issue 17 §1, ``--only windows``; ~3 min on the house): for every
   ``--window`` consecutive stops of the plan, whether the bricks they lay can be laid by one stop
   fewer in the build order with reach alone (any candidate, the exact search of
   :mod:`kbts.station_exact`; the bricks before the window standing), and where they can, whether
   the sequence with that replacement passes access and localisation
   (:func:`kbts.station_order.check_sequence`): what a window LNS with the exact slice solver
   could still find. House (28 stops, session 13): windows of 3, 25 of 26 proven impossible in the
   relaxation, the other (stops 10-12) by 2 fails access (459 bricks at stop 10); windows of 4, 21 of 25
   impossible, 2 undecided, 2 (stops 9-12, 10-13) by 3 both failing access at the same stop: no window LNS.

8. Passes and weights (issue 17 §1, ``--only passes``; ~15 min on the house, loaded): the search (greedy,
   elimination, LNS, region re-plans) without access, as in 6, with the build split into passes
   (every brick whose top is above ``--pass-heights`` [m] after every brick below, site-wide:
   the lift gates of :mod:`kbts.station_lifts`, the unbuilding ranking all candidates, since with
   a gate the first 300 by reach can all be blocked), and with the unbuilding's gain weighted by
   each brick's rarity (``(mean reach / its reach) ** a``, ``--weights``, :func:`kbts.stations._plan_stations`
   ``weight``: bricks few candidates reach count more); then, with access, the weighted search and
   the unbuilding restricted to the relaxed plan's stops (the pool, falling back to any candidate).
   House (session 14): no passes 26 stops; passes at 1.0 m 38, at 1.35 m 36 (a stop lays a room's walls
   from the floor to the top: a pass line makes it come twice); weights a = 0.25, 0.5, 1: 26, 24,
   27 without access (0.4, 0.6, 0.75: 25 each in a first run); a = 0.5 with access 30 (greedy 33) against 28
   unweighted, the relaxed plan's 24 stops as the pool 32: the relaxation's better plan does not
   carry over to access (the entry gaps and the walls closing rooms), so nothing of it is planned:
   16 of the relaxed plan's 24 stops are shut in by the walls they leave (or stand in a wall's line).
   Also printed, the access rule in parts (the same search, all on the support cone): with access
   greedy 32, search 28; the stop's pose free and localising but connectivity dropped 27, 25;
   free and connected but not localising 36, 31 (the localisation's restriction happens to steer
   the greedy better): the vehicle's way into the rooms costs the stops, and the search's result
   moves by +-3 stops with such changes (a draw; none is planned).

9. Rule ``entry-gap`` (issue 17 §1, ``--only gaps``; ~10 min on the house, loaded): the search with access
   (greedy on the layout the planner keeps, elimination, LNS, region re-plans) without and with the
   rule of :mod:`kbts.station_gaps` (the unbuilding opens a room's entry gap on purpose where a stop
   inside it would take more than ``--gap-ratios`` times the best reachable one, the gap's cone
   counted ``1 + GAP_BOOST`` times until it is open), every unbuilding of the search with it. House
   (session 15, the greedy and elimination alone, ratio/boost): 1/1 36, 33; 1/3 34, 32; 1.5/1 37, 34;
   2/3 38, 36; 2/10 35, 34; 2.5/3 35, 32; 3 and 6 never open a room (32, 31 as without the rule); rooms
   opened only from rooms (``EntryGaps.from_rooms``) 1/1 35, 34; 1/3 38, 33; 1.5/3 38, 33; 1/10 35, 32; the
   whole search at 1/3 (``--only gaps``, loaded): 31 stops, 168 s CPU, against 28, 54 s (room: 8 either way): more
   stops, not fewer, so the planner does not use the rule (:mod:`kbts.station_gaps`). A constructed case
   where it saves the greedy's extra stop: tests/kbts/test_station_gaps.py.

``--only examples,memory`` runs a part; ``--sites``, ``--lengths`` choose the cases; ``--regions``
prints where each example's stops stand (the open site or which room) and what they lay.
"""
from __future__ import annotations

import json
import math
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from motion.localization import average_scans, localize, simulate_scan  # noqa: E402
from motion.robot import load_robot  # noqa: E402
from motion.route import RouteError, plan_route  # noqa: E402
from motion.site_map import Footprint, SiteMap, pallet_object  # noqa: E402
from motion.visibility import shortest_path  # noqa: E402

ROUTES_PER_SITE = 12


def _site(n: int, seed: int, fp: Footprint) -> SiteMap:
    rng = np.random.default_rng(seed)
    objs = [pallet_object(f"P{i}", *rng.uniform(1, 29, 2), rng.uniform(0, math.pi), 1.2, 0.8) for i in range(n)]
    return SiteMap(objs, fp, boundary=[(-2, -2), (32, -2), (32, 32), (-2, 32)])


def _pose(site: SiteMap, rng) -> np.ndarray:
    while True:
        p = np.r_[rng.uniform(0, 30, 2), rng.choice([0.0, math.pi / 2, math.pi, -math.pi / 2])]
        if not site.collides(*p) and site.rotation_free(p[0], p[1], 0.0, math.pi):
            return p


def bench_routes(fp: Footprint) -> None:
    print(f"routes: {ROUTES_PER_SITE} random start/goal pairs per site, footprint {fp.length} x {fp.width} m")
    print("  times are CPU ms per route (the wall time, also shown, includes waiting on this shared 2-core machine)")
    print(f"{'pallets':>7} {'median ms':>10} {'p90 ms':>8} {'wall med':>8} {'len/opt med':>11} {'p95':>7} {'max':>7} "
          f"{'| OMPL-only ms':>14} {'len/opt med':>11} {'p95':>7} {'infeasible':>10}")
    for n in (0, 10, 50, 200):
        site = _site(n, 100 + n, fp)
        rng = np.random.default_rng(n)
        rows, rows_raw, infeasible = [], [], 0
        for k in range(ROUTES_PER_SITE):
            s, g = _pose(site, rng), _pose(site, rng)
            try:
                r = plan_route(site, s, g, seed=k)
                r0 = plan_route(site, s, g, seed=k, refine="none")
            except RouteError:
                infeasible += 1
                continue
            opt = sum(shortest_path(site, a.points[0], a.points[-1], y, upper_bound=a.length * 1.0001 + 1e-6).length
                      for a, y in _legs(r))
            opt0 = sum(shortest_path(site, a.points[0], a.points[-1], y, upper_bound=a.length * 1.0001 + 1e-6).length
                       for a, y in _legs(r0))
            rows.append((r.stats.get("cpu_s", r.planning_time_s) * 1e3, r.length / opt if opt > 0 else 1.0,
                         r.planning_time_s * 1e3))
            rows_raw.append((r0.stats.get("cpu_s", r0.planning_time_s) * 1e3, r0.length / opt0 if opt0 > 0 else 1.0))
        a, a0 = np.array(rows), np.array(rows_raw)
        print(f"{n:>7} {np.median(a[:, 0]):>10.1f} {np.percentile(a[:, 0], 90):>8.1f} {np.median(a[:, 2]):>8.1f} "
              f"{np.median(a[:, 1]):>11.4f} "
              f"{np.percentile(a[:, 1], 95):>7.4f} {a[:, 1].max():>7.4f} | {np.median(a0[:, 0]):>12.1f} "
              f"{np.median(a0[:, 1]):>11.4f} {np.percentile(a0[:, 1], 95):>7.4f} {infeasible:>10}")
    print("  len/opt: the route's length over the exact optimum of the same legs (same travel yaw and "
          "turn points); target <= 1.02 at the median, 50-pallet median time target < 50 ms")


class _Leg:
    def __init__(self, points, length):
        self.points, self.length = points, length


def _legs(route):
    """The constant-yaw legs of a route (split at turns) as (points, yaw)."""
    legs, cur, yaw = [], [], None
    for st in route.steps:
        if hasattr(st, "heading"):
            if yaw is not None and abs(st.yaw - yaw) > 1e-9 and cur:
                legs.append((cur, yaw))
                cur = []
            yaw = st.yaw
            if not cur:
                cur = [np.array(st.start)]
            cur.append(np.array(st.end))
        elif cur:
            legs.append((cur, yaw))
            cur, yaw = [], None
    if cur:
        legs.append((cur, yaw))
    out = []
    for pts, y in legs:
        p = np.array(pts)
        out.append((_Leg(p, float(np.sum(np.linalg.norm(np.diff(p, axis=0), axis=1)))), y))
    return out


def _load(path: Path):
    from kbts.catalog import Catalog
    from kbts.layout import layout_plan
    from kbts.spec import check_plan, parse_plan

    cat = Catalog.from_seed()
    plan = parse_plan(json.loads(path.read_text()))
    check_plan(plan, cat)
    return cat, plan, layout_plan(plan, cat)


def _example_context(name: str, robot):
    """The example site ``name``'s catalogue, plan, layout, site context and stop bound, with the
    default site options (the search's inputs, for the benches that run parts of it)."""
    from kbts.site_context import site_context, site_world
    from kbts.site_options import SiteOptions
    from kbts.site_stops import stop_bound

    site = json.loads((ROOT / "data" / "sites" / f"{name}.json").read_text())
    cat, plan, layout = _load((ROOT / "data" / "sites" / site["plans"][0]).resolve())
    ctx = site_world(plan, layout, cat, robot, SiteOptions())
    site_context(ctx)
    return cat, plan, layout, ctx, stop_bound(ctx)


def stops_by_region(plan, layout, sp, robot) -> list[str]:
    """Lines: each stop's region (the open site, or a room: the free-space components of the
    finished walls, numbered in the order the stops first enter them), bricks, lifts and the
    heights it lays [m], then the stops per region: where the stops go (issue 17 §1: the house's
    rooms need stops inside while their walls rise, and their way out laid from elsewhere)."""
    from kbts.site_world import connected_to, static_objects

    fp = Footprint(robot.platform.length, robot.platform.width)
    world = SiteMap(static_objects(plan), fp, boundary=plan.site.boundary)
    st = sp.stations
    poses = np.array([[s_.x, s_.y, s_.yaw] for s_ in st])
    b = layout.bricks
    row = {str(i): k for k, i in enumerate(b.id)}
    lift = b.lift if b.lift is not None else np.ones(len(b), int)
    corner = np.array([plan.site.boundary[0][0] + 0.5 * fp.length, plan.site.boundary[0][1] + 0.5 * fp.length, 0.0])
    label = np.full(len(st), -1)
    outside = connected_to(world, corner, poses)
    label[outside] = 0
    rooms = 0
    for k in range(len(st)):
        if label[k] < 0:
            rooms += 1
            same = connected_to(world, poses[k], poses) & (label < 0)
            same[k] = True
            label[same] = rooms
    name = ["site"] + [f"room {r}" for r in range(1, rooms + 1)]
    out = []
    for k, s_ in enumerate(st):
        ix = np.array([row[str(i)] for i in s_.bricks], int)
        z = b.z[ix] if len(ix) else np.zeros(1)
        out.append(f"    {s_.id:>4} {name[label[k]]:>7} ({s_.x:6.2f}, {s_.y:6.2f}) {len(ix):>4} bricks, lifts "
                   f"{sorted(set(lift[ix].tolist()))}, z {z.min():.2f}-{z.max():.2f} m")
    counts = {nm: int((label == r).sum()) for r, nm in enumerate(name)}
    out.append("    stops per region: " + ", ".join(f"{k} {v}" for k, v in counts.items()))
    return out


def bench_examples(names: list[str], regions: bool = False) -> None:
    """Issue 17's figures for each example site (data/sites/<name>.json): stations against the
    lower bound (and the greedy's), driving length, planning time, stops that localise,
    reflector posts proposed, collision checks, robot hours and days."""
    from kbts.site import SiteOptions, plan_site_work

    robot = load_robot()
    o = SiteOptions()
    print(f"site plans (default site options: reflectors {o.reflector_mode}, {o.placement_tolerance * 1e3:.0f} mm placement "
          f"budget, laser noise of the robot {robot.sensors.laser.range_noise_std * 1e3:.0f} mm, {o.localise_sweeps} "
          f"sweeps; search: elimination, then {o.optimise_repairs} repairs (cap {o.optimise_seconds:.0f} s), bound MILP {o.bound_seconds:.0f} s; collisions {o.collisions}):")
    print(f"{'site':>13} {'bricks':>6} {'stops':>5} {'greedy':>6} {'bound':>5} {'ratio':>5} {'bound by':>38} "
          f"{'drive m':>7} {'plan s':>6} {'cpu s':>6} {'localise':>8} {'posts':>5} {'checked':>7} {'collide':>7} "
          f"{'moved':>5} {'robot h':>7} {'days':>4} {'elim':>4} {'repairs':>7} {'region':>6} {'capped':>6} {'lifts':>5} {'x-lift':>6} "
          f"{'scope':>5}")
    phases = {}
    for name in names:
        site = json.loads((ROOT / "data" / "sites" / f"{name}.json").read_text())
        cat, plan, layout = _load((ROOT / "data" / "sites" / site["plans"][0]).resolve())
        t0, c0 = time.perf_counter(), time.process_time()
        sp = plan_site_work(plan, layout, cat, robot)
        dt, dc = time.perf_counter() - t0, time.process_time() - c0
        se, sc = sp.search, sp.schedule
        phases[name] = se.get("phase_cpu_s", {})
        lift = layout.bricks.lift if layout.bricks.lift is not None else np.ones(len(layout.bricks), int)
        row_of = {str(i): k for k, i in enumerate(layout.bricks.id)}
        cross = sum(len({int(lift[row_of[str(i)]]) for i in st.bricks}) > 1 for st in sp.stations)
        print(f"{name:>13} {len(layout.bricks):>6} {len(sp.stations):>5} {se['greedy_stations']:>6} "
              f"{sp.lower_bound:>5} {len(sp.stations) / max(sp.lower_bound, 1):>5.2f} {se['lower_bound_by']:>38} "
              f"{sum(r.length for r in sp.routes):>7.1f} {dt:>6.1f} {dc:>6.1f} "
              f"{sp.stations_localising:>3}/{len(sp.stations):<4} {len(sp.reflector_posts):>5} "
              f"{sp.collision_checks:>7} {len(sp.collisions):>7} {se.get('bricks_moved', 0):>5} "
              f"{sc['robot_hours']:>7.1f} {sc['build_days']:>4} {se.get('eliminated', 0):>4} "
              f"{se.get('repairs_tried', 0):>7} {se.get('region_repairs', 0):>6} {str(se.get('time_capped', False)):>6} {len(np.unique(lift)):>5} "
              f"{cross:>6} {se.get('lift_scope', '-'):>5}", flush=True)
        bob = se.get("build_order_bound")
        if bob:  # kbts.station_slices.build_order_bound: the walls' slices in the build order and the caps, packed
            print(f"  {'':>13} build-order bound {bob['bound']} (LP value {bob['value']:.2f}, {bob['slices']} slices, "
                  f"{bob['cpu_s']:.1f} s CPU): {bob['by']}", flush=True)
        cyc = se.get("station_cycles")
        # rule station-shortest-cycles (kbts.station_cycles): the same stops, faster stations
        if cyc and cyc.get("estimated_cycles_s"):
            t0_, t1_ = cyc["estimated_cycles_s"]
            print(f"  {'':>13} {cyc['rule']}: {cyc['moved']} of {len(sp.stations)} stops moved, estimated "
                  f"transfers {t0_:.0f} -> {t1_:.0f} s ({t0_ / len(layout.bricks):.2f} -> "
                  f"{t1_ / len(layout.bricks):.2f} s a brick)", flush=True)
        if regions:
            print("\n".join(stops_by_region(plan, layout, sp, robot)), flush=True)
    print("  checked: place-move samples checked with FCL (4 per brick: the approach line; the joint transfers are "
          "not checked); collide: bricks whose place move still touches something built, a pallet or the vehicle; "
          "moved: colliding bricks the local repair moved to another (or a new) stop; plan s: wall time, cpu s: "
          "this process's CPU time (on a shared machine the wall time includes waiting); elim: stops the exact "
          "elimination dropped; repairs: LNS repairs tried (the work budget, options.site.optimise_repairs); "
          "region: re-plans of a whole region's stops (kbts.station_search.region_stations); capped: "
          "the search's time cap (optimise_seconds) was hit (then the stations depend on the machine); lifts: the "
          "masonry lift-per-day rule's lifts of the layout; x-lift: stops laying bricks of more than one lift; scope: "
          "how the stops keep the lifts (kbts.station_lifts): site (every brick of lift k before any of lift k + 1: "
          "x-lift at most the lifts less one, and the bound counts it, each lift's cover summed less one per "
          "boundary), wall (wall by wall), cone (the stops keep the supports; the schedule lays no brick on the "
          "day a lower-lift item it rests on was laid)")
    keys = sorted({k for v in phases.values() for k in v})
    print("  CPU seconds per phase (pallets_routes.*: its parts): " + ", ".join(keys))
    for name, v in phases.items():
        print(f"  {name:>13}: " + " ".join(f"{v.get(k, 0.0):6.1f}" for k in keys))


def _long_wall_doc(length: float) -> dict:
    d = json.loads((ROOT / "data" / "sites" / "plans" / "long-wall.json").read_text())
    mm = length * 1000.0
    d["walls"][0]["end"] = [mm, 0]
    d["site"]["boundary"] = [[-4000, -5000], [mm + 4000, -5000], [mm + 4000, 5000], [-4000, 5000]]
    d["site"]["reflectors"] = [[x, y, 500] for x in range(-3000, int(mm) + 3001, 10000) for y in (-4000, 4500)]
    return d


def _child_long_wall(length: float) -> None:
    """One long-wall plan in this (child) process: JSON line with the peak RSS."""
    import resource

    from kbts.catalog import Catalog
    from kbts.layout import layout_plan
    from kbts.reach import estimate_peak_memory, reach_pair_count
    from kbts.site import plan_site_work
    from kbts.spec import check_plan, parse_plan
    from kbts.stations import _candidates
    from motion.site_map import Footprint

    cat = Catalog.from_seed()
    robot = load_robot()
    plan = parse_plan(_long_wall_doc(length))
    check_plan(plan, cat)
    layout = layout_plan(plan, cat)
    before = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024
    b = layout.bricks
    cands = _candidates(plan, Footprint(robot.platform.length, robot.platform.width)).poses
    est = estimate_peak_memory(len(b), len(cands), reach_pair_count(robot.platform, cands,
                                                                    np.c_[b.x, b.y, b.z, b.yaw]))
    t0 = time.perf_counter()
    sp = plan_site_work(plan, layout, cat, robot, options={"optimise_seconds": 0.0, "collisions": "off"})
    dt = time.perf_counter() - t0
    peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024
    print(json.dumps({"length": length, "bricks": len(b), "stations": len(sp.stations), "bound": sp.lower_bound,
                      "time_s": dt, "peak_b": peak, "layout_b": before, "estimate_b": est}))


def bench_memory(lengths: list[float]) -> None:
    """Peak memory of site planning against wall length (issue 19 §2), each in its own process."""
    import subprocess

    print("site planning memory against wall length (one straight 1.05 m wall, reflectors every 10 m; "
          "search and arm collision check off): peak RSS of the whole process")
    print(f"{'length m':>8} {'bricks':>7} {'stops':>5} {'bound':>5} {'plan s':>7} {'peak MB':>8} {'layout MB':>9} "
          f"{'estimate MB':>11} {'peak MB/100 m':>13}")
    for length in lengths:
        out = subprocess.run([sys.executable, __file__, "--child-long-wall", str(length)], capture_output=True,
                             text=True, check=True, env={**__import__("os").environ, "PYTHONPATH": str(ROOT)})
        r = json.loads(out.stdout.strip().splitlines()[-1])
        mb = 1024 ** 2
        print(f"{length:>8.0f} {r['bricks']:>7} {r['stations']:>5} {r['bound']:>5} {r['time_s']:>7.1f} "
              f"{r['peak_b'] / mb:>8.0f} {r['layout_b'] / mb:>9.0f} {r['estimate_b'] / mb:>11.0f} "
              f"{100 * r['peak_b'] / mb / length:>13.1f}")
    print("  target: a 1 km wall plans with site under 2 GB, or is refused up front (site_too_large); "
          "before issue 19 §2: 0.9 GB at 150 m, 1.6 GB at 300 m, 4.2 GB at 600 m")


def bench_localization() -> None:
    robot = load_robot()
    mount = robot.sensors.laser.mount
    refl = np.array([[-5.0, -5.0], [25.0, -4.0], [24.0, 22.0], [-4.0, 21.0]])
    rng = np.random.default_rng(7)
    err, yerr, t = [], [], []
    for _ in range(2000):
        pose = (rng.uniform(0, 20), rng.uniform(0, 16), rng.uniform(-math.pi, math.pi))
        scan = simulate_scan(pose, refl, mount, range_std=0.001, bearing_std=robot.sensors.laser.bearing_noise_std,
                             rng=rng)
        t0 = time.perf_counter()
        est = localize(scan, refl, mount, range_std=0.001, bearing_std=robot.sensors.laser.bearing_noise_std)
        t.append(time.perf_counter() - t0)
        err.append(math.hypot(est.pose[0] - pose[0], est.pose[1] - pose[1]))
        yerr.append(abs(math.remainder(est.pose[2] - pose[2], 2 * math.pi)))
    print(f"localisation (4 reflectors, 1 mm range noise, {robot.sensors.laser.bearing_noise_std:.4f} rad bearing), "
          f"one sweep: position error p95 {np.percentile(err, 95) * 1e3:.2f} mm (target < 2 mm), median "
          f"{np.median(err) * 1e3:.2f} mm; yaw p95 {np.degrees(np.percentile(yerr, 95)):.3f} deg; "
          f"{np.median(t) * 1e3:.2f} ms per fix")
    bstd = robot.sensors.laser.bearing_noise_std
    for sweeps in (4,):
        errs = []
        for _ in range(1000):
            pose = (rng.uniform(0, 20), rng.uniform(0, 16), rng.uniform(-math.pi, math.pi))
            scans = [simulate_scan(pose, refl, mount, range_std=0.001, bearing_std=bstd, rng=rng) for _ in range(sweeps)]
            est = localize(average_scans(scans), refl, mount, range_std=0.001, bearing_std=bstd)
            errs.append(math.hypot(est.pose[0] - pose[0], est.pose[1] - pose[1]))
        print(f"localisation, {sweeps} sweeps averaged ({sweeps / robot.sensors.laser.scan_rate:.1f} s standing): "
              f"position error p95 {np.percentile(errs, 95) * 1e3:.2f} mm")
    refl3 = refl[:3]
    err3 = []
    for _ in range(1000):
        pose = (rng.uniform(0, 20), rng.uniform(0, 16), rng.uniform(-math.pi, math.pi))
        scan = simulate_scan(pose, refl3, mount, range_std=0.001, rng=rng,
                             bearing_std=robot.sensors.laser.bearing_noise_std)
        est = localize(scan, refl3, mount, range_std=0.001, bearing_std=robot.sensors.laser.bearing_noise_std)
        err3.append(math.hypot(est.pose[0] - pose[0], est.pose[1] - pose[1]))
    print(f"localisation (3 reflectors as in the paper): position error p95 {np.percentile(err3, 95) * 1e3:.2f} mm")


MERGE_CANDIDATES = 4  # candidates tried per pair of stops (those reaching the most of both stops' bricks)


def bench_merges(names: list[str]) -> None:
    """Section 5 of the module docstring: for each example site, every pair of stops (k, j) of
    the search's sequence is replaced by one new stop at each of ``MERGE_CANDIDATES`` candidates
    (those that reach the bricks only k or j reach, most of both stops' bricks first), at every
    place in the sequence."""
    from kbts.site_stops import choose_stops
    from kbts.station_levels import _latest_fit, _Levels
    from kbts.station_order import check_sequence

    robot = load_robot()
    print("merges of two stops anywhere in the search's sequence into one new stop (before the collision repair):")
    print(f"{'site':>13} {'stops':>5} {'pairs':>6} {'one reaches':>11} {'tries':>6} {'order ok':>8} {'pairs ok':>8} "
          f"{'access ok':>9} {'cpu s':>6}")
    for name in names:
        cat, plan, layout, ctx, sb = _example_context(name, robot)
        ch = choose_stops(ctx, sb)
        c0 = time.process_time()
        order, sets, lay, reach = [int(c) for c in ch.searched], ch.sets, sb.lay, ctx.reach
        n, k_n = len(lay.bricks), len(order)
        lv = _Levels(lay)
        allowed = np.ones((k_n, lv.items), bool)
        allowed[:, :n] = reach[order].toarray() > 0
        cur = np.full(n, -1)
        cnt = np.zeros((k_n, reach.shape[0]))
        for k, s_ in enumerate(sets):
            cur[s_] = k
            ind = np.zeros(n, np.float32)
            ind[s_] = 1.0
            cnt[k] = reach @ ind
        size = np.array([len(s_) for s_ in sets])
        full = cnt >= size[:, None] - 0.5
        one = sum(bool((full[k] & full[j]).any()) for k in range(k_n) for j in range(k + 1, k_n))
        tries, feas = 0, []
        for k in range(k_n):
            for j in range(k + 1, k_n):
                rest = np.delete(allowed, [k, j], axis=0)
                both = (cur == k) | (cur == j)
                need = both & ~rest[:, :n].any(axis=0)
                cands = np.flatnonzero(reach @ need.astype(np.float32) >= need.sum() - 0.5)
                cands = cands[np.argsort(-(cnt[k] + cnt[j])[cands], kind="stable")][:MERGE_CANDIDATES]
                for c in cands:
                    row = np.ones(lv.items, bool)
                    row[:n] = reach[int(c)].toarray().ravel() > 0
                    for p in range(k_n - 1):
                        tries += 1
                        if _latest_fit(lv, np.insert(rest, p, row, axis=0)) is not None:
                            feas.append((k, j, int(c), p))
        ok = 0
        for k, j, c, p in feas:
            seq = [o for i, o in enumerate(order) if i not in (k, j)]
            res, _, _ = check_sequence(lv, reach, ctx.cands.poses, ctx.ref, ctx.world_at, ctx.adm,
                                       seq[:p] + [c] + seq[p:])
            ok += res is not None
        print(f"{name:>13} {k_n:>5} {k_n * (k_n - 1) // 2:>6} {one:>11} {tries:>6} {len(feas):>8} "
              f"{len({(k, j) for k, j, _, _ in feas}):>8} {ok:>9} {time.process_time() - c0:>6.1f}", flush=True)
    print("  one reaches: pairs whose bricks one candidate reaches (ignoring the order); order ok: tries "
          "(pair, candidate, place) whose sequence lays every brick in the build order (reach and order only); "
          "pairs ok: the pairs among them; access ok: tries whose every stop is also free, connected to the open "
          "site and localising in the world it leaves (each such try would save a stop)")


CLIP = 3.0  # [m] the slices' bound keeps what a slice rests on this far beyond it in x (house: the two end slices then share no candidate; with all of it, 892)
BEAM = 30  # states kept per depth by the relaxation's forward beam search (x-slices of the house: 1, 8, 30 give 9, 9, 8)


def _beam_stops(sq, width: int, depth_max: int = 40):
    """Fewest stops a forward beam search finds for the relaxation ``sq``
    (:class:`kbts.station_exact._Sequences`): every state expanded by the ``width`` candidates
    laying the most, the ``width`` states with the most bricks standing kept. None if not within
    ``depth_max`` stops."""
    states = [np.zeros(sq.s_n, bool)]
    for depth in range(1, depth_max + 1):
        nxt: dict[bytes, np.ndarray] = {}
        for laid in states:
            news = sq.lay_all(laid)
            gain = news.sum(axis=1)
            for c in np.argsort(-gain, kind="stable")[:width]:
                if gain[c] > laid.sum():
                    nxt.setdefault(news[c].tobytes(), news[c])
        if not nxt:
            return None
        states = sorted(nxt.values(), key=lambda v: -int(v.sum()))[:width]
        if states[0].all():
            return depth
    return None


def bench_relaxation(names: list[str]) -> None:
    """Section 6 of the module docstring."""
    from kbts.layout_subset import subset_layout
    from kbts.site_stops import choose_stops
    from kbts.station_bounds import support_closure
    from kbts.station_bounds import cap_reach
    from kbts.station_slices import PACK_NODES, SLICE_NODES, slice_bound, slice_packing_bound, wall_slices
    from kbts.station_exact import _Sequences
    from kbts.station_order import _columns, _reduced_precedence
    from kbts.station_search import optimise_stations
    from kbts.stations import _plan_stations

    robot = load_robot()
    print("the station search with and without access (reach and build order only), and on slices of the site:")
    for name in names:
        cat, plan, layout, ctx, sb = _example_context(name, robot)
        c0 = time.process_time()
        ch = choose_stops(ctx, sb)
        c1 = time.process_time()
        lay, reach, poses = sb.lay, ctx.reach, ctx.cands.poses
        empty = (lambda laid: ctx.open_map)  # the vehicle drives through the walls

        def relaxed(lay_, reach_):
            tr: list = []
            g = _plan_stations(lay_, reach_, poses, ctx.ref, empty, trace=tr)
            best, _ = optimise_stations(lay_, reach_, poses, ctx.ref, empty, None, (*g, tr), 600.0, 0,
                                        max_repairs=ctx.opts.optimise_repairs)
            return len(best[0])

        free = relaxed(lay, reach)
        print(f"  {name:>13}: with access {len(ch.searched)} stops ({c1 - c0:.1f} s CPU), without access "
              f"{free} ({time.process_time() - c1:.1f} s CPU), lower bound {sb.lower} ({sb.bound_how})", flush=True)
        b = lay.bricks
        n = len(b)
        lo, hi = float(b.x.min()), float(b.x.max())
        mid = (lo + hi) / 2
        slices = [(f"x < {lo + 1:.1f} m", b.x < lo + 1.0, b.x < lo + 1.0 + CLIP),
                  (f"x > {hi - 1:.1f} m", b.x > hi - 1.0, b.x > hi - 1.0 - CLIP),
                  (f"x {mid - 0.75:.1f}-{mid + 0.75:.1f} m", np.abs(b.x - mid) < 0.75, np.abs(b.x - mid) < 0.75 + CLIP)]
        clipped = []
        for tag, m, clip in slices:
            c0 = time.process_time()
            clo = support_closure(lay, np.flatnonzero(m))
            keep = m.copy()
            keep[clo.indices[clo.indices < n]] = True
            clipped.append(keep & clip)
            lk = np.zeros(len(lay.lintels), bool)
            li = clo.indices[clo.indices >= n] - n
            lk[li[li < len(lay.lintels)]] = True
            cols = np.flatnonzero(keep)
            sub_reach = reach[:, cols].tocsr()
            got = relaxed(subset_layout(lay, keep, lk), sub_reach)
            a, _ = _columns(sub_reach.T.tocsr(), np.asarray(sub_reach.getnnz(axis=1)))
            before, after = _reduced_precedence(support_closure(lay, cols)[:, :n], cols)
            beam = _beam_stops(_Sequences(a, before, after), BEAM)
            print(f"  {'':>13}  slice {tag:>14}: {len(cols):>5} bricks with what they rest on, search {got}, "
                  f"beam {beam} ({time.process_time() - c0:.1f} s CPU)", flush=True)
        c0 = time.process_time()
        bound, how, parts = slice_bound(lay, reach, clipped, k_max=len(ch.searched),
                                        node_limit=SLICE_NODES)
        each = ", ".join(f"{slices[j][0]} {p}{'' if ok else '+'}" for j, p, ok in parts)
        c1 = time.process_time()
        caps = cap_reach(lay, reach, poses, ctx.ref, ctx.world_at, ctx.adm)
        walls = wall_slices(lay)
        packed, how_p, _ = slice_packing_bound(lay, reach, clipped + [m for _, m in walls], k_max=len(ch.searched),
                                               node_limit=PACK_NODES, singles=caps)
        print(f"  {'':>13}  slice bound (each slice with what it rests on within {CLIP:.0f} m, exact search, "
              f"{SLICE_NODES} nodes a slice; the slices no candidate reaches two of): {bound} = {each} ({c1 - c0:.1f} s CPU; '+': at least)", flush=True)
        print(f"  {'':>13}  the same slices, the walls' ({len(walls)}) and the caps packed: {packed} "
              f"({time.process_time() - c1:.1f} s CPU; the clipped slices {PACK_NODES} nodes each): {how_p}", flush=True)


WINDOW_NODES = 4000  # exact-search nodes per window of bench_windows (house, 3 stops: 25 of 26 proven impossible in 2-639)


def bench_windows(names: list[str], width: int) -> None:
    """Section 7 of the module docstring."""
    from kbts.site_stops import choose_stops
    from kbts.station_bounds import support_closure
    from kbts.station_exact import fewest_stops
    from kbts.station_levels import _Levels
    from kbts.station_order import _columns, _reduced_precedence, check_sequence

    robot = load_robot()
    print(f"windows of {width} consecutive stops laid by {width - 1} (reach and build order; then access):")
    for name in names:
        cat, plan, layout, ctx, sb = _example_context(name, robot)
        ch = choose_stops(ctx, sb)
        lay, n = sb.lay, len(sb.lay.bricks)
        seq = [int(c) for c in ch.searched]
        rt_all = ctx.reach.T.tocsr()
        full = np.asarray(ctx.reach.getnnz(axis=1))
        lv = _Levels(lay)
        tally = {"impossible": 0, "undecided": 0, "relaxed": 0, "passes": 0}
        c0 = time.process_time()
        for k in range(len(seq) - width + 1):
            rows = np.unique(np.concatenate([np.asarray(s_) for s_ in ch.sets[k:k + width]]))
            rows = rows[rows < n]
            a, keep = _columns(rt_all[rows], full)
            before, after = _reduced_precedence(support_closure(lay, rows)[:, :n], rows)
            got, sq, _ = fewest_stops(a, before, after, k_max=width - 1, node_limit=WINDOW_NODES)
            if sq is None:
                tally["impossible" if got > width - 1 else "undecided"] += 1
                continue
            tally["relaxed"] += 1
            new = seq[:k] + [int(keep[c]) for c in sq] + seq[k + width:]
            res, failed, bad = check_sequence(lv, ctx.reach, ctx.cands.poses, ctx.ref, ctx.world_at, ctx.adm, new)
            tally["passes"] += res is not None
            print(f"  {name:>13}: stops {k}-{k + width - 1} by {len(sq)} in the relaxation; "
                  + ("passes access" if res is not None else f"fails at stop {bad} ({len(failed)} bricks)"), flush=True)
        print(f"  {name:>13}: {len(seq)} stops, {len(seq) - width + 1} windows: {tally['impossible']} proven impossible, "
              f"{tally['undecided']} undecided ({WINDOW_NODES} nodes), {tally['relaxed']} with fewer stops in the "
              f"relaxation, {tally['passes']} of them passing access ({time.process_time() - c0:.1f} s CPU)", flush=True)


PASS_TOP_K = 20_000  # candidates the passes' unbuilding ranks (with a pass gate the default 300 can all be blocked)


def bench_passes(names: list[str], heights: list[list[float]], weights: list[float]) -> None:
    """Section 8 of the module docstring."""
    from dataclasses import replace

    import kbts.station_elimination as elim_mod
    import kbts.station_search as search_mod
    import kbts.stations as stations_mod
    from kbts.station_lifts import with_lift_scope, without_lifts
    from kbts.station_search import optimise_stations
    from kbts.stations import _plan_stations

    robot = load_robot()
    print("the search without access with the build in passes (site-wide height lines) and with rarity weights:")
    for name in names:
        cat, plan, layout, ctx, sb = _example_context(name, robot)
        poses = ctx.cands.poses
        free_world = (lambda laid: ctx.open_map)  # the vehicle drives through the walls
        cone = with_lift_scope(without_lifts(layout), "cone")
        nreach = np.asarray(ctx.reach.getnnz(axis=0), np.float64)

        def search(lay, weight=None, access=False, pool=None, top_k=300, localise=True, connect=True):
            world_at, adm = (ctx.world_at, ctx.adm if localise else None) if access else (free_world, None)
            planner = search_mod._plan_stations
            conn = {m: m.connected_to for m in (stations_mod, elim_mod)}
            if not connect:  # every free pose counts as connected to the open site
                for m in conn:
                    m.connected_to = lambda world, ref, p: np.ones(len(p), bool)

            def plan_(*a, **k):  # the search's repairs plan with the same weights and ranking
                k.setdefault("weight", weight)
                k.setdefault("top_k", top_k)
                return _plan_stations(*a, **k)
            c0 = time.process_time()
            tr: list = []
            try:
                g = plan_(lay, ctx.reach, poses, ctx.ref, world_at, admissible=adm, trace=tr, pool=pool)
                search_mod._plan_stations = plan_
                best, _ = optimise_stations(lay, ctx.reach, poses, ctx.ref, world_at, adm, (*g, tr), 900.0, 0,
                                            max_repairs=ctx.opts.optimise_repairs)
            except Exception as exc:  # (a pass line the vehicle cannot keep)
                return None, f"fails: {str(exc)[:80]}"
            finally:
                search_mod._plan_stations = planner
                for m, f in conn.items():
                    m.connected_to = f
            return best, f"greedy {len(g[0])}, search {len(best[0])} ({time.process_time() - c0:.1f} s CPU)"

        _, txt = search(cone)
        print(f"  {name:>13}: no passes: {txt}", flush=True)
        for tag, kw in (("with access", {}), ("the pose free and localising, not connected", {"connect": False}),
                        ("free and connected, not localising", {"localise": False})):
            _, txt = search(cone, access=True, **kw)
            print(f"  {name:>13}: {tag}: {txt}", flush=True)
        zt = layout.bricks.z + layout.bricks.height / 2
        for hs in heights:
            lift = 1 + sum((zt > h + 1e-6).astype(np.int64) for h in hs)
            lints = [replace(lt, lift=int(1 + sum(lt.z > h for h in hs))) for lt in layout.lintels]
            lay = with_lift_scope(replace(layout, bricks=replace(layout.bricks, lift=lift), lintels=lints), "site")
            _, txt = search(lay, top_k=PASS_TOP_K)
            print(f"  {name:>13}: passes at {', '.join(f'{h:.2f}' for h in hs)} m: {txt}", flush=True)
        best_w = None
        for a in weights:
            w = (nreach.mean() / np.maximum(nreach, 1)) ** a
            w /= w.mean()
            got, txt = search(cone, weight=w)
            print(f"  {name:>13}: weights a = {a:g}: {txt}", flush=True)
            if got is not None and (best_w is None or len(got[0]) < len(best_w[1][0])):
                best_w = (w, got, a)
        if best_w is None:
            continue
        w, relaxed, a = best_w
        _, txt = search(cone, weight=w, access=True)
        print(f"  {name:>13}: with access, weights a = {a:g}: {txt}", flush=True)
        pool = np.zeros(len(poses), bool)
        pool[list(relaxed[0])] = True
        _, txt = search(cone, access=True, pool=pool)
        print(f"  {name:>13}: with access, the relaxed plan's {len(relaxed[0])} stops as the pool: {txt}", flush=True)


def bench_gaps(names: list[str], ratios: list[float]) -> None:
    """Section 9 of the module docstring."""
    from kbts.site_stops import choose_stops
    from kbts.station_gaps import EntryGaps
    from kbts.station_search import optimise_stations
    from kbts.stations import _plan_stations

    robot = load_robot()
    print("the station search with access, without and with rule entry-gap (kbts.station_gaps):")
    for name in names:
        cat, plan, layout, ctx, sb = _example_context(name, robot)
        c0 = time.process_time()
        ch = choose_stops(ctx, sb)  # (the layout the planner keeps the lifts in: sb.lay)
        print(f"  {name:>13}: without the rule: greedy {ch.search['greedy_stations']}, search {len(ch.searched)} "
              f"({time.process_time() - c0:.1f} s CPU, with the bound and the stations' cycles)", flush=True)
        n = len(layout.bricks)
        poses = ctx.cands.poses
        for ratio in ratios:
            gaps = EntryGaps(plan, robot.platform.width, poses, ctx.ref, ctx.world_at(np.ones(n, bool)))
            if not gaps.rooms:
                print(f"  {name:>13}: no candidate stands in a room: the rule has nothing to do", flush=True)
                break
            gaps.ratio = ratio
            c0 = time.process_time()
            tr: list = []
            g = _plan_stations(sb.lay, ctx.reach, poses, ctx.ref, ctx.world_at, admissible=ctx.adm, trace=tr, gaps=gaps)
            opened = (gaps.opened, gaps.given_up)
            best, _ = optimise_stations(sb.lay, ctx.reach, poses, ctx.ref, ctx.world_at, ctx.adm, (*g, tr),
                                        ctx.opts.optimise_seconds, sb.lower, max_repairs=ctx.opts.optimise_repairs,
                                        gaps=gaps)
            print(f"  {name:>13}: with the rule (ratio {ratio:g}, boost {gaps.boost:g}): greedy {len(g[0])} "
                  f"(rooms opened {opened[0]}, given up {opened[1]}), search {len(best[0])} (openings in all "
                  f"{gaps.opened}, given up {gaps.given_up}; {time.process_time() - c0:.1f} s CPU)", flush=True)


def main() -> int:
    import argparse

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--only", default="routes,localisation,examples,memory",
                    help="comma list of: routes, localisation, examples, memory, merges (slow), relaxation (slow), "
                         "windows (slow), passes (slow), gaps (slow)")
    ap.add_argument("--sites", default="garden,room,house,crowded-yard")
    ap.add_argument("--regions", action="store_true",
                    help="examples: each stop's region (open site or room), bricks, lifts and heights")
    ap.add_argument("--window", type=int, default=3, help="windows: consecutive stops per window")
    ap.add_argument("--pass-heights", default="1.0;1.35", help="passes: height lines [m], ',' within a split, "
                    "';' between splits")
    ap.add_argument("--weights", default="0.25,0.5,1", help="passes: rarity weight exponents")
    ap.add_argument("--gap-ratios", default="1", help="gaps: the rule's trigger ratios")
    ap.add_argument("--lengths", default="75,150,300", help="long-wall lengths [m] for the memory run")
    ap.add_argument("--child-long-wall", type=float, help=argparse.SUPPRESS)
    args = ap.parse_args()
    if args.child_long_wall is not None:
        _child_long_wall(args.child_long_wall)
        return 0
    t0 = time.perf_counter()
    robot = load_robot()
    only = set(args.only.split(","))
    if "routes" in only:
        bench_routes(Footprint(robot.platform.length, robot.platform.width))
    if "localisation" in only:
        bench_localization()
    if "examples" in only:
        bench_examples(args.sites.split(","), regions=args.regions)
    if "merges" in only:
        bench_merges(args.sites.split(","))
    if "relaxation" in only:
        bench_relaxation(args.sites.split(","))
    if "windows" in only:
        bench_windows(args.sites.split(","), args.window)
    if "passes" in only:
        bench_passes(args.sites.split(","), [[float(v) for v in hs.split(",")] for hs in args.pass_heights.split(";") if hs],
                     [float(v) for v in args.weights.split(",") if v])
    if "gaps" in only:
        bench_gaps(args.sites.split(","), [float(v) for v in args.gap_ratios.split(",") if v])
    if "memory" in only:
        bench_memory([float(v) for v in args.lengths.split(",")])
    print(f"bench_site total {time.perf_counter() - t0:.1f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
