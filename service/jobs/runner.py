"""``run_job(job_id)``: the one job function every engine runs.

It claims the job row, reads the stored plan, runs the pipeline stage by stage (parse and
check the plan against the catalogue, ``kbts.pipeline.run_plan``, and for ``simulate`` jobs
``sim.execute.run_simulation`` of the program that planning wrote: the site is planned once),
writes stage and progress to the row, checks for cancellation between stages and (through the
pipeline's ``cancel`` callback) between bricks, and stores the result and artifacts. A simulate job with ``render_every`` also stores a few PNG frames of the
build (:mod:`service.jobs.render`) when its process has an OpenGL backend.
"""
from __future__ import annotations

import importlib
import logging
import threading
import time
from typing import Any, Callable

from motion.errors import Cancelled, WallbuilderError
from service.db import session_scope, session_factory
from service.errors import NotAvailable
from service.jobs import store
from service.settings import get_settings

log = logging.getLogger(__name__)

PROGRESS_WRITE_PERIOD = 0.1  # [s] at most this often a progress write to the DB
CANCEL_CHECK_PERIOD = 0.2  # [s] at most this often a cancellation read from the DB
SUB_STAGE_SHARE = 0.6  # of the remaining span of a stage, taken by each new pipeline sub-stage

# progress span (start, end) of each stage per job kind, in 0..1
STAGE_SPANS: dict[str, dict[str, tuple[float, float]]] = {
    "plan": {"load": (0.0, 0.05), "plan": (0.05, 0.9), "artifacts": (0.9, 1.0)},
    "simulate": {"load": (0.0, 0.05), "plan": (0.05, 0.3), "simulate": (0.3, 0.9), "artifacts": (0.9, 1.0)},
}


def optional_import(module: str, what: str):
    """Import a module, or raise ``NotAvailable`` saying which part is missing (for the
    optional extras the API offers; the job pipeline imports its own packages directly)."""
    try:
        return importlib.import_module(module)
    except ImportError as exc:
        raise NotAvailable(f"{what} is not available in this installation ({module}: {exc})") from exc


class _Context:
    """Progress, cancellation and heartbeat for one claimed run."""

    def __init__(self, database_url: str, job_id: str, token: str, kind: str, heartbeat_s: float) -> None:
        self.url = database_url
        self.job_id = job_id
        self.token = token
        self.spans = STAGE_SPANS[kind]
        self._session = session_factory(database_url)()
        self._lock = threading.Lock()
        self._last_write = 0.0
        self._last_cancel_check = 0.0
        self._cancelled = False
        self._stage = ""
        self._value = 0.0
        self._sub: str | None = None
        self._sub_lo = self._sub_hi = 0.0
        self._stop = threading.Event()
        self._beat = threading.Thread(target=self._heartbeat, args=(heartbeat_s,), daemon=True)
        self._beat.start()

    def close(self) -> None:
        self._stop.set()
        self._beat.join(timeout=5)
        self._session.close()

    def _heartbeat(self, period: float) -> None:
        s = session_factory(self.url)()
        try:
            while not self._stop.wait(period):
                try:
                    store.write(s, self.job_id, self.token, heartbeat_at=store.utcnow())
                except store.Fenced:
                    return
                except Exception:  # a missed beat is not fatal; the next one retries
                    s.rollback()
                    log.warning("heartbeat of job %s failed", self.job_id, exc_info=True)
        finally:
            s.close()

    def stage(self, name: str, sub: str | None = None) -> None:
        self._stage = name
        lo, hi = self.spans.get(name, (0.0, 1.0))
        self._sub, self._sub_lo, self._sub_hi = None, max(lo, self._value), hi
        self.write(sub or name, self._sub_lo, force=True)

    def write(self, label: str, value: float, *, force: bool = False) -> None:
        """Store stage ``label`` and overall progress ``value`` (0..1, never decreasing)."""
        value = max(self._value, min(max(value, 0.0), 1.0))
        self._value = value
        now = time.monotonic()
        if not force and now - self._last_write < PROGRESS_WRITE_PERIOD:
            return
        with self._lock:
            store.write(self._session, self.job_id, self.token, stage=label[:64], progress=value,
                        heartbeat_at=store.utcnow())
            self._last_write = now

    def progress(self, stage: str, done: int, total: int) -> None:
        """The pipeline's ``progress(stage, done, total)`` callback.

        Sub-stages (layout, site, program, ...) are not known in advance: each new one takes
        ``SUB_STAGE_SHARE`` of what is left of the current stage's span, so progress only rises.
        """
        if stage != self._sub:
            lo = self._value
            _, hi = self.spans.get(self._stage, (0.0, 1.0))
            self._sub, self._sub_lo, self._sub_hi = stage, lo, lo + (hi - lo) * SUB_STAGE_SHARE
        frac = done / total if total else 0.0
        label = f"{self._stage}:{stage}" if stage and stage != self._stage else self._stage
        if total > 1:  # counted sub-stages say how far they are: "simulate:simulate: bricks 412/10885"
            label = f"{label} {done}/{total}"
        self.write(label, self._sub_lo + (self._sub_hi - self._sub_lo) * min(max(frac, 0.0), 1.0))

    def cancel(self) -> bool:
        """The pipeline's ``cancel()`` callback (reads the DB at most every 0.2 s)."""
        now = time.monotonic()
        if not self._cancelled and now - self._last_cancel_check >= CANCEL_CHECK_PERIOD:
            with self._lock:
                self._cancelled = store.cancel_requested(self._session, self.job_id, self.token)
                self._last_cancel_check = now
        return self._cancelled

    def check_cancel(self, where: str) -> None:
        self._last_cancel_check = 0.0
        if self.cancel():
            raise Cancelled(f"cancelled during {where}")

    def delay(self, seconds: float) -> None:
        """Fault-injection sleep (``WALLBUILDER_JOB_STAGE_DELAY``), still cancellable."""
        end = time.monotonic() + seconds
        while time.monotonic() < end:
            self.check_cancel(self._stage)
            time.sleep(min(0.05, max(end - time.monotonic(), 0.0)))


