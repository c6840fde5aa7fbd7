"""A station's set-up: park on the local floor, localise from the laser ranges (the program's
number of sweeps stacked into one fit), fine positioning, level from the inclinometers, and
localise again; the result is the estimated arm base pose the bricks are placed from.

Where the robot description allows it (``leveling.arm_moves_while_levelling``), the arm moves
towards its first pick while the jacks make their first pass (issue 18, item 2): to
:func:`premove_lift` above the top of the first pick's clearance band, as the pose estimate before
levelling puts it (the brick cycle's return then only corrects the last centimetres). The arm
moving shakes the deck, so levelling is finished only with the arm at rest: the last pass starts
once the arm has been at rest for ``ARM_SETTLE`` (counted from the end of its move: an arm that
stopped during the first pass does not wait again), and its inclinometer reading is the one the
deck is levelled to; that is the description's rule, and the only physical one.

The arm pre-moves when that gains time (:func:`premove_gain`): the first pass hides up to its
duration of the move, and the pre-move costs the part of ``ARM_SETTLE`` the pass does not hide
and a stop :func:`premove_lift` above the band (the first cycle's return then starts from rest there,
the short drop's rest-to-rest time, instead of blending the whole return into the pick line).
This replaces a fixed 1 s threshold on the hidden time, an estimate of the same cost with no
physical reason of its own. On the garden's floor (first pass ~0.6 s, levelling 0.76 s) the
arm still waits: the overlap measured 2.48 s levelling + 0.42 s return against 0.76 + 2.10 s,
0.04 s slower.
``ex.report.stop_offsets[station]["arm_premove_s"]`` records the time the pre-move took."""
from __future__ import annotations

import math

import numpy as np

from kbts.program import Level, Localize, Pick
from motion.cartesian import stopping_distance
from motion.cycle_estimate import brick_joints, leg_times
from motion.errors import WallbuilderError
from motion.pickplace import tool_target
from motion.leveling import LevelingError, LevelingGeometry, level_strokes
from motion.localization import LaserScan, LocalizationError, localize
from motion.stop_time import FLOOR_SETTLE, LEVEL_PASSES  # the site schedule times a stop by these
from sim.execute.clock import Wait
from sim.execute.phases.drive import fine_position

LEVEL_TIMEOUT = 60.0  # [s]
PRE_LIFT = 0.03  # [m] the pre-move's target at least this far above the first pick's band (the pose estimate moves by levelling)
ARM_SETTLE = 0.2  # [s] the arm at rest before the last levelling pass reads the inclinometers
ARM_TIMEOUT = 30.0  # [s]


def pose_matrix(x: float, y: float, z: float, yaw: float) -> np.ndarray:
    """(4, 4) pose: translation (x, y, z) [m], rotation yaw [rad] about z."""
    c, s = math.cos(yaw), math.sin(yaw)
    return np.array([[c, -s, 0, x], [s, c, 0, y], [0, 0, 1, z], [0, 0, 0, 1.0]])


def localise(ex, stop: Localize) -> bool:
    """The auto-locating procedure: ``stop.sweeps`` laser sweeps standing still, stacked into
    one least-squares fit (:func:`motion.localization.localize`); updates the belief."""
    plant = ex.rig.plant
    lz = ex.robot.sensors.laser
    ids, rng_, brg = [], [], []
    for k in range(max(1, stop.sweeps)):
        if k:
            ex.clock.run_for(1.0 / lz.scan_rate)
        meas = plant.read_laser()
        ids.append(np.asarray(plant.laser.last_ids, int))
        rng_.append(meas[:, 0])
        brg.append(meas[:, 1])
    scan = LaserScan(np.concatenate(ids), np.concatenate(rng_), np.concatenate(brg))
    try:
        seen = len(set(scan.indices.tolist()))
        if seen < 3:  # the same reflector seen n times is one reflector
            raise LocalizationError(f"only {seen} reflector(s) visible (need 3 or more to locate "
                                    "the platform)", code="too_few_reflectors")
        est = localize(scan, ex.rig.sim.scene.reflectors, lz.mount,
                       range_std=plant.laser.range_noise or lz.range_noise_std,
                       bearing_std=plant.laser.bearing_noise or lz.bearing_noise_std, initial=ex.belief)
    except LocalizationError as exc:
        ex.fault("localisation_refused", f"station {stop.station}: {exc.message}", stop.station, code=exc.code)
        return False
    ex.belief = np.asarray(est.pose, dtype=float).copy()
    true = plant.d.qpos[ex.rig.sim.base_qpos]
    ex.report.loc_errors.append(float(np.hypot(*(est.pose[:2] - true[:2]))))
    return True


