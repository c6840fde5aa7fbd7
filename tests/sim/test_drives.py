"""Drive presets after the paper's figs. 7/8: KEB (sensorless vector control) holds speed, LS-600
(V/f, no speed feedback) reaches the same position with a clearly larger speed deviation, which
grows with the payload (its slip under load), while KEB's does not. The difference comes from
the converters' control (sim/drives.py), not from an injected ripple. Also: encoders quantise,
switches trip, sensors are seeded."""
from __future__ import annotations

import numpy as np
import pytest

from motion.control import MotionController, control_spec_from_robot
from motion.robot import load_robot
from sim.drives import ReferenceSampler, axis_drives
from sim.model import Scene, build_model
from sim.plant import MujocoPlant

TOL_POSITION = 5e-5  # [rad] both presets end within this of the target (0.1 mm at 2 m)
MIN_DEV_RATIO = 2.0  # ls600 speed deviation over keb's, unloaded
MIN_LOAD_GROWTH = 1.3  # ls600 deviation with a 25 kg brick over unloaded
MAX_KEB_SHARE = 0.3  # keb's growth from 0 to 25 kg over ls600's (the compliant transmission
#                      rings a little more under a heavier brick with either drive)
SPEED_WINDOW = 10  # [ticks] speed measured over 10 ms (a tachometer's window; one encoder
#                    count of theta1 per tick would be 6 mrad/s of quantisation noise)
BRICK = (0.30, 0.20, 0.20)  # [m] the held block's size


@pytest.fixture(scope="module")
def robot():
    return load_robot()


def _move(robot, preset: str, seed: int = 0, payload: float = 0.0):
    """A theta1 base rotation of 0.8 rad (trapezoid, as in fig. 7) with ``payload`` [kg] in the
    gripper: (result, final axis positions, target, rms speed deviation [rad/s] while moving)."""
    spec = control_spec_from_robot(robot)
    sim = build_model(robot, Scene())
    if payload > 0:
        p = sim.data.site_xpos[sim.site_tool]
        sim.grasp((p[0], p[1], p[2], 0.0), BRICK, payload)
    plant = MujocoPlant(sim, spec, drive=preset, seed=seed, encoder_offsets=False)
    mc = MotionController(spec, plant)
    mc.run(0.5)  # V/f axes take up their loads (no integral in the converter)
    mc.enable_trace()
    q0 = mc.positions("arm").copy()
    target = q0 + np.array([0.8, 0.0, 0.0, 0.0, 0.0])
    mc.load_move("arm", target, profile="trapezoid")
    mc.start("arm")
    res = mc.wait("arm", timeout=30.0)
    mc.run(0.3)
    tr = mc.trace("arm")
    w, dt = SPEED_WINDOW, spec.period
    q, qr = tr["q"][:, 0], tr["q_ref"][:, 0]
    v, vr = (q[w:] - q[:-w]) / (w * dt), (qr[w:] - qr[:-w]) / (w * dt)
    moving = np.abs(vr) > 0.05 * np.abs(vr).max()
    dev = v[moving] - vr[moving]
    return res, plant.true_positions()[:5].copy(), target, float(np.sqrt(np.mean(dev ** 2)))


def test_keb_holds_speed_ls600_deviates_same_final_position(robot):
    res_k, q_k, target, dev_k = _move(robot, "keb")
    res_l, q_l, _, dev_l = _move(robot, "ls600")
    assert res_k.ok and res_l.ok, (res_k.reason, res_l.reason)
    assert abs(q_k[0] - target[0]) < TOL_POSITION
    assert abs(q_l[0] - target[0]) < TOL_POSITION
    assert dev_l > MIN_DEV_RATIO * dev_k, (dev_k, dev_l)


def test_ls600_speed_deviation_grows_with_payload_keb_does_not(robot):
    """The paper: the LS-600 "can lead to problems when the robot is loaded with high payload".
    Its V/f control slips in proportion to the load torque; KEB's speed loop supplies it."""
    keb = [_move(robot, "keb", payload=m)[3] for m in (0.0, 25.0)]
    ls = [_move(robot, "ls600", payload=m)[3] for m in (0.0, 25.0)]
    assert ls[1] > MIN_LOAD_GROWTH * ls[0], ls
    assert keb[1] - keb[0] < MAX_KEB_SHARE * (ls[1] - ls[0]), (keb, ls)
    assert ls[1] > MIN_DEV_RATIO * keb[1], (keb, ls)


