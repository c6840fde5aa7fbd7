"""The paper's finding, reproduced (issue 22): the structure vibrates at high accelerations.

The arm's transmissions are compliant with backlash (``data/robots/construction-robot.yaml``,
``arm.joints[*].transmission``; :mod:`sim.transmission`), the encoders sit on the motors, so
faster, harder moves wind the transmissions up and leave the structure ringing where no encoder
sees it. This benchmark runs the first ``BENCH_PAPER_BRICKS`` bricks of
``data/walls/garden-wall.json`` (default drives, the default technology rules otherwise) with
every arm joint's acceleration and jerk limit and the linear phases' acceleration and jerk
scaled by ``s``, for the S-curve and the trapezoid joint transfers, and prints per run:

- arm positioning error [mm] over the placement's settle window: max (worst sample) and final,
  and its dynamic part (the vibration: the worst distance of the window's samples from where it
  ends; the static part, homing zeros and gravity sag times the linkage, does not depend on the
  acceleration and hides it in the max),
- path error [mm] on the linear phases (max) and its dynamic part (each line's deviation
  vectors against their median: the line's static offset removed),
- the transmissions' wind-up on the transfers [mm] (tool point against the forward kinematics of
  the motor sides, each transfer's median removed): the structure's deflection under the
  accelerations, which no encoder sees,
- the mean cycle time [s] and the transfer profile; and once, the trajectory method the
  controller ran per phase (its contour-buffer program's spans).

Then, at the same cycle time, the S-curve's errors against the trapezoid's (linear
interpolation of the S-curve sweep at each trapezoid run's cycle time). ``s = 1`` is the
robot description and the default rules: the 0.2 mm / 1 mm goals must hold there.

Also: the converters' speed deviation against payload (KEB vector control, LS-600 V/f; the
theta1 move of tests/sim/test_drives.py), which grows with the payload for the LS-600 only.
Bounded to a few minutes on the shared 2-core machine (``BENCH_PAPER_SCALES`` to change).
"""
from __future__ import annotations

import copy
import json
import logging
import os
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from kbts.catalog import Catalog  # noqa: E402
from kbts.spec import parse_plan  # noqa: E402
from motion.cartesian import CartesianLimits  # noqa: E402
from motion.robot import load_robot, parse_robot  # noqa: E402
from sim.run import SimOptions, simulate_plan  # noqa: E402

BRICKS = int(os.environ.get("BENCH_PAPER_BRICKS", "3"))
SCALES = [float(s) for s in os.environ.get("BENCH_PAPER_SCALES", "0.5,1,2,3").split(",")]
PAYLOADS = (0.0, 12.5, 25.0)  # [kg] for the converters' speed deviation
ARM_GOAL_MM, PATH_GOAL_MM = 0.2, 1.0
RULES_ACC, RULES_JERK = 0.5, CartesianLimits().j  # [m/s^2], [m/s^3] the default rules' linear phases


def scaled_robot(robot, s: float):
    """The robot description with every arm joint's a_max and j_max times ``s``."""
    doc = copy.deepcopy(robot.raw)
    for j in doc["arm"]["joints"]:
        j["a_max"] = float(j["a_max"]) * s
        j["j_max"] = float(j["j_max"]) * s
    return parse_robot(doc, source=robot.source)


def run(robot, plan, s: float, profile: str) -> dict:
    lin = CartesianLimits(a=RULES_ACC * s, j=RULES_JERK * s)
    opts = SimOptions(max_bricks=BRICKS, seed=0, range_noise=0.001,
                      # the paper compares point-to-point transfer profiles: blended transfers
                      # (the default rule) are jerk-limited whatever the profile says
                      params={"transfer_method": "ptp", "transfer_profile": profile,
                              "linear": CartesianLimits(v=0.10, a=lin.a, j=lin.j),
                              "retract": CartesianLimits(v=0.20, a=lin.a, j=lin.j)})
    doc = simulate_plan(plan, Catalog.from_seed(), scaled_robot(robot, s), opts)
    ae = doc["arm_positioning_error_mm"]
    return {"s": s, "profile": profile, "placed": doc["bricks_placed"], "arm_max": ae["max"],
            "arm_final": ae["final_max"], "arm_dyn": ae["dynamic_max"], "path": doc["path_error_mm"]["max"],
            "path_dyn": doc["path_error_mm"]["dynamic_max"], "windup": doc["transfer_windup_mm"]["max"],
            "cycle": doc["cycle_time_s"]["mean"], "faults": [f["kind"] for f in doc["faults"]],
            "methods": {k: v["method"] for k, v in doc["cycle_phases"].items()}}


