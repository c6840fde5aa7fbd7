"""The planned masonry back to IFC: every laid unit as an element aggregated under its wall.

:func:`layout_ifc` takes a plan output document (``wallbuilder/layout@1``, with the site
planner's ``stations`` when it ran) and writes:

- each brick as an ``IfcBuildingElementPart`` (``Name`` its id, ``ObjectType`` its brick type)
  and each lintel as an ``IfcMember`` (``ObjectType`` ``LINTEL``), with a box body (an
  ``IfcExtrudedAreaSolid`` of an ``IfcRectangleProfileDef``, or of an
  ``IfcArbitraryClosedProfileDef`` of its outline for a piece cut on the skew at an oblique
  junction (``skew_cut``); one shared shape per size) and an
  absolute placement at the unit's centre with local x along its yaw (the profile's x is the
  brick's ``along`` and y its ``width`` for a stretcher, swapped for a header, whose yaw is
  turned a quarter from the wall's; a lintel's x is its ``length``);
- the property set ``Wallbuilder_Unit``: ``BrickType`` (or ``LintelType``), ``Seq`` (build
  order), ``Course``, ``Kind`` (full, half, cut...), ``Orientation``, ``Station`` (the vehicle
  stop that lays it, when the site was planned) and ``Wall``;
- each wall tie of a cavity wall or veneer (the document's ``wall_ties``) as an
  ``IfcMechanicalFastener`` (``ObjectType`` ``WALL TIE``, its ``NominalLength``) placed at its
  middle in the cavity with local x across it, its ``Axis`` the tie's line, and the property set
  ``Wallbuilder_Tie`` (kind, edge, walls, courses, rule), under the first wall of its pair;
- ``IfcRelAggregates`` from each wall to its units (an architect sees the wall decomposed into
  its planned masonry).

With ``source`` (the IFC file the plan was imported from) the units go **into a copy of that
model**: each layout wall is found again by the element it came from (the plan wall's
``source``, the IfcWall's GlobalId: the leaves of a cavity wall and the strips of a gable all go
under their wall), else by the id the importer gave it (the ``IfcWall``'s ``Name``,
``W<step id>`` without one, ``Name-2``... for repeated names, in file order), and
positions are written in the file's length unit (the site frame of the import is the frame of
the outermost placement, so absolute placements need no other transform). A wall that cannot
be found gets a new ``IfcWall`` in the storey of the plan wall's name (a warning in the log). Without ``source`` a new IFC4 file is
made: project (metres), site, building, storey, one ``IfcWall`` per wall (with its ``Axis``
polyline when the plan is given) and the units under them.

Positions are the document's (site frame, m); its yaw [rad] about z.
"""
from __future__ import annotations

import base64
import logging
import math
import os
import re
import time
from collections import defaultdict
from typing import Any

import ifcopenshell
import ifcopenshell.util.unit

from kbts.errors import KbtsError

log = logging.getLogger(__name__)

PSET = "Wallbuilder_Unit"
TIE_PSET = "Wallbuilder_Tie"
APP = "Wallbuilder"


class IfcExportError(KbtsError):
    """The IFC export failed (an unreadable source model)."""


def _open_source(data: bytes) -> ifcopenshell.file:
    text = data.decode("utf-8", errors="replace") if isinstance(data, (bytes, bytearray)) else str(data)
    if not text.lstrip().startswith("ISO-10303-21"):
        raise IfcExportError("the source model is not an IFC (STEP) file", code="invalid_ifc")
    try:
        model = ifcopenshell.file.from_string(text)
    except (RuntimeError, ValueError) as exc:
        raise IfcExportError(f"cannot parse the source IFC model: {exc}", code="invalid_ifc") from None
    return model


