"""DXF import: both drawing forms of docs/cad.md give the JSON plans back (walls and openings
within 1 um, the same layout), and the convention's details (thickness/height sources,
units, openings, face pairing, T-junctions, what cannot be paired) hold on small drawings.
"""
from __future__ import annotations

import importlib.util
import io
import math
from pathlib import Path

import ezdxf
import numpy as np
import pytest

from kbts.errors import PlanError
from kbts.importers import read_plan_bytes, read_plan_file
from kbts.importers.dxf import read_dxf_bytes
from kbts.spec import parse_plan

ROOT = Path(__file__).resolve().parents[2]
CAD = ROOT / "data" / "cad"
TOL_POSITION = 1e-6  # 1 um [m]

SOURCES = {"angled": CAD / "angled.json", "room": ROOT / "data/walls/room.json",
           "house": ROOT / "data/walls/house.json"}
EXAMPLES = [n for n, p in SOURCES.items() if p.exists()]
FORMS = [(n, form) for n in EXAMPLES for form in ("", "-faces")]


def _load(name, path):
    spec = importlib.util.spec_from_file_location(name, path)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


_ifc_tests = _load("_ifc_import_tests", Path(__file__).with_name("test_import_ifc.py"))
assert_same_walls = _ifc_tests.assert_same_walls
assert_same_layout = _ifc_tests.assert_same_layout


@pytest.mark.parametrize("name,form", FORMS)
def test_dxf_gives_the_json_plan(name, form):
    want = parse_plan(read_plan_file(SOURCES[name]).plan)
    res = read_plan_file(CAD / f"{name}{form}.dxf")
    assert res.source_format == "dxf"
    assert res.warnings == []
    assert_same_walls(parse_plan(res.plan), want)


@pytest.mark.parametrize("name,form", FORMS)
def test_dxf_gives_the_json_layout(name, form):
    want = parse_plan(read_plan_file(SOURCES[name]).plan)
    got = parse_plan(read_plan_file(CAD / f"{name}{form}.dxf").plan)
    assert_same_layout(got, want)


# ---------------------------------------------------------------- small drawings

def _doc(insunits=6):
    doc = ezdxf.new("R2018")
    doc.header["$INSUNITS"] = insunits
    doc.appids.add("WALLBUILDER")
    doc.layers.add("WALLS")
    for name in ("DOOR", "WINDOW"):
        blk = doc.blocks.new(name)
        for i, tag in enumerate(("WIDTH", "SILL", "HEAD", "ID")):
            blk.add_attdef(tag, (0, -0.2 * i))
    return doc


def _bytes(doc) -> bytes:
    s = io.StringIO()
    doc.write(s)
    return s.getvalue().encode()


def _read(doc, **options):
    return read_dxf_bytes(_bytes(doc), "t.dxf", **options)


def _door(msp, p, rot, width, sill=None, head=None, oid=None, name="DOOR"):
    ins = msp.add_blockref(name, p, dxfattribs={"rotation": rot})
    att = {"WIDTH": str(width)}
    if sill is not None:
        att["SILL"] = str(sill)
    if head is not None:
        att["HEAD"] = str(head)
    if oid:
        att["ID"] = oid
    ins.add_auto_attribs(att)
    return ins


def test_centre_line_sources_of_thickness_height_and_base():
    doc = _doc()
    msp = doc.modelspace()
    a = msp.add_lwpolyline([(0, 0), (3, 0)], dxfattribs={"layer": "WALLS", "const_width": 0.215})
    a.set_xdata("WALLBUILDER", [(1000, "id=A"), (1000, "height=1.2"), (1000, "bond=english")])
    msp.add_line((3, 0, 0.5), (3, 2, 0.5), dxfattribs={"layer": "WALLS", "thickness": 0.9})
    msp.add_line((0, 2), (0, 0), dxfattribs={"layer": "walls"})  # layer names are case-insensitive
    plan, warnings = _read(doc, layer_thickness={"walls": 0.14}, height=2.0)
    w = {x["id"]: x for x in plan["walls"]}
    assert set(w) == {"A", "W2", "W3"}
    assert (w["A"]["thickness"], w["A"]["height"], w["A"]["bond"]) == (0.215, 1.2, "english")
    assert (w["W2"]["thickness"], w["W2"]["height"], w["W2"]["base_z"]) == (0.1025, 0.9, 0.5)
    assert (w["W3"]["thickness"], w["W3"]["height"]) == (0.14, 2.0)
    assert any("default 0.1025 m" in x for x in warnings)
    assert any("default 2.0 m" in x for x in warnings)


