"""Service benchmark (issue 6 §6): a separate load process against one uvicorn worker on 127.0.0.1.

1. ``GET /v1/jobs/{id}``: requests/s and p50/p99 latency over keep-alive connections
   (target >= 1,500 req/s, p99 < 20 ms). The load generator is a separate process speaking
   raw HTTP/1.1 on asyncio (a Python HTTP client library would be the bottleneck on 2 cores).
2. ``POST /v1/jobs`` -> ``running``: for the local engine and the celery engine (a real worker
   over RabbitMQ), from the server's timestamps (created_at -> started_at) and as the client
   sees it (POST sent -> first GET that shows running or later). Target < 100 ms local.
3. 100 concurrent ``room.json`` plan jobs: all must end ``succeeded``, none lost.

4. Upload validation time against the number of openings of one wall (issue 19 item 1),
   in-process: ``parse_json_body`` + ``ingest_document`` (parse, SI, checks, catalogue), beside
   the anchor ``json.loads`` of the same body; up to a body near the 20 MB upload limit
   (target < 2 s). ``--validation`` runs this part alone.
5. API memory while serving the largest stored result (issue 19 item 3): a synthetic plan-job
   result of ``WALLBUILDER_BENCH_RESULT_MB`` (default 150) MB of brick rows and an artifact half
   that size, stored as the job runner stores them, are downloaded by 1 and 4 clients at once
   (whole, ``?part=plan``, the artifact) from a live service while another client pings
   ``/v1/health`` every 0.2 s; printed: the service's peak RSS in each phase and the health
   latency p50/max. ``WALLBUILDER_BENCH_DB=postgresql`` runs it on PostgreSQL
   (``WALLBUILDER_TEST_PG``, a private schema). Target: under 500 MB. ``--result-memory``.

Run: ``.venv/bin/python benchmarks/bench_service.py`` (about a minute). Uses a private SQLite
database under a temp dir and a private Celery queue.
"""
from __future__ import annotations

import asyncio
import json
import os
import shutil
import signal
import socket
import statistics
import subprocess
import sys
import tempfile
import time
import uuid
from datetime import datetime
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
ROOM = ROOT / "data" / "walls" / "room.json"
AMQP = os.environ.get("WALLBUILDER_BROKER_URL", "amqp://guest:guest@127.0.0.1:5672//")

GET_DURATION_S = 6.0  # [s] of measured load
GET_CONNECTIONS = 8
LATENCY_JOBS = 20  # POST -> running samples per engine
CONCURRENT_JOBS = 100
# Jobs in the burst and the latency runs lay the plan out without site planning and plots
# (room.json's site plan + program takes ~3-5 s and 8.5 MB of output; plots ~1 s): they measure
# the machinery. One full job (site + plots) is timed on its own.
FAST_OPTIONS = {"plots": False, "site": False}
BURST_OPTIONS = {} if os.environ.get("WALLBUILDER_BENCH_FULL") == "1" else FAST_OPTIONS  # =1: full jobs in the burst
JOBS_TIMEOUT_S = 150.0 if os.environ.get("WALLBUILDER_BENCH_FULL") != "1" else 900.0


# --- the load process ----------------------------------------------------------------------

