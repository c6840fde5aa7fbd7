"""IFC import: the committed IFC versions of the example plans give the JSON plans back, and
what cannot be mapped is reported per element (``#id``) and skipped.

The IFC files are written by data/cad/make_cad.py with ifcopenshell.api (building placement
offset and rotated, storeys raised, mm or m file units), so these tests exercise the
placement chain, unit assignment, material layer usage, quantities and opening extrusions.
"""
from __future__ import annotations

import importlib.util
import math
import re
from pathlib import Path

import numpy as np
import pytest

from kbts.catalog import Catalog
from kbts.errors import PlanError
from kbts.importers import read_plan_bytes, read_plan_file
from kbts.importers.cad_common import load_material_map, map_material, material_table
from kbts.importers.ifc import read_ifc_bytes
from kbts.spec import parse_plan

ROOT = Path(__file__).resolve().parents[2]
CAD = ROOT / "data" / "cad"
TOL_POSITION = 1e-6  # 1 um: walls and openings must come back within this [m]
TOL_POSE = 1e-6  # brick centres from the same plan [m]

SOURCES = {"angled": CAD / "angled.json", "room": ROOT / "data/walls/room.json",
           "house": ROOT / "data/walls/house.json"}
EXAMPLES = [n for n, p in SOURCES.items() if p.exists()]


