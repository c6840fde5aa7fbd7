"""Wall ties: where the ties of a cavity wall's leaves, or of a veneer to its frame, go.

A plan wall with ``ties`` (:class:`kbts.spec_model.Ties`) is either one leaf of a cavity wall
whose other leaf is the wall(s) ``to`` (``kind: "cavity"``), or a veneer tied to a frame that is
not masonry of the plan (``kind: "veneer"``, its ``cavity`` to the frame on its ``side``). The
rules are the catalogue's (``wall-ties-cavity``, ``wall-ties-veneer`` in
``data/materials/masonry_rules.yaml``, resolved for the leaf that carries the field:
:class:`kbts.catalog.rules.MasonryRules`):

- **levels**: a tie sits in a bed joint of *both* leaves, so only where the two leaves' bed
  joints lie within ``wall_tie_level_tolerance`` of each other (brick 75 mm courses against
  block 225 mm ones: every third brick joint), and only where masonry lies under and over it in
  both leaves. The two leaves are set out to one gauge rod where the mortar's range of bed
  joints allows (:mod:`kbts.gauge_tied`: every third brick joint at a block joint up the whole
  height); the report says where the leaves' gauges differ;
- **general ties**: rows at the coinciding levels, the first at the lowest, each next the
  highest within ``wall_tie_vertical_spacing`` (or the next one above, warned), until the top
  is within the spacing; in each row ties ``wall_tie_horizontal_spacing`` apart (the wide
  spacing for cavities wider than ``wall_tie_wide_cavity``), staggered: even rows (0, 2, ...)
  at a quarter spacing from the start of the leaves' common length, odd rows at three quarters;
  a veneer's at its frame's studs (``veneer_tie_horizontal_spacing``, assumed from the veneer's
  start at half a spacing, not staggered);
- **edge ties**: within ``wall_tie_edge_distance`` of the reveals of openings (from sill to
  head), of movement joints and of free ends (full height), a column of ties at half that
  distance from the edge, rows as above at ``wall_tie_edge_vertical_spacing``; a general tie
  within the edge distance of a tie of its row laid before it gives way (edge ties are laid
  first), so two edge columns of a narrow pier between openings are one;
- **tie length**: the shortest of ``wall_tie_lengths`` at least the cavity plus twice
  ``wall_tie_embedment``; a cavity wider than the longest allows gets no ties and a warning
  (ties by design). :func:`check_ties` (:mod:`kbts.wall_tie_pairs`, with the pairs' geometry)
  refuses what is no cavity wall at all: a partner that does
  not exist, leaves that are not parallel, do not face each other or intersect, or stand farther
  apart than the longest tie.

Frames: ``s`` along the first wall from its start [m]; x, y the tie's middle in the cavity, z
the bed joint's centre, site frame [m]. :class:`WallTie` keeps the bricks under and over it per
leaf (ids): the site program (:mod:`kbts.program`) sets a tie right after the bricks under it
in the first leaf to reach it, before any brick over it.
"""
from __future__ import annotations

import bisect
import math
from dataclasses import dataclass

import numpy as np

from kbts.wall_tie_pairs import PARALLEL_DEG, PairGeometry, check_ties, groups, pair_geometry, pairs

TOL = 1e-6  # [m]
REACH = 0.011  # a tie finds the units under and over it within this of its line [m] (a head joint and 1 mm)
WIDE_SLACK = 1e-3  # a cavity this little wider than the rule's narrow one is that one (a drawn 75 mm, 75.4 mm in the model) [m]


