"""Servo loop of the control core against the pure-numpy SimplePlant: moves settle, and
feed-forward keeps the following error small."""
from __future__ import annotations

import numpy as np
import pytest

from motion.control import MotionController, SimplePlant, control_spec_from_robot, group_spec
from motion.control.config import ControlSpec
from motion.robot import load_robot

TOL_SETTLE_LIN = 2e-5    # 0.02 mm: the description's in-position band of d2/d3
TOL_SETTLE_ROT = 5e-5    # [rad] theta4/theta5 band
ARM_HOME = np.array([0.0, 0.0, 0.2, 2.4, 0.0])

PHYS = dict(inertia={"arm": [60.0, 80.0, 60.0, 2.0, 1.0], "vehicle": [5.0, 5.0, 3.0], "leveling": 200.0},
            friction={"arm": [20.0, 50.0, 40.0, 1.0, 0.5], "vehicle": 2.0, "leveling": 100.0},
            load={"arm": [0.0, 80.0 * 9.81, 0.0, 0.0, 0.0]})


def robot_setup(**kw):
    spec = control_spec_from_robot(load_robot())
    q0 = {"arm": ARM_HOME, "leveling": 0.06}
    plant = SimplePlant.for_spec(spec, q0=q0, **{**PHYS, **kw})
    return spec, plant, MotionController(spec, plant)


def test_spec_from_robot_description():
    spec = control_spec_from_robot(load_robot())
    assert [g.name for g in spec.groups] == ["arm", "vehicle", "leveling"]
    assert [g.n for g in spec.groups] == [5, 3, 4]
    assert spec.period == pytest.approx(0.001)
    arm = spec.group("arm")
    assert arm.axes[1].name == "d2" and arm.axes[1].soft_max == pytest.approx(0.40)
    assert arm.axes[1].fe_limit == pytest.approx(0.002)
    assert arm.axes[0].resolution == pytest.approx(2 * np.pi / (8192 * 120))


def test_move_settles_at_target():
    spec, plant, mc = robot_setup()
    target = np.array([0.6, 0.15, 0.35, 2.0, -0.4])
    for profile in ("scurve", "trapezoid"):
        dur = mc.load_move("arm", target, profile=profile)
        assert dur > 0.5
        mc.start("arm")
        res = mc.wait("arm", timeout=dur + 2.0)
        assert res.ok and res.reason == "done", res
        st = mc.status("arm")
        assert st.in_position
        err = np.abs(plant.true_positions("arm") - target)
        assert np.all(err[[1, 2]] < TOL_SETTLE_LIN + 2e-6), err
        assert np.all(err[[0, 3, 4]] < TOL_SETTLE_ROT + 1e-5), err
        target = ARM_HOME.copy()


def test_all_groups_move_together():
    spec, plant, mc = robot_setup()
    mc.load_move("arm", [0.3, 0.05, 0.25, 2.5, 0.2])
    mc.load_move("vehicle", [6.0, 6.0, 0.3])
    mc.load_move("leveling", [0.07, 0.065, 0.07, 0.065])
    mc.start("arm", "vehicle", "leveling")
    res = mc.wait(timeout=20.0)
    assert res.ok, res
    assert np.allclose(plant.true_positions("vehicle"), [6.0, 6.0, 0.3], atol=0.011)
    assert np.allclose(plant.true_positions("leveling"), [0.07, 0.065, 0.07, 0.065], atol=6e-5)


def _peak_following_error(kvff: float, kaff: float) -> np.ndarray:
    spec, plant, mc = robot_setup()
    mc.configure_group("arm", kvff=kvff, kaff=kaff, fe_limit=1.0)
    mc.run(1.0)                        # servo on: the integrator takes up the d2 gravity load
    mc.load_move("arm", [0.8, 0.25, 0.38, 1.5, 0.8], profile="scurve")
    mc.start("arm")
    res = mc.wait("arm", timeout=20.0)
    assert res.ok
    return mc.status("arm").max_following_error


def test_feed_forward_shrinks_following_error():
    with_ff = _peak_following_error(1.0, 0.004)
    without = _peak_following_error(0.0, 0.0)
    fe_limit = control_spec_from_robot(load_robot()).group("arm").column("fe_limit")
    assert np.all(with_ff < 0.25 * fe_limit), with_ff       # bounded, well inside the limits
    assert np.all(with_ff * 10.0 < without), (with_ff, without)


def test_integrator_holds_gravity_load_and_antiwindup_limits_it():
    spec, plant, mc = robot_setup()
    mc.run(2.0)                                           # hold under the d2 gravity load
    assert abs(plant.true_positions("arm")[1] - ARM_HOME[1]) < 1e-5
    ig = mc.servo.X[2, 1] * mc.servo.G[2, 1]              # integrator contribution [m/s]
    assert ig < 0.0 or ig > 0.0
    il = spec.group("arm").axes[1].i_limit
    mc.configure_group("arm", kp=[40.0, 1e-3, 50.0, 40.0, 40.0], fe_limit=10.0)
    plant.set_load("arm", 1, 1e5)                        # far beyond what the drive can hold
    mc.run(1.0)
    assert abs(mc.servo.X[2, 1] * mc.servo.G[2, 1]) <= il * (1 + 1e-9)


