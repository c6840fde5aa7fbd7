"""Control-core benchmark: cost per servo tick for all 12 axes, and trajectory loading rate.

Printed side by side:
- controller tick [us] with a null plant (reads return preallocated arrays, step does nothing):
  all groups holding, and all three groups following buffered moves; the same with the pure
  numpy SimplePlant for context. The simulation needs controller + mj_step within 2x of bare
  mj_step, so the controller's share must be a few microseconds.
- the whole loop with the MuJoCo plant of ``sim/`` (when importable) beside bare ``mj_step``.
- moves per second: ``MotionController.load_move`` (profile planning, sampling at 1 kHz, soft-
  and velocity-limit checks, buffer) beside the anchor, ruckig called directly on the same moves
  and sampled with ``Trajectory.at_time`` per servo tick, and ruckig's planning alone.

Run: ``.venv/bin/python benchmarks/bench_control.py`` (about 20 s).
"""
from __future__ import annotations

import math
import time

import numpy as np
import ruckig

from motion.control import MotionController, SimplePlant, control_spec_from_robot
from motion.robot import load_robot

ARM_HOME = np.array([0.0, 0.0, 0.2, 2.4, 0.0])


class NullPlant:
    """Plant that costs (almost) nothing: isolates the controller's own cost per tick."""

    def __init__(self, spec, q0: np.ndarray) -> None:
        self.axis_layout = tuple((g.name, g.n) for g in spec.groups)
        self.period = spec.period
        self._enc = np.array(q0, dtype=float)
        self._sw = np.zeros((len(q0), 2), dtype=bool)
        self._k = 0

    @property
    def time(self) -> float:
        return self._k * self.period

    def read_all_encoders(self):
        return self._enc

    def read_all_limit_switches(self):
        return self._sw

    def write_all_commands(self, u):
        pass

    def step(self):
        self._k += 1

    # per-group protocol (unused on the fast path)
    def read_encoders(self, g):
        raise NotImplementedError

    read_limit_switches = write_commands = read_encoders

    def read_inclinometers(self):
        return np.zeros(2)

    def read_laser(self):
        return np.zeros((0, 2))


def _q0(spec) -> np.ndarray:
    q = []
    for g in spec.groups:
        for a in g.axes:
            q.append(min(max(0.0, a.soft_min), a.soft_max))
    q = np.array(q)
    q[:5] = ARM_HOME
    q[8:] = 0.06
    return q


