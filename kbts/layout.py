"""The layout engine: a validated wall plan to brick placements, lintels and quantities.

Conventions (issue 2 §4; all lengths [m], poses in the site frame, yaw [rad] about z):

- A wall is its centre line ``start`` -> ``end``; its masonry runs end to end, so n bricks in a
  course occupy n*l + (n-1)*j (l brick length, j head joint).
- Course k (1 = lowest) has a bed joint under it: its bricks' centres are at
  ``z = base_z + bed + (k-1)*(h + bed) + h/2``. The number of courses is the wall height over
  (h + bed), rounded, so the top of the last course is within half a course of the height;
  ``built_height`` reports it.
- Bonds (:mod:`kbts.bond`): at a free wall start, odd courses of stretcher bond begin with a full
  brick and even ones with a half brick.
- A length that is not a whole number of bricks first has its head joints adjusted within
  ``head_joint_tolerance``; otherwise cut bricks fill it, never shorter than
  ``min_cut_fraction`` of a brick (the brick type's value, or :class:`LayoutOptions`).
- Openings and lintels: :mod:`kbts.openings`; junctions: :mod:`kbts.junctions`; the grid fill
  and its repairs: :mod:`kbts.fill` (consecutive courses keep their perpends at least a quarter
  brick apart); supports and build order: :mod:`kbts.sequence`.

Collinear walls that share an end are laid as one *run*; every brick belongs to the wall that
holds its centre. A run bonded at both ends lays each end on its own bond grid (whole quoins) and
lets the two grids meet at one column, inside its widest opening if it has one.

Where the bond rules cannot all be met (quarter-lap bonds - English, Flemish, header - off their
module, header-bond junctions), the layout is still built without overlaps and fully supported
and every place that breaks a rule is listed in ``Layout.warnings``.
"""
from __future__ import annotations

import logging
import math
from dataclasses import dataclass, field

import numpy as np

from kbts import bond as bondmod
from kbts.errors import CatalogError, LayoutError
from kbts.fill import fill_segment, repair
from kbts.junctions import Junctions, Run, WallGeom, find_junctions
from kbts.openings import LintelPlacement, OpeningSpan, blocked_courses, choose_lintel, place_lintel
from motion.progress import check_cancel, report

log = logging.getLogger(__name__)

EPS = 1e-7  # [m]
TOL_LEN = 1e-6  # 1 um [m]


@dataclass(frozen=True)
class LayoutOptions:
    """min_cut_fraction: shortest cut as a fraction of the brick length (None: the brick
    type's own); perpend_lap_fraction: least offset between perpends of consecutive courses,
    as a fraction of the brick length; max_bricks: the largest plan laid out, by the estimate
    of :func:`estimate_bricks` (a plan 1000 times the size of a house would otherwise run for
    hours and exhaust memory)."""

    min_cut_fraction: float | None = None
    perpend_lap_fraction: float = 0.25
    max_bricks: int = 1_000_000  # refuse plans estimated above this many bricks (about 30 s of layout)


@dataclass(frozen=True)
class BrickTable:
    """All bricks as numpy columns, in build order (row i has ``seq``-ordered position).

    id, wall, brick: str arrays; wall_index, run, course: int; kind: int8 codes into
    :data:`kbts.bond.KINDS`; length: the piece's own length (its long side) [m]; along, across:
    its extent along and across its wall [m]; header: laid across the wall; s0, s1, o0, o1: its
    footprint in its run's frame [m]; x, y, z: centre in the site frame [m]; yaw [rad];
    seq: build order (shared with lintels); supports: CSR (``support_ptr``, ``support_idx``)
    into items numbered bricks first (0..n-1), then lintels (n..n+m-1); support_fraction: the
    share of the bed resting on supports (1 for course 1).
    """

    id: np.ndarray
    wall: np.ndarray
    wall_index: np.ndarray
    run: np.ndarray
    course: np.ndarray
    kind: np.ndarray
    brick: np.ndarray
    length: np.ndarray
    along: np.ndarray
    across: np.ndarray
    header: np.ndarray
    s0: np.ndarray
    s1: np.ndarray
    o0: np.ndarray
    o1: np.ndarray
    x: np.ndarray
    y: np.ndarray
    z: np.ndarray
    yaw: np.ndarray
    height: np.ndarray
    seq: np.ndarray
    support_ptr: np.ndarray
    support_idx: np.ndarray
    support_fraction: np.ndarray

    def __len__(self) -> int:
        return len(self.id)

    @property
    def kind_name(self) -> np.ndarray:
        return np.asarray(bondmod.KINDS, dtype=object)[self.kind]

    @property
    def supports(self) -> list[np.ndarray]:
        """Per brick, the item indices supporting it (bricks < len(self) <= lintels)."""
        return np.split(self.support_idx, self.support_ptr[1:-1])

    def supports_of(self, i: int) -> np.ndarray:
        """Item indices supporting brick i (bricks < len(self) <= lintels)."""
        return self.support_idx[self.support_ptr[i]:self.support_ptr[i + 1]]


