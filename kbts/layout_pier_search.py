"""Every arrangement of a narrow pier's courses, searched for EN 1996-1-1 8.1.4 laps (issue 15 item 6).

A pier (the same segment [a, b] course after course between two faces: a wall end and a
reveal, two reveals) at most three pieces wide has few arrangements per course: one piece
(a header, or a pair of bats side by side at a stop end), two or three pieces, each end piece
from the minimum cut to a whole unit (to a three-quarter bat pair at a stop end,
:func:`kbts.stop_ends.bat_ends`), inner pieces from the minimum cut to a whole unit, joints on
a :data:`RES` lattice. Here all of them are enumerated (:func:`arrangements`) and the courses
of the pier chained by dynamic programming (:func:`solve`): an arrangement of one course fits
the next where every joint of each is at least the EN lap from every joint of the other (the
faces at a and b are the same in every course: a stop end over a stop end); the bottom course
against the perpends of the course under the pier, the top course against those of the course
over it. Where :func:`solve` finds no chain, none exists on the lattice for those two courses:
that is the search the layout's lap warning names. Positions along the run [m].
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

RES = 2e-3  # joint positions tried, this far apart [m]
EPS = 1e-9  # [m]
TOL_STD = 1.5e-3  # a piece this close to a standard length is not a cut [m]


@dataclass(frozen=True)
class Pier:
    """One pier's arrangements: ``joints`` (N, 2) joint centres [m] (NaN: none), ``pieces``
    (N,) of them, ``cuts`` (N,) pieces not of a standard length."""

    a: float
    b: float
    j: float
    joints: np.ndarray
    pieces: np.ndarray
    cuts: np.ndarray

    def __len__(self) -> int:
        return len(self.pieces)

    def split(self, n: int) -> tuple[np.ndarray, np.ndarray]:
        """(starts, ends) of arrangement n [m]."""
        y = self.joints[n][~np.isnan(self.joints[n])]
        return np.concatenate(([self.a], y + self.j / 2)), np.concatenate((y - self.j / 2, [self.b]))


def fits(b: float, a: float, pend: float, pmax: float, j: float, end_max: tuple[float, float]) -> bool:
    """Whether [a, b] is narrow enough for :func:`arrangements` (three pieces at most)."""
    return b - a <= end_max[0] + end_max[1] + pmax + 2 * j + EPS and b - a >= pend - EPS


def arrangements(a: float, b: float, pend: float, pmax: float, j: float, end_max: tuple[float, float],
                 std: np.ndarray) -> Pier:
    """Every split of [a, b] into one to three pieces: end pieces in [pend, end_max[e]], an inner
    piece in [pend, pmax], joints ``j`` wide on the :data:`RES` lattice (and the one position a
    two-piece split of standard end pieces takes) [m]; ``std`` standard lengths [m]."""
    L = b - a
    rows: list[tuple[float, float]] = []
    if pend - EPS <= L <= max(end_max) + EPS:  # one piece: a unit, or a pair of bats at a stop end
        rows.append((np.nan, np.nan))
    # two pieces: the joint at y
    lo, hi = a + pend + j / 2, min(a + end_max[0] + j / 2, b - pend - j / 2)
    lo = max(lo, b - end_max[1] - j / 2)
    ys = np.arange(lo, hi + EPS, RES) if hi >= lo - EPS else np.empty(0)
    rows += [(float(y), np.nan) for y in ys]
    # three pieces: joints y1 < y2
    y1s = np.arange(a + pend + j / 2, a + end_max[0] + j / 2 + EPS, RES)
    for y1 in y1s:
        lo2 = max(y1 + pend + j, b - end_max[1] - j / 2)
        hi2 = min(y1 + pmax + j, b - pend - j / 2)
        if hi2 < lo2 - EPS:
            continue
        rows += [(float(y1), float(y2)) for y2 in np.arange(lo2, hi2 + EPS, RES)]
    J = np.array(rows, dtype=float).reshape(-1, 2)
    n = 1 + np.sum(~np.isnan(J), axis=1)
    cuts = np.zeros(len(J), dtype=np.int64)
    for r in range(len(J)):
        y = J[r][~np.isnan(J[r])]
        lens = np.diff(np.concatenate(([a - j / 2], y, [b + j / 2]))) - j
        cuts[r] = int(np.sum(np.min(np.abs(lens[:, None] - np.asarray(std)[None, :]), axis=1) > TOL_STD))
    return Pier(a, b, j, J, n, cuts)


def _clear_of(J: np.ndarray, pos: np.ndarray) -> np.ndarray:
    """(N,) smallest distance from each arrangement's joints to ``pos`` [m] (inf: none)."""
    if not len(pos):
        return np.full(len(J), np.inf)
    d = np.abs(J[:, :, None] - np.asarray(pos)[None, None, :])
    d = np.where(np.isnan(d), np.inf, d)
    return d.min(axis=(1, 2))


def _compat(J: np.ndarray, lap: float) -> np.ndarray:
    """(N, N) whether arrangements r and c can be laid one over the other (joints a lap apart)."""
    d = np.full((len(J), len(J)), np.inf)
    for p in range(2):
        for q in range(2):
            x = np.abs(J[:, p][:, None] - J[:, q][None, :])
            d = np.minimum(d, np.where(np.isnan(x), np.inf, x))
    return d >= lap - 1e-9


def solve(pier: Pier, courses: int, below: np.ndarray, above: np.ndarray, lap: float) -> list[int] | None:
    """Arrangements (index per course, bottom up) of ``courses`` courses of ``pier``, each a
    lap clear of the next, the bottom one of ``below``, the top one of ``above`` (perpends
    inside the pier) [m]; the fewest cuts, then the fewest pieces, course by course from the
    bottom. None where no chain exists."""
    if not len(pier) or courses < 1:
        return None
    J = pier.joints
    M = _compat(J, lap)
    inside = lambda p: np.asarray([x for x in p if pier.a + 1e-3 < x < pier.b - 1e-3])  # noqa: E731
    ok_top = _clear_of(J, inside(above)) >= lap - 1e-9
    ok_bot = _clear_of(J, inside(below)) >= lap - 1e-9
    # G[c]: arrangement of course c (0 = bottom) from which the courses above reach the top
    G = [None] * courses
    G[-1] = ok_top
    for c in range(courses - 2, -1, -1):
        G[c] = (M.astype(np.int32) @ G[c + 1].astype(np.int32)) > 0
    first = G[0] & ok_bot
    if not first.any():
        return None
    key = pier.cuts * 10 + pier.pieces
    out = [int(np.flatnonzero(first)[np.argmin(key[first])])]
    for c in range(1, courses):
        cand = M[out[-1]] & G[c]
        out.append(int(np.flatnonzero(cand)[np.argmin(key[cand])]))
    return out


__all__ = ["Pier", "arrangements", "fits", "solve"]
