"""Request dependencies: settings, a DB session, the calling principal (Bearer key + rate limit)."""
from __future__ import annotations

from typing import Annotated, Iterator, Optional

from fastapi import Depends, Path, Query, Request
from fastapi.security import HTTPAuthorizationCredentials, HTTPBearer
from sqlalchemy.orm import Session
from starlette.concurrency import run_in_threadpool

from service import crud, security
from service.db import session_factory
from service.errors import Forbidden, RateLimited, Unauthorized
from service.settings import Settings

bearer = HTTPBearer(auto_error=False, description="an API key from `wallbuilder keys create`")


def get_settings_dep(request: Request) -> Settings:
    return request.app.state.settings


def get_db(request: Request) -> Iterator[Session]:
    """A session per request; routes commit what they change."""
    session = session_factory(request.app.state.settings.database_url)()
    try:
        yield session
    finally:
        session.close()


SettingsDep = Annotated[Settings, Depends(get_settings_dep)]
SessionDep = Annotated[Session, Depends(get_db)]


def _lookup_key(url: str, plain: str) -> security.Principal | None:
    with session_factory(url)() as s:
        return crud.principal_for_key(s, plain)


async def authenticate(request: Request) -> security.Principal:
    """The caller behind the ``Authorization: Bearer`` key (cached for ``KeyCache.ttl``), after
    the per-key rate limit. A cached key costs no thread hop; a miss reads the DB in the threadpool.
    """
    scheme, _, plain = (request.headers.get("authorization") or "").partition(" ")
    plain = plain.strip()
    if scheme.lower() != "bearer" or not plain:
        raise Unauthorized("send an API key as 'Authorization: Bearer <key>'", code="missing_api_key")
    state = request.app.state
    key_hash = security.hash_key(plain)
    principal = state.key_cache.get(key_hash)
    if principal is None:
        # an address that keeps sending wrong keys is refused before the database is asked
        client = request.client.host if request.client else "?"
        wait = state.auth_failures.wait(client)
        if wait > 0:
            raise RateLimited("too many failed authentications from this address; wait before trying again",
                              retry_after=wait, code="auth_rate_limited")
        principal = await run_in_threadpool(_lookup_key, state.settings.database_url, plain)
        if principal is None:
            state.auth_failures.take(client)
            if len(state.auth_failures) > 10_000:
                state.auth_failures.forget_full()
            raise Unauthorized("unknown or revoked API key", code="invalid_api_key")
        state.key_cache.put(key_hash, principal)
    wait = state.rate_limiter.take(principal.key_id)
    if wait > 0:
        raise RateLimited(f"rate limit of {state.settings.rate_limit_per_s:g} requests/s exceeded", retry_after=wait)
    return principal


async def current_principal(
    request: Request, creds: Annotated[HTTPAuthorizationCredentials | None, Depends(bearer)]
) -> security.Principal:
    """The dependency form of :func:`authenticate` (declares the Bearer scheme in OpenAPI)."""
    return await authenticate(request)


# for routes that call authenticate() themselves (the hot path): same scheme in OpenAPI
BEARER_OPENAPI = {"security": [{"HTTPBearer": []}]}


def admin_principal(principal: Annotated[security.Principal, Depends(current_principal)]) -> security.Principal:
    if not principal.admin:
        raise Forbidden("this needs an admin key (wallbuilder keys create --admin)", code="admin_required")
    return principal


PrincipalDep = Annotated[security.Principal, Depends(current_principal)]
AdminDep = Annotated[security.Principal, Depends(admin_principal)]


# Path and query parameters as the database can store them: no NUL (PostgreSQL text cannot hold
# one) and no longer than their column; a longer or NUL-bearing value is a 422 naming it.
NO_NUL = r"^[^\x00]+$"
IdPath = Annotated[str, Path(min_length=1, max_length=64, pattern=NO_NUL, description="an id")]
NamePath = Annotated[str, Path(min_length=1, max_length=200, pattern=NO_NUL)]
IdQuery = Annotated[Optional[str], Query(min_length=1, max_length=64, pattern=NO_NUL)]