@dataclass(frozen=True)
class Lintel:
    """A placed lintel: centre x, y, z [m], yaw [rad], length/width/height [m], mass [kg];
    s0, s1 its ends in its run's frame [m]; course: first course slot; supports: brick
    indices it bears on."""

    id: str
    wall: str
    wall_index: int
    opening: str
    type: str
    run: int
    length: float
    width: float
    height: float
    mass: float
    x: float
    y: float
    z: float
    yaw: float
    s0: float
    s1: float
    course: int
    courses: int
    bearing: float
    seq: int = 0
    supports: tuple[int, ...] = ()


@dataclass(frozen=True)
class WallInfo:
    """A wall as laid: its run, its interval [s0, s1] on the run [m], whether it points
    against the run, courses, built height above base_z [m], geometry for plots."""

    id: str
    index: int
    run: int
    s0: float
    s1: float
    reversed: bool
    base_z: float
    height: float
    built_height: float
    thickness: float
    courses: int
    course_height: float
    bed_joint: float
    head_joint: float
    openings: tuple[tuple[str, float, float, float, float], ...]  # (id, offset, width, sill, head)

    def along(self, s: np.ndarray) -> np.ndarray:
        """Run coordinate -> distance from this wall's start [m]."""
        return (self.s1 - s) if self.reversed else (s - self.s0)


@dataclass(frozen=True)
class Layout:
    """What :func:`layout_plan` returns; :meth:`to_json` gives the ``wallbuilder/layout@1``
    document."""

    bricks: BrickTable
    lintels: list[Lintel]
    quantities: dict
    built_height: dict[str, float]
    warnings: list[str]
    walls: list[WallInfo] = field(default_factory=list)
    runs: list[Run] = field(default_factory=list)
    name: str = ""

    def to_json(self) -> dict:
        from kbts.layout_io import layout_to_json

        return layout_to_json(self)


# --------------------------------------------------------------------------------------------
@dataclass
class _RunCtx:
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

    shift: int = 0  # course-type offset of the bond (English corners: the two walls differ)
    english_ends: tuple = (None, None)  # per end: index of the outer leaf at an English corner

    def pattern(self, k: int) -> bondmod.CoursePattern:
        return bondmod.course_pattern(self.bond, k + self.shift, self.l, self.w, self.j)

    def per_leaf(self, k: int) -> bool:
        """Course k's leaves end differently (a stretcher course at an English corner)."""
        english = any(e is not None and e >= 0 for e in self.english_ends) or \
            any(getattr(t, "english_leaf", None) is not None for t in self.run.tees)
        return english and self.pattern(k).elements == ("S",)


def _wall_geoms(plan, catalog) -> tuple[list[WallGeom], list]:
    geoms, bricks = [], []
    for i, w in enumerate(plan.walls):
        try:
            b = catalog.brick(w.brick)
        except CatalogError as exc:
            raise LayoutError(exc.message, code="unknown_brick", path=f"walls[{i}].brick") from None
        bricks.append(b)
        key = (w.brick, w.bond, round(w.thickness, 6), round(w.base_z, 6), round(w.bed_joint, 6),
               round(w.head_joint, 6), round(w.head_joint_tolerance, 6), round(_pitch(w, b) * 1e6))
        geoms.append(WallGeom(i, w.id, tuple(w.start), tuple(w.end), w.thickness, key,
                              (round(w.base_z, 6), round(b.height, 6), round(w.bed_joint, 6))))
    return geoms, bricks


def estimate_bricks(w, b) -> float:
    """Bricks of type ``b`` in wall ``w`` by volume (wall length x thickness x courses over a
    brick's bed area with its joints, plus one a course), ignoring openings: an estimate [-]."""
    per_course = w.length * w.thickness / ((b.length + w.head_joint) * (b.width + w.head_joint))
    return (per_course + 1.0) * _n_courses(w, b)


def _check_size(plan, bricks: list, max_bricks: int) -> None:
    est = [estimate_bricks(w, b) for w, b in zip(plan.walls, bricks)]
    total = sum(est)
    if total > max_bricks:
        i = max(range(len(est)), key=est.__getitem__)
        w = plan.walls[i]
        raise LayoutError(
            f"the plan needs about {total:,.0f} bricks, more than the limit of {max_bricks:,} "
            f"(wall {w.id!r}, {w.length:.6g} m long and {w.height:.6g} m high, about {est[i]:,.0f}); "
            "split it into several plans", code="plan_too_large", path=f"walls[{i}]")


def _pitch(w, b) -> float:
    return b.height + w.bed_joint


def _n_courses(w, b) -> int:
    return max(1, int(math.floor(w.height / _pitch(w, b) + 0.5 + 1e-9)))


