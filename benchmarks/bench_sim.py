"""Simulation benchmark (issue 5 section 6), bounded to about 1-2 minutes.

Prints, side by side in one process:

1. per-tick wall time of our loop (the control core's 1 kHz tick + the MuJoCo plant: drives,
   sensors, one mj_step; the compiled tick of motion/control/fast.py) against MuJoCo stepping
   the same model alone (``mj_step`` with ``nstep``, no controller), both during a brick
   cycle; ratio (target <= 2.0); and the Python tick beside it;
2. the whole job on ``data/walls/garden-wall.json`` (keb preset, default gains, 1 mm laser
   range noise; homing, station set-up and the first ``BRICKS`` bricks): simulated seconds per
   wall-clock second (target >= 50), arm_positioning_error_mm.max (<= 0.2),
   path_error_mm.max (<= 1.0), placement_error_mm.p95 (<= 2.0), bricks per hour;
3. per-step cost with 1,000 placed bricks against 10 (target ratio <= 1.2);
4. the converters: speed deviation of ls600 (V/f) and keb (vector control) on the same move
   (figs. 7/8; against payload: benchmarks/bench_paper.py).

The machine is shared (2 cores, often loaded 3-8): per-tick figures are CPU time of this thread
(``time.thread_time``), the minimum of several interleaved repeats; the whole-job realtime
factor is wall time, so it also shows the load (printed at the end).
"""
from __future__ import annotations

import json
import os
import sys
import time
from pathlib import Path

import mujoco
import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from kbts.catalog import Catalog  # noqa: E402
from kbts.spec import parse_plan  # noqa: E402
from motion.control import MotionController, control_spec_from_robot  # noqa: E402
from motion.robot import load_robot  # noqa: E402
from sim.model import Scene, build_model  # noqa: E402
from sim.plant import MujocoPlant  # noqa: E402
from sim.run import SimOptions, simulate_plan  # noqa: E402

BRICKS = int(os.environ.get("BENCH_SIM_BRICKS", "12"))


CLOCK = time.thread_time  # CPU time of this thread: robust to the shared machine's load


def _min_time(fn, n: int, repeats: int = 5) -> float:
    """Best CPU time per item [s] of ``fn(n)`` over ``repeats`` runs."""
    best = float("inf")
    for _ in range(repeats):
        t = CLOCK()
        fn(n)
        best = min(best, (CLOCK() - t) / n)
    return best


def per_tick(robot, native: bool = True) -> tuple[float, float]:
    """(our loop, bare mj_step) per tick [s] during a brick-cycle-like arm move; ``native``:
    the compiled tick (motion.control.fast) or the Python tick for every period."""
    from motion.pickplace import brick_cycle

    os.environ["WALLBUILDER_NATIVE_TICK"] = "1" if native else "0"
    spec = control_spec_from_robot(robot)
    sim = build_model(robot, Scene(reflectors=np.array([[-4, -4, 0.5], [7, -4, 0.5], [0, 4.5, 0.5]])))
    plant = MujocoPlant(sim, spec, drive="keb", encoder_offsets=False)
    mc = MotionController(spec, plant)
    os.environ.pop("WALLBUILDER_NATIVE_TICK")
    if mc.native != native:
        raise SystemExit(f"the compiled tick is {'missing' if native else 'on'}: build the package (make install)")
    arm = robot.arm
    cyc = brick_cycle(arm, arm.brick_tool_pose(-0.3, 1.2, 0.25, 0.0), arm.brick_tool_pose(1.6, 0.4, 0.1, 0.3),
                      start_q=mc.reference("arm"))
    mc.load_trajectory("arm", cyc)
    mc.start("arm")
    m, d = sim.model, sim.data
    ours, bare = [], []
    n = 2000
    for _ in range(5):  # interleaved: the same load conditions for both
        t = CLOCK()
        mc.run(n * spec.period)
        ours.append((CLOCK() - t) / n)
        saved = mujoco.MjData(m)
        mujoco.mj_copyData(saved, m, d)
        t = CLOCK()
        mujoco.mj_step(m, d, nstep=n)
        bare.append((CLOCK() - t) / n)
        mujoco.mj_copyData(d, m, saved)  # back to where the controller left it
    if mc.faults:
        print("  (per-tick run had faults:", [f.code for f in mc.faults], ")")
    return min(ours), min(bare)


