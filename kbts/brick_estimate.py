"""How many bricks a plan will take, without laying it out: the estimate behind the layout's
size cap (``LayoutOptions.max_bricks``, 1,000,000 by default).

Per wall and band of like courses (the layout's course count, :func:`kbts.run_context.n_courses`;
a band changes only where an opening or a lintel starts or ends, so the cost does not grow
with the height), the course's masonry is the wall's centre-line length [m] less what its
openings and their lintels take, on the course lines the gauge rod sets out
(:func:`kbts.gauge.group_levels`, the layout's own: sills and heads moved onto course lines
with bed joints in the masonry-gauge range; walls meeting at corners share one rod), the
catalogue lintel over each opening with a joint either side. A segment ``s`` metres long in
the course's bond pattern (:func:`kbts.bond.course_pattern`: ``c`` pieces per period ``p``
[m]) holds ``(s + j) * c / p`` pieces, plus the part piece its phase leaves at a free wall
end, half a piece (a cut) at an end beside an opening or lintel, and half a piece where the
grids laid from both ends meet in a wall off its module; a stretcher piece is one brick per
leaf (:func:`kbts.bond.leaves`), a header one brick through the wall. The head joint is
adjusted as the layout adjusts it (not in a wall with movement joints). At a corner the bond
turns with whole quoins (no part piece). A wall longer than the masonry rules' movement-joint
spacing gets the layout's ``ceil(length / spacing) - 1`` joints (:mod:`kbts.movement`, all
assumed laid): each on a perpend of course 1, its gap in place of a head joint, and one piece
more (two bats) in every course whose grid is shifted from course 1's.

Measured against real layouts (``tests/kbts/test_brick_estimate.py``): stretcher and header
bond exact without openings and within 0.7 % (stretcher) and 1.1 % (header, whose reveals are
stop ends) with them; Flemish within 1.2 % (2.8 % for one
off-module length); English within 0.4 % on and off its module (its header courses take their own
joint, :func:`header_joint`); walls with movement joints (12.3 to
61 m) within 0.5 %; the example plans with corners and tees within 2.3 % (tees are not
modelled). Cost: a few milliseconds for a 20 km wall, whatever its height.
"""
from __future__ import annotations

import math

import numpy as np

from kbts import bond as bondmod
from kbts import bond_bands
from kbts import gauge, stop_ends
from kbts.catalog.rules import resolve_masonry
from kbts.errors import CatalogError, LayoutError
from kbts.openings import choose_lintel, lintel_slots
from kbts.run_context import n_courses

# [-] pieces a segment holds beyond its length's share of the pattern at an end beside an
# opening or a lintel, where the grid ends anywhere: a cut, half a piece on average
CUT_END = 0.5
# [-] the same at a reveal of a header-bond wall, laid as a stop end (kbts.stop_ends: a queen
# closer in alternate courses, the chains from both ends meeting in one make-up piece): measured
# over header walls 4.5-9.7 m with a door and a window, mean error 0.04 %, at most 1.1 %
HEADER_REVEAL_END = 0.625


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


def movement_joints(w, rules) -> tuple[int, float]:
    """(how many movement joints, their width [m]) wall ``w`` gets under ``rules`` (a
    :class:`kbts.catalog.rules.MasonryRules` or None), as :func:`kbts.movement.place_joints`
    sets them: ``ceil(length / spacing) - 1`` beyond the rule's spacing (assumed all laid)."""
    if rules is None or rules.movement_joint_spacing is None or rules.movement_joint_width is None:
        return 0, 0.0
    spacing = float(rules.movement_joint_spacing.value)
    if w.length <= spacing + 1e-9:
        return 0, 0.0
    return math.ceil(w.length / spacing) - 1, float(rules.movement_joint_width.value)