async def _load(host: str, port: int, path: str, key: str, duration: float, conns: int) -> dict:
    req = (f"GET {path} HTTP/1.1\r\nHost: {host}:{port}\r\nAuthorization: Bearer {key}\r\n"
           f"Accept: application/json\r\n\r\n").encode()
    lat: list[float] = []
    errors = {"non200": 0, "io": 0}
    stop_at = time.perf_counter() + duration

    async def one() -> None:
        reader, writer = await asyncio.open_connection(host, port)
        try:
            while time.perf_counter() < stop_at:
                t0 = time.perf_counter()
                writer.write(req)
                head = await reader.readuntil(b"\r\n\r\n")
                status = int(head[9:12])
                n = 0
                for line in head.split(b"\r\n"):
                    if line[:15].lower() == b"content-length:":
                        n = int(line[15:])
                await reader.readexactly(n)
                lat.append(time.perf_counter() - t0)
                if status != 200:
                    errors["non200"] += 1
        except (OSError, asyncio.IncompleteReadError):
            errors["io"] += 1
        finally:
            writer.close()

    t0 = time.perf_counter()
    await asyncio.gather(*[one() for _ in range(conns)])
    wall = time.perf_counter() - t0
    lat.sort()
    q = lambda p: lat[min(len(lat) - 1, int(p * len(lat)))] if lat else float("nan")  # noqa: E731
    return {"requests": len(lat), "seconds": wall, "rps": len(lat) / wall, "p50_ms": q(0.50) * 1e3,
            "p99_ms": q(0.99) * 1e3, "max_ms": lat[-1] * 1e3 if lat else float("nan"), **errors}


def load_main(argv: list[str]) -> None:
    host, port, path, key, duration, conns = argv[0], int(argv[1]), argv[2], argv[3], float(argv[4]), int(argv[5])
    try:
        import uvloop

        uvloop.install()
    except ImportError:
        pass
    print(json.dumps(asyncio.run(_load(host, port, path, key, duration, conns))))


def start_load(port: int, path: str, key: str, duration: float, conns: int) -> subprocess.Popen:
    """The load process (:func:`load_main`) against ``GET path`` on 127.0.0.1:``port``, started;
    its figures come from :func:`load_result`. Shared by bench_metrics.py."""
    return subprocess.Popen([sys.executable, str(Path(__file__).resolve()), "--load", "127.0.0.1", str(port), path,
                             key, str(duration), str(conns)], stdout=subprocess.PIPE, cwd=ROOT)


def load_result(proc: subprocess.Popen, timeout: float) -> dict:
    """The load process's figures: requests, rps, p50_ms, p99_ms, max_ms, non200, io."""
    out, _ = proc.communicate(timeout=timeout)
    return json.loads(out.decode().strip().splitlines()[-1])


def bench_database(prefix: str) -> tuple[Path, str, str]:
    """A private temp dir, a migrated and seeded SQLite database in it, and an API key:
    ``(tmp, url, key)``. Shared by bench_metrics.py."""
    from kbts.catalog.db import seed_database
    from service import crud
    from service.db import session_scope
    from service.migrate import upgrade

    tmp = Path(tempfile.mkdtemp(prefix=prefix))
    url = f"sqlite:///{tmp / 'bench.db'}"
    upgrade(url)
    seed_database(url)
    with session_scope(url) as s:
        key = crud.create_api_key(s, "bench")[1]
    return tmp, url, key


# --- orchestration -------------------------------------------------------------------------

def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def wb(*args: str) -> list[str]:
    return [sys.executable, "-c", "from service.cli import main; main()", *args]


class Service:
    def __init__(self, env: dict, tmp: Path, name: str) -> None:
        self.port = free_port()
        self.base = f"http://127.0.0.1:{self.port}"
        self.log = open(tmp / f"{name}.log", "wb")
        self.p = subprocess.Popen(wb("serve", "--host", "127.0.0.1", "--port", str(self.port), "--log-level", "warning"),
                                  env=env, stdout=self.log, stderr=subprocess.STDOUT, start_new_session=True, cwd=ROOT)
        import httpx

        deadline = time.monotonic() + 60
        while time.monotonic() < deadline:
            try:
                if httpx.get(self.base + "/v1/health", timeout=1).status_code == 200:
                    return
            except httpx.HTTPError:
                time.sleep(0.1)
        raise RuntimeError("service did not start")

    def stop(self) -> None:
        for sig in (signal.SIGTERM, signal.SIGKILL):
            try:
                os.killpg(self.p.pid, sig)
                self.p.wait(10)
            except (ProcessLookupError, subprocess.TimeoutExpired):
                pass
        self.log.close()


