"""How many bricks a plan will take, without laying it out: the estimate behind the layout's
size cap (``LayoutOptions.max_bricks``, 1,000,000 by default).

Per wall and band of like courses (the layout's course count, :func:`kbts.run_context.n_courses`;
a band changes only where an opening or a lintel starts or ends, so the cost does not grow
with the height), the course's masonry is the wall's centre-line length [m] less what its
openings and their lintels take (:func:`kbts.openings.blocked_courses`, the catalogue lintel
over each opening with a joint either side). A segment ``s`` metres long in the course's bond
pattern (:func:`kbts.bond.course_pattern`: ``c`` pieces per period ``p`` [m]) holds
``(s + j) * c / p`` pieces, plus the part piece its phase leaves at a free wall end, half a
piece (a cut) at an end beside an opening or lintel, and half a piece where the grids laid
from both ends meet in a wall off its module; a stretcher piece is one brick per leaf
(:func:`kbts.bond.leaves`), a header one brick through the wall. The head joint is adjusted
as the layout adjusts it. At a corner the bond turns with whole quoins (no part piece).

Measured against real layouts (``tests/kbts/test_brick_estimate.py``): stretcher and header
bond exact without openings and within 1.2 % with them; Flemish within 1.2 % (2.8 % for one
off-module length); English exact on its module, but 3-18 % low off it, where the layout puts
a queen closer every two or three headers (not modelled); the example plans with corners and
tees within 2.4 %.
"""
from __future__ import annotations

import numpy as np

from kbts import bond as bondmod
from kbts.errors import CatalogError, LayoutError
from kbts.openings import blocked_courses, choose_lintel, lintel_course, lintel_slots
from kbts.run_context import n_courses

# [-] pieces a segment holds beyond its length's share of the pattern at an end beside an
# opening or a lintel, where the grid ends anywhere: a cut, half a piece on average
CUT_END = 0.5


def _segments(a: float, b: float, blocked: list[tuple[float, float]]) -> list[tuple[float, float]]:
    """[a, b] [m] minus the ``blocked`` intervals, as (start, end) pieces."""
    out, cur = [], a
    for b0, b1 in sorted(blocked):
        if b1 <= cur or b0 >= b:
            continue
        if b0 > cur:
            out.append((cur, b0))
        cur = max(cur, b1)
    if b > cur:
        out.append((cur, b))
    return out


def head_joint(w, b) -> float:
    """The head joint [m] a free-standing single-pattern wall is laid with: the nominal one, or
    the one within ``head_joint_tolerance`` that makes its length a whole number of bricks
    (as :func:`kbts.run_context.adjust_joint` does; walls in junctions keep the nominal)."""
    j, tol = w.head_joint, w.head_joint_tolerance
    pat = bondmod.course_pattern(w.bond, 1, b.length, b.width, j)
    if not pat.single or tol <= 0:
        return j
    unit = pat.alongs[0]
    n = int(round((w.length + j) / (unit + j)))
    if n < 2:
        return j
    j2 = (w.length - n * unit) / (n - 1)
    return j2 if abs(j2 - j) <= tol + 1e-9 and j2 > 0 else j


def estimate_bricks(w, b, catalog=None, joined: tuple[bool, bool] = (False, False)) -> float:
    """Bricks of type ``b`` (a catalogue brick: length, width, height [m]) wall ``w`` (a
    :class:`kbts.spec.Wall`) will take, its openings and (with ``catalog``) their lintels
    taken out [-]. ``joined``: whether its start and end meet another wall (a corner: the bond
    turns it with whole quoins, no part piece)."""
    n = n_courses(w, b)
    h, bed = b.height, w.bed_joint
    length = w.length
    j = w.head_joint if any(joined) else head_joint(w, b)
    nl = len(bondmod.leaves(w.thickness, b.width, j)[0])
    # what each opening and its lintel take out: (first course, last course, along interval)
    takes: list[tuple[int, int, tuple[float, float]]] = []
    for op in w.openings:
        s0, s1 = op.offset, op.offset + op.width
        rows = blocked_courses(op.sill, op.head, h, bed, n)
        if len(rows):
            takes.append((rows.start, rows.stop - 1, (s0, s1)))
        kl = lintel_course(op.head, h, bed)
        if catalog is None or kl > n:
            continue
        try:
            lt = choose_lintel(catalog, op.width, w.thickness, h, bed)
        except (CatalogError, LayoutError):
            continue  # the layout will say why; count the masonry as if the opening had none
        mid = (s0 + s1) / 2
        top = min(n, kl + lintel_slots(lt.height, h, bed) - 1)
        takes.append((kl, top, (mid - lt.length / 2 - j, mid + lt.length / 2 + j)))
    # bands of courses with the same intervals taken out (a few per opening, whatever the height)
    cuts = sorted({1, n + 1} | {a for a, _, _ in takes} | {b + 1 for _, b, _ in takes})
    total = 0.0
    for lo, hi in zip(cuts[:-1], cuts[1:]):  # courses lo .. hi - 1
        blocked = [iv for a, b_, iv in takes if a <= lo and hi - 1 <= b_]
        for parity in (1, 0):
            first = lo if lo % 2 == parity else lo + 1
            count = len(range(first, hi, 2))
            if count:
                total += count * _course(w, b, j, nl, length, first, blocked, joined)
    return total


