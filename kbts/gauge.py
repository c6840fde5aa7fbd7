"""The gauge rod: course levels set out so that sills and heads land on course lines.

A course's *level* is the height of its bricks' underside above the wall's ``base_z`` [m]
(course k = 1 is the lowest; the bed joint under course k is ``level[k] - top[k-1]``, with
``top[0] = 0`` the base). With every bed joint at its nominal thickness ``bed`` the levels are
``bed + (k - 1) * (h + bed)`` (h the brick height); :func:`uniform` gives them.

A bricklayer sets the courses out with a gauge rod instead: the bed joints of the courses
between two marks (a sill, a head) are all made equal, within the mortar's range
(``masonry-gauge``: ``gauge_bed_joint_min`` to ``gauge_bed_joint_max``), so that the marks fall
on course lines. :func:`set_out` does this from the base up, mark by mark:

- a sill at height S wants the top of some course n at S (``level[n] = S - h``);
- a head at height H wants the underside of the lintel's course m at H (``level[m] = H``); the
  lintel fills ``slots`` course slots with nominal joints, so the levels of those courses are
  kept nominal above m;
- a wall's height wants the top of its last course there (a wall plate, a floor); the rod runs
  to it: a sill or head is met only where the courses above can still end within half a course
  of the drawn height (as with nominal joints), and nearest to it among the ways that do.

Between the last level fixed and the next mark the number of courses is the one whose equal
bed joint is nearest the nominal; where no number of courses gives a joint inside the range
(two marks too close, or a mark too near the base), the joints are clamped to the range and
the mark is missed by the least that allows: :func:`kbts.masonry_checks.built_openings` then
reports the built sill or head beside the drawn one. Walls bonded to each other (corners,
T-junctions, crossings) share one set of levels, from the marks of all their openings.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

EPS = 1e-7  # [m]
TOL_MARK = 5e-3  # 5 mm: a course top this far above a sill, or a lintel's underside this far below a head,
# still builds the opening on that course line (the difference is reported) [m]


@dataclass(frozen=True)
class CourseLevels:
    """Levels of courses 1..n (``level[0]`` is unused, 0) [m above base_z]; h: brick height,
    bed: nominal bed joint [m]. Courses above n continue at the nominal pitch."""

    level: np.ndarray
    h: float
    bed: float

    @property
    def n(self) -> int:
        return len(self.level) - 1

    def under(self, k) -> np.ndarray | float:
        """Underside of course(s) k (1-based; beyond n at the nominal pitch) [m]."""
        k = np.asarray(k)
        n = self.n
        kk = np.clip(k, 1, n)
        out = self.level[kk] + (k - kk) * (self.h + self.bed)
        return float(out) if out.ndim == 0 else out

    def top(self, k: int) -> float:
        """Top of course k (0: the base) [m]."""
        return 0.0 if k <= 0 else float(self.under(k)) + self.h

    def bed_under(self, k) -> np.ndarray:
        """The bed joint under course(s) k [m]."""
        k = np.asarray(k)
        below = np.where(k > 1, self.under(np.maximum(k - 1, 1)) + self.h, 0.0)
        return self.under(k) - below

    def first_above(self, sill: float) -> int:
        """The first course whose top is above ``sill`` (by more than TOL_MARK) [m]."""
        k = int(np.searchsorted(self.level[1:] + self.h, sill + TOL_MARK + EPS, side="right")) + 1
        if k > self.n:
            c = self.h + self.bed
            k = self.n + max(1, math.floor((sill + TOL_MARK - self.top(self.n)) / c + 1e-6) + 1)
        return k

    def lintel_course(self, head: float) -> int:
        """The first course whose underside is at or above ``head`` (less TOL_MARK) [m]: a
        lintel's slot."""
        k = int(np.searchsorted(self.level[1:], head - TOL_MARK - EPS, side="left")) + 1
        if k > self.n:
            c = self.h + self.bed
            k = self.n + max(1, math.ceil((head - TOL_MARK - self.level[self.n]) / c - 1e-6))
        return k

    def blocked(self, sill: float, head: float, n: int) -> range:
        """Courses (1-based, at most n) whose bricks would overlap an opening from ``sill`` to
        ``head`` [m]."""
        return range(max(1, self.first_above(sill)), min(n, self.lintel_course(head) - 1) + 1)

    def bed_range(self, n: int | None = None) -> tuple[float, float]:
        """The thinnest and thickest bed joint of courses 1..n [m]."""
        b = self.bed_under(np.arange(1, (n or self.n) + 1))
        return float(b.min()), float(b.max())


