"""Issue 14: masonry from the build-up, skip-don't-refuse, junctions, gables, storeys, large
coordinates and the CLI's importer options, on small IFC files written with ifcopenshell.api."""
from __future__ import annotations

import numpy as np
import pytest

from tests.kbts.ifc_models import Model
from kbts.catalog import Catalog
from kbts.errors import PlanError
from kbts.importers.ifc import read_ifc_full
from kbts.importers.layout_check import laid_volume, lintel_volume, overlapping_pairs
from kbts.pipeline import run_plan
from kbts.masonry_choice import choose_masonry, classify_material
from kbts.spec import check_plan, parse_plan

TOL_M = 1e-6  # [m] positions written and read back
TOL_VOLUME = 0.05  # [-] laid masonry volume against the solid's


@pytest.fixture(scope="module")
def catalog() -> Catalog:
    return Catalog.from_seed()


def _read(model: Model, **options):
    return read_ifc_full(model.bytes(), "t.ifc", **options)


# ------------------------------------------------------------------ classification and choice

@pytest.mark.parametrize("name,masonry,family_or_reason", [
    ("Masonry - Concrete Block", True, "concrete-block"),
    ("Masonry - Brick", True, "clay"),
    ("Brick, Common", True, "clay"),
    ("Concrete Masonry Units _Low Density", True, "concrete-block"),
    ("Leichtbeton 102890359", True, "lightweight-concrete"),
    ("Kalksandstein KS 20-2.0", True, "calcium-silicate"),
    ("Ladrillo perforado", True, "clay"),
    ("Mauerwerk", True, "masonry"),
    ("Concrete - Cast In Situ", False, "cast-in-place concrete"),
    ("Metal - Stud Layer", False, "stud framing"),
    ("Plasterboard", False, "plasterboard"),
    ("Misc. Air Layers - Air Space", False, "air space"),
    ("Insulation / Thermal Barriers - Rigid insulation", False, "insulation"),
    ("Stender/Isolasjon", False, "stud framing"),
])
def test_material_names_are_classified(name, masonry, family_or_reason):
    c = classify_material([name])
    assert c is not None and c.masonry is masonry
    assert (c.family if masonry else c.reason) == family_or_reason


def test_unknown_material_is_not_classified():
    assert classify_material(["Name of the material used for the wall"]) is None


@pytest.mark.parametrize("thickness,family,brick,bond,rule", [
    (0.115, "clay", "de-nf-240x115x71", "stretcher", "de-clay-115-nf-stretcher"),
    (0.240, "clay", "de-nf-240x115x71", "english", "de-clay-240-nf-english"),
    (0.102, "clay", "uk-215x102.5x65", "stretcher", "uk-clay-102-stretcher"),
    (0.092, "clay", "us-modular-194x92x57", "stretcher", "us-clay-92-veneer"),
    (0.215, "clay", "uk-215x102.5x65", "english", "uk-clay-215-english"),
    (0.360, "clay", "de-12df-240x365x238", "stretcher", "de-clay-365-12df-stretcher"),
    (0.193, "concrete-block", "us-cmu-397x194x194", "stretcher", "us-cmu-8in"),
    (0.100, "concrete-block", "block-440x215x100", "stretcher", "uk-block-100"),
    (0.175, "calcium-silicate", "de-ks-6df-240x175x238", "stretcher", "de-ks-175-6df-stretcher"),
    (0.300, "lightweight-concrete", "de-lwc-20df-490x300x238", "stretcher", "de-lwc-300-20df"),
    (0.175, "masonry", "de-3df-240x175x113", "stretcher", "de-clay-175-3df-stretcher"),  # default family
])
def test_leaf_gets_a_unit_and_bond_by_a_named_rule(catalog, thickness, family, brick, bond, rule):
    choice, why = choose_masonry(thickness, family, catalog)
    assert choice is not None, why
    assert (choice.brick, choice.bond, choice.rule) == (brick, bond, rule)
    b = catalog.bricks[brick]
    laid = b.length if bond == "english" else b.width
    assert abs(choice.thickness - laid) <= TOL_M
    assert rule in why


def test_no_unit_fits_says_why(catalog):
    choice, why = choose_masonry(0.150, "clay", catalog)
    assert choice is None and "150.0 mm" in why and "115" in why


