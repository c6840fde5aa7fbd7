"""The application program: structure per station, every brick once, parameters from rules."""
from __future__ import annotations

import json

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from kbts.catalog import Catalog
from kbts.pipeline import plan_site, run_plan
from kbts.catalog.rules import resolve_rules
from kbts.program import Place, lintel_positions, task_parameters
from kbts.spec import check_plan, parse_plan
from motion.pickplace import CycleParams
from motion.robot import load_robot
from tests.kbts.support_order import support_violations
from tests.kbts.test_layout_props import straight_walls
from tests.slow_properties import examples

CAT = Catalog.from_seed()
ROBOT = load_robot()


@pytest.fixture(scope="module")
def out(data_dir, garden_for_robot):
    """The garden wall's plan and its PlanOutput (the session's, shared: read only)."""
    return parse_plan(json.loads((data_dir / "walls" / "garden-wall.json").read_text())), garden_for_robot


def test_document_has_the_site_sections(out):
    plan, o = out
    d = o.document
    for key in ("bricks", "lintels", "pallets", "stations", "routes", "program"):
        assert key in d
    assert d["stations"][0]["id"] == "S1" and d["pallets"][0]["id"].startswith("P")
    json.dumps(d)  # serialisable


def test_program_structure_per_station(out):
    plan, o = out
    prog = o.document["program"]
    stations = [s["id"] for s in o.document["stations"]]
    routes_to = {r["to"] for r in o.document["routes"]}
    i = 0
    for sid in stations:
        if sid in routes_to:
            assert prog[i]["task"] == "drive" and prog[i]["station"] == sid
            i += 1
        assert [prog[i]["task"], prog[i + 1]["task"]] == ["localize", "level"]
        i += 2
        st = next(s for s in o.document["stations"] if s["id"] == sid)
        laid = []
        for _ in st["bricks"]:
            while prog[i]["task"] == "set_lintel":  # right after the last brick it rests on
                i += 1
            assert [t["task"] for t in prog[i:i + 3]] == ["pick", "mortar", "place"]
            bid = prog[i]["brick"]
            assert all(t["brick"] == bid and t["station"] == sid for t in prog[i:i + 3])
            laid.append(bid)
            i += 3
        # the station's bricks, in its laying order (kbts.program_order)
        assert sorted(laid) == sorted(st["bricks"])
        while i < len(prog) and prog[i]["task"] == "set_lintel":
            i += 1
    assert i == len(prog)


