"""The catalogue's seed files: ``data/materials/*.yaml`` (or ``*.json``) read into records.

A record is a plain mapping as written in the file (lengths in ``*_mm`` keys, as the
standards give them); :mod:`kbts.catalog.types` turns records into entries in SI units.
Sections that are not catalogue kinds (``material_map.yaml`` of the CAD importers) are
skipped.
"""
from __future__ import annotations

import json
import logging
from pathlib import Path

import yaml

from kbts.errors import CatalogError

log = logging.getLogger(__name__)

DEFAULT_SEED_DIR = Path(__file__).resolve().parents[2] / "data" / "materials"
_YAML_LOADER = getattr(yaml, "CSafeLoader", yaml.SafeLoader)  # libyaml when present: ~10x faster

SEED_KINDS = ("bricks", "mortars", "pallets", "lintels", "rules")


def read_seed_records(dir: Path | str | None = None) -> dict[str, list[dict]]:
    """Read every ``*.yaml`` / ``*.yml`` / ``*.json`` file of ``dir``; each file is a mapping
    whose keys are among ``bricks, mortars, pallets, lintels, rules`` (lists of records)."""
    d = Path(dir) if dir is not None else DEFAULT_SEED_DIR
    if not d.is_dir():
        raise CatalogError(f"seed directory {d} does not exist", code="catalog_seed")
    out: dict[str, list[dict]] = {k: [] for k in SEED_KINDS}
    files = sorted(p for p in d.iterdir() if p.suffix in (".yaml", ".yml", ".json"))
    for p in files:
        try:
            text = p.read_text(encoding="utf-8")
            doc = json.loads(text) if p.suffix == ".json" else yaml.load(text, Loader=_YAML_LOADER)
        except (OSError, ValueError, yaml.YAMLError) as exc:
            raise CatalogError(f"cannot read seed file {p.name}: {exc}", code="catalog_seed") from None
        if doc is None:
            continue
        if not isinstance(doc, dict):
            raise CatalogError(f"seed file {p.name} must be a mapping of kinds to lists", code="catalog_seed")
        for kind, recs in doc.items():
            if kind not in out:
                # other data lives beside the catalogue (e.g. material_map.yaml for the CAD
                # importers); sections that are not catalogue kinds are not ours to read
                log.debug("seed file %s: skipping section %r", p.name, kind)
                continue
            if not isinstance(recs, list):
                raise CatalogError(f"seed file {p.name}: {kind} must be a list", code="catalog_seed")
            out[kind].extend(recs)
    for kind, recs in out.items():
        ids = [r.get("id") for r in recs]
        dup = {i for i in ids if ids.count(i) > 1}
        if dup:
            raise CatalogError(f"duplicate {kind} ids in the seed files: {sorted(dup)}", code="catalog_seed")
    log.debug("read %s seed records from %s", {k: len(v) for k, v in out.items()}, d)
    return out