def test_rules_only_choose_units_the_catalogue_has(catalog):
    small = Catalog(bricks={k: v for k, v in catalog.bricks.items() if k != "de-nf-240x115x71"},
                    mortars=catalog.mortars, lintels=catalog.lintels, pallets=catalog.pallets, rules=catalog.rules)
    choice, _ = choose_masonry(0.115, "clay", small)
    assert choice is not None and choice.brick != "de-nf-240x115x71"


# ------------------------------------------------------------------ build-ups

def test_cavity_wall_gives_each_leaf_at_its_offset_and_skips_studs(catalog):
    m = Model()
    cavity = m.wall("Cavity", (0, 0), (6, 0), 2.7, [("Masonry - Brick", 0.1025), ("Air Space", 0.05),
                                                   ("Masonry - Concrete Block", 0.10), ("Plasterboard", 0.0125)])
    stud = m.wall("Partition", (3, 0.5), (3, 4), 2.7, [("Plasterboard", 0.0125), ("Metal - Stud Layer", 0.07),
                                                       ("Plasterboard", 0.0125)])
    doc, warnings, summary = _read(m)
    walls = {w["id"]: w for w in doc["walls"]}
    assert set(walls) == {"Cavity", "Cavity leaf 2"}
    total = 0.1025 + 0.05 + 0.10 + 0.0125
    brick, block = walls["Cavity"], walls["Cavity leaf 2"]
    assert brick["brick"] == "uk-215x102.5x65" and block["brick"] == "block-440x215x100"
    # the build-up starts at -total/2 (to the wall's right) and runs left (+y)
    assert abs(brick["start"][1] - (-total / 2 + 0.1025 / 2)) <= TOL_M
    assert abs(block["start"][1] - (-total / 2 + 0.1025 + 0.05 + 0.05)) <= TOL_M
    assert brick["source"] == block["source"] == cavity.GlobalId
    assert summary["skipped"] == {"not masonry: stud framing": 1}
    assert any(stud.GlobalId in w and "stud framing" in w and "skipped" in w for w in warnings)
    check_plan(parse_plan(doc), catalog)


def test_strict_refuses_on_the_first_skipped_element():
    m = Model()
    m.wall("Brick", (0, 0), (4, 0), 2.5, [("Brick", 0.115)])
    stud = m.wall("Stud", (0, 2), (4, 2), 2.5, [("Timber stud", 0.1)])
    with pytest.raises(PlanError) as ei:
        _read(m, strict=True)
    assert ei.value.code == "element_skipped" and stud.GlobalId in ei.value.message


def test_no_masonry_is_refused_saying_what_was_found():
    m = Model()
    m.wall("F1", (0, 0), (5, 0), 1.0, [("Concrete - Cast In Situ", 0.4)])
    m.wall("F2", (5, 0), (5, 5), 1.0, [("Concrete - Cast In Situ", 0.4)])
    with pytest.raises(PlanError) as ei:
        _read(m)
    assert ei.value.code == "no_walls"
    assert "2 walls, all cast-in-place concrete: no masonry to lay" in ei.value.message


def test_wall_without_material_is_assumed_default_masonry():
    m = Model()
    m.wall("Bare", (0, 0), (4, 0), 2.5, [])
    # a body 240 mm thick without any material association
    doc, warnings, _ = read_ifc_full(_bare_body(m, 0.24), "t.ifc")
    (w,) = doc["walls"]
    assert w["brick"] == "de-nf-240x115x71" and w["bond"] == "english"
    assert any("no material" in x and "default family" in x for x in warnings)


def _bare_body(m: Model, t: float) -> bytes:
    wall = m.f.by_type("IfcWall")[0]
    body = next(r for r in wall.Representation.Representations if r.RepresentationIdentifier == "Body")
    m.f.remove(body)
    rep = m.run("geometry.add_wall_representation", m.f, context=m.body, length=4.0, height=2.5, thickness=t,
                offset=-t / 2)
    m.run("geometry.assign_representation", m.f, product=wall, representation=rep)
    return m.bytes()


# ------------------------------------------------------------------ junctions

