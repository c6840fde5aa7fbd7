"""Reference modes of the control core against SimplePlant: sampled trajectories, contouring,
electronic gearing, breakpoint homing, jog."""
from __future__ import annotations

import numpy as np
import pytest

from motion.cartesian import support_points, to_joints_ik
from motion.control import MoveRequest, SoftLimitError, TrajectoryError
from motion.control.reference import contour_buffer
from motion.profiles import ptp
from tests.motion.control_rig import ARM_HOME, robot, setup  # noqa: F401 (robot is a fixture)

TOL_SUPPORT = 1e-4         # [rad | m] executed path through every contour support point
TOL_LINE = 3e-5            # [-] gear path: deviation from the joint line relative to its length (the eq.-3 master may have the coarsest encoder: its whole counts ripple the slaves)
LIMIT_SLACK = 1.0 + 1e-6   # samples may touch the limits, never exceed them


def _distance_to_polyline(p: np.ndarray, path: np.ndarray) -> float:
    """Euclidean distance [joint units] from point p (n,) to the polyline through path (K, n)."""
    a, b = path[:-1], path[1:]
    d = b - a
    dd = np.einsum("ij,ij->i", d, d)
    t = np.clip(np.einsum("ij,ij->i", p - a, d) / np.where(dd > 0, dd, 1.0), 0.0, 1.0)
    return float(np.min(np.linalg.norm(a + t[:, None] * d - p, axis=1)))


def test_load_sampled_trajectory_and_profile_request(robot):
    spec, plant, mc = setup(robot)
    arm = spec.group("arm")
    q1 = np.array([0.4, 0.1, 0.3, 2.2, 0.5])
    jt = ptp(ARM_HOME, q1, arm.column("v_max"), arm.column("a_max"), arm.column("j_max"), kind="trapezoid")
    dur = mc.load_trajectory("arm", jt)
    assert dur == pytest.approx(jt.duration, abs=mc.period)
    mc.start("arm")
    assert mc.wait("arm", timeout=dur + 2).ok
    assert np.allclose(plant.true_positions("arm"), q1, atol=6e-5)
    # a profile request through the same call
    mc.load_trajectory("arm", MoveRequest(ARM_HOME, profile="scurve"))
    mc.start("arm")
    assert mc.wait("arm", timeout=30).ok
    # a trajectory that does not start where the arm is
    back = ptp(q1, ARM_HOME, arm.column("v_max"), arm.column("a_max"), kind="trapezoid")
    with pytest.raises(TrajectoryError) as ei:
        mc.load_trajectory("arm", back)
    assert ei.value.code == "trajectory_start_mismatch"
    # a trajectory above the velocity limit
    fast = ptp(ARM_HOME, q1, 3 * arm.column("v_max"), 3 * arm.column("a_max"), kind="trapezoid")
    with pytest.raises(TrajectoryError) as ei:
        mc.load_trajectory("arm", fast)
    assert ei.value.code in ("velocity_limit", "acceleration_limit")


def test_contour_through_support_points_within_limits(robot):
    spec, plant, mc = setup(robot)
    arm_spec = spec.group("arm")
    v_max, a_max = arm_spec.column("v_max"), arm_spec.column("a_max")
    # support points of a linear Cartesian move (closed-form IK), fed relative to the start
    T0 = robot.arm.brick_tool_pose(1.6, 0.3, 0.8, 0.0)     # gripper vertical, as for bricks
    T1 = robot.arm.brick_tool_pose(1.4, -0.3, 1.1, 0.0)
    sp = support_points(T0, T1, support_dt=0.05)
    qs = to_joints_ik(robot.arm, sp)
    mc.load_move("arm", qs[0])
    mc.start("arm")
    assert mc.wait("arm", timeout=20).ok
    rel = qs - qs[0]
    # without the Cartesian timing: chord-parameterised spline, time-scaled to the limits
    buf = contour_buffer(rel[1:], v_max, a_max, mc.period, start=qs[0])
    assert np.all(np.abs(buf[:, 1]) <= v_max * LIMIT_SLACK)
    assert np.all(np.abs(buf[:, 2]) <= a_max * LIMIT_SLACK)
    mc.enable_trace()
    for times in (None, sp.t):
        mc.load_move("arm", qs[0]); mc.start("arm"); assert mc.wait("arm", timeout=20).ok
        n0 = mc.state.trace.count
        dur = mc.load_contour("arm", rel[1:] if times is None else rel, times=times)
        mc.start("arm")
        res = mc.wait("arm", timeout=dur + 2)
        assert res.ok, res
        tr = mc.trace("arm")
        q, qd_ref = tr["q"][n0:], tr["qd_ref"][n0:]
        assert np.all(np.abs(qd_ref) <= v_max * LIMIT_SLACK)
        # the executed path passes through every support point
        for p in qs:
            d = _distance_to_polyline(p, q)
            assert d < TOL_SUPPORT, (p, d)
            assert _distance_to_polyline(p, tr["q_ref"][n0:]) < 1e-6
        assert np.allclose(plant.true_positions("arm"), qs[-1], atol=6e-5)
    # a contour leaving the soft limits is refused before anything moves
    with pytest.raises(SoftLimitError):
        mc.load_contour("arm", np.array([[0.0, 0.5, 0.0, 0.0, 0.0]]))


