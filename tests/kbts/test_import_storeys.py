"""Issue 14 §4-5: walls of successive storeys are not junctions, and a multi-storey plan is laid
as one plan, bottom up, by the one pipeline the CLI and the job runner call."""
from __future__ import annotations

import pytest

from kbts.catalog import Catalog
from kbts.importers.layout_check import overlapping_pairs
from kbts.junctions import WallGeom, check_footprints, find_junctions
from kbts.layout import layout_plan
from kbts.spec import check_plan, parse_plan

BRICK = "uk-215x102.5x65"


@pytest.fixture(scope="module")
def catalog() -> Catalog:
    return Catalog.from_seed()


def _geom(i, start, end, z0, z1, t=0.1025):
    return WallGeom(i, f"W{i}", start, end, t, ("k", round(z0, 6)), (round(z0, 6),), z0, z1)


def test_walls_that_do_not_overlap_in_height_never_meet():
    # the same axis twice, one wall on the other: no junction, no footprint clash
    walls = [_geom(0, (0, 0), (4, 0), 0.0, 2.5), _geom(1, (0, 0), (4, 0), 2.5, 5.0),
             _geom(2, (4, 0), (4, 3), 0.0, 2.5), _geom(3, (4, 0), (4, 3), 2.5, 5.0),
             # a stem of the upper storey on the lower wall's centre line, and one crossing it
             _geom(4, (2, 0), (2, 2), 2.5, 5.0), _geom(5, (1, -1), (1, 1), 2.5, 5.0)]
    junc = find_junctions(walls)
    check_footprints(walls, junc)
    assert len(junc.runs) == 6
    lower, upper = junc.runs[junc.wall_run[0]], junc.runs[junc.wall_run[1]]
    assert lower.ends[1].kind == "corner" and lower.ends[1].partner == junc.wall_run[2]
    assert upper.ends[1].kind == "corner" and upper.ends[1].partner == junc.wall_run[3]
    assert {t.stem for t in upper.tees} == {junc.wall_run[4], junc.wall_run[5]}
    assert not lower.tees  # the upper storey's stem and crossing wall stand on it, they do not meet it
    # overlapping heights do meet: the same two axes at one level are one wall over the other
    with pytest.raises(Exception) as ei:
        same = [_geom(0, (0, 0), (4, 0), 0.0, 2.5), _geom(1, (0, 0), (4, 0), 2.0, 4.5)]
        check_footprints(same, find_junctions(same))
    assert getattr(ei.value, "code", "") == "walls_overlap"


def _two_storeys(h=1.0, z=1.0):
    walls = []
    for st, base in (("EG", 0.0), ("OG", z)):
        walls += [{"id": f"S-{st}", "start": [0, 0], "end": [2.0, 0], "base_z": base, "height": h, "storey": st},
                  {"id": f"E-{st}", "start": [2.0, 0], "end": [2.0, 1.5], "base_z": base, "height": h, "storey": st}]
    return {"units": "m", "defaults": {"brick": BRICK, "mortar": "m4", "thickness": 0.1025, "bond": "stretcher"},
            "walls": walls}


def test_layout_lays_stacked_storeys_in_one_plan(catalog):
    plan = parse_plan(_two_storeys(h=0.975, z=0.975))  # 13 courses of 75 mm each storey
    check_plan(plan, catalog)
    lay = layout_plan(plan, catalog)
    assert overlapping_pairs(lay.bricks) == 0
    kinds = sorted(e.kind for r in lay.runs for e in r.ends)
    assert kinds.count("corner") == 4  # one corner per storey, none between them


def two_storey_ifc() -> bytes:
    """Two storeys of an L of 102.5 mm brick walls, 1.02 m high: 14 courses of 75 mm would end
    at 1.05 m, 30 mm into the storey above, so the lower walls keep 13."""
    from tests.kbts.ifc_models import Model

    m = Model()
    for st, z in (("EG", 0.0), ("OG", 1.02)):
        m.wall(f"S-{st}", (0, 0), (3, 0), 1.02, [("Brick", 0.1025)], storey=st, z=z)
        m.wall(f"E-{st}", (3, 0), (3, 2), 1.02, [("Brick", 0.1025)], storey=st, z=z)
    return m.bytes()


