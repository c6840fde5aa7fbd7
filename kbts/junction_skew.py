"""Oblique junctions of wall runs (:mod:`kbts.junctions`): where a run end butts at an angle off
square against another wall, or two run ends meet at an oblique L, the run ends on the skew
(a :class:`kbts.skew.SkewEnd` on its :class:`~kbts.junction_model.RunEnd`), so that the walls
fill their real footprint without sharing masonry; and each wall's footprint as laid
(:func:`wall_footprint`), skew ends included. Frames: site frame [m]; run coordinates as in
:mod:`kbts.junction_model`.
"""
from __future__ import annotations

import numpy as np
import shapely

from kbts.junction_model import TOL_ANGLE, TOL_NODE, Junctions, Run, RunEnd, WallGeom, _cross2, _Lines, _unit
from kbts.skew import clip_rect, line_through

MAX_FACE_JOINT = 0.03  # a free end this far (or less) off an oblique wall's face ends on it [m]
MAX_FACE_GAP = 0.05  # ... when its end comes this close to that wall's footprint [m]


def _oblique(da: np.ndarray, db: np.ndarray) -> bool:
    """Directions da, db (unit, (2,)) meet neither square nor in line [-]."""
    c = abs(float(np.asarray(da) @ np.asarray(db)))
    return TOL_ANGLE < c < 1 - TOL_ANGLE


def _side(w: WallGeom, p: np.ndarray) -> float:
    """+1 when point p (2,) [m] lies left of wall w's centre line (seen along it), else -1."""
    return 1.0 if _cross2(_unit(w), np.subtract(p, w.start)) >= 0 else -1.0


def _mid(run: Run) -> np.ndarray:
    return run.origin + run.u * run.length / 2


def _skew_butt(run: Run, e: int, w: WallGeom, joint: float, w_index: int) -> None:
    """Run end e butts obliquely against wall w: it ends one ``joint`` [m] off w's face on the
    run's side, on a line parallel to that face."""
    d = _side(w, _mid(run)) * (w.thickness / 2 + joint)
    run.ends[e] = RunEnd(skew=line_through(run.origin, run.u, 1 if e == 1 else -1, w.start, _unit(w), d),
                         skew_wall=w_index)


def _skew_corner(runs: list[Run], ra: int, ea: int, ia: int, wa: WallGeom, rb: int, eb: int, ib: int,
                 wb: WallGeom) -> None:
    """An oblique L of run ends (ra, ea) and (rb, eb) (walls wa, wb meeting there): run ra passes
    through to wb's outer face (the one away from ra's body), cut flush with it; run rb stops one
    of its head joints short of wa's inner face (the one towards rb's body), cut parallel to it.
    ia, ib: the walls' positions in the wall list."""
    a, b = runs[ra], runs[rb]
    d_out = -_side(wb, _mid(a)) * wb.thickness / 2
    a.ends[ea] = RunEnd(skew=line_through(a.origin, a.u, 1 if ea == 1 else -1, wb.start, _unit(wb), d_out),
                        skew_wall=ib)
    d_in = _side(wa, _mid(b)) * (wa.thickness / 2 + wb.joint)
    b.ends[eb] = RunEnd(skew=line_through(b.origin, b.u, 1 if eb == 1 else -1, wa.start, _unit(wa), d_in),
                        skew_wall=ia)


def _face_ends(walls: list[WallGeom], runs: list[Run], wall_run: list[int], lines: "_Lines") -> None:
    """Free run ends drawn on an oblique wall's face (an importer's butt joint, or the through
    wall of an oblique L drawn flush with the other's outer face): the axis end lies from the
    face to :data:`MAX_FACE_JOINT` off it, on the far side from that wall's centre line, and the
    end comes within :data:`MAX_FACE_GAP` of that wall's footprint. Such an end is cut on the
    line through it parallel to the face (the nearest such wall's)."""
    if len(walls) < 2:
        return
    half = np.array([w.thickness / 2 for w in walls])
    run_of = np.asarray(wall_run)
    for r, run in enumerate(runs):
        for e in (0, 1):
            end = run.ends[e]
            if end.kind != "free" or end.skew is not None:
                continue
            p = run.origin + (run.u * run.length if e == 1 else 0.0)
            rw = run.walls[0] if e == 0 else run.walls[-1]
            me = walls[rw.index]
            rel = p - lines.a
            off = rel[:, 1] * lines.u[:, 0] - rel[:, 0] * lines.u[:, 1]  # left of each centre line [m]
            along = rel[:, 0] * lines.u[:, 0] + rel[:, 1] * lines.u[:, 1]
            cos = np.abs(lines.u @ run.u)
            sin = np.sqrt(np.maximum(1 - cos ** 2, 1e-12))
            reach = (me.thickness / 2 + half) / sin + MAX_FACE_GAP  # past its end: an L's through wall
            ok = (cos > TOL_ANGLE) & (cos < 1 - TOL_ANGLE)
            ok &= (np.abs(off) >= half - TOL_NODE) & (np.abs(off) <= half + MAX_FACE_JOINT)
            ok &= (along >= -reach) & (along <= lines.length + reach)
            ok &= np.minimum(lines.z1, me.z1) - np.maximum(lines.z0, me.z0) > TOL_NODE
            ok &= run_of != r
            best = None
            for i in np.flatnonzero(ok):
                w = walls[i]
                skew = line_through(run.origin, run.u, 1 if e == 1 else -1, w.start, _unit(w), float(off[i]))
                # the end as cut, against w's footprint
                s_lo, s_hi = (skew.reach(me.thickness / 2), rw.s1) if e == 0 else (rw.s0, skew.reach(me.thickness / 2))
                poly = clip_rect(min(s_lo, s_hi), max(s_lo, s_hi), -me.thickness / 2, me.thickness / 2, [skew])
                if len(poly) < 3:
                    continue
                ring = shapely.Polygon(run.origin + poly[:, :1] * run.u + poly[:, 1:] * run.n)
                rect = shapely.LineString([w.start, w.end]).buffer(w.thickness / 2, cap_style="flat")
                gap = ring.distance(rect)
                if gap <= MAX_FACE_GAP and (best is None or abs(off[i]) - half[i] < best[0]):
                    best = (abs(off[i]) - half[i], skew, int(i))
            if best is not None:
                run.ends[e] = RunEnd(skew=best[1], skew_wall=best[2])


def wall_footprint(i: int, w: WallGeom, junc: Junctions, shrink: float = 0.0):
    """Wall w's (at position i of the wall list) footprint as laid (its strip between its ends, and the skew ends of its run
    where it has them), ``shrink`` [m] in from its faces: a shapely polygon, site frame [m]."""
    run = junc.runs[junc.wall_run[i]]
    rw = next(m for m in run.walls if m.index == i)
    half = max(w.thickness / 2 - shrink, 1e-6)
    lo, hi, ends = rw.s0, rw.s1, []
    if run.ends[0].skew is not None and abs(rw.s0) < TOL_NODE:
        lo = min(lo, run.ends[0].skew.reach(half))
        ends.append(run.ends[0].skew)
    if run.ends[1].skew is not None and abs(rw.s1 - run.length) < TOL_NODE:
        hi = max(hi, run.ends[1].skew.reach(half))
        ends.append(run.ends[1].skew)
    if not ends:
        return shapely.LineString([w.start, w.end]).buffer(half, cap_style="flat")
    poly = clip_rect(lo, hi, -half, half, ends)
    if len(poly) < 3:
        return shapely.Polygon()
    return shapely.Polygon(run.origin + poly[:, :1] * run.u + poly[:, 1:] * run.n)
