"""Skew wall ends: a run end cut along a line that is not square to the run (oblique junctions).

Where a wall butts at an oblique angle against another wall's face, or two walls meet at an
oblique L, the wall's masonry ends on a line parallel to the other wall's face (see
:mod:`kbts.junctions`). In the run's frame (``s`` along the axis, ``o`` across it, the left
normal, both [m]) such an end line is

    s = s_line + k * o        (k = tan of the line's angle to the square end [-])

and the run's masonry keeps the side towards its own body: ``s >= line`` at the start end
(``side = -1``), ``s <= line`` at the far end (``side = +1``). Courses are laid out to the
line's furthest point across the wall and each piece is clipped by the line: the units at the
end are cut on the skew (trapezoids, or a triangle), and each such piece keeps its cut as
half-planes in its own frame (:data:`NO_CUT` where there is none), so that a brick table
carries the true outline of every piece (:func:`outlines`, :func:`plan_areas`).

Limits: a cut piece smaller than a right triangle whose legs are the minimum cut (or with no
side that long) is merged into its neighbour or left out (:func:`clip_pieces`): a sliver of
mortar at the wall's end, and a piece above it may rest on less than half of its bed (the
layout's warnings count them). Other consumers of the brick
table that take bricks as boxes (the IFC export, the simulation) see a skew piece as its
bounding box.

Pure functions on numpy arrays; no imports from the layout.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

NO_CUT = (0.0, 0.0, 1.0)  # the half-plane 0*X + 0*Y <= 1: everywhere (no cut) [-, -, m]
MIN_AREA_FRACTION = 0.5  # a skew piece covers at least this share of a square of the minimum cut [-]
# (0.5: a right triangle whose legs are both the minimum cut, the smallest piece cut and held)


@dataclass(frozen=True)
class SkewEnd:
    """An end line of a run, in the run's frame: ``s = s_line + k * o`` [m]; ``side`` +1 keeps
    ``s <= line`` (the run's far end), -1 keeps ``s >= line`` (its start)."""

    s_line: float
    k: float
    side: int

    def reach(self, half: float) -> float:
        """The furthest the line gets along the run away from the run's body over ``|o| <= half``
        [m] (a run coordinate: the largest s for the far end, the smallest for the start)."""
        return self.s_line + self.side * abs(self.k) * half

    def inside(self, s: np.ndarray, o: np.ndarray) -> np.ndarray:
        """Whether points (s, o) [m] are on the kept side (within 1 um)."""
        return self.side * (np.asarray(s) - self.s_line - self.k * np.asarray(o)) <= 1e-6


def line_through(origin: np.ndarray, u: np.ndarray, side: int, q: np.ndarray, v: np.ndarray, d: float) -> SkewEnd:
    """The end line, in the frame of a run (``origin`` (2,), unit axis ``u`` (2,)), that is the
    line parallel to the unit direction ``v`` (2,) at signed offset ``d`` [m] from the line
    through ``q`` (2,) (offset along v's left normal): where the run's axis meets it and its
    slope ``k`` across the run."""
    origin, u, q, v = (np.asarray(a, float) for a in (origin, u, q, v))
    n = np.array([-u[1], u[0]])
    m = np.array([-v[1], v[0]])
    um = float(u @ m)
    s_line = (d - float((origin - q) @ m)) / um
    k = float(v @ u) / float(v @ n)
    return SkewEnd(round(s_line, 9), k, side)


def clip_rect(s0: float, s1: float, o0: float, o1: float, ends) -> np.ndarray:
    """The rectangle [s0, s1] x [o0, o1] (run frame) clipped by the end lines ``ends``
    (iterable of :class:`SkewEnd`): its outline as (m, 2) vertices (s, o) counter-clockwise,
    (0, 2) when nothing is left."""
    poly = np.array([[s0, o0], [s1, o0], [s1, o1], [s0, o1]], float)
    for e in ends:
        poly = _clip(poly, e)
        if len(poly) < 3:
            return np.empty((0, 2))
    return poly


def _clip(poly: np.ndarray, e: SkewEnd) -> np.ndarray:
    """``poly`` (m, 2) cut by the half-plane ``side*(s - s_line - k o) <= 0``."""
    return _clip_half_plane(poly, e.side, -e.side * e.k, e.side * e.s_line)


def _clip_half_plane(poly: np.ndarray, a: float, b: float, c: float) -> np.ndarray:
    """Sutherland-Hodgman: the convex polygon ``poly`` (m, 2) cut to ``a x + b y <= c``."""
    f = poly @ np.array([a, b]) - c
    out = []
    m = len(poly)
    for i in range(m):
        p, q = poly[i], poly[(i + 1) % m]
        fp, fq = f[i], f[(i + 1) % m]
        if fp <= 0:
            out.append(p)
        if (fp < 0 < fq) or (fq < 0 < fp):
            out.append(p + fp / (fp - fq) * (q - p))
    return np.array(out).reshape(-1, 2)


def area(poly: np.ndarray) -> float:
    """Area of a polygon (m, 2) [m^2] (shoelace)."""
    if len(poly) < 3:
        return 0.0
    x, y = poly[:, 0], poly[:, 1]
    return 0.5 * abs(float(np.dot(x, np.roll(y, -1)) - np.dot(y, np.roll(x, -1))))


def local_cuts(ends, sc: float, oc: float, header: bool) -> np.ndarray:
    """The end lines ``ends`` (up to two) as half-planes ``a X + b Y <= c`` in a piece's own
    frame: X along its yaw (the run's axis for a stretcher, the run's left normal for a header),
    Y its left normal, origin at its centre (run coordinates sc, oc) [m]. (2, 3); unused rows
    :data:`NO_CUT`."""
    out = np.array([NO_CUT, NO_CUT], float)
    for r, e in enumerate(list(ends)[:2]):
        # side*(s - s_line - k o) <= 0 with s = sc + ds, o = oc + do
        a_s, a_o, c = e.side, -e.side * e.k, -e.side * (sc - e.s_line - e.k * oc)
        if header:  # X = do, Y = -ds
            out[r] = (a_o, -a_s, c)
        else:  # X = ds, Y = do
            out[r] = (a_s, a_o, c)
    return out


def outline_local(along: float, across: float, cuts: np.ndarray) -> np.ndarray:
    """A piece's plan outline in its own frame: the box ``along`` x ``across`` [m] (along its
    yaw) clipped by its ``cuts`` (2, 3) half-planes; (m, 2) [m]."""
    hx, hy = along / 2, across / 2
    poly = np.array([[-hx, -hy], [hx, -hy], [hx, hy], [-hx, hy]], float)
    for a, b, c in np.asarray(cuts, float).reshape(-1, 3):
        if a == 0.0 and b == 0.0:
            continue
        poly = _clip_half_plane(poly, a, b, c)
        if len(poly) < 3:
            return np.empty((0, 2))
    return poly


def is_cut(cuts: np.ndarray | None, n: int) -> np.ndarray:
    """Which of n pieces carry a skew cut (``cuts`` (n, 2, 3) or None) [bool]."""
    if cuts is None:
        return np.zeros(n, bool)
    c = np.asarray(cuts, float).reshape(n, 2, 3)
    return np.any((c[:, :, 0] != 0) | (c[:, :, 1] != 0), axis=1)


def outlines(t, idx) -> list[np.ndarray]:
    """Plan outlines in the site frame of bricks ``idx`` of a brick table ``t`` (with
    ``x, y, yaw, along, across, header`` and optional ``cut``): (m, 2) each [m]. A header's
    box is its brick turned across the wall (``across`` x ``along`` along its yaw)."""
    out = []
    cuts = getattr(t, "cut", None)
    for i in np.atleast_1d(idx):
        i = int(i)
        hdr = bool(np.asarray(t.header)[i])
        a, c = float(np.asarray(t.along)[i]), float(np.asarray(t.across)[i])
        lx, ly = (c, a) if hdr else (a, c)
        poly = outline_local(lx, ly, cuts[i] if cuts is not None else np.array([NO_CUT, NO_CUT]))
        yaw = float(np.asarray(t.yaw)[i])
        cy, sy = np.cos(yaw), np.sin(yaw)
        rot = np.array([[cy, -sy], [sy, cy]])
        out.append(poly @ rot.T + np.array([float(np.asarray(t.x)[i]), float(np.asarray(t.y)[i])]))
    return out


def plan_areas(t) -> np.ndarray:
    """Each brick's bed area as cut [m^2]: ``along * across``, and the clipped outline's area
    for pieces cut on the skew."""
    n = len(np.asarray(t.along))
    a = np.asarray(t.along, float) * np.asarray(t.across, float)
    sk = np.flatnonzero(is_cut(getattr(t, "cut", None), n))
    for i, poly in zip(sk, outlines(t, sk)):
        a[i] = area(poly)
    return a


def skew_angle(cuts: np.ndarray, header: bool) -> float:
    """The angle of a piece's skew cut to a cut square to its wall [rad] (the largest of its
    cuts; 0 for none): a square cut of a stretcher is ``a X <= c``, of a header ``b Y <= c``."""
    out = 0.0
    for a, b, _ in np.asarray(cuts, float).reshape(-1, 3):
        if a != 0.0 or b != 0.0:
            out = max(out, float(np.arctan2(abs(a), abs(b)) if header else np.arctan2(abs(b), abs(a))))
    return out


__all__ = ["MIN_AREA_FRACTION", "NO_CUT", "SkewEnd", "area", "clip_pieces", "clip_rect", "is_cut", "line_through", "local_cuts",
           "outline_local", "outlines", "plan_areas", "skew_angle"]


def clip_pieces(ends, s0, s1, o0, o1, header, course, unit_along, min_len: float):
    """Course pieces of a run (blanks [s0, s1] x [o0, o1] in the run frame [m], ``header``
    [bool], ``course`` [int]; ``unit_along``: the whole unit's extent along the run of each
    [m]) cut by the run's skew end lines ``ends`` (:class:`SkewEnd` list).

    A piece beyond a line is dropped; a piece the line crosses is cut on the skew and takes
    the cut outline's bounding box as its blank. A cut piece smaller than a right triangle whose
    legs are the minimum cut (``min_len`` [m]; :data:`MIN_AREA_FRACTION` of its square), or with no
    side as long as the minimum cut, is merged into its neighbour of the course
    (towards the run's body) where the two fit in one unit, else left out (its wedge is
    filled with mortar) and counted.

    Returns (keep [bool], s0, s1, o0, o1 [m], cuts (n, 2, 3): :func:`local_cuts` of each
    kept piece, ``dropped`` (the number of small pieces left out), ``dropped_area`` [m^2])."""
    s0, s1, o0, o1 = (np.array(a, float) for a in (s0, s1, o0, o1))
    header = np.asarray(header, bool)
    course = np.asarray(course)
    unit_along = np.broadcast_to(np.asarray(unit_along, float), s0.shape)
    n = len(s0)
    keep = np.ones(n, bool)
    cuts = np.tile(np.array([NO_CUT, NO_CUT], float), (n, 1, 1))
    if not ends or not n:
        return keep, s0, s1, o0, o1, cuts, 0, 0.0
    crossed = np.zeros((n, len(ends)), bool)
    for c, e in enumerate(ends):
        for ss, oo in ((s0, o0), (s1, o0), (s0, o1), (s1, o1)):
            crossed[:, c] |= ~e.inside(ss, oo)
    todo = list(np.flatnonzero(crossed.any(axis=1)))
    dropped, lost = 0, 0.0

    def clip(i: int) -> np.ndarray:
        return clip_rect(s0[i], s1[i], o0[i], o1[i], [e for c, e in enumerate(ends) if crossed[i, c]])

    done = set()
    while todo:
        i = int(todo.pop(0))
        if i in done or not keep[i]:
            continue
        poly = clip(i)
        if len(poly) < 3:
            keep[i] = False
            done.add(i)
            continue
        a = area(poly)
        ext = max(np.ptp(poly[:, 0]), np.ptp(poly[:, 1]))
        if a < MIN_AREA_FRACTION * min_len * min_len - 1e-12 or ext < min_len - 1e-9:
            # towards the body: the far end's pieces merge backwards, the start's forwards
            far = any(ends[c].side > 0 for c in np.flatnonzero(crossed[i]))
            same = np.flatnonzero(keep & (course == course[i]) & (np.abs(o0 - o0[i]) < 1e-6)
                                  & (np.abs(o1 - o1[i]) < 1e-6) & (header == header[i]))
            same = same[same != i]
            j = None
            if len(same):
                if far:
                    cand = same[s1[same] <= s0[i] + 1e-6]
                    j = int(cand[np.argmax(s1[cand])]) if len(cand) else None
                else:
                    cand = same[s0[same] >= s1[i] - 1e-6]
                    j = int(cand[np.argmin(s0[cand])]) if len(cand) else None
            if j is not None and max(s1[i], s1[j]) - min(s0[i], s0[j]) <= unit_along[j] + 1e-6:
                s0[j], s1[j] = min(s0[i], s0[j]), max(s1[i], s1[j])
                crossed[j] |= crossed[i]
                keep[i] = False
                done.add(i)
                done.discard(j)
                todo.insert(0, j)
                continue
            keep[i] = False
            dropped += 1
            lost += a
            done.add(i)
            continue
        s0[i], s1[i] = float(poly[:, 0].min()), float(poly[:, 0].max())
        o0[i], o1[i] = float(poly[:, 1].min()), float(poly[:, 1].max())
        # the lines that still cut the bounding box
        lines = [e for c, e in enumerate(ends) if crossed[i, c]
                 and not all(e.inside(ss, oo) for ss in (s0[i], s1[i]) for oo in (o0[i], o1[i]))]
        cuts[i] = local_cuts(lines, (s0[i] + s1[i]) / 2, (o0[i] + o1[i]) / 2, bool(header[i]))
        done.add(i)
    return keep, s0, s1, o0, o1, cuts, dropped, lost


def support_fractions(t) -> np.ndarray:
    """The brick table ``t``'s ``support_fraction`` with the pieces cut on the skew, and the
    pieces resting on them, measured on their true outlines: the share of the piece's bed
    (outline area) over the union of its supporting bricks' outlines [-]. Pieces resting on a
    lintel keep their rectangle figure."""
    n = len(t)
    frac = np.array(t.support_fraction, float)
    skew = is_cut(getattr(t, "cut", None), n)
    if not skew.any():
        return frac
    import shapely

    ptr, idx = np.asarray(t.support_ptr), np.asarray(t.support_idx)
    owner = np.repeat(np.arange(n), np.diff(ptr))
    on_skew = np.zeros(n, bool)
    if len(idx):
        bricks = idx < n
        on_skew[owner[bricks][skew[idx[bricks]]]] = True
    todo = np.flatnonzero((skew | on_skew) & (np.asarray(t.course) > 1))
    cache: dict[int, object] = {}

    def poly(k: int):
        if k not in cache:
            cache[k] = shapely.Polygon(outlines(t, [k])[0])
        return cache[k]

    for i in todo.tolist():
        sup = idx[ptr[i]:ptr[i + 1]]
        if np.any(sup >= n):
            continue
        own = poly(i)
        if own.area <= 0:
            continue
        under = shapely.union_all([poly(int(k)) for k in sup]) if len(sup) else shapely.Polygon()
        frac[i] = min(1.0, own.intersection(under).area / own.area)
    return frac


__all__ += ["support_fractions"]
