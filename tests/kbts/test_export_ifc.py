"""The IFC export of a layout: re-read with ifcopenshell, the units are there with their
counts, positions, sizes, properties and walls; into a copy of the source model when the plan
came from IFC (and that copy still imports to the same plan)."""
from __future__ import annotations

import copy
import math
from collections import Counter
from pathlib import Path

import ifcopenshell
import ifcopenshell.util.element as ifc_element
import ifcopenshell.util.placement as ifc_placement
import ifcopenshell.util.unit as ifc_unit
import numpy as np
import pytest

from kbts.catalog import Catalog
from kbts.export_ifc import PSET, IfcExportError, layout_ifc, new_guid
from kbts.importers import read_plan_bytes, read_plan_file
from kbts.pipeline import run_plan
from kbts.spec import check_plan, parse_plan

DATA = Path(__file__).resolve().parents[2] / "data"
POS_TOL = 1e-9  # [m] placement vs layout (both written from the same floats)
ANGLE_TOL = 1e-9  # [rad]


def _plan(doc_or_path):
    imported = read_plan_file(doc_or_path) if isinstance(doc_or_path, Path) else None
    raw = imported.plan if imported else doc_or_path
    plan = parse_plan(raw)
    catalog = Catalog.from_seed()
    check_plan(plan, catalog)
    return raw, plan, run_plan(plan, catalog).document


def _reread(text: str):
    model = ifcopenshell.file.from_string(text)
    return model, float(ifc_unit.calculate_unit_scale(model))


def _check_units(model, scale, document):
    """Every brick and lintel once, at its place, with its size, properties and wall."""
    bricks = {b["id"]: b for b in document["bricks"]}
    lintels = {lt["id"]: lt for lt in document["lintels"]}
    parts = model.by_type("IfcBuildingElementPart")
    members = model.by_type("IfcMember")
    assert sorted(p.Name for p in parts) == sorted(bricks)
    assert sorted(m.Name for m in members) == sorted(lintels)
    for el in parts + members:
        unit = bricks.get(el.Name) or lintels[el.Name]
        M = ifc_placement.get_local_placement(el.ObjectPlacement)
        assert np.linalg.norm(M[:3, 3] * scale - [unit["x"], unit["y"], unit["z"]]) < POS_TOL
        assert abs(math.remainder(math.atan2(M[1, 0], M[0, 0]) - unit["yaw"], 2 * math.pi)) < ANGLE_TOL
        solid = el.Representation.Representations[0].Items[0]
        dims = np.array([solid.SweptArea.XDim, solid.SweptArea.YDim, solid.Depth]) * scale
        if el.is_a("IfcMember"):
            want = [unit["length"], unit["width"], unit["height"]]
        elif unit["orientation"] == "header":
            want = [unit["width"], unit["along"], unit["height"]]
        else:
            want = [unit["along"], unit["width"], unit["height"]]
        assert np.allclose(dims, want, atol=POS_TOL)
        props = ifc_element.get_psets(el)[PSET]
        assert props["Seq"] == unit["seq"] and props["Course"] == unit["course"] and props["Wall"] == unit["wall"]
        assert props["BrickType" if el.is_a("IfcBuildingElementPart") else "LintelType"] == \
            (unit["brick"] if el.is_a("IfcBuildingElementPart") else unit["type"])
        (agg,) = el.Decomposes
        assert agg.RelatingObject.is_a("IfcWall") and agg.RelatingObject.Name == unit["wall"]


def test_room_json_gives_a_new_ifc4_model():
    _, plan, doc = _plan(DATA / "walls" / "room.json")
    model, scale = _reread(layout_ifc(doc, plan=plan))
    assert model.schema == "IFC4" and scale == pytest.approx(1.0)
    assert len(model.by_type("IfcProject")) == 1 and len(model.by_type("IfcBuildingStorey")) == 1
    walls = model.by_type("IfcWall")
    assert sorted(w.Name for w in walls) == sorted(w.id for w in plan.walls)
    assert all(w.ContainedInStructure for w in walls)
    _check_units(model, scale, doc)
    assert len(doc["bricks"]) > 1000 and len(doc["lintels"]) > 0


def test_room_ifc_units_go_into_a_copy_of_the_source():
    src_path = DATA / "cad" / "room.ifc"
    raw, plan, doc = _plan(src_path)
    source = src_path.read_bytes()
    src_model = ifcopenshell.file.from_string(source.decode())
    text = layout_ifc(doc, source=source, plan=plan)
    model, scale = _reread(text)
    assert scale == pytest.approx(1e-3)  # the file is in millimetres and stays so
    src_walls = {w.GlobalId for w in src_model.by_type("IfcWall")}
    assert {w.GlobalId for w in model.by_type("IfcWall")} == src_walls  # no wall added or lost
    for cls in ("IfcOpeningElement", "IfcDoor", "IfcWindow", "IfcBuildingStorey"):
        assert len(model.by_type(cls)) == len(src_model.by_type(cls)), cls
    _check_units(model, scale, doc)
    per_wall = Counter(el.Decomposes[0].RelatingObject.GlobalId for el in model.by_type("IfcBuildingElementPart"))
    assert set(per_wall) <= src_walls
    # the planned copy still imports to the same plan (the parts do not disturb the walls)
    again = read_plan_bytes(text.encode(), "planned.ifc")
    assert again.plan["walls"] == raw["walls"]


