"""The vehicle on the floor its walls stand on (kbts.site_floor): an upper storey's walls are
planned with the vehicle's wheels, arm base, laser and pallets at that floor's level, inside its
outline; bad floor values are refused naming the field."""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
import shapely

from kbts.catalog import Catalog
from kbts.errors import PlanError
from kbts.pipeline import run_plan
from kbts.spec import check_plan, parse_plan
from motion.robot import load_robot

BRICK = "uk-215x102.5x65"
REAL = Path(__file__).resolve().parents[2].parent / "shared" / "realworld" / "cad"
TOL_Z = 1e-6  # [m]
# (stops "fewest": no split for robot time weighed, tests/kbts/test_station_time.py's; these check floors)
FAST = {"reflectors": "off", "collisions": "off", "optimise_repairs": 0, "bound_seconds": 1.0, "stops": "fewest"}


@pytest.fixture(scope="module")
def catalog() -> Catalog:
    return Catalog.from_seed()


@pytest.fixture(scope="module")
def robot():
    return load_robot()


def _plan(z: float = 3.0, floor: dict | None = None, height: float = 0.45) -> dict:
    doc = {"units": "m", "defaults": {"brick": BRICK, "mortar": "m4", "thickness": 0.1025, "bond": "stretcher"},
           "walls": [{"id": "W1", "start": [0.0, 0.0], "end": [1.8, 0.0], "base_z": z, "height": height}]}
    if floor is not None:
        doc["site"] = {"floor": floor}
    return doc


OUTLINE = [[-3.0, -3.0], [4.0, -3.0], [4.0, 3.0], [-3.0, 3.0]]


def _run(doc, catalog, robot, **site):
    plan = parse_plan(doc)
    check_plan(plan, catalog)
    return run_plan(plan, catalog, robot, site_options={**FAST, **site})


def _room(z: float) -> dict:
    """A room of four low walls, 4.4 x 3.8 m, on a floor at ``z`` [m] (no site.floor)."""
    pts = [(0.0, 0.0), (4.4, 0.0), (4.4, 3.8), (0.0, 3.8)]
    doc = _plan(z, None, height=0.225)
    doc["walls"] = [{"id": f"W{k + 1}", "start": list(pts[k]), "end": list(pts[(k + 1) % 4]), "base_z": z,
                     "height": 0.225} for k in range(4)]
    return doc


@pytest.mark.parametrize("given", [True, False])
def test_walls_on_an_elevated_floor_plan_with_the_vehicle_on_it(catalog, robot, given):
    # old code: the arm stood on the ground, 3 m below the bricks (unreachable_bricks); site.floor unknown
    out = _run(_plan(3.0, {"z": 3.0, "outline": OUTLINE}) if given else _room(3.0), catalog, robot)
    floor = "plan" if given else "walls"
    doc = out.document
    assert abs(doc["floor"]["z"] - 3.0) < TOL_Z
    assert doc["floor"]["source"] == floor
    assert doc["stations"] and len(doc["bricks"]) > 0
    picks = [t for t in doc["program"] if t["task"] == "pick"]
    assert picks and min(t["pose"][2] for t in picks) > 3.0  # the pallets stand on the floor
    # every stop's footprint inside the floor's outline: the vehicle never leaves the slab
    outline = shapely.Polygon(doc["floor"]["outline"]).buffer(1e-6)
    L, W = robot.platform.length, robot.platform.width
    for st in doc["stations"]:
        c, s = math.cos(st["yaw"]), math.sin(st["yaw"])
        corners = [(st["x"] + c * dx - s * dy, st["y"] + s * dx + c * dy)
                   for dx, dy in ((L / 2, W / 2), (-L / 2, W / 2), (-L / 2, -W / 2), (L / 2, -W / 2))]
        assert outline.contains(shapely.Polygon(corners))


def test_the_program_cycles_stand_on_the_floor(catalog, robot):
    from kbts.program_trajectories import program_cycles

    out = _run(_plan(3.0, {"z": 3.0, "outline": OUTLINE}), catalog, robot)
    cycles, warnings = program_cycles(out.document, robot, max_cycles=3)
    assert len(cycles) == 3 and not warnings  # each brick reached from its stop on the floor


