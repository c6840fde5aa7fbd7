"""Rule ``station-shortest-cycles`` (issue 18 §3, :mod:`kbts.station_cycles`): among stop sets
of the search's count, the stations with the shortest estimated cycles; the stop count and what
each stop lays never change, and the plan names the rule."""
from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

import kbts.site_stops as site_stops
import kbts.station_cycles as sc
from kbts.catalog import Catalog
from kbts.layout import layout_plan
from kbts.site import plan_site_work
from kbts.site_context import site_context, site_world
from kbts.site_options import SiteOptions
from kbts.site_stops import choose_stops, stop_bound
from kbts.spec import check_plan, parse_plan
from motion.robot import load_robot

CAT = Catalog.from_seed()
ROBOT = load_robot()
GARDEN = Path(__file__).resolve().parents[2] / "data" / "walls" / "garden-wall.json"


def _garden():
    plan = parse_plan(json.loads(GARDEN.read_text()))
    check_plan(plan, CAT)
    return plan, layout_plan(plan, CAT)


def _stops(plan, layout, reseat=True, monkeypatch=None):
    """(ctx, the bound, StopChoice) of the garden's stops, the rule on or off."""
    ctx = site_world(plan, layout, CAT, ROBOT, SiteOptions())
    site_context(ctx)
    sb = stop_bound(ctx)
    if not reseat:
        monkeypatch.setattr(site_stops, "reseat_stops", lambda ctx_, seq, sets: (list(seq), {}))
    return ctx, sb, choose_stops(ctx, sb)


@pytest.fixture(scope="module")
def garden():
    return _garden()


def test_the_faster_of_two_equal_count_stop_sets_is_chosen_and_named(garden, monkeypatch):
    plan, layout = garden
    ctx, sb, on = _stops(plan, layout)
    rec = on.search["station_cycles"]
    assert rec["rule"] == sc.RULE_STATION == "station-shortest-cycles"
    with monkeypatch.context() as m:
        _, _, off = _stops(plan, layout, reseat=False, monkeypatch=m)
    # the same count (the search's, here the bound) and the same bricks at every stop
    assert len(on.seq) == len(off.seq) == sb.lower
    assert all(np.array_equal(a, b) for a, b in zip(on.sets, off.sets))
    assert on.seq != off.seq and rec["moved"] >= 1
    # the chosen stop set is faster by the estimate, stop by stop, and the record says by how much
    t_on = [sc.station_cycles(ctx, c, np.asarray(s)) for c, s in zip(on.seq, on.sets)]
    t_off = [sc.station_cycles(ctx, c, np.asarray(s)) for c, s in zip(off.seq, off.sets)]
    assert all(a <= b + 1e-9 for a, b in zip(t_on, t_off)) and sum(t_on) < (1 - sc.RESEAT_MIN_GAIN) * sum(t_off)
    assert rec["estimated_cycles_s"][0] == pytest.approx(sum(t_off), abs=0.1)
    assert rec["estimated_cycles_s"][1] == pytest.approx(sum(t_on), abs=0.1)
    # every moved stop reaches its bricks and localises on arrival
    stop_of = np.full(ctx.n, len(on.sets))
    for k, s in enumerate(on.sets):
        stop_of[s] = k
    for k, (c, s) in enumerate(zip(on.seq, on.sets)):
        assert ctx.reach[c].toarray()[0][s].all()
        if ctx.adm is not None:
            laid = stop_of < k
            assert ctx.adm(ctx.world_at(laid), laid, np.array([c]))[0]


