"""Monitoring of the control core: following-error stop (category 1), emergency stop latch,
soft and hard limits, the plant protocol without the fast path."""
from __future__ import annotations

import numpy as np
import pytest

from motion.control import (MotionController, Plant, SimplePlant, SoftLimitError, StateError,
                            control_spec_from_robot)
from tests.motion.control_rig import ARM_HOME, PHYS, robot, setup  # noqa: F401 (robot is a fixture)

TOL_HOLD = 1e-5         # [rad | m] "no motion": drift allowed while holding
DECEL_SLACK = 1.02      # the stop ramp's deceleration may exceed the limit by the path's own curvature


def test_jammed_axis_trips_following_error_and_group_stops_along_path(robot):
    spec, plant, mc = setup(robot)
    arm = spec.group("arm")
    p_f = np.array([0.9, 0.25, 0.38, 1.6, 0.8])
    mc.enable_trace()
    mc.load_move("arm", p_f, sync="phase")              # a straight joint-space line
    mc.start("arm")
    mc.load_move("leveling", [0.07] * 4)
    mc.start("leveling")
    plant.jam("arm", 1, at_time=1.0)                    # d2 stops dead mid-move
    res = mc.wait("arm", timeout=20.0)
    assert not res.ok and res.reason == "fault"
    st = mc.status("arm")
    assert st.state == "stopped_fault"
    f = [x for x in mc.faults if x.code == "following_error"]
    assert f and f[0].group == "arm" and f[0].axis == "d2" and f[0].axis_index == 1
    assert abs(f[0].value) > f[0].limit == pytest.approx(arm.axes[1].fe_limit)
    assert 1.0 < f[0].time < 1.2
    # category 1: the reference decelerated to rest along the same line within the decel limit
    tr = mc.trace("arm")
    after = tr["t"] >= f[0].time
    qd, t = tr["qd_ref"][after], tr["t"][after]
    acc = np.abs(np.diff(qd, axis=0)) / np.diff(t)[:, None]
    assert np.all(acc <= arm.column("a_max") * DECEL_SLACK + 1e-9), acc.max(axis=0)
    assert np.allclose(st.reference_velocity, 0.0)
    q_stop = mc.reference("arm")
    others = [0, 2, 3, 4]
    d = p_f - ARM_HOME
    s = (q_stop[others] - ARM_HOME[others]) @ d[others] / (d[others] @ d[others])
    assert 0.0 < s < 1.0
    assert np.allclose(q_stop[others], ARM_HOME[others] + s * d[others], atol=1e-6)
    # then it holds: no motion, and no new load/start until reset
    before = plant.true_positions("arm")
    mc.run(0.5)
    assert np.allclose(plant.true_positions("arm"), before, atol=TOL_HOLD)
    with pytest.raises(StateError):
        mc.load_move("arm", ARM_HOME)
    # the other group was not affected
    assert mc.wait("leveling", timeout=10).ok
    mc.reset("arm")
    assert mc.status("arm").state == "idle" and not mc.status("arm").faults
    assert mc.fault_log                                   # the record is kept


def test_estop_latched_until_reset_no_motion_meanwhile(robot):
    spec, plant, mc = setup(robot)
    mc.load_move("arm", [0.8, 0.2, 0.35, 1.8, 0.6])
    mc.load_move("vehicle", [20.0, 20.0, 0.5])
    mc.start("arm", "vehicle")
    mc.run(0.8)
    mc.estop()
    res = mc.wait(timeout=10.0)
    assert res.reason == "estop" and not res.ok
    assert all(s == "estop" for s in res.states.values())
    assert any(f.code == "estop" for f in mc.faults)
    held = plant.true_positions("arm"), plant.true_positions("vehicle")
    mc.run(1.0)
    # no motion beyond the in-position bands while latched
    assert np.all(np.abs(plant.true_positions("arm") - held[0]) <= spec.group("arm").column("in_position"))
    assert np.all(np.abs(plant.true_positions("vehicle") - held[1]) <= spec.group("vehicle").column("in_position"))
    for call in (lambda: mc.load_move("arm", ARM_HOME), lambda: mc.start("arm"),
                 lambda: mc.home("leveling"), lambda: mc.jog("arm", 0.1)):
        with pytest.raises(StateError) as ei:
            call()
        assert ei.value.code == "estop_latched"
    mc.reset()
    assert not mc.estop_latched and not mc.faults
    mc.load_move("arm", ARM_HOME)
    mc.start("arm")
    assert mc.wait("arm", timeout=30).ok
    assert np.allclose(plant.true_positions("arm"), ARM_HOME, atol=6e-5)


def test_estop_category_0_cuts_the_drives(robot):
    spec, plant, mc = setup(robot)
    mc.load_move("arm", [0.8, 0.2, 0.35, 1.8, 0.6])
    mc.start("arm")
    mc.run(0.5)
    mc.estop(category=0)
    mc.tick()
    assert np.all(mc.status("arm").command == 0.0)
    assert mc.status("arm").state == "estop"
    with pytest.raises(StateError):
        mc.start("arm")
    mc.run(0.5)
    mc.reset()
    assert mc.status("arm").state == "idle"