class _Writer:
    def __init__(self, f: ifcopenshell.file, scale: float) -> None:
        self.f = f
        self.s = 1.0 / scale  # file units per metre
        self.ifc2x3 = f.schema == "IFC2X3"
        self.shapes: dict[tuple, Any] = {}
        self.props: dict[tuple, Any] = {}
        self.owner = self._owner_history()
        self.context = self._body_context()
        self.z = f.createIfcDirection((0.0, 0.0, 1.0))
        self.origin = f.createIfcCartesianPoint((0.0, 0.0, 0.0))

    # ---------------------------------------------------------------- model plumbing
    def _owner_history(self):
        existing = self.f.by_type("IfcOwnerHistory")
        if existing:
            return existing[0]
        if not self.ifc2x3:  # optional in IFC4
            return None
        f = self.f
        person = f.createIfcPerson(None, None, APP)
        org = f.createIfcOrganization(None, APP)
        app = f.createIfcApplication(org, "1", APP, APP)
        return f.createIfcOwnerHistory(f.createIfcPersonAndOrganization(person, org), app, None, "ADDED",
                                       None, None, None, int(time.time()))

    def _body_context(self):
        ctxs = [c for c in self.f.by_type("IfcGeometricRepresentationContext")
                if not c.is_a("IfcGeometricRepresentationSubContext") and (c.ContextType or "") == "Model"]
        subs = [c for c in self.f.by_type("IfcGeometricRepresentationSubContext")
                if (c.ContextIdentifier or "") == "Body"]
        if subs:
            return subs[0]
        if ctxs:
            return ctxs[0]
        f = self.f
        ctx = f.createIfcGeometricRepresentationContext(None, "Model", 3, 1e-5,
                                                        f.createIfcAxis2Placement3D(f.createIfcCartesianPoint((0.0, 0.0, 0.0))),
                                                        None)
        projects = f.by_type("IfcProject")
        if projects:
            projects[0].RepresentationContexts = tuple(projects[0].RepresentationContexts or ()) + (ctx,)
        return ctx

    def guid(self) -> str:
        return new_guid()

    def box(self, dx: float, dy: float, dz: float):
        """A shared product shape: a dx x dy x dz [m] box centred on the placement origin."""
        key = (round(dx, 9), round(dy, 9), round(dz, 9))
        shape = self.shapes.get(key)
        if shape is None:
            f, s = self.f, self.s
            prof = f.createIfcRectangleProfileDef("AREA", None, f.createIfcAxis2Placement2D(
                f.createIfcCartesianPoint((0.0, 0.0))), dx * s, dy * s)
            pos = f.createIfcAxis2Placement3D(f.createIfcCartesianPoint((0.0, 0.0, -dz * s / 2)))
            solid = f.createIfcExtrudedAreaSolid(prof, pos, self.z, dz * s)
            rep = f.createIfcShapeRepresentation(self.context, "Body", "SweptSolid", (solid,))
            shape = self.shapes[key] = f.createIfcProductDefinitionShape(None, None, (rep,))
        return shape

    def prism(self, outline, dz: float):
        """A shared product shape: the plan ``outline`` ((m, 2) [m], in the unit's frame, centred on
        the placement origin; a piece cut on the skew) extruded dz [m], centred in height."""
        pts = tuple((round(float(x), 9), round(float(y), 9)) for x, y in outline)
        key = ("prism", pts, round(dz, 9))
        shape = self.shapes.get(key)
        if shape is None:
            f, s = self.f, self.s
            poly = f.createIfcPolyline([f.createIfcCartesianPoint((x * s, y * s)) for x, y in pts + pts[:1]])
            prof = f.createIfcArbitraryClosedProfileDef("AREA", None, poly)
            pos = f.createIfcAxis2Placement3D(f.createIfcCartesianPoint((0.0, 0.0, -dz * s / 2)))
            solid = f.createIfcExtrudedAreaSolid(prof, pos, self.z, dz * s)
            rep = f.createIfcShapeRepresentation(self.context, "Body", "SweptSolid", (solid,))
            shape = self.shapes[key] = f.createIfcProductDefinitionShape(None, None, (rep,))
        return shape

    def prop(self, name: str, kind: str, value):
        """A shared IfcPropertySingleValue (properties may belong to many sets in IFC4 and
        IFC2X3; sharing the repeated ones keeps an 11 000-brick house at ~8 entities a brick)."""
        key = (name, kind, value)
        p = self.props.get(key)
        if p is None:
            p = self.props[key] = self.f.createIfcPropertySingleValue(name, None, self.f.create_entity(kind, value),
                                                                      None)
        return p

    def wall(self, wall_id: str, geometry: tuple | None, storey):
        """A new IfcWall (with its axis when ``geometry`` = (start, end, base_z) [m] is known)."""
        f, s = self.f, self.s
        rep = None
        place = f.createIfcLocalPlacement(None, f.createIfcAxis2Placement3D(self.origin))
        if geometry is not None:
            (x0, y0), (x1, y1), z0 = geometry
            line = f.createIfcPolyline((f.createIfcCartesianPoint((x0 * s, y0 * s, z0 * s)),
                                        f.createIfcCartesianPoint((x1 * s, y1 * s, z0 * s))))
            axis = f.createIfcShapeRepresentation(self.context, "Axis", "Curve3D", (line,))
            rep = f.createIfcProductDefinitionShape(None, None, (axis,))
        w = f.create_entity("IfcWall", GlobalId=self.guid(), OwnerHistory=self.owner, Name=wall_id,
                            ObjectPlacement=place, Representation=rep)
        if storey is not None:
            f.createIfcRelContainedInSpatialStructure(self.guid(), self.owner, None, None, (w,), storey)
        return w


