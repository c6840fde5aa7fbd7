"""The JSON plan reader: bytes -> plan document (``wallbuilder/plan@1``).

Error codes (all :class:`kbts.errors.ImportError_`):

==================  =================================================================
``file_too_large``  more than ``max_bytes`` bytes (default :data:`MAX_BYTES`; the API's 413)
``empty_file``      no bytes, or only white space
``invalid_json``    not UTF-8, not JSON (with line and column), or nested too deeply
``duplicate_key``   an object names the same key twice (JSON would silently keep the last)
``invalid_type``    the top level is not an object
==================  =================================================================
"""
from __future__ import annotations

import json
from typing import Any

from kbts.errors import ImportError_
from kbts.importers import ImportResult

MAX_BYTES = 16 * 1024 * 1024  # [B] a plan of 10,000 walls is about 2 MB
MAX_DEPTH = 64  # nesting levels; a plan needs 5 (walls[i].openings[j].field)


class _Obj(dict):
    """A decoded JSON object that remembers a key it saw twice."""

    duplicate: str | None = None


def _pairs(pairs: list[tuple[str, Any]]) -> _Obj:
    obj = _Obj()
    for k, v in pairs:
        if k in obj and obj.duplicate is None:
            obj.duplicate = k
        obj[k] = v
    return obj


def _first_duplicate(doc: Any, path: str = "", depth: int = 0) -> tuple[str, str] | None:
    """(JSON path of the object, key) of the first object with a repeated key, depth first."""
    if depth > MAX_DEPTH:
        raise ImportError_(f"nested deeper than {MAX_DEPTH} levels", code="invalid_json", path=path or None)
    if isinstance(doc, _Obj):
        if doc.duplicate is not None:
            return path, doc.duplicate
        for k, v in doc.items():
            hit = _first_duplicate(v, f"{path}.{k}" if path else str(k), depth + 1)
            if hit:
                return hit
    elif isinstance(doc, list):
        for i, v in enumerate(doc):
            hit = _first_duplicate(v, f"{path}[{i}]", depth + 1)
            if hit:
                return hit
    return None


def _plain(doc: Any) -> Any:
    """The document with plain dicts (callers may copy or compare it)."""
    if isinstance(doc, dict):
        return {k: _plain(v) for k, v in doc.items()}
    if isinstance(doc, list):
        return [_plain(v) for v in doc]
    return doc


def read_json(data: bytes, filename: str = "plan.json", *, max_bytes: int | None = None, **options: Any) -> ImportResult:
    """Decode UTF-8 JSON (a BOM is accepted) into a plan document.

    ``max_bytes`` [B] bounds the input (default :data:`MAX_BYTES`). Raises
    :class:`kbts.errors.ImportError_` with one of the codes in the module docstring (the
    duplicate-key error names the object by its JSON path). Other options are accepted for
    interface symmetry with the CAD readers and ignored.
    """
    limit = MAX_BYTES if max_bytes is None else int(max_bytes)
    if len(data) > limit:
        raise ImportError_(f"{filename} is {len(data)} bytes, more than the limit of {limit} bytes for a JSON plan",
                           code="file_too_large")
    try:
        text = data.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        raise ImportError_(f"{filename} is not UTF-8 text (byte {exc.start})", code="invalid_json") from None
    if not text.strip():
        raise ImportError_(f"{filename} is empty", code="empty_file")
    try:
        doc = json.loads(text, object_pairs_hook=_pairs)
    except json.JSONDecodeError as exc:
        raise ImportError_(f"{filename} is not valid JSON: {exc.msg} at line {exc.lineno}, column {exc.colno}",
                           code="invalid_json") from None
    except RecursionError:
        raise ImportError_(f"{filename} is nested too deeply to be a plan", code="invalid_json") from None
    if not isinstance(doc, dict):
        raise ImportError_(f"{filename}: a plan must be a JSON object, got {type(doc).__name__}", code="invalid_type")
    dup = _first_duplicate(doc)
    if dup is not None:
        where, key = dup
        raise ImportError_(f"key {key!r} appears twice in the same object (JSON keeps only the last)",
                           code="duplicate_key", path=f"{where}.{key}" if where else key)
    return ImportResult(plan=_plain(doc), warnings=[], source_format="json")
