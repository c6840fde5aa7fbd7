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
pallet type with a "did you mean", bond vs thickness, a wall shorter than the
brick's minimum cut (shorter than one brick is laid with cut units), joints
outside the mortar's range).

The models are frozen and hold SI values (metres, radians). Constructing them directly takes
metres; only :func:`parse_plan` converts units. Frames: the site frame, x and y on the floor, z up;
a wall runs from ``start`` to ``end`` (its centre line), ``base_z`` is the underside of its
first bed joint; opening ``offset`` is measured along the wall from ``start`` to the opening's
near side, ``sill`` and ``head`` are heights above ``base_z``.

The parts: the models and constants (:mod:`kbts.spec_model`), unit conversion and defaults
(:mod:`kbts.spec_units`), error paths and messages (:mod:`kbts.spec_errors`), the structural
and catalogue checks (:mod:`kbts.spec_checks`); this module parses and re-exports them.
"""
from __future__ import annotations

from typing import Any

from pydantic import ValidationError

from kbts.errors import PlanError
# the format, split by concept; everything is importable from here as before
from kbts.spec_checks import check_plan, check_structure  # noqa: F401
from kbts.spec_errors import _fmt_input, _fmt_len, json_path, plan_error_from_validation  # noqa: F401
from kbts.spec_model import (  # noqa: F401
    _WALL_DEFAULTABLE, BONDS, MAX_COORD, MAX_TEXT, SCHEMA_ID, TOL_LENGTH, TOL_THICKNESS, UNITS_SCALE, Bond, Defaults,
    Num, Obstacle, Opening, OpeningKind, PalletSpec, Point2, Point3, Pose2, Site, Wall, WallPlan)
from kbts.spec_units import _resolve_defaults, _to_si  # noqa: F401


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