def _end_adjust(ctx: _RunCtx, e: int, k: int, leaf: int | None = None) -> tuple[float, bool]:
    """(how far the course extends beyond run end e [m], whether the end is a fixed joint).

    At an English-bond corner of one-brick walls the wall showing stretchers passes through
    with its outer leaf only (its inner leaf stops at the other wall's inner face) and the other
    wall's header course runs on to that outer leaf: its first piece is the queen closer."""
    end = ctx.run.ends[e]
    if end.kind == "free":
        return 0.0, False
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


def _present(ctx: _RunCtx, k: int) -> list[tuple[float, float]]:
    out: list[list[float]] = []
    for rw, n in zip(ctx.run.walls, ctx.wall_courses):
        if n < k:
            continue
        if out and abs(out[-1][1] - rw.s0) < TOL_LEN:
            out[-1][1] = rw.s1
        else:
            out.append([rw.s0, rw.s1])
    return [(a, b) for a, b in out]


def _subtract(a: float, b: float, fa: bool, fb: bool, blocked: list[tuple[float, float, bool]]):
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


def _opening_spans(plan, ctx: _RunCtx) -> list[OpeningSpan]:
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


def _check_clear(ctx: _RunCtx, op: OpeningSpan, s0: float, s1: float, what: str, plan) -> None:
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


def layout_plan(plan, catalog, progress=None, cancel=None, options: LayoutOptions | None = None) -> Layout:
    """Lay out every wall of ``plan`` (a :class:`kbts.spec.WallPlan`) with bricks and lintels of
    ``catalog``. Raises :class:`kbts.errors.LayoutError` (with the plan path) for plans that are
    valid but cannot be built as drawn."""
    options = options or LayoutOptions()
    warnings: list[str] = []
    report(progress, "layout: junctions", 0, 0)
    geoms, bricks = _wall_geoms(plan, catalog)
    _check_size(plan, bricks, options.max_bricks)
    junc = find_junctions(geoms)
    shifts, outer = _english_corners(plan, junc)
    # head-joint range of each mortar [m]: the joint adjustment stays inside it
    joints = {m.id: (m.head_joint_min, m.head_joint_max) for m in catalog.mortars.values()}
    ctxs = [_make_ctx(plan, bricks, junc, r, options, shifts, outer, joints) for r in range(len(junc.runs))]
    for _ in range(3):  # stems' anchors depend on the runs they meet: settle in a few passes
        if not _choose_tee_parity(junc, ctxs):
            break
        ctxs = [_make_ctx(plan, bricks, junc, r, options, shifts, outer, joints) for r in range(len(junc.runs))]
    lintels: list[LintelPlacement] = []
    for r, ctx in enumerate(ctxs):
        check_cancel(cancel, "layout")
        report(progress, "layout: courses", r, len(ctxs))
        lintels.extend(_plan_courses(plan, catalog, ctx, warnings, options))
    for r, ctx in enumerate(ctxs):
        check_cancel(cancel, "layout")
        _fill_run(ctx, options, warnings, plan)
    report(progress, "layout: courses", len(ctxs), len(ctxs))
    check_cancel(cancel, "layout")
    table_cols = _bricks_table(plan, ctxs, junc)
    lint = _lintels(plan, ctxs, lintels)
    from kbts.sequence import build_sequence

    report(progress, "layout: sequence", 0, 1)
    bricks_t, lint = build_sequence(table_cols, lint, junc)
    report(progress, "layout: sequence", 1, 1)
    weak = np.flatnonzero((bricks_t.course > 1) & (bricks_t.support_fraction < 0.5 - 1e-9))
    if len(weak):
        warnings.append(f"{len(weak)} bricks rest on less than half of their bed (first: {bricks_t.id[weak[0]]})")
    laid = set(np.unique(bricks_t.wall).tolist()) if len(bricks_t) else set()
    for w in plan.walls:
        if w.id not in laid:
            warnings.append(f"wall {w.id!r} has no bricks (its openings, or the walls it joins, take all of it)")
    walls = _wall_infos(plan, bricks, junc)
    built = {w.id: round(w.built_height, 6) for w in walls}
    quantities = _quantities(plan, catalog, bricks_t, lint, ctxs)
    log.info("laid out %d bricks and %d lintels in %d walls", len(bricks_t), len(lint), len(plan.walls))
    return Layout(bricks_t, lint, quantities, built, warnings, walls, junc.runs, plan.name)


