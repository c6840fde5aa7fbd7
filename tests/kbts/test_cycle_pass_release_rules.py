"""The technology rules that shorten the brick cycle at the wall and the applicator (issue 18):
``placement-stroke-at-bed-contact`` (the slow stroke only where the bed can touch the course
below), ``release-overlap`` (the place retract starts while the jaws finish opening) and
``mortar-pass-either-way`` (the pass runs in the sense with the shorter swings), each named
where it sets its value and each doing what its rule says on built cycles."""
from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest

from kbts.applicator import RULE_PASS, choose_mount
from kbts.catalog.rules import resolve_masonry, resolve_rules
from kbts.program_params import cycle_params
from motion.cartesian import start_time
from motion.cycle_estimate import mortar_joints
from motion.pickplace import brick_cycle
from motion.robot import load_robot
from tests.kbts.cycle_cases import BLOCK, CASES, DT, UK, cat  # noqa: F401 (cat: the catalogue fixture)

STROKE, RELEASE, EITHER = "placement-stroke-at-bed-contact", "release-overlap", "mortar-pass-either-way"
ROBOT = load_robot()
ARM = ROBOT.arm


def _params(cat, brick=UK, mortar="m4"):
    return cycle_params(resolve_rules(cat, brick, mortar))


def test_placement_stroke_starts_above_the_first_bed_contact(cat) -> None:
    """Where the stroke rule sets it, the stroke begins at least as high as the fresh bed can
    first touch: the bed less the thinnest gauge joint, plus one EN 771-1 T2 height deviation
    (half at the held unit's bed face, half at the top of the unit under it): taller units
    press longer; a rule that sets the stroke itself (the block's) wins."""
    bed = cat.rules["mortar-pass-pumped-bed"].parameters["mortar_bed_thickness"]
    strokes = {}
    for bid, brick in cat.bricks.items():
        p = resolve_rules(cat, bid, "m4").place_distance
        if p.rule != STROKE:
            continue
        joint = resolve_masonry(cat, bid, "m4").gauge_bed_joint_min.value
        t2 = 0.25 * math.sqrt(brick.height * 1e3) * 1e-3  # [m] EN 771-1 T2 on the height
        assert p.value >= bed - joint + t2 - 1e-9, bid
        assert "masonry-gauge" in p.via and f"brick:{bid}" in p.via
        strokes[bid] = (brick.height, p.value)
    assert len(strokes) >= 10
    h, v = np.array(list(strokes.values())).T
    assert np.all(np.diff(v[np.argsort(h)]) >= -1e-12)  # taller units, longer strokes
    uk = resolve_rules(cat, UK, "m4").place_distance
    assert uk.value == pytest.approx(0.012 - 0.008 + 0.25 * math.sqrt(65.0) * 1e-3 + 0.001)
    assert uk.value < 0.010  # the seed's stroke, 3 mm of it in air
    blk = resolve_rules(cat, BLOCK, "m4").place_distance
    assert blk.rule == "block-handling" and blk.value == pytest.approx(0.010)
    # thin-bed mortar: the stroke from the same rule (its bed is thinner: it touches later still)
    assert resolve_rules(cat, UK, "thin-bed").place_distance.rule == STROKE


def test_placement_stroke_is_what_the_cycle_runs_slowly(cat) -> None:
    p = _params(cat)
    pk, pl = CASES[0]
    cyc = brick_cycle(ARM, ARM.brick_tool_pose(*pk), ARM.brick_tool_pose(*pl), p)
    ph = cyc.phase("placement")
    q = cyc.q[int(round(ph.t0 / DT)):int(round(ph.t1 / DT)) + 1]
    z = ARM.forward_batch(q)[:, 2, 3]
    assert float(z[0] - z[-1]) == pytest.approx(p.settle_height, abs=2e-4)
    # at the placement speed: the stroke's time is its length over the speed, and a ramp to rest
    assert ph.duration == pytest.approx(p.settle_height / p.placement_speed, abs=0.1)


def test_release_rule_named_and_dwell_shortened_by_the_retract_start(cat) -> None:
    tp = resolve_rules(cat, UK, "m4")
    assert tp.release_overlap.rule == RELEASE and tp.release_overlap.value > 0
    p = _params(cat)
    ret = p.retract_limits
    t_ov = start_time(p.release_overlap, ret.v, ret.a, ret.j)
    assert 0 < t_ov < p.release_time
    assert p.release_dwell == pytest.approx(p.release_time - t_ov)
    # the other transfer methods wait for the whole opening
    assert replace(p, transfer_method="ptp").release_dwell == pytest.approx(p.release_time)


