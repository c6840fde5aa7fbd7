"""The operator console in a real browser: Debian's Chromium, headless, driven by Playwright.

Against a live ``wallbuilder serve`` on 127.0.0.1 (one per module): sign in, upload a plan
(data/cad/angled.json: two walls, a door and a window, 242 bricks from 2 stops) through the file
picker, start a job, watch it reach ``succeeded``, open the job page, check the KPIs shown
equal the API's result, scrub the 3D replay, keep a screenshot as an artifact; and the errors
of a wrong key and of a malformed upload.
"""
from __future__ import annotations

import json
import math
import os
import re
import shutil
from pathlib import Path

import httpx
import pytest

from tests.service.conftest import ROOT, ROOM, SMALL_PLAN, LiveService, make_key, need_service, prepare_database, wait_job

CHROMIUM = shutil.which("chromium") or "/usr/bin/chromium"
ARTIFACTS = ROOT / "artifacts"
BROWSER_ARGS = ["--headless=new", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
                "--disable-background-networking", "--disable-component-update", "--disable-sync",
                "--enable-unsafe-swiftshader", "--use-angle=swiftshader"]
TIMEOUT_MS = 60_000


@pytest.fixture(scope="module")
def browser():
    need_service("Chromium", Path(CHROMIUM).exists(), f"{CHROMIUM} not installed (apt-get install chromium)")
    try:
        from playwright.sync_api import sync_playwright
    except ImportError:  # pragma: no cover - the test extra installs it
        need_service("Playwright", False, "the playwright package is not installed")
    with sync_playwright() as p:
        b = p.chromium.launch(executable_path=CHROMIUM, args=BROWSER_ARGS)
        yield b
        b.close()


def _live_service(tmp: Path, **env: str) -> LiveService:
    """The service (``env``: its environment's additions) on a new database of its own in
    ``tmp``, and a key (``.key``) for it."""
    url = prepare_database(f"sqlite:///{tmp / 'wallbuilder.db'}")
    svc = LiveService(url, tmp, **env).start()
    svc.key = make_key(url, "console")
    return svc


@pytest.fixture(scope="module")
def live(tmp_path_factory):
    """The service on a database of this module's own, shared by its tests (each works on the
    plans and jobs it made itself, by their ids); killed after the module (nothing is checked of
    its shutdown here: test_live restarts a service gracefully mid-job). A test that stops the
    service takes :func:`own_live` instead."""
    svc = _live_service(tmp_path_factory.mktemp("console"))
    yield svc
    svc.kill()


@pytest.fixture
def own_live(tmp_path):
    """The service on a database of this test's own, for a test that kills and restarts it; its
    jobs wait 1 s at each stage (``WALLBUILDER_JOB_STAGE_DELAY``), so that a small plan's job is
    still running when the test kills the service."""
    svc = _live_service(tmp_path, WALLBUILDER_JOB_STAGE_DELAY="1.0")
    yield svc
    svc.kill()


def _page(browser):
    page = browser.new_page(viewport={"width": 1280, "height": 800})
    page.set_default_timeout(TIMEOUT_MS)
    errors: list[str] = []
    page.on("pageerror", lambda e: errors.append(str(e)))
    page.errors = errors
    return page


def _sign_in(page, base: str, key: str) -> None:
    page.goto(base + "/")
    page.get_by_label("API key").fill(key)
    page.get_by_role("button", name="Sign in").click()


def _upload(page, live, plan: Path) -> str:
    """Sign in and upload ``plan`` through the file picker; its id, once the job form has it
    selected (the module's service holds other tests' plans too: the status line of this upload
    is waited for, not the "Stored plans" heading)."""
    _sign_in(page, live.base, live.key)
    page.wait_for_selector("text=Upload a plan")
    page.set_input_files("#plan-file", str(plan))
    status = page.locator("p.ok[role=status]", has_text="Stored plan")
    status.wait_for()
    plan_id = re.search(r"\(([^()]+)\)\.$", status.inner_text().strip()).group(1)
    assert page.locator("#job-plan").input_value() == plan_id
    return plan_id


def _start(page) -> str:
    """Press Start on the job form; the id of the job page it opens."""
    page.get_by_role("button", name="Start").click()
    page.wait_for_url("**/#/jobs/*")
    return page.url.rsplit("/", 1)[1]


