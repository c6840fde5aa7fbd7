"""Results and artifacts are stored as chunk rows and read one row at a time (issue 19 item 3),
on SQLite and PostgreSQL; migration 0004 moves older rows in and back out."""
from __future__ import annotations

import json
import uuid

import pytest
from hypothesis import given, settings as hsettings, strategies as st
from sqlalchemy import text

from tests.service.conftest import insert_job_rows, pg_schema


def test_regroup_cuts_exact_chunks():
    from service.chunks import regroup

    @given(st.lists(st.binary(max_size=50), max_size=20), st.integers(1, 17))
    @hsettings(max_examples=200, deadline=None)
    def check(pieces, size):
        out = list(regroup(pieces, size))
        assert b"".join(out) == b"".join(pieces)
        assert all(len(c) == size for c in out[:-1])
        assert all(0 < len(c) <= size for c in out)

    check()


def test_result_pieces_record_each_member_range():
    from service.chunks import result_pieces

    doc = {"kind": "plan", "plan": {"bricks": [{"x": 1.5, "id": "a\u00e9\""}]}, "worker": {"pid": 3},
           "bad": float("nan")}
    pieces, parts = result_pieces(doc)
    whole = b"".join(pieces)
    parsed = json.loads(whole)
    assert parsed["bad"] is None  # JSON has no NaN: stored as null
    for key, (a, b) in parts.items():
        assert json.loads(whole[a:b]) == parsed[key]


def _job(url: str):
    from service import crud
    from service.db import session_scope
    from service.jobs import store

    with session_scope(url) as s:
        tenant = crud.get_or_create_tenant(s, f"chunks-{uuid.uuid4().hex[:6]}").id
        plan = crud.create_plan(s, tenant, document={"walls": []}, name="p", summary={}, source_format="json",
                                filename=None, warnings=[])
        job, _ = crud.create_job(s, tenant, plan_id=plan.id, kind="plan", options={}, engine="local")
        job_id = job.id
    with session_scope(url) as s:
        token, why = store.claim(s, job_id, max_attempts=3, reclaim_after_s=None)
        assert token, why
    return tenant, job_id, token