def _english_corners(plan, junc: Junctions) -> tuple[dict[int, int], dict[tuple[int, int], int]]:
    """English-bond corners of one-brick walls: the two walls must show stretchers and headers
    in opposite courses, so each run gets a course-type shift (0 or 1, two-colouring the corner
    graph) and passes through in the courses it shows stretchers; and, per corner end, the
    index of its outer leaf (the one away from the other wall)."""
    def english(r: int) -> bool:
        w = plan.walls[junc.runs[r].walls[0].index]
        return w.bond == "english"

    shifts: dict[int, int] = {}
    outer: dict[tuple[int, int], int] = {}
    for r, run in enumerate(junc.runs):
        if not english(r):
            continue
        for e, end in enumerate(run.ends):
            if end.kind != "corner" or not english(end.partner):
                continue
            if r not in shifts:
                shifts[r] = 1 - shifts[end.partner] if end.partner in shifts else 0
            if end.partner not in shifts:
                shifts[end.partner] = 1 - shifts[r]
            p = junc.runs[end.partner]
            here = run.origin if e == 0 else run.origin + run.u * run.length
            into = p.u if np.linalg.norm(p.origin - here) < 1e-3 else -p.u
            outer[(r, e)] = 0 if float(into @ run.n) > 0 else 1
    for (r, e), _ in outer.items():
        end = junc.runs[r].ends[e]
        end.through_odd = shifts[r] == 0  # odd courses show stretchers when not shifted
    # T-junctions of one-brick English walls: the stem shows headers where the through wall
    # shows stretchers; its header course runs on to the through wall's far leaf, whose near
    # leaf leaves a gap for it; its stretcher course stops at the through wall's face
    for q, run in enumerate(junc.runs):
        if not english(q):
            continue
        for t in run.tees:
            if t.crossing or not english(t.stem):
                continue
            shifts.setdefault(q, 0)
            shifts.setdefault(t.stem, 1 - shifts[q])
            srun = junc.runs[t.stem]
            e = next(i for i, en in enumerate(srun.ends) if en.kind == "stem" and en.partner == q)
            outer[(t.stem, e)] = -1  # marks an English stem end
            here = run.origin + run.u * t.s
            into = srun.u if np.linalg.norm(srun.origin - here) < 1e-3 else -srun.u
            t.english_leaf = 1 if float(into @ run.n) > 0 else 0  # the through wall's near leaf
    return shifts, outer


def _make_ctx(plan, bricks, junc: Junctions, r: int, options: LayoutOptions,
              shifts: dict | None = None, outer: dict | None = None,
              joints: dict[str, tuple[float, float]] | None = None) -> _RunCtx:
    run = junc.runs[r]
    first = plan.walls[run.walls[0].index]
    b = bricks[run.walls[0].index]
    wall_courses = [_n_courses(plan.walls[rw.index], bricks[rw.index]) for rw in run.walls]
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
        end_courses.append(_n_courses(plan.walls[rw.index], bricks[rw.index]))
    mcf = options.min_cut_fraction if options.min_cut_fraction is not None else b.min_cut_fraction
    ctx = _RunCtx(r, run, first.bond, b.id, b.length, b.width, b.height, first.bed_joint,
                  first.head_joint, first.head_joint, first.thickness, first.base_z, mcf,
                  wall_courses, end_courses)
    ctx.n_courses = max(wall_courses)
    ctx.shift = (shifts or {}).get(r, 0)
    ctx.english_ends = tuple((outer or {}).get((r, e)) for e in (0, 1))
    for t in run.tees:
        srun = junc.runs[t.stem]
        point = run.origin + t.s * run.u
        s_other = float((point - srun.origin) @ srun.u)
        rw = next((m for m in srun.walls if m.s0 - 1e-3 <= s_other <= m.s1 + 1e-3), srun.walls[0])
        ctx.tee_courses.append(_n_courses(plan.walls[rw.index], bricks[rw.index]))
    _adjust_joint(ctx, first.head_joint_tolerance, *(joints or {}).get(first.mortar, (0.0, math.inf)))
    ctx.g0 = round(_anchor(ctx), 9)
    ends = run.ends
    if ends[0].kind != "free" and ends[1].kind != "free":
        # bonded at both ends: each end keeps its own grid (whole quoins, half-brick laps at
        # the junction) and the two grids meet at one column, inside an opening if there is
        # one (the sill and lintel courses take the cut), else mid-run
        k = 1 if ends[1].through_odd else 2
        ctx.g1 = round(run.length + ends[1].partner_thickness / 2 + ctx.j / 2 - ctx.pattern(k).phase, 9)
        spans = _opening_spans(plan, ctx)
        if spans:
            widest = max(spans, key=lambda o: round(o.s1 - o.s0, 6))  # ties: the first (robust to noise)
            ctx.cut_at = (widest.s0 + widest.s1) / 2
        else:
            ctx.cut_at = run.length / 2
    return ctx


