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
    assert "1920 bricks" in text and "3 lintels" in text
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
    assert "10933 bricks" in p.stdout
    assert len(json.loads(out.read_text())["bricks"]) == 10933
    bad = tmp_path / "bad.json"
    bad.write_text(json.dumps({"units": "mm", "walls": [{"id": "W", "start": [0, 0], "end": [0, 0], "height": 500,
                                                           "thickness": 102.5, "brick": "uk-215x102.5x65",
                                                           "mortar": "m4"}]}))
    p = subprocess.run([str(exe), "plan", str(bad)], capture_output=True, text=True, env=env, timeout=120)
    assert p.returncode == 2
    assert "walls[0].end" in p.stderr and "Traceback" not in p.stderr + p.stdout


# -- the bad-input battery, as a user meets it: one clean line naming the JSON path, exit 2 ------

def _garden() -> dict:
    return json.loads((WALLS / "garden-wall.json").read_text())


def _w(**kw):
    return lambda d: d["walls"][0].update(kw)


def _op(**kw):
    o = {"id": "O1", "kind": "window", "offset": 500, "width": 900, "sill": 300, "head": 600, **kw}
    return o


BATTERY = [
    # (case, file name, contents: bytes or a mutation of the garden wall, words the message must hold)
    ("not json", "p.json", b"{not json", ["not valid JSON", "line 1"]),
    ("empty file", "p.json", b"", ["empty"]),
    ("json array", "p.json", b"[1, 2]", ["JSON object"]),
    ("too deep", "p.json", b"[" * 100_000 + b"]" * 100_000, ["nested too deeply"]),
    ("duplicate key", "p.json", b'{"units": "mm", "units": "m"}', ["units", "twice"]),
    ("latin-1", "p.json", '{"name": "M\u00e4uer"}'.encode("latin-1"), ["UTF-8"]),
    ("txt file", "p.txt", b"{}", ["unsupported plan format", ".txt"]),
    ("missing walls", "p.json", lambda d: d.pop("walls"), ["walls:", "missing"]),
    ("missing height", "p.json", lambda d: d["walls"][0].pop("height"), ["walls[0].height", "missing"]),
    ("unknown units", "p.json", lambda d: d.update(units="ft"), ["units:", "mm"]),
    ("nan", "p.json", _w(height=float("nan")), ["walls[0].height", "finite"]),
    ("infinity", "p.json", _w(end=[float("-inf"), 0]), ["walls[0].end[0]", "finite"]),
    ("negative", "p.json", _w(height=-900), ["walls[0].height", "positive"]),
    ("huge", "p.json", _w(end=[1e300, 0]), ["walls[0].end[0]", "too large"]),
    ("huge integer", "p.json", _w(height=10**400), ["walls[0].height", "finite"]),
    ("too many bricks", "p.json", _w(end=[1e7, 0], height=1e5), ["walls[0]", "bricks"]),
    ("zero-length wall", "p.json", _w(end=[0, 0]), ["walls[0].end", "zero length"]),
    ("shorter than the minimum cut", "p.json", _w(end=[40, 0]), ["walls[0].end", "shorter than the shortest piece"]),
    ("opening beyond the end", "p.json", _w(openings=[_op(offset=5000)]), ["walls[0].openings[0].offset", "beyond"]),
    ("opening past the end", "p.json", _w(openings=[_op(offset=4000)]), ["walls[0].openings[0].width", "past"]),
    ("opening above the height", "p.json", _w(openings=[_op(head=1200)]), ["walls[0].openings[0].head", "above"]),
    ("overlapping openings", "p.json", _w(openings=[_op(), _op(id="O2", offset=1000)]),
     ["walls[0].openings[1].offset", "overlaps"]),
    ("unknown brick", "p.json", lambda d: d["defaults"].update(brick="uk-215x102.5x66"),
     ["defaults.brick", "did you mean 'uk-215x102.5x65'"]),
    ("unknown mortar", "p.json", lambda d: d["defaults"].update(mortar="m5"), ["defaults.mortar", "did you mean"]),
    ("bond vs thickness", "p.json", _w(bond="english"), ["walls[0].bond", "thick"]),
    ("duplicate wall id", "p.json", lambda d: d["walls"].append(dict(d["walls"][0], start=[0, 2000], end=[4490, 2000])),
     ["walls[1].id", "duplicate"]),
    # a message with brackets must not be eaten as rich markup ("must be  (got [0, 0])")
    ("short reflector", "p.json", lambda d: d["site"].update(reflectors=[[0, 0]]), ["site.reflectors[0]", "[x, y, z]"]),
    ("markup in an id", "p.json", lambda d: d["walls"].append(dict(d["walls"][0], id="[bold]W1"))
     or d["walls"].append(dict(d["walls"][0], id="[bold]W1")), ["walls[2].id", "'[bold]W1'"]),
    ("unicode brick", "p.json", _w(brick="z\u00efegel\U0001f9f1"), ["walls[0].brick", "z\u00efegel\U0001f9f1", "known"]),
    ("long name", "p.json", lambda d: d.update(name="x" * 100_000), ["name:", "too long"]),
]