def test_big_result_and_artifact_round_trip_in_chunks(db_url):
    """A result and an artifact of a few chunks come back byte for byte, ``?part=`` reads only
    its member, and no piece handed to the API is bigger than a chunk."""
    from service import chunks, crud
    from service.db import session_scope
    from service.jobs import store
    from service.models import Artifact, Chunk, Job

    tenant, job_id, token = _job(db_url)
    bricks = [{"id": f"W-{i:07d}", "x": i * 0.225, "z": 0.075 * (i // 100)} for i in range(60_000)]
    result = {"kind": "plan", "plan": {"schema": "wallbuilder/layout@1", "bricks": bricks}, "worker": {"pid": 1}}
    csv = b"id,x\n" + b"".join(b"W-%07d,%.3f\n" % (i, i * 0.225) for i in range(200_000))
    assert len(csv) > 2 * chunks.CHUNK
    with session_scope(db_url) as s:
        store.finish(s, job_id, token, state="succeeded", result=result,
                     artifacts=[("bricks.csv", "text/csv", csv), ("empty.txt", "text/plain", b"")])
    with session_scope(db_url) as s:
        job = s.get(Job, job_id)
        n_chunks = s.query(Chunk).filter(Chunk.job_id == job_id, Chunk.name == "").count()
        assert n_chunks >= 2 and job.result_bytes > chunks.CHUNK
        assert s.scalar(text("SELECT count(*) FROM jobs WHERE id = :i AND result IS NULL"), {"i": job_id}) == 1
        pieces = list(crud.stream_result(s, tenant, job_id))
        assert all(len(p) <= chunks.CHUNK for p in pieces)
        whole = b"".join(pieces)
        assert len(whole) == job.result_bytes
        assert json.loads(whole) == result
        assert json.loads(b"".join(crud.stream_result(s, tenant, job_id, "plan"))) == result["plan"]
        assert json.loads(b"".join(crud.stream_result(s, tenant, job_id, "worker"))) == {"pid": 1}
        assert b"".join(crud.stream_result(s, tenant, job_id, "simulation")) == b"null"
        art, it = crud.stream_artifact(s, tenant, job_id, "bricks.csv")
        got = list(it)
        assert art.size == len(csv) and b"".join(got) == csv and all(len(p) <= chunks.CHUNK for p in got)
        assert crud.artifact_bytes(s, tenant, job_id, "empty.txt") == b""
        assert s.scalar(text("SELECT sum(length(content)) FROM artifacts WHERE job_id = :i"), {"i": job_id}) == 0
        assert crud.get_result(s, tenant, job_id) == result
        assert crud.stored_bytes(s, tenant) >= job.result_bytes + len(csv)
        # other tenants see nothing
        from service.errors import NotFound

        with pytest.raises(NotFound):
            crud.stream_result(s, "someone-else", job_id)
        # deleting the job takes its chunks with it (foreign key, on delete cascade)
        s.delete(s.get(Job, job_id))
        s.flush()
        assert s.query(Chunk).filter(Chunk.job_id == job_id).count() == 0
        assert s.query(Artifact).filter(Artifact.job_id == job_id).count() == 0


def test_result_given_as_text_gets_its_parts(db_url):
    from service import crud
    from service.db import session_scope
    from service.jobs import store

    tenant, job_id, token = _job(db_url)
    body = b'{"kind": "plan", "plan": {"a": "}, \\"x\\": [", "b": [1, 2]}, "worker": {"pid": 2}}'
    with session_scope(db_url) as s:
        store.finish(s, job_id, token, state="succeeded", result_json=body)
    with session_scope(db_url) as s:
        assert b"".join(crud.stream_result(s, tenant, job_id)) == body
        assert json.loads(b"".join(crud.stream_result(s, tenant, job_id, "plan"))) == {"a": '}, "x": [', "b": [1, 2]}


@pytest.fixture(params=["sqlite", "postgresql"])
def empty_db(request, tmp_path):
    """An empty database (no migrations applied) on each backend."""
    if request.param == "sqlite":
        yield f"sqlite:///{tmp_path / 'm.db'}"
        return
    with pg_schema(f"wbmig_{uuid.uuid4().hex[:10]}") as url:
        yield url


def test_0004_moves_results_and_artifacts_into_chunks_and_back(empty_db):
    """0003 -> 0004 on a database with a stored result and artifact: both read the same
    through the API's functions afterwards, from chunks; 0004 -> 0003 puts them back."""
    from service import crud
    from service.db import get_engine, session_scope
    from service.migrate import current, head, upgrade
    from service.models import Chunk
    from service.migrate import alembic_config
    from alembic import command

    url = empty_db
    assert upgrade(url, "0003") == "0003"
    pg = url.startswith("postgresql")
    result = {"kind": "plan", "plan": {"bricks": [{"id": f"b{i}", "x": i / 7} for i in range(40_000)]}, "worker": {"pid": 9}}
    result_text = json.dumps(result)  # what SQLAlchemy's JSON type wrote (with spaces)
    content = bytes(range(256)) * 9000  # 2.3 MB, binary
    with get_engine(url).begin() as conn:
        insert_job_rows(conn, result=result_text, artifact=content)
    assert upgrade(url) == head() == current(url)
    with session_scope(url) as s:
        assert s.query(Chunk).filter(Chunk.job_id == "j", Chunk.name == "").count() >= 2
        assert s.scalar(text("SELECT count(*) FROM jobs WHERE result IS NULL")) == 1
        whole = b"".join(crud.stream_result(s, "t", "j"))
        assert json.loads(whole) == result
        assert json.loads(b"".join(crud.stream_result(s, "t", "j", "plan"))) == result["plan"]
        assert crud.artifact_bytes(s, "t", "j", "x.bin") == content
        assert s.scalar(text("SELECT length(content) FROM artifacts WHERE id = 'a'")) == 0
    cfg = alembic_config(url)
    with get_engine(url).begin() as conn:
        cfg.attributes["connection"] = conn
        command.downgrade(cfg, "0003")
    assert current(url) == "0003"
    with get_engine(url).connect() as conn:
        back = conn.execute(text(f"SELECT {'CAST(result AS TEXT)' if pg else 'result'} FROM jobs WHERE id = 'j'")).scalar()
        assert json.loads(back) == result
        assert bytes(conn.execute(text("SELECT content FROM artifacts WHERE id = 'a'")).scalar()) == content
        assert conn.execute(text("SELECT count(*) FROM artifacts")).scalar() == 1
    assert upgrade(url) == head()  # and up again
    with session_scope(url) as s:
        assert crud.artifact_bytes(s, "t", "j", "x.bin") == content
        assert json.loads(b"".join(crud.stream_result(s, "t", "j"))) == result
