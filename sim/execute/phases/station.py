"""A station's set-up: park on the local floor, localise from the laser ranges (the program's
number of sweeps stacked into one fit), fine positioning, level from the inclinometers, and
localise again; the result is the estimated arm base pose the bricks are placed from."""
from __future__ import annotations

import math

import numpy as np

from kbts.program import Level, Localize
from motion.leveling import LevelingError, LevelingGeometry, level_strokes
from motion.localization import LaserScan, LocalizationError, localize
from sim.execute.clock import Wait
from sim.execute.phases.drive import fine_position

FLOOR_SETTLE = 0.2  # [s] standing after the floor changes under the wheels
LEVEL_PASSES = 2  # levelling moves (the second takes out what the first left)
LEVEL_TIMEOUT = 60.0  # [s]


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


def set_up(ex, stop: Localize, level: Level | None) -> np.ndarray | None:
    """Park, take the floor, localise, correct the stop, level and localise again; the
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
    for _ in range(LEVEL_PASSES):
        incl = plant.read_inclinometers()
        try:
            target = level_strokes(geom, float(incl[0]), float(incl[1]), current=mc.positions("leveling"))
        except LevelingError as exc:
            ex.fault("levelling", f"station {sid}: {exc.message}", sid)
            return None
        mc.load_move("leveling", target)
        mc.start("leveling")
        if ex.clock.wait("leveling", LEVEL_TIMEOUT) is not Wait.DONE:
            ex.fault("levelling", f"station {sid}: levelling move stopped", sid, control=True)
            return None
    # again, level: a tilted platform moves the scanner ~1 mm per mrad (mount height 1 m)
    if not localise(ex, stop):
        return None
    strokes = mc.positions("leveling")
    incl = plant.read_inclinometers()
    x, y, yaw = ex.belief
    z = float(np.mean(strokes)) - ex.robot.leveling.stroke_nominal
    T = pose_matrix(x, y, z, yaw)
    # the residual tilt the inclinometers still see (small angles)
    cx, sx = math.cos(incl[1]), math.sin(incl[1])
    cy, sy = math.cos(-incl[0]), math.sin(-incl[0])
    Rx = np.array([[1, 0, 0], [0, cx, -sx], [0, sx, cx]])
    Ry = np.array([[cy, 0, sy], [0, 1, 0], [-sy, 0, cy]])
    T[:3, :3] = T[:3, :3] @ Rx @ Ry
    return T @ ex.robot.platform.arm_base_matrix
