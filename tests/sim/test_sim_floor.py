"""The simulation on an upper storey's floor (kbts.site_floor): the robot stands on the floor's
level in the MuJoCo scene and places its bricks there as on the ground."""
from __future__ import annotations

import pytest

from kbts.catalog import Catalog
from kbts.pipeline import run_plan
from kbts.spec import check_plan, parse_plan
from motion.robot import load_robot
from sim.execute import SimOptions, run_simulation

FLOOR_Z = 3.0  # [m]
TOL_PLACE = 0.01  # [m] a placed brick's error, well above the 2 mm goal's p95 for two bricks


def test_bricks_are_placed_from_a_robot_standing_on_the_floor():
    catalog, robot = Catalog.from_seed(), load_robot()
    doc = {"units": "m", "defaults": {"brick": "uk-215x102.5x65", "mortar": "m4", "thickness": 0.1025},
           "site": {"floor": {"z": FLOOR_Z, "outline": [[-3.0, -3.0], [4.0, -3.0], [4.0, 3.0], [-3.0, 3.0]]},
                    "reflectors": [[-2.8, -2.8, FLOOR_Z + 1.2], [3.8, -2.8, FLOOR_Z + 1.2], [0.5, 2.8, FLOOR_Z + 1.2]]},
           "walls": [{"id": "W1", "start": [0.0, 0.0], "end": [0.9, 0.0], "base_z": FLOOR_Z, "height": 0.15}]}
    plan = parse_plan(doc)
    check_plan(plan, catalog)
    out = run_plan(plan, catalog, robot, site_options={"collisions": "off", "optimise_repairs": 0})
    assert out.program.site.floor_z == pytest.approx(FLOOR_Z)
    res = run_simulation(out.program, robot, SimOptions(max_bricks=2, home=False))
    placed = res.document["bricks"]
    assert len(placed) == 2
    for b in placed:
        assert b["error_mm"] < TOL_PLACE * 1e3
