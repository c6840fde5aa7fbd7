"""The application program: structure per station, every brick once, parameters from rules."""
from __future__ import annotations

import json

import pytest

from kbts.catalog import Catalog
from kbts.pipeline import plan_site, run_plan
from kbts.program import task_parameters
from kbts.catalog.rules import resolve_rules
from kbts.spec import check_plan, parse_plan
from motion.robot import load_robot

CAT = Catalog.from_seed()
ROBOT = load_robot()


@pytest.fixture(scope="module")
def out(data_dir):
    plan = parse_plan(json.loads((data_dir / "walls" / "garden-wall.json").read_text()))
    check_plan(plan, CAT)
    return plan, run_plan(plan, CAT, robot=ROBOT)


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
        for bid in st["bricks"]:
            assert [t["task"] for t in prog[i:i + 3]] == ["pick", "mortar", "place"]
            assert all(t["brick"] == bid and t["station"] == sid for t in prog[i:i + 3])
            i += 3
        while i < len(prog) and prog[i]["task"] == "set_lintel":
            i += 1
    assert i == len(prog)


def test_every_brick_once_with_its_pallet_slot(out):
    plan, o = out
    prog = o.document["program"]
    picks = [t for t in prog if t["task"] == "pick"]
    assert sorted(t["brick"] for t in picks) == sorted(b["id"] for b in o.document["bricks"])
    site = {p.brick: p for p in o.site.picks}
    for t in picks:
        assert (t["pallet"], t["slot"]) == (site[t["brick"]].pallet, site[t["brick"]].slot)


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
    assert task_parameters(d, place)["trajectory_place"]["value"] in ("linear", "joint")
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
    result = CliRunner().invoke(app, ["plan", str(data_dir / "walls" / "garden-wall.json"), "-o", str(out),
                                      "--plot-site", str(png), "--database-url",
                                      f"sqlite:///{tmp_path / 'empty.db'}", "-q"])
    assert result.exit_code == 0, result.output
    assert "site: 2 stations (lower bound 2)" in result.output
    doc = json.loads(out.read_text())
    assert {"pallets", "stations", "routes", "program", "parameter_sets"} <= set(doc)
    assert png.stat().st_size > 10_000 and png.read_bytes()[:4] == b"\x89PNG"
