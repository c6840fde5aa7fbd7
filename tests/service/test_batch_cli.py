"""``wallbuilder batch`` end to end: two small sites on two workers, resume after an
interruption, a failing site among good ones, a sweep, and the HTML report's KPI values
against result.json. Sites are tiny (a few bricks) so that plan + simulation stay quick.
"""
from __future__ import annotations

import csv
import json
import os
import re
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from tests.plans import write_short_wall

ROOT = Path(__file__).resolve().parents[2]
ROBOT = ROOT / "data" / "robots" / "construction-robot.yaml"
SIMULATE = os.environ.get("WALLBUILDER_BATCH_TEST_SIMULATE", "1") == "1"
MAX_BRICKS = 2  # simulate the first bricks only: the batch machinery, not the robot, is under test


def _plan(path: Path, name: str, length_mm: float, height_mm: float = 150) -> Path:
    return write_short_wall(path, name, length_mm, height_mm)


def _site(dirpath: Path, name: str, plan: Path, **options) -> Path:
    doc = {"schema": "wallbuilder/site@1", "name": name, "plans": [str(plan)], "robot": str(ROBOT),
           "options": {"seed": 1, "simulate": SIMULATE, "max_bricks": MAX_BRICKS, **options}}
    path = dirpath / f"{name}.json"
    path.write_text(json.dumps(doc))
    return path


def _batch(*args: str, timeout: float = 600) -> subprocess.CompletedProcess:
    env = {**os.environ, "COLUMNS": "160", "PYTHONUNBUFFERED": "1"}
    return subprocess.run([sys.executable, "-c", "from service.cli import main; main()", "batch", *args],
                          cwd=ROOT, env=env, capture_output=True, text=True, timeout=timeout)


@pytest.fixture
def sites(tmp_path: Path) -> dict[str, Path]:
    a = _site(tmp_path, "short-a", _plan(tmp_path / "a.json", "short a", 665))   # 3 bricks a course
    b = _site(tmp_path, "short-b", _plan(tmp_path / "b.json", "short b", 890))   # 4 bricks a course
    return {"a": a, "b": b}


def test_two_sites_two_workers_results_and_summary(sites, tmp_path: Path) -> None:
    out = tmp_path / "out"
    res = _batch(str(sites["a"]), str(sites["b"]), "--workers", "2", "--out", str(out))
    assert res.returncode == 0, res.stdout + res.stderr
    summary = json.loads((out / "summary.json").read_text())["sites"]
    assert {r["key"] for r in summary} == {"short-a", "short-b"}
    for row in summary:
        result = json.loads((out / row["key"] / "result.json").read_text())
        bricks = result["plans"][0]["plan_output"]["bricks"]
        assert row["status"] == "succeeded"
        assert row["bricks_planned"] == len(bricks) > 0
        assert row["peak_rss_mb"] is None or row["peak_rss_mb"] > 10
        if SIMULATE:
            sim = result["plans"][0]["simulation"]
            assert row["bricks_placed"] == sim["bricks_placed"]
            assert row["bricks_per_hour"] > 0
    rows = list(csv.DictReader((out / "summary.csv").open()))
    assert len(rows) == 2 and {"site", "status", "bricks_planned"} <= set(rows[0])
    assert "Batch summary" in res.stdout
    # not a terminal: plain progress lines per site (stage, counts, share of the job)
    for key in ("short-a", "short-b"):
        assert re.search(rf"^{key}: \S.*% of the job\)$", res.stdout, re.M), res.stdout

    # the report's KPI cells carry the same numbers as result.json
    result = json.loads((out / "short-a" / "result.json").read_text())
    html = (out / "short-a" / "report.html").read_text()
    assert "<svg" in html and "http://" not in html.replace("http://www.w3.org/2000/svg", "")
    for key, value in result["kpis"].items():
        m = re.search(rf"data-kpi='{key}'>([^<]*)<", html)
        assert m, f"KPI {key} missing from the report"
        if isinstance(value, (int, float)) and value is not None:
            shown = float(m.group(1).replace(",", ""))
            assert shown == pytest.approx(value, rel=1e-3, abs=1e-3), key

    # a second run skips both; --force re-runs
    again = _batch(str(sites["a"]), str(sites["b"]), "--out", str(out))
    assert again.returncode == 0 and again.stdout.count("skipped") >= 2


@pytest.fixture(scope="module")
def mixed_batch(tmp_path_factory) -> tuple[subprocess.CompletedProcess, Path]:
    """One batch of a good site, a site whose plan is broken and a site whose robot description
    is broken (the two tests below each read what they are about from it); the batch's result
    and its output folder. One worker: each robot description gets a pool of its own (two
    pools here), and no site here needs a second process (two workers are
    test_two_sites_two_workers_results_and_summary's and the interrupted batch's)."""
    tmp = tmp_path_factory.mktemp("mixed")
    bad_plan = tmp / "bad.json"
    bad_plan.write_text(json.dumps({"schema": "wallbuilder/plan@1", "name": "bad", "units": "mm",
                                    "walls": [{"id": "W1", "start": [0, 0], "end": [0, 0], "height": 100,
                                               "thickness": 102.5, "brick": "uk-215x102.5x65", "mortar": "m4"}]}))
    bad = _site(tmp, "broken", bad_plan)
    good = _site(tmp, "good", _plan(tmp / "g.json", "good", 665), simulate=False)
    broken_robot = tmp / "broken-robot.yaml"
    broken_robot.write_text(ROBOT.read_text().replace("l: 0.35 ", "l: -0.35 ", 1))
    odd = tmp / "odd.json"
    odd.write_text(json.dumps({**json.loads(good.read_text()), "name": "odd-robot", "robot": str(broken_robot)}))
    out = tmp / "out"
    return _batch(str(good), str(bad), str(odd), "--workers", "1", "--out", str(out)), out


