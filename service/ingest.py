"""From uploaded bytes to a validated, stored-ready plan (no HTTP here).

JSON is read in-process (``kbts.importers.read_plan_bytes``); DXF and IFC go through
:mod:`service.sandbox`. Every plan is then validated with ``kbts.spec.parse_plan`` and checked
against the catalogue with ``kbts.spec.check_plan``; errors carry the field's JSON path.
"""
from __future__ import annotations

import gc
import threading
from contextlib import contextmanager
from dataclasses import dataclass, field
from typing import Any

from motion.errors import WallbuilderError

from service.api.safejson import first_nul
from service.jobs.runner import load_inputs, optional_import
from service.sandbox import parse_in_sandbox
from service.settings import Settings

SANDBOXED = (".dxf", ".ifc")


@dataclass(frozen=True)
class Ingested:
    document: dict
    name: str
    summary: dict
    warnings: list[str] = field(default_factory=list)
    source_format: str = "json"


def read_upload(data: bytes, filename: str, settings: Settings,
                options: dict | None = None) -> tuple[dict, list[str], str]:
    """``(plan document, warnings, source format)`` from a file's bytes; ``options`` are the
    importer's (``kbts.importers.cad_common.ImportOptions``, checked by :func:`check_import_options`)."""
    if filename.lower().endswith(SANDBOXED):  # masonry is chosen from the service's own catalogue
        res = parse_in_sandbox(data, filename, timeout_s=settings.sandbox_timeout_s,
                               memory_bytes=settings.sandbox_memory_bytes, options=options,
                               catalog=service_catalog(settings))
        return res.plan, res.warnings, res.source_format
    importers = optional_import("kbts.importers", "plan import (kbts.importers)")
    res = importers.read_plan_bytes(data, filename, **(options or {}))
    return res.plan, list(res.warnings), res.source_format


def service_catalog(settings: Settings):
    """The catalogue in the service's database (what an admin added included), for the CAD
    importers' masonry choice; None (the importers use the seed files) when it is not loaded."""
    from kbts.catalog import load_catalog
    from kbts.errors import CatalogError

    try:
        return load_catalog(settings.database_url)
    except CatalogError:
        return None


def summarise(plan) -> dict:
    """A short description of a validated ``WallPlan`` (lengths in metres)."""
    walls = plan.walls
    return {
        "units": plan.units,
        "walls": len(walls),
        "openings": sum(len(w.openings) for w in walls),
        "wall_length_m": round(sum(w.length for w in walls), 6),
        "max_height_m": round(max(w.height for w in walls), 6),
        "bricks": sorted({w.brick for w in walls}),
        "pallets": plan.pallets if isinstance(plan.pallets, str) else len(plan.pallets),
    }


_gc_lock = threading.Lock()
_gc_holders = 0
_bulk_state = {"was_enabled": True}


@contextmanager
def bulk_allocation():
    """No cyclic garbage collection while a big plan is validated: its hundreds of thousands
    of small objects (none in cycles) would trigger a full collection every few thousand, a
    quarter of the validation time. Process-wide (gc is), counted across threads, restored when
    the last holder leaves; memory is still freed by reference counting meanwhile."""
    global _gc_holders
    with _gc_lock:
        if _gc_holders == 0:
            _bulk_state["was_enabled"] = gc.isenabled()
            gc.disable()
        _gc_holders += 1
    try:
        yield
    finally:
        with _gc_lock:
            _gc_holders -= 1
            if _gc_holders == 0 and _bulk_state["was_enabled"]:
                gc.enable()


def ingest_document(document: dict, settings: Settings, *, warnings: list[str] = (), source_format: str = "json",
                    ) -> Ingested:
    with bulk_allocation():
        plan, _catalog = load_inputs(document, settings.database_url)
    return Ingested(document=document, name=(plan.name or "unnamed")[:200], summary=summarise(plan),
                    warnings=list(warnings), source_format=source_format)


# Import limits stay the service's: an upload may not raise them.
_SERVICE_ONLY_OPTIONS = {"max_bytes", "max_entities", "max_walls"}


def check_import_options(options: Any) -> dict:
    """The per-upload importer options (a JSON object of ``ImportOptions`` fields: material_map,
    defaults, site, wall_layer, thickness, height, ...), or ``InvalidRequest`` naming the field."""
    import dataclasses

    from service.errors import InvalidRequest

    if not isinstance(options, dict):
        raise InvalidRequest("options must be a JSON object", code="invalid_options", path="options")
    cad = optional_import("kbts.importers.cad_common", "CAD import (kbts.importers)")
    known = {f.name for f in dataclasses.fields(cad.ImportOptions)} - _SERVICE_ONLY_OPTIONS
    for key in options:
        if key not in known:
            raise InvalidRequest(f"unknown import option {key!r} (known: {sorted(known)})",
                                 code="unknown_option", path=f"options.{key}")
    try:
        cad.ImportOptions.from_kwargs(options)
    except WallbuilderError as exc:
        raise InvalidRequest(exc.message, code=exc.code, path=f"options.{exc.path}" if exc.path else "options") from None
    return options


def ingest_file(data: bytes, filename: str, settings: Settings, options: dict | None = None) -> Ingested:
    document, warnings, fmt = read_upload(data, filename, settings, options)
    nul = first_nul(document)
    if nul is not None:
        from service.errors import InvalidRequest

        raise InvalidRequest("text may not contain NUL (\\u0000) characters", code="nul_character", path=nul)
    return ingest_document(document, settings, warnings=warnings, source_format=fmt or "json")
