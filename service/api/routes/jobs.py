"""``/v1/jobs``: start (202 + Location, Idempotency-Key), read, list, cancel, events (SSE),
result, artifacts."""
from __future__ import annotations

import asyncio
import json
import time
from typing import Annotated, Optional

from fastapi import APIRouter, Header, Query, Request, Response
from fastapi.responses import StreamingResponse
from sqlalchemy import bindparam, select
from starlette.concurrency import run_in_threadpool

from service import crud
from service.api.deps import BEARER_OPENAPI, PrincipalDep, SessionDep, authenticate, IdPath, IdQuery, NamePath
from service.db import get_engine
from service.errors import InvalidRequest, NotAvailable, NotFound
from service.jobs.options import check_job_options
from service.jobs import store
from service.models import TERMINAL_STATES, Job
from service.schemas import ArtifactOut, ErrorBody, JobCreate, JobOut, JobResult, JobState, Page, ResultPart

router = APIRouter(prefix="/jobs", tags=["jobs"])

ERRORS = {401: {"model": ErrorBody}, 404: {"model": ErrorBody}, 422: {"model": ErrorBody}, 429: {"model": ErrorBody}}
EVENT_POLL_S = 0.25  # [s] how often the event stream looks at the job row
EVENT_KEEPALIVE_S = 15.0  # [s] comment line to keep proxies from closing an idle stream
EVENT_MAX_S = 3600.0  # [s] a stream ends after this long; the client reconnects

JOB_FIELDS = ("id", "plan_id", "kind", "state", "stage", "progress", "engine", "attempts", "created_at",
              "started_at", "finished_at", "error")


def job_links(job_id: str, plan_id: str) -> dict[str, str]:
    base = f"/v1/jobs/{job_id}"
    return {"self": base, "plan": f"/v1/plans/{plan_id}", "events": f"{base}/events", "result": f"{base}/result",
            "artifacts": f"{base}/artifacts", "cancel": f"{base}/cancel"}


def job_out(job) -> JobOut:
    data = {f: getattr(job, f) for f in JOB_FIELDS}
    return JobOut(**data, links=job_links(job.id, job.plan_id))


@router.post("", status_code=202, response_model=JobOut,
             responses={**ERRORS, 503: {"model": ErrorBody}})
def create_job(
    body: JobCreate,
    request: Request,
    response: Response,
    principal: PrincipalDep,
    s: SessionDep,
    idempotency_key: Annotated[Optional[str], Header(alias="Idempotency-Key", min_length=1, max_length=255)] = None,
) -> JobOut:
    """Queue a job. The row is committed before the engine hears of it; the same
    ``Idempotency-Key`` with the same body returns the same job."""
    engine = request.app.state.engine
    check_job_options(body.kind, body.options)  # 422 naming the option, before any row exists
    job, created = crud.create_job(s, principal.tenant_id, plan_id=body.plan_id, kind=body.kind,
                                   options=body.options, engine=engine.name, idempotency_key=idempotency_key,
                                   max_active=request.app.state.settings.tenant_max_active_jobs,
                                   max_stored_bytes=request.app.state.settings.tenant_max_bytes)
    s.commit()
    if created:
        try:
            engine.submit(job.id)
        except Exception as exc:
            store.fail_active(s, job.id, {"code": "engine_unavailable", "path": None,
                                          "message": f"the job engine could not queue the job: {type(exc).__name__}"})
            raise NotAvailable("the job engine is not reachable; try again later", code="engine_unavailable") from exc
    response.headers["Location"] = f"/v1/jobs/{job.id}"
    return job_out(job)


@router.get("", response_model=Page[JobOut], responses=ERRORS)
def list_jobs(
    principal: PrincipalDep,
    s: SessionDep,
    state: Optional[JobState] = None,
    plan_id: IdQuery = None,
    limit: Annotated[int, Query(ge=1, le=200)] = 50,
    offset: Annotated[int, Query(ge=0, le=10**9)] = 0,
) -> Page[JobOut]:
    rows, total = crud.list_jobs(s, principal.tenant_id, state=state, plan_id=plan_id, limit=limit, offset=offset)
    nxt = None
    if offset + limit < total:
        extra = (f"&state={state}" if state else "") + (f"&plan_id={plan_id}" if plan_id else "")
        nxt = f"/v1/jobs?limit={limit}&offset={offset + limit}{extra}"
    return Page[JobOut](items=[job_out(j) for j in rows], total=total, limit=limit, offset=offset, next=nxt)


@router.get("/{job_id}", response_model=JobOut, responses=ERRORS, openapi_extra=BEARER_OPENAPI)
async def get_job(job_id: IdPath, request: Request) -> Response:
    """The job's state, stage and progress (the hot path: no dependency tree, one indexed read
    in the threadpool, one serialisation)."""
    principal = await authenticate(request)
    url = request.app.state.settings.database_url
    if url.startswith("sqlite"):
        # one primary-key read of a local WAL file (~20 us) costs less than the thread hop
        # (~100 us of CPU); a networked database is read in the threadpool
        body = _snapshot_json(url, principal.tenant_id, job_id)
    else:
        body = await run_in_threadpool(_snapshot_json, url, principal.tenant_id, job_id)
    if body is None:
        raise NotFound(f"no job {job_id!r}", code="job_not_found", path="job_id")
    return Response(body, media_type="application/json")


