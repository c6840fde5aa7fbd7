"""job_chunks: results and artifacts stored as rows of at most 1 MiB, read one row at a time

Revision ID: 0004
Revises: 0003
Create Date: 2026-12-23 16:00:00

Issue 19 item 3. PostgreSQL hands a column value to the client whole, so serving a 300 MB
result from ``jobs.result`` took the API's memory to two or three times that. From here a
job's result (series ``""``) and each artifact (series named as the artifact) live in
``job_chunks``; ``jobs.result_parts`` records the byte range of each top-level member of the
result (``?part=plan``).

Upgrade moves every stored result and artifact into chunks (one row in memory at a time) and
empties the old columns; downgrade puts them back, so the data stays readable both ways.
"""
from __future__ import annotations

import json

import sqlalchemy as sa
from alembic import op


revision = '0004'
down_revision = '0003'
branch_labels = None
depends_on = None

CHUNK = 1 << 20  # [B]

chunks_t = sa.table("job_chunks", sa.column("job_id", sa.String), sa.column("name", sa.String),
                    sa.column("seq", sa.Integer), sa.column("start", sa.BigInteger),
                    sa.column("data", sa.LargeBinary))


def _store(conn, job_id: str, name: str, data: bytes) -> None:
    view = memoryview(data)
    for seq, start in enumerate(range(0, len(data), CHUNK)):
        conn.execute(chunks_t.insert().values(job_id=job_id, name=name, seq=seq, start=start,
                                              data=bytes(view[start:start + CHUNK])))


def _load(conn, job_id: str, name: str) -> bytes | None:
    rows = conn.execute(sa.select(chunks_t.c.data).where(chunks_t.c.job_id == job_id, chunks_t.c.name == name)
                        .order_by(chunks_t.c.seq)).all()
    return b"".join(bytes(r[0]) for r in rows) if rows else None


def _parts(data: bytes) -> dict:
    from service.jsonscan import member_spans

    out = {}
    if not data.lstrip().startswith(b"{"):
        return out
    for (ks, ke), (vs, ve) in member_spans(data[i:i + CHUNK] for i in range(0, len(data), CHUNK)).items():
        try:
            out[json.loads(data[ks:ke])] = [vs, ve]
        except (ValueError, TypeError):
            pass
    return out


def upgrade() -> None:
    op.create_table(
        'job_chunks',
        sa.Column('job_id', sa.String(length=32), nullable=False),
        sa.Column('name', sa.String(length=200), nullable=False),
        sa.Column('seq', sa.Integer(), nullable=False),
        sa.Column('start', sa.BigInteger(), nullable=False),
        sa.Column('data', sa.LargeBinary(), nullable=False),
        sa.ForeignKeyConstraint(['job_id'], ['jobs.id'], ondelete='CASCADE'),
        sa.PrimaryKeyConstraint('job_id', 'name', 'seq'),
    )
    # a plain ALTER TABLE ADD COLUMN on both (a batch copy of ``jobs`` on SQLite would drop the
    # old table, and with foreign keys on that cascades to its artifacts)
    op.add_column('jobs', sa.Column('result_parts', sa.JSON(), nullable=True))

    conn = op.get_bind()
    pg = conn.dialect.name == "postgresql"
    as_text = "CAST(result AS TEXT)" if pg else "result"
    ids = [r[0] for r in conn.execute(sa.text("SELECT id FROM jobs WHERE result IS NOT NULL"))]
    for job_id in ids:  # one result in memory at a time
        text = conn.execute(sa.text(f"SELECT {as_text} FROM jobs WHERE id = :i"), {"i": job_id}).scalar()
        data = (text if isinstance(text, (bytes, memoryview)) else str(text).encode())
        data = bytes(data)
        _store(conn, job_id, "", data)
        conn.execute(sa.text("UPDATE jobs SET result = NULL, result_bytes = :n, result_parts = :p WHERE id = :i")
                     .bindparams(sa.bindparam("p", type_=sa.JSON())),
                     {"n": len(data), "p": _parts(data), "i": job_id})
    arts = conn.execute(sa.text("SELECT id, job_id, name FROM artifacts")).all()
    for art_id, job_id, name in arts:
        content = conn.execute(sa.text("SELECT content FROM artifacts WHERE id = :i"), {"i": art_id}).scalar()
        _store(conn, job_id, name, bytes(content or b""))
        conn.execute(sa.text("UPDATE artifacts SET content = :c WHERE id = :i")
                     .bindparams(sa.bindparam("c", type_=sa.LargeBinary())), {"c": b"", "i": art_id})


def downgrade() -> None:
    conn = op.get_bind()
    pg = conn.dialect.name == "postgresql"
    ids = [r[0] for r in conn.execute(sa.text("SELECT DISTINCT job_id FROM job_chunks WHERE name = ''"))]
    for job_id in ids:
        data = _load(conn, job_id, "")
        value = "CAST(:r AS JSON)" if pg else ":r"
        conn.execute(sa.text(f"UPDATE jobs SET result = {value} WHERE id = :i"),
                     {"r": data.decode(), "i": job_id})
    arts = conn.execute(sa.text("SELECT id, job_id, name FROM artifacts")).all()
    for art_id, job_id, name in arts:
        data = _load(conn, job_id, name)
        if data is not None:
            conn.execute(sa.text("UPDATE artifacts SET content = :c WHERE id = :i")
                         .bindparams(sa.bindparam("c", type_=sa.LargeBinary())), {"c": data, "i": art_id})
    op.drop_table('job_chunks')
    # native DROP COLUMN (SQLite >= 3.35), not a batch copy of ``jobs`` (see upgrade)
    op.execute("ALTER TABLE jobs DROP COLUMN result_parts")
