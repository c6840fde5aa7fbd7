"""Ctrl-C during a batch is a request to stop, never an exception inside library code.

The interrupt is delivered deterministically at the place that broke the batch's clean-up: in
the middle of the job database's connection check-in (SQLAlchemy's pool), from a ``checkin``
event listener, while the batch polls jobs that never end on an in-process engine (no worker
processes, so the test is quick and only the runner's own interrupt handling is under test).
"""
from __future__ import annotations

import os
import signal
import sqlite3
import subprocess
import sys
from pathlib import Path

import pytest
from sqlalchemy import event

from tests.service.test_batch_cli import ROOT, _plan, _site


@pytest.fixture(autouse=True)
def foreground_sigint():
    """SIGINT as a process at a terminal has it (Python's KeyboardInterrupt handler), whatever
    the suite was started with: a background job of a shell without job control starts with
    SIGINT ignored (POSIX), and the batch then rightly ignores Ctrl-C too."""
    previous = signal.signal(signal.SIGINT, signal.default_int_handler)
    try:
        yield
    finally:
        signal.signal(signal.SIGINT, previous)


class _NeverEndingEngine:
    """A batch engine whose jobs start and run until the batch cancels them."""

    name = "local"
    instances: list["_NeverEndingEngine"] = []

    def __init__(self, database_url: str, workers: int = 0, **_kw) -> None:
        self.path = database_url.split("sqlite:///", 1)[1]
        self.submitted: list[str] = []
        self.shut_down = False
        _NeverEndingEngine.instances.append(self)

    def start(self) -> None:
        pass

    def submit(self, job_id: str) -> None:
        with sqlite3.connect(self.path, timeout=10) as c:  # the job's own "process": not the batch's pool
            c.execute("update jobs set state='running', run_token='t', attempts=1 where id=?", (job_id,))
        self.submitted.append(job_id)

    def shutdown(self, timeout: float = 5.0) -> None:
        self.shut_down = True


def test_ctrl_c_inside_the_job_databases_connection_check_in_stops_the_batch_cleanly(tmp_path: Path,
                                                                                     monkeypatch) -> None:
    """The SIGINT arrives while the main thread is inside the pool's check-in (after a poll):
    the batch stops at the next poll, marks its running jobs cancelled, shuts the engine down,
    and leaves no connection checked out. (Raised there as KeyboardInterrupt, it left the
    connection out of the pool, and could leave the pool's lock taken or be replaced by the
    session's own error on the way out.)"""
    import service.jobs.local
    from service.batch.runner import batch_database, run_batch
    from service.batch.site import expand
    from service.db import get_engine

    monkeypatch.setattr(service.jobs.local, "LocalEngine", _NeverEndingEngine)
    _NeverEndingEngine.instances.clear()
    site = _site(tmp_path, "never", _plan(tmp_path / "n.json", "never", 665), simulate=False)
    out = tmp_path / "out"
    url = batch_database("local", out)
    engine = get_engine(url)
    checkins = {"n": 0, "sent": 0}

    @event.listens_for(engine, "checkin")
    def _interrupt_here(dbapi_conn, record) -> None:  # noqa: ANN001
        checkins["n"] += 1
        eng = _NeverEndingEngine.instances[-1] if _NeverEndingEngine.instances else None
        if eng is not None and eng.submitted and not checkins["sent"]:  # a poll of a running job
            checkins["sent"] += 1
            os.kill(os.getpid(), signal.SIGINT)
            checkins["after"] = True  # the handler has run by now (next bytecode): no exception here

    try:
        run = run_batch(expand([site], []), out, engine="local", workers=1)
    finally:
        event.remove(engine, "checkin", _interrupt_here)
    assert checkins["sent"] == 1 and checkins.get("after")
    assert run.interrupted
    assert run.outcomes == {}  # nothing finished, nothing written as finished
    assert not (out / "never" / "result.json").exists()
    assert _NeverEndingEngine.instances[-1].shut_down
    assert engine.pool.checkedout() == 0
    with sqlite3.connect(out / "batch-jobs.db") as c:
        assert c.execute("select cancel_requested from jobs").fetchall() == [(1,)]
    assert signal.getsignal(signal.SIGINT) is signal.default_int_handler  # the handler is restored
    assert run.stop.signals == 1


def test_a_second_ctrl_c_raises_and_an_ignored_sigint_stays_ignored() -> None:
    from service.batch.interrupt import StopRequest

    with StopRequest() as stop:
        os.kill(os.getpid(), signal.SIGINT)
        assert stop.requested
        with pytest.raises(KeyboardInterrupt):
            os.kill(os.getpid(), signal.SIGINT)
    assert stop.signals == 2
    assert signal.getsignal(signal.SIGINT) is signal.default_int_handler
    old = signal.signal(signal.SIGINT, signal.SIG_IGN)
    try:
        with StopRequest() as stop:  # the caller ignores SIGINT: so does the batch
            os.kill(os.getpid(), signal.SIGINT)
        assert not stop.requested and signal.getsignal(signal.SIGINT) is signal.SIG_IGN
    finally:
        signal.signal(signal.SIGINT, old)


def test_the_exit_timer_ends_the_process_even_with_stderr_redirected_and_locked() -> None:
    """The last resort writes to file descriptor 2 itself: a ``sys.stderr`` whose lock the stuck
    main thread holds (rich's redirection) does not stop it."""
    code = ("import sys, threading, time\nfrom service.batch.interrupt import exit_after\n"
            "lock = threading.Lock()\n"
            "class Held:\n    def write(self, s):\n        with lock:\n            pass\n    def flush(self): pass\n"
            "lock.acquire()\nsys.stderr = Held()\nexit_after(0.5)\ntime.sleep(30)\nprint('not reached')")
    res = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True, timeout=20)
    assert res.returncode == 1 and "not reached" not in res.stdout
    assert "interrupted" in res.stderr
