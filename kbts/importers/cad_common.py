"""Shared pieces of the CAD importers (``kbts.importers.dxf``, ``kbts.importers.ifc``).

Both importers turn a CAD file into a plan *document* (a dict in the ``wallbuilder/plan@1``
JSON format of issue 2 §2, in metres, ready for :func:`kbts.spec.parse_plan`) plus a list of
warnings. This module holds what they share: the import options, the error codes, the
material-name to brick-type table, size limits and number hygiene.

Error codes raised here (all :class:`kbts.errors.ImportError_`, so PlanError-derived):

``empty_file``      the upload has no bytes (or only whitespace)
``file_too_large``  more bytes than ``ImportOptions.max_bytes`` (the API maps it to 413)
``invalid_dxf``     ezdxf cannot make a drawing of it even in recover mode
``invalid_ifc``     ifcopenshell cannot parse it as STEP/IFC
``no_wall_layer``   a DXF without the wall layer (the message lists the layers it has)
``no_walls``        nothing usable remains after the unmappable elements were skipped
``truncated_file``  the file lacks its end marker (IFC ``END-ISO-10303-21;``, DXF ``EOF``);
                    ``allow_truncated=True`` reads what is there, with a warning
``too_many_entities`` more entities than ``ImportOptions.max_entities``
``too_many_walls``  more walls than ``ImportOptions.max_walls``
``invalid_options`` an import option of the wrong type or value
"""
from __future__ import annotations

import fnmatch
import logging
import math
from dataclasses import dataclass, field, fields
from pathlib import Path
from typing import Any, Iterable, Mapping

import yaml

from kbts.errors import ImportError_

log = logging.getLogger(__name__)

PLAN_SCHEMA = "wallbuilder/plan@1"
MATERIAL_MAP_PATH = Path(__file__).resolve().parents[2] / "data" / "materials" / "material_map.yaml"
ROUND_DIGITS = 9  # [m] coordinates are rounded to 1 nm to drop float noise of unit scaling

#: Upload limits: beyond these an import fails fast instead of exhausting the worker.
DEFAULT_MAX_BYTES = 64 * 1024 * 1024  # [B]
DEFAULT_MAX_ENTITIES = 500_000
DEFAULT_MAX_WALLS = 10_000  # a plan beyond this is not a building site's wall plan


class CadImportError(ImportError_):
    """A CAD file that cannot be turned into a plan; ``code`` says why (see module doc)."""

    code = "cad_import_error"


@dataclass(frozen=True)
class OpeningDefaults:
    """Heights used when a drawing gives an opening's width but not its sill/head [m]."""

    door_head: float = 2.1
    window_sill: float = 0.9
    window_head: float = 2.1
    opening_sill: float = 0.0
    opening_head: float = 2.1