def test_soft_limit_rejects_moves(robot):
    spec, plant, mc = setup(robot)
    with pytest.raises(SoftLimitError) as ei:
        mc.load_move("arm", [0.0, 0.45, 0.2, 2.4, 0.0])          # d2 max is 0.40 m
    assert ei.value.path == "arm.d2" and ei.value.code == "soft_limit"
    with pytest.raises(SoftLimitError):
        mc.load_gear_move("arm", [0.0, 0.0, 0.05, 2.4, 0.0])     # d3 min is 0.08 m
    assert mc.status("arm").loaded is None
    mc.run(0.1)
    assert np.allclose(plant.true_positions("arm"), ARM_HOME, atol=TOL_HOLD)


def test_hard_limit_switch_stops_the_group(robot):
    spec, plant, mc = setup(robot)
    mc.configure_group("arm", soft_max=[3.0543, 0.5, 0.42, 5.0, 3.0543])   # let d2 run past its switch
    mc.load_move("arm", [0.0, 0.45, 0.2, 2.4, 0.0])
    mc.start("arm")
    res = mc.wait("arm", timeout=20)
    assert res.reason == "fault"
    f = [x for x in mc.faults if x.code == "hard_limit"]
    assert f and f[0].axis == "d2"
    d2 = spec.group("arm").axes[1]
    stop_distance = d2.v_max ** 2 / (2 * d2.emergency_decel)      # braking at the emergency decel
    assert plant.true_positions("arm")[1] < 0.405 + stop_distance + 2e-3
    mc.reset("arm")
    mc.load_move("arm", ARM_HOME)                      # the switch is ignored until released
    mc.start("arm")
    assert mc.wait("arm", timeout=20).ok


class PerGroupPlant:
    """The bare Plant protocol (no fast path) around a SimplePlant."""

    def __init__(self, inner: SimplePlant) -> None:
        self.inner = inner

    @property
    def time(self) -> float:
        return self.inner.time

    def read_encoders(self, group):
        return self.inner.read_encoders(group)

    def read_limit_switches(self, group):
        return self.inner.read_limit_switches(group)

    def read_inclinometers(self):
        return self.inner.read_inclinometers()

    def read_laser(self):
        return self.inner.read_laser()

    def write_commands(self, group, u):
        self.inner.write_commands(group, u)

    def step(self):
        self.inner.step()


def test_protocol_plant_without_fast_path(robot):
    spec = control_spec_from_robot(robot)
    xy = np.array([[0.7, 0.5], [0.7, -0.5], [-0.7, 0.5], [-0.7, -0.5]])
    inner = SimplePlant.for_spec(spec, **PHYS, q0={"arm": ARM_HOME, "leveling": 0.06}, leveling_xy=xy,
                                 reflectors=np.array([[5.0, 0.0, 1.0], [0.0, 5.0, 1.0]]))
    plant = PerGroupPlant(inner)
    assert isinstance(plant, Plant) and isinstance(inner, Plant)
    mc = MotionController(spec, plant)
    assert not mc._fast_path
    mc.load_move("leveling", [0.07, 0.07, 0.05, 0.05])        # front up, rear down: a slope in x
    mc.start("leveling")
    assert mc.wait("leveling", timeout=20).ok
    incl = plant.read_inclinometers()
    assert incl[0] == pytest.approx(np.arctan(0.02 / 1.4), abs=2e-4) and abs(incl[1]) < 2e-4
    laser = plant.read_laser()
    assert laser.shape == (2, 2) and np.allclose(laser[:, 0], 5.0)


def test_wait_timeout_and_cancel(robot):
    from motion.errors import Cancelled

    spec, plant, mc = setup(robot)
    mc.load_move("leveling", [0.11] * 4)           # 5 s at 10 mm/s
    mc.start("leveling")
    res = mc.wait("leveling", timeout=0.5)
    assert res.reason == "timeout" and res.ticks == 500 and mc.status("leveling").state == "moving"
    with pytest.raises(Cancelled):
        mc.wait("leveling", cancel=lambda: True)
    mc.stop("leveling")
    res = mc.wait("leveling", timeout=5)
    assert res.ok and mc.status("leveling").state == "idle"
    assert np.all(np.abs(mc.status("leveling").reference_velocity) == 0.0)


def test_nan_encoder_reading_trips_the_monitor(robot):
    spec, plant, mc = setup(robot)
    mc.run(0.05)
    plant.enc_off[2] = np.nan                # a broken encoder / a simulation gone bad
    mc.tick()
    f = [x for x in mc.faults if x.code == "following_error"]
    assert f and f[0].axis == "d3"
    mc.run(0.5)
    assert mc.status("arm").command[2] == 0.0 and np.all(np.isfinite(mc.status("arm").command))
    assert mc.status("arm").state == "stopped_fault"


def test_reset_after_estop_is_bumpless_under_load(robot):
    spec, plant, mc = setup(robot, load={"arm": [0.0, 80.0 * 9.81, 0.0, 0.0, 0.0]})
    mc.run(1.0)                                          # the integrator takes up the load
    mc.load_move("arm", [0.2, 0.1, 0.25, 2.3, 0.1])
    mc.start("arm")
    mc.run(0.5)
    mc.estop()
    assert mc.wait(timeout=5).reason == "estop"
    mc.run(0.5)
    before = plant.true_positions("arm")
    mc.reset()
    mc.run(0.5)
    band = spec.group("arm").column("in_position")
    assert np.all(np.abs(plant.true_positions("arm") - before) <= band)
    assert not mc.faults
