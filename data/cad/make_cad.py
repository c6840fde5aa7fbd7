#!/usr/bin/env python3
"""Author the CAD versions of the example wall plans (IFC, DXF centre-line, DXF face-line).

    .venv/bin/python data/cad/make_cad.py            # all examples
    .venv/bin/python data/cad/make_cad.py room       # only data/walls/room.json

For every plan ``P.json`` (``data/walls/room.json``, ``data/walls/house.json`` and the small
``data/cad/angled.json``) it writes, beside this script:

- ``P.ifc``        IFC4 written with ``ifcopenshell.api``: IfcProject/Site/Building/Storey,
  one IfcWall per wall (Axis + Body representations, a material layer set usage, the
  Qto_WallBaseQuantities, a ``Wallbuilder_Wall`` pset with bond/mortar), IfcOpeningElement
  voids filled by IfcDoor/IfcWindow. The file's length unit is the plan's (mm or m); the
  building's placement is deliberately offset and rotated (and the storeys raised) so that
  the importer must compose the placement chain into the site frame.
- ``P.dxf``        the centre-line convention of docs/cad.md: one LWPOLYLINE (constant width =
  thickness) or LINE (thickness from XDATA) per wall on layer WALLS, DXF thickness (extrusion)
  = wall height, elevation = base_z, XDATA ``WALLBUILDER`` id/bond/brick/mortar; DOOR/WINDOW/OPENING
  block references at each opening's centre with WIDTH/SILL/HEAD/ID attributes.
- ``P-faces.dxf``  the face-line form: the outline of the union of the wall footprints with
  the openings cut out (so each wall is two parallel face lines with gaps and jamb lines),
  as LINEs (room) or closed LWPOLYLINEs (house); a TEXT label per wall on the wall layer
  (text = id, rotation = wall direction); the same opening blocks.

The generated files are committed; the importer tests compare each with the JSON plan.
"""
from __future__ import annotations

import json
import math
import os
import sys
from pathlib import Path

import ezdxf
import ifcopenshell
import ifcopenshell.api
import ifcopenshell.api.aggregate
import ifcopenshell.api.context
import ifcopenshell.api.feature
import ifcopenshell.api.geometry
import ifcopenshell.api.material
import ifcopenshell.api.project
import ifcopenshell.api.pset
import ifcopenshell.api.root
import ifcopenshell.api.spatial
import ifcopenshell.api.unit
import ifcopenshell.guid
import ifcopenshell.util.element
import numpy as np
import shapely
from shapely.geometry import Polygon
from shapely.ops import unary_union

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]
PLANS = {
    "room": ROOT / "data" / "walls" / "room.json",
    "house": ROOT / "data" / "walls" / "house.json",
    "angled": HERE / "angled.json",
}
#: material names written into the IFC, per brick id (mapped back by material_map.yaml)
MATERIAL_NAMES = {
    "uk-215x102.5x65": "Clay facing brick 215x102.5x65",
    "de-nf-240x115x71": "Vollziegel NF 240x115x71",
    "de-df-240x115x52": "Vollziegel DF 240x115x52",
    "us-modular-194x92x57": "Modular brick 7 5/8 x 3 5/8 x 2 1/4",
    "block-440x215x100": "Concrete block 440x215x100",
}
WALL_FIELDS = ("bond", "brick", "mortar")
JOINT_FIELDS = ("bed_joint", "head_joint", "head_joint_tolerance")  # lengths


# ---------------------------------------------------------------- plan in SI

