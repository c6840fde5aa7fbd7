"""End to end against live processes on 127.0.0.1: uvicorn (``wallbuilder serve``) with the
local engine, and with the celery engine plus real worker processes over RabbitMQ; a service
restarted mid-job and a worker killed with SIGKILL mid-job both end with the job recovered.

The engines' results are compared with the CLI's on the small angled plan (two walls, a door, a
window, site planned: the same path as the room's 1920 bricks at a third of the CPU); the
restart and SIGKILL tests run the room's layout alone (``site`` off)."""
from __future__ import annotations

import json
import signal
import subprocess
import time
import uuid

import httpx
import pytest

from tests.service.conftest import (
    ROOM,
    ROOT,
    SMALL_PLAN,
    LiveService,
    make_key,
    prepare_database,
    start_worker,
    wait_job,
    wallbuilder_cmd,
)


@pytest.fixture(scope="module")
def room_bytes() -> bytes:
    assert ROOM.exists(), f"{ROOM} is missing (the layout issue ships it)"
    return ROOM.read_bytes()


@pytest.fixture(scope="module")
def small_bytes() -> bytes:
    return SMALL_PLAN.read_bytes()


@pytest.fixture(scope="module")
def cli_small_output(tmp_path_factory) -> dict:
    """What ``wallbuilder plan data/cad/angled.json --site -o out.json`` writes (the CLI's own run)."""
    tmp = tmp_path_factory.mktemp("cli")
    url = prepare_database(f"sqlite:///{tmp / 'cli.db'}")
    out = tmp / "angled-plan.json"
    proc = subprocess.run(wallbuilder_cmd("plan", str(SMALL_PLAN), "--site", "-q", "-o", str(out)), cwd=ROOT, capture_output=True,
                          env={**__import__("os").environ, "DATABASE_URL": url, "WALLBUILDER_VAR_DIR": str(tmp)},
                          timeout=120)
    assert proc.returncode == 0, proc.stdout.decode() + proc.stderr.decode()
    return json.loads(out.read_text())


MEASURED_KEYS = {"planning_time_s", "phase_time_s", "phase_cpu_s"}  # wall-clock and CPU measurements inside the plan output (routes, station search)


def comparable(doc):
    """The document without the keys that measure time (they differ between any two runs)."""
    if isinstance(doc, dict):
        return {k: comparable(v) for k, v in doc.items() if k not in MEASURED_KEYS}
    if isinstance(doc, list):
        return [comparable(v) for v in doc]
    return doc


def _upload(c: httpx.Client, plan_bytes: bytes, name: str = "room.json") -> str:
    r = c.post("/v1/plans", files={"file": (name, plan_bytes, "application/json")})
    assert r.status_code == 201, r.text
    return r.json()["id"]


def _start_job(c: httpx.Client, plan_id: str, **kw) -> dict:
    r = c.post("/v1/jobs", json={"plan_id": plan_id, "kind": "plan", **kw})
    assert r.status_code == 202, r.text
    assert r.headers["location"] == f"/v1/jobs/{r.json()['id']}"
    return r.json()


def test_local_engine_plan_matches_cli(tmp_path, small_bytes, cli_small_output):
    url = prepare_database(f"sqlite:///{tmp_path / 'live.db'}")
    key = make_key(url, "live-local")
    svc = LiveService(url, tmp_path).start()
    try:
        with svc.client(key) as c:
            plan_id = _upload(c, small_bytes, "angled.json")
            job = _start_job(c, plan_id)
            # follow the job over server-sent events until it ends
            progress, states = [], []
            with c.stream("GET", f"/v1/jobs/{job['id']}/events", timeout=60) as events:
                assert events.headers["content-type"].startswith("text/event-stream")
                event = None
                for line in events.iter_lines():
                    if line.startswith("event:"):
                        event = line.split(":", 1)[1].strip()
                    elif line.startswith("data:") and event == "job":
                        snap = json.loads(line[5:])
                        progress.append(snap["progress"])
                        states.append(snap["state"])
                    elif line.startswith("data:") and event == "end":
                        break
            assert states[-1] == "succeeded", (states, svc.proc.tail())
            assert progress == sorted(progress) and progress[-1] == 1.0
            got = wait_job(c, job["id"])
            assert got["state"] == "succeeded" and got["error"] is None
            assert got["started_at"] >= got["created_at"] and got["finished_at"] >= got["started_at"]
            result = c.get(f"/v1/jobs/{job['id']}/result").json()
            assert result["kind"] == "plan"
            assert comparable(result["plan"]) == comparable(cli_small_output)
            arts = {a["name"]: a for a in c.get(f"/v1/jobs/{job['id']}/artifacts").json()}
            assert {"report.json", "bricks.csv", "layout.png", "elevation.png", "site.png"} <= set(arts)
            png = c.get(arts["layout.png"]["links"]["self"])
            assert png.headers["content-type"] == "image/png" and png.content[:8] == b"\x89PNG\r\n\x1a\n"
            csv_lines = c.get(f"/v1/jobs/{job['id']}/artifacts/bricks.csv").text.strip().splitlines()
            assert len(csv_lines) - 1 == len(cli_small_output["bricks"])
            assert c.get(f"/v1/jobs/{job['id']}/artifacts/nope.png").status_code == 404
    finally:
        svc.kill()  # its own sqlite database: no graceful stop needed (~5 s)