def _new_model(name: str) -> ifcopenshell.file:
    """An empty IFC4 model in metres: project, site, building, storey."""
    f = ifcopenshell.file(schema="IFC4")
    units = f.createIfcUnitAssignment((f.createIfcSIUnit(None, "LENGTHUNIT", None, "METRE"),
                                       f.createIfcSIUnit(None, "PLANEANGLEUNIT", None, "RADIAN")))
    ctx = f.createIfcGeometricRepresentationContext(None, "Model", 3, 1e-5, f.createIfcAxis2Placement3D(
        f.createIfcCartesianPoint((0.0, 0.0, 0.0))), None)
    f.createIfcGeometricRepresentationSubContext("Body", "Model", None, None, None, None, ctx, None,
                                                 "MODEL_VIEW", None)
    project = f.createIfcProject(new_guid(), None, name or "wallbuilder plan", None, None, None, None,
                                 (ctx,), units)
    parent = project
    for cls, nm in (("IfcSite", "site"), ("IfcBuilding", "building"), ("IfcBuildingStorey", "ground floor")):
        el = f.create_entity(cls, GlobalId=new_guid(), Name=nm, ObjectPlacement=f.createIfcLocalPlacement(
            None, f.createIfcAxis2Placement3D(f.createIfcCartesianPoint((0.0, 0.0, 0.0)))), CompositionType="ELEMENT")
        f.createIfcRelAggregates(new_guid(), None, None, None, parent, (el,))
        parent = el
    return f


def _match_walls(model: ifcopenshell.file, wall_ids, plan=None) -> dict[str, Any]:
    """Layout wall id -> the source IfcWall: by the plan wall's ``source`` GlobalId, else by the
    importer's naming (see the module docstring)."""
    out: dict[str, Any] = {}
    if plan is not None:
        for pw in plan.walls:
            if pw.source:
                try:
                    el = model.by_guid(pw.source)
                except RuntimeError:  # not a GlobalId of this model (a DXF handle, another file)
                    continue
                if el is not None and el.is_a("IfcWall"):
                    out[pw.id] = el
    elements = list(model.by_type("IfcWall"))
    by_name: dict[str, list] = defaultdict(list)
    for el in elements:
        by_name[str(el.Name or f"W{el.id()}").strip() or "W"].append(el)
    for wid in wall_ids:
        if wid in out:
            continue
        base, k = wid, 1
        head, sep, tail = wid.rpartition("-")
        if wid not in by_name and sep and tail.isdigit() and head in by_name:
            base, k = head, int(tail)
        cands = by_name.get(base, [])
        if len(cands) >= k:
            out[wid] = cands[k - 1]
    return out


