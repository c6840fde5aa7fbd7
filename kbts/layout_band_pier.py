"""A pier of a wall one and a half bricks thick laid for EN 1996-1-1 8.1.4 laps (issue 15 item 6).

A pier of such a wall (:mod:`kbts.bond_bands`: per course a band of headers and a band of
stretchers, swapped course to course) between two faces (a stop end and a reveal, two reveals)
has its courses' units over every band of the course below they lie over (:mod:`kbts.laps`):
the header band of a course lies over both bands of the next, its stretcher band over the
other course's header band only. So every joint of one course's header band keeps the lap
from every joint of the next course's header band, and each stretcher band's joints from the
header band of the courses next to it. Two stop ends a length apart that is not a whole number
of quarter bricks leave the bond's grid from one end off the grid from the other; a single
band cannot take the difference where the course next to it is laid from the grid, and the
bands re-laid one at a time (:mod:`kbts.layout_lap_search`) keep the laps as they find them.

Here the pier's two course types are laid together, on a :data:`RES` lattice: the header
bands' joints of the two types alternate along the pier (with the lap of 40 mm and headers at
most ``w + jh`` apart no two joints of one band can stand side by side without the other
band's joint between them breaking its own bounds), each consecutive pair at least the lap
apart and each header band's pieces within its bounds (closers and cut headers where the grid
does not fit), the fewest pieces cut to no standard length (:func:`solve`, dynamic programming
over the pairs of last joints); each stretcher band's joints then on joints of its own course's
header band (so they keep the lap from the other course's header band), the fewest cuts
(:func:`_stretchers`). The courses under and over the pier set the joints that their
neighbours in the pier keep clear of. Every course of one type is laid alike. Where
:func:`solve` finds nothing, no arrangement of this kind exists on the lattice. Positions along
the run [m].
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

RES = 1e-3  # joint positions tried, this far apart [m]
EPS = 1e-9  # [m]
TOL_STD = 1.5e-3  # a piece this close to a standard length is not a cut [m]
PIECE = 1e-3  # a piece's cost beside a cut's 1: of as many cuts, the fewest pieces
MAX_LEN = 3.0  # longest pier searched [m] (the lattice DP is O(length x offsets^2))


@dataclass(frozen=True)
class Rows:
    """The bounds of one band's pieces: shortest and longest [m], head joint [m], standard lengths [m]."""

    pmin: float
    pmax: float
    j: float
    std: tuple


@dataclass(frozen=True)
class BandPier:
    """A pier's arrangement: per course type (0 and 1: the first and the second type of the
    pier, bottom up) the joint centres of its header band and of its stretcher band [m]."""

    a: float
    b: float
    header: tuple  # (joints of type 0, joints of type 1)
    stretcher: tuple
    cuts: int

    def pieces(self, t: int, band: str, jh: float, js: float) -> tuple[np.ndarray, np.ndarray]:
        """(starts, ends) of course type t's ``band`` ("H" or "S") [m]."""
        y = np.asarray(self.header[t] if band == "H" else self.stretcher[t], float)
        j = jh if band == "H" else js
        return np.concatenate(([self.a], y + j / 2)), np.concatenate((y - j / 2, [self.b]))


def _cut(length: np.ndarray, std: tuple) -> np.ndarray:
    length = np.asarray(length, float)
    if not std:
        return np.ones(length.shape, np.int64)
    return (np.min(np.abs(length[..., None] - np.asarray(std)[None, :]), axis=-1) > TOL_STD).astype(np.int64)


def _ok(length, r: Rows) -> np.ndarray:
    length = np.asarray(length, float)
    return (length >= r.pmin - EPS) & (length <= r.pmax + EPS)


def _stretchers(a: float, b: float, hj: np.ndarray, s: Rows) -> tuple[list, int] | None:
    """A subset of header joints ``hj`` (sorted) as the stretcher band's joints: every piece in
    ``s``'s bounds, the fewest cut; (joints, cuts) or None."""
    pts = np.concatenate(([a - s.j / 2], hj, [b + s.j / 2]))
    n = len(pts)
    best = np.full(n, np.inf)
    back = np.full(n, -1)
    best[0] = 0
    for i in range(1, n):
        ln = pts[i] - pts[:i] - s.j
        ok = _ok(ln, s) & np.isfinite(best[:i])
        if not ok.any():
            continue
        c = np.where(ok, best[:i] + _cut(ln, s.std) + PIECE, np.inf)  # (of as many cuts, the fewest pieces)
        m = int(np.argmin(c))
        best[i], back[i] = c[m], m
    if not np.isfinite(best[-1]):
        return None
    out, i = [], n - 1
    while back[i] > 0:
        i = int(back[i])
        out.append(float(pts[i]))
    return out[::-1], int(round(best[-1]))