def load_inputs(document: dict, database_url: str) -> tuple[Any, Any]:
    """Validate a stored plan document and load the catalogue: ``(WallPlan, Catalog)``."""
    from kbts.catalog import load_catalog
    from kbts.spec import check_plan, parse_plan

    plan = parse_plan(document)
    catalog = load_catalog(database_url)
    check_plan(plan, catalog)
    return plan, catalog


def load_robot(robot_path) -> Any:
    """The robot description."""
    from motion.robot import load_robot as load

    return load(robot_path)


def plan_output(plan, catalog, robot, progress=None, cancel=None, site_options=None):
    """The :class:`kbts.pipeline.PlanOutput` of ``plan`` as the CLI computes it (with a robot:
    ``wallbuilder plan --site``): the document, the layout and site plan (for the plots) and the
    robot program (what a simulate job runs); ``site_options``: the site planner's
    (:class:`kbts.site_options.SiteOptions`, None: its defaults)."""
    from kbts.pipeline import run_plan

    return run_plan(plan, catalog, robot=robot, progress=progress, cancel=cancel, site_options=site_options)


def sim_options(options: dict, *, plots: bool):
    """A job's JSON options as ``sim.execute.SimOptions`` (raises InvalidRequest naming the option).

    ``faults`` are given in the CLI form (``"jam:axis=d3,brick=2,at=3.5"``) or as objects;
    ``series`` (the control series behind the plots and trajectories.csv) follows ``plots``
    unless given; ``render_every`` / ``render_size`` are checked by
    :func:`service.jobs.render.check_options` (a job's default size is smaller than the CLI's).
    """
    from service.jobs.options import to_sim_options  # one strict model per job kind

    return to_sim_options(options, plots=plots)


def simulation_output(program, robot, options, progress=None, cancel=None, frame_hook=None):
    """The :class:`sim.execute.SimResult` of running the planned ``program`` (document, series,
    trace, sim model); ``frame_hook`` is called every ``options.render_every`` bricks."""
    from sim.execute import run_simulation

    return run_simulation(program, robot, options, progress=progress, cancel=cancel, frame_hook=frame_hook)


