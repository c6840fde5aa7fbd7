"""IFC parsing helpers: opening a STEP file, units, placements, curves, profiles and the
extruded solids of a body (file length units unless stated). Shared by :mod:`kbts.importers.ifc`
and its wall reader :mod:`kbts.importers.ifc_walls`."""
from __future__ import annotations

import math

import numpy as np

from kbts.importers.cad_common import CadImportError

TOL = 1e-6  # [m] geometric tolerance (coincidence, containment)
TOL_DIR = 1e-6  # [-] |sin| of the angle below which two directions are parallel
MAX_PLACEMENT_DEPTH = 64  # deeper placement chains are treated as cyclic/hostile

# errors that a broken (truncated, dangling-reference) file raises from ifcopenshell
_BROKEN = (RuntimeError, AttributeError, TypeError, ValueError, IndexError, KeyError,
           ZeroDivisionError, OverflowError)


class _Skip(Exception):
    """An element that cannot be mapped; the message says why."""



# ---------------------------------------------------------------- parsing

def _open(data: bytes):
    import ifcopenshell

    head = data[:2048].lstrip()
    if not head.startswith(b"ISO-10303-21"):
        raise CadImportError("not an IFC (STEP) file: it does not start with ISO-10303-21",
                             code="invalid_ifc")
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError:
        text = data.decode("latin-1")  # STEP is 7-bit; anything else is a broken file
    if "\x00" in text:
        raise CadImportError("not an IFC (STEP) file: it contains binary data", code="invalid_ifc")
    try:
        model = ifcopenshell.file.from_string(text)
    except _BROKEN as exc:
        raise CadImportError(f"cannot parse the IFC file: {exc}", code="invalid_ifc") from None
    try:
        schema = model.schema
    except _BROKEN:
        schema = None
    if not schema:
        raise CadImportError("cannot parse the IFC file: no known schema in its header",
                             code="invalid_ifc")
    return model


def _project_name(model) -> str | None:
    try:
        projects = model.by_type("IfcProject")
        return (projects[0].Name or projects[0].LongName) if projects else None
    except _BROKEN:
        return None


def _unit_scale(model) -> float:
    """Metres per file length unit."""
    import ifcopenshell.util.unit

    try:
        s = float(ifcopenshell.util.unit.calculate_unit_scale(model))
    except _BROKEN:
        return 1.0
    return s if math.isfinite(s) and s > 0 else 1.0


def _vec(direction, default) -> np.ndarray:
    if direction is None:
        return np.array(default, float)
    v = np.array(list(direction.DirectionRatios) + [0.0] * 3, float)[:3]
    if not np.all(np.isfinite(v)) or np.linalg.norm(v) < 1e-12:
        raise _Skip(f"degenerate direction #{direction.id()}")
    return v / np.linalg.norm(v)


def _point(p, dim: int = 3) -> np.ndarray:
    if p is None:
        return np.zeros(dim)
    c = getattr(p, "Coordinates", None)
    if c is None:
        raise _Skip(f"unsupported point #{p.id()} ({p.is_a()})")
    v = np.array(list(c) + [0.0] * 3, float)[:dim]
    if not np.all(np.isfinite(v)):
        raise _Skip(f"non-finite coordinates in #{p.id()}")
    return v


def _axis2placement(p) -> np.ndarray:
    """4x4 of an IfcAxis2Placement2D/3D (file units)."""
    m = np.eye(4)
    if p is None:
        return m
    cls = p.is_a()
    if cls == "IfcAxis2Placement3D":
        z = _vec(p.Axis, (0, 0, 1))
        x = _vec(p.RefDirection, (1, 0, 0))
    elif cls == "IfcAxis2Placement2D":
        z = np.array([0.0, 0.0, 1.0])
        x = _vec(p.RefDirection, (1, 0, 0))
        x[2] = 0.0
    else:
        raise _Skip(f"unsupported placement #{p.id()} ({cls})")
    x = x - z * (x @ z)
    if np.linalg.norm(x) < 1e-9:
        raise _Skip(f"placement #{p.id()} has parallel axes")
    x /= np.linalg.norm(x)
    m[:3, 0], m[:3, 1], m[:3, 2] = x, np.cross(z, x), z
    m[:3, 3] = _point(p.Location)
    return m


def _object_placement(obj) -> np.ndarray:
    """4x4 of an object placement through its PlacementRelTo chain (file units)."""
    m = np.eye(4)
    lp = getattr(obj, "ObjectPlacement", None)
    depth = 0
    while lp is not None:
        if depth > MAX_PLACEMENT_DEPTH:
            raise _Skip("placement chain too deep (cyclic?)")
        if not lp.is_a("IfcLocalPlacement"):
            raise _Skip(f"unsupported placement #{lp.id()} ({lp.is_a()})")
        m = _axis2placement(lp.RelativePlacement) @ m
        lp = lp.PlacementRelTo
        depth += 1
    return m


