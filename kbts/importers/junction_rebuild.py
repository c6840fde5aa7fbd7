"""Rebuild wall junctions of imported walls (issue 14 §4): extend or trim axes to the junction.

BIM tools draw axes to faces, to the reference line of the build-up, or stop short; the layout
joins walls only where centre lines meet (within 1 mm). For each leaf end this finds a
perpendicular leaf of another wall, of the same storey (their heights overlap: walls stacked
on each other are not junctions) and with the same courses, whose centre line the end's line
meets within ``reach`` (the thicker build-up of the two walls beyond the other's face):

- near that leaf's end too: an **L corner**: both ends move to the centre-line intersection
  (of a cavity wall's leaves, the k-th from the outside pairs with the k-th from the outside);
- inside it: a **T**: the end moves onto its centre line.

An end that meets a leaf whose courses differ (another unit or bed joint) stops a joint short
of that leaf's face instead (a butt joint): the layout does not bond those. Each leaf keeps
the junctions on it (``junctions``: position along it, the other leaf's thickness) so its
openings can be kept clear of them (:mod:`kbts.importers.plan_walls`). Lengths [m].
"""
from __future__ import annotations

import logging

import numpy as np

log = logging.getLogger(__name__)

TOL_PERP = 2e-3  # |cos| below this is perpendicular, as the layout's junctions take it [-]
TOL_NODE = 1e-3  # [m] ends this close are one junction, as the layout's
BUTT_GAP = 0.010  # [m] a butt joint: the end stops this far from the other leaf's face
MIN_OVERLAP = 0.10  # [m] heights overlapping less than this are different storeys


def _key(lw) -> tuple:
    c = lw.choice
    return (c.brick, round(c.bed_joint, 6), round(lw.base_z, 3))


def _z_overlap(a, b) -> bool:
    return min(a.base_z + a.height, b.base_z + b.height) - max(a.base_z, b.base_z) > MIN_OVERLAP


def _unit(lw) -> np.ndarray:
    d = lw.end - lw.start
    return d / max(np.linalg.norm(d), 1e-12)


def _intersect(p, u, q, v):
    """Point where line p + s u meets q + t v (2D), or None when parallel."""
    det = u[1] * v[0] - u[0] * v[1]
    if abs(det) < 1e-9:
        return None
    d = q - p
    s = (d[1] * v[0] - d[0] * v[1]) / det
    return p + s * u


def near_pairs(leaves: list, margin) -> list[tuple[int, int]]:
    """Ordered pairs (i, j), i != j, of leaves whose plan bounding boxes, grown by
    ``margin[i] + margin[j]`` [m], overlap and whose heights overlap (same storey)."""
    n = len(leaves)
    if n < 2:
        return []
    lo = np.array([np.minimum(lw.start, lw.end) for lw in leaves])
    hi = np.array([np.maximum(lw.start, lw.end) for lw in leaves])
    z0 = np.array([lw.base_z for lw in leaves])
    z1 = z0 + np.array([lw.height for lw in leaves])
    m = np.asarray(margin, float)
    out = []
    order = np.argsort(lo[:, 0], kind="stable")  # (leaves starting at the same x: in plan order, on any machine)
    for a in range(n):
        i = order[a]
        # sweep along x: candidates start before i's grown end
        for b in range(a + 1, n):
            j = order[b]
            if lo[j, 0] > hi[i, 0] + m[i] + m[j]:
                break
            g = m[i] + m[j]
            if lo[j, 1] > hi[i, 1] + g or lo[i, 1] > hi[j, 1] + g:
                continue
            if min(z1[i], z1[j]) - max(z0[i], z0[j]) <= MIN_OVERLAP:
                continue
            out.append((int(i), int(j)))
            out.append((int(j), int(i)))
    return out


