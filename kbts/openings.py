"""Openings and lintels: which courses an opening interrupts and where its lintel sits.

Course k (1-based) of a wall has its bricks' underside at ``base_z + bed + (k-1)*c`` and top at
``base_z + k*c``, with c = brick height + bed joint. An opening (``offset``, ``width`` along the
wall, ``sill`` and ``head`` above ``base_z``, all [m]) interrupts every course whose bricks
would overlap it. Its lintel (from the catalogue, :meth:`kbts.catalog.Catalog.lintel_for`) sits
on a bed joint on the course below the first course whose underside is at or above the head, so
neither bricks nor the lintel enter the opening; it occupies as many course slots as its height
needs, with at least the lintel's ``min_bearing`` on both sides, shifted within that so its end
joints fall clear of the perpends of the courses below and above it, and the courses
above rest on it. Bricks beside a lintel stop one head joint short of its ends.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from kbts.catalog import TOL_WIDTH, LintelType

EPS = 1e-6  # 1 um [m]


@dataclass(frozen=True)
class OpeningSpan:
    """An opening in run coordinates: s0..s1 along the run [m], sill/head above base [m]."""

    wall_index: int
    opening_index: int
    id: str
    s0: float
    s1: float
    sill: float
    head: float


@dataclass(frozen=True)
class LintelPlacement:
    """A lintel over one opening, in run coordinates. s0..s1 its ends [m]; course: the first
    course slot it occupies; courses: how many slots; bearing: on each side [m]."""

    id: str
    wall_index: int
    opening: OpeningSpan
    type: LintelType
    s0: float
    s1: float
    course: int
    courses: int
    bearing: float
    openings: tuple[str, ...] = ()  # ids of the openings it spans (one, or several over narrow piers)
    # the end joints' distance to the nearest perpend of the courses below and above, capped at
    # the bond's lap [m]; negative where a piece beside an end would be under the minimum
    clearance: float = math.inf


def blocked_courses(sill: float, head: float, h: float, bed: float, n: int) -> range:
    """Courses (1-based) whose bricks would overlap an opening from ``sill`` to ``head``."""
    c = h + bed
    first = max(1, math.floor(sill / c + EPS) + 1)  # first course whose top is above the sill
    last = min(n, lintel_course(head, h, bed) - 1)
    return range(first, last + 1)


def lintel_course(head: float, h: float, bed: float) -> int:
    """The first course whose bricks' underside is at or above ``head``: the lintel's slot."""
    c = h + bed
    return max(1, math.ceil((head - bed) / c - EPS) + 1)


def lintel_slots(lintel_height: float, h: float, bed: float) -> int:
    """Course slots a lintel ``lintel_height`` high fills (1 up to a brick height)."""
    c = h + bed
    return max(1, math.ceil((lintel_height - h) / c - EPS) + 1)


TOL_SLOT = 3e-3  # 3 mm: a lintel this close to whole course slots fills them [m]


def choose_lintel(catalog, span: float, width: float, h: float, bed: float) -> LintelType:
    """The catalogue lintel for a clear ``span`` in a wall ``width`` thick with courses
    ``h`` + ``bed`` high [m]: as :meth:`kbts.catalog.Catalog.lintel_for` (which raises the
    error when none spans it), but preferring lintels whose height fills whole course slots
    (n*(h + bed) - bed), so the course above rests on it, then the shortest."""
    first = catalog.lintel_for(span, width, course_height=h)
    c = h + bed

    def fills(lt: LintelType) -> bool:
        n = lintel_slots(lt.height, h, bed)
        return abs(n * c - bed - lt.height) <= TOL_SLOT

    if fills(first):
        return first
    cands = [lt for lt in catalog.lintels.values()
             if abs(lt.width - width) <= TOL_WIDTH and lt.max_span >= span - 1e-9 and fills(lt)]
    if not cands:
        return first
    return min(cands, key=lambda lt: (round(abs(lt.width - width) * 1e3), round(lt.length, 6),
                                      lt.material != "concrete", lt.id))


ACCEPT_TRIES = 120  # placements tried in turn against place_lintel's ``accept`` [count]


def place_lintel(op: OpeningSpan, lintel: LintelType, course: int, h: float, bed: float, lintel_id: str,
                 joints: np.ndarray | None = None, j: float = 0.0, q: float = 0.0,
                 own: list[np.ndarray] | None = None, pmin: float = 0.0,
                 lo: float = -np.inf, hi: float = np.inf, accept=None) -> LintelPlacement | None:
    """Place ``lintel`` over ``op``, in course slot ``course`` (its first), with at least
    ``min_bearing`` on both sides.

    Centred, unless the bond grid is given: ``joints`` (sorted head-joint positions of the
    courses just below and above the lintel [m]) and ``own`` (those of each course the lintel
    sits in). Then the bearing on each side is chosen so that the joint at each lintel end
    keeps at least ``q`` from ``joints`` and leaves the bricks beside it in its own courses
    either whole (the end joint on the grid) or no shorter than ``pmin``; among the placements
    that do, the most central wins. ``lo`` / ``hi``: the lintel stays within [lo, hi] [m]
    (its neighbours); None when it cannot. ``accept(s0, s1)``: whether the masonry under the
    lintel's ends can be laid to lap them; the best-scored placements are tried in turn
    (``ACCEPT_TRIES``) and the first it accepts is taken, the best one where it accepts none."""
    spare = lintel.length - (op.s1 - op.s0)
    # left bearing: at least min_bearing each side, ends within [lo, hi]
    b_lo = max(lintel.min_bearing, op.s1 + spare - hi)
    b_hi = min(spare - lintel.min_bearing, op.s0 - lo)
    if b_lo > b_hi + 1e-9:
        return None
    left = min(max(spare / 2, b_lo), b_hi)
    clearance = math.inf
    if joints is not None and b_hi - b_lo > 1e-4:
        cand = np.arange(b_lo, b_hi + 1e-9, 5e-4)
        yl = op.s0 - cand - j / 2
        yr = op.s1 + (spare - cand) + j / 2
        score = np.zeros(len(cand))
        for y, outward in ((yl, -1.0), (yr, 1.0)):
            clear = _dist(y, joints) if len(joints) else np.full(len(y), q)
            ok = np.ones(len(y), bool)
            on_grid = np.zeros(len(y), bool)
            for g in own or []:
                if not len(g):
                    continue
                d = _dist_side(y, g, outward)
                on = d < 1e-4
                ok &= on | (d - j >= pmin - 1e-9)
                on_grid |= on
            s_end = np.where(ok, np.minimum(clear, q) + 1e-3 * on_grid, -1.0)
            score = s_end if outward < 0 else np.minimum(score, s_end)
        key = score - 1e-4 * np.abs(cand - spare / 2)  # then prefer centred
        best = int(np.argmax(key))
        if accept is not None:
            for i in np.argsort(-key, kind="stable")[:ACCEPT_TRIES]:
                if score[i] < 0:
                    break
                if accept(op.s0 - float(cand[i]), op.s1 + spare - float(cand[i])):
                    best = int(i)
                    break
        left = float(cand[best])
        clearance = float(score[best])
    return LintelPlacement(
        id=lintel_id, wall_index=op.wall_index, opening=op, type=lintel,
        s0=op.s0 - left, s1=op.s1 + (spare - left),
        course=course, courses=lintel_slots(lintel.height, h, bed),
        bearing=min(left, spare - left), openings=(op.id,), clearance=clearance)


def _dist_side(x: np.ndarray, pts: np.ndarray, side: float) -> np.ndarray:
    """Distance from each x to the nearest of ``pts`` on the given side (+1 above, -1 below)
    or at x itself [m]."""
    if side > 0:
        i = np.searchsorted(pts, x - 1e-9)
        v = pts[np.clip(i, 0, len(pts) - 1)]
        return np.where(i < len(pts), v - x, np.inf)
    i = np.searchsorted(pts, x + 1e-9) - 1
    v = pts[np.clip(i, 0, len(pts) - 1)]
    return np.where(i >= 0, x - v, np.inf)


def _dist(x: np.ndarray, pts: np.ndarray) -> np.ndarray:
    i = np.searchsorted(pts, x)
    a = pts[np.clip(i - 1, 0, len(pts) - 1)]
    b = pts[np.clip(i, 0, len(pts) - 1)]
    return np.minimum(np.abs(x - a), np.abs(b - x))
