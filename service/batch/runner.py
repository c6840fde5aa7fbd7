"""Run site points through the service's job function and engines; one failing site never
stops the others.

Each plan of each site point becomes a job row (kind ``simulate``, or ``plan`` when the point's
options say ``simulate: false``) in a job database, run by ``service.jobs.runner.run_job`` on
the chosen engine: ``local`` (the service's process pool, on this machine, with a private
SQLite database under the output folder) or ``celery`` (the service's Celery workers, which
must share ``DATABASE_URL`` and the broker; so a batch spreads over machines). The parent
polls the rows, draws progress, and when all jobs of a point have ended writes the point's
``result.json`` (atomically) and ``report.html``. A finished point is skipped on the next run
unless ``force``; a failed one leaves ``error.json`` and is retried.
"""
from __future__ import annotations

import json
import logging
import math
import os
import time
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable

from sqlalchemy import select

from motion.errors import WallbuilderError
from service.jobs.options import check_job_options
from service.batch.interrupt import StopRequest, exit_after
from service.batch.site import SitePoint

log = logging.getLogger(__name__)

RESULT_SCHEMA = "wallbuilder/batch-result@1"
BATCH_TENANT = "batch"
POLL_S = 0.25  # [s] between polls of the job rows
INTERRUPT_EXIT_S = 30.0  # [s] after Ctrl-C the CLI's batch exits at the latest (finished sites are already written)
ProgressEvent = tuple[str, str, int, int]  # (point key, stage, done, total)


class BatchEngineError(WallbuilderError):
    """The chosen engine cannot run the batch (broker down, database not shared, ...)."""

    code = "batch_engine_unavailable"


@dataclass
class PointOutcome:
    """What one point ended with: the summary row, or the error that stopped it."""

    key: str
    status: str  # succeeded | failed
    row: dict[str, Any] = field(default_factory=dict)
    error: dict[str, Any] | None = None


@dataclass
class BatchRun:
    """The outcomes of a run, and whether Ctrl-C cut it short."""

    outcomes: dict[str, PointOutcome] = field(default_factory=dict)
    interrupted: bool = False
    exit_after_interrupt_s: float | None = None  # a program's own run: Ctrl-C ends the process at the latest then
    stop: StopRequest = field(default_factory=StopRequest, repr=False)  # Ctrl-C (the first SIGINT) asks to stop


def _write_json_atomic(path: Path, doc: Any) -> None:
    tmp = path.with_suffix(path.suffix + ".tmp")
    tmp.write_text(json.dumps(doc, indent=1, default=float), encoding="utf-8")
    os.replace(tmp, path)


def point_dir(out_dir: Path, point: SitePoint) -> Path:
    return Path(out_dir) / point.key


def is_finished(out_dir: Path, point: SitePoint) -> bool:
    return (point_dir(out_dir, point) / "result.json").is_file()


def job_request(point: SitePoint) -> tuple[str, dict[str, Any]]:
    """The job kind and options of a point, as the API takes them (``sim.run.SimOptions``
    fields: noise in SI units; the profile type and speed scale apply to the joint transfers;
    ``render_every`` asks the job for a few PNG frames, :mod:`service.jobs.render`)."""
    o = point.options
    site = {"site": dict(o.site)} if o.site is not None else {}  # the site planner's options
    if not o.simulate:
        check_job_options("plan", site)
        return "plan", site
    options: dict[str, Any] = {**site,
        "drive": o.drive, "seed": o.seed,
        "range_noise": o.range_noise_mm / 1000.0, "bearing_noise": math.radians(o.bearing_noise_deg),
        "params": {"transfer_profile": o.profile, "transfer_speed": o.speed_scale},
    }
    if o.max_bricks is not None:
        options["max_bricks"] = o.max_bricks
    if o.render_every:
        options["render_every"] = o.render_every
    check_job_options("simulate", options)  # the API's model: what a site file asks, a job may run
    return "simulate", options


# --- what a point is made of --------------------------------------------------------------

@dataclass
class _PointJobs:
    point: SitePoint
    entries: list[dict[str, Any]]  # per plan: file, name, warnings, walls, reflectors
    job_ids: list[str]
    t0: float = field(default_factory=time.perf_counter)


