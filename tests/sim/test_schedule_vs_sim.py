"""The site schedule's brick cycles (kbts.site_schedule) against the simulation of the same
bricks: the robot hours a site plan projects are the cycles the simulator lays."""
from __future__ import annotations

import json

import numpy as np
import pytest

from kbts.catalog import Catalog
from kbts.site_schedule import plan_schedule, station_cycles
from kbts.spec import parse_plan
from motion.robot import load_robot
from sim.run import SimOptions, run_simulation

# the schedule times blended cycles from closed-form stop-at-every-phase durations scaled by a
# blend calibration on cycles chained as the executor chains them; against the executed cycles
# (controller spans) it holds to a per cent or two (it was 4 % off on the second brick while the
# calibration stopped at each retract's top and ran the first cycle from home)
TOL_CYCLE = 0.02
# ... over a run of cycles; one cycle's own estimate scatters more (its legs' blend ratios differ
# from the calibration's mean): over all 246 garden bricks of a full run, |est - sim| / sim has
# median 1.3 %, p90 3.6 %, max 6.2 % (the means 11.07 / 11.03 s; main before the mortar pass could
# run against its mount: median 2.3 %, p90 5.4 %, the means 12.09 / 11.91 s)
TOL_BRICK = 0.03


@pytest.fixture(scope="module")
def garden(data_dir, garden_for_robot):
    """(plan, catalog, robot, PlanOutput): the output is the session's
    garden_for_robot (tests/conftest.py: run_plan for the default robot, once per test process),
    the same as ``plan_program``."""
    plan = parse_plan(json.loads((data_dir / "walls" / "garden-wall.json").read_text()))
    catalog, robot = Catalog.from_seed(), load_robot()
    return plan, catalog, robot, garden_for_robot


def test_schedule_cycles_match_the_simulated_cycles(garden):
    plan, catalog, robot, out = garden
    n = 4
    doc = run_simulation(out.program, robot, SimOptions(max_bricks=n, home=False, encoder_offsets=False)).document
    sim = np.array([b["cycle_time_s"] for b in doc["bricks"]])
    assert len(sim) == n and all(b["placed"] for b in doc["bricks"])
    durations, timed, phases = station_cycles(plan, out.layout, out.site, robot, catalog)
    assert timed[0][:n].all()
    est = durations[0][:n]
    # the first brick's return starts wherever the set-up left the arm, and the run's last brick
    # (max_bricks) retracts on its own where the plan's next brick would chain it: compare the others
    assert np.sum(est[1:n - 1]) == pytest.approx(np.sum(sim[1:n - 1]), rel=TOL_CYCLE), (est, sim)
    assert np.allclose(est[1:n - 1], sim[1:n - 1], rtol=TOL_BRICK), (est, sim)
    assert set(phases) >= {"return", "transfer", "mortar_pass", "transfer_place", "placement"}


def test_the_plans_schedule_uses_the_rules_and_the_defaults_say_so(garden):
    plan, catalog, robot, out = garden
    sch = out.site.schedule
    assert sch["cycle_parameters"] == "technology rules"
    n = sum(len(st.bricks) for st in out.site.stations)
    assert sch["brick_cycle_hours"] * 3600 == pytest.approx(sch["cycle_s_mean"] * n, rel=1e-9)
    # the rules' blended cycle is faster than CycleParams' defaults, which stop at every phase end
    plain = plan_schedule(plan, out.layout, out.site, robot, out.site.options)
    assert plain["cycle_parameters"] == "defaults (no catalogue)"
    assert plain["cycle_s_mean"] > sch["cycle_s_mean"] + 1.0
