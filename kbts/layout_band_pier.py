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
over the pairs of last joints); each stretcher band's joints then anywhere on the lattice at
least the lap from the other course type's header joints (the header bands under and over it)
and from the courses next to the pier, the fewest cuts (:func:`_stretchers`; its own course's
header joints are such places, and were the only ones tried before). The courses under and over the pier set the joints that their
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
ENDS = 24  # end states of the header bands' DP (the best first) whose stretcher bands are laid [count]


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


def _banned(X: np.ndarray, bans) -> np.ndarray:
    """Where lattice points ``X`` fall in one of the intervals ``bans`` ((lo, hi) [m])."""
    out = np.zeros(len(X), bool)
    for lo, hi in bans:
        out |= (X >= lo - EPS) & (X < hi - EPS)
    return out


def _stretchers(a: float, b: float, avoid: np.ndarray, s: Rows, lap: float, bans=()) -> tuple[list, int] | None:
    """The stretcher band's joints on the :data:`RES` lattice over [a, b], each at least ``lap``
    from ``avoid`` (the header joints of the other course type, whose header bands lie over and
    under this band, and the perpends of the courses next to the pier's courses of this type),
    every piece in ``s``'s bounds, the fewest cut, then the fewest pieces; (joints, cuts) or
    None. (The band's joints on its own course's header joints keep the lap too, but held to
    them a band of an 800 mm pier took two cuts where one does: 1.5-brick pier 2600 mm, every
    other course.) Solved level by level: ``P[c][x]``, the fewest pieces from a to a joint at
    lattice point x with at most c cuts (the standard steps closed over, then one cut step
    from level c - 1)."""
    m = int(np.floor((b - a) / RES + 1e-6)) + 1
    X = a + RES * np.arange(m)
    av = np.asarray(avoid, float)
    allowed = np.ones(m, bool) if not len(av) else np.min(np.abs(X[:, None] - av[None, :]), axis=1) >= lap - EPS
    allowed &= ~_banned(X, bans)
    first, last = X - a - s.j / 2, b - X - s.j / 2
    ok_first, ok_last = _ok(first, s) & allowed, _ok(last, s) & allowed
    cut_first, cut_last = _cut(first, s.std), _cut(last, s.std)
    # interior pieces: lattice offsets o with o * RES - j in bounds; standard where near a standard length
    offs = np.arange(int(np.ceil((s.pmin + s.j) / RES - 1e-6)), int(np.floor((s.pmax + s.j) / RES + 1e-6)) + 1)
    if not len(offs) or m < 2:
        return None
    std_offs = offs[_cut(offs * RES - s.j, s.std) == 0]
    inf = np.inf

    def shift(v, o):  # v[x - o] at x (inf where x - o < 0)
        out = np.full(m, inf)
        if o < m:
            out[o:] = v[:m - o]
        return out

    def window_min(v):  # min over o in offs of v[x - o]
        pad = np.concatenate((np.full(offs[-1], inf), v))
        win = np.lib.stride_tricks.sliding_window_view(pad, len(offs))  # win[x][i] = pad[x + i] = v[x + i - offs[-1]]
        return win[:m].min(axis=1)

    levels = []
    for c in range(m):
        cur = np.where(ok_first & (cut_first <= c), 1.0, inf)
        if levels:
            cur = np.minimum(cur, window_min(levels[-1]) + 1)
        cur[~allowed] = inf
        while True:  # close over the standard steps
            nxt = cur.copy()
            for o in std_offs:
                nxt = np.minimum(nxt, shift(cur, int(o)) + 1)
            nxt[~allowed] = inf
            if np.array_equal(nxt, cur):
                break
            cur = nxt
        levels.append(cur)
        # the end: a last piece to b after a joint reached with c - cut_last cuts
        tot = np.full(m, inf)
        for cl in (0, 1):
            if c - cl >= 0:
                tot = np.where(ok_last & (cut_last == cl), np.minimum(tot, levels[c - cl] + 1), tot)
        if np.isfinite(tot).any():
            break
        if len(levels) > 1 and np.array_equal(levels[-1], levels[-2]):
            return None  # (another cut reaches nothing new)
    k = int(np.argmin(tot))
    c = len(levels) - 1 - int(cut_last[k])
    out = [float(X[k])]
    v = levels[c][k]
    while v > 1:
        prev = None
        for o in std_offs:
            y = k - int(o)
            if y >= 0 and levels[c][y] == v - 1:
                prev = (y, c)
                break
        if prev is None:
            ys = k - offs
            ys = ys[ys >= 0]
            y = ys[levels[c - 1][ys] == v - 1][0]
            prev = (int(y), c - 1)
        k, c = prev
        v -= 1
        out.append(float(X[k]))
    return out[::-1], len(levels) - 1


