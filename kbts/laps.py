"""Perpend laps between consecutive courses, checked against EN 1996-1-1 8.1.4.

EN 1996-1-1 8.1.4.1: units in a wall overlap those of the course below by at least
max(0.4 x unit height, 40 mm) (catalogue rule ``en1996-lap``, :class:`kbts.catalog.rules.MasonryRules`).
Measured here from the laid units alone, in each run's frame (``s`` along the run [m]): in each
course and band across the wall (a leaf, or the whole wall for headers and lintels), the
*perpends* are the joint centres between neighbouring units and the faces of units at stop ends
and reveals; each perpend's lap is its distance to the nearest perpend of the course below,
counted only where the course below is solid under it (a stop end over a stop end is not a lap).

Which bands of the course below count (walls one and a half bricks thick, :mod:`kbts.bond_bands`:
a stretcher band and a header band per course, swapped course to course, so a unit of one band
lies over the whole of one band below and part of the other): every band of the course below the
unit lies over, not only the one under its centre. EN 1996-1-1 8.1.4.1 asks the units to overlap
the units they rest on by the lap; a perpend over a joint of either band below is a straight joint
through that part of the wall's thickness, which the trade's bonding rules forbid (perpends lapped
in every band across the wall, no straight joint through the thickness). The band under the centre
alone would pass a header whose end stands over a joint of the stretcher band beside it.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

TOL_BAND = 1e-3  # 1 mm: units whose centres across the wall are this close form one band [m]


@dataclass(frozen=True)
class LapReport:
    """Per measured perpend: run, course, position along the run s [m], lap [m]."""

    run: np.ndarray
    course: np.ndarray
    s: np.ndarray
    lap: np.ndarray

    def __len__(self) -> int:
        return len(self.lap)

    @property
    def min(self) -> float:
        """The smallest lap [m] (inf when there is none to measure)."""
        return float(self.lap.min()) if len(self.lap) else float("inf")


def bat_pairs(rows: np.ndarray, header) -> np.ndarray:
    """Rows (run, course, s0, s1, o0, o1) with each pair of bats laid side by side at a
    header-bond stop end (:func:`kbts.stop_ends.bat_ends`: two stretcher-wise units with the
    same s0, s1 in a course of headers and no whole stretcher) as one unit across both, so its
    joint with the next header is a joint, not two faces [m]."""
    if header is None or not len(rows):
        return rows
    header = np.asarray(header, bool)
    keep = np.ones(len(rows), bool)
    out = []
    key = rows[:, 0] * 1e4 + rows[:, 1]
    for kv in np.unique(key[~header]):
        sel = key == kv
        st = sel & ~header
        if not np.any(sel & header) or np.any(rows[st, 3] - rows[st, 2] > 0.2):
            continue
        idx = np.flatnonzero(st)
        grp: dict = {}
        for i in idx:
            grp.setdefault((round(rows[i, 2], 6), round(rows[i, 3], 6)), []).append(i)
        for ii in grp.values():
            if len(ii) == 2:
                r = rows[ii[0]].copy()
                r[4], r[5] = rows[ii, 4].min(), rows[ii, 5].max()
                keep[ii] = False
                out.append(r)
    return np.concatenate((rows[keep], np.array(out))) if out else rows


def _units(table, lintels) -> np.ndarray:
    """Rows (run, course, s0, s1, o0, o1) of bricks and of each course slot of a lintel [m]."""
    rows = [bat_pairs(np.column_stack((table.run, table.course, table.s0, table.s1, table.o0, table.o1)).astype(float),
                      getattr(table, "header", None))]
    for lt in lintels:
        for k in range(lt.course, lt.course + lt.courses):
            rows.append(np.array([[lt.run, k, lt.s0, lt.s1, -lt.width / 2, lt.width / 2]], dtype=float))
    return np.concatenate(rows) if rows else np.empty((0, 6))


def _perpends(s0: np.ndarray, s1: np.ndarray, joint_gap: float) -> tuple[np.ndarray, np.ndarray]:
    """(joint centres, faces) of a row of units sorted by s0 [m]: neighbours closer than
    ``joint_gap`` share a joint, the others leave faces (stop ends, reveals, junction gaps)."""
    gap = s0[1:] - s1[:-1]
    joint = gap < joint_gap
    centres = (s1[:-1][joint] + s0[1:][joint]) / 2
    faces = np.concatenate(([s0[0]], s1[:-1][~joint], s0[1:][~joint], [s1[-1]]))
    return centres, faces


def course_laps(cur: np.ndarray, below: np.ndarray, joint: float) -> tuple[np.ndarray, np.ndarray]:
    """(positions s [m], laps [m]) of the perpends of one course's units ``cur`` whose course
    below (units ``below``) is solid under them: rows (run, course, s0, s1, o0, o1) [m], each
    course's in the order :func:`measure_laps` sorts them (by s0, stable); ``joint``: the head
    joint [m]."""
    out_s, out_l = [], []
    jg = 3 * joint
    oc = (cur[:, 4] + cur[:, 5]) / 2
    for band in np.unique(np.round(oc / TOL_BAND)):
        sel = np.abs(oc / TOL_BAND - band) < 0.5 + 1e-9
        c = cur[sel]
        lo, hi = c[:, 4].min(), c[:, 5].max()
        bsel = (below[:, 4] < hi - TOL_BAND) & (below[:, 5] > lo + TOL_BAND)
        if not np.any(bsel):
            continue
        bl = below[bsel]
        # perpends of the course below, band by band (two leaves of stretchers under headers)
        boc = np.round((bl[:, 4] + bl[:, 5]) / 2 / TOL_BAND)
        bcs, bfs = [], []
        for bb in np.unique(boc):
            row = bl[boc == bb]
            row = row[np.argsort(row[:, 2], kind="stable")]
            x, y = _perpends(row[:, 2], row[:, 3], jg)
            bcs.append(x)
            bfs.append(y)
        bc = np.unique(np.round(np.concatenate(bcs), 9))
        bf = np.concatenate(bfs)
        pc, pf = _perpends(c[:, 2], c[:, 3], jg)
        pts = np.concatenate((pc, pf))
        if not len(pts) or not len(bc):
            continue
        # solid below: inside a unit (clear of its ends by a joint) or at a joint of the course below
        inside = np.any((bl[None, :, 2] < pts[:, None] - joint) & (bl[None, :, 3] > pts[:, None] + joint), axis=1)
        j = np.searchsorted(bc, pts)
        d = np.minimum(np.abs(pts - bc[np.clip(j - 1, 0, len(bc) - 1)]), np.abs(bc[np.clip(j, 0, len(bc) - 1)] - pts))
        solid = inside | (d < 2 * joint)
        if len(bf):
            fj = np.searchsorted(np.sort(bf), pts)
            sbf = np.sort(bf)
            fd = np.minimum(np.abs(pts - sbf[np.clip(fj - 1, 0, len(sbf) - 1)]), np.abs(sbf[np.clip(fj, 0, len(sbf) - 1)] - pts))
            solid &= fd >= joint  # a stop end over a stop end
        if np.any(solid):
            out_s.append(pts[solid])
            out_l.append(d[solid])
    cat = (lambda x: np.concatenate(x) if x else np.empty(0))  # noqa: E731
    return cat(out_s), cat(out_l)


def skip_stretches(rep: LapReport, joint: float, skip: list[tuple[int, float, float]] | None) -> LapReport:
    """``rep`` without the perpends inside the stretches ``skip`` (run, s0, s1) [m] (movement
    joints: a straight joint by design)."""
    if not skip or not len(rep):
        return rep
    keep = np.ones(len(rep), bool)
    for r, s0, s1 in skip:
        keep &= ~((rep.run == r) & (rep.s > s0 - joint) & (rep.s < s1 + joint))
    return LapReport(rep.run[keep], rep.course[keep], rep.s[keep], rep.lap[keep])


def measure_laps(table, lintels, joint: float, skip: list[tuple[int, float, float]] | None = None) -> LapReport:
    """Laps of every perpend of ``table`` (a :class:`kbts.layout_model.BrickTable`) and
    ``lintels`` whose course below is solid under it; ``joint``: the head joint [m].
    ``skip``: (run, s0, s1) stretches not measured (movement joints: a straight joint by design)."""
    u = _units(table, lintels)
    out_r, out_k, out_s, out_l = [], [], [], []
    if not len(u):
        return LapReport(*(np.empty(0) for _ in range(4)))
    order = np.lexsort((u[:, 2], u[:, 1], u[:, 0]))
    u = u[order]
    key = u[:, 0] * 1e4 + u[:, 1]
    starts = np.flatnonzero(np.concatenate(([True], key[1:] != key[:-1])))
    ends = np.concatenate((starts[1:], [len(u)]))
    groups = {(int(u[a, 0]), int(u[a, 1])): (a, b) for a, b in zip(starts, ends)}
    for (r, k), (a, b) in groups.items():
        if k <= 1 or (r, k - 1) not in groups:
            continue
        ba, bb = groups[(r, k - 1)]
        s, lap = course_laps(u[a:b], u[ba:bb], joint)
        if len(s):
            out_r.append(np.full(len(s), r))
            out_k.append(np.full(len(s), k))
            out_s.append(s)
            out_l.append(lap)
    cat = (lambda x: np.concatenate(x) if x else np.empty(0))  # noqa: E731
    rep = LapReport(cat(out_r).astype(np.int64), cat(out_k).astype(np.int64), cat(out_s), cat(out_l))
    return skip_stretches(rep, joint, skip)