def _per_tick(mc: MotionController, n: int) -> float:
    """Median over batches of 100 ticks [us/tick] (robust to other processes on the 2 cores)."""
    tick = mc.tick
    per = []
    for _ in range(max(1, n // 100)):
        t0 = time.perf_counter()
        for _ in range(100):
            tick()
        per.append((time.perf_counter() - t0) / 100)
    return float(np.median(per)) * 1e6


def bench_tick() -> dict[str, float]:
    spec = control_spec_from_robot(load_robot())
    out = {}
    mc = MotionController(spec, NullPlant(spec, _q0(spec)))
    out["null plant, holding"] = _per_tick(mc, 5000)
    mc = MotionController(spec, NullPlant(spec, _q0(spec)))
    for g in ("arm", "vehicle", "leveling"):         # null plant never follows: no monitoring trips
        mc.configure_group(g, fe_limit=1e9)
    mc.load_move("arm", [1.0, 0.3, 0.4, 1.2, 1.0])
    mc.load_move("vehicle", [300.0, 300.0, 1.0])
    mc.load_move("leveling", [0.11] * 4)
    mc.start("arm", "vehicle", "leveling")
    out["null plant, 3 groups moving"] = _per_tick(mc, 2500)
    assert all(mc.group(g).state == "moving" for g in ("arm", "vehicle", "leveling"))
    mc = MotionController(spec, NullPlant(spec, _q0(spec)))
    for g in ("arm", "vehicle", "leveling"):
        mc.configure_group(g, fe_limit=1e9)
    mc.home("arm")                                   # the null plant's switches never trip
    out["null plant, arm homing (search)"] = _per_tick(mc, 2000)
    plant = SimplePlant.for_spec(spec, inertia=5.0, friction=2.0, q0={"arm": ARM_HOME, "leveling": 0.06})
    mc = MotionController(spec, plant)
    out["SimplePlant (4 substeps), holding"] = _per_tick(mc, 5000)
    per = []
    for _ in range(50):
        t0 = time.perf_counter()
        for _ in range(100):
            plant.step()
        per.append((time.perf_counter() - t0) / 100)
    out["SimplePlant.step alone"] = float(np.median(per)) * 1e6
    return out


def _random_moves(n: int, spec, seed: int = 0) -> np.ndarray:
    arm = spec.group("arm")
    lo, hi = arm.column("soft_min"), arm.column("soft_max")
    rng = np.random.default_rng(seed)
    return lo + (hi - lo) * rng.uniform(0.1, 0.9, (n, 5))


def bench_loading(n: int = 300) -> dict[str, float]:
    spec = control_spec_from_robot(load_robot())
    arm = spec.group("arm")
    v, a, j = arm.column("v_max"), arm.column("a_max"), arm.column("j_max")
    targets = _random_moves(n, spec)
    mc = MotionController(spec, NullPlant(spec, _q0(spec)))
    out: dict[str, float] = {}
    samples = 0
    t0 = time.perf_counter()
    for q in targets:
        dur = mc.load_move("arm", q, profile="scurve", sync="time")
        samples += int(round(dur / mc.period)) + 1
    out["load_move (scurve, time sync) moves/s"] = n / (time.perf_counter() - t0)
    t0 = time.perf_counter()
    for q in targets:
        mc.load_move("arm", q, profile="scurve")
    out["load_move (scurve, phase sync) moves/s"] = n / (time.perf_counter() - t0)
    out["mean move duration [s]"] = samples / n * mc.period
    # a pre-sampled trajectory (e.g. a brick cycle) handed over as t, q, qd, qdd
    from motion.profiles import ptp

    jts = [ptp(ARM_HOME, q, v, a, j, kind="scurve") for q in targets[:50]]
    t0 = time.perf_counter()
    for jt in jts:
        mc.load_trajectory("arm", jt)
    out["load_trajectory (sampled) trajectories/s"] = len(jts) / (time.perf_counter() - t0)
    # anchor: ruckig directly, sampled with at_time at every servo tick
    otg = ruckig.Ruckig(5)
    inp = ruckig.InputParameter(5)
    tr = ruckig.Trajectory(5)
    inp.max_velocity, inp.max_acceleration, inp.max_jerk = v.tolist(), a.tolist(), j.tolist()
    start = ARM_HOME.tolist()
    t0 = time.perf_counter()
    for q in targets:
        inp.current_position = start
        inp.target_position = q.tolist()
        otg.calculate(inp, tr)
    t_plan = time.perf_counter() - t0
    out["ruckig calculate only moves/s"] = n / t_plan
    m = max(1, n // 10)                   # at_time sampling is slow: a tenth of the moves
    t0 = time.perf_counter()
    for q in targets[:m]:
        inp.current_position = start
        inp.target_position = q.tolist()
        otg.calculate(inp, tr)
        T = tr.duration
        K = int(math.ceil(T / mc.period)) + 1
        buf = np.empty((K, 3, 5))
        for k in range(K):
            p, vv, aa = tr.at_time(min(k * mc.period, T))
            buf[k, 0], buf[k, 1], buf[k, 2] = p, vv, aa
    out["ruckig + at_time sampling moves/s"] = m / (time.perf_counter() - t0)
    return out


def bench_mujoco() -> dict[str, float] | None:
    """The controller in the loop with the MuJoCo plant (sim/) beside bare ``mj_step``: batches
    of 100 loop ticks alternate with 100 bare ``mj_step`` (nstep=100) on a copy of the same state,
    so both see the same physics and the same machine load; medians of the batches."""
    try:
        import mujoco

        from sim.model import Scene, SimModel
        from sim.plant import MujocoPlant
    except Exception as exc:  # the sim layer is optional for this benchmark
        print(f"  (MuJoCo plant not available: {exc!r})")
        return None
    robot = load_robot()
    spec = control_spec_from_robot(robot)
    sim = SimModel(robot, Scene(reflectors=np.array([[-4, -4, 0.5], [7, -4, 0.5], [0, 4.5, 0.5]])))
    plant = MujocoPlant(sim, spec, drive="keb")
    mc = MotionController(spec, plant)
    if not mc.native:
        print("  (the compiled tick is not built: both loops run the Python tick)")
    mc.run(0.2)
    out: dict[str, float] = {}

    def paired(label: str, batches: int) -> None:
        loop, comp, bare = [], [], []
        scratch = mujoco.MjData(plant.m)
        for _ in range(batches):
            mujoco.mj_copyData(scratch, plant.m, plant.d)
            t0 = time.perf_counter()
            for _ in range(100):
                mc.tick()                     # the Python tick, every period
            loop.append((time.perf_counter() - t0) / 100)
            t0 = time.perf_counter()
            mc.run_ticks(100)                 # plain ticks in the compiled kernel (when built)
            comp.append((time.perf_counter() - t0) / 100)
            t0 = time.perf_counter()
            mujoco.mj_step(plant.m, scratch, nstep=100)
            bare.append((time.perf_counter() - t0) / 100)
        out[f"Python tick + MuJoCo plant, {label}"] = float(np.median(loop)) * 1e6
        out[f"compiled tick + MuJoCo plant, {label}"] = float(np.median(comp)) * 1e6
        out[f"bare mj_step (nstep=100), {label}"] = float(np.median(bare)) * 1e6
        out[f"ratio Python tick, {label}"] = float(np.median(np.array(loop) / np.array(bare)))
        out[f"ratio compiled tick, {label}"] = float(np.median(np.array(comp) / np.array(bare)))

    paired("holding", 20)
    q = mc.reference("arm")
    mc.load_move("arm", q + np.array([0.5, 0.1, 0.1, -0.3, 0.5]), v_max=0.05 * robot.arm.v_max)  # moving throughout
    mc.start("arm")
    paired("arm moving", 15)
    return out


def main() -> None:
    ticks = bench_tick()
    print("control tick, 12 axes (arm 5, vehicle 3, leveling 4) [us/tick]:")
    for k, val in ticks.items():
        print(f"  {k:<40s} {val:8.2f}")
    mj = bench_mujoco()
    if mj:
        print("control loop with the MuJoCo plant of sim/ [us/tick] (issue 5 target: ratio <= 2.0):")
        for k, val in mj.items():
            print(f"  {k:<40s} {val:8.2f}")
        bare = mj["bare mj_step (nstep=100), arm moving"]
        print(f"  controller alone (null plant, 3 groups moving) = {ticks['null plant, 3 groups moving'] / bare:.2f}"
              f" x bare mj_step")
    load = bench_loading()
    print("trajectory loading (arm, random moves inside the soft limits, 1 kHz):")
    for k, val in load.items():
        print(f"  {k:<40s} {val:10.1f}")
    r = load["load_move (scurve, time sync) moves/s"] / load["ruckig + at_time sampling moves/s"]
    r2 = load["load_move (scurve, time sync) moves/s"] / load["ruckig calculate only moves/s"]
    print(f"  ratio load_move / (ruckig + at_time): {r:.1f}x faster;  load_move / ruckig planning only: {r2:.3f}")


if __name__ == "__main__":
    main()