def rebuild_junctions(leaves: list, warnings: list[str]) -> dict:
    """Move leaf ends (``start``/``end`` of each :class:`~kbts.importers.ifc_walls.LeafWall`) to
    their junctions in place; openings and top profiles follow a moved start. Returns counts
    {"corners", "tees", "butts"}."""
    n = len(leaves)
    counts = {"corners": 0, "tees": 0, "butts": 0}
    if n < 2:
        return counts
    units = [_unit(lw) for lw in leaves]
    reach = [max(lw.body_thickness, lw.thickness) for lw in leaves]
    pairs = near_pairs(leaves, [1.5 * r_ + 0.02 for r_ in reach])
    siblings: dict[int, list] = {}
    for lw in leaves:
        siblings.setdefault(id(lw.element), []).append(lw)
    # candidates: (cost, i, ei, j, ej or -1, X)
    cands = []
    for i, j in pairs:
        a, b = leaves[i], leaves[j]
        if b.element is a.element or abs(float(units[i] @ units[j])) > TOL_PERP:
            continue
        for ei in (0, 1):
            p = a.start if ei == 0 else a.end
            out_i = units[i] if ei == 1 else -units[i]
            x = _intersect(p, units[i], b.start, units[j])
            if x is None:
                continue
            # within a wall's thickness of the other's face: its half thickness plus the thicker build-up
            lim = max(reach[i], reach[j]) + max(a.body_thickness, b.body_thickness) / 2 + 0.02
            di = float((x - p) @ out_i)
            if abs(di) > lim:
                continue
            lj = float(np.linalg.norm(b.end - b.start))
            sj = float((x - b.start) @ units[j])
            if sj < -lim or sj > lj + lim:
                continue
            same = _key(a) == _key(b)
            if sj < lim or sj > lj - lim:
                ej = 0 if sj < lj / 2 else 1
                q = b.start if ej == 0 else b.end
                out_j = units[j] if ej == 1 else -units[j]
                dj = float((x - q) @ out_j)
                # rank from the outside of the corner among each wall's leaves meeting here
                rank_i = sum(1 for c in siblings[id(a.element)] if c is not a
                             and float((c.start - a.start) @ out_j) > 1e-6)
                rank_j = sum(1 for c in siblings[id(b.element)] if c is not b
                             and float((c.start - b.start) @ out_i) > 1e-6)
                cost = abs(di) + abs(dj) + 10.0 * abs(rank_i - rank_j)
                cands.append((cost, i, ei, j, ej, x, same))
            else:
                cands.append((abs(di) + 1.0, i, ei, j, -1, x, same))
    cands.sort(key=lambda c: (not c[6], c[0]))
    done: set = set()
    marks: list = []
    for cost, i, ei, j, ej, x, same in cands:
        if (i, ei) in done or (ej >= 0 and (j, ej) in done):
            continue
        a, b = leaves[i], leaves[j]
        out_i = units[i] if ei == 1 else -units[i]
        if ej >= 0:
            out_j = units[j] if ej == 1 else -units[j]
            if same:
                _move(a, ei, x)
                _move(b, ej, x)
                marks.append((a, x, b.thickness))
                marks.append((b, x, a.thickness))
                counts["corners"] += 1
            else:  # b passes to a's outer face, a stops short of b's face
                _move(b, ej, x + out_j * a.thickness / 2)
                _move(a, ei, x - out_i * (b.thickness / 2 + BUTT_GAP))
                counts["butts"] += 1
            done.add((j, ej))
        else:
            if same:
                _move(a, ei, x)
                marks.append((a, x, b.thickness))
                marks.append((b, x, a.thickness))
                counts["tees"] += 1
            else:
                _move(a, ei, x - out_i * (b.thickness / 2 + BUTT_GAP))
                counts["butts"] += 1
        done.add((i, ei))
    counts["oblique"] = 0
    fixed: set = set()
    for _ in range(3):  # a trim can uncover another overlap (three walls at a point)
        k = separate_oblique(leaves, warnings, fixed)
        counts["oblique"] += k
        if not k:
            break
    for lw, x, partner in marks:
        sx = float((np.asarray(x) - lw.start) @ _unit(lw))
        lw.junctions.append((sx, partner))
    return counts


def _rect(lw) -> tuple[np.ndarray, np.ndarray, np.ndarray, float, float]:
    u = _unit(lw)
    return (lw.start + lw.end) / 2, u, np.array([-u[1], u[0]]), float(np.linalg.norm(lw.end - lw.start)) / 2, lw.thickness / 2


def _overlap(a, b, gap: float) -> bool:
    """Whether the plan rectangles of leaves a and b come closer than ``gap`` (SAT)."""
    ca, ua, na, la, ha = _rect(a)
    cb, ub, nb, lb, hb = _rect(b)
    d = cb - ca
    for ax in (ua, na, ub, nb):
        ra = la * abs(ua @ ax) + ha * abs(na @ ax)
        rb = lb * abs(ub @ ax) + hb * abs(nb @ ax)
        if abs(d @ ax) >= ra + rb + gap - 1e-9:
            return False
    return True


def _bonded(a, b, ua, ub) -> bool:
    """Whether the layout bonds a and b where they meet: same courses, square, and an end of
    one at an end of the other (a corner) or on its centre line (a T), within 1 mm."""
    if _key(a) != _key(b) or abs(float(ua @ ub)) > TOL_PERP:
        return False
    for p in (a.start, a.end):
        for q in (b.start, b.end):
            if float(np.linalg.norm(p - q)) < TOL_NODE:
                return True
    for x, y, uy in ((a, b, ub), (b, a, ua)):
        ly = float(np.linalg.norm(y.end - y.start))
        ny = np.array([-uy[1], uy[0]])
        for p in (x.start, x.end):
            s_ = float((p - y.start) @ uy)
            if -TOL_NODE <= s_ <= ly + TOL_NODE and abs(float((p - y.start) @ ny)) < TOL_NODE:
                return True
    return False