def _storey(model: ifcopenshell.file):
    storeys = model.by_type("IfcBuildingStorey")
    return storeys[0] if storeys else None


def new_guid() -> str:
    """A random IFC GlobalId: 128 bits in 22 characters of IFC's base-64 alphabet, most
    significant first (what ``ifcopenshell.guid.new`` makes, ~10x faster): the standard base64
    of the 16 bytes behind two zero bytes, less its first two (zero) characters, mapped from the
    standard alphabet to IFC's."""
    return base64.b64encode(b"\0\0" + os.urandom(16))[2:].decode("ascii").translate(_GUID_TABLE)


_GUID_TABLE = str.maketrans("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/",
                            "0123456789ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz_$")
_STEP_PLAIN = re.compile(r"^[\x20-\x26\x28-\x5b\x5d-\x7e]*$")  # printable ASCII without ' and \\


def _real(v: float) -> str:
    """A STEP REAL (always with a decimal point: 1. , 2.5E-05)."""
    t = repr(float(v)).upper()
    mant, e, exp = t.partition("E")
    if "." not in mant:
        mant += "."
    return mant + (e + exp if e else "")


def _str(v: str) -> str:
    r"""A STEP string: quotes doubled, backslashes doubled, non-ASCII as \X2\ hex."""
    v = str(v)
    if _STEP_PLAIN.match(v):
        return "'" + v + "'"
    out = []
    for ch in str(v):
        o = ord(ch)
        if ch == "'":
            out.append("''")
        elif ch == "\\":
            out.append("\\\\")
        elif 0x20 <= o < 0x7F:
            out.append(ch)
        elif o <= 0xFFFF:
            out.append(f"\\X2\\{o:04X}\\X0\\")
        else:
            out.append(f"\\X4\\{o:08X}\\X0\\")
    return "'" + "".join(out) + "'"


def _ref(e) -> str:
    return "$" if e is None else f"#{e.id()}"


class _Bulk:
    """Entity lines written as STEP text (ifcopenshell sets attributes one call at a time, about
    1 ms a brick with its property set; formatting the lines directly costs ~40 us)."""

    def __init__(self, first_id: int) -> None:
        self.next = first_id
        self.lines: list[str] = []

    def add(self, text: str) -> int:
        i = self.next
        self.next += 1
        self.lines.append(f"#{i}={text};")
        return i


