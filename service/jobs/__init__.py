"""Job machinery: one job function (:func:`run_job`), two engines that decide where it runs.

- ``local`` (:class:`service.jobs.local.LocalEngine`): a process pool inside the service.
- ``celery`` (:class:`service.jobs.celery_engine.CeleryEngine`): Celery workers over RabbitMQ.

The API writes (and commits) the job row, then calls ``engine.submit(job_id)``. On start-up
and every few seconds :class:`Supervisor` looks for jobs nobody runs (left ``running`` by a
dead worker, or ``queued`` but lost with a dead local pool) and re-queues them up to
``job_max_attempts`` or fails them with the reason.
"""
from __future__ import annotations

import logging
import threading
from typing import Protocol

from service.db import session_scope
from service.jobs import store
from service.jobs.runner import run_job
from service.settings import Settings

log = logging.getLogger(__name__)

__all__ = ["Engine", "Supervisor", "make_engine", "run_job"]


class Engine(Protocol):
    name: str

    def start(self) -> None: ...

    def submit(self, job_id: str) -> None: ...

    def ping(self) -> bool: ...

    def shutdown(self, timeout: float = 5.0) -> None: ...


def make_engine(settings: Settings) -> Engine:
    if settings.engine == "local":
        from service.jobs.local import LocalEngine, WorkerLimits

        return LocalEngine(settings.database_url, settings.workers, max_attempts=settings.job_max_attempts,
                           limits=WorkerLimits(settings.job_memory_bytes, settings.worker_max_jobs,
                                               settings.worker_max_rss_bytes))
    if settings.engine == "celery":
        from service.jobs.celery_engine import CeleryEngine

        return CeleryEngine(settings.broker_url, settings.celery_queue, settings.database_url)
    raise ValueError(f"unknown job engine {settings.engine!r} (local | celery)")


class Supervisor:
    """Start-up recovery and a periodic sweep for orphaned jobs of this service's engine."""

    def __init__(self, engine: Engine, settings: Settings) -> None:
        self.engine = engine
        self.settings = settings
        self._stop = threading.Event()
        self._thread: threading.Thread | None = None

    def recover(self, *, startup: bool) -> dict[str, int]:
        """Re-queue or fail orphaned jobs; returns counts by outcome."""
        s_ = self.settings
        # The local pool died with the previous service process: at start-up every running
        # local job is an orphan. Celery workers may still be alive: trust heartbeats.
        stale = None if (startup and self.engine.name == "local") else s_.stale_after_s
        counts = {"requeued": 0, "failed": 0, "resubmitted": 0}
        requeued: list[str] = []
        with session_scope(s_.database_url) as s:
            queued, running = store.orphans(s, engine=self.engine.name, stale_after_s=stale)
            if self.engine.name == "local":
                running = [j for j in running if j not in self.engine.running_jobs()]
            for job_id in running:
                if store.requeue(s, job_id, max_attempts=s_.job_max_attempts, reason="the job's runner stopped"):
                    requeued.append(job_id)
                else:
                    counts["failed"] += 1
            for job_id in store.overdue(s, engine=self.engine.name, timeout_s=s_.job_timeout_s):
                if store.fail_active(s, job_id, {"code": "job_timeout", "path": None,
                                                 "message": f"the job ran longer than {s_.job_timeout_s:g} s"}):
                    counts["timed_out"] = counts.get("timed_out", 0) + 1
                    kill = getattr(self.engine, "kill_job", None)
                    if kill is not None:
                        kill(job_id)
        counts["requeued"] = len(requeued)
        # At start-up every queued job is submitted again: the local engine's in-memory queue died
        # with the old process, and a celery job may have been committed but never sent (a crash
        # between the two). A duplicate message is harmless: only one runner can claim a job.
        todo = (queued + requeued) if startup else requeued
        for job_id in todo:
            self.engine.submit(job_id)
        counts["resubmitted"] = len(todo)
        if any(counts.values()):
            log.warning("job recovery (%s): %s", "start-up" if startup else "sweep", counts)
        return counts

    def start(self) -> None:
        self.recover(startup=True)
        self._thread = threading.Thread(target=self._loop, name="wallbuilder-supervisor", daemon=True)
        self._thread.start()

    def _loop(self) -> None:
        period = max(1.0, self.settings.stale_after_s / 3)
        while not self._stop.wait(period):
            try:
                self.recover(startup=False)
            except Exception:
                log.exception("job recovery sweep failed")

    def stop(self) -> None:
        self._stop.set()
        if self._thread is not None:
            self._thread.join(5)
