"""The compiled servo tick (motion/control/_servo.c + sim/_plantstep.c) against the Python tick.

The two must be the same controller: the same references, errors, commands and physics tick
for tick (up to the last bit of a summation order), the same faults at the same ticks, the same
job documents. Each scenario runs twice, with ``WALLBUILDER_NATIVE_TICK=0`` (every tick in
Python) and with the kernel.
"""
from __future__ import annotations

import numpy as np
import pytest

from motion.control import MotionController, control_spec_from_robot
from motion.control import fast
from motion.pickplace import brick_cycle
from motion.robot import load_robot
from sim.model import Scene, build_model
from sim.plant import MujocoPlant
from sim.run import FaultSpec, SimOptions, run_simulation

REFLECTORS = np.array([[-4, -4, 0.5], [7, -4, 0.5], [0, 4.5, 0.5]])


@pytest.fixture(scope="module")
def robot():
    return load_robot()


def _rig(robot, monkeypatch, native: bool, seed: int = 3):
    monkeypatch.setenv("WALLBUILDER_NATIVE_TICK", "1" if native else "0")
    spec = control_spec_from_robot(robot)
    sim = build_model(robot, Scene(reflectors=REFLECTORS))
    plant = MujocoPlant(sim, spec, drive="ls600", encoder_offsets=True, seed=seed)
    mc = MotionController(spec, plant)
    assert mc.native is native
    return sim, plant, mc


def _cycle(robot, mc):
    arm = robot.arm
    return brick_cycle(arm, arm.brick_tool_pose(-0.3, 1.2, 0.25, 0.0), arm.brick_tool_pose(1.6, 0.4, 0.1, 0.3),
                       start_q=mc.reference("arm"))


def _mid_cycle(robot, monkeypatch, native: bool, seconds: float):
    """A rig ``seconds`` [s] into a brick cycle of the arm."""
    sim, plant, mc = _rig(robot, monkeypatch, native)
    mc.load_trajectory("arm", _cycle(robot, mc))
    mc.start("arm")
    mc.run(seconds)
    return sim, plant, mc


def test_the_kernel_is_built():
    """`make test` installs the package, which compiles both extensions: a broken build must
    fail here rather than silently fall back to the Python tick."""
    from motion.control import _servo  # noqa: F401
    from sim import _plantstep  # noqa: F401

    assert fast.available()


def test_brick_cycle_tick_for_tick(robot, monkeypatch):
    runs = {}
    for native in (False, True):
        sim, plant, mc = _rig(robot, monkeypatch, native)
        mc.enable_trace(decimate=7)
        mc.load_trajectory("arm", _cycle(robot, mc))
        mc.start("arm")
        res = mc.wait(timeout=60)
        runs[native] = (res, mc, plant.true_positions().copy(), mc.trace(), sim.data.qvel.copy())
    (ra, ma, qa, ta, va), (rb, mb, qb, tb, vb) = runs[False], runs[True]
    assert ra.reason == rb.reason == "done"
    assert ma.ticks == mb.ticks and ra.time == rb.time
    assert ma.native_ticks == 0
    assert mb.native_ticks > 0.99 * mb.ticks        # nearly every tick of a move is plain
    assert np.abs(qa - qb).max() < 1e-9 and np.abs(va - vb).max() < 1e-6
    for key in ("t", "q", "qd", "q_ref", "qd_ref", "e", "u"):
        assert ta[key].shape == tb[key].shape, key
        assert np.allclose(ta[key], tb[key], rtol=0, atol=1e-9), key
    assert np.array_equal(ma.monitor.max_abs_e, mb.monitor.max_abs_e) or np.allclose(
        ma.monitor.max_abs_e, mb.monitor.max_abs_e, rtol=0, atol=1e-12)


def test_a_jam_trips_at_the_same_tick(robot, monkeypatch):
    """A following-error trip inside a native block: the kernel undoes that tick, the Python
    tick handles it - the same fault, at the same time, the same stop."""
    out = {}
    for native in (False, True):
        sim, plant, mc = _mid_cycle(robot, monkeypatch, native, 2.0)
        plant.jam("d3")
        res = mc.wait(timeout=30)
        out[native] = (res.reason, [(f.code, f.axis, f.time) for f in mc.faults], mc.group("arm").state,
                       plant.true_positions().copy(), mc.ticks)
    a, b = out[False], out[True]
    assert a[0] == b[0] == "fault"
    assert a[1] == b[1] and a[1][0][:2] == ("following_error", "d3")
    assert a[2] == b[2] == "stopped_fault"
    assert a[4] == b[4]
    assert np.abs(a[3] - b[3]).max() < 1e-9