def _choose_tee_parity(junc: Junctions, ctxs: list[_RunCtx]) -> bool:
    """Let each stem pass through the other wall in the courses whose bond grid has a head
    joint nearest the stem's centre line, so the bricks beside the gap are three-quarter bats
    rather than short cuts. Returns whether anything changed."""
    changed = False
    for q, ctx in enumerate(ctxs):
        for t in ctx.run.tees:
            if getattr(t, "english_leaf", None) is not None:
                continue  # set by the English bond's course types
            dist = []
            for k in (1, 2):
                g, _ = bondmod.grid_joints(ctx.pattern(k), ctx.g0, t.s - 1.0, t.s + 1.0)
                dist.append(float(np.min(np.abs(g - t.s))) if len(g) else np.inf)
            if t.crossing:
                if t.stem < q:
                    continue  # the crossing's parity is chosen with the lower-numbered run
                # both runs leave gaps, in opposite courses: suit both grids as well as can be
                other = ctxs[t.stem]
                t2 = next(x for x in other.run.tees if x.crossing and x.stem == q)
                d2 = []
                for k in (1, 2):
                    g, _ = bondmod.grid_joints(other.pattern(k), other.g0, t2.s - 1.0, t2.s + 1.0)
                    d2.append(float(np.min(np.abs(g - t2.s))) if len(g) else np.inf)
                dist = [dist[0] + d2[1], dist[1] + d2[0]]
            odd = dist[0] <= dist[1] + 1e-9
            if odd != t.stem_through_odd:
                changed = True
                t.stem_through_odd = odd
                if t.crossing:
                    for t2 in junc.runs[t.stem].tees:
                        if t2.crossing and t2.stem == q:
                            t2.stem_through_odd = not odd
                    continue
                for e in junc.runs[t.stem].ends:
                    if e.kind == "stem" and e.partner == q:
                        e.through_odd = odd
    return changed


def _course_extent(ctx: _RunCtx, k: int, leaf: int | None = None):
    """Present intervals of course k (of one leaf, or all) with the run's end conditions:
    (a, b, fa, fb) list."""
    out = []
    for a, b in _present(ctx, k):
        fa = fb = False
        if abs(a) < TOL_LEN:
            d, fa = _end_adjust(ctx, 0, k, leaf)
            a = -d
        if abs(b - ctx.run.length) < TOL_LEN:
            d, fb = _end_adjust(ctx, 1, k, leaf)
            b = b + d
        out.append((a, b, fa, fb))
    return out


def _adjust_joint(ctx: _RunCtx, tol: float, lo: float = 0.0, hi: float = math.inf) -> None:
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
    ext = _course_extent(ctx, 1)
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


def _anchor(ctx: _RunCtx) -> float:
    """The grid anchor g0 (a head-joint centre) of the run [m]."""
    j = ctx.j
    ends = ctx.run.ends
    if ends[0].kind != "free":
        k = 1 if ends[0].through_odd else 2
        return -ends[0].partner_thickness / 2 - j / 2 - ctx.pattern(k).phase
    if ends[1].kind != "free":
        k = 1 if ends[1].through_odd else 2
        return ctx.run.length + ends[1].partner_thickness / 2 + j / 2 - ctx.pattern(k).phase
    return -j / 2


def _plan_courses(plan, catalog, ctx: _RunCtx, warnings: list[str], options: LayoutOptions) -> list[LintelPlacement]:
    """Segments of every course of the run (openings, lintels, T-junction gaps cut out)."""
    spans = _opening_spans(plan, ctx)
    lintels: list[LintelPlacement] = []
    blocked: list[list] = [[] for _ in range(ctx.n_courses + 2)]
    for op in spans:
        _check_clear(ctx, op, op.s0, op.s1, "the side", plan)
        for k in blocked_courses(op.sill, op.head, ctx.h, ctx.bed, ctx.n_courses):
            blocked[k].append((op.s0, op.s1, False))
        wall = plan.walls[op.wall_index]
        path = f"walls[{op.wall_index}].openings[{op.opening_index}]"
        from kbts.openings import lintel_course

        kl = lintel_course(op.head, ctx.h, ctx.bed)
        if kl > ctx.n_courses:
            warnings.append(f"opening {op.id!r} of wall {wall.id!r} reaches the top of the wall: no lintel")
            continue
        try:
            lt = choose_lintel(catalog, op.s1 - op.s0, ctx.thickness, ctx.h, ctx.bed)
        except CatalogError as exc:
            raise LayoutError(exc.message, code="no_lintel", path=f"{path}.width") from None
        from kbts.openings import lintel_slots

        nc = lintel_slots(lt.height, ctx.h, ctx.bed)
        near, own = [], []
        for k in range(kl - 1, kl + nc + 1):
            if 1 <= k <= ctx.n_courses:
                g, _ = bondmod.grid_joints(ctx.pattern(k), ctx.g0, op.s0 - lt.length, op.s1 + lt.length)
                if k == kl - 1:
                    near.append(g[(g < op.s0) | (g > op.s1)])
                elif k == kl + nc:
                    near.append(g)
                else:
                    own.append(g)
        joints = np.sort(np.concatenate(near)) if near else np.empty(0)
        pmin = min(bondmod.min_piece(e, ctx.l, ctx.w, ctx.j, ctx.min_cut) for e in ctx.pattern(kl).elements)
        lp = place_lintel(op, lt, ctx.h, ctx.bed, f"{wall.id}-L-{op.id}", joints, ctx.j,
                          options.perpend_lap_fraction * ctx.l, own, pmin)
        _check_clear(ctx, op, lp.s0, lp.s1, "the lintel", plan)
        if kl + lp.courses - 1 > ctx.n_courses:
            warnings.append(f"lintel of opening {op.id!r} in wall {wall.id!r} rises above the built height")
        lintels.append(lp)
        for k in range(kl, min(ctx.n_courses, kl + lp.courses - 1) + 1):
            # bricks stop a joint short of the lintel; that joint is not a brick perpend
            blocked[k].append((lp.s0 - ctx.j, lp.s1 + ctx.j, False))
    # lintel bearings must rest on masonry of the course below
    for lp in lintels:
        k = lp.course - 1
        if k < 1:
            continue
        ext = _course_extent(ctx, k)
        ok = any(a - EPS <= lp.s0 and lp.s1 <= b + EPS for a, b, _, _ in ext)  # (a, b, fa, fb)
        op = lp.opening
        for b0, b1, _ in blocked[k]:
            if abs(b0 - op.s0) < EPS and abs(b1 - op.s1) < EPS:
                continue  # the opening itself
            if (b1 > lp.s0 + EPS and b0 < op.s0 - EPS) or (b0 < lp.s1 - EPS and b1 > op.s1 + EPS):
                ok = False
        if not ok:
            op = lp.opening
            raise LayoutError(
                f"lintel {lp.type.id!r} over opening {op.id!r} needs {lp.bearing * 1e3:.0f} mm of bearing on each "
                "side but the masonry beside the opening is shorter", code="lintel_bearing",
                path=f"walls[{op.wall_index}].openings[{op.opening_index}].offset")
    for k in range(1, ctx.n_courses + 1):
        bl = list(blocked[k])
        leaf_bl: dict[int, list] = {0: [], 1: []}
        for ti, t in enumerate(ctx.run.tees):
            if k > ctx.tee_courses[ti]:
                continue
            half = t.stem_thickness / 2 + ctx.j
            near = getattr(t, "english_leaf", None)
            if near is not None:
                if ctx.pattern(k).elements == ("S",):
                    leaf_bl[near].append((t.s - half, t.s + half, True))
            elif (k % 2 == 1) == t.stem_through_odd:
                bl.append((t.s - half, t.s + half, True))
        segs = []
        for leaf in ((0, 1) if ctx.per_leaf(k) else (None,)):
            blk = bl + (leaf_bl[leaf] if leaf is not None else [])
            for a, b, fa, fb in _course_extent(ctx, k, leaf):
                segs.extend((*sg, leaf) for sg in _subtract(a, b, fa, fb, blk))
        ctx.courses.append(segs)
        fixed = [sg[0] - ctx.j / 2 for sg in segs if sg[2]] + [sg[1] + ctx.j / 2 for sg in segs if sg[3]]
        ctx.fixed.append(np.unique(np.round(np.array(fixed), 9)))
    return lintels


