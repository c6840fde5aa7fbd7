"""The catalogue database: SQLAlchemy 2.0 tables, seeding and loading.

Tables (all SI: m, kg, kg/m^3, s): ``catalog_bricks``, ``catalog_mortars``,
``catalog_pallets``, ``catalog_lintels``, ``catalog_rules``. They hang off
:data:`CatalogBase.metadata`, which the service's Alembic environment includes beside its own
metadata. :func:`seed_database` creates missing tables and upserts the seed files
(idempotent: rows are merged by id; rows added by users are kept). :func:`load_catalog`
reads the tables into a :class:`kbts.catalog.types.Catalog`.
"""
from __future__ import annotations

import logging
from dataclasses import asdict
from pathlib import Path
from typing import Any, Optional

from sqlalchemy import JSON, Float, Integer, String, Text, create_engine, inspect, select
from sqlalchemy.engine import Engine, make_url
from sqlalchemy.exc import SQLAlchemyError
from sqlalchemy.orm import DeclarativeBase, Mapped, Session, mapped_column

from kbts.catalog.types import (
    BrickType,
    Catalog,
    LintelType,
    MortarType,
    PalletType,
    TechnologyRule,
)
from kbts.catalog.rules import validate_rules
from kbts.errors import CatalogError

log = logging.getLogger(__name__)


class CatalogBase(DeclarativeBase):
    """Declarative base of the catalogue tables (its ``metadata`` goes into Alembic)."""


Base = CatalogBase  # the name CONTRACTS.md uses


class BrickRow(CatalogBase):
    __tablename__ = "catalog_bricks"
    id: Mapped[str] = mapped_column(String(64), primary_key=True)
    name: Mapped[str] = mapped_column(String(200))
    length: Mapped[float] = mapped_column(Float)  # [m]
    width: Mapped[float] = mapped_column(Float)  # [m]
    height: Mapped[float] = mapped_column(Float)  # [m]
    mass: Mapped[float] = mapped_column(Float)  # [kg]
    tolerance: Mapped[float] = mapped_column(Float)  # [m]
    min_cut_fraction: Mapped[float] = mapped_column(Float)
    source: Mapped[str] = mapped_column(Text)


class MortarRow(CatalogBase):
    __tablename__ = "catalog_mortars"
    id: Mapped[str] = mapped_column(String(64), primary_key=True)
    name: Mapped[str] = mapped_column(String(200))
    bed_joint_min: Mapped[float] = mapped_column(Float)  # [m]
    bed_joint_max: Mapped[float] = mapped_column(Float)  # [m]
    head_joint_min: Mapped[float] = mapped_column(Float)  # [m]
    head_joint_max: Mapped[float] = mapped_column(Float)  # [m]
    density: Mapped[float] = mapped_column(Float)  # [kg/m^3]
    open_time_s: Mapped[float] = mapped_column(Float)  # [s]
    source: Mapped[str] = mapped_column(Text)


class PalletRow(CatalogBase):
    __tablename__ = "catalog_pallets"
    id: Mapped[str] = mapped_column(String(64), primary_key=True)
    name: Mapped[str] = mapped_column(String(200))
    length: Mapped[float] = mapped_column(Float)  # [m]
    width: Mapped[float] = mapped_column(Float)  # [m]
    height: Mapped[float] = mapped_column(Float)  # deck height [m]
    rows: Mapped[int] = mapped_column(Integer)
    columns: Mapped[int] = mapped_column(Integer)
    layers: Mapped[int] = mapped_column(Integer)
    slot_pitch_x: Mapped[float] = mapped_column(Float)  # [m]
    slot_pitch_y: Mapped[float] = mapped_column(Float)  # [m]
    layer_height: Mapped[Optional[float]] = mapped_column(Float, nullable=True)  # [m]
    brick_orientation: Mapped[str] = mapped_column(String(16))
    source: Mapped[str] = mapped_column(Text)
    brick: Mapped[Optional[str]] = mapped_column(String(64), nullable=True)
    mass: Mapped[float] = mapped_column(Float, default=0.0)  # [kg]


class LintelRow(CatalogBase):
    __tablename__ = "catalog_lintels"
    id: Mapped[str] = mapped_column(String(64), primary_key=True)
    name: Mapped[str] = mapped_column(String(200))
    length: Mapped[float] = mapped_column(Float)  # [m]
    height: Mapped[float] = mapped_column(Float)  # [m]
    width: Mapped[float] = mapped_column(Float)  # [m]
    min_bearing: Mapped[float] = mapped_column(Float)  # [m]
    mass: Mapped[float] = mapped_column(Float)  # [kg]
    source: Mapped[str] = mapped_column(Text)
    material: Mapped[str] = mapped_column(String(32), default="concrete")


class RuleRow(CatalogBase):
    __tablename__ = "catalog_rules"
    id: Mapped[str] = mapped_column(String(64), primary_key=True)
    name: Mapped[str] = mapped_column(String(200))
    source: Mapped[str] = mapped_column(Text)
    brick: Mapped[Optional[str]] = mapped_column(String(64), nullable=True)  # None: any brick
    mortar: Mapped[Optional[str]] = mapped_column(String(64), nullable=True)  # None: any mortar
    priority: Mapped[int] = mapped_column(Integer, default=0)
    parameters: Mapped[dict] = mapped_column(JSON)  # name -> value, SI units


