"""Drive presets after the paper's figs. 7/8: KEB holds speed, LS-600 reaches the same position
with a clearly larger speed variation. Also: encoders quantise, switches trip, sensors are seeded."""
from __future__ import annotations

import numpy as np
import pytest

from motion.control import MotionController, control_spec_from_robot
from motion.robot import load_robot
from sim.model import Scene, build_model
from sim.plant import MujocoPlant

TOL_POSITION = 5e-5  # [rad] both presets end within this of the target (0.1 mm at 2 m)
MIN_RIPPLE_RATIO = 3.0  # ls600 speed variation over keb's


@pytest.fixture(scope="module")
def robot():
    return load_robot()


def _move(robot, preset: str, seed: int = 0):
    spec = control_spec_from_robot(robot)
    sim = build_model(robot, Scene())
    plant = MujocoPlant(sim, spec, drive=preset, seed=seed, encoder_offsets=False)
    mc = MotionController(spec, plant)
    mc.enable_trace()
    q0 = mc.positions("arm").copy()
    target = q0 + np.array([0.8, 0.0, 0.0, 0.0, 0.0])  # theta1: a base rotation, as in fig. 7
    mc.load_move("arm", target, profile="trapezoid")
    mc.start("arm")
    res = mc.wait("arm", timeout=30.0)
    mc.run(0.5)
    tr = mc.trace("arm")
    # speed from the encoder positions, against the reference speed, on the cruise phase
    v = np.gradient(tr["q"][:, 0], tr["t"])
    vref = tr["qd_ref"][:, 0]
    cruise = np.abs(vref) > 0.9 * np.abs(vref).max()
    return res, plant.true_positions()[:5].copy(), target, float(np.std(v[cruise] - vref[cruise]))


def test_keb_holds_speed_ls600_ripples_same_final_position(robot):
    res_k, q_k, target, dev_k = _move(robot, "keb")
    res_l, q_l, _, dev_l = _move(robot, "ls600")
    assert res_k.ok and res_l.ok, (res_k.reason, res_l.reason)
    assert abs(q_k[0] - target[0]) < TOL_POSITION
    assert abs(q_l[0] - target[0]) < TOL_POSITION
    assert dev_l > MIN_RIPPLE_RATIO * dev_k, (dev_k, dev_l)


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
