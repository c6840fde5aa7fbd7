"""The service's tables: tenants, API keys, plans, jobs, artifacts (SQLAlchemy 2.0).

Every plan, job and artifact carries ``tenant_id``; every query filters on it (``service.crud``);
a job's stored chunks (``job_chunks``) are read only through their job.
The materials catalogue has its own tables on ``kbts.catalog.db``'s metadata; Alembic
(``service/migrations``) manages both.
"""
from __future__ import annotations

import uuid
from datetime import datetime, timezone
from typing import Any, Optional

from sqlalchemy import (
    JSON,
    BigInteger,
    Boolean,
    DateTime,
    Float,
    ForeignKey,
    Index,
    Integer,
    LargeBinary,
    String,
    UniqueConstraint,
)
from sqlalchemy.orm import DeclarativeBase, Mapped, deferred, mapped_column

JOB_STATES = ("queued", "running", "succeeded", "failed", "cancelled")
TERMINAL_STATES = ("succeeded", "failed", "cancelled")
JOB_KINDS = ("plan", "simulate")


def utcnow() -> datetime:
    return datetime.now(timezone.utc)


def new_id() -> str:
    return uuid.uuid4().hex


class Base(DeclarativeBase):
    type_annotation_map = {dict[str, Any]: JSON, datetime: DateTime(timezone=True)}


class Tenant(Base):
    __tablename__ = "tenants"

    id: Mapped[str] = mapped_column(String(32), primary_key=True, default=new_id)
    name: Mapped[str] = mapped_column(String(200), unique=True)
    created_at: Mapped[datetime] = mapped_column(default=utcnow)


class ApiKey(Base):
    """An API key, stored as the sha256 of a 256-bit random secret (never the key itself)."""

    __tablename__ = "api_keys"

    id: Mapped[str] = mapped_column(String(32), primary_key=True, default=new_id)
    tenant_id: Mapped[str] = mapped_column(ForeignKey("tenants.id", ondelete="CASCADE"), index=True)
    key_hash: Mapped[str] = mapped_column(String(64), unique=True)
    prefix: Mapped[str] = mapped_column(String(16))
    admin: Mapped[bool] = mapped_column(Boolean, default=False)
    created_at: Mapped[datetime] = mapped_column(default=utcnow)
    revoked_at: Mapped[Optional[datetime]] = mapped_column(default=None)


class Plan(Base):
    __tablename__ = "plans"

    id: Mapped[str] = mapped_column(String(32), primary_key=True, default=new_id)
    tenant_id: Mapped[str] = mapped_column(ForeignKey("tenants.id", ondelete="CASCADE"))
    name: Mapped[str] = mapped_column(String(200))
    source_format: Mapped[str] = mapped_column(String(16))
    filename: Mapped[Optional[str]] = mapped_column(String(255), default=None)
    document: Mapped[dict[str, Any]] = deferred(mapped_column(JSON))
    summary: Mapped[dict[str, Any]] = mapped_column(JSON)
    warnings: Mapped[list[str]] = mapped_column(JSON, default=list)
    size_bytes: Mapped[int] = mapped_column(BigInteger, default=0, server_default="0")  # [B] of the document's JSON
    created_at: Mapped[datetime] = mapped_column(default=utcnow)
    # set when a plan with jobs is deleted: hidden from the list, its jobs and results stay readable
    archived_at: Mapped[Optional[datetime]] = mapped_column(default=None)

    __table_args__ = (Index("ix_plans_tenant_created", "tenant_id", "created_at"),)


