"""The station phases of site planning alone (:mod:`kbts.site` §2-4: candidates, reach, reflectors,
the greedy stops, the bound, the search, station-shortest-cycles), without pallets, routes, schedule
or checks: CPU per phase, and a dump of the chosen stops to compare before/after a speed-up.

    python benchmarks/bench_station_phases.py house [--dump /tmp/house_stops.json] [--profile /tmp/h.prof]
    python benchmarks/bench_station_phases.py compare /tmp/a.json /tmp/b.json

The dump holds each stop's candidate index and pose, its bricks (build order), the lintels it sets,
the search's own stops and figures (timings left out): two dumps equal means the same stations.

Measured (session 17, the house: 28 stops then, 29 on every machine since the stable sorts of
session 19, 27 since the region re-plans go round the groups, session 20: :mod:`kbts.station_search`;
bound 13; CPU s per phase, the commit before the session's speed-ups -> after, three interleaved
pairs of runs on a 2-core machine loaded 4-5x, so each figure varies by +-30 % from run to run and the ratios to the untouched unbuilding
(``_plan_stations``, same code in both) are the steadier measure):
optimise 39.9 / 31.9 / 27.2 -> 29.7 / 19.1 / 26.0 (its ratio to the unbuilding's 3.40 -> 2.85,
-16 %); in it the elimination 15.9 / 12.7 / 11.5 -> 9.5 / 6.4 / 8.9 (ratio 1.38 -> 0.94, -32 %;
new worlds checked 996 -> 757, reach counts 674 -> 459), the build-order bound 3.9 / 2.8 / 2.6 ->
2.5 / 1.9 / 2.3 (-19 %; the same 29,860 search nodes). The other phases are not this module's
and did not change. Garden, room, house and crowded yard: the same dumps before and after.
"""
from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))


def run(name: str, dump: Path | None, profile: Path | None) -> dict:
    from benchmarks.bench_site import _load
    from kbts.site_context import site_context, site_world
    from kbts.site_floor import plan_on_floor, resolve_floor
    from kbts.site_options import SiteOptions
    from kbts.site_stops import choose_stops, stop_bound
    from motion.robot import load_robot

    site = json.loads((ROOT / "data" / "sites" / f"{name}.json").read_text())
    cat, plan, layout = _load((ROOT / "data" / "sites" / site["plans"][0]).resolve())
    robot = load_robot()
    opts = SiteOptions.from_dict(None).for_plan(plan)
    floor = resolve_floor(plan)
    plan = plan_on_floor(plan, floor)
    robot = robot.on_floor(floor.z) if floor.z else robot

    def go():
        ctx = site_world(plan, layout, cat, robot, opts, None, None)
        site_context(ctx)
        sb = stop_bound(ctx)
        return ctx, sb, choose_stops(ctx, sb)

    c0 = time.process_time()
    if profile:
        import cProfile

        prof = cProfile.Profile(time.process_time)
        ctx, sb, ch = prof.runcall(go)
        prof.dump_stats(str(profile))
    else:
        ctx, sb, ch = go()
    cpu = time.process_time() - c0
    poses = ctx.cands.poses
    doc = {"seq": [int(c) for c in ch.seq], "poses": [[float(v) for v in poses[c]] for c in ch.seq],
           "sets": [[int(i) for i in s] for s in ch.sets],
           "lintel_at": {str(k): [int(i) for i in v] for k, v in sorted(ch.lintel_at.items())},
           "searched": ch.searched, "lower": int(sb.lower), "bound_how": sb.bound_how,
           "search": json.loads(json.dumps(ch.search, default=str))}
    phases = {k: round(v, 2) for k, v in ctx.phase_cpu.items()}
    print(f"{name}: {len(ch.seq)} stops (bound {sb.lower}), CPU {cpu:.1f} s, phases (CPU s) {phases}", flush=True)
    if dump:
        dump.write_text(json.dumps(doc, indent=0, sort_keys=True))
    return doc


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("site")
    ap.add_argument("rest", nargs="*")
    ap.add_argument("--dump", type=Path)
    ap.add_argument("--profile", type=Path)
    a = ap.parse_args()
    if a.site == "compare":
        x, y = (json.loads(Path(p).read_text()) for p in a.rest)
        same = {k: x[k] == y[k] for k in x if k != "search"}
        print("same stations" if all(same.values()) else f"DIFFER: {[k for k, v in same.items() if not v]}")
        sys.exit(0 if all(same.values()) else 1)
    run(a.site, a.dump, a.profile)


if __name__ == "__main__":
    main()