class _NullPlant:
    """The plant interface doing nothing: isolates the control core's own cost per tick."""

    def __init__(self, spec, q0) -> None:
        self.axis_layout = tuple((g.name, g.n) for g in spec.groups)
        self.period = spec.period
        self._q = np.array(q0, dtype=float)
        self._sw = np.zeros((len(self._q), 2), dtype=bool)
        self.time = 0.0

    def read_all_encoders(self):
        return self._q

    def read_all_limit_switches(self):
        return self._sw

    def write_all_commands(self, u):
        pass

    def step(self):
        pass

    read_inclinometers = read_laser = read_encoders = read_limit_switches = write_commands = None


def split(robot) -> tuple[float, float]:
    """(control core tick with a null plant, our plant's overhead over bare mj_step incl. the
    encoder and switch reads) per tick [s]."""
    spec = control_spec_from_robot(robot)
    sim = build_model(robot, Scene())
    plant = MujocoPlant(sim, spec, drive="keb", encoder_offsets=False)
    mc0 = MotionController(spec, _NullPlant(spec, plant.read_all_encoders().copy()))  # no native step
    core = _min_time(lambda n: mc0.run(n * spec.period), 2000)
    m, d = sim.model, sim.data
    saved = mujoco.MjData(m)
    mujoco.mj_copyData(saved, m, d)

    def ours(n):
        mujoco.mj_copyData(d, m, saved)
        for _ in range(n):
            plant.read_all_encoders()
            plant.read_all_limit_switches()
            plant.write_all_commands(plant.u)
            plant.step()

    def bare(n):
        mujoco.mj_copyData(d, m, saved)
        mujoco.mj_step(m, d, nstep=n)

    return core, _min_time(ours, 2000) - _min_time(bare, 2000)


def wall_growth(robot) -> tuple[float, float, int]:
    """(per-step cost with 10 placed bricks, with 1000) [s] and the recompiles it took; both
    timed from the same dynamic state (the arm at rest, drives holding)."""
    sim = build_model(robot, Scene())
    spec = control_spec_from_robot(robot)
    MujocoPlant(sim, spec, drive="keb", encoder_offsets=False)  # drives installed
    size = (0.215, 0.1025, 0.065)
    d0 = sim.data
    state = (d0.qpos.copy(), d0.qvel.copy(), d0.act.copy())

    def place(k0, k1):
        for k in range(k0, k1):
            c, r = k % 40, k // 40
            sim.place_static((0.225 * c, 3.0, 0.0425 + 0.075 * r, 0.0), size)
        sim.flush()

    def step(n):
        d = sim.data
        d.qpos[:], d.qvel[:], d.act[:] = state
        mujoco.mj_step(sim.model, d, nstep=n)

    place(0, 10)
    t10 = _min_time(step, 1000, repeats=7)
    place(10, 1000)
    t1000 = _min_time(step, 1000, repeats=7)
    return t10, t1000, sim.recompiles


def drives(robot) -> tuple[float, float]:
    sys.path.insert(0, str(ROOT / "tests" / "sim"))
    from test_drives import _move  # the test's move: theta1 0.8 rad, trapezoid

    return _move(robot, "keb")[3], _move(robot, "ls600")[3]


