"""``wallbuilder plan`` end to end: summary, outputs, and bad plans exiting 2 with the path."""
from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest
from typer.testing import CliRunner

from service.cli import app

ROOT = Path(__file__).resolve().parents[2]
WALLS = ROOT / "data" / "walls"


@pytest.fixture()
def db_url(tmp_path):
    # a database that was never loaded: the command falls back to the seed files
    return f"sqlite:///{tmp_path / 'empty.db'}"


def _run(args):
    result = CliRunner().invoke(app, args)
    return result, result.output  # stdout and stderr as a terminal shows them


def test_plan_garden_wall_writes_layout_and_plot(tmp_path, db_url):
    out, png = tmp_path / "layout.json", tmp_path / "elevation.png"
    result, text = _run(["plan", str(WALLS / "garden-wall.json"), "-o", str(out), "--plot", str(png),
                         "--database-url", db_url, "-q"])
    assert result.exit_code == 0, text
    assert "246 bricks" in text and "uk-215x102.5x65" in text
    assert "built height: 0.900 m" in text and "mortar" in text and "mass" in text
    doc = json.loads(out.read_text())
    assert doc["schema"] == "wallbuilder/layout@1" and doc["units"] == "m"
    assert len(doc["bricks"]) == 246 and doc["built_height"] == {"W1": 0.9}
    assert set(doc["bricks"][0]) >= {"id", "wall", "course", "kind", "brick", "length", "x", "y", "z", "yaw", "seq",
                                     "supports"}
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_plan_room_reports_cuts_and_lintels(db_url):
    result, text = _run(["plan", str(WALLS / "room.json"), "--database-url", db_url, "-q"])
    assert result.exit_code == 0, text
    assert "1918 bricks" in text and "3 lintels" in text
    assert "cuts: 4" in text and "uk-pc-100x65-1500 x 2" in text


@pytest.mark.parametrize("mutate, path, words", [
    (lambda d: d["walls"][0]["openings"][0].update(width=-5), "walls[0].openings[0].width", "positive"),
    (lambda d: d["walls"][0].update(brick="uk-215x102"), "walls[0].brick", "did you mean"),
    (lambda d: d.update(units="furlong"), "units", "mm"),
    (lambda d: d["walls"][0].update(bond="flemish"), "walls[0].bond", "thick"),
])
def test_bad_plan_exits_2_with_the_path(tmp_path, db_url, mutate, path, words):
    doc = json.loads((WALLS / "room.json").read_text())
    doc["walls"][0]["openings"] = [{"id": "X", "kind": "window", "offset": 500, "width": 600, "sill": 300,
                                    "head": 900}]
    mutate(doc)
    bad = tmp_path / "bad.json"
    bad.write_text(json.dumps(doc))
    result, text = _run(["plan", str(bad), "--database-url", db_url])
    assert result.exit_code == 2, text
    assert path in text and str(bad) in text and words in text
    assert "Traceback" not in text
    assert len(text.strip().splitlines()) == 1


def test_not_json_and_missing_file_exit_2(tmp_path, db_url):
    bad = tmp_path / "broken.json"
    bad.write_text("{not json")
    result, text = _run(["plan", str(bad), "--database-url", db_url])
    assert result.exit_code == 2 and str(bad) in text and "Traceback" not in text
    result, text = _run(["plan", str(tmp_path / "missing.json"), "--database-url", db_url])
    assert result.exit_code == 2 and "missing.json" in text


def test_console_script_end_to_end(tmp_path):
    """The installed ``wallbuilder`` command, as a user runs it (a fresh, unloaded database)."""
    exe = Path(sys.executable).with_name("wallbuilder")
    env = dict(os.environ, DATABASE_URL=f"sqlite:///{tmp_path / 'fresh.db'}")
    out = tmp_path / "house.json"
    p = subprocess.run([str(exe), "plan", str(WALLS / "house.json"), "-o", str(out), "-q"], capture_output=True,
                       text=True, env=env, timeout=120)
    assert p.returncode == 0, p.stderr
    assert "10885 bricks" in p.stdout
    assert len(json.loads(out.read_text())["bricks"]) == 10885
    bad = tmp_path / "bad.json"
    bad.write_text(json.dumps({"units": "mm", "walls": [{"id": "W", "start": [0, 0], "end": [0, 0], "height": 500,
                                                           "thickness": 102.5, "brick": "uk-215x102.5x65",
                                                           "mortar": "m4"}]}))
    p = subprocess.run([str(exe), "plan", str(bad)], capture_output=True, text=True, env=env, timeout=120)
    assert p.returncode == 2
    assert "walls[0].end" in p.stderr and "Traceback" not in p.stderr + p.stdout