def test_gear_move_is_straight_in_joint_space(robot):
    spec, plant, mc = setup(robot)
    p_i = mc.reference("arm")
    p_f = np.array([0.9, 0.2, 0.35, 1.6, -0.7])
    mc.enable_trace()
    dur = mc.load_gear_move("arm", p_f, profile="trapezoid")
    mc.start("arm")
    res = mc.wait("arm", timeout=dur + 2)
    assert res.ok
    tr = mc.trace("arm")
    d = p_f - p_i
    res_ = spec.group("arm").column("resolution")
    # reference: on the line (to the encoder counts), the master axis advancing monotonically
    s = (tr["q_ref"] - p_i) @ d / (d @ d)
    off_ref = tr["q_ref"] - (p_i + s[:, None] * d)
    # to the counts: a slave's own, or the eq.-3 master's whole counts geared onto it
    m = int(np.argmax(np.abs(d)))
    quant = np.maximum(res_, np.abs(d / d[m]) * res_[m])
    assert np.all(np.abs(off_ref) <= 2 * quant + 1e-12)
    assert np.all(np.diff(s) >= -1e-12)
    # executed: straight within a tiny fraction of the path
    s_q = (tr["q"] - p_i) @ d / (d @ d)
    off = np.linalg.norm(tr["q"] - (p_i + s_q[:, None] * d), axis=1) / np.linalg.norm(d)
    assert off.max() < TOL_LINE, off.max()
    assert np.all(np.abs(plant.true_positions("arm") - p_f) < 6e-5)


SWITCH_NOISE = 2e-5  # [rad | m] the description's switch repeatability: the switches chatter


def test_homing_finds_switches_and_sets_zeros(robot):
    offset = {"arm": [0.7, -0.05, 0.11, -1.3, 0.4], "leveling": [0.01, -0.02, 0.03, 0.004]}
    spec, plant, mc = setup(robot, encoder_offset=offset, switch_noise=SWITCH_NOISE)
    # before homing the controller believes the encoders
    assert not np.allclose(mc.positions("arm"), plant.true_positions("arm"), atol=1e-3)
    mc.home("arm")
    mc.home("leveling")
    res = mc.wait("arm", "leveling", timeout=60)
    assert res.ok, res
    for g in ("arm", "leveling"):
        st = mc.status(g)
        assert st.homed.all()
        ax = spec.group(g)
        fine_speed = ax.column("v_max") / 4 / 10
        tol = fine_speed * mc.period / 2 + 2 * ax.column("resolution") + 4 * SWITCH_NOISE
        err = np.abs(mc.positions(g) - plant.true_positions(g))
        assert np.all(err <= tol + 1e-9), (g, err, tol)
        # backed off the switch: no switch active, no fault, axes just inside their soft limits
        assert not plant.read_limit_switches(g).any() and not mc.fault_log
        assert np.all(mc.positions(g) >= ax.column("soft_min") - 1e-6)
    # after homing a move goes where it should in true coordinates
    mc.load_move("arm", ARM_HOME)
    mc.start("arm")
    assert mc.wait("arm", timeout=60).ok
    assert np.allclose(plant.true_positions("arm"), ARM_HOME, atol=3e-4)