def premove_lift(pick: Pick) -> float:
    """[m] how far above the first pick's band top the pre-move stops: ``PRE_LIFT``, or the way
    the approach line needs to run up from rest to its speed (its jerk-limited profile) where that
    is longer, so that the drop from there enters the line at speed (from 0.03 m the drop onto a
    0.30 m/s line at 0.7 m/s^2 and 4.5 m/s^3 took 0.94 s; from its 0.088 m run-up 0.59 s)."""
    lin = pick.parameters.cycle.linear
    return max(PRE_LIFT, stopping_distance(lin.v, lin.a, lin.j))


def premove_target(ex, pick: Pick, lift: float | None = None) -> np.ndarray | None:
    """The arm's joints (5,) ``lift`` [m] (default :func:`premove_lift`) above the top of the
    first pick's clearance band, from the current pose estimate (deck at the nominal stroke); None
    when the arm does not reach it."""
    params = pick.parameters.cycle
    if lift is None:
        lift = premove_lift(pick)
    x, y, yaw = ex.belief
    T_base = pose_matrix(x, y, float(ex.robot.platform.floor_z), yaw) @ ex.robot.platform.arm_base_matrix
    p = np.linalg.inv(T_base) @ np.array([*tool_target(pick.pose, params.pick_offset)[:3], 1.0])
    base_yaw = math.atan2(T_base[1, 0], T_base[0, 0])
    q, ok = brick_joints(ex.robot.arm, [[p[0], p[1], p[2] + params.band + lift, pick.pose[3] - base_yaw]])
    return q[0] if ok[0] else None


def premove_gain(t_move: float, level_s: float, t_drop: float) -> float:
    """[s] what pre-moving saves (module docstring): a move of ``t_move`` [s] started with a first
    levelling pass of ``level_s`` [s], its target ``t_drop`` [s] (rest to rest) above the band's
    top. The pass hides min(t_move, level_s); ``ARM_SETTLE`` counts where the arm stops later
    than ``ARM_SETTLE`` before the pass ends, the drop always."""
    settle = min(ARM_SETTLE, max(0.0, t_move + ARM_SETTLE - level_s))
    return min(t_move, level_s) - settle - t_drop


def _premove(ex, pick: Pick | None, level_s: float) -> float | None:
    """Start the arm towards the first pick (module docstring) when the description allows it,
    the arm reaches the target and it gains (:func:`premove_gain`, the first pass taking
    ``level_s`` [s]): the move's duration [s], or None when the arm stays."""
    if pick is None or not ex.robot.leveling.arm_may_move:
        return None
    q, q_top = premove_target(ex, pick), premove_target(ex, pick, 0.0)
    if q is None or q_top is None:
        return None
    arm = ex.robot.arm
    scales = pick.parameters.cycle.transfer_scales
    sv, sa, sj = scales
    mc = ex.rig.mc
    here = mc.reference("arm")
    t_move, t_drop = leg_times(arm, np.stack([here, q]), np.stack([q, q_top]), scales)
    if premove_gain(float(t_move), level_s, float(t_drop)) <= 0.0:
        return None
    try:
        t = mc.load_move("arm", q, v_max=arm.v_max * sv, a_max=arm.a_max * sa, j_max=arm.j_max * sj, sync="time")
    except WallbuilderError:
        return None
    mc.start("arm")
    return float(t)