def _make_cad():
    spec = importlib.util.spec_from_file_location("make_cad", CAD / "make_cad.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


make_cad = _make_cad()


def assert_same_walls(got, want, tol=TOL_POSITION) -> None:
    """Two parsed plans have the same walls (by id) and openings, lengths within tol [m]."""
    assert [w.id for w in got.walls] == [w.id for w in want.walls]
    for g, w in zip(got.walls, want.walls):
        for f in ("start", "end"):
            assert np.allclose(getattr(g, f), getattr(w, f), atol=tol, rtol=0), (g.id, f)
        for f in ("base_z", "height", "thickness", "bed_joint", "head_joint", "head_joint_tolerance"):
            assert abs(getattr(g, f) - getattr(w, f)) <= tol, (g.id, f, getattr(g, f), getattr(w, f))
        for f in ("bond", "brick", "mortar"):
            assert getattr(g, f) == getattr(w, f), (g.id, f)
        assert [o.id for o in g.openings] == [o.id for o in w.openings], g.id
        for og, ow in zip(g.openings, w.openings):
            assert og.kind == ow.kind, (g.id, og.id)
            for f in ("offset", "width", "sill", "head"):
                assert abs(getattr(og, f) - getattr(ow, f)) <= tol, (g.id, og.id, f)


def assert_same_layout(got_plan, want_plan) -> None:
    layout_mod = pytest.importorskip("kbts.layout")
    cat = Catalog.from_seed()
    a = layout_mod.layout_plan(got_plan, cat)
    b = layout_mod.layout_plan(want_plan, cat)
    ja, jb = a.to_json(), b.to_json()
    assert len(ja["bricks"]) == len(jb["bricks"]) > 0
    key = lambda x: (x["wall"], x["course"], round(x["x"], 5), round(x["y"], 5))  # noqa: E731
    for p, q in zip(sorted(ja["bricks"], key=key), sorted(jb["bricks"], key=key)):
        assert (p["wall"], p["course"], p["kind"], p["brick"]) == (q["wall"], q["course"], q["kind"], q["brick"])
        for f in ("x", "y", "z", "length"):
            assert abs(p[f] - q[f]) <= TOL_POSE, (p["id"], f)
        assert abs(math.remainder(p["yaw"] - q["yaw"], 2 * math.pi)) <= 1e-9
    assert ja["quantities"]["bricks"] == jb["quantities"]["bricks"]


@pytest.mark.parametrize("name", EXAMPLES)
def test_ifc_gives_the_json_plan(name):
    want = parse_plan(read_plan_file(SOURCES[name]).plan)
    res = read_plan_file(CAD / f"{name}.ifc")
    assert res.source_format == "ifc"
    assert res.warnings == []
    assert res.plan["units"] == "m"
    assert_same_walls(parse_plan(res.plan), want)


@pytest.mark.parametrize("name", EXAMPLES)
def test_ifc_gives_the_json_layout(name):
    want = parse_plan(read_plan_file(SOURCES[name]).plan)
    got = parse_plan(read_plan_file(CAD / f"{name}.ifc").plan)
    assert_same_layout(got, want)


def _plan(units="mm"):
    return make_cad.load_plan(SOURCES["angled"]) if units == "mm" else _metres(make_cad.load_plan(SOURCES["angled"]))


def _metres(p):
    p["units"], p["scale"] = "m", 1.0
    return p


def _write(tmp_path, plan, **kw) -> Path:
    out = tmp_path / "t.ifc"
    make_cad.write_ifc(plan, out, **kw)
    return out


@pytest.mark.parametrize("units,style,offset,yaw,schema", [("m", "elevation", (0, 0, 0), 0.0, "IFC4"),
                                                           ("mm", "elevation", (-40.0, 7.0, 0), -2.0, "IFC4"),
                                                           ("m", "plan", (3.0, 1e3, 0), 3.0, "IFC4"),
                                                           ("mm", "plan", (1.0, 2.0, 0), 1.0, "IFC2X3"),
                                                           ("m", "elevation", (0, 0, 0), 0.5, "IFC2X3")])
def test_units_placement_chain_opening_styles_and_schemas(tmp_path, units, style, offset, yaw, schema):
    """File units (m/mm), the building's placement, the opening extrusion style and the
    schema (IFC4 IfcWall, IFC2X3 IfcWallStandardCase) do not change the imported plan."""
    want = parse_plan(read_plan_file(SOURCES["angled"]).plan)
    f = _write(tmp_path, _plan(units), opening_style=style, building_offset=offset, building_yaw=yaw,
               schema=schema)
    assert schema in f.read_text()[:600]
    res = read_plan_file(f)
    assert res.warnings == []
    assert_same_walls(parse_plan(res.plan), want)


def _open(path):
    import ifcopenshell

    return ifcopenshell.open(str(path))


def _reimport(model, **options):
    return read_ifc_bytes(model.to_string().encode(), "t.ifc", **options)


def test_curved_and_tilted_walls_are_skipped_with_their_id(tmp_path):
    m = _open(_write(tmp_path, _plan("m")))
    w1, w2 = m.by_type("IfcWall")
    # A1: a curved axis (trimmed circle)
    axis = next(r for r in w1.Representation.Representations if r.RepresentationIdentifier == "Axis")
    circle = m.createIfcCircle(m.createIfcAxis2Placement2D(m.createIfcCartesianPoint((0.0, 0.0))), 2.0)
    axis.Items = [m.createIfcTrimmedCurve(circle, [m.create_entity("IfcParameterValue", 0.0)],
                                          [m.create_entity("IfcParameterValue", 90.0)], True, "PARAMETER")]
    doc, warnings = _reimport(m)
    assert [w["id"] for w in doc["walls"]] == ["A2"]
    assert any(f"#{w1.id()}" in x and "curved" in x and "skipped" in x for x in warnings), warnings
    # A2 tilted: its body extruded along a sloping direction
    body = next(r for r in w2.Representation.Representations if r.RepresentationIdentifier == "Body")
    body.Items[0].ExtrudedDirection = m.createIfcDirection((0.0, 0.3, 1.0))
    with pytest.raises(PlanError) as ei:
        _reimport(m)
    assert ei.value.code == "no_walls"
    assert f"#{w2.id()}" in ei.value.message and "vertical extrusion" in ei.value.message


def test_bent_axis_is_skipped(tmp_path):
    m = _open(_write(tmp_path, _plan("m")))
    w1 = m.by_type("IfcWall")[0]
    axis = next(r for r in w1.Representation.Representations if r.RepresentationIdentifier == "Axis")
    axis.Items = [m.createIfcPolyline([m.createIfcCartesianPoint(p) for p in
                                       ((0.0, 0.0), (1.5, 0.4), (3.0, 0.0))])]
    doc, warnings = _reimport(m)
    assert [w["id"] for w in doc["walls"]] == ["A2"]
    assert any(f"#{w1.id()}" in x and "bends" in x for x in warnings)


def test_opening_across_two_walls_and_past_the_end(tmp_path):
    import ifcopenshell.guid

    m = _open(_write(tmp_path, _plan("m")))
    w1, w2 = m.by_type("IfcWall")
    d1 = next(o for o in m.by_type("IfcOpeningElement") if o.Name == "D1")
    m.createIfcRelVoidsElement(ifcopenshell.guid.new(), None, None, None, w2, d1)  # D1 voids both walls
    n1 = next(o for o in m.by_type("IfcOpeningElement") if o.Name == "N1")
    n1.ObjectPlacement.RelativePlacement.Location.Coordinates = (1.5, 0.0, 0.3)  # runs past A2's end
    doc, warnings = _reimport(m)
    # issue 14: an opening is cut to each wall it voids instead of being dropped from both.
    # D1 voids both walls but lies in A1 only: A1 keeps it, A2 (which it does not cut) ignores it
    assert [o["id"] for o in doc["walls"][0]["openings"]] == ["D1"]
    # N1 runs past A2's end: it is cut at the wall's end, with a warning
    a2 = doc["walls"][1]
    (n1_got,) = [o for o in a2["openings"] if o["id"] == "N1"]
    length = float(np.hypot(a2["end"][0] - a2["start"][0], a2["end"][1] - a2["start"][1]))
    assert n1_got["offset"] + n1_got["width"] <= length + TOL_POSITION
    assert any(f"#{n1.id()}" in x and "past the end" in x for x in warnings), warnings
    parse_plan(doc)


def test_wall_without_axis_uses_its_body(tmp_path):
    m = _open(_write(tmp_path, _plan("mm")))
    for w in m.by_type("IfcWall"):
        w.Representation.Representations = [r for r in w.Representation.Representations
                                            if r.RepresentationIdentifier != "Axis"]
    for rel in m.by_type("IfcRelAssociatesMaterial"):  # no layer usage either: centre from the body
        m.remove(rel)
    doc, warnings = _reimport(m)
    want = parse_plan(read_plan_file(SOURCES["angled"]).plan)
    got = parse_plan(doc)
    assert_same_walls(got.model_copy(update={"walls": [w.model_copy(update={"brick": "uk-215x102.5x65"})
                                                        for w in got.walls]}), want)
    assert sum("no material" in x for x in warnings) == 2
    # and without quantities: thickness and height from the body itself
    for rel in m.by_type("IfcRelDefinesByProperties"):
        if rel.RelatingPropertyDefinition.is_a("IfcElementQuantity"):
            m.remove(rel)
    doc2, _ = _reimport(m)
    for a, b in zip(doc["walls"], doc2["walls"]):
        for f in ("start", "end"):
            assert np.allclose(a[f], b[f], atol=TOL_POSITION)
        for f in ("thickness", "height", "base_z"):
            assert abs(a[f] - b[f]) <= TOL_POSITION, f


def test_axis_on_a_face_is_moved_to_the_centre_by_the_layer_usage(tmp_path):
    """Reference line on the wall's face (usage offset 0, sense POSITIVE, body from y=0 to
    y=t): the plan's centre line lies t/2 to the wall's left."""
    import ifcopenshell.api

    plan = _plan("m")
    m = _open(_write(tmp_path, plan))
    body_ctx = next(c for c in m.by_type("IfcGeometricRepresentationSubContext") if c.ContextIdentifier == "Body")
    for wall, w in zip(m.by_type("IfcWall"), plan["walls"]):
        old = next(r for r in wall.Representation.Representations if r.RepresentationIdentifier == "Body")
        new = ifcopenshell.api.run("geometry.add_wall_representation", m, context=body_ctx,
                                   length=3.0 if w["id"] == "A1" else 1.8, height=w["height"],
                                   thickness=w["thickness"], offset=0.0)
        wall.Representation.Representations = [r if r != old else new
                                               for r in wall.Representation.Representations]
    for usage in m.by_type("IfcMaterialLayerSetUsage"):
        usage.OffsetFromReferenceLine = 0.0
    # the ends as drawn (junction rebuilding would move them to the corner of the new centre lines)
    doc, warnings = _reimport(m, junctions=False)
    assert warnings == []
    for got, w in zip(doc["walls"], plan["walls"]):
        u, n, _ = make_cad.frame(w)
        shift = n * w["thickness"] / 2
        assert np.allclose(got["start"], w["start"] + shift, atol=TOL_POSITION)
        assert np.allclose(got["end"], w["end"] + shift, atol=TOL_POSITION)
    # without the usage, the body footprint gives the same centre line
    for rel in m.by_type("IfcRelAssociatesMaterial"):
        m.remove(rel)
    doc2, _ = _reimport(m, junctions=False)
    for a, b in zip(doc["walls"], doc2["walls"]):
        assert np.allclose(a["start"], b["start"], atol=TOL_POSITION) and a["thickness"] == b["thickness"]


def test_storey_elevation_without_placement(tmp_path):
    p = _plan("m")
    for w in p["walls"]:
        w["base_z"] = 0.0
    m = _open(_write(tmp_path, p))
    storey = m.by_type("IfcBuildingStorey")[0]
    storey.Elevation = 1.25
    doc, warnings = _reimport(m)
    assert all(abs(w["base_z"] - 1.25) < TOL_POSITION for w in doc["walls"])
    assert any("Elevation" in x for x in warnings)


def test_material_map_default_override_and_unmapped(tmp_path):
    f = _write(tmp_path, _plan("m"))
    data = f.read_bytes()
    doc, _ = read_ifc_bytes(data, "t.ifc")
    assert {w["brick"] for w in doc["walls"]} == {"uk-215x102.5x65"}
    doc, _ = read_ifc_bytes(data, "t.ifc", material_map={"*facing brick*": "de-nf-240x115x71"})
    assert {w["brick"] for w in doc["walls"]} == {"de-nf-240x115x71"}
    m = _open(f)
    for mat in m.by_type("IfcMaterial"):
        mat.Name = "Unobtainium"
        mat.Category = None  # a category ("brick") would classify it (issue 14)
    for ls in m.by_type("IfcMaterialLayerSet"):
        ls.LayerSetName = None
    doc, warnings = _reimport(m, defaults={"brick": "de-df-240x115x52"})
    assert all("brick" not in w for w in doc["walls"])
    assert {w.brick for w in parse_plan(doc).walls} == {"de-df-240x115x52"}
    assert sum("Unobtainium" in x for x in warnings) == 2


def test_material_map_file_names_catalogue_bricks():
    table = load_material_map()
    assert len(table) >= 10
    bricks = set(Catalog.from_seed().bricks)
    assert {b for _, b in table} <= bricks
    assert map_material(["Vollziegel NF 240x115x71"], table) == "de-nf-240x115x71"
    assert map_material(["Concrete block 440x215x100"], table) == "block-440x215x100"
    assert map_material(["Timber"], table) is None
    assert material_table({"timber*": "x"})[0] == ("timber*", "x")


def test_no_walls_is_an_error(tmp_path):
    text = _write(tmp_path, _plan("m")).read_text().replace("IFCWALL(", "IFCSLAB(")
    with pytest.raises(PlanError) as ei:
        read_plan_bytes(text.encode(), "x.ifc")
    assert ei.value.code == "no_walls"


def test_walls_on_two_storeys(tmp_path):
    """A wall on a raised storey (its own IfcBuildingStorey) keeps its base elevation."""
    raw = read_plan_file(SOURCES["angled"]).plan
    raw["walls"][1]["base_z"] = 2700
    want = parse_plan(raw)
    p = _plan("mm")
    p["walls"][1]["base_z"] = 2.7
    m = _open(_write(tmp_path, p))
    assert len(m.by_type("IfcBuildingStorey")) == 2
    doc, warnings = _reimport(m)
    assert warnings == []
    assert_same_walls(parse_plan(doc), want)


def test_clipped_body_takes_the_real_solid(tmp_path):
    """A body clipped by a half space (IfcBooleanClippingResult, as BIM tools cut walls under
    roofs) is read from the geometry kernel (issue 14 §3): the footprint is the extrusion's,
    the height the clipped solid's (before, the first operand's height was kept)."""
    m = _open(_write(tmp_path, _plan("m")))
    for wall in m.by_type("IfcWall"):
        body = next(r for r in wall.Representation.Representations if r.RepresentationIdentifier == "Body")
        plane = m.createIfcPlane(m.createIfcAxis2Placement3D(m.createIfcCartesianPoint((0.0, 0.0, 0.8))))
        half = m.createIfcHalfSpaceSolid(plane, False)
        body.Items = [m.createIfcBooleanClippingResult("DIFFERENCE", body.Items[0], half)]
    doc, warnings = _reimport(m)
    assert all("cut to it" in x for x in warnings), warnings  # openings above the clip are cut
    want = parse_plan(read_plan_file(SOURCES["angled"]).plan)
    got = parse_plan(doc)
    for g, w in zip(got.walls, want.walls):
        assert abs(g.height - (0.8 - w.base_z)) <= TOL_POSITION, (g.id, g.height)
        assert abs(g.thickness - w.thickness) <= TOL_POSITION
        assert np.allclose(g.start, w.start, atol=TOL_POSITION) and np.allclose(g.end, w.end, atol=TOL_POSITION)


#: numbers in a CAD text that are written from the same plan agree to this [file unit]
TOL_CAD_NUMBER = 1e-6
_NUMBER = re.compile(r"[-+]?(?:\d+\.\d*|\.\d+|\d+)(?:[eE][-+]?\d+)?")


def cad_text_difference(a: str, b: str) -> str | None:
    """Where two CAD texts (STEP or DXF) differ in what they say: the same tokens, with every
    number equal within :data:`TOL_CAD_NUMBER` (entity ids and counts are integers, so they
    must match exactly). ``None`` when they agree, else the first difference."""
    ta, tb = _NUMBER.split(a), _NUMBER.split(b)
    na, nb = _NUMBER.findall(a), _NUMBER.findall(b)
    if len(na) != len(nb):
        return f"{len(na)} numbers against {len(nb)}"
    for i, (x, y) in enumerate(zip(ta, tb)):
        if x != y:
            return f"text {x[:60]!r} against {y[:60]!r} after number {i}"
    for x, y in zip(na, nb):
        if abs(float(x) - float(y)) > TOL_CAD_NUMBER:
            return f"number {x} against {y}"
    return None


def test_cad_text_difference_sees_meaning_not_noise():
    assert cad_text_difference("#1=IFCDIRECTION((1.,3.9E-17,0.));", "#1=IFCDIRECTION((1.,8.4E-19,-0.));") is None
    assert cad_text_difference("#1=IFCCARTESIANPOINT((0.,4.5E-13,0.));", "#1=IFCCARTESIANPOINT((0.,0.,0.));") is None
    assert cad_text_difference("#1=IFCCARTESIANPOINT((0.,1.5,0.));", "#1=IFCCARTESIANPOINT((0.,1.6,0.));")
    assert cad_text_difference("#1=IFCWALL('a');", "#2=IFCWALL('a');")
    assert cad_text_difference("#1=IFCWALL('a');", "#1=IFCSLAB('a');")


def test_committed_cad_files_are_current(tmp_path):
    """The committed CAD files say what make_cad.py writes from today's JSON plans. The script
    rounds what it writes, so the bytes are normally the same; the comparison allows for
    floating-point noise of other CPUs and library builds anyway. If this fails, run
    ``.venv/bin/python data/cad/make_cad.py``."""
    import subprocess
    import sys

    proc = subprocess.run([sys.executable, str(CAD / "make_cad.py"), "--out", str(tmp_path), *EXAMPLES],
                          capture_output=True, timeout=120, cwd=ROOT)
    assert proc.returncode == 0, proc.stderr.decode()[-2000:]
    stale = {}
    for n in EXAMPLES:
        for suffix in (".ifc", ".dxf", "-faces.dxf"):
            why = cad_text_difference((tmp_path / f"{n}{suffix}").read_text(), (CAD / f"{n}{suffix}").read_text())
            if why:
                stale[f"{n}{suffix}"] = why
    assert not stale, f"stale CAD files {stale}: run .venv/bin/python data/cad/make_cad.py"


def _oblique_l_and_stub() -> bytes:
    """A 3 m one-brick wall with a 0.5 m wall meeting its end at 60 degrees (an oblique L: not
    bonded, butt-jointed), drawn first, and a lone 0.2 m stub."""
    import math

    from tests.kbts.ifc_models import Model

    m = Model()
    a = math.radians(60)
    m.wall("B", (-0.5 * math.cos(a), 0.5 * math.sin(a)), (0, 0), 1.0, [("Ziegel", 0.24)])
    m.wall("A", (0, 0), (3, 0), 1.0, [("Ziegel", 0.24)])
    m.wall("S", (0, 3), (0.2, 3), 1.0, [("Ziegel", 0.24)])
    return m.bytes()


def test_an_oblique_l_cuts_back_the_longer_wall_and_a_stub_is_laid_in_headers():
    import numpy as np

    from kbts.catalog import Catalog
    from kbts.importers import read_plan_bytes
    from kbts.importers.layout_check import overlapping_pairs
    from kbts.pipeline import run_plan
    from kbts.spec import check_plan, parse_plan

    catalog = Catalog.from_seed()
    res = read_plan_bytes(_oblique_l_and_stub(), "l.ifc", catalog=catalog)
    plan = parse_plan(res.plan)
    check_plan(plan, catalog)
    walls = {w.id: w for w in plan.walls}
    assert set(walls) == {"A", "B", "S"} and res.summary["skipped"] == {}
    # the short wall keeps its length (it runs on to the long one's outer face), the long one is
    # cut back to butt against it, both cut on the skew
    assert walls["B"].length >= 0.5 - 1e-6 and 2.8 < walls["A"].length < 3.0 - 0.05
    # the stub, shorter than one stretcher, is laid in headers (through the wall) and cut headers
    assert walls["S"].bond == "header" and walls["A"].bond == walls["B"].bond == "english"
    assert any("'S'" not in w and "laid in header bond instead of english" in w for w in res.warnings)
    t = run_plan(plan, catalog).layout.bricks
    assert overlapping_pairs(t) == 0
    s = np.asarray(t.wall) == "S"
    assert s.any() and np.all(np.asarray(t.header)[s])
    for k in np.unique(np.asarray(t.course)[s]):  # each course fills the stub's length
        c = s & (np.asarray(t.course) == k)
        assert abs(float(np.sum(np.asarray(t.along)[c])) + (c.sum() - 1) * walls["S"].head_joint - 0.2) < 3e-3
