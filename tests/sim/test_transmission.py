"""The arm's compliant transmissions (sim/transmission.py): backlash shows as a reversal error
of the configured size, stiffness as the deflection under a known load, the encoders see the
motor side; a description's bad transmission is refused naming the field."""
from __future__ import annotations

import copy

import numpy as np
import pytest

from motion.control import MotionController, control_spec_from_robot
from motion.robot import load_robot, parse_robot
from sim.errors import ModelBuildError
from sim.model import Scene, build_model
from sim.plant import MujocoPlant
from sim.transmission import transmissions

LOAD = {"theta1": 200.0, "d3": 2000.0}  # [N m | N] external load on the link side, both ways
TOL_LOST_MOTION = 0.05  # [-] of the configured backlash
TOL_STIFFNESS = 0.05  # [-] relative


@pytest.fixture(scope="module")
def robot():
    return load_robot()


def _rig(robot):
    spec = control_spec_from_robot(robot)
    sim = build_model(robot, Scene())
    plant = MujocoPlant(sim, spec, drive="keb", encoder_offsets=False)
    return sim, plant, MotionController(spec, plant)


def _deflection(sim, i: int) -> float:
    """Link minus motor coordinate of axis i [rad | m]."""
    q = sim.data.qpos
    return float(sim.P_link[i] @ q - sim.P[i] @ q)


@pytest.mark.parametrize("axis", ["theta1", "d3"])
def test_backlash_is_a_reversal_error_of_the_configured_size(robot, axis):
    """Load the link side one way, then the other, with the drives holding the motor (a lost
    motion measurement): the link's travel is the backlash plus the two spring deflections."""
    tr = transmissions(robot)[axis]
    sim, plant, mc = _rig(robot)
    i = sim.axis_names.index(axis)
    F = LOAD[axis]
    d = sim.data
    defl = []
    for sign in (1.0, -1.0):
        d.qfrc_applied[:] = sign * F * sim.hold_V[i]
        mc.run(1.5)
        defl.append(_deflection(sim, i))
    d.qfrc_applied[:] = 0.0
    lost = defl[0] - defl[1] - 2.0 * F / tr.stiffness
    assert abs(lost - tr.backlash) < TOL_LOST_MOTION * tr.backlash, (defl, lost, tr.backlash)
    # the encoder reads the motor, which the controller holds: the reversal is not in it
    enc = plant.read_all_encoders()[i]
    assert abs(enc - mc.reference("arm")[i]) < 0.1 * tr.backlash + 2 * plant.encoders.res[i]


def test_stiffness_is_the_deflection_under_load(robot):
    tr = transmissions(robot)["theta1"]
    sim, plant, mc = _rig(robot)
    i = sim.axis_names.index("theta1")
    d = sim.data
    out = []
    for F in (300.0, 600.0):
        d.qfrc_applied[:] = F * sim.hold_V[i]
        mc.run(1.5)
        out.append(_deflection(sim, i))
    k = 300.0 / (out[1] - out[0])
    assert abs(k / tr.stiffness - 1.0) < TOL_STIFFNESS, (k, tr.stiffness)


def test_bad_transmission_is_refused_naming_the_field(robot):
    doc = copy.deepcopy(robot.raw)
    doc["arm"]["joints"][2]["transmission"]["backlash"] = -1e-6
    with pytest.raises(ModelBuildError) as ei:
        build_model(parse_robot(doc), Scene())
    assert ei.value.path == "arm.joints[2].transmission.backlash"
    doc = copy.deepcopy(robot.raw)
    doc["arm"]["joints"][1]["transmission"]["stiffness"] = 1e12  # rings faster than the step
    with pytest.raises(ModelBuildError) as ei:
        build_model(parse_robot(doc), Scene())
    assert ei.value.path == "arm.joints[1].transmission.stiffness"


def test_rigid_description_still_builds(robot):
    """Without transmissions the axes are rigid, as before (the drive on the link joint)."""
    doc = copy.deepcopy(robot.raw)
    for j in doc["arm"]["joints"]:
        j.pop("transmission", None)
    sim, plant, mc = _rig(parse_robot(doc))
    assert not sim.transmissions and len(sim.motor_qpos) == 0
    q0 = plant.true_positions()[:5].copy()
    mc.run(0.5)
    np.testing.assert_allclose(plant.true_positions()[:5], q0, atol=1e-4)


SWEEP_SCALE = 2.0  # [-] joint and linear acceleration / jerk limits x this
MIN_PATH_GROWTH = 3.0  # [-] the harder trapezoid run's path error over the default run's
# [-] bricks of the sweep's run: the worst path error over the station's first cycles, so that
# the claim does not rest on the few bricks the station's laying order happens to put first (on
# the garden: the first brick alone x1.75 since the order clears the swings over built courses;
# three: x3.3 at the stops of before, x2.6 at the stops the rule station-shortest-cycles sets;
# five: x5.3). The run is the short wall's (tests/plans.py, 3 bricks a course, 2 courses: five
# bricks reach the second course, swung over the first): x10.2 (0.067 -> 0.672 mm), planned for
# the scaled robots in under a second each where the garden's plan took ~5 s of CPU each; the
# garden's sweep is benchmarks/bench_paper.py's
SWEEP_BRICKS = 5


def test_harder_moves_leave_the_structure_ringing(robot, monkeypatch):
    """The paper: "small accelerations, or the structure vibrates". With the compliant arm a
    trapezoid at twice the accelerations leaves a path error several times the default rules'
    (S-curve, description limits), which stay within the paper's 1 mm / 0.2 mm."""
    from pathlib import Path

    from kbts.spec import parse_plan
    from tests.plans import short_wall

    root = Path(__file__).resolve().parents[2]
    monkeypatch.syspath_prepend(str(root / "benchmarks"))
    import bench_paper  # the sweep's own run: scaled robot and linear limits

    monkeypatch.setattr(bench_paper, "BRICKS", SWEEP_BRICKS)
    plan = parse_plan(short_wall("short wall", 665))
    soft = bench_paper.run(robot, plan, 1.0, "scurve")
    hard = bench_paper.run(robot, plan, SWEEP_SCALE, "trapezoid")
    assert soft["placed"] == hard["placed"] == SWEEP_BRICKS, (soft, hard)
    assert soft["path"] < 1.0 and soft["arm_max"] < 0.2, soft
    assert hard["path"] > MIN_PATH_GROWTH * soft["path"], (soft, hard)
