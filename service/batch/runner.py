"""Run site points in parallel and write their results; one failing site never stops the others.

Each point runs :func:`run_point` (plan, then simulate, then the report) in a worker process of
the chosen engine. A point's folder holds ``result.json`` once it has finished (written
atomically), so a re-run skips it unless ``force``; a failed point leaves ``error.json`` and is
retried on the next run.
"""
from __future__ import annotations

import json
import logging
import os
import resource
import signal
import time
import traceback
from concurrent.futures import FIRST_COMPLETED, Future, ProcessPoolExecutor, wait
from dataclasses import dataclass, field
from multiprocessing import get_context
from pathlib import Path
from typing import Any, Callable

from motion.errors import WallbuilderError
from service.batch.site import SitePoint

log = logging.getLogger(__name__)

RESULT_SCHEMA = "wallbuilder/batch-result@1"
ProgressEvent = tuple[str, str, int, int]  # (point key, stage, done, total)


@dataclass
class PointOutcome:
    """What one point ended with: the summary row, or the error that stopped it."""

    key: str
    status: str  # succeeded | failed | skipped
    row: dict[str, Any] = field(default_factory=dict)
    error: dict[str, Any] | None = None


def _write_json_atomic(path: Path, doc: Any) -> None:
    tmp = path.with_suffix(path.suffix + ".tmp")
    tmp.write_text(json.dumps(doc, indent=1, default=float), encoding="utf-8")
    os.replace(tmp, path)


def _peak_rss_mb() -> float:
    """Peak resident set size of this process so far [MiB] (Linux reports KiB)."""
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0


def point_dir(out_dir: Path, point: SitePoint) -> Path:
    return Path(out_dir) / point.key


def is_finished(out_dir: Path, point: SitePoint) -> bool:
    return (point_dir(out_dir, point) / "result.json").is_file()


def run_point(point: SitePoint, out_dir: Path, progress: Callable[[str, int, int], None] | None = None) -> dict:
    """Plan and simulate every plan of one site point; write result.json and report.html.

    Returns the summary row. Raises :class:`WallbuilderError` for expected failures.
    """
    from service.batch.pipeline import execute_point
    from service.batch.report import write_report
    from service.batch.summary import site_kpis, summary_row

    folder = point_dir(out_dir, point)
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "error.json").unlink(missing_ok=True)
    t0 = time.perf_counter()
    result = execute_point(point, progress=progress)
    result["wall_time_s"] = time.perf_counter() - t0
    result["worker"] = {"pid": os.getpid(), "peak_rss_mb": _peak_rss_mb()}
    result["kpis"] = site_kpis(result)
    write_report(result, folder / "report.html")
    _write_json_atomic(folder / "result.json", result)
    return summary_row(result)


# --- worker-process side -------------------------------------------------------------------

_QUEUE = None


def _worker_init(queue) -> None:
    """Workers ignore Ctrl-C: the parent decides what stops (and terminates them)."""
    global _QUEUE
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    _QUEUE = queue
    logging.basicConfig(level=logging.WARNING)


def _worker_run(point: SitePoint, out_dir: str) -> PointOutcome:
    def progress(stage: str, done: int, total: int) -> None:
        if _QUEUE is not None:
            _QUEUE.put((point.key, stage, int(done), int(total)))

    folder = point_dir(Path(out_dir), point)
    try:
        row = run_point(point, Path(out_dir), progress)
        return PointOutcome(point.key, "succeeded", row=row)
    except WallbuilderError as exc:
        error = exc.to_dict()
    except Exception as exc:  # a bug in one site is reported in the summary, not fatal to the batch
        log.exception("site %s crashed", point.key)
        error = {"code": "internal_error", "message": f"{type(exc).__name__}: {exc}", "path": None,
                 "traceback": traceback.format_exc()}
    folder.mkdir(parents=True, exist_ok=True)
    _write_json_atomic(folder / "error.json", {"site": point.name, "key": point.key, "error": error})
    return PointOutcome(point.key, "failed", row={"site": point.name, "key": point.key,
                                                   "status": "failed", **dict(point.sweep)}, error=error)


# --- parent side ---------------------------------------------------------------------------

@dataclass
class BatchRun:
    """The parent's view of a running batch (what the CLI draws)."""

    outcomes: dict[str, PointOutcome] = field(default_factory=dict)
    interrupted: bool = False


def run_local(points: list[SitePoint], out_dir: Path, workers: int,
              on_event: Callable[[ProgressEvent], None] | None = None,
              on_done: Callable[[PointOutcome], None] | None = None) -> BatchRun:
    """Run points on ``workers`` local processes. Ctrl-C terminates the running points cleanly:
    what finished stays, and the interrupted ones simply have no result.json."""
    ctx = get_context("forkserver")
    ctx.set_forkserver_preload(["numpy", "service.batch.pipeline"])
    manager = ctx.Manager()
    queue = manager.Queue()
    run = BatchRun()
    pool = ProcessPoolExecutor(max_workers=max(1, workers), mp_context=ctx,
                               initializer=_worker_init, initargs=(queue,))
    futures: dict[Future, SitePoint] = {pool.submit(_worker_run, p, str(out_dir)): p for p in points}

    def drain() -> None:
        while True:
            try:
                event = queue.get_nowait()
            except Exception:
                return
            if on_event is not None:
                on_event(event)

    try:
        pending = set(futures)
        while pending:
            done, pending = wait(pending, timeout=0.1, return_when=FIRST_COMPLETED)
            drain()
            for fut in done:
                point = futures[fut]
                try:
                    outcome = fut.result()
                except Exception as exc:  # the worker process itself died (OOM kill, segfault)
                    outcome = PointOutcome(point.key, "failed", row={"site": point.name, "key": point.key,
                                                                      "status": "failed", **dict(point.sweep)},
                                           error={"code": "worker_died", "message": repr(exc), "path": None})
                run.outcomes[point.key] = outcome
                if on_done is not None:
                    on_done(outcome)
        drain()
    except KeyboardInterrupt:
        run.interrupted = True
        for proc in list(getattr(pool, "_processes", {}).values()):
            proc.terminate()
        pool.shutdown(wait=False, cancel_futures=True)
        manager.shutdown()
        return run
    pool.shutdown(wait=True)
    manager.shutdown()
    return run
