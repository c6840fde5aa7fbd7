"""Vehicle routes between stations (issue 4 §4), planned with OMPL over the FCL site map.

How the platform drives (the paper, §2): for each straight segment the four wheels are first
steered to the segment's direction, then the two driven wheels drive along it; the body does
not turn while driving. Turns happen on the spot at stops. So a route is: an optional turn at
the start (to the travel yaw), straight drives at that constant yaw, an optional turn at the
goal. The travel yaw is the start's or the goal's yaw (both tried; the shorter feasible one
wins), so at most one turn is needed and it happens where the vehicle already stands.

What is planned by whom (honestly):

1. OMPL (2.x bindings) plans in R^2 at the travel yaw: ``RRTConnect`` with a state validity
   checker (FCL: the footprint at the state) and a *motion validator* that is exact for a
   translation (FCL: the swept convex hull of the footprint, :meth:`SiteMap.segment_free`), so
   every edge OMPL keeps is collision-free, not merely sampled. A straight line that is free
   needs no planner (checked first, same exact check).
2. OMPL's ``PathSimplifier`` shortens the path with the same validator: ``simplifyMax``
   (vertex reduction, shortcutting, collapsing) for ``refine="none"``/``"tighten"``; a quick
   ``reduceVertices`` + ``collapseCloseVertices`` when the visibility shortcut follows.
3. Optional (``refine="tighten"``), our addition :func:`tighten` ("string pulling"): it moves each interior vertex towards the
   chord of its neighbours by bisection, accepting a move only when both adjacent segments pass
   the same exact FCL swept check, then drops vertices whose neighbours see each other. It
   only ever uses FCL checks: no visibility graph, no knowledge of obstacle vertices. It
   converges to a locally shortest path in OMPL's homotopy class.
4. Several RRTConnect restarts (``restarts``) give other homotopy classes; the shortest is
   kept.

The exact optimum (:mod:`motion.visibility`) is used only to measure (tests, benchmark) and,
when OMPL finds nothing, to decide whether the route is really infeasible and which obstacle
blocks it (removing it reconnects start and goal).

Modules: the constant-yaw legs (OMPL, tighten, the visibility shortcut) are in
:mod:`motion.route_legs`, the turns (turn zones, free components, routes with one or two
intermediate turns) in :mod:`motion.route_turns`; this module joins them into a route. Their
names are re-exported here (every ``from motion.route import ...`` keeps working).
"""
from __future__ import annotations

import logging
import math
import time
from dataclasses import dataclass, field
from typing import Sequence

import numpy as np

from motion.angles import wrap_angle
from motion.errors import MotionError
from motion.route_legs import (FREE_SPACE_PRECHECK, TIGHTEN_TOL, VIS_PAD, _ompl_plan, _plan_leg,  # noqa: F401
                               _silence_nanobind_leak_report, path_free, polyline_length, tighten)
from motion.route_turns import (TURN_DIRECTIONS, TURN_RADII, _components, _frame, _FreeSpace,  # noqa: F401
                                _intermediate_turn, _two_turns, turn_free_zone, turn_zone)
from motion.site_map import SiteMap

log = logging.getLogger(__name__)

MIN_SEGMENT = 1e-6  # [m] shorter drives are dropped


class RouteError(MotionError):
    """No collision-free route between two stations; names both and the blocking object(s)."""

    code = "route_infeasible"

    def __init__(self, message: str, *, from_id: str, to_id: str, blocking: Sequence[str] = (),
                 code: str | None = None, path: str | None = None) -> None:
        super().__init__(message, path=path)
        if code is not None:
            self.code = code
        self.from_id = from_id
        self.to_id = to_id
        self.blocking = list(blocking)

    def to_dict(self) -> dict:
        d = super().to_dict()
        d.update({"from": self.from_id, "to": self.to_id, "blocking": self.blocking})
        return d


@dataclass(frozen=True)
class Segment:
    """One straight drive: steer the wheels to ``heading`` [rad, site frame], then drive from
    ``start`` to ``end`` (x, y) [m] with the body at ``yaw`` [rad]."""

    start: tuple[float, float]
    end: tuple[float, float]
    heading: float
    yaw: float

    @property
    def length(self) -> float:
        return math.hypot(self.end[0] - self.start[0], self.end[1] - self.start[1])

    def to_json(self) -> dict:
        return {"start": [self.start[0], self.start[1]], "end": [self.end[0], self.end[1]],
                "heading": self.heading, "yaw": self.yaw, "length": self.length}