@dataclass(frozen=True)
class WallTie:
    """One tie: ``walls`` (the leaf with the field, its partner; a veneer: itself), the course
    under it in each, ``s`` along ``walls[0]`` [m], (x, y, z) in the site frame [m], ``kind``
    "general" | "edge" (``edge`` says which: a reveal, movement joint or free end), ``length``
    [m] (None: a frame tie), the ``rule`` that set it, the bricks ``under`` and ``over`` it per
    leaf (ids); ``yaw`` [rad] across the cavity."""

    id: str
    walls: tuple[str, ...]
    courses: tuple[int, ...]
    s: float
    x: float
    y: float
    z: float
    yaw: float  # across the cavity: the first wall's heading + pi/2 [rad]
    kind: str
    edge: str | None
    length: float | None
    rule: str
    under: tuple[tuple[str, ...], ...]
    over: tuple[tuple[str, ...], ...]

    def to_json(self) -> dict:
        return {"id": self.id, "walls": list(self.walls), "courses": list(self.courses), "s": round(self.s, 6),
                "x": round(self.x, 7), "y": round(self.y, 7), "z": round(self.z, 7), "yaw": round(self.yaw, 9), "kind": self.kind,
                "edge": self.edge, "length": self.length, "rule": self.rule}


# ----------------------------------------------------------------------------- the layout

class _Side:
    """One leaf of a tied wall, maybe several collinear plan walls, on the frame of the group's
    first wall (origin its start, ``u`` its direction): each brick's extent along ``u`` [m], its
    bottom and top (site z) and id; the leaf's bed joints: centre, half thickness (site z [m])."""

    def __init__(self, plan, idx: list[int], infos, table, origin: np.ndarray, u: np.ndarray) -> None:
        self.walls = [plan.walls[i] for i in idx]
        x0s, x1s, bots, tops, ids, wall, course = [], [], [], [], [], [], []
        for i in idx:
            info, w = infos[i], plan.walls[i]
            sel = np.flatnonzero(table.wall_index == i)
            a, b = info.along(table.s0[sel]), info.along(table.s1[sel])
            d = np.array(w.direction)
            base = float((np.array(w.start) - origin) @ u)
            sgn = float(d @ u)
            x0s.append(base + sgn * np.minimum(a, b) if sgn > 0 else base + sgn * np.maximum(a, b))
            x1s.append(base + sgn * np.maximum(a, b) if sgn > 0 else base + sgn * np.minimum(a, b))
            bots.append(table.z[sel] - table.height[sel] / 2)
            tops.append(table.z[sel] + table.height[sel] / 2)
            ids.append(table.id[sel])
            wall.append(np.full(len(sel), w.id, dtype=object))
            course.append(table.course[sel])
        cat = lambda xs, dt=float: np.concatenate(xs) if xs else np.zeros(0, dtype=dt)  # noqa: E731
        self.x0, self.x1, self.bot, self.top = cat(x0s), cat(x1s), cat(bots), cat(tops)
        self.ids, self.wall, self.course = cat(ids, object), cat(wall, object), cat(course, np.int64)
        self.extent = (float(self.x0.min()), float(self.x1.max())) if len(self.x0) else (0.0, 0.0)
        self.bottom = min(w.base_z for w in self.walls)  # the first bed joint's underside
        self.height = float(self.top.max()) if len(self.top) else 0.0
        # bed joints: a course top with a course bottom above it within 20 mm
        t_u, b_u = np.unique(np.round(self.top, 4)), np.unique(np.round(self.bot, 4))
        lv, half = [], []
        for t in t_u:
            up = b_u[(b_u >= t - 1e-4) & (b_u <= t + 0.02)]
            if len(up):
                lv.append((t + up[0]) / 2)
                half.append((up[0] - t) / 2 + 1e-3)
        self.levels, self.half = np.array(lv), np.array(half)
        self.pitch = float(np.median(np.diff(self.levels))) if len(self.levels) > 1 else None
        self.idx = list(idx)
        self._under = self._by_level(self.top)
        self._over = self._by_level(self.bot)

    def _by_level(self, z: np.ndarray) -> dict[int, tuple]:
        """Joint index -> (x0 sorted, x1, brick rows; lists, then x0 and x1 as arrays) of the
        bricks whose face ``z`` (top or bottom) lies in that joint."""
        out: dict[int, tuple[np.ndarray, np.ndarray, np.ndarray]] = {}
        if not len(self.levels) or not len(z):
            return out
        k = np.clip(np.searchsorted(self.levels, z), 0, len(self.levels) - 1)
        km = np.clip(k - 1, 0, len(self.levels) - 1)
        k = np.where(np.abs(self.levels[km] - z) < np.abs(self.levels[k] - z), km, k)
        ok = np.abs(self.levels[k] - z) <= self.half[k]
        rows = np.flatnonzero(ok)
        rows = rows[np.lexsort((self.x0[rows], k[rows]))]
        ks, starts = np.unique(k[rows], return_index=True)
        x0, x1, rl = self.x0[rows].tolist(), self.x1[rows].tolist(), rows.tolist()
        ends = [*starts[1:].tolist(), len(rows)]
        for kk, a, b in zip(ks.tolist(), starts.tolist(), ends):
            out[kk] = (x0[a:b], x1[a:b], rl[a:b], np.array(x0[a:b]), np.array(x1[a:b]))
        return out

    def has(self, k: int, xs: np.ndarray) -> np.ndarray:
        """Whether masonry lies under and over joint ``k`` at each of ``xs`` [m]."""
        return _reaches(self._under.get(k), xs) & _reaches(self._over.get(k), xs)

    def at(self, k: int, x: float) -> tuple[tuple[str, ...], tuple[str, ...], str | None, int | None]:
        """(bricks under, bricks over, the wall and course under) at joint ``k`` and ``x``."""
        under, over = _near(self._under.get(k), x), _near(self._over.get(k), x)
        first = under[0] if under else None
        return (tuple(str(self.ids[v]) for v in under), tuple(str(self.ids[v]) for v in over),
                None if first is None else str(self.wall[first]), None if first is None else int(self.course[first]))

    def edges(self, infos, runs, movement, plan, origin, u) -> list[tuple[float, int, float, float, str]]:
        """(x, side of the masonry: +1 beyond x, -1 before, z0, z1, what) of its reveals,
        movement-joint faces and free ends, on the group's frame."""
        out = []
        for i, w in zip(self.idx, self.walls):
            d = np.array(w.direction)
            base, sgn = float((np.array(w.start) - origin) @ u), (1 if float(d @ u) > 0 else -1)
            for ex, side, z0, z1, what in _edges(w, infos[i], runs, movement):
                out.append((base + sgn * ex, side * sgn, z0, z1, what))
        return out