def test_a_failing_site_does_not_stop_the_others(mixed_batch) -> None:
    res, out = mixed_batch
    assert res.returncode == 1, res.stdout + res.stderr
    rows = {r["key"]: r for r in json.loads((out / "summary.json").read_text())["sites"]}
    assert rows["good"]["status"] == "succeeded"
    assert rows["broken"]["status"] == "failed"
    assert rows["broken"]["error"]["path"] == "walls[0].end"
    assert (out / "broken" / "error.json").is_file() and not (out / "broken" / "result.json").exists()


def test_sweep_gives_a_point_per_value_and_a_plot(sites, tmp_path: Path) -> None:
    out = tmp_path / "out"
    # both points on one job process (one process start, not two): the sweep is under test here,
    # the workers in test_two_sites_two_workers_results_and_summary
    res = _batch(str(sites["a"]), "--sweep", "speed_scale=0.5,1.0", "--workers", "1", "--out", str(out))
    assert res.returncode == 0, res.stdout + res.stderr
    rows = json.loads((out / "summary.json").read_text())["sites"]
    assert sorted(r["sweep.speed_scale"] for r in rows) == [0.5, 1.0]
    if SIMULATE:
        assert (out / "sweep.png").is_file()
        slow, fast = sorted(rows, key=lambda r: r["sweep.speed_scale"])
        assert fast["sim_time_s"] < slow["sim_time_s"]


def test_interrupted_batch_resumes_where_it_stopped(tmp_path: Path) -> None:
    quick = _site(tmp_path, "quick", _plan(tmp_path / "q.json", "quick", 440, 75), simulate=False)
    slow = _site(tmp_path, "slow", _plan(tmp_path / "s.json", "slow", 4490, 1500), max_bricks=None)
    out = tmp_path / "out"
    env = {**os.environ, "PYTHONUNBUFFERED": "1", "PYTHONFAULTHANDLER": "1"}  # SIGABRT: every thread's stack
    # The user's batch at a terminal has SIGINT's default disposition; the suite's own may have it
    # ignored (a background job of a shell without job control: POSIX), which a child inherits and
    # keeps (the batch, rightly, then ignores Ctrl-C): the child sets the default itself.
    foreground = "import signal; signal.signal(signal.SIGINT, signal.default_int_handler); "
    proc = subprocess.Popen([sys.executable, "-c", foreground + "from service.cli import main; main()",
                             "batch", str(quick),
                             str(slow), "--workers", "2", "--out", str(out)], cwd=ROOT, env=env,
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    deadline = time.monotonic() + 300
    while not (out / "quick" / "result.json").exists():
        assert proc.poll() is None, proc.stdout.read()
        assert time.monotonic() < deadline, "the quick site did not finish"
        time.sleep(0.1)
    proc.send_signal(signal.SIGINT)
    try:
        output, _ = proc.communicate(timeout=60)
    except subprocess.TimeoutExpired:  # say where it hangs: the stacks (faulthandler), who holds the output
        alive = proc.poll() is None
        proc.send_signal(signal.SIGABRT)
        try:
            output, _ = proc.communicate(timeout=20)
        except subprocess.TimeoutExpired:
            proc.kill()
            output, _ = proc.communicate()
        pytest.fail(f"the batch did not exit within 60 s of Ctrl-C (process {'alive' if alive else 'ended'}; "
                    f"an ended process: a child kept the output open):\n{output[-30000:]}")
    assert proc.returncode == 1, output
    assert "interrupted" in output
    assert not (out / "slow" / "result.json").exists()
    finished = (out / "quick" / "result.json").stat().st_mtime
    res = _batch(str(quick), "--out", str(out))  # resuming skips what finished
    assert res.returncode == 0 and "skipped" in res.stdout
    assert (out / "quick" / "result.json").stat().st_mtime == finished


def test_the_site_files_robot_is_the_one_used(mixed_batch) -> None:
    """A site naming a robot description runs with it: a broken one fails that site, naming
    the field, while a site on the default robot succeeds in the same batch."""
    res, out = mixed_batch
    assert res.returncode == 1, res.stdout + res.stderr
    rows = {r["key"]: r for r in json.loads((out / "summary.json").read_text())["sites"]}
    assert rows["good"]["status"] == "succeeded"
    assert rows["odd-robot"]["status"] == "failed"
    assert rows["odd-robot"]["error"]["code"] == "robot_description_invalid"
    assert "arm.linkage.l" in (rows["odd-robot"]["error"]["path"] or rows["odd-robot"]["error"]["message"])
    assert (out / "good" / "result.json").is_file() and not (out / "odd-robot" / "result.json").exists()
