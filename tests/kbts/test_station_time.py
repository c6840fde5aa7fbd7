"""Rule ``stations-shortest-robot-time`` (:mod:`kbts.station_time`, site option ``stops``): a stop
split in two only where the schedule's robot time falls; every proposal lays the same bricks
from valid stops in build order; the option is validated naming its field."""
from __future__ import annotations

import json
import math
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest

import kbts.station_time as stt
from kbts.catalog import Catalog
from kbts.site import plan_site_work
from kbts.site_context import site_context, site_world
from kbts.site_options import SiteOptions
from kbts.site_stops import choose_stops, stop_bound
from kbts.site_types import SiteError
from kbts.site_world import connected_to
from kbts.spec import check_plan, parse_plan
from motion.robot import load_robot

CAT = Catalog.from_seed()
ROBOT = load_robot()
GARDEN = Path(__file__).resolve().parents[2] / "data" / "walls" / "garden-wall.json"


@pytest.fixture(scope="module")
def garden(garden_for_robot):
    """The garden's plan and layout as the session planned them (tests/conftest.py, read only),
    its site world and its fewest stops."""
    plan = parse_plan(json.loads(GARDEN.read_text()))
    check_plan(plan, CAT)
    layout = garden_for_robot.layout
    ctx = site_world(plan, layout, CAT, ROBOT, SiteOptions())
    site_context(ctx)
    choice = choose_stops(ctx, stop_bound(ctx))
    return plan, layout, ctx, choice


def test_the_stops_option_is_validated_naming_its_field():
    assert SiteOptions().stops == "fastest"  # the default since session 18
    assert SiteOptions.from_dict({"stops": "fewest"}).stops == "fewest"
    assert SiteOptions.from_dict({"stops": "fastest"}).stops == "fastest"
    for bad in ("quickest", 2, None):
        with pytest.raises(SiteError) as exc:
            SiteOptions.from_dict({"stops": bad})
        assert exc.value.path == "options.site.stops" and "fewest" in exc.value.message


def test_the_service_options_take_and_refuse_stops():
    from pydantic import ValidationError

    from service.jobs.options import SitePlanningOptions

    assert SitePlanningOptions(stops="fastest").stops == "fastest"
    assert SitePlanningOptions().stops == SiteOptions().stops
    with pytest.raises(ValidationError):
        SitePlanningOptions(stops="many")


def test_every_split_lays_the_same_bricks_from_valid_stops_in_build_order(garden):
    plan, layout, ctx, choice = garden
    props = stt.split_candidates(ctx, choice.seq, choice.sets, choice.lintel_at)
    assert props, "the garden's stops can be split"
    lv = stt._levels(layout)
    n = ctx.n
    for p in props:
        assert len(p["seq"]) == len(choice.seq) + 1 == len(p["sets"])
        allb = np.concatenate(p["sets"])
        assert len(allb) == n and np.array_equal(np.sort(allb), np.arange(n))  # each brick once
        stop_of = np.empty(n, np.int64)
        for k, s in enumerate(p["sets"]):
            stop_of[s] = k
        # every brick after what it rests on
        for i in range(n):
            rests = lv.sup.indices[lv.sup.indptr[i]:lv.sup.indptr[i + 1]]
            rests = rests[rests < n]
            assert (stop_of[rests] <= stop_of[i]).all()
        k = p["stop"]
        # the other stops keep their bricks; the two new ones reach theirs, are free and connected
        # with their bricks laid and localise on arrival
        for j in range(len(p["seq"])):
            old = j if j < k else (j - 1 if j > k + 1 else k)
            if j not in (k, k + 1):
                assert np.array_equal(p["sets"][j], choice.sets[old])
        for j in (k, k + 1):
            c = p["seq"][j]
            assert ctx.reach[c].toarray()[0][p["sets"][j]].all()
            after, before = stop_of <= j, stop_of < j
            world = ctx.world_at(after)
            assert not world.collides(*ctx.cands.poses[c])
            assert connected_to(world, ctx.ref, ctx.cands.poses[c][None])[0]
            if ctx.adm is not None:
                assert ctx.adm(ctx.world_at(before), before, np.array([c]))[0]
        assert math.isfinite(p["gain_s"]) and p["cost_s"] >= stt._setup(ctx) > 0


def _fake_plan(robot_s: float, stops: int, cycle: float = 14.0):
    return SimpleNamespace(schedule={"robot_hours": robot_s / 3600.0, "cycle_s_mean": cycle},
                           stations=[None] * stops)


