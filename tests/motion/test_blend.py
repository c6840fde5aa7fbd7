"""Blended brick cycles (issue 18) and the paper's trajectory types (issue 22): limits,
continuity, straight lines in the clearance band, RMRC support points through the controller's
contour buffer, and the time-optimal bound."""
from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

from motion.blend import State, segment, within
from motion.cartesian import CartesianLimits, support_points, to_joints_rmrc
from motion.cycle_blend import BAND_TOL
from motion.cycle_bound import cycle_bound, path_time
from motion.pickplace import CycleParams, brick_cycle
from motion.profiles import ptp
from motion.robot import load_robot
from tests.motion.control_rig import robot, setup  # noqa: F401 (fixture)

ARM = load_robot().arm
LO, HI = ARM.joint_limits[:, 0], ARM.joint_limits[:, 1]
DT = 0.001  # [s] servo period
LIMIT_SLACK = 1e-6  # [-] relative overshoot of a sampled limit accepted (rounding)
LINE_TOL = 5e-5  # [m] straight lines: 0.05 mm (issue 22)
JUMP = 5.0  # [-] a step of qdd over one tick may be this many times j_max dt (no jumps)
SETTINGS = settings(max_examples=20, deadline=None, derandomize=True)
BLEND = replace(CycleParams(), transfer_method="blend", clearance_band=0.08, grip_overlap=0.005)

# (pick, place) brick poses (x, y, z, yaw) in the arm base frame: in front, to the side, behind
CASES = [
    ((0.3, 0.7, 0.10, 0.0), (0.9, 0.0, 0.30, 0.3)),
    ((-0.6, 0.5, 0.05, 1.2), (0.8, -0.3, 0.45, -0.4)),
    ((0.7, -0.2, 0.25, 0.0), (0.2, 0.85, 0.10, 1.57)),
]


def _state(u: np.ndarray, frac: float) -> State:
    q = LO + (HI - LO) * (0.2 + 0.6 * u[:5])
    return State(q, frac * ARM.v_max * (2 * u[5:10] - 1), 0.5 * frac * ARM.a_max * (2 * u[10:15] - 1))


def _span(c, name: str) -> tuple[int, int]:
    """Sample indices of a phase's first and last samples."""
    ph = c.phase(name)
    return int(np.searchsorted(c.t, ph.t0 - 1e-9)), int(np.searchsorted(c.t, ph.t1 - 1e-9))


def _continuous(q, qd, qdd, v, a, j) -> None:
    assert np.all(np.abs(np.diff(q, axis=0)) <= v * DT * (1 + 1e-3) + 1e-9)
    assert np.all(np.abs(np.diff(qd, axis=0)) <= a * DT * (1 + 1e-3) + 1e-9)
    assert np.all(np.abs(np.diff(qdd, axis=0)) <= JUMP * j * DT + 1e-9)


@SETTINGS
@given(st.lists(st.floats(0, 1), min_size=30, max_size=30).map(np.array), st.floats(0.0, 0.5))
def test_segment_between_moving_states(u, frac) -> None:
    a, b = _state(u[:15], frac), _state(u[15:], frac)
    tr = segment(a, b, ARM.v_max, ARM.a_max, ARM.j_max, dt=DT)
    assert np.allclose(tr.q[0], a.q) and np.allclose(tr.q[-1], b.q, atol=1e-9)
    assert np.allclose(tr.qd[-1], b.qd, atol=1e-9) and np.allclose(tr.qdd[-1], b.qdd, atol=1e-9)
    assert within(tr, ARM.v_max, ARM.a_max, slack=LIMIT_SLACK)
    _continuous(tr.q, tr.qd, tr.qdd, ARM.v_max, ARM.a_max, ARM.j_max)


@pytest.mark.parametrize("pick,place", CASES)
def test_blended_cycle_limits_continuity_and_lines(pick, place) -> None:
    P, L = ARM.brick_tool_pose(*pick), ARM.brick_tool_pose(*place)
    q0 = ARM.inverse(ARM.brick_tool_pose(0.5, 0.5, 0.35, 0.0))
    c = brick_cycle(ARM, P, L, BLEND, start_q=q0)
    sv, sa, sj = BLEND.transfer_scales
    # every joint limit, sampled: velocity and acceleration (the lines within the full limits,
    # the blends within the transfer fractions) and the range
    assert np.all(np.abs(c.qd) <= ARM.v_max * (1 + LIMIT_SLACK))
    assert np.all(np.abs(c.qdd) <= ARM.a_max * (1 + LIMIT_SLACK))
    assert np.all(c.q >= LO - 1e-9) and np.all(c.q <= HI + 1e-9)
    _continuous(c.q, c.qd, c.qdd, ARM.v_max, ARM.a_max, ARM.j_max)
    methods = c.methods()
    assert methods["transfer"] == "blend" and methods["pick_approach"] == "linear"
    # the arm stops only at the grip, the placement's end (release) and the cycle's end
    speed = np.max(np.abs(c.qd) / ARM.v_max, axis=1)
    for name in ("transfer", "mortar_pass", "transfer_place"):
        assert speed[_span(c, name)[0]] > 1e-3, name
    T = ARM.forward_batch(c.q)
    band_top = {"pick_approach": c.poses["pick_above"], "place_approach": c.poses["place_above"]}
    for name, (a_key, b_key) in {"pick_approach": ("pick_above", "pick"), "pick_retract": ("pick", "pick_retract"),
                                 "place_approach": ("place_above", "place_settle"),
                                 "placement": ("place_settle", "place"),
                                 "place_retract": ("place", "place_retract"),
                                 "mortar_pass": ("mortar_start", "mortar_end")}.items():
        i0, i1 = _span(c, name)
        p = T[i0:i1 + 1, :3, 3]
        a, b = c.poses[a_key][:3, 3], c.poses[b_key][:3, 3]
        ab = b - a
        s = np.clip((p - a) @ ab / (ab @ ab), 0, 1)
        dist = np.linalg.norm(p - (a + s[:, None] * ab), axis=1)
        assert dist.max() <= LINE_TOL, (name, dist.max())
    # the blends do not cut into the band: never below the band tops they join
    for name, top in (("return", band_top["pick_approach"]), ("transfer_place", band_top["place_approach"])):
        i0, i1 = _span(c, name)
        z = T[i0:i1 + 1, 2, 3]
        assert z.min() >= min(z[0], top[2, 3]) - BAND_TOL - 1e-9, name