def test_units_from_insunits_and_unitless_drawings():
    for code, scale in ((4, 0.001), (5, 0.01), (6, 1.0), (1, 0.0254), (2, 0.3048)):
        doc = _doc(code)
        doc.modelspace().add_lwpolyline([(0, 0), (100, 0)], dxfattribs={"layer": "WALLS",
                                                                         "const_width": 1, "thickness": 10})
        plan, _ = _read(doc, masonry=False)  # the drawn thickness (1 unit) is no masonry leaf
        w = plan["walls"][0]
        assert abs(w["end"][0] - 100 * scale) < TOL_POSITION and abs(w["thickness"] - scale) < TOL_POSITION
    doc = _doc(0)
    doc.modelspace().add_line((0, 0), (3000, 0), dxfattribs={"layer": "WALLS"})
    plan, warnings = _read(doc)
    assert plan["walls"][0]["end"] == [3.0, 0.0] and any("assuming millimetres" in x for x in warnings)
    plan, warnings = _read(doc, units="cm")
    assert plan["walls"][0]["end"] == [30.0, 0.0] and not any("assuming" in x for x in warnings)


def test_centre_line_openings_and_what_is_ignored():
    doc = _doc()
    msp = doc.modelspace()
    msp.add_line((0, 0), (4, 0), dxfattribs={"layer": "WALLS", "thickness": 2.4})
    _door(msp, (1.0, 0.0), 0, 0.9, oid="D1")                      # door: sill 0, head default
    _door(msp, (3.0, 0.02), 180, 0.6, 0.8, 1.8, "N1", "WINDOW")   # window, a little off the line
    bad_off = _door(msp, (2.0, 0.5), 0, 0.9)                      # not on a wall line
    bad_end = _door(msp, (3.9, 0.0), 0, 0.9)                      # past the wall's end
    arc = msp.add_arc((0, 0), 2.0, 0, 90, dxfattribs={"layer": "WALLS"})
    bulge = msp.add_lwpolyline([(0, 5, 0, 0, 0.5), (4, 5, 0, 0, 0)], format="xyseb",
                               dxfattribs={"layer": "WALLS"})
    msp.add_blockref("CHAIR", (1, 1))                             # other blocks: not openings
    plan, warnings = _read(doc)
    assert len(plan["walls"]) == 1
    ops = plan["walls"][0]["openings"]
    assert [(o["id"], o["kind"]) for o in ops] == [("D1", "door"), ("N1", "window")]
    assert ops[0]["offset"] == pytest.approx(0.55) and ops[0]["head"] == pytest.approx(2.1)
    assert (ops[1]["offset"], ops[1]["sill"], ops[1]["head"]) == pytest.approx((2.7, 0.8, 1.8))
    for handle, text in ((bad_off.dxf.handle, "not on a wall line"), (bad_end.dxf.handle, "beyond the end"),
                         (arc.dxf.handle, "curved"), (bulge.dxf.handle, "bulge")):
        assert any(handle in x and text in x for x in warnings), (handle, text, warnings)
    parse_plan(plan)


