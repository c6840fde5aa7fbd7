"""Scores and perpends of a laid run for the lap search (:mod:`kbts.layout_lap_search`).

The run's units and laps, kept course by course and re-built only for the courses a re-lay
changed (:class:`RunRows`). A run's score (:func:`_measure`): perpends under the EN 1996-1-1 8.1.4 lap, their sum short of it,
the smallest lap, pieces cut and pieces cut to no standard length; :func:`better` orders two
scores (laps first, then cuts). The perpends of a course (joints and faces, :func:`course_perpends`),
those no re-lay moves (:func:`fixed_perpends`) and the segments of a course (:func:`segment`).
Positions along the run [m] (:mod:`kbts.run_context`).
"""
from __future__ import annotations

from types import SimpleNamespace

import numpy as np

from kbts import bond as bondmod
from kbts.laps import LapReport, _perpends, bat_pairs, course_laps, skip_stretches
from kbts.layout_tables import piece_geometry, piece_kinds, placed_lintels
from kbts.run_context import RunCtx

TOL_LAP = 1e-6  # [m]
NEAR = 1e-3  # a perpend this close to a segment's end belongs to it [m]

_WHOLE = (bondmod.KIND_CODE["full"], bondmod.KIND_CODE["header"])


class RunRows:
    """The laid run ``ctx``'s units and laps, course by course, for the lap search: what
    :func:`kbts.laps._units` and :func:`kbts.laps.measure_laps` give for the whole run, with each
    course's units (:func:`kbts.layout_tables.piece_geometry`, bat pairs, lintel slots) kept per
    laid state of that course (its segments, by identity: a re-lay puts new segment tuples, an
    undo the old ones back) and each pair of consecutive courses' laps per the pair of states, so
    a re-lay re-builds one course and re-measures two pairs, not the run."""

    def __init__(self, plan, ctx: RunCtx, placements, junc):
        self.plan, self.ctx, self.placements, self.junc = plan, ctx, placements, junc
        self.n = len(ctx.pieces)
        self.set_lintels(placements)
        self._states: list[dict] = [{} for _ in range(self.n)]
        self._laps: dict = {}
        self._serial = 0
        self._empty = np.empty((0, 6))

    def set_lintels(self, placements) -> None:
        """The lintels laid in the run (:class:`kbts.openings.LintelPlacement`): a course's
        units are re-built with them when its segments change (a lintel moved changes the
        segments of its courses)."""
        self.placements = placements
        self._lint: dict[int, list] = {}
        for lt in placed_lintels(self.plan, [self.ctx], placements):
            for k in range(lt.course, lt.course + lt.courses):
                self._lint.setdefault(k, []).append([lt.run, k, lt.s0, lt.s1, -lt.width / 2, lt.width / 2])

    def course(self, k: int) -> SimpleNamespace:
        """Course k as laid now: ``rows`` (run, course, s0, s1, o0, o1) of its units sorted by s0
        [m]; ``n_bricks``; ``n_cut``, ``n_odd``: its bricks not whole, cut to no standard length;
        ``serial``: this state's number."""
        segs = self.ctx.pieces[k - 1][0]
        pat = self.ctx.pieces[k - 1][1]
        key = tuple(map(id, segs)) + (id(pat),)
        got = self._states[k - 1].get(key)
        if got is not None:
            return got[1]
        ctx = self.ctx
        rows = [self._empty]
        n_cut = n_odd = n_bricks = 0
        parts = [(k, c, pat) for c in segs]
        if parts:
            s0, s1, o0, o1, hdr, course, cut, _, _ = piece_geometry(ctx, parts)
            oc, half = (o0 + o1) / 2, (o1 - o0) / 2  # (as the brick table has them)
            kind = piece_kinds(ctx, s0, s1, hdr, cut).astype(np.int8)
            n_cut = int(np.sum(~np.isin(kind, _WHOLE)))
            n_odd = int(np.sum(kind == bondmod.KIND_CODE["cut"]))
            n_bricks = len(s0)
            rows = [bat_pairs(np.column_stack((np.full(len(s0), ctx.index), course, s0, s1, oc - half, oc + half))
                              .astype(float), hdr)]
        if k in self._lint:
            rows.append(np.array(self._lint[k], dtype=float))
        u = np.concatenate(rows)
        u = u[np.argsort(u[:, 2], kind="stable")]
        self._serial += 1
        entry = SimpleNamespace(rows=u, n_cut=n_cut, n_odd=n_odd, n_bricks=n_bricks, serial=self._serial)
        self._states[k - 1][key] = (list(segs) + [pat], entry)  # (the segments kept: their ids stay theirs)
        return entry

    def rows(self, k: int) -> np.ndarray:
        """Course k's unit rows (:meth:`course`), none outside the run's courses."""
        return self.course(k).rows if 1 <= k <= self.n else self._empty

    def units(self) -> np.ndarray:
        """Every unit row of the run (:func:`kbts.laps._units`), course by course."""
        return np.concatenate([self._empty] + [self.rows(k) for k in range(1, self.n + 1)])

    def cut_courses(self) -> set[int]:
        """The courses holding bricks not whole."""
        return {k for k in range(1, self.n + 1) if self.course(k).n_cut}

    def report(self, joint: float, skip=None) -> LapReport | None:
        """:func:`kbts.laps.measure_laps` of the run as laid (None where it has no bricks)."""
        ents = [self.course(k) for k in range(1, self.n + 1)]
        if not any(e.n_bricks for e in ents):
            return None
        out_r, out_k, out_s, out_l = [], [], [], []
        for k in range(2, self.n + 1):
            cur, below = ents[k - 1], ents[k - 2]
            if not len(cur.rows) or not len(below.rows):
                continue
            key = (cur.serial, below.serial, joint)
            got = self._laps.get(key)
            if got is None:
                got = self._laps[key] = course_laps(cur.rows, below.rows, joint)
            if len(got[0]):
                out_r.append(np.full(len(got[0]), self.ctx.index))
                out_k.append(np.full(len(got[0]), k))
                out_s.append(got[0])
                out_l.append(got[1])
        cat = (lambda x: np.concatenate(x) if x else np.empty(0))  # noqa: E731
        rep = LapReport(cat(out_r).astype(np.int64), cat(out_k).astype(np.int64), cat(out_s), cat(out_l))
        return skip_stretches(rep, joint, skip)

    def cuts(self) -> tuple[int, int]:
        """(bricks not whole, bricks cut to no standard length) of the run as laid."""
        ents = [self.course(k) for k in range(1, self.n + 1)]
        return sum(e.n_cut for e in ents), sum(e.n_odd for e in ents)