def separate_oblique(leaves: list, warnings: list[str], fixed: set | None = None) -> int:
    """Walls that overlap where the layout will not bond them (oblique, or square but of other
    courses, or left over from another butt joint) are butt-jointed so that the layout can end
    them on the skew (:mod:`kbts.junctions`, :mod:`kbts.skew`) and they fill their real footprint:

    - a **butt** (an end of ``a`` runs into ``b``'s side): ``a``'s axis end moves to the line
      parallel to ``b``'s face on ``a``'s side, one joint (:data:`BUTT_GAP`) off it;
    - an **L** (an end of each at the same place): the shorter wall passes through (so that a
      short wall between two others keeps its length), its axis end on
      the other's outer face (away from its own body); the other's axis end moves to the first
      one's inner face (towards its own body), one joint off it.

    Square walls of other courses are trimmed back to clear the other's rectangle by a joint (a
    square butt). ``fixed``: the leaf ends (id of the leaf, 0 start / 1 end) already set on a
    skew line, kept over calls: a wall meeting such an end butts against it instead; where both
    ends are set (three walls at a point) the end is cut back square to clear the other's
    rectangle. Returns the number of junctions so made."""
    fixed = set() if fixed is None else fixed
    n = 0
    units = [_unit(lw) for lw in leaves]
    for i, j in near_pairs(leaves, [lw.thickness + BUTT_GAP for lw in leaves]):
        a, b = leaves[i], leaves[j]
        if a.element is b.element:
            continue
        c = abs(float(units[i] @ units[j]))
        if c >= 1 - TOL_PERP or _bonded(a, b, units[i], units[j]) or not _overlap(a, b, BUTT_GAP / 2):
            continue
        if c > TOL_PERP and (_on_face(a, b) or _on_face(b, a)):
            continue  # already ended on the skew against each other
        e = _end_into(a, b, units[j], c)
        if e is None:
            continue  # a passes b with its middle: b's end is trimmed when b's turn comes
        eb = _end_into(b, a, units[i], c)
        corner = False
        if eb is not None:
            pa = a.start if e == 0 else a.end
            pb = b.start if eb == 0 else b.end
            corner = float(np.linalg.norm(pa - pb)) <= a.thickness + b.thickness + BUTT_GAP
        if c > TOL_PERP:
            ang = float(np.degrees(np.arccos(min(1.0, c))))
            fa, fb = (id(a), e) in fixed, eb is not None and (id(b), eb) in fixed
            if corner and not fa and not fb:
                # the shorter passes through (a short wall between two others keeps its length)
                if _length(b) < _length(a) - 1e-9:
                    i, j, a, b, e, eb = j, i, b, a, eb, e
                before = [a.start.copy(), a.end.copy(), b.start.copy(), b.end.copy()]
                ok = _to_line(a, e, b, -_side_of(b, _body(a)) * b.thickness / 2) and \
                    _to_line(b, eb, a, _side_of(a, _body(b)) * (a.thickness / 2 + BUTT_GAP))
                if not ok or min(_length(a), _length(b)) < 0.05:
                    a.start, a.end, b.start, b.end = before
                    continue
                fixed.update({(id(a), e), (id(b), eb)})
                warnings.append(f"{a.guid} and {b.guid} meet at {ang:.0f} degrees (an oblique corner): not bonded; "
                                f"{a.guid} runs to {b.guid}'s outer face and {b.guid} butts against it, "
                                "both cut on the skew")
                n += 1
                continue
            if corner and fa and not fb:  # a's end is set by another junction: b butts against a
                i, j, a, b, e, eb = j, i, b, a, eb, e
                fa = False
            if not fa:
                before = [a.start.copy(), a.end.copy()]
                if not _to_line(a, e, b, _side_of(b, _body(a)) * (b.thickness / 2 + BUTT_GAP)) or _length(a) < 0.05:
                    a.start, a.end = before
                    continue
                fixed.add((id(a), e))
                warnings.append(f"{a.guid} meets {b.guid} at {ang:.0f} degrees: not bonded; butt-jointed against "
                                "its face, cut on the skew")
                n += 1
                continue
            # both ends are set by other junctions (three walls at a point): a is cut back square
            # to clear b's rectangle by a joint (the layout ends it square: a little of the
            # footprint is left to mortar there)
            shift = _trim_clear(a, e, b)
            if shift is not None:
                n += 1
                warnings.append(f"{a.guid} meets {b.guid} at {ang:.0f} degrees beside another junction: not bonded; "
                                f"butt-jointed square ({shift:.3f} m off its end)")
            continue
        v = units[j]
        m = np.array([-v[1], v[0]])
        p = a.start if e == 0 else a.end
        back = a.end if e == 0 else a.start
        d = units[i] if e == 1 else -units[i]
        sgn = 1.0 if float((back - b.start) @ m) >= 0 else -1.0
        na_ = np.array([-units[i][1], units[i][0]])
        need = b.thickness / 2 + BUTT_GAP
        t = max(need - float((p + k * a.thickness / 2 * na_ - b.start) @ m) * sgn for k in (-1, 1))
        dm = abs(float(d @ m))
        if t <= 0 or dm < 1e-6:
            continue
        shift = t / dm
        if shift >= float(np.linalg.norm(a.end - a.start)) - 0.05:
            continue
        _move(a, e, np.array(p, float) - d * shift)
        n += 1
        warnings.append(f"{a.guid} meets {b.guid} at 90 degrees with other courses: not bonded; butt-jointed "
                        f"({shift:.3f} m off its end)")
    return n


