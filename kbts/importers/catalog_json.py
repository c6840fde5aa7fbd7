"""A :class:`kbts.catalog.Catalog` as plain JSON and back, so that a parser in another process
(the service's CAD sandbox, :mod:`service.sandbox`) chooses masonry from the service's own
catalogue (its database's materials, admin additions included), not from the seed files.

The document is ``{kind: [record, ...]}`` for the kinds bricks, mortars, pallets, lintels and
rules, each record the entry's dataclass fields in SI units (as :mod:`kbts.catalog.db` stores
them). It is trusted input (the parent process writes it), never a request's.
"""
from __future__ import annotations

import dataclasses
from typing import Any, Mapping

from kbts.errors import CatalogError

KINDS = ("bricks", "mortars", "pallets", "lintels", "rules")


def catalog_to_json(catalog) -> dict[str, list[dict]]:
    """The catalogue's entries as JSON-ready records."""
    out: dict[str, list[dict]] = {}
    for kind in KINDS:
        rows = []
        for item in getattr(catalog, kind).values():
            rec = {}
            for f in dataclasses.fields(item):
                v = getattr(item, f.name)
                rec[f.name] = dict(v) if isinstance(v, Mapping) else v
            rows.append(rec)
        out[kind] = rows
    return out


def catalog_from_json(doc: Mapping[str, Any]):
    """The :class:`kbts.catalog.Catalog` of a :func:`catalog_to_json` document."""
    from kbts.catalog import BrickType, Catalog, LintelType, MortarType, PalletType, TechnologyRule

    types = {"bricks": BrickType, "mortars": MortarType, "pallets": PalletType, "lintels": LintelType,
             "rules": TechnologyRule}
    try:
        return Catalog(**{kind: {r["id"]: types[kind](**r) for r in doc.get(kind, [])} for kind in KINDS})
    except (KeyError, TypeError, AttributeError) as exc:
        raise CatalogError(f"malformed catalogue document: {exc}", code="catalog_record") from None


__all__ = ["catalog_from_json", "catalog_to_json"]