def parse_t(s: str) -> datetime:
    return datetime.fromisoformat(s)


def wait_all(c, ids: list[str], timeout: float) -> dict[str, dict]:
    """Poll until every job in ``ids`` is finished (or ``timeout``); returns the finished ones."""
    done: dict[str, dict] = {}
    wanted = set(ids)
    deadline = time.monotonic() + timeout
    while len(done) < len(ids) and time.monotonic() < deadline:
        if len(wanted - set(done)) <= 2:  # a few: ask for them directly
            for jid in wanted - set(done):
                j = c.get(f"/v1/jobs/{jid}").json()
                if j["state"] in ("succeeded", "failed", "cancelled"):
                    done[jid] = j
        else:  # many: page through the finished ones (a few requests, not one per job)
            for state in ("succeeded", "failed", "cancelled"):
                offset = 0
                while True:
                    page = c.get("/v1/jobs", params={"state": state, "limit": 200, "offset": offset}).json()
                    done.update({j["id"]: j for j in page["items"] if j["id"] in wanted})
                    if page["next"] is None:
                        break
                    offset += 200
        if len(done) < len(ids):
            time.sleep(0.01 if len(ids) <= 2 else 0.5)
    return done


def post_to_running(c, plan_id: str, n: int) -> dict:
    server, client = [], []
    for _ in range(n):
        t0 = time.perf_counter()
        job = c.post("/v1/jobs", json={"plan_id": plan_id, "kind": "plan", "options": FAST_OPTIONS}).json()
        while True:
            j = c.get(f"/v1/jobs/{job['id']}").json()
            if j["state"] != "queued":
                client.append(time.perf_counter() - t0)
                break
            if time.perf_counter() - t0 > 30:
                raise RuntimeError(f"job {job['id']} stayed queued")
            time.sleep(0.002)
        j = wait_all(c, [job["id"]], 60)[job["id"]]
        if j.get("started_at"):
            server.append((parse_t(j["started_at"]) - parse_t(j["created_at"])).total_seconds())
    return {"server_p50_ms": statistics.median(server) * 1e3, "server_max_ms": max(server) * 1e3,
            "client_p50_ms": statistics.median(client) * 1e3, "client_max_ms": max(client) * 1e3, "n": n}


