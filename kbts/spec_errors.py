"""Plan errors: JSON paths (``walls[2].openings[0].width``) and the translation of the first
pydantic validation error into a :class:`kbts.errors.PlanError` with a readable message;
lengths in messages are shown in the plan's units.
"""
from __future__ import annotations

from typing import Any, Iterable, get_args

from pydantic import BaseModel, ValidationError

from kbts.errors import PlanError, did_you_mean
from kbts.spec_model import _WALL_DEFAULTABLE, WallPlan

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
    names = [p for p in loc if isinstance(p, str) and not _is_union_tag(p)]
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



def _fmt_len(v: float, units: str) -> str:
    """A length [m] in the plan's units, for messages."""
    if units == "mm":
        return f"{v * 1e3:.6g} mm"
    return f"{v:.6g} m"

