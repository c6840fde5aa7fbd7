"""Dump an example site's plan document to JSON, or compare two dumps field by field (floats
within a tolerance), to show a refactor or a speed-up leaves the site plan as it was.

    python benchmarks/site_plan_dump.py dump house /tmp/house.json [--profile /tmp/house.prof]  # prints CPU s, phases
    python benchmarks/site_plan_dump.py compare /tmp/a.json /tmp/b.json [--rtol 1e-9 --atol 1e-9]

The dump is ``SitePlan.to_json()`` plus each stop's mount and laying order
(``SitePlan.station_work``) and the collision figures; the timings (``phase_time_s``, ``phase_cpu_s``,
each route's ``planning_time_s``) are kept under ``_timing`` and never compared.
"""
from __future__ import annotations

import argparse
import json
import math
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))


def _plain(v):
    """JSON-able form of dataclasses, numpy values and tuples (for the station work)."""
    import dataclasses

    import numpy as np

    if dataclasses.is_dataclass(v) and not isinstance(v, type):
        return {f.name: _plain(getattr(v, f.name)) for f in dataclasses.fields(v)}
    if isinstance(v, dict):
        return {str(k): _plain(x) for k, x in v.items()}
    if isinstance(v, (list, tuple)):
        return [_plain(x) for x in v]
    if isinstance(v, np.ndarray):
        return _plain(v.tolist())
    if isinstance(v, np.generic):
        return v.item()
    if isinstance(v, float) and not math.isfinite(v):
        return repr(v)
    return v if isinstance(v, (str, int, float, bool)) or v is None else repr(v)


def dump(name: str, out: Path, profile: Path | None = None) -> None:
    from benchmarks.bench_site import _load
    from kbts.site import plan_site_work
    from motion.robot import load_robot

    site = json.loads((ROOT / "data" / "sites" / f"{name}.json").read_text())
    cat, plan, layout = _load((ROOT / "data" / "sites" / site["plans"][0]).resolve())
    robot = load_robot()
    t0, c0 = time.perf_counter(), time.process_time()
    if profile:
        import cProfile

        prof = cProfile.Profile(time.process_time)
        sp = prof.runcall(plan_site_work, plan, layout, cat, robot)
        prof.dump_stats(str(profile))
    else:
        sp = plan_site_work(plan, layout, cat, robot)
    wall, cpu = time.perf_counter() - t0, time.process_time() - c0
    doc = sp.to_json()
    timing = {"cpu_s": cpu, "wall_s": wall,
              "phase_time_s": doc["site_summary"].get("station_search", {}).pop("phase_time_s", None),
              "phase_cpu_s": doc["site_summary"].get("station_search", {}).pop("phase_cpu_s", None),
              "route_planning_time_s": [r.pop("planning_time_s") for r in doc["routes"]],
              # (the build-order bound's own CPU figure: a timing, not part of the plan)
              "build_order_bound_cpu_s": (doc["site_summary"].get("station_search", {}).get("build_order_bound")
                                          or {}).pop("cpu_s", None)}
    doc["_station_work"] = _plain(sp.station_work)
    doc["_warnings"] = list(sp.warnings)
    doc["_station_candidates"] = list(sp.station_candidates)
    doc["_timing"] = timing
    out.write_text(json.dumps(_plain(doc), indent=1, sort_keys=True))
    print(f"{name}: {len(sp.stations)} stops, CPU {cpu:.1f} s, wall {wall:.1f} s, phases (CPU s) {timing['phase_cpu_s']}")


def compare(a, b, rtol: float, atol: float, path: str = "", diffs: list | None = None) -> list:
    """Paths where ``a`` and ``b`` differ (floats within rtol/atol)."""
    diffs = [] if diffs is None else diffs
    if path == "._timing":
        return diffs
    if isinstance(a, bool) or isinstance(b, bool) or not (isinstance(a, (int, float)) and isinstance(b, (int, float))):
        if type(a) is not type(b):
            diffs.append(f"{path}: {type(a).__name__} {a!r:.80} != {type(b).__name__} {b!r:.80}")
        elif isinstance(a, dict):
            for k in sorted(set(a) | set(b)):
                if k not in a or k not in b:
                    diffs.append(f"{path}.{k}: only in {'b' if k not in a else 'a'}")
                else:
                    compare(a[k], b[k], rtol, atol, f"{path}.{k}", diffs)
        elif isinstance(a, list):
            if len(a) != len(b):
                diffs.append(f"{path}: length {len(a)} != {len(b)}")
            for k, (x, y) in enumerate(zip(a, b)):
                compare(x, y, rtol, atol, f"{path}[{k}]", diffs)
        elif a != b:
            diffs.append(f"{path}: {a!r:.80} != {b!r:.80}")
    elif not math.isclose(a, b, rel_tol=rtol, abs_tol=atol):
        diffs.append(f"{path}: {a!r} != {b!r}")
    return diffs


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="cmd", required=True)
    d = sub.add_parser("dump")
    d.add_argument("site")
    d.add_argument("out", type=Path)
    d.add_argument("--profile", type=Path, help="write cProfile stats (CPU clock) here")
    c = sub.add_parser("compare")
    c.add_argument("a", type=Path)
    c.add_argument("b", type=Path)
    c.add_argument("--rtol", type=float, default=1e-9)
    c.add_argument("--atol", type=float, default=1e-9)
    args = ap.parse_args()
    if args.cmd == "dump":
        dump(args.site, args.out, args.profile)
        return 0
    diffs = compare(json.loads(args.a.read_text()), json.loads(args.b.read_text()), args.rtol, args.atol)
    for line in diffs[:50]:
        print(line)
    print(f"{len(diffs)} difference(s)" + (" (first 50 shown)" if len(diffs) > 50 else ""))
    return 1 if diffs else 0


if __name__ == "__main__":
    sys.exit(main())