def layout_ifc(document: dict, source: bytes | None = None, plan=None) -> str:
    """The IFC model (STEP text) of ``document``'s bricks and lintels (see the module docstring).

    ``source``: the IFC file the plan came from (the units go into a copy of it); ``plan``: the
    :class:`kbts.spec.WallPlan` (SI), used for the axes of new walls.
    """
    t0 = time.perf_counter()
    model = _open_source(source) if source is not None else _new_model(str(document.get("name") or ""))
    scale = float(ifcopenshell.util.unit.calculate_unit_scale(model)) if source is not None else 1.0
    if not (math.isfinite(scale) and scale > 0):
        scale = 1.0
    w = _Writer(model, scale)
    k = w.s  # file units per metre
    bricks = document.get("bricks") or []
    lintels = document.get("lintels") or []
    station_of: dict[str, str] = {}
    for st in document.get("stations") or []:
        for uid in list(st.get("bricks", [])) + list(st.get("lintels", [])):
            station_of.setdefault(uid, st["id"])
    ties = document.get("wall_ties") or []
    wall_ids = list(dict.fromkeys([b["wall"] for b in bricks] + [lt["wall"] for lt in lintels]
                                  + [t["walls"][0] for t in ties]))
    walls = _match_walls(model, wall_ids, plan) if source is not None else {}
    geometry = {pw.id: (tuple(pw.start), tuple(pw.end), pw.base_z) for pw in plan.walls} if plan is not None else {}
    storey = _storey(model)
    storeys = {str(st.Name): st for st in model.by_type("IfcBuildingStorey") if st.Name}
    storey_of = {pw.id: pw.storey for pw in plan.walls} if plan is not None else {}
    for wid in wall_ids:
        if wid not in walls:
            if source is not None:
                log.warning("IFC export: wall %r is not in the source model; a new IfcWall holds its units", wid)
            walls[wid] = w.wall(wid, geometry.get(wid), storeys.get(storey_of.get(wid) or "", storey))

    # what the units share, through ifcopenshell (few entities): directions, shapes, properties
    units = []  # (ifc class, object type, predefined, unit doc, (dx, dy, dz), {prop: (kind, value)})
    for b in bricks:
        dx, dy = (b["width"], b["along"]) if b.get("orientation") == "header" else (b["along"], b["width"])
        units.append(("IFCBUILDINGELEMENTPART", b["brick"], "NOTDEFINED", b, (dx, dy, b["height"]),
                      {"BrickType": ("IfcLabel", b["brick"]), "Course": ("IfcInteger", int(b["course"])),
                       "Kind": ("IfcLabel", b.get("kind")), "Orientation": ("IfcLabel", b.get("orientation")),
                       "Wall": ("IfcLabel", b["wall"]), "Station": ("IfcLabel", station_of.get(b["id"]))}))
    for lt in lintels:
        units.append(("IFCMEMBER", "LINTEL", "USERDEFINED", lt, (lt["length"], lt["width"], lt["height"]),
                      {"LintelType": ("IfcLabel", lt["type"]), "Course": ("IfcInteger", int(lt["course"])),
                       "Opening": ("IfcLabel", lt.get("opening")), "Wall": ("IfcLabel", lt["wall"]),
                       "Station": ("IfcLabel", station_of.get(lt["id"]))}))
    prepared = []
    refs: dict[tuple, str] = {}  # STEP references of the shared entities, by what they hold

    def shared_ref(key, make) -> str:
        r = refs.get(key)
        if r is None:
            r = refs[key] = _ref(make())
        return r

    for cls, otype, predef, u, dims, props in units:
        yaw = float(u["yaw"])
        ref = shared_ref(("dir", yaw), lambda: model.createIfcDirection((math.cos(yaw), math.sin(yaw), 0.0)))
        shared = ",".join(shared_ref(("prop", n, kind, v), lambda: w.prop(n, kind, v))
                          for n, (kind, v) in props.items() if v is not None)
        outline = (u.get("skew_cut") or {}).get("outline")
        if outline:  # cut on the skew: its true outline, not its bounding box
            shape = shared_ref(("prism", str(outline), dims[2]), lambda: w.prism(outline, dims[2]))
        else:
            shape = shared_ref(("box",) + tuple(dims), lambda: w.box(*dims))
        prepared.append((cls, otype, predef, u, shape, ref, shared))

    # one line per per-unit entity, appended to the model's text
    bulk = _Bulk(int(model.get_max_id()) + 1)
    oh, zdir = _ref(w.owner), _ref(w.z)
    tail = "" if w.ifc2x3 else ",.{}."
    parts: dict[str, list[int]] = defaultdict(list)
    for cls, otype, predef, u, shape, ref, shared in prepared:
        pt = bulk.add(f"IFCCARTESIANPOINT(({_real(u['x'] * k)},{_real(u['y'] * k)},{_real(u['z'] * k)}))")
        ax = bulk.add(f"IFCAXIS2PLACEMENT3D(#{pt},{zdir},{ref})")
        lp = bulk.add(f"IFCLOCALPLACEMENT($,#{ax})")
        el = bulk.add(f"{cls}('{new_guid()}',{oh},{_str(u['id'])},$,{_str(otype)},#{lp},{shape},$"
                      + (tail.format(predef) if tail else "") + ")")
        seq = bulk.add(f"IFCPROPERTYSINGLEVALUE('Seq',$,IFCINTEGER({int(u['seq'])}),$)")
        ps = bulk.add(f"IFCPROPERTYSET('{new_guid()}',{oh},{_str(PSET)},$,(#{seq}{',' if shared else ''}{shared}))")
        bulk.add(f"IFCRELDEFINESBYPROPERTIES('{new_guid()}',{oh},$,$,(#{el}),#{ps})")
        parts[u["wall"]].append(el)
    for t in ties:
        parts[t["walls"][0]].append(_tie(bulk, w, t, oh, zdir, tail, shared_ref, model))
    for wid, els in parts.items():
        wall = walls[wid]
        bulk.add(f"IFCRELAGGREGATES('{new_guid()}',{oh},{_str(f'{wall.Name or wid} masonry')},$,{_ref(wall)},"
                 f"({','.join(f'#{e}' for e in els)}))")
    text = model.to_string()
    cut = text.rindex("ENDSEC;")
    out = text[:cut] + "\n".join(bulk.lines) + "\n" + text[cut:]
    log.info("IFC export: %d bricks, %d lintels, %d wall ties under %d walls in %.2f s", len(bricks), len(lintels),
             len(ties), len(parts), time.perf_counter() - t0)
    return out


