"""A run's laying context: its bond, joints, courses, end conditions and grid anchors.

A run (:mod:`kbts.junctions`) is laid on one bond grid anchored at ``g0`` (a head-joint centre
[m] along the run); at a bonded end the grid is anchored so that the quoin is whole, and a run
bonded at both ends keeps a second grid ``g1`` from the far end, the two meeting at ``cut_at``.
:func:`end_adjust` says how far each course runs past a run end (corners, T-junctions, English
corners); :func:`course_extent` gives each course's present intervals; how the corners and
T-junctions set the course types is in :mod:`kbts.run_corners`. Frames: a run's
coordinate ``s`` along its axis [m]; course k (1 = lowest).
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from kbts import bond as bondmod
from kbts import band_tee, bond_bands
from kbts import gauge
from kbts.errors import LayoutError
from kbts.fill import fill_segment, zone_joints
from kbts.junctions import Junctions, Run
from kbts.layout_band_joint import fit_band_joint, fit_bonded_joints, run_on, run_on_applies
from kbts.layout_model import LayoutOptions
from kbts.openings import OpeningSpan

EPS = 1e-7  # [m]
TOL_LEN = 1e-6  # 1 um [m]
TOL_CUT = 1e-4  # 0.1 mm: a grid change this far past a joint keeps that joint [m]


# --------------------------------------------------------------------------------------------
@dataclass
class RunCtx:
    index: int
    run: Run
    bond: str
    brick_id: str
    l: float
    w: float
    h: float
    bed: float
    j: float  # adjusted head joint [m]
    j_nominal: float
    thickness: float
    base_z: float
    min_cut: float  # fraction of l
    wall_courses: list[int]
    end_courses: list[int]  # courses of the partner at each end (0: no partner)
    tee_courses: list = field(default_factory=list)  # courses of each T-junction's stem
    g0: float = 0.0
    g1: float | None = None  # grid anchor of the far end when both ends are bonded [m]
    cut_at: float = 0.0  # where the two grids meet [m]
    n_courses: int = 0
    courses: list = field(default_factory=list)  # per course: list of (a, b, fa, fb)
    fixed: list = field(default_factory=list)  # per course: fixed joint centres (sorted)
    pieces: list = field(default_factory=list)  # per course: (starts, ends, elems(str array))

    min_cut_length: float = 0.0  # the masonry rule's shortest piece [m]
    lap_min: float = 0.0  # EN 1996-1-1 8.1.4 lap between perpends of consecutive courses [m]
    pier_pairs: bool = True  # header bond: piers between stop ends laid as kbts.stop_ends.pier_pair
    relay: bool = False  # header bond: courses set out from faces down and re-laid whole (kbts.layout_header.relay_header)
    lintels_centred: bool = False  # lintels centred over their openings (kbts.layout_setout.lay_and_search)
    joint_unfitted: float | None = None  # the head joint before kbts.layout_band_joint fitted it [m] (None: not fitted)
    joint_alts: list = field(default_factory=list)  # other (head joint, header joint) fits to try (kbts.layout_setout._fitted_or_not) [m]
    tee_set_out: bool = False  # zones set out from the run's T-junction (kbts.band_tee)
    tee_alts: list = field(default_factory=list)  # other set-outs of a fresh context to try (kbts.band_tee)
    tee_j0: float = 0.0  # the head joint before kbts.band_tee fitted it [m]
    header_fit: float | None = None  # the header bands' joint kbts.layout_band_joint fitted with it [m] (None: kbts.bond.english_header_joint)
    rules: object = None  # kbts.catalog.rules.MasonryRules of the run's brick and mortar
    shift: int = 0  # course-type offset of the bond (English corners: the two walls differ)
    english_ends: tuple = (None, None)  # per end: index of the outer leaf at an English corner
    levels: object = None  # kbts.gauge.CourseLevels: each course's underside above base_z [m]
    movement: list = field(default_factory=list)  # kbts.movement.MovementJoint laid in the run
    head_range: tuple = (0.0, math.inf)  # head joints may take: the mortar's range within the wall's tolerance [m]
    bands: bool = False  # English bond one and a half bricks thick: two bands per course (kbts.bond_bands)
    reveals: dict = field(default_factory=dict)  # course -> positions of openings' reveals in it [m]
    lap_search: list = field(default_factory=list)  # kbts.layout_lap_search.Tried: perpends the last search left short
    zones: dict | None = None  # (course, band or None) -> grid anchored piecewise from the reveals [(x_from, anchor)] (set_out_from_reveals)

    def grid_zones(self, k: int, leaf: int | None = None) -> list:
        """Course k's grid as zones [(x_from, anchor)] (:func:`kbts.fill.zone_joints`): the
        reveals' set-out where the run has one (:func:`set_out_from_reveals`), else the start's
        grid and, beyond ``far_cut``, the far end's [m]."""
        key = (k, leaf if self.bands else None)
        if self.zones is not None and key in self.zones:
            return self.zones[key]
        out = [(-math.inf, self.g0)]
        if self.g1 is not None:
            out.append((self.far_cut(k, leaf), self.far_anchor(k, leaf)))
        return out

    def joints(self, k: int, lo: float, hi: float) -> np.ndarray:
        """Course k's grid joints in [lo, hi] [m]: of the reveals' set-out where there is one,
        else of the start's grid."""
        if self.zones is not None and (k, None) in self.zones:
            return zone_joints(self.pattern(k), self.zones[(k, None)], lo, hi)[0]
        return bondmod.grid_joints(self.pattern(k), self.g0, lo, hi)[0]

    def reveal_ends(self, k: int, a: float, b: float, fa: bool, fb: bool) -> tuple[bool, bool]:
        """Whether each end of course k's segment [a, b] (free: not ``fa`` / ``fb``) is an
        opening's reveal (:mod:`kbts.stop_ends`)."""
        rev = self.reveals.get(k, ())
        return (not fa and any(abs(a - r) < 1e-6 for r in rev), not fb and any(abs(b - r) < 1e-6 for r in rev))

    def pattern(self, k: int, leaf: int | None = None) -> bondmod.CoursePattern:
        """Course k's pattern; for a wall one and a half bricks thick, that of band ``leaf``
        (None: the header band, which holds all of the course's joints)."""
        if self.bands:
            return bond_bands.band_pattern(k + self.shift, leaf, self.l, self.w, self.j, self.header_joint())
        return bondmod.course_pattern(self.bond, k + self.shift, self.l, self.w, self.j, self.header_joint())

    def far_anchor(self, k: int, leaf: int | None = None) -> float | None:
        """The grid anchor of the far end (``g1``) for course k's band ``leaf``: a band's own
        mirror of its start (:func:`kbts.bond_bands.mirror_anchor`) in a wall one and a half
        bricks thick, else the run's ``g1`` [m]."""
        if not self.bands or self.g1 is None:
            return self.g1
        return bond_bands.mirror_anchor(self.band_origin(1), self.j, self.pattern(k, leaf).phase)

    def band_origin(self, e: int) -> float:
        """Where the bands' grid is set out from at run end ``e`` [m along the run]: a free end
        itself; at a corner (or a T-junction's stem end) the partner's outer (far) face, moved on by the corner's offset
        (:func:`kbts.bond_bands.corner_offset`) towards the run's inside."""
        end = self.run.ends[e]
        edge = 0.0 if e == 0 else self.run.length
        if end.kind not in ("corner", "stem"):
            return edge
        k = 1 if end.through_odd else 2
        gamma = bond_bands.corner_offset((k + self.shift) % 2 == 1, self.l, self.j)
        return edge - end.partner_thickness / 2 + gamma if e == 0 else edge + end.partner_thickness / 2 - gamma

    def far_cut(self, k: int, leaf: int | None = None) -> float:
        """Where course k (band ``leaf``) changes from the start's grid to the far end's [m]:
        ``cut_at``; in a wall one and a half bricks thick, just past the start grid's joint
        nearest it, so the piece where the grids meet is the grids' own offset (a half bat
        between three-quarter-bat stop ends) and not a window the repair re-splits."""
        if not self.bands or self.g1 is None:
            return self.cut_at
        pat = self.pattern(k, leaf)
        g, _ = bondmod.grid_joints(pat, self.g0, self.cut_at - pat.period, self.cut_at + pat.period)
        if not len(g):
            return self.cut_at
        return float(g[np.argmin(np.abs(g - self.cut_at))]) + TOL_CUT

    def band(self, k: int, leaf: int) -> "bond_bands.Band":
        """Band ``leaf`` of course k (a wall one and a half bricks thick)."""
        return bond_bands.bands(k + self.shift, self.thickness, self.l, self.w)[leaf]

    def header_joint(self) -> float | None:
        """English bond's header-course joint (:func:`kbts.bond.english_header_joint`) where it
        is in the head-joint range [m]; None (the stretchers' joint) otherwise."""
        if self.bond != "english":
            return None
        jh = bondmod.english_header_joint(self.l, self.w, self.j)
        lo, hi = self.head_range
        if self.bands:
            jh = bond_bands.fitted_header_joint(self.run.length, self.w, jh, self.run.ends, self.run.tees)
            if self.header_fit is not None:  # (fitted with the head joint, kbts.layout_band_joint.fit_bonded_joints)
                jh = self.header_fit
        return jh if lo - 1e-9 <= jh <= hi + 1e-9 else None

    def per_leaf(self, k: int) -> bool:
        """Course k's leaves end differently (a stretcher course at an English corner), or are
        laid as bands of their own (a wall one and a half bricks thick)."""
        if self.bands:
            return True
        english = any(e is not None and e >= 0 for e in self.english_ends) or \
            any(getattr(t, "english_leaf", None) is not None for t in self.run.tees)
        return english and self.pattern(k).elements == ("S",)


