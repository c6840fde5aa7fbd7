"""The best cycle any layout allows (issue 18): its pieces are lower bounds of what a real
blended cycle takes, and the layout search finds no worse than a given layout."""
from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest
from hypothesis import assume, given, settings, strategies as st

from motion import cycle_feasibility as cf
from motion.pickplace import CycleParams, brick_cycle
from motion.profiles import rest_to_rest_duration
from motion.robot import load_robot

ROBOT = load_robot()
ARM = ROBOT.arm
BLEND = replace(CycleParams(), transfer_method="blend", clearance_band=0.08, grip_overlap=0.005,
                mortar_station=(0.57, -0.63, 0.20, 0.733), mortar_pass_length=0.215, approach_height=0.10,
                retract_height=0.10)
TOL_TIME = 2e-3  # [s] two servo periods: sampled phases end on whole ticks
CASES = [((0.3, 0.7, 0.10, 0.0), (0.9, 0.0, -0.30, 0.3)),
         ((0.95, -0.1, 0.20, 1.2), (0.6, -1.1, -0.45, -0.4)),
         ((-0.6, -0.9, 0.15, 0.0), (0.9, 0.5, 0.05, 1.57))]
LEGS = ("return", "transfer", "transfer_place")


@settings(max_examples=60, deadline=None, derandomize=True)
@given(st.floats(0.0, 3.0), st.floats(0.1, 2.0), st.floats(0.1, 3.0))
def test_moving_time_from_rest_is_the_trapezoid(d, v, a) -> None:
    t = cf._moving_time(d, 0.0, 0.0, v, a)
    assert t == pytest.approx(rest_to_rest_duration(d, v, a), rel=1e-9, abs=1e-12)


@settings(max_examples=100, deadline=None, derandomize=True)
@given(st.floats(-1.0, 1.0), st.lists(st.tuples(st.floats(-1.0, 1.0), st.floats(0.01, 1.0)), min_size=1, max_size=6))
def test_moving_time_is_never_beaten_by_a_move_within_the_limits(f0, pieces) -> None:
    """Any move within |v| <= V, |a| <= A takes at least the bound: random piecewise-constant
    accelerations from a random start speed, integrated exactly."""
    V, A = 1.0, 1.0
    v, x, t = f0 * V, 0.0, 0.0
    for fa, dt in pieces:
        acc = fa * A
        x += v * dt + 0.5 * acc * dt * dt
        v += acc * dt
        t += dt
        assume(abs(v) <= V)  # speed is linear in each piece: within V at the ends is within V
    assert float(cf._moving_time(x, f0 * V, v, V, A)) <= t + 1e-9


@pytest.mark.parametrize("pick,place", CASES)
def test_leg_and_fixed_bounds_are_below_the_blended_cycle(pick, place) -> None:
    """Every piece of the feasibility figure is at most what the blended cycle through the same
    poses takes: each free transfer from its own end states, and the fixed work."""
    q0 = ARM.inverse(ARM.brick_tool_pose(place[0], place[1], place[2] + BLEND.band, place[3]))
    c = brick_cycle(ARM, ARM.brick_tool_pose(*pick), ARM.brick_tool_pose(*place), BLEND, start_q=q0)
    d = c.breakdown()
    for name in LEGS:
        ph = c.phase(name)
        i0, i1 = int(round(ph.t0 / BLEND.dt)), int(round(ph.t1 / BLEND.dt))
        lb = float(cf.leg_bound(ARM, c.q[i0], c.qd[i0], c.q[i1], c.qd[i1], BLEND.transfer_scales))
        assert 0.0 < lb <= d[name] + TOL_TIME, (name, lb, d[name])
    fx = cf.fixed_phases(cf.work_of(BLEND))
    assert fx["pick_approach+grip"] <= d["pick_approach"] + d["grip"] + TOL_TIME
    assert fx["place_approach+placement"] <= d["place_approach"] + d["placement"] + TOL_TIME
    for name in ("pick_retract", "mortar_pass", "release", "place_retract"):
        assert fx[name] <= d[name] + TOL_TIME, name


def test_on_the_vertical_lines_only_the_lift_and_the_pitch_move() -> None:
    """What leg_bound's rest-to-rest joints rest on: theta1, d3 and the roll stand still on a
    vertical line, d2 moves at the tool speed over k."""
    q, qd, ok = cf.line_rates(ARM, [[0.9, -0.4, 0.1, 0.3], [-0.5, 1.2, -0.4, 1.0]], [0, 0, -1.0], 0.1)
    assert ok.all()
    assert np.allclose(qd[:, [0, 2, 4]], 0.0, atol=1e-6)
    assert np.allclose(qd[:, 1], -0.1 / ARM.k, rtol=1e-3)


def _footprint():
    pl = ROBOT.platform
    ax = pl.arm_base[0]
    return (-pl.length / 2 - ax, pl.length / 2 - ax, -pl.width / 2, pl.width / 2)


