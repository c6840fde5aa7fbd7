"""The console as a site engineer uses it every day (issue 16), in Debian's headless Chromium:
Delete asks first and keeps the results, a deep link survives signing in, a dead service shows a
banner and the page reconnects (and says the job was run again), downloads, and an automated
accessibility audit (axe-core from npm) with no serious violations.

The simulation replay (the arm against the trace's joints, Play from the end) is in
``test_console_browser.py``'s simulate test, which already pays for a simulation.
"""
from __future__ import annotations

import json
import re

import httpx
import pytest

from tests.service.conftest import ROOT, SMALL_PLAN, auth, need_service, wait_job
from tests.service.test_console_browser import ARTIFACTS, _page, _sign_in, browser, live, own_live  # noqa: F401 (fixtures)

AXE = ROOT / "console" / "node_modules" / "axe-core" / "axe.min.js"


def _plan_job(c: httpx.Client, plan_path, kind: str = "plan", wait: bool = True) -> tuple[dict, dict]:
    plan = c.post("/v1/plans", content=plan_path.read_bytes(), headers={"Content-Type": "application/json"}).json()
    job = c.post("/v1/jobs", json={"plan_id": plan["id"], "kind": kind}).json()
    if wait:
        job = wait_job(c, job["id"], timeout=120)
        assert job["state"] == "succeeded", job
    return plan, job


def _axe(page) -> list[dict]:
    """axe-core's serious and critical violations on the page as it is."""
    page.add_script_tag(path=str(AXE))
    res = page.evaluate("async () => (await axe.run(document, {resultTypes: ['violations']})).violations"
                        ".map(v => ({id: v.id, impact: v.impact, nodes: v.nodes.slice(0, 3).map(n => n.target.join(' '))}))")
    return [v for v in res if v["impact"] in ("serious", "critical")]


def test_delete_asks_keeps_results_and_deep_link_survives_sign_in(browser, live) -> None:
    with live.client(live.key) as c:
        used, job = _plan_job(c, SMALL_PLAN)
        bare = c.post("/v1/plans", content=SMALL_PLAN.read_bytes(), headers={"Content-Type": "application/json"}).json()
    page = _page(browser)
    # a link to the job, opened before signing in, lands on the job after signing in
    page.goto(f"{live.base}/#/jobs/{job['id']}")
    page.get_by_label("API key").fill(live.key)
    page.get_by_role("button", name="Sign in").click()
    page.wait_for_selector("[data-state=succeeded]")
    assert job["id"][:8] in page.locator("h1").inner_text()
    page.locator("h1", has_text=used["name"]).wait_for()  # the plan's name, not only its id

    # the jobs list: the plan's name, the job's kind, duration and a result summary
    page.goto(f"{live.base}/#/jobs")
    jrow = page.locator(f"tr[data-job='{job['id']}']")
    page.wait_for_function(f"document.querySelector(\"tr[data-job='{job['id']}'] td.result\")?.textContent.includes('bricks')")
    assert used["name"] in jrow.inner_text() and "plan" in jrow.inner_text()
    assert re.search(r"\d+:\d\d:\d\d", jrow.inner_text())

    page.goto(f"{live.base}/#/plans")
    row = page.locator(f"tr[data-plan='{used['id']}']")
    row.get_by_role("button", name="Delete").click()
    dialog = page.locator("#confirm-delete")
    dialog.wait_for()
    assert "1 job, 1 with results" in dialog.inner_text() and "kept" in dialog.inner_text()
    page.locator("#confirm-no").click()  # keep it: nothing happens
    assert row.count() == 1 and page.locator("#confirm-delete").count() == 0
    row.get_by_role("button", name="Delete").click()
    page.locator("#confirm-yes").click()
    page.locator(f"tr[data-plan='{used['id']}']").wait_for(state="detached")
    assert "archived" in page.locator("#toast").inner_text()
    with live.client(live.key) as c:  # what survives: the job, its result and its files
        assert c.get(f"/v1/jobs/{job['id']}").json()["state"] == "succeeded"
        assert c.get(f"/v1/jobs/{job['id']}/result").status_code == 200
        assert c.get(f"/v1/jobs/{job['id']}/artifacts").json()
    page.goto(f"{live.base}/#/jobs/{job['id']}")
    page.wait_for_selector("table.kpi")

    page.goto(f"{live.base}/#/plans")
    page.locator(f"tr[data-plan='{bare['id']}']").get_by_role("button", name="Delete").click()
    assert "no jobs" in page.locator("#confirm-delete").inner_text()
    page.locator("#confirm-yes").click()
    page.locator(f"tr[data-plan='{bare['id']}']").wait_for(state="detached")
    with live.client(live.key) as c:
        assert c.get(f"/v1/plans/{bare['id']}").status_code == 404
    assert not page.errors, page.errors
    page.close()