def _plan_entry(path: Path, catalog) -> tuple[dict[str, Any], dict[str, Any]]:
    """Read and validate one plan file: ``(document, report entry)``. Raises WallbuilderError."""
    from kbts.importers import read_plan_file
    from kbts.spec import check_plan, parse_plan

    imported = read_plan_file(path, catalog=catalog)  # CAD units from the service's catalogue
    plan = parse_plan(imported.plan)
    check_plan(plan, catalog)
    walls = []
    for w in plan.walls:
        brick = catalog.brick(w.brick)
        walls.append({"id": w.id, "start": [float(w.start[0]), float(w.start[1])],
                      "end": [float(w.end[0]), float(w.end[1])], "thickness": float(w.thickness),
                      "height": float(w.height), "base_z": float(w.base_z),
                      "course_height": float(brick.height + w.bed_joint)})
    reflectors = [[float(c) for c in r] for r in (plan.site.reflector_points or [])] if plan.site else []
    entry = {"plan": path.name, "name": plan.name, "import_warnings": list(imported.warnings),
             "walls": walls, "reflectors": reflectors}
    return imported.plan, entry


def _failed(point: SitePoint, out_dir: Path, error: dict[str, Any]) -> PointOutcome:
    folder = point_dir(out_dir, point)
    folder.mkdir(parents=True, exist_ok=True)
    _write_json_atomic(folder / "error.json", {"site": point.name, "key": point.key, "error": error})
    return PointOutcome(point.key, "failed", row={"site": point.name, "key": point.key, "status": "failed",
                                                   **{f"sweep.{k}": v for k, v in point.sweep}}, error=error)


def _finish_point(pj: _PointJobs, jobs: dict[str, Any], results: dict[str, dict], out_dir: Path,
                  images: dict[str, list[tuple[str, bytes]]] | None = None) -> PointOutcome:
    """All jobs of a point ended: write its result and report, or its error."""
    from service.batch.report import write_report
    from service.batch.summary import site_kpis, summary_row
    from service.jobs.render import is_render

    point = pj.point
    for jid in pj.job_ids:
        job = jobs[jid]
        if job.state != "succeeded":
            err = dict(job.error or {"code": job.state, "message": f"job {jid} ended {job.state}", "path": None})
            err["message"] = f"{pj.entries[pj.job_ids.index(jid)]['plan']}: {err.get('message')}"
            return _failed(point, out_dir, err)
    plans = []
    workers = []
    for entry, jid in zip(pj.entries, pj.job_ids):
        res = results[jid]
        names = [name for name, _ in (images or {}).get(jid, [])]
        plans.append({**entry, "job": jid, "plan_output": res.get("plan"), "simulation": res.get("simulation"),
                      "plots": [n for n in names if not is_render(n)], "renders": res.get("renders")})
        if res.get("worker"):
            workers.append(res["worker"])
    result = {
        "schema": RESULT_SCHEMA, "site": point.name, "key": point.key, "site_file": str(point.site_path),
        "options": point.options.model_dump(), "sweep": dict(point.sweep), "plans": plans,
        "wall_time_s": time.perf_counter() - pj.t0,
        "worker": max(workers, key=lambda w: w.get("peak_rss_mb") or 0.0) if workers else None,
    }
    result["kpis"] = site_kpis(result)
    folder = point_dir(out_dir, point)
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "error.json").unlink(missing_ok=True)
    write_report(result, folder / "report.html", images=images)
    _write_json_atomic(folder / "result.json", result)
    return PointOutcome(point.key, "succeeded", row=summary_row(result))


def _plot_images(s, tenant_id: str, job_id: str) -> list[tuple[str, bytes]]:
    """The job's PNG artifacts (joint position/speed, following error, placement errors, and
    its renders ``render_NN.png``)."""
    from service import crud

    out = []
    for art in crud.list_artifacts(s, tenant_id, job_id):
        if art.media_type == "image/png":
            out.append((art.name, crud.artifact_bytes(s, tenant_id, job_id, art.name)))
    return out


# --- the engines ------------------------------------------------------------------------------