_KINDS: tuple[tuple[str, type, type], ...] = (
    ("bricks", BrickRow, BrickType),
    ("mortars", MortarRow, MortarType),
    ("pallets", PalletRow, PalletType),
    ("lintels", LintelRow, LintelType),
    ("rules", RuleRow, TechnologyRule),
)


def make_engine(database_url: str) -> Engine:
    """An engine for ``database_url``; a SQLite file's directory is created if missing.

    Raises :class:`CatalogError` (code ``database_url``) for a malformed URL, an unknown
    dialect or a missing driver, and (code ``database``) for a directory that cannot be made.
    """
    url = _parse_url(database_url)
    if url.get_backend_name() == "sqlite" and url.database and url.database != ":memory:":
        try:
            Path(url.database).expanduser().parent.mkdir(parents=True, exist_ok=True)
        except OSError as exc:
            raise CatalogError(f"cannot create the directory of {url.database!r}: {exc.strerror or exc}",
                               code="database") from None
    try:
        return create_engine(url)
    except (SQLAlchemyError, ImportError) as exc:  # unknown dialect (NoSuchModuleError), driver not installed
        raise CatalogError(f"cannot use database URL {url.render_as_string(hide_password=True)!r}: {exc}",
                           code="database_url") from None


def _parse_url(database_url: str):
    try:
        return make_url(database_url)
    except (SQLAlchemyError, ValueError, TypeError) as exc:  # ArgumentError for malformed URLs
        raise CatalogError(f"invalid database URL: {exc}", code="database_url") from None


def _row_values(kind: str, item: Any) -> dict:
    if kind == "rules":
        return {"id": item.id, "name": item.name, "source": item.source, "brick": item.brick,
                "mortar": item.mortar, "priority": item.priority, "parameters": dict(item.parameters)}
    return asdict(item)


def create_tables(engine: Engine) -> None:
    """Create the catalogue tables that do not exist yet."""
    CatalogBase.metadata.create_all(engine)


def seed_database(database_url: str, dir: Path | str | None = None) -> dict[str, int]:
    """Create missing tables and upsert every seed record (idempotent). Returns
    ``{kind: (rows written)}``. User-added rows with other ids are kept."""
    catalog = Catalog.from_seed(dir)
    validate_rules(catalog)  # a bad rule fails the load, not a later program generation
    engine = make_engine(database_url)
    counts: dict[str, int] = {}
    try:
        create_tables(engine)
        with Session(engine) as session, session.begin():
            for kind, row_cls, _ in _KINDS:
                items = getattr(catalog, kind)
                for item in items.values():
                    session.merge(row_cls(**_row_values(kind, item)))
                counts[kind] = len(items)
    except SQLAlchemyError as exc:
        raise CatalogError(f"cannot seed the catalogue database: {exc.__class__.__name__}: {exc.orig if hasattr(exc, 'orig') else exc}",
                           code="database") from None
    finally:
        engine.dispose()
    log.info("catalogue seeded: %s", counts)
    return counts


def load_catalog(database_url: str) -> Catalog:
    """Read the catalogue tables into a :class:`Catalog`.

    Raises :class:`CatalogError` if the tables are missing or hold no bricks (run
    ``wallbuilder materials load``).
    """
    url = _parse_url(database_url)
    if url is not None and url.get_backend_name() == "sqlite" and url.database not in (None, "", ":memory:") \
            and not Path(url.database).expanduser().exists():
        raise CatalogError(f"no catalogue database at {url.database}: run `wallbuilder materials load`",
                           code="catalog_not_initialised")
    engine = make_engine(database_url)
    try:
        names = set(inspect(engine).get_table_names())
        missing = [row.__tablename__ for _, row, _ in _KINDS if row.__tablename__ not in names]
        if missing:
            raise CatalogError(
                f"the catalogue database has no table(s) {', '.join(missing)}: run `wallbuilder materials load`",
                code="catalog_not_initialised")
        out: dict[str, dict] = {}
        with Session(engine) as session:
            for kind, row_cls, dc in _KINDS:
                rows = session.scalars(select(row_cls).order_by(row_cls.id)).all()
                if kind == "rules":
                    out[kind] = {r.id: TechnologyRule(id=r.id, name=r.name, source=r.source, brick=r.brick,
                                                      mortar=r.mortar, parameters=dict(r.parameters or {}),
                                                      priority=r.priority or 0) for r in rows}
                else:
                    fields = dc.__dataclass_fields__
                    out[kind] = {r.id: dc(**{f: getattr(r, f) for f in fields}) for r in rows}
    except SQLAlchemyError as exc:
        why = getattr(exc, "orig", None) or exc.__class__.__name__
        raise CatalogError(f"cannot read the catalogue database: {why}", code="database") from None
    finally:
        engine.dispose()
    if not out["bricks"]:
        raise CatalogError("the catalogue database holds no brick types: run `wallbuilder materials load`",
                           code="catalog_empty")
    return Catalog(**out)
