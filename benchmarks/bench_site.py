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

5.-12. The station search's experiments (``--only merges, relaxation, windows, passes, shares, reseats, timeindexed``;
   slow): :mod:`bench_site_search`.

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


def bench_examples(names: list[str], regions: bool = False, options: dict | None = None) -> None:
    """Issue 17's figures for each example site (data/sites/<name>.json): stations against the
    lower bound (and the greedy's), driving length, planning time, stops that localise,
    reflector posts proposed, collision checks, robot hours and days; ``options``: site options
    over the defaults (``--stops``)."""
    from kbts.site import SiteOptions, plan_site_work

    robot = load_robot()
    o = SiteOptions.from_dict(options)
    print(f"site plans (default site options: reflectors {o.reflector_mode}, {o.placement_tolerance * 1e3:.0f} mm placement "
          f"budget, laser noise of the robot {robot.sensors.laser.range_noise_std * 1e3:.0f} mm, {o.localise_sweeps} "
          f"sweeps; search: elimination, then {o.optimise_repairs} repairs (cap {o.optimise_seconds:.0f} s), bound MILP {o.bound_seconds:.0f} s; collisions {o.collisions}; stops {o.stops}):")
    print(f"{'site':>13} {'bricks':>6} {'stops':>5} {'greedy':>6} {'bound':>5} {'ratio':>5} {'bound by':>38} "
          f"{'drive m':>7} {'plan s':>6} {'cpu s':>6} {'localise':>8} {'posts':>5} {'checked':>7} {'collide':>7} "
          f"{'moved':>5} {'robot h':>7} {'days':>4} {'elim':>4} {'repairs':>7} {'region':>6} {'capped':>6} {'lifts':>5} {'x-lift':>6} "
          f"{'scope':>5}")
    phases = {}
    for name in names:
        site = json.loads((ROOT / "data" / "sites" / f"{name}.json").read_text())
        cat, plan, layout = _load((ROOT / "data" / "sites" / site["plans"][0]).resolve())
        t0, c0 = time.perf_counter(), time.process_time()
        sp = plan_site_work(plan, layout, cat, robot, options=options)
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


def main() -> int:
    import argparse

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--only", default="routes,localisation,examples,memory",
                    help="comma list of: routes, localisation, examples, memory, merges (slow), relaxation (slow), "
                         "windows (slow), passes (slow), shares (slow), reseats (slow), timeindexed (slow)")
    ap.add_argument("--sites", default="garden,room,house,crowded-yard")
    ap.add_argument("--stops", choices=("fewest", "fastest"), help="examples: the site option stops (default: its default)")
    ap.add_argument("--regions", action="store_true",
                    help="examples: each stop's region (open site or room), bricks, lifts and heights")
    ap.add_argument("--window", type=int, default=3, help="windows: consecutive stops per window")
    ap.add_argument("--pass-heights", default="1.0;1.35", help="passes: height lines [m], ',' within a split, "
                    "';' between splits")
    ap.add_argument("--weights", default="0.25,0.5,1", help="passes: rarity weight exponents")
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
        bench_examples(args.sites.split(","), regions=args.regions,
                       options={"stops": args.stops} if args.stops else None)
    if only & {"merges", "relaxation", "windows", "passes", "shares", "reseats", "timeindexed"}:
        from benchmarks.bench_site_search import (bench_merge_reseats, bench_merges, bench_passes, bench_relaxation,
                                                  bench_shares, bench_time_indexed, bench_windows)
    if "merges" in only:
        bench_merges(args.sites.split(","))
    if "relaxation" in only:
        bench_relaxation(args.sites.split(","))
    if "windows" in only:
        bench_windows(args.sites.split(","), args.window)
    if "passes" in only:
        bench_passes(args.sites.split(","), [[float(v) for v in hs.split(",")] for hs in args.pass_heights.split(";") if hs],
                     [float(v) for v in args.weights.split(",") if v])
    if "shares" in only:
        bench_shares(args.sites.split(","))
    if "reseats" in only:
        bench_merge_reseats(args.sites.split(","))
    if "timeindexed" in only:
        bench_time_indexed(args.sites.split(","))
    if "memory" in only:
        bench_memory([float(v) for v in args.lengths.split(",")])
    print(f"bench_site total {time.perf_counter() - t0:.1f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
