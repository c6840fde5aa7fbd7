"""Wall junctions: straight continuations, corners and T-junctions, found from the geometry.

Walls are centre lines (``start`` -> ``end``) with a thickness. Where walls share an end point
(within :data:`TOL_NODE`) they are joined:

- two collinear walls form one **run**: the layout engine lays a run as one wall, so the bond
  carries on across the shared point (the bricks tooth into each other; each brick belongs to
  the wall that holds its centre);
- two perpendicular run ends form a **corner**: course by course one run passes through to the
  other's outer face while the other stops one head joint short of its inner face, and the roles
  swap in the next course;
- a run end meeting another run's interior (at a shared point of two collinear walls, or on a
  wall's centre line) perpendicularly forms a **T-junction**: in alternate courses the stem
  passes through the other wall (which leaves a gap for it) or stops at its face;
- two runs crossing at right angles (four walls at a point, a run through another's
  interior, or two walls through each other's interiors) pass through in turns, each leaving a gap for the other in alternate courses.

One-brick English-bond walls meeting at a corner or a T show stretchers and headers in
opposite courses. At a corner the stretcher course passes through with its outer leaf and the
header course runs on to it, starting with a queen closer; at a T the stem's header course runs
on to the through wall's far leaf through a gap in its near leaf, and the stem's stretcher
course stops at the wall's face (see :func:`kbts.run_corners.english_corners`). English bond is
rigid (a quarter-brick lap leaves joints no room to move), so this keeps every rule only when
the T sits on the half-brick grid of the through wall's stretcher courses.

Limits: junctions of header-bond walls, and English T-junctions or openings off the module,
are laid without overlaps and fully supported, but their perpends may come closer than a
quarter brick; every such place is reported in the layout's warnings.

Walls whose vertical extents (``z0`` .. ``z1``: base to base + height) do not overlap by more
than :data:`TOL_NODE` never meet: a wall standing on another (the next storey's) is neither a
junction nor a footprint clash.

Oblique junctions are not bonded; the walls' masonry ends on the skew instead
(:class:`kbts.skew.SkewEnd` on the run end, :func:`_skew_butt`, :func:`_skew_corner`), so
that the walls fill their real footprint without sharing any of it:

- an **oblique butt** (a run end on another wall's centre line or on a straight run's shared
  point, at an angle off square): the butting run ends on a line parallel to the other wall's
  face, one head joint off it, and its end units are cut on the skew;
- an **oblique L** (two run ends at one point, at an angle off square): one run (the shorter,
  so that a short wall between two others keeps its length) passes through to the other's outer face, its end cut flush with that face; the other stops a
  joint short of the first one's inner face, cut parallel to it;
- a **free end drawn on a face** (an importer's butt joint, :mod:`kbts.importers.junction_rebuild`):
  a free run end whose axis end lies on a line parallel to an oblique wall's face (from the
  face to :data:`MAX_FACE_JOINT` off it) and whose end touches that wall's footprint ends on
  that line.

Anything else (oblique crossings, more than two runs at a point) is refused with a
:class:`kbts.errors.LayoutError` naming the wall; so are walls whose footprints (skew ends
included) run into each other anywhere but at one of these junctions (:func:`check_footprints`:
crossing without a shared point, butting off the other's centre line, overlapping on one line),
naming both walls and the point. Frames: site frame, x, y on the floor [m].
A run's coordinate ``s`` runs along its axis ``u`` from ``origin`` [m]; ``n`` is the left normal.
"""
from __future__ import annotations

import numpy as np
import shapely

from kbts.errors import LayoutError
from kbts.junction_model import (TOL_ANGLE, TOL_NODE, Junctions, Run, RunEnd, RunWall, Tee, WallGeom,  # noqa: F401 (re-exported)
                                 _cross2, _Lines, _stacked, _unit)
from kbts.junction_skew import (MAX_FACE_GAP, MAX_FACE_JOINT, _face_ends, _oblique, _skew_butt,  # noqa: F401
                                _skew_corner, wall_footprint)


