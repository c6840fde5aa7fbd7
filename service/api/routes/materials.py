"""``/v1/materials``: read the catalogue (any key); create, replace and delete entries (admin key).

Records are the catalogue's dataclasses (``kbts.catalog``) in SI units (m, kg, kg/m^3, s),
stored in the ``kbts.catalog.db`` tables.
"""
from __future__ import annotations

import dataclasses
import math
from enum import Enum
from typing import Any

from fastapi import APIRouter, Body, Request, Response
from pydantic import TypeAdapter, ValidationError
from sqlalchemy import select

from service.api.deps import AdminDep, PrincipalDep, SessionDep, IdPath
from service.errors import InvalidRequest, NotFound
from service.jobs.runner import optional_import
from service.schemas import ErrorBody, MaterialRecord

router = APIRouter(prefix="/materials", tags=["materials"])

ERRORS = {401: {"model": ErrorBody}, 404: {"model": ErrorBody}, 422: {"model": ErrorBody}, 429: {"model": ErrorBody}}


class Kind(str, Enum):
    bricks = "bricks"
    mortars = "mortars"
    pallets = "pallets"
    lintels = "lintels"
    rules = "rules"


def _tables() -> dict[str, tuple[type, type]]:
    catalog = optional_import("kbts.catalog", "the materials catalogue (kbts.catalog)")
    db = optional_import("kbts.catalog.db", "the catalogue database (kbts.catalog.db)")
    return {
        "bricks": (db.BrickRow, catalog.BrickType),
        "mortars": (db.MortarRow, catalog.MortarType),
        "pallets": (db.PalletRow, catalog.PalletType),
        "lintels": (db.LintelRow, catalog.LintelType),
        "rules": (db.RuleRow, catalog.TechnologyRule),
    }


def _columns(row_cls) -> list[str]:
    return [c.key for c in row_cls.__table__.columns]


def _record(row, row_cls) -> dict[str, Any]:
    return {c: getattr(row, c) for c in _columns(row_cls)}


def _validate(kind: str, item_id: str, body: dict[str, Any]) -> dict[str, Any]:
    """The body as a complete, typed record of ``kind`` (raises InvalidRequest with the field's path)."""
    row_cls, dc = _tables()[kind]
    if "id" in body and body["id"] != item_id:
        raise InvalidRequest(f"the body's id {body['id']!r} differs from the URL's {item_id!r}", code="id_mismatch",
                             path="id")
    data = {**body, "id": item_id}
    try:
        item = TypeAdapter(dc).validate_python(data, strict=False)
    except ValidationError as exc:
        err = exc.errors()[0]
        raise InvalidRequest(f"{err['msg']}", code="invalid_material",
                             path=".".join(str(p) for p in err["loc"]) or None) from None
    values = {f.name: getattr(item, f.name) for f in dataclasses.fields(dc)}
    if kind == "rules":
        values["parameters"] = dict(values["parameters"])
    for key, v in values.items():
        if isinstance(v, float) and (not math.isfinite(v) or v < 0):
            raise InvalidRequest(f"{key} must be a finite, non-negative number (SI units)", code="invalid_material",
                                 path=key)
        if isinstance(v, str):
            _check_text(row_cls, key, v)
    extra = set(body) - set(values)
    if extra:
        raise InvalidRequest(f"unknown field(s) {sorted(extra)} for {kind}", code="invalid_material",
                             path=sorted(extra)[0])
    return {k: v for k, v in values.items() if k in _columns(row_cls)}


def _check_text(row_cls, key: str, value: str) -> None:
    """A text field as its column can store it: no NUL, no longer than the column."""
    if "\x00" in value:
        raise InvalidRequest("text may not contain NUL (\\u0000) characters", code="invalid_material", path=key)
    col = row_cls.__table__.columns.get(key)
    limit = getattr(getattr(col, "type", None), "length", None)
    if limit is not None and len(value) > limit:
        raise InvalidRequest(f"{key} is {len(value)} characters long; at most {limit}", code="invalid_material",
                             path=key)


@router.get("", responses=ERRORS)
def materials_index(principal: PrincipalDep, s: SessionDep) -> dict[str, Any]:
    """How many entries of each kind, and where to list them."""
    out = {}
    for kind, (row_cls, _) in _tables().items():
        out[kind] = {"count": len(s.scalars(select(row_cls.id)).all()), "href": f"/v1/materials/{kind}"}
    return out


@router.get("/{kind}", response_model=list[MaterialRecord], responses=ERRORS)
def list_materials(kind: Kind, principal: PrincipalDep, s: SessionDep) -> list[dict[str, Any]]:
    row_cls, _ = _tables()[kind.value]
    return [_record(r, row_cls) for r in s.scalars(select(row_cls).order_by(row_cls.id))]


@router.get("/{kind}/{item_id}", response_model=MaterialRecord, responses=ERRORS)
def get_material(kind: Kind, item_id: IdPath, principal: PrincipalDep, s: SessionDep) -> dict[str, Any]:
    row_cls, _ = _tables()[kind.value]
    row = s.get(row_cls, item_id)
    if row is None:
        raise NotFound(f"no {kind.value[:-1]} {item_id!r} in the catalogue", code="material_not_found", path="item_id")
    return _record(row, row_cls)


@router.put("/{kind}/{item_id}", response_model=MaterialRecord,
            responses={**ERRORS, 403: {"model": ErrorBody}})
def put_material(kind: Kind, item_id: IdPath, principal: AdminDep, s: SessionDep, request: Request,
                 body: dict[str, Any] = Body(..., description="the full record, SI units")) -> dict[str, Any]:
    """Create or replace a catalogue entry (admin key)."""
    row_cls, dc = _tables()[kind.value]
    values = _validate(kind.value, item_id, body)
    if kind is Kind.rules:  # known parameter names and values, known brick / mortar ids
        rules = optional_import("kbts.catalog.rules", "technology rules (kbts.catalog.rules)")
        catalog = optional_import("kbts.catalog", "the materials catalogue (kbts.catalog)")
        rules.validate_rule(dc(**values), catalog.load_catalog(request.app.state.settings.database_url))
    row = s.merge(row_cls(**values))
    s.commit()
    return _record(row, row_cls)


@router.delete("/{kind}/{item_id}", status_code=204, responses={**ERRORS, 403: {"model": ErrorBody}})
def delete_material(kind: Kind, item_id: IdPath, principal: AdminDep, s: SessionDep) -> Response:
    """Remove a catalogue entry (admin key). Plans that use it fail their catalogue check."""
    row_cls, _ = _tables()[kind.value]
    row = s.get(row_cls, item_id)
    if row is None:
        raise NotFound(f"no {kind.value[:-1]} {item_id!r} in the catalogue", code="material_not_found", path="item_id")
    s.delete(row)
    s.commit()
    return Response(status_code=204)
