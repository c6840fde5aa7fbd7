"""IFC wall plans: ``IfcWall``/``IfcWallStandardCase`` with their openings -> a plan document.

Read with ifcopenshell (STEP parsing only: no geometry kernel, no boolean subtraction, which
fails on real files). For every wall:

- **axis**: the "Axis" representation (a straight ``IfcPolyline``/``IfcIndexedPolyCurve``/
  ``IfcTrimmedCurve`` on an ``IfcLine``/``IfcCompositeCurve`` of lines), taken through the
  wall's object placement chain into the site frame (the frame of the outermost placement),
  then moved sideways onto the centre of the masonry by the material layer set usage
  (``OffsetFromReferenceLine`` + sense x total thickness / 2) or, without a usage, by the body
  footprint's centre. Without an axis the body footprint gives the line along the wall's
  local x.
- **thickness**: ``Qto_WallBaseQuantities.Width`` (or ``BaseQuantities.Width``), else the
  material layer set's total thickness, else the body footprint's width across the axis.
- **height**: the quantity ``Height``, else the body extrusion's vertical extent.
- **base_z**: the bottom of the body (or the placement's z) in the site frame; that already
  contains the storey's placement; a storey whose placement sits at 0 but whose
  ``Elevation`` is not 0 contributes its ``Elevation`` (with a warning).
- **openings**: ``IfcOpeningElement`` through ``IfcRelVoidsElement``, kind from the filling
  (``IfcDoor`` -> door, ``IfcWindow`` -> window, none -> opening) through
  ``IfcRelFillsElement``; offset/width/sill/head from the corners of the opening's own
  extruded solids (placement x position x profile x extrusion) projected on the wall's axis
  and the vertical.
- **brick**: the wall's material names (layers thickest first, then the set's name) through
  the material map (``data/materials/material_map.yaml``, overridable with the
  ``material_map`` option); a ``Wallbuilder_Wall`` property set may give ``Brick``, ``Bond``,
  ``Mortar`` and the joints ``BedJoint``, ``HeadJoint``, ``HeadJointTolerance`` (file length
  units) directly.
- **units**: the file's ``IfcUnitAssignment`` length unit (``ifcopenshell.util.unit``).

What cannot be mapped (curved or bent axes, bodies that are not vertical extrusions,
tilted placements, openings that cross the wall's end or void two walls, unreadable
references in a broken file) becomes a warning naming the element by its IFC id (``#123``)
and is skipped; when no wall remains the import fails with ``no_walls``.
"""
from __future__ import annotations

import logging
import math
from pathlib import Path
from typing import Any

import numpy as np

from kbts.importers import ImportResult
from kbts.importers.cad_common import (
    CadImportError,
    ImportOptions,
    check_size,
    map_material,
    material_table,
    plan_document,
    r,
    unique_id,
)

log = logging.getLogger(__name__)

TOL = 1e-6  # [m] geometric tolerance (coincidence, containment)
TOL_DIR = 1e-6  # [-] |sin| of the angle below which two directions are parallel
MAX_PLACEMENT_DEPTH = 64  # deeper placement chains are treated as cyclic/hostile

# errors that a broken (truncated, dangling-reference) file raises from ifcopenshell
_BROKEN = (RuntimeError, AttributeError, TypeError, ValueError, IndexError, KeyError,
           ZeroDivisionError, OverflowError)


#: Wallbuilder_Wall length properties (file length units) -> plan wall fields [m]
JOINT_PROPS = {"bed_joint": "BedJoint", "head_joint": "HeadJoint",
               "head_joint_tolerance": "HeadJointTolerance"}


class _Skip(Exception):
    """An element that cannot be mapped; the message says why."""


