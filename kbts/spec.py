"""The wall-plan format ``wallbuilder/plan@1``: validation, unit conversion, catalogue checks.

A plan document (JSON, see issue 2 §2 and ``wallbuilder schema``) goes through
:func:`parse_plan`, which

1. checks ``units`` ("mm" or "m") and converts every length to metres (yaw angles are radians
   in every unit system and are not converted);
2. resolves ``defaults`` into every wall (each :class:`Wall` has its own brick, mortar, bond,
   thickness, bed_joint, head_joint and head_joint_tolerance);
3. validates types and signs with the pydantic models below, translating the first pydantic
   error into a :class:`kbts.errors.PlanError` whose ``path`` is the JSON path of the field
   (``walls[2].openings[0].width``);
4. runs the structural checks that need no catalogue: zero-length walls, openings beyond the
   wall's end or above its height, overlapping openings, duplicate ids.

:func:`check_plan` adds the checks that need the materials catalogue (unknown brick / mortar /
pallet type with a "did you mean", bond vs thickness, a wall shorter than one brick, joints
outside the mortar's range).

The models are frozen and hold SI values (metres, radians). Constructing them directly takes
metres; only :func:`parse_plan` converts units. Frames: the site frame, x and y on the floor, z up;
a wall runs from ``start`` to ``end`` (its centre line), ``base_z`` is the underside of its
first bed joint; opening ``offset`` is measured along the wall from ``start`` to the opening's
near side, ``sill`` and ``head`` are heights above ``base_z``.
"""
from __future__ import annotations

import bisect
import copy
import heapq
import json
import math
from typing import TYPE_CHECKING, Any, Iterable, Literal, Optional, get_args

from pydantic import BaseModel, ConfigDict, Field, StrictFloat, ValidationError

from kbts.errors import PlanError, did_you_mean

if TYPE_CHECKING:  # pragma: no cover
    from kbts.catalog import Catalog

SCHEMA_ID = "wallbuilder/plan@1"
UNITS_SCALE = {"mm": 1e-3, "m": 1.0}  # plan unit -> metres
TOL_LENGTH = 1e-6  # 1 um: slack for mm -> m rounding in geometric comparisons [m]
TOL_THICKNESS = 2e-3  # 2 mm: wall thickness vs brick length/width for bond checks [m]
# Largest magnitude of any coordinate or dimension [m]: 1000 km keeps site coordinates (even
# projected ones) exact on the layout's 1 nm lattice (1e6 m / 1e-9 m < 2**53); beyond it a
# number is a typo or an attack, not a site.
MAX_COORD = 1e6
MAX_TEXT = 200  # characters in a name or id

Bond = Literal["stretcher", "english", "flemish", "header", "stack"]
BONDS: tuple[str, ...] = ("stretcher", "english", "flemish", "header", "stack")
OpeningKind = Literal["door", "window", "opening"]
# Numbers are strict: a string such as "750" is an error, not silently a number that escaped
# unit conversion.
Num = StrictFloat
Point2 = tuple[StrictFloat, StrictFloat]  # (x, y) [m]
Point3 = tuple[StrictFloat, StrictFloat, StrictFloat]  # (x, y, z) [m]
Pose2 = tuple[StrictFloat, StrictFloat, StrictFloat]  # (x [m], y [m], yaw [rad])

_WALL_DEFAULTABLE = ("brick", "mortar", "bond", "thickness", "bed_joint", "head_joint", "head_joint_tolerance")
# Fallbacks when neither the wall nor ``defaults`` gives a value [m].
_FALLBACKS: dict[str, Any] = {"bond": "stretcher", "bed_joint": 0.010, "head_joint": 0.010, "head_joint_tolerance": 0.002}

_CONFIG = ConfigDict(frozen=True, extra="forbid", allow_inf_nan=False, populate_by_name=True)
_LEN = "[plan units; metres after loading]"


class Opening(BaseModel):
    """A door, window or plain opening in a wall. Lengths [m]."""

    model_config = _CONFIG

    id: str = Field(min_length=1, max_length=MAX_TEXT)
    kind: OpeningKind = "opening"
    offset: Num = Field(ge=0, description=f"from the wall's start to the opening's near side, along the wall {_LEN}")
    width: Num = Field(gt=0, description=f"clear width along the wall {_LEN}")
    sill: Num = Field(default=0.0, ge=0, description=f"bottom of the opening above base_z (0 for a door) {_LEN}")
    head: Num = Field(gt=0, description=f"top of the opening above base_z {_LEN}")

    @property
    def end(self) -> float:
        """Far side of the opening along the wall, ``offset + width`` [m]."""
        return self.offset + self.width