@dataclass(frozen=True)
class Rotation:
    """A turn on the spot at ``at`` (x, y) [m] from ``yaw_from`` to ``yaw_to`` [rad]."""

    at: tuple[float, float]
    yaw_from: float
    yaw_to: float

    def to_json(self) -> dict:
        return {"at": [self.at[0], self.at[1]], "yaw_from": self.yaw_from, "yaw_to": self.yaw_to}


@dataclass(frozen=True)
class Route:
    """A planned route. ``steps`` in execution order (Rotation / Segment); ``points`` (K, 2)
    the drive's polyline [m]; ``length`` [m] driven; ``planning_time_s`` wall time [s];
    ``method`` what produced the path ("direct", "ompl", "ompl+tighten");
    ``ompl_length`` [m] the length after OMPL's own simplification (before tighten)."""

    from_id: str
    to_id: str
    start: tuple[float, float, float]
    goal: tuple[float, float, float]
    travel_yaw: float
    points: np.ndarray
    steps: tuple
    length: float
    planning_time_s: float
    method: str
    ompl_length: float
    stats: dict = field(default_factory=dict)

    @property
    def segments(self) -> list[Segment]:
        return [s for s in self.steps if isinstance(s, Segment)]

    @property
    def rotations(self) -> list[Rotation]:
        return [s for s in self.steps if isinstance(s, Rotation)]

    def to_json(self) -> dict:
        """The issue 4 §7 ``routes[]`` entry."""
        return {"from": self.from_id, "to": self.to_id, "length": self.length,
                "planning_time_s": self.planning_time_s, "method": self.method,
                "travel_yaw": self.travel_yaw,
                "segments": [s.to_json() for s in self.segments],
                "rotations": [r.to_json() for r in self.rotations],
                "steps": [dict(kind="drive" if isinstance(s, Segment) else "turn", **s.to_json())
                          for s in self.steps]}


def _steps_legs(legs: list[tuple[np.ndarray, float]], yaw_start: float, yaw_goal: float) -> tuple:
    """Steps for legs [(points (K, 2), yaw)], with turns on the spot where the yaw changes."""
    steps: list = []
    yaw = yaw_start
    for pts, leg_yaw in legs:
        if abs(wrap_angle(leg_yaw - yaw)) > 1e-9:
            steps.append(Rotation((float(pts[0][0]), float(pts[0][1])), yaw, leg_yaw))
        for a, b in zip(pts[:-1], pts[1:]):
            d = b - a
            if np.hypot(*d) > MIN_SEGMENT:
                steps.append(Segment((float(a[0]), float(a[1])), (float(b[0]), float(b[1])),
                                     math.atan2(d[1], d[0]), leg_yaw))
        yaw = leg_yaw
    last = legs[-1][0][-1]
    if abs(wrap_angle(yaw_goal - yaw)) > 1e-9:
        steps.append(Rotation((float(last[0]), float(last[1])), yaw, yaw_goal))
    return tuple(steps)