def solve(a: float, b: float, h: Rows, s: Rows, lap: float, forb: tuple, bans: tuple = ((), ()),
          max_len: float = MAX_LEN, starts: tuple | None = None) -> BandPier | None:
    """The pier [a, b] laid in two course types (module docstring): header bands of ``h``,
    stretcher bands of ``s``, joints of the two types' header bands alternating at least ``lap``
    apart, each type's joints at least ``lap`` from ``forb[t]`` (the perpends of the courses
    next to the pier's courses of type t) and outside ``bans[t]`` ((band "H" or "S", lo, hi):
    joints of that band of type t not in [lo, hi)) [m]; none longer than ``max_len`` [m]. The
    fewest cut pieces; None where there is none. ``starts``: where each band's first piece
    begins instead of ``a`` (((type 0's header, stretcher), (type 1's ...)) [m], each at or past
    ``a``: the joints before them kept, :mod:`kbts.band_free_end`)."""
    hs = (a, a) if starts is None else (starts[0][0], starts[1][0])
    L = b - a
    if L > max_len or L < 2 * h.pmin + h.j:
        return None
    m = int(np.floor(L / RES + 1e-6)) + 1
    X = a + RES * np.arange(m)
    # a joint of type t may stand at X where it keeps the lap from forb[t]
    free = []
    for t in (0, 1):
        f = np.asarray(forb[t], float)
        free.append(np.ones(m, bool) if not len(f) else np.min(np.abs(X[:, None] - f[None, :]), axis=1) >= lap - EPS)
        free[t] &= ~_banned(X, [(lo, hi) for band, lo, hi in bans[t] if band == "H"])
    dlo = int(np.ceil(lap / RES - 1e-6))  # the gap to the other type's joint before [lattice steps]
    phi = int(np.floor((h.pmax + h.j) / RES + 1e-6))
    dhi = phi - dlo
    if dhi < dlo:
        return None
    D = np.arange(dlo, dhi + 1)  # offsets cur - prev
    nd = len(D)
    first = [X - hs[t] - h.j / 2 for t in (0, 1)]  # a joint's distance from its band's start (its first piece)
    last = b - X - h.j / 2
    ok_first, ok_last = [_ok(f, h) for f in first], _ok(last, h)
    cut_first, cut_last = [_cut(f, h.std) for f in first], _cut(last, h.std)
    # a band's piece between its joints before and after the other type's joint: D[d] + D[e] steps
    own = (D[:, None] + D[None, :]) * RES - h.j
    C = np.where(_ok(own, h), _cut(own, h.std) + PIECE, np.inf)
    ends = []  # (cost, t0, par, x, d) of every finite end state
    backs = {}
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
                    start = okp & ok_first[1 - t][pv] & ok_first[t][x] & free[1 - t][pv]
                    c0 = np.where(start, cut_first[1 - t][pv] + cut_first[t][x], np.inf)
                    use = c0 < cand
                    V[par][x] = np.where(use, c0, cand)
                    B[par][x] = np.where(use, -1, e)
                else:
                    V[par][x] = cand
                    B[par][x] = e
        backs[t0] = B
        # the end: the last two joints (one of each type), both pieces to b
        for par in (0, 1):
            xs = np.flatnonzero(ok_last)
            if not len(xs):
                continue
            P = xs[:, None] - D[None, :]
            okp = P >= 0
            c = V[par][xs] + np.where(okp & ok_last[np.where(okp, P, 0)], cut_last[np.where(okp, P, 0)], np.inf) \
                + cut_last[xs][:, None]
            flat = c.ravel()
            top = np.argsort(flat, kind="stable")[:ENDS]
            ends += [(float(flat[f]), t0, par, int(xs[f // nd]), int(f % nd)) for f in top if np.isfinite(flat[f])]
    if not ends:
        return None
    # the header bands of the best end states (each traced back), each with its stretcher bands:
    # the fewest cuts of both (the header bands' optimum alone left a stretcher band two cuts
    # where another arrangement of as many header cuts leaves one: 1.5-brick pier 2600 mm)
    ends.sort(key=lambda e: (e[0], e[1:]))
    out = None
    for cost, t0, par, x, di in ends[:ENDS]:
        if out is not None and int(round(cost)) >= out.cuts:
            break  # (the header bands alone already cut as many)
        back = backs[t0]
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
        cuts = int(round(cost))
        st = []
        for t in (0, 1):
            avoid = np.concatenate((hj[1 - t], np.asarray(forb[t], float)))
            got = _stretchers(a if starts is None else starts[t][1], b, avoid, s, lap,
                              [(lo, hi) for band, lo, hi in bans[t] if band == "S"])
            if got is None:
                break
            st.append(np.asarray(got[0]))
            cuts += got[1]
        if len(st) == 2 and (out is None or cuts < out.cuts):
            out = BandPier(a, b, hj, tuple(st), cuts)
    return out


__all__ = ["BandPier", "Rows", "solve"]