def test_axes_drawn_to_the_outer_faces_are_rebuilt_to_the_corner(catalog):
    """ArchiCAD-style: axes on the outer face run to the outer corner; the rebuilt centre lines
    meet at the corner of the centre lines and the layout bonds them without overlaps."""
    t = 0.24
    m = Model()
    m.wall("S", (0, 0), (5, 0), 1.0, [("Ziegel", t)], offset=0.0)  # body to the left of the axis
    m.wall("E", (5, 0), (5, 4), 1.0, [("Ziegel", t)], offset=0.0)
    m.wall("N", (5, 4), (0, 4), 1.0, [("Ziegel", t)], offset=0.0)
    m.wall("W", (0, 4), (0, 0), 1.0, [("Ziegel", t)], offset=0.0)
    doc, _, summary = _read(m)
    assert summary["junctions"]["corners"] == 4
    ends = {w["id"]: (np.array(w["start"]), np.array(w["end"])) for w in doc["walls"]}
    assert np.allclose(ends["S"][0], (t / 2, t / 2), atol=TOL_M) and np.allclose(ends["S"][1], (5 - t / 2, t / 2), atol=TOL_M)
    plan = parse_plan(doc)
    check_plan(plan, catalog)
    lay = run_plan(plan, catalog).layout
    assert overlapping_pairs(lay.bricks) == 0
    # every brick of the ring sits inside the outer rectangle
    assert lay.bricks.x.min() >= -1e-6 and lay.bricks.x.max() <= 5 + 1e-6


def test_stem_short_of_the_wall_is_extended_to_a_tee(catalog):
    m = Model()
    m.wall("Long", (0, 0), (6, 0), 1.0, [("Brick", 0.1025)])
    m.wall("Stem", (3, 0.13), (3, 3), 1.0, [("Brick", 0.1025)])  # stops 79 mm short of the face
    doc, _, summary = _read(m)
    stem = next(w for w in doc["walls"] if w["id"] == "Stem")
    assert summary["junctions"]["tees"] == 1
    assert abs(stem["start"][1]) <= TOL_M
    plan = parse_plan(doc)
    lay = run_plan(plan, catalog).layout
    assert overlapping_pairs(lay.bricks) == 0


def test_stacked_storeys_are_not_junctions(catalog):
    m = Model()
    for st, z in (("EG", 0.0), ("OG", 2.5)):
        m.wall(f"S-{st}", (0, 0), (4, 0), 2.5, [("Brick", 0.1025)], storey=st, z=z)
        m.wall(f"E-{st}", (4, 0), (4, 3), 2.5, [("Brick", 0.1025)], storey=st, z=z)
    doc, _, summary = _read(m)
    assert summary["junctions"]["corners"] == 2  # one per storey, none between them
    assert summary["storeys"] == {"EG": 2, "OG": 2}
    plan = parse_plan(doc)
    assert [w.storey for w in plan.walls] == ["EG", "EG", "OG", "OG"]
    assert {w.base_z for w in plan.walls if w.storey == "OG"} == {2.5}
    out = run_plan(plan, catalog)  # both storeys in one plan, bottom up
    assert [(st["name"], len(st["walls"])) for st in out.document["storeys"]] == [("EG", 2), ("OG", 2)]
    assert overlapping_pairs(out.layout.bricks) == 0
    doc2, _, _ = _read(m, storeys=["OG"])
    assert {w["storey"] for w in doc2["walls"]} == {"OG"}
    with pytest.raises(PlanError) as ei:
        _read(m, storeys="Keller")
    assert ei.value.path == "storeys" and "'EG'" in ei.value.message


# ------------------------------------------------------------------ true geometry

def test_gable_courses_end_where_the_solid_ends(catalog):
    """A wall clipped by two roof planes (a gable) comes in as stepped strips whose laid
    volume matches the solid's."""
    m = Model()
    w = m.wall("Gable", (0, 0), (6, 0), 4.0, [("Brick", 0.1025)])
    m.clip_top(w, (3.0, 0.0, 4.0), (-0.6, 0.0, 0.8))  # rises to the ridge at 3 m
    f = m.f
    body = next(r for r in w.Representation.Representations if r.RepresentationIdentifier == "Body")
    plane = f.createIfcPlane(f.createIfcAxis2Placement3D(
        f.createIfcCartesianPoint((3.0, 0.0, 4.0)), f.createIfcDirection((0.6, 0.0, 0.8)),
        f.createIfcDirection((0.8, 0.0, -0.6))))
    body.Items = [f.createIfcBooleanClippingResult("DIFFERENCE", body.Items[0], f.createIfcHalfSpaceSolid(plane, False))]
    doc, _, summary = _read(m)
    heights = [wd["height"] for wd in doc["walls"]]
    assert len(heights) > 3 and max(heights) > 3.0 and min(heights) < 2.0
    plan = parse_plan(doc)
    check_plan(plan, catalog)
    out = run_plan(plan, catalog)
    sub, lay = out.plan, out.layout
    assert overlapping_pairs(lay.bricks) == 0
    solid = 0.1025 * (6.0 * 4.0 - 2 * 0.5 * 3.0 * 2.25)  # the rectangle less two roof triangles
    got = laid_volume(lay.bricks, sub) + lintel_volume(lay, sub)
    assert abs(got / solid - 1) <= TOL_VOLUME, (got, solid)
    assert abs(summary["kernel_volume_m3"] / solid - 1) <= 1e-3


