"""Unit conversion and defaults on a raw plan document, before validation: every length to
metres (yaw angles are radians in every unit system), each wall's defaultable fields filled
from ``defaults``. The document's structure is kept, so error paths stay the same.
"""
from __future__ import annotations

import copy
import json
import math
from typing import Any, Iterable

from kbts.spec_model import _FALLBACKS, _WALL_DEFAULTABLE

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
        if "reflectors" in site and not isinstance(site["reflectors"], str):
            site["reflectors"] = _scale_points(site["reflectors"], s)
        if "start" in site:
            site["start"] = _scale_point(site["start"], s, n=2)
        if isinstance(site.get("floor"), dict):
            _scale_fields(site["floor"], s, ("z",))
            if "outline" in site["floor"]:
                site["floor"]["outline"] = _scale_points(site["floor"]["outline"], s)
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
            ties = w.get("ties")
            if isinstance(ties, dict):
                _scale_fields(ties, s, ("cavity",))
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

