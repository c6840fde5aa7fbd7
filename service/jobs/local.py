"""The ``local`` engine: a pool of worker processes inside the service, sized to the cores.

Written on :mod:`multiprocessing` (``spawn``) rather than ``concurrent.futures``: a
``ProcessPoolExecutor`` whose worker dies marks the *whole* pool broken and fails every job in
it, whereas here each worker is watched on its own: if its process dies, a fresh worker takes
its place and only the job it held is affected: run again (``attempts`` + 1) up to
``WALLBUILDER_JOB_MAX_ATTEMPTS``, then failed (``worker_crashed``). Each worker dies with the
service (``PR_SET_PDEATHSIG``), so no job runs on unobserved.

Each worker runs under an address-space limit (``RLIMIT_AS``, ``WALLBUILDER_JOB_MEMORY``), as
the CAD sandbox does: a job that needs more fails alone (``memory_limit``) instead of taking the
machine, and the service, with it. A worker is recycled (exits after its job; a fresh one is
started) after ``WALLBUILDER_WORKER_MAX_JOBS`` jobs or once its peak resident memory passed
``WALLBUILDER_WORKER_MAX_RSS``, so that one big job's peak is not kept for ever. A worker picks a headless GL
backend for renders (``MUJOCO_GL``, :func:`service.jobs.render.prepare_process`) before it
imports the pipeline.
"""
from __future__ import annotations

import collections
import ctypes
import logging
import multiprocessing as mp
import os
import resource
import signal
import threading
from dataclasses import dataclass
from multiprocessing.connection import Connection, wait

from service.db import session_scope

log = logging.getLogger(__name__)

_PR_SET_PDEATHSIG = 1


def _die_with_parent() -> None:
    try:
        ctypes.CDLL("libc.so.6", use_errno=True).prctl(_PR_SET_PDEATHSIG, signal.SIGKILL)
    except OSError:  # not Linux: rely on the pipe's EOF instead
        pass


@dataclass(frozen=True)
class WorkerLimits:
    """Per-process limits of a pool worker. ``memory_bytes``: address space (``RLIMIT_AS``),
    0 for none; ``max_jobs``: jobs before the process is recycled (0: never);
    ``max_rss_bytes``: peak resident memory after which it is recycled (0: never)."""

    memory_bytes: int = 0
    max_jobs: int = 0
    max_rss_bytes: int = 0


def _peak_rss_bytes() -> int:
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024  # Linux: KiB


def set_memory_limit(limit: int) -> None:
    """Limit this process's address space to ``limit`` bytes (RLIMIT_AS; 0: leave it)."""
    if limit > 0:
        soft, hard = resource.getrlimit(resource.RLIMIT_AS)
        if hard != resource.RLIM_INFINITY:
            limit = min(limit, hard)
        resource.setrlimit(resource.RLIMIT_AS, (limit, hard))


def _worker_main(conn: Connection, database_url: str, limits: WorkerLimits = WorkerLimits()) -> None:
    """A pool process: receive job ids, run them, report back; exit on ``None`` or EOF, or
    (recycled) after a job once a limit of ``limits`` is reached."""
    _die_with_parent()
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    set_memory_limit(limits.memory_bytes)
    from service.jobs.render import prepare_process
    from service.jobs.runner import run_job, warm_up

    prepare_process()  # the GL backend for renders, before warm_up imports mujoco
    warm_up()
    done = 0
    while True:
        try:
            job_id = conn.recv()
        except (EOFError, OSError):
            return
        if job_id is None:
            return
        try:
            outcome = run_job(job_id, database_url)
        except Exception as exc:  # run_job catches everything it expects; this is a last resort
            log.exception("job %s: runner error", job_id)
            outcome = f"runner error: {exc!r}"
        done += 1
        recycle = ((limits.max_jobs and done >= limits.max_jobs)
                   or (limits.max_rss_bytes and _peak_rss_bytes() > limits.max_rss_bytes))
        try:
            conn.send(("done", job_id, outcome, bool(recycle)))
        except (BrokenPipeError, OSError):
            return
        if recycle:
            log.info("job process %s recycled after %d job(s), peak RSS %.0f MiB", os.getpid(), done,
                     _peak_rss_bytes() / 2**20)
            return


class _Slot:
    def __init__(self, ctx, database_url: str, limits: WorkerLimits) -> None:
        parent, child = ctx.Pipe()
        self.conn = parent
        self.proc = ctx.Process(target=_worker_main, args=(child, database_url, limits), daemon=True,
                                name="wallbuilder-job")
        self.proc.start()
        child.close()
        self.job: str | None = None
        self.dying = False


