"""Driving: a program's :class:`kbts.program.Drive` (steer the wheels to each segment's
heading, then roll; turn on the spot), and fine positioning: corrections driven after
localising until the stop is within the platform's stop tolerance."""
from __future__ import annotations

import math

from kbts.program import Drive, Localize
from motion.angles import wrap_angle
from motion.platform import rotation, segment_moves
from motion.route import Rotation, Segment
from motion.stop_time import CORRECTION_SETTLE, EPS
from sim.execute.clock import Wait

FINE_POSITION_TRIES = 4  # corrections a stop may take to come within the platform's stop tolerance
STEER_TIMEOUT = 60.0  # [s]
ROLL_TIMEOUT = 600.0  # [s]
SETTLE_TIME = CORRECTION_SETTLE  # [s] standing after a correction before localising again (motion.stop_time)


def _turn_to(ex, yaw: float, moves: list) -> None:
    d = wrap_angle(yaw - ex.belief[2])
    if abs(d) > EPS:
        moves.append(rotation(ex.rig.wheels, d))
        ex.belief[2] = yaw


def drive(ex, task: Drive | None, stop: Localize, prev: str | None) -> bool:
    """Drive to ``stop.pose``: along ``task``'s route when it starts where the vehicle is
    (``prev``: the station it stands at, None at the start), else straight there (a station
    between was skipped); then turn to the stop's yaw. False (fault recorded) if stopped."""
    moves: list = []
    route = task.route if task is not None else None
    if route is not None and route.from_id in ((prev,) if prev is not None else ("start", None)):
        for st in route.steps:
            if isinstance(st, Segment):
                _turn_to(ex, st.yaw, moves)
                if math.hypot(st.end[0] - st.start[0], st.end[1] - st.start[1]) > EPS:
                    moves.append(segment_moves(ex.rig.wheels, st.start, st.end, ex.belief[2]))
                    ex.belief[:2] = st.end
            elif isinstance(st, Rotation):
                _turn_to(ex, st.yaw_to, moves)
    elif prev is not None and (abs(stop.pose[0] - ex.belief[0]) > EPS or abs(stop.pose[1] - ex.belief[1]) > EPS):
        moves.append(segment_moves(ex.rig.wheels, (ex.belief[0], ex.belief[1]), stop.pose[:2], ex.belief[2]))
        ex.belief[:2] = stop.pose[:2]
    _turn_to(ex, stop.pose[2], moves)
    return drive_moves(ex, moves, stop.station, "") if moves else True


def drive_moves(ex, moves: list, station: str, what: str) -> bool:
    """Drive the vehicle moves (steer, then roll, each); False (fault recorded) if stopped."""
    mc, plant, clock = ex.rig.mc, ex.rig.plant, ex.clock
    plant.start_driving()
    try:
        for mv in moves:
            q = mc.positions("vehicle").copy()
            mc.load_move("vehicle", [q[0], q[1], mv.steering])  # steer first
            mc.start("vehicle")
            if clock.wait("vehicle", STEER_TIMEOUT) is not Wait.DONE:
                return _stopped(ex, "steering", what, station)
            q = mc.positions("vehicle").copy()
            mc.load_move("vehicle", [q[0] + mv.driven[0], q[1] + mv.driven[1], q[2]])
            mc.start("vehicle")
            if clock.wait("vehicle", ROLL_TIMEOUT) is not Wait.DONE:
                return _stopped(ex, "driving", what, station)
    finally:
        plant.stop_driving()
    return True


def _stopped(ex, doing: str, what: str, station: str) -> bool:
    ex.fault("vehicle", f"vehicle {doing}{what} to {station} stopped", station, control=True)
    return False


def fine_position(ex, stop: Localize, localise) -> bool:
    """Where the localised pose is farther from the stop than the platform's stop tolerance
    (wheel slip and drift over the route), drive a correction (a crab move at the current
    heading, then a turn on the spot) and ``localise()`` again, up to ``FINE_POSITION_TRIES``
    times; the station's report records the corrections and the final offset. False (fault
    recorded) if it cannot get there."""
    pf = ex.robot.platform
    sid = stop.station
    x, y, yaw = stop.pose
    tries = 0
    while True:
        dx, dy = x - ex.belief[0], y - ex.belief[1]
        dyaw = wrap_angle(yaw - ex.belief[2])
        off = math.hypot(dx, dy)
        if off <= pf.stop_tolerance and abs(dyaw) <= pf.stop_yaw_tolerance:
            ex.report.stop_offsets[sid] = {"corrections": tries, "offset_mm": round(off * 1e3, 3),
                                           "yaw_offset_mrad": round(abs(dyaw) * 1e3, 3)}
            return True
        if tries >= FINE_POSITION_TRIES:
            ex.fault("positioning", f"station {sid}: still {off * 1e3:.1f} mm / {abs(dyaw) * 1e3:.1f} mrad "
                     f"off after {tries} corrections (tolerance {pf.stop_tolerance * 1e3:.0f} mm / "
                     f"{pf.stop_yaw_tolerance * 1e3:.0f} mrad)", sid)
            return False
        tries += 1
        moves = []
        if off > 0.5 * pf.stop_tolerance:
            moves.append(segment_moves(ex.rig.wheels, (ex.belief[0], ex.belief[1]), (x, y), ex.belief[2]))
        if abs(dyaw) > 0.5 * pf.stop_yaw_tolerance:
            moves.append(rotation(ex.rig.wheels, dyaw))
        if not drive_moves(ex, moves, sid, " (fine positioning)"):
            return False
        ex.clock.run_for(SETTLE_TIME)
        if not localise():
            return False