def read_ifc_bytes(data: bytes, filename: str = "plan.ifc", **options: Any) -> tuple[dict, list[str]]:
    """Parse an IFC file's bytes into ``(plan document, warnings)``.

    ``options`` are those of :class:`~kbts.importers.cad_common.ImportOptions` (``name``,
    ``defaults``, ``site``, ``material_map``, ``max_bytes``, ``max_entities``).
    Raises :class:`~kbts.importers.cad_common.CadImportError` (codes ``empty_file``,
    ``file_too_large``, ``invalid_ifc``, ``too_many_entities``, ``no_walls``).
    """
    opts = ImportOptions.from_kwargs(options)
    check_size(data, opts, "IFC")
    n_entities = bytes(data).count(b"\n#") + bytes(data[:1]).count(b"#")  # one instance per line
    if n_entities > opts.max_entities:
        raise CadImportError(f"the IFC file has {n_entities} entity instances, more than the limit "
                             f"of {opts.max_entities}", code="too_many_entities")
    warnings: list[str] = []
    data = bytes(data)
    if data.startswith(b"\xef\xbb\xbf"):  # a UTF-8 byte order mark: not STEP, but common
        data = data[3:]
        warnings.append("the IFC file starts with a UTF-8 byte order mark; ignored")
    model = _open(data)
    tail = bytes(data[-256:]).rstrip()
    if b"END-ISO-10303-21" not in tail:
        if not opts.allow_truncated:
            raise CadImportError("the IFC file is truncated: it does not end with END-ISO-10303-21;",
                                 code="truncated_file")
        warnings.append("the IFC file does not end with END-ISO-10303-21; it may be truncated")
    walls = _Reader(model, opts, warnings).walls()
    name = _project_name(model) or Path(filename).stem
    return plan_document(name, walls, opts), warnings


def read_ifc(data: bytes, filename: str = "plan.ifc", **options: Any) -> ImportResult:
    """The ``kbts.importers`` reader for ``.ifc``: :func:`read_ifc_bytes` as an ImportResult."""
    plan, warnings = read_ifc_bytes(data, filename, **options)
    return ImportResult(plan=plan, warnings=warnings, source_format="ifc")


def read_ifc_file(path: Path | str, **options: Any) -> tuple[dict, list[str]]:
    """:func:`read_ifc_bytes` on a file's content."""
    p = Path(path)
    return read_ifc_bytes(p.read_bytes(), p.name, **options)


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


# ---------------------------------------------------------------- walls

