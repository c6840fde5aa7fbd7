"""Fixtures for the service tests: databases (SQLite and PostgreSQL), keys, clients, live servers.

PostgreSQL and RabbitMQ tests need those services on 127.0.0.1. With
``WALLBUILDER_REQUIRE_SERVICES=1`` (set by ``.ci/run``) a missing service fails the test with a
message; otherwise the test is skipped with the reason. Each run uses its own PostgreSQL schema
and its own Celery queue, so concurrent runs do not collide.
"""
from __future__ import annotations

import contextlib
import os
import signal
import socket
import subprocess
import sys
import time
import uuid
from pathlib import Path

import httpx
import pytest

ROOT = Path(__file__).resolve().parents[2]
DATA = ROOT / "data"
PG_BASE = os.environ.get("WALLBUILDER_TEST_PG", "postgresql+psycopg://postgres@127.0.0.1:5432/test")
AMQP_URL = os.environ.get("WALLBUILDER_TEST_AMQP", "amqp://guest:guest@127.0.0.1:5672//")
ROOM = DATA / "walls" / "room.json"
SMALL_PLAN = DATA / "cad" / "angled.json"
RUN_ID = uuid.uuid4().hex[:10]


def need_service(name: str, ok: bool, detail: str) -> None:
    """Fail (CI) or skip (a laptop) when a machine service does not answer."""
    if ok:
        return
    msg = f"{name} is not available: {detail}"
    if os.environ.get("WALLBUILDER_REQUIRE_SERVICES") == "1":
        pytest.fail(msg + " (WALLBUILDER_REQUIRE_SERVICES=1: .ci/run should have started it)", pytrace=False)
    pytest.skip(msg)


def port_open(host: str, port: int, timeout: float = 1.0) -> bool:
    try:
        with socket.create_connection((host, port), timeout=timeout):
            return True
    except OSError:
        return False


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


# --- databases ------------------------------------------------------------------------------

@contextlib.contextmanager
def pg_schema(schema: str):
    """A database URL on a new PostgreSQL schema ``schema``, dropped (with the process's
    engines) afterwards; skips, or fails under WALLBUILDER_REQUIRE_SERVICES, without PostgreSQL."""
    import psycopg

    raw = PG_BASE.replace("postgresql+psycopg://", "postgresql://")
    try:
        conn = psycopg.connect(raw, connect_timeout=3, autocommit=True)
    except Exception as exc:  # noqa: BLE001
        need_service("PostgreSQL", False, f"{PG_BASE}: {exc}")
    conn.execute(f'CREATE SCHEMA "{schema}"')
    try:
        yield f"{PG_BASE}?options=-csearch_path%3D{schema}"
    finally:
        from service.db import dispose_all

        dispose_all()
        conn.execute(f'DROP SCHEMA "{schema}" CASCADE')
        conn.close()


@pytest.fixture(scope="session")
def pg_schema_url():
    """A fresh PostgreSQL schema for this test run (dropped at the end)."""
    with pg_schema(f"wbtest_{RUN_ID}") as url:
        yield url


def insert_job_rows(conn, *, result: str | None = None, artifact: bytes | None = None) -> None:
    """Raw rows for migration tests (tables as any revision since 0001 has them): tenant 't',
    plan 'p', succeeded plan job 'j' (with ``result``, JSON text, when given) and, when given,
    artifact 'a' named x.bin holding ``artifact``."""
    from sqlalchemy import text

    pg = conn.dialect.name == "postgresql"
    conn.execute(text("INSERT INTO tenants (id, name, created_at) VALUES ('t', 't', '2026-01-01')"))
    conn.execute(text("INSERT INTO plans (id, tenant_id, name, source_format, document, summary, warnings, "
                      "created_at) VALUES ('p', 't', 'p', 'json', '{}', '{}', '[]', '2026-01-01')"))
    cols, vals = ("", "") if result is None else (", result", ", CAST(:r AS JSON)" if pg else ", :r")
    conn.execute(text("INSERT INTO jobs (id, tenant_id, plan_id, kind, options, engine, state, progress, "
                      f"attempts, cancel_requested, created_at{cols}) VALUES ('j', 't', 'p', 'plan', '{{}}', "
                      f"'local', 'succeeded', 1.0, 1, false, '2026-01-01'{vals})"), {"r": result})
    if artifact is not None:
        conn.execute(text("INSERT INTO artifacts (id, tenant_id, job_id, name, media_type, size, content, "
                          "created_at) VALUES ('a', 't', 'j', 'x.bin', 'application/octet-stream', :n, :c, "
                          "'2026-01-01')"), {"n": len(artifact), "c": artifact})


