"""Masonry from a wall's build-up: which material layers are masonry, and which catalogue unit
and bond lay a masonry leaf (issue 14 §1).

The knowledge is data, ``data/materials/masonry.yaml``:

- ``materials``: shell patterns over material names (and categories, layer-set names) in the
  languages BIM tools write them, each naming a masonry *family* (clay, calcium-silicate,
  concrete-block, lightweight-concrete, aac, or the generic ``masonry``) or a reason the layer
  is not masonry (cast-in-place concrete, stud framing, plasterboard, insulation, air space,
  glazing, ...). The first matching row wins.
- ``rules``: technology rules "a leaf of family F and thickness T is laid with unit B in bond X
  on mortar M with these joints". :func:`choose_masonry` takes, of the rules whose unit is in
  the catalogue and whose thickness fits the leaf within the fit tolerance, the closest
  thickness, then the higher priority; every :class:`MasonryChoice` names its rule, as the
  program parameters do.

A leaf of the generic family (``"masonry"``) or of unknown material takes the default family's
rules first (``default_family``), then any family's. Lengths in metres.

Units the catalogue holds that no leaf rule names (a brick an administrator added to the
service's materials) are laid too: :func:`catalogue_rules` gives each a stretcher-bond rule at
its width (and, when it is of brick format, length = two widths and a joint, English-bond
rules one brick and one and a half bricks thick, :mod:`kbts.bond_bands`), of the family its name reads as (the ``materials`` table), else the
default family; they rank below the file's rules at the same fit, and are named
``catalogue:<brick id>:<bond>``.
"""
from __future__ import annotations

import fnmatch
import functools
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Iterable, Mapping, Optional

import yaml

from kbts.bond_bands import is_one_and_half, one_and_half_thickness
from kbts.errors import CatalogError

MASONRY_PATH = Path(__file__).resolve().parents[1] / "data" / "materials" / "masonry.yaml"
MM = 1e-3
GENERIC = "masonry"


@dataclass(frozen=True)
class MaterialClass:
    """What a material name is: masonry of ``family`` or not masonry because ``reason``.
    ``pattern`` is the table row that matched (None: no row matched)."""

    masonry: bool
    family: Optional[str] = None
    reason: Optional[str] = None
    pattern: Optional[str] = None
    name: Optional[str] = None


@dataclass(frozen=True)
class MasonryRule:
    """One leaf rule: ``thickness`` [m]; joints [m]; ``brick``/``mortar`` catalogue ids."""

    id: str
    name: str
    family: str
    thickness: float
    brick: str
    bond: str
    mortar: str
    bed_joint: float
    head_joint: float
    priority: int
    source: str


@dataclass(frozen=True)
class MasonryChoice:
    """The unit and bond chosen for a leaf, and the rule that chose them. ``thickness`` is the
    laid thickness [m] (the unit's width, or its length for English/Flemish bond)."""

    brick: str
    bond: str
    mortar: str
    bed_joint: float
    head_joint: float
    thickness: float
    rule: str
    family: str


@dataclass(frozen=True)
class MasonryKnowledge:
    """The parsed ``masonry.yaml``."""

    materials: tuple[tuple[str, MaterialClass], ...]
    rules: tuple[MasonryRule, ...]
    default_family: str
    fit_tolerance: float  # [m]
    fit_fraction: float  # [-]

    def tolerance(self, thickness: float) -> float:
        """Largest |leaf - rule thickness| that still fits [m]."""
        return min(self.fit_tolerance, self.fit_fraction * thickness)