@router.post("/{job_id}/cancel", response_model=JobOut, responses={**ERRORS, 409: {"model": ErrorBody}})
def cancel_job(job_id: IdPath, principal: PrincipalDep, s: SessionDep) -> JobOut:
    """Cancel: a queued job at once, a running one at its next check (between stages and bricks)."""
    job = crud.cancel_job(s, principal.tenant_id, job_id)
    s.commit()
    return job_out(job)


_SNAPSHOT = select(*[getattr(Job, f) for f in JOB_FIELDS]).where(
    Job.id == bindparam("job_id"), Job.tenant_id == bindparam("tenant_id"))


def _snapshot_row(url: str, tenant_id: str, job_id: str):
    with get_engine(url).connect() as conn:
        return conn.execute(_SNAPSHOT, {"job_id": job_id, "tenant_id": tenant_id}).first()


def _snapshot_json(url: str, tenant_id: str, job_id: str) -> bytes | None:
    row = _snapshot_row(url, tenant_id, job_id)
    return None if row is None else job_out(row).model_dump_json().encode()


def _snapshot(url: str, tenant_id: str, job_id: str) -> dict | None:
    row = _snapshot_row(url, tenant_id, job_id)
    return None if row is None else job_out(row).model_dump(mode="json")


@router.get("/{job_id}/events", responses={**ERRORS, 200: {"content": {"text/event-stream": {}},
                                                           "description": "server-sent events"}},
            response_class=StreamingResponse)
async def job_events(job_id: IdPath, request: Request, principal: PrincipalDep) -> StreamingResponse:
    """Server-sent events: ``event: job`` with the job's JSON whenever its state, stage or
    progress changes; the stream ends with ``event: end`` once the job is finished."""
    url = request.app.state.settings.database_url
    first = await run_in_threadpool(_snapshot, url, principal.tenant_id, job_id)
    if first is None:
        raise NotFound(f"no job {job_id!r}", code="job_not_found", path="job_id")

    async def stream():
        snap, seq, last_key = first, 0, None
        started = last_sent = time.monotonic()
        while True:
            key = (snap["state"], snap["stage"], snap["progress"])
            if key != last_key:
                seq += 1
                yield f"id: {seq}\nevent: job\ndata: {json.dumps(snap)}\n\n"
                last_key, last_sent = key, time.monotonic()
            if snap["state"] in TERMINAL_STATES:
                yield f"event: end\ndata: {json.dumps({'state': snap['state']})}\n\n"
                return
            if time.monotonic() - last_sent > EVENT_KEEPALIVE_S:
                yield ": keep-alive\n\n"
                last_sent = time.monotonic()
            if time.monotonic() - started > EVENT_MAX_S or await request.is_disconnected():
                return
            await asyncio.sleep(EVENT_POLL_S)
            snap = await run_in_threadpool(_snapshot, url, principal.tenant_id, job_id) or snap

    return StreamingResponse(stream(), media_type="text/event-stream",
                             headers={"Cache-Control": "no-cache", "X-Accel-Buffering": "no"})


RESULT_CHUNK = 1 << 20  # [B] of result JSON per streamed chunk


@router.get("/{job_id}/result", response_model=JobResult, responses={**ERRORS, 409: {"model": ErrorBody}})
def job_result(job_id: IdPath, principal: PrincipalDep, s: SessionDep,
               part: Annotated[Optional[ResultPart], Query(description=(
                   "only this top-level field of the result, as its own JSON document"))] = None) -> Response:
    """The job's output: ``plan`` (the ``wallbuilder plan`` document) and, for simulate jobs,
    ``simulation`` and ``renders``; ``worker`` says which process ran it. 409 until the job
    has succeeded. Streamed as stored (a big result is never parsed in the API process);
    ``?part=plan`` (``simulation``, ``renders``, ...) returns that field alone."""
    chunks = crud.stream_result(s, principal.tenant_id, job_id, part, chunk=RESULT_CHUNK)
    s.close()  # what is read is ours (or has its own connection): free the session's
    return StreamingResponse(chunks, media_type="application/json")


def _artifact_out(job_id: str, a) -> ArtifactOut:
    return ArtifactOut(name=a.name, media_type=a.media_type, size=a.size, created_at=a.created_at,
                       links={"self": f"/v1/jobs/{job_id}/artifacts/{a.name}"})


@router.get("/{job_id}/artifacts", response_model=list[ArtifactOut], responses=ERRORS)
def list_artifacts(job_id: IdPath, principal: PrincipalDep, s: SessionDep) -> list[ArtifactOut]:
    return [_artifact_out(job_id, a) for a in crud.list_artifacts(s, principal.tenant_id, job_id)]


@router.get("/{job_id}/artifacts/{name}", responses={**ERRORS, 200: {
    "content": {"application/octet-stream": {}, "image/png": {}, "text/csv": {}, "application/json": {}},
    "description": "the file"}}, response_class=Response)
def get_artifact(job_id: IdPath, name: NamePath, principal: PrincipalDep, s: SessionDep) -> Response:
    a, chunks = crud.stream_artifact(s, principal.tenant_id, job_id, name)
    headers = {"Content-Disposition": f'attachment; filename="{a.name}"', "Content-Length": str(a.size)}
    media_type = a.media_type
    s.close()
    return StreamingResponse(chunks, media_type=media_type, headers=headers)