class Wall(BaseModel):
    """One straight wall, its centre line from ``start`` to ``end``. Lengths [m], angles [rad]."""

    model_config = _CONFIG

    id: str = Field(min_length=1, max_length=MAX_TEXT)
    start: Point2 = Field(description=f"centre line start (x, y) {_LEN}")
    end: Point2 = Field(description=f"centre line end (x, y) {_LEN}")
    base_z: Num = Field(default=0.0, description=f"underside of the first bed joint {_LEN}")
    height: Num = Field(gt=0, description=f"target wall height above base_z {_LEN}")
    thickness: Num = Field(gt=0, description=f"wall thickness {_LEN}")
    bond: Bond
    brick: str = Field(min_length=1, max_length=MAX_TEXT, description="brick type id from the catalogue")
    mortar: str = Field(min_length=1, max_length=MAX_TEXT, description="mortar type id from the catalogue")
    bed_joint: Num = Field(ge=0, description=f"bed joint thickness {_LEN}")
    head_joint: Num = Field(ge=0, description=f"nominal head (perpend) joint {_LEN}")
    head_joint_tolerance: Num = Field(ge=0, description=f"allowed head-joint adjustment either way {_LEN}")
    openings: list[Opening] = Field(default_factory=list)
    storey: Optional[str] = Field(default=None, max_length=MAX_TEXT, description="building storey (from a CAD import)")
    source: Optional[str] = Field(default=None, max_length=MAX_TEXT,
                                  description="the element it came from (IFC GlobalId, DXF handle)")

    @property
    def length(self) -> float:
        """Length of the centre line, end to end of masonry [m]."""
        return math.hypot(self.end[0] - self.start[0], self.end[1] - self.start[1])

    @property
    def direction(self) -> tuple[float, float]:
        """Unit vector from start to end (site frame); (1, 0) for a zero-length wall."""
        n = self.length
        if n == 0.0:
            return (1.0, 0.0)
        return ((self.end[0] - self.start[0]) / n, (self.end[1] - self.start[1]) / n)

    @property
    def yaw(self) -> float:
        """Heading of the wall about z, ``atan2(dy, dx)`` [rad]."""
        return math.atan2(self.end[1] - self.start[1], self.end[0] - self.start[0])


class Defaults(BaseModel):
    """Values every wall inherits unless it gives its own. Lengths [m]."""

    model_config = _CONFIG

    brick: Optional[str] = Field(default=None, max_length=MAX_TEXT)
    mortar: Optional[str] = Field(default=None, max_length=MAX_TEXT)
    bond: Bond = "stretcher"
    thickness: Optional[Num] = Field(default=None, gt=0, description=_LEN)
    # The defaults are SI (10 mm, 10 mm, 2 mm) whatever the plan's units: given values are in
    # the plan's units, a missing one is 0.010 / 0.010 / 0.002 m.
    bed_joint: Num = Field(default=0.010, ge=0, description=f"{_LEN}; default 10 mm in any units")
    head_joint: Num = Field(default=0.010, ge=0, description=f"{_LEN}; default 10 mm in any units")
    head_joint_tolerance: Num = Field(default=0.002, ge=0, description=f"{_LEN}; default 2 mm in any units")


class Obstacle(BaseModel):
    """Something on site the vehicle must drive around (container, skip, scaffold). [m]"""

    model_config = _CONFIG

    id: str = Field(min_length=1, max_length=MAX_TEXT)
    polygon: list[Point2] = Field(min_length=3, description=f"footprint corners (x, y) {_LEN}")
    height: Num = Field(gt=0, description=_LEN)


class Site(BaseModel):
    """The site around the walls: boundary, laser reflectors, vehicle start, obstacles. [m, rad]"""

    model_config = _CONFIG

    boundary: Optional[list[Point2]] = Field(default=None, min_length=3, description=f"site polygon (x, y) {_LEN}")
    reflectors: list[Point3] = Field(default_factory=list, description=f"laser reflectors (x, y, z) {_LEN}")
    start: Optional[Pose2] = Field(default=None, description=f"vehicle start (x, y {_LEN}, yaw [rad])")
    obstacles: list[Obstacle] = Field(default_factory=list)


class PalletSpec(BaseModel):
    """A brick pallet placed by the engineer. position [m], yaw [rad]."""

    model_config = _CONFIG

    id: str = Field(min_length=1, max_length=MAX_TEXT)
    position: Point2 = Field(description=f"pallet centre (x, y) {_LEN}")
    yaw: Num = Field(default=0.0, description="[rad]")
    type: str = Field(min_length=1, max_length=MAX_TEXT, description="pallet type id from the catalogue")
    brick: str = Field(min_length=1, max_length=MAX_TEXT, description="brick type id on this pallet")