def uniform(n: int, h: float, bed: float) -> CourseLevels:
    """Every bed joint nominal."""
    lv = np.zeros(n + 1)
    lv[1:] = bed + np.arange(n) * (h + bed)
    return CourseLevels(lv, h, bed)


@dataclass(frozen=True)
class Mark:
    """A height the courses should meet [m above base]: ``level`` the underside of some course
    must be at, and ``slots`` course slots above it kept at the nominal pitch (a lintel).
    ``side``: +1 for a sill (the course may end at most TOL_MARK above it: higher, the course
    would be cut out of the opening), -1 for a head (the lintel's course may start at most
    TOL_MARK below it)."""

    level: float
    slots: int = 1
    side: int = 1
    course: int | None = None  # the course that must meet it (the wall's top course), else any


def set_out(n: int, h: float, bed: float, bed_min: float, bed_max: float, marks: list[Mark]) -> CourseLevels:
    """Levels of n courses meeting ``marks`` with bed joints in [bed_min, bed_max] [m] (see the
    module docstring)."""
    lv = uniform(n, h, bed).level.copy()
    c = h + bed
    tops = [mk for mk in marks if mk.course is not None]

    def top_miss(p2: int, up2: float) -> float:
        """How far the walls' tops would end from their marks with course p2 at up2 [m]."""
        worst = 0.0
        for t in tops:
            if t.course < p2:
                continue
            k = t.course - p2
            if k == 0:
                worst = max(worst, abs(up2 - t.level))
                continue
            bt = min(max((t.level - up2) / k - h, bed_min), bed_max)
            worst = max(worst, abs(k * (h + bt) - (t.level - up2)))
        return worst

    p, up = 0, -h  # last fixed course and its level (course 0: the base, whose top is 0)
    for mk in sorted(marks, key=lambda m: m.level):
        span = mk.level - up
        if span < h + bed_min - 1e-3 or p >= n:
            continue  # passed already (within the lintel below, or under the last mark): missed
        best = None
        cands = {max(1, math.floor(span / c)), max(1, math.ceil(span / c)), max(1, math.floor(span / c) - 1),
                 math.ceil(span / c) + 1}
        if mk.course is not None:
            cands = {mk.course - p} if mk.course > p else set()
        for m in cands:
            b = span / m - h
            bc = min(max(b, bed_min), bed_max)
            miss = m * (h + bc) - span  # > 0: the course line lands above the mark
            bad = mk.side * miss > TOL_MARK  # the opening would be built a course off
            if p + m > n:
                continue
            # the rod runs to the walls' tops: a mark is met only where the courses above can
            # still end within half a course of them (else the opening is reported instead)
            q = min(n, p + m + mk.slots - 1)
            tm = top_miss(q, up + m * (h + bc) + (q - p - m) * c)
            key = (tm > c / 2 - EPS, bad, round(abs(miss), 6), round(tm, 6), abs(bc - bed))
            if best is None or key < best[0]:
                best = (key, m, bc)
        if best is None:
            continue
        _, m, bc = best
        lv[p + 1:p + m + 1] = up + (h + bc) * np.arange(1, m + 1)
        p += m
        up = lv[p]
        hold = min(n, p + mk.slots - 1)
        lv[p + 1:hold + 1] = up + c * np.arange(1, hold - p + 1)
        p, up = hold, lv[hold]
        # above the last mark the joints are nominal again
        lv[p + 1:] = up + c * np.arange(1, n - p + 1)
    return CourseLevels(lv, h, bed)


