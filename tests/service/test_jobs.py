"""The job function and the machinery around it, in-process: claims and fencing, planning once,
cancellation, recovery of orphaned jobs, a crashed pool process."""
from __future__ import annotations

import json
import os
import signal
import sys
import threading
import time

import pytest

from tests.plans import short_wall
from tests.service.conftest import SMALL_PLAN, auth

# the simulate jobs' plan: one short wall (a stop, 6 bricks), planned in a fraction of SMALL_PLAN's
# time; the job's machinery (planning once, the simulator's files) is under test, not the planner
SHORT_WALL = json.dumps(short_wall("short wall", 665)).encode()


def _plan_and_job(api, kind="plan", key=None):
    key = key or api.key_a
    r = api.post("/v1/plans", content=SMALL_PLAN.read_bytes(), headers={**auth(key), "Content-Type": "application/json"})
    plan = r.json()
    job = api.post("/v1/jobs", json={"plan_id": plan["id"], "kind": kind}, headers=auth(key)).json()
    return plan, job


def _row(url, job_id):
    from service.db import session_scope
    from service.models import Job

    with session_scope(url) as s:
        job = s.get(Job, job_id)
        s.expunge(job)
        return job


def test_a_simulate_job_plans_the_site_once_and_simulates_that_program(api, monkeypatch):
    """The job plans the site once (kbts.site.plan_site_work is the site planner) and the
    simulator runs the program that planning wrote: the job's plan document's program."""
    import kbts.site
    import sim.execute
    from service.jobs import run_job

    calls, programs = [], []
    plan_site_work, run_simulation = kbts.site.plan_site_work, sim.execute.run_simulation

    def counting(*a, **kw):
        calls.append(1)
        return plan_site_work(*a, **kw)

    def recording(program, *a, **kw):
        programs.append(program)
        return run_simulation(program, *a, **kw)

    monkeypatch.setattr(kbts.site, "plan_site_work", counting)
    monkeypatch.setattr(sim.execute, "run_simulation", recording)
    h = auth(api.key_a)
    r = api.post("/v1/plans", content=SHORT_WALL, headers={**h, "Content-Type": "application/json"})
    job = api.post("/v1/jobs", json={"plan_id": r.json()["id"], "kind": "simulate",
                                     "options": {"max_bricks": 1, "home": False, "plots": False}}, headers=h).json()
    assert run_job(job["id"], api.url_db) == "succeeded"
    assert len(calls) == 1
    result = api.get(f"/v1/jobs/{job['id']}/result", headers=h).json()
    def steps(tasks):
        return [(t["task"], t["station"], t.get("brick"), t.get("pallet"), t.get("slot")) for t in tasks]

    assert len(programs) == 1 and steps(programs[0].to_json()["program"]) == steps(result["plan"]["program"])
    assert result["simulation"]["bricks_planned"] == 1


def test_claim_is_exclusive_and_fenced(api):
    from service.db import session_scope
    from service.jobs import store

    _, job = _plan_and_job(api)
    with session_scope(api.url_db) as s:
        t1, _ = store.claim(s, job["id"], max_attempts=3, reclaim_after_s=30)
        t2, why = store.claim(s, job["id"], max_attempts=3, reclaim_after_s=30)
        assert t1 and t2 is None and why == "running elsewhere"
        t3, _ = store.claim(s, job["id"], max_attempts=3, reclaim_after_s=0.0)  # presumed dead: taken over
        assert t3 and t3 != t1
        with pytest.raises(store.Fenced):
            store.write(s, job["id"], t1, progress=0.5)
        store.write(s, job["id"], t3, progress=0.5)
    assert _row(api.url_db, job["id"]).attempts == 2


def test_attempts_are_bounded(api):
    from service.db import session_scope
    from service.jobs import store

    _, job = _plan_and_job(api)
    with session_scope(api.url_db) as s:
        for _ in range(2):
            assert store.claim(s, job["id"], max_attempts=2, reclaim_after_s=0.0)[0]
        assert store.claim(s, job["id"], max_attempts=2, reclaim_after_s=0.0)[0] is None
    row = _row(api.url_db, job["id"])
    assert row.state == "failed" and row.error["code"] == "attempts_exhausted"


