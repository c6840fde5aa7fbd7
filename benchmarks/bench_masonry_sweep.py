"""A property sweep of the masonry over random plans (issue 15 "Measured"): the trade's rules
over N seeded random plans, and how many plans keep perpend laps under EN 1996-1-1 8.1.4.

Plans: straight, L and T walls 1-6 m long, 0-2 openings (doors and windows), bonds stretcher,
English, Flemish, header and one-and-a-half-brick English, UK bricks (seeded; the same seed
gives the same plans). Per plan the independent checks of ``tests/kbts/test_layout_invariants``
(no overlaps across walls, nothing in an opening, supports, no piece under the minimum cut, every
lap under EN warned with its figure); with ``--program K`` the first K laid plans are also
planned for the robot and every program task checked to come after what it rests on (slow:
seconds per plan). Prints the count of plans failing each rule, the plans (and perpends) with
laps under EN, the cuts and the layout time. ``--save``/``--before`` as in bench_masonry.py.
Run: ``PYTHONPATH=$PWD .venv/bin/python benchmarks/bench_masonry_sweep.py [-n 200] [--program 10]
[--only p091,p124]``; with ``--only`` the totals (and a ``--save``) count only the plans named.
"""
from __future__ import annotations

import json
import random
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "tests" / "kbts"))

from test_layout_invariants import (EN_LAP, catalog, check_cuts, check_en_laps_warned,  # noqa: E402
                                    check_no_intrusion, check_no_overlap, check_supported)

from kbts.errors import WallbuilderError  # noqa: E402
from kbts.laps import measure_laps  # noqa: E402
from kbts.layout import layout_plan  # noqa: E402
from kbts.spec import check_plan, parse_plan  # noqa: E402

UK = "uk-215x102.5x65"
BONDS = (("stretcher", 102.5), ("english", 215), ("flemish", 215), ("header", 215), ("english", 327.5))


def _openings(rng: random.Random, length: float, height: float, prefix: str) -> list[dict]:
    out, pos = [], 250.0 + rng.random() * 400
    for i in range(rng.randint(0, 2)):
        width = round(rng.uniform(400, 1200), 1)
        off = round(pos + rng.uniform(0, 900), 1)
        if off + width > length - 250:
            break
        door = rng.random() < 0.4
        sill = 0.0 if door else round(rng.uniform(150, 900), 1)
        head_max = height - 300
        if head_max < sill + 300:
            break
        head = round(rng.uniform(sill + 300, head_max), 1)
        o = {"id": f"{prefix}{i}", "kind": "door" if door else "window", "offset": off, "width": width,
             "head": head}
        if not door:
            o["sill"] = sill
        out.append(o)
        pos = off + width + 250
    return out


def random_plan(rng: random.Random) -> dict:
    bond, t = BONDS[rng.randrange(len(BONDS))]
    shape = rng.choice(("single", "single", "L", "T"))
    L = round(rng.uniform(1000, 6000), 1)
    H = round(rng.uniform(600, 2400), 1)
    walls = [{"id": "A", "start": [0, 0], "end": [L, 0], "height": H, "openings": _openings(rng, L, H, "A")}]
    if shape == "L":
        B = round(rng.uniform(1000, 4000), 1)
        walls.append({"id": "B", "start": [0, 0], "end": [0, B], "height": H, "openings": _openings(rng, B, H, "B")})
    elif shape == "T":
        x = round(rng.uniform(0.3, 0.7) * L, 1)
        B = round(rng.uniform(1000, 3000), 1)
        walls.append({"id": "S", "start": [x, 0], "end": [x, B], "height": H, "openings": []})
    return {"units": "mm", "defaults": {"brick": UK, "mortar": "m4", "bond": bond, "thickness": t,
                                        "bed_joint": 10, "head_joint": 10, "head_joint_tolerance": 2},
            "walls": walls}


CHECKS = (("overlap", check_no_overlap), ("intrusion", check_no_intrusion),
          ("support", lambda p, lay: check_supported(p, lay, warned=True)), ("min_cut", check_cuts),
          ("unwarned_lap", check_en_laps_warned))


def _program_ok(plan, layout_doc) -> bool | None:
    from kbts.pipeline import run_plan
    from motion.robot import load_robot
    from tests.kbts.support_order import support_violations

    try:
        o = run_plan(plan, catalog(), robot=load_robot())
    except WallbuilderError:
        return None
    return not support_violations(o.layout, o.program)