def test_two_storey_ifc_is_laid_in_one_plan_bottom_up(catalog):
    import numpy as np

    from kbts.importers import read_plan_bytes
    from kbts.pipeline import run_plan

    res = read_plan_bytes(two_storey_ifc(), "two.ifc", catalog=catalog)
    plan = parse_plan(res.plan)
    check_plan(plan, catalog)
    out = run_plan(plan, catalog)
    doc, t = out.document, out.layout.bricks
    assert overlapping_pairs(t) == 0
    assert [(s["name"], s["base_z"], len(s["walls"])) for s in doc["storeys"]] == [("EG", 0.0, 2), ("OG", 1.02, 2)]
    assert {w["id"]: w["storey"] for w in doc["walls"]} == {w.id: w.storey for w in plan.walls}
    assert sum(s["bricks"] for s in doc["storeys"]) == len(t)
    # the lower walls reach the upper ones: 13 whole courses (0.975 m) leave 45 mm, too thin
    # for a unit cut to height (35 mm under a 10 mm joint, below the rule's 40 mm), so the last
    # two courses share the last 120 mm (two 50 mm units, each under its joint)
    low = {w["id"]: w for w in doc["walls"] if w["storey"] == "EG"}
    assert all(w["courses"] == 14 for w in low.values())
    assert all(abs(w["built_height"] - 1.02) < 1e-9 for w in low.values())
    assert not any("left to fill" in w for w in doc["warnings"])
    lev = doc["masonry"]["levelling"]
    assert sorted(r["wall"] for r in lev) == sorted(low) and all(r["rule"] == "levelling-course" for r in lev)
    assert all(r["courses"] == [13, 14] and np.allclose(r["unit_height_mm"], [50.0, 50.0]) for r in lev)
    cut = doc["quantities"]["cuts"]["heights_mm"]
    assert set(cut) == {"50"} and cut["50"] == sum(r["units"] for r in lev)
    # bottom up: every brick of the lower storey is built before any of the upper one
    storey_of = {w.id: w.storey for w in plan.walls}
    seq_eg = [int(s) for s, w in zip(t.seq, t.wall) if storey_of[w] == "EG"]
    seq_og = [int(s) for s, w in zip(t.seq, t.wall) if storey_of[w] == "OG"]
    assert max(seq_eg) < min(seq_og)
    top_eg = max(float(z + h / 2) for z, h, w in zip(t.z, t.height, t.wall) if storey_of[w] == "EG")
    assert top_eg <= 1.02 + 1e-9
    assert np.isclose(min(float(z - h / 2) for z, h, w in zip(t.z, t.height, t.wall) if storey_of[w] == "OG"), 1.02 + 0.01)


def test_cli_lays_every_storey_and_plots_one_figure_each(tmp_path):
    import json

    from typer.testing import CliRunner

    from service.cli import app

    p = tmp_path / "two.ifc"
    p.write_bytes(two_storey_ifc())
    out, plot = tmp_path / "layout.json", tmp_path / "elev.png"
    r = CliRunner().invoke(app, ["plan", str(p), "-q", "-o", str(out), "--plot", str(plot),
                                 "--database-url", f"sqlite:///{tmp_path / 'none.db'}"])
    assert r.exit_code == 0, r.output
    assert "storey EG: base 0.000 m, 2 walls" in r.output and "storey OG: base 1.020 m, 2 walls" in r.output
    written = sorted(q.name for q in tmp_path.glob("elev*.png"))
    assert written == ["elev.1-EG.png", "elev.2-OG.png"]
    assert all((tmp_path / n).stat().st_size > 1000 for n in written)
    doc = json.loads(out.read_text())
    assert [s["name"] for s in doc["storeys"]] == ["EG", "OG"] and doc["import"]["storeys"] == {"EG": 2, "OG": 2}
    r = CliRunner().invoke(app, ["plan", str(p), "-q", "--plot", str(tmp_path / "og.png"), "--storey", "OG",
                                 "--database-url", f"sqlite:///{tmp_path / 'none.db'}"])
    assert r.exit_code == 0, r.output
    assert (tmp_path / "og.png").exists()  # one storey: the file as named