def test_upload_job_kpis_and_replay(browser, live) -> None:
    page = _page(browser)
    _upload(page, live, SMALL_PLAN)
    page.get_by_label("Kind").select_option("plan")
    job_id = _start(page)
    page.wait_for_selector("[data-state=succeeded]", timeout=120_000)
    page.wait_for_selector("table.kpi")

    with httpx.Client(base_url=live.base, headers={"Authorization": f"Bearer {live.key}"}) as c:
        job = wait_job(c, job_id)
        result = c.get(f"/v1/jobs/{job_id}/result").json()
    assert job["state"] == "succeeded"
    shown = page.eval_on_selector("[data-kpi='plan.bricks']", "e => Number(e.dataset.value)")
    expected = sum(v["total"] for v in result["plan"]["quantities"]["bricks"].values())
    assert shown == expected == len(result["plan"]["bricks"])
    mass = page.eval_on_selector("[data-kpi='plan.mass_kg']", "e => Number(e.dataset.value)")
    assert mass == pytest.approx(result["plan"]["quantities"]["mass_kg"])

    # the site plan and the elevation show the layout
    assert page.locator("svg[aria-label^='site plan'] line").count() >= 4
    page.get_by_label("Build order").fill("0")
    first = page.locator("svg[aria-label^='elevation'] rect[data-seq]").count()
    page.get_by_label("Build order").fill(str(max(b["seq"] for b in result["plan"]["bricks"])))
    assert page.locator("svg[aria-label^='elevation'] rect[data-seq]").count() > first

    # scrub the 3D replay: the placed count follows the slider
    page.wait_for_selector("#replay-scrub")
    assert not page.locator("#replay .err").count(), page.locator("#replay").inner_text()
    page.locator("#replay-scrub").fill("0")
    none_placed = int(page.eval_on_selector("#replay-label", "e => e.dataset.placed"))
    page.locator("#replay-scrub").fill("1000")
    all_placed = int(page.eval_on_selector("#replay-label", "e => e.dataset.placed"))
    assert none_placed < all_placed == len(result["plan"]["bricks"])
    page.locator("#replay-scrub").fill("500")
    half = int(page.eval_on_selector("#replay-label", "e => e.dataset.placed"))
    assert none_placed < half < all_placed

    ARTIFACTS.mkdir(exist_ok=True)
    page.screenshot(path=str(ARTIFACTS / "console-job.png"), full_page=True)
    assert (ARTIFACTS / "console-job.png").stat().st_size > 10_000
    assert not page.errors, page.errors
    page.close()


def test_a_plan_that_asks_for_reflector_posts_draws_its_site_plan(browser, live, tmp_path) -> None:
    # site.reflectors may be the word "auto" (no reflectors set up yet): the site plan drawing
    # mapped it as a list of points and the job page threw ("site.reflectors.map is not a function")
    plan = tmp_path / "auto-reflectors.json"
    plan.write_text(json.dumps({"schema": "wallbuilder/plan@1", "units": "mm", "name": "auto reflectors",
                                "defaults": {"brick": "uk-215x102.5x65", "mortar": "m4", "thickness": 102.5},
                                "site": {"reflectors": "auto"},
                                "walls": [{"id": "W1", "start": [0, 0], "end": [2240, 0], "height": 450}]}))
    page = _page(browser)
    _upload(page, live, plan)
    page.get_by_label("Kind").select_option("plan")
    _start(page)
    page.wait_for_selector("[data-state=succeeded]", timeout=120_000)
    page.wait_for_selector("svg[aria-label^='site plan'] line", state="attached")
    assert page.locator("svg[aria-label^='site plan'] line").count() >= 1
    assert not page.errors, page.errors
    page.close()


def test_wrong_key_is_refused_with_a_message(browser, live) -> None:
    page = _page(browser)
    _sign_in(page, live.base, "wb_not-a-key")
    alert = page.get_by_role("alert")
    alert.wait_for()
    assert "refused" in alert.inner_text()
    page.close()


def test_malformed_upload_shows_the_error_at_its_field(browser, live, tmp_path) -> None:
    doc = json.loads(ROOM.read_text())
    doc["walls"][1]["openings"] = doc["walls"][1].get("openings", []) + [
        {"id": "BAD", "kind": "window", "offset": 100, "width": -5, "sill": 300, "head": 900}]
    bad = tmp_path / "bad-room.json"
    bad.write_text(json.dumps(doc))
    page = _page(browser)
    _sign_in(page, live.base, live.key)
    page.wait_for_selector("text=Upload a plan")
    page.set_input_files("#plan-file", str(bad))
    note = page.locator("[data-error-path]")
    try:
        note.wait_for()
    except Exception:
        raise AssertionError(f"no error note; page errors {page.errors}: {page.inner_text('main')[:1500]}")
    n = len(doc["walls"][1]["openings"]) - 1
    assert note.get_attribute("data-error-path") == f"walls[1].openings[{n}].width"
    marked = page.locator("pre.doc span.bad").inner_text()
    assert '"width": -5' in marked
    # the message names the wall and the opening beside the path
    assert f"wall {doc['walls'][1]['id']}, opening BAD: walls[1].openings[{n}].width" in page.get_by_role("alert").first.inner_text()
    garbage = tmp_path / "garbage.json"
    garbage.write_text("{not json")
    page.set_input_files("#plan-file", str(garbage))
    page.get_by_role("alert").first.wait_for()
    assert "json" in page.get_by_role("alert").first.inner_text().lower()
    page.close()


