"""``GET /metrics`` scrape time under the service benchmark's load (issue 20 §5).

A local-engine service on 127.0.0.1 with a few hundred jobs in its database (plan jobs
running in the pool while we measure); a separate process drives ``GET /v1/jobs/{id}`` over
8 keep-alive connections (bench_service.py's load generator) while this process scrapes
``/metrics`` every 0.25 s. Printed: scrape latency p50/p99/max beside a plain ``GET
/v1/jobs/{id}`` sent the same way from the same client (the anchor), as a ratio, and the
load's requests/s (bench_service.py's target 1,500 req/s).

Run: ``.venv/bin/python benchmarks/bench_metrics.py`` (about 20 s).
"""
from __future__ import annotations

import os
import statistics
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "benchmarks"))

from bench_service import ROOM, Service, bench_database, load_result, start_load, wait_all  # noqa: E402

JOBS = 200  # jobs in the database (queued, running, finished) when the scrapes run
LOAD_S = 8.0  # [s]
LOAD_CONNECTIONS = 8
SCRAPE_EVERY_S = 0.25


def q(xs, p):
    xs = sorted(xs)
    return xs[min(len(xs) - 1, int(p * len(xs)))]


def main() -> int:
    import httpx

    tmp, url, key = bench_database("wb-bench-metrics-")
    env = {**os.environ, "DATABASE_URL": url, "WALLBUILDER_VAR_DIR": str(tmp), "WALLBUILDER_RATE_LIMIT": "0",
           "WALLBUILDER_ENGINE": "local", "PYTHONUNBUFFERED": "1"}
    print(f"/metrics benchmark on {os.cpu_count()} cores (load average {os.getloadavg()[0]:.1f} at start)")
    svc = Service(env, tmp, "metrics")
    try:
        with httpx.Client(base_url=svc.base, headers={"Authorization": f"Bearer {key}"}, timeout=30) as c:
            plan_id = c.post("/v1/plans", files={"file": ("room.json", ROOM.read_bytes(), "application/json")}).json()["id"]
            first = c.post("/v1/jobs", json={"plan_id": plan_id, "options": {"plots": False, "site": False}}).json()
            wait_all(c, [first["id"]], 60)
            for _ in range(JOBS):
                c.post("/v1/jobs", json={"plan_id": plan_id, "options": {"plots": False, "site": False}})
            load = start_load(svc.port, f"/v1/jobs/{first['id']}", key, LOAD_S, LOAD_CONNECTIONS)
            time.sleep(0.5)
            scrape, anchor, size = [], [], 0
            stop = time.perf_counter() + LOAD_S - 1.0
            while time.perf_counter() < stop:
                t0 = time.perf_counter()
                r = c.get("/metrics")
                scrape.append(time.perf_counter() - t0)
                size = len(r.content)
                assert r.status_code == 200, r.text
                t0 = time.perf_counter()
                c.get(f"/v1/jobs/{first['id']}")
                anchor.append(time.perf_counter() - t0)
                time.sleep(SCRAPE_EVERY_S)
            lr = load_result(load, LOAD_S + 60)
            jobs = sum(float(line.rsplit(" ", 1)[1]) for line in r.text.splitlines()
                       if line.startswith("wallbuilder_jobs{"))
        p50, a50 = statistics.median(scrape) * 1e3, statistics.median(anchor) * 1e3
        print(f"GET /metrics under load: p50 {p50:.1f} ms, p99 {q(scrape, 0.99) * 1e3:.1f} ms, max "
              f"{max(scrape) * 1e3:.1f} ms over {len(scrape)} scrapes ({size / 1024:.1f} KiB, {jobs:.0f} jobs in the "
              f"database); anchor GET /v1/jobs/{{id}} p50 {a50:.1f} ms: ratio {p50 / a50:.1f}")
        print(f"load meanwhile: GET /v1/jobs/{{id}} {lr['rps']:.0f} req/s (bench_service target 1500, ratio "
              f"{lr['rps'] / 1500:.2f}), p99 {lr['p99_ms']:.1f} ms, non-200 {lr['non200']}")
    finally:
        svc.stop()
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