def prepare_database(url: str) -> str:
    from kbts.catalog.db import seed_database
    from service.migrate import upgrade

    upgrade(url)
    seed_database(url)
    return url


_prepared: dict[str, str] = {}


@pytest.fixture(params=["sqlite", "postgresql"])
def db_url(request, tmp_path_factory) -> str:
    """Both backends: a migrated, seeded database (one per backend per run)."""
    if request.param not in _prepared:
        if request.param == "sqlite":
            url = f"sqlite:///{tmp_path_factory.mktemp('db') / 'wallbuilder.db'}"
        else:
            url = request.getfixturevalue("pg_schema_url")
        _prepared[request.param] = prepare_database(url)
    return _prepared[request.param]


@pytest.fixture
def sqlite_url(tmp_path) -> str:
    return prepare_database(f"sqlite:///{tmp_path / 'wallbuilder.db'}")


# --- settings, keys, in-process clients -------------------------------------------------------

@pytest.fixture
def settings_env(monkeypatch, tmp_path):
    """Point get_settings() at a database; returns a function(url, **env)."""
    from service.settings import get_settings

    def apply(url: str, **env: str):
        monkeypatch.setenv("DATABASE_URL", url)
        monkeypatch.setenv("WALLBUILDER_VAR_DIR", str(tmp_path / "var"))
        for k, v in env.items():
            monkeypatch.setenv(k, str(v))
        get_settings.cache_clear()
        return get_settings()

    yield apply
    get_settings.cache_clear()


def make_key(url: str, tenant: str, admin: bool = False) -> str:
    from service import crud
    from service.db import session_scope

    with session_scope(url) as s:
        return crud.create_api_key(s, tenant, admin=admin)[1]


def auth(key: str) -> dict[str, str]:
    return {"Authorization": f"Bearer {key}"}


@pytest.fixture
def api(db_url, settings_env):
    """An in-process TestClient on ``db_url`` whose engine queues nothing (tests run jobs with
    ``run_job`` themselves), and two tenants' keys."""
    from fastapi.testclient import TestClient

    from service.app import create_app

    settings = settings_env(db_url, WALLBUILDER_RATE_LIMIT="0")
    app = create_app(settings, start_engine=False)
    with TestClient(app, raise_server_exceptions=False) as client:
        client.url_db = db_url
        tag = uuid.uuid4().hex[:8]
        client.key_a = make_key(db_url, f"alpha-{tag}")
        client.key_b = make_key(db_url, f"beta-{tag}")
        client.admin = make_key(db_url, f"alpha-{tag}", admin=True)
        client.app_ = app
        yield client


# --- live processes ------------------------------------------------------------------------------

class Proc:
    """A child process (uvicorn via ``wallbuilder serve`` or a Celery worker) in its own session."""

    def __init__(self, args: list[str], env: dict[str, str], log: Path) -> None:
        self.args, self.env, self.log = args, env, log
        self.p: subprocess.Popen | None = None

    def start(self) -> "Proc":
        self._fh = open(self.log, "ab")
        self.p = subprocess.Popen(self.args, env=self.env, stdout=self._fh, stderr=subprocess.STDOUT,
                                  start_new_session=True, cwd=ROOT)
        return self

    def signal(self, sig: int) -> None:
        if self.p is not None and self.p.poll() is None:
            os.killpg(self.p.pid, sig)

    def stop(self, timeout: float = 10.0) -> None:
        if self.p is None:
            return
        self.signal(signal.SIGTERM)
        try:
            self.p.wait(timeout)
        except subprocess.TimeoutExpired:
            self.signal(signal.SIGKILL)
            self.p.wait(5)
        try:
            os.killpg(self.p.pid, signal.SIGKILL)  # leftovers of the group (pool processes)
        except ProcessLookupError:
            pass
        self._fh.close()

    def kill(self) -> None:
        """SIGKILL the whole session (the process and what it started, e.g. the service's job
        pool), even where the process itself is gone already."""
        if self.p is None:
            return
        try:
            os.killpg(self.p.pid, signal.SIGKILL)
        except ProcessLookupError:
            pass
        self.p.wait(5)
        self._fh.close()

    def tail(self, n: int = 4000) -> str:
        try:
            return self.log.read_bytes()[-n:].decode("utf-8", "replace")
        except OSError:
            return ""


