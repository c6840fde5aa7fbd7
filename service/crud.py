"""Create, read, update and delete for tenants, keys, plans, jobs and artifacts.

Free of HTTP: functions take a :class:`sqlalchemy.orm.Session` and plain values, return model
rows and raise :mod:`service.errors` (``NotFound`` for unknown ids *and* other tenants' ids,
``Conflict``, ``InvalidRequest``). Every tenant-owned query filters on ``tenant_id``.
"""
from __future__ import annotations

import hashlib
import json
from typing import Any, Iterator, Sequence

from sqlalchemy import func, literal_column, select, update
from sqlalchemy.exc import IntegrityError
from sqlalchemy.orm import Session, undefer

from service import chunks, security
from service.errors import Conflict, InvalidRequest, NotFound, RateLimited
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


def list_api_keys(s: Session, tenant_name: str | None = None, *, tenant_id: str | None = None) -> list[tuple]:
    """``(ApiKey, tenant name)`` rows, oldest first, of one tenant (by name or id) or all."""
    q = select(ApiKey, Tenant.name).join(Tenant, Tenant.id == ApiKey.tenant_id).order_by(ApiKey.created_at, ApiKey.id)
    if tenant_name is not None:
        q = q.where(Tenant.name == tenant_name)
    if tenant_id is not None:
        q = q.where(ApiKey.tenant_id == tenant_id)
    return [tuple(r) for r in s.execute(q).all()]


def revoke_api_key(s: Session, ident: str, *, tenant_id: str | None = None) -> ApiKey:
    """Revoke the key whose id, shown prefix (``wb_xxxxxxx``) or plain text is ``ident`` (of ``tenant_id``
    only, if given). Revoking a revoked key is a no-op; an unknown or ambiguous one is an error."""
    conds = [ApiKey.tenant_id == tenant_id] if tenant_id is not None else []
    rows = s.scalars(select(ApiKey).where(ApiKey.id == ident, *conds)).all()
    if not rows and ident.startswith(security.KEY_PREFIX):  # the whole key, or its shown prefix
        by = ApiKey.key_hash == security.hash_key(ident) if len(ident) > 16 else ApiKey.prefix == ident
        rows = s.scalars(select(ApiKey).where(by, *conds)).all()
    if not rows:
        raise NotFound(f"no API key {ident!r}", code="key_not_found", path="key_id")
    if len(rows) > 1:
        raise Conflict(f"{len(rows)} keys start with {ident!r}; give the key's id", code="key_ambiguous")
    row = rows[0]
    if row.revoked_at is None:
        row.revoked_at = utcnow()
        s.flush()
    return row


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
    max_stored_bytes: int = 0,
) -> Plan:
    """A new plan row; with ``max_stored_bytes``, refused (``Conflict storage_quota_exceeded``)
    if it would take the tenant's stored bytes past that."""
    size = len(json.dumps(document, separators=(",", ":")))
    if max_stored_bytes:
        check_storage(s, tenant_id, max_stored_bytes, adding=size)
    plan = Plan(
        tenant_id=tenant_id,
        name=name,
        document=document,
        summary=summary,
        source_format=source_format,
        filename=filename,
        warnings=list(warnings),
        size_bytes=size,
    )
    s.add(plan)
    s.flush()
    return plan


def stored_bytes(s: Session, tenant_id: str) -> int:
    """What a tenant stores [B]: its plan documents, job results and artifacts."""
    total = 0
    for col, tcol in ((Plan.size_bytes, Plan.tenant_id), (Job.result_bytes, Job.tenant_id),
                      (Artifact.size, Artifact.tenant_id)):
        total += s.scalar(select(func.coalesce(func.sum(col), 0)).where(tcol == tenant_id)) or 0
    return int(total)


def check_storage(s: Session, tenant_id: str, limit: int, *, adding: int = 0) -> None:
    """``Conflict storage_quota_exceeded`` if the tenant stores ``limit`` bytes or more (or
    would, with ``adding`` more)."""
    used = stored_bytes(s, tenant_id)
    if used + adding > limit:
        raise Conflict(f"this tenant stores {used / 1e6:.1f} MB of plans, results and artifacts; with "
                       f"{adding / 1e6:.1f} MB more it would pass its quota of {limit / 1e6:.1f} MB: delete plans "
                       "(with their jobs) first", code="storage_quota_exceeded")


def stream_document(s: Session, tenant_id: str, plan_id: str, chunk: int = 1 << 20) -> tuple[Plan, Iterator[bytes]]:
    """A plan row (document not loaded) and its stored document's JSON in chunks: on SQLite
    read from the row piece by piece (incremental blob I/O), elsewhere fetched as one text."""
    from sqlalchemy import Text, cast

    plan = get_plan(s, tenant_id, plan_id)
    bind = s.get_bind()
    if bind.dialect.name != "sqlite":
        text = s.scalar(select(cast(Plan.document, Text)).where(Plan.id == plan.id)) or "{}"
        return plan, (text[i:i + chunk].encode() for i in range(0, len(text), chunk))
    rowid = s.scalar(select(literal_column("rowid")).select_from(Plan).where(Plan.id == plan.id))
    return plan, _sqlite_blob(bind, "plans", "document", rowid, chunk)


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
    max_active: int = 0,
    max_stored_bytes: int = 0,
) -> tuple[Job, bool]:
    """Write a ``queued`` job row (committed by the caller before queueing).

    With ``idempotency_key``: the same key and body return the existing job (``created`` is
    False); the same key with another body raises ``InvalidRequest`` (422). With ``max_active``,
    a tenant with that many queued or running jobs gets ``RateLimited`` (429 ``too_many_jobs``).
    """
    digest = request_hash({"plan_id": plan_id, "kind": kind, "options": options})
    if idempotency_key is not None:
        existing = _job_by_key(s, tenant_id, idempotency_key)
        if existing is not None:
            return _same_request(existing, digest), False
    if get_plan(s, tenant_id, plan_id).archived_at is not None:
        raise Conflict(f"plan {plan_id!r} is archived (deleted with its jobs kept); upload it again to run it",
                       code="plan_archived", path="plan_id")
    if max_stored_bytes:
        check_storage(s, tenant_id, max_stored_bytes)
    if max_active:
        active = s.scalar(select(func.count()).select_from(Job).where(
            Job.tenant_id == tenant_id, Job.state.in_(ACTIVE_STATES))) or 0
        if active >= max_active:
            raise RateLimited(f"this tenant already has {active} queued or running jobs (at most {max_active}); "
                              "wait for one to finish", retry_after=5.0, code="too_many_jobs")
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