def test_vehicle_wheels_zero_in_place(robot):
    spec, plant, mc = setup(robot, encoder_offset={"vehicle": [12.0, -3.0, 0.0]})
    mc.home("vehicle", axes=[0, 1])       # wheels have no switch: zero where they stand
    assert mc.wait("vehicle", timeout=1).ok
    assert np.allclose(mc.positions("vehicle")[:2], 0.0, atol=1e-4)
    assert mc.status("vehicle").homed[:2].all()


def test_jog_brakes_at_the_soft_limit(robot):
    spec, plant, mc = setup(robot)
    mc.jog("arm", [0.0, 0.1, 0.0, 0.0, 0.0])
    mc.run(8.0)
    hi = spec.group("arm").axes[1].soft_max
    st = mc.status("arm")
    assert st.reference[1] <= hi + 1e-9
    assert st.reference[1] > hi - 2e-3
    assert abs(st.reference_velocity[1]) < 1e-9
    mc.stop("arm")
    assert mc.wait("arm", timeout=2).ok
    assert not mc.faults


from hypothesis import given, settings, strategies as st  # noqa: E402


@settings(max_examples=25, deadline=None, derandomize=True)
@given(seed=st.integers(0, 10_000), m=st.integers(2, 12), timed=st.booleans())
def test_contour_buffer_respects_limits_and_interpolates(seed, m, timed):
    rng = np.random.default_rng(seed)
    n = 3
    v_max = np.array([0.6, 0.12, 1.0])
    a_max = np.array([0.8, 0.15, 1.5])
    steps = rng.uniform(-0.05, 0.05, (m, n)) * np.array([4.0, 1.0, 6.0])
    pts = np.cumsum(steps, axis=0)
    times = np.cumsum(rng.uniform(0.05, 0.3, m)) if timed else None
    buf = contour_buffer(pts, v_max, a_max, 0.001, times=times, start=np.zeros(n))
    assert np.all(np.abs(buf[:, 1]) <= v_max * LIMIT_SLACK)
    assert np.all(np.abs(buf[:, 2]) <= a_max * LIMIT_SLACK)
    assert np.allclose(buf[0, 0], 0.0) and np.allclose(buf[-1, 0], pts[-1])
    assert np.allclose(buf[-1, 1:], 0.0)
    for p in pts:
        assert _distance_to_polyline(p, buf[:, 0]) < 1e-6


@pytest.mark.parametrize("call", [
    lambda mc: mc.load_move("arm", [0.0, 0.0]),  # wrong length: was a numpy broadcast ValueError
    lambda mc: mc.load_move("arm", "home"),
    lambda mc: mc.load_move("arm", ARM_HOME, v_max=float("nan")),
    lambda mc: mc.load_gear_move("arm", [0.0, 0.0]),
    lambda mc: mc.jog("arm", [float("nan")] * 5),  # a NaN velocity reached the servo
    lambda mc: mc.load_breakpoint("arm", [7]),  # no axis 7 in a 5-axis group
    lambda mc: mc.load_breakpoint("arm", [0], speed=float("nan")),
    lambda mc: mc.load_breakpoint("arm", [0], speed=-1.0),
], ids=["move-short", "move-str", "move-nan-limit", "gear-short", "jog-nan", "home-axis", "home-nan", "home-neg"])
def test_bad_motion_arguments_are_trajectory_errors(robot, call):
    spec, plant, mc = setup(robot)
    with pytest.raises(TrajectoryError) as info:
        call(mc)
    assert info.value.path.startswith("arm")


@pytest.mark.parametrize("call, field", [
    (lambda mc: mc.wait("arm", timeout=float("nan")), "timeout"),  # was "cannot convert NaN to integer"
    (lambda mc: mc.wait("arm", timeout=-1.0), "timeout"),
    (lambda mc: mc.run(float("nan")), "seconds"),
    (lambda mc: mc.enable_trace(0), "decimate"),
])
def test_bad_run_arguments_are_config_errors(robot, call, field):
    from motion.control import ControlConfigError

    spec, plant, mc = setup(robot)
    with pytest.raises(ControlConfigError) as info:
        call(mc)
    assert info.value.path == field