def converters(robot) -> None:
    sys.path.insert(0, str(ROOT / "tests" / "sim"))
    from test_drives import _move  # the test's move: theta1 0.8 rad, trapezoid

    print("converters: rms speed deviation [mrad/s] of a theta1 0.8 rad move against payload (all axes on the preset)")
    for preset in ("keb", "ls600"):
        devs = [_move(robot, preset, payload=m)[3] * 1e3 for m in PAYLOADS]
        cells = "  ".join(f"{m:4.1f} kg {d:6.3f}" for m, d in zip(PAYLOADS, devs))
        print(f"  {preset:6s} {cells}   (x{devs[-1] / devs[0]:.2f} from 0 to {PAYLOADS[-1]:.0f} kg)")


def main() -> int:
    logging.disable(logging.WARNING)  # the runs' fault logs (a sweep point may fault: it is printed)
    robot = load_robot()
    plan = parse_plan(json.loads((ROOT / "data" / "walls" / "garden-wall.json").read_text()))
    t = time.perf_counter()
    rows = []
    print(f"acceleration sweep, garden-wall.json first {BRICKS} bricks (joint a/j limits and linear a/j x s):")
    print(f"  {'s':>4} {'profile':9} {'placed':>6} {'arm max':>8} {'arm final':>9} {'arm dyn':>8} {'path max':>8} "
          f"{'path dyn':>8} {'windup':>7} {'cycle s':>8}   [mm; dyn = without the static offset]")
    for s in SCALES:
        for profile in ("scurve", "trapezoid"):
            r = run(robot, plan, s, profile)
            rows.append(r)
            flag = "" if r["arm_max"] <= ARM_GOAL_MM and r["path"] <= PATH_GOAL_MM else "  (over a goal)"
            print(f"  {s:4.2f} {profile:9} {r['placed']:6d} {r['arm_max']:8.3f} {r['arm_final']:9.3f} "
                  f"{r['arm_dyn']:8.4f} {r['path']:8.3f} {r['path_dyn']:8.3f} {r['windup']:7.3f} "
                  f"{r['cycle']:8.2f}{flag}"
                  f"{'  faults ' + str(r['faults']) if r['faults'] else ''}")
    sc = sorted((r for r in rows if r["profile"] == "scurve" and r["placed"]), key=lambda r: r["cycle"])
    print("at the same cycle time (S-curve interpolated at each trapezoid run's cycle time):")
    ct = np.array([r["cycle"] for r in sc])
    for r in (r for r in rows if r["profile"] == "trapezoid" and r["placed"]):
        if not ct[0] <= r["cycle"] <= ct[-1]:
            print(f"  trapezoid s {r['s']:.2f}: cycle {r['cycle']:.2f} s outside the S-curve sweep's range")
            continue
        a, ad, p, pd = (float(np.interp(r["cycle"], ct, [x[k] for x in sc]))
                        for k in ("arm_max", "arm_dyn", "path", "path_dyn"))
        print(f"  cycle {r['cycle']:.2f} s: arm max trapezoid {r['arm_max']:.3f} vs S-curve {a:.3f} mm "
              f"(dynamic {r['arm_dyn']:.4f} vs {ad:.4f}), path trapezoid {r['path']:.3f} vs S-curve {p:.3f} mm "
              f"(dynamic {r['path_dyn']:.3f} vs {pd:.3f})")
    for profile in ("scurve", "trapezoid"):
        sw = sorted((r for r in rows if r["profile"] == profile and r["placed"]), key=lambda r: r["s"])
        if len(sw) > 1:
            print(f"  {profile}: from s {sw[0]['s']:.2f} to {sw[-1]['s']:.2f} arm dynamic {sw[0]['arm_dyn']:.4f} -> "
                  f"{sw[-1]['arm_dyn']:.4f} mm, path dynamic {sw[0]['path_dyn']:.3f} -> {sw[-1]['path_dyn']:.3f} mm, "
                  f"transfer wind-up {sw[0]['windup']:.3f} -> {sw[-1]['windup']:.3f} mm")
    if rows:
        print("methods the controller ran per phase:", ", ".join(f"{k} {v}" for k, v in rows[0]["methods"].items()))
    base = [r for r in rows if r["s"] == 1.0 and r["profile"] == "scurve"]
    if base:
        b = base[0]
        print(f"default rules (s = 1, S-curve): arm {b['arm_max']:.3f} mm (goal <= {ARM_GOAL_MM}), path "
              f"{b['path']:.3f} mm (goal <= {PATH_GOAL_MM})")
    converters(robot)
    print(f"{time.perf_counter() - t:.0f} s wall; load average {os.getloadavg()[0]:.1f} (2 cores shared)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
