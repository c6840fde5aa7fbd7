"""The technology rules that shorten the brick cycle's lines (issue 18, item 2):
``band-descent-at-lift-speed`` (the descent through the clearance band at the retract's speed),
``lines-at-lift-limits`` (the band's lines accelerate within the lift's limits, and the retract
faster) and ``mortar-pass-pumped-bed`` (the general-purpose mortar pass at the applicator's
delivery).
Each is named where it sets a parameter, leaves the process values it does not own alone, and
the blended cycle it gives stays within every joint limit of the robot description with its
lines straight. (The accuracy of a few simulated garden bricks with the seed rules:
tests/sim/test_run.py.)"""
from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from kbts.catalog.rules import resolve_rules
from kbts.program_params import ParameterSet, cycle_params
from motion.pickplace import CycleParams, brick_cycle
from motion.robot import load_robot
from tests.kbts.cycle_cases import BLOCK, CASES, DT, UK, cat  # noqa: F401 (cat: the catalogue fixture)

DESCENT, PASS, LINES = "band-descent-at-lift-speed", "mortar-pass-pumped-bed", "lines-at-lift-limits"
LIFT = 1  # the lift d2's index in q
ARM = load_robot().arm
LO, HI = ARM.joint_limits[:, 0], ARM.joint_limits[:, 1]
LIMIT_SLACK = 1e-6  # [-] relative overshoot of a sampled limit accepted (rounding)
JUMP = 5.0  # [-] a step of qdd over one tick may be this many times j_max dt
LINE_PHASES = ("pick_approach", "pick_retract", "mortar_pass", "place_approach", "placement", "place_retract")
LINE_TOL = 5e-5  # [m] the straight lines (as tests/motion/test_blend.py)


def test_descent_rule_names_the_approach_speed_and_keeps_the_placement(cat) -> None:
    for brick in (UK, BLOCK):
        p = resolve_rules(cat, brick, "m4")
        assert p.approach_speed.rule == DESCENT
        # the lift's speed through the same band, payload-scaled alike
        assert p.approach_speed.value == pytest.approx(p.retract_speed.value)
        assert "payload-scaling" in p.approach_speed.via
    p = resolve_rules(cat, UK, "m4")
    assert p.approach_speed.value > cat.rules["motion-default"].parameters["approach_speed"]
    # the placement stroke into the mortar is not the descent rule's: its own rules set it
    assert p.place_distance.rule != DESCENT and p.place_speed.rule == "motion-default"
    assert resolve_rules(cat, UK, "thin-bed").place_speed.rule == "mortar-pass-thin-bed"
    assert p.place_speed.value < p.approach_speed.value


def test_pass_speed_is_the_pump_delivery_over_the_bed_section(cat) -> None:
    pumped = cat.rules[PASS].parameters
    q, t = pumped["mortar_pump_delivery"], pumped["mortar_bed_thickness"]
    for brick in (UK, BLOCK, "de-nf-240x115x71"):
        p = resolve_rules(cat, brick, "m4").mortar_pass_speed
        assert p.rule == PASS and f"brick:{brick}" in p.via
        assert p.value == pytest.approx(q / (cat.brick(brick).width * t))
    # a wider bed needs more mortar a metre: the 115 mm brick passes slower than the 102.5 mm one
    assert (resolve_rules(cat, "de-nf-240x115x71", "m4").mortar_pass_speed.value
            < resolve_rules(cat, UK, "m4").mortar_pass_speed.value)
    # faster than the nozzle-alone pass the seed had (0.10 m/s) for the garden's brick
    assert resolve_rules(cat, UK, "m4").mortar_pass_speed.value > 0.10


def test_specific_mortars_set_their_own_delivery_or_speed(cat) -> None:
    p = resolve_rules(cat, UK, "m4")
    speed = {m: resolve_rules(cat, UK, m).mortar_pass_speed for m in ("m2", "m12", "thin-bed")}
    assert {m: s.rule for m, s in speed.items()} == {"m2": "mortar-pass-m2", "m12": "mortar-pass-m12",
                                                     "thin-bed": "mortar-pass-thin-bed"}
    assert PASS in speed["m2"].via and PASS in speed["m12"].via  # the bed thickness is the pump rule's
    # the mortars' order is kept: lime-rich flows faster, cement-rich and the sled slower
    assert speed["m2"].value > p.mortar_pass_speed.value > speed["m12"].value > speed["thin-bed"].value


def test_program_parameter_set_records_both_rules(cat) -> None:
    tp = resolve_rules(cat, UK, "m4")
    ps = ParameterSet(f"{UK}/m4", tp, cycle_params(tp))
    assert ps.phase("pick")["approach_speed"]["rule"] == DESCENT
    assert ps.phase("place")["approach_speed"]["rule"] == DESCENT
    assert ps.phase("mortar_pass")["mortar_pass_speed"]["rule"] == PASS
    assert ps.cycle.linear.v == pytest.approx(tp.approach_speed.value)
    assert ps.cycle.mortar_speed == pytest.approx(tp.mortar_pass_speed.value)