def main() -> int:
    import httpx

    tmp, url, key = bench_database("wb-bench-")
    queue = f"wbbench-{uuid.uuid4().hex[:6]}"
    env = {**os.environ, "DATABASE_URL": url, "WALLBUILDER_VAR_DIR": str(tmp), "WALLBUILDER_RATE_LIMIT": "0",
           "WALLBUILDER_TENANT_MAX_JOBS": "0",
           "WALLBUILDER_QUEUE": queue, "WALLBUILDER_BROKER_URL": AMQP, "PYTHONUNBUFFERED": "1"}
    room = ROOM.read_bytes()
    print(f"service benchmark on {os.cpu_count()} cores (load average {os.getloadavg()[0]:.1f} at start: other "
          f"processes share them); SQLite (WAL) at {tmp}")
    svc = Service({**env, "WALLBUILDER_ENGINE": "local"}, tmp, "local")
    ok = True
    try:
        with httpx.Client(base_url=svc.base, headers={"Authorization": f"Bearer {key}"}, timeout=30) as c:
            plan_id = c.post("/v1/plans", files={"file": ("room.json", room, "application/json")}).json()["id"]
            first = c.post("/v1/jobs", json={"plan_id": plan_id}).json()
            first_done = wait_all(c, [first["id"]], 60)[first["id"]]
            print(f"room.json full plan job (layout, site, program, plots): {first_done['state']} in "
                  f"{(parse_t(first_done['finished_at']) - parse_t(first_done['started_at'])).total_seconds():.2f} s"
                  + (f" ({first_done['error']['code']}: {first_done['error']['message']})" if first_done["error"] else ""))

            # 1. GET /v1/jobs/{id} throughput from a separate load process
            r = load_result(start_load(svc.port, f"/v1/jobs/{first['id']}", key, GET_DURATION_S, GET_CONNECTIONS),
                            GET_DURATION_S + 60)
            print(f"GET /v1/jobs/{{id}}: {r['rps']:.0f} req/s (target >= 1500, ratio {r['rps'] / 1500:.2f}), "
                  f"p50 {r['p50_ms']:.2f} ms, p99 {r['p99_ms']:.2f} ms (target < 20, ratio {r['p99_ms'] / 20:.2f}), "
                  f"max {r['max_ms']:.1f} ms; {r['requests']} requests over {GET_CONNECTIONS} connections, "
                  f"non-200 {r['non200']}, io errors {r['io']}")
            ok &= r["non200"] == 0

            # 2a. POST -> running, local engine
            lr = post_to_running(c, plan_id, LATENCY_JOBS)
            print(f"POST /v1/jobs -> running (local): server p50 {lr['server_p50_ms']:.1f} ms, max "
                  f"{lr['server_max_ms']:.1f} ms (target < 100, ratio {lr['server_p50_ms'] / 100:.2f}); "
                  f"client-seen p50 {lr['client_p50_ms']:.1f} ms, max {lr['client_max_ms']:.1f} ms; n={lr['n']}")

            # 3. 100 concurrent room.json plan jobs
            t0 = time.perf_counter()

            async def burst() -> list[str]:
                async with httpx.AsyncClient(base_url=svc.base, headers={"Authorization": f"Bearer {key}"},
                                             timeout=60) as ac:
                    rs = await asyncio.gather(*[ac.post("/v1/jobs", json={"plan_id": plan_id,
                                                                          "options": BURST_OPTIONS})
                                                for _ in range(CONCURRENT_JOBS)])
                return [x.json()["id"] for x in rs if x.status_code == 202]

            ids = asyncio.run(burst())
            accepted = time.perf_counter() - t0
            done = wait_all(c, ids, JOBS_TIMEOUT_S)
            wall = time.perf_counter() - t0
            states: dict[str, int] = {}
            for j in done.values():
                states[j["state"]] = states.get(j["state"], 0) + 1
            pending = [c.get(f"/v1/jobs/{j}") for j in ids if j not in done]
            lost = sum(1 for r in pending if r.status_code == 404) + (CONCURRENT_JOBS - len(ids))
            unfinished = len(pending) - sum(1 for r in pending if r.status_code == 404)
            print(f"{CONCURRENT_JOBS} concurrent room.json plan jobs (options {BURST_OPTIONS}): accepted {len(ids)} in {accepted:.2f} s, "
                  f"finished {len(done)} in {wall:.1f} s ({len(done) / wall:.1f} jobs/s), states {states}, "
                  f"unfinished at the {JOBS_TIMEOUT_S:.0f} s bound {unfinished}, lost {lost}")
            ok &= lost == 0 and unfinished == 0 and states.get("succeeded", 0) == CONCURRENT_JOBS
    finally:
        svc.stop()

    # 2b. POST -> running, celery engine with one real worker
    try:
        socket.create_connection(("127.0.0.1", 5672), timeout=1).close()
    except OSError:
        print("celery engine: RabbitMQ is not answering on 127.0.0.1:5672; not measured")
        return 0 if ok else 1
    wlog = open(tmp / "worker.log", "wb")
    worker = subprocess.Popen(wb("worker", "--concurrency", "1", "--queue", queue, "--loglevel", "WARNING"),
                              env=env, stdout=wlog, stderr=subprocess.STDOUT, start_new_session=True, cwd=ROOT)
    svc = Service({**env, "WALLBUILDER_ENGINE": "celery"}, tmp, "celery")
    try:
        with httpx.Client(base_url=svc.base, headers={"Authorization": f"Bearer {key}"}, timeout=30) as c:
            time.sleep(3)  # let the worker connect
            warm = c.post("/v1/jobs", json={"plan_id": plan_id, "options": FAST_OPTIONS}).json()
            wait_all(c, [warm["id"]], 60)
            cr = post_to_running(c, plan_id, LATENCY_JOBS)
            print(f"POST /v1/jobs -> running (celery, 1 worker): server p50 {cr['server_p50_ms']:.1f} ms, max "
                  f"{cr['server_max_ms']:.1f} ms; client-seen p50 {cr['client_p50_ms']:.1f} ms, "
                  f"max {cr['client_max_ms']:.1f} ms; n={cr['n']}")
    finally:
        svc.stop()
        for sig in (signal.SIGTERM, signal.SIGKILL):
            try:
                os.killpg(worker.pid, sig)
                worker.wait(10)
            except (ProcessLookupError, subprocess.TimeoutExpired):
                pass
        wlog.close()
        try:
            from service.jobs.celery_engine import make_celery

            with make_celery(AMQP, queue).connection_for_write() as conn:
                conn.default_channel.queue_delete(queue)
        except Exception:
            pass
    shutil.rmtree(tmp, ignore_errors=True)
    return 0 if ok else 1