def test_an_upper_storey_out_of_the_robots_reach_is_refused_naming_the_storeys(catalog):
    from kbts.errors import KbtsError
    from kbts.pipeline import run_plan
    from motion.robot import load_robot

    doc = _two_storeys(h=0.45, z=4.0)  # the upper storey stands 4 m up, on walls of its own
    doc["walls"] = [w for w in doc["walls"] if w["storey"] == "EG"] + [
        {**w, "start": [x + 6.0 for x in w["start"]], "end": [x + 6.0 for x in w["end"]]}
        for w in doc["walls"] if w["storey"] == "OG"]
    plan = parse_plan(doc)
    check_plan(plan, catalog)
    with pytest.raises(KbtsError) as ei:
        run_plan(plan, catalog, robot=load_robot())
    assert ei.value.code == "unreachable_bricks"
    assert "2 storeys, 'EG', 'OG'" in ei.value.message and "--storey" in ei.value.message


def test_a_storey_laid_on_another_is_laid_as_it_is_alone(catalog):
    """The room example and a copy standing on it (2.4 m up: 32 courses of 75 mm): the upper
    copy's bricks are the room's own, raised by 2.4 m, and built after all of the room's."""
    import copy
    import json
    from pathlib import Path

    import numpy as np

    doc = json.loads((Path(__file__).resolve().parents[2] / "data" / "walls" / "room.json").read_text())
    alone = layout_plan(parse_plan(doc), catalog).bricks
    up = copy.deepcopy(doc)
    for w in up["walls"]:
        w["id"] += "-up"
        w["base_z"] = 2400.0
        for o in w.get("openings", []):
            o["id"] += "-up"
    both = copy.deepcopy(doc)
    both["walls"] += up["walls"]
    plan = parse_plan(both)
    check_plan(plan, catalog)
    t = layout_plan(plan, catalog).bricks
    upper = np.array([w.endswith("-up") for w in t.wall])
    assert len(t) == 2 * len(alone) and upper.sum() == len(alone)
    key = lambda x, y, z, yaw: np.lexsort((np.round(yaw, 6), np.round(z, 6), np.round(y, 6), np.round(x, 6)))  # noqa: E731
    a = key(alone.x, alone.y, alone.z, alone.yaw)
    b = key(t.x[upper], t.y[upper], t.z[upper], t.yaw[upper])
    for col in ("x", "y", "yaw", "along", "across"):
        assert np.allclose(np.asarray(getattr(alone, col))[a], np.asarray(getattr(t, col))[upper][b], atol=1e-9), col
    assert np.allclose(np.asarray(alone.z)[a] + 2.4, np.asarray(t.z)[upper][b], atol=1e-9)
    assert t.seq[~upper].max() < t.seq[upper].min()
    assert overlapping_pairs(t) == 0


def test_a_wall_under_another_keeps_the_whole_courses_below_it(catalog):
    from kbts.storeys import cap_stacked

    doc = _two_storeys(h=1.02, z=1.02)
    doc["walls"][0]["openings"] = [{"id": "D", "kind": "door", "offset": 0.5, "width": 0.9, "sill": 0.0, "head": 0.95}]
    plan = parse_plan(doc)
    # without the levelling-course rule: the whole courses below, the strip warned
    from dataclasses import replace

    bare = replace(catalog, rules={k: r for k, r in catalog.rules.items() if k != "levelling-course"})
    capped, warnings, levelling = cap_stacked(plan, bare)
    assert levelling == []
    assert [round(w.height, 6) for w in capped.walls] == [0.975, 0.975, 1.02, 1.02]  # 13 courses of 75 mm
    assert len(warnings) == 2 and all("0.045 m left to fill" in w for w in warnings)
    assert "'D' for a lintel" in warnings[0] and "lintel" not in warnings[1]
    # with it: the lower walls reach 1.02 m, the last two courses cut to 50 mm; the door's
    # lintel would sit in them, so the door is left open to the top (no lintel), said so
    capped, warnings, levelling = cap_stacked(plan, catalog)
    assert len(warnings) == 1 and "'S-EG'" in warnings[0] and "lintel over opening(s) 'D'" in warnings[0]
    assert [lv.wall for lv in levelling] == ["S-EG", "E-EG"]
    assert all(lv.courses == (13, 14) and abs(lv.unit - 0.05) < 1e-9 for lv in levelling)
    assert [round(w.height, 6) for w in capped.walls] == [1.02] * 4
    assert capped.walls[0].openings[0].head == pytest.approx(1.02) and plan.walls[0].openings[0].head == 0.95
    from kbts.pipeline import run_plan

    check_plan(plan, catalog)
    out = run_plan(plan, catalog)
    assert overlapping_pairs(out.layout.bricks) == 0 and not out.layout.lintels
    assert any("'D'" in w and "no lintel" in w for w in out.layout.warnings)
    capped, warnings, levelling = cap_stacked(parse_plan(_two_storeys(h=1.02, z=1.02)), catalog)
    assert warnings == [] and [lv.wall for lv in levelling] == ["S-EG", "E-EG"]
    same, none, lev = cap_stacked(parse_plan(_two_storeys(h=0.975, z=0.975)), catalog)
    assert none == [] and lev == [] and [w.height for w in same.walls] == [0.975] * 4