def test_best_layout_is_no_worse_than_a_given_one_and_stricter_rules_cost_time() -> None:
    w = cf.work_of(BLEND)
    mounts = {n: ROBOT.mortar_applicator.in_arm_frame(n, ROBOT.platform.arm_base) for n in ("right", "front_right")}
    f = cf.best_layout(ARM, mounts, [0.15], [-0.3, 0.0], w, _footprint())
    assert f.mount in mounts and f.cycle_s == pytest.approx(sum(f.fixed.values()) + sum(f.transfers.values()))
    assert 3600 / f.cycle_s == pytest.approx(f.bricks_per_hour)
    # a given admissible layout: pick ahead of the vehicle, place beside it (right mount)
    one = {"right": mounts["right"]}
    g = cf.best_layout(ARM, one, [0.15], [-0.3, 0.0], w, _footprint())
    assert f.cycle_s <= g.cycle_s + 1e-9
    # pallet and wall further apart, or a slower mortar pass: never a shorter cycle
    far = cf.best_layout(ARM, mounts, [0.15], [-0.3, 0.0], w, _footprint(), separation=0.8)
    slow = cf.best_layout(ARM, mounts, [0.15], [-0.3, 0.0], replace(w, mortar_speed=0.05), _footprint())
    assert far.cycle_s >= f.cycle_s - 1e-9 and slow.cycle_s > f.cycle_s + 1.0


def test_best_picks_at_a_stop_is_no_worse_than_any_admissible_pick_and_fewer_mounts_cost_time() -> None:
    w = cf.work_of(BLEND)
    app, base = ROBOT.mortar_applicator, ROBOT.platform.arm_base
    mounts = {n: app.in_arm_frame(n, base) for n in ("right", "front_right")}
    places = np.array([[0.7, -1.1, -0.45, 0.3], [1.0, -0.9, -0.2, 0.3]])
    f = cf.best_picks(ARM, mounts, places, [0.15], w, _footprint())
    one = cf.best_picks(ARM, {"left": app.in_arm_frame("left", base)}, places, [0.15], w, _footprint())
    assert f.cycle_s <= one.cycle_s + 1e-9
    # one explicit pick ahead of the vehicle (admissible: outside the footprint and clear of the wall)
    m = mounts[f.mount]
    h = 0.5 * w.pass_length
    c, s = np.cos(m[3]), np.sin(m[3])
    qm, vm, _ = cf.line_rates(ARM, [[m[0] - h * c, m[1] - h * s, m[2], m[3]], [m[0] + h * c, m[1] + h * s, m[2], m[3]]],
                              [c, s, 0.0], w.mortar_speed)
    qp, vp, _ = cf.line_rates(ARM, [[1.2, 0.0, 0.15 + w.band, 0.0]], [0, 0, 1.0], w.retract_speed)
    qpd, vpd, _ = cf.line_rates(ARM, [[1.2, 0.0, 0.15 + w.band, 0.0]], [0, 0, -1.0], w.approach_speed)
    qp[:, 4] = qpd[:, 4] = qm[0, 4]
    ql, vl, _ = cf.line_rates(ARM, places + [0, 0, w.band, 0], [0, 0, -1.0], w.approach_speed)
    explicit = (cf.leg_bound(ARM, ql, 0.0, qpd, vpd, w.scales) + cf.leg_bound(ARM, qp, vp, qm[0], vm[0], w.scales)
                + cf.leg_bound(ARM, qm[1], vm[1], ql, vl, w.scales))
    assert f.cycle_s <= sum(f.fixed.values()) + float(np.mean(explicit)) + 1e-9


def test_a_real_pallet_costs_more_than_picking_each_brick_where_it_suits() -> None:
    """Every slot of a pallet used: never a shorter cycle than the best pick point per brick;
    and a one-slot pallet small enough sits where that point is (to a grid step)."""
    w = cf.work_of(BLEND)
    mounts = {"front_right": ROBOT.mortar_applicator.in_arm_frame("front_right", ROBOT.platform.arm_base)}
    free = cf.best_layout(ARM, mounts, [0.15], [-0.3], w, _footprint(), pick_clear=0.15, separation=0.1)
    slots = np.array([[x, y] for x in (-0.4, 0.0, 0.4) for y in (-0.2, 0.2)])
    deck = cf.best_pallet_layout(ARM, mounts, [0.15], [-0.3], w, _footprint(), slots, (0.6, 0.4),
                                 pick_clear=0.1, separation=0.1)
    tiny = cf.best_pallet_layout(ARM, mounts, [0.15], [-0.3], w, _footprint(), np.zeros((1, 2)), (0.05, 0.05),
                                 pick_clear=0.1, separation=0.1)
    assert deck.cycle_s > free.cycle_s
    assert tiny.cycle_s <= deck.cycle_s + 1e-9
    assert tiny.cycle_s >= free.cycle_s - 0.3  # the same best point, up to the grid and the gaps


def test_a_real_pallet_at_a_stop_costs_at_least_the_best_pick_per_brick() -> None:
    w = cf.work_of(BLEND)
    mounts = {"right": ROBOT.mortar_applicator.in_arm_frame("right", ROBOT.platform.arm_base)}
    places = np.array([[0.7, -1.1, -0.45, 0.3], [1.0, -0.9, -0.2, 0.3]])
    per_brick = cf.best_picks(ARM, mounts, places, [0.15], w, _footprint(), pick_clear=0.15, separation=0.1)
    slots = np.array([[x, y] for x in (-0.4, 0.0, 0.4) for y in (-0.2, 0.2)])
    pallet = cf.best_pallet_layout(ARM, mounts, [0.15], (), w, _footprint(), slots, (0.6, 0.4), pick_clear=0.1,
                                   separation=0.1, places=places)
    assert pallet.cycle_s >= per_brick.cycle_s - 1e-9