class Job(Base):
    """A plan or simulate job. ``run_token`` fences a runner: only the current claim may write."""

    __tablename__ = "jobs"

    id: Mapped[str] = mapped_column(String(32), primary_key=True, default=new_id)
    tenant_id: Mapped[str] = mapped_column(ForeignKey("tenants.id", ondelete="CASCADE"))
    plan_id: Mapped[str] = mapped_column(ForeignKey("plans.id", ondelete="CASCADE"), index=True)
    kind: Mapped[str] = mapped_column(String(16))
    options: Mapped[dict[str, Any]] = mapped_column(JSON, default=dict)
    engine: Mapped[str] = mapped_column(String(16))
    state: Mapped[str] = mapped_column(String(16), default="queued")
    stage: Mapped[Optional[str]] = mapped_column(String(64), default=None)
    progress: Mapped[float] = mapped_column(Float, default=0.0)
    error: Mapped[Optional[dict[str, Any]]] = mapped_column(JSON, default=None)
    # the result is stored in ``job_chunks`` (service.chunks); this column holds only results
    # written before migration 0004 by an older worker, read whole
    result: Mapped[Optional[dict[str, Any]]] = deferred(mapped_column(JSON, default=None))
    # {"plan": [start, end], ...}: byte range of each top-level member in the stored result
    result_parts: Mapped[Optional[dict[str, Any]]] = mapped_column(JSON, default=None)
    result_bytes: Mapped[int] = mapped_column(BigInteger, default=0, server_default="0")  # [B] of the result's JSON
    idempotency_key: Mapped[Optional[str]] = mapped_column(String(255), default=None)
    request_hash: Mapped[Optional[str]] = mapped_column(String(64), default=None)
    attempts: Mapped[int] = mapped_column(Integer, default=0)
    run_token: Mapped[Optional[str]] = mapped_column(String(32), default=None)
    worker: Mapped[Optional[str]] = mapped_column(String(255), default=None)
    cancel_requested: Mapped[bool] = mapped_column(Boolean, default=False)
    created_at: Mapped[datetime] = mapped_column(default=utcnow)
    started_at: Mapped[Optional[datetime]] = mapped_column(default=None)
    finished_at: Mapped[Optional[datetime]] = mapped_column(default=None)
    heartbeat_at: Mapped[Optional[datetime]] = mapped_column(default=None)

    __table_args__ = (
        UniqueConstraint("tenant_id", "idempotency_key", name="uq_jobs_tenant_idempotency"),
        Index("ix_jobs_tenant_state", "tenant_id", "state"),
        Index("ix_jobs_state_engine", "state", "engine"),
    )


class Artifact(Base):
    __tablename__ = "artifacts"

    id: Mapped[str] = mapped_column(String(32), primary_key=True, default=new_id)
    tenant_id: Mapped[str] = mapped_column(ForeignKey("tenants.id", ondelete="CASCADE"))
    job_id: Mapped[str] = mapped_column(ForeignKey("jobs.id", ondelete="CASCADE"), index=True)
    name: Mapped[str] = mapped_column(String(200))
    media_type: Mapped[str] = mapped_column(String(100))
    size: Mapped[int] = mapped_column(Integer)
    # the content is stored in ``job_chunks`` under the artifact's name (service.chunks); this
    # column is empty but for artifacts written before migration 0004 by an older worker
    content: Mapped[bytes] = deferred(mapped_column(LargeBinary))
    created_at: Mapped[datetime] = mapped_column(default=utcnow)

    __table_args__ = (UniqueConstraint("job_id", "name", name="uq_artifacts_job_name"),)


class Chunk(Base):
    """One piece (at most ``service.chunks.CHUNK`` bytes) of a job's stored result (``name``
    ``""``) or of one of its artifacts (``name`` the artifact's); ``start`` [B] its offset in the
    whole. Read only through its job, whose row carries the tenant."""

    __tablename__ = "job_chunks"

    job_id: Mapped[str] = mapped_column(ForeignKey("jobs.id", ondelete="CASCADE"), primary_key=True)
    name: Mapped[str] = mapped_column(String(200), primary_key=True)
    seq: Mapped[int] = mapped_column(Integer, primary_key=True)
    start: Mapped[int] = mapped_column(BigInteger)
    data: Mapped[bytes] = mapped_column(LargeBinary)