def test_drives_differ_by_control_not_by_tables(robot):
    """KEB: a speed PI (integral > 0), fine and every-tick reference; LS-600: V/f slip line (no
    integral), coarser reference scanned less often. The sampler quantises and holds."""
    sim = build_model(robot, Scene())
    k = {d.axis: d for d in axis_drives(sim, "keb")}
    l = {d.axis: d for d in axis_drives(sim, "ls600")}
    for ax in sim.axis_names:
        assert k[ax].control == "vector" and k[ax].ki > 0
        assert l[ax].control == "v_f" and l[ax].ki == 0 and l[ax].kp > 0
        assert l[ax].quantum > k[ax].quantum and l[ax].hold > k[ax].hold == 1
    drives = list(l.values())
    smp = ReferenceSampler(drives)
    q = smp.quantum
    u0 = 3.3 * q
    h0 = smp.sample(u0, 0).copy()
    np.testing.assert_allclose(h0, 3.0 * q, rtol=1e-12)
    h1 = smp.sample(7.0 * q, 1)  # not a sampling tick for the LS-600 (hold 4)
    np.testing.assert_allclose(h1, 3.0 * q, rtol=1e-12)
    h4 = smp.sample(7.0 * q, drives[0].hold)
    np.testing.assert_allclose(h4, 7.0 * q, rtol=1e-12)


def test_sensors_are_seeded_and_quantised(robot):
    spec = control_spec_from_robot(robot)
    refl = np.array([[-4.0, -4.0, 0.5], [7.0, -4.0, 0.5], [0.0, 4.5, 0.5]])
    a = MujocoPlant(build_model(robot, Scene(reflectors=refl)), spec, seed=3)
    b = MujocoPlant(build_model(robot, Scene(reflectors=refl)), spec, seed=3)
    np.testing.assert_array_equal(a.read_laser(), b.read_laser())
    np.testing.assert_array_equal(a.read_inclinometers(), b.read_inclinometers())
    enc = a.read_all_encoders()
    res = np.array([ax.resolution for g in spec.groups for ax in g.axes])
    np.testing.assert_allclose(enc / res, np.rint(enc / res), atol=1e-6)
    assert a.read_laser().shape == (3, 2)
    a.lose_reflector(1)
    assert a.read_laser().shape == (2, 2) and list(a.laser.last_ids) == [0, 2]


def test_step_sensors_match_the_reference_formulas(robot):
    """The plant computes the encoders and all limit switches inside ``step`` from one fused
    (+q, -q) map: they equal the plain formulas on ``P qpos + offsets`` (computed here on their
    own), in random states that trip the switches on both sides."""
    spec = control_spec_from_robot(robot)
    sim = build_model(robot, Scene())
    plant = MujocoPlant(sim, spec, drive="keb", seed=5)  # seeded encoder offsets
    rng = np.random.default_rng(7)
    enc, swi = plant.encoders, plant.switches
    assert len(sim.qpos_adr) == plant.N
    finite = np.isfinite(swi.lo) & np.isfinite(swi.hi)
    tripped = np.zeros((plant.N, 2), dtype=bool)
    d = sim.data
    for k in range(60):
        q = d.qpos[sim.qpos_adr].copy()
        span = np.where(finite, np.nan_to_num(swi.hi - swi.lo, posinf=0.0, neginf=0.0), 0.2)
        lo = np.where(finite, np.nan_to_num(swi.lo, neginf=0.0) - enc.offset - sim.offset, q - 0.1)
        d.qpos[sim.qpos_adr] = lo - 0.05 * span + rng.uniform(0, 1.1, plant.N) * span
        d.qvel[:] = 0.0
        plant.step()
        qe = sim.P @ d.qpos + sim.offset + enc.offset
        np.testing.assert_allclose(plant.true_positions() + enc.offset, qe, rtol=0, atol=1e-12)
        np.testing.assert_allclose(plant.read_all_encoders(), np.rint(qe / enc.res) * enc.res, rtol=0, atol=1e-12)
        sw = plant.read_all_limit_switches()
        np.testing.assert_array_equal(sw[:, 0], qe <= swi.lo)
        np.testing.assert_array_equal(sw[:, 1], qe >= swi.hi)
        tripped |= sw
    assert tripped[:, 0].any() and tripped[:, 1].any()  # both sides exercised