def run_job(job_id: str, database_url: str | None = None, *, redelivered: bool = False) -> str:
    """Run job ``job_id`` to its end; return its final state (or why it was not run).

    ``redelivered`` (a broker redelivery after a lost worker) lets the runner take over a
    ``running`` job whose heartbeat stopped 3 heartbeat periods ago; otherwise only after
    ``stale_after_s``.
    """
    settings = get_settings()
    url = database_url or settings.database_url
    reclaim_after = 3 * settings.heartbeat_s if redelivered else settings.stale_after_s
    with session_scope(url) as s:
        token, why = store.claim(s, job_id, max_attempts=settings.job_max_attempts, reclaim_after_s=reclaim_after)
        if token is None:
            log.info("job %s not run: %s", job_id, why)
            return why
        job, document = store.load_plan_document(s, job_id)
        kind, options = job.kind, dict(job.options or {})
    ctx = _Context(url, job_id, token, kind, settings.heartbeat_s)
    delay = settings.job_stage_delay_s
    try:
        try:
            result, artifacts = _pipeline(ctx, kind, options, document, url, settings, delay)
            _end(url, job_id, token, state="succeeded", result=result, artifacts=artifacts)
            return "succeeded"
        except Cancelled as exc:
            _end(url, job_id, token, state="cancelled", error=exc.to_dict())
            return "cancelled"
        except WallbuilderError as exc:
            log.info("job %s failed: %s", job_id, exc)
            _end(url, job_id, token, state="failed", error=exc.to_dict())
            return "failed"
        except store.Fenced:
            raise
        except MemoryError as exc:  # the job process's address-space limit (WALLBUILDER_JOB_MEMORY)
            _end(url, job_id, token, state="failed", error={"code": "memory_limit", "path": None, "message": (
                f"the job needed more memory than its process may use: {exc}"[:500])})
            return "failed"
        except Exception as exc:  # a bug in a stage: fail the job, keep the traceback in the log
            log.exception("job %s crashed", job_id)
            _end(url, job_id, token, state="failed",
                 error={"code": "internal_error", "message": f"{type(exc).__name__}: {exc}"[:500], "path": None})
            return "failed"
    except store.Fenced:
        log.warning("job %s was taken over by another runner; this run stops", job_id)
        return "fenced"
    finally:
        ctx.close()


def _end(url: str, job_id: str, token: str, **kw) -> None:
    with session_scope(url) as s:
        store.finish(s, job_id, token, **kw)


# options of every kind (the rest of a simulate job's options go to SimOptions):
# plots: PNG artifacts (default true); site: pallets, stations, routes and the robot program
# in the plan output, like `wallbuilder plan --site` (default true; false: the layout only)
JOB_OPTIONS = {"plots", "site"}


def _pipeline(ctx: _Context, kind: str, options: dict, document: dict, url: str, settings, delay: float):
    from service.jobs import artifacts as artifacts_mod
    from service.jobs import render as render_mod

    from service.jobs.options import check_job_options, site_options

    plots = bool(options.get("plots", True))
    site = options.get("site", True) is not False  # true or an object of site planning options
    # an object: the site planner's options (checked at POST; checked again here, naming the field)
    site_opts = site_options(check_job_options(kind, options)) if isinstance(options.get("site"), dict) else None
    series = trace = frames = None

    ctx.stage("load")
    if delay:
        ctx.delay(delay)
    plan, catalog = load_inputs(document, url)
    robot = load_robot(settings.robot_path) if (site or kind == "simulate") else None
    ctx.check_cancel("load")

    ctx.stage("plan")
    if delay:
        ctx.delay(delay)
    # planned once: a simulate job runs the program this writes
    out = plan_output(plan, catalog, robot if (site or kind == "simulate") else None, ctx.progress, ctx.cancel,
                      site_options=site_opts)
    layout, site_plan = out.layout, (out.site if site else None)
    result: dict[str, Any] = {"kind": kind, "plan": out.document if site else out.layout.to_json()}
    ctx.check_cancel("plan")

    if kind == "simulate":
        ctx.stage("simulate")
        if delay:
            ctx.delay(delay)
        opts = sim_options({k: v for k, v in options.items() if k not in JOB_OPTIONS}, plots=plots)
        frames, renders = render_mod.start(opts.render_every, opts.render_size)
        if frames is None and opts.render_every:
            import dataclasses

            opts = dataclasses.replace(opts, render_every=0)
        try:
            res = simulation_output(out.program, robot, opts, ctx.progress, ctx.cancel, frame_hook=frames)
            result["simulation"], series, trace = res.document, res.series, res.trace
            if frames is not None:
                frames.finish(res.sim)
                renders = frames.meta(renders["backend"])
        finally:
            if frames is not None:
                frames.close()
        if renders["status"] == "no_backend":
            # (a frame that fails mid-run is already in the simulation's warnings)
            result["simulation"].setdefault("warnings", []).append(f"renders skipped: {renders['reason']}")
        result["renders"] = renders
        ctx.check_cancel("simulate")

    ctx.stage("artifacts")
    files = artifacts_mod.build(result, layout=layout, plots=plots, series=series, trace=trace,
                                site=(plan, site_plan, robot) if site_plan is not None else None)
    if frames is not None:
        files += frames.files()
    result["worker"] = worker_stats()
    return result, files


def worker_stats() -> dict[str, Any]:
    """Which process ran the job and its peak resident memory so far [MiB] (batch reports it)."""
    import os
    import resource

    return {"pid": os.getpid(), "peak_rss_mb": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0}


Runner = Callable[[str], str]


def warm_up() -> None:
    """Import the pipeline's modules ahead of the first job (worker start-up)."""
    for name in ("kbts.spec", "kbts.catalog", "kbts.pipeline", "motion.robot", "sim.execute"):
        importlib.import_module(name)