def find_junctions(walls: list[WallGeom]) -> Junctions:
    """Group walls into runs and classify every junction (see the module docstring)."""
    n = len(walls)
    pts = np.array([[w.start, w.end] for w in walls], dtype=float).reshape(2 * n, 2)
    # leaving direction of each wall end: from the end point into the wall [-]
    dirs = np.array([[_unit(w), -_unit(w)] for w in walls]).reshape(2 * n, 2)
    # vertical extent of each wall end's wall [m]: ends of walls that do not overlap in height never meet
    z0 = np.repeat([w.z0 for w in walls], 2).astype(float)
    z1 = np.repeat([w.z1 for w in walls], 2).astype(float)
    node = -np.ones(2 * n, dtype=int)
    nodes: list[list[int]] = []
    for a in range(2 * n):
        if node[a] >= 0:
            continue
        close = np.flatnonzero((np.linalg.norm(pts - pts[a], axis=1) < TOL_NODE)
                               & (np.minimum(z1, z1[a]) - np.maximum(z0, z0[a]) > TOL_NODE))
        for b in close:
            if node[b] < 0:
                node[b] = len(nodes)
        nodes.append([int(b) for b in close if node[b] == len(nodes)])

    def path(end: int) -> str:
        return f"walls[{walls[end // 2].index}].{'start' if end % 2 == 0 else 'end'}"

    # collinear continuations: next_end[end] = the other wall's end at the same point
    cont = -np.ones(2 * n, dtype=int)
    for members in nodes:
        for ia, a in enumerate(members):
            for b in members[ia + 1:]:
                if a // 2 == b // 2:
                    continue
                if float(dirs[a] @ dirs[b]) < -1 + TOL_ANGLE and cont[a] < 0 and cont[b] < 0:
                    wa, wb = walls[a // 2], walls[b // 2]
                    if wa.key != wb.key:
                        raise LayoutError(
                            f"walls {wa.id!r} and {wb.id!r} continue each other in a straight line but differ "
                            "in brick, bond, thickness, base or joints, so they cannot be bonded",
                            code="junction_mismatch", path=path(b))
                    cont[a], cont[b] = b, a
    # chains of walls into runs
    wall_run = [-1] * n
    runs: list[Run] = []
    for i in range(n):
        if wall_run[i] >= 0:
            continue
        # walk back to the chain's first wall
        cur, entry = i, 0  # entry: which end of `cur` we leave by when walking backwards
        seen = {i}
        while cont[2 * cur + entry] >= 0:
            other = int(cont[2 * cur + entry])
            if other // 2 in seen:
                break
            cur = other // 2
            entry = 1 - other % 2  # continue from cur's far end
            seen.add(cur)
        # now cur's end `entry` is the chain's free extreme; walk forward
        first_end = 2 * cur + entry
        origin = pts[first_end].copy()
        u = dirs[first_end].copy()
        members: list[RunWall] = []
        s = 0.0
        w_idx, enter = cur, entry
        while True:
            w = walls[w_idx]
            length = float(np.linalg.norm(np.subtract(w.end, w.start)))
            members.append(RunWall(w_idx, _snap(s), _snap(s + length), reversed=(enter == 1)))
            wall_run[w_idx] = len(runs)
            s += length
            leave = 2 * w_idx + (1 - enter)
            nxt = int(cont[leave])
            if nxt < 0 or wall_run[nxt // 2] >= 0:
                break
            w_idx, enter = nxt // 2, nxt % 2
        runs.append(Run(members, origin, u, _snap(s), walls[cur].thickness))

    def run_end_of(end: int) -> tuple[int, int]:
        r = wall_run[end // 2]
        run = runs[r]
        rw = next(m for m in run.walls if m.index == end // 2)
        at_start = (end % 2 == 0) != rw.reversed
        return r, (0 if at_start else 1)

    lines = _Lines.of(walls)
    skews: list[tuple[str, int, int]] = []  # oblique junctions: ("butt", end, wall) or ("corner", end, end)
    parity: dict[int, bool] = {}
    corners: list[tuple[int, int, int, int, int]] = []
    for members in nodes:
        unpaired = [a for a in members if cont[a] < 0]
        paired = [a for a in members if cont[a] >= 0]
        if not unpaired:
            # a straight run through the point: it may cross another run there
            pairs = sorted({min(a, int(cont[a])) for a in paired})
            if len(pairs) == 2:
                a, b = pairs
                _check_perp(walls, a, b, dirs[a], dirs[b], path(b))
                _check_courses(walls[a // 2], walls[b // 2], path(b))
                _add_cross(runs, wall_run[a // 2], wall_run[b // 2], pts[a])
            elif len(pairs) == 1:
                a = pairs[0]
                hit = _interior_hit(lines, a // 2, pts[a], exclude={int(cont[a]) // 2})
                if hit is not None:
                    _check_perp(walls, a, hit * 2, dirs[a], _unit(walls[hit]), path(a))
                    _check_courses(walls[a // 2], walls[hit], path(a))
                    _add_cross(runs, wall_run[hit], wall_run[a // 2], pts[a])
            elif len(pairs) > 2:
                ids = sorted({walls[m // 2].id for m in members})
                raise LayoutError(f"junction of walls {', '.join(map(repr, ids))} is not supported",
                                  code="junction_unsupported", path=path(members[-1]))
            continue
        if len(unpaired) == 1 and not paired:
            a = unpaired[0]
            hit = _interior_hit(lines, a // 2, pts[a])
            if hit is None:
                continue  # a free end
            if _oblique(dirs[a], _unit(walls[hit])):
                skews.append(("butt", a, hit))
                continue
            _check_perp(walls, a, hit * 2, dirs[a], _unit(walls[hit]), path(a))
            _check_courses(walls[a // 2], walls[hit], path(a))
            r, e = run_end_of(a)
            q = wall_run[hit]
            s = _snap(float((pts[a] - runs[q].origin) @ runs[q].u))
            _add_tee(runs, r, e, q, s)
            continue
        if len(unpaired) == 1 and len(paired) == 2:
            a = unpaired[0]
            b = paired[0]
            if _oblique(dirs[a], dirs[b]):
                skews.append(("butt", a, b // 2))
                continue
            _check_perp(walls, a, b, dirs[a], dirs[b], path(a))
            _check_courses(walls[a // 2], walls[b // 2], path(a))
            r, e = run_end_of(a)
            q = wall_run[b // 2]
            s = _snap(float((pts[a] - runs[q].origin) @ runs[q].u))
            _add_tee(runs, r, e, q, s)
            continue
        if len(unpaired) == 2 and not paired:
            a, b = unpaired
            ra, ea = run_end_of(a)
            rb, eb = run_end_of(b)
            if _oblique(dirs[a], dirs[b]) and ra != rb:
                skews.append(("corner", a, b))
                continue
            _check_perp(walls, a, b, dirs[a], dirs[b], path(b))
            _check_courses(walls[a // 2], walls[b // 2], path(b))
            if ra == rb:
                raise LayoutError(f"wall run of {walls[a // 2].id!r} closes on itself at a corner",
                                  code="junction_unsupported", path=path(b))
            corners.append((ra, ea, rb, eb, a))
            continue
        ids = sorted({walls[m // 2].id for m in members})
        raise LayoutError(
            f"junction of walls {', '.join(map(repr, ids))} is not supported: only straight continuations, "
            "right-angled corners and T-junctions are bonded", code="junction_unsupported", path=path(members[-1]))
    _interior_crossings(walls, runs, wall_run)
    for kind, a, b in skews:
        if kind == "butt":
            r, e = run_end_of(a)
            _skew_butt(runs[r], e, walls[b], walls[a // 2].joint, b)
        else:
            (ra, ea), (rb, eb) = run_end_of(a), run_end_of(b)
            if runs[rb].length < runs[ra].length - 1e-9:  # the shorter passes through (keeps its length)
                (ra, ea, a), (rb, eb, b) = (rb, eb, b), (ra, ea, a)
            _skew_corner(runs, ra, ea, a // 2, walls[a // 2], rb, eb, b // 2, walls[b // 2])
    _face_ends(walls, runs, wall_run, lines)
    # corner parity: greedy two-colouring so that most runs pass through on the same courses
    for ra, ea, rb, eb, _ in corners:
        pa, pb = parity.get(ra), parity.get(rb)
        if pa is None and pb is None:
            pa, pb = True, False
        elif pa is None:
            pa = not pb
        elif pb is None:
            pb = not pa
        elif pa == pb:
            pb = not pa  # local choice at this corner
        parity.setdefault(ra, pa)
        parity.setdefault(rb, pb)
        runs[ra].ends[ea] = RunEnd("corner", rb, runs[rb].thickness, pa)
        runs[rb].ends[eb] = RunEnd("corner", ra, runs[ra].thickness, pb)
    for run in runs:
        for e in run.ends:
            if e.kind == "stem":
                e.through_odd = parity.get(e.partner, False) is False
    _short_between_corners(walls, runs)
    for q, run in enumerate(runs):
        for t in run.tees:
            if t.crossing:
                continue
            t.stem_through_odd = next(e.through_odd for e in runs[t.stem].ends
                                      if e.kind == "stem" and e.partner == q)
    return Junctions(runs, wall_run)


def _interior_crossings(walls: list[WallGeom], runs: list[Run], wall_run: list[int]) -> None:
    """Walls whose centre lines cross at a right angle strictly inside both (no shared point)
    cross as runs do at a shared point (:func:`_add_cross`). Oblique ones are left to
    :func:`check_footprints`, which refuses them. Candidates from a shapely STRtree."""
    if len(walls) < 2:
        return
    lines = [shapely.LineString([w.start, w.end]) for w in walls]
    tree = shapely.STRtree(lines)
    for i, k in zip(*tree.query(lines, predicate="crosses")):
        if i >= k or wall_run[i] == wall_run[k] or _stacked(walls[i], walls[k]):
            continue
        hit = lines[i].intersection(lines[k])
        if hit.geom_type != "Point":
            continue
        p = np.array([hit.x, hit.y])
        if min(np.linalg.norm(p - np.asarray(q, float)) for w in (walls[i], walls[k]) for q in (w.start, w.end)) < TOL_NODE:
            continue  # at an end point: a node, handled with the junctions
        if abs(float(_unit(walls[i]) @ _unit(walls[k]))) > TOL_ANGLE:
            continue
        _check_courses(walls[i], walls[k], f"walls[{walls[k].index}]")
        _add_cross(runs, wall_run[i], wall_run[k], p)


def _short_between_corners(walls: list[WallGeom], runs: list[Run]) -> None:
    """A run bonded at both ends (corners or stem ends) that is too short to stop short at
    both in one course (its length less both partners' half thicknesses and two joints leaves
    less than its brick's minimum cut: a pier, a short return) passes through at one end in
    the courses it stops at the other: one end (a stem end if it has one) takes the opposite
    parity, a corner partner's end with it; both ends are then ``pinned``."""
    for r, run in enumerate(runs):
        e0, e1 = run.ends
        if e0.kind not in ("corner", "stem") or e1.kind not in ("corner", "stem") or e0.partner == e1.partner:
            continue
        w = walls[run.walls[-1].index]
        inner = run.length - e0.partner_thickness / 2 - e1.partner_thickness / 2 - 2 * w.joint
        if inner >= w.min_cut - 1e-9:
            continue
        e0.pinned = e1.pinned = True
        if e0.through_odd != e1.through_odd:
            continue
        flip, keep = (e0, e1) if e0.kind == "stem" and e1.kind != "stem" else (e1, e0)
        flip.through_odd = not keep.through_odd
        if flip.kind == "corner":
            for pe in runs[flip.partner].ends:
                if pe.kind == "corner" and pe.partner == r:
                    pe.through_odd = not flip.through_odd
                    break


def _snap(s: float) -> float:
    """Positions along runs on a 1 nm lattice, so that rounding noise in the input (a plan
    read back from CAD) cannot tip the layout's ties one way or the other [m]."""
    return round(s, 9)


def _add_tee(runs: list[Run], r: int, e: int, q: int, s: float) -> None:
    runs[r].ends[e] = RunEnd("stem", q, runs[q].thickness, True)
    runs[q].tees.append(Tee(s, r, runs[r].thickness, True))


def _add_cross(runs: list[Run], ra: int, rb: int, p: np.ndarray) -> None:
    """Runs ra and rb cross at p: ra passes through in odd courses, rb in even ones."""
    sa = _snap(float((p - runs[ra].origin) @ runs[ra].u))
    sb = _snap(float((p - runs[rb].origin) @ runs[rb].u))
    runs[ra].tees.append(Tee(sa, rb, runs[rb].thickness, False, crossing=True))
    runs[rb].tees.append(Tee(sb, ra, runs[ra].thickness, True, crossing=True))


def _interior_hit(lines: _Lines, i: int, p: np.ndarray, exclude: set[int] = frozenset()) -> int | None:
    """Position of the first wall (other than wall ``i`` and the positions in ``exclude``)
    whose centre line passes through point ``p`` (2,) [m] strictly between its ends (more than
    :data:`TOL_NODE` from both) and whose height overlaps wall ``i``'s, or None. Vectorised over the walls: the per-wall loop it
    replaces (with a list search inside) made find_junctions cubic in the number of walls."""
    rel = np.asarray(p, dtype=float) - lines.a
    u = lines.u
    s = rel[:, 0] * u[:, 0] + rel[:, 1] * u[:, 1]
    off = np.abs(rel[:, 1] * u[:, 0] - rel[:, 0] * u[:, 1])
    ok = (TOL_NODE < s) & (s < lines.length - TOL_NODE) & (off < TOL_NODE)
    ok &= lines.index != lines.index[i]
    ok &= np.minimum(lines.z1, lines.z1[i]) - np.maximum(lines.z0, lines.z0[i]) > TOL_NODE
    if exclude:
        ok[list(exclude)] = False
    hits = np.flatnonzero(ok)
    return int(hits[0]) if len(hits) else None


def _check_perp(walls, a, b, da, db, path) -> None:
    if abs(float(da @ db)) > 1 - TOL_ANGLE:
        wa, wb = walls[a // 2], walls[b // 2]
        u = _unit(wa)
        sb = sorted(float(np.subtract(p, wa.start) @ u) for p in (wb.start, wb.end))
        la = float(np.linalg.norm(np.subtract(wa.end, wa.start)))
        lo, hi = max(0.0, sb[0]), min(la, sb[1])
        p0, p1 = np.add(wa.start, lo * u) * 1e3, np.add(wa.start, hi * u) * 1e3
        raise LayoutError(
            f"walls {wa.id!r} and {wb.id!r} lie on one line and overlap from ({p0[0]:.0f}, {p0[1]:.0f}) to "
            f"({p1[0]:.0f}, {p1[1]:.0f}) mm: a wall may continue another only from its end point",
            code="walls_overlap", path=path)
    if abs(float(da @ db)) > TOL_ANGLE:
        ang = float(np.degrees(np.arccos(np.clip(abs(float(da @ db)), 0, 1))))
        raise LayoutError(
            f"walls {walls[a // 2].id!r} and {walls[b // 2].id!r} meet at {90 - ang:.1f} degrees off square: "
            "only right-angled corners and T-junctions are bonded", code="junction_angle", path=path)


def _check_courses(wa: WallGeom, wb: WallGeom, path: str) -> None:
    if wa.course_key != wb.course_key:
        raise LayoutError(
            f"walls {wa.id!r} and {wb.id!r} meet but their courses differ (base, brick height or bed joint), "
            "so they cannot be bonded", code="junction_mismatch", path=path)


TOL_FOOTPRINT = 5e-4  # 0.5 mm: footprints that only touch (faces in contact) do not collide [m]


def check_footprints(walls: list[WallGeom], junc: Junctions) -> None:
    """Refuse walls whose footprints (centre line +- half the thickness, end to end) intersect
    anywhere but at a junction that bonds them: raises :class:`LayoutError` ``walls_cross``
    naming both walls and the point [mm, site frame]. Candidate pairs come from a shapely
    STRtree (n log n); walls that do not overlap in height are never a clash; each pair bonded by a junction (the same run, a corner, a T or a
    crossing) may overlap only within the junction's square."""
    if len(walls) < 2:
        return
    polys = [wall_footprint(i, w, junc, TOL_FOOTPRINT) for i, w in enumerate(walls)]
    tree = shapely.STRtree(polys)
    pairs = tree.query(polys, predicate="intersects")
    for i, k in zip(*pairs):
        if i >= k:
            continue
        wi, wk = walls[i], walls[k]
        if _stacked(wi, wk):
            continue  # one stands on the other (successive storeys)
        inter = polys[i].intersection(polys[k])
        if inter.area < 1e-9:
            continue
        ri, rk = junc.wall_run[i], junc.wall_run[k]
        if ri == rk:
            continue  # chained end to end in one run
        if rk in junc.partners(ri):
            # bonded: the overlap must be the junction's own square (around the meeting point)
            meet = _meeting_point(wi, wk)
            reach = (wi.thickness + wk.thickness) / 2 + TOL_NODE
            if meet is not None and shapely.Point(meet).buffer(reach * 1.5).contains(inter):
                continue
        _refuse_crossing(wi, wk, inter)


def _meeting_point(a: WallGeom, b: WallGeom) -> np.ndarray | None:
    """Where the centre lines of a and b (as infinite lines) meet [m]; None if parallel."""
    pa, pb = np.asarray(a.start, float), np.asarray(b.start, float)
    da, db = np.subtract(a.end, a.start), np.subtract(b.end, b.start)
    den = da[0] * db[1] - da[1] * db[0]
    if abs(den) < 1e-12:
        return None
    t = ((pb[0] - pa[0]) * db[1] - (pb[1] - pa[1]) * db[0]) / den
    return pa + t * da


def _refuse_crossing(a: WallGeom, b: WallGeom, inter) -> None:
    ua, ub = _unit(a), _unit(b)
    cos = abs(float(ua @ ub))
    c = inter.centroid
    pt = f"({c.x * 1e3:.0f}, {c.y * 1e3:.0f}) mm"
    path = f"walls[{b.index}]"
    if cos > 1 - TOL_ANGLE:
        off = abs(_cross2(ua, np.subtract(b.start, a.start)))
        what = "lie on one line and overlap" if off < TOL_NODE else f"overlap side by side ({off * 1e3:.0f} mm apart)"
        raise LayoutError(f"walls {a.id!r} and {b.id!r} {what} around {pt}: walls may not share masonry",
                          code="walls_overlap", path=path)
    ang = float(np.degrees(np.arccos(np.clip(cos, 0.0, 1.0))))
    # an end of one wall inside the other's footprint: it butts against it off its centre line
    for w, other in ((b, a), (a, b)):
        for end, name in ((w.start, "start"), (w.end, "end")):
            rel = np.subtract(end, other.start)
            u = _unit(other)
            s = float(rel @ u)
            off = abs(_cross2(u, rel))
            length = float(np.linalg.norm(np.subtract(other.end, other.start)))
            if -TOL_NODE <= s <= length + TOL_NODE and off < other.thickness / 2:
                raise LayoutError(
                    f"wall {w.id!r} ends ({name}) inside wall {other.id!r} at ({end[0] * 1e3:.0f}, {end[1] * 1e3:.0f}) mm, "
                    f"{off * 1e3:.0f} mm off its centre line and at {ang:.1f} degrees to it: a junction needs the wall's "
                    "end on the other's centre line (or end point), at a right angle",
                    code="walls_cross", path=f"walls[{w.index}].{name}")
    raise LayoutError(
        f"walls {a.id!r} and {b.id!r} cross at {pt} at {ang:.1f} degrees without a junction: walls that cross must "
        "meet at right angles with their centre lines through one point, or be split there", code="walls_cross",
        path=path)
