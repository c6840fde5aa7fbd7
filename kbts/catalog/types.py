"""The catalogue's entry types: brick, mortar, pallet and lintel types, technology rules,
and :class:`Catalog`, all of them keyed by id.

Frozen dataclasses in SI units (m, kg, kg/m^3, s). A :class:`Catalog` is built either from
the seed files (:meth:`Catalog.from_seed`, :mod:`kbts.catalog.seed`) or from the catalogue
database (:func:`kbts.catalog.db.load_catalog`). Records give lengths in millimetres
(``*_mm`` keys); ``*_from_record`` converts them.

Lookups raise :class:`kbts.errors.CatalogError` with a "did you mean".
"""
from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from types import MappingProxyType
from typing import Any, Mapping, Optional

from kbts.catalog.seed import read_seed_records
from kbts.errors import CatalogError, did_you_mean

TOL_WIDTH = 0.0125  # 12.5 mm: a lintel may be this much narrower/wider than the wall [m]
MM = 1e-3


@dataclass(frozen=True)
class BrickType:
    """A brick or block. Dimensions as laid: length along the wall, width across, height up.

    length, width, height [m]; mass [kg]; tolerance: permitted deviation of the length either
    way [m]; min_cut_fraction: shortest cut allowed, as a fraction of the length.
    """

    id: str
    name: str
    length: float
    width: float
    height: float
    mass: float
    tolerance: float
    min_cut_fraction: float
    source: str

    @property
    def volume(self) -> float:
        """Gross volume [m^3]."""
        return self.length * self.width * self.height


@dataclass(frozen=True)
class MortarType:
    """A masonry mortar: joint ranges [m], fresh density [kg/m^3], open time [s]."""

    id: str
    name: str
    bed_joint_min: float
    bed_joint_max: float
    head_joint_min: float
    head_joint_max: float
    density: float
    open_time_s: float
    source: str


@dataclass(frozen=True)
class PalletType:
    """A pallet with its stacking pattern.

    length (x) and width (y) of the pallet footprint [m]; height: deck height of the empty
    pallet [m]; rows (along y) x columns (along x) x layers; slot_pitch_x / slot_pitch_y:
    centre spacing of the slots [m]; layer_height: spacing of the layers [m] (None: the
    brick's height); brick_orientation: "length_x" (brick length along the pallet's x) or
    "length_y"; brick: the brick type this pattern is made for (None: any brick that fits the
    slots); mass: empty pallet [kg].
    """

    id: str
    name: str
    length: float
    width: float
    height: float
    rows: int
    columns: int
    layers: int
    slot_pitch_x: float
    slot_pitch_y: float
    layer_height: Optional[float]
    brick_orientation: str
    source: str
    brick: Optional[str] = None
    mass: float = 0.0

    @property
    def capacity(self) -> int:
        """Bricks on a full pallet."""
        return self.rows * self.columns * self.layers


@dataclass(frozen=True)
class LintelType:
    """A lintel over an opening. length, height, width, min_bearing (each side) [m]; mass [kg]."""

    id: str
    name: str
    length: float
    height: float
    width: float
    min_bearing: float
    mass: float
    source: str
    material: str = "concrete"

    @property
    def max_span(self) -> float:
        """Largest clear opening this lintel spans with its minimum bearing on both sides [m]."""
        return self.length - 2.0 * self.min_bearing


@dataclass(frozen=True)
class TechnologyRule:
    """One technology rule (issue 4 §6): parameters for a brick type and/or mortar.

    ``brick`` / ``mortar`` None means the rule applies to any. ``parameters`` maps parameter
    names to values in SI units (see :mod:`kbts.catalog.rules` for the names). A more specific rule
    (brick and mortar > brick > mortar > any) overrides a less specific one; ``priority``
    breaks ties between rules of the same specificity (higher wins).
    """

    id: str
    name: str
    source: str
    brick: Optional[str]
    mortar: Optional[str]
    parameters: Mapping[str, Any]
    priority: int = 0

    def __post_init__(self) -> None:
        if not isinstance(self.parameters, MappingProxyType):
            object.__setattr__(self, "parameters", MappingProxyType(dict(self.parameters)))

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, TechnologyRule):
            return NotImplemented
        return (self.id, self.name, self.source, self.brick, self.mortar, dict(self.parameters), self.priority) == (
            other.id, other.name, other.source, other.brick, other.mortar, dict(other.parameters), other.priority)

    def __hash__(self) -> int:
        return hash((self.id, self.brick, self.mortar))


