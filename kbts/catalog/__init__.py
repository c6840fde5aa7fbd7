"""The materials catalogue: brick, mortar, pallet and lintel types and technology rules.

- :mod:`kbts.catalog.types`: the entries (frozen dataclasses, SI units) and :class:`Catalog`
  with its lookups;
- :mod:`kbts.catalog.seed`: the seed files under ``data/materials/``;
- :mod:`kbts.catalog.db`: the catalogue tables (SQLAlchemy), seeding and loading;
- :mod:`kbts.catalog.rules`: technology rules resolved into the program's motion parameters.

Imports run one way: ``seed`` <- ``types`` <- ``rules`` <- ``db``.
"""
from kbts.catalog.db import load_catalog, seed_database
from kbts.catalog.seed import DEFAULT_SEED_DIR, SEED_KINDS, read_seed_records
from kbts.catalog.types import (
    MM,
    TOL_WIDTH,
    BrickType,
    Catalog,
    LintelType,
    MortarType,
    PalletType,
    TechnologyRule,
)

__all__ = [
    "MM", "TOL_WIDTH", "DEFAULT_SEED_DIR", "SEED_KINDS", "BrickType", "Catalog", "LintelType", "MortarType",
    "PalletType", "TechnologyRule", "load_catalog", "read_seed_records", "seed_database",
]