def load_plan(path: Path) -> dict:
    """The plan with every wall's fields resolved and all lengths in metres."""
    doc = json.loads(path.read_text())
    units = doc.get("units", "mm")
    s = {"mm": 0.001, "m": 1.0}[units]
    defaults = doc.get("defaults", {})
    walls = []
    for w in doc["walls"]:
        def get(k, default=None):
            return w.get(k, defaults.get(k, default))
        walls.append({
            "id": w["id"],
            "start": np.array(w["start"], float) * s,
            "end": np.array(w["end"], float) * s,
            "base_z": float(get("base_z", 0.0)) * s,
            "height": float(get("height")) * s,
            "thickness": float(get("thickness")) * s,
            **{k: get(k) for k in WALL_FIELDS if get(k) is not None},
            **{k: float(get(k)) * s for k in JOINT_FIELDS if get(k) is not None},
            "openings": [
                {"id": o["id"], "kind": o.get("kind", "opening"),
                 "offset": o["offset"] * s, "width": o["width"] * s,
                 "sill": o.get("sill", 0) * s, "head": o["head"] * s}
                for o in w.get("openings", [])
            ],
        })
    return {"name": doc.get("name", path.stem), "units": units, "scale": s,
            "defaults": defaults, "walls": walls}


def frame(w: dict) -> tuple[np.ndarray, np.ndarray, float]:
    d = w["end"] - w["start"]
    length = float(np.hypot(*d))
    u = d / length
    return u, np.array([-u[1], u[0]]), length


# ---------------------------------------------------------------- IFC

def rot_z(yaw: float, t=(0.0, 0.0, 0.0)) -> np.ndarray:
    m = np.eye(4)
    c, s_ = math.cos(yaw), math.sin(yaw)
    m[:2, :2] = [[c, -s_], [s_, c]]
    m[:3, 3] = t
    return m


def _ifc2x3_owner(f):
    """IFC2X3 requires an owner history on every rooted entity: a fixed author/application.
    Returns the previous ifcopenshell owner callbacks (to restore)."""
    import ifcopenshell.api.owner.settings as owner

    previous = (owner.get_user, owner.get_application)
    person = f.createIfcPerson(None, "Wallbuilder", None)
    org = f.createIfcOrganization(None, "Wallbuilder", None)
    user = f.createIfcPersonAndOrganization(person, org)
    app = f.createIfcApplication(org, "0.1", "Wallbuilder make_cad", "make_cad")
    owner.get_user = lambda _f: user
    owner.get_application = lambda _f: app
    return previous


def write_ifc(plan: dict, out: Path, *, schema: str = "IFC4", **kw) -> None:
    """Write ``plan`` as IFC (``schema`` IFC4 or IFC2X3; see :func:`_write_ifc` for ``kw``)."""
    import ifcopenshell.api.owner.settings as owner

    f = ifcopenshell.api.project.create_file(version=schema)
    previous = _ifc2x3_owner(f) if schema == "IFC2X3" else None
    try:
        _write_ifc(f, plan, out, schema=schema, **kw)
    finally:
        if previous is not None:
            owner.get_user, owner.get_application = previous