def course_pitch(w, b) -> float:
    return b.height + w.bed_joint


def n_courses(w, b) -> int:
    """The wall's height over the course pitch, rounded; a wall finished with a levelling course
    (:class:`kbts.levelling.LevelledWall`) has the count it was given."""
    fixed = getattr(w, "courses", None)
    if fixed is not None:
        return fixed
    return max(1, int(math.floor(w.height / course_pitch(w, b) + 0.5 + 1e-9)))


def end_adjust(ctx: RunCtx, e: int, k: int, leaf: int | None = None) -> tuple[float, bool]:
    """(how far the course extends beyond run end e [m], whether the end is a fixed joint).

    At an English-bond corner of one-brick walls the wall showing stretchers passes through
    with its outer leaf only (its inner leaf stops at the other wall's inner face) and the other
    wall's header course runs on to that outer leaf: its first piece is the queen closer."""
    end = ctx.run.ends[e]
    if end.kind == "free":
        return skew_ext(ctx, e), False
    through = ((k % 2 == 1) == end.through_odd) or k > ctx.end_courses[e]
    outer = ctx.english_ends[e]
    if outer == -1:  # an English stem end
        if k > ctx.end_courses[e]:
            return end.partner_thickness / 2, False
        if ctx.pattern(k).elements == ("H",):
            return end.partner_thickness / 2 - ctx.w - ctx.j, True
        return -(end.partner_thickness / 2 + ctx.j), True
    if outer is not None and k <= ctx.end_courses[e]:
        if through:
            if leaf is None or leaf == outer:
                return end.partner_thickness / 2, False
            return -(end.partner_thickness / 2 + ctx.j), True
        return end.partner_thickness / 2 - ctx.w - ctx.j, True
    if through:
        return end.partner_thickness / 2, False
    return -(end.partner_thickness / 2 + ctx.j), True