RESULT_PARTS = ("kind", "plan", "simulation", "renders", "worker")


def get_result_text(s: Session, tenant_id: str, job_id: str, part: str | None = None) -> str:
    """A succeeded job's result (or one top-level ``part`` of it) as the JSON text the database
    holds, never parsed into Python objects (a result can be hundreds of MB: parsed, it takes
    several times that). The part is cut out by the database (SQLite ``json_extract``,
    PostgreSQL ``->``)."""
    from sqlalchemy import Text, cast, literal

    job = get_result_text_check(s, tenant_id, job_id)
    if part is None:
        col = cast(Job.result, Text)
    elif s.get_bind().dialect.name == "postgresql":
        col = cast(Job.result.op("->")(literal(part)), Text)
    else:  # SQLite: json_extract gives objects and arrays as JSON text (and strings bare)
        col = func.json_quote(func.json_extract(cast(Job.result, Text), literal(f"$.{part}")))
    text = s.scalar(select(col).where(Job.id == job.id))
    return text if text is not None else ("{}" if part is None else "null")


def stream_result(s: Session, tenant_id: str, job_id: str, part: str | None = None,
                  chunk: int = 1 << 20) -> Iterator[bytes]:
    """A succeeded job's result (or one top-level ``part``) as pieces of its stored JSON, read
    from its chunk rows one at a time (:mod:`service.chunks`, on every database): the API holds
    one chunk per client, never the document. A part is the byte range recorded when the
    result was stored (``jobs.result_parts``); an absent part is ``null``. A result stored
    before migration 0004 by an older worker is read from ``jobs.result`` whole
    (:func:`get_result_text`). Raises before the first piece for an unknown or unfinished job."""
    job = get_result_text_check(s, tenant_id, job_id)
    if job.result_parts is None:
        text = get_result_text(s, tenant_id, job_id, part)
        return (text[i:i + chunk].encode() for i in range(0, len(text), chunk))
    start, end = 0, None
    if part is not None:
        span = job.result_parts.get(part)
        if span is None:
            return iter([b"null"])
        start, end = int(span[0]), int(span[1])
    return chunks.read(s.get_bind(), job.id, chunks.RESULT, start, end)


def get_result_text_check(s: Session, tenant_id: str, job_id: str) -> Job:
    job = get_job(s, tenant_id, job_id)
    if job.state != "succeeded":
        raise Conflict(f"job {job_id!r} is {job.state}; its result exists once it has succeeded",
                       code="result_not_ready")
    return job


def get_result(s: Session, tenant_id: str, job_id: str) -> dict:
    """A succeeded job's result, parsed (for the batch runner; the API never parses one)."""
    return json.loads(b"".join(stream_result(s, tenant_id, job_id)) or b"{}")


def list_artifacts(s: Session, tenant_id: str, job_id: str) -> Sequence[Artifact]:
    job = get_job(s, tenant_id, job_id)
    return s.scalars(select(Artifact).where(Artifact.job_id == job.id).order_by(Artifact.name)).all()


def stream_artifact(s: Session, tenant_id: str, job_id: str, name: str,
                    chunk: int = 1 << 20) -> tuple[Artifact, Iterator[bytes]]:
    """An artifact's row (without its content loaded) and its content, read from its chunk rows
    one at a time (:mod:`service.chunks`); one stored before migration 0004 by an older worker
    is read from ``artifacts.content`` whole."""
    job = get_job(s, tenant_id, job_id)
    art = s.scalar(select(Artifact).where(Artifact.job_id == job.id, Artifact.name == name))
    if art is None:
        raise NotFound(f"job {job_id!r} has no artifact {name!r}", code="artifact_not_found", path="name")
    bind = s.get_bind()
    plan = chunks.layout(s, job.id, name)
    if not plan and art.size:
        content = s.scalar(select(Artifact.content).where(Artifact.id == art.id)) or b""
        return art, (content[i:i + chunk] for i in range(0, len(content), chunk))
    return art, chunks.read(bind, job.id, name, plan=plan)


def artifact_bytes(s: Session, tenant_id: str, job_id: str, name: str) -> bytes:
    """An artifact's whole content (for the batch runner's copies)."""
    return b"".join(stream_artifact(s, tenant_id, job_id, name)[1])


def _sqlite_blob(bind, table: str, column: str, rowid: int, chunk: int) -> Iterator[bytes]:
    """``table.column`` of row ``rowid`` read from SQLite in ``chunk``-byte pieces through its
    own raw connection (closed when the pieces are consumed or dropped)."""
    raw = bind.raw_connection()
    try:
        with raw.driver_connection.blobopen(table, column, rowid, readonly=True) as blob:
            while data := blob.read(chunk):
                yield data
    finally:
        raw.close()
