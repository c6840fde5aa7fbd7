"""Placement accuracy on every example site (issue 17 §2's target), run as
``python benchmarks/bench_placement_sites.py [--sites garden,room,house,crowded-yard]
[--bricks-per-station N] [--seed S] [--range-noise M]``.

Each example site (``data/sites/<name>.json``) is planned as ``wallbuilder simulate`` plans it
(:func:`kbts.pipeline.run_plan` with the robot, default site options) and its program simulated
(:func:`sim.execute.run_simulation`) with the first ``N`` bricks of every station (default 2),
the robot description's laser noise unless ``--range-noise`` is given. Printed per site:
placement error p95 / max (target p95 <= 2 mm), the arm's positioning error (max), the path
error (max), the gripper's offset at the pick (mean / max), the localisation error at the stops
(the fix each stop's bricks are placed from: the last of its set-up; position mean / max and the
yaw error's max, also as the millimetres it makes at the arm's reach), and the planned GDOP of
the stops (max, against the plan's limit). Then per site the dynamic parts of the arm and path
errors (without their static offsets: what vibration and tracking add to the homing zeros and
the sag) and how many bricks miss the arm's 0.2 mm target. Then how far the held brick turns between the
pallet slot and the wall, and the localisation's share of the placement error: a fix off by t
moves the pick and the place alike, so the brick lands off by only 2 |sin(turn / 2)| |t|. Then the stations whose bricks are worst, with their
figures, to find out why a site misses the target.

The per-stop localisation errors come from wrapping ``sim.execute.phases.station.localise`` in
this process (the simulation document keeps them as one list without the station): the wrapper
only reads the estimate and the true pose after the original has run.
"""
from __future__ import annotations

import argparse
import json
import math
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

REACH = 2.0  # [m] a typical distance from the vehicle's centre to a placed brick: the yaw error's lever
ARM_TARGET_MM = 0.2  # the arm's positioning error target (issue 18; the paper's 0.2 mm)


def _record_localisations(store: list):
    """Wrap the station set-up's localisation so that each fix is kept with its station:
    (station, position error [m], yaw error [rad]). Returns the undo."""
    import sim.execute.phases.station as st

    orig = st.localise

    def localise(ex, stop):
        ok = orig(ex, stop)
        if ok:
            true = ex.rig.plant.d.qpos[ex.rig.sim.base_qpos]
            est = ex.belief
            store.append((stop.station, float(math.hypot(est[0] - true[0], est[1] - true[1])),
                          abs(math.remainder(float(est[2] - true[2]), 2 * math.pi))))
        return ok

    st.localise = localise
    return lambda: setattr(st, "localise", orig)