def _job(robot, plan, over: dict) -> None:
    """The garden wall's first BRICKS bricks with the cycle parameters ``over`` overridden."""
    opts = SimOptions(drive="keb", range_noise=0.001, max_bricks=BRICKS, seed=0, params=over)
    t, c = time.perf_counter(), CLOCK()
    doc = simulate_plan(plan, Catalog.from_seed(), robot, opts)
    wall, cpu = time.perf_counter() - t, CLOCK() - c
    print(f"garden-wall.json, keb, 1 mm range noise, first {doc['bricks_planned']} bricks "
          f"(placed {doc['bricks_placed']}; homing and station set-up included):")
    print(f"  simulated {doc['sim_time_s']:.0f} s in {doc['wall_time_s']:.1f} s wall: realtime factor "
          f"{doc['realtime_factor']:.1f} (target >= 50)   [total incl. layout/site/model: {wall:.1f} s]")
    print(f"  on CPU time (this thread, the machine's load excluded): loop (homing, stations, bricks) "
          f"{doc['cpu_realtime_factor']:.1f} simulated s per CPU s ({doc['loop_cpu_time_s']:.1f} s CPU); whole job "
          f"{doc['sim_time_s'] / cpu:.1f} ({cpu:.1f} s CPU incl. planning {doc['planning_wall_time_s']:.1f} s wall)")
    print(f"  servo ticks {doc['servo_ticks']}, {doc['compiled_ticks'] / max(doc['servo_ticks'], 1):.1%} of them "
          f"in the compiled kernel (the rest: settling, switch events, fault handling)")
    ae, pe = doc["arm_positioning_error_mm"], doc["placement_error_mm"]
    print(f"  arm_positioning_error_mm.max {ae['max']:.3f} (target <= 0.2), p95 {ae['p95']:.3f}")
    print(f"  path_error_mm.max {doc['path_error_mm']['max']:.3f} (target <= 1.0)")
    print(f"  placement_error_mm.p95 {pe['p95']:.3f} (target <= 2.0), max {pe['max']:.3f}, mean {pe['mean']:.3f}")
    print(f"  localisation error mm: mean {doc['localisation_error_mm']['mean']:.3f}, "
          f"max {doc['localisation_error_mm']['max']:.3f}")
    print(f"  cycle time {doc['cycle_time_s']['mean']:.2f} s mean, {doc['cycle_time_s']['p95']:.2f} s p95: "
          f"{doc['bricks_per_hour']:.0f} bricks per hour of cycles (target >= 300); the whole run "
          f"{doc['bricks_per_hour_overall']:.0f} per hour (homing, drives, localisation, levelling)")
    b = doc.get("cycle_bound_s") or {}
    if b:
        print(f"  time-optimal bound of the cycles' paths {b['mean']:.2f} s mean: cycle / bound {b['cycle_ratio']:.3f} "
              f"(target <= 1.15)")
    print("  phases [s]: " + ", ".join(f"{k} {v['mean_s']:.2f} ({v['method']})" for k, v in doc["cycle_phases"].items()))
    if doc["faults"]:
        print("  faults:", [f["kind"] for f in doc["faults"]])


def main() -> int:
    robot = load_robot()
    ours, bare = per_tick(robot)
    print(f"per tick: our loop (control core 1 kHz + plant, compiled tick) {ours * 1e6:.1f} us, bare "
          f"mj_step(nstep) {bare * 1e6:.1f} us, ratio {ours / bare:.2f} (target <= 2.0); loop-only RTF "
          f"{1e-3 / ours:.0f}")
    py, bare_py = per_tick(robot, native=False)
    print(f"  the same with the Python tick (WALLBUILDER_NATIVE_TICK=0): {py * 1e6:.1f} us vs {bare_py * 1e6:.1f} us, "
          f"ratio {py / bare_py:.2f}; compiled/Python {ours / py:.2f}")
    core, over = split(robot)
    print(f"  Python tick split: control core tick (null plant) {core * 1e6:.1f} us, MuJoCo plant overhead over "
          f"mj_step (converters' reference sampling, traction, axis map, encoders, switches) {over * 1e6:.1f} us")
    t10, t1000, rc = wall_growth(robot)
    print(f"placed bricks: step {t10 * 1e6:.1f} us at 10, {t1000 * 1e6:.1f} us at 1000 "
          f"({rc} recompiles), ratio {t1000 / t10:.2f} (target <= 1.2)")
    plan = parse_plan(json.loads((ROOT / "data" / "walls" / "garden-wall.json").read_text()))
    # before: every phase from rest to rest (ptp transfers, issue 18's starting point); after:
    # the technology rules as they are (blended transfers)
    for label, over in (("transfers ptp, stopping at every phase (before)", {"transfer_method": "ptp"}),
                        ("the technology rules: blended transfers (after)", {})):
        print(f"== {label}")
        _job(robot, plan, over)
    keb, ls = drives(robot)
    print(f"converters (theta1 0.8 rad move): speed deviation std keb {keb * 1e3:.2f} mrad/s, "
          f"ls600 {ls * 1e3:.2f} mrad/s, ratio {ls / keb:.1f}")
    print(f"load average during the run: {os.getloadavg()[0]:.1f} (2 cores shared)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
