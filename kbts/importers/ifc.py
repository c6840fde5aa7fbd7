"""IFC wall plans: the masonry of ``IfcWall`` elements -> a plan document (issue 14).

Read with ifcopenshell: units (``util.unit``), placements, materials (``util.element``) and,
for bodies that are not plain extrusions, the geometry kernel (``ifcopenshell.geom``, world
coordinates). The steps (see :mod:`kbts.importers.ifc_walls` for one wall):

1. every wall's axis, body, storey and build-up; each masonry layer becomes a leaf, its unit
   and bond chosen by the catalogue's rules (:mod:`kbts.masonry_choice`); non-masonry and
   unreadable walls are skipped with one warning each naming the element (GlobalId, name) and
   why (``strict=True`` refuses instead);
2. junctions rebuilt (:mod:`kbts.importers.junction_rebuild`): axes extended or trimmed to
   where walls meet, so the layout bonds corners and T's; stacked storeys are not junctions;
3. gables as stepped strips, openings from the real voids cut to each wall
   (:mod:`kbts.importers.plan_walls`);
4. a model far from the origin moved to a local origin (the shift back is in the summary);
5. walls all on one storey off the ground (a storey imported on its own): ``site.floor``, the
   slab the vehicle stands on to build them (:mod:`kbts.importers.ifc_floor`).

The file is refused (``no_walls``) only when no masonry remains, with a message that says
what was found. Options (:class:`~kbts.importers.cad_common.ImportOptions`): ``name``,
``defaults``, ``site``, ``material_map``, ``strict``, ``storeys``, ``catalog``, ``junctions``
and the size limits.
"""
from __future__ import annotations

import logging
import math
from pathlib import Path
from typing import Any

import numpy as np

from kbts.importers import ImportResult
from kbts.importers.cad_common import CadImportError, ImportOptions, check_size, plan_document


log = logging.getLogger(__name__)





def read_ifc_bytes(data: bytes, filename: str = "plan.ifc", **options: Any) -> tuple[dict, list[str]]:
    """Parse an IFC file's bytes into ``(plan document, warnings)`` (see :func:`read_ifc_full`)."""
    doc, warnings, _ = read_ifc_full(data, filename, **options)
    return doc, warnings


def read_ifc_full(data: bytes, filename: str = "plan.ifc", **options: Any) -> tuple[dict, list[str], dict]:
    """Parse an IFC file's bytes into ``(plan document, warnings, import summary)``.

    ``options`` are those of :class:`~kbts.importers.cad_common.ImportOptions` (``name``,
    ``defaults``, ``site``, ``material_map``, ``max_bytes``, ``max_entities``).
    Raises :class:`~kbts.importers.cad_common.CadImportError` (codes ``empty_file``,
    ``file_too_large``, ``invalid_ifc``, ``too_many_entities``, ``no_walls``).
    """
    opts = ImportOptions.from_kwargs(options)
    check_size(data, opts, "IFC")
    n_entities = bytes(data).count(b"\n#") + bytes(data[:1]).count(b"#")  # one instance per line
    if n_entities > opts.max_entities:
        raise CadImportError(f"the IFC file has {n_entities} entity instances, more than the limit "
                             f"of {opts.max_entities}", code="too_many_entities")
    warnings: list[str] = []
    data = bytes(data)
    if data.startswith(b"\xef\xbb\xbf"):  # a UTF-8 byte order mark: not STEP, but common
        data = data[3:]
        warnings.append("the IFC file starts with a UTF-8 byte order mark; ignored")
    model = _open(data)
    tail = bytes(data[-256:]).rstrip()
    if b"END-ISO-10303-21" not in tail:
        if not opts.allow_truncated:
            raise CadImportError("the IFC file is truncated: it does not end with END-ISO-10303-21;",
                                 code="truncated_file")
        warnings.append("the IFC file does not end with END-ISO-10303-21; it may be truncated")
    walls, summary = read_walls(model, opts, warnings)
    name = _project_name(model) or Path(filename).stem
    doc = plan_document(name, walls, opts)
    site = doc.get("site") or {}
    if "floor" not in site:  # a storey off the ground: the vehicle stands on its slab (kbts.site_floor)
        floor = storey_floor(model, walls, _unit_scale(model), summary.get("origin_shift"), warnings)
        if floor is not None:
            holes = floor.pop("obstacles", [])
            site = {**site, "floor": floor}
            if holes:
                site["obstacles"] = list(site.get("obstacles") or []) + holes
            doc["site"] = site
            summary["floor"] = {"z": floor["z"], "outline_points": len(floor.get("outline") or []),
                                "slab_openings": len(holes)}
    return doc, warnings, summary


def read_ifc(data: bytes, filename: str = "plan.ifc", **options: Any) -> ImportResult:
    """The ``kbts.importers`` reader for ``.ifc``: :func:`read_ifc_bytes` as an ImportResult."""
    plan, warnings, summary = read_ifc_full(data, filename, **options)
    return ImportResult(plan=plan, warnings=warnings, source_format="ifc", summary=summary)


def read_ifc_file(path: Path | str, **options: Any) -> tuple[dict, list[str]]:
    """:func:`read_ifc_bytes` on a file's content."""
    p = Path(path)
    return read_ifc_bytes(p.read_bytes(), p.name, **options)



from kbts.importers.ifc_floor import storey_floor  # noqa: E402
from kbts.importers.ifc_parse import _open, _project_name, _unit_scale  # noqa: E402
from kbts.importers.ifc_summary import read_walls  # noqa: E402
