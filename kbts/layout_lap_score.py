"""Scores and perpends of a laid run for the lap search (:mod:`kbts.layout_lap_search`).

A run's score (:func:`measure`): perpends under the EN 1996-1-1 8.1.4 lap, their sum short of it,
the smallest lap, pieces cut and pieces cut to no standard length; :func:`better` orders two
scores (laps first, then cuts). The perpends of a course (joints and faces, :func:`course_perpends`),
those no re-lay moves (:func:`fixed_perpends`) and the segments of a course (:func:`segment`).
Positions along the run [m] (:mod:`kbts.run_context`).
"""
from __future__ import annotations

from types import SimpleNamespace

import numpy as np

from kbts import bond as bondmod
from kbts.laps import _perpends, measure_laps
from kbts.layout_tables import bricks_table, placed_lintels
from kbts.run_context import RunCtx

TOL_LAP = 1e-6  # [m]
NEAR = 1e-3  # a perpend this close to a segment's end belongs to it [m]

_WHOLE = (bondmod.KIND_CODE["full"], bondmod.KIND_CODE["header"])


def _rows(plan, ctx: RunCtx, placements, junc) -> tuple[np.ndarray, object, list]:
    cols = bricks_table(plan, [ctx], junc)
    t = SimpleNamespace(**{k: np.asarray(cols[k]) for k in ("run", "course", "s0", "s1", "o0", "o1", "kind")},
                        header=np.asarray(cols["header"], bool))
    return t, placed_lintels(plan, [ctx], placements)


def _measure(plan, ctx: RunCtx, placements, junc, need: float):
    """(lap report, score) of the run as laid: the score is (perpends under ``need``, their sum
    short of it [m], the smallest lap [m], pieces cut (bricks not whole), pieces cut to no
    standard length (not a half, three-quarter or closer: :func:`kbts.bond.classify`))."""
    t, lint = _rows(plan, ctx, placements, junc)
    if not len(t.s0):
        return None, (0, 0.0, np.inf, 0, 0)
    skip = [(ctx.index, mj.s0, mj.s1) for mj in ctx.movement]
    rep = measure_laps(t, lint, ctx.j, skip)
    low = rep.lap < need - TOL_LAP
    cut = ~np.isin(t.kind, _WHOLE)
    odd = t.kind == bondmod.KIND_CODE["cut"]
    return rep, (int(low.sum()), float(np.sum(need - rep.lap[low])), float(rep.lap.min()) if len(rep.lap) else np.inf,
                 int(cut.sum()), int(odd.sum()))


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
        row = row[np.argsort(row[:, 2])]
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


__all__ = ["NEAR", "TOL_LAP"]