def _make_engine(name: str, database_url: str, workers: int):
    from service.settings import get_settings

    settings = get_settings()
    if name == "local":
        from service.jobs.local import LocalEngine

        return LocalEngine(database_url, workers)
    from service.jobs.celery_engine import CeleryEngine

    engine = CeleryEngine(settings.broker_url, settings.celery_queue, database_url)
    if not engine.ping():
        raise BatchEngineError(f"celery engine: the broker at {settings.broker_url.split('@')[-1]} does not answer; "
                               "start it, or use --engine local")
    return engine


def batch_database(engine: str, out_dir: Path) -> str:
    """The job database: a private SQLite file for ``local``; the shared ``DATABASE_URL`` for
    ``celery`` (its workers read the jobs from there)."""
    from service.settings import get_settings

    if engine == "local":
        return f"sqlite:///{Path(out_dir).resolve() / 'batch-jobs.db'}"
    return get_settings().database_url


@contextmanager
def _robot_env(robot: Path):
    """Job processes started inside read this robot description (``WALLBUILDER_ROBOT``)."""
    from service.settings import get_settings

    old = os.environ.get("WALLBUILDER_ROBOT")
    os.environ["WALLBUILDER_ROBOT"] = str(robot)
    get_settings.cache_clear()
    try:
        yield
    finally:
        if old is None:
            os.environ.pop("WALLBUILDER_ROBOT", None)
        else:
            os.environ["WALLBUILDER_ROBOT"] = old
        get_settings.cache_clear()


def run_batch(points: list[SitePoint], out_dir: Path, *, engine: str = "local", workers: int = 0,
              on_event: Callable[[ProgressEvent], None] | None = None,
              on_done: Callable[[PointOutcome], None] | None = None,
              exit_after_interrupt_s: float | None = None) -> BatchRun:
    """Run ``points`` on ``engine``; calls ``on_event`` with progress and ``on_done`` per point.

    Points run with the robot description their site file names: on ``local`` the points of
    each robot file run together on a pool started for it; ``celery`` workers have their own
    robot description (their ``WALLBUILDER_ROBOT``), so a site naming another one fails with
    the reason. Ctrl-C cancels the jobs still running and returns with ``interrupted``: what
    finished stays written; with ``exit_after_interrupt_s`` (the CLI's) the process ends (exit 1)
    that long after Ctrl-C whatever the clean-up still waits for. Called in the main thread, the
    first Ctrl-C only asks the batch to stop (:mod:`service.batch.interrupt`: read between polls,
    never raised inside SQLAlchemy or rich); a second one raises ``KeyboardInterrupt``.
    """
    run = BatchRun(exit_after_interrupt_s=exit_after_interrupt_s)
    with run.stop:
        _run_batch(points, Path(out_dir), engine, workers, on_event, on_done, run)
        if run.stop.requested:
            run.interrupted = True
    return run


def _run_batch(points: list[SitePoint], out_dir: Path, engine: str, workers: int, on_event, on_done,
               run: BatchRun) -> None:
    from kbts.catalog import load_catalog, seed_database
    from service.migrate import upgrade
    from service.settings import get_settings

    out_dir.mkdir(parents=True, exist_ok=True)
    url = batch_database(engine, out_dir)
    celery = _make_engine(engine, url, workers) if engine == "celery" else None  # a dead broker fails first
    try:
        upgrade(url)
        if engine == "local":
            seed_database(url)
        catalog = load_catalog(url)
    except WallbuilderError:
        raise
    except Exception as exc:
        raise BatchEngineError(f"job database {url.split('@')[-1]} is not usable: {exc}") from exc

    def done(outcome: PointOutcome) -> None:
        run.outcomes[outcome.key] = outcome
        if on_done is not None:
            on_done(outcome)

    default_robot = Path(get_settings().robot_path).resolve()
    groups: dict[Path, list[SitePoint]] = {}
    for point in points:
        robot = Path(point.robot).resolve() if point.robot else default_robot
        if celery is not None and robot != default_robot:
            done(_failed(point, out_dir, {
                "code": "robot_not_on_workers", "path": "robot",
                "message": f"the site names robot {robot}, but Celery workers use their own "
                           f"WALLBUILDER_ROBOT ({default_robot}); run it with --engine local"}))
            continue
        groups.setdefault(robot, []).append(point)
    for robot, group in groups.items():
        if run.interrupted or run.stop.requested:
            break
        if celery is not None:
            _run_group(group, celery, engine, url, catalog, out_dir, run, done, on_event)
        else:
            with _robot_env(robot):
                _run_group(group, _make_engine(engine, url, workers), engine, url, catalog, out_dir, run, done,
                           on_event)