def test_choose_levelling_reaches_any_top():
    from hypothesis import given, settings
    from hypothesis import strategies as st

    from kbts.levelling import choose

    @settings(max_examples=200, deadline=None)
    @given(top=st.floats(0.05, 4.0), h=st.floats(0.05, 0.3), bed=st.floats(0.0, 0.015), mn=st.floats(0.01, 0.06))
    def prop(top, h, bed, mn):
        pitch = h + bed
        pick = choose(top, pitch, h, bed, mn)
        n = int(top / pitch + 1e-9)
        strip = top - n * pitch
        if pick is None:  # whole courses, or a wall too low for units of mn cut to its height
            assert strip < 1e-6 or top / (n + 1) - bed < mn + 1e-9
            return
        courses, unit = pick
        assert mn - 1e-9 <= unit <= h + 1e-9 and courses[-1] == n + 1 and courses[0] >= 1
        assert list(courses) == list(range(courses[0], n + 2))
        whole = courses[0] - 1
        # the whole courses and the cut ones (each on its bed joint) end at the top
        assert abs(whole * pitch + len(courses) * (bed + unit) - top) < 1e-9
        if len(courses) > 1:  # the fewest courses cut: one fewer would need units below mn
            k = len(courses) - 1
            assert ((k - 1) * pitch + strip) / k - bed < mn + 1e-9
    prop()


@pytest.mark.parametrize("storey", [2.7, 2.62, 2.51, 2.875])
def test_lower_storey_reaches_the_upper_one_at_any_storey_height(catalog, storey):
    """A house of two storeys of 240 mm block walls (an L, a corner window under the upper
    storey), at storey heights that are not whole courses: the lower walls end on the upper
    storey's base, with no overlapping units, the cut units in the cut list."""
    import numpy as np

    from kbts.importers import read_plan_bytes
    from kbts.pipeline import run_plan
    from tests.kbts.ifc_models import Model

    m = Model()
    for st, z in (("EG", 0.0), ("OG", storey)):
        m.wall(f"S-{st}", (0, 0), (5, 0), storey, [("Ziegel", 0.24)], storey=st, z=z)
        m.wall(f"E-{st}", (5, 0), (5, 4), storey, [("Ziegel", 0.24)], storey=st, z=z)
    res = read_plan_bytes(m.bytes(), "house.ifc", catalog=catalog)
    plan = parse_plan(res.plan)
    check_plan(plan, catalog)
    out = run_plan(plan, catalog)
    t, doc = out.layout.bricks, out.document
    assert overlapping_pairs(t) == 0
    low = np.array([w.endswith("-EG") for w in t.wall])
    top = np.asarray(t.z) + np.asarray(t.height) / 2
    assert abs(float(top[low].max()) - storey) < 1e-6  # reaches the upper storey's base
    assert float(np.min(np.asarray(t.z)[~low] - np.asarray(t.height)[~low] / 2)) >= storey - 1e-9
    lev = doc["masonry"]["levelling"]
    assert sorted(r["wall"] for r in lev) == ["E-EG", "S-EG"]
    assert sum(doc["quantities"]["cuts"]["heights_mm"].values()) == sum(r["units"] for r in lev)
    # every unit of the lower walls is whole height except those of the levelling course(s)
    courses = {r["wall"]: set(r["courses"]) for r in lev}
    cut = np.array([c in courses.get(w, ()) for w, c in zip(t.wall, t.course)])
    h = np.asarray(t.height)
    assert np.allclose(h[low & ~cut], h[~low].max()) and np.all(h[low & cut] < h[~low].max())
    assert all(w["built_height"] == pytest.approx(storey) for w in doc["walls"] if w["storey"] == "EG")
