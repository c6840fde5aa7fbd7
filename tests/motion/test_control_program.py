"""The contour buffer (motion.control.program): a brick cycle goes to the controller as
segments relative to each phase's start (RMRC support points for the lines, blends / PTP for
the transfers), interpolated in the controller; joined segments do not stop."""
from __future__ import annotations

import math

import numpy as np
import pytest

from motion.control import TrajectoryError
from motion.control.program import PTP, Blend, Contour, Dwell, program_buffer
from motion.pickplace import CycleParams, brick_cycle
from motion.profiles import SplineSupport
from tests.motion.control_rig import robot, setup  # noqa: F401 (robot is a fixture)

TOL_LINE = 5e-5  # [m] the servo reference's tool point off the ideal line on the linear phases
TOL_PLAN = 1e-6  # [rad | m] the controller's interpolation against the planned cycle
MOVING = 1e-3  # [rad/s | m/s] reference speed norm that counts as moving


def _pose(arm, r, phi, z, yaw):
    return arm.brick_tool_pose(r * math.cos(phi), r * math.sin(phi), z, yaw)


def _cycle(robot, mc, method):
    arm = robot.arm
    return brick_cycle(arm, _pose(arm, 1.1, -0.9, 0.1, 0.3), _pose(arm, 1.7, 0.4, 1.2, 1.0),
                       CycleParams(transfer_method=method), start_q=mc.reference("arm"))


def _line_distance(P, a, b):
    ab = b - a
    s = np.clip((P - a) @ ab / (ab @ ab), 0.0, 1.0)
    return np.linalg.norm(P - (a + s[:, None] * ab), axis=1)


ENDS = {"pick_approach": ("pick_above", "pick"), "pick_retract": ("pick", "pick_retract"),
        "mortar_pass": ("mortar_start", "mortar_end"), "place_approach": ("place_above", "place_settle"),
        "placement": ("place_settle", "place"), "place_retract": ("place", "place_retract")}


@pytest.mark.parametrize("method", ["blend", "ptp", "gear"])
def test_brick_cycle_runs_from_the_contour_buffer_on_the_lines(robot, method):
    spec, plant, mc = setup(robot)
    cyc = _cycle(robot, mc, method)
    # what goes in is the program (support points for the lines), not the cycle's samples
    lines = [s for s in cyc.program if s.method == "linear"]
    assert lines and all(isinstance(s, Contour) for s in lines)
    assert all(np.allclose(s.points[0], 0.0) and len(s.times) < 0.2 * cyc.duration / mc.period for s in lines)
    assert {s.method for s in cyc.program if s.name.startswith(("transfer", "return"))} == {method}
    mc.enable_trace()
    spans = mc.load_program("arm", cyc.program)
    assert [s.name for s in spans] == [p.name for p in cyc.phases]
    assert [s.method for s in spans] == [p.method for p in cyc.phases]
    # a gear segment starts on the next servo tick (it steps whole counts per tick): 3 of them
    tol = 3 * mc.period if method == "gear" else 1e-9
    for s, p in zip(spans, cyc.phases):
        assert s.t0 == pytest.approx(p.t0, abs=tol) and s.t1 == pytest.approx(p.t1, abs=tol)
    t_start = mc.time
    mc.start("arm")
    res = mc.wait("arm", timeout=cyc.duration + 3)
    assert res.ok, res
    tr = mc.trace("arm")
    t = tr["t"] - t_start                   # row k of the buffer is the reference of the tick at k periods
    # the controller's interpolation is the planned cycle
    if method != "gear":
        k = (t >= 0) & (t <= cyc.duration)
        qi = np.stack([np.interp(t[k], cyc.t, cyc.q[:, d]) for d in range(5)], axis=1)
        assert np.abs(tr["q_ref"][k] - qi).max() < TOL_PLAN
    # RMRC support points + the controller's spline: on the line in the servo reference
    arm = robot.arm
    for s in spans:
        if s.name not in ENDS:
            continue
        a, b = (cyc.poses[n][:3, 3] for n in ENDS[s.name])
        kk = (t >= s.t0) & (t <= s.t1)
        P = arm.forward_batch(tr["q_ref"][kk])[:, :3, 3]
        assert _line_distance(P, a, b).max() < TOL_LINE, s.name


