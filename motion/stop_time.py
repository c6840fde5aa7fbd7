"""What a stop costs the robot (issue 18): the drive to it and its set-up, timed in closed form
from the robot description as the simulation runs them (:mod:`sim.execute.phases.drive`,
:mod:`sim.execute.phases.station`). Units: s, m, rad; poses (x, y, yaw) in the site frame.

The drive (:func:`drive_time`): every vehicle move is a steer (the common steering motor, from
where it stands to the move's angle, rest to rest under ``platform.steering``'s limits) and then
a roll (the two driven wheels, rest to rest under the drive axes' limits; a straight drive rolls
them alike, a turn on the spot opposite, :mod:`motion.platform`), each waited for by the
executor in chunks of ``WAIT_CHUNK`` (half a chunk lost on average). A route (:class:`motion.route.
Route`) is driven step by step; a route that begins with a straight drive begins with a turn
by the localisation's few tenths of a milliradian (the localised yaw is never exactly the
planned one): a steer to the turning angle and back for nothing but that, as the executor does.

The set-up (:func:`setup_time`): the floor settles (``FLOOR_SETTLE``), the laser localises
(``sweeps`` sweeps at ``sensors.laser.scan_rate``: the first at once, then one a scan period),
the vehicle drives a correction where it stopped outside ``platform.stop_tolerance`` (a
crab, then a turn on the spot; ``CORRECTION_SETTLE``, localise again), the jacks level in
``LEVEL_PASSES`` passes (rest to rest under ``leveling``'s speed, acceleration and jerk; the
first from the stop before's strokes to the new floor's tilt, the second a tenth of that) and
the laser localises again.

What is expected rather than known: the floor's tilt (``floor_tilt``, default the simulation's
0.003 rad: a pass takes the stroke of half of it about both axes, its mean), and the correction:
the wheels slip (``DRIVE_SLIP``, the simulation's mean slip), so a stop whose drive rolls or
turns far enough for the slip to exceed the stop tolerance (position or yaw) takes one correction
(the garden: after a half turn on the spot one, after a 0.5 m straight drive none), whose crab
and turn are of the stop tolerance and whose steering directions are the drive error's, uniform
over the half circle (the mean steer from angle phi to a uniform angle in [-pi/2, pi/2] is
(pi^2 / 4 + phi^2) / pi).
``tests/sim/test_stop_time_sim.py`` compares the model with the simulated stops.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from motion.angles import wrap_angle
from motion.platform import WheelGeometry, rotation, rotation_steering, segment_moves
from motion.profiles import rest_to_rest_duration

FLOOR_SETTLE = 0.2  # [s] standing after the floor changes under the wheels, before localising
CORRECTION_SETTLE = 0.2  # [s] standing after a fine-positioning correction before localising again
LEVEL_PASSES = 2  # levelling moves (the second takes out what the first left)
LEVEL_RESIDUAL = 0.1  # the second pass's stroke, as a share of the first's
WAIT_CHUNK = 0.04  # [s] the executor waits for a group in chunks of this (sim.execute.clock runs it as ticks)
FLOOR_TILT = 0.003  # [rad] the largest local floor tilt at a stop (the simulation's default floor_tilt)
DRIVE_SLIP = 0.01  # [-] the wheels' mean slip (the simulation's default slip): the drive's error per metre or radian
EPS = 1e-6  # [m | rad] below this a step is not driven (sim.execute.phases.drive uses it)


@dataclass(frozen=True)
class StopTime:
    """One stop's time [s]: the ``drive`` to it and its ``setup`` (``total`` both)."""

    drive: float
    setup: float

    @property
    def total(self) -> float:
        return self.drive + self.setup


def _steer(platform, d: float) -> float:
    s = platform.steering
    return float(rest_to_rest_duration(abs(d), s.v_max, s.a_max, s.j_max))


def _roll(platform, wheel: float) -> float:
    ax = platform.drive_axes
    return max(float(rest_to_rest_duration(abs(wheel), a.v_max, a.a_max, a.j_max)) for a in ax)


class _Vehicle:
    """The vehicle's moves timed one by one, carrying the steering angle [rad]."""

    def __init__(self, platform, steering: float = 0.0) -> None:
        self.platform = platform
        self.geom = WheelGeometry.from_spec(platform)
        self.steering = float(steering)
        self.t = 0.0
        self.rolled = 0.0  # [m] driven straight
        self.turned = 0.0  # [rad] turned on the spot

    def move(self, steering: float, wheel: float) -> None:
        """Steer to ``steering`` [rad], then roll the driven wheels by ``wheel`` [rad]."""
        self.t += _steer(self.platform, steering - self.steering) + _roll(self.platform, wheel) + WAIT_CHUNK
        self.steering = float(steering)

    def wheel_move(self, mv) -> None:
        self.move(mv.steering, float(np.max(np.abs(mv.driven))))
        self.rolled += float(np.hypot(mv.body[0], mv.body[1]))
        self.turned += abs(float(mv.body[2]))

    def corrections(self) -> int:
        """The fine-positioning corrections the drive so far leaves (module docstring): 0 or 1."""
        pf = self.platform
        return int(DRIVE_SLIP * self.rolled > pf.stop_tolerance or DRIVE_SLIP * self.turned > pf.stop_yaw_tolerance)

    def turn(self, dyaw: float) -> None:
        self.wheel_move(rotation(self.geom, dyaw))