def set_up(ex, stop: Localize, level: Level | None, first_pick: Pick | None = None) -> np.ndarray | None:
    """Park, take the floor, localise, correct the stop, level (the arm moving towards
    ``first_pick`` meanwhile, where the description allows it) and localise again; the
    estimated arm base (4, 4) in the site frame, or None (fault recorded)."""
    sid = stop.station
    ex.faults.before_station(ex, sid)
    tilt = ex.opt.floor_tilt
    ex.rig.plant.set_floor(*ex.rng.uniform(-tilt, tilt, 2))
    ex.clock.run_for(FLOOR_SETTLE)
    if not localise(ex, stop):
        return None
    if not fine_position(ex, stop, lambda: localise(ex, stop)):
        return None
    mc, plant = ex.rig.mc, ex.rig.plant
    geom = LevelingGeometry.from_spec(ex.robot.leveling)
    moving = False
    t_pre = plant.time
    t_arm_end = t_pre  # [s] when the pre-move's reference comes to rest
    for k in range(LEVEL_PASSES):
        if moving and k == LEVEL_PASSES - 1:  # the last pass reads a deck the arm does not shake
            t_wait = plant.time
            if ex.clock.wait("arm", ARM_TIMEOUT) is not Wait.DONE:
                ex.fault("levelling", f"station {sid}: the arm's move to the first pick stopped", sid, control=True)
                return None
            # at rest since the end of its move when it stopped during the first pass, else since now
            t_stop = plant.time if plant.time > t_wait else min(t_wait, t_arm_end)
            ex.report.stop_offsets.setdefault(sid, {})["arm_premove_s"] = round(t_stop - t_pre, 3)
            if t_stop + ARM_SETTLE > plant.time:
                ex.clock.run_for(t_stop + ARM_SETTLE - plant.time)
            moving = False
        still = not mc.group("arm").busy
        incl = plant.read_inclinometers()
        try:
            target = level_strokes(geom, float(incl[0]), float(incl[1]), current=mc.positions("leveling"))
        except LevelingError as exc:
            ex.fault("levelling", f"station {sid}: {exc.message}", sid)
            return None
        level_s = mc.load_move("leveling", target)
        if k == 0 and LEVEL_PASSES > 1:
            t_move = _premove(ex, first_pick, level_s)
            moving = t_move is not None
            if moving:
                t_arm_end = plant.time + t_move
        mc.start("leveling")
        if ex.clock.wait("leveling", LEVEL_TIMEOUT) is not Wait.DONE:
            ex.fault("levelling", f"station {sid}: levelling move stopped", sid, control=True)
            return None
    if moving and ex.clock.wait("arm", ARM_TIMEOUT) is not Wait.DONE:  # (a single pass)
        ex.fault("levelling", f"station {sid}: the arm's move to the first pick stopped", sid, control=True)
        return None
    ex.report.stop_offsets.setdefault(sid, {})["levelling_s"] = round(plant.time - t_pre, 3)
    # again, level: a tilted platform moves the scanner ~1 mm per mrad (mount height 1 m)
    if not localise(ex, stop):
        return None
    strokes = mc.positions("leveling")
    incl = plant.read_inclinometers()
    rec = ex.report.stop_offsets.setdefault(sid, {})
    rec["level_tilt_mrad"] = round(float(np.max(np.abs(incl))) * 1e3, 4)
    rec["arm_still_when_levelled"] = bool(still)
    x, y, yaw = ex.belief
    z = float(np.mean(strokes)) - ex.robot.leveling.stroke_nominal + float(ex.robot.platform.floor_z)
    T = pose_matrix(x, y, z, yaw)
    # the residual tilt the inclinometers still see (small angles)
    cx, sx = math.cos(incl[1]), math.sin(incl[1])
    cy, sy = math.cos(-incl[0]), math.sin(-incl[0])
    Rx = np.array([[1, 0, 0], [0, cx, -sx], [0, sx, cx]])
    Ry = np.array([[cy, 0, sy], [0, 1, 0], [-sy, 0, cy]])
    T[:3, :3] = T[:3, :3] @ Rx @ Ry
    return T @ ex.robot.platform.arm_base_matrix
