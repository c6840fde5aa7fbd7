"""Site plans of real CAD exports (issue 17 on real input), run as
``python benchmarks/bench_real_sites.py [--files a.ifc,b.dxf] [--storeys] [--site-option unreachable=crew]``.

The files are the public exports of ``../shared/realworld/cad/`` (see its SOURCES.md; skipped
when absent). Each file (each storey with ``--storeys``: the vehicle stands on the storey's floor,
``site.floor`` from its slab, :mod:`kbts.site_floor`; before session 11 it stood on the site's
ground and an upper storey was out of its reach) is imported, laid out and planned with the
default site options and no reflectors but the posts the planner proposes, as a site engineer
would run ``wallbuilder plan FILE --site``. Printed per file: the outcome (stations against the
lower bound, or the error's code and message), reflector posts proposed, stops whose program
localisation passes (the program counts the pallets in the beam), arm collisions left, the
floor's level, bricks left for the crew (``--site-option unreachable=crew``) by reason (no stop
reaches it, no free pallet spot, the arm touches the masonry from every stop tried, resting on
those: :mod:`kbts.site_crew`), and the CPU time of the whole plan. Target: every file with masonry in reach plans its site, every
stop localises, under 60 s of CPU.
"""
from __future__ import annotations

import argparse
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
REAL = ROOT.parent / "shared" / "realworld" / "cad"
FILES = ["bs43_wall-with-opening-and-window.ifc", "ios_revit2011_wall1.ifc", "xbim_SampleHouse.ifc",
         "IfcOpenHouse_IFC4.ifc", "webifc_AC20-FZK-Haus.ifc", "ios_acad2010_walls.ifc", "raytracer_floorplan.dxf",
         "webifc_duplex.ifc"]


def plan_one(path: Path, catalog, robot, storey: str | None, site_options: dict | None = None) -> dict:
    from kbts.errors import KbtsError
    from kbts.importers import read_plan_file
    from kbts.pipeline import run_plan
    from kbts.spec import check_plan, parse_plan
    from motion.errors import WallbuilderError

    c0 = time.process_time()
    try:
        opts = {"storeys": [storey]} if storey else {}
        res = read_plan_file(path, catalog=catalog, **opts)
        plan = parse_plan(res.plan)
        check_plan(plan, catalog)
        doc = run_plan(plan, catalog, robot, site_options=site_options).document
    except (KbtsError, WallbuilderError) as exc:
        return {"outcome": f"refused ({getattr(exc, 'code', type(exc).__name__)}): {str(exc)[:110]}",
                "cpu_s": time.process_time() - c0}
    locs = [t for t in doc["program"] if t["task"] == "localize"]
    summ = doc["site_summary"]
    arm = summ.get("arm_collision", {})
    left = arm.get("bricks_colliding", "?") if isinstance(arm, dict) else "?"
    floor = (doc.get("floor") or {}).get("z", 0.0)
    crew = doc.get("unreachable_bricks", [])
    why: dict[str, int] = {}
    for c in crew:
        key = c["why"].split(" placing")[0].split(" within")[0]
        why[key] = why.get(key, 0) + 1
    return {"outcome": f"{len(doc['stations'])} stations (bound {summ.get('lower_bound', '?')}), "
                       f"arm collisions left: {left}, floor {floor:.2f} m"
                       + (f", {len(crew)} bricks for the crew (" + "; ".join(f"{v} {k}" for k, v in why.items()) + ")"
                          if crew else ""),
            "posts": len(doc.get("reflector_posts", [])), "localising": f"{sum(t['ok'] for t in locs)}/{len(locs)}",
            "bricks": len(doc["bricks"]), "cpu_s": time.process_time() - c0}


def storeys_of(path: Path, catalog) -> list[str | None]:
    from kbts.importers import read_plan_file

    res = read_plan_file(path, catalog=catalog)
    names = sorted({w.get("storey") for w in res.plan.get("walls", []) if w.get("storey")})
    return names or [None]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--files", default=",".join(FILES))
    ap.add_argument("--storeys", action="store_true", help="plan each storey on its own")
    ap.add_argument("--site-option", action="append", default=[], metavar="NAME=VALUE",
                    help="a site planner option (e.g. unreachable=crew); repeatable")
    args = ap.parse_args()
    if not REAL.is_dir():
        print(f"no real CAD files at {REAL}: skipped")
        return
    from kbts.catalog import Catalog
    from motion.robot import load_robot

    catalog, robot = Catalog.from_seed(), load_robot()
    site_opts = {}
    for kv in args.site_option:
        k, _, v = kv.partition("=")
        site_opts[k] = int(v) if v.isdigit() else (float(v) if v.replace(".", "", 1).isdigit() else v)
    print(f"{'file':40s} {'storey':14s} {'bricks':>6s} {'posts':>5s} {'localise':>8s} {'cpu [s]':>8s}  outcome")
    for name in args.files.split(","):
        path = REAL / name
        if not path.exists():
            print(f"{name:40s} (not there)")
            continue
        for storey in (storeys_of(path, catalog) if args.storeys else [None]):
            r = plan_one(path, catalog, robot, storey, site_opts or None)
            print(f"{name:40s} {str(storey or '-'):14s} {r.get('bricks', '-')!s:>6s} {r.get('posts', '-')!s:>5s} "
                  f"{r.get('localising', '-'):>8s} {r['cpu_s']:8.1f}  {r['outcome']}", flush=True)


if __name__ == "__main__":
    main()
