"""Alembic environment: the service's metadata and the catalogue's (``kbts.catalog.db``)."""
from __future__ import annotations

from alembic import context
from service.db import make_engine
from service.models import Base

config = context.config


def _metadata():
    metas = [Base.metadata]
    try:
        from kbts.catalog.db import CatalogBase

        metas.append(CatalogBase.metadata)
    except ImportError:
        pass
    return metas


target_metadata = _metadata()


def run_migrations_offline() -> None:
    context.configure(url=config.get_main_option("sqlalchemy.url"), target_metadata=target_metadata,
                      literal_binds=True, render_as_batch=True)
    with context.begin_transaction():
        context.run_migrations()


def run_migrations_online() -> None:
    connection = config.attributes.get("connection")
    if connection is not None:
        _run(connection)
        return
    engine = make_engine(config.get_main_option("sqlalchemy.url"))
    try:
        with engine.connect() as conn:
            _run(conn)
            conn.commit()
    finally:
        engine.dispose()


def _run(connection) -> None:
    sqlite = connection.dialect.name == "sqlite"
    if sqlite:
        # SQLite's batch mode rebuilds a table (copy, drop, rename) to alter it; with the
        # service's PRAGMA foreign_keys=ON the drop cascades (ON DELETE CASCADE) and a
        # migration of `plans` would delete every job and artifact. Off while migrating (the
        # pragma only takes effect outside a transaction, so before the first statement),
        # checked after, and back on when the connection returns to its pool (service.db).
        connection.exec_driver_sql("PRAGMA foreign_keys=OFF")
        connection.info["foreign_keys_off"] = True
    context.configure(connection=connection, target_metadata=target_metadata,
                      render_as_batch=sqlite, compare_type=True)
    with context.begin_transaction():
        context.run_migrations()
    if sqlite:
        broken = connection.exec_driver_sql("PRAGMA foreign_key_check").fetchall()
        if broken:
            raise RuntimeError(f"migration left rows whose foreign keys do not resolve: {broken[:5]}")


if context.is_offline_mode():
    run_migrations_offline()
else:
    run_migrations_online()