def _entry(table: Mapping[str, Any], key: str, what: str, code: str) -> Any:
    try:
        return table[key]
    except KeyError:
        raise CatalogError(f"unknown {what} type {key!r}{did_you_mean(key, table)}", code=code) from None


@dataclass(frozen=True)
class Catalog:
    """All catalogue entries, keyed by id."""

    bricks: Mapping[str, BrickType] = field(default_factory=dict)
    mortars: Mapping[str, MortarType] = field(default_factory=dict)
    pallets: Mapping[str, PalletType] = field(default_factory=dict)
    lintels: Mapping[str, LintelType] = field(default_factory=dict)
    rules: Mapping[str, TechnologyRule] = field(default_factory=dict)

    # -- lookups ------------------------------------------------------------------------------
    def brick(self, brick_id: str) -> BrickType:
        """The brick type ``brick_id``; :class:`CatalogError` ``unknown_brick`` with a "did you mean"."""
        return _entry(self.bricks, brick_id, "brick", "unknown_brick")

    def mortar(self, mortar_id: str) -> MortarType:
        """The mortar type ``mortar_id``; :class:`CatalogError` ``unknown_mortar`` with a "did you mean"."""
        return _entry(self.mortars, mortar_id, "mortar", "unknown_mortar")

    def pallet(self, pallet_id: str) -> PalletType:
        """The pallet type ``pallet_id``; :class:`CatalogError` ``unknown_pallet_type`` with a "did you mean"."""
        return _entry(self.pallets, pallet_id, "pallet", "unknown_pallet_type")

    def lintel(self, lintel_id: str) -> LintelType:
        """The lintel type ``lintel_id``; :class:`CatalogError` ``unknown_lintel`` with a "did you mean"."""
        return _entry(self.lintels, lintel_id, "lintel", "unknown_lintel")

    def pallet_for(self, brick_id: str) -> PalletType:
        """The pallet type for a brick: one made for it, else a generic one whose slots fit it."""
        b = self.brick(brick_id)
        own = sorted((p for p in self.pallets.values() if p.brick == brick_id), key=lambda p: p.id)
        if own:
            return own[0]
        for p in sorted(self.pallets.values(), key=lambda p: p.id):
            if p.brick is not None:
                continue
            along_x, along_y = (b.length, b.width) if p.brick_orientation == "length_x" else (b.width, b.length)
            if along_x <= p.slot_pitch_x and along_y <= p.slot_pitch_y and (p.layer_height is None or b.height <= p.layer_height):
                return p
        raise CatalogError(f"no pallet type in the catalogue holds brick {brick_id!r}", code="no_pallet_type")

    def lintel_for(self, span: float, width: float, *, course_height: float | None = None,
                   material: str | None = None) -> LintelType:
        """The lintel for a clear opening ``span`` [m] in a wall ``width`` [m] thick.

        Candidates span it with their minimum bearing on both sides and are within 12.5 mm of
        the wall's width (only ``material`` if given). Of those: the closest width (to 1 mm);
        then the shortest; then concrete before steel; then the height closest to
        ``course_height`` [m] (pass the brick height, so a brick wall gets a brick-course
        lintel and blockwork a block-course one), or the shallowest when it is not given."""
        cands = [
            lt for lt in self.lintels.values()
            if abs(lt.width - width) <= TOL_WIDTH and lt.max_span >= span - 1e-9
            and (material is None or lt.material == material)
        ]
        if not cands:
            same_width = [lt for lt in self.lintels.values() if abs(lt.width - width) <= TOL_WIDTH]
            if same_width:
                longest = max(same_width, key=lambda lt: lt.max_span)
                hint = f"; the longest lintel for this width, {longest.id!r}, spans {longest.max_span * 1e3:.0f} mm"
            else:
                widths = sorted({round(lt.width * 1e3, 1) for lt in self.lintels.values()})
                hint = f"; lintel widths in the catalogue: {widths} mm"
            raise CatalogError(
                f"no lintel spans an opening of {span * 1e3:.0f} mm in a wall {width * 1e3:.1f} mm thick{hint}",
                code="no_lintel")
        def key(lt: LintelType):
            h = abs(lt.height - course_height) if course_height is not None else lt.height
            return (round(abs(lt.width - width) * 1e3), round(lt.length, 6), lt.material != "concrete", round(h, 6), lt.id)

        return min(cands, key=key)

    # -- construction -------------------------------------------------------------------------
    @classmethod
    def from_records(cls, records: Mapping[str, list[dict]]) -> "Catalog":
        """Build from seed records (lists of dicts per kind, lengths in ``*_mm`` keys)."""
        try:
            bricks = {r["id"]: brick_from_record(r) for r in records.get("bricks", [])}
            mortars = {r["id"]: mortar_from_record(r) for r in records.get("mortars", [])}
            pallets = {r["id"]: pallet_from_record(r) for r in records.get("pallets", [])}
            lintels = {r["id"]: lintel_from_record(r) for r in records.get("lintels", [])}
            rules = {r["id"]: rule_from_record(r) for r in records.get("rules", [])}
        except KeyError as exc:
            raise CatalogError(f"catalogue record is missing field {exc.args[0]!r}", code="catalog_record") from None
        except (TypeError, ValueError) as exc:
            raise CatalogError(f"malformed catalogue record: {exc}", code="catalog_record") from None
        return cls(bricks=bricks, mortars=mortars, pallets=pallets, lintels=lintels, rules=rules)

    @classmethod
    def from_seed(cls, dir: Path | str | None = None) -> "Catalog":
        """The catalogue from the seed files in ``dir`` (default: the repo's data/materials)."""
        return cls.from_records(read_seed_records(dir))