def _run_group(points: list[SitePoint], runner, engine: str, url: str, catalog, out_dir: Path, run: BatchRun,
               done: Callable[[PointOutcome], None], on_event) -> None:
    """Queue every point's jobs on ``runner`` and follow them to their end, or until
    ``run.stop`` is requested (Ctrl-C): then cancel what still runs."""
    from service import crud
    from service.db import session_scope
    from service.models import Job

    stop = run.stop
    runner.start()
    active: list[_PointJobs] = []
    tenant_id = None
    try:
        with session_scope(url) as s:
            tenant_id = crud.get_or_create_tenant(s, BATCH_TENANT).id
        for point in points:
            if stop.requested:
                break
            try:
                docs, entries = zip(*[_plan_entry(p, catalog) for p in point.plans])
            except WallbuilderError as exc:
                done(_failed(point, out_dir, exc.to_dict()))
                continue
            kind, options = job_request(point)
            ids = []
            with session_scope(url) as s:
                for doc, entry in zip(docs, entries):
                    plan = crud.create_plan(s, tenant_id, document=doc, name=entry["name"][:200], summary={},
                                            source_format="json", filename=entry["plan"],
                                            warnings=entry["import_warnings"])
                    job, _ = crud.create_job(s, tenant_id, plan_id=plan.id, kind=kind, options=options,
                                             engine=engine)
                    ids.append(job.id)
            for jid in ids:  # rows are committed before they are queued
                runner.submit(jid)
            active.append(_PointJobs(point, list(entries), ids))
        while active and not stop.requested:
            time.sleep(POLL_S)  # a Ctrl-C here only sets stop.requested (the sleep goes on, <= POLL_S)
            if stop.requested:
                break
            ids = [j for pj in active for j in pj.job_ids]
            with session_scope(url) as s:
                rows = {j.id: j for j in s.scalars(select(Job).where(Job.id.in_(ids))).all()}
                for pj in list(active):
                    jobs = [rows[j] for j in pj.job_ids]
                    if on_event is not None:
                        frac = sum(j.progress or 0.0 for j in jobs) / len(jobs)
                        stage = next((j.stage for j in jobs if j.state == "running"), None) or jobs[-1].state
                        on_event((pj.point.key, stage or "", int(frac * 1000), 1000))
                    if all(j.state in ("succeeded", "failed", "cancelled") for j in jobs):
                        ok = [j for j in jobs if j.state == "succeeded"]
                        results = {j.id: crud.get_result(s, tenant_id, j.id) for j in ok}
                        images = {j.id: _plot_images(s, tenant_id, j.id) for j in ok}
                        done(_finish_point(pj, {j.id: j for j in jobs}, results, out_dir, images))
                        active.remove(pj)
    except KeyboardInterrupt:  # a second Ctrl-C, or a batch run outside the main thread (no handler of ours)
        stop.request()
    finally:
        try:
            if stop.requested:
                run.interrupted = True
                if run.exit_after_interrupt_s is not None:
                    exit_after(run.exit_after_interrupt_s)
                if tenant_id is not None:
                    _cancel_jobs(url, tenant_id, active)
        finally:
            runner.shutdown(timeout=5.0 if not run.interrupted else 1.0)


def _cancel_jobs(url: str, tenant_id: str, active: list[_PointJobs]) -> None:
    """Ask the jobs still running to stop; best effort (a busy or broken database is logged):
    the engine's shutdown stops their processes anyway."""
    from service import crud
    from service.db import session_scope

    try:
        with session_scope(url) as s:
            for pj in active:
                for jid in pj.job_ids:
                    try:
                        crud.cancel_job(s, tenant_id, jid)
                    except WallbuilderError:  # already ended
                        pass
    except Exception:
        log.warning("batch: the running jobs could not be marked cancelled", exc_info=True)
