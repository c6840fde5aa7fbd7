"""Alembic: `wallbuilder db upgrade` builds the schema the models describe (service and catalogue),
on SQLite and PostgreSQL, and is idempotent; SQLite runs in WAL mode."""
from __future__ import annotations

import os
import subprocess

from alembic.autogenerate import compare_metadata
from alembic.runtime.migration import MigrationContext
from sqlalchemy import text

from tests.service.conftest import ROOT, insert_job_rows, wallbuilder_cmd


def _diff(url: str) -> list:
    from kbts.catalog.db import CatalogBase
    from service.db import get_engine
    from service.models import Base

    with get_engine(url).connect() as conn:
        ctx = MigrationContext.configure(conn, opts={"compare_type": True})
        return compare_metadata(ctx, [Base.metadata, CatalogBase.metadata])


def test_migrations_match_the_models(db_url):
    from service.migrate import current, head, upgrade

    assert current(db_url) == head()
    assert upgrade(db_url) == head()  # idempotent
    diff = _diff(db_url)
    assert diff == [], f"models and migrations differ (add a migration): {diff}"


def test_cli_db_upgrade_and_sqlite_wal(tmp_path):
    url = f"sqlite:///{tmp_path / 'cli.db'}"
    env = {**os.environ, "DATABASE_URL": url, "WALLBUILDER_VAR_DIR": str(tmp_path)}
    for _ in range(2):
        p = subprocess.run(wallbuilder_cmd("db", "upgrade"), env=env, cwd=ROOT, capture_output=True, timeout=60)
        assert p.returncode == 0, p.stderr.decode()
    from service.db import get_engine

    with get_engine(url).connect() as conn:
        assert conn.execute(text("PRAGMA journal_mode")).scalar() == "wal"
        assert conn.execute(text("PRAGMA busy_timeout")).scalar() >= 1000
        tables = {r[0] for r in conn.execute(text("SELECT name FROM sqlite_master WHERE type='table'"))}
    assert {"tenants", "api_keys", "plans", "jobs", "artifacts", "catalog_bricks", "alembic_version"} <= tables


def test_upgrade_after_materials_load_created_the_catalogue(tmp_path):
    """`wallbuilder materials load` before the first `db upgrade` must not break the migration."""
    from kbts.catalog.db import seed_database
    from service.migrate import head, upgrade

    url = f"sqlite:///{tmp_path / 'order.db'}"
    seed_database(url)
    assert upgrade(url) == head()
    assert _diff(url) == []


def test_0002_adds_stored_sizes_to_existing_rows(tmp_path):
    """0001 -> 0002 on a database with a plan and a job: the rows stay, their sizes read 0."""
    from service.migrate import current, head, upgrade
    from service.db import get_engine

    url = f"sqlite:///{tmp_path / 'sizes.db'}"
    assert upgrade(url, "0001") == "0001"
    with get_engine(url).begin() as conn:
        insert_job_rows(conn)
    assert upgrade(url) == head() == current(url)
    with get_engine(url).connect() as conn:
        assert conn.execute(text("SELECT size_bytes FROM plans WHERE id='p'")).scalar() == 0
        assert conn.execute(text("SELECT result_bytes FROM jobs WHERE id='j'")).scalar() == 0
    assert _diff(url) == []


def test_downgrades_keep_every_row_and_foreign_keys_stay_on(tmp_path):
    """head -> 0001 on SQLite with a plan, a job and an artifact: batch mode rebuilds `plans`
    and `jobs`, which with the service's PRAGMA foreign_keys=ON cascaded and deleted the job and
    its artifact (0003 -> 0002); no row is lost now, and the pooled connection enforces
    foreign keys again afterwards."""
    from alembic import command

    from service.db import get_engine
    from service.migrate import alembic_config, upgrade

    url = f"sqlite:///{tmp_path / 'down.db'}"
    assert upgrade(url, "0001") == "0001"
    with get_engine(url).begin() as conn:
        insert_job_rows(conn, artifact=b"\x01\x02\x03")
    upgrade(url)

    def counts():
        with get_engine(url).connect() as conn:
            return [conn.execute(text(f"SELECT count(*) FROM {t}")).scalar() for t in ("plans", "jobs", "artifacts")]

    for rev in ("0003", "0002", "0001"):
        cfg = alembic_config(url)
        with get_engine(url).begin() as conn:
            cfg.attributes["connection"] = conn
            command.downgrade(cfg, rev)
        assert counts() == [1, 1, 1], rev
    with get_engine(url).connect() as conn:
        assert conn.exec_driver_sql("PRAGMA foreign_keys").scalar() == 1
    upgrade(url)
    assert counts() == [1, 1, 1]
