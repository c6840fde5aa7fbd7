"""Renders in the batch site report (issue 7 section 3): ``wallbuilder batch`` on a site of one
short wall (its first bricks: the renders' path at a fraction of the garden's plan and scene)
writes a report whose "Renders" section holds the job's frames as data-URI PNGs; with GL
disabled in the job processes (``MUJOCO_GL=disable``) the run still succeeds and the report says
"no OpenGL backend: renders skipped"; ``render_every`` 0 turns them off.
"""
from __future__ import annotations

import base64
import json
import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

from tests.plans import write_short_wall
from tests.service.test_job_render import need_gl, png_size

ROOT = Path(__file__).resolve().parents[2]
ROBOT = ROOT / "data" / "robots" / "construction-robot.yaml"
MAX_BRICKS = 2
JOB_SIZE = (240, 320)  # [px] (height, width): a job's default render size
SKIPPED = "no OpenGL backend: renders skipped"


def _site(tmp: Path, name: str, **options) -> Path:
    plan = write_short_wall(tmp / f"{name}-plan.json", name)
    doc = {"schema": "wallbuilder/site@1", "name": name, "plans": [str(plan)], "robot": str(ROBOT),
           "options": {"seed": 1, "max_bricks": MAX_BRICKS, **options}}
    path = tmp / f"{name}.json"
    path.write_text(json.dumps(doc))
    return path


def _batch(site: Path, out: Path, **env: str) -> subprocess.CompletedProcess:
    e = {**os.environ, "COLUMNS": "160", "PYTHONUNBUFFERED": "1", **env}
    return subprocess.run([sys.executable, "-c", "from service.cli import main; main()", "batch", str(site),
                           "--out", str(out), "--workers", "1"], cwd=ROOT, env=e, capture_output=True, text=True,
                          timeout=300)


def _section(html: str, title: str) -> str:
    """The text of the report from ``<h3>title</h3>`` to the next heading."""
    start = html.index(f"<h3>{title}</h3>")
    nxt = re.search(r"<h[123]>", html[start + 5:])
    return html[start: start + 5 + nxt.start()] if nxt else html[start:]


def test_batch_report_shows_the_jobs_renders(tmp_path: Path) -> None:
    need_gl()
    out = tmp_path / "out"
    res = _batch(_site(tmp_path, "short-renders"), out, MUJOCO_GL="")  # unset: the workers choose
    assert res.returncode == 0, res.stdout + res.stderr
    result = json.loads((out / "short-renders" / "result.json").read_text())
    entry = result["plans"][0]
    assert result["options"]["render_every"] == 1  # the site default
    renders = entry["renders"]
    assert renders["status"] == "rendered" and renders["backend"] in ("osmesa", "egl"), renders
    frames = renders["frames"]
    laid = [f for f in frames if not f.get("end")]  # then the end of the run (the last retract)
    assert [f["brick"] for f in laid] == [b["id"] for b in entry["simulation"]["bricks"]]
    assert len(frames) - len(laid) <= 1 and frames[:len(laid)] == laid
    assert not any(n.startswith("render_") for n in entry["plots"])  # plots and renders apart
    html = (out / "short-renders" / "report.html").read_text()
    section = _section(html, "Renders")
    uris = re.findall(r"<img alt='([^']*)' src='data:image/png;base64,([^']+)'>", section)
    assert len(uris) == len(frames) and len(laid) == MAX_BRICKS
    for (alt, data), frame in zip(uris, frames):
        assert png_size(base64.b64decode(data)) == JOB_SIZE
        assert (frame["brick"] or "end of the run") in alt
    assert SKIPPED not in html
    # the plots stay in their own section, without the renders
    assert "render 01" not in _section(html, "Simulation")


def test_batch_report_says_renders_skipped_without_gl(tmp_path: Path) -> None:
    out = tmp_path / "out"
    res = _batch(_site(tmp_path, "short-no-gl"), out, MUJOCO_GL="disable")
    assert res.returncode == 0, res.stdout + res.stderr
    result = json.loads((out / "short-no-gl" / "result.json").read_text())
    entry = result["plans"][0]
    assert entry["renders"]["status"] == "no_backend" and entry["renders"]["frames"] == []
    assert entry["simulation"]["bricks_placed"] == MAX_BRICKS
    assert any(w.startswith("renders skipped: no OpenGL backend") for w in entry["simulation"]["warnings"])
    section = _section((out / "short-no-gl" / "report.html").read_text(), "Renders")
    assert SKIPPED in section and "<img" not in section


def _result(renders: dict | None, simulated: bool = True) -> dict:
    return {"site": "s", "key": "s", "site_file": "s.json", "options": {}, "sweep": {},
            "plans": [{"plan": "p.json", "name": "p", "job": "J", "walls": [], "reflectors": [],
                       "plan_output": {"bricks": []}, "plots": [], "renders": renders,
                       "simulation": {"bricks": [], "bricks_placed": 0} if simulated else None}]}


@pytest.mark.parametrize("renders, simulated, expect", [
    ({"status": "off", "frames": [], "reason": None}, True, "Renders off (render_every 0)"),
    ({"status": "no_backend", "frames": [], "reason": "no OpenGL backend (MUJOCO_GL=disable)"}, True, SKIPPED),
    (None, False, "a plan-only run"),
])
def test_report_says_why_there_are_no_renders(renders, simulated, expect) -> None:
    from service.batch.report import render_report

    section = _section(render_report(_result(renders, simulated), images={"J": []}), "Renders")
    assert expect in section and "<img" not in section


def test_report_embeds_render_frames_in_order_with_captions() -> None:
    from service.batch.report import render_report
    from sim.render import png_bytes
    import numpy as np

    pngs = [png_bytes(np.full((3, 5, 3), v, dtype=np.uint8)) for v in (10, 200)]
    renders = {"status": "rendered", "backend": "osmesa", "size": [3, 5], "every": 2, "interval_bricks": 4,
               "reason": None, "frames": [
                   {"name": "render_01.png", "brick": "W1-c01-002", "bricks": 2, "sim_time_s": 30.0, "end": False},
                   {"name": "render_02.png", "brick": None, "bricks": None, "sim_time_s": 75.5, "end": True}]}
    images = {"J": [("layout.png", pngs[0]), ("render_01.png", pngs[0]), ("render_02.png", pngs[1])]}
    html = render_report(_result(renders), images=images)
    section = _section(html, "Renders")
    got = re.findall(r"<img alt='([^']*)' src='data:image/png;base64,([^']+)'>", section)
    assert [base64.b64decode(d) for _, d in got] == pngs
    assert "after brick W1-c01-002 (2 bricks built, t = 30.0 s)" == got[0][0]
    assert got[1][0] == "end of the run (t = 75.5 s)"
    assert "one every 4 brick(s)" in section
    assert "render 01" not in _section(html, "Simulation") and "layout" in _section(html, "Simulation")