def test_lines_rule_sets_acceleration_jerk_and_retract_within_the_lift(cat) -> None:
    p = resolve_rules(cat, UK, "m4")
    for name in ("cartesian_acceleration", "cartesian_jerk", "retract_speed"):
        assert getattr(p, name).rule == LINES, name
    assert "payload-scaling" in p.cartesian_jerk.via and p.cartesian_jerk.unit == "m/s^3"
    # a heavy block: the jerk scaled down with the acceleration
    b = resolve_rules(cat, BLOCK, "m4")
    assert b.cartesian_jerk.value / p.cartesian_jerk.value == pytest.approx(b.acceleration_scale.value)
    assert b.cartesian_acceleration.value / p.cartesian_acceleration.value == pytest.approx(b.acceleration_scale.value)
    # the cycle's lines take them (the mortar pass's line too)
    c = cycle_params(p)
    assert (c.linear.a, c.linear.j) == pytest.approx((p.cartesian_acceleration.value, p.cartesian_jerk.value))
    assert (c.retract_limits.a, c.retract_limits.j, c.retract_limits.v) == pytest.approx(
        (p.cartesian_acceleration.value, p.cartesian_jerk.value, p.retract_speed.value))
    # without a rule setting the jerk the cycle keeps its default
    lines = cat.rules[LINES]
    no_jerk = replace(lines, parameters={n: x for n, x in lines.parameters.items() if n != "cartesian_jerk"})
    p2 = resolve_rules(replace(cat, rules={**cat.rules, LINES: no_jerk}), UK, "m4")
    assert p2.cartesian_jerk.value is None and cycle_params(p2).linear.j == pytest.approx(CycleParams().linear.j)


def _span(c, name: str) -> tuple[int, int]:
    ph = c.phase(name)
    return int(np.searchsorted(c.t, ph.t0 - 1e-9)), int(np.searchsorted(c.t, ph.t1 - 1e-9))


@pytest.mark.parametrize("pick,place", CASES)
def test_the_rules_cycle_stays_within_the_description_and_straight(cat, pick, place) -> None:
    params = cycle_params(resolve_rules(cat, UK, "m4"))
    assert params.transfer_method == "blend"
    P, L = ARM.brick_tool_pose(*pick), ARM.brick_tool_pose(*place)
    q0 = ARM.inverse(ARM.brick_tool_pose(0.5, 0.5, 0.35, 0.0))
    c = brick_cycle(ARM, P, L, params, start_q=q0)
    # every joint limit of the description, sampled: speed, acceleration, jerk (no jumps), range
    assert np.all(np.abs(c.qd) <= ARM.v_max * (1 + LIMIT_SLACK))
    assert np.all(np.abs(c.qdd) <= ARM.a_max * (1 + LIMIT_SLACK))
    assert np.all(np.abs(np.diff(c.qdd, axis=0)) <= JUMP * ARM.j_max * DT + 1e-9)
    assert np.all(c.q >= LO - 1e-9) and np.all(c.q <= HI + 1e-9)
    # the straight lines at lines-at-lift-limits' dynamics (0.7 m/s^2, 4.5 m/s^3 at the tool):
    # every joint within its jerk limit itself, the tick into each line included (the RMRC
    # points on the path from the first step, knots at the profile's jerk switches)
    for name in LINE_PHASES:
        i0, i1 = _span(c, name)
        jump = np.abs(np.diff(c.qdd[max(i0 - 1, 0):i1 + 1], axis=0)).max(axis=0)
        assert np.all(jump <= ARM.j_max * DT * (1 + LIMIT_SLACK)), (name, jump / (ARM.j_max * DT))
    T = ARM.forward_batch(c.q)
    for name, (a_key, b_key) in {"pick_approach": ("pick_above", "pick"), "place_approach": ("place_above", "place_settle"),
                                 "placement": ("place_settle", "place"), "mortar_pass": ("mortar_start", "mortar_end")}.items():
        i0, i1 = _span(c, name)
        p = T[i0:i1 + 1, :3, 3]
        a, b = c.poses[a_key][:3, 3], c.poses[b_key][:3, 3]
        ab = b - a
        s = np.clip((p - a) @ ab / (ab @ ab), 0, 1)
        assert np.linalg.norm(p - (a + s[:, None] * ab), axis=1).max() <= LINE_TOL, name
    # the tool speeds the rules set, and no faster: the descent at the lift's speed, the
    # placement stroke at its own, the pass at the applicator's
    v = np.linalg.norm(np.gradient(T[:, :3, 3], c.t, axis=0), axis=1)
    for name, cap in (("pick_approach", params.linear.v), ("place_approach", params.linear.v),
                      ("mortar_pass", params.mortar_speed)):
        i0, i1 = _span(c, name)
        assert v[i0 + 1:i1].max() <= cap * 1.02, name
    i0, i1 = _span(c, "placement")
    assert v[i0 + 1:i1].max() <= params.placement_speed * 1.05
    i0, i1 = _span(c, "mortar_pass")
    assert v[(i0 + i1) // 2] == pytest.approx(params.mortar_speed, rel=0.02)
