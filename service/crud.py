"""Create, read, update and delete for tenants, keys, plans, jobs and artifacts.

Free of HTTP: functions take a :class:`sqlalchemy.orm.Session` and plain values, return model
rows and raise :mod:`service.errors` (``NotFound`` for unknown ids *and* other tenants' ids,
``Conflict``, ``InvalidRequest``). Every tenant-owned query filters on ``tenant_id``.
"""
from __future__ import annotations

import hashlib
import json
from typing import Any, Sequence

from sqlalchemy import func, select, update
from sqlalchemy.exc import IntegrityError
from sqlalchemy.orm import Session, undefer

from service import security
from service.errors import Conflict, InvalidRequest, NotFound
from service.models import TERMINAL_STATES, ApiKey, Artifact, Job, Plan, Tenant, utcnow

ACTIVE_STATES = ("queued", "running")


# --- tenants and keys -------------------------------------------------------------------

def get_or_create_tenant(s: Session, name: str) -> Tenant:
    tenant = s.scalar(select(Tenant).where(Tenant.name == name))
    if tenant is None:
        tenant = Tenant(name=name)
        s.add(tenant)
        s.flush()
    return tenant


def create_api_key(s: Session, tenant_name: str, *, admin: bool = False) -> tuple[ApiKey, str]:
    """A new key for ``tenant_name`` (created if needed). Returns the row and the plain key."""
    tenant = get_or_create_tenant(s, tenant_name)
    plain = security.generate_key()
    row = ApiKey(tenant_id=tenant.id, key_hash=security.hash_key(plain), prefix=plain[:10], admin=admin)
    s.add(row)
    s.flush()
    return row, plain


def principal_for_key(s: Session, plain: str) -> security.Principal | None:
    """The caller behind a plain key, or ``None`` for an unknown or revoked key."""
    row = s.execute(
        select(ApiKey.id, ApiKey.tenant_id, ApiKey.admin).where(
            ApiKey.key_hash == security.hash_key(plain), ApiKey.revoked_at.is_(None)
        )
    ).first()
    return None if row is None else security.Principal(key_id=row.id, tenant_id=row.tenant_id, admin=row.admin)


# --- plans ------------------------------------------------------------------------------

def create_plan(
    s: Session,
    tenant_id: str,
    *,
    document: dict,
    name: str,
    summary: dict,
    source_format: str,
    filename: str | None,
    warnings: list[str],
) -> Plan:
    plan = Plan(
        tenant_id=tenant_id,
        name=name,
        document=document,
        summary=summary,
        source_format=source_format,
        filename=filename,
        warnings=list(warnings),
    )
    s.add(plan)
    s.flush()
    return plan


def get_plan(s: Session, tenant_id: str, plan_id: str, *, with_document: bool = False) -> Plan:
    q = select(Plan).where(Plan.id == plan_id, Plan.tenant_id == tenant_id)
    if with_document:
        q = q.options(undefer(Plan.document))
    plan = s.scalar(q)
    if plan is None:
        raise NotFound(f"no plan {plan_id!r}", code="plan_not_found", path="plan_id")
    return plan


def list_plans(s: Session, tenant_id: str, *, limit: int, offset: int,
               archived: bool = False) -> tuple[Sequence[Plan], int]:
    """The tenant's plans, newest first: the live ones, or (``archived``) the archived ones."""
    where = (Plan.tenant_id == tenant_id,
             Plan.archived_at.is_not(None) if archived else Plan.archived_at.is_(None))
    total = s.scalar(select(func.count()).select_from(Plan).where(*where)) or 0
    rows = s.scalars(
        select(Plan).where(*where).order_by(Plan.created_at.desc(), Plan.id).limit(limit).offset(offset)
    ).all()
    return rows, total


def plan_usage(s: Session, plan_id: str) -> dict[str, int]:
    """What a plan's deletion concerns: its jobs, those with a result (succeeded), their artifacts."""
    jobs = s.scalar(select(func.count()).select_from(Job).where(Job.plan_id == plan_id)) or 0
    results = s.scalar(select(func.count()).select_from(Job).where(
        Job.plan_id == plan_id, Job.state == "succeeded")) or 0
    artifacts = s.scalar(select(func.count()).select_from(Artifact).where(
        Artifact.job_id.in_(select(Job.id).where(Job.plan_id == plan_id)))) or 0
    return {"jobs": jobs, "results": results, "artifacts": artifacts}


def delete_plan(s: Session, tenant_id: str, plan_id: str) -> dict[str, Any]:
    """Delete a plan, or archive it when it has jobs.

    A plan without jobs is deleted. A plan with (finished) jobs is archived: hidden from
    :func:`list_plans`, no new jobs, but it and its jobs, results and artifacts stay readable,
    so job links keep working. Returns ``{"outcome": "deleted" | "archived", "jobs",
    "results", "artifacts"}`` (the counts kept). Raises ``Conflict`` (``plan_in_use``) while a
    job of the plan is queued or running.
    """
    plan = get_plan(s, tenant_id, plan_id)
    active = s.scalar(
        select(func.count()).select_from(Job).where(Job.plan_id == plan.id, Job.state.in_(ACTIVE_STATES))
    )
    if active:
        raise Conflict(f"plan {plan_id!r} has {active} queued or running job(s); cancel them first",
                       code="plan_in_use")
    usage = plan_usage(s, plan.id)
    if usage["jobs"]:
        if plan.archived_at is None:
            plan.archived_at = utcnow()
        s.flush()
        return {"outcome": "archived", **usage}
    s.delete(plan)
    s.flush()
    return {"outcome": "deleted", **usage}