class WallPlan(BaseModel):
    """A validated wall plan in SI units. ``units`` records the document's original unit."""

    model_config = _CONFIG

    schema_: Literal["wallbuilder/plan@1"] = Field(default=SCHEMA_ID, alias="schema")
    name: str = Field(default="", max_length=MAX_TEXT)
    units: Literal["mm", "m"]
    defaults: Defaults = Field(default_factory=Defaults)
    site: Site = Field(default_factory=Site)
    walls: list[Wall] = Field(min_length=1)
    pallets: Literal["auto"] | list[PalletSpec] = "auto"

    def wall(self, wall_id: str) -> Wall:
        """The wall with this id (``KeyError`` if none)."""
        for w in self.walls:
            if w.id == wall_id:
                return w
        raise KeyError(wall_id)


# ---------------------------------------------------------------------------------------------
# Unit conversion on the raw document (structure preserved, so error paths stay the same).

def _is_num(v: Any) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool)


def _scale_value(v: Any, s: float) -> Any:
    if not _is_num(v):
        return v
    try:
        return v * s
    except OverflowError:  # an integer too large for a float (10**400): validation says "finite"
        return math.inf


def _scale_point(p: Any, s: float, n: int | None = None) -> Any:
    """Scale the first ``n`` numbers of a point list (all when ``n`` is None)."""
    if not isinstance(p, (list, tuple)):
        return p
    return [(_scale_value(v, s) if (n is None or i < n) else v) for i, v in enumerate(p)]


def _scale_points(ps: Any, s: float) -> Any:
    if not isinstance(ps, (list, tuple)):
        return ps
    return [_scale_point(p, s) for p in ps]


def _scale_fields(d: Any, s: float, fields: Iterable[str]) -> None:
    if isinstance(d, dict):
        for f in fields:
            if f in d:
                d[f] = _scale_value(d[f], s)


def _copy_doc(doc: dict) -> dict:
    """A deep copy of a plan document: through JSON (C speed, 10x ``deepcopy`` on big plans)
    when it is plain JSON data, else ``copy.deepcopy``."""
    try:
        out = json.loads(json.dumps(doc))
    except (TypeError, ValueError, RecursionError):
        return copy.deepcopy(doc)
    return out if isinstance(out, dict) else copy.deepcopy(doc)


_OPENING_LENGTHS = ("offset", "width", "sill", "head")


def _scale_openings(openings: list, s: float) -> None:
    """``_scale_fields`` of every opening, in place, with a fast path for floats (plans hold
    up to 10^5 openings)."""
    for o in openings:
        if not isinstance(o, dict):
            continue
        for f in _OPENING_LENGTHS:
            v = o.get(f)
            if v.__class__ is float or v.__class__ is int:
                try:
                    o[f] = v * s
                except OverflowError:  # an integer too large for a float: validation says "finite"
                    o[f] = math.inf
            elif f in o:
                o[f] = _scale_value(v, s)


def _copy_walls(walls: Any) -> Any:
    """Walls and their openings copied one level deep (the rest of each is scalars or is
    replaced, never changed in place, by the scaling); anything else deep-copied."""
    if not isinstance(walls, list):
        return _copy_doc({"v": walls})["v"]
    out = []
    for w in walls:
        if isinstance(w, dict):
            w = {k: (_copy_doc({"v": v})["v"] if isinstance(v, (dict, list)) and k not in ("openings",)
                     else v) for k, v in w.items()}
            ops = w.get("openings")
            if isinstance(ops, list):
                w["openings"] = [dict(o) if isinstance(o, dict) else o for o in ops]
        out.append(w)
    return out


def _to_si(doc: dict, s: float) -> dict:
    """A deep copy of ``doc`` with every length multiplied by ``s`` (unit -> metres)."""
    walls = doc.get("walls")
    doc = _copy_doc({k: v for k, v in doc.items() if k != "walls"})
    if walls is not None:
        doc["walls"] = _copy_walls(walls)
    _scale_fields(doc.get("defaults"), s, ("thickness", "bed_joint", "head_joint", "head_joint_tolerance"))
    site = doc.get("site")
    if isinstance(site, dict):
        if "boundary" in site:
            site["boundary"] = _scale_points(site["boundary"], s)
        if "reflectors" in site:
            site["reflectors"] = _scale_points(site["reflectors"], s)
        if "start" in site:
            site["start"] = _scale_point(site["start"], s, n=2)
        if isinstance(site.get("obstacles"), list):
            for ob in site["obstacles"]:
                if isinstance(ob, dict):
                    if "polygon" in ob:
                        ob["polygon"] = _scale_points(ob["polygon"], s)
                    _scale_fields(ob, s, ("height",))
    walls = doc.get("walls")
    if isinstance(walls, list):
        for w in walls:
            if not isinstance(w, dict):
                continue
            for f in ("start", "end"):
                if f in w:
                    w[f] = _scale_point(w[f], s)
            _scale_fields(w, s, ("base_z", "height", "thickness", "bed_joint", "head_joint", "head_joint_tolerance"))
            if isinstance(w.get("openings"), list):
                _scale_openings(w["openings"], s)
    pallets = doc.get("pallets")
    if isinstance(pallets, list):
        for p in pallets:
            if isinstance(p, dict) and "position" in p:
                p["position"] = _scale_point(p["position"], s)
    return doc