def skew_ext(ctx: RunCtx, e: int) -> float:
    """How far the courses run past free run end e to reach its skew end line at its furthest
    across the wall (:mod:`kbts.skew`; negative: they stop short of the axis end) [m]; 0 for a
    square free end. The pieces are clipped by the line afterwards (:mod:`kbts.layout_tables`)."""
    sk = ctx.run.ends[e].skew
    if sk is None:
        return 0.0
    r = sk.reach(ctx.thickness / 2)
    return r - ctx.run.length if e == 1 else -r


def present(ctx: RunCtx, k: int) -> list[tuple[float, float]]:
    out: list[list[float]] = []
    for rw, n in zip(ctx.run.walls, ctx.wall_courses):
        if n < k:
            continue
        if out and abs(out[-1][1] - rw.s0) < TOL_LEN:
            out[-1][1] = rw.s1
        else:
            out.append([rw.s0, rw.s1])
    return [(a, b) for a, b in out]


def opening_spans(plan, ctx: RunCtx) -> list[OpeningSpan]:
    spans = []
    for rw in ctx.run.walls:
        w = plan.walls[rw.index]
        for oi, o in enumerate(w.openings):
            if rw.reversed:
                s0, s1 = rw.s1 - o.offset - o.width, rw.s1 - o.offset
            else:
                s0, s1 = rw.s0 + o.offset, rw.s0 + o.offset + o.width
            spans.append(OpeningSpan(rw.index, oi, o.id, round(s0, 9), round(s1, 9), round(o.sill, 9),
                                     round(o.head, 9)))
    return spans


