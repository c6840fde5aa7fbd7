"""A job's stored result and artifacts as rows of ``CHUNK`` bytes (``job_chunks``), on SQLite
and PostgreSQL alike.

A result can be hundreds of MB of JSON and an artifact tens of MB: kept as one column value,
PostgreSQL hands it to the API whole (and the API held two to three times its size per
client). Split into rows of at most ``CHUNK`` bytes, every reader fetches one row at a time,
each through its own short-lived connection, so the API's memory is one chunk per client
whatever the stored size.

A job's result is the chunk series named ``RESULT`` (``""``); an artifact's is the series
named as the artifact. The byte range of each top-level member of a result (``jobs.result_parts``,
``{"plan": [start, end], ...}``) is recorded when it is written, so ``?part=plan`` reads just
those chunks. Sizes are bytes [B]; offsets are byte offsets into the whole stored text.
"""
from __future__ import annotations

import json
import math
from typing import Any, Iterable, Iterator

from sqlalchemy import Engine, delete, func, insert, select
from sqlalchemy.orm import Session

from service.models import Chunk

CHUNK = 1 << 20  # [B] of a stored piece
RESULT = ""  # the chunk series of a job's result (an artifact's is named as the artifact)
_BATCH = 8  # chunks per INSERT (bounded memory in the writer)


def regroup(pieces: Iterable[bytes], size: int = CHUNK) -> Iterator[bytes]:
    """The bytes of ``pieces``, concatenated, cut into pieces of exactly ``size`` bytes (the
    last shorter); never holds more than one piece plus one chunk."""
    buf = bytearray()
    for piece in pieces:
        view = memoryview(piece)
        while len(view):
            take = min(size - len(buf), len(view))
            buf += view[:take]
            view = view[take:]
            if len(buf) == size:
                yield bytes(buf)
                buf.clear()
    if buf:
        yield bytes(buf)


def write(s: Session, job_id: str, name: str, pieces: Iterable[bytes]) -> int:
    """Store the concatenation of ``pieces`` as chunk series ``name`` of job ``job_id`` (in the
    session's transaction); returns its size [B]."""
    start = seq = 0
    rows: list[dict[str, Any]] = []
    for data in regroup(pieces):
        rows.append({"job_id": job_id, "name": name, "seq": seq, "start": start, "data": data})
        seq += 1
        start += len(data)
        if len(rows) == _BATCH:
            s.execute(insert(Chunk), rows)
            rows = []
    if rows:
        s.execute(insert(Chunk), rows)
    return start


def remove(s: Session, job_id: str, name: str | None = None) -> None:
    """Delete the job's chunk series ``name`` (every series with ``None``)."""
    cond = [Chunk.job_id == job_id] + ([Chunk.name == name] if name is not None else [])
    s.execute(delete(Chunk).where(*cond))


def layout(conn, job_id: str, name: str) -> list[tuple[int, int, int]]:
    """``[(seq, start, size), ...]`` of a chunk series, in order (no data is read)."""
    rows = conn.execute(select(Chunk.seq, Chunk.start, func.length(Chunk.data)).where(
        Chunk.job_id == job_id, Chunk.name == name).order_by(Chunk.seq)).all()
    return [(int(a), int(b), int(c)) for a, b, c in rows]


def read(engine: Engine, job_id: str, name: str, start: int = 0, end: int | None = None,
         plan: list[tuple[int, int, int]] | None = None) -> Iterator[bytes]:
    """Bytes ``[start, end)`` of a chunk series (``end`` None: to its end), one chunk at a time,
    each fetched through its own connection (a slow client holds no connection between
    chunks). ``plan`` is its :func:`layout` if already known."""
    if plan is None:
        with engine.connect() as conn:
            plan = layout(conn, job_id, name)
    q = select(Chunk.data).where(Chunk.job_id == job_id, Chunk.name == name)
    for seq, a, size in plan:
        b = a + size
        if b <= start or (end is not None and a >= end):
            continue
        with engine.connect() as conn:
            data = conn.scalar(q.where(Chunk.seq == seq))
        if data is None:  # deleted meanwhile (the job re-run): stop short rather than mix
            return
        lo, hi = max(start - a, 0), size if end is None else min(end - a, size)
        yield bytes(data[lo:hi]) if (lo, hi) != (0, size) else bytes(data)


def _finite(obj: Any) -> Any:
    """``obj`` with non-finite floats as ``None`` (JSON has no NaN or infinity)."""
    if isinstance(obj, float):
        return obj if math.isfinite(obj) else None
    if isinstance(obj, dict):
        return {k: _finite(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [_finite(v) for v in obj]
    return obj


def _dumps(value: Any) -> bytes:
    try:
        text = json.dumps(value, separators=(",", ":"), allow_nan=False)
    except ValueError:  # a NaN somewhere: stored as null, as a JSON parser would need
        text = json.dumps(_finite(value), separators=(",", ":"), allow_nan=False)
    return text.encode()


def result_pieces(result: dict[str, Any]) -> tuple[list[bytes], dict[str, list[int]]]:
    """A result document as compact JSON pieces (one per top-level member) and the byte range
    ``[start, end)`` of each member's value in their concatenation."""
    pieces: list[bytes] = [b"{"]
    parts: dict[str, list[int]] = {}
    pos = 1
    for i, (key, value) in enumerate(result.items()):
        head = (b"," if i else b"") + json.dumps(str(key)).encode() + b":"
        body = _dumps(value)
        pieces += [head, body]
        pos += len(head)
        parts[str(key)] = [pos, pos + len(body)]
        pos += len(body)
    pieces.append(b"}")
    return pieces, parts


def parts_of(chunks: Iterable[bytes], read_range) -> dict[str, list[int]]:
    """The top-level members' value ranges of a stored JSON object given as ``chunks`` (in
    order); ``read_range(a, b)`` reads bytes ``[a, b)`` (for the keys)."""
    from service.jsonscan import member_spans

    out: dict[str, list[int]] = {}
    for (ks, ke), (vs, ve) in member_spans(chunks).items():
        try:
            key = json.loads(read_range(ks, ke))
        except ValueError:
            continue
        if isinstance(key, str):
            out[key] = [vs, ve]
    return out
