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