def _fill_run(ctx: _RunCtx, options: LayoutOptions, warnings: list[str], plan) -> None:
    q = options.perpend_lap_fraction * ctx.l
    below = np.empty(0)
    for k in range(1, ctx.n_courses + 1):
        pat = ctx.pattern(k)
        bounds = {i: (bondmod.min_piece(e, ctx.l, ctx.w, ctx.j, ctx.min_cut), bondmod.max_piece(e, ctx.l, ctx.w))
                  for i, e in enumerate(pat.elements)}
        repair_el = 0 if pat.single else pat.elements.index("S")
        above_fixed = ctx.fixed[k] if k < ctx.n_courses else np.empty(0)
        forb = np.sort(np.concatenate((below, above_fixed))) if pat.staggered else np.empty(0)
        qq = q if pat.staggered else 0.0
        course_pieces = []
        joints = [ctx.fixed[k - 1]]
        for a, b, fa, fb, leaf in ctx.courses[k - 1]:
            length = b - a
            pmin = min(bd[0] for bd in bounds.values())
            if length < pmin - EPS:
                if length > 1e-4:
                    wid = _wall_at(plan, ctx, (a + b) / 2)
                    warnings.append(f"wall {wid!r} course {k}: {length * 1e3:.0f} mm gap too short for a brick, left open")
                continue
            st, en, el = fill_segment(a, b, pat, ctx.g0, ctx.j, ctx.g1, ctx.cut_at)
            st, en, el, bad = repair(st, en, el, bounds, repair_el, forb, qq, ctx.j)
            for s in bad:
                wid = _wall_at(plan, ctx, s)
                warnings.append(f"wall {wid!r} course {k}: bond rule not met near {s:.3f} m along the run "
                                "(a cut shorter than allowed or perpends less than a quarter brick apart)")
            course_pieces.append((st, en, el, leaf))
            joints.append((en[:-1] + st[1:]) / 2)
        ctx.pieces.append((course_pieces, pat))
        below = np.unique(np.round(np.concatenate(joints), 9)) if joints else np.empty(0)


def _wall_at(plan, ctx: _RunCtx, s: float) -> str:
    for rw in ctx.run.walls:
        if s <= rw.s1 + EPS:
            return plan.walls[rw.index].id
    return plan.walls[ctx.run.walls[-1].index].id