def head_joint(w, b, movement: bool = False) -> float:
    """The head joint [m] a free-standing single-pattern wall is laid with: the nominal one, or
    the one within ``head_joint_tolerance`` that makes its length a whole number of bricks
    (as :func:`kbts.run_context.adjust_joint` does; walls in junctions, and walls with
    ``movement`` joints, keep the nominal)."""
    j, tol = w.head_joint, w.head_joint_tolerance
    if movement:
        return j
    pat = bondmod.course_pattern(w.bond, 1, b.length, b.width, j)
    if not pat.single or tol <= 0:
        return j
    unit = pat.alongs[0]
    n = int(round((w.length + j) / (unit + j)))
    if n < 2:
        return j
    j2 = (w.length - n * unit) / (n - 1)
    return j2 if abs(j2 - j) <= tol + 1e-9 and j2 > 0 else j


def estimate_bricks(w, b, catalog=None, joined: tuple[bool, bool] = (False, False), levels=None,
                    rules=None) -> float:
    """Bricks of type ``b`` (a catalogue brick: length, width, height [m]) wall ``w`` (a
    :class:`kbts.spec.Wall`) will take, its openings and (with ``catalog``) their lintels
    taken out [-]. ``joined``: whether its start and end meet another wall (a corner: the bond
    turns it with whole quoins, no part piece). ``levels``: the gauge rod's course lines
    (:class:`kbts.gauge.CourseLevels`, shared with the walls bonded to it; by default, with
    ``catalog``, the wall's own rod); ``rules``: its masonry rules (by default resolved from
    ``catalog``)."""
    n = n_courses(w, b)
    h, bed = b.height, w.bed_joint
    length = w.length
    if catalog is not None and rules is None:
        rules = resolve_masonry(catalog, w.brick, w.mortar)
    if levels is None:
        levels = gauge.group_levels([w], [b], catalog, rules if catalog is not None else None, n_courses,
                                    marks_only=True)[0]
    n_mj, mj_width = movement_joints(w, rules)
    j = w.head_joint if any(joined) else head_joint(w, b, movement=n_mj > 0)
    nl = len(bondmod.leaves(w.thickness, b.width, j)[0])
    # what each opening and its lintel take out: (first course, last course, along interval),
    # on the course lines the gauge rod sets out
    takes: list[tuple[int, int, tuple[float, float]]] = []
    for op in w.openings:
        s0, s1 = op.offset, op.offset + op.width
        rows = levels.blocked(op.sill, op.head, n)
        if len(rows):
            takes.append((rows.start, rows.stop - 1, (s0, s1)))
        kl = levels.lintel_course(op.head)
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
                total += count * _course(w, b, j, nl, length, first, blocked, joined, (n_mj, mj_width))
    return total


def header_joint(w, b, j: float) -> float | None:
    """English bond's header-course joint [m] for stretcher joints ``j`` (as
    :meth:`kbts.run_context.RunCtx.header_joint`: :func:`kbts.bond.english_header_joint` where
    it is within the wall's ``head_joint_tolerance``), None otherwise."""
    if w.bond != "english":
        return None
    jh = bondmod.english_header_joint(b.length, b.width, j)
    return jh if abs(jh - w.head_joint) <= w.head_joint_tolerance + 1e-9 and jh > 0 else None