def plan_route(site: SiteMap, start: Sequence[float], goal: Sequence[float], *,
               from_id: str = "start", to_id: str = "goal", time_limit: float = 0.25,
               restarts: int = 0, refine: str = "visibility", seed: int | None = 0,
               via_yaws: Sequence[float] = ()) -> Route:
    """Plan a route from ``start`` to ``goal`` poses (x [m], y [m], yaw [rad]).

    The turn (when the yaws differ) is made at the start, else at the goal, else (both too
    tight, e.g. stops close to walls) at an intermediate point near either where the turn is
    free: drive there at the start's yaw, turn, drive on at the goal's yaw.

    ``time_limit`` [s]: each OMPL solve ends after :data:`motion.route_legs.RRT_ITERATIONS` iterations
    (the same route on any machine); ``time_limit`` x ``TIME_CAP_FACTOR`` is only a safety net, counted
    in ``stats['time_capped']`` when it ends one; ``restarts`` extra RRTConnect runs (other homotopy
    classes). ``refine``: "none" (OMPL's simplified path as is), "tighten" (plus our FCL-only
    string pulling) or "visibility" (default: plus the visibility-graph shortcut, see the
    module docstring; accepted only when every segment passes the exact FCL swept check).
    ``via_yaws``: travel yaws [rad] tried first for a route with two turns (the site planner
    passes its open-site reference's yaw: every stop it picks is connected to that pose, so a
    drive at its yaw joins any two of them, :func:`kbts.site_world.drivable`).
    Raises :class:`RouteError` (``route_infeasible`` with the blocking object ids, or
    ``pose_in_collision`` when a station itself collides)."""
    if refine not in ("none", "tighten", "visibility"):
        raise ValueError(f"refine must be none, tighten or visibility, not {refine!r}")
    t0 = time.perf_counter()
    c0 = time.process_time()
    s = np.asarray(start, float)
    g = np.asarray(goal, float)
    for name, pose in ((from_id, s), (to_id, g)):
        if site.collides(*pose):
            hit = site.blockers(*pose)
            raise RouteError(f"route {from_id} -> {to_id}: the vehicle at {name} "
                             f"({pose[0]:.3f}, {pose[1]:.3f}) overlaps {', '.join(hit)}",
                             from_id=from_id, to_id=to_id, blocking=hit, code="pose_in_collision")
    ys, yg = float(s[2]), float(g[2])
    turning = abs(wrap_angle(ys - yg)) > 1e-9
    stats: dict = {"state_checks": 0, "motion_checks": 0}
    options = []  # (legs, method, ompl_len)
    rot_blockers: list[str] = []
    plans = [(yg, s)] + ([(ys, g)] if turning else [])
    free = _FreeSpace(site)
    for yaw, turn_at in plans:
        if turning:
            hit = site.rotation_blockers(turn_at[0], turn_at[1], ys, yg, first_only=True)
            if hit:
                rot_blockers += [h for h in hit if h not in rot_blockers]
                continue
        if options and min(polyline_length(o[0][0][0]) for o in options) <= np.hypot(*(g[:2] - s[:2])) + 1e-9:
            break  # a straight drive already: nothing is shorter
        leg = _plan_leg(site, s[:2], g[:2], yaw, time_limit, restarts, refine, seed, stats,
                        free if len(site.pieces) > FREE_SPACE_PRECHECK else None)
        if leg is not None:
            options.append(([(leg[0], yaw)], leg[1], leg[2]))
    if not options and turning:
        options += _intermediate_turn(site, s, g, time_limit, restarts, refine, seed, stats, free)
    if not options:
        options += _two_turns(site, s, g, time_limit, restarts, refine, seed, stats, free, via_yaws)
    if not options:
        blocking = rot_blockers + [b for b in _find_blocking(site, s, g, [yg, ys]) if b not in rot_blockers]
        raise RouteError(f"no collision-free route from {from_id} to {to_id}: blocked by "
                         f"{', '.join(blocking) if blocking else 'unknown objects'}",
                         from_id=from_id, to_id=to_id, blocking=blocking)
    legs, method, ompl_len = min(options, key=lambda o: sum(polyline_length(p) for p, _ in o[0]))
    stats["cpu_s"] = time.process_time() - c0  # [s] CPU time (the wall time includes waiting on a busy machine)
    pts = np.vstack([legs[0][0]] + [p[1:] for p, _ in legs[1:]])
    length = sum(polyline_length(p) for p, _ in legs)
    return Route(from_id, to_id, (float(s[0]), float(s[1]), ys), (float(g[0]), float(g[1]), yg),
                 legs[-1][1], pts, _steps_legs(legs, ys, yg), length,
                 time.perf_counter() - t0, method, ompl_len, stats)


def _find_blocking(site: SiteMap, s: np.ndarray, g: np.ndarray, yaws: list[float]) -> list[str]:
    """The object(s) that separate start and goal: of those the straight drive hits (nearest
    first), the first whose removal lets the exact visibility graph connect them; else all
    of them."""
    from motion.visibility import shortest_path

    yaw = yaws[0]
    hits = site.segment_blockers(s[:2], g[:2], yaw)
    if not hits:
        return []
    import shapely

    origin = shapely.Point(s[0], s[1])
    hits.sort(key=lambda h: shapely.Polygon(site.objects[h].polygon).distance(origin)
              if h != "boundary" else math.inf)
    for h in hits:
        reduced = site.without([h])
        if shortest_path(reduced, s, g, yaw) is not None:
            return [h]
    return hits
