"""Changing a technology rule changes the simulated robot (issue 21): the simulator runs the
parameters the KBTS resolved from the rules, not defaults of its own."""
from __future__ import annotations

import json
import shutil
from dataclasses import replace

import numpy as np
import pytest

from kbts.catalog import Catalog
from kbts.program import Localize, MortarPass, Pick, Place
from kbts.spec import parse_plan
from motion.cartesian import linear_move
from motion.pickplace import _mortar_poses, cycle_times
from motion.robot import load_robot
from sim.execute import SimOptions, plan_program, run_simulation
from sim.execute.phases.station import pose_matrix
from sim.execute.rig import Rig

APPROACH_HEIGHT = 0.14  # [m] edited (the seed rule says 0.10)
APPROACH_SPEED = 0.05  # [m/s] edited (the seed rule band-descent-at-lift-speed says 0.30)
TOL_HEIGHT = 0.002  # [m] the 25 Hz trace samples the top of the descent (at rest) within ~1 mm
TOL_SPEED = 0.003  # [m/s] finite differences of the 25 Hz trace on the cruise of the descent
TOL_CYCLE = 0.02  # [s] per brick: the sampled trajectory rounds each phase up to whole servo periods
XY_AT_PICK = 0.003  # [m] trace points this close to the slot (x, y) are on the vertical pick line
REST_SPEED = 0.01  # [m/s] slower between two trace frames: at rest (the top of the pick line)
N_BRICKS = 2


def _edited_catalog(tmp_path, data_dir) -> Catalog:
    d = tmp_path / "materials"
    shutil.copytree(data_dir / "materials", d)
    rules = (d / "rules.yaml").read_text()
    # the rules that set them for the garden's brick and mortar: motion-default's height and
    # band-descent-at-lift-speed's speed (over motion-default's by priority)
    assert "      approach_height: 0.10 " in rules and "      approach_speed: 0.30 " in rules
    rules = rules.replace("      approach_height: 0.10 ", f"      approach_height: {APPROACH_HEIGHT} ")
    rules = rules.replace("      approach_speed: 0.30 ", f"      approach_speed: {APPROACH_SPEED} ")
    (d / "rules.yaml").write_text(rules)
    return Catalog.from_seed(d)


def _run(plan, catalog, robot, program=None):
    """The program planned (unless given) and its first bricks simulated with ptp transfers."""
    program = plan_program(plan, catalog, robot).program if program is None else program
    # transfers from rest to rest (ptp): the approach line then spans the whole approach
    # height and the cycle takes the closed-form cycle_times (blended cycles: tests/motion/test_blend.py)
    res = run_simulation(program, robot, SimOptions(drive="keb", max_bricks=N_BRICKS, home=False,
                                                    encoder_offsets=False, range_noise=0.001, trace=True,
                                                    params={"transfer_method": "ptp"}))
    assert res.document["bricks_placed"] == N_BRICKS, res.document["bricks"]
    return program, res


def _pick_line(program, res):
    """(height of the tool's path above the first pick [m], fastest descent speed there [m/s])
    from the trace: the points on the vertical line over the first brick's pallet slot."""
    pick = next(t for t in program.tasks if isinstance(t, Pick))
    tr = res.trace
    col = {c: i for i, c in enumerate(tr["columns"])}
    F = np.array([[f[col[c]] for c in ("t", "tool_x", "tool_y", "tool_z")] for f in tr["frames"]], dtype=float)
    first = np.array([f[col["brick_in_hand"]] == pick.brick for f in tr["frames"]])
    t_grip = F[first, 0].min()
    near = (np.hypot(F[:, 1] - pick.pose[0], F[:, 2] - pick.pose[1]) < XY_AT_PICK) & (F[:, 0] <= t_grip)
    seg = F[near]
    v = -np.diff(seg[:, 3]) / np.diff(seg[:, 0])
    # the line starts at rest at its top, where the transfer ends; the transfer's last stretch may
    # come into the XY radius from above (a near-vertical end in joint space): not the line
    rest = np.flatnonzero(np.abs(v) < REST_SPEED)
    top = seg[rest[0], 3] if len(rest) else seg[:, 3].max()
    height = top - seg[:, 3].min()
    return height, float(v[rest[0]:].max() if len(rest) else v.max())


def _expected_cycles(program, robot) -> np.ndarray:
    """The closed-form durations [s] of the first bricks' cycles with the program's parameters
    (:func:`motion.pickplace.cycle_times`, no simulation) from the planned stop (the run's
    localised one is within a few mm) and the arm's start: what the executed cycles take."""
    places = [t for t in program.tasks if isinstance(t, Place)][:N_BRICKS]
    picks = {t.brick: t for t in program.tasks if isinstance(t, Pick)}
    stop = next(t for t in program.tasks if isinstance(t, Localize))
    T_base = pose_matrix(stop.pose[0], stop.pose[1], 0.0, stop.pose[2]) @ robot.platform.arm_base_matrix
    Tinv, yaw0 = np.linalg.inv(T_base), stop.pose[2]
    arm = robot.arm

    def in_arm(pose):
        p = Tinv @ np.array([*pose[:3], 1.0])
        return arm.brick_tool_pose(p[0], p[1], p[2], pose[3] - yaw0)

    opts = SimOptions(drive="keb", home=False, encoder_offsets=False)
    q0 = Rig.build(program, program, robot, opts).mc.reference("arm").copy()
    pick_T = np.stack([in_arm(picks[p.brick].pose) for p in places])
    place_T = np.stack([in_arm(p.pose) for p in places])
    # what the run executes: the ptp override of _run, the applicator on the station's mount
    mortar = next(t for t in program.tasks if isinstance(t, MortarPass))
    params = replace(places[0].parameters.cycle, transfer_method="ptp", mortar_station=mortar.applicator.station)
    ct = cycle_times(arm, pick_T, place_T, params, start_q=q0, chain=True)
    assert ct.ok.all()
    # cycle_times does not slow a line for the joint limits (its docstring says so): from rest to
    # rest (ptp) at the lines' 0.7 m/s^2 (lines-at-lift-limits) the mortar pass asks theta1 more
    # than its acceleration limit and is slowed; every cycle runs the same pass: as the run builds it
    A, B = _mortar_poses(arm, params)
    lim = replace(params.linear, v=params.mortar_speed)
    mv = linear_move(arm, A, B, lim, method="rmrc", q0=arm.inverse(A), support_dt=params.support_dt, dt=params.dt)
    return ct.duration + (mv.duration - ct.phases["mortar_pass"])