# --- upload validation against openings (issue 19 item 1) -----------------------------------------

VALIDATION_OPENINGS = (1_000, 4_000, 16_000, 64_000)


def openings_plan(n: int) -> bytes:
    """One wall of ``n`` windows (0.6 m pitch) in mm, as a client would upload it."""
    ops = [{"id": f"win-{i:06d}", "kind": "window", "offset": 500 + 600 * i, "width": 400, "sill": 900,
            "head": 2000} for i in range(n)]
    return json.dumps({"schema": "wallbuilder/plan@1", "name": f"{n} windows", "units": "mm",
                       "defaults": {"brick": "uk-215x102.5x65", "mortar": "m4", "bond": "stretcher",
                                    "thickness": 102.5},
                       "walls": [{"id": "W", "start": [0, 0], "end": [600 * n + 1000, 0], "height": 2500,
                                  "openings": ops}]}).encode()


def validation_main() -> int:
    from service.api.uploads import parse_json_body
    from service.ingest import bulk_allocation, ingest_document
    from service.settings import Settings

    from kbts.catalog.db import seed_database
    from service.migrate import upgrade

    tmp = Path(tempfile.mkdtemp(prefix="wb-bench-val-"))
    url = f"sqlite:///{tmp / 'v.db'}"
    upgrade(url)
    seed_database(url)
    settings = Settings(database_url=url)
    limit = settings.upload_limit_bytes
    per_opening = len(openings_plan(1000)) / 1000
    sizes = list(VALIDATION_OPENINGS) + [int(limit * 0.97 / per_opening)]
    print(f"upload validation vs openings (one wall; anchor json.loads of the same body; limit {limit / 1e6:.0f} MB):")
    rows = []
    for n in sizes:
        body = openings_plan(n)
        t0 = time.perf_counter()
        json.loads(body)
        t_anchor = time.perf_counter() - t0
        t0, c0 = time.perf_counter(), time.process_time()
        with bulk_allocation():  # as the route does
            ingest_document(parse_json_body(body), settings)
        t, cpu = time.perf_counter() - t0, time.process_time() - c0
        rows.append((n, t))
        print(f"  {n:>7} openings  {len(body) / 1e6:6.2f} MB  validate {t:6.3f} s (cpu {cpu:6.3f} s)  "
              f"json.loads {t_anchor:6.3f} s  ratio {t / t_anchor:5.1f}  {t / n * 1e6:5.2f} us/opening")
    (n0, t0_), (n1, t1) = rows[0], rows[-1]
    print(f"  growth: x{n1 / n0:.0f} openings -> x{t1 / t0_:.0f} time (linear would be x{n1 / n0:.0f}); "
          f"largest body {t1:.2f} s (target < 2 s)")
    shutil.rmtree(tmp, ignore_errors=True)
    return 0


# --- API memory while serving a big result (issue 19 item 3) --------------------------------------