def _write_ifc(f, plan: dict, out: Path, *, building_offset=(12.5, -3.0, 0.0), building_yaw=0.35,
               opening_style="plan", schema="IFC4") -> None:
    run = ifcopenshell.api.run
    project = run("root.create_entity", f, ifc_class="IfcProject", name=plan["name"])
    prefix = "MILLI" if plan["units"] == "mm" else None
    lu = run("unit.add_si_unit", f, unit_type="LENGTHUNIT", prefix=prefix)
    run("unit.assign_unit", f, units=[lu])
    k = 1.0 / plan["scale"]  # file units per metre
    model = run("context.add_context", f, context_type="Model")
    body = run("context.add_context", f, context_type="Model", context_identifier="Body",
               target_view="MODEL_VIEW", parent=model)
    axis_ctx = run("context.add_context", f, context_type="Model", context_identifier="Axis",
                   target_view="GRAPH_VIEW", parent=model)
    site = run("root.create_entity", f, ifc_class="IfcSite", name="Site")
    building = run("root.create_entity", f, ifc_class="IfcBuilding", name="Building")
    run("aggregate.assign_object", f, products=[site], relating_object=project)
    run("aggregate.assign_object", f, products=[building], relating_object=site)
    run("geometry.edit_object_placement", f, product=site, matrix=np.eye(4))
    run("geometry.edit_object_placement", f, product=building,
        matrix=rot_z(building_yaw, building_offset))

    storeys: dict[float, object] = {}
    materials: dict[str, object] = {}
    for w in plan["walls"]:
        z0 = w["base_z"]
        if z0 not in storeys:
            st = run("root.create_entity", f, ifc_class="IfcBuildingStorey",
                     name=f"Level {z0:+.3f}")
            run("aggregate.assign_object", f, products=[st], relating_object=building)
            run("geometry.edit_object_placement", f, product=st, matrix=rot_z(0.0, (0, 0, z0)))
            st.Elevation = z0 * k
            storeys[z0] = st
        storey = storeys[z0]
        u, n, length = frame(w)
        yaw = math.atan2(u[1], u[0])
        t, h = w["thickness"], w["height"]
        if schema == "IFC2X3":
            wall = run("root.create_entity", f, ifc_class="IfcWallStandardCase", name=w["id"])
        else:
            wall = run("root.create_entity", f, ifc_class="IfcWall", name=w["id"], predefined_type="STANDARD")
        run("spatial.assign_container", f, products=[wall], relating_structure=storey)
        m_wall = rot_z(yaw, (w["start"][0], w["start"][1], z0))
        run("geometry.edit_object_placement", f, product=wall, matrix=m_wall)
        run("geometry.assign_representation", f, product=wall, representation=run(
            "geometry.add_axis_representation", f, context=axis_ctx, axis=[(0.0, 0.0), (length, 0.0)]))
        run("geometry.assign_representation", f, product=wall, representation=run(
            "geometry.add_wall_representation", f, context=body, length=length, height=h,
            thickness=t, offset=-t / 2))
        brick = w.get("brick", plan["defaults"].get("brick", "uk-215x102.5x65"))
        mname = MATERIAL_NAMES.get(brick, brick)
        if mname not in materials:
            materials[mname] = run("material.add_material", f, name=mname,
                                   category=None if schema == "IFC2X3" else "brick")
        lset = run("material.add_material_set", f, name=f"{mname} {t * 1000:g}",
                   set_type="IfcMaterialLayerSet")
        layer = run("material.add_layer", f, layer_set=lset, material=materials[mname])
        run("material.edit_layer", f, layer=layer, attributes={"LayerThickness": t * k})
        run("material.assign_material", f, products=[wall], type="IfcMaterialLayerSetUsage",
            material=lset)
        usage = ifcopenshell.util.element.get_material(wall)
        usage.OffsetFromReferenceLine = -t / 2 * k
        qto = run("pset.add_qto", f, product=wall, name="Qto_WallBaseQuantities")
        run("pset.edit_qto", f, qto=qto, properties={"Length": length * k, "Width": t * k,
                                                     "Height": h * k})
        extra = {name.capitalize(): w[name] for name in ("bond", "mortar") if name in w}
        extra.update({"".join(p.capitalize() for p in name.split("_")): w[name] * k
                      for name in JOINT_FIELDS if name in w})
        if extra:
            ps = run("pset.add_pset", f, product=wall, name="Wallbuilder_Wall")
            run("pset.edit_pset", f, pset=ps, properties=extra)

        for o in w["openings"]:
            op = run("root.create_entity", f, ifc_class="IfcOpeningElement", name=o["id"])
            run("feature.add_feature", f, feature=op, element=wall)
            oh = o["head"] - o["sill"]
            if opening_style == "plan":
                # plan rectangle (through the thickness, 50 mm proud) extruded upwards
                m_op = m_wall @ rot_z(0.0, (o["offset"] + o["width"] / 2, 0.0, o["sill"]))
                profile = f.createIfcRectangleProfileDef("AREA", None, f.createIfcAxis2Placement2D(
                    f.createIfcCartesianPoint((0.0, 0.0))), o["width"] * k, (t + 0.1) * k)
                solid = f.createIfcExtrudedAreaSolid(
                    profile, f.createIfcAxis2Placement3D(f.createIfcCartesianPoint((0.0, 0.0, 0.0))),
                    f.createIfcDirection((0.0, 0.0, 1.0)), oh * k)
            else:
                # elevation rectangle (x along the wall, y up) extruded through the wall (-y)
                m_op = m_wall @ rot_z(0.0, (o["offset"], t / 2 + 0.05, o["sill"]))
                pts = [(0.0, 0.0), (o["width"] * k, 0.0), (o["width"] * k, oh * k),
                       (0.0, oh * k), (0.0, 0.0)]
                profile = f.createIfcArbitraryClosedProfileDef("AREA", None, f.createIfcPolyline(
                    [f.createIfcCartesianPoint(p) for p in pts]))
                solid = f.createIfcExtrudedAreaSolid(
                    profile, f.createIfcAxis2Placement3D(
                        f.createIfcCartesianPoint((0.0, 0.0, 0.0)),
                        f.createIfcDirection((0.0, -1.0, 0.0)),  # local z: through the wall
                        f.createIfcDirection((1.0, 0.0, 0.0))),  # local x: along the wall
                    f.createIfcDirection((0.0, 0.0, 1.0)), (t + 0.1) * k)
            run("geometry.edit_object_placement", f, product=op, matrix=m_op)
            rep = f.createIfcShapeRepresentation(body, "Body", "SweptSolid", [solid])
            run("geometry.assign_representation", f, product=op, representation=rep)
            if o["kind"] in ("door", "window"):
                cls = "IfcDoor" if o["kind"] == "door" else "IfcWindow"
                fill = run("root.create_entity", f, ifc_class=cls, name=o["id"])
                fill.OverallWidth = o["width"] * k
                fill.OverallHeight = oh * k
                run("spatial.assign_container", f, products=[fill], relating_structure=storey)
                run("feature.add_filling", f, opening=op, element=fill)
                run("geometry.edit_object_placement", f, product=fill,
                    matrix=m_wall @ rot_z(0.0, (o["offset"], 0.0, o["sill"])))
    _deterministic_ifc(f)
    _round_ifc(f, k)
    f.write(str(out))