def test_service_down_shows_a_banner_and_the_page_reconnects(browser, own_live) -> None:
    """SIGKILL the service while a job runs: a banner, the job's state marked as last known and
    its Cancel disabled; after the restart the banner goes, the stream resumes, the job (run
    again by the restarted service) succeeds and the page says it was attempt 2."""
    live = own_live  # its own service: this test kills it (its job stages last 1 s or more)
    with live.client(live.key) as c:
        _, job = _plan_job(c, SMALL_PLAN, wait=False)
    page = _page(browser)
    _sign_in(page, live.base, live.key)
    page.wait_for_selector("text=Upload a plan")
    page.goto(f"{live.base}/#/jobs/{job['id']}")
    page.wait_for_selector("[data-state=running]", timeout=60_000)
    live.kill()
    page.locator("#banner").wait_for(state="visible", timeout=30_000)
    assert "cannot be reached" in page.locator("#banner").inner_text()
    page.locator("#job-connection").wait_for()
    assert page.get_by_role("button", name="Cancel").is_disabled()
    assert page.locator("#who").get_attribute("data-health") == "down"
    ARTIFACTS.mkdir(exist_ok=True)
    page.screenshot(path=str(ARTIFACTS / "console-service-down.png"))
    live.start()
    page.locator("#banner").wait_for(state="hidden", timeout=30_000)
    page.wait_for_selector("[data-state=succeeded]", timeout=120_000)
    assert "attempt 2 of 3" in page.locator("#job-attempt").inner_text()
    assert page.locator("#job-connection").count() == 0
    assert page.locator("#who").get_attribute("data-health") == "ok"
    page.close()


def test_downloads_and_accessibility(browser, live, tmp_path) -> None:
    need_service("axe-core", AXE.exists(), f"{AXE} missing (run `npm ci` in console/, or `make console`)")
    with live.client(live.key) as c:
        _, job = _plan_job(c, SMALL_PLAN)
        expected_csv = c.get(f"/v1/jobs/{job['id']}/artifacts/bricks.csv").text
        result = c.get(f"/v1/jobs/{job['id']}/result").json()
    page = _page(browser)
    _sign_in(page, live.base, live.key)
    page.wait_for_selector("text=Upload a plan")
    assert _axe(page) == []
    page.goto(f"{live.base}/#/jobs/{job['id']}")
    page.wait_for_selector("#replay-canvas")
    page.wait_for_selector("#program table")
    with page.expect_download() as dl:
        page.locator("[data-download='bricks.csv']").click()
    path = tmp_path / "bricks.csv"
    dl.value.save_as(path)
    assert path.read_text() == expected_csv
    with page.expect_download() as dl:
        page.locator("[data-download='result.json']").click()
    dl.value.save_as(tmp_path / "result.json")
    assert json.loads((tmp_path / "result.json").read_text())["plan"]["bricks"] == result["plan"]["bricks"]
    # the program: a table per station, poses in mm and degrees, no cap on the tasks shown
    station = result["plan"]["stations"][0]["id"]
    n_tasks = sum(1 for t in result["plan"]["program"] if t.get("station") == station)
    page.locator("#program-station").select_option(station)
    assert page.locator("#program tbody tr").count() == n_tasks
    assert " mm" in page.locator("#program tbody").inner_text() and "°" in page.locator("#program tbody").inner_text()
    # a brick of the program shows in the elevation (its wall, built up to it) and in the replay (placed)
    task = next(t for t in result["plan"]["program"] if t.get("station") == station and t["task"] == "place")
    brick = next(b for b in result["plan"]["bricks"] if b["id"] == task["brick"])
    page.locator(f"#program button[data-brick='{brick['id']}']").first.click()
    assert page.locator("#elev-wall").input_value() == brick["wall"]
    assert page.locator("#elev-seq").input_value() == str(brick["seq"] + 1)
    assert page.locator(f"svg [data-brick='{brick['id']}']").get_attribute("class") == "hl"
    placed = int(page.eval_on_selector("#replay-label", "e => e.dataset.placed"))
    assert placed == 1 + sum(1 for b in result["plan"]["bricks"] if b["seq"] < brick["seq"])
    # plots: captions in words, a click opens the picture full size
    page.locator("#plots figure").first.scroll_into_view_if_needed()  # plots load when scrolled to
    page.locator("#plots img").first.wait_for()
    assert ".png" not in page.locator("#plots figcaption").first.inner_text()
    assert page.locator("#plots figure a").first.get_attribute("target") == "_blank"
    # the plan job's replay: the robot at each brick's station, the arm's tool point at the
    # brick's place pose when it is placed (inverse kinematics in the browser, motion.arm's model)
    viewer = "document.querySelector('#replay-canvas').viewer"
    assert page.evaluate(f"{viewer}.hasRobot")
    bricks = sorted(result["plan"]["bricks"], key=lambda b: b["seq"])
    for k in (0, len(bricks) // 2):
        p = page.evaluate(f"k => {{ {viewer}.setTime(k + 0.5); return {viewer}.linkPoints().P; }}", k)
        b = bricks[k]
        assert abs(p[0] - b["x"]) < 1e-3 and abs(p[1] - b["y"]) < 1e-3 and abs(p[2] - b["z"]) < 1e-3, (k, p, b)
        assert page.evaluate(f"{viewer}.hand") == k  # the brick is in the gripper
    # the 3D view from the keyboard: focus it, 3 = arm close-up, 0 = reset
    page.locator("#replay-canvas").focus()
    page.keyboard.press("3")
    assert page.locator("[data-view=arm]").get_attribute("aria-pressed") == "true"
    page.keyboard.press("0")
    assert page.locator("[data-view=site]").get_attribute("aria-pressed") == "true"
    violations = _axe(page)
    assert violations == [], violations
    assert not page.errors, page.errors
    page.close()


def test_job_form_hides_simulation_fields_for_a_plan_job(browser, live) -> None:
    page = _page(browser)
    _sign_in(page, live.base, live.key)
    page.wait_for_selector("text=Upload a plan")
    page.get_by_label("Kind").select_option("plan")
    assert not page.locator("#job-drive").is_visible() and not page.locator("#job-max-bricks").is_visible()
    page.get_by_label("Kind").select_option("simulate")
    assert page.locator("#job-drive").is_visible() and page.locator("#job-max-bricks").is_visible()
    page.close()