def test_station_property_comes_from_the_site_plan():
    _, plan, doc = _plan(DATA / "walls" / "room.json")
    doc = copy.deepcopy(doc)
    ids = [b["id"] for b in doc["bricks"]]
    doc["stations"] = [{"id": "S1", "bricks": ids[: len(ids) // 2]},
                       {"id": "S2", "bricks": ids[len(ids) // 2:], "lintels": [lt["id"] for lt in doc["lintels"]]}]
    model, _ = _reread(layout_ifc(doc, plan=plan))
    got = {el.Name: ifc_element.get_psets(el)[PSET].get("Station")
           for el in model.by_type("IfcBuildingElementPart") + model.by_type("IfcMember")}
    assert Counter(got.values()) == {"S1": len(ids) // 2, "S2": len(ids) - len(ids) // 2 + len(doc["lintels"])}


def test_names_with_quotes_and_non_ascii_survive():
    raw = {"schema": "wallbuilder/plan@1", "units": "m", "name": "Hof 'Süd'",
           "defaults": {"brick": "uk-215x102.5x65", "mortar": "m4", "bond": "stretcher"},
           "walls": [{"id": "Wand 'ä'\\1", "start": [0, 0], "end": [1.5, 0], "height": 0.3, "thickness": 0.1025}]}
    try:
        _, plan, doc = _plan(raw)
    except Exception as exc:  # noqa: BLE001 - the seed catalogue names differ: say which
        pytest.fail(f"the small plan did not lay out: {exc}")
    assert doc["bricks"]
    model, scale = _reread(layout_ifc(doc, plan=plan))
    assert model.by_type("IfcProject")[0].Name == "Hof 'Süd'"
    assert [w.Name for w in model.by_type("IfcWall")] == ["Wand 'ä'\\1"]
    _check_units(model, scale, doc)


def test_guids_are_valid_and_distinct():
    import ifcopenshell.guid

    ids = [new_guid() for _ in range(2000)]
    assert len(set(ids)) == len(ids)
    for g in ids[:50]:
        assert len(g) == 22 and g[0] in "0123" and ifcopenshell.guid.compress(ifcopenshell.guid.expand(g)) == g


def test_a_source_that_is_not_ifc_is_refused():
    _, plan, doc = _plan(DATA / "walls" / "room.json")
    with pytest.raises(IfcExportError) as err:
        layout_ifc(doc, source=b"{\"not\": \"ifc\"}", plan=plan)
    assert err.value.code == "invalid_ifc"


def test_an_ifc2x3_source_gets_owner_history_and_no_predefined_type():
    f = ifcopenshell.file(schema="IFC2X3")
    person = f.createIfcPerson(None, None, "t")
    org = f.createIfcOrganization(None, "t")
    app = f.createIfcApplication(org, "1", "t", "t")
    oh = f.createIfcOwnerHistory(f.createIfcPersonAndOrganization(person, org), app, None, "ADDED", None, None,
                                 None, 0)
    units = f.createIfcUnitAssignment((f.createIfcSIUnit(None, "LENGTHUNIT", None, "METRE"),))
    ctx = f.createIfcGeometricRepresentationContext(None, "Model", 3, 1e-5, f.createIfcAxis2Placement3D(
        f.createIfcCartesianPoint((0.0, 0.0, 0.0)), None, None), None)
    f.createIfcProject(new_guid(), oh, "p", None, None, None, None, (ctx,), units)
    wall = f.createIfcWall(new_guid(), oh, "S", None, None, None, None, None)
    doc = {"name": "x", "bricks": [{"id": "S-1", "wall": "S", "course": 1, "kind": "full", "brick": "b", "x": 1.0,
                                    "y": 2.0, "z": 0.05, "yaw": 0.5, "seq": 0, "along": 0.215, "width": 0.1025,
                                    "height": 0.065, "orientation": "stretcher"}], "lintels": []}
    model, scale = _reread(layout_ifc(doc, source=f.to_string().encode()))
    (part,) = model.by_type("IfcBuildingElementPart")
    assert model.schema == "IFC2X3" and part.OwnerHistory is not None
    assert part.Decomposes[0].RelatingObject.GlobalId == wall.GlobalId
    assert ifc_element.get_psets(part)[PSET]["Seq"] == 0


def test_pieces_cut_on_the_skew_are_exported_with_their_outline() -> None:
    """A wall butting another at 45 degrees ends in pieces cut on the skew: each is an extruded
    polygon of its true outline (its area the outline's, under its bounding box's), not a box;
    square pieces keep their boxes."""
    a = math.radians(45)
    d = (102.5 / 2 + 10) / math.sin(a)
    foot, far = [1500 + d * math.cos(a), d * math.sin(a)], [1500 + 1500 * math.cos(a), 1500 * math.sin(a)]
    raw = {"schema": "wallbuilder/plan@1", "name": "skew", "units": "mm",
           "defaults": {"brick": "uk-215x102.5x65", "mortar": "m4", "thickness": 102.5},
           "walls": [{"id": "A", "start": [0, 0], "end": [4000, 0], "height": 450},
                     {"id": "B", "start": far, "end": foot, "height": 450}]}
    _, plan, doc = _plan(raw)
    skew = {b["id"]: b for b in doc["bricks"] if b.get("skew_cut")}
    assert skew, "the butt has no piece cut on the skew"
    model, scale = _reread(layout_ifc(doc, plan=plan))
    by_name = {p.Name: p for p in model.by_type("IfcBuildingElementPart")}
    assert len(by_name) == len(doc["bricks"])
    for bid, b in skew.items():
        (solid,) = by_name[bid].Representation.Representations[0].Items
        prof = solid.SweptArea
        assert prof.is_a("IfcArbitraryClosedProfileDef")
        pts = np.array([p.Coordinates for p in prof.OuterCurve.Points]) * scale
        x, y = pts[:-1, 0], pts[:-1, 1]
        area = 0.5 * abs(np.dot(x, np.roll(y, -1)) - np.dot(y, np.roll(x, -1)))
        ox, oy = np.array(b["skew_cut"]["outline"]).T
        want = 0.5 * abs(np.dot(ox, np.roll(oy, -1)) - np.dot(oy, np.roll(ox, -1)))
        assert area == pytest.approx(want, rel=1e-6)
        assert area < b["along"] * b["width"] - 1e-6
        assert solid.Depth * scale == pytest.approx(b["height"], rel=1e-9)
    square = next(b for b in doc["bricks"] if not b.get("skew_cut"))
    (solid,) = by_name[square["id"]].Representation.Representations[0].Items
    assert solid.SweptArea.is_a("IfcRectangleProfileDef")


def test_wall_ties_are_exported_as_fasteners_at_their_place() -> None:
    """Issue 15: every tie of a cavity wall in the IFC model (before: none), an
    IfcMechanicalFastener at the tie's middle with local x across the cavity, its length, its
    line from leaf to leaf and its properties, under the first wall of its pair."""
    from kbts.export_ifc import TIE_PSET

    doc = {"units": "mm", "defaults": {"brick": "uk-215x102.5x65", "mortar": "m4", "thickness": 102.5},
           "walls": [{"id": "A", "start": [0, 0], "end": [3000, 0], "height": 1200, "ties": {"to": "B"}},
                     {"id": "B", "start": [0, 177.5], "end": [3000, 177.5], "height": 1200}]}
    _, plan, document = _plan(doc)
    ties = {t["id"]: t for t in document["wall_ties"]}
    assert len(ties) == 15
    for schema_src in (None, "IFC2X3"):
        src = None
        if schema_src:
            f = ifcopenshell.file(schema="IFC2X3")
            units = f.createIfcUnitAssignment((f.createIfcSIUnit(None, "LENGTHUNIT", "MILLI", "METRE"),))
            ctx = f.createIfcGeometricRepresentationContext(None, "Model", 3, 1e-5, f.createIfcAxis2Placement3D(
                f.createIfcCartesianPoint((0.0, 0.0, 0.0)), None, None), None)
            f.createIfcProject(new_guid(), None, "p", None, None, None, None, (ctx,), units)
            src = f.to_string().encode()
        model, scale = _reread(layout_ifc(document, source=src, plan=plan))
        fas = model.by_type("IfcMechanicalFastener")
        assert sorted(x.Name for x in fas) == sorted(ties)
        for x in fas:
            t = ties[x.Name]
            m = ifc_placement.get_local_placement(x.ObjectPlacement)
            assert np.allclose(m[:3, 3] * scale, [t["x"], t["y"], t["z"]], atol=1e-9)
            assert math.atan2(m[1, 0], m[0, 0]) == pytest.approx(math.remainder(t["yaw"], 2 * math.pi), abs=1e-9)
            assert x.ObjectType == "WALL TIE" and x.NominalLength * scale == pytest.approx(t["length"])
            (rep,) = x.Representation.Representations
            pts = [p.Coordinates for p in rep.Items[0].Points]
            assert abs(pts[1][0] - pts[0][0]) * scale == pytest.approx(t["length"])
            ps = ifc_element.get_psets(x)[TIE_PSET]
            assert ps["Walls"] == "A, B" and ps["Kind"] == t["kind"] and ps["Rule"] == "wall-ties-cavity"
            assert x.Decomposes[0].RelatingObject.Name == "A"