#: Lengths are written to 1e-9 m; direction ratios to 1e-12. Floating-point noise (a sine
#: that is 4.5e-13 on one CPU and -1.6e-29 on another) is below both, so every machine writes
#: the same bytes.
LENGTH_STEP_DIGITS = 9
DIRECTION_DIGITS = 12


def _clean(v: float, digits: int) -> float:
    """``v`` rounded to ``digits`` decimals, with -0.0 written as 0.0."""
    return round(v, digits) + 0.0


def _clean_value(v, digits: int):
    if isinstance(v, float):
        return _clean(v, digits)
    if isinstance(v, tuple) and v and all(isinstance(x, (float, tuple)) for x in v):
        return tuple(_clean_value(x, digits) for x in v)
    return v


def _round_ifc(f, k: float) -> None:
    """Round every real number of the file: lengths (and all other reals: angles, ratios) to
    1e-9 m in the file's unit (``k`` file units per metre), direction ratios normalised and
    rounded to 1e-12; wrapped measures in property values likewise."""
    digits = LENGTH_STEP_DIGITS - round(math.log10(k))
    for e in f:
        if e.is_a("IfcDirection"):
            r = np.asarray(e.DirectionRatios, dtype=float)
            e.DirectionRatios = tuple(_clean(float(x), DIRECTION_DIGITS) for x in r / np.linalg.norm(r))
            continue
        for i in range(len(e)):
            v = e[i]
            if isinstance(v, ifcopenshell.entity_instance) and v.id() == 0 and isinstance(v.wrappedValue, float):
                e[i] = f.create_entity(v.is_a(), _clean(v.wrappedValue, digits))
            else:
                new = _clean_value(v, digits)
                if new is not v:
                    e[i] = new


def _deterministic_ifc(f) -> None:
    """Stable GlobalIds and header time stamp, so regenerating does not churn the files."""
    import hashlib
    import uuid

    for e in f.by_type("IfcRoot"):
        digest = hashlib.sha1(f"{e.is_a()}#{e.id()}".encode()).hexdigest()[:32]
        e.GlobalId = ifcopenshell.guid.compress(uuid.UUID(digest).hex)
    for rel in f.by_type("IfcRelationship"):  # ifcopenshell.api fills these from sets
        for i in range(len(rel)):
            v = rel[i]
            if isinstance(v, tuple) and v and all(isinstance(x, ifcopenshell.entity_instance) for x in v):
                rel[i] = tuple(sorted(v, key=lambda x: x.id()))
    f.header.file_name.time_stamp = "2026-12-14T00:00:00+00:00"