def _reaches(group, xs: np.ndarray) -> np.ndarray:
    """Whether a brick of ``group`` reaches within :data:`REACH` of each of ``xs``."""
    if group is None:
        return np.zeros(len(xs), dtype=bool)
    x0, x1 = group[3], group[4]
    i = np.searchsorted(x0, xs + REACH, side="right")
    out = np.zeros(len(xs), dtype=bool)
    for d in range(1, 5):  # as _near: the last few bricks before x + REACH
        j = i - d
        out |= (j >= 0) & (x1[np.maximum(j, 0)] >= xs - REACH)
    return out


def _near(group, x: float) -> list[int]:
    """The brick rows of ``group`` (x0 sorted, x1, rows: lists) reaching within :data:`REACH`
    of x."""
    if group is None:
        return []
    x0, x1, rows = group[:3]
    i = bisect.bisect_right(x0, x + REACH)
    # the bricks of one course do not overlap: only the last few can reach x
    return [rows[j] for j in range(max(0, i - 4), i) if x1[j] >= x - REACH]


def _edges(w, info, runs, movement) -> list[tuple[float, int, float, float, str]]:
    """(x from the wall's start, side of the masonry (+1 beyond x, -1 before), z0, z1, what) of
    the reveals, movement-joint faces and free ends of plan wall ``w``."""
    out = []
    for o in w.openings:
        z0, z1 = w.base_z + o.sill, w.base_z + o.head
        out += [(o.offset, -1, z0, z1, f"reveal of {o.id}"), (o.end, +1, z0, z1, f"reveal of {o.id}")]
    run = runs[info.run]
    top = w.base_z + w.height
    for e, end in enumerate(run.ends):
        if end.kind != "free":
            continue
        x = float(info.along(np.array([0.0 if e == 0 else run.length]))[0])
        if -TOL <= x <= w.length + TOL:
            out.append((x, +1 if x < w.length / 2 else -1, w.base_z, top, "free end"))
    for mj in movement.get(info.run, ()):
        for s, side in ((mj.s0, -1), (mj.s1, +1)):
            x = float(info.along(np.array([s]))[0])
            if -TOL <= x <= w.length + TOL:
                out.append((x, side if not info.reversed else -side, w.base_z, top, "movement joint"))
    return out