# --- jobs -------------------------------------------------------------------------------

def request_hash(body: dict[str, Any]) -> str:
    """sha256 of the canonical JSON of a job request (for Idempotency-Key comparison)."""
    return hashlib.sha256(json.dumps(body, sort_keys=True, separators=(",", ":")).encode()).hexdigest()


def create_job(
    s: Session,
    tenant_id: str,
    *,
    plan_id: str,
    kind: str,
    options: dict,
    engine: str,
    idempotency_key: str | None = None,
) -> tuple[Job, bool]:
    """Write a ``queued`` job row (committed by the caller before queueing).

    With ``idempotency_key``: the same key and body return the existing job (``created`` is
    False); the same key with another body raises ``InvalidRequest`` (422).
    """
    digest = request_hash({"plan_id": plan_id, "kind": kind, "options": options})
    if idempotency_key is not None:
        existing = _job_by_key(s, tenant_id, idempotency_key)
        if existing is not None:
            return _same_request(existing, digest), False
    if get_plan(s, tenant_id, plan_id).archived_at is not None:
        raise Conflict(f"plan {plan_id!r} is archived (deleted with its jobs kept); upload it again to run it",
                       code="plan_archived", path="plan_id")
    job = Job(
        tenant_id=tenant_id,
        plan_id=plan_id,
        kind=kind,
        options=options,
        engine=engine,
        state="queued",
        idempotency_key=idempotency_key,
        request_hash=digest,
    )
    if idempotency_key is None:
        s.add(job)
        s.flush()
        return job, True
    try:
        with s.begin_nested():
            s.add(job)
            s.flush()
    except IntegrityError:  # a concurrent request with the same key won the race
        existing = _job_by_key(s, tenant_id, idempotency_key)
        if existing is None:
            raise
        return _same_request(existing, digest), False
    return job, True


def _job_by_key(s: Session, tenant_id: str, key: str) -> Job | None:
    return s.scalar(select(Job).where(Job.tenant_id == tenant_id, Job.idempotency_key == key))


def _same_request(job: Job, digest: str) -> Job:
    if job.request_hash != digest:
        raise InvalidRequest(
            "this Idempotency-Key was already used with a different request body",
            code="idempotency_key_reused",
            path="Idempotency-Key",
        )
    return job


def get_job(s: Session, tenant_id: str, job_id: str, *, with_result: bool = False) -> Job:
    q = select(Job).where(Job.id == job_id, Job.tenant_id == tenant_id)
    if with_result:
        q = q.options(undefer(Job.result))
    job = s.scalar(q)
    if job is None:
        raise NotFound(f"no job {job_id!r}", code="job_not_found", path="job_id")
    return job


def list_jobs(
    s: Session, tenant_id: str, *, state: str | None, plan_id: str | None, limit: int, offset: int
) -> tuple[Sequence[Job], int]:
    conds = [Job.tenant_id == tenant_id]
    if state is not None:
        conds.append(Job.state == state)
    if plan_id is not None:
        conds.append(Job.plan_id == plan_id)
    total = s.scalar(select(func.count()).select_from(Job).where(*conds)) or 0
    rows = s.scalars(
        select(Job).where(*conds).order_by(Job.created_at.desc(), Job.id).limit(limit).offset(offset)
    ).all()
    return rows, total


def cancel_job(s: Session, tenant_id: str, job_id: str) -> Job:
    """Cancel a job: a queued one at once, a running one at its next cancellation check."""
    job = get_job(s, tenant_id, job_id)
    if job.state in TERMINAL_STATES:
        raise Conflict(f"job {job_id!r} already {job.state}", code="job_finished")
    now = utcnow()
    s.execute(
        update(Job)
        .where(Job.id == job.id, Job.state == "queued")
        .values(state="cancelled", finished_at=now, cancel_requested=True, stage="cancelled",
                error={"code": "cancelled", "message": "cancelled before it started", "path": None})
    )
    s.execute(update(Job).where(Job.id == job.id, Job.state == "running").values(cancel_requested=True))
    s.flush()
    s.refresh(job)
    return job


def get_result(s: Session, tenant_id: str, job_id: str) -> dict:
    job = get_job(s, tenant_id, job_id, with_result=True)
    if job.state != "succeeded":
        raise Conflict(f"job {job_id!r} is {job.state}; its result exists once it has succeeded",
                       code="result_not_ready")
    return job.result or {}


def list_artifacts(s: Session, tenant_id: str, job_id: str) -> Sequence[Artifact]:
    job = get_job(s, tenant_id, job_id)
    return s.scalars(select(Artifact).where(Artifact.job_id == job.id).order_by(Artifact.name)).all()


def get_artifact(s: Session, tenant_id: str, job_id: str, name: str) -> Artifact:
    job = get_job(s, tenant_id, job_id)
    art = s.scalar(
        select(Artifact).options(undefer(Artifact.content)).where(Artifact.job_id == job.id, Artifact.name == name)
    )
    if art is None:
        raise NotFound(f"job {job_id!r} has no artifact {name!r}", code="artifact_not_found", path="name")
    return art