@pytest.mark.parametrize("name, content, words", [c[1:] for c in BATTERY], ids=[c[0] for c in BATTERY])
def test_bad_input_battery_exits_2_with_one_clean_line(tmp_path, db_url, name, content, words):
    bad = tmp_path / name
    if callable(content):
        doc = _garden()
        content(doc)
        bad.write_text(json.dumps(doc), encoding="utf-8")
    else:
        bad.write_bytes(content)
    result, text = _run(["plan", str(bad), "--database-url", db_url, "-q"])
    assert result.exit_code == 2, text
    assert "Traceback" not in text and len(text.strip().splitlines()) == 1, text[:2000]
    assert str(bad) in text and all(w in text for w in words), text


def test_directory_large_file_and_unicode_plan(tmp_path, db_url):
    d = tmp_path / "dir.json"
    d.mkdir()
    result, text = _run(["plan", str(d), "--database-url", db_url, "-q"])
    assert result.exit_code == 2 and "directory" in text.lower() and len(text.strip().splitlines()) == 1
    big = tmp_path / "big.json"
    big.write_text(json.dumps(dict(_garden(), name="x" * (50 * 1024 * 1024))))  # 50 MB
    result, text = _run(["plan", str(big), "--database-url", db_url, "-q"])
    assert result.exit_code == 2 and "more than the limit" in text and len(text) < 500
    doc = _garden()
    doc["name"] = "Gartenmauer \u00fc \U0001f9f1"
    doc["walls"][0]["id"] = "Wand-\u00e4"
    ok = tmp_path / "m\u00e4uer.json"
    ok.write_text(json.dumps(doc, ensure_ascii=False), encoding="utf-8")
    result, text = _run(["plan", str(ok), "--database-url", db_url, "-q"])
    assert result.exit_code == 0, text
    assert "Gartenmauer \u00fc \U0001f9f1" in text and "Wand-\u00e4" in text and "246 bricks" in text


def test_materials_and_schema_commands_fail_cleanly(tmp_path):
    not_a_db = tmp_path / "not-a-db.sqlite"
    not_a_db.write_bytes(b"this is not a database" * 100)
    for args in (["materials", "list", "--database-url", f"sqlite:///{not_a_db}"],
                 ["materials", "list", "--database-url", "nosuchdriver://x"],
                 ["materials", "load", "--database-url", f"sqlite:///{tmp_path}/x.db", "--seed-dir",
                  str(tmp_path / "nope")],
                 ["materials", "list", "--kind", "bolts", "--database-url", f"sqlite:///{tmp_path}/y.db"]):
        result, text = _run(args)
        assert result.exit_code == 2, (args, text)
        assert "Traceback" not in text, (args, text)
    result, text = _run(["schema"])
    assert result.exit_code == 0 and json.loads(text)["$id"] == "wallbuilder/plan@1"
    result, text = _run(["schema", "extra"])
    assert result.exit_code == 2 and "Traceback" not in text


@pytest.mark.parametrize("option, target, words", [
    ("--plot", "elevation.bogus", "unsupported format"),  # was a matplotlib ValueError traceback
    ("--plot-site", "site.bogus", "unsupported format"),
    ("-o", "no/such/dir/layout.json", "No such file or directory"),
    ("--plot", "no/such/dir/elevation.png", "No such file or directory"),
    ("-o", ".", "directory"),
])
def test_unwritable_outputs_exit_2(tmp_path, db_url, option, target, words):
    result, text = _run(["plan", str(WALLS / "garden-wall.json"), option, str(tmp_path / target),
                         "--database-url", db_url, "-q"])
    assert result.exit_code == 2, text
    assert "Traceback" not in text and words in text