def _cover(levels: np.ndarray, lo: float, hi: float, step: float, ok=None) -> tuple[list[int], tuple[float, float, float]]:
    """Indices of ``levels`` (sorted) chosen as tie rows over [lo, hi]: the lowest, then each
    next the highest within ``step`` (or the next above), until ``hi`` is within ``step``; only
    levels where ``ok(index)`` holds (asked lazily; None: all). Also the largest gap between
    rows, or between ``lo`` / ``hi`` and the rows nearest them, with where it lies: (gap, from
    z, to z) [m]."""
    idx = np.flatnonzero((levels >= lo - TOL) & (levels <= hi + TOL)).tolist()
    memo: dict[int, bool] = {}

    def good(k: int) -> bool:
        if ok is None:
            return True
        if k not in memo:
            memo[k] = bool(ok(k))
        return memo[k]

    first = next((k for k in idx if good(k)), None)
    if first is None:
        return [], (hi - lo, lo, hi)
    out = [first]
    gap = (float(levels[first] - lo), lo, float(levels[first]))
    while hi - levels[out[-1]] > step + TOL:
        cur = float(levels[out[-1]])
        above = [k for k in idx if levels[k] > cur + TOL]
        within = [k for k in above if levels[k] <= cur + step + TOL]
        k = next((k for k in reversed(within) if good(k)), None)
        if k is None:
            k = next((k for k in above if good(k)), None)
            if k is None:
                break
        if levels[k] - cur > gap[0]:
            gap = (float(levels[k] - cur), cur, float(levels[k]))
        out.append(k)
    last = float(levels[out[-1]])
    if hi - last > gap[0]:
        gap = (hi - last, last, hi)
    return out, gap