def _resolve_defaults(doc: dict) -> None:
    """Fill each wall's defaultable fields from ``defaults`` (then fallbacks), in place."""
    defaults = doc.get("defaults")
    if not isinstance(defaults, dict):
        defaults = {}
    walls = doc.get("walls")
    if not isinstance(walls, list):
        return
    for w in walls:
        if not isinstance(w, dict):
            continue
        for f in _WALL_DEFAULTABLE:
            if f not in w or w[f] is None:
                if defaults.get(f) is not None:
                    w[f] = defaults[f]
                elif f in _FALLBACKS:
                    w[f] = _FALLBACKS[f]


# ---------------------------------------------------------------------------------------------
# Errors: JSON paths and pydantic translation.

def json_path(loc: Iterable[Any]) -> str:
    """``("walls", 2, "openings", 0, "width")`` -> ``"walls[2].openings[0].width"``."""
    out = ""
    for part in loc:
        if isinstance(part, int):
            out += f"[{part}]"
        else:
            out += ("." if out else "") + str(part)
    return out


def _is_union_tag(part: Any) -> bool:
    return isinstance(part, str) and ("[" in part or part in {"str", "int", "float", "list", "dict"})


def _lookup(doc: Any, loc: Iterable[Any]) -> tuple[bool, Any]:
    cur = doc
    for part in loc:
        try:
            cur = cur[part]
        except (KeyError, IndexError, TypeError):
            return False, None
    return True, cur


def _fmt_input(v: Any) -> str:
    """The user's value for a message, at most 60 characters."""
    if isinstance(v, int) and not isinstance(v, bool) and abs(v) > 10**18:
        return f"an integer of {len(str(abs(v)))} digits" if abs(v) < 10**4000 else "a huge integer"
    s = repr(v)
    return s if len(s) <= 60 else s[:57] + "..."


def _model_in(annotation: Any) -> type[BaseModel] | None:
    """The pydantic model inside an annotation such as ``list[Wall] | None``."""
    if isinstance(annotation, type) and issubclass(annotation, BaseModel):
        return annotation
    for arg in get_args(annotation):
        m = _model_in(arg)
        if m is not None:
            return m
    return None


def _fields_at(loc: tuple) -> list[str]:
    """Field names (by alias) of the model at ``loc`` inside a :class:`WallPlan` document."""
    model: type[BaseModel] | None = WallPlan
    for part in loc:
        if isinstance(part, int) or model is None:
            continue
        info = next((f for n, f in model.model_fields.items() if (f.alias or n) == part), None)
        model = _model_in(info.annotation) if info is not None else None
    if model is None:
        return []
    return [f.alias or n for n, f in model.model_fields.items()]


def _point_shape(loc: tuple) -> str:
    names = [p for p in loc if isinstance(p, str)]
    last = names[-1] if names else ""
    if last == "reflectors":
        return "[x, y, z]"
    if names[-2:] == ["site", "start"]:
        return "[x, y, yaw]"
    return "[x, y]"