# ---------------------------------------------------------------- DXF common

def _dxf_doc(plan: dict):
    doc = ezdxf.new("R2018", setup=True)
    doc.header["$INSUNITS"] = 4 if plan["units"] == "mm" else 6
    doc.appids.add("WALLBUILDER")
    doc.layers.add("WALLS", color=7)
    doc.layers.add("OPENINGS", color=3)
    for name, draw in (("DOOR", _door_block), ("WINDOW", _window_block), ("OPENING", None)):
        blk = doc.blocks.new(name)
        if draw:
            draw(blk)
        for i, tag in enumerate(("WIDTH", "SILL", "HEAD", "ID")):
            blk.add_attdef(tag, (0, -0.2 * (i + 1)), dxfattribs={"height": 0.1})
    return doc


def _is_real_code(code: int) -> bool:
    """DXF group codes whose values are reals (coordinates, distances, angles, scales)."""
    return 10 <= code <= 59 or 110 <= code <= 149 or 210 <= code <= 239 or 460 <= code <= 469 \
        or 1010 <= code <= 1059


def _round_dxf_reals(text: str) -> str:
    """Every real value of a DXF text rounded to 1e-9 of the drawing unit, -0.0 as 0.0 (see
    :data:`LENGTH_STEP_DIGITS`): the same bytes on every machine."""
    lines = text.split("\n")
    for i in range(0, len(lines) - 1, 2):
        code = lines[i].strip()
        if code.lstrip("-").isdigit() and _is_real_code(int(code)):
            try:
                v = float(lines[i + 1])
            except ValueError:
                continue
            lines[i + 1] = repr(_clean(v, LENGTH_STEP_DIGITS))
    return "\n".join(lines)


def _save_dxf(doc, out: Path) -> None:
    """Save with fixed time stamps and GUIDs, so regenerating does not churn the files."""
    import re

    doc.saveas(out)
    text = _round_dxf_reals(out.read_text())
    for var, value in (("$TDCREATE", "2461389.0"), ("$TDUCREATE", "2461389.0"), ("$TDUPDATE", "2461389.0"),
                       ("$TDUUPDATE", "2461389.0"), ("$TDINDWG", "0.0"), ("$TDUSRTIMER", "0.0"),
                       ("$FINGERPRINTGUID", "{00000000-0000-4000-8000-000000000001}"),
                       ("$VERSIONGUID", "{00000000-0000-4000-8000-000000000002}")):
        text = re.sub(rf"(\n  9\n\{var}\n *\d+\n)[^\n]*", lambda m: m.group(1) + value, text)
    text = re.sub(r"(\n\d+\.\d+\.\d+ @ )\d{4}-\d\d-\d\dT[^\n]*", r"\g<1>2026-12-14T00:00:00+00:00", text)
    out.write_text(text)


def _door_block(blk) -> None:
    # unit symbol (1 drawing unit wide): leaf and swing; scaled by the insert
    blk.add_line((-0.5, 0), (-0.5, 1))
    blk.add_arc((-0.5, 0), 1.0, 0, 90)


def _window_block(blk) -> None:
    blk.add_line((-0.5, 0), (0.5, 0))
    blk.add_line((-0.5, 0.05), (0.5, 0.05))


def _insert_opening(msp, plan: dict, w: dict, o: dict) -> None:
    k = 1.0 / plan["scale"]
    u, n, _ = frame(w)
    c = w["start"] + u * (o["offset"] + o["width"] / 2)
    name = {"door": "DOOR", "window": "WINDOW"}.get(o["kind"], "OPENING")
    ins = msp.add_blockref(name, (c[0] * k, c[1] * k), dxfattribs={
        "layer": "OPENINGS", "rotation": math.degrees(math.atan2(u[1], u[0])),
        "xscale": o["width"] * k, "yscale": o["width"] * k})
    ins.add_auto_attribs({"WIDTH": f"{o['width'] * k:.6f}", "SILL": f"{o['sill'] * k:.6f}",
                          "HEAD": f"{o['head'] * k:.6f}", "ID": o["id"]})