@dataclass(frozen=True)
class ImportOptions:
    """Options common to the CAD importers (all lengths in metres).

    ``defaults`` and ``site`` are copied into the plan document as they are (their units are
    the document's: metres). ``material_map`` entries (shell patterns -> brick id) are tried
    before the catalogue's table. ``wall_layer``/``layer_thickness``/... are DXF-only;
    ``min_thickness``/``max_thickness`` bound the face-pairing search of the DXF face form.
    """

    name: str | None = None
    defaults: Mapping[str, Any] | None = None
    site: Mapping[str, Any] | None = None
    material_map: Any = None  # Mapping[str, str] | list[(pattern, brick)] | None
    # DXF
    wall_layer: str | None = None  # None: WALLS, else found by name (kbts.importers.dxf_layers)
    layer_thickness: Mapping[str, float] | None = None
    thickness: float = 0.1025  # [m] default wall thickness when a drawing gives none
    height: float = 2.4  # [m] default wall height when a drawing gives none
    base_z: float = 0.0  # [m]
    units: str | None = None  # "mm" | "cm" | "m" | "in" | "ft": when $INSUNITS is unitless
    form: str = "auto"  # "auto" | "centre" | "faces"
    min_thickness: float = 0.05  # [m]
    max_thickness: float = 0.60  # [m]
    max_opening_width: float = 4.0  # [m] a wider gap in a face line separates two walls
    openings: OpeningDefaults = field(default_factory=OpeningDefaults)
    allow_truncated: bool = False
    # masonry choice, storeys, strictness (issue 14)
    strict: bool = False  # refuse on the first skipped element instead of skipping it
    storeys: Any = None  # storey names to import (list, or one comma-separated string); None: all
    catalog: Any = None  # the kbts.catalog.Catalog units are chosen from (default: the seed files)
    junctions: bool = True  # rebuild junctions (extend/trim axes to where walls meet)
    masonry: bool = True  # DXF: choose units and bonds, skip what cannot be laid (False: walls as drawn)
    # limits
    max_bytes: int = DEFAULT_MAX_BYTES
    max_entities: int = DEFAULT_MAX_ENTITIES
    max_walls: int = DEFAULT_MAX_WALLS

    @classmethod
    def from_kwargs(cls, options: Mapping[str, Any]) -> "ImportOptions":
        """Build from the ``**options`` of ``read_plan_bytes``; unknown keys are ignored
        (they may be meant for another format), wrong types raise ``invalid_options``."""
        known = {f.name for f in fields(cls)}
        kwargs = {k: v for k, v in options.items() if k in known and v is not None}
        op = kwargs.get("openings")
        if isinstance(op, Mapping):
            try:
                kwargs["openings"] = OpeningDefaults(**{k: float(v) for k, v in op.items()})
            except (TypeError, ValueError) as exc:
                raise CadImportError(f"bad opening defaults: {exc}", code="invalid_options",
                                     path="openings") from None
        for name in ("thickness", "height", "base_z", "min_thickness", "max_thickness",
                     "max_opening_width"):
            if name in kwargs:
                v = kwargs[name]
                if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
                    raise CadImportError(f"option {name} must be a finite number (metres), got {v!r}",
                                         code="invalid_options", path=name)
                kwargs[name] = float(v)
        if kwargs.get("form", "auto") not in ("auto", "centre", "center", "faces"):
            raise CadImportError("option form must be 'auto', 'centre' or 'faces'",
                                 code="invalid_options", path="form")
        if "strict" in kwargs:
            kwargs["strict"] = _as_bool(kwargs["strict"], "strict")
        for flag in ("junctions", "masonry"):
            if flag in kwargs:
                kwargs[flag] = _as_bool(kwargs[flag], flag)
        cat = kwargs.get("catalog")
        if cat is not None and not (hasattr(cat, "bricks") and hasattr(cat, "lintel_for")):
            raise CadImportError("option catalog must be a kbts.catalog.Catalog (it cannot come from a file or a "
                                 "request)", code="invalid_options", path="catalog")
        st = kwargs.get("storeys")
        if st is not None and not isinstance(st, (str, list, tuple)):
            raise CadImportError("option storeys must be a storey name or a list of names",
                                 code="invalid_options", path="storeys")
        return cls(**kwargs)

    def storey_filter(self) -> set[str] | None:
        """The storey names to import, or None for all."""
        st = self.storeys
        if st is None:
            return None
        names = [x.strip() for x in st.split(",")] if isinstance(st, str) else [str(x).strip() for x in st]
        return {x for x in names if x} or None

    def the_catalog(self):
        """The catalogue to choose units from: the ``catalog`` option, else the seed files'."""
        if self.catalog is not None:
            return self.catalog
        return _seed_catalog()


def _as_bool(v: Any, name: str) -> bool:
    if isinstance(v, bool):
        return v
    if isinstance(v, str) and v.strip().lower() in ("true", "yes", "1", "on", "false", "no", "0", "off"):
        return v.strip().lower() in ("true", "yes", "1", "on")
    raise CadImportError(f"option {name} must be true or false, got {v!r}", code="invalid_options", path=name)


_SEED = None


def _seed_catalog():
    global _SEED
    if _SEED is None:
        from kbts.catalog import Catalog

        _SEED = Catalog.from_seed()
    return _SEED


def check_size(data: bytes, options: ImportOptions, fmt: str) -> None:
    """Reject empty and oversized uploads before any parser sees them."""
    if not isinstance(data, (bytes, bytearray, memoryview)):
        raise CadImportError(f"{fmt} input must be bytes", code="invalid_options")
    if len(data) > options.max_bytes:
        raise CadImportError(
            f"{fmt} file is {len(data)} bytes, more than the limit of {options.max_bytes} bytes",
            code="file_too_large")
    if not bytes(data[:4096]).strip() and not bytes(data).strip():
        raise CadImportError(f"the {fmt} file is empty", code="empty_file")