def test_simulate_job_shows_simulation_kpis_and_timed_replay(browser, live, tmp_path) -> None:
    """A simulate job of the first two bricks of a short wall: the simulation's KPIs are shown
    as the API gives them and the replay runs on simulated time from the trace."""
    doc = json.loads(ROOM.read_text())
    doc["name"] = "short wall, first bricks"
    doc["walls"] = [{"id": "W1", "start": [0, 0], "end": [890, 0], "height": 150, "thickness": 102.5}]
    plan = tmp_path / "short-sim.json"
    plan.write_text(json.dumps(doc))
    page = _page(browser)
    _upload(page, live, plan)
    page.get_by_label("Kind").select_option("simulate")
    page.get_by_label("Drive preset").select_option("keb")
    page.get_by_label("Bricks to simulate").fill("2")
    page.locator("#job-renders").check()
    job_id = _start(page)
    page.wait_for_selector("[data-state=succeeded]", timeout=300_000)
    try:
        page.wait_for_selector("[data-kpi='simulation.bricks_placed']")
    except Exception:
        ARTIFACTS.mkdir(exist_ok=True)
        page.screenshot(path=str(ARTIFACTS / "console-simulation-failed.png"), full_page=True)
        raise AssertionError(f"no simulation KPIs; page errors {page.errors}: {page.inner_text('main')[:2000]}")
    with httpx.Client(base_url=live.base, headers={"Authorization": f"Bearer {live.key}"}) as c:
        res = c.get(f"/v1/jobs/{job_id}/result").json()
        sim, renders = res["simulation"], res["renders"]
        names = {a["name"] for a in c.get(f"/v1/jobs/{job_id}/artifacts").json()}
    assert sim["bricks_placed"] == 2 and "trace.json" in names
    section = page.locator("section", has=page.locator("h2", has_text="Renders"))
    section.wait_for()
    if renders["status"] == "rendered":           # an OpenGL backend on this machine
        section.scroll_into_view_if_needed()      # the pictures load when scrolled to
        section.locator("img").first.wait_for()
        page.wait_for_function(f"document.querySelectorAll('#renders img').length == {len(renders['frames'])}")
        assert section.locator("img").count() == len(renders["frames"]) >= 1
        assert "after brick W1-c01-00" in section.locator("figcaption").first.inner_text()
    else:
        assert "No renders" in section.inner_text()
    for key, value in [("bricks_placed", sim["bricks_placed"]),
                       ("placement_error_mm.max", sim["placement_error_mm"]["max"]),
                       ("bricks_per_hour", sim["bricks_per_hour"])]:
        shown = page.eval_on_selector(f"[data-kpi='simulation.{key}']", "e => Number(e.dataset.value)")
        assert shown == pytest.approx(value), key
    # the elevation shows what the simulation placed and what is left
    elev = page.locator("#elev-label").inner_text()
    assert f"the simulation placed 2 of {len(res['plan']['bricks'])} bricks" in elev, elev
    page.wait_for_selector("#replay-scrub")
    label = page.locator("#replay-label")
    page.locator("#replay-scrub").fill("0")
    assert int(label.get_attribute("data-placed")) == 0
    page.locator("#replay-scrub").fill("1000")
    assert int(label.get_attribute("data-placed")) == 2
    assert re.search(r"\d+:\d\d:\d\d of \d+:\d\d:\d\d simulated", label.inner_text())  # h:mm:ss, simulated time
    with httpx.Client(base_url=live.base, headers={"Authorization": f"Bearer {live.key}"}) as c:
        trace = c.get(f"/v1/jobs/{job_id}/artifacts/trace.json").json()
    _replay_arm_follows_the_trace(page, trace, job_id)
    # Play at the end starts again from the beginning
    page.locator("#replay-scrub").fill("1000")
    page.locator("#replay-speed").select_option("1")
    page.locator("#replay-play").click()
    page.wait_for_function("Number(document.querySelector('#replay-label').dataset.time) < 1")
    page.locator("#replay-play").click()  # pause
    assert page.locator("#replay-play").inner_text() == "Play"
    page.set_viewport_size({"width": 1024, "height": 768})  # a tablet
    ARTIFACTS.mkdir(exist_ok=True)
    page.screenshot(path=str(ARTIFACTS / "console-simulation-tablet.png"), full_page=True)
    assert not page.errors, page.errors
    page.close()