def test_editing_a_rule_changes_the_simulated_cycle_and_path(tmp_path, data_dir, garden_for_robot):
    plan = parse_plan(json.loads((data_dir / "walls" / "garden-wall.json").read_text()))
    robot = load_robot()
    # the seed rules' program: the session's garden planned for the robot (plan_program's own)
    seed_prog, seed = _run(plan, Catalog.from_seed(), robot, garden_for_robot.program)
    edit_prog, edit = _run(plan, _edited_catalog(tmp_path, data_dir), robot)

    # the program carries the edited rule's values, naming the rule
    tp0, tp1 = (p.tasks[-1].parameters.technology for p in (seed_prog, edit_prog))
    assert tp1.approach_height.value == pytest.approx(APPROACH_HEIGHT) and tp1.approach_height.rule == "motion-default"
    assert tp0.approach_height.value == pytest.approx(0.10)
    assert tp1.approach_speed.value == pytest.approx(APPROACH_SPEED)
    assert tp1.approach_speed.rule == tp0.approach_speed.rule == "band-descent-at-lift-speed"

    # the tool path: the vertical line over the pick is as high as the rule says
    h0, v0 = _pick_line(seed_prog, seed)
    h1, v1 = _pick_line(edit_prog, edit)
    assert h0 == pytest.approx(tp0.approach_height.value, abs=TOL_HEIGHT)
    assert h1 == pytest.approx(APPROACH_HEIGHT, abs=TOL_HEIGHT)
    assert h1 - h0 == pytest.approx(APPROACH_HEIGHT - 0.10, abs=2 * TOL_HEIGHT)
    # ... and descends at the rule's (payload-scaled) speed: the edited one cruises at it; the
    # seed's 0.30 m/s is not reached over 0.10 m from rest to rest (ptp), and never exceeded
    assert v0 <= tp0.approach_speed.value + TOL_SPEED and v0 > v1 + 0.05
    assert v1 == pytest.approx(tp1.approach_speed.value, abs=TOL_SPEED)
    assert tp1.approach_speed.value < tp0.approach_speed.value

    # the simulated cycles take what the edited parameters give, and longer than the seed's
    c0, c1 = seed.document["cycle_time_s"]["mean"], edit.document["cycle_time_s"]["mean"]
    e0, e1 = _expected_cycles(seed_prog, robot).mean(), _expected_cycles(edit_prog, robot).mean()
    assert c0 == pytest.approx(e0, abs=TOL_CYCLE) and c1 == pytest.approx(e1, abs=TOL_CYCLE)
    assert c1 - c0 == pytest.approx(e1 - e0, abs=2 * TOL_CYCLE)
    assert c1 - c0 > 1.0  # 2 x 0.14 m at 0.05 m/s instead of 2 x 0.10 m at up to 0.30 m/s: about 4 s more


def test_the_crew_sets_a_lintel_where_the_program_says_after_its_supports(room_for_robot):
    """Room: the program of one lintel's station cut to the bricks it rests on and the lintel:
    the simulation places the supports, then sets the lintel (static geometry of its size)."""
    from dataclasses import replace

    from kbts.program import Drive, Level, SetLintel

    robot = load_robot()
    full = room_for_robot.program
    here = {st: {t.brick for t in full.of_station(st) if isinstance(t, Place)} for st in full.stations}
    lt = min((t for t in full.tasks if isinstance(t, SetLintel) and set(t.supports) <= here[t.station]),
             key=lambda t: len(t.supports))  # all its supports laid at its station
    keep = set(lt.supports)
    tasks = tuple(t for t in full.of_station(lt.station)
                  if isinstance(t, (Drive, Localize, Level)) or t is lt or getattr(t, "brick", None) in keep)
    res = run_simulation(replace(full, tasks=tasks), robot, SimOptions(drive="keb", home=False, encoder_offsets=False,
                                                                        range_noise=0.001))
    doc = res.document
    assert doc["bricks_placed"] == len(keep), doc["bricks"]
    (rec,) = doc["lintels"]
    assert rec["id"] == lt.lintel and rec["set"] is True
    assert rec["time_s"] >= max(b["time_s"] for b in doc["bricks"])
    boxes = np.concatenate([z for _, z in res.sim.batches] + [np.array([z for _, z in res.sim.pool]).reshape(-1, 3)])
    assert np.isclose(boxes, lt.size, atol=1e-9).all(axis=1).sum() == 1  # the lintel's own box, once
