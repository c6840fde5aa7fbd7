"""``/v1/plans``: upload (JSON body or multipart ``file``), list, read, delete."""
from __future__ import annotations

import itertools
import logging

from typing import Annotated

from fastapi import APIRouter, Query, Request, Response
from fastapi.responses import StreamingResponse
from starlette.concurrency import run_in_threadpool
from starlette.datastructures import UploadFile
from starlette.formparsers import MultiPartException, MultiPartParser

from service import crud
from service.api import safejson, uploads
from service.api.deps import PrincipalDep, SessionDep, IdPath
from service.db import session_scope
from service.errors import InvalidRequest, UnsupportedMediaType
from service.ingest import Ingested, bulk_allocation, check_import_options, ingest_document, ingest_file
from service.models import Plan
from service.schemas import PLAN_UPLOAD_OPENAPI, ErrorBody, Page, PlanDetail, PlanOut

log = logging.getLogger(__name__)
router = APIRouter(prefix="/plans", tags=["plans"])

ERRORS = {401: {"model": ErrorBody}, 404: {"model": ErrorBody}, 422: {"model": ErrorBody}, 429: {"model": ErrorBody}}
MAX_FORM_FIELD = 64 * 1024  # [B] non-file multipart fields


def _openapi_body(media: str) -> dict:
    """PLAN_UPLOAD_OPENAPI's request body for one content type."""
    body = PLAN_UPLOAD_OPENAPI["requestBody"]
    return {"requestBody": {**body, "content": {media: body["content"][media]}}}


def plan_links(plan_id: str) -> dict[str, str]:
    return {"self": f"/v1/plans/{plan_id}", "jobs": f"/v1/jobs?plan_id={plan_id}"}


def plan_out(plan: Plan, detail: bool = False) -> PlanOut:
    cls = PlanDetail if detail else PlanOut
    data = {c: getattr(plan, c) for c in ("id", "name", "source_format", "filename", "summary", "warnings", "created_at")}
    if detail:
        data["document"] = plan.document
    return cls(**data, links=plan_links(plan.id))


async def _read_multipart(request: Request, limit: int) -> tuple[bytes, str, str, dict | None]:
    parser = MultiPartParser(request.headers, uploads.limited(request.stream(), limit), max_files=1, max_fields=8,
                             max_part_size=MAX_FORM_FIELD)
    try:
        form = await parser.parse()
    except MultiPartException as exc:
        raise InvalidRequest(f"malformed multipart body: {exc.message}", code="malformed_multipart", path="file") from None
    try:
        part = form.get("file")
        if not isinstance(part, UploadFile):
            raise InvalidRequest("the multipart body needs a file field named 'file'", code="missing_file", path="file")
        data = await part.read()
        options = form.get("options")
        if options is not None:
            if not isinstance(options, str):
                raise InvalidRequest("options is a form field holding a JSON object, not a file",
                                     code="invalid_options", path="options")
            options = safejson.loads(options, where="options", code="invalid_options")
            options = check_import_options(options)
        return data, uploads.safe_filename(part.filename), uploads.base_media_type(part.content_type), options
    finally:
        await form.close()


@router.post("", status_code=201, response_model=PlanOut, openapi_extra=_openapi_body("application/json"),
             responses={**ERRORS, 413: {"model": ErrorBody}, 415: {"model": ErrorBody}})
