"""Issue 14 on real exports (``../shared/realworld/cad/``, skipped when absent): files that hold
masonry give a layout with no overlapping bricks whose laid volume is within 5 % of the
geometry kernel's; files without masonry are refused with a message that says what was found."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from kbts.catalog import Catalog
from kbts.errors import PlanError
from kbts.importers import read_plan_file
from kbts.importers.layout_check import laid_volume, lintel_volume, overlapping_pairs
from kbts.pipeline import run_plan
from kbts.spec import check_plan, parse_plan

REAL = Path(__file__).resolve().parents[2].parent / "shared" / "realworld" / "cad"
TOL_VOLUME = 0.05  # [-] laid masonry (bricks, lintels, joints) against the kernel's solids

pytestmark = pytest.mark.skipif(not REAL.is_dir(), reason=f"no real CAD files at {REAL}")


@pytest.fixture(scope="module")
def catalog() -> Catalog:
    return Catalog.from_seed()


@pytest.fixture(scope="module")
def imported(catalog):
    """``imported(name)``: the file's :func:`read_plan_file` result, read once per module for the
    tests that read the same model. Read it, do not change it."""
    done: dict = {}

    def get(name: str):
        if name not in done:
            done[name] = read_plan_file(REAL / name, catalog=catalog)
        return done[name]

    return get


@pytest.fixture(scope="module")
def laid_out(catalog, imported):
    """``laid_out(name)``: the file imported, its plan parsed and checked and laid out as the CLI lays
    it (:func:`run_plan`, no robot, every storey in one plan): (ImportResult, WallPlan,
    PlanOutput), worked out once per module for the tests that read the same model (the duplex
    takes ~30 s of CPU). Read them, do not change them."""
    done: dict = {}

    def get(name: str):
        if name not in done:
            res = imported(name)
            plan = parse_plan(res.plan)
            check_plan(plan, catalog)
            done[name] = res, plan, run_plan(plan, catalog)
        return done[name]

    return get


def _kernel_volume(path: Path, summary: dict, plan) -> float:
    """The masonry walls' kernel solids (their leaves' share) less the openings as imported
    (the kernel's boolean subtraction takes seconds a wall: benchmarks/bench_cad.py does it)."""
    import ifcopenshell

    from kbts.importers.ifc_geometry import kernel_meshes

    model = ifcopenshell.open(str(path))
    share = summary["masonry_share"]
    els = [model.by_guid(g) for g in share]
    meshes = kernel_meshes(model, els)
    assert all(meshes[el.id()].closed for el in els)
    solid = sum(meshes[el.id()].volume * share[el.GlobalId] for el in els)
    return solid - sum(o.width * (o.head - o.sill) * w.thickness for w in plan.walls for o in w.openings)


@pytest.mark.parametrize("name,walls,masonry", [
    ("webifc_AC20-FZK-Haus.ifc", 13, 13),
    ("IfcOpenHouse_IFC4.ifc", 4, 4),
    ("bs43_wall-with-opening-and-window.ifc", 1, 1),
    # its party wall's surface-model body: faces wound either way; laid once for this module's
    # duplex tests (~60 s on the CI machine, past pytest-timeout's 300 s at load 13)
    pytest.param("webifc_duplex.ifc", 57, 16, marks=pytest.mark.timeout(900)),
])
def test_masonry_models_are_laid_without_overlaps_to_the_kernel_volume(catalog, laid_out, name, walls, masonry):
    path = REAL / name
    if not path.exists():
        pytest.skip(f"{name} is not there")
    res, plan, out = laid_out(name)  # every storey in one plan, as the CLI and the job runner lay it
    s = res.summary
    assert (s["walls_in_file"], s["masonry_walls"]) == (walls, masonry)
    assert all(w.source for w in plan.walls)
    lay, sub = out.layout, out.plan
    assert overlapping_pairs(lay.bricks) == 0
    # levelling courses (storeys that are not whole courses): no unit cut below the rule's least
    # height, none above a whole unit
    lowest = catalog.rules["levelling-course"].parameters["levelling_course_min_height"]
    for r in lay.masonry.get("levelling", []):
        sel = np.isin(lay.bricks.course, r["courses"]) & (lay.bricks.wall == r["wall"])
        full = catalog.brick(next(w.brick for w in sub.walls if w.id == r["wall"])).height
        assert np.all((lay.bricks.height[sel] >= lowest - 1e-9) & (lay.bricks.height[sel] < full)), r
    # storeys bottom up, each built after the one below it
    storeys = out.document.get("storeys") or []
    assert [st["base_z"] for st in storeys] == sorted(st["base_z"] for st in storeys)
    storey_of = {w.id: w.storey for w in sub.walls}
    seqs = [[int(q) for q, w in zip(lay.bricks.seq, lay.bricks.wall) if storey_of[w] == st["name"]] for st in storeys]
    assert all(max(lo) < min(hi) for lo, hi in zip(seqs, seqs[1:]) if lo and hi)
    laid = laid_volume(lay.bricks, sub) + lintel_volume(lay, sub)
    kernel = _kernel_volume(path, s, plan)
    assert abs(laid / kernel - 1) <= TOL_VOLUME, (laid, kernel)


def test_fzk_haus_storeys_and_gables(catalog, laid_out):
    path = REAL / "webifc_AC20-FZK-Haus.ifc"
    if not path.exists():
        pytest.skip("FZK-Haus is not there")
    res, plan, out = laid_out(path.name)
    assert set(res.summary["storeys"]) == {"Erdgeschoss", "Dachgeschoss"}
    upper = [w for w in plan.walls if w.storey == "Dachgeschoss"]
    # the gables come in as stepped strips rising to the ridge, not as rectangles
    assert len({round(w.height, 3) for w in upper}) > 3
    assert min(w.base_z for w in upper) > 2.5
    only = read_plan_file(path, catalog=catalog, storeys="Erdgeschoss")
    assert {w["storey"] for w in only.plan["walls"]} == {"Erdgeschoss"}
    # exported into a copy of the model, each storey's units go under its own walls (by GlobalId:
    # the gables' strips under their gable), in their storeys
    import ifcopenshell
    import ifcopenshell.util.element as ue

    from kbts.export_ifc import layout_ifc

    # the 2.7 m storey is not whole 250 mm courses: the outer walls under the upper storey end
    # on it with a levelling course of units cut to 188 mm (200 mm where the gauge rod set the
    # joints below at 10 mm), in the cut list; the terrace door's lintel would sit in that
    # course: the door is left open to the top, and it says so
    lev = {r["wall"]: r for r in out.document["masonry"]["levelling"]}
    assert set(lev) == {"Wand-Ext-ERDG-1", "Wand-Ext-ERDG-2", "Wand-Ext-ERDG-3", "Wand-Ext-ERDG-4"}
    assert all(r["courses"] == [11] and r["rule"] == "levelling-course" and abs(r["top"] - 2.7) < 1e-9
               and all(150 < u < 238 for u in r["unit_height_mm"]) for r in lev.values())
    assert sum(out.document["quantities"]["cuts"]["heights_mm"].values()) == sum(r["units"] for r in lev.values())
    assert any("'Wand-Ext-ERDG-4'" in w and "lintel over opening(s) 'Terrassentuer'" in w and "no lintel" in w
               for w in out.document["warnings"])
    t = out.layout.bricks
    low = np.isin(t.wall, list(lev))
    assert abs(float(np.max(t.z[low] + t.height[low] / 2)) - 2.7) < 1e-9
    assert overlapping_pairs(t) == 0
    model = ifcopenshell.file.from_string(layout_ifc(out.document, source=path.read_bytes(), plan=out.plan))
    assert len(model.by_type("IfcWall")) == 13  # no new walls
    per_storey: dict = {}
    for part in model.by_type("IfcBuildingElementPart"):
        st = ue.get_container(ue.get_aggregate(part))
        per_storey[st.Name] = per_storey.get(st.Name, 0) + 1
    assert per_storey == {st["name"]: st["bricks"] for st in out.document["storeys"]}


def test_brick_veneer_breps_and_curtain_walls(catalog):
    path = REAL / "xbim_SampleHouse.ifc"
    if not path.exists():
        pytest.skip("SampleHouse is not there")
    res = read_plan_file(path, catalog=catalog)
    s = res.summary
    assert s["masonry_walls"] == 3 and s["skipped"] == {"curtain wall": 2, "not masonry: stud framing": 2}
    # the 102 mm brick veneer and the 100 mm block leaf, from the type name (the materials are a list)
    assert {w["brick"] for w in s["plan_walls"]} == {"uk-215x102.5x65", "block-440x215x100"}
    plan = parse_plan(res.plan)
    assert overlapping_pairs(run_plan(plan, catalog).layout.bricks) == 0


def test_cavity_walls_of_the_duplex_become_leaves(catalog, imported):
    path = REAL / "webifc_duplex.ifc"
    if not path.exists():
        pytest.skip("duplex is not there")
    res = imported(path.name)
    s = res.summary
    assert s["skipped"].get("not masonry: stud framing", 0) >= 30
    assert s["skipped"].get("not masonry: cast-in-place concrete", 0) >= 7
    bricks = {w["brick"] for w in s["plan_walls"]}
    assert {"us-modular-194x92x57", "us-cmu-397x194x194"} <= bricks
    check_plan(parse_plan(res.plan), catalog)  # laid without overlaps: the volume test above


def test_duplex_brick_on_block_ties_reach_the_top(laid_out):
    """Issue 15 (kbts.gauge_tied, the leaves of a cavity wall on one gauge rod, the rest in
    tests/kbts/test_tie_gauge.py): before, 4 of the duplex's walls warned "tie rows ... 1714 mm
    apart vertically between 1.41 and 3.13 m". Here, not there, so that the duplex is laid once."""
    path = REAL / "webifc_duplex.ifc"
    if not path.exists():
        pytest.skip("duplex is not there")
    lay_ = laid_out(path.name)[2].layout
    assert not [w for w in lay_.warnings if "wall ties" in w and "apart vertically" in w]
    rep = lay_.masonry["wall_ties"]
    assert all("max_vertical_gap_m" not in r for r in rep)


def test_duplex_cavity_walls_are_tied(laid_out):
    """The duplex's brick-on-block walls and CMU party walls import as tied leaves; the ties
    per m2 of the laid cavity walls stay near the rule's 2.47 (plus reveals and ends). (Moved
    here from test_trade_wall_ties.py in session 15, so that the duplex is laid once.)"""
    path = REAL / "webifc_duplex.ifc"
    if not path.exists():
        pytest.skip("duplex is not there")
    res, _, out = laid_out(path.name)
    assert res.summary["tied_walls"] == 16
    rep = out.layout.masonry["wall_ties"]
    assert len(rep) == 16 and all(r["laid"] for r in rep)
    ties, area = sum(r["ties"] for r in rep), sum(r["area_m2"] for r in rep)
    assert 2.0 <= ties / area <= 4.0
    assert {r["tie_length_mm"] for r in rep} == {200.0}  # 75 and 49 mm cavities
    brick_block = [r for r in rep if "note" in r]
    # (set out to one rod by kbts.gauge_tied, or their own rods meeting: the note says which)
    assert brick_block and all("one gauge rod" in r["note"] or "own gauge rod" in r["note"] for r in brick_block)


@pytest.mark.parametrize("name,text", [
    ("webifc_ISSUE_021_Mini_Project.ifc", "contains no walls"),
    ("ios_large_offset.ifc", "5 walls, all stud framing: no masonry to lay"),
    ("ios_revit2011_wall1.ifc", "no masonry to lay"),
])
def test_files_without_masonry_are_refused_clearly(name, text):
    path = REAL / name
    if not path.exists():
        pytest.skip(f"{name} is not there")
    with pytest.raises(PlanError) as ei:
        read_plan_file(path)
    assert ei.value.code == "no_walls" and text in ei.value.message


def test_acad2010_short_wall_between_oblique_walls_is_laid(catalog):
    """AutoCAD Architecture's 'A' of mitred walls: the 0.547 m crossbar between two oblique
    legs keeps its length (the shorter wall of an oblique L runs on to the other's outer face),
    its ends cut on the skew; every wall laid, no overlaps."""
    path = REAL / "ios_acad2010_walls.ifc"
    if not path.exists():
        pytest.skip("acad2010_walls is not there")
    res = read_plan_file(path, catalog=catalog)
    assert res.summary["skipped"] == {} and res.summary["walls"] == 8
    plan = parse_plan(res.plan)
    check_plan(plan, catalog)
    bar = [w for w in plan.walls if w.source == "2lhtGwcJ83HG00000000H4"]
    assert len(bar) == 1 and 0.24 < bar[0].length < 0.6
    out = run_plan(plan, catalog)
    assert overlapping_pairs(out.layout.bricks) == 0
    from kbts.skew import is_cut
    t = out.layout.bricks
    assert is_cut(t.cut, len(t))[np.asarray(t.wall) == bar[0].id].any()
    assert {w.id for w in plan.walls} == set(np.unique(out.layout.bricks.wall).tolist())


def test_a_real_wall_with_proposed_posts_localises_at_every_stop_of_its_program(catalog):
    # One wall, no reflectors in the file: three posts are proposed. The pallet was then set
    # where its stack hid one of them from S1: the program's check said "localisation not
    # possible" and the simulation refused to localise there. A pallet keeps the beam clear.
    from motion.robot import load_robot

    path = REAL / "bs43_wall-with-opening-and-window.ifc"
    if not path.exists():
        pytest.skip("bs43_wall-with-opening-and-window.ifc is not there")
    plan = parse_plan(read_plan_file(path, catalog=catalog).plan)
    check_plan(plan, catalog)
    out = run_plan(plan, catalog, load_robot(), site_options={"collisions": "off"})
    assert out.document["reflector_posts"]
    locs = [t for t in out.document["program"] if t["task"] == "localize"]
    assert locs and all(t["ok"] for t in locs)
    assert not [w for w in out.document["warnings"] if "localisation not possible" in w]