def test_every_brick_once_with_its_pallet_slot(out):
    plan, o = out
    prog = o.document["program"]
    picks = [t for t in prog if t["task"] == "pick"]
    assert sorted(t["brick"] for t in picks) == sorted(b["id"] for b in o.document["bricks"])
    # each station takes the slots the site plan gave it, per pallet layer by layer in the site
    # plan's order (top layer first), whatever order it lays its bricks in; within a layer rule
    # pallet-slot-shortest-transfers deals them to the bricks (kbts.pallet_slots)
    per_layer = {p.id: p.type.rows * p.type.columns for p in o.site.pallets}
    for st in o.site.stations:
        planned = [(p.pallet, p.slot) for p in o.site.picks if p.station == st.id]
        taken = [(t["pallet"], t["slot"]) for t in picks if t["station"] == st.id]
        for pallet in {p for p, _ in planned}:
            got = [s_ for p, s_ in taken if p == pallet]
            want = [s_ for p, s_ in planned if p == pallet]
            assert sorted(got) == sorted(want)
            assert [s_ // per_layer[pallet] for s_ in got] == [s_ // per_layer[pallet] for s_ in want]
    slots = {p.id: p.slots for p in o.program.pallets}
    for t in picks:  # the pick pose is the slot's
        assert np.allclose(t["pose"], slots[t["pallet"]][t["slot"]], atol=1e-9)


def test_every_parameter_names_its_rule(out):
    plan, o = out
    rules = set(CAT.rules)
    tp = resolve_rules(CAT, plan.walls[0].brick, plan.walls[0].mortar)
    d = o.document
    seen = 0
    for t in d["program"]:
        if "parameters" not in t:
            continue
        seen += 1
        for name, p in task_parameters(d, t).items():
            assert p["rule"] in rules or p["rule"].startswith(("brick:", "mortar:")), (name, p)
            assert all(v in rules or v.startswith(("brick:", "mortar:")) for v in p["via"])
            expected = getattr(tp, name).value
            assert p["value"] == (list(expected) if isinstance(expected, tuple) else expected)
    assert seen == 3 * len(d["bricks"])
    place = next(t for t in d["program"] if t["task"] == "place")
    assert task_parameters(d, place)["trajectory_place"]["value"] in ("linear", "joint", "ptp", "gear", "blend")
    mortar = next(t for t in d["program"] if t["task"] == "mortar")
    assert task_parameters(d, mortar)["mortar_open_time"]["unit"] == "s"


def test_localization_sees_reflectors_on_the_open_site(out):
    plan, o = out
    loc = [t for t in o.document["program"] if t["task"] == "localize"]
    assert loc and all(t["ok"] and len(t["reflectors"]) >= 3 and t["gdop"] > 0 for t in loc)


def test_without_robot_the_layout_document_is_unchanged(data_dir):
    plan = parse_plan(json.loads((data_dir / "walls" / "garden-wall.json").read_text()))
    d = plan_site(plan, CAT)
    assert "program" not in d and "stations" not in d


def test_cli_plan_site_and_plot(tmp_path, data_dir):
    from typer.testing import CliRunner

    from service.cli import app

    out, png = tmp_path / "plan.json", tmp_path / "site.png"
    # (stops=fewest: the CLI's site plan and plot under test; the default's split for robot time is
    # tests/kbts/test_station_time.py's, the garden planned with the defaults by the CLI README's
    # simulate sample, tests/test_docs.py)
    result = CliRunner().invoke(app, ["plan", str(data_dir / "walls" / "garden-wall.json"), "-o", str(out),
                                      "--plot-site", str(png), "--site-option", "stops=fewest", "--database-url",
                                      f"sqlite:///{tmp_path / 'empty.db'}", "-q"])
    assert result.exit_code == 0, result.output
    assert "site: 2 stations (lower bound 2)" in result.output
    doc = json.loads(out.read_text())
    assert {"pallets", "stations", "routes", "program", "parameter_sets"} <= set(doc)
    assert png.stat().st_size > 10_000 and png.read_bytes()[:4] == b"\x89PNG"


def test_every_task_comes_after_its_supports_room(room_for_robot):
    """Issue 15 defect 1: the room's 21 bricks laid on a lintel before it was set (and 108 of the
    house's: the house's plans, from the greedy's stops and searched, ~95 s of the suite's wall
    time until session 14, are checked by benchmarks/bench_program_supports.py)."""
    o = room_for_robot
    assert o.layout.lintels  # the example has lintels to check
    assert support_violations(o.layout, o.program) == []
    assert len(o.document["program"]) == len(o.program.tasks)


class _Lintel:
    def __init__(self, id, supports):
        self.id, self.supports = id, tuple(supports)


@settings(max_examples=200, deadline=None)
@given(st.data())
def test_lintel_positions_follow_their_last_support(data):
    """Any station order and any lintels: each goes right after the last of its supports laid
    at the station (first when all were laid before)."""
    n = data.draw(st.integers(1, 30))
    ids = np.array([f"B{i}" for i in range(n)])
    here = data.draw(st.lists(st.integers(0, n - 1), unique=True, max_size=n))
    lintels = [_Lintel(f"L{k}", data.draw(st.lists(st.integers(0, n - 1), min_size=1, max_size=4, unique=True)))
               for k in range(data.draw(st.integers(0, 5)))]
    bricks = [str(ids[i]) for i in here]
    got = lintel_positions(bricks, lintels, ids)
    placed = [lt for p in sorted(got) for lt in got[p]]
    assert sorted(lt.id for lt in placed) == sorted(lt.id for lt in lintels)
    for p, lts in got.items():
        for lt in lts:
            mine = [bricks.index(str(ids[i])) + 1 for i in lt.supports if str(ids[i]) in bricks]
            assert p == max(mine, default=0)


# each example planned for the robot (~3-5 s on the CI machine): 3 in the suite, the 6 in
# benchmarks/bench_properties.py
@settings(max_examples=examples(suite=3, full=6), deadline=None, derandomize=True,
          suppress_health_check=[HealthCheck.too_slow])
@given(straight_walls().filter(lambda d: d["walls"][0]["openings"]))
def test_every_task_comes_after_its_supports_on_random_walls(doc):
    """Random straight walls with openings (their lintels), planned for the robot."""
    from kbts.errors import KbtsError

    plan = parse_plan(doc)
    try:
        check_plan(plan, CAT)
        o = run_plan(plan, CAT, robot=ROBOT)
    except KbtsError:  # refused with a reason (the layout's own tests check which)
        return
    assert support_violations(o.layout, o.program) == []


TOL_PARAM = 1e-12  # [m | m/s | m/s^2 | -]: the same numbers, through JSON


def test_the_document_parameter_set_gives_the_programs_cycle(out):
    """cycle_params_of(parameter_sets[key]) (for tools reading the plan document) is the
    cycle the program's tasks carry; the rules set it (0.10 m approach), not the defaults."""
    import dataclasses

    from kbts.program import cycle_params_of

    plan, o = out
    doc = json.loads(json.dumps(o.document))
    for key, ps in o.program.parameter_sets.items():
        got, want = cycle_params_of(doc["parameter_sets"][key]), ps.cycle
        for f in dataclasses.fields(want):
            a, b = getattr(got, f.name), getattr(want, f.name)
            if dataclasses.is_dataclass(b):
                a, b = dataclasses.astuple(a), dataclasses.astuple(b)
            assert np.allclose(np.ravel(np.asarray(a, float)), np.ravel(np.asarray(b, float)), atol=TOL_PARAM) \
                if not isinstance(b, (str, bool)) else a == b, f.name
        assert want.approach_height == pytest.approx(ps.technology.approach_height.value)
        assert want.approach_height != CycleParams().approach_height


def test_a_rule_asking_for_a_trajectory_the_cycle_does_not_run_is_refused_naming_it():
    import dataclasses

    from kbts.catalog import TechnologyRule
    from kbts.errors import RuleError
    from kbts.program import cycle_params

    rule = TechnologyRule("joint-place", "Place by a joint move", "test", None, None,
                          {"trajectory_place": "joint"}, priority=10)
    cat = dataclasses.replace(CAT, rules={**CAT.rules, rule.id: rule})
    with pytest.raises(RuleError) as e:
        cycle_params(resolve_rules(cat, "uk-215x102.5x65", "m4"))
    assert e.value.code == "trajectory_unsupported" and "joint-place" in e.value.message


def test_a_cut_unit_is_placed_with_its_own_size_and_mass(out):
    """Issue 17/18: a half or a closer is gripped and laid as the piece it is (its cut length,
    the mass of the volume kept), a whole unit as the catalogue's, exactly."""
    from kbts.program import piece

    plan, o = out
    b = o.layout.bricks
    index = {str(x): i for i, x in enumerate(b.id)}
    places = [t for t in o.program.tasks if isinstance(t, Place)]
    cut = whole = 0
    for t in places:
        i = index[t.brick]
        unit = CAT.brick(t.brick_type)
        if abs(b.length[i] - unit.length) < 1e-9:
            whole += 1
            assert t.size == (unit.length, unit.width, unit.height) and t.mass == unit.mass
        else:
            cut += 1
            assert t.size[0] == pytest.approx(b.length[i], abs=1e-12) and t.size[0] < unit.length
            assert t.size[1:] == (unit.width, unit.height)
            assert t.mass == pytest.approx(unit.mass * b.length[i] / unit.length, rel=1e-12)
        assert (t.size, t.mass) == piece(b, i, unit)
    assert cut and whole  # the garden wall has both


def test_a_unit_cut_to_height_weighs_what_is_left_of_it():
    """A levelling course's unit cut to height (kbts.levelling) and a closer cut lengthwise:
    size and mass of the piece (kbts.program.piece)."""
    from types import SimpleNamespace

    from kbts.program import piece

    unit = SimpleNamespace(length=0.215, width=0.1025, height=0.065, mass=2.6)
    bricks = SimpleNamespace(length=np.array([0.215, 0.215, 0.215]), along=np.array([0.215, 0.1025, 0.046]),
                             across=np.array([0.1025, 0.215, 0.215]), height=np.array([0.040, 0.065, 0.065]))
    size, mass = piece(bricks, 0, unit)  # a stretcher cut to 40 mm high
    assert size == pytest.approx((0.215, 0.1025, 0.040)) and mass == pytest.approx(2.6 * 0.040 / 0.065)
    assert piece(bricks, 1, unit) == ((0.215, 0.1025, 0.065), 2.6)  # a header: whole
    size, mass = piece(bricks, 2, unit)  # a header cut lengthwise (queen closer)
    assert size == pytest.approx((0.215, 0.046, 0.065)) and mass == pytest.approx(2.6 * 0.046 / 0.1025)


def test_each_stations_work_is_worked_out_once_and_handed_on(out):
    """The site planner works out each stop's applicator mount and laying order once
    (kbts.station_work) and the program runs them: the same mounts and orders as working them
    out again, and a station changed since is worked out afresh, not run stale."""
    from dataclasses import replace

    from kbts.program import ParameterSets
    from kbts.station_work import plan_station_work, work_of

    plan, o = out
    sp = o.site
    assert set(sp.station_work) == {st.id for st in sp.stations}
    again = plan_station_work(ROBOT, sp, o.layout, ParameterSets(CAT, o.plan, o.layout))
    for st in sp.stations:
        handed, fresh = sp.station_work[st.id], again[st.id]
        assert handed.order.bricks == fresh.order.bricks and handed.order.picks == fresh.order.picks
        assert (handed.mount is None) == (fresh.mount is None)
        if handed.mount is not None:
            assert handed.mount.to_json() == fresh.mount.to_json()
    applicators = [{"station": st.id, **sp.station_work[st.id].mount.to_json()} for st in sp.stations
                   if sp.station_work[st.id].mount is not None]
    assert list(o.program.applicators) == applicators
    picks = {p.brick_index: p for p in sp.picks}
    st = next(s for s in sp.stations if len(s.bricks) > 1)
    fewer = replace(st, bricks=st.bricks[1:])
    assert sp.station_work[st.id].fits(st, picks) and not sp.station_work[st.id].fits(fewer, picks)
    redone = work_of(sp, fewer, ROBOT, o.layout, picks, ParameterSets(CAT, o.plan, o.layout))
    index = {str(x): i for i, x in enumerate(o.layout.bricks.id)}
    assert sorted(redone.order.bricks) == sorted(index[bid] for bid in fewer.bricks)