def _curve_points(curve) -> tuple[np.ndarray, bool]:
    """Vertices of a 2D/3D curve (file units) and whether it is made of straight pieces."""
    cls = curve.is_a()
    if cls == "IfcPolyline":
        return np.array([_point(p) for p in curve.Points]), True
    if cls == "IfcIndexedPolyCurve":
        pts = np.array([list(c) + [0.0] * (3 - len(c)) for c in curve.Points.CoordList], float)
        segs = curve.Segments or []
        straight = all(s.is_a("IfcLineIndex") for s in segs)
        if segs:
            idx = [i - 1 for s in segs for i in s.wrappedValue]
            pts = pts[np.array(idx, int)] if straight else pts
        return pts, straight
    if cls == "IfcTrimmedCurve":
        basis = curve.BasisCurve
        if not basis.is_a("IfcLine"):
            return np.zeros((0, 3)), False
        ends = []
        for trim in (curve.Trim1, curve.Trim2):
            pt = next((t for t in trim if hasattr(t, "is_a") and t.is_a("IfcCartesianPoint")), None)
            if pt is not None:
                ends.append(_point(pt))
            else:
                par = next((float(t.wrappedValue) for t in trim if hasattr(t, "wrappedValue")), None)
                if par is None:
                    raise _Skip(f"trimmed curve #{curve.id()} without usable trims")
                v = basis.Dir
                d = _vec(v.Orientation, (1, 0, 0)) * float(v.Magnitude)
                ends.append(_point(basis.Pnt) + par * d)
        if not curve.SenseAgreement:
            ends.reverse()
        return np.array(ends), True
    if cls == "IfcCompositeCurve":
        pts, straight = [], True
        for seg in curve.Segments:
            sp, st = _curve_points(seg.ParentCurve)
            if not seg.SameSense:
                sp = sp[::-1]
            pts.extend(sp)
            straight &= st
        return np.array(pts) if pts else np.zeros((0, 3)), straight
    if cls == "IfcLine":
        raise _Skip(f"unbounded axis line #{curve.id()}")
    return np.zeros((0, 3)), False  # circles, splines, ...: curved


def _profile_points(profile) -> np.ndarray:
    """2D outline vertices of a profile (file units)."""
    cls = profile.is_a()
    if cls == "IfcRectangleProfileDef":
        hx, hy = float(profile.XDim) / 2, float(profile.YDim) / 2
        pts = np.array([[-hx, -hy, 0, 1], [hx, -hy, 0, 1], [hx, hy, 0, 1], [-hx, hy, 0, 1]])
        pos = _axis2placement(profile.Position) if profile.Position else np.eye(4)
        return (pos @ pts.T).T[:, :2]
    if profile.is_a("IfcArbitraryClosedProfileDef"):
        pts, straight = _curve_points(profile.OuterCurve)
        if not straight or len(pts) < 3:
            raise _Skip(f"profile #{profile.id()} has a curved or unsupported outline")
        return pts[:, :2]
    raise _Skip(f"unsupported profile #{profile.id()} ({cls})")


def _solids(item, m: np.ndarray, out: list) -> None:
    """Append (corners (N,3), extrusion direction (3,)) in object coordinates for every
    extruded solid of a representation item (through booleans and mapped items)."""
    cls = item.is_a()
    if cls == "IfcExtrudedAreaSolid":
        pos = m @ _axis2placement(item.Position)
        prof = _profile_points(item.SweptArea)
        d = _vec(item.ExtrudedDirection, (0, 0, 1)) * float(item.Depth)
        base = np.c_[prof, np.zeros(len(prof)), np.ones(len(prof))]
        top = base.copy()
        top[:, :3] += d
        corners = (pos @ np.vstack([base, top]).T).T[:, :3]
        out.append((corners, pos[:3, :3] @ d))
    elif item.is_a("IfcBooleanResult"):  # incl. IfcBooleanClippingResult: keep the first operand
        _solids(item.FirstOperand, m, out)
    elif cls == "IfcMappedItem":
        import ifcopenshell.util.placement

        src = item.MappingSource
        t = np.asarray(ifcopenshell.util.placement.get_mappeditem_transformation(item), float)
        for sub in src.MappedRepresentation.Items:
            _solids(sub, m @ t, out)
    else:
        raise _Skip(f"unsupported body item #{item.id()} ({cls})")


def _representation(product, identifier: str):
    rep = getattr(product, "Representation", None)
    if rep is None:
        return None
    for r_ in rep.Representations or []:
        if (r_.RepresentationIdentifier or "") == identifier:
            return r_
    return None