def _drive_route(v: _Vehicle, route, yaw: float) -> float:
    """Drive ``route``'s steps (:mod:`sim.execute.phases.drive`) from heading ``yaw``; the yaw
    it ends at."""
    from motion.route import Rotation, Segment  # noqa: PLC0415

    first = True
    for st in route.steps:
        if isinstance(st, Segment):
            d = wrap_angle(st.yaw - yaw)
            if first or abs(d) > EPS:  # (first: the localised yaw is never the planned one)
                v.turn(d)
            yaw = st.yaw
            if st.length > EPS:
                v.wheel_move(segment_moves(v.geom, st.start, st.end, yaw))
        elif isinstance(st, Rotation):
            v.turn(wrap_angle(st.yaw_to - yaw))
            yaw = st.yaw_to
        first = False
    return yaw


def _mean_steer(phi: float) -> float:
    """[rad] the mean steer from ``phi`` to a direction uniform over [-pi/2, pi/2]."""
    h = 0.5 * math.pi
    if abs(phi) >= h:
        return abs(phi)
    return (h * h + phi * phi) / math.pi


def level_time(robot, floor_tilt: float = FLOOR_TILT) -> float:
    """[s] the levelling passes at a stop whose floor tilts by up to ``floor_tilt`` [rad] about
    both axes (module docstring)."""
    lv = robot.leveling
    pos = np.abs(np.asarray(lv.positions, float))
    stroke = 0.5 * floor_tilt * float((pos[:, 0] + pos[:, 1]).max())
    t = 0.0
    for k in range(LEVEL_PASSES):
        t += float(rest_to_rest_duration(stroke * LEVEL_RESIDUAL ** k, lv.speed, lv.a_max, lv.j_max)) + 0.5 * WAIT_CHUNK
    return t


def localise_time(robot, sweeps: int) -> float:
    """[s] standing still for ``sweeps`` laser sweeps (the first at once)."""
    return max(0, int(sweeps) - 1) / float(robot.sensors.laser.scan_rate)


def correction_time(robot, steering: float) -> tuple[float, float]:
    """([s] one fine-positioning correction from steering angle ``steering`` [rad]: a crab and a
    turn of the stop tolerance, settle, localise not included; the steering angle after it)."""
    pf = robot.platform
    geom = WheelGeometry.from_spec(pf)
    crab = _steer(pf, _mean_steer(steering)) + _roll(pf, pf.stop_tolerance / geom.radius) + WAIT_CHUNK
    phi_turn, _ = rotation_steering(geom)
    turn_mv = rotation(geom, pf.stop_yaw_tolerance)
    turn = _steer(pf, _mean_steer(phi_turn)) + _roll(pf, float(np.max(np.abs(turn_mv.driven)))) + WAIT_CHUNK
    return crab + turn, float(phi_turn)


def setup_time(robot, sweeps: int, corrections: int = 0, steering: float = 0.0,
               floor_tilt: float = FLOOR_TILT) -> float:
    """[s] a stop's set-up (module docstring): settle, localise, ``corrections`` corrections (each
    settled and localised again; the first from steering angle ``steering`` [rad]), level,
    localise."""
    loc = localise_time(robot, sweeps)
    t = FLOOR_SETTLE + loc
    for _ in range(corrections):
        dt, steering = correction_time(robot, steering)
        t += dt + CORRECTION_SETTLE + loc
    return t + level_time(robot, floor_tilt) + loc


def stop_times(robot, stations, routes, sweeps: int, floor_tilt: float = FLOOR_TILT) -> list[StopTime]:
    """Per stop of ``stations`` (each with ``id`` and ``yaw``; in visiting order) its
    :class:`StopTime`: the drive along its route (``routes``: :class:`motion.route.Route` with
    ``to_id``, the first stop's from the site's start where it has one; a stop without one is not
    driven to: the run starts there) and the set-up with ``sweeps`` sweeps a localisation. The
    steering carries from move to move and stop to stop (0 at the start)."""
    by_to = {r.to_id: r for r in routes}
    v = _Vehicle(robot.platform)
    out = []
    yaw = None
    for st in stations:
        v.t = v.rolled = v.turned = 0.0
        r = by_to.get(st.id)
        if r is not None:
            _drive_route(v, r, float(r.start[2]) if yaw is None else yaw)
        drive, corr = v.t, v.corrections()
        setup = setup_time(robot, sweeps, corr, v.steering, floor_tilt)
        if corr:
            v.steering = correction_time(robot, v.steering)[1]
        out.append(StopTime(drive, setup))
        yaw = float(st.yaw)
    return out


def _direct(v: _Vehicle, a, b) -> None:
    """The moves of a straight drive from pose ``a`` to ``b`` turning at the start (as
    :func:`motion.route.plan_route` does where the turn is free): turn, crab, (no second turn)."""
    d = wrap_angle(float(b[2]) - float(a[2]))
    v.turn(d)
    if math.hypot(b[0] - a[0], b[1] - a[1]) > EPS:
        v.wheel_move(segment_moves(v.geom, a[:2], b[:2], float(b[2])))


def direct_route_time(robot, a, b, steering: float = 0.0) -> float:
    """[s] the drive from pose ``a`` to pose ``b`` (x, y, yaw) straight, turning on the spot at
    the start: the stop's drive where no route is planned yet (the station search's estimate)."""
    v = _Vehicle(robot.platform, steering)
    _direct(v, a, b)
    return v.t


def stop_cost(robot, a, b, sweeps: int, floor_tilt: float = FLOOR_TILT) -> float:
    """[s] a stop at pose ``b`` driven to straight from ``a`` (:func:`direct_route_time`) and set
    up (:func:`setup_time`, with its correction)."""
    return direct_route_time(robot, a, b) + setup_time(robot, sweeps, 1, 0.0, floor_tilt)