def _friendly(err: dict, original: Any, has_original: bool) -> tuple[str, str]:
    """(code, message) for one pydantic error dict."""
    t = err["type"]
    ctx = err.get("ctx") or {}
    got = f" (got {_fmt_input(original)})" if has_original else ""
    loc = err["loc"]
    if t == "missing":
        if loc and isinstance(loc[-1], int):
            return "invalid_value", f"too few values: must be {_point_shape(loc[:-1])}"
        if len(loc) == 3 and loc[0] == "walls" and loc[-1] in _WALL_DEFAULTABLE:
            return "missing_field", "required field is missing (give it on the wall or in defaults)"
        return "missing_field", "required field is missing"
    if t == "extra_forbidden":
        allowed = _fields_at(loc[:-1])
        hint = did_you_mean(str(loc[-1]), allowed) if allowed else ""
        return "unknown_field", f"unknown field {loc[-1]!r}{hint}"
    if t == "finite_number":
        return "not_finite", f"must be a finite number{got}"
    if t in ("greater_than", "greater_than_equal"):
        bound = ctx.get("gt", ctx.get("ge"))
        op = ">" if t == "greater_than" else ">="
        word = "positive" if (t == "greater_than" and bound == 0) else ("non-negative" if bound == 0 else f"{op} {bound}")
        return "invalid_dimension", f"must be {word}{got}"
    if t == "literal_error":
        return "invalid_value", f"must be {ctx.get('expected', 'one of the allowed values')}{got}"
    if t in ("float_type", "float_parsing", "int_type", "int_parsing"):
        return "invalid_type", f"must be a number{got}"
    if t == "string_type":
        return "invalid_type", f"must be a string{got}"
    if t in ("list_type", "tuple_type"):
        return "invalid_type", f"must be a list{got}"
    if t in ("model_type", "dict_type", "model_attributes_type"):
        return "invalid_type", f"must be an object{got}"
    if t == "too_short":
        if "min_length" in ctx and ctx.get("min_length") == 1:
            return "invalid_value", "must not be empty"
        return "invalid_value", f"needs at least {ctx.get('min_length')} items"
    if t == "too_long":
        return "invalid_value", f"has too many items (at most {ctx.get('max_length')})"
    if t == "string_too_short":
        return "invalid_value", "must not be empty"
    if t == "string_too_long":
        return "invalid_value", f"is too long (at most {ctx.get('max_length')} characters)"
    return "invalid_value", str(err.get("msg", "invalid value"))


def plan_error_from_validation(exc: ValidationError, raw: Any) -> PlanError:
    """The first error of a pydantic ``ValidationError`` as a :class:`PlanError` with its path.

    ``raw`` is the original document (before unit conversion) so that messages quote the
    values as the user wrote them.
    """
    errors = exc.errors(include_url=False)
    # A union (pallets: "auto" | list) reports one error per branch; keep the branch that
    # matches the input's type, i.e. drop the literal-branch errors when others exist.
    non_literal = [e for e in errors if not any(isinstance(p, str) and p.startswith("literal[") for p in e["loc"])]
    if non_literal:
        errors = non_literal
    err = errors[0]
    loc = tuple(p for p in err["loc"] if not _is_union_tag(p))
    if err["type"] == "missing" and loc and isinstance(loc[-1], int):
        loc = loc[:-1]  # a point with too few values: name the point, not the missing slot
        err = dict(err, loc=err["loc"])
        code, msg = _friendly(err, None, False)
        has, original = _lookup(raw, loc)
        return PlanError(msg + (f" (got {_fmt_input(original)})" if has else ""), code=code, path=json_path(loc))
    err = dict(err, loc=loc)
    has, original = _lookup(raw, loc)
    code, msg = _friendly(err, original, has)
    return PlanError(msg, code=code, path=json_path(loc) or None)


# ---------------------------------------------------------------------------------------------
# Parsing and structural checks.

def _fmt_len(v: float, units: str) -> str:
    """A length [m] in the plan's units, for messages."""
    if units == "mm":
        return f"{v * 1e3:.6g} mm"
    return f"{v:.6g} m"


def parse_plan(data: Any) -> WallPlan:
    """Validate a plan document (a dict from JSON) and return it in SI units.

    Raises :class:`PlanError` (with ``path``) for anything malformed; never a pydantic error.
    """
    if not isinstance(data, dict):
        raise PlanError(f"a plan must be a JSON object, got {type(data).__name__}", code="invalid_type", path=None)
    if "units" not in data:
        raise PlanError("required field is missing (\"mm\" or \"m\")", code="missing_field", path="units")
    units = data["units"]
    if not isinstance(units, str) or units not in UNITS_SCALE:
        raise PlanError(f"unknown units {units!r}: must be \"mm\" or \"m\"", code="unknown_units", path="units")
    pallets = data.get("pallets", "auto")
    if not (pallets == "auto" or isinstance(pallets, list)):
        raise PlanError(f"must be \"auto\" or a list of pallets (got {_fmt_input(pallets)})",
                        code="invalid_value", path="pallets")
    doc = _to_si(data, UNITS_SCALE[units])
    _resolve_defaults(doc)
    try:
        plan = WallPlan.model_validate(doc)
    except ValidationError as exc:
        raise plan_error_from_validation(exc, data) from None
    check_structure(plan)
    return plan


def _check_unique(ids: list[str], where: str, field: str = "id", what: str = "id", where_text: str = "") -> None:
    seen: dict[str, int] = {}
    for i, ident in enumerate(ids):
        if ident in seen:
            raise PlanError(
                f"duplicate {what} {ident!r}{where_text} (also at {where}[{seen[ident]}])",
                code="duplicate_id",
                path=f"{where}[{i}].{field}",
            )
        seen[ident] = i