def check_clear(ctx: RunCtx, op: OpeningSpan, s0: float, s1: float, what: str, plan) -> None:
    """An opening (or its lintel) must keep clear of corners and T-junctions of the run."""
    path = f"walls[{op.wall_index}].openings[{op.opening_index}].offset"
    wid = plan.walls[op.wall_index].id
    zones = []
    for e, end in enumerate(ctx.run.ends):
        if end.kind != "free":
            edge = 0.0 if e == 0 else ctx.run.length
            half = end.partner_thickness / 2 + ctx.j
            zones.append((edge - half, edge + half))
    for t in ctx.run.tees:
        half = t.stem_thickness / 2 + ctx.j
        zones.append((t.s - half, t.s + half))
    for z0, z1 in zones:
        if s0 < z1 - EPS and s1 > z0 + EPS:
            raise LayoutError(
                f"{what} of opening {op.id!r} in wall {wid!r} runs into a junction with another wall "
                f"(it must keep {1e3 * (z1 - z0) / 2:.0f} mm clear of the junction's centre line)",
                code="opening_at_junction", path=path)


def make_ctx(plan, bricks, junc: Junctions, r: int, options: LayoutOptions,
              shifts: dict | None = None, outer: dict | None = None,
              joints: dict[str, tuple[float, float]] | None = None, masonry=None, levels=None) -> RunCtx:
    """The context of run ``r``; ``masonry(brick_id, mortar_id)`` gives the
    :class:`kbts.catalog.rules.MasonryRules` (None: no masonry rules)."""
    run = junc.runs[r]
    first = plan.walls[run.walls[0].index]
    b = bricks[run.walls[0].index]
    wall_courses = [n_courses(plan.walls[rw.index], bricks[rw.index]) for rw in run.walls]
    end_courses = []
    for e, end in enumerate(run.ends):
        if end.kind == "free":
            end_courses.append(0)
            continue
        prun = junc.runs[end.partner]
        if end.kind == "corner":
            # the partner's wall at the end that meets us
            here = run.origin if e == 0 else run.origin + run.u * run.length
            d0 = np.linalg.norm(prun.origin - here)
            rw = prun.walls[0] if d0 < 1e-3 else prun.walls[-1]
        else:
            here = run.origin if e == 0 else run.origin + run.u * run.length
            s = float((here - prun.origin) @ prun.u)
            rw = next((m for m in prun.walls if m.s0 - 1e-3 <= s <= m.s1 + 1e-3), prun.walls[0])
        end_courses.append(n_courses(plan.walls[rw.index], bricks[rw.index]))
    mcf = options.min_cut_fraction if options.min_cut_fraction is not None else b.min_cut_fraction
    ctx = RunCtx(r, run, first.bond, b.id, b.length, b.width, b.height, first.bed_joint,
                  first.head_joint, first.head_joint, first.thickness, first.base_z, mcf,
                  wall_courses, end_courses)
    ctx.n_courses = max(wall_courses)
    ctx.bands = bond_bands.wall_is_one_and_half(first, b)
    ctx.levels = (levels or {}).get(r) or gauge.uniform(ctx.n_courses, ctx.h, ctx.bed)
    if masonry is not None:
        ctx.rules = masonry(first.brick, first.mortar)
        ctx.min_cut_length = ctx.rules.value("min_cut_length", 0.0)
        ctx.lap_min = ctx.rules.lap_min(b.height)[0]
    ctx.shift = (shifts or {}).get(r, 0)
    ctx.english_ends = tuple((outer or {}).get((r, e)) for e in (0, 1))
    for t in run.tees:
        srun = junc.runs[t.stem]
        point = run.origin + t.s * run.u
        s_other = float((point - srun.origin) @ srun.u)
        rw = next((m for m in srun.walls if m.s0 - 1e-3 <= s_other <= m.s1 + 1e-3), srun.walls[0])
        ctx.tee_courses.append(n_courses(plan.walls[rw.index], bricks[rw.index]))
    mortar_lo, mortar_hi = (joints or {}).get(first.mortar, (0.0, math.inf))
    ctx.head_range = (max(mortar_lo, first.head_joint - first.head_joint_tolerance),
                      min(mortar_hi, first.head_joint + first.head_joint_tolerance))
    if not _has_movement_joints(ctx):
        # (a run with movement joints keeps the nominal joint: the units beside each gap take
        # up the gap's excess over a joint from the joints behind them, kbts.movement)
        adjust_joint(ctx, first.head_joint_tolerance, mortar_lo, mortar_hi)
    ctx.g0 = round(anchor(ctx), 9)
    ends = run.ends
    if ends[0].kind != "free" and ends[1].kind != "free":
        # bonded at both ends: each end keeps its own grid (whole quoins, half-brick laps at
        # the junction) and the two grids meet at one column, inside an opening if there is
        # one (the sill and lintel courses take the cut), else mid-run
        k = 1 if ends[1].through_odd else 2
        ctx.g1 = round(run.length + ends[1].partner_thickness / 2 + ctx.j / 2 - ctx.pattern(k).phase
                       + quoin_shift(ctx, ends[1]), 9)
    elif ends[0].kind == "free" and ends[1].kind == "free" and not run.tees and (ctx.bands or not _ends_whole(ctx)):
        # free at both ends: the far end mirrors the start (a stopped end the bond's own way,
        # whole units and standard bats), and an off-module length is taken up by one cut per
        # course where the two grids meet, instead of short cuts at the far end
        pat = ctx.pattern(1)
        ctx.g1 = round(run.length + skew_ext(ctx, 1) + ctx.j / 2 - pat.phase - (pat.period - pat.alongs[-1] - ctx.j), 9)
    if ctx.bands:
        # two bands: set out from each end as a stop end or the bands' corner (kbts.bond_bands);
        # each band keeps its own mirror of the far end (RunCtx.far_anchor). A wall passes
        # through its first corner in its type-A courses (front stretchers), so that walls of
        # the same length on the module lay alike whichever of the two passes through in odd
        # courses
        corner = next((e for e in run.ends if e.kind in ("corner", "stem")), None)
        if corner is not None:
            ctx.shift = 0 if corner.through_odd else 1
        ctx.g0 = round(ctx.band_origin(0) - ctx.j / 2, 9)
        ctx.g1 = round(ctx.band_origin(1) + ctx.j / 2, 9)
        spans, moves = opening_spans(plan, ctx), _has_movement_joints(ctx)
        if not run.tees and not moves and not spans:
            # the head joint within its range that brings the two ends' grids onto one
            # another (kbts.layout_band_joint: else a make-up offset breaks the lap mid-run);
            # at a corner or a stem's end, with the header bands' joint (fit_bonded_joints)
            if all(e.kind == "free" for e in ends):
                fit_band_joint(ctx)
            else:
                fit_bonded_joints(ctx)
        elif band_tee.applies(ctx, spans, moves):
            band_tee.set_out_from_tee(ctx)  # (from its T-junction's faces, kbts.band_tee)
    if ctx.g1 is not None:
        spans = opening_spans(plan, ctx)
        if spans:
            widest = max(spans, key=lambda o: round(o.s1 - o.s0, 6))  # ties: the first (robust to noise)
            ctx.cut_at = (widest.s0 + widest.s1) / 2
        else:
            ctx.cut_at = run.length / 2
    if ctx.bands and run_on_applies(ctx, opening_spans(plan, ctx), _has_movement_joints(ctx)):
        run_on(ctx)  # (a corner's run with openings: its grid run on to the free end first, kbts.layout_band_joint)
    return ctx