def _bricks_table(plan, ctxs: list[_RunCtx], junc: Junctions) -> dict:
    """Columns of all bricks (unsorted), vectorised per run."""
    cols: dict[str, list] = {k: [] for k in (
        "run", "course", "s0", "s1", "o0", "o1", "header", "x", "y", "z", "yaw", "wall_index",
        "brick", "length", "along", "across", "kind", "height", "bed")}
    for ctx in ctxs:
        run = ctx.run
        leaf_o, _ = bondmod.leaves(ctx.thickness, ctx.w, ctx.j_nominal)
        nl = len(leaf_o)
        parts = [(k, c, pat) for k, (course_pieces, pat) in enumerate(ctx.pieces, start=1) for c in course_pieces]
        if not parts:
            continue
        st = np.concatenate([c[0] for _, c, _ in parts])
        en = np.concatenate([c[1] for _, c, _ in parts])
        kk = np.concatenate([np.full(len(c[0]), k) for k, c, _ in parts])
        lf = np.concatenate([np.full(len(c[0]), -1 if c[3] is None else c[3]) for _, c, _ in parts])
        is_h = np.concatenate([np.asarray(pat.elements, dtype=object)[c[2]] == "H" for _, c, pat in parts])
        # stretchers: one brick per leaf (or on their own leaf); headers: one brick through the wall
        s_idx = np.flatnonzero(~is_h & (lf < 0))
        l_idx = np.flatnonzero(~is_h & (lf >= 0))
        h_idx = np.flatnonzero(is_h)
        s0 = np.concatenate((np.repeat(st[s_idx], nl), st[l_idx], st[h_idx]))
        s1 = np.concatenate((np.repeat(en[s_idx], nl), en[l_idx], en[h_idx]))
        course = np.concatenate((np.repeat(kk[s_idx], nl), kk[l_idx], kk[h_idx]))
        hdr = np.concatenate((np.zeros(len(s_idx) * nl + len(l_idx), bool), np.ones(len(h_idx), bool)))
        oc = np.concatenate((np.tile(leaf_o, len(s_idx)), leaf_o[np.minimum(lf[l_idx], nl - 1)],
                             np.zeros(len(h_idx))))
        half_across = np.where(hdr, min(ctx.l, ctx.thickness) / 2, ctx.w / 2)
        n = len(s0)
        sc = (s0 + s1) / 2
        along = s1 - s0
        yaw = run.yaw + np.where(hdr, np.pi / 2, 0.0)
        yaw = (yaw + np.pi) % (2 * np.pi) - np.pi
        bounds = np.array([rw.s1 for rw in run.walls])
        wpos = np.minimum(np.searchsorted(bounds, sc - EPS), len(run.walls) - 1)
        widx = np.array([rw.index for rw in run.walls])[wpos]
        cols["run"].append(np.full(n, ctx.index))
        cols["course"].append(course)
        cols["s0"].append(s0)
        cols["s1"].append(s1)
        cols["o0"].append(oc - half_across)
        cols["o1"].append(oc + half_across)
        cols["header"].append(hdr)
        cols["x"].append(run.origin[0] + sc * run.u[0] + oc * run.n[0])
        cols["y"].append(run.origin[1] + sc * run.u[1] + oc * run.n[1])
        cols["z"].append(ctx.base_z + ctx.bed + (course - 1) * (ctx.h + ctx.bed) + ctx.h / 2)
        cols["yaw"].append(yaw)
        cols["wall_index"].append(widx)
        cols["brick"].append(np.full(n, ctx.brick_id, dtype=object))
        cols["length"].append(np.where(hdr, ctx.l, along))
        cols["along"].append(along)
        cols["across"].append(2 * half_across)
        cols["kind"].append(bondmod.classify(along, hdr, ctx.l, ctx.w, ctx.j_nominal))
        cols["height"].append(np.full(n, ctx.h))
        cols["bed"].append(np.full(n, ctx.bed))
    out = {}
    for k, v in cols.items():
        out[k] = np.concatenate(v) if v else np.empty(0)
    out["kind"] = out["kind"].astype(np.int8)
    out["header"] = out["header"].astype(bool)
    for k in ("run", "course", "wall_index"):
        out[k] = out[k].astype(np.int64)
    wall_ids = np.array([w.id for w in plan.walls], dtype=object)
    out["wall"] = wall_ids[out["wall_index"]] if len(out["wall_index"]) else np.empty(0, dtype=object)
    # ids: per wall and course, numbered along the wall's own direction
    rev = np.array([next(rw.reversed for rw in junc.runs[junc.wall_run[i]].walls if rw.index == i)
                    for i in range(len(plan.walls))])
    if len(out["s0"]):
        t = (out["s0"] + out["s1"]) / 2
        t = np.where(rev[out["wall_index"]], -t, t)
        oc = (out["o0"] + out["o1"]) / 2
        order = np.lexsort((oc, t, out["course"], out["wall_index"]))
        wi, co = out["wall_index"][order], out["course"][order]
        new = np.ones(len(order), bool)
        new[1:] = (wi[1:] != wi[:-1]) | (co[1:] != co[:-1])
        starts = np.flatnonzero(new)
        grp = np.cumsum(new) - 1
        num = np.arange(len(order)) - starts[grp] + 1
        ids = np.empty(len(order), dtype=object)
        ids[order] = [f"{w}-c{c:02d}-{i:03d}" for w, c, i in zip(wall_ids[wi], co, num)]
        out["id"] = ids
    else:
        out["id"] = np.empty(0, dtype=object)
    return out