def _check_magnitudes(doc: Any, units: str, path: str = "") -> None:
    """Every number of a dumped plan within :data:`MAX_COORD` (lengths [m], angles [rad])."""
    if isinstance(doc, dict):
        for k, v in doc.items():
            _check_magnitudes(v, units, f"{path}.{k}" if path else k)
    elif isinstance(doc, (list, tuple)):
        for i, v in enumerate(doc):
            _check_magnitudes(v, units, f"{path}[{i}]")
    elif _is_num(doc) and abs(doc) > MAX_COORD:
        angle = path.endswith("yaw") or path == "site.start[2]"
        size = f"{abs(doc):.6g} rad" if angle else _fmt_len(abs(doc), units)
        limit = f"{MAX_COORD:g} rad" if angle else f"{_fmt_len(MAX_COORD, units)} (1000 km)"
        raise PlanError(f"{size} is too large: numbers in a plan must stay within {limit}",
                        code="invalid_dimension", path=path)


def check_structure(plan: WallPlan) -> None:
    """Checks that need no catalogue: magnitudes, ids, wall lengths, openings inside walls
    and apart.

    Called by :func:`parse_plan`; call it yourself on a :class:`WallPlan` built in code.
    """
    u = plan.units
    # Openings are most of a big plan: their numbers (all >= 0) are checked at once, and only if
    # one is too large does the walk cover them too (to name the first, in document order).
    big_opening = any(max(o.offset, o.width, o.sill, o.head) > MAX_COORD for w in plan.walls for o in w.openings)
    exclude = None if big_opening else {"walls": {"__all__": {"openings"}}}
    _check_magnitudes(plan.model_dump(by_alias=True, include={"defaults", "site", "walls", "pallets"},
                                      exclude=exclude), u)
    _check_unique([w.id for w in plan.walls], "walls", what="wall id")
    if isinstance(plan.pallets, list):
        _check_unique([p.id for p in plan.pallets], "pallets", what="pallet id")
    _check_unique([o.id for o in plan.site.obstacles], "site.obstacles", what="obstacle id")
    for i, w in enumerate(plan.walls):
        wp = f"walls[{i}]"
        length = w.length
        if length <= TOL_LENGTH:
            raise PlanError(f"wall {w.id!r} has zero length: end equals start", code="zero_length_wall", path=f"{wp}.end")
        _check_unique([o.id for o in w.openings], f"{wp}.openings", what="opening id", where_text=f" in wall {w.id!r}")
        rects = []  # (offset, end, sill, head) [m] of each opening
        height = w.height
        for j, o in enumerate(w.openings):
            off, sill, head = o.offset, o.sill, o.head
            end = off + o.width
            rects.append((off, end, sill, head))
            if (off < length - TOL_LENGTH and end <= length + TOL_LENGTH and head > sill + TOL_LENGTH
                    and head <= height + TOL_LENGTH and (sill <= TOL_LENGTH or o.kind != "door")):
                continue  # the common case, without building the path
            op = f"{wp}.openings[{j}]"
            if off >= length - TOL_LENGTH:
                raise PlanError(
                    f"opening {o.id!r} starts at {_fmt_len(off, u)}, beyond the end of wall {w.id!r} "
                    f"({_fmt_len(length, u)} long)", code="opening_outside_wall", path=f"{op}.offset")
            if end > length + TOL_LENGTH:
                raise PlanError(
                    f"opening {o.id!r} runs past the end of wall {w.id!r}: offset + width = "
                    f"{_fmt_len(end, u)} > wall length {_fmt_len(length, u)}",
                    code="opening_outside_wall", path=f"{op}.width")
            if o.kind == "door" and sill > TOL_LENGTH:
                raise PlanError(f"door {o.id!r} must have sill 0 (got {_fmt_len(sill, u)})",
                                code="invalid_value", path=f"{op}.sill")
            if head <= sill + TOL_LENGTH:
                raise PlanError(
                    f"opening {o.id!r}: head {_fmt_len(head, u)} must be above sill {_fmt_len(sill, u)}",
                    code="invalid_dimension", path=f"{op}.head")
            if head > height + TOL_LENGTH:
                raise PlanError(
                    f"opening {o.id!r} reaches {_fmt_len(head, u)}, above the height of wall {w.id!r} "
                    f"({_fmt_len(height, u)})", code="opening_outside_wall", path=f"{op}.head")
        _check_overlaps(w, wp, u, rects)


def _overlap(a: tuple[float, float, float, float], b: tuple[float, float, float, float]) -> float:
    """How far two openings ``(offset, end, sill, head)`` [m] overlap along the wall [m] if they
    also overlap in height, each by more than :data:`TOL_LENGTH`; else 0."""
    horiz = min(a[1], b[1]) - max(a[0], b[0])
    vert = min(a[3], b[3]) - max(a[2], b[2])
    return horiz if (horiz > TOL_LENGTH and vert > TOL_LENGTH) else 0.0


