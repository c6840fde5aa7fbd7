"""Reading plan files: JSON here; DXF and IFC in ``dxf.py`` / ``ifc.py`` (CAD importers).

:func:`read_plan_file` and :func:`read_plan_bytes` dispatch on the file's suffix through
:data:`READERS`, which maps a suffix to ``"module:function"``. A reader is called as
``function(data: bytes, filename: str, **options) -> ImportResult`` and returns a plan
*document* (a dict in the ``wallbuilder/plan@1`` JSON format, ready for
:func:`kbts.spec.parse_plan`), never a parsed plan. Readers are imported lazily, so a missing
optional reader only fails for its own format. To add a format, add a module with a reader
function and an entry in :data:`READERS` (or call :func:`register_reader`).
"""
from __future__ import annotations

import importlib
import logging
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Literal

from kbts.errors import ImportError_

log = logging.getLogger(__name__)

SourceFormat = Literal["json", "dxf", "ifc"]


@dataclass(frozen=True)
class ImportResult:
    """What a reader returns: the plan document, warnings for the user, and the format read."""

    plan: dict
    warnings: list[str] = field(default_factory=list)
    source_format: SourceFormat = "json"
    #: what the import read (CAD formats): walls read, laid, skipped by reason, leaves,
    #: storeys, openings, the local-origin shift and, per plan wall, its source element
    summary: dict = field(default_factory=dict)


Reader = Callable[..., ImportResult]

# suffix (lower case, with the dot) -> "module:function"
READERS: dict[str, str] = {
    ".json": "kbts.importers.json_plan:read_json",
    ".dxf": "kbts.importers.dxf:read_dxf",
    ".ifc": "kbts.importers.ifc:read_ifc",
}


def register_reader(suffix: str, target: str) -> None:
    """Map ``suffix`` (e.g. ``".dxf"``) to a reader ``"module:function"``."""
    READERS[suffix.lower() if suffix.startswith(".") else "." + suffix.lower()] = target


def _reader_for(filename: str) -> Reader:
    suffix = Path(filename).suffix.lower()
    target = READERS.get(suffix)
    if target is None:
        known = ", ".join(sorted(READERS))
        raise ImportError_(
            f"unsupported plan format {suffix or '(no suffix)'!r} for {Path(filename).name!r}: use one of {known}",
            code="unsupported_format",
        )
    module_name, func_name = target.split(":")
    try:
        module = importlib.import_module(module_name)
    except ModuleNotFoundError as exc:
        if exc.name != module_name:
            raise
        raise ImportError_(f"reading {suffix} plans is not available in this installation",
                           code="unsupported_format") from None
    return getattr(module, func_name)


def read_plan_bytes(data: bytes, filename: str, **options: Any) -> ImportResult:
    """Read a plan from the bytes of a file called ``filename`` (its suffix picks the reader)."""
    reader = _reader_for(filename)
    result = reader(data, filename, **options)
    log.debug("read %s plan %s (%d warnings)", result.source_format, filename, len(result.warnings))
    return result


def read_plan_file(path: Path | str, **options: Any) -> ImportResult:
    """Read a plan file (``.json``, ``.dxf``, ``.ifc``)."""
    p = Path(path)
    _reader_for(p.name)  # fail on the format before touching the file
    try:
        data = p.read_bytes()
    except OSError as exc:
        raise ImportError_(f"cannot read plan file {str(p)!r}: {exc.strerror or exc}", code="file_not_readable") from None
    return read_plan_bytes(data, p.name, **options)


__all__ = ["ImportError_", "ImportResult", "READERS", "read_plan_bytes", "read_plan_file", "register_reader"]
