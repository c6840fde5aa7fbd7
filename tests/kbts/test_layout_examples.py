"""Golden counts for the example plans in data/walls, with the hand arithmetic.

UK bricks 215 x 102.5 x 65 mm, 10 mm joints: a brick and its head joint take 225 mm along a
wall, a course 75 mm; a half bat is (215 - 10) / 2 = 102.5 mm. Each example also passes every
rule of ``test_layout_invariants``.
"""
from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent))
from test_layout_invariants import check_all, lay, load_example  # noqa: E402

TOL_POSITION = 1e-6  # 1 um [m]


def counts(layout, wall=None, course=None):
    t = layout.bricks
    sel = np.ones(len(t), bool)
    if wall is not None:
        sel &= t.wall == wall
    if course is not None:
        sel &= t.course == course
    kinds = t.kind_name[sel]
    return {k: int(np.sum(kinds == k)) for k in ("full", "half", "three_quarter", "quarter", "header", "cut")} | \
        {"total": int(sel.sum())}


@pytest.fixture(scope="module")
def garden():
    return lay(load_example("garden-wall.json"))


@pytest.fixture(scope="module")
def room():
    return lay(load_example("room.json"))


@pytest.fixture(scope="module")
def house():
    return lay(load_example("house.json"))


def test_garden_wall(garden):
    plan, layout = garden
    check_all(plan, layout)
    # 4490 mm = 20 * 215 + 19 * 10: 20 full bricks in odd courses, 19 full + 2 halves in even
    # ones; 900 mm / 75 mm = 12 courses: 6 * 20 + 6 * 19 = 234 full, 6 * 2 = 12 halves.
    assert counts(layout) == {"full": 234, "half": 12, "three_quarter": 0, "quarter": 0, "header": 0, "cut": 0,
                              "total": 246}
    assert counts(layout, course=1)["full"] == 20
    assert counts(layout, course=2) | {} == {"full": 19, "half": 2, "three_quarter": 0, "quarter": 0, "header": 0,
                                             "cut": 0, "total": 21}
    assert layout.built_height == {"W1": pytest.approx(0.9)}
    doc = layout.to_json()
    first = doc["bricks"][0]
    # the example brick: centre 107.5 mm along, z = 10 mm bed + 65 / 2 mm
    assert first["id"] == "W1-c01-001" and first["kind"] == "full" and first["seq"] == 0
    assert first["x"] == pytest.approx(0.1075, abs=TOL_POSITION)
    assert first["y"] == pytest.approx(0.0, abs=TOL_POSITION)
    assert first["z"] == pytest.approx(0.0425, abs=TOL_POSITION)
    assert first["supports"] == []
    assert doc["quantities"]["bricks"]["uk-215x102.5x65"]["total"] == 246
    # mortar: per brick (l + j) * w * (h + bed) - l * w * h = 0.225*0.1025*0.075 - 0.215*0.1025*0.065
    # = 2.9725e-4 m^3; per half bat (0.1125*0.1025*0.075 - 0.1025*0.1025*0.065) = 1.8193e-4 m^3
    mortar = 234 * (0.225 * 0.1025 * 0.075 - 0.215 * 0.1025 * 0.065) + 12 * (
        0.1125 * 0.1025 * 0.075 - 0.1025 * 0.1025 * 0.065)
    assert doc["quantities"]["mortar_m3"] == pytest.approx(mortar, abs=1e-6)  # 0.0717 m^3


def test_room(room):
    plan, layout = room
    check_all(plan, layout)
    # Outside 4490 x 3365 mm (centre lines 4387.5 x 3262.5, walls 102.5 thick), 32 courses.
    # S and N pass through both corners in odd courses: 4490 = 20 bricks; in even courses they
    # stop 10 mm short of E and W: 4490 - 2 * (102.5 + 10) = 4265 = 19 * 225 - 10: 19 bricks.
    # E and W the other way round: 15 (3365 = 15 * 225 - 10) in even, 14 in odd courses.
    # Every course: 20 + 20 + 14 + 14 = 19 + 19 + 15 + 15 = 68; 32 * 68 = 2176 without openings.
    # D1 in S (910 = 4 * 225 + 10 wide, on the bond), courses 1-28: odd courses lose 4 whole
    # bricks, even ones lose 3 and cut 2 halves at the jambs: -14 * 4 - 14 * 3 = -98; course 29
    # holds its 1200 mm lintel (145 mm bearing each side): 4 positions go, the 2 bricks beside it
    # are cut to 60 mm: -4.
    # N1 in E (1135 = 5 * 225 + 10), courses 13-28: E's even (through) courses lose 5, its odd
    # ones 4 plus 2 halves: -8 * 5 - 8 * 4 = -72; its 1500 lintel (bearing 262.5 / 102.5) in odd
    # course 29 displaces 6 bricks and cuts 1 to 55 mm: -6.  N2 in N likewise: -72 and -6.
    # Total 2176 - 102 - 78 - 78 = 1918; halves 28 + 16 + 16 = 60; cuts 2 + 1 + 1 = 4.
    # Issue 15: E's course 12, the sill course under N1, had a joint 5 mm from each reveal (the
    # jamb bricks of course 13 lapped it by 5 mm); it keeps the EN 1996-1-1 lap (40 mm) now, with
    # a three-quarter bat on each side of both joints and a half between: 4 full bricks become
    # 4 three-quarter bats and 2 halves (+2 pieces).
    assert counts(layout) == {"full": 1850, "half": 62, "three_quarter": 4, "quarter": 0, "header": 0, "cut": 4,
                              "total": 1920}
    for k in (1, 30, 31, 32):
        assert counts(layout, course=k)["total"] == 68 - (4 if k == 1 else 0)
    bearings = {lt.opening: (round(lt.s0, 6), round(lt.s1, 6), lt.type) for lt in layout.lintels}
    assert bearings["D1"][2] == "uk-pc-100x65-1200"
    assert bearings["N1"][2] == bearings["N2"][2] == "uk-pc-100x65-1500"
    lint = {lt.opening: lt for lt in layout.lintels}
    assert lint["D1"].bearing == pytest.approx(0.145)
    assert all(lt.bearing >= 0.1 - 1e-9 for lt in layout.lintels)  # min bearing 100 mm
    assert all(lt.course == 29 for lt in layout.lintels)  # (2100 - 10) / 75 = 27.9 -> slot 29
    assert counts(layout, "S", 29) == {"full": 14, "half": 0, "three_quarter": 0, "quarter": 0, "header": 0,
                                       "cut": 2, "total": 16}
    # the gauge rod puts the sills (900 mm, 12 courses of 10 mm joints) and heads (2100 mm, 17 more of
    # 9.41 mm; 2110 mm before) on course lines; the 3 courses above the lintels then reach 2396 mm
    # at the range's 12 mm joints (32 courses * 75 mm = 2400 mm before)
    assert [o["built_head"] for o in layout.masonry["openings"]] == pytest.approx([2.1] * 3, abs=1e-6)
    assert list(layout.built_height.values()) == pytest.approx([2.396] * 4, abs=1e-6)