def _first_overlap(rects: list[tuple[float, float, float, float]], n: int) -> tuple[int, int] | None:
    """Some pair ``(j, k)`` of the first ``n`` rectangles ``(offset, end, sill, head)`` [m] that
    overlap by more than :data:`TOL_LENGTH` both ways (``j > k``), or None. Every rectangle must be
    taller than the tolerance (``head > sill + TOL_LENGTH``). O(n log n): a sweep along the
    wall (by offset) keeping the rectangles that reach past the sweep line in a list sorted by
    sill. Those all overlap each other along the wall, so (no overlap found yet) they overlap
    each other by at most the tolerance in height, and every one is taller than the tolerance
    (the head > sill check): none holds another, so sorted by sill they are sorted by head too,
    and a newcomer overlaps one of them iff it overlaps the nearest one below its head.
    """
    order = sorted(range(n), key=lambda i: rects[i][0])
    expiry: list[tuple[float, int]] = []  # (end, index) heap of the active rectangles
    sills: list[tuple[float, int]] = []  # (sill, index) of the active rectangles, sorted
    tol = TOL_LENGTH
    for i in order:
        off, end, sill, head = rects[i]
        if end - off <= tol:  # narrower than the tolerance: overlaps nothing along the wall
            continue
        while expiry and expiry[0][0] - off <= tol:  # no longer overlapping along the wall
            _, gone = heapq.heappop(expiry)
            del sills[bisect.bisect_left(sills, (rects[gone][2], gone))]
        pos = bisect.bisect_left(sills, (head - tol, -1))  # sills at or above head - tol: clear
        if pos:
            k = sills[pos - 1][1]
            if _overlap(rects[i], rects[k]):  # (its head reaches above our sill)
                return (max(i, k), min(i, k))
        bisect.insort(sills, (sill, i))
        heapq.heappush(expiry, (end, i))
    return None


def _check_overlaps(w: Wall, wp: str, u: str, rects: list[tuple[float, float, float, float]]) -> None:
    """No two openings of wall ``w`` overlap (both along the wall and in height, beyond
    :data:`TOL_LENGTH`). Near-linear; the error names the first opening (in the plan's order)
    that overlaps an earlier one, and the first such earlier one, as a pairwise scan would."""
    ops = w.openings
    if len(ops) < 2:
        return
    found = _first_overlap(rects, len(rects))
    if found is None:
        return
    # the shortest prefix holding an overlap ends with the opening to report (binary search;
    # a pair found in a prefix bounds it: the prefix up to the pair's later opening has it too)
    lo, hi, best = 2, found[0] + 1, found
    while lo < hi:
        mid = (lo + hi) // 2
        pair = _first_overlap(rects, mid)
        if pair is None:
            lo = mid + 1
        else:
            hi, best = pair[0] + 1, pair
    j = best[0]
    k = next((k for k in range(j) if _overlap(rects[j], rects[k])), best[1])
    o = ops[j]
    raise PlanError(
        f"opening {o.id!r} overlaps opening {ops[k].id!r} ({wp}.openings[{k}]) by "
        f"{_fmt_len(_overlap(rects[j], rects[k]), u)} along the wall", code="opening_overlap",
        path=f"{wp}.openings[{j}].offset")


def _bond_fits(bond: str, thickness: float, brick_length: float, brick_width: float) -> tuple[bool, str, float]:
    """(fits, which dimension it needs, needed thickness [m])."""
    if bond in ("english", "flemish", "header"):
        return abs(thickness - brick_length) <= TOL_THICKNESS, "the brick's length", brick_length
    return abs(thickness - brick_width) <= TOL_THICKNESS, "the brick's width", brick_width