def test_far_model_is_moved_to_a_local_origin():
    m = Model(origin=(600_000.0, 1_050_000.0, 0.0))
    m.wall("W", (0, 0), (4, 0), 2.5, [("Brick", 0.1025)])
    doc, warnings, summary = _read(m)
    (w,) = doc["walls"]
    shift = summary["origin_shift"]
    assert shift is not None and max(abs(c) for c in w["start"] + w["end"]) < 10.0
    assert abs(w["start"][0] + shift[0] - 600_000.0) <= TOL_M and abs(w["start"][1] + shift[1] - 1_050_000.0) <= TOL_M
    assert any("local origin" in x for x in warnings)
    parse_plan(doc)


# ------------------------------------------------------------------ CLI options

def test_cli_import_options(tmp_path):
    from service.cli.plan import import_options

    f = tmp_path / "o.yaml"
    f.write_text("wall_layer: A-WALL\nmaterial_map: {'*block*': block-440x215x100}\n")
    got = import_options(["thickness=0.24", "strict=false", "name=My house"], f, True, ["EG", "OG"])
    assert got == {"wall_layer": "A-WALL", "material_map": {"*block*": "block-440x215x100"}, "thickness": 0.24,
                   "strict": True, "name": "My house", "storeys": ["EG", "OG"]}
    with pytest.raises(PlanError) as ei:
        import_options(["wall_layer"], None, False, [])
    assert "--option" in ei.value.message and "KEY=VALUE" in ei.value.message
    bad = tmp_path / "bad.json"
    bad.write_text("[1, 2]")
    with pytest.raises(PlanError) as ei:
        import_options([], bad, False, [])
    assert "--options" in ei.value.message


def test_cli_plan_prints_the_import_table_and_writes_it(tmp_path):
    import json

    from typer.testing import CliRunner

    from service.cli import app

    m = Model()
    m.wall("S", (0, 0), (4, 0), 1.0, [("Masonry - Brick", 0.1025)])
    m.wall("P", (0, 1), (4, 1), 1.0, [("Metal - Stud Layer", 0.09)])
    p = tmp_path / "t.ifc"
    p.write_bytes(m.bytes())
    out = tmp_path / "layout.json"
    r = CliRunner().invoke(app, ["plan", str(p), "-q", "-o", str(out), "--option", "name=cli test"])
    assert r.exit_code == 0, r.output
    assert "skipped: not masonry: stud framing" in r.output and "walls in the file" in r.output
    doc = json.loads(out.read_text())
    assert doc["import"]["walls_in_file"] == 2 and doc["import"]["plan_walls"][0]["source"] == m.f.by_type("IfcWall")[0].GlobalId
    r = CliRunner().invoke(app, ["plan", str(p), "-q", "--strict"])
    assert r.exit_code == 2 and "strict" in r.output


# ------------------------------------------------------------------ DXF as drawn by people

def _dxf_bytes(doc) -> bytes:
    import io

    buf = io.StringIO()
    doc.write(buf)
    return buf.getvalue().encode()


def test_dxf_wall_layer_by_name_swings_ignored_and_unfit_walls_skipped(catalog):
    import ezdxf

    from kbts.importers.dxf import read_dxf_full

    doc = ezdxf.new("R2010")
    doc.header["$INSUNITS"] = 4  # mm
    doc.layers.add("A-WALL-EXT")
    msp = doc.modelspace()
    att = {"layer": "A-WALL-EXT"}
    # a 240 mm wall drawn as its two faces, a 40 mm wall no unit fits, a door swing arc
    msp.add_line((0, 0), (5000, 0), dxfattribs=att)
    msp.add_line((0, 240), (5000, 240), dxfattribs=att)
    msp.add_line((0, 2000), (3000, 2000), dxfattribs=att)
    msp.add_line((0, 2060), (3000, 2060), dxfattribs=att)
    msp.add_arc((1000, 240), 900, 0, 90, dxfattribs=att)
    plan, warnings, summary = read_dxf_full(_dxf_bytes(doc), "t.dxf", catalog=catalog, height=1.0)
    assert any("'A-WALL-EXT'" in w for w in warnings)
    assert not any("curved" in w for w in warnings)  # the swing is not a curved wall
    (w,) = plan["walls"]
    assert (w["brick"], w["bond"], w["thickness"]) == ("de-nf-240x115x71", "english", 0.24)
    assert summary["skipped"] == {"no unit fits": 1}
    assert all(s["source"] for s in summary["skipped_walls"])
    check_plan(parse_plan(plan), catalog)