def test_driving_and_a_recompile(robot, monkeypatch):
    """The vehicle group with the wheel kinematics (traction actuators, slip, odometry) and a
    model recompile between two moves (the native context is rebound to the new model)."""
    out = {}
    for native in (False, True):
        sim, plant, mc = _rig(robot, monkeypatch, native, seed=5)
        start = sim.data.qpos[sim.base_qpos].copy()
        plant.start_driving()
        q = mc.reference("vehicle")
        mc.load_move("vehicle", [q[0], q[1], 0.4])
        mc.start("vehicle")
        assert mc.wait("vehicle", timeout=30).reason == "done"
        mc.load_move("vehicle", [q[0] + 6.0, q[1] + 6.0, 0.4])
        mc.start("vehicle")
        assert mc.wait("vehicle", timeout=60).reason == "done"
        plant.stop_driving()
        sim.flush()
        sim.recompile()
        mc.load_trajectory("arm", _cycle(robot, mc))
        mc.start("arm")
        assert mc.wait("arm", timeout=60).reason == "done"
        base = sim.data.qpos[sim.base_qpos].copy()
        out[native] = (base, plant.odometry_distance, plant.true_positions().copy(), mc.ticks, mc.native_ticks,
                       start)
    a, b = out[False], out[True]
    assert np.linalg.norm(a[0][:2] - a[5][:2]) > 0.1  # it drove
    assert np.abs(a[0] - b[0]).max() < 1e-9
    assert a[1] == pytest.approx(b[1], abs=1e-9) and a[1] > 0.1
    assert np.abs(a[2] - b[2]).max() < 1e-9
    assert a[3] == b[3] and b[4] > 0.9 * b[3]


def test_whole_job_documents_agree(robot, monkeypatch, garden_for_robot):
    """Homing (Python ticks), levelling, localisation, three bricks and a jam: the job documents
    agree. Not bit for bit over a whole job: the kernel sums the axis map and the PID terms in
    its own order (last-bit differences, 1e-17), and once in ~10^5 ticks such a difference
    tips an encoder's rounding by one count; from there the two runs are two equally valid
    simulations, a few micrometres apart. The garden's program is planned once (the session's
    garden_for_robot, what simulate_plan plans: planning runs no servo tick); each run simulates it."""
    program = garden_for_robot.program
    docs = {}
    for native in (False, True):
        monkeypatch.setenv("WALLBUILDER_NATIVE_TICK", "1" if native else "0")
        opts = SimOptions(drive="keb", max_bricks=3, range_noise=0.001, seed=2,
                          faults=(FaultSpec("jam", axis="theta4", brick=2, at=4.0),))
        docs[native] = run_simulation(program, robot, opts).document
    a, b = docs[False], docs[True]
    assert a["bricks_placed"] == b["bricks_placed"] == 2
    assert [(f["kind"], f.get("brick")) for f in a["faults"]] == [(f["kind"], f.get("brick")) for f in b["faults"]]
    for x, y in zip(a["faults"], b["faults"]):
        assert abs(x["time_s"] - y["time_s"]) < 1.0   # the jam trips as the error grows past its limit
    assert a["sim_time_s"] == pytest.approx(b["sim_time_s"], abs=1.0)
    for x, y in zip(a["bricks"], b["bricks"]):
        assert x["placed"] == y["placed"]
        if x["placed"]:
            assert x["error_mm"] == pytest.approx(y["error_mm"], abs=0.01)
            assert x["time_s"] == pytest.approx(y["time_s"], abs=1e-3)
    for key in ("placement_error_mm", "arm_positioning_error_mm", "path_error_mm"):
        for k in a[key]:
            assert a[key][k] == pytest.approx(b[key][k], abs=0.01), (key, k)


def test_a_thinning_trace_covers_the_whole_run(robot, monkeypatch):
    """enable_trace(thin=True): when the rows fill, every other row goes and the rate halves -
    the same rows either way, uniformly spaced from the first tick to the last."""
    out = {}
    for native in (False, True):
        sim, plant, mc = _rig(robot, monkeypatch, native)
        mc.enable_trace(decimate=1, capacity=100, thin=True)
        mc.load_trajectory("arm", _cycle(robot, mc))
        mc.start("arm")
        mc.run_ticks(1000)
        out[native] = (mc.trace(), mc.trace_decimate, mc.period)
    (ta, da, period), (tb, db, _) = out[False], out[True]
    assert da == db == 16                       # 100 rows -> 50 at 2 ticks -> ... -> 16 ticks
    assert len(ta["t"]) == len(tb["t"]) == 1000 // 16 + 1
    steps = np.diff(ta["t"])
    assert np.allclose(steps, 16 * period) and ta["t"][0] == 0.0
    for key in ("t", "q", "e", "u"):
        assert np.allclose(ta[key], tb[key], rtol=0, atol=1e-9), key