def test_house(house):
    plan, layout = house
    check_all(plan, layout)
    t = layout.bricks
    # Hand estimate of the brickwork, in whole-brick equivalents (1 / (0.225 * 0.075) = 59.26 per m2):
    # centre lines 2 * 12.4875 + 2 * 8.8875 + 12.4875 + 4 * 4.44375 + 4.10625 = 77.119 m; per course
    # corners take 2 joints (4 * 0.02 m), a T about t/2 + 1.5 j (8 * 0.066 m), a crossing t + 2 j on
    # average (2 * 0.1225 m): 76.26 m per course, 2.7 m high: 205.9 m2. Openings with their
    # joints: 8 windows 1.145 * 1.2 + lintel course 1.51 * 0.075 (11.9 m2), 2 doors 1.145 * 2.1
    # + 0.113 (5.0 m2), 6 inner doors 0.92 * 2.1 + 1.21 * 0.075 (12.1 m2): 176.9 m2 net, 10483 bricks.
    equivalents = float(np.sum(t.along + 0.010) / 0.225)
    assert equivalents == pytest.approx(10483, rel=0.015)
    assert len(t) >= 10_000
    # lintels: 8 windows and 2 outer doors of 1135 mm need 1500 mm (1200 spans only 1000); the 6
    # inner doors of 910 mm take 1200 mm
    assert layout.quantities["lintels"] == {"uk-pc-100x65-1500": 10, "uk-pc-100x65-1200": 6}
    # wall S by hand: 12590 mm outside = 56 bricks in odd (through) courses, 55 in even ones; the
    # T-junctions of C1 and C2 sit on its joints, so their gaps in even courses leave two
    # three-quarter bats each and no change in count. Odd courses 1-11 lose 5 to the door (51),
    # 13-27 another 2 * 5 to the windows (41), 31-35 none (56); even courses lose 4 to the door
    # 2-12 (51), 12 in 14-28 (43), none in 30-36 (55): 6*51 + 8*41 + 3*56 + 6*51 + 8*43 + 4*55 = 1672.
    # At 12.49 m S is longer than the 12 m of rule movement-joints-clay: its movement joint, on a
    # perpend of the odd courses, splits a brick of each even course into two halves (+18): 1690.
    s_counts = {k: counts(layout, "S", k)["total"] for k in range(1, 37)}
    assert sum(v for k, v in s_counts.items() if k != 29) == 1690
    assert s_counts[1] == 51 and s_counts[13] == 41 and s_counts[31] == 56
    assert s_counts[2] == 52 and s_counts[14] == 44 and s_counts[30] == 56
    assert [m["walls"] for m in layout.masonry["movement_joints"]] == [["S"], ["N"], ["SPINE"]]
    # course 29 holds the three 1500 mm lintels: each with its joints (1.52 m = 6.76 modules)
    # displaces 6 bricks: 56 - 18 = 38
    assert s_counts[29] == 38
    assert counts(layout, "S")["three_quarter"] == 4 * 18
    # regression values of the whole house (the hand checks above bound them)
    # 10885 before issue 15: repairs now leave fewer pieces, standard bats rather than cuts, and
    # sill courses keep the EN 1996-1-1 lap from the reveals above them; 10879 before the movement
    # joints of S, N and SPINE were laid (18 halves each)
    assert counts(layout)["total"] == 10933
    assert list(layout.built_height.values()) == pytest.approx([2.7] * 10)  # 36 courses * 75 mm


def test_rounding_noise_in_the_input_does_not_change_the_layout(house):
    """A plan read back from CAD differs by ~1e-15 m: the layout must not notice."""
    plan, layout = house
    doc = load_example("house.json")
    for i, w in enumerate(doc["walls"]):
        eps = 1e-9 * (1 if i % 2 else -1)  # [mm] -> 1e-12 m
        w["start"] = [c + eps for c in w["start"]]
        w["end"] = [c - eps for c in w["end"]]
    _, noisy = lay(doc)
    assert counts(noisy) == counts(layout)
    assert np.allclose(np.sort(noisy.bricks.x), np.sort(layout.bricks.x), atol=TOL_POSITION)