REVEAL_BONDS = ("english", "flemish")  # bonds whose reveals are set out (their courses lap a quarter brick; header bond: kbts.stop_ends)


def set_out_from_reveals(ctx: RunCtx, spans: list[OpeningSpan]) -> None:
    """Set the run's bond out from its openings' reveals, as a bricklayer sets out each pier
    and plumbs its perpends (issue 15 item 6): in every course, the grid around each reveal
    line is anchored at the reveal as the bond's own stop end there (the start's grid where a
    pier starts at the line, the far end's mirror where one ends at it), in the courses beside
    the opening and in those under its sill and over its lintel alike, so no course's joints
    fall a few millimetres off the reveal of the course next to it; the wall's ends keep their
    own grids. The grids meet midway between consecutive lines (mid-pier, mid-opening: a
    broken bond), where the fill takes the make-up cut and the repair keeps it lapped;
    neighbouring lines whose grids agree (a pier on the bond's module) are one zone with no
    cut (``ctx.zones``: (course, band) -> zones; the bands' own stop ends are written for a
    wall one and a half bricks thick, but measured there it laid straight joints where its
    bands' grids break (1.5-brick 3000 mm with a door: laps under 40 mm 6 -> 32), so such walls,
    and those with movement joints or T-junctions, keep their grids)."""
    if not reveal_set_out_applies(ctx, spans):
        return
    j = ctx.j
    zones: dict = {}
    for k in range(1, ctx.n_courses + 1):
        for leaf in ((0, 1, None) if ctx.bands else (None,)):
            pat = ctx.pattern(k, leaf)
            if ctx.bands:
                # each band its own stop ends (kbts.bond_bands): its start's grid, its far end's mirror
                ends = [(0.0, ctx.g0), (ctx.run.length, ctx.far_anchor(k, leaf) if ctx.g1 is not None else ctx.g0)]
                end_anchor = (lambda r, pat=pat: bond_bands.mirror_anchor(r, j, pat.phase))
            else:
                pat1 = ctx.pattern(1)
                mirror = pat1.phase + (pat1.period - pat1.alongs[-1] - j)
                ends = [(0.0, ctx.g0), (ctx.run.length, ctx.g1 if ctx.g1 is not None else ctx.g0)]
                end_anchor = (lambda r, mirror=mirror: r + j / 2 - mirror)
            lines = list(ends)
            for op in spans:
                lines.append((op.s0, end_anchor(op.s0)))  # a pier ends at the opening's start
                lines.append((op.s1, op.s1 - j / 2))  # and the next starts at its end
            lines.sort(key=lambda x: x[0])
            zs = [(-math.inf, lines[0][1])]
            for (x0, _), (x1, g) in zip(lines[:-1], lines[1:]):
                d = (g - zs[-1][1]) / pat.period
                if abs(d - round(d)) * pat.period < 1e-4:
                    continue  # the same grid: no cut between them
                zs.append(((x0 + x1) / 2, round(g, 9)))
            zones[(k, leaf)] = zs
    ctx.zones = zones