def brick_from_record(r: Mapping[str, Any]) -> BrickType:
    return BrickType(
        id=str(r["id"]), name=str(r["name"]),
        length=float(r["length_mm"]) * MM, width=float(r["width_mm"]) * MM, height=float(r["height_mm"]) * MM,
        mass=float(r["mass_kg"]), tolerance=float(r["tolerance_mm"]) * MM,
        min_cut_fraction=float(r.get("min_cut_fraction", 0.25)), source=str(r["source"]),
    )


def mortar_from_record(r: Mapping[str, Any]) -> MortarType:
    return MortarType(
        id=str(r["id"]), name=str(r["name"]),
        bed_joint_min=float(r["bed_joint_min_mm"]) * MM, bed_joint_max=float(r["bed_joint_max_mm"]) * MM,
        head_joint_min=float(r["head_joint_min_mm"]) * MM, head_joint_max=float(r["head_joint_max_mm"]) * MM,
        density=float(r["density_kg_m3"]), open_time_s=float(r["open_time_s"]), source=str(r["source"]),
    )


def pallet_from_record(r: Mapping[str, Any]) -> PalletType:
    lh = r.get("layer_height_mm")
    orient = str(r.get("brick_orientation", "length_x"))
    if orient not in ("length_x", "length_y"):
        raise ValueError(f"pallet {r['id']}: brick_orientation must be length_x or length_y, got {orient!r}")
    return PalletType(
        id=str(r["id"]), name=str(r["name"]),
        length=float(r["length_mm"]) * MM, width=float(r["width_mm"]) * MM, height=float(r["height_mm"]) * MM,
        rows=int(r["rows"]), columns=int(r["columns"]), layers=int(r["layers"]),
        slot_pitch_x=float(r["slot_pitch_x_mm"]) * MM, slot_pitch_y=float(r["slot_pitch_y_mm"]) * MM,
        layer_height=None if lh is None else float(lh) * MM, brick_orientation=orient,
        source=str(r["source"]), brick=r.get("brick"), mass=float(r.get("mass_kg", 0.0)),
    )


def lintel_from_record(r: Mapping[str, Any]) -> LintelType:
    return LintelType(
        id=str(r["id"]), name=str(r["name"]),
        length=float(r["length_mm"]) * MM, height=float(r["height_mm"]) * MM, width=float(r["width_mm"]) * MM,
        min_bearing=float(r["min_bearing_mm"]) * MM, mass=float(r["mass_kg"]), source=str(r["source"]),
        material=str(r.get("material", "concrete")),
    )


def rule_from_record(r: Mapping[str, Any]) -> TechnologyRule:
    applies = r.get("applies_to") or {}
    params = r.get("parameters") or {}
    if not isinstance(params, dict):
        raise ValueError(f"rule {r['id']}: parameters must be a mapping")
    return TechnologyRule(
        id=str(r["id"]), name=str(r.get("name", r["id"])), source=str(r["source"]),
        brick=applies.get("brick"), mortar=applies.get("mortar"),
        parameters=params, priority=int(r.get("priority", 0)),
    )