def test_service_restart_mid_job_recovers(tmp_path, room_bytes):
    url = prepare_database(f"sqlite:///{tmp_path / 'restart.db'}")
    key = make_key(url, "live-restart")
    svc = LiveService(url, tmp_path, WALLBUILDER_JOB_STAGE_DELAY="1.0").start()
    try:
        with svc.client(key) as c:
            plan_id = _upload(c, room_bytes)
            job = _start_job(c, plan_id, options={"site": False, "plots": False})  # the machinery, quickly
            wait_job(c, job["id"], states=("running",), timeout=20)
        svc.kill()  # SIGKILL the service and its pool: the job is left 'running'
        svc.start()
        with svc.client(key) as c:
            got = wait_job(c, job["id"], timeout=60)
            assert got["state"] == "succeeded", (got, svc.proc.tail())
            assert got["attempts"] == 2
            assert c.get(f"/v1/jobs/{job['id']}/result").status_code == 200
    finally:
        svc.kill()


@pytest.fixture
def celery_setup(tmp_path, pg_schema_url, rabbitmq):
    """PostgreSQL + a per-test queue + a live service on the celery engine."""
    queue = f"wbtest-{uuid.uuid4().hex[:8]}"
    url = prepare_database(pg_schema_url)
    env = {"WALLBUILDER_QUEUE": queue, "WALLBUILDER_BROKER_URL": rabbitmq, "WALLBUILDER_HEARTBEAT": "0.5",
           "WALLBUILDER_STALE_AFTER": "3"}
    svc = LiveService(url, tmp_path, engine="celery", **env).start()
    workers = []

    def worker(**extra):
        w = start_worker(url, tmp_path, queue, concurrency=1, **{**env, **extra})
        workers.append(w)
        return w

    try:
        yield svc, worker, url
    finally:
        for w in workers:
            w.stop()
        svc.stop()
        from service.jobs.celery_engine import make_celery

        with make_celery(rabbitmq, queue).connection_for_write() as conn:
            conn.default_channel.queue_delete(queue)


def test_celery_engine_plan_matches_cli(celery_setup, small_bytes, cli_small_output):
    svc, worker, url = celery_setup
    worker()
    key = make_key(url, f"celery-{uuid.uuid4().hex[:6]}")
    with svc.client(key) as c:
        assert c.get("/v1/health").json()["engine"] == {"ok": True, "detail": "celery"}
        plan_id = _upload(c, small_bytes, "angled.json")
        job = _start_job(c, plan_id)
        got = wait_job(c, job["id"], timeout=90)
        assert got["state"] == "succeeded", (got, svc.proc.tail())
        assert got["engine"] == "celery"
        assert comparable(c.get(f"/v1/jobs/{job['id']}/result").json()["plan"]) == comparable(cli_small_output)


def test_celery_worker_sigkill_mid_job_is_recovered(celery_setup, room_bytes):
    svc, worker, url = celery_setup
    w1 = worker(WALLBUILDER_JOB_STAGE_DELAY="2")
    key = make_key(url, f"celery-kill-{uuid.uuid4().hex[:6]}")
    with svc.client(key) as c:
        plan_id = _upload(c, room_bytes)
        job = _start_job(c, plan_id, options={"site": False, "plots": False})
        wait_job(c, job["id"], states=("running",), timeout=60)
        time.sleep(0.3)
        w1.signal(signal.SIGKILL)  # the whole worker (main process and its pool child)
        w1.p.wait(5)
        assert c.get(f"/v1/jobs/{job['id']}").json()["state"] == "running"
        worker()  # a new worker machine comes up
        got = wait_job(c, job["id"], timeout=90)
        assert got["state"] == "succeeded", (got, svc.proc.tail())
        assert got["attempts"] == 2
