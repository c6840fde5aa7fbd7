"""The JSON plan reader: bytes -> plan document (``wallbuilder/plan@1``)."""
from __future__ import annotations

import json
from typing import Any

from kbts.errors import ImportError_
from kbts.importers import ImportResult


def read_json(data: bytes, filename: str = "plan.json", **options: Any) -> ImportResult:
    """Decode UTF-8 JSON (a BOM is accepted) into a plan document.

    Raises :class:`kbts.errors.ImportError_` with code ``invalid_json`` naming the line and
    column when the bytes are not JSON, or ``invalid_type`` when the top level is not an object.
    Options are accepted for interface symmetry and ignored.
    """
    try:
        text = data.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        raise ImportError_(f"{filename} is not UTF-8 text (byte {exc.start})", code="invalid_json") from None
    try:
        doc = json.loads(text)
    except json.JSONDecodeError as exc:
        raise ImportError_(f"{filename} is not valid JSON: {exc.msg} at line {exc.lineno}, column {exc.colno}",
                           code="invalid_json") from None
    if not isinstance(doc, dict):
        raise ImportError_(f"{filename}: a plan must be a JSON object, got {type(doc).__name__}", code="invalid_type")
    return ImportResult(plan=doc, warnings=[], source_format="json")