def test_wall_of_parts_takes_the_parts_geometry_and_materials(catalog):
    """A wall without a body or material of its own, made of an aggregated part (as
    IfcWallElementedCase and ArchiCAD composites are): the part's solid and material count."""
    m = Model()
    host = m.wall("Host", (0, 0), (4, 0), 2.5, [("Kalksandstein", 0.175)])
    f, run = m.f, m.run
    part = run("root.create_entity", f, ifc_class="IfcBuildingElementPart", name="KS leaf")
    run("aggregate.assign_object", f, products=[part], relating_object=host)
    part.ObjectPlacement = host.ObjectPlacement
    part.Representation = host.Representation
    for rel in list(f.by_type("IfcRelAssociatesMaterial")):
        rel.RelatedObjects = [part]
    host.Representation = f.createIfcProductDefinitionShape(None, None, [
        r for r in part.Representation.Representations if r.RepresentationIdentifier == "Axis"])
    doc, warnings, summary = _read(m)
    (w,) = doc["walls"]
    assert w["brick"] == "de-ks-6df-240x175x238" and abs(w["height"] - 2.5) <= TOL_M


def test_oblique_junction_is_butt_jointed_without_overlaps(catalog):
    m = Model()
    m.wall("A", (0, 0), (4, 0), 1.0, [("Brick", 0.1025)])
    m.wall("B", (4, 0), (4 + 3 * np.cos(np.radians(120)), 3 * np.sin(np.radians(120))), 1.0, [("Brick", 0.1025)])
    doc, warnings, summary = _read(m)
    assert summary["junctions"]["oblique"] == 1
    assert any("oblique corner): not bonded" in w and "cut on the skew" in w for w in warnings)
    plan = parse_plan(doc)
    lay = run_plan(plan, catalog).layout
    assert overlapping_pairs(lay.bricks) == 0
    # both walls end on the skew: one flush with the other's outer face, the other butting
    assert sum(e.skew is not None for r in lay.runs for e in r.ends) == 2


def test_a_catalogue_unit_no_rule_names_is_chosen_by_its_width(catalog):
    """A unit added to the catalogue (an admin's) lays leaves of its width, of the family its
    name reads as, below the file's rules at the same fit; the catalogue travels as JSON."""
    import dataclasses
    import json

    from kbts.importers.catalog_json import catalog_from_json, catalog_to_json

    assert choose_masonry(0.150, "calcium-silicate", catalog)[0] is None
    ks = dataclasses.replace(catalog.bricks["de-ks-6df-240x175x238"], id="ks-150", name="Kalksandstein KS 150",
                             width=0.150)
    cat = dataclasses.replace(catalog, bricks={**catalog.bricks, "ks-150": ks})
    cat = catalog_from_json(json.loads(json.dumps(catalog_to_json(cat))))
    choice, why = choose_masonry(0.150, "calcium-silicate", cat)
    assert (choice.brick, choice.bond, choice.rule) == ("ks-150", "stretcher", "catalogue:ks-150:stretcher"), why
    assert choose_masonry(0.150, "clay", cat)[0] is None  # not a clay unit
    # at a thickness a file rule lays, the file's rule wins
    assert choose_masonry(0.175, "calcium-silicate", cat)[0].rule == "de-ks-175-6df-stretcher"


def test_kernel_volume_of_faces_wound_either_way():
    """A surface-model body's faces come in any winding (the duplex's party wall summed to 9.0
    of its 25.8 m^3): the volume is taken over faces turned to one consistent winding."""
    from kbts.importers.ifc_geometry import Mesh

    v = np.array([[x, y, z] for x in (0, 2.0) for y in (0, 0.3) for z in (0, 1.5)], float)
    quads = [(0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4), (1, 5, 7, 3)]
    tris = np.array([t for a, b, c, d in quads for t in ((a, b, c), (a, c, d))])
    rng = np.random.default_rng(3)
    flip = rng.random(len(tris)) < 0.5
    tris[flip] = tris[flip][:, ::-1]
    m = Mesh(v, tris)
    assert m.closed and abs(m.volume - 2.0 * 0.3 * 1.5) < 1e-9
