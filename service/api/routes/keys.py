"""``/v1/keys``: an admin key lists and revokes its tenant's API keys.

A revoked key stops working at once in this process (its cached principal is dropped) and
within :data:`service.security.REVOKE_DELAY_S` in other server processes (their key caches
expire). Operators revoke any tenant's key with ``wallbuilder keys revoke``.
"""
from __future__ import annotations

from fastapi import APIRouter, Request

from service import crud
from service.api.deps import AdminDep, IdPath, SessionDep
from service.schemas import ErrorBody, KeyOut

router = APIRouter(prefix="/keys", tags=["keys"])

ERRORS = {401: {"model": ErrorBody}, 403: {"model": ErrorBody}, 404: {"model": ErrorBody},
          422: {"model": ErrorBody}, 429: {"model": ErrorBody}}


def key_out(row) -> KeyOut:
    return KeyOut(id=row.id, prefix=row.prefix, admin=row.admin, created_at=row.created_at,
                  revoked_at=row.revoked_at, links={"revoke": f"/v1/keys/{row.id}/revoke"})


@router.get("", response_model=list[KeyOut], responses=ERRORS)
def list_keys(principal: AdminDep, s: SessionDep) -> list[KeyOut]:
    """The calling tenant's API keys, oldest first (never the keys themselves)."""
    return [key_out(k) for k, _ in crud.list_api_keys(s, tenant_id=principal.tenant_id)]


@router.post("/{key_id}/revoke", response_model=KeyOut, responses={**ERRORS, 409: {"model": ErrorBody}})
def revoke_key(key_id: IdPath, request: Request, principal: AdminDep, s: SessionDep) -> KeyOut:
    """Revoke one of the tenant's keys (by id or ``wb_xxxxxxx`` prefix); revoking a revoked key
    changes nothing. The calling key may revoke itself."""
    row = crud.revoke_api_key(s, key_id, tenant_id=principal.tenant_id)
    out = key_out(row)
    s.commit()
    request.app.state.key_cache.drop_key(out.id)
    return out