def check_plan(plan: WallPlan, catalog: "Catalog") -> None:
    """Catalogue-dependent checks; raises :class:`PlanError` with the field's path.

    Unknown brick, mortar, pallet type (with a "did you mean"), a bond that does not fit the
    wall's thickness (English, Flemish and header bond need thickness = brick length;
    stretcher and stack bond need thickness = brick width, within 2 mm), a wall shorter than
    one brick or lower than one course, joints outside the mortar's range, and a given pallet
    whose brick no wall uses or whose type is stacked for another brick.
    """
    u = plan.units
    d = plan.defaults
    if d.brick is not None and d.brick not in catalog.bricks:
        raise PlanError(f"unknown brick type {d.brick!r}{did_you_mean(d.brick, catalog.bricks)}",
                        code="unknown_brick", path="defaults.brick")
    if d.mortar is not None and d.mortar not in catalog.mortars:
        raise PlanError(f"unknown mortar type {d.mortar!r}{did_you_mean(d.mortar, catalog.mortars)}",
                        code="unknown_mortar", path="defaults.mortar")
    for i, w in enumerate(plan.walls):
        wp = f"walls[{i}]"
        if w.brick not in catalog.bricks:
            raise PlanError(f"unknown brick type {w.brick!r}{did_you_mean(w.brick, catalog.bricks)}",
                            code="unknown_brick", path=f"{wp}.brick")
        if w.mortar not in catalog.mortars:
            raise PlanError(f"unknown mortar type {w.mortar!r}{did_you_mean(w.mortar, catalog.mortars)}",
                            code="unknown_mortar", path=f"{wp}.mortar")
        b = catalog.bricks[w.brick]
        m = catalog.mortars[w.mortar]
        fits, needs, needed = _bond_fits(w.bond, w.thickness, b.length, b.width)
        if not fits:
            raise PlanError(
                f"{w.bond} bond with brick {b.id!r} needs a wall as thick as {needs} "
                f"({_fmt_len(needed, u)}); wall {w.id!r} is {_fmt_len(w.thickness, u)} thick",
                code="bond_thickness", path=f"{wp}.bond")
        unit = b.width if w.bond == "header" else b.length
        if w.length < unit - TOL_LENGTH:
            raise PlanError(
                f"wall {w.id!r} is {_fmt_len(w.length, u)} long, shorter than one brick "
                f"({_fmt_len(unit, u)} for {w.bond} bond with {b.id!r})", code="wall_too_short", path=f"{wp}.end")
        if w.height < b.height + w.bed_joint - TOL_LENGTH:
            raise PlanError(
                f"wall {w.id!r} is {_fmt_len(w.height, u)} high, lower than one course "
                f"({_fmt_len(b.height + w.bed_joint, u)})", code="wall_too_low", path=f"{wp}.height")
        if not (m.bed_joint_min - TOL_LENGTH <= w.bed_joint <= m.bed_joint_max + TOL_LENGTH):
            raise PlanError(
                f"bed joint {_fmt_len(w.bed_joint, u)} is outside mortar {m.id!r}'s range "
                f"{_fmt_len(m.bed_joint_min, u)} to {_fmt_len(m.bed_joint_max, u)}",
                code="joint_out_of_range", path=f"{wp}.bed_joint")
        if not (m.head_joint_min - TOL_LENGTH <= w.head_joint <= m.head_joint_max + TOL_LENGTH):
            raise PlanError(
                f"head joint {_fmt_len(w.head_joint, u)} is outside mortar {m.id!r}'s range "
                f"{_fmt_len(m.head_joint_min, u)} to {_fmt_len(m.head_joint_max, u)}",
                code="joint_out_of_range", path=f"{wp}.head_joint")
    if isinstance(plan.pallets, list):
        for k, p in enumerate(plan.pallets):
            pp = f"pallets[{k}]"
            if p.type not in catalog.pallets:
                raise PlanError(f"unknown pallet type {p.type!r}{did_you_mean(p.type, catalog.pallets)}",
                                code="unknown_pallet_type", path=f"{pp}.type")
            if p.brick not in catalog.bricks:
                raise PlanError(f"unknown brick type {p.brick!r}{did_you_mean(p.brick, catalog.bricks)}",
                                code="unknown_brick", path=f"{pp}.brick")
            used = sorted({w.brick for w in plan.walls})
            if p.brick not in used:
                raise PlanError(f"pallet {p.id!r} holds brick {p.brick!r}, which no wall uses (walls use "
                                f"{', '.join(repr(b) for b in used)})", code="pallet_brick_unused", path=f"{pp}.brick")
            pt = catalog.pallets[p.type]
            if pt.brick is not None and pt.brick != p.brick:
                raise PlanError(
                    f"pallet type {pt.id!r} is stacked for brick {pt.brick!r}, not {p.brick!r}",
                    code="pallet_brick_mismatch", path=f"{pp}.brick")


def plan_json_schema() -> dict:
    """The JSON Schema of a plan *document* (lengths in the document's ``units``).

    Wall fields that ``defaults`` can supply are not required on the wall.
    """
    schema = WallPlan.model_json_schema(by_alias=True, mode="validation")
    schema["title"] = "Wallbuilder wall plan (wallbuilder/plan@1)"
    schema["$id"] = SCHEMA_ID
    wall = schema.get("$defs", {}).get("Wall", {})
    if "required" in wall:
        wall["required"] = [f for f in wall["required"] if f not in _WALL_DEFAULTABLE]
    return schema