def test_missing_wall_layer_lists_the_layers_and_a_custom_layer_works():
    doc = _doc()
    doc.layers.add("A-WALL")
    doc.modelspace().add_line((0, 0), (3, 0), dxfattribs={"layer": "A-WALL"})
    doc.layers.remove("WALLS")
    # issue 14: without the option, a layer named as a wall layer is found (and said so)
    plan, warnings = _read(doc)
    assert plan["walls"][0]["end"] == [3.0, 0.0] and any("'A-WALL'" in x for x in warnings)
    with pytest.raises(PlanError) as ei:
        _read(doc, wall_layer="WALLS")
    assert ei.value.code == "no_wall_layer" and "A-WALL" in ei.value.message
    plan, _ = _read(doc, wall_layer="A-WALL")
    assert plan["walls"][0]["end"] == [3.0, 0.0]


# ---------------------------------------------------------------- face-line form

def _faces(msp, a, b, t, gaps=(), caps=(True, True), h=2.4):
    """The two face lines of a wall a->b (thickness t) with gaps [(s0, s1)] along it, and caps."""
    a, b = np.asarray(a, float), np.asarray(b, float)
    L = float(np.hypot(*(b - a)))
    u = (b - a) / L
    n = np.array([-u[1], u[0]])
    cuts = [0.0] + [x for g in gaps for x in g] + [L]
    for side in (-1, 1):
        for s0, s1 in zip(cuts[::2], cuts[1::2]):
            p, q = a + u * s0 + n * side * t / 2, a + u * s1 + n * side * t / 2
            msp.add_line(tuple(p), tuple(q), dxfattribs={"layer": "WALLS", "thickness": h})
    for s in [x for g in gaps for x in g] + [s for s, c in zip((0.0, L), caps) if c]:
        p = a + u * s
        msp.add_line(tuple(p - n * t / 2), tuple(p + n * t / 2), dxfattribs={"layer": "WALLS"})


def _label(msp, text, p, rot_deg):
    msp.add_text(text, dxfattribs={"layer": "WALLS", "height": 0.05, "rotation": rot_deg}).set_placement(p)


def test_faces_with_gaps_blocks_labels_and_a_t_junction():
    doc = _doc()
    msp = doc.modelspace()
    # through wall T1 (0,0)->(6,0), 0.215 thick: a door 1.0..1.9, a gap for the stem at 3.95..4.05
    t1 = 0.215
    _faces(msp, (0, 0), (6, 0), t1, gaps=[(1.0, 1.9)])
    # the stem's gap appears in T1's +y face only: redraw that face with it
    for e in list(msp.query("LINE")):
        if abs(e.dxf.start.y - t1 / 2) < 1e-9 and e.dxf.start.x > 1.5:
            msp.delete_entity(e)
    msp.add_line((1.9, t1 / 2), (3.95, t1 / 2), dxfattribs={"layer": "WALLS", "thickness": 2.4})
    msp.add_line((4.05, t1 / 2), (6.0, t1 / 2), dxfattribs={"layer": "WALLS", "thickness": 2.4})
    # stem S1 from T1's face to (4, 3), 0.1 thick, with an unmarked gap (no block) 1.0..1.6
    _faces(msp, (4, t1 / 2), (4, 3), 0.1, gaps=[(1.0, 1.6)], caps=(False, True), h=1.5)
    _door(msp, (1.45, 0.0), 0, 0.9, oid="D1")
    _label(msp, "T1", (3.0, 0.0), 180.0)  # T1 runs towards -x
    _label(msp, "S1", (4.0, 2.5), 90.0)
    stray = msp.add_line((10, 10), (11, 10.5), dxfattribs={"layer": "WALLS"})
    plan, warnings = _read(doc, openings={"opening_head": 1.2})
    w = {x["id"]: x for x in plan["walls"]}
    assert set(w) == {"T1", "S1"}
    assert w["T1"]["start"] == [6.0, 0.0] and w["T1"]["end"] == [0.0, 0.0]
    assert w["T1"]["thickness"] == pytest.approx(t1) and w["T1"]["height"] == 2.4
    assert [(o["id"], o["kind"], o["offset"], o["width"]) for o in w["T1"]["openings"]] == \
        [("D1", "door", pytest.approx(4.1), pytest.approx(0.9))]
    # the stem's end on T1's face is carried to T1's centre line
    assert w["S1"]["start"] == [4.0, 0.0] and w["S1"]["end"] == [4.0, 3.0]
    assert w["S1"]["height"] == 1.5
    o = w["S1"]["openings"]
    assert len(o) == 1 and o[0]["kind"] == "opening"
    assert (o[0]["offset"], o[0]["width"]) == pytest.approx((1.0 + t1 / 2, 0.6))
    assert any("without a DOOR/WINDOW block" in x for x in warnings)
    assert any(stray.dxf.handle in x and "paired" in x for x in warnings)
    assert not any("one face only" in x for x in warnings), warnings
    parse_plan(plan)