def _course(w, b, j: float, nl: int, length: float, k: int, blocked, joined, movement=(0, 0.0)) -> float:
    """Bricks in course ``k`` of wall ``w`` with the ``blocked`` intervals [m] taken out and
    ``movement`` = (count, width [m]) movement joints through it."""
    pat = bondmod.course_pattern(w.bond, k, b.length, b.width, j, header_joint(w, b, j))
    if bond_bands.wall_is_one_and_half(w, b):
        # two bands each course: a stretcher and two headers per module (kbts.bond_bands)
        pat, nl = bondmod.course_pattern(w.bond, 1, b.length, b.width, j), 3
    per_period = sum(nl if e == "S" else 1 for e in pat.elements)
    per_m, per_piece = per_period / pat.period, per_period / len(pat.elements)
    unit = pat.period / len(pat.elements)
    # a free end starts on the grid: the pattern's phase leaves a part piece there (half a
    # brick in the shifted courses of stretcher bond, the queen closer of a header course); at
    # a corner the bond turns with whole quoins
    free_end = (pat.phase % unit) / unit
    at_end = (0.0 if joined[0] else free_end, 0.0 if joined[1] else free_end)
    jc = pat.joint  # this course's head joint
    module = (length + jc) / unit
    off_module = abs(module - round(module)) > 1e-6
    segs = _segments(0.0, length, blocked)
    reveal_end = HEADER_REVEAL_END if stop_ends.applies(w.bond, bond_bands.wall_is_one_and_half(w, b), pat) else CUT_END
    total = 0.0
    for s0, s1 in segs:
        ends = sum(at_end[i] if abs(x - e) < 1e-9 else reveal_end for i, (x, e) in enumerate(((s0, 0.0), (s1, length))))
        total += (s1 - s0 + jc) * per_m + ends * per_piece
    if len(segs) == 1 and segs[0] == (0.0, length) and off_module and not any(joined):
        total += CUT_END * per_piece  # where the grids laid from both ends meet
    n_mj, width = movement
    if n_mj:
        # each joint sits on a perpend of course 1 (kbts.movement.place_joints), its gap in
        # place of a head joint; a course whose grid is shifted from course 1's has a unit
        # across it instead, laid as two bats, one piece more
        p1 = bondmod.course_pattern(w.bond, 1, b.length, b.width, j)
        same = p1.elements == pat.elements and abs((pat.phase - p1.phase) % pat.period) < 1e-9
        total += n_mj * ((0.0 if same else per_piece) - (width - jc) * per_m)
    return total


def _contacts(plan) -> list[tuple[int, int, int]]:
    """(wall, end 0/1, other wall) for every wall end within its thickness of another wall's
    start or end (a corner) [-]; found with a k-d tree, near-linear in the walls."""
    walls = plan.walls
    if len(walls) < 2:
        return []
    from scipy.spatial import cKDTree  # (imported only for plans of several walls: it takes a while)

    pts = np.array([p for w in walls for p in (w.start, w.end)], dtype=float)
    reach = np.repeat([w.thickness for w in walls], 2)
    tree = cKDTree(pts)
    out = []
    for k in range(len(pts)):
        for m in tree.query_ball_point(pts[k], r=float(reach[k])):
            if m // 2 != k // 2:
                out.append((k // 2, k % 2, m // 2))
    return out


def joined_ends(plan, contacts=None) -> list[tuple[bool, bool]]:
    """For each wall, whether its start and its end lie within its thickness of another wall's
    start or end (a corner) [-] (``contacts``: :func:`_contacts`, found if not given)."""
    flags = [[False, False] for _ in plan.walls]
    for i, e, _ in (_contacts(plan) if contacts is None else contacts):
        flags[i][e] = True
    return [(a, b) for a, b in flags]


def estimate_plan(plan, catalog, bricks: list) -> list[float]:
    """:func:`estimate_bricks` of every wall of ``plan`` (``bricks``: their catalogue bricks);
    walls meeting at corners share one gauge rod (:func:`kbts.gauge.group_levels`), as the
    layout's bonded walls do."""
    contacts = _contacts(plan)
    joined = joined_ends(plan, contacts)
    group = list(range(len(plan.walls)))

    def find(r: int) -> int:
        while group[r] != r:
            group[r] = group[group[r]]
            r = group[r]
        return r

    for i, _, m in contacts:
        a, b = find(i), find(m)
        if a != b:
            group[max(a, b)] = min(a, b)
    members: dict[int, list[int]] = {}
    for i in range(len(plan.walls)):
        members.setdefault(find(i), []).append(i)
    rules_of: dict[tuple[str, str], object] = {}
    est = [0.0] * len(plan.walls)
    for idx in members.values():
        walls, bs = [plan.walls[i] for i in idx], [bricks[i] for i in idx]
        key = (walls[0].brick, walls[0].mortar)
        if key not in rules_of:
            rules_of[key] = resolve_masonry(catalog, *key)
        levels, _ = gauge.group_levels(walls, bs, catalog, rules_of[key], n_courses, marks_only=True)
        for i in idx:
            w = plan.walls[i]
            k = (w.brick, w.mortar)
            if k not in rules_of:
                rules_of[k] = resolve_masonry(catalog, *k)
            est[i] = estimate_bricks(w, bricks[i], catalog, joined[i], levels, rules_of[k])
    return est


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
