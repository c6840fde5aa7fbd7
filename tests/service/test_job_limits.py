"""Job processes under limits (issue 19 items 2 and 10): an address-space limit turns a job that
needs too much memory into a failed job (memory_limit) of its own; workers are recycled."""
from __future__ import annotations

import multiprocessing as mp
import time

from tests.service.conftest import auth
from tests.service.test_api import upload

LIMIT_BYTES = 1024**3  # [B] address space of the probe process
ALLOC_BYTES = 2 * 1024**3  # [B] what it then asks for


def _probe(q) -> None:
    import numpy as np

    from service.jobs.local import set_memory_limit

    set_memory_limit(LIMIT_BYTES)
    try:
        np.ones(ALLOC_BYTES // 8)
        q.put("allocated")
    except MemoryError:
        q.put("MemoryError")


def test_memory_limit_makes_a_big_allocation_a_memory_error():
    ctx = mp.get_context("spawn")
    q = ctx.Queue()
    p = ctx.Process(target=_probe, args=(q,))
    p.start()
    try:
        assert q.get(timeout=60) == "MemoryError"
    finally:
        p.join(10)


def test_a_job_out_of_memory_fails_alone_with_memory_limit(api, monkeypatch):
    from service.jobs import runner

    def hungry(*a, **kw):
        raise MemoryError("Unable to allocate 1.86 TiB for an array")

    monkeypatch.setattr(runner, "plan_output", hungry)
    plan = upload(api, api.key_a)
    job = api.post("/v1/jobs", json={"plan_id": plan["id"], "options": {"plots": False}}, headers=auth(api.key_a)).json()
    assert runner.run_job(job["id"], api.url_db) == "failed"
    err = api.get(f"/v1/jobs/{job['id']}", headers=auth(api.key_a)).json()["error"]
    assert err["code"] == "memory_limit" and "1.86 TiB" in err["message"]


def test_workers_are_recycled_after_max_jobs(sqlite_url, settings_env):
    from fastapi.testclient import TestClient

    from service.app import create_app
    from service.jobs.local import LocalEngine, WorkerLimits
    from tests.service.conftest import make_key

    settings = settings_env(sqlite_url, WALLBUILDER_RATE_LIMIT="0")
    key = make_key(sqlite_url, "recycle")
    engine = LocalEngine(sqlite_url, workers=1, limits=WorkerLimits(memory_bytes=6 * 1024**3, max_jobs=1))
    engine.start()
    try:
        with TestClient(create_app(settings, start_engine=False)) as c:
            plan = upload(c, key)
            pids = []
            for _ in range(2):
                pids.append(engine._slots[0].proc.pid)
                job = c.post("/v1/jobs", json={"plan_id": plan["id"], "options": {"plots": False, "site": False}},
                             headers=auth(key)).json()
                engine.submit(job["id"])
                deadline = time.monotonic() + 60
                while c.get(f"/v1/jobs/{job['id']}", headers=auth(key)).json()["state"] != "succeeded":
                    assert time.monotonic() < deadline
                    time.sleep(0.05)
                while engine._slots[0].proc.pid == pids[-1]:  # the used process goes, a new one comes
                    assert time.monotonic() < deadline
                    time.sleep(0.05)
            assert len(set(pids)) == 2
    finally:
        engine.shutdown()