def main(argv: list[str] | None = None) -> int:
    import argparse

    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("-n", type=int, default=200, help="plans (default 200)")
    ap.add_argument("--seed", type=int, default=15)
    ap.add_argument("--program", type=int, default=0, help="plan the first K laid plans for the robot too")
    ap.add_argument("--save", help="write the per-plan figures to this JSON file")
    ap.add_argument("--before", help="print before -> after against a --save file")
    ap.add_argument("--only", help="lay only these plans (comma-separated keys, e.g. p091,p124; the others are "
                                   "still drawn so that every key names the same plan as in a full sweep)")
    args = ap.parse_args(argv)
    only = set(args.only.split(",")) if args.only else None
    rng = random.Random(args.seed)
    fails = {name: [] for name, _ in CHECKS}
    fails["program"] = []
    per: dict[str, dict] = {}
    refused = 0
    t_lay = t_cpu = 0.0
    programs = 0
    for i in range(args.n):
        doc = random_plan(rng)
        key = f"p{i:03d}"
        if only is not None and key not in only:
            continue
        plan = parse_plan(doc)
        try:
            check_plan(plan, catalog())
            t0, c0 = time.perf_counter(), time.process_time()
            lay = layout_plan(plan, catalog())
            t_lay += time.perf_counter() - t0
            cpu = time.process_time() - c0
            t_cpu += cpu
        except WallbuilderError as exc:
            refused += 1
            per[key] = {"refused": exc.code}
            continue
        for name, fn in CHECKS:
            try:
                fn(plan, lay)
            except AssertionError as exc:
                fails[name].append((key, str(exc)[:120]))
        rep = measure_laps(lay.bricks, lay.lintels, 0.010)
        short = int(np.sum(rep.lap < EN_LAP - 1e-6))
        per[key] = {"short": short, "cuts": lay.quantities["cuts"]["count"], "bricks": len(lay.bricks),
                    "min_lap_mm": round(float(rep.min) * 1e3, 1) if np.isfinite(rep.min) else None,
                    "bond": doc["defaults"]["bond"], "t": doc["defaults"]["thickness"], "cpu_s": round(cpu, 3)}
        if programs < args.program and lay.lintels:
            programs += 1
            ok = _program_ok(plan, doc)
            if ok is False:
                fails["program"].append((key, "a task before its support"))
    laid = [v for v in per.values() if "short" in v]
    before = json.loads(Path(args.before).read_text()) if args.before else None

    if only is not None:
        for key in sorted(per):
            v, b = per[key], (before or {}).get(key, {})
            was = (f"short {b.get('short')} cuts {b.get('cuts')} least lap {b.get('min_lap_mm')} mm -> "
                   if b else "")
            print(f"{key} {v.get('bond', '')}-{v.get('t', 0):g}: {was}short {v.get('short')} cuts {v.get('cuts')} "
                  f"least lap {v.get('min_lap_mm')} mm, {v.get('cpu_s')} CPU s" if "short" in v else
                  f"{key}: refused {v['refused']}")
        before = None  # the totals of a full sweep do not compare with a few plans'

    def fig(name, value):
        if before is None or name not in before.get("_totals", {}):
            return f"{value}"
        return f"{before['_totals'][name]} -> {value}"
    tot = {"plans": args.n, "refused": refused, "plans_short": sum(v["short"] > 0 for v in laid),
           "laps_short": sum(v["short"] for v in laid), "cuts": sum(v["cuts"] for v in laid),
           "bricks": sum(v["bricks"] for v in laid), "layout_s": round(t_lay, 1), "layout_cpu_s": round(t_cpu, 1),
           "programs_checked": programs}
    tot.update({f"fail_{k}": len(v) for k, v in fails.items()})
    for k in ("plans", "refused", "bricks", "cuts", "plans_short", "laps_short", "layout_s", "layout_cpu_s",
              "programs_checked") + \
            tuple(f"fail_{k}" for k in fails):
        print(f"{k:<18} {fig(k, tot[k])}")
    for k, v in fails.items():
        for key, msg in v[:5]:
            print(f"  {k}: {key}: {msg}")
    by_bond: dict[str, list] = {}
    for v in laid:
        by_bond.setdefault(f"{v['bond']}-{v['t']:g}", []).append(v["short"] > 0)
    print("plans with laps under EN per bond: " + ", ".join(f"{b} {sum(x)}/{len(x)}" for b, x in sorted(by_bond.items())))
    if args.save:
        Path(args.save).write_text(json.dumps({"_totals": tot, **per}, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