def test_faces_closed_polylines_and_unlabelled_walls():
    doc = _doc(4)
    msp = doc.modelspace()
    # two separate wall footprints as closed polylines (mm)
    msp.add_lwpolyline([(0, 0), (3000, 0), (3000, 102.5), (0, 102.5)], close=True,
                       dxfattribs={"layer": "WALLS", "thickness": 900})
    msp.add_lwpolyline([(0, 1000), (0, 4000), (215, 4000), (215, 1000)], close=True,
                       dxfattribs={"layer": "WALLS"})
    plan, warnings = _read(doc, height=1.8)
    w = plan["walls"]
    assert [x["id"] for x in w] == ["W1", "W2"]
    assert w[0]["start"] == [0.0, 0.05125] and w[0]["end"] == [3.0, 0.05125]
    assert (w[0]["thickness"], w[0]["height"]) == (0.1025, 0.9)
    assert w[1]["start"] == [0.1075, 1.0] and w[1]["end"] == [0.1075, 4.0]
    assert (w[1]["thickness"], w[1]["height"]) == (0.215, 1.8)
    # issue 14: the 215 mm wall does not fit the default stretcher bond: the catalogue's rules
    # lay it in English bond, and the drawing naming no material is said once
    assert (w[1]["brick"], w[1]["bond"]) == ("uk-215x102.5x65", "english")
    assert len(warnings) == 1 and "assumed masonry" in warnings[0]


def test_form_can_be_forced():
    doc = _doc()
    msp = doc.modelspace()
    _faces(msp, (0, 0), (3, 0), 0.1)
    plan, _ = _read(doc, masonry=False)  # as drawn (the masonry step would lay it 102.5 mm thick)
    assert len(plan["walls"]) == 1 and plan["walls"][0]["thickness"] == pytest.approx(0.1)
    plan, _ = _read(doc, form="centre", masonry=False)
    assert len(plan["walls"]) == 4  # every line taken as a centre line
    with pytest.raises(PlanError) as ei:
        _read(doc, form="sideways")
    assert ei.value.code == "invalid_options"


def test_read_plan_bytes_dispatches_dxf():
    data = (CAD / "angled.dxf").read_bytes()
    res = read_plan_bytes(data, "upload.DXF")
    assert res.source_format == "dxf" and math.isclose(res.plan["walls"][0]["end"][0], 2.4)