@pytest.mark.parametrize("floor, path", [
    ({"z": "3000"}, "site.floor.z"),
    ({"z": float("nan")}, "site.floor.z"),
    ({"z": 3.5}, "site.floor.z"),  # above the walls' base: they cannot stand on it
    ({"z": 3.0, "outline": [[0, 0], [1, 1], [1, 0], [0, 1]]}, "site.floor.outline"),  # edges cross
    ({"z": 3.0, "outline": [[5.0, 5.0], [9.0, 5.0], [9.0, 9.0]]}, "site.floor.outline"),  # wall off the slab
    ({"z": 3.0, "outline": [[0, 0], [1, 0]]}, "site.floor.outline"),
    ({"z": 3.0, "level": 2}, "site.floor.level"),
    ({"outline": OUTLINE}, "site.floor.z"),
])
def test_bad_floor_values_are_refused_naming_the_field(floor, path):
    with pytest.raises(PlanError) as ei:
        parse_plan(_plan(3.0, floor))
    assert ei.value.path is not None and ei.value.path.startswith(path)


def test_bricks_beyond_reach_are_refused_by_default_and_left_to_the_crew_on_request(catalog, robot):
    # a wall taller than the arm reaches from the ground: its top courses refused, naming them
    doc = _plan(0.0, None, height=4.2)
    doc["walls"][0]["end"] = [0.9, 0.0]
    with pytest.raises(Exception) as ei:
        _run(doc, catalog, robot)
    assert getattr(ei.value, "code", "") == "unreachable_bricks" and "unreachable=crew" in str(ei.value)
    out = _run(doc, catalog, robot, unreachable="crew")
    crew = out.document["unreachable_bricks"]
    assert crew and all(c["why"] for c in crew)
    ids = {c["brick"] for c in crew}
    placed = {t["brick"] for t in out.document["program"] if t["task"] == "place"}
    assert placed and not (placed & ids)
    assert placed | ids == {b["id"] for b in out.document["bricks"]}  # every brick: the robot's or the crew's
    z = {b["id"]: b["z"] for b in out.document["bricks"]}
    assert min(z[i] for i in ids) > max(z[i] for i in placed) - 0.1  # the top is the crew's
    assert any("for the crew" in w for w in out.document["warnings"])


@pytest.mark.slow
@pytest.mark.skipif(not (REAL / "webifc_AC20-FZK-Haus.ifc").exists(), reason="real CAD files absent")
def test_fzk_haus_upper_storey_plans_with_the_vehicle_on_its_slab(catalog, robot):
    # old code: "joint_limit (height +2.78 m above the arm base)": the vehicle on the site's ground
    from kbts.importers import read_plan_file

    res = read_plan_file(REAL / "webifc_AC20-FZK-Haus.ifc", catalog=catalog, storeys=["Dachgeschoss"])
    floor = res.plan["site"]["floor"]
    assert abs(floor["z"] - 2.7) < 0.01 and len(floor["outline"]) >= 4  # the slab under the attic
    assert any(o["id"].startswith("slab-opening") for o in res.plan["site"]["obstacles"])  # the stairwell
    plan = parse_plan(res.plan)
    check_plan(plan, catalog)
    out = run_plan(plan, catalog, robot, site_options={**FAST, "unreachable": "crew", "optimise_seconds": 0.0})
    doc = out.document
    assert doc["stations"] and abs(doc["floor"]["z"] - 2.7) < 0.01
    # only the bricks beside the stairwell (no floor to stand on) are the crew's
    crew = {c["brick"] for c in doc["unreachable_bricks"]}
    assert 0 < len(crew) < 0.2 * len(doc["bricks"])
    hole = shapely.Polygon(next(o["polygon"] for o in res.plan["site"]["obstacles"]
                                if o["id"].startswith("slab-opening")))
    xy = np.array([(b["x"], b["y"]) for b in doc["bricks"] if b["id"] in crew])
    assert np.all(shapely.distance(hole, shapely.points(xy)) < 1.0)  # all along the stairwell's edge
