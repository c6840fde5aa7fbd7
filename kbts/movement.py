"""Movement joints laid: a vertical gap through every course of a long run.

A run longer than the rule's ``movement_joint_spacing`` gets ``ceil(length / spacing) - 1``
joints, ideally evenly spaced. Each is a gap ``movement_joint_width`` wide (left open for a
filler and sealant) through all courses, so each side is a stop end of the bond. A joint is
placed at the grid perpend of course 1 nearest its ideal place that keeps at least two bricks
and joints clear of openings, lintels (a lintel must not bridge a movement joint), junctions
and the run's ends, centred on that perpend: the units each side are whole or standard bats,
each moved up to the gap by half the gap's excess over a head joint, taking it from the head
joints behind (:func:`ease_ends`, within the mortar's head-joint range and the wall's
head-joint tolerance), so both sides are stop ends of whole units. A run with movement joints
keeps its nominal head joint (no adjustment to a whole number of units end to end). Where no
place is clear within half a spacing, the joint is not laid and a warning says so.

Frames: a run's coordinate ``s`` [m]; all lengths [m].
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from kbts import bond as bondmod


@dataclass(frozen=True)
class MovementJoint:
    """A laid joint: its centre ``s`` along the run, ``width`` [m], the ``rule`` that set it."""

    s: float
    width: float
    rule: str

    @property
    def s0(self) -> float:
        return self.s - self.width / 2

    @property
    def s1(self) -> float:
        return self.s + self.width / 2


def place_joints(ctx, spans, lintels, warnings: list[str], wall_id: str) -> list[MovementJoint]:
    """The movement joints of run ``ctx`` (a :class:`kbts.run_context.RunCtx`) clear of its
    opening ``spans`` and ``lintels``; nothing where the rule does not apply."""
    r = ctx.rules
    if r is None or r.movement_joint_spacing is None or r.movement_joint_width is None:
        return []
    spacing = float(r.movement_joint_spacing.value)
    width = float(r.movement_joint_width.value)
    length = ctx.run.length
    if length <= spacing + 1e-9:
        return []
    n = math.ceil(length / spacing) - 1
    clear = 2 * (ctx.l + ctx.j)  # two units and joints: room behind the units beside the gap
    zones = [(o.s0, o.s1) for o in spans] + [(lp.s0, lp.s1) for lp in lintels]
    for e, end in enumerate(ctx.run.ends):
        edge = 0.0 if e == 0 else length
        half = end.partner_thickness / 2 if end.kind != "free" else 0.0
        zones.append((edge - half, edge + half))
    zones += [(t.s - t.stem_thickness / 2, t.s + t.stem_thickness / 2) for t in ctx.run.tees]
    z = np.array(zones).reshape(-1, 2)
    # candidates: course 1's perpends, of the grid that lays the course there
    s, _ = bondmod.grid_joints(ctx.pattern(1), ctx.g0, 0.0, length)
    if ctx.g1 is not None:
        g2, _ = bondmod.grid_joints(ctx.pattern(1), ctx.g1, 0.0, length)
        s = np.concatenate((s[s < ctx.cut_at], g2[g2 > ctx.cut_at]))
    out: list[MovementJoint] = []
    for i in range(n):
        ideal = length * (i + 1) / (n + 1)
        ok = np.all((s[:, None] + width / 2 + clear <= z[None, :, 0]) | (s[:, None] - width / 2 - clear >= z[None, :, 1]),
                    axis=1)
        ok &= np.abs(s - ideal) <= spacing / 2
        if out:
            ok &= s > out[-1].s1 + clear
        if not np.any(ok):
            warnings.append(f"movement joints: wall {wall_id!r}: no place clear of openings, lintels and junctions "
                            f"for a movement joint near {ideal:.2f} m along it (rule {r.movement_joint_spacing.rule}): "
                            "not laid")
            continue
        k = int(np.argmin(np.where(ok, np.abs(s - ideal), np.inf)))
        out.append(MovementJoint(round(float(s[k]), 9), width, r.movement_joint_spacing.rule))
    return out


def _ease_start(st: np.ndarray, en: np.ndarray, d: float, lo: float, std: np.ndarray, tol: float,
                pmin: float) -> bool:
    """Lengthen the first piece by d [m] at its far side, pushing the pieces behind it along so
    that no head joint narrows below ``lo`` [m], or, where the piece behind is a cut anyway,
    cutting that one shorter (not below ``pmin``); in place. False (nothing changed) if neither
    can take it."""
    gaps = st[1:] - en[:-1]
    second = en[1] - st[1]
    if np.min(np.abs(std - second)) > tol and second - d >= pmin - 1e-9:
        en[0] += d
        st[1] += d
        return True
    if np.sum(np.maximum(gaps - lo, 0.0)) < d - 1e-9:
        return False
    push = d
    en[0] += d
    for i in range(len(gaps)):
        take = min(push, max(gaps[i] - lo, 0.0))
        push -= take
        if push <= 1e-12:
            break
        st[i + 1] += push
        en[i + 1] += push
    return True


def ease_ends(st, en, a: float, b: float, ctx, std: np.ndarray, tol: float):
    """Pieces of a segment [a, b] beside movement joints: where the end piece at a joint's face
    falls short of a standard unit (``std`` [m]) by the gap's excess over a head joint on that
    side, it is made that unit and the head joints behind it narrow by as much in all, none
    below the mortar's least head joint (``ctx.head_range``), or the cut behind it is cut
    shorter. Returns the new (starts, ends)
    [m]."""
    if not ctx.movement or len(st) < 2:
        return st, en
    lo = ctx.head_range[0]
    pmin = max(ctx.min_cut * ctx.l, ctx.min_cut_length)
    st, en = st.copy(), en.copy()
    for mj in ctx.movement:
        d = (mj.width - ctx.j) / 2
        if d <= 0:
            continue
        if abs(a - mj.s1) < 1e-7 and np.min(np.abs(std - (en[0] - st[0] + d))) <= tol:  # starts at the right face
            s2, e2 = st.copy(), en.copy()
            if _ease_start(s2, e2, d, lo, std, tol, pmin):
                st, en = s2, e2
        if abs(b - mj.s0) < 1e-7 and np.min(np.abs(std - (en[-1] - st[-1] + d))) <= tol:  # ends at the left face
            s2, e2 = -en[::-1].copy(), -st[::-1].copy()  # mirrored: the end is the start
            if _ease_start(s2, e2, d, lo, std, tol, pmin):
                st, en = -e2[::-1], -s2[::-1]
    return st, en