def wallbuilder_cmd(*args: str) -> list[str]:
    return [sys.executable, "-c", "from service.cli import main; main()", *args]


class LiveService:
    """``wallbuilder serve`` on a random free port of 127.0.0.1, restartable on the same port."""

    def __init__(self, url: str, tmp: Path, engine: str = "local", **env: str) -> None:
        self.port = free_port()
        self.base = f"http://127.0.0.1:{self.port}"
        self.env = {**os.environ, "DATABASE_URL": url, "WALLBUILDER_ENGINE": engine,
                    "WALLBUILDER_VAR_DIR": str(tmp / "var"), "WALLBUILDER_RATE_LIMIT": "0",
                    "WALLBUILDER_WORKERS": "2", "PYTHONUNBUFFERED": "1", **env}
        self.tmp = tmp
        self.proc: Proc | None = None
        self.n = 0

    def start(self, timeout: float = 30.0) -> "LiveService":
        self.n += 1
        self.proc = Proc(wallbuilder_cmd("serve", "--host", "127.0.0.1", "--port", str(self.port),
                                         "--log-level", "warning"),
                         self.env, self.tmp / f"serve-{self.port}-{self.n}.log").start()
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            if self.proc.p.poll() is not None:
                raise RuntimeError(f"service exited: {self.proc.tail()}")
            try:
                if httpx.get(self.base + "/v1/health", timeout=1).status_code == 200:
                    return self
            except httpx.HTTPError:
                pass
            time.sleep(0.1)
        raise RuntimeError(f"service did not come up: {self.proc.tail()}")

    def stop(self) -> None:
        """A graceful stop (SIGTERM: uvicorn's shutdown, the job pool's; ~5 s)."""
        if self.proc is not None:
            self.proc.stop()

    def kill(self) -> None:
        """SIGKILL the service and its job pool at once (a fixture's teardown that checks nothing
        of the shutdown: ~0.1 s instead of a graceful stop's ~5 s)."""
        if self.proc is not None:
            self.proc.kill()

    def client(self, key: str) -> httpx.Client:
        return httpx.Client(base_url=self.base, headers=auth(key), timeout=30)


def start_worker(url: str, tmp: Path, queue: str, concurrency: int = 1, **env: str) -> Proc:
    e = {**os.environ, "DATABASE_URL": url, "WALLBUILDER_QUEUE": queue, "WALLBUILDER_BROKER_URL": AMQP_URL,
         "WALLBUILDER_VAR_DIR": str(tmp / "var"), "PYTHONUNBUFFERED": "1", **env}
    n = len(list(tmp.glob("worker-*.log")))
    return Proc(wallbuilder_cmd("worker", "--concurrency", str(concurrency), "--queue", queue, "--loglevel", "WARNING"),
                e, tmp / f"worker-{n}.log").start()


def wait_job(client: httpx.Client, job_id: str, states=("succeeded", "failed", "cancelled"), timeout: float = 60.0,
             pred=None) -> dict:
    deadline = time.monotonic() + timeout
    job = {}
    while time.monotonic() < deadline:
        job = client.get(f"/v1/jobs/{job_id}").json()
        if job.get("state") in states and (pred is None or pred(job)):
            return job
        time.sleep(0.05)
    raise AssertionError(f"job {job_id} did not reach {states} in {timeout} s: {job}")


@pytest.fixture(scope="session")
def rabbitmq() -> str:
    need_service("RabbitMQ", port_open("127.0.0.1", 5672), f"nothing answers on {AMQP_URL}")
    return AMQP_URL