def reveal_set_out_applies(ctx: RunCtx, spans) -> bool:
    """Whether :func:`set_out_from_reveals` may set run ``ctx`` out from its reveals."""
    return bool(spans) and not ctx.bands and ctx.bond in REVEAL_BONDS and not ctx.run.tees and \
        not _has_movement_joints(ctx)


def _has_movement_joints(ctx: RunCtx) -> bool:
    r = ctx.rules
    return r is not None and r.movement_joint_spacing is not None and r.movement_joint_width is not None and \
        ctx.run.length > float(r.movement_joint_spacing.value) + 1e-9


def _ends_whole(ctx: RunCtx) -> bool:
    """Whether the grid from the start leaves a standard unit (whole, half or three-quarter
    bat, header, queen closer) at the far end of courses 1 and 2 (then it needs no mirror)."""
    l, w, j = ctx.l, ctx.w, ctx.j
    std = {"S": np.array([l, bondmod.fraction_length(0.5, l, j), bondmod.fraction_length(0.75, l, j)]),
           "H": np.array([w, (w - j) / 2])}
    for k in (1, 2):
        pat = ctx.pattern(k)
        for a, b, _, _ in course_extent(ctx, k):
            st, en, el = fill_segment(a, b, pat, ctx.g0, j)
            last = en[-1] - st[-1]
            ok = np.min(np.abs(std[pat.elements[int(el[-1])]] - last)) <= bondmod.TOL_KIND
            # a queen closer ends a course of a bond with headers whatever the grid's element
            ok |= "H" in pat.elements and abs(last - (w - j) / 2) <= bondmod.TOL_KIND
            if not ok:
                return False
    return True