def _lintels(plan, ctxs: list[_RunCtx], placements: list[LintelPlacement]) -> list[Lintel]:
    out = []
    by_run = {}
    for ctx in ctxs:
        for rw in ctx.run.walls:
            by_run[rw.index] = ctx
    for lp in placements:
        ctx = by_run[lp.wall_index]
        run = ctx.run
        sc = (lp.s0 + lp.s1) / 2
        xy = run.origin + sc * run.u
        zb = ctx.base_z + ctx.bed + (lp.course - 1) * (ctx.h + ctx.bed)
        out.append(Lintel(
            id=lp.id, wall=plan.walls[lp.wall_index].id, wall_index=lp.wall_index, opening=lp.opening.id,
            type=lp.type.id, run=ctx.index, length=lp.type.length, width=lp.type.width, height=lp.type.height,
            mass=lp.type.mass, x=float(xy[0]), y=float(xy[1]), z=zb + lp.type.height / 2, yaw=run.yaw,
            s0=lp.s0, s1=lp.s1, course=lp.course, courses=lp.courses, bearing=lp.bearing))
    return out


def _wall_infos(plan, bricks, junc: Junctions) -> list[WallInfo]:
    out = []
    for i, w in enumerate(plan.walls):
        b = bricks[i]
        r = junc.wall_run[i]
        rw = next(m for m in junc.runs[r].walls if m.index == i)
        n = _n_courses(w, b)
        out.append(WallInfo(
            w.id, i, r, rw.s0, rw.s1, rw.reversed, w.base_z, w.height, n * _pitch(w, b), w.thickness, n,
            b.height, w.bed_joint, w.head_joint,
            tuple((o.id, o.offset, o.width, o.sill, o.head) for o in w.openings)))
    return out


def _quantities(plan, catalog, t: BrickTable, lintels: list[Lintel], ctxs: list[_RunCtx]) -> dict:
    """Counts by brick type and kind, cut lengths, mortar volume [m^3] and mass [kg]."""
    bricks: dict[str, dict[str, int]] = {}
    mass = 0.0
    mortar = 0.0
    for bid in sorted(set(t.brick.tolist())):
        sel = t.brick == bid
        counts = np.bincount(t.kind[sel], minlength=len(bondmod.KINDS))
        d = {k: int(c) for k, c in zip(bondmod.KINDS, counts)}
        d["total"] = int(sel.sum())
        bricks[bid] = d
        bt = catalog.brick(bid)
        vol_frac = (t.along[sel] * t.across[sel]) / (bt.length * bt.width)
        mass += float(bt.mass * vol_frac.sum())
    # mortar: each brick's bed joint under it and one head joint beside it, plus collar joints
    j = np.array([c.j for c in ctxs])[t.run] if len(t) else np.empty(0)
    bed = np.array([c.bed for c in ctxs])[t.run] if len(t) else np.empty(0)
    if len(t):
        mortar = float(np.sum((t.along + j) * t.across * (t.height + bed) - t.along * t.across * t.height))
        for c in ctxs:
            leaf_o, gap = bondmod.leaves(c.thickness, c.w, c.j_nominal)
            if gap > 0:
                sel = (t.run == c.index) & ~t.header
                mortar += float(np.sum(t.along[sel] * gap * (c.h + c.bed))) * (len(leaf_o) - 1) / len(leaf_o)
    density = {}
    for w in plan.walls:
        try:
            density[w.mortar] = catalog.mortar(w.mortar).density
        except CatalogError:
            density[w.mortar] = 0.0
    rho = float(np.mean(list(density.values()))) if density else 0.0
    lintel_counts: dict[str, int] = {}
    for lt in lintels:
        lintel_counts[lt.type] = lintel_counts.get(lt.type, 0) + 1
        mass += lt.mass
    cut = t.kind == bondmod.KIND_CODE["cut"]
    lens_mm = np.round(t.length[cut] * 1e3, 1)
    uniq, cnt = np.unique(lens_mm, return_counts=True)
    brick_mass = mass - sum(lt.mass for lt in lintels)
    return {
        "bricks": bricks,
        "lintels": lintel_counts,
        "cuts": {"count": int(cut.sum()), "lengths_mm": {f"{u:g}": int(c) for u, c in zip(uniq, cnt)}},
        "mortar_m3": round(mortar, 6),
        "mass_kg": round(mass + mortar * rho, 3),
        "mass_breakdown_kg": {"bricks": round(brick_mass, 3), "lintels": round(sum(lt.mass for lt in lintels), 3),
                              "mortar": round(mortar * rho, 3)},
    }