class LocalEngine:
    """Run jobs in ``workers`` spawned processes; ``submit`` is non-blocking."""

    name = "local"

    def __init__(self, database_url: str, workers: int = 0, *, max_attempts: int = 3,
                 limits: WorkerLimits = WorkerLimits()) -> None:
        self.database_url = database_url
        self.workers = workers or os.cpu_count() or 1
        self.max_attempts = max_attempts
        self.limits = limits
        self._ctx = mp.get_context("spawn")
        self._pending: collections.deque[str] = collections.deque()
        self._lock = threading.Lock()
        self._wake_r, self._wake_w = self._ctx.Pipe(duplex=False)
        self._slots: list[_Slot] = []
        self._thread: threading.Thread | None = None
        self._stopping = False

    # -- public -------------------------------------------------------------------------
    def start(self) -> None:
        self._slots = [_Slot(self._ctx, self.database_url, self.limits) for _ in range(self.workers)]
        self._thread = threading.Thread(target=self._loop, name="wallbuilder-local-engine", daemon=True)
        self._thread.start()

    def submit(self, job_id: str) -> None:
        with self._lock:
            if job_id not in self._pending:
                self._pending.append(job_id)
        self._wake()

    def running_jobs(self) -> set[str]:
        return {s.job for s in self._slots if s.job}

    def kill_job(self, job_id: str) -> bool:
        """Kill the process running ``job_id`` (a replacement is started); False if none does."""
        for slot in self._slots:
            if slot.job == job_id and slot.proc.is_alive():
                slot.job = None  # already failed by the caller; the dispatcher only replaces it
                slot.dying = True
                slot.proc.kill()
                self._wake()
                return True
        return False

    def ping(self) -> bool:
        return self._thread is not None and self._thread.is_alive()

    def shutdown(self, timeout: float = 5.0) -> None:
        self._stopping = True
        self._wake()
        if self._thread is not None:
            self._thread.join(timeout)
        for slot in self._slots:
            try:
                slot.conn.send(None)
            except (BrokenPipeError, OSError):
                pass
        for slot in self._slots:
            slot.proc.join(timeout if slot.job is None else 0.1)
            if slot.proc.is_alive():
                slot.proc.kill()
                slot.proc.join(1)

    # -- dispatcher thread --------------------------------------------------------------
    def _wake(self) -> None:
        try:
            self._wake_w.send_bytes(b"x")
        except OSError:
            pass

    def _dispatch(self) -> None:
        for slot in self._slots:
            if slot.job is not None or slot.dying or not slot.proc.is_alive():
                continue
            with self._lock:
                if not self._pending:
                    return
                job_id = self._pending.popleft()
            slot.job = job_id
            try:
                slot.conn.send(job_id)
            except (BrokenPipeError, OSError):
                with self._lock:
                    self._pending.appendleft(job_id)
                slot.job = None

    def _loop(self) -> None:
        while not self._stopping:
            self._dispatch()
            waitables = [self._wake_r] + [s.conn for s in self._slots] + [s.proc.sentinel for s in self._slots]
            ready = wait(waitables, timeout=1.0)
            if self._wake_r in ready:
                while self._wake_r.poll():
                    self._wake_r.recv_bytes()
            for i, slot in enumerate(list(self._slots)):
                if slot.conn in ready:
                    try:
                        msg = slot.conn.recv()
                        log.debug("job %s: %s", msg[1], msg[2])
                        slot.job = None
                        if len(msg) > 3 and msg[3]:  # the worker recycles itself: send it nothing more
                            slot.dying = True
                    except (EOFError, OSError):
                        pass
                if not slot.proc.is_alive() and not self._stopping:
                    self._replace(i, slot)

    def _replace(self, i: int, slot: _Slot) -> None:
        slot.proc.join(0.1)
        code = slot.proc.exitcode
        if slot.job is not None:
            log.error("job process %s died (exit code %s) running job %s", slot.proc.pid, code, slot.job)
            if self._rerun(slot.job, code):
                self.submit(slot.job)
        slot.conn.close()
        self._slots[i] = _Slot(self._ctx, self.database_url, self.limits)

    def _rerun(self, job_id: str, code: int | None) -> bool:
        """After the process running ``job_id`` died: queue it again (True) while attempts
        remain, else fail it (``worker_crashed``)."""
        from service.jobs import store
        from service.models import Job

        with session_scope(self.database_url) as s:
            job = s.get(Job, job_id)
            if job is None or job.state != "running":
                return False
            if job.attempts < self.max_attempts:
                return store.requeue(s, job_id, max_attempts=self.max_attempts,
                                     reason=f"the job's process died (exit code {code})")
            store.fail_active(s, job_id, {
                "code": "worker_crashed", "path": None,
                "message": f"the job's process died (exit code {code}) on each of {job.attempts} attempt(s) "
                           f"(WALLBUILDER_JOB_MAX_ATTEMPTS); the job was not finished"})
            return False
