"""``GET /metrics``: the service's figures in the Prometheus text format (prometheus-client).

What it exposes (all aggregated over tenants: no tenant, key, plan or job id appears in any
label, so one tenant learns nothing about another's work from it beyond service-wide totals):

- ``wallbuilder_http_requests_total{method, route, status}`` and
  ``wallbuilder_http_request_duration_seconds{method, route}`` (histogram): every request, by
  route *template* (``/v1/jobs/{job_id}``; ``unmatched`` for paths no route matches, so label
  values stay bounded), counted by a pure ASGI middleware (about 5 us a request here);
- ``wallbuilder_jobs{kind, state}``: jobs in the database by kind and state (a gauge, read at
  scrape time with one GROUP BY);
- ``wallbuilder_job_queue_depth{engine}``: queued jobs per engine;
- ``wallbuilder_job_duration_seconds{kind, state}`` (histogram): started -> finished of the
  jobs that ended since this process started (read incrementally from the database at each
  scrape: the workers are other processes);
- ``wallbuilder_workers{engine, state}``: worker processes, ``busy`` and ``idle`` (the local
  pool's slots; for Celery the workers answering a broadcast ping, cached
  :data:`CELERY_PING_TTL`, reported as ``up``).

Access: ``/metrics`` is outside ``/v1`` and takes no API key. When ``WALLBUILDER_METRICS_TOKEN``
is set, a scrape must send ``Authorization: Bearer <token>`` (Prometheus' ``authorization``
scrape option); otherwise keep the port off the public network.
"""
from __future__ import annotations

import hmac
import logging
import os
import threading
import time
from bisect import bisect_left
from datetime import datetime

from fastapi import FastAPI, Request, Response
from prometheus_client import CollectorRegistry, Counter, Histogram, generate_latest
from prometheus_client.core import GaugeMetricFamily, HistogramMetricFamily
from prometheus_client.exposition import CONTENT_TYPE_LATEST
from sqlalchemy import and_, func, or_, select

from service.db import session_scope
from service.errors import Unauthorized
from service.models import Job, utcnow

log = logging.getLogger(__name__)

TOKEN_ENV = "WALLBUILDER_METRICS_TOKEN"
CELERY_PING_TTL = 15.0  # [s] a broadcast ping waits for replies; not on every scrape
CELERY_PING_TIMEOUT = 0.5  # [s]
REQUEST_BUCKETS = (0.001, 0.0025, 0.005, 0.01, 0.025, 0.05, 0.1, 0.25, 0.5, 1.0, 2.5, 5.0, 10.0)  # [s]
JOB_BUCKETS = (0.5, 1.0, 2.5, 5.0, 10.0, 30.0, 60.0, 120.0, 300.0, 600.0, 1800.0, 3600.0)  # [s]
FINISHED_STATES = ("succeeded", "failed", "cancelled")
METHODS = frozenset(("GET", "HEAD", "POST", "PUT", "PATCH", "DELETE", "OPTIONS"))  # anything else: "other"
DURATION_BATCH = 5000  # rows read per scrape at most (the rest on the next scrape)


class _RequestMetrics:
    """Pure ASGI middleware counting requests by method, route template and status."""

    def __init__(self, app, count: Counter, duration: Histogram) -> None:
        self.app = app
        self.count = count
        self.duration = duration
        self.children: dict[tuple, tuple] = {}  # (method, route, status) -> (counter, histogram) children

    async def __call__(self, scope, receive, send):
        if scope["type"] != "http":
            return await self.app(scope, receive, send)
        t0 = time.perf_counter()
        status = [500]

        async def send_wrapper(message):
            if message["type"] == "http.response.start":
                status[0] = message["status"]
            await send(message)

        try:
            await self.app(scope, receive, send_wrapper)
        finally:
            route = scope.get("route")
            method = scope.get("method", "")
            key = (method if method in METHODS else "other", getattr(route, "path", None) or "unmatched", status[0])
            child = self.children.get(key)
            if child is None:  # labels() takes a lock and builds the key: once per series
                child = self.children[key] = (self.count.labels(key[0], key[1], str(key[2])),
                                              self.duration.labels(key[0], key[1]))
            child[0].inc()
            child[1].observe(time.perf_counter() - t0)