def test_blended_cycle_does_not_stop_between_its_segments(robot):
    spec, plant, mc = setup(robot)
    cyc = _cycle(robot, mc, "blend")
    buf, spans = program_buffer(mc.reference("arm"), cyc.program, spec.group("arm").column("v_max"),
                                spec.group("arm").column("a_max"), mc.period)
    sp = {s.name: s for s in spans}
    t = np.arange(buf.shape[0]) * mc.period
    # transfer -> mortar pass -> transfer_place -> place_approach -> placement: one motion
    k = (t > sp["transfer"].t0 + 0.05) & (t < sp["placement"].t1 - 0.05)
    assert np.linalg.norm(buf[k, 1], axis=1).min() > MOVING
    # velocity continuous at every join (no jump of more than a tick's acceleration)
    dv = np.abs(np.diff(buf[:, 1], axis=0))
    assert np.all(dv <= spec.group("arm").column("a_max") * mc.period * 1.05 + 1e-12)


def test_multi_segment_program_joins_without_stopping(robot):
    spec, plant, mc = setup(robot)
    arm = spec.group("arm")
    v, a, j = arm.column("v_max"), arm.column("a_max"), arm.column("j_max")
    ve = np.array([0.05, 0.0, 0.02, 0.0, 0.0])
    segs = [Contour("out", np.array([[0, 0, 0, 0, 0], [0.01, 0, 0.004, 0, 0], [0.04, 0, 0.015, 0, 0]]),
                    np.array([0.0, 0.6, 1.2]), v_end=ve),
            Blend("via", np.array([0.2, 0.0, 0.05, -0.1, 0.1]), ve, np.zeros(5), v, a, j),
            Contour("in", np.array([[0.05, 0, 0.02, 0, 0], [0.08, 0, 0.03, 0, 0]]), np.array([1.0, 1.8])),
            Dwell("hold", 0.2),
            PTP("back", np.array([-0.1, 0.0, -0.03, 0.05, -0.05]), v, a, j, "trapezoid")]
    mc.enable_trace()
    q0 = mc.reference("arm")
    spans = mc.load_program("arm", segs)
    assert [s.method for s in spans] == ["contour", "blend", "contour", "dwell", "ptp"]
    t_start = mc.time
    mc.start("arm")
    assert mc.wait("arm", timeout=spans[-1].t1 + 3).ok
    tr = mc.trace("arm")
    t = tr["t"] - t_start
    k = (t > 0.3) & (t < spans[2].t1 - 0.3)
    assert np.linalg.norm(tr["qd_ref"][k], axis=1).min() > MOVING       # through both joins
    # relative segments add up: the end is the sum of the displacements
    total = np.array([0.04, 0, 0.015, 0, 0]) + segs[1].delta + np.array([0.08, 0, 0.03, 0, 0]) + segs[4].delta
    assert np.allclose(mc.reference("arm"), q0 + total, atol=1e-12)


def test_program_refusals_name_the_segment(robot):
    spec, plant, mc = setup(robot)
    arm = spec.group("arm")
    v, a, j = arm.column("v_max"), arm.column("a_max"), arm.column("j_max")
    moving = Contour("c", np.array([[0.02, 0, 0, 0, 0]]), np.array([0.5]), v_end=[0.05, 0, 0, 0, 0])
    with pytest.raises(TrajectoryError) as ei:
        mc.load_program("arm", [moving, PTP("p", np.zeros(5), v, a, j)])
    assert ei.value.code == "segment_join" and "(p)" in ei.value.path
    with pytest.raises(TrajectoryError) as ei:
        mc.load_program("arm", [moving])
    assert ei.value.code == "segment_join"
    with pytest.raises(TrajectoryError) as ei:           # 0.5 rad in 0.1 s is too fast for theta1
        mc.load_program("arm", [Contour("fast", np.array([[0.5, 0, 0, 0, 0]]), np.array([0.1]))])
    assert ei.value.code in ("velocity_limit", "acceleration_limit") and "fast" in ei.value.path
    with pytest.raises(TrajectoryError) as ei:
        mc.load_program("arm", [moving, Contour("d", np.array([[0.01, 0, 0, 0, 0]]), np.array([0.3]),
                                                v_start=np.zeros(5))])
    assert ei.value.code == "segment_join"
    with pytest.raises(TrajectoryError):
        mc.load_program("arm", [])
    assert mc.group("arm").pending is None