@pytest.mark.parametrize("chained", [False, True])
def test_retract_rises_at_most_the_overlap_while_the_jaws_open(cat, chained: bool) -> None:
    """The built cycle stands ``release_dwell`` at the release; when the jaws have opened
    (``release_time`` after the release's start) the retract that follows has risen at most
    ``release_overlap`` (alone, or as the next brick's chained retract)."""
    p = _params(cat)
    pk, pl = CASES[0]
    pick_T, place_T = ARM.brick_tool_pose(*pk), ARM.brick_tool_pose(*pl)
    cyc = brick_cycle(ARM, pick_T, place_T, p, retract=not chained)
    rel = cyc.phase("release")
    assert rel.duration == pytest.approx(p.release_dwell, abs=2 * DT)
    assert rel.duration < p.release_time - 0.1
    if chained:  # the next cycle begins with this brick's retract, from rest at its release
        pk2, pl2 = CASES[1]
        nxt = brick_cycle(ARM, ARM.brick_tool_pose(*pk2), ARM.brick_tool_pose(*pl2), p,
                          start_q=cyc.q[-1], after=cyc.poses["place"], retract=False)
        lead = nxt.phase("place_retract")
        q, t0 = nxt.q, lead.t0
    else:
        lead = cyc.phase("place_retract")
        q, t0 = cyc.q, lead.t0
    k_open = int(round((t0 + p.release_time - rel.duration) / DT))
    z = ARM.forward_batch(q[int(round(t0 / DT)):k_open + 1])[:, 2, 3]
    rise = float(z[-1] - z[0])
    assert rise <= p.release_overlap + 1e-4
    assert rise >= 0.5 * p.release_overlap  # it did start: the overlap is used, not wasted


def test_pass_ends_share_one_half_turn() -> None:
    """The estimate's pass keeps the brick's half turn from end to end, as the cycle builds it
    (the roll runs on along the line; the old estimate flipped it between the ends near a
    quarter turn, ~2.9 rad of roll in a swing on the front mounts)."""
    app, platform = ROBOT.mortar_applicator, ROBOT.platform
    for name in app.mounts:
        st = app.in_arm_frame(name, platform.arm_base)
        for yaw in (st[3], st[3] + math.pi):
            m = mortar_joints(ARM, (*st[:3], yaw), 0.215)
            if m is None:
                continue
            assert abs(m[1][4] - m[0][4]) < 0.6, (name, yaw)


def test_pass_sense_taken_where_the_swings_are_shorter(cat) -> None:
    """The garden's first stop's geometry (front-left mount, pallet ahead, wall to the left):
    with rule mortar-pass-either-way the program runs the pass against the mount's yaw, and the
    built blended cycles are shorter that way; without the rule, the mount's own sense."""
    tp = resolve_rules(cat, UK, "m4")
    assert tp.mortar_pass_either_way.rule == EITHER and tp.mortar_pass_either_way.value is True
    p = _params(cat)
    base = np.array([0.30, 0.0, 0.55, 0.0])  # the arm base in the platform frame (vehicle at the origin)
    # four of the garden's first-stop bricks (arm base frame: pallet slots ahead, the wall along y = 1 m)
    picks_a = np.array([[0.75, 0.62, 0.212, 0.0], [1.425, 0.51, 0.212, 0.0], [1.2, 0.4, 0.146, 0.0],
                        [0.975, 0.18, 0.082, 0.0]])
    places_a = np.array([[-0.441, 1.001, -0.508, math.pi], [0.121, 1.001, -0.283, math.pi],
                         [0.909, 1.001, -0.058, math.pi], [0.796, 1.001, 0.317, math.pi]])
    site = lambda a: a + base  # noqa: E731 (station (0, 0, 0): the site frame is the platform's)
    args = (ROBOT, (0.0, 0.0, 0.0), site(picks_a), site(places_a), p.mortar_pass_length, p.band, p.transfer_scales)
    own = choose_mount(*args)
    got = choose_mount(*args, either_way=True)
    assert not own.pass_reversed
    assert got.pass_reversed and got.to_json()["pass"]["rule"] == RULE_PASS
    mount = ROBOT.mortar_applicator.in_arm_frame(got.name, ROBOT.platform.arm_base)
    assert got.station[3] == pytest.approx(math.remainder(mount[3] + math.pi, 2 * math.pi))
    assert got.transfers_s < choose_mount(*args).transfers_s or got.name != own.name

    def built(station) -> float:
        c = replace(p, mortar_station=tuple(station))
        return float(np.mean([brick_cycle(ARM, ARM.brick_tool_pose(*a), ARM.brick_tool_pose(*b), c).duration
                              for a, b in zip(picks_a, places_a)]))

    assert built(got.station) < built(mount) - 0.3