def _vm(pid: int, field: str) -> int:
    """``VmHWM`` / ``VmRSS`` of a process [B]."""
    for line in Path(f"/proc/{pid}/status").read_text().splitlines():
        if line.startswith(field + ":"):
            return int(line.split()[1]) * 1024
    return 0


def big_result_text(mb: float) -> str:
    """A plan-job result of about ``mb`` MB: a layout with brick rows like the real ones."""
    row = ('{"id":"W-%07d","wall":"W","course":%d,"x":%.4f,"y":0.0,"z":%.4f,"yaw":0.0,"length":0.215,'
           '"kind":"full","support":["W-0000001","W-0000002"]}')
    one = len(row % (1, 1, 1.0, 1.0))
    n = int(mb * 1e6 / (one + 1))
    bricks = ",".join(row % (i, i // 1000, (i % 1000) * 0.225, (i // 1000) * 0.075) for i in range(n))
    return ('{"kind":"plan","plan":{"schema":"wallbuilder/layout@1","bricks":[' + bricks +
            ']},"worker":{"pid":1}}')


def _pg_schema_url(base: str) -> tuple[str, callable]:
    """A fresh schema on the PostgreSQL at ``base`` and a function that drops it."""
    import psycopg

    raw = base.replace("postgresql+psycopg://", "postgresql://")
    schema = f"wbbench_{uuid.uuid4().hex[:8]}"
    with psycopg.connect(raw, autocommit=True) as conn:
        conn.execute(f'CREATE SCHEMA "{schema}"')

    def drop() -> None:
        from service.db import dispose_all

        dispose_all()
        with psycopg.connect(raw, autocommit=True) as conn:
            conn.execute(f'DROP SCHEMA "{schema}" CASCADE')

    return f"{base}?options=-csearch_path%3D{schema}", drop


def _store_big(url: str, job_id: str, tenant: str, body: str, csv_bytes: bytes) -> None:
    """Make the job succeeded with ``body`` as its result and ``csv_bytes`` as ``bricks.csv``,
    the way the job runner stores them."""
    from service.db import session_scope
    from service.jobs import store

    with session_scope(url) as s:
        token, why = store.claim(s, job_id, max_attempts=3, reclaim_after_s=None)
        assert token, why
    with session_scope(url) as s:
        store.finish(s, job_id, token, state="succeeded", result_json=body.encode(),
                     artifacts=[("bricks.csv", "text/csv", csv_bytes)])


def _fetch_all(base: str, key: str, paths: list[str]) -> float:
    """Download every path at once (one client each, streamed); the wall time [s]."""
    import threading

    import httpx

    got: list[int] = []

    def one(path: str) -> None:
        n = 0
        with httpx.Client(base_url=base, headers={"Authorization": f"Bearer {key}"}, timeout=900) as c:
            with c.stream("GET", path) as r:
                r.raise_for_status()
                for chunk in r.iter_bytes():
                    n += len(chunk)
        got.append(n)

    t0 = time.perf_counter()
    threads = [threading.Thread(target=one, args=(p,)) for p in paths]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    return time.perf_counter() - t0, got


def result_memory_main() -> int:
    """API peak RSS and ``/v1/health`` latency while 1 and 4 clients download a big result,
    one part of it and a big artifact, on SQLite or PostgreSQL (``WALLBUILDER_BENCH_DB``)."""
    import threading

    import httpx

    from kbts.catalog.db import seed_database
    from service import crud
    from service.db import dispose_all, session_scope
    from service.migrate import upgrade

    mb = float(os.environ.get("WALLBUILDER_BENCH_RESULT_MB", "150"))
    backend = os.environ.get("WALLBUILDER_BENCH_DB", "sqlite")
    tmp = Path(tempfile.mkdtemp(prefix="wb-bench-res-"))
    drop = None
    if backend.startswith("postgres"):
        url, drop = _pg_schema_url(os.environ.get("WALLBUILDER_TEST_PG",
                                                  "postgresql+psycopg://postgres@127.0.0.1:5432/test"))
    else:
        url = f"sqlite:///{tmp / 'r.db'}"
    try:
        upgrade(url)
        seed_database(url)
        with session_scope(url) as s:
            key = crud.create_api_key(s, "bench")[1]
            tenant = crud.principal_for_key(s, key).tenant_id
            plan = crud.create_plan(s, tenant, document=json.loads(ROOM.read_bytes()), name="room", summary={},
                                    source_format="json", filename=None, warnings=[])
            job, _ = crud.create_job(s, tenant, plan_id=plan.id, kind="plan", options={}, engine="local")
            job_id = job.id
        body = big_result_text(mb)
        size = len(body)
        csv_bytes = body[: size // 2].encode()  # an artifact half the result's size
        t0 = time.perf_counter()
        _store_big(url, job_id, tenant, body, csv_bytes)
        t_store = time.perf_counter() - t0
        del body
        dispose_all()
        env = {**os.environ, "DATABASE_URL": url, "WALLBUILDER_VAR_DIR": str(tmp), "WALLBUILDER_RATE_LIMIT": "0",
               "WALLBUILDER_WORKERS": "1", "PYTHONUNBUFFERED": "1", "WALLBUILDER_TENANT_MAX_BYTES": str(10**12)}
        svc = Service(env, tmp, "result")
        try:
            pid = svc.p.pid
            idle = _vm(pid, "VmRSS")
            print(f"API memory serving a {size / 1e6:.0f} MB result and a {len(csv_bytes) / 1e6:.0f} MB artifact "
                  f"({backend}; stored in {t_store:.1f} s): idle RSS {idle / 2**20:.0f} MiB")
            lat: list[float] = []
            stop = threading.Event()

            def ping() -> None:
                with httpx.Client(base_url=svc.base, timeout=120) as hc:
                    while not stop.is_set():
                        t = time.perf_counter()
                        hc.get("/v1/health")
                        lat.append(time.perf_counter() - t)
                        stop.wait(0.2)

            res = f"/v1/jobs/{job_id}/result"
            art = f"/v1/jobs/{job_id}/artifacts/bricks.csv"
            for label, paths in (("result, 1 client", [res]), ("result, 4 clients", [res] * 4),
                                 ("result?part=plan, 1 client", [res + "?part=plan"]),
                                 ("bricks.csv, 1 client", [art]), ("bricks.csv, 4 clients", [art] * 4)):
                lat.clear()
                stop.clear()
                try:  # reset the peak (VmHWM) so each row shows its own
                    Path(f"/proc/{pid}/clear_refs").write_text("5")
                except OSError:
                    pass
                pinger = threading.Thread(target=ping)
                pinger.start()
                dt, got = _fetch_all(svc.base, key, paths)
                stop.set()
                pinger.join()
                hwm = _vm(pid, "VmHWM")
                lat_ms = sorted(x * 1e3 for x in lat) or [float("nan")]
                print(f"  {label:<28} {sum(got) / 1e6:6.0f} MB in {dt:6.2f} s  API peak RSS "
                      f"{hwm / 2**20:5.0f} MiB (target < 500)  /v1/health p50 {lat_ms[len(lat_ms) // 2]:5.0f} ms "
                      f"max {lat_ms[-1]:5.0f} ms ({len(lat)} pings)")
        finally:
            svc.stop()
    finally:
        if drop is not None:
            drop()
        shutil.rmtree(tmp, ignore_errors=True)
    return 0


if __name__ == "__main__":
    if len(sys.argv) > 1 and sys.argv[1] == "--load":
        load_main(sys.argv[2:])
    elif len(sys.argv) > 1 and sys.argv[1] == "--validation":
        sys.exit(validation_main())
    elif len(sys.argv) > 1 and sys.argv[1] == "--result-memory":
        sys.exit(result_memory_main())
    else:
        sys.exit(main())
