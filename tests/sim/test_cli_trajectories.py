"""``wallbuilder simulate PLAN --trajectories FILE`` and ``wallbuilder robot trajectories PLAN -o FILE``."""
from __future__ import annotations

import csv
import json
from pathlib import Path

from typer.testing import CliRunner

from service.cli import app
from tests.plans import write_short_wall

ROOT = Path(__file__).resolve().parents[2]
GARDEN = ROOT / "data" / "walls" / "garden-wall.json"


def test_simulate_writes_the_executed_cycles(tmp_path):
    out, sim = tmp_path / "cycles.json", tmp_path / "sim.json"
    plan = write_short_wall(tmp_path / "short.json")  # the cycles written, not the garden's plan
    res = CliRunner().invoke(app, ["simulate", str(plan), "--max-bricks", "2", "-q", "-o", str(sim),
                                   "--trajectories", str(out), "--database-url", f"sqlite:///{tmp_path / 'e.db'}"])
    assert res.exit_code == 0, res.output
    doc = json.loads(out.read_text())
    placed = [b for b in json.loads(sim.read_text())["bricks"] if b["placed"]]
    assert doc["source"] == "simulation" and [c["brick"] for c in doc["cycles"]] == [b["id"] for b in placed]
    for c in doc["cycles"]:
        pts = c["trajectory"]["points"]
        times = [p["time_from_start"]["sec"] + 1e-9 * p["time_from_start"]["nanosec"] for p in pts]
        assert len(pts) > 10 and times == sorted(times)


def test_robot_trajectories_writes_program_cycles_as_csv(tmp_path):
    out = tmp_path / "program.csv"
    plan = write_short_wall(tmp_path / "short.json")
    res = CliRunner().invoke(app, ["robot", "trajectories", str(plan), "--max-cycles", "2", "--rate", "20",
                                   "--urdf-joints", "-o", str(out), "--database-url", f"sqlite:///{tmp_path / 'e.db'}"])
    assert res.exit_code == 0, res.output
    rows = list(csv.DictReader(out.open()))
    assert {r["cycle"] for r in rows} == {"0", "1"}
    assert "link_O" in rows[0] and "theta5_acc" in rows[0]


def test_robot_trajectories_refuses_a_bad_rate(tmp_path):
    res = CliRunner().invoke(app, ["robot", "trajectories", str(GARDEN), "--rate", "0", "-o", str(tmp_path / "x.csv")])
    assert res.exit_code == 2