def run_site(name: str, per_station: int, seed: int, range_noise: float | None, params: dict | None = None) -> dict:
    from kbts.catalog import Catalog
    from kbts.pipeline import run_plan
    from kbts.spec import check_plan, parse_plan
    from motion.robot import load_robot
    from sim.execute import SimOptions, run_simulation

    site = json.loads((ROOT / "data" / "sites" / f"{name}.json").read_text())
    path = (ROOT / "data" / "sites" / site["plans"][0]).resolve()
    cat = Catalog.from_seed()
    plan = parse_plan(json.loads(path.read_text()))
    check_plan(plan, cat)
    robot = load_robot()
    c0 = time.process_time()
    out = run_plan(plan, cat, robot=robot)
    c_plan = time.process_time() - c0
    fixes: list = []
    undo = _record_localisations(fixes)
    try:
        c0 = time.process_time()
        res = run_simulation(out.program, robot, SimOptions(bricks_per_station=per_station, seed=seed,
                                                            range_noise=range_noise, params=params or {}))
        c_sim = time.process_time() - c0
    finally:
        undo()
    doc = res.document
    sp = out.site
    gdop = {s.id: d.get("gdop") for s, d in zip(sp.stations, sp.localisation)}
    last: dict[str, tuple] = {}
    for sid, e, y in fixes:  # the last fix of a stop's set-up is the one its bricks are placed from
        last[sid] = (e, y)
    per: dict[str, list] = {}
    for r in doc["bricks"]:
        per.setdefault(r.get("station"), []).append(r)
    placed = [r for r in doc["bricks"] if r.get("placed")]
    err = np.array([r["error_mm"] for r in placed], float)
    grip = np.array([r["grip_offset_mm"] for r in placed if r.get("grip_offset_mm") is not None], float)
    le = np.array([v[0] for v in last.values()], float) * 1e3
    ly = np.array([v[1] for v in last.values()], float)
    # the held brick turns by theta between the pallet slot and the wall (placed yaw - slot yaw);
    # a fix off by t (translation) puts the brick off by |(I - R(theta)) t| = 2 |sin(theta/2)| |t|
    # (the same error at the pick cancels the rest): the localisation's share of each placement
    from kbts.program import Pick as PickTask

    slot_yaw = {t.brick: float(t.pose[3]) for t in out.program.tasks if isinstance(t, PickTask)}
    turn, pred = [], []
    for r in placed:
        th = math.remainder(float(r["pose"][3]) - slot_yaw[r["id"]], 2 * math.pi)
        turn.append(abs(math.degrees(th)))
        pred.append(2 * abs(math.sin(th / 2)) * last.get(r.get("station"), (math.nan,))[0] * 1e3)
    rows = []
    for sid, rs in per.items():
        e = [r["error_mm"] for r in rs if r.get("placed")]
        if not e:
            continue
        fx = last.get(sid, (math.nan, math.nan))
        rows.append((max(e), sid, len(e), fx[0] * 1e3, fx[1] * 1e3, gdop.get(sid),
                     float(np.mean([r.get("grip_offset_mm") or 0.0 for r in rs if r.get("placed")])),
                     max(r.get("arm_error_mm") or 0.0 for r in rs if r.get("placed"))))
    rows.sort(reverse=True)
    return {"name": name, "stations": len(sp.stations), "placed": len(placed), "planned": doc["bricks_planned"],
            "p95": float(np.percentile(err, 95)) if len(err) else math.nan, "max": float(err.max()) if len(err) else math.nan,
            "arm": doc["arm_positioning_error_mm"]["max"], "path": doc["path_error_mm"]["max"],
            "arm_dyn": doc["arm_positioning_error_mm"]["dynamic_max"], "path_dyn": doc["path_error_mm"]["dynamic_max"],
            "arm_over": sum(1 for r in placed if (r.get("arm_error_mm") or 0.0) > ARM_TARGET_MM),
            "grip_mean": float(grip.mean()) if len(grip) else math.nan,
            "grip_max": float(grip.max()) if len(grip) else math.nan,
            "loc_mean": float(le.mean()) if len(le) else math.nan, "loc_max": float(le.max()) if len(le) else math.nan,
            "yaw_max_mrad": float(ly.max() * 1e3) if len(ly) else math.nan,
            "gdop_max": max((g for g in gdop.values() if g is not None), default=math.nan),
            "turn_mean_deg": float(np.mean(turn)) if turn else math.nan,
            "turn_far": float(np.mean(np.array(turn) > 90.0)) if turn else math.nan,
            "loc_share_mm": float(np.nanmean(pred)) if pred else math.nan, "err_mean": float(err.mean()) if len(err) else math.nan,
            "gdop_limit": sp.gdop_limit, "faults": len(doc["faults"]), "cpu_plan": c_plan, "cpu_sim": c_sim,
            "worst": rows[:6]}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sites", default="garden,room,house,crowded-yard")
    ap.add_argument("--bricks-per-station", type=int, default=2)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--range-noise", type=float, default=None, help="laser range noise std [m] (default: the robot's)")
    ap.add_argument("--param", action="append", default=[], help="a what-if cycle parameter NAME=VALUE "
                    "(sim SimOptions.params, e.g. symmetric_brick=false); repeatable")
    a = ap.parse_args()
    params = {}
    for kv in a.param:
        k, v = kv.split("=", 1)
        params[k] = {"true": True, "false": False}.get(v.lower(), None) if v.lower() in ("true", "false") else float(v)
    from motion.robot import load_robot

    lz = load_robot().sensors.laser
    noise = lz.range_noise_std if a.range_noise is None else a.range_noise
    print(f"placement on the example sites: {a.bricks_per_station} brick(s) per station, seed {a.seed}, laser range "
          f"noise {noise * 1e3:.1f} mm, bearing {math.degrees(lz.bearing_noise_std):.2f} deg; target placement p95 <= 2 mm"
          + (f"; what-if {params}" if params else ""))
    print(f"{'site':>13} {'stops':>5} {'placed':>9} {'p95 mm':>6} {'max mm':>6} {'arm mm':>6} {'path mm':>7} "
          f"{'grip mean/max':>13} {'loc mean/max mm':>15} {'yaw max mrad':>12} {'gdop max/lim':>12} {'faults':>6} "
          f"{'cpu plan/sim s':>14}")
    results = []
    for name in a.sites.split(","):
        r = run_site(name, a.bricks_per_station, a.seed, a.range_noise, params)
        results.append(r)
        lim = r["gdop_limit"]
        print(f"{name:>13} {r['stations']:>5} {r['placed']:>4}/{r['planned']:<4} {r['p95']:>6.2f} {r['max']:>6.2f} "
              f"{r['arm']:>6.3f} {r['path']:>7.3f} {r['grip_mean']:>6.2f}/{r['grip_max']:<6.2f} "
              f"{r['loc_mean']:>7.2f}/{r['loc_max']:<7.2f} {r['yaw_max_mrad']:>12.3f} "
              f"{r['gdop_max']:>5.2f}/{(lim if lim is not None else math.nan):<6.2f} {r['faults']:>6} "
              f"{r['cpu_plan']:>6.0f}/{r['cpu_sim']:<7.0f}", flush=True)
    print(f"{'site':>13} {'arm dyn max mm':>14} {f'arm > {ARM_TARGET_MM} mm':>12} {'path dyn max mm':>15}")
    for r in results:
        print(f"{r['name']:>13} {r['arm_dyn']:>14.3f} {r['arm_over']:>12} {r['path_dyn']:>15.3f}")
    print("  dyn: without the static offset (arm: the settle window's spread about its end; path: each line's spread "
          "about its median); arm > target: placed bricks whose arm error exceeds the target")
    print(f"{'site':>13} {'turn mean deg':>13} {'turned > 90 deg':>15} {'loc share mean mm':>17} {'placement mean mm':>17}")
    for r in results:
        print(f"{r['name']:>13} {r['turn_mean_deg']:>13.1f} {r['turn_far']:>15.2f} {r['loc_share_mm']:>17.2f} "
              f"{r['err_mean']:>17.2f}")
    print("  turn: how far the held brick turns between its pallet slot and the wall (placed yaw - slot yaw); loc share: "
          "2 |sin(turn/2)| x the stop's fix position error, what the localisation alone puts into the placement (an "
          "error the pick and the place share cancels but for the turn)")
    print("  loc: the position error of the fix each stop's bricks are placed from (its set-up's last); yaw max: "
          f"its heading error (x {REACH:.0f} m of reach = {REACH:.0f} mm per mrad at the brick); grip: the gripper's "
          "offset from the slot at the pick; gdop: the planned stops' GDOP (at arrival, walls as built then)")
    for r in results:
        print(f"  {r['name']}: worst stations (max placement mm, bricks, loc mm, yaw mrad, planned gdop, grip mean mm, "
              "arm max mm):")
        for w in r["worst"]:
            g = "-" if w[5] is None else f"{w[5]:.2f}"
            print(f"    {w[1]:>5} {w[0]:6.2f} {w[2]:3d} {w[3]:6.2f} {w[4]:6.3f} {g:>6} {w[6]:6.2f} {w[7]:6.3f}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