def test_a_split_is_taken_only_when_the_schedule_says_it_saves_time(monkeypatch):
    """The choice logic alone (fake proposals and plans): the fastest built plan wins, a slower
    or barely faster one is refused, and the record names the rule with before -> after."""
    times = {3: [3900.0, 3700.0], 4: [3690.0]}  # robot time of each built proposal by its stop count

    def props(ctx, seq, sets, lints, lv=None, skip=frozenset()):
        k = len(seq) + 1
        return [{"seq": list(range(k)), "sets": [np.arange(1)] * k, "lints": {}, "stop": i, "gain_s": 10.0 - i,
                 "cost_s": 60.0, "split": {"stop": i, "try": i}} for i in range(len(times.get(k, [])))]

    monkeypatch.setattr(stt, "split_candidates", props)
    monkeypatch.setattr(stt, "_levels", lambda layout: None)
    built = []

    def build(seq, sets, lints):
        t = times[len(seq)][len([b for b in built if b == len(seq)])]
        built.append(len(seq))
        return _fake_plan(t, len(seq), 13.0)

    ctx = SimpleNamespace(layout=None)
    best, rec = stt.fastest_stops(ctx, [0, 1], [np.arange(1)] * 2, {}, _fake_plan(3800.0, 2), build)
    # 3 stops: 3700 s taken (3900 refused); 4 stops: 3690 s saves < MIN_GAIN of 3700: refused
    assert rec["rule"] == stt.RULE_TIME == "stations-shortest-robot-time"
    assert rec["stops"] == [2, 3] and rec["robot_time_s"] == [3800.0, 3700.0]
    assert len(best.stations) == 3 and rec["splits"] == [{"stop": 1, "try": 1, "robot_time_s": 3700.0}]
    # nothing faster: the fewest-stop plan itself is kept
    times.update({3: [3850.0, 3801.0]})
    built.clear()
    fewest = _fake_plan(3800.0, 2)
    best, rec = stt.fastest_stops(ctx, [0, 1], [np.arange(1)] * 2, {}, fewest, build)
    assert best is fewest and rec["stops"] == [2, 2] and rec["splits"] == []


def test_fastest_is_never_slower_by_the_schedule_and_lays_the_same_bricks(garden, garden_for_robot):
    plan, layout, ctx, choice = garden
    fast = garden_for_robot.site  # plan_site_work(plan, layout, CAT, ROBOT): the session's (run_plan's), the default
    fewest = plan_site_work(plan, layout, CAT, ROBOT, options={"stops": "fewest"})
    rec = fast.search["station_time"]
    assert rec["rule"] == stt.RULE_TIME and "station_time" not in fewest.search
    assert rec["robot_time_s"][0] == pytest.approx(fewest.schedule["robot_hours"] * 3600.0, abs=0.1)
    assert fast.schedule["robot_hours"] <= fewest.schedule["robot_hours"] + 1e-9
    assert rec["robot_time_s"][1] == pytest.approx(fast.schedule["robot_hours"] * 3600.0, abs=0.1)
    assert sorted(b for st in fast.stations for b in st.bricks) == sorted(b for st in fewest.stations
                                                                           for b in st.bricks)
    # a split is taken only where it saves time by the schedule (before rule pallet-across-wall the
    # garden's S2 split saved ~2.8 %; with S2's pallet across the wall serving only the courses its
    # transfers clear, no split saved MIN_GAIN; with rule pallet-spot-serves-next-stop, kbts.pallet_next,
    # the split S2 -> 60 + 96 bricks saves 2.4 %: the new S3 keeps the pallet across set for S2)
    assert rec["stops"][1] >= rec["stops"][0] == len(fewest.stations) and len(fast.stations) == rec["stops"][1]
    if rec["splits"]:
        assert rec["cycle_s_mean"][1] < rec["cycle_s_mean"][0]
    else:
        assert fast.schedule["robot_hours"] == pytest.approx(fewest.schedule["robot_hours"])
    # every stop of the plan taken localises on arrival, reaches its bricks, and the build order holds
    assert len(fast.localisation) == len(fast.stations) and all(q["ok"] for q in fast.localisation)
    index = {str(b): i for i, b in enumerate(layout.bricks.id)}
    at = {}
    for k, st in enumerate(fast.stations):
        c = fast.station_candidates[k]
        idx = [index[b] for b in st.bricks]
        assert ctx.reach[c].toarray()[0][idx].all()
        at.update({i: k for i in idx})
    lv = stt._levels(layout)
    for i, k in at.items():
        rests = lv.sup.indices[lv.sup.indptr[i]:lv.sup.indptr[i + 1]]
        assert all(at[j] <= k for j in rests if j < ctx.n)


def _props_of(spec):
    """Fake proposals: ``spec`` [(stop, key, robot time of its plan)] best first by the estimate."""
    return [{"seq": [0] * 3, "sets": [np.arange(1)] * 3, "lints": {}, "stop": k, "key": key, "gain_s": 0.0,
             "cost_s": 0.0, "split": {"stop": k, "key": key}, "t": t} for k, key, t in spec]