# ---------------------------------------------------------------- material map

def load_material_map(path: Path | str | None = None) -> list[tuple[str, str]]:
    """Read the material-name -> brick-id table (``data/materials/material_map.yaml``).

    Returns ``[(pattern, brick_id), ...]`` in file order; patterns are shell-style
    (``fnmatch``), matched case-insensitively against the whole material name.
    """
    p = Path(path) if path is not None else MATERIAL_MAP_PATH
    try:
        doc = yaml.safe_load(p.read_text(encoding="utf-8"))
    except (OSError, yaml.YAMLError) as exc:
        raise CadImportError(f"cannot read the material map {p}: {exc}", code="invalid_options") from None
    rows = doc.get("mappings") if isinstance(doc, dict) else None
    if not isinstance(rows, list):
        raise CadImportError(f"{p}: expected a 'mappings' list", code="invalid_options")
    table = []
    for i, row in enumerate(rows):
        if not (isinstance(row, dict) and isinstance(row.get("pattern"), str)
                and isinstance(row.get("brick"), str)):
            raise CadImportError(f"{p}: mappings[{i}] needs string 'pattern' and 'brick'",
                                 code="invalid_options", path=f"mappings[{i}]")
        table.append((row["pattern"], row["brick"]))
    return table


def material_table(override: Any = None, path: Path | str | None = None) -> list[tuple[str, str]]:
    """The effective table: the per-call ``override`` (dict or pairs) first, then the file's."""
    extra: list[tuple[str, str]] = []
    if override:
        items: Iterable = override.items() if isinstance(override, Mapping) else override
        try:
            extra = [(str(p), str(b)) for p, b in items]
        except (TypeError, ValueError):
            raise CadImportError("material_map must map patterns to brick ids",
                                 code="invalid_options", path="material_map") from None
    return extra + load_material_map(path)


def map_material(names: Iterable[str], table: list[tuple[str, str]]) -> str | None:
    """The brick id of the first material name that matches a table pattern, else None."""
    for name in names:
        if not name:
            continue
        low = name.strip().lower()
        for pattern, brick in table:
            if fnmatch.fnmatchcase(low, pattern.lower()):
                return brick
    return None


# ---------------------------------------------------------------- document helpers

def r(x: float) -> float:
    """Round a length [m] to ``ROUND_DIGITS`` (and turn -0.0 into 0.0)."""
    v = round(float(x), ROUND_DIGITS)
    return 0.0 if v == 0 else v


def unique_id(wanted: str, used: set[str]) -> str:
    """``wanted`` or ``wanted-2``, ``wanted-3``... whichever is not in ``used`` (then add it)."""
    base = wanted.strip() or "W"
    cand, k = base, 2
    while cand in used:
        cand = f"{base}-{k}"
        k += 1
    used.add(cand)
    return cand


#: plan defaults of an imported document when neither the file nor the ``defaults`` option
#: gives them (a CAD file names no mortar; the brick falls back when no material maps)
IMPORT_DEFAULTS: dict[str, Any] = {"brick": "uk-215x102.5x65", "mortar": "m4", "bond": "stretcher"}


def plan_document(name: str, walls: list[dict], options: ImportOptions) -> dict:
    """Assemble the plan document (units "m") around the imported walls.

    ``defaults`` is :data:`IMPORT_DEFAULTS` updated with the ``defaults`` option (whose
    lengths, like everything in the document, are metres).
    """
    if len(walls) > options.max_walls:
        raise CadImportError(f"the file holds {len(walls)} walls, more than the limit of "
                             f"{options.max_walls}", code="too_many_walls")
    doc: dict[str, Any] = {"schema": PLAN_SCHEMA, "name": options.name or name, "units": "m"}
    doc["defaults"] = {**IMPORT_DEFAULTS, **dict(options.defaults or {})}
    if options.site:
        doc["site"] = dict(options.site)
    doc["walls"] = walls
    doc["pallets"] = "auto"
    return doc
