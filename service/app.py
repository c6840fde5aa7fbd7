"""The FastAPI application: ``create_app(settings)``.

Routes live in ``service/api/routes/<resource>.py`` under ``/v1``; domain errors
(:mod:`service.errors`, and every ``WallbuilderError`` from the layers below) become
``{"error": {"code", "message", "path"}}`` with their status; an unexpected exception is
logged and answered with a plain 500 body (never a traceback).
"""
from __future__ import annotations

import logging
from contextlib import asynccontextmanager

from fastapi import APIRouter, FastAPI, Request
from fastapi.routing import APIRoute
from fastapi.exceptions import RequestValidationError
from fastapi.responses import JSONResponse
from starlette.exceptions import HTTPException as StarletteHTTPException

from motion.errors import WallbuilderError
from service import __version__
from service.api.safejson import ClientJSONError, SafeJSONRoute
from service.api.routes import health, jobs, keys, materials, plans
from service.errors import RateLimited, Unauthorized, http_status
from service.security import KeyCache, TokenBucket
from service.settings import Settings, get_settings

log = logging.getLogger(__name__)

HTTP_CODES = {400: "bad_request", 401: "unauthorized", 403: "forbidden", 404: "not_found",
              405: "method_not_allowed", 406: "not_acceptable", 413: "payload_too_large",
              415: "unsupported_media_type", 422: "validation_error", 429: "rate_limited"}


def error_body(code: str, message: str, path: str | None = None) -> dict:
    return {"error": {"code": code, "message": message, "path": path}}


def _loc_path(loc: tuple) -> str | None:
    """A pydantic error location as a JSON path: ('body', 'walls', 2, 'width') -> walls[2].width."""
    parts = list(loc)
    prefix = ""
    if parts and parts[0] in ("body",):
        parts = parts[1:]
    elif parts and parts[0] in ("query", "path", "header", "cookie"):
        prefix, parts = f"{parts[0]}:", parts[1:]
    out = ""
    for p in parts:
        out += f"[{p}]" if isinstance(p, int) else (f".{p}" if out else str(p))
    return (prefix + out) if (prefix or out) else None


def install_error_handlers(app: FastAPI) -> None:
    @app.exception_handler(WallbuilderError)
    async def _domain(request: Request, exc: WallbuilderError) -> JSONResponse:
        headers = {}
        if isinstance(exc, RateLimited):
            headers["Retry-After"] = str(max(1, round(exc.retry_after)))
        elif isinstance(exc, Unauthorized):
            headers["WWW-Authenticate"] = "Bearer"
        return JSONResponse(error_body(exc.code, exc.message, exc.path), status_code=http_status(exc), headers=headers)

    @app.exception_handler(RequestValidationError)
    async def _validation(request: Request, exc: RequestValidationError) -> JSONResponse:
        errs = exc.errors()
        first = errs[0] if errs else {"loc": (), "msg": "invalid request", "type": "invalid"}
        code = "malformed_json" if first.get("type") == "json_invalid" else "validation_error"
        msg = str(first.get("msg", "invalid request"))
        if len(errs) > 1:
            msg += f" (and {len(errs) - 1} more error(s))"
        return JSONResponse(error_body(code, msg, _loc_path(tuple(first.get("loc", ())))), status_code=422)

    @app.exception_handler(StarletteHTTPException)
    async def _http(request: Request, exc: StarletteHTTPException) -> JSONResponse:
        if isinstance(exc, ClientJSONError):  # a JSON body refused by safejson.loads
            e = exc.error
            return JSONResponse(error_body(e.code, e.message, e.path), status_code=http_status(e))
        if exc.status_code == 400:  # FastAPI's "error parsing the body" (not UTF-8, not JSON)
            return JSONResponse(error_body("malformed_body", f"the request body could not be parsed: {exc.detail}",
                                           "$"), status_code=422)
        code = HTTP_CODES.get(exc.status_code, f"http_{exc.status_code}")
        return JSONResponse(error_body(code, str(exc.detail)), status_code=exc.status_code,
                            headers=getattr(exc, "headers", None))

    @app.exception_handler(Exception)
    async def _bug(request: Request, exc: Exception) -> JSONResponse:
        log.error("unhandled error on %s %s", request.method, request.url.path, exc_info=exc)
        return JSONResponse(error_body("internal_error", "internal server error; the incident is logged"),
                            status_code=500)