class _JobCollector:
    """Job figures from the database and the engine, computed at scrape time."""

    def __init__(self, app: FastAPI) -> None:
        self.app = app
        self.lock = threading.Lock()
        self.since = utcnow()  # jobs finished from here on feed the duration histogram
        self.cursor: tuple[datetime, str] | None = None
        self.durations: dict[tuple[str, str], list] = {}  # (kind, state) -> [bucket counts..., sum]
        self.celery_seen: tuple[float, int] | None = None

    def _observe_finished(self, s) -> None:
        q = select(Job.id, Job.kind, Job.state, Job.started_at, Job.finished_at).where(
            Job.state.in_(FINISHED_STATES), Job.finished_at.is_not(None), Job.started_at.is_not(None))
        if self.cursor is None:
            q = q.where(Job.finished_at >= self.since)
        else:
            ts, jid = self.cursor
            q = q.where(or_(Job.finished_at > ts, and_(Job.finished_at == ts, Job.id > jid)))
        rows = s.execute(q.order_by(Job.finished_at, Job.id).limit(DURATION_BATCH)).all()
        for jid, kind, state, started, finished in rows:
            d = max(0.0, (finished - started).total_seconds())
            acc = self.durations.setdefault((kind, state), [0] * (len(JOB_BUCKETS) + 1) + [0.0])
            acc[bisect_left(JOB_BUCKETS, d)] += 1  # bucket i: d <= JOB_BUCKETS[i]; last: +Inf
            acc[-1] += d
            self.cursor = (finished, jid)

    def _workers(self) -> list[tuple[str, str, int]]:
        engine = getattr(self.app.state, "engine", None)
        if engine is None:
            return []
        name = getattr(engine, "name", "unknown")
        if hasattr(engine, "running_jobs") and hasattr(engine, "workers"):
            busy = len(engine.running_jobs())
            return [(name, "busy", busy), (name, "idle", max(0, int(engine.workers) - busy))]
        celery = getattr(engine, "app", None)
        if celery is not None and hasattr(celery, "control"):
            now = time.monotonic()
            if self.celery_seen is None or now - self.celery_seen[0] > CELERY_PING_TTL:
                try:
                    n = len(celery.control.ping(timeout=CELERY_PING_TIMEOUT) or [])
                except Exception:  # noqa: BLE001 - a broker that does not answer: no workers seen
                    n = 0
                self.celery_seen = (now, n)
            return [(name, "up", self.celery_seen[1])]
        return []

    def collect(self):
        settings = self.app.state.settings
        jobs = GaugeMetricFamily("wallbuilder_jobs", "Jobs in the database by kind and state", labels=("kind", "state"))
        queue = GaugeMetricFamily("wallbuilder_job_queue_depth", "Queued jobs per engine", labels=("engine",))
        hist = HistogramMetricFamily("wallbuilder_job_duration_seconds",
                                     "Job run time, started to finished, of jobs ended since the service started [s]",
                                     labels=("kind", "state"))
        workers = GaugeMetricFamily("wallbuilder_workers", "Worker processes per engine", labels=("engine", "state"))
        with self.lock:
            try:
                with session_scope(settings.database_url) as s:
                    for kind, state, n in s.execute(select(Job.kind, Job.state, func.count()).group_by(Job.kind, Job.state)):
                        jobs.add_metric([kind, state], n)
                    depth = dict(s.execute(select(Job.engine, func.count()).where(Job.state == "queued")
                                           .group_by(Job.engine)).all())
                    self._observe_finished(s)
            except Exception:  # noqa: BLE001 - a scrape must answer; the database's health is /v1/health's
                log.warning("metrics: the job figures could not be read", exc_info=True)
                depth = {}
            engine_name = getattr(getattr(self.app.state, "engine", None), "name", None)
            if engine_name and engine_name not in depth:
                depth[engine_name] = 0
            for eng, n in sorted(depth.items()):
                queue.add_metric([eng], n)
            for (kind, state), acc in sorted(self.durations.items()):
                cum, buckets = 0, []
                for le, c in zip([*map(str, JOB_BUCKETS), "+Inf"], acc[:-1]):
                    cum += c
                    buckets.append((le, cum))
                hist.add_metric([kind, state], buckets, acc[-1])
            for eng, state, n in self._workers():
                workers.add_metric([eng, state], n)
        yield from (jobs, queue, hist, workers)


def _check_token(request: Request) -> None:
    token = os.environ.get(TOKEN_ENV)
    if not token:
        return
    auth = request.headers.get("authorization", "")
    scheme, _, given = auth.partition(" ")
    if scheme.lower() != "bearer" or not hmac.compare_digest(given.strip().encode(), token.encode()):
        raise Unauthorized("a scrape of /metrics needs Authorization: Bearer <WALLBUILDER_METRICS_TOKEN>",
                           code="metrics_token_required")


def install(app: FastAPI) -> None:
    """Add ``GET /metrics`` and the request-counting middleware to ``app`` (its own registry)."""
    registry = CollectorRegistry(auto_describe=False)
    registry.register(_JobCollector(app))
    count = Counter("wallbuilder_http_requests", "HTTP requests by method, route template and status",
                    ("method", "route", "status"), registry=registry)
    duration = Histogram("wallbuilder_http_request_duration_seconds",
                         "HTTP request duration (until the response is complete) [s]",
                         ("method", "route"), buckets=REQUEST_BUCKETS, registry=registry)
    app.add_middleware(_RequestMetrics, count=count, duration=duration)

    @app.get("/metrics", include_in_schema=False)
    def metrics(request: Request) -> Response:
        _check_token(request)
        return Response(generate_latest(registry), media_type=CONTENT_TYPE_LATEST)
