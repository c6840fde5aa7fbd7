"""Constant-yaw drives of a route (:mod:`motion.route`): OMPL's RRTConnect at a fixed yaw with
the exact FCL swept validator, OMPL's simplification, the FCL-only string pulling
(:func:`tighten`) and the visibility-graph shortcut; one leg a -> b at a time
(:func:`_plan_leg`). Site frame, [m], [rad]. The turn logic (:mod:`motion.route_turns`) and
:func:`motion.route.plan_route` build routes out of these legs.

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

import numpy as np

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


RRT_ITERATIONS = 5_000  # RRTConnect iterations a solve may take (the room's hardest leg takes 1,900)
TIME_CAP_FACTOR = 20.0  # the solve's time_limit x this: only a safety net, reported when hit


def _termination(time_limit: float, stats: dict):
    """The end of an RRTConnect solve: after :data:`RRT_ITERATIONS` polls of the condition (one
    per iteration), so that with the seeded RNG a leg is found or given up the same on any machine
    and under any load; a wall-clock cap of ``time_limit`` x :data:`TIME_CAP_FACTOR` [s] stays as
    a safety net and is counted in ``stats["time_capped"]`` when it ends a solve."""
    t_end = time.perf_counter() + time_limit * TIME_CAP_FACTOR
    polls = [0]

    def done() -> bool:
        polls[0] += 1
        stats["rrt_iterations"] = polls[0]
        if polls[0] > RRT_ITERATIONS:
            return True
        if time.perf_counter() > t_end:
            stats["time_capped"] = stats.get("time_capped", 0) + 1
            return True
        return False

    return ob.PlannerTerminationCondition(done)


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
    status = ss.solve(_termination(time_limit, stats))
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


VIS_PAD = 0.002  # [m] clearance the visibility shortcut keeps (so FCL accepts it)
FREE_SPACE_PRECHECK = 150  # convex pieces: above, a leg is checked connected before OMPL runs


def _plan_leg(site: SiteMap, a: np.ndarray, b: np.ndarray, yaw: float, time_limit: float,
              restarts: int, refine: str, seed: int | None, stats: dict, free=None):
    """A drive a -> b (x, y) at constant yaw: (points, method, ompl_length) or None. With
    ``free`` (:class:`motion.route_turns._FreeSpace`), a leg whose ends lie in different free components is refused before OMPL runs."""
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
        if st.get("time_capped"):
            stats["time_capped"] = stats.get("time_capped", 0) + st["time_capped"]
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