def test_spline_window_is_the_restriction():
    rng = np.random.default_rng(3)
    t = np.cumsum(np.r_[0.0, rng.uniform(0.05, 0.2, 12)])
    sup = SplineSupport(t, rng.normal(size=(13, 2)), np.array([0.3, -0.1]), np.array([0.0, 0.2]))
    cs = sup.spline()
    for t0, t1 in ((0.0, 0.7), (0.7, t[-1]), (t[3], t[8]), (0.33, 0.91)):
        w = sup.window(t0, t1).spline()
        tt = np.linspace(t0, t1, 50)
        assert np.allclose(w(tt - t0), cs(tt), atol=1e-10)
        assert np.allclose(w(tt - t0, 1), cs(tt, 1), atol=1e-8)


from hypothesis import event, given, settings, strategies as st  # noqa: E402

V = np.array([0.5, 0.12, 0.12, 1.0, 1.5])     # [rad/s | m/s] the arm's limits (description)
A = np.array([0.7, 0.15, 0.15, 1.5, 2.0])
J = np.array([3.5, 1.0, 1.0, 8.0, 10.0])


@settings(max_examples=25, deadline=None, derandomize=True)
@given(st.lists(st.tuples(st.sampled_from(["contour", "blend", "dwell"]),
                          st.lists(st.floats(-1, 1), min_size=5, max_size=5),
                          st.floats(0.0, 0.6), st.floats(0.5, 3.0)), min_size=1, max_size=4))
def test_any_program_is_continuous_within_limits_or_refused(segs):
    """A program of random segments is either refused naming a segment, or its reference is
    continuous in position and velocity at every tick and within 105 % of the v / a limits."""
    program, moving = [], False
    for i, (kind, d, f, T) in enumerate(segs):
        d = np.array(d) * np.array([0.2, 0.04, 0.04, 0.2, 0.2])
        last = i == len(segs) - 1
        ve = np.zeros(5) if last else f * 0.3 * V * np.sign(d)
        if kind == "contour":
            program.append(Contour(f"c{i}", np.array([0.5 * d, d]), np.array([0.5 * T, T]), v_end=ve))
        elif kind == "blend":
            program.append(Blend(f"b{i}", d, ve, np.zeros(5), V, A, J))
        else:
            program.append(Dwell(f"d{i}", 0.1 * T))
        moving = bool(np.any(ve))
    assert not moving
    period = 0.001
    try:
        buf, spans = program_buffer(np.zeros(5), program, V, A, period)
    except TrajectoryError as exc:
        assert exc.path.startswith("segments[") or exc.path in ("v_max", "a_max")
        event(f"refused: {exc.code}")
        return
    event("accepted")
    assert [s.name for s in spans] == [s.name for s in program]
    assert all(a.t1 == pytest.approx(b.t0, abs=1e-12) for a, b in zip(spans, spans[1:]))
    assert np.all(np.abs(buf[:, 1]) <= 1.05 * V + 1e-12) and np.all(np.abs(buf[:, 2]) <= 1.05 * A + 1e-12)
    # continuity: a tick's change of position / velocity is what the limits allow in a period
    assert np.all(np.abs(np.diff(buf[:, 0], axis=0)) <= 1.05 * V * period + 1e-12)
    assert np.all(np.abs(np.diff(buf[:, 1], axis=0)) <= 1.05 * A * period + 1e-9)
    assert np.allclose(buf[-1, 1], 0.0) and np.allclose(buf[0, 0], 0.0)


def test_a_part_without_support_points_goes_in_through_its_samples():
    from motion.contour_program import TransferLimits, part_segment
    from motion.profiles import ptp

    q0, q1 = np.zeros(5), np.array([0.3, 0.05, -0.04, 0.2, -0.3])
    tr = ptp(q0, q1, V, A, J)                               # sampled, no support: e.g. a new part kind
    seg = part_segment("other", tr, "other", TransferLimits(V, A, J))
    assert isinstance(seg, Contour) and len(seg.times) < len(tr.t) / 5
    buf, spans = program_buffer(q0, [seg], V, A, 0.001)
    assert spans[0].method == "other" and spans[0].t1 == pytest.approx(tr.duration, abs=1e-9)
    assert np.abs(buf[:, 0] - tr.q[:len(buf)]).max() < 1e-6