def plan_levels(plan, catalog, bricks: list, junc, masonry, n_courses) -> tuple[dict[int, CourseLevels], list[dict]]:
    """Course levels of every run (runs bonded to each other share them) and, per group of
    bonded runs set out by the gauge rule, ``{"walls", "rule", "bed_joint_min_mm",
    "bed_joint_max_mm"}`` (the thinnest and thickest bed joint laid). (The leaves of a cavity
    wall are then set to one rod: :func:`kbts.gauge_tied.common_gauge`.)

    ``masonry(brick_id, mortar_id)`` gives the :class:`kbts.catalog.rules.MasonryRules` (or
    None: no gauge rule); ``n_courses(wall, brick)`` the number of courses of a wall."""
    runs = junc.runs
    group = list(range(len(runs)))

    def find(r: int) -> int:
        while group[r] != r:
            group[r] = group[group[r]]
            r = group[r]
        return r

    for r in range(len(runs)):
        for q in junc.partners(r):
            a, b = find(r), find(q)
            if a != b:
                group[max(a, b)] = min(a, b)
    members: dict[int, list[int]] = {}
    for r in range(len(runs)):
        members.setdefault(find(r), []).append(r)
    levels: dict[int, CourseLevels] = {}
    info: list[dict] = []
    for rs in members.values():
        idx = [rw.index for r in rs for rw in runs[r].walls]
        walls, bs = [plan.walls[i] for i in idx], [bricks[i] for i in idx]
        w0 = walls[0]
        rules = masonry(w0.brick, w0.mortar) if masonry is not None else None
        lv, rule = group_levels(walls, bs, catalog, rules, n_courses)
        if rule is not None:
            bmin, bmax = lv.bed_range()
            info.append({"walls": sorted(w.id for w in walls), "rule": rule,
                         "bed_joint_min_mm": round(bmin * 1e3, 2), "bed_joint_max_mm": round(bmax * 1e3, 2)})
        for r in rs:
            levels[r] = lv
    return levels, info


# [-] courses between the highest course wanted and the walls' tops beyond which the tops cannot
# move a course line below (their courses' joints can take up any difference within the range)
TOP_FAR = 200


def group_levels(walls, bricks: list, catalog, rules, n_courses, marks_only: bool = False) -> tuple[CourseLevels, str | None]:
    """Course levels shared by bonded ``walls`` (their catalogue ``bricks``; ``rules`` the
    :class:`kbts.catalog.rules.MasonryRules` of the first, or None) and the rule that set them
    out (None: every joint nominal, no gauge rule or no marks).

    ``n_courses(wall, brick)``: the number of courses of a wall. ``marks_only``: only the course
    lines at the openings are wanted (:mod:`kbts.brick_estimate`): where the walls' tops are more
    than :data:`TOP_FAR` courses above every mark, the rod is set out to there only, without the
    tops (which that far cannot move a course line below), so the cost does not grow with the
    height; courses above continue at the nominal pitch (:meth:`CourseLevels.under`)."""
    from kbts.errors import CatalogError
    from kbts.openings import choose_lintel, lintel_slots

    w0, b0 = walls[0], bricks[0]
    n = max(n_courses(w, b) for w, b in zip(walls, bricks))
    h, bed = b0.height, w0.bed_joint
    lo = rules.gauge_bed_joint_min if rules is not None else None
    hi = rules.gauge_bed_joint_max if rules is not None else None
    marks: list[Mark] = []
    if lo is not None and hi is not None and float(lo.value) <= bed <= float(hi.value):
        for w in walls:
            for o in w.openings:
                if o.sill > EPS:
                    marks.append(Mark(o.sill - h))
                if o.head < w.height - EPS:
                    try:
                        lt = choose_lintel(catalog, o.width, w.thickness, h, bed)
                        slots = lintel_slots(lt.height, h, bed)
                    except CatalogError:
                        slots = 1  # the layout refuses the opening, naming it
                    marks.append(Mark(o.head, slots, side=-1))
    if not marks:
        return uniform(1 if marks_only else n, h, bed), None
    high = max(math.ceil(mk.level / (h + bed)) + mk.slots + 1 for mk in marks)
    if marks_only and n > high + TOP_FAR:
        n = high + TOP_FAR
    else:
        tops: dict[int, list[float]] = {}
        for w, b in zip(walls, bricks):  # the tops of the walls, on the courses they have (walls of one course
            if getattr(w, "courses", None) is not None:  # count but different heights: their mean), but not
                continue  # a levelled wall's: its levelling course takes up its top (kbts.levelling)
            tops.setdefault(n_courses(w, b), []).append(w.height)
        marks.extend(Mark(float(np.mean(v)) - h, side=0, course=k) for k, v in tops.items())
    lv = set_out(n, h, bed, float(lo.value), float(hi.value), marks)
    return lv, (lo.rule if lo.rule == hi.rule else f"{lo.rule}+{hi.rule}")
