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
    assert SiteOptions().stops == "fewest"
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

    def props(ctx, seq, sets, lints, lv=None):
        k = len(seq) + 1
        return [{"seq": list(range(k)), "sets": [np.arange(1)] * k, "lints": {}, "stop": 0, "gain_s": 10.0 - i,
                 "cost_s": 60.0, "split": {"stop": 0, "try": i}} for i in range(len(times.get(k, [])))]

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
    assert len(best.stations) == 3 and rec["splits"] == [{"stop": 0, "try": 1, "robot_time_s": 3700.0}]
    # nothing faster: the fewest-stop plan itself is kept
    times.update({3: [3850.0, 3801.0]})
    built.clear()
    fewest = _fake_plan(3800.0, 2)
    best, rec = stt.fastest_stops(ctx, [0, 1], [np.arange(1)] * 2, {}, fewest, build)
    assert best is fewest and rec["stops"] == [2, 2] and rec["splits"] == []


def test_fastest_is_never_slower_by_the_schedule_and_lays_the_same_bricks(garden, garden_for_robot):
    plan, layout, ctx, choice = garden
    fewest = garden_for_robot.site  # plan_site_work(plan, layout, CAT, ROBOT): the session's (run_plan's)
    fast = plan_site_work(plan, layout, CAT, ROBOT, options={"stops": "fastest"})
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