def operation_id(route: APIRoute) -> str:
    """OpenAPI operation ids ``resource-action`` (``plans-create_plan``, ``jobs-job_result``):
    the first tag and the endpoint's name, as the full-stack FastAPI template does, so that
    generated clients read well (``api/plans/create_plan.py``, ``jobsJobResult``)."""
    return f"{route.tags[0]}-{route.name}" if route.tags else route.name


def create_app(settings: Settings | None = None, *, start_engine: bool = True) -> FastAPI:
    """The application. ``start_engine=False`` (tests of the HTTP layer alone) queues nothing
    to a pool: jobs stay ``queued`` until something runs them."""
    settings = settings or get_settings()

    @asynccontextmanager
    async def lifespan(app: FastAPI):
        from service.jobs import Supervisor, make_engine

        engine = make_engine(settings) if start_engine else _NullEngine()
        engine.start()
        app.state.engine = engine
        supervisor = Supervisor(engine, settings) if start_engine else None
        if supervisor is not None:
            supervisor.start()
        try:
            yield
        finally:
            if supervisor is not None:
                supervisor.stop()
            engine.shutdown()

    app = FastAPI(
        title="Wallbuilder",
        version=__version__,
        description="Wall plans to brick layouts, robot programs and simulated builds.",
        lifespan=lifespan,
        generate_unique_id_function=operation_id,
        openapi_url="/openapi.json",
        docs_url="/docs",
        # FastAPI's native OpenTelemetry costs ~100 us a request even with no-op providers;
        # on only when asked for (WALLBUILDER_TELEMETRY=1), with the global providers.
        telemetry=None if settings.telemetry else {"tracing": False, "metrics": False, "logs": False,
                                                     "operation_spans": False},
    )
    app.state.settings = settings
    app.state.engine = None
    app.state.key_cache = KeyCache()
    app.state.rate_limiter = TokenBucket(settings.rate_limit_per_s, settings.rate_limit_burst)
    app.state.auth_failures = TokenBucket(settings.auth_fail_per_s, settings.auth_fail_burst)
    install_error_handlers(app)
    for module in (jobs, plans, materials, keys, health):  # the hot GET /v1/jobs/{id} matches first
        add_routes(app, module.router, "/v1")
    from service.api.routes import metrics

    metrics.install(app)  # GET /metrics (Prometheus) and its request counter
    from service.console import mount_console

    mount_console(app)
    return app


def add_routes(app: FastAPI, router: APIRouter, prefix: str) -> None:
    """Add a resource router's routes to the app itself, flat.

    ``include_router`` in this FastAPI keeps each router as a nested, lazily matched branch,
    which costs tens of microseconds of route matching per request; flat routes are matched
    directly. Same paths, same OpenAPI.
    """
    for r in router.routes:
        if not isinstance(r, APIRoute):
            raise TypeError(f"unexpected route type {type(r).__name__}")
        app.router.add_api_route(
            prefix + r.path, r.endpoint, methods=sorted(r.methods), name=r.name, response_model=r.response_model,
            status_code=r.status_code, tags=r.tags, summary=r.summary, description=r.description,
            responses=r.responses, response_class=r.response_class, openapi_extra=r.openapi_extra,
            response_description=r.response_description, include_in_schema=r.include_in_schema,
            route_class_override=SafeJSONRoute,
        )


class _NullEngine:
    """An engine that runs nothing (HTTP-only tests); ``submitted`` records what was asked."""

    name = "local"

    def __init__(self) -> None:
        self.submitted: list[str] = []

    def start(self) -> None:
        pass

    def submit(self, job_id: str) -> None:
        self.submitted.append(job_id)

    def ping(self) -> bool:
        return True

    def shutdown(self, timeout: float = 5.0) -> None:
        pass