def test_only_each_stops_best_split_is_built(monkeypatch):
    """A stop's second split by the estimate is not built (the estimate ranks one stop's splits
    well): three proposals of two stops build two plans; old code built all three."""
    props = _props_of([(0, "a", 3900.0), (0, "a", 3100.0), (1, "b", 3850.0)])
    monkeypatch.setattr(stt, "split_candidates", lambda ctx, seq, sets, lints, lv=None, skip=frozenset(): props)
    monkeypatch.setattr(stt, "_levels", lambda layout: None)
    built = []

    def build(seq, sets, lints):
        p = next(q for q in props if q["seq"] is seq)
        built.append(p["split"])
        return _fake_plan(p["t"], 3)

    best, rec = stt.fastest_stops(SimpleNamespace(layout=None), [0, 1], [np.arange(1)] * 2, {},
                                  _fake_plan(3800.0, 2), build)
    assert rec["plans_built"] == 2 and [b["stop"] for b in built] == [0, 1] and rec["splits"] == []


def test_a_stop_whose_split_did_not_pay_is_not_split_again(monkeypatch):
    """Round 1 builds stop "a"'s and stop "b"'s best splits, takes b's; round 2 does not weigh "a"
    again (unchanged: same candidate and bricks, split_candidates' ``skip``) but the new stops
    "b1", "b2"; old code built "a"'s split again."""
    rounds = [_props_of([(0, "a", 3900.0), (1, "b", 3700.0)]),
              _props_of([(0, "a", 3600.0), (1, "b1", 3750.0), (2, "b2", 3720.0)])]
    skips = []

    def split(ctx, seq, sets, lints, lv=None, skip=frozenset()):
        skips.append(set(skip))
        return [p for p in rounds[min(len(skips), 2) - 1] if p["key"] not in skip] if len(skips) <= 2 else []

    monkeypatch.setattr(stt, "split_candidates", split)
    monkeypatch.setattr(stt, "_levels", lambda layout: None)
    built = []

    def build(seq, sets, lints):
        p = next(q for r in rounds for q in r if q["seq"] is seq)
        built.append(p["key"])
        return _fake_plan(p["t"], len(seq))

    best, rec = stt.fastest_stops(SimpleNamespace(layout=None), [0, 1], [np.arange(1)] * 2, {},
                                  _fake_plan(3800.0, 2), build)
    assert skips[:2] == [set(), {"a"}]
    assert built == ["a", "b", "b1", "b2"] and rec["splits"] == [{"stop": 1, "key": "b", "robot_time_s": 3700.0}]


def test_the_splits_estimates_are_kept_per_stop_and_bricks(monkeypatch):
    """``_cycles``: one station_cycles call per candidate and bricks (a later round's unchanged
    stops reuse their figures)."""
    calls = []
    monkeypatch.setattr(stt, "station_cycles", lambda ctx, c, b: calls.append((c, tuple(b))) or float(c + len(b)))
    ctx = SimpleNamespace(memo={})
    assert stt._cycles(ctx, 3, np.array([1, 2])) == stt._cycles(ctx, 3, np.array([1, 2])) == pytest.approx(5.0)
    assert stt._cycles(ctx, 3, np.array([2, 1])) == pytest.approx(5.0)
    assert calls == [(3, (1, 2)), (3, (2, 1))]


def test_a_stop_no_candidate_can_split_is_not_estimated(garden, monkeypatch):
    """No estimate (station_cycles) is spent on a stop whose nearby candidates cannot stand before
    it, nor on one where none splits it with the stop itself in build order; old code estimated
    the stop and its pools first."""
    plan, layout, ctx, choice = garden
    calls = []
    real = stt.station_cycles
    monkeypatch.setattr(stt, "station_cycles", lambda *a: calls.append(a) or real(*a))
    ctx.memo.pop("split_cycles", None)
    monkeypatch.setattr(stt, "_deal", lambda lv, ctx_, seq, *a: (None, seq))  # no deal fits
    assert stt.split_candidates(ctx, choice.seq, choice.sets, choice.lintel_at) == [] and calls == []
    monkeypatch.undo()
    monkeypatch.setattr(stt, "_may_stand", lambda ctx_, cands, before: np.zeros(len(cands), bool))
    monkeypatch.setattr(stt, "station_cycles", lambda *a: calls.append(a) or real(*a))
    assert stt.split_candidates(ctx, choice.seq, choice.sets, choice.lintel_at) == [] and calls == []
    # and where they can, every proposal's two stops stand in the world before the split stop
    monkeypatch.undo()
    for p in stt.split_candidates(ctx, choice.seq, choice.sets, choice.lintel_at):
        k = p["stop"]
        before = np.zeros(ctx.n, bool)
        for s in p["sets"][:k]:
            before[s] = True
        assert stt._may_stand(ctx, np.array(p["seq"][k:k + 2]), before).all()