def _xdata(w: dict, *keys: str, k: float = 1.0) -> list:
    """XDATA strings key=value; the joint lengths (always added) in drawing units (k per m)."""
    out = [(1000, f"{key}={w[key]}") for key in keys if key in w]
    out += [(1000, f"{key}={w[key] * k:.6f}") for key in JOINT_FIELDS if key in w]
    return out


# ---------------------------------------------------------------- DXF centre lines

def write_dxf_centre(plan: dict, out: Path) -> None:
    doc = _dxf_doc(plan)
    msp = doc.modelspace()
    k = 1.0 / plan["scale"]
    for i, w in enumerate(plan["walls"]):
        a, b = w["start"] * k, w["end"] * k
        attrs = {"layer": "WALLS", "thickness": w["height"] * k}
        if i % 2 == 0:  # half the walls as polylines with constant width ...
            e = msp.add_lwpolyline([tuple(a), tuple(b)], dxfattribs={
                **attrs, "const_width": w["thickness"] * k, "elevation": w["base_z"] * k})
            xd = _xdata(w, "id", *WALL_FIELDS, k=k)
        else:  # ... the others as lines with the thickness in XDATA
            z = w["base_z"] * k
            e = msp.add_line((a[0], a[1], z), (b[0], b[1], z), dxfattribs=attrs)
            xd = _xdata(w, "id", *WALL_FIELDS, k=k) + [(1000, f"thickness={w['thickness'] * k:.6f}")]
        e.set_xdata("WALLBUILDER", xd)
        for o in w["openings"]:
            _insert_opening(msp, plan, w, o)
    _save_dxf(doc, out)


# ---------------------------------------------------------------- DXF face lines

def _footprints(plan: dict) -> list[Polygon]:
    """Each wall's footprint, extended at ends shared with another wall's end (L corners)
    by half the other's thickness so that the union has clean outer corners."""
    walls = plan["walls"]
    ends = [(w["start"], w["end"]) for w in walls]
    polys = []
    for i, w in enumerate(walls):
        u, n, length = frame(w)
        ext = [0.0, 0.0]
        for j, o in enumerate(walls):
            if j == i:
                continue
            for e_idx, p in enumerate((w["start"], w["end"])):
                if any(np.allclose(p, q, atol=1e-9) for q in ends[j]):
                    ext[e_idx] = max(ext[e_idx], o["thickness"] / 2)
        a = w["start"] - u * ext[0]
        b = w["end"] + u * ext[1]
        h = w["thickness"] / 2
        polys.append(Polygon([a - n * h, b - n * h, b + n * h, a + n * h]))
    return polys


def _label_position(w: dict, walls: list[dict]) -> float:
    """Where along the wall to put its label [m]: near the middle, clear (by 0.15 m) of its
    openings and of the points where other walls meet or cross it."""
    u, n, length = frame(w)
    busy = [(o["offset"], o["offset"] + o["width"]) for o in w["openings"]]
    for o in walls:
        if o is w:
            continue
        ou, on, olen = frame(o)
        den = float(u @ on)
        if abs(den) < 1e-9:
            continue
        t = float((o["start"] - w["start"]) @ on) / den  # o's centre line crosses w's at t
        q = w["start"] + u * t
        if -1e-6 <= float((q - o["start"]) @ ou) <= olen + 1e-6:
            busy.append((t - o["thickness"] / 2, t + o["thickness"] / 2))
    for frac in (0.5, 0.4, 0.6, 0.3, 0.7, 0.2, 0.8, 0.45, 0.55, 0.35, 0.65, 0.25, 0.75, 0.15, 0.85):
        s_ = frac * length
        if all(s_ < a - 0.15 or s_ > b + 0.15 for a, b in busy):
            return s_
    return 0.5 * length