def test_cancel_a_running_job(api, settings_env):
    from service.jobs import run_job

    # each stage waits 30 s: a run that ends well before that was cut short by the cancel (the
    # margin holds on a loaded machine, with the suite's other worker busy beside this one)
    settings_env(api.url_db, WALLBUILDER_JOB_STAGE_DELAY="30", WALLBUILDER_RATE_LIMIT="0")
    _, job = _plan_and_job(api)
    out = {}
    t = threading.Thread(target=lambda: out.setdefault("state", run_job(job["id"], api.url_db)))
    t0 = time.monotonic()
    t.start()
    while api.get(f"/v1/jobs/{job['id']}", headers=auth(api.key_a)).json()["state"] != "running":
        time.sleep(0.02)
    r = api.post(f"/v1/jobs/{job['id']}/cancel", headers=auth(api.key_a))
    assert r.status_code == 200
    t.join(60)
    assert out.get("state") == "cancelled" and time.monotonic() - t0 < 20.0
    got = api.get(f"/v1/jobs/{job['id']}", headers=auth(api.key_a)).json()
    assert got["state"] == "cancelled" and got["error"]["code"] == "cancelled" and got["finished_at"]


def test_supervisor_requeues_or_fails_orphans(api, settings_env):
    from sqlalchemy import update

    from service.db import session_scope
    from service.jobs import Supervisor, store
    from service.models import Job

    settings = settings_env(api.url_db, WALLBUILDER_JOB_MAX_ATTEMPTS="2", WALLBUILDER_STALE_AFTER="5")
    _, j1 = _plan_and_job(api)
    _, j2 = _plan_and_job(api)
    with session_scope(api.url_db) as s:
        for jid in (j1["id"], j2["id"]):
            store.claim(s, jid, max_attempts=2, reclaim_after_s=30)
        s.execute(update(Job).where(Job.id == j2["id"]).values(attempts=2))
        # j1's heartbeat is old: its runner is gone
        s.execute(update(Job).where(Job.id.in_([j1["id"], j2["id"]])).values(
            heartbeat_at=store.utcnow().replace(year=2000)))

    class Recorder:
        name = "local"
        submitted: list[str] = []

        def submit(self, job_id):
            self.submitted.append(job_id)

        def running_jobs(self):
            return set()

    eng = Recorder()
    counts = Supervisor(eng, settings).recover(startup=False)
    assert counts["requeued"] >= 1 and j1["id"] in eng.submitted
    assert _row(api.url_db, j1["id"]).state == "queued"
    row2 = _row(api.url_db, j2["id"])
    assert row2.state == "failed" and row2.error["code"] == "attempts_exhausted"


def test_local_pool_survives_a_crashed_job_process(sqlite_url, settings_env):
    """SIGKILL the pool process running a job: the job is run again by the replacement process
    (attempt 2); killed again at the last attempt it fails (worker_crashed); the pool goes on.
    (It failed at the first kill before issue 19 item 10: docs/api.md says a job whose worker
    died is re-run.)"""
    from fastapi.testclient import TestClient

    from service.app import create_app
    from service.jobs.local import LocalEngine
    from tests.service.conftest import make_key

    settings = settings_env(sqlite_url, WALLBUILDER_JOB_STAGE_DELAY="3", WALLBUILDER_RATE_LIMIT="0")
    key = make_key(sqlite_url, "crash")
    engine = LocalEngine(sqlite_url, workers=1, max_attempts=2)
    engine.start()
    try:
        with TestClient(create_app(settings, start_engine=False)) as api:
            api.key_a = key
            _, job = _plan_and_job(api)
            engine.submit(job["id"])
            deadline = time.monotonic() + 60
            for attempt in (1, 2):
                while (got := api.get(f"/v1/jobs/{job['id']}", headers=auth(key)).json())["attempts"] != attempt \
                        or got["state"] != "running":
                    assert time.monotonic() < deadline, got
                    time.sleep(0.05)
                os.kill(engine._slots[0].proc.pid, signal.SIGKILL)
            while (got := api.get(f"/v1/jobs/{job['id']}", headers=auth(key)).json())["state"] == "running":
                assert time.monotonic() < deadline
                time.sleep(0.05)
            assert got["state"] == "failed" and got["error"]["code"] == "worker_crashed", got
            assert got["attempts"] == 2
            _, job2 = _plan_and_job(api)  # the replacement process takes the next job
            engine.submit(job2["id"])
            while api.get(f"/v1/jobs/{job2['id']}", headers=auth(key)).json()["state"] != "running":
                assert time.monotonic() < deadline
                time.sleep(0.05)
            api.post(f"/v1/jobs/{job2['id']}/cancel", headers=auth(key))
            while api.get(f"/v1/jobs/{job2['id']}", headers=auth(key)).json()["state"] == "running":
                assert time.monotonic() < deadline
                time.sleep(0.05)
            assert api.get(f"/v1/jobs/{job2['id']}", headers=auth(key)).json()["state"] == "cancelled"
    finally:
        engine.shutdown()


_PIPELINE: list[tuple[object, dict]] = []  # (catalogue, SMALL_PLAN's kbts.pipeline document) already run