def _tie(bulk: _Bulk, w: _Writer, t: dict, oh: str, zdir: str, tail: str, shared_ref, model) -> int:
    """One wall tie (a ``wall_ties`` entry of the document) as an ``IfcMechanicalFastener``
    (``ObjectType`` ``WALL TIE``, ``NominalLength`` its length in file units; a frame tie has
    none): placed at its middle in the cavity, local x across the cavity (its ``yaw``), its
    ``Axis`` the tie's line from one leaf to the other; the property set ``Wallbuilder_Tie``:
    ``Kind`` (general, edge), ``Edge`` (which), ``Walls``, ``Courses``, ``Rule``. Returns its id."""
    k = w.s
    yaw = float(t["yaw"])
    ref = shared_ref(("dir", yaw), lambda: model.createIfcDirection((math.cos(yaw), math.sin(yaw), 0.0)))
    pt = bulk.add(f"IFCCARTESIANPOINT(({_real(t['x'] * k)},{_real(t['y'] * k)},{_real(t['z'] * k)}))")
    ax = bulk.add(f"IFCAXIS2PLACEMENT3D(#{pt},{zdir},{ref})")
    lp = bulk.add(f"IFCLOCALPLACEMENT($,#{ax})")
    length = t.get("length")
    rep = "$"
    if length:
        half = length * k / 2
        a = bulk.add(f"IFCCARTESIANPOINT(({_real(-half)},0.,0.))")
        b = bulk.add(f"IFCCARTESIANPOINT(({_real(half)},0.,0.))")
        line = bulk.add(f"IFCPOLYLINE((#{a},#{b}))")
        sr = bulk.add(f"IFCSHAPEREPRESENTATION({_ref(w.context)},'Axis','Curve3D',(#{line}))")
        rep = f"#{bulk.add(f'IFCPRODUCTDEFINITIONSHAPE($,$,(#{sr}))')}"
    nominal = _real(length * k) if length else "$"
    el = bulk.add(f"IFCMECHANICALFASTENER('{new_guid()}',{oh},{_str(t['id'])},$,'WALL TIE',#{lp},{rep},$,$,{nominal}"
                  + (tail.format("USERDEFINED") if tail else "") + ")")
    props = {"Kind": t.get("kind"), "Edge": t.get("edge"), "Walls": ", ".join(t["walls"]),
             "Courses": ", ".join(str(c) for c in t.get("courses") or ()), "Rule": t.get("rule")}
    vals = [bulk.add(f"IFCPROPERTYSINGLEVALUE({_str(n)},$,IFCLABEL({_str(v)}),$)") for n, v in props.items() if v]
    ps = bulk.add(f"IFCPROPERTYSET('{new_guid()}',{oh},'{TIE_PSET}',$,({','.join(f'#{v}' for v in vals)}))")
    bulk.add(f"IFCRELDEFINESBYPROPERTIES('{new_guid()}',{oh},$,$,(#{el}),#{ps})")
    return el


def write_layout_ifc(document: dict, path, source: bytes | None = None, plan=None) -> None:
    """:func:`layout_ifc` written to ``path`` (ASCII STEP text)."""
    with open(path, "w", encoding="ascii", newline="\n") as fh:
        fh.write(layout_ifc(document, source, plan))