def solve(a: float, b: float, h: Rows, s: Rows, lap: float, forb: tuple) -> BandPier | None:
    """The pier [a, b] laid in two course types (module docstring): header bands of ``h``,
    stretcher bands of ``s``, joints of the two types' header bands alternating at least ``lap``
    apart, each type's joints at least ``lap`` from ``forb[t]`` (the perpends of the courses
    next to the pier's courses of type t) [m]. The fewest cut pieces; None where there is none."""
    L = b - a
    if L > MAX_LEN or L < 2 * h.pmin + h.j:
        return None
    m = int(np.floor(L / RES + 1e-6)) + 1
    X = a + RES * np.arange(m)
    # a joint of type t may stand at X where it keeps the lap from forb[t]
    free = []
    for t in (0, 1):
        f = np.asarray(forb[t], float)
        free.append(np.ones(m, bool) if not len(f) else np.min(np.abs(X[:, None] - f[None, :]), axis=1) >= lap - EPS)
    dlo = int(np.ceil(lap / RES - 1e-6))  # the gap to the other type's joint before [lattice steps]
    phi = int(np.floor((h.pmax + h.j) / RES + 1e-6))
    dhi = phi - dlo
    if dhi < dlo:
        return None
    D = np.arange(dlo, dhi + 1)  # offsets cur - prev
    nd = len(D)
    first = X - a - h.j / 2  # a joint's distance from a (the first piece of its band)
    last = b - X - h.j / 2
    ok_first, ok_last = _ok(first, h), _ok(last, h)
    cut_first, cut_last = _cut(first, h.std), _cut(last, h.std)
    # a band's piece between its joints before and after the other type's joint: D[d] + D[e] steps
    own = (D[:, None] + D[None, :]) * RES - h.j
    C = np.where(_ok(own, h), _cut(own, h.std) + PIECE, np.inf)
    best = None
    for t0 in (0, 1):  # the type whose joint comes first
        # V[par][x, d]: fewest cuts with the joint at X[x] of type (t0 + par) % 2 and the one
        # before it (the other type's) at X[x - D[d]]; B: the d of the state before (-1: the start)
        V = [np.full((m, nd), np.inf), np.full((m, nd), np.inf)]
        B = [np.full((m, nd), -2, np.int64), np.full((m, nd), -2, np.int64)]
        for x in range(int(dlo), m):
            prev = x - D
            okp = prev >= 0
            pv = np.where(okp, prev, 0)
            for par in (0, 1):
                t = (t0 + par) % 2
                if not free[t][x]:
                    continue
                M = V[1 - par][pv] + C  # (d, e)
                e = np.argmin(M, axis=1)
                cand = np.where(okp, M[np.arange(nd), e], np.inf)
                if par == 1:  # the second joint: the pier's first two (one of each type), both pieces from a
                    start = okp & ok_first[pv] & ok_first[x] & free[1 - t][pv]
                    c0 = np.where(start, cut_first[pv] + cut_first[x], np.inf)
                    use = c0 < cand
                    V[par][x] = np.where(use, c0, cand)
                    B[par][x] = np.where(use, -1, e)
                else:
                    V[par][x] = cand
                    B[par][x] = e
        # the end: the last two joints (one of each type), both pieces to b
        for par in (0, 1):
            xs = np.flatnonzero(ok_last)
            if not len(xs):
                continue
            P = xs[:, None] - D[None, :]
            okp = P >= 0
            c = V[par][xs] + np.where(okp & ok_last[np.where(okp, P, 0)], cut_last[np.where(okp, P, 0)], np.inf) \
                + cut_last[xs][:, None]
            if not np.isfinite(c).any():
                continue
            i, di = np.unravel_index(int(np.argmin(c)), c.shape)
            if best is None or c[i, di] < best[0]:
                best = (float(c[i, di]), t0, par, int(xs[i]), int(di), B)
    if best is None:
        return None
    _, t0, par, x, di, back = best
    seq = [(x, (t0 + par) % 2)]
    while True:
        p = int(x - D[di])
        e = int(back[par][x, di])
        seq.append((p, (t0 + 1 - par) % 2))
        if e == -1:
            break
        x, di, par = p, e, 1 - par
    joints = ([], [])
    for xi, t in seq[::-1]:
        joints[t].append(float(X[xi]))
    hj = tuple(np.asarray(joints[t]) for t in (0, 1))
    cuts = int(round(best[0]))
    st = []
    for t in (0, 1):
        got = _stretchers(a, b, hj[t], s)
        if got is None:
            return None
        st.append(np.asarray(got[0]))
        cuts += got[1]
    return BandPier(a, b, hj, tuple(st), cuts)


__all__ = ["BandPier", "Rows", "solve"]
