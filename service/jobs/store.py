"""The job runner's database operations, fenced by ``run_token``.

A runner claims a job (``queued`` -> ``running``, a fresh token, ``attempts + 1``); every later
write is conditional on that token, so a runner whose claim was taken over (its process was
presumed dead and the job re-queued) can no longer change the job: :class:`Fenced`.
"""
from __future__ import annotations

import os
import socket
import uuid
from datetime import datetime, timedelta, timezone

from sqlalchemy import null, or_, select, update
from sqlalchemy.orm import Session

from service import chunks
from service.models import TERMINAL_STATES, Artifact, Job, Plan, utcnow


class Fenced(Exception):
    """This runner no longer owns the job (it was re-queued, cancelled or finished)."""


def worker_name() -> str:
    return f"{socket.gethostname()}:{os.getpid()}"


def _aware(t: datetime | None) -> datetime | None:
    if t is not None and t.tzinfo is None:
        return t.replace(tzinfo=timezone.utc)
    return t


def claim(s: Session, job_id: str, *, max_attempts: int, reclaim_after_s: float | None) -> tuple[str | None, str]:
    """Try to take the job. Returns ``(token, why)``; ``token`` is None when not taken.

    A ``queued`` job is taken; a ``running`` one only if its heartbeat is older than
    ``reclaim_after_s`` (its runner is presumed dead) and attempts remain; past
    ``max_attempts`` the job is failed with the reason.
    """
    job = s.get(Job, job_id)
    if job is None:
        return None, "missing"
    now = utcnow()
    token = uuid.uuid4().hex
    if job.state == "queued":
        cond = [Job.state == "queued"]
    elif job.state == "running" and reclaim_after_s is not None:
        beat = _aware(job.heartbeat_at) or _aware(job.started_at)
        if beat is not None and (now - beat).total_seconds() < reclaim_after_s:
            return None, "running elsewhere"
        cond = [Job.state == "running", Job.run_token == job.run_token]
    else:
        return None, job.state
    if job.attempts >= max_attempts:
        s.execute(update(Job).where(Job.id == job_id, *cond).values(
            state="failed", finished_at=now, run_token=None,
            error={"code": "attempts_exhausted", "path": None,
                   "message": f"the job's runner was lost {job.attempts} time(s); giving up"}))
        s.commit()
        return None, "attempts exhausted"
    res = s.execute(update(Job).where(Job.id == job_id, *cond).values(
        state="running", run_token=token, attempts=Job.attempts + 1, started_at=now, heartbeat_at=now,
        worker=worker_name(), stage="starting", progress=0.0, error=None))
    s.commit()
    if res.rowcount != 1:
        return None, "lost race"
    return token, "claimed"


def write(s: Session, job_id: str, token: str, **values) -> None:
    """Update the job if this runner still owns it, else raise :class:`Fenced`."""
    res = s.execute(update(Job).where(Job.id == job_id, Job.run_token == token, Job.state == "running").values(**values))
    s.commit()
    if res.rowcount != 1:
        raise Fenced(job_id)


def cancel_requested(s: Session, job_id: str, token: str) -> bool:
    row = s.execute(select(Job.cancel_requested, Job.run_token, Job.state).where(Job.id == job_id)).first()
    if row is None or row.run_token != token or row.state != "running":
        raise Fenced(job_id)
    return bool(row.cancel_requested)


def load_plan_document(s: Session, job_id: str) -> tuple[Job, dict]:
    job = s.get(Job, job_id)
    plan = s.get(Plan, job.plan_id)
    return job, plan.document


