"""``wallbuilder plan FILE --ifc-out planned.ifc`` and the job artifact ``layout.ifc``."""
from __future__ import annotations

import json
from pathlib import Path

import ifcopenshell
from typer.testing import CliRunner

from service.cli import app

ROOT = Path(__file__).resolve().parents[2]


def test_plan_ifc_out_writes_into_a_copy_of_the_source(tmp_path):
    src = ROOT / "data" / "cad" / "room.ifc"
    out, layout = tmp_path / "planned.ifc", tmp_path / "layout.json"
    res = CliRunner().invoke(app, ["plan", str(src), "--ifc-out", str(out), "-o", str(layout), "-q",
                                   "--database-url", f"sqlite:///{tmp_path / 'empty.db'}"])
    assert res.exit_code == 0, res.output
    doc = json.loads(layout.read_text())
    model = ifcopenshell.open(str(out))
    source = ifcopenshell.open(str(src))
    assert len(model.by_type("IfcBuildingElementPart")) == len(doc["bricks"])
    assert len(model.by_type("IfcMember")) == len(doc["lintels"])
    assert {w.GlobalId for w in model.by_type("IfcWall")} == {w.GlobalId for w in source.by_type("IfcWall")}


def test_plan_ifc_out_to_a_missing_folder_fails_cleanly(tmp_path):
    res = CliRunner().invoke(app, ["plan", str(ROOT / "data" / "walls" / "room.json"), "-q",
                                   "--ifc-out", str(tmp_path / "nope" / "x.ifc"),
                                   "--database-url", f"sqlite:///{tmp_path / 'empty.db'}"])
    assert res.exit_code == 2
    assert "error" in res.output and "Traceback" not in res.output


def test_job_artifacts_include_layout_ifc():
    from service.jobs.artifacts import build

    doc = json.loads((ROOT / "data" / "walls" / "room.json").read_text())
    from kbts.catalog import Catalog
    from kbts.pipeline import run_plan
    from kbts.spec import check_plan, parse_plan

    plan = parse_plan(doc)
    catalog = Catalog.from_seed()
    check_plan(plan, catalog)
    out = run_plan(plan, catalog)
    files = {name: (media, data) for name, media, data in build({"kind": "plan", "plan": out.document}, plots=False)}
    media, data = files["layout.ifc"]
    assert media == "application/x-step"
    model = ifcopenshell.file.from_string(data.decode("ascii"))
    assert len(model.by_type("IfcBuildingElementPart")) == len(out.document["bricks"])