def test_faces_of_a_grid_of_rooms_give_the_centre_line_plan(tmp_path):
    """Twelve copies of room.json in a grid, 1.6 m apart: collinear walls of neighbouring
    rooms share face lines with gaps between them; the labels split them again."""
    mk = _ifc_tests.make_cad
    plan = mk.load_plan(SOURCES["room"] if "room" in EXAMPLES else SOURCES["angled"])
    walls = []
    for i in range(12):
        off = np.array([6.0 * (i % 4), 5.0 * (i // 4)])
        for w in plan["walls"]:
            walls.append({**w, "id": f"{w['id']}{i}", "start": w["start"] + off, "end": w["end"] + off,
                          "openings": [{**o, "id": f"{o['id']}-{i}"} for o in w["openings"]]})
    plan["walls"] = walls
    mk.write_dxf_centre(plan, tmp_path / "grid.dxf")
    mk.write_dxf_faces(plan, tmp_path / "grid-faces.dxf", as_polylines=False)
    centre = read_plan_file(tmp_path / "grid.dxf")
    faces = read_plan_file(tmp_path / "grid-faces.dxf")
    assert centre.warnings == [] and faces.warnings == []
    assert len(faces.plan["walls"]) == len(walls)
    assert_same_walls(parse_plan(faces.plan), parse_plan(centre.plan))


def test_one_polyline_for_several_walls_and_mtext_labels():
    doc = _doc()
    msp = doc.modelspace()
    room = msp.add_lwpolyline([(0, 0), (4, 0), (4, 3), (0, 3)], close=True,
                              dxfattribs={"layer": "WALLS", "const_width": 0.1025, "thickness": 2.4})
    room.set_xdata("WALLBUILDER", [(1000, "id=R")])
    plan, warnings = _read(doc)
    assert [w["id"] for w in plan["walls"]] == ["R-1", "R-2", "R-3", "R-4"]
    assert plan["walls"][3]["start"] == [0.0, 3.0] and plan["walls"][3]["end"] == [0.0, 0.0]
    parse_plan(plan)
    # face form with an MTEXT label
    doc = _doc()
    msp = doc.modelspace()
    _faces(msp, (0, 0), (3, 0), 0.1)
    msp.add_mtext("Garden", dxfattribs={"layer": "WALLS", "insert": (1.5, 0.0), "rotation": 180.0})
    plan, warnings = _read(doc)
    assert plan["walls"][0]["id"] == "Garden" and plan["walls"][0]["start"] == [3.0, 0.0]


def test_real_drawing_habits_hatches_and_jamb_inserts():
    """Hatched walls, a door block inserted on its jamb at the face, a window block named WIN-..."""
    doc = _doc()
    for name in ("WIN-1200",):
        doc.blocks.new(name)
    msp = doc.modelspace()
    _faces(msp, (0, 0), (5, 0), 0.2, gaps=[(1.0, 1.9), (3.0, 4.2)])
    hatch = msp.add_hatch(dxfattribs={"layer": "WALLS"})
    hatch.paths.add_polyline_path([(0, -0.1), (5, -0.1), (5, 0.1), (0, 0.1)])
    msp.add_blockref("DOOR", (1.0, -0.1))  # on the hinge jamb, at the face, no attributes
    msp.add_blockref("WIN-1200", (3.6, 0.0))
    plan, warnings = _read(doc)
    (w,) = plan["walls"]
    assert [(o["kind"], o["offset"], o["width"], o["sill"], o["head"]) for o in w["openings"]] == \
        [("door", pytest.approx(1.0), pytest.approx(0.9), 0.0, 2.1),
         ("window", pytest.approx(3.0), pytest.approx(1.2), 0.9, 2.1)]
    assert any("1 HATCH" in x for x in warnings)
    assert not any("without a DOOR/WINDOW block" in x for x in warnings)


def test_faces_as_overlapping_wall_rectangles():
    """Each wall drawn as its own closed rectangle, overlapping its neighbours at the corners
    (a common drafting habit): the ends butt against the other walls' faces and are carried
    to their centre lines, so the corners are shared end points again."""
    doc = _doc()
    msp = doc.modelspace()
    t, L, W = 0.1025, 4.3875, 3.2625
    h = t / 2
    for x0, y0, x1, y1 in ((-h, -h, L + h, h), (L - h, -h, L + h, W + h), (-h, W - h, L + h, W + h),
                           (-h, -h, h, W + h)):
        msp.add_lwpolyline([(x0, y0), (x1, y0), (x1, y1), (x0, y1)], close=True,
                           dxfattribs={"layer": "WALLS", "thickness": 2.4})
    plan, warnings = _read(doc)
    assert warnings == []
    ends = sorted((tuple(w["start"]), tuple(w["end"])) for w in plan["walls"])
    assert ends == [((0.0, 0.0), (0.0, W)), ((0.0, 0.0), (L, 0.0)), ((0.0, W), (L, W)), ((L, 0.0), (L, W))]