def _measure(rr: RunRows, need: float):
    """(lap report, score) of the run as laid: the score is (perpends under ``need``, their sum
    short of it [m], the smallest lap [m], pieces cut (bricks not whole), pieces cut to no
    standard length (not a half, three-quarter or closer: :func:`kbts.bond.classify`))."""
    ctx = rr.ctx
    skip = [(ctx.index, mj.s0, mj.s1) for mj in ctx.movement]
    rep = rr.report(ctx.j, skip)
    if rep is None:
        return None, (0, 0.0, np.inf, 0, 0)
    low = rep.lap < need - TOL_LAP
    n_cut, n_odd = rr.cuts()
    return rep, (int(low.sum()), float(np.sum(need - rep.lap[low])), float(rep.lap.min()) if len(rep.lap) else np.inf,
                 n_cut, n_odd)


def _better(new: tuple, old: tuple) -> bool:
    """Whether score ``new`` (:func:`_measure`) beats ``old``, laps first: fewer perpends under
    the lap and the smallest lap no smaller, or as many short by less; with the laps the same,
    fewer cut pieces, then fewer cut to no standard length."""
    if (new[0] < old[0] and new[2] >= old[2] - TOL_LAP) or \
            (new[0] == old[0] and new[1] < old[1] - TOL_LAP and new[2] >= old[2] - TOL_LAP):
        return True
    same = new[0] == old[0] and abs(new[1] - old[1]) <= TOL_LAP and new[2] >= old[2] - TOL_LAP
    return same and (new[3], new[4]) < (old[3], old[4])