def _course(w, b, j: float, nl: int, length: float, k: int, blocked, joined) -> float:
    """Bricks in course ``k`` of wall ``w`` with the ``blocked`` intervals [m] taken out."""
    pat = bondmod.course_pattern(w.bond, k, b.length, b.width, j)
    per_period = sum(nl if e == "S" else 1 for e in pat.elements)
    per_m, per_piece = per_period / pat.period, per_period / len(pat.elements)
    unit = pat.period / len(pat.elements)
    # a free end starts on the grid: the pattern's phase leaves a part piece there (half a
    # brick in the shifted courses of stretcher bond, the queen closer of a header course); at
    # a corner the bond turns with whole quoins
    free_end = (pat.phase % unit) / unit
    at_end = (0.0 if joined[0] else free_end, 0.0 if joined[1] else free_end)
    module = (length + j) / unit
    off_module = abs(module - round(module)) > 1e-6
    segs = _segments(0.0, length, blocked)
    total = 0.0
    for s0, s1 in segs:
        ends = sum(at_end[i] if abs(x - e) < 1e-9 else CUT_END for i, (x, e) in enumerate(((s0, 0.0), (s1, length))))
        total += (s1 - s0 + j) * per_m + ends * per_piece
    if len(segs) == 1 and segs[0] == (0.0, length) and off_module and not any(joined):
        total += CUT_END * per_piece  # where the grids laid from both ends meet
    return total


def joined_ends(plan) -> list[tuple[bool, bool]]:
    """For each wall, whether its start and its end lie within its thickness of another wall's
    start or end (a corner) [-]; found with a k-d tree, near-linear in the walls."""
    from scipy.spatial import cKDTree

    walls = plan.walls
    if len(walls) < 2:
        return [(False, False)] * len(walls)
    pts = np.array([p for w in walls for p in (w.start, w.end)], dtype=float)
    reach = np.repeat([w.thickness for w in walls], 2)
    tree = cKDTree(pts)
    out = []
    for i in range(len(walls)):
        flags = []
        for e in (0, 1):
            k = 2 * i + e
            near = tree.query_ball_point(pts[k], r=float(reach[k]))
            flags.append(any(m // 2 != i for m in near))
        out.append((flags[0], flags[1]))
    return out


def estimate_plan(plan, catalog, bricks: list) -> list[float]:
    """:func:`estimate_bricks` of every wall of ``plan`` (``bricks``: their catalogue bricks)."""
    joined = joined_ends(plan)
    return [estimate_bricks(w, b, catalog, jn) for w, b, jn in zip(plan.walls, bricks, joined)]


def check_size(plan, catalog, bricks: list, max_bricks: int) -> None:
    """Refuse (``LayoutError plan_too_large``, naming the largest wall) a plan estimated to need
    more than ``max_bricks`` bricks; ``bricks`` are its walls' catalogue bricks, in order."""
    est = estimate_plan(plan, catalog, bricks)
    total = sum(est)
    if total > max_bricks:
        i = max(range(len(est)), key=est.__getitem__)
        w = plan.walls[i]
        raise LayoutError(
            f"the plan needs about {total:,.0f} bricks, more than the limit of {max_bricks:,} "
            f"(wall {w.id!r}, {w.length:.6g} m long and {w.height:.6g} m high, about {est[i]:,.0f}); "
            "split it into several plans", code="plan_too_large", path=f"walls[{i}]")