class _Reader:
    def __init__(self, model, opts: ImportOptions, warnings: list[str]) -> None:
        self.model = model
        self.opts = opts
        self.warnings = warnings
        self.s = _unit_scale(model)
        self.table = material_table(opts.material_map)
        self.used_wall_ids: set[str] = set()
        self.used_opening_ids: set[str] = set()

    def warn(self, element, message: str) -> None:
        try:
            label = f"#{element.id()} {element.is_a()}"
            if getattr(element, "Name", None):
                label += f" '{element.Name}'"
        except _BROKEN:
            label = "an element"
        text = f"{label}: {message}"
        log.info("IFC import: %s", text)
        self.warnings.append(text)

    def walls(self) -> list[dict]:
        try:
            elements = list(self.model.by_type("IfcWall"))
        except _BROKEN:
            elements = []
        if not elements:
            raise CadImportError("the IFC file contains no IfcWall", code="no_walls")
        out = []
        for el in elements:
            try:
                out.append(self.wall(el))
            except _Skip as exc:
                self.warn(el, f"{exc}; skipped")
            except _BROKEN as exc:
                self.warn(el, f"cannot be read ({type(exc).__name__}: {exc}); skipped")
        self.check_fillings()
        if not out:
            raise CadImportError(f"none of the {len(elements)} IFC walls could be mapped: "
                                 + "; ".join(self.warnings[-5:]), code="no_walls")
        return out

    def check_fillings(self) -> None:
        try:
            fillers = list(self.model.by_type("IfcDoor")) + list(self.model.by_type("IfcWindow"))
        except _BROKEN:
            return
        for el in fillers:
            try:
                if not el.FillsVoids:
                    self.warn(el, "fills no opening (no IfcRelFillsElement); ignored")
            except _BROKEN:
                pass

    # -------------------------------------------------------- one wall
    def wall(self, el) -> dict:
        s = self.s
        m = _object_placement(el)
        m[:3, 3] *= s
        rot = m[:3, :3]
        if abs(rot[2, 2]) < 1 - TOL_DIR:
            raise _Skip("its placement is tilted (local z is not vertical)")

        solids: list = []
        body = _representation(el, "Body")
        if body is not None:
            for item in body.Items:
                _solids(item, np.eye(4), solids)
        world = []  # corners in the site frame [m]
        for corners, d in solids:
            d_w = rot @ d
            if np.linalg.norm(d_w[:2]) > TOL_DIR * np.linalg.norm(d_w):
                raise _Skip("its body is not a vertical extrusion")
            world.append((rot @ (corners.T * s)).T + m[:3, 3])
        corners_w = np.vstack(world) if world else None

        axis = _representation(el, "Axis")
        if axis is not None and axis.Items:
            pts, straight = _curve_points(axis.Items[0])
            if not straight:
                raise _Skip("its axis is curved (walls must be straight)")
            if len(pts) < 2:
                raise _Skip("its axis has fewer than two points")
            pw = (rot @ (pts.T * s)).T + m[:3, 3]
            a, b = pw[0, :2], pw[-1, :2]
            length = float(np.hypot(*(b - a)))
            if length < TOL:
                raise _Skip("its axis has zero length")
            u = (b - a) / length
            n = np.array([-u[1], u[0]])
            off = (pw[:, :2] - a) @ n
            if np.max(np.abs(off)) > 1e-4:
                raise _Skip("its axis is a polyline with bends (split it into straight walls)")
        elif corners_w is not None:
            u = rot[:2, 0] / np.linalg.norm(rot[:2, 0])
            n = np.array([-u[1], u[0]])
            along = (corners_w[:, :2] - m[:2, 3]) @ u
            across = (corners_w[:, :2] - m[:2, 3]) @ n
            c = (across.min() + across.max()) / 2
            a = m[:2, 3] + u * along.min() + n * c
            b = m[:2, 3] + u * along.max() + n * c
            length = float(along.max() - along.min())
            if length < TOL:
                raise _Skip("its body has zero length")
        else:
            raise _Skip("it has neither an Axis nor a Body representation")

        qto = self.quantities(el)
        usage, layer_total, names = self.material(el)
        # lateral position of the masonry centre relative to the axis line, along n [m]
        centre = None
        if usage is not None and layer_total:
            sense = -1.0 if str(usage.DirectionSense).upper() == "NEGATIVE" else 1.0
            y = rot[:2, 1] / max(np.linalg.norm(rot[:2, 1]), 1e-12)  # wall local y in plan
            v_c = (float(usage.OffsetFromReferenceLine or 0.0) + sense * layer_total / 2) * s
            centre = v_c * float(y @ n)
        elif corners_w is not None:
            across = (corners_w[:, :2] - a) @ n
            centre = float((across.min() + across.max()) / 2)
        if centre:
            a, b = a + n * centre, b + n * centre

        if qto.get("Width"):
            thickness = qto["Width"] * s
        elif layer_total:
            thickness = layer_total * s
        elif corners_w is not None:
            across = (corners_w[:, :2] - a) @ n
            thickness = float(across.max() - across.min())
        else:
            raise _Skip("no thickness: no Width quantity, material layers or body")
        if qto.get("Height"):
            height = qto["Height"] * s
        elif corners_w is not None:
            height = float(corners_w[:, 2].max() - corners_w[:, 2].min())
        else:
            raise _Skip("no height: no Height quantity and no body")
        base_z = float(corners_w[:, 2].min()) if corners_w is not None else float(m[2, 3])
        base_z += self.storey_correction(el)
        if qto.get("Length") and abs(qto["Length"] * s - length) > 1e-3:
            self.warn(el, f"Length quantity {qto['Length'] * s:.4f} m differs from its axis "
                          f"length {length:.4f} m; the axis is used")
        for label, v in (("thickness", thickness), ("height", height), ("base_z", base_z)):
            if not math.isfinite(v):
                raise _Skip(f"non-finite {label}")
        if thickness <= 0 or height <= 0:
            raise _Skip(f"non-positive thickness ({thickness}) or height ({height})")

        props = self.wallbuilder_pset(el)
        brick = props.get("brick") or map_material(names, self.table)
        if brick is None:
            self.warn(el, f"material {names[0]!r} maps to no brick type; the plan default is used"
                      if names else "has no material; the plan default brick is used")
        wid = unique_id(str(el.Name or f"W{el.id()}"), self.used_wall_ids)
        wall: dict[str, Any] = {
            "id": wid,
            "start": [r(a[0]), r(a[1])],
            "end": [r(b[0]), r(b[1])],
            "base_z": r(base_z),
            "height": r(height),
            "thickness": r(thickness),
        }
        if brick:
            wall["brick"] = brick
        for key in ("bond", "mortar"):
            if props.get(key):
                wall[key] = props[key]
        for key in JOINT_PROPS:
            if key in props:
                wall[key] = r(props[key])
        wall["openings"] = self.openings(el, a, u, n, length, base_z, height, thickness)
        return wall

    def quantities(self, el) -> dict[str, float]:
        import ifcopenshell.util.element

        out: dict[str, float] = {}
        try:
            qtos = ifcopenshell.util.element.get_psets(el, qtos_only=True)
        except _BROKEN:
            return out
        for qname in ("Qto_WallBaseQuantities", "BaseQuantities"):
            q = qtos.get(qname) or {}
            for key, alts in (("Width", ("Width", "NominalWidth")),
                              ("Height", ("Height", "NominalHeight")),
                              ("Length", ("Length", "NominalLength"))):
                for alt in alts:
                    v = q.get(alt)
                    if key not in out and isinstance(v, (int, float)) and math.isfinite(v) and v > 0:
                        out[key] = float(v)
        return out

    def material(self, el):
        """(layer set usage or None, total layer thickness [file units] or 0, material names)."""
        import ifcopenshell.util.element

        try:
            mat = ifcopenshell.util.element.get_material(el)
        except _BROKEN:
            return None, 0.0, []
        usage = None
        if mat is not None and mat.is_a("IfcMaterialLayerSetUsage"):
            usage, mat = mat, mat.ForLayerSet
        names: list[str] = []
        total = 0.0
        if mat is None:
            return usage, total, names
        if mat.is_a("IfcMaterialLayerSet"):
            layers = sorted(mat.MaterialLayers or [], key=lambda lay: -float(lay.LayerThickness or 0))
            total = sum(float(lay.LayerThickness or 0) for lay in layers)
            names = [lay.Material.Name for lay in layers if lay.Material is not None]
            names += [mat.LayerSetName] if mat.LayerSetName else []
        elif mat.is_a("IfcMaterial"):
            names = [mat.Name]
        elif mat.is_a("IfcMaterialConstituentSet"):
            names = [c.Material.Name for c in (mat.MaterialConstituents or []) if c.Material]
        elif mat.is_a("IfcMaterialList"):
            names = [m_.Name for m_ in mat.Materials or []]
        return usage, total, [n_ for n_ in names if n_]

    def wallbuilder_pset(self, el) -> dict[str, Any]:
        import ifcopenshell.util.element

        try:
            ps = ifcopenshell.util.element.get_psets(el, psets_only=True).get("Wallbuilder_Wall") or {}
        except _BROKEN:
            return {}
        out: dict[str, Any] = {k.lower(): str(v) for k, v in ps.items()
                               if k.lower() in ("brick", "bond", "mortar") and isinstance(v, str) and v}
        for key, name in JOINT_PROPS.items():
            v = ps.get(name)
            if isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v) and v >= 0:
                out[key] = float(v) * self.s
        return out

    def storey_correction(self, el) -> float:
        """A storey's Elevation when its placement does not already carry it [m]."""
        try:
            rels = el.ContainedInStructure or []
            storey = rels[0].RelatingStructure if rels else None
            if storey is None or not storey.is_a("IfcBuildingStorey") or storey.Elevation is None:
                return 0.0
            z_pl = _object_placement(storey)[2, 3] * self.s
            elev = float(storey.Elevation) * self.s
        except (_Skip, *_BROKEN):
            return 0.0
        if abs(z_pl) < TOL and abs(elev) > TOL:
            self.warn(storey, f"placement at z=0 but Elevation {elev:.4f} m; the Elevation is added")
            return elev
        return 0.0

    # -------------------------------------------------------- openings of a wall
    def openings(self, wall, a, u, n, length, base_z, height, thickness) -> list[dict]:
        out = []
        for rel in wall.HasOpenings or []:
            op = rel.RelatedOpeningElement
            try:
                o = self.opening(op, wall, a, u, n, length, base_z, height, thickness)
            except _Skip as exc:
                self.warn(op, f"{exc}; skipped")
                continue
            except _BROKEN as exc:
                self.warn(op, f"cannot be read ({type(exc).__name__}: {exc}); skipped")
                continue
            if o is not None:
                out.append(o)
        out.sort(key=lambda o: o["offset"])
        return out

    def opening(self, op, wall, a, u, n, length, base_z, height, thickness) -> dict | None:
        s = self.s
        voided = [rel.RelatingBuildingElement for rel in op.VoidsElements or []]
        if len(voided) > 1:
            raise _Skip("it voids " + " and ".join(f"#{v.id()}" for v in voided)
                        + " (an opening across two walls)")
        m = _object_placement(op)
        m[:3, 3] *= s
        solids: list = []
        body = _representation(op, "Body")
        if body is None:
            raise _Skip("it has no Body representation")
        for item in body.Items:
            _solids(item, np.eye(4), solids)
        if not solids:
            raise _Skip("its body has no extruded solid")
        pts = np.vstack([(m[:3, :3] @ (c.T * s)).T + m[:3, 3] for c, _ in solids])
        along = (pts[:, :2] - a) @ u
        across = (pts[:, :2] - a) @ n
        z = pts[:, 2] - base_z
        if across.max() < -thickness / 2 + TOL or across.min() > thickness / 2 - TOL:
            raise _Skip(f"it does not cut through wall #{wall.id()}")
        u0, u1, z0, z1 = along.min(), along.max(), z.min(), z.max()
        if u0 < -1e-4 or u1 > length + 1e-4:
            raise _Skip(f"it reaches beyond the end of wall #{wall.id()} "
                        f"({u0:.3f}..{u1:.3f} m along a {length:.3f} m wall; across two walls?)")
        if z0 > height - TOL or z1 < TOL:
            raise _Skip("it lies above or below the wall")
        # a box aligned with the wall: every corner is a corner of the (along, z) bounding box
        on_box = (np.minimum(np.abs(along - u0), np.abs(along - u1)) < 1e-4) & \
                 (np.minimum(np.abs(z - z0), np.abs(z - z1)) < 1e-4)
        if not np.all(on_box):
            self.warn(op, "is not a box aligned with the wall; its bounding box is used")
        kind, filler = "opening", None
        for rel in op.HasFillings or []:
            el = rel.RelatedBuildingElement
            if el is not None and el.is_a("IfcDoor"):
                kind, filler = "door", el
            elif el is not None and el.is_a("IfcWindow"):
                kind, filler = "window", el
        sill = max(0.0, float(z0))
        if z1 > height + 1e-4:
            self.warn(op, f"head {z1:.4f} m is above the wall height {height:.4f} m; cut to it")
        head = min(float(z1), height)
        name = op.Name or (filler.Name if filler is not None else None) or f"O{op.id()}"
        return {"id": unique_id(str(name), self.used_opening_ids), "kind": kind,
                "offset": r(max(0.0, u0)), "width": r(min(u1, length) - max(0.0, u0)),
                "sill": r(sill), "head": r(head)}