def _parse(doc: Any, where: str) -> MasonryKnowledge:
    if not isinstance(doc, Mapping):
        raise CatalogError(f"{where}: expected a mapping", code="catalog_seed")
    mats = []
    for i, row in enumerate(doc.get("materials") or []):
        if not isinstance(row, Mapping) or not isinstance(row.get("pattern"), str):
            raise CatalogError(f"{where}: materials[{i}] needs a string pattern", code="catalog_seed")
        if row.get("family"):
            mats.append((row["pattern"].lower(), MaterialClass(True, family=str(row["family"]), pattern=row["pattern"])))
        elif row.get("not_masonry"):
            mats.append((row["pattern"].lower(), MaterialClass(False, reason=str(row["not_masonry"]), pattern=row["pattern"])))
        else:
            raise CatalogError(f"{where}: materials[{i}] needs family or not_masonry", code="catalog_seed")
    rules = []
    for i, r in enumerate(doc.get("leaf_rules") or []):
        try:
            rules.append(MasonryRule(
                id=str(r["id"]), name=str(r.get("name", r["id"])), family=str(r["family"]),
                thickness=float(r["thickness_mm"]) * MM, brick=str(r["brick"]), bond=str(r.get("bond", "stretcher")),
                mortar=str(r.get("mortar", "m4")), bed_joint=float(r.get("bed_joint_mm", 10)) * MM,
                head_joint=float(r.get("head_joint_mm", 10)) * MM, priority=int(r.get("priority", 0)),
                source=str(r.get("source", ""))))
        except (KeyError, TypeError, ValueError) as exc:
            raise CatalogError(f"{where}: leaf_rules[{i}] is malformed ({exc})", code="catalog_seed") from None
    return MasonryKnowledge(tuple(mats), tuple(rules), str(doc.get("default_family", "clay")),
                            float(doc.get("fit_tolerance_mm", 10)) * MM, float(doc.get("fit_tolerance_fraction", 0.05)))


@functools.lru_cache(maxsize=4)
def load_knowledge(path: str | None = None) -> MasonryKnowledge:
    """Read ``data/materials/masonry.yaml`` (or ``path``), cached."""
    p = Path(path) if path else MASONRY_PATH
    try:
        doc = yaml.safe_load(p.read_text(encoding="utf-8"))
    except (OSError, yaml.YAMLError) as exc:
        raise CatalogError(f"cannot read {p}: {exc}", code="catalog_seed") from None
    return _parse(doc, p.name)


def classify_material(names: Iterable[Optional[str]], knowledge: MasonryKnowledge | None = None) -> MaterialClass | None:
    """The class of the first name (material name, category, ...) that a table row matches;
    None when no name matches (an unknown material)."""
    k = knowledge or load_knowledge()
    for name in names:
        if not name:
            continue
        low = " ".join(str(name).lower().split())
        for pattern, cls in k.materials:
            if fnmatch.fnmatchcase(low, pattern):
                return MaterialClass(cls.masonry, cls.family, cls.reason, cls.pattern, str(name))
    return None


def bond_thickness(bond: str, brick, thickness: float | None = None, joint: float = 0.010) -> float:
    """The wall thickness a bond lays with a brick [m]: its length for English, Flemish and
    header bond, its width otherwise (as :func:`kbts.spec.check_plan` checks); English bond
    one and a half bricks thick (:mod:`kbts.bond_bands`: length + ``joint`` + width) where
    ``thickness`` [m] is that."""
    if thickness is not None and is_one_and_half(bond, thickness, brick.length, brick.width, joint):
        return one_and_half_thickness(brick.length, brick.width, joint)
    return brick.length if bond in ("english", "flemish", "header") else brick.width


CATALOGUE_PRIORITY = -100  # below every leaf rule of the file
TOL_FORMAT = 0.005  # [m] length - (2 widths + joint) of a brick-format unit