async def create_plan(request: Request, principal: PrincipalDep, response: Response) -> PlanOut:
    """Store a plan: a JSON body (the plan document). (A multipart upload, see ``POST
    /v1/plans/upload``, is accepted here too; the document describes it there only.)"""
    settings = request.app.state.settings
    limit = settings.upload_limit_bytes
    uploads.check_declared_length(request.headers.get("content-length"), limit)
    media = uploads.base_media_type(request.headers.get("content-type"))
    if media == "application/json" or media.endswith("+json"):
        body = await uploads.read_all(uploads.limited(request.stream(), limit))
        # parsing and validation (linear, ~1.4 s of CPU for a 20 MB plan) run off the event loop

        def parse_and_check() -> Ingested:
            with bulk_allocation():
                return ingest_document(uploads.parse_json_body(body), settings)

        ingested: Ingested = await run_in_threadpool(parse_and_check)
        filename = None
    elif media == "multipart/form-data":
        data, filename, declared, options = await _read_multipart(request, limit)
        suffix = uploads.suffix_of(filename)
        uploads.check_content(data, suffix, declared)
        ingested = await run_in_threadpool(ingest_file, data, filename, settings, options)
    else:
        raise UnsupportedMediaType("send the plan as application/json or multipart/form-data (field 'file')",
                                   code="unsupported_media_type")

    if await request.is_disconnected():  # the client gave up while we validated: store nothing
        log.info("plan upload abandoned by the client before it was stored")
        return Response(status_code=499)

    def store() -> PlanOut:
        with session_scope(settings.database_url) as s:
            plan = crud.create_plan(s, principal.tenant_id, document=ingested.document, name=ingested.name,
                                    summary=ingested.summary, source_format=ingested.source_format,
                                    filename=filename, warnings=ingested.warnings,
                                    max_stored_bytes=settings.tenant_max_bytes)
            return plan_out(plan)

    out = await run_in_threadpool(store)
    response.headers["Location"] = f"/v1/plans/{out.id}"
    return out


@router.get("", response_model=Page[PlanOut], responses=ERRORS)
def list_plans(
    request: Request,
    principal: PrincipalDep,
    s: SessionDep,
    limit: Annotated[int, Query(ge=1, le=200)] = 50,
    offset: Annotated[int, Query(ge=0, le=10**9)] = 0,
) -> Page[PlanOut]:
    rows, total = crud.list_plans(s, principal.tenant_id, limit=limit, offset=offset)
    nxt = f"/v1/plans?limit={limit}&offset={offset + limit}" if offset + limit < total else None
    return Page[PlanOut](items=[plan_out(p) for p in rows], total=total, limit=limit, offset=offset, next=nxt)


@router.get("/{plan_id}", response_model=PlanDetail, responses=ERRORS)
def get_plan(plan_id: IdPath, principal: PrincipalDep, s: SessionDep) -> Response:
    """The plan with its ``document`` as stored, streamed (a 20 MB plan is never parsed here)."""
    plan, chunks = crud.stream_document(s, principal.tenant_id, plan_id)
    head = plan_out(plan).model_dump_json()[:-1] + ',"document":'
    s.close()
    return StreamingResponse(itertools.chain([head.encode()], chunks, [b"}"]), media_type="application/json")


@router.delete("/{plan_id}", status_code=204, responses={**ERRORS, 409: {"model": ErrorBody}})
def delete_plan(plan_id: IdPath, principal: PrincipalDep, s: SessionDep) -> Response:
    """Delete a plan with its finished jobs and artifacts (409 while one of its jobs is queued or running)."""
    crud.delete_plan(s, principal.tenant_id, plan_id)
    s.commit()
    return Response(status_code=204)


# ---------------------------------------------------------------- the multipart upload
# One operation per request content type: OpenAPI generators mishandle a required body with
# two content types (openapi-python-client 0.29 emits `| Unset` without importing it,
# openapi-generators/openapi-python-client#1451), so JSON is ``plans-create_plan`` and the
# multipart upload ``plans-upload_plan``; both paths accept both, as before.
@router.post("/upload", status_code=201, response_model=PlanOut, openapi_extra=_openapi_body("multipart/form-data"),
             responses={**ERRORS, 413: {"model": ErrorBody}, 415: {"model": ErrorBody}})
async def upload_plan(request: Request, principal: PrincipalDep, response: Response) -> PlanOut:
    """Store a plan from a file: a multipart upload with field ``file`` (.json, .dxf, .ifc) and,
    optionally, field ``options``: a JSON object of importer options (``material_map``
    {pattern: brick id}, ``defaults``, ``site``, ``wall_layer``, ``thickness``, ``height``, ...
    see docs/cad.md)."""
    return await create_plan(request, principal, response)
