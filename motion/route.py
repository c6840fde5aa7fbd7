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

OMPL logs to stderr; its level is set to none on import of this module. At interpreter exit the
nanobind bindings print "leaked ..." reference warnings (harmless, upstream); once OMPL has run,
an exit handler sends them to /dev/null (WALLBUILDER_SHOW_LEAKS=1 keeps them).
"""
from __future__ import annotations

import atexit
import logging
import math
import os
import sys
import time
from dataclasses import dataclass, field
from typing import Sequence

import numpy as np

from motion.angles import wrap_angle
from motion.errors import MotionError
from motion.site_map import SiteMap

log = logging.getLogger(__name__)

try:  # OMPL is a hard dependency, imported lazily-safe for a clean error message
    import ompl.base as ob
    import ompl.geometric as og
    import ompl.util as ou

    ou.setLogLevel(ou.LOG_NONE)
except ImportError as exc:  # pragma: no cover - dependency missing
    ob = og = ou = None
    _OMPL_ERROR = exc

_QUIET_EXIT = False


def _silence_nanobind_leak_report() -> None:
    """At interpreter exit the OMPL (nanobind) bindings print "leaked ..." reference warnings
    (harmless, upstream; see NOTES.md). Once OMPL has been used, an exit handler flushes
    stderr and points it at /dev/null, so users do not see them. Set WALLBUILDER_SHOW_LEAKS=1
    to keep them."""
    global _QUIET_EXIT
    if _QUIET_EXIT or os.environ.get("WALLBUILDER_SHOW_LEAKS"):
        return
    _QUIET_EXIT = True

    def _quiet() -> None:
        try:
            sys.stderr.flush()
            devnull = os.open(os.devnull, os.O_WRONLY)
            os.dup2(devnull, 2)
        except OSError:  # pragma: no cover
            pass

    atexit.register(_quiet)


TIGHTEN_TOL = 1e-3  # [m] bisection resolution of a vertex move in tighten()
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


def polyline_length(points: np.ndarray) -> float:
    """Length [m] of a (K, 2) polyline."""
    p = np.asarray(points, float)
    return float(np.sum(np.linalg.norm(np.diff(p, axis=0), axis=1))) if len(p) > 1 else 0.0


def path_free(site: SiteMap, points: np.ndarray, yaw: float) -> bool:
    """Every straight drive of the polyline is free (exact swept check)."""
    return all(site.segment_free(a, b, yaw) for a, b in zip(points[:-1], points[1:]))


def tighten(site: SiteMap, points: np.ndarray, yaw: float, passes: int = 6,
            tol: float = TIGHTEN_TOL) -> np.ndarray:
    """String-pull a free polyline (K, 2) [m] at constant ``yaw``: repeatedly drop vertices
    whose neighbours see each other, and move each interior vertex towards the chord of its
    neighbours by bisection (resolution ``tol`` [m]), keeping every segment free by the exact
    FCL swept check. Never lengthens the path; returns a new (K', 2) array."""
    pts = [np.asarray(p, float) for p in points]
    for _ in range(passes):
        moved = 0.0
        i = 1
        while i < len(pts) - 1:  # vertex removal
            if site.segment_free(pts[i - 1], pts[i + 1], yaw):
                moved += np.linalg.norm(pts[i] - pts[i - 1]) + np.linalg.norm(pts[i + 1] - pts[i]) \
                    - np.linalg.norm(pts[i + 1] - pts[i - 1])
                del pts[i]
            else:
                i += 1
        for i in range(1, len(pts) - 1):
            a, v, c = pts[i - 1], pts[i], pts[i + 1]
            ac = c - a
            den = float(ac @ ac)
            if den <= 0:
                continue
            target = a + ac * np.clip(((v - a) @ ac) / den, 0.0, 1.0)
            span = float(np.linalg.norm(target - v))
            if span <= tol:
                continue
            lo, hi = 0.0, 1.0  # lo: known free fraction
            while (hi - lo) * span > tol:
                mid = 0.5 * (lo + hi)
                w = v + mid * (target - v)
                if site.segment_free(a, w, yaw) and site.segment_free(w, c, yaw):
                    lo = mid
                else:
                    hi = mid
            if lo > 0:
                w = v + lo * (target - v)
                moved += (np.linalg.norm(v - a) + np.linalg.norm(c - v)) - \
                    (np.linalg.norm(w - a) + np.linalg.norm(c - w))
                pts[i] = w
        if moved < tol:
            break
    return np.asarray(pts)


def _ompl_plan(site: SiteMap, s: np.ndarray, g: np.ndarray, yaw: float, time_limit: float,
               seed: int | None, simplify: str = "max") -> tuple[np.ndarray | None, dict]:
    """RRTConnect + OMPL simplification in R^2 at fixed yaw. Returns the path or None.
    ``simplify``: "max" (PathSimplifier.simplifyMax) or "reduce" (reduceVertices +
    collapseCloseVertices, cheaper)."""
    if ob is None:  # pragma: no cover
        raise MotionError(f"OMPL is not installed: {_OMPL_ERROR}", code="dependency_missing")
    _silence_nanobind_leak_report()
    if seed is not None:
        ou.RNG.setSeed(int(seed) + 1)  # OMPL rejects seed 0
    space = ob.RealVectorStateSpace(2)
    xmin, ymin, xmax, ymax = site.bounds
    lo = [min(xmin, s[0], g[0]), min(ymin, s[1], g[1])]
    hi = [max(xmax, s[0], g[0]), max(ymax, s[1], g[1])]
    bounds = ob.RealVectorBounds(2)
    for k in range(2):
        bounds.setLow(k, lo[k])
        bounds.setHigh(k, hi[k])
    space.setBounds(bounds)
    ss = og.SimpleSetup(space)
    stats = {"state_checks": 0, "motion_checks": 0}

    def valid(state) -> bool:
        stats["state_checks"] += 1
        return not site.collides(state[0], state[1], yaw)

    ss.setStateValidityChecker(valid)
    si = ss.getSpaceInformation()

    class SweptValidator(ob.MotionValidator):
        """Exact for translations: FCL swept hull of the footprint (SiteMap.segment_free)."""

        def checkMotion(self, a, b, *rest):  # noqa: N802 (OMPL's name)
            stats["motion_checks"] += 1
            return site.segment_free((a[0], a[1]), (b[0], b[1]), yaw)

    mv = SweptValidator(si)
    si.setMotionValidator(mv)
    st, gl = space.allocState(), space.allocState()
    st[0], st[1] = float(s[0]), float(s[1])
    gl[0], gl[1] = float(g[0]), float(g[1])
    ss.setStartAndGoalStates(st, gl)
    ss.setPlanner(og.RRTConnect(si))
    ss.setup()
    status = ss.solve(time_limit)
    if not ss.haveExactSolutionPath():
        log.debug("OMPL: no exact solution (%s)", status)
        return None, stats
    path = ss.getSolutionPath()
    stats["ompl_raw_length"] = path.length()
    simp = og.PathSimplifier(si)
    if simplify == "max":
        simp.simplifyMax(path)
    else:  # a quick pass: the visibility shortcut does the optimising
        simp.reduceVertices(path)
        simp.collapseCloseVertices(path)
    pts = np.array([[path.getState(i)[0], path.getState(i)[1]] for i in range(path.getStateCount())])
    pts[0], pts[-1] = s, g
    return pts, stats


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


VIS_PAD = 0.002  # [m] clearance the visibility shortcut keeps (so FCL accepts it)
TURN_RADII = (0.5, 1.0, 1.5, 2.0, 3.0, 4.0)  # [m] where an intermediate turn is tried
TURN_DIRECTIONS = 16
FREE_SPACE_PRECHECK = 150  # convex pieces: above, a leg is checked connected before OMPL runs


def _plan_leg(site: SiteMap, a: np.ndarray, b: np.ndarray, yaw: float, time_limit: float,
              restarts: int, refine: str, seed: int | None, stats: dict, free: "_FreeSpace | None" = None):
    """A drive a -> b (x, y) at constant yaw: (points, method, ompl_length) or None. With
    ``free``, a leg whose ends lie in different free components is refused before OMPL runs."""
    if site.segment_free(a, b, yaw):
        return np.vstack([a, b]), "direct", float(np.hypot(*(b - a)))
    if free is not None:
        ca = free.component_of(a, yaw)
        if ca is None or not ca.covers(__import__("shapely").Point(b[0], b[1])):
            return None
    pts = None
    for k in range(1 + restarts):
        cand, st = _ompl_plan(site, a, b, yaw, time_limit, None if seed is None else seed + k,
                              "reduce" if refine == "visibility" else "max")
        for key in ("state_checks", "motion_checks"):
            stats[key] += st[key]
        if cand is None:
            break
        if pts is None or polyline_length(cand) < polyline_length(pts):
            pts = cand
    ompl_len = polyline_length(pts) if pts is not None else math.inf
    method = "ompl" if pts is not None else "none"
    if pts is not None and refine == "tighten":
        pts = tighten(site, pts, yaw)
        method = "ompl+tighten"
    if refine == "visibility" or pts is None:
        from motion.visibility import shortest_path

        vis = shortest_path(site, a, b, yaw, upper_bound=None if pts is None else ompl_len, pad=VIS_PAD)
        if vis is not None and path_free(site, vis.points, yaw) and vis.length < ompl_len:
            pts = vis.points
            method = "ompl+visibility" if method == "ompl" else "visibility"
    if pts is None:
        return None
    return pts, method, ompl_len


def plan_route(site: SiteMap, start: Sequence[float], goal: Sequence[float], *,
               from_id: str = "start", to_id: str = "goal", time_limit: float = 0.25,
               restarts: int = 0, refine: str = "visibility", seed: int | None = 0,
               via_yaws: Sequence[float] = ()) -> Route:
    """Plan a route from ``start`` to ``goal`` poses (x [m], y [m], yaw [rad]).

    The turn (when the yaws differ) is made at the start, else at the goal, else (both too
    tight, e.g. stops close to walls) at an intermediate point near either where the turn is
    free: drive there at the start's yaw, turn, drive on at the goal's yaw.

    ``time_limit`` [s] per OMPL solve; ``restarts`` extra RRTConnect runs (other homotopy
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


class _FreeSpace:
    """Free configuration-space components per yaw (exact, from motion.visibility's
    C-obstacles; shapely), computed lazily and cached for one plan_route call."""

    def __init__(self, site: SiteMap) -> None:
        self.site = site
        self._comps: dict[float, list] = {}
        self._rot = None

    def components(self, yaw: float) -> list:
        key = round(float(np.remainder(yaw, math.pi)), 9)  # the footprint is symmetric under pi
        if key not in self._comps:
            self._comps[key] = _components(self.site, yaw)
        return self._comps[key]

    def component_of(self, p, yaw: float):
        import shapely

        pt = shapely.Point(p[0], p[1])
        return next((c for c in self.components(yaw) if c.covers(pt)), None)

    def turn_free(self):
        if self._rot is None:
            self._rot = turn_free_zone(self.site)
        return self._rot


def _intermediate_turn(site: SiteMap, s: np.ndarray, g: np.ndarray, time_limit: float, restarts: int,
                       refine: str, seed: int | None, stats: dict, free: "_FreeSpace | None" = None) -> list:
    """Routes that turn on the spot at a free point X between two legs: X lies in s's free
    component at s's yaw and in g's at g's yaw (exact component test, so no leg handed to OMPL
    is disconnected) and the turn there is free. Points near s or g with the shortest
    straight-line detour are tried first, then the points of the whole turn zone nearest to s,
    g and the line between them."""
    import shapely
    from shapely.ops import nearest_points

    free = free or _FreeSpace(site)
    ys, yg = float(s[2]), float(g[2])
    cs, cg = free.component_of(s, ys), free.component_of(g, yg)
    if cs is None or cg is None:
        return []
    both = cs.intersection(cg)
    if both.is_empty:
        return []
    pts = []
    for centre in (s, g):
        for r in TURN_RADII:
            for k in range(TURN_DIRECTIONS):
                a = 2 * math.pi * k / TURN_DIRECTIONS
                pts.append((centre[0] + r * math.cos(a), centre[1] + r * math.sin(a)))
    pts = np.array(pts)
    inside = shapely.contains_xy(both, pts[:, 0], pts[:, 1])
    pts = pts[inside]
    detour = np.linalg.norm(pts - s[:2], axis=1) + np.linalg.norm(pts - g[:2], axis=1)
    cands = [pts[i] for i in np.argsort(detour)]
    zone = both.intersection(free.turn_free())
    if not zone.is_empty:
        inner = zone.buffer(-0.05)
        zone = inner if not inner.is_empty else zone
        for ref in (shapely.Point(s[0], s[1]), shapely.Point(g[0], g[1]), shapely.LineString([s[:2], g[:2]])):
            cands.append(np.array(nearest_points(zone, ref)[0].coords[0]))
    out = []
    tried = 0
    for x in cands:
        if site.collides(x[0], x[1], ys) or site.collides(x[0], x[1], yg):
            continue
        if not site.rotation_free(x[0], x[1], ys, yg):
            continue
        tried += 1
        l1 = _plan_leg(site, s[:2], x, ys, time_limit, restarts, refine, seed, stats, free)
        l2 = _plan_leg(site, x, g[:2], yg, time_limit, restarts, refine, seed, stats, free) if l1 else None
        if l1 and l2:
            out.append(([(l1[0], ys), (l2[0], yg)], "turn-between:" + "+".join(sorted({l1[1], l2[1]})),
                        l1[2] + l2[2]))
            if len(out) >= 2:
                break
        if tried >= 4:
            break
    return out


def _frame(site: SiteMap):
    import shapely

    xmin, ymin, xmax, ymax = site.bounds
    return shapely.box(xmin - 10, ymin - 10, xmax + 10, ymax + 10)


def _components(site: SiteMap, yaw: float) -> list:
    """Connected components (shapely polygons) of the free configuration space at ``yaw``."""
    import shapely

    from motion.visibility import c_obstacles

    obst = shapely.union_all([shapely.Polygon(p) for p in c_obstacles(site, float(yaw))])
    free = _frame(site).difference(obst)
    return [c for c in getattr(free, "geoms", [free]) if c.area > 0]


def turn_free_zone(site: SiteMap):
    """Points (a shapely geometry) where a turn on the spot is free: the footprint's
    circumscribed disc, 1 cm larger, touches nothing (conservative). The zone this module's
    turns are planned in (and :func:`kbts.site_world.connected_to` counts on)."""
    import shapely

    raw = shapely.union_all([shapely.Polygon(pc.polygon) for pc in site.pieces])
    frame = _frame(site)
    return frame.difference(raw.buffer(site.footprint.radius + 0.01)) if not raw.is_empty else frame


def _two_turns(site: SiteMap, s: np.ndarray, g: np.ndarray, time_limit: float, restarts: int,
               refine: str, seed: int | None, stats: dict, free: "_FreeSpace | None" = None,
               via_yaws: Sequence[float] = ()) -> list:
    """Routes with two turns: s's yaw -> an intermediate yaw psi at X1, psi -> g's yaw at X2
    (when no single turn point connects s's and g's free components); psi from ``via_yaws``
    first, then a few fixed ones."""
    import shapely
    from shapely.ops import nearest_points

    free = free or _FreeSpace(site)
    ys, yg = float(s[2]), float(g[2])
    pt_s, pt_g = shapely.Point(s[0], s[1]), shapely.Point(g[0], g[1])
    cs, cg = free.component_of(s, ys), free.component_of(g, yg)
    if cs is None or cg is None:
        return []
    rot = free.turn_free()
    z1, z2 = cs.intersection(rot), cg.intersection(rot)
    if z1.is_empty or z2.is_empty:
        return []
    out = []
    for psi in (*via_yaws, ys + math.pi / 2, yg + math.pi / 2, 0.0, math.pi / 2, math.pi / 4, -math.pi / 4):
        psi = float(wrap_angle(psi))
        for comp in free.components(psi):
            a1, a2 = comp.intersection(z1), comp.intersection(z2)
            if a1.is_empty or a2.is_empty:
                continue
            a1 = a1.buffer(-0.05) if not a1.buffer(-0.05).is_empty else a1
            a2 = a2.buffer(-0.05) if not a2.buffer(-0.05).is_empty else a2
            x1 = np.array(nearest_points(a1, pt_s)[0].coords[0])
            x2 = np.array(nearest_points(a2, pt_g)[0].coords[0])
            if not (site.rotation_free(x1[0], x1[1], ys, psi) and site.rotation_free(x2[0], x2[1], psi, yg)):
                continue
            legs = []
            for a, b, yaw in ((s[:2], x1, ys), (x1, x2, psi), (x2, g[:2], yg)):
                leg = _plan_leg(site, a, b, yaw, time_limit, restarts, refine, seed, stats, free)
                if leg is None:
                    break
                legs.append((leg[0], yaw, leg[1], leg[2]))
            if len(legs) == 3:
                out.append(([(p, y) for p, y, _, _ in legs], "two-turns:" + "+".join(sorted({m for *_, m, _ in legs})),
                            sum(o for *_, o in legs)))
                return out
    return out


def turn_zone(site: SiteMap, s: Sequence[float], g: Sequence[float]):
    """Where the vehicle can turn from s's yaw to g's yaw: points in s's free component at
    s's yaw and in g's at g's yaw whose circumscribed disc (the turn's swept area,
    conservative) touches nothing. A shapely geometry (possibly empty), None if s or g is not
    free. Built from the exact C-obstacles of :mod:`motion.visibility`."""
    import shapely

    from motion.visibility import c_obstacles

    xmin, ymin, xmax, ymax = site.bounds
    frame = shapely.box(xmin - 10, ymin - 10, xmax + 10, ymax + 10)

    def component(pose):
        obst = shapely.union_all([shapely.Polygon(p) for p in c_obstacles(site, float(pose[2]))])
        free = frame.difference(obst)
        pt = shapely.Point(pose[0], pose[1])
        return next((c for c in getattr(free, "geoms", [free]) if c.covers(pt)), None)

    cs, cg = component(s), component(g)
    if cs is None or cg is None:
        return None
    raw = shapely.union_all([shapely.Polygon(pc.polygon) for pc in site.pieces])
    rot_free = frame.difference(raw.buffer(site.footprint.radius + 0.01)) if not raw.is_empty else frame
    return cs.intersection(cg).intersection(rot_free)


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