def _no_worse(new: tuple, old: tuple, need: float) -> bool:
    """Whether score ``new`` keeps the laps of ``old``: no more perpends under the lap, short of
    it by no more, and the smallest lap no smaller (or still at least the lap ``need``), with
    fewer cut pieces (or as many, fewer cut to no standard length)."""
    laps = new[0] <= old[0] and new[1] <= old[1] + TOL_LAP and new[2] >= min(old[2], need) - TOL_LAP
    return laps and (new[3], new[4]) < (old[3], old[4])


def _course_perpends(u: np.ndarray, k: int, o0: float, o1: float, jg: float, faces_only: bool = False) -> np.ndarray:
    """Joint centres and faces (only the faces where ``faces_only``) of course k's units whose
    band across the wall overlaps [o0, o1] [m]."""
    sel = (u[:, 1] == k) & (u[:, 4] < o1 - 1e-3) & (u[:, 5] > o0 + 1e-3)
    c = u[sel]
    if not len(c):
        return np.empty(0)
    out = []
    for band in np.unique(np.round((c[:, 4] + c[:, 5]) / 2 / 1e-3)):
        row = c[np.abs((c[:, 4] + c[:, 5]) / 2 / 1e-3 - band) < 0.5 + 1e-9]
        row = row[np.argsort(row[:, 2], kind="stable")]
        x, y = _perpends(row[:, 2], row[:, 3], jg)
        out += [y] if faces_only else [x, y]
    return np.concatenate(out)


def _fixed_perpends(ctx: RunCtx, u: np.ndarray, k: int, o0: float, o1: float, jg: float) -> np.ndarray:
    """The perpends of course k (band [o0, o1]) that no re-lay of its segments moves: at the
    segments' ends (faces of reveals and stop ends, joints with lintels) [m]."""
    p = _course_perpends(u, k, o0, o1, jg)
    ends = [x for c in (ctx.pieces[k - 1][0] if 1 <= k <= len(ctx.pieces) else ())
            for x in (float(c[0][0]), float(c[1][-1]))]
    if not ends or not len(p):
        return p[:0]
    e = np.asarray(ends)
    return p[np.min(np.abs(p[:, None] - e[None, :]), axis=1) <= ctx.j + NEAR]


def _segment(ctx: RunCtx, k: int, s: float):
    """(index in course k's pieces, entry) of the segments of course k holding s."""
    if not 1 <= k <= len(ctx.pieces):
        return []
    return [(i, c) for i, c in enumerate(ctx.pieces[k - 1][0]) if c[0][0] - NEAR <= s <= c[1][-1] + NEAR]


def _same(x: tuple, y: tuple) -> bool:
    return len(x[0]) == len(y[0]) and np.allclose(x[0], y[0], atol=1e-9) and np.allclose(x[1], y[1], atol=1e-9)


def _seg_cuts(ctx: RunCtx, seg: tuple) -> int:
    """Pieces of a segment (starts, ends, ...) cut to no standard length (whole, header, half,
    three-quarter, closer): a quick count that picks the re-lays worth measuring."""
    lens = np.asarray(seg[1], float) - np.asarray(seg[0], float)
    std = np.array([ctx.l, ctx.w, bondmod.fraction_length(0.5, ctx.l, ctx.j_nominal),
                    bondmod.fraction_length(0.75, ctx.l, ctx.j_nominal), (ctx.w - ctx.j_nominal) / 2])
    return int(np.sum(np.min(np.abs(lens[:, None] - std[None, :]), axis=1) > bondmod.TOL_KIND)) if len(lens) else 0


__all__ = ["NEAR", "TOL_LAP", "RunRows"]
