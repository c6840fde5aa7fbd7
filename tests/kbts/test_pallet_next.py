"""Rule ``pallet-spot-serves-next-stop`` (:mod:`kbts.pallet_next`): a new pallet's spot is weighed
for the next stop too, so that the next stop keeps the part-used pallet (across the wall) instead
of a new one. The constructed case is the garden wall laid from three given stops (the
``stops: "fastest"`` proposal of :mod:`kbts.pallet_next`'s docstring): S1 (yaw pi) and S2, S3 (yaw
0) 0.51 m apart. With the rule S3 picks every brick from the pallet across the wall set for S2
(kept by rule ``pallet-kept-if-valid-at-next-stop``) and the schedule's robot time is lower than
with the rule's margin at 0 (the ranking before the rule), where S3 needs further pallets."""
from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest

import kbts.pallet_next as pallet_next
import kbts.site as site
from kbts.catalog import Catalog
from kbts.layout import layout_plan
from kbts.pallet_next import RULE_NEXT
from kbts.reach import arm_base_pose
from kbts.site import plan_site_work
from kbts.site_stops import StopChoice
from kbts.spec import check_plan, parse_plan
from kbts.station_time import _levels
from kbts.transfer_clearance import RULE_ACROSS
from motion.robot import load_robot

ROOT = Path(__file__).resolve().parents[2]
CAT = Catalog.from_seed()
ROBOT = load_robot()
STOPS = [(1.991, 1.001, math.pi), (2.752, 1.001, 0.0), (3.26, 1.001, 0.0)]  # vehicle poses [m, m, rad]


def _given_stops(stops):
    """A stand-in for kbts.site_stops.choose_stops: the candidate stations nearest ``stops`` (same
    heading), the bricks dealt in build order each to the nearest stop (by its arm base) that
    reaches it and is not before the stop of anything it rests on (benchmarks/bench_stop_designs)."""
    real = site.choose_stops

    def choose(ctx, sb):
        ch = real(ctx, sb)
        poses = ctx.cands.poses
        seq = []
        for x, y, yaw in stops:
            off = np.abs(np.remainder(poses[:, 2] - yaw + math.pi, 2 * math.pi) - math.pi) > 1e-3
            seq.append(int(np.argmin(np.hypot(poses[:, 0] - x, poses[:, 1] - y) + 1e3 * off)))
        bxy = arm_base_pose(ctx.robot.platform, poses[seq])[:, :2]
        sup = _levels(ctx.layout).sup
        to = np.full(ctx.n, -1)
        for i in range(ctx.n):
            rests = sup.indices[sup.indptr[i]:sup.indptr[i + 1]]
            rests = rests[rests < ctx.n]
            lo = max(0, int(to[rests].max())) if len(rests) else 0
            to[i] = next(j for j in np.argsort(np.hypot(*(ctx.poses[i, :2] - bxy).T), kind="stable")
                         if j >= lo and ctx.reach[seq[j], i])
        return StopChoice(seq, [np.flatnonzero(to == j) for j in range(len(seq))], {}, ch.search, seq)
    return choose


def _plan(monkeypatch, margin):
    monkeypatch.setattr(site, "choose_stops", _given_stops(STOPS))
    monkeypatch.setattr(pallet_next, "SHARE_MARGIN", margin)
    plan = parse_plan(json.loads((ROOT / "data" / "walls" / "garden-wall.json").read_text()))
    check_plan(plan, CAT)
    layout = layout_plan(plan, CAT)
    return plan_site_work(plan, layout, CAT, ROBOT, options={"collisions": "off", "stops": "fewest"})  # the stops given


@pytest.fixture(scope="module")
def plans():
    mp = pytest.MonkeyPatch()
    try:
        with_rule = _plan(mp, pallet_next.SHARE_MARGIN)
        without = _plan(mp, 0.0)
    finally:
        mp.undo()
    return with_rule, without


def _sources(sp, sid):
    return {pk.pallet for pk in sp.picks if pk.station == sid}


def test_the_next_stop_keeps_the_pallet_across_set_before_it(plans):
    sp, _ = plans
    assert [(round(s.x, 2), round(s.yaw, 2)) for s in sp.stations] == [(1.99, 3.14), (2.75, 0.0), (3.26, 0.0)]
    src = _sources(sp, "S3")
    assert len(src) == 1, src
    (pid,) = src
    p = next(q for q in sp.pallets if q.id == pid)
    assert p.rule == RULE_ACROSS and RULE_NEXT in p.note
    assert pid in sp.stations[1].pallets  # set for S2
    assert any(d.pallet == pid and d.station == "S3" and d.kept for d in sp.pallet_reuse)


def test_the_kept_pallet_is_faster_by_the_schedule(plans):
    sp, old = plans
    assert len(_sources(old, "S3")) > 1  # before the rule: S3 needed further pallets
    assert sp.schedule["robot_hours"] < 0.99 * old.schedule["robot_hours"]
    assert sp.schedule["cycle_s_mean"] < old.schedule["cycle_s_mean"]
