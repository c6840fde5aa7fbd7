"""``wallbuilder simulate``: the document, figures and trace it writes; clean errors (exit 2)."""
from __future__ import annotations

import json

from typer.testing import CliRunner

from service.cli import app
from tests.plans import write_short_wall


def test_simulate_writes_document_plots_and_trace(tmp_path):
    out, plots, trace = tmp_path / "sim.json", tmp_path / "plots", tmp_path / "trace.json"
    plan = write_short_wall(tmp_path / "short.json")  # the command's outputs, not the garden's plan
    r = CliRunner().invoke(app, ["simulate", str(plan), "--max-bricks", "1",
                                 "--drive", "keb", "--seed", "3", "-o", str(out), "--plots", str(plots),
                                 "--trace", str(trace), "-q"])
    assert r.exit_code == 0, r.output
    doc = json.loads(out.read_text())
    assert doc["schema"] == "wallbuilder/simulation@1" and doc["bricks_placed"] == 1
    assert {p.name for p in plots.iterdir()} >= {"axes_arm.png", "following_error.png", "placement_error.png"}
    tr = json.loads(trace.read_text())
    assert tr["schema"] == "wallbuilder/trace@1" and tr["rate_hz"] == 25 and tr["frames"]


def test_simulate_bad_options_exit_2(data_dir):
    plan = str(data_dir / "walls" / "garden-wall.json")
    r = CliRunner().invoke(app, ["simulate", plan, "--drive", "bogus", "-q"])
    # the message names the option as this command spells it (the API says options.drive)
    assert r.exit_code == 2 and "--drive" in r.output and "keb" in r.output and "option." not in r.output
    r = CliRunner().invoke(app, ["simulate", plan, "--range-noise", "-1", "-q"])
    assert r.exit_code == 2 and "--range-noise" in r.output
    r = CliRunner().invoke(app, ["simulate", plan, "--fault", "jam:brick=1", "-q"])
    assert r.exit_code == 2 and "names the axis" in r.output
