"""CPU of the site planner's phases after the stations are chosen (issue 17: schedule,
pallets_routes, transfer_check, collisions), without re-running the station search each time.

    python benchmarks/bench_site_build.py house [--stops-cache DIR] [--dump OUT.json] [--profile OUT.prof]

The first run of a site plans it in full and keeps :func:`kbts.site_stops.choose_stops`' answer
(the stops and the bound's record) in ``--stops-cache`` (default ``/tmp/wallbuilder_stops``);
later runs take the stops from there (the search is deterministic: the same stops), so the
phases measured are those that follow it. ``--dump`` writes the plan as
``benchmarks/site_plan_dump.py dump`` does (compare two with its ``compare``). Prints the CPU
[s] per phase (``phase_cpu_s``). Not a test: the cache is keyed by the site's name only, delete
it when the station search changes.

Measured (session 16, this 2-core machine loaded by five helpers: CPU s, main 90ed275 -> s16-cpubuild;
the plans' JSON dumps equal bit for bit, ``benchmarks/site_plan_dump.py compare --rtol 0 --atol 0``):

    house   schedule 30.9 -> 12.6, transfer_check 7.7 -> 5.8, pallets_routes 27.6 -> 27.3
            (pallets 12.5 -> 12.1, routes 9.2 -> 10.0, station_work 6.0 -> 5.2), collisions 3.1 -> 4.0
    room    schedule 4.6 -> 2.0, pallets_routes 2.8 -> 2.7
    garden  transfer_check 8.2 -> 6.9, schedule 0.7 -> 0.4
    crowded-yard  schedule 0.65 -> 0.23

(the schedule: the clearing estimate batched, motion.blend_clear.leg_floors; the transfer check:
RMRC's cheaper inner loop and the mortar pass built once per mount; single runs, a few tenths of a
second are the machine's noise.) Tried and left out: motion.blend.segment's samples gathered into
one array (np.array of ruckig's at_time tuples) rather than row by row: 6.2 -> 7.9 ms a segment,
slower.

Session 17 (issue 17, planning CPU; the machine loaded by five helpers, load average ~10 on its 2
cores, so single runs vary by a third: runs of main 553358f and s17-cpubuild taken in turn, each
pair in the same minutes; the dumps of garden, room, house and crowded yard equal bit for bit,
``compare --rtol 0 --atol 0``):

    house (four runs each, mean)  schedule 8.3 -> 4.0 (6.8-9.1 -> 3.3-5.0; the phase alone, best
            of 3: 9.3 -> 3.5), whole cached run 37.2 -> 32.2; pallets 9.4 -> 9.0 (it runs the shared
            clearing estimate for rule free-motion-rises-over-masonry: within the noise), the
            others unchanged within the noise (transfer_check 3.9 / 4.0, collisions 2.8 / 2.9,
            station_work 4.1 / 4.0, routes 3.2 / 2.6, reach 4.7 / 4.9)

(the schedule: motion.blend_clear.leg_floors weighs only the legs under masonry higher than
their higher end, the only ones motion.cycle_estimate.clearing_times times over it: 1585 of the
house's 32 793 legs, found by an overlap test of only the boxes higher than the leg's higher end;
its separating-axes test from sines and cosines taken once; the lift's profiles of a leg's three held heights in one batch,
motion.clear_lift; clearing_extras' answers kept per arm by a digest of its inputs: 155 of the
pallet spots' 629 asks are repeats.) Profile (house, the schedule alone, before): leg_floors 6.1 s
of 6.5 (keep table 1.5, circle test 1.4, separating axes 3.2); after: ~2.4 s, nearly all the cull
itself (the table of laid boxes higher than each leg's higher end, 15.6 M (leg, box) pairs, their
plan cull and overlap tests), the clearing motions' timing (_clear_over, 1585 legs) ~1 s.
"""
from __future__ import annotations

import argparse
import json
import pickle
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))


def run(name: str, cache: Path, dump_to: Path | None = None, profile: Path | None = None) -> dict:
    import kbts.site as site_mod
    from benchmarks.bench_site import _load
    from benchmarks.site_plan_dump import _plain
    from motion.robot import load_robot

    orig = site_mod.choose_stops
    path = cache / f"{name}.pkl"

    def choose(ctx, sb):
        if path.exists():
            choice, state = pickle.loads(path.read_bytes())
            for k, v in state.items():
                setattr(sb, k, ctx.layout if k == "lay" and v is None else v)
            return choice
        choice = orig(ctx, sb)
        state = {k: v for k, v in vars(sb).items() if k != "ctx"}
        state["lay"] = None if sb.lay is ctx.layout else sb.lay
        cache.mkdir(parents=True, exist_ok=True)
        path.write_bytes(pickle.dumps((choice, state)))
        return choice

    site_mod.choose_stops = choose
    try:
        site = json.loads((ROOT / "data" / "sites" / f"{name}.json").read_text())
        cat, plan, layout = _load((ROOT / "data" / "sites" / site["plans"][0]).resolve())
        robot = load_robot()
        c0 = time.process_time()
        if profile:
            import cProfile

            prof = cProfile.Profile(time.process_time)
            sp = prof.runcall(site_mod.plan_site_work, plan, layout, cat, robot)
            prof.dump_stats(str(profile))
        else:
            sp = site_mod.plan_site_work(plan, layout, cat, robot)
        cpu = time.process_time() - c0
    finally:
        site_mod.choose_stops = orig
    doc = sp.to_json()
    phases = doc["site_summary"].get("station_search", {}).pop("phase_cpu_s", None) or {}
    doc["site_summary"].get("station_search", {}).pop("phase_time_s", None)
    if dump_to is not None:
        for r in doc["routes"]:
            r.pop("planning_time_s")
        doc["_station_work"] = _plain(sp.station_work)
        doc["_warnings"] = list(sp.warnings)
        doc["_station_candidates"] = list(sp.station_candidates)
        dump_to.write_text(json.dumps(_plain(doc), indent=1, sort_keys=True))
    print(f"{name}: {len(sp.stations)} stops, CPU {cpu:.1f} s; phases (CPU s): "
          + ", ".join(f"{k} {v}" for k, v in sorted(phases.items())))
    return phases


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("sites", help="comma-separated example sites (data/sites/<name>.json)")
    ap.add_argument("--stops-cache", type=Path, default=Path("/tmp/wallbuilder_stops"))
    ap.add_argument("--dump", type=Path, help="write the plan here (one site; site_plan_dump's form)")
    ap.add_argument("--profile", type=Path, help="write cProfile stats (CPU clock) here (one site)")
    args = ap.parse_args()
    for name in args.sites.split(","):
        run(name, args.stops_cache, args.dump, args.profile)
    return 0


if __name__ == "__main__":
    sys.exit(main())