def _trim_clear(a, e: int, b) -> float | None:
    """Cut a's end e back along its axis, as little as clears b's rectangle by a joint
    (bisection on the rectangles' separation); the shift [m], or None when it would take (nearly)
    all of a."""
    ua = _unit(a)
    p = np.array(a.start if e == 0 else a.end, float)
    d = ua if e == 1 else -ua
    hi = _length(a)
    lo = 0.0
    for _ in range(30):
        mid = (lo + hi) / 2
        _move(a, e, p - d * mid)
        lo, hi = (mid, hi) if _overlap(a, b, BUTT_GAP) else (lo, mid)
    _move(a, e, p)
    if hi >= _length(a) - 0.05:
        return None
    _move(a, e, p - d * hi)
    return hi


def _body(lw) -> np.ndarray:
    """A point of the leaf's body: its axis midpoint [m]."""
    return (lw.start + lw.end) / 2


def _side_of(lw, p) -> float:
    """+1 when point p lies left of leaf lw's axis (seen along it), else -1."""
    u = _unit(lw)
    r = np.asarray(p, float) - lw.start
    return 1.0 if float(u[0] * r[1] - u[1] * r[0]) >= 0 else -1.0


def _to_line(a, e: int, b, d: float) -> bool:
    """Move a's end e along a's axis onto the line parallel to b's axis at signed offset d [m]
    (along b's left normal); False when the lines are parallel."""
    x = _intersect(a.start, _unit(a), b.start + d * np.array([-_unit(b)[1], _unit(b)[0]]), _unit(b))
    if x is None:
        return False
    _move(a, e, x)
    return True


def _on_face(a, b) -> bool:
    """An end of a lies on a line parallel to b's face, from the face to 3 BUTT_GAP off it, on
    the side away from b's axis or flush with it (as :func:`separate_oblique` leaves them)."""
    ub = _unit(b)
    m = np.array([-ub[1], ub[0]])
    for p in (a.start, a.end):
        off = abs(float((p - b.start) @ m))
        if b.thickness / 2 - TOL_NODE <= off <= b.thickness / 2 + 3 * BUTT_GAP:
            return True
    return False


def _length(lw) -> float:
    return float(np.linalg.norm(lw.end - lw.start))


def _end_into(a, b, ub: np.ndarray, c: float) -> int | None:
    """The end of a (0 start, 1 end) that runs into b (``ub`` b's unit axis, ``c`` |cos| of
    the angle between them): of the ends within reach of b's strip, the one nearer b's centre
    line; None when a passes b with its middle."""
    m = np.array([-ub[1], ub[0]])
    lb = _length(b)
    ends = []
    for e_, q in ((0, a.start), (1, a.end)):
        along = float((q - b.start) @ ub)
        perp = abs(float((q - b.start) @ m))
        reach = b.thickness / 2 + a.thickness / max(1e-6, (1 - c * c) ** 0.5) + BUTT_GAP
        if -a.thickness - BUTT_GAP <= along <= lb + a.thickness + BUTT_GAP and perp <= reach:
            ends.append((perp, e_))
    return min(ends)[1] if ends else None


def _move(lw, e: int, x: np.ndarray) -> None:
    x = np.asarray(x, float)
    if e == 0:
        ds = float((x - lw.start) @ _unit(lw))
        lw.start = x
        if abs(ds) > 0:
            lw.openings = [(s0 - ds, s1 - ds, *rest) for s0, s1, *rest in lw.openings]
            if lw.top is not None:
                lw.top = (lw.top[0] - ds, lw.top[1])
    else:
        lw.end = x


__all__ = ["rebuild_junctions"]