def write_dxf_faces(plan: dict, out: Path, *, as_polylines: bool) -> None:
    doc = _dxf_doc(plan)
    msp = doc.modelspace()
    k = 1.0 / plan["scale"]
    walls = plan["walls"]
    shape = unary_union(_footprints(plan))
    cuts = []
    for w in walls:
        u, n, _ = frame(w)
        h = w["thickness"] / 2 + 0.01
        for o in w["openings"]:
            a = w["start"] + u * o["offset"]
            b = a + u * o["width"]
            cuts.append(Polygon([a - n * h, b - n * h, b + n * h, a + n * h]))
    shape = shape.difference(unary_union(cuts)) if cuts else shape
    shape = shapely.set_precision(shape, 1e-9).simplify(0)
    polys = list(shape.geoms) if hasattr(shape, "geoms") else [shape]

    def wall_of(p, q):
        """The wall whose face line the segment p-q lies on (for its height, elevation and XDATA)."""
        mid = (np.asarray(p) + np.asarray(q)) / 2
        best, dist = walls[0], math.inf
        for w in walls:
            u, n, length = frame(w)
            rel = mid - w["start"]
            d = abs(abs(rel @ n) - w["thickness"] / 2) + max(0.0, -rel @ u) + max(0.0, rel @ u - length)
            if d < dist:
                best, dist = w, d
        return best

    for poly in polys:
        for ring in [poly.exterior, *poly.interiors]:
            pts = [np.array(c) for c in ring.coords]
            if as_polylines:
                w = wall_of(pts[0], pts[1])
                msp.add_lwpolyline([tuple(p * k) for p in pts[:-1]], close=True, dxfattribs={
                    "layer": "WALLS", "thickness": w["height"] * k, "elevation": w["base_z"] * k})
            else:
                for p, q in zip(pts[:-1], pts[1:]):
                    w = wall_of(p, q)
                    z = w["base_z"] * k
                    e = msp.add_line((*(p * k), z), (*(q * k), z),
                                     dxfattribs={"layer": "WALLS", "thickness": w["height"] * k})
                    e.set_xdata("WALLBUILDER", _xdata(w, *WALL_FIELDS, k=k))
    for w in walls:
        u, n, length = frame(w)
        c = (w["start"] + u * _label_position(w, walls)) * k
        txt = msp.add_text(w["id"], dxfattribs={
            "layer": "WALLS", "height": 0.05 * k, "rotation": math.degrees(math.atan2(u[1], u[0]))})
        txt.set_placement((c[0], c[1]), align=ezdxf.enums.TextEntityAlignment.MIDDLE_CENTER)
        txt.set_xdata("WALLBUILDER", _xdata(w, *WALL_FIELDS, k=k))
        for o in w["openings"]:
            _insert_opening(msp, plan, w, o)
    _save_dxf(doc, out)


def main(argv: list[str]) -> int:
    """``make_cad.py [--out DIR] [NAME ...]``: write the CAD files of the named examples."""
    out = HERE
    if argv[:1] == ["--out"]:
        out, argv = Path(argv[1]), argv[2:]
        out.mkdir(parents=True, exist_ok=True)
    names = argv or list(PLANS)
    for name in names:
        src = PLANS[name]
        if not src.exists():
            print(f"skip {name}: {src} does not exist")
            continue
        plan = load_plan(src)
        write_ifc(plan, out / f"{name}.ifc", opening_style="plan" if name != "house" else "elevation")
        write_dxf_centre(plan, out / f"{name}.dxf")
        write_dxf_faces(plan, out / f"{name}-faces.dxf", as_polylines=(name == "house"))
        print(f"{name}: {len(plan['walls'])} walls -> {name}.ifc, {name}.dxf, {name}-faces.dxf")
    return 0


if __name__ == "__main__":
    if os.environ.get("PYTHONHASHSEED") != "0":  # ezdxf writes some objects in set order
        os.execve(sys.executable, [sys.executable, *sys.argv], {**os.environ, "PYTHONHASHSEED": "0"})
    sys.exit(main(sys.argv[1:]))