def catalogue_rules(catalog, knowledge: MasonryKnowledge | None = None) -> tuple[MasonryRule, ...]:
    """Leaf rules for the catalogue's units that no leaf rule of ``knowledge`` names (see the
    module docstring)."""
    k = knowledge or load_knowledge()
    named = {r.brick for r in k.rules}
    mortar = "m4" if "m4" in catalog.mortars else (sorted(catalog.mortars)[0] if catalog.mortars else "m4")
    out = []
    for b in sorted(catalog.bricks.values(), key=lambda b: b.id):
        if b.id in named:
            continue
        cls = classify_material([b.name, b.id], k)
        if cls is not None and not cls.masonry:
            continue
        fam = cls.family if cls is not None and cls.family != GENERIC else k.default_family
        bonds = [("stretcher", "stretcher", b.width)]
        if abs(b.length - (2 * b.width + 0.010)) <= TOL_FORMAT:
            bonds.append(("english", "english", b.length))
            bonds.append(("english-1.5", "english", one_and_half_thickness(b.length, b.width, 0.010)))
        for name, bond, t in bonds:
            what = "English bond one and a half bricks thick" if name == "english-1.5" else f"{bond} bond"
            out.append(MasonryRule(f"catalogue:{b.id}:{name}", f"{b.name}, {what} (catalogue unit)", fam, t, b.id,
                                   bond, mortar, 0.010, 0.010, CATALOGUE_PRIORITY, b.source))
    return tuple(out)


def choose_masonry(thickness: float, family: str | None, catalog, knowledge: MasonryKnowledge | None = None,
                   brick: str | None = None) -> tuple[MasonryChoice | None, str]:
    """The unit and bond for a leaf ``thickness`` [m] of ``family`` (None or ``"masonry"``:
    the default family first, then any), and a text saying which rule chose it or why none.

    ``brick`` (a catalogue id named by the material map or the file) restricts the rules to
    that unit; when no rule lays it at this thickness, a stretcher or English bond whose
    thickness fits is used (rule ``material-map``).
    """
    k = knowledge or load_knowledge()
    tol = k.tolerance(thickness)
    rules = k.rules + catalogue_rules(catalog, k)
    fits = [r for r in rules if r.brick in catalog.bricks and abs(r.thickness - thickness) <= tol + 1e-9]
    if brick is not None:
        own = [r for r in fits if r.brick == brick]
        if own:
            fits = own
        elif brick in catalog.bricks:
            b = catalog.bricks[brick]
            for bond, t in (("stretcher", b.width), ("english", b.length),
                            ("english", one_and_half_thickness(b.length, b.width, 0.010))):
                if abs(t - thickness) <= tol + 1e-9:
                    return (MasonryChoice(brick, bond, "m4", 0.010, 0.010, t, "material-map", family or GENERIC),
                            f"brick {brick} named by the material map, {bond} bond")
    generic = family in (None, GENERIC)
    order = [k.default_family] if generic else [family]
    for fam in order:
        cands = [r for r in fits if r.family == fam]
        if cands:
            break
    else:
        cands = fits if generic else []
    if not cands:
        fam_text = f"{family} " if family and not generic else ""
        near = sorted({round(r.thickness * 1e3, 1) for r in rules if r.brick in catalog.bricks
                       and (generic or r.family == family)})
        return None, (f"no catalogue unit lays a {fam_text}leaf {thickness * 1e3:.1f} mm thick "
                      f"(rules for {', '.join(f'{t:g}' for t in near) or 'no'} mm)")
    best = min(cands, key=lambda r: (round(abs(r.thickness - thickness) * 1e4), -r.priority, r.id))
    b = catalog.bricks[best.brick]
    if best.mortar not in catalog.mortars:
        return None, f"rule {best.id} names mortar {best.mortar!r}, which the catalogue lacks"
    return (MasonryChoice(best.brick, best.bond, best.mortar, best.bed_joint, best.head_joint,
                          bond_thickness(best.bond, b, best.thickness, best.head_joint), best.id, best.family),
            f"rule {best.id}")


__all__ = ["MaterialClass", "MasonryChoice", "MasonryKnowledge", "MasonryRule", "bond_thickness",
           "catalogue_rules", "choose_masonry", "classify_material", "load_knowledge"]
