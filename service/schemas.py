"""The API's request and response bodies (pydantic v2): the HTTP contract of ``/v1``."""
from __future__ import annotations

from datetime import datetime, timezone
from typing import Any, Generic, Literal, Optional, TypeVar

from pydantic import BaseModel, ConfigDict, Field, field_serializer

JobState = Literal["queued", "running", "succeeded", "failed", "cancelled"]
JobKind = Literal["plan", "simulate"]
ResultPart = Literal["kind", "plan", "simulation", "renders", "worker"]
T = TypeVar("T")


def _utc(t: datetime | None) -> datetime | None:
    if t is not None and t.tzinfo is None:  # SQLite drops the zone; values are UTC
        return t.replace(tzinfo=timezone.utc)
    return t


class ErrorDetail(BaseModel):
    code: str = Field(description="machine-readable, stable snake_case code")
    message: str
    path: Optional[str] = Field(default=None, description="JSON path of the offending field, if any")


class ErrorBody(BaseModel):
    error: ErrorDetail


class ComponentHealth(BaseModel):
    ok: bool
    detail: str = ""


class Health(BaseModel):
    status: Literal["ok", "degraded"]
    version: str
    database: ComponentHealth
    engine: ComponentHealth
    pipeline: dict[str, bool] = Field(description="which pipeline stages this installation has")


class Page(BaseModel, Generic[T]):
    items: list[T]
    total: int
    limit: int
    offset: int
    next: Optional[str] = Field(default=None, description="URL of the next page, if any")


class _Out(BaseModel):
    model_config = ConfigDict(from_attributes=True)

    @field_serializer("created_at", "started_at", "finished_at", check_fields=False)
    def _ser_time(self, t: datetime | None) -> str | None:
        t = _utc(t)
        return None if t is None else t.isoformat()


class PlanOut(_Out):
    id: str
    name: str
    source_format: str
    filename: Optional[str] = None
    summary: dict[str, Any]
    warnings: list[str] = []
    created_at: datetime
    links: dict[str, str] = {}


class PlanDetail(PlanOut):
    document: dict[str, Any] = Field(description="the plan document as stored (its original units)")


class JobCreate(BaseModel):
    model_config = ConfigDict(extra="forbid")

    plan_id: str = Field(min_length=1, max_length=64, pattern=r"^[^\x00]+$")
    kind: JobKind = "plan"
    options: dict[str, Any] = Field(default_factory=dict, description=(
        "`plots` (bool, default true: PNG artifacts), `site` (bool, default true: pallets, stations, routes and "
        "the robot program, as `wallbuilder plan --site`); simulate jobs: also sim.run.SimOptions fields"))


class JobOut(_Out):
    id: str
    plan_id: str
    kind: JobKind
    state: JobState
    stage: Optional[str] = None
    progress: float = Field(ge=0.0, le=1.0)
    engine: str
    attempts: int
    created_at: datetime
    started_at: Optional[datetime] = None
    finished_at: Optional[datetime] = None
    error: Optional[ErrorDetail] = None
    links: dict[str, str] = {}


class ArtifactOut(_Out):
    name: str
    media_type: str
    size: int
    created_at: datetime
    links: dict[str, str] = {}


class JobResult(BaseModel):
    kind: JobKind
    plan: dict[str, Any] = Field(description="the `wallbuilder plan` output document")
    simulation: Optional[dict[str, Any]] = Field(default=None, description="simulate jobs: the simulation document")
    renders: Optional[dict[str, Any]] = Field(
        default=None, description="simulate jobs: the rendered frames (status, backend, frames with their bricks) "
                                  "or why there are none")


class KeyOut(_Out):
    id: str
    prefix: str = Field(description="the key's first characters, as shown to its owner")
    admin: bool
    created_at: datetime
    revoked_at: Optional[datetime] = None
    links: dict[str, str] = {}

    @field_serializer("revoked_at")
    def _ser_revoked(self, t: datetime | None) -> str | None:
        t = _utc(t)
        return None if t is None else t.isoformat()


class MaterialRecord(BaseModel):
    model_config = ConfigDict(extra="allow")

    id: str


PLAN_UPLOAD_OPENAPI: dict[str, Any] = {
    "requestBody": {
        "required": True,
        "content": {
            "application/json": {"schema": {"type": "object", "description": "a wall plan document (wallbuilder/plan@1)"}},
            "multipart/form-data": {
                "schema": {
                    "type": "object",
                    "required": ["file"],
                    "properties": {"file": {"type": "string", "format": "binary",
                                            "description": ".json, .dxf or .ifc plan file"},
                                   "options": {"type": "string",
                                               "description": "importer options as a JSON object: material_map, "
                                                              "defaults, site, wall_layer, thickness, height, ... "
                                                              "(docs/cad.md)"}},
                }
            },
        },
    }
}