def test_torque_mode_group_explicit_gains():
    # a single torque-commanded axis, gains given explicitly (no robot description)
    J, b = 2.0, 4.0
    w = 2 * np.pi * 8.0
    g = group_spec("axis", ["x"], command="torque", kp=J * w * w, kd=2 * J * w - b, ki=J * w ** 3 / 5,
                   kvff=b, kaff=J, u_max=500.0, i_limit=100.0, fe_limit=0.05, v_max=1.0, a_max=2.0,
                   j_max=20.0, in_position=1e-4, soft_min=-2.0, soft_max=2.0)
    spec = ControlSpec(period=0.001, groups=(g,))
    plant = SimplePlant.for_spec(spec, inertia=J, friction=b, delay_ticks=1)
    mc = MotionController(spec, plant)
    mc.load_move("axis", [1.5])
    mc.start("axis")
    res = mc.wait("axis", timeout=10.0)
    assert res.ok
    assert abs(plant.true_positions("axis")[0] - 1.5) < 1.5e-4
    assert mc.status("axis").max_following_error[0] < 0.01


def test_servo_bank_matches_scalar_pid_law():
    """The vectorised law against a per-axis scalar evaluation, clamps included."""
    from motion.control.servo import ServoBank

    rng = np.random.default_rng(7)
    N, dt = 12, 0.001
    kp, ki, kd = rng.uniform(5, 50, N), rng.uniform(0, 300, N), rng.uniform(0, 0.1, N)
    kvff, kaff = rng.uniform(0, 1, N), rng.uniform(0, 0.01, N)
    u_max, i_lim = rng.uniform(0.05, 0.5, N), rng.uniform(0.001, 0.05, N)
    sb = ServoBank(dt, kp, ki, kd, kvff, kaff, u_max, i_lim)
    integ = np.zeros(N)
    e_prev = np.zeros(N)
    for _ in range(50):
        q_ref, v_ref, a_ref = rng.normal(0, 1e-3, N), rng.normal(0, 0.1, N), rng.normal(0, 1, N)
        pos = q_ref + rng.normal(0, 2e-3, N)
        sb.X[3], sb.X[4], sb.X[5] = q_ref, v_ref, a_ref
        u = sb.update(pos).copy()
        for i in range(N):
            e = q_ref[i] - pos[i]
            integ[i] = min(max(integ[i] + ki[i] * dt * e, -i_lim[i]), i_lim[i])
            ui = kvff[i] * v_ref[i] + kaff[i] * a_ref[i] + kp[i] * e + integ[i] + kd[i] * (e - e_prev[i]) / dt
            e_prev[i] = e
            assert u[i] == pytest.approx(min(max(ui, -u_max[i]), u_max[i]), rel=1e-9, abs=1e-12)


def test_controller_tick_uses_the_same_law():
    spec, plant, mc = robot_setup()
    mc.load_move("arm", [0.3, 0.1, 0.3, 2.0, 0.2])
    mc.start("arm")
    mc.run(0.3)
    # replay one tick's law by hand from the controller's state
    sv = mc.servo
    X0 = sv.X.copy()
    e_prev = sv.X[0].copy()                              # this tick's "previous error"
    raw = plant.read_all_encoders().copy()
    mc.tick()
    pos = raw - mc.offset
    g = mc.group("arm")
    q_ref, v_ref, a_ref = sv.X[3], sv.X[4], sv.X[5]
    e = q_ref - pos
    integ = np.clip(X0[2] + e, sv._i_lo, sv._i_hi)
    spec_arm = spec.group("arm")
    kp = np.concatenate([g.column("kp") for g in spec.groups])
    kd = np.concatenate([g.column("kd") for g in spec.groups])
    u = kp * e + kd * (e - e_prev) / mc.period + sv.G[2] * integ + sv.G[4] * v_ref + sv.G[5] * a_ref
    assert spec_arm.n == 5
    u = np.clip(u, -sv.u_max, sv.u_max)
    assert np.allclose(mc.status("arm").command, u[g.sl], rtol=1e-9, atol=1e-12)
    assert np.allclose(plant._cmd[(plant._k - 1) % (plant.delay + 1)], u, rtol=1e-9, atol=1e-12)


def test_bad_configuration_names_the_field():
    from motion.control import ControlConfigError

    spec, plant, mc = robot_setup()
    with pytest.raises(ControlConfigError) as ei:
        mc.configure_group("arm", fe_limit=[0.005, -1.0, 0.002, 0.01, 0.01])
    assert ei.value.path == "control.groups.arm.fe_limit[1]"
    with pytest.raises(ControlConfigError) as ei:
        mc.configure_group("arm", gain=1.0)
    assert "unknown axis field" in ei.value.message
    raw = dict(load_robot().raw)
    raw["control"] = {**raw["control"], "groups": {**raw["control"]["groups"],
                                                  "arm": {**raw["control"]["groups"]["arm"], "kp": [1.0, 2.0]}}}
    with pytest.raises(ControlConfigError) as ei:
        control_spec_from_robot(raw)
    assert ei.value.path == "control.groups.arm.kp"
    with pytest.raises(ControlConfigError):
        MotionController(spec, plant, period=0.002)          # the plant steps 1 ms
