"""``wallbuilder batch --engine celery``: the batch's jobs run on a real Celery worker over the
machine's RabbitMQ, sharing a PostgreSQL database with it, and the results are the same as
the local engine's."""
from __future__ import annotations

import json
import os
import subprocess
import sys
import uuid
from pathlib import Path

from tests.service.conftest import ROOT, prepare_database, start_worker

from tests.service.test_batch_cli import _plan, _site


def _batch(env: dict, *args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-c", "from service.cli import main; main()", "batch", *args],
                          cwd=ROOT, env={**os.environ, "COLUMNS": "160", **env}, capture_output=True, text=True,
                          timeout=300)


def test_batch_on_celery_workers_matches_local(tmp_path: Path, pg_schema_url, rabbitmq) -> None:
    queue = f"wbbatch-{uuid.uuid4().hex[:8]}"
    url = prepare_database(pg_schema_url)
    env = {"DATABASE_URL": url, "WALLBUILDER_QUEUE": queue, "WALLBUILDER_BROKER_URL": rabbitmq}
    site = _site(tmp_path, "celery-wall", _plan(tmp_path / "w.json", "celery wall", 890), simulate=False)
    worker = start_worker(url, tmp_path, queue, concurrency=1)
    try:
        res = _batch(env, str(site), "--engine", "celery", "--out", str(tmp_path / "celery"))
        assert res.returncode == 0, res.stdout + res.stderr + worker.tail()
    finally:
        worker.stop()
        from service.jobs.celery_engine import make_celery

        with make_celery(rabbitmq, queue).connection_for_write() as conn:
            conn.default_channel.queue_delete(queue)
    local = _batch({}, str(site), "--engine", "local", "--out", str(tmp_path / "local"))
    assert local.returncode == 0, local.stdout + local.stderr
    on_celery = json.loads((tmp_path / "celery" / "celery-wall" / "result.json").read_text())
    on_local = json.loads((tmp_path / "local" / "celery-wall" / "result.json").read_text())
    from tests.service.test_live import comparable  # without the wall-clock fields

    assert comparable(on_celery["plans"][0]["plan_output"]) == comparable(on_local["plans"][0]["plan_output"])
    assert on_celery["kpis"]["bricks_planned"] == on_local["kpis"]["bricks_planned"] > 0


def test_celery_engine_without_a_broker_is_a_clear_error(tmp_path: Path) -> None:
    site = _site(tmp_path, "nobroker", _plan(tmp_path / "n.json", "no broker", 665), simulate=False)
    env = {"DATABASE_URL": f"sqlite:///{tmp_path / 'db.sqlite'}",
           "WALLBUILDER_BROKER_URL": "amqp://guest:guest@127.0.0.1:1//"}
    res = _batch(env, str(site), "--engine", "celery", "--out", str(tmp_path / "o"))
    assert res.returncode == 2, res.stdout + res.stderr
    assert "does not answer" in res.stdout and "Traceback" not in res.stdout + res.stderr