def test_no_stop_moves_without_alternatives_and_the_plan_names_the_rule(garden, garden_for_robot, monkeypatch):
    plan, layout = garden
    sp = garden_for_robot.site  # plan_site_work(plan, layout, CAT, ROBOT): the session's (tests/conftest.py)
    rec = sp.search["station_cycles"]
    assert rec["rule"] == "station-shortest-cycles" and len(rec["stops"]) == rec["moved"]
    poses = {(round(s.x, 3), round(s.y, 3), round(s.yaw, 3)) for s in sp.stations}
    assert all(tuple(m["to"]) in poses for m in rec["stops"])  # the plan's stations are the moved ones
    # the fewest stops (then split for time by rule stations-shortest-robot-time, the default)
    assert len(sp.stations) - len(sp.search.get("station_time", {}).get("splits", [])) == sp.lower_bound
    monkeypatch.setattr(sc, "RESEAT_RADIUS", 0.0)  # no candidate nearby: the stops stay
    ctx, _, choice = _stops(plan, layout)
    assert choice.search["station_cycles"]["moved"] == 0
    est = choice.search["station_cycles"]["estimated_cycles_s"]
    assert est[0] == pytest.approx(est[1])


def test_stations_that_would_need_a_repair_stop_give_way_to_the_search_s(garden, monkeypatch):
    """Never a stop for time: when the faster stations' plan comes out with more stops than the
    search's (here faked: one more station whenever they are the stations planned), the
    search's stations are kept and the record says so."""
    import dataclasses

    import kbts.site as site
    plan, layout = garden
    real = site._check
    faster: list = []

    def one_more(ctx, out, prober):
        out = real(ctx, out, prober)
        seq = list(out.station_candidates)
        if not faster:
            faster.append(seq)  # the first plan built: the rule's stations
        if seq == faster[0]:
            out.stations = [*out.stations, dataclasses.replace(out.stations[-1], id="S-extra")]
        return out
    monkeypatch.setattr(site, "_check", one_more)
    sp = plan_site_work(plan, layout, CAT, ROBOT, options={"stops": "fewest"})  # no split for time
    rec = sp.search["station_cycles"]
    assert rec["moved"] >= 1 and rec.get("kept_search_stations") is True
    assert len(sp.stations) == sp.lower_bound
    moved_to = {tuple(m["to"]) for m in rec["stops"]}
    assert not moved_to & {(round(s.x, 3), round(s.y, 3), round(s.yaw, 3)) for s in sp.stations}


def test_the_rule_is_skipped_where_the_plan_gives_its_pallets(monkeypatch):
    """The estimate weighs the spot an auto pallet would take, which says nothing about the
    plan's own pallets: the rule is not applied (no estimate made, the record says why) and the
    stations are the search's, as planned with the rule taken out."""
    doc = json.loads(GARDEN.read_text())  # the garden's stops move with auto pallets (tests above)
    doc["pallets"] = [{"id": f"G{i}", "position": [x, 1900], "yaw": 0, "type": "euro-1200x800",
                       "brick": "uk-215x102.5x65"} for i, x in ((1, 1200), (2, 3300))]
    plan = parse_plan(doc)
    check_plan(plan, CAT)
    layout = layout_plan(plan, CAT)
    calls: list = []
    real = sc.station_cycles
    monkeypatch.setattr(sc, "station_cycles", lambda *a: calls.append(a) or real(*a))
    sp = plan_site_work(plan, layout, CAT, ROBOT)
    rec = sp.search["station_cycles"]
    assert rec["rule"] == "station-shortest-cycles" and rec["skipped"] == "the plan gives its pallets"
    assert rec["moved"] == 0 and rec["stops"] == [] and rec["estimated_cycles_s"] is None and not calls
    assert {p.id for p in sp.pallets} == {"G1", "G2"}
    monkeypatch.setattr(site_stops, "reseat_stops", lambda ctx_, seq, sets: (list(seq), {}))
    search = plan_site_work(plan, layout, CAT, ROBOT)
    assert len(sp.stations) == len(search.stations) >= 1
    for a, b in zip(sp.stations, search.stations):
        assert (a.x, a.y, a.yaw) == pytest.approx((b.x, b.y, b.yaw), abs=1e-9)