def test_blending_is_faster_than_stopping() -> None:
    P, L = ARM.brick_tool_pose(*CASES[0][0]), ARM.brick_tool_pose(*CASES[0][1])
    q0 = ARM.inverse(ARM.brick_tool_pose(0.5, 0.5, 0.35, 0.0))
    stop = brick_cycle(ARM, P, L, replace(BLEND, transfer_method="ptp"), start_q=q0)
    blend = brick_cycle(ARM, P, L, BLEND, start_q=q0)
    assert blend.duration < stop.duration
    assert set(stop.methods().values()) == {"ptp", "linear", "dwell"}
    # the time-optimal bound of each cycle's own path is below it
    for c, p in ((stop, replace(BLEND, transfer_method="ptp")), (blend, BLEND)):
        assert cycle_bound(ARM, c, p) < c.duration


def test_bound_of_a_trapezoid_is_its_duration() -> None:
    """A phase-synchronised trapezoid along a joint line is time-optimal for that line under
    v/a limits: the bound reproduces its closed-form duration (to 0.5 %)."""
    tr = ptp(np.zeros(5), np.array([1.0, 0.05, 0.02, 0.3, 0.2]), ARM.v_max, ARM.a_max, kind="trapezoid")
    assert path_time(tr.q[::10], ARM.v_max, ARM.a_max) == pytest.approx(tr.duration, rel=5e-3)


def test_gear_transfers_run_the_electronic_gear() -> None:
    P, L = ARM.brick_tool_pose(*CASES[0][0]), ARM.brick_tool_pose(*CASES[0][1])
    c = brick_cycle(ARM, P, L, replace(CycleParams(), transfer_method="gear"))
    assert c.methods()["transfer"] == "gear" and c.methods()["place_approach"] == "linear"
    i0, i1 = _span(c, "transfer")
    q = c.q[i0:i1 + 1]
    d = q[-1] - q[0]
    s = (q - q[0]) @ d / (d @ d)
    # a straight joint line to the encoder counts
    assert np.all(np.abs(q - (q[0] + s[:, None] * d)) <= 3 * ARM.resolution.max())


def test_rmrc_support_points_through_the_contour_buffer_stay_on_the_line(robot) -> None:  # noqa: F811
    """The paper's linear trajectory: RMRC support points, fed to the controller's contour
    buffer relative to the start, cubic-spline interpolated under its v/a limits; the servo
    reference stays within 0.05 mm of the straight line."""
    spec, plant, mc = setup(robot)
    T0 = ARM.brick_tool_pose(0.8, 0.1, 0.30, 0.2)
    T1 = ARM.brick_tool_pose(0.8, 0.1, 0.18, 0.2)
    q_start = ARM.inverse(T0)
    mc.load_move("arm", q_start)
    mc.start("arm")
    assert mc.wait("arm", timeout=30).ok
    sp = support_points(T0, T1, CartesianLimits(v=0.1, a=0.5), support_dt=0.01)
    qs = to_joints_rmrc(ARM, sp, mc.reference("arm"))
    mc.enable_trace()
    mc.load_contour("arm", qs[1:] - qs[0], times=sp.t[1:])
    mc.start("arm")
    assert mc.wait("arm", timeout=30).ok
    q_ref = mc.trace("arm")["q_ref"]
    p = ARM.forward_batch(q_ref)[:, :3, 3]
    a, b = T0[:3, 3], T1[:3, 3]
    ab = b - a
    s = np.clip((p - a) @ ab / (ab @ ab), 0, 1)
    dist = np.linalg.norm(p - (a + s[:, None] * ab), axis=1)
    assert dist.max() <= LINE_TOL, dist.max()
    assert np.linalg.norm(p[-1] - b) <= LINE_TOL