def _pipeline_document(catalog) -> dict:
    """kbts.pipeline's document of SMALL_PLAN with ``catalog`` and the default robot, run once
    per equal catalogue (both backends' databases are seeded alike: their catalogues are equal)."""
    import json as _json

    from kbts.pipeline import run_plan
    from kbts.spec import check_plan, parse_plan
    from motion.robot import load_robot

    for cat, doc in _PIPELINE:
        if cat == catalog:
            return doc
    plan = parse_plan(_json.loads(SMALL_PLAN.read_bytes()))
    check_plan(plan, catalog)
    _PIPELINE.append((catalog, run_plan(plan, catalog, robot=load_robot()).document))
    return _PIPELINE[-1][1]


def test_plan_job_in_process_equals_the_pipeline(api):
    """run_job's result is kbts.pipeline's document for the stored plan, with its artifacts."""
    import json as _json

    from kbts.catalog import load_catalog
    from service.jobs import run_job

    _, job = _plan_and_job(api)
    assert run_job(job["id"], api.url_db) == "succeeded"
    expected = _pipeline_document(load_catalog(api.url_db))
    assert "program" in expected  # the whole pipeline: layout, site and program
    h = auth(api.key_a)
    got = api.get(f"/v1/jobs/{job['id']}", headers=h).json()
    assert got["state"] == "succeeded" and got["progress"] == 1.0 and got["attempts"] == 1
    from tests.service.test_live import comparable

    assert comparable(api.get(f"/v1/jobs/{job['id']}/result", headers=h).json()["plan"]) == comparable(expected)
    report = api.get(f"/v1/jobs/{job['id']}/artifacts/report.json", headers=h)
    assert report.headers["content-type"].startswith("application/json")
    rep = _json.loads(report.content)
    assert rep["bricks"] == len(expected["bricks"]) and rep["quantities"] == expected["quantities"]
    assert run_job(job["id"], api.url_db) == "succeeded"  # a duplicate delivery does not rerun it
    assert api.get(f"/v1/jobs/{job['id']}", headers=h).json()["attempts"] == 1


def test_simulate_job_runs_sim_and_stores_its_files(api):
    """A simulate job (one brick of a short wall, no homing) through run_job: the plan and
    simulation documents, per-brick errors, the control series as CSV and plots."""
    from service.jobs import run_job

    r = api.post("/v1/plans", content=SHORT_WALL, headers={**auth(api.key_a), "Content-Type": "application/json"})
    h = auth(api.key_a)
    bad = api.post("/v1/jobs", json={"plan_id": r.json()["id"], "kind": "simulate", "options": {"warp": 9}}, headers=h)
    assert bad.status_code == 422 and bad.json()["error"]["path"] == "options.warp"
    job = api.post("/v1/jobs", json={"plan_id": r.json()["id"], "kind": "simulate",
                                     "options": {"max_bricks": 1, "home": False, "seed": 3}}, headers=h).json()
    assert run_job(job["id"], api.url_db) == "succeeded"
    result = api.get(f"/v1/jobs/{job['id']}/result", headers=h).json()
    assert result["kind"] == "simulate" and result["plan"]["schema"] == "wallbuilder/layout@1"
    sim = result["simulation"]
    assert sim["schema"] == "wallbuilder/simulation@1" and sim["bricks_planned"] == 1 and sim["seed"] == 3
    names = {a["name"] for a in api.get(f"/v1/jobs/{job['id']}/artifacts", headers=h).json()}
    assert {"placement_errors.csv", "trajectories.csv", "following_error.png"} <= names
    csv_head = api.get(f"/v1/jobs/{job['id']}/artifacts/trajectories.csv", headers=h).text.splitlines()[0]
    assert csv_head.startswith("t,q_")


def test_overdue_running_job_fails_with_timeout(api, settings_env):
    from sqlalchemy import update

    from service.db import session_scope
    from service.jobs import Supervisor, store
    from service.models import Job

    settings = settings_env(api.url_db, WALLBUILDER_JOB_TIMEOUT="60")
    _, job = _plan_and_job(api)
    with session_scope(api.url_db) as s:
        store.claim(s, job["id"], max_attempts=3, reclaim_after_s=30)
        s.execute(update(Job).where(Job.id == job["id"]).values(started_at=store.utcnow().replace(year=2000),
                                                                 heartbeat_at=store.utcnow()))

    class Eng:
        name = "local"
        killed: list[str] = []

        def submit(self, job_id):
            pass

        def running_jobs(self):
            return {job["id"]}

        def kill_job(self, job_id):
            self.killed.append(job_id)

    eng = Eng()
    assert Supervisor(eng, settings).recover(startup=False)["timed_out"] == 1
    row = _row(api.url_db, job["id"])
    assert row.state == "failed" and row.error["code"] == "job_timeout" and eng.killed == [job["id"]]