def _common_levels(sa: _Side, sb: _Side, tol: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(z, joint index in a, joint index in b) where the two leaves' bed joints lie within
    ``tol`` of each other (z their mean) [m]."""
    if not len(sa.levels) or not len(sb.levels):
        return np.zeros(0), np.zeros(0, dtype=np.int64), np.zeros(0, dtype=np.int64)
    j = np.clip(np.searchsorted(sb.levels, sa.levels), 0, len(sb.levels) - 1)
    jm = np.clip(j - 1, 0, len(sb.levels) - 1)
    j = np.where(np.abs(sb.levels[jm] - sa.levels) < np.abs(sb.levels[j] - sa.levels), jm, j)
    ok = np.abs(sb.levels[j] - sa.levels) <= tol + TOL
    return (sa.levels[ok] + sb.levels[j[ok]]) / 2, np.flatnonzero(ok), j[ok]


def _pitch_note(sa: _Side, sb: _Side, tol: float, n_levels: int, tied_gauge: list[dict] | None) -> str:
    """The report's note on two leaves of different course pitches: set out to one gauge rod
    (an entry of ``tied_gauge`` names one leaf's walls in ``walls`` and the other's in
    ``tied_to``: every m-th joint of the finer at a joint of the coarser), or each on its own
    rod (ties only where their joints happen to meet within ``tol`` [m])."""
    pitches = f"{sa.pitch * 1e3:.0f} mm, {sb.pitch * 1e3:.0f} mm"
    na, nb = {w.id for w in sa.walls}, {w.id for w in sb.walls}
    for g in tied_gauge or ():
        fine, coarse = set(g.get("walls", ())), set(g.get("tied_to", ()))
        if not coarse or not ((fine & na and coarse & nb) or (fine & nb and coarse & na)):
            continue
        return (f"the leaves' units differ in course pitch ({pitches}); both are set out to one gauge rod "
                f"(rule {g['rule']}: {g['courses_per_course']} courses of {', '.join(sorted(fine))} per course of "
                f"{', '.join(sorted(coarse))}, bed joints {g['bed_joint_min_mm']:g} to {g['bed_joint_max_mm']:g} mm "
                f"and {g['tied_bed_joint_min_mm']:g} to {g['tied_bed_joint_max_mm']:g} mm), so their bed joints meet "
                f"at every course of the coarser leaf: ties at {n_levels} levels")
    n_coarse = min(len(sa.levels), len(sb.levels))
    if n_levels >= n_coarse:
        return (f"the leaves' courses differ ({pitches}); each is set out on its own gauge rod and every bed joint "
                f"of the coarser leaf lies within {tol * 1e3:g} mm of one of the finer's: ties at {n_levels} levels")
    return (f"the leaves' courses differ ({pitches}), each set out on its own gauge rod (no common rod within the "
            f"gauge rule): ties only where their bed joints lie within {tol * 1e3:g} mm of each other, {n_levels} of "
            f"the coarser leaf's {n_coarse} joints")


def lay_ties(plan, table, infos, runs, ctxs, rules_of, warnings: list[str],
             tied_gauge: list[dict] | None = None) -> tuple[list[WallTie], list[dict]]:
    """The ties of every tied wall of ``plan`` (:func:`groups`) on the laid bricks ``table``
    (:class:`kbts.layout_model.BrickTable`, ``infos`` its :class:`~kbts.layout_model.WallInfo`
    per wall, ``runs`` the junction model's runs, ``ctxs`` the runs' contexts with their movement
    joints); ``rules_of(brick, mortar)`` the :class:`MasonryRules`; ``tied_gauge`` the layout's
    gauge reports (``masonry.gauge``), whose entries with ``tied_to`` name the leaves set out
    to one rod (:func:`kbts.gauge_tied.common_gauge`). Returns the ties and the report per tied
    wall (``masonry.wall_ties``); warnings where the rules cannot be met."""
    out: list[WallTie] = []
    report: list[dict] = []
    movement = {c.index: c.movement for c in ctxs if getattr(c, "movement", None)}
    for near, far in groups(plan):
        a = plan.walls[near[0]]
        veneer = not far
        r = rules_of(a.brick, a.mortar)
        need = ("veneer_tie_horizontal_spacing", "veneer_tie_vertical_spacing") if veneer else \
            ("wall_tie_horizontal_spacing", "wall_tie_vertical_spacing", "wall_tie_lengths", "wall_tie_embedment")
        if r is None or any(getattr(r, n) is None for n in need):
            continue  # no rule: not applied (as every masonry rule)
        origin, ua = np.array(a.start), np.array(a.direction)
        na = np.array([-ua[1], ua[0]])
        sa = _Side(plan, near, infos, table, origin, ua)
        edge_d = r.value("wall_tie_edge_distance", 0.225)
        edge_v = r.value("wall_tie_edge_vertical_spacing", 0.300)
        tol = r.value("wall_tie_level_tolerance", 0.0)
        rule = (r.veneer_tie_horizontal_spacing if veneer else r.wall_tie_horizontal_spacing).rule
        names = [[w.id for w in sa.walls]]
        edges = sa.edges(infos, runs, movement, plan, origin, ua)
        if veneer:
            sb, gap, length = None, float(a.ties.cavity), None
            (x0, x1), z0, z1 = sa.extent, sa.bottom, sa.height
            sh, sv = r.value("veneer_tie_horizontal_spacing", 0.6), r.value("veneer_tie_vertical_spacing", 0.45)
            mid = (1.0 if a.ties.side == "left" else -1.0) * (a.thickness / 2 + gap / 2)
            levels, ka, kb = sa.levels, np.arange(len(sa.levels)), None
        else:
            b = plan.walls[far[0]]
            sb = _Side(plan, far, infos, table, origin, ua)
            names.append([w.id for w in sb.walls])
            g = pair_geometry(a, b)
            gap = g.gap
            x0, x1 = max(sa.extent[0], sb.extent[0]), min(sa.extent[1], sb.extent[1])
            z0, z1 = max(sa.bottom, sb.bottom), min(sa.height, sb.height)
            wide = r.value("wall_tie_wide_cavity", math.inf)
            sh = r.value("wall_tie_wide_horizontal_spacing" if gap > wide + WIDE_SLACK and r.wall_tie_wide_horizontal_spacing
                         is not None else "wall_tie_horizontal_spacing", 0.9)
            sv = r.value("wall_tie_vertical_spacing", 0.45)
            mid = g.offset - math.copysign(b.thickness / 2 + gap / 2, g.offset)
            emb = r.value("wall_tie_embedment", 0.05)
            fits = [t for t in r.wall_tie_lengths.value if t >= gap + 2 * emb - TOL]
            if not fits:
                longest = max(r.wall_tie_lengths.value)
                warnings.append(
                    f"wall ties: the cavity between walls {a.id!r} and {b.id!r} is {gap * 1e3:.0f} mm, wider than the "
                    f"catalogue's ties allow ({longest * 1e3:.0f} mm long, embedded {emb * 1e3:g} mm in each leaf: at "
                    f"most {(longest - 2 * emb) * 1e3:.0f} mm; rule {r.wall_tie_lengths.rule}): no ties laid, "
                    "they need a design")
                report.append({"walls": names, "kind": "cavity", "cavity_mm": round(gap * 1e3, 1), "ties": 0,
                               "laid": False, "rule": r.wall_tie_lengths.rule})
                continue
            length = fits[0]
            levels, ka, kb = _common_levels(sa, sb, tol)
            edges += sb.edges(infos, runs, movement, plan, origin, ua)
        edges = [e for e in edges if x0 - edge_d <= e[0] <= x1 + edge_d]
        def place(k: int, x: float):
            """(under, over, walls, courses) of a tie at joint k and x, or None where a leaf has
            no masonry under or over it (an opening, a lintel, a gap, past an end)."""
            ua_, ov_, wa, ca = sa.at(int(ka[k]), x)
            got = [(ua_, ov_, wa, ca)]
            if sb is not None:
                got.append(sb.at(int(kb[k]), x))
            if not all(g[0] and g[1] for g in got):
                return None
            return tuple(tuple(g[i] for g in got) for i in range(4))

        cand: list[tuple[float, int, str, str | None, tuple]] = []  # edge ties first
        seen_edges = set()
        for ex, side, ez0, ez1, what in edges:
            x = ex + side * edge_d / 2
            key = (round(x, 6), round(ez0, 6), round(ez1, 6))
            if not x0 - TOL <= x <= x1 + TOL or key in seen_edges:
                continue  # beyond the common length, or both leaves' reveal: one column
            seen_edges.add(key)
            got: dict[int, tuple] = {}

            def ok(k: int, x=x, got=got) -> bool:  # a joint with masonry at the column
                p = place(k, x)
                if p is not None:
                    got[k] = p
                return p is not None

            cand += [(x, k, "edge", what, got[k]) for k in _cover(levels, ez0, ez1, edge_v, ok)[0]]
        rows, (vgap, g_lo, g_hi) = _cover(levels, z0, z1, sv)
        for n, k in enumerate(rows):
            start = 0.5 if veneer else (0.25 if n % 2 == 0 else 0.75)
            xs = np.arange(x0 + sh * start, x1 - TOL, sh)
            ok = sa.has(int(ka[k]), xs)
            if sb is not None:
                ok &= sb.has(int(kb[k]), xs)
            cand += [(float(x), k, "general", None, None) for x in xs[ok]]
        kept: dict[int, list[float]] = {}
        ties: list[WallTie] = []
        yaw = a.yaw + math.pi / 2
        for x, k, kind, what, p in cand:
            if any(abs(x - x2) < edge_d - TOL for x2 in kept.get(k, [])):
                continue
            under, over, walls_, courses = p if p is not None else place(k, x)
            kept.setdefault(k, []).append(x)
            p = origin + ua * x + na * mid
            ties.append(WallTie("", tuple(walls_), tuple(courses), x, float(p[0]), float(p[1]), float(levels[k]),
                                yaw, kind, what, length, rule, tuple(under), tuple(over)))
        ties.sort(key=lambda t: (t.z, t.s))
        out += [WallTie(f"T-{a.id}-{n + 1:03d}", t.walls, t.courses, t.s, t.x, t.y, t.z, t.yaw, t.kind,
                        t.edge, t.length, t.rule, t.under, t.over) for n, t in enumerate(ties)]
        area = _face_area(sa, x0, x1, z0, z1 if sb is None else min(z1, sb.height))
        entry = {"walls": names, "kind": "veneer" if veneer else "cavity", "cavity_mm": round(gap * 1e3, 1),
                 "tie_length_mm": None if length is None else round(length * 1e3, 1), "ties": len(ties),
                 "edge_ties": sum(t.kind == "edge" for t in ties), "area_m2": round(area, 4),
                 "per_m2": round(len(ties) / area, 3) if area > 0 else None, "horizontal_spacing_m": sh,
                 "vertical_spacing_m": sv, "levels": int(len(levels)), "laid": True, "rule": rule}
        if sb is not None and sa.pitch and sb.pitch and abs(sa.pitch - sb.pitch) > 1e-3:
            entry["note"] = _pitch_note(sa, sb, tol, len(levels), tied_gauge)
        what = f"walls {a.id!r} and {plan.walls[far[0]].id!r}" if sb is not None else f"veneer {a.id!r}"
        if not len(levels):
            warnings.append(f"wall ties: no bed joint of {what} lies within {tol * 1e3:g} mm of the other's "
                            f"(rule {rule}): no ties laid")
        elif vgap > sv + TOL:
            why = ("their bed joints lie within the rule's level tolerance of each other only at the rows (set the "
                   "leaves out to a common gauge)" if sb is not None else "its courses allow no nearer")
            warnings.append(f"wall ties: the tie rows of {what} are {vgap * 1e3:.0f} mm apart vertically between "
                            f"{g_lo:.2f} and {g_hi:.2f} m, more than {sv * 1e3:.0f} mm (rule {rule}): {why}")
            entry["max_vertical_gap_m"] = round(vgap, 4)
        report.append(entry)
    return out, report


def _face_area(side: _Side, x0: float, x1: float, z0: float, z1: float) -> float:
    """The face of a leaf's walls within [x0, x1] x [z0, z1] (each wall up to its own height),
    less its openings there [m^2]."""
    area = 0.0
    for w in side.walls:
        ua = np.array(w.direction)
        base = float((np.array(w.start) - np.array(side.walls[0].start)) @ np.array(side.walls[0].direction))
        sgn = 1.0 if float(ua @ np.array(side.walls[0].direction)) > 0 else -1.0
        lo, hi = sorted((base, base + sgn * w.length))
        top = min(z1, w.base_z + w.height)
        area += max(0.0, min(hi, x1) - max(lo, x0)) * max(0.0, top - z0)
        for o in w.openings:
            oa, ob = sorted((base + sgn * o.offset, base + sgn * o.end))
            area -= max(0.0, min(ob, x1) - max(oa, x0)) * max(0.0, min(w.base_z + o.head, top) - max(w.base_z + o.sill, z0))
    return area


def quantities(ties: list[WallTie]) -> dict:
    """The ties in the bill of materials: total, by length [mm] and by wall (the pair's first)."""
    by_len: dict[str, int] = {}
    by_wall: dict[str, int] = {}
    for t in ties:
        key = "frame tie" if t.length is None else f"{t.length * 1e3:.0f}"
        by_len[key] = by_len.get(key, 0) + 1
        by_wall[t.walls[0]] = by_wall.get(t.walls[0], 0) + 1
    return {"total": len(ties), "by_length_mm": by_len, "by_wall": by_wall}


def set_after(ties, laid_order: dict[str, int]) -> dict[str, int]:
    """Tie id -> the position in ``laid_order`` (brick id -> position) after which it is set:
    right after the last brick under it in the first leaf to have all of them laid; a tie whose
    leaves are never laid is not listed."""
    out = {}
    for t in ties:
        done = [max((laid_order[b] for b in u), default=None) if all(b in laid_order for b in u) else None
                for u in t.under]
        done = [d for d in done if d is not None]
        if done:
            out[t.id] = min(done)
    return out


__all__ = ["PARALLEL_DEG", "PairGeometry", "WallTie", "check_ties", "groups", "lay_ties", "pair_geometry", "pairs",
           "quantities", "set_after"]
