"""Batch scale benchmark (issue 7 §4): 100 generated sites through ``wallbuilder batch``.

Generates 100 small sites (seeded: straight walls of 0.7-1.8 m, 1-3 courses, some with a
corner), runs them with the local engine on this machine's cores, and prints sites per hour,
the peak RSS per worker (bounded memory) and failures. ``BATCH_SITES`` and
``BATCH_SIMULATE=0`` (plan only) change the run. The anchor is the target itself: all sites
finish, none lost, memory flat across the run (peak RSS of the last tenth of the sites within
1.25x of the first tenth's).
"""
from __future__ import annotations

import json
import os
import random
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
N_SITES = int(os.environ.get("BATCH_SITES", "100"))
SIMULATE = os.environ.get("BATCH_SIMULATE", "1") == "1"
WORKERS = int(os.environ.get("BATCH_WORKERS", str(os.cpu_count() or 2)))


def make_sites(folder: Path, n: int, seed: int = 7) -> list[Path]:
    """``n`` small site files with their plans in ``folder``."""
    rng = random.Random(seed)
    module = 0.225  # [m] brick + head joint, UK format
    course = 0.075  # [m]
    sites = []
    for i in range(n):
        bricks = rng.randint(3, 8)
        length = bricks * module - 0.010
        height = rng.randint(1, 3) * course
        walls = [{"id": "A", "start": [0, 0], "end": [round(length * 1000, 1), 0], "height": round(height * 1000, 1),
                  "thickness": 102.5}]
        if rng.random() < 0.3:
            side = rng.randint(3, 5) * module - 0.010
            walls.append({"id": "B", "start": [round(length * 1000, 1), 0],
                          "end": [round(length * 1000, 1), round(side * 1000, 1)],
                          "height": round(height * 1000, 1), "thickness": 102.5})
        plan = {"schema": "wallbuilder/plan@1", "name": f"generated {i:03d}", "units": "mm",
                "defaults": {"brick": "uk-215x102.5x65", "mortar": "m4", "bond": "stretcher",
                             "bed_joint": 10, "head_joint": 10, "head_joint_tolerance": 2},
                "site": {"boundary": [[-4000, -4000], [7000, -4000], [7000, 5000], [-4000, 5000]],
                         "reflectors": [[-3500, -3500, 500], [6500, -3500, 500], [1500, 4500, 500]]},
                "walls": walls, "pallets": "auto"}
        plan_path = folder / f"plan-{i:03d}.json"
        plan_path.write_text(json.dumps(plan))
        site = {"schema": "wallbuilder/site@1", "name": f"gen-{i:03d}", "plans": [plan_path.name],
                "robot": str(ROOT / "data" / "robots" / "construction-robot.yaml"),
                "options": {"seed": i, "simulate": SIMULATE, "speed_scale": rng.choice([0.7, 0.85, 1.0])}}
        site_path = folder / f"site-{i:03d}.json"
        site_path.write_text(json.dumps(site))
        sites.append(site_path)
    return sites


def main() -> int:
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        sites = make_sites(folder, N_SITES)
        out = folder / "out"
        t0 = time.perf_counter()
        proc = subprocess.run([sys.executable, "-c", "from service.cli import main; main()", "batch",
                               *map(str, sites), "--workers", str(WORKERS), "--out", str(out)],
                              cwd=ROOT, capture_output=True, text=True, env={**os.environ, "COLUMNS": "160"})
        wall = time.perf_counter() - t0
        if not (out / "summary.json").is_file():
            print(proc.stdout[-3000:], proc.stderr[-3000:])
            return 1
        rows = json.loads((out / "summary.json").read_text())["sites"]
    ok = [r for r in rows if r.get("status") == "succeeded"]
    failed = [r for r in rows if r.get("status") != "succeeded"]
    rss = [r["peak_rss_mb"] for r in sorted(ok, key=lambda r: r["key"]) if r.get("peak_rss_mb")]
    tenth = max(1, len(rss) // 10)
    first, last = (max(rss[:tenth]), max(rss[-tenth:])) if rss else (float("nan"), float("nan"))
    bricks = sum(r.get("bricks_placed") or r.get("bricks_planned") or 0 for r in ok)
    print(f"sites: {len(rows)} run, {len(ok)} succeeded, {len(failed)} failed, {N_SITES - len(rows)} lost "
          f"({'with' if SIMULATE else 'without'} simulation, {WORKERS} workers)")
    print(f"wall time: {wall:.1f} s  ->  {len(ok) / wall * 3600:,.0f} sites/hour, {bricks} bricks")
    print(f"peak RSS per worker [MiB]: max {max(rss) if rss else float('nan'):.0f}, first tenth {first:.0f}, "
          f"last tenth {last:.0f}  (ratio last/first {last / first:.2f}; target <= 1.25)")
    for r in failed[:5]:
        print(f"  failed {r['key']}: {r.get('error')}")
    return 0 if not failed and len(rows) == N_SITES else 1


if __name__ == "__main__":
    sys.exit(main())