def course_extent(ctx: RunCtx, k: int, leaf: int | None = None):
    """Present intervals of course k (of one leaf, or all) with the run's end conditions:
    (a, b, fa, fb) list."""
    out = []
    for a, b in present(ctx, k):
        fa = fb = False
        if abs(a) < TOL_LEN:
            d, fa = end_adjust(ctx, 0, k, leaf)
            a = -d
        if abs(b - ctx.run.length) < TOL_LEN:
            d, fb = end_adjust(ctx, 1, k, leaf)
            b = b + d
        out.append((a, b, fa, fb))
    return out


def adjust_joint(ctx: RunCtx, tol: float, lo: float = 0.0, hi: float = math.inf) -> None:
    """Head-joint adjustment within tolerance ``tol`` [m] so that course 1 is a whole number of
    units, and only to a joint inside the mortar's range [lo, hi] [m] (a short wall with a large
    tolerance could otherwise get a 120 mm perpend)."""
    pat = bondmod.course_pattern(ctx.bond, 1, ctx.l, ctx.w, ctx.j)
    if not pat.single or tol <= 0:
        return
    if any(e.kind != "free" for e in ctx.run.ends) or ctx.run.tees:
        # at junctions the courses' extents differ by the other wall's thickness: keep the
        # nominal joint, on which a half-brick return gives the half-brick lap exactly
        return
    ext = course_extent(ctx, 1)
    if len(ext) != 1:
        return
    a, b, _, _ = ext[0]
    length = b - a
    unit = pat.alongs[0]
    n = int(round((length + ctx.j) / (unit + ctx.j)))
    if n < 2:
        return
    j2 = (length - n * unit) / (n - 1)
    if abs(j2 - ctx.j) <= tol + 1e-9 and j2 > 0 and lo - 1e-9 <= j2 <= hi + 1e-9:
        ctx.j = j2


def quoin_shift(ctx: RunCtx, end) -> float:
    """How far the grid is moved from a corner's arris (or a stem's end at a T) [m]: half a
    header pitch for header bond (issue 15 item 5), else 0. The course passing through the
    corner then ends with a queen closer and a header (swapped to header first, closer next to
    it: the quoin, :func:`kbts.fill.closer_inside`), the course that stops against the other
    wall's quoin header runs on with whole headers from it, so the perpends of the two lap by a
    quarter brick; unshifted, the closer sat against the other wall's quoin and its joint ran
    straight up over the through course's second header (lap 0)."""
    if end.kind not in ("corner", "stem") or ctx.bands or ctx.bond != "header":
        return 0.0
    return (ctx.w + ctx.j) / 2


def anchor(ctx: RunCtx) -> float:
    """The grid anchor g0 (a head-joint centre) of the run [m]."""
    j = ctx.j
    ends = ctx.run.ends
    if ends[0].kind != "free":
        k = 1 if ends[0].through_odd else 2
        return -ends[0].partner_thickness / 2 - j / 2 - ctx.pattern(k).phase + quoin_shift(ctx, ends[0])
    if ends[1].kind != "free":
        k = 1 if ends[1].through_odd else 2
        return ctx.run.length + ends[1].partner_thickness / 2 + j / 2 - ctx.pattern(k).phase + quoin_shift(ctx, ends[1])
    return -skew_ext(ctx, 0) - j / 2


def subtract(a: float, b: float, fa: bool, fb: bool, blocked: list[tuple[float, float, bool]]):
    """[a, b] minus blocked intervals (b0, b1, fixed) -> segments (a, b, fa, fb)."""
    segs = []
    cur, fcur = a, fa
    for b0, b1, fixed in sorted(blocked):
        if b1 <= cur + EPS or b0 >= b - EPS:
            continue
        if b0 > cur + EPS:
            segs.append((cur, b0, fcur, fixed))
        if b1 > cur:
            cur, fcur = b1, fixed
    if b > cur + EPS:
        segs.append((cur, b, fcur, fb))
    return segs