def finish(s: Session, job_id: str, token: str, *, state: str, result: dict | None = None,
           result_json: bytes | None = None, error: dict | None = None,
           artifacts: list[tuple[str, str, bytes]] = ()) -> None:
    """End the job (succeeded / failed / cancelled) with its result, error and artifacts, atomically.

    The result (a document, or ``result_json``: its JSON text already serialised) and each
    artifact are stored as chunk rows (:mod:`service.chunks`), never as one column value.
    """
    job = s.get(Job, job_id)
    if job is None or job.run_token != token or job.state != "running":
        raise Fenced(job_id)
    s.query(Artifact).filter(Artifact.job_id == job_id).delete(synchronize_session=False)
    chunks.remove(s, job_id)
    for name, media_type, content in artifacts:
        s.add(Artifact(tenant_id=job.tenant_id, job_id=job_id, name=name, media_type=media_type,
                       size=len(content), content=b""))
        chunks.write(s, job_id, name, [content])
    values = dict(state=state, finished_at=utcnow(), error=error, run_token=None)
    if state == "succeeded":
        if result_json is not None:
            size = chunks.write(s, job_id, chunks.RESULT, [result_json])
            parts = chunks.parts_of(chunks.regroup([result_json]), lambda a, b: result_json[a:b])
        else:
            pieces, parts = chunks.result_pieces(result if result is not None else {})
            size = chunks.write(s, job_id, chunks.RESULT, pieces)
        values.update(progress=1.0, stage="done", result=null(), result_parts=parts, result_bytes=size)
    res = s.execute(update(Job).where(Job.id == job_id, Job.run_token == token, Job.state == "running").values(**values))
    if res.rowcount != 1:
        s.rollback()
        raise Fenced(job_id)
    s.commit()


def fail_active(s: Session, job_id: str, error: dict, *, token: str | None = None) -> bool:
    """Fail a job that is still queued/running (optionally only under ``token``)."""
    cond = [Job.id == job_id, Job.state.in_(("queued", "running"))]
    if token is not None:
        cond.append(Job.run_token == token)
    res = s.execute(update(Job).where(*cond).values(state="failed", finished_at=utcnow(), error=error, run_token=None))
    s.commit()
    return res.rowcount == 1


def orphans(s: Session, *, engine: str, stale_after_s: float | None) -> tuple[list[str], list[str]]:
    """Jobs of ``engine`` that nobody is running: ``(queued_ids, running_ids)``.

    ``stale_after_s=None`` treats every running job as orphaned (the local engine at start-up:
    its pool died with the previous service process); otherwise only those whose heartbeat is
    older than that.
    """
    queued = list(s.scalars(select(Job.id).where(Job.engine == engine, Job.state == "queued").order_by(Job.created_at)))
    cond = [Job.engine == engine, Job.state == "running"]
    if stale_after_s is not None:
        limit = utcnow() - timedelta(seconds=stale_after_s)
        cond.append(or_(Job.heartbeat_at.is_(None), Job.heartbeat_at < limit))
    running = list(s.scalars(select(Job.id).where(*cond)))
    return queued, running


def requeue(s: Session, job_id: str, *, max_attempts: int, reason: str) -> bool:
    """Put a presumed-dead running job back to ``queued`` (True), or fail it past the limit."""
    job = s.get(Job, job_id)
    if job is None or job.state != "running":
        return False
    token = job.run_token
    if job.attempts >= max_attempts:
        fail_active(s, job_id, {"code": "attempts_exhausted", "path": None,
                                "message": f"{reason}; the job's runner was lost {job.attempts} time(s), giving up"},
                    token=token)
        return False
    res = s.execute(update(Job).where(Job.id == job_id, Job.state == "running", Job.run_token == token).values(
        state="queued", run_token=None, stage="requeued", worker=None))
    s.commit()
    return res.rowcount == 1


def overdue(s: Session, *, engine: str, timeout_s: float) -> list[str]:
    """Running jobs of ``engine`` started more than ``timeout_s`` ago."""
    limit = utcnow() - timedelta(seconds=timeout_s)
    return list(s.scalars(select(Job.id).where(Job.engine == engine, Job.state == "running",
                                                Job.started_at < limit)))


def is_terminal(state: str) -> bool:
    return state in TERMINAL_STATES
