"""CPU of the route planner alone (issue 17: the ``pallets_routes.routes`` phase), on the
route problems an example site's plan poses, captured once and replayed.

    python benchmarks/bench_routes.py capture house [--out /tmp/wallbuilder_routes]
    python benchmarks/bench_routes.py replay house [--out /tmp/wallbuilder_routes] [--profile OUT.prof]

``capture`` runs ``benchmarks/bench_site_build.py``'s plan of the site with
:func:`motion.route.plan_route` wrapped: each call's world (objects, footprint, boundary,
bounds), ends and options and its answer (waypoints, length, method) are pickled to
``OUT/<site>.pkl``. ``replay`` plans every captured route again on a fresh map, prints the
CPU [s] (time.process_time) and the largest waypoint difference [m] from the captured answer
(0 when the planner's answers did not change). Not a test.

Measured (session 16, 2-core machine shared with two other helpers, single runs, noise a few
tenths; CPU s of the replay, integ16 -> s16-routecpu, every answer equal): house (28 routes)
8.0-8.6 -> 4.3-4.6, room (7) 1.5 -> 0.4. Steps: fcl's broad-phase callback as a plain function
that stops at the first hit with a light data object (8.2 -> 6.4); segment_free's memo and the
end/middle footprint rejection (-> 5.0); turns with nothing near skip their samples (rotation
checks 0.25 -> 0.20); the swept hull's prism without faces (-> 4.5). In the site plan
(``bench_site_build.py house``) ``pallets_routes.routes`` 7.6 -> 4.0 s, the dumps equal bit for bit.
"""
from __future__ import annotations

import argparse
import pickle
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))


def capture(name: str, out: Path, stops_cache: Path) -> None:
    import kbts.site_build as sb
    from benchmarks.bench_site_build import run

    orig = sb.plan_route
    calls = []

    def wrapped(world, a, pose, **kw):
        args = (list(world._given), world.footprint, world.boundary, world.bounds,
                np.asarray(a, float), np.asarray(pose, float), kw)
        try:
            r = orig(world, a, pose, **kw)
        except Exception as exc:  # noqa: BLE001 (recorded as the answer)
            calls.append((args, ("error", type(exc).__name__, str(exc))))
            raise
        calls.append((args, ("ok", np.asarray(r.points), float(r.length), r.method)))
        return r

    sb.plan_route = wrapped
    try:
        run(name, stops_cache)
    finally:
        sb.plan_route = orig
    out.mkdir(parents=True, exist_ok=True)
    (out / f"{name}.pkl").write_bytes(pickle.dumps(calls))
    print(f"{name}: {len(calls)} route calls captured -> {out / (name + '.pkl')}")


def replay(name: str, out: Path, profile: Path | None = None) -> float:
    from motion.route import plan_route
    from motion.site_map import SiteMap

    calls = pickle.loads((out / f"{name}.pkl").read_bytes())
    worst, cpu, mismatch = 0.0, 0.0, 0
    prof = None
    if profile:
        import cProfile

        prof = cProfile.Profile(time.process_time)
    for (objs, fp, boundary, bounds, a, pose, kw), want in calls:
        world = SiteMap(objs, fp, boundary, bounds)
        c0 = time.process_time()
        try:
            if prof:
                r = prof.runcall(plan_route, world, a, pose, **kw)
            else:
                r = plan_route(world, a, pose, **kw)
            got = ("ok", np.asarray(r.points), float(r.length), r.method)
        except Exception as exc:  # noqa: BLE001
            got = ("error", type(exc).__name__, str(exc))
        cpu += time.process_time() - c0
        if got[0] != want[0] or (got[0] == "ok" and (got[1].shape != want[1].shape or got[3] != want[3])):
            mismatch += 1
        elif got[0] == "ok":
            worst = max(worst, float(np.max(np.abs(got[1] - want[1]))), abs(got[2] - want[2]))
    if prof:
        prof.dump_stats(str(profile))
    print(f"{name}: {len(calls)} routes, CPU {cpu:.2f} s, largest difference {worst:.3g} m, "
          f"{mismatch} differing in shape/method/outcome")
    return cpu


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("mode", choices=("capture", "replay"))
    ap.add_argument("sites", help="comma-separated example sites (data/sites/<name>.json)")
    ap.add_argument("--out", type=Path, default=Path("/tmp/wallbuilder_routes"))
    ap.add_argument("--stops-cache", type=Path, default=Path("/tmp/wallbuilder_stops"))
    ap.add_argument("--profile", type=Path, help="cProfile stats of the replay (one site)")
    args = ap.parse_args()
    for name in args.sites.split(","):
        if args.mode == "capture":
            capture(name, args.out, args.stops_cache)
        else:
            replay(name, args.out, args.profile)
    return 0


if __name__ == "__main__":
    sys.exit(main())