def test_a_limit_switch_is_handled_by_the_python_tick(robot, monkeypatch):
    """A switch pressed while a move is loaded: the kernel runs no tick with a switch active,
    the Python tick raises the hard-limit stop - the same fault either way."""
    out = {}
    for native in (False, True):
        sim, plant, mc = _mid_cycle(robot, monkeypatch, native, 1.0)
        i = sim.axis_names.index("theta5")
        sim.data.qpos[sim.qpos_adr[i]] = plant.switches.hi[i] + 0.01   # past its upper switch
        plant.refresh()
        res = mc.wait(timeout=20)
        out[native] = (res.reason, [(f.code, f.axis, f.time) for f in mc.faults], mc.ticks)
    a, b = out[False], out[True]
    assert a == b
    assert a[0] == "fault" and ("hard_limit", "theta5") in [f[:2] for f in a[1]]


def test_homing_tick_for_tick(robot, monkeypatch):
    """Breakpoint homing of all three groups (the searches run in the kernel, every switch
    event in Python): the same zeros, the same ticks, the same trace."""
    out = {}
    for native in (False, True):
        sim, plant, mc = _rig(robot, monkeypatch, native, seed=7)
        mc.enable_trace(decimate=5)
        for g in ("leveling", "arm", "vehicle"):
            mc.home(g)
        reasons = [mc.wait(g, timeout=180).reason for g in ("leveling", "arm", "vehicle")]
        out[native] = (reasons, mc.offset.copy(), mc.ticks, mc.native_ticks, mc.trace(), list(mc.faults))
    a, b = out[False], out[True]
    assert a[0] == b[0] == ["done"] * 3
    assert a[2] == b[2] and a[5] == b[5] == []
    assert np.abs(a[1] - b[1]).max() < 1e-12                     # the homed zeros
    assert b[3] > 0.8 * b[2]                                       # the searches ran in C
    for key in ("q", "q_ref", "e", "u"):
        assert np.allclose(a[4][key], b[4][key], rtol=0, atol=1e-9), key


def test_a_thinning_trace_keeps_its_head_at_the_full_rate(robot, monkeypatch):
    """thin=True, head=20: the first 20 rows stay one tick apart, the rest thins uniformly."""
    out = {}
    for native in (False, True):
        sim, plant, mc = _rig(robot, monkeypatch, native)
        mc.enable_trace(decimate=1, capacity=100, thin=True, head=20)
        mc.load_trajectory("arm", _cycle(robot, mc))
        mc.start("arm")
        mc.run_ticks(1000)
        out[native] = (mc.trace(), mc.trace_decimate, mc.trace_full_rate_rows, mc.period)
    (ta, da, fa, period), (tb, db, fb, _) = out[False], out[True]
    assert fa == fb == 20 and da == db
    steps = np.diff(ta["t"])
    assert np.allclose(steps[:19], period)                 # the head: every tick
    assert np.allclose(steps[20:], da * period)            # after it: uniform at the final rate
    assert ta["t"][-1] > 1000 * period - da * period - 1e-9  # up to the end of the run
    assert len(ta["t"]) <= 100
    for key in ("t", "q", "e", "u"):
        assert np.allclose(ta[key], tb[key], rtol=0, atol=1e-9), key


def test_plots_of_a_thinned_series_add_the_full_rate_start(tmp_path):
    from sim.plots import write_plots

    n, N = 400, 12
    t = np.concatenate([np.arange(200) * 0.01, 2.0 + np.arange(200) * 1.0])   # fine head, coarse tail
    q = np.sin(t)[:, None] * np.ones((1, N))
    series = {"t": t, "q": q, "qd": np.cos(t)[:, None] * np.ones((1, N)), "q_ref": q,
              "qd_ref": np.cos(t)[:, None] * np.ones((1, N)), "e": np.zeros((n, N)),
              "axes": ["theta1", "d2", "d3", "theta4", "theta5", "drive_fl", "drive_rr", "steering",
                       "lev_fl", "lev_fr", "lev_rl", "lev_rr"], "placement_error_mm": [0.3, 0.4]}
    names = {p.name for p in write_plots({**series, "full_rate_rows": 200}, tmp_path / "thin")}
    assert "axes_arm_start.png" in names and "axes_arm.png" in names
    names = {p.name for p in write_plots({**series, "full_rate_rows": n}, tmp_path / "whole")}
    assert "axes_arm_start.png" not in names