LINK_TOL_M = 1e-3  # [m] the drawn arm's joint points against the kinematics of the trace's joints
ARM_PIXELS_MIN = 0.5  # [-] share of the sampled pixels along the drawn link E-G that are arm-coloured


def _trace_state(trace: dict, t: float) -> tuple[list[float], list[float]]:
    """Platform pose (x, y, yaw, lift) and joints q at time t, interpolated as the viewer does."""
    col = {c: i for i, c in enumerate(trace["columns"])}
    frames = trace["frames"]
    times = [f[col["t"]] for f in frames]
    i = max(0, min(len(times) - 2, next((k for k in range(len(times)) if times[k] > t), len(times)) - 1))
    f = 0.0 if times[i + 1] == times[i] else min(1.0, max(0.0, (t - times[i]) / (times[i + 1] - times[i])))
    lerp = lambda name: frames[i][col[name]] + (frames[i + 1][col[name]] - frames[i][col[name]]) * f  # noqa: E731
    q = [lerp(n) for n in ("theta1", "d2", "d3", "theta4", "theta5")]
    lev = [lerp(n) for n in ("lev_fl", "lev_fr", "lev_rl", "lev_rr")]
    return [lerp("x"), lerp("y"), lerp("yaw"), sum(lev) / 4], q


def _replay_arm_follows_the_trace(page, trace: dict, job_id: str) -> None:
    """The replay's arm at a time of the trace: its joint points (read back from the scene graph)
    are motion.arm's linkage points of the trace's joints there, and the screenshot shows the
    arm's colour along the drawn link E-G."""
    import numpy as np
    from PIL import Image

    from motion.robot import load_robot

    robot = load_robot()
    page.locator("#replay-scrub").fill("400")
    t = float(page.eval_on_selector("#replay-label", "e => e.dataset.time"))
    pose, q = _trace_state(trace, t)
    x, y, yaw, mean_stroke = pose
    bx, by, bz, byaw = robot.platform.arm_base
    lift = mean_stroke - robot.leveling.stroke_nominal
    cy, sy = math.cos(yaw), math.sin(yaw)
    base = np.array([x + cy * bx - sy * by, y + sy * bx + cy * by, bz + lift])
    c, s_ = math.cos(yaw + byaw), math.sin(yaw + byaw)
    R = np.array([[c, -s_, 0.0], [s_, c, 0.0], [0.0, 0.0, 1.0]])
    expected = {k: base + R @ v for k, v in robot.arm.linkage_points(q).items()}
    shown = page.evaluate("document.querySelector('#replay-canvas').viewer.linkPoints()")
    for k, v in expected.items():
        assert np.linalg.norm(np.array(shown[k]) - v) < LINK_TOL_M, (k, shown[k], v.tolist())
    canvas = page.locator("#replay-canvas")
    ARTIFACTS.mkdir(exist_ok=True)
    page.get_by_role("button", name="Arm close-up").click()
    canvas.screenshot(path=str(ARTIFACTS / "console-replay-arm.png"))
    page.get_by_role("button", name="Station").click()  # the whole arm in view
    shot = ARTIFACTS / "console-replay-station.png"
    canvas.screenshot(path=str(shot))
    img = np.asarray(Image.open(shot).convert("RGB")).astype(int)
    box = canvas.bounding_box()
    sx, sy_ = img.shape[1] / box["width"], img.shape[0] / box["height"]
    hits = n = 0
    seen = []
    for f in np.linspace(0.5, 0.95, 7):  # along the link E-G, as projected by the viewer's camera
        p = (expected["E"] + f * (expected["G"] - expected["E"])).tolist()
        u, v = page.evaluate("p => document.querySelector('#replay-canvas').viewer.project(p)", p)
        if not (0 <= u < box["width"] and 0 <= v < box["height"]):
            continue
        n += 1
        patch = img[max(0, int(v * sy_) - 2):int(v * sy_) + 3, max(0, int(u * sx) - 2):int(u * sx) + 3].reshape(-1, 3)
        r, g, b = patch.T
        seen.append((round(u), round(v), patch.mean(axis=0).round().tolist()))
        hits += bool(np.any((r > 90) & (r > 1.25 * g) & (r < 1.9 * g) & (b < 0.45 * g)))  # the arm's orange (0xf29a1a), lit or shaded
    assert n >= 3 and hits / n >= ARM_PIXELS_MIN, (hits, n, seen, img.shape, box)
