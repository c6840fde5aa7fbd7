"""Issue 15: the leaves of a cavity wall set out to one gauge rod (kbts.gauge_tied), so that
their bed joints meet at tie levels up the whole wall, every joint within the mortar's range."""
from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent))
from test_layout_invariants import check_no_overlap, lay  # noqa: E402

BRICK, CMU = "us-modular-194x92x57", "us-cmu-397x194x194"


def us_cavity(height=3100, openings=()):
    """The duplex's brick-on-block wall (mm): a 57 mm brick leaf (9.5 mm joints, 66.7 mm
    courses) tied to a 194 mm block leaf (203.2 mm courses) across a 75 mm cavity."""
    ops = [dict(o) for o in openings]
    return {"units": "mm", "defaults": {"mortar": "us-type-n", "bond": "stretcher", "bed_joint": 9.5,
                                        "head_joint": 9.5},
            "walls": [{"id": "A", "start": [0, 0], "end": [6000, 0], "height": height, "brick": CMU,
                       "thickness": 194, "mortar": "us-type-s", "openings": ops, "ties": {"to": "B"}},
                      {"id": "B", "start": [0, 194 / 2 + 75 + 92 / 2], "end": [6000, 194 / 2 + 75 + 92 / 2],
                       "height": height, "brick": BRICK, "thickness": 92, "openings": [dict(o) for o in ops]}]}


def _joints(layout, wall):
    """Bed-joint centres (site z) between the courses of ``wall`` and the joints' thicknesses [m]."""
    t = layout.bricks
    sel = t.wall == wall
    tops = np.unique(np.round(t.z[sel] + t.height[sel] / 2, 6))
    bots = np.unique(np.round(t.z[sel] - t.height[sel] / 2, 6))
    out = []
    for z in tops:
        up = bots[(bots >= z - 1e-6) & (bots <= z + 0.02)]
        if len(up):
            out.append(((z + up[0]) / 2, up[0] - z))
    first = bots.min() - 0.0  # the first bed joint's underside is the base
    return np.array(out), first


@pytest.mark.parametrize("openings", [(), ({"id": "W1", "kind": "window", "offset": 1500, "width": 1200,
                                            "sill": 900, "head": 2100},)])
def test_brick_on_block_leaves_share_one_gauge_up_the_wall(openings):
    # before: the leaves set out on their own rods drifted (3 brick courses 199.8 mm against a
    # block's 201.7 mm), their joints met up to 1.41 m only: no ties above, warned
    plan, layout = lay(us_cavity(openings=openings))
    check_no_overlap(plan, layout)
    assert not [w for w in layout.warnings if "wall ties" in w]
    ja, _ = _joints(layout, "A")
    jb, _ = _joints(layout, "B")
    # every block joint at a brick joint (within the rule's 10 mm; here within 2.5 mm)
    d = np.min(np.abs(ja[:, 0][:, None] - jb[:, 0][None, :]), axis=1)
    assert np.all(d <= 0.0025)
    # every bed joint within the catalogue's masonry-gauge range, 8 to 12 mm
    for j in (ja, jb):
        assert np.all(j[:, 1] >= 0.008 - 1e-6) and np.all(j[:, 1] <= 0.012 + 1e-6)
    # tie rows up the whole wall, no more than the rule's 450 mm apart
    zs = sorted({round(t.z, 4) for t in layout.ties})
    assert zs[-1] > 3.1 - 0.45 and np.max(np.diff(zs)) <= 0.450 + 1e-6
    rep = layout.masonry["wall_ties"][0]
    assert "max_vertical_gap_m" not in rep
    (g,) = [g for g in layout.masonry["gauge"] if g.get("tied_to")]
    assert g["walls"] == ["B"] and g["tied_to"] == ["A"] and g["courses_per_course"] == 3


def test_tie_note_says_the_leaves_share_one_rod():
    """With the common gauge applied the report's note says so (the rod, its courses per course
    and joints); before it read "the leaves' courses differ ...: ties only where their bed joints
    lie within 10 mm of each other", as if each leaf kept its own rod."""
    plan, layout = lay(us_cavity())
    (g,) = [g for g in layout.masonry["gauge"] if g.get("tied_to")]
    note = layout.masonry["wall_ties"][0]["note"]
    assert "one gauge rod" in note and "own gauge rod" not in note and "ties only where" not in note
    assert "3 courses of B per course of A" in note and "rule masonry-gauge" in note
    assert f"{g['bed_joint_min_mm']:g}" in note
    assert f"ties at {layout.masonry['wall_ties'][0]['levels']} levels" in note


def test_leaves_of_one_unit_keep_their_rod():
    """Two brick leaves (75 mm courses both): one rod already, nothing reported as tied gauge."""
    doc = {"units": "mm", "defaults": {"brick": "uk-215x102.5x65", "mortar": "m4", "thickness": 102.5},
           "walls": [{"id": "A", "start": [0, 0], "end": [3000, 0], "height": 1200, "ties": {"to": "B"}},
                     {"id": "B", "start": [0, 177.5], "end": [3000, 177.5], "height": 1200}]}
    plan, layout = lay(doc)
    assert not [g for g in layout.masonry.get("gauge", []) if g.get("tied_to")]
    assert len(layout.ties) == 15


# The duplex's brick-on-block ties up to the top: tests/kbts/test_real_cad.py
# (test_duplex_brick_on_block_ties_reach_the_top), which lays the duplex once for all its checks.
