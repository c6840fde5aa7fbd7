"""Independent checks of a layout's physical rules (used by the property and golden tests).

They recompute everything from the output columns (site-frame boxes), not from the engine's
internals, by brute force over small layouts. Walls in the checked plans are axis-aligned or
checked in their own frame.
"""
from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from kbts.catalog import Catalog
from kbts.layout import layout_plan
from kbts.masonry_checks import PLAN_NOTICES
from kbts.sequence import check_order
from kbts.spec import check_plan, parse_plan

TOL_GEOM = 1e-6  # 1 um: slack for float geometry [m]
TOL_AREA = 1e-9  # [m^2]
TOL_OPENING = 5e-3  # masonry-gauge rule: a sill course or a lintel may end this far into an opening [m]
TOL_WARN = 1e-3  # past this the layout warns that the opening is built off its drawing [m]
DATA = Path(__file__).resolve().parents[2] / "data"
_CATALOG = None


def catalog() -> Catalog:
    global _CATALOG
    if _CATALOG is None:
        _CATALOG = Catalog.from_seed()
    return _CATALOG


def lay(doc: dict):
    plan = parse_plan(doc)
    check_plan(plan, catalog())
    return plan, layout_plan(plan, catalog())


def load_example(name: str) -> dict:
    return json.loads((DATA / "walls" / name).read_text())


def boxes(layout):
    """Site-frame axis-aligned boxes (x0, x1, y0, y1, z0, z1) of bricks; walls must be axis-aligned."""
    t = layout.bricks
    c, s = np.abs(np.cos(t.yaw)), np.abs(np.sin(t.yaw))
    assert np.all(np.minimum(c, s) < 1e-9), "box checks need axis-aligned bricks"
    # a brick's own x axis is its long side along yaw; for headers yaw is turned by 90 degrees
    ex = np.where(t.header, t.across, t.along)  # extent along the brick's yaw direction
    ey = np.where(t.header, t.along, t.across)
    hx = np.where(c > 0.5, ex, ey) / 2
    hy = np.where(c > 0.5, ey, ex) / 2
    return np.stack([t.x - hx, t.x + hx, t.y - hy, t.y + hy, t.z - t.height / 2, t.z + t.height / 2], axis=1)


def lintel_boxes(layout):
    out = []
    for lt in layout.lintels:
        c = abs(np.cos(lt.yaw))
        hx = (lt.length if c > 0.5 else lt.width) / 2
        hy = (lt.width if c > 0.5 else lt.length) / 2
        out.append([lt.x - hx, lt.x + hx, lt.y - hy, lt.y + hy, lt.z - lt.height / 2, lt.z + lt.height / 2])
    return np.array(out).reshape(-1, 6)


def _overlap(a, b):
    """Pairwise overlap lengths along x, y, z of boxes a (n,6) and b (m,6): (n,m,3)."""
    lo = np.maximum(a[:, None, 0::2], b[None, :, 0::2])
    hi = np.minimum(a[:, None, 1::2], b[None, :, 1::2])
    return hi - lo


def check_no_overlap(plan, layout) -> None:
    """No two bricks (or brick and lintel) overlap; in a course, bricks keep a joint apart."""
    B = boxes(layout)
    L = lintel_boxes(layout)
    gap = min(min(w.head_joint - w.head_joint_tolerance for w in plan.walls), min(w.bed_joint for w in plan.walls))
    half = max(gap / 2 - TOL_GEOM, 0.0)
    inflated = B.copy()
    inflated[:, [0, 2, 4]] -= half
    inflated[:, [1, 3, 5]] += half
    for z in np.unique(np.round(B[:, 4], 6)):
        sel = np.flatnonzero(np.abs(B[:, 4] - z) < 1e-6)
        ov = _overlap(inflated[sel], inflated[sel])
        hit = np.all(ov > TOL_GEOM, axis=2)
        np.fill_diagonal(hit, False)
        if hit.any():
            i, j = np.argwhere(hit)[0]
            raise AssertionError(f"bricks {layout.bricks.id[sel[i]]} and {layout.bricks.id[sel[j]]} overlap "
                                 f"(or are closer than a joint): {ov[i, j]}")
    if len(L):
        ov = _overlap(B, L)
        hit = np.all(ov > TOL_GEOM, axis=2)
        assert not hit.any(), f"brick {layout.bricks.id[np.argwhere(hit)[0][0]]} overlaps a lintel"
        ovl = _overlap(L, L)
        hl = np.all(ovl > TOL_GEOM, axis=2)
        np.fill_diagonal(hl, False)
        assert not hl.any(), "two lintels overlap"


def opening_boxes(plan):
    out = []
    for w in plan.walls:
        a = np.array(w.start)
        u = np.array(w.direction)
        n = np.array([-u[1], u[0]])
        for o in w.openings:
            p0 = a + u * o.offset
            p1 = a + u * (o.offset + o.width)
            pts = np.array([p0 + n * w.thickness / 2, p0 - n * w.thickness / 2, p1 + n * w.thickness / 2,
                            p1 - n * w.thickness / 2])
            out.append((w.id, o.id, [pts[:, 0].min(), pts[:, 0].max(), pts[:, 1].min(), pts[:, 1].max(),
                                     w.base_z + o.sill, w.base_z + o.head]))
    return out


def check_no_intrusion(plan, layout) -> None:
    """Nothing in an opening. Where no bed joint in the gauge range brings a sill or head onto a
    course line, the masonry-gauge rule lets the course under the opening end up to
    ``TOL_OPENING`` above the drawn sill, or the lintel start up to that below the drawn head,
    and reports the opening as built (``masonry.openings``, and a warning past 1 mm): checked
    here are that bound, that warning, and that nothing enters the opening as built."""
    B = boxes(layout)
    L = lintel_boxes(layout)
    built = {(o["wall"], o["opening"]): o for o in layout.masonry["openings"]}
    base = {w.id: w.base_z for w in plan.walls}
    for wid, oid, box in opening_boxes(plan):
        o = built[(wid, oid)]
        into_sill = o["built_sill"] - o["sill"]  # > 0: the course below ends inside the opening [m]
        into_head = o["head"] - o["built_head"]  # > 0: the lintel starts inside the opening [m]
        for name, d in (("sill", into_sill), ("head", into_head)):
            assert d <= TOL_OPENING + TOL_GEOM, f"opening {oid} of wall {wid} is built {d * 1e3:.1f} mm into its {name}"
            if d > TOL_WARN + TOL_GEOM:
                assert any(f"opening {oid!r} of wall {wid!r} is built" in m for m in layout.warnings), \
                    f"opening {oid} of wall {wid} is built {d * 1e3:.1f} mm into its {name} with no warning"
        box = list(box)
        box[4] = base[wid] + max(o["sill"], o["built_sill"])
        box[5] = base[wid] + min(o["head"], o["built_head"])
        ob = np.array([box])
        for what, X in (("brick", B), ("lintel", L)):
            if not len(X):
                continue
            ov = _overlap(X, ob)[:, 0, :]
            hit = np.all(ov > TOL_GEOM, axis=1)
            assert not hit.any(), f"a {what} intrudes into opening {oid} of wall {wid}"


def check_supported(plan, layout, min_fraction: float = 0.5, warned: bool = False) -> None:
    """Every brick above course 1 rests on bricks or lintels over >= min_fraction of its bed
    (brute force over the site-frame boxes, independent of the engine's support lists), and the
    build order puts every support first. ``warned``: a brick on less is accepted only where the
    layout's warning counts it (geometry that cannot be bonded, said to the user)."""
    B = boxes(layout)
    L = lintel_boxes(layout)
    t = layout.bricks
    tops = np.concatenate((B[:, 5], L[:, 5])) if len(L) else B[:, 5]
    allb = np.concatenate((B, L)) if len(L) else B
    weak: list[str] = []
    for z in np.unique(np.round(B[:, 4], 6)):
        sel = np.flatnonzero((np.abs(B[:, 4] - z) < 1e-6) & (t.course > 1))
        if not len(sel):
            continue
        below = np.flatnonzero((tops <= z + TOL_GEOM) & (tops >= z - 0.05))
        ov = _overlap(B[sel], allb[below])
        area = np.where((ov[..., 0] > 0) & (ov[..., 1] > 0), ov[..., 0] * ov[..., 1], 0.0).sum(axis=1)
        own = (B[sel, 1] - B[sel, 0]) * (B[sel, 3] - B[sel, 2])
        frac = area / own
        weak.extend(t.id[sel[frac < min_fraction - 1e-9]])
        worst = int(np.argmin(frac))
        assert warned or frac[worst] >= min_fraction - 1e-9, \
            f"brick {t.id[sel[worst]]} rests on only {frac[worst]:.2f} of its bed"
    if weak:
        said = [w for w in layout.warnings if w.startswith(f"{len(weak)} bricks rest on less than half of their bed")]
        assert said, f"bricks {weak[:5]} rest on less than half of their bed, unwarned"
    assert check_order(t, layout.lintels) == []
    # the engine's own support lists agree with the geometry
    low = t.support_fraction[t.course > 1] < min_fraction - 1e-9
    assert not low.any() or (warned and low.sum() == len(weak))
    counts = np.diff(t.support_ptr)
    assert np.all(counts[t.course > 1] >= 1)
    assert np.all(counts[t.course == 1] == 0)


def wall_envelope_ext(plan):
    """How far (along the wall, [m]) each wall end may hold masonry beyond its end point:
    half the thickest other wall meeting it there (corner, T, continuation toothing: a brick)."""
    ext = {}
    for i, w in enumerate(plan.walls):
        e = [0.0, 0.0]
        for k, p in enumerate((np.array(w.start), np.array(w.end))):
            for j, v in enumerate(plan.walls):
                if j == i:
                    continue
                a, b = np.array(v.start), np.array(v.end)
                d = b - a
                s = np.clip((p - a) @ d / (d @ d), 0, 1)
                if np.linalg.norm(a + s * d - p) < 1e-3:
                    u_w, u_v = np.array(w.direction), np.array(v.direction)
                    collinear = abs(u_w @ u_v) > 0.99
                    e[k] = max(e[k], v.thickness / 2 if not collinear else 0.3)
        ext[w.id] = e
    return ext


def check_envelope(plan, layout) -> None:
    t = layout.bricks
    ext = wall_envelope_ext(plan)
    built = layout.built_height
    for w in plan.walls:
        sel = np.flatnonzero(t.wall == w.id)
        if not len(sel):
            continue
        a = np.array(w.start)
        u = np.array(w.direction)
        n = np.array([-u[1], u[0]])
        # brick corners in the wall's frame
        c, s = np.cos(t.yaw[sel]), np.sin(t.yaw[sel])
        ex = np.where(t.header[sel], t.across[sel], t.along[sel]) / 2
        ey = np.where(t.header[sel], t.along[sel], t.across[sel]) / 2
        for sx, sy in ((1, 1), (1, -1), (-1, 1), (-1, -1)):
            px = t.x[sel] + sx * ex * c - sy * ey * s
            py = t.y[sel] + sx * ex * s + sy * ey * c
            al = (px - a[0]) * u[0] + (py - a[1]) * u[1]
            ac = (px - a[0]) * n[0] + (py - a[1]) * n[1]
            assert np.all(al >= -ext[w.id][0] - TOL_GEOM), f"a brick of {w.id} sticks out before its start"
            assert np.all(al <= w.length + ext[w.id][1] + TOL_GEOM), f"a brick of {w.id} sticks out past its end"
            assert np.all(np.abs(ac) <= w.thickness / 2 + TOL_GEOM), f"a brick of {w.id} sticks out of its face"
        assert np.all(t.z[sel] - t.height[sel] / 2 >= w.base_z - TOL_GEOM)
        assert np.all(t.z[sel] + t.height[sel] / 2 <= w.base_z + built[w.id] + TOL_GEOM)
        brick = catalog().brick(w.brick)
        assert abs(built[w.id] - w.height) <= (brick.height + w.bed_joint) / 2 + TOL_GEOM


def perpends(layout, run: int, course: int, head_joint: float, tol: float) -> np.ndarray:
    """Centres of the head joints between neighbouring bricks of one course of a run, in the run's
    frame [m] (a joint: two bricks of the same leaf a head joint apart)."""
    t = layout.bricks
    sel = np.flatnonzero((t.run == run) & (t.course == course))
    out = []
    oc = np.round((t.o0[sel] + t.o1[sel]) / 2, 5)
    for leaf in np.unique(oc):
        idx = sel[oc == leaf]
        idx = idx[np.argsort(t.s0[idx])]
        gaps = t.s0[idx][1:] - t.s1[idx][:-1]
        joint = (gaps > head_joint - tol - TOL_GEOM) & (gaps < head_joint + tol + TOL_GEOM)
        out.append(((t.s0[idx][1:] + t.s1[idx][:-1]) / 2)[joint])
    return np.sort(np.concatenate(out)) if out else np.empty(0)


EN_LAP = 0.040  # EN 1996-1-1 8.1.4 for bricks up to 100 mm high: max(0.4 h, 40 mm) [m]


def relaxed_walls(layout, kept: str = "the EN 1996-1-1 lap") -> set[str]:
    """Walls where the layout says it kept only ``kept`` (the EN 1996-1-1 lap, or "no lap"),
    not a quarter brick."""
    return {w.split("'")[1] for w in layout.warnings if "perpends less than a quarter brick apart" in w
            and f"and {kept})" in w}


def check_perpends(plan, layout, lap_fraction: float = 0.25) -> None:
    """Perpends of consecutive courses of a wall are at least a quarter brick apart, or, in a wall
    whose warnings say the quarter brick could not be kept (issue 15: reveals and lintel ends are
    lapped too), at least the EN 1996-1-1 lap."""
    t = layout.bricks
    relaxed = relaxed_walls(layout)
    mj: dict[int, np.ndarray] = {}  # run -> movement joints' centres along it [m]
    for m in layout.masonry.get("movement_joints", []):
        if m.get("laid", True):
            mj[int(m["run"])] = np.concatenate((mj.get(int(m["run"]), np.empty(0)), np.asarray(m["at"], float)))
    for r in np.unique(t.run):
        w = plan.walls[int(t.wall_index[t.run == r][0])]
        if w.bond == "stack":
            continue
        brick = catalog().brick(w.brick)
        q = lap_fraction * brick.length
        if set(t.wall[t.run == r].tolist()) & (relaxed | relaxed_walls(layout, "no lap")):
            continue  # the layout says it could not keep a quarter brick: check_en_laps_warned checks the EN lap
        courses = np.unique(t.course[t.run == r])
        prev = None
        for k in courses:
            cur = perpends(layout, int(r), int(k), w.head_joint, w.head_joint_tolerance)
            if len(mj.get(int(r), ())):  # a movement joint runs straight through every course by design
                near = np.abs(cur[:, None] - mj[int(r)][None, :]) <= w.head_joint / 2 + TOL_GEOM
                cur = cur[~near.any(axis=1)]
            if prev is not None and len(prev) and len(cur):
                i = np.clip(np.searchsorted(prev, cur), 1, len(prev)) - 1
                d = np.minimum(np.abs(cur - prev[i]), np.abs(cur - prev[np.minimum(i + 1, len(prev) - 1)]))
                assert d.min() >= q - 1e-6, (
                    f"wall {w.id}: perpends of courses {k - 1} and {k} only {d.min() * 1e3:.1f} mm apart "
                    f"near {cur[np.argmin(d)]:.3f} m")
            prev = cur


def check_cuts(plan, layout) -> None:
    """No piece shorter than the minimum cut: a stretcher piece at least ``min_cut_fraction`` of
    the length, a header piece at least a queen closer for the widest head joint the wall may
    take (nominal + tolerance: a course fitted to its length may widen its joints, and its
    closers are (width - joint) / 2); brick ids unique."""
    t = layout.bricks
    for w in plan.walls:
        b = catalog().brick(w.brick)
        sel = (t.wall == w.id) & ~t.header
        assert np.all(t.along[sel] >= b.min_cut_fraction * b.length - 1e-6), f"a cut in {w.id} is too short"
        assert np.all(t.along[sel] <= b.length + 1e-6)
        hs = (t.wall == w.id) & t.header
        assert np.all(t.along[hs] <= b.width + 1e-6)
        closer = (b.width - w.head_joint - w.head_joint_tolerance) / 2
        assert np.all(t.along[hs] >= min(b.min_cut_fraction * b.length, closer) - 1e-6), \
            f"a header piece in {w.id} is under a queen closer: {np.min(t.along[hs]) * 1e3:.1f} mm"
    assert len(set(t.id.tolist())) == len(t), "brick ids are not unique"


def check_en_laps_warned(plan, layout) -> None:
    """Every wall with a perpend lapping the course below by less than the EN 1996-1-1 minimum
    (max(0.4 h, 40 mm)) has a warning that names it with the figure."""
    from kbts.laps import measure_laps

    t = layout.bricks
    if not len(t):
        return
    skip = [(m["run"], a - m["width"] / 2, a + m["width"] / 2) for m in layout.masonry.get("movement_joints", [])
            if m.get("laid") for a in m["at"]]  # a movement joint is a straight joint by design
    rep = measure_laps(t, layout.lintels, max(w.head_joint for w in plan.walls), skip)
    for r in np.unique(rep.run):
        w = plan.walls[int(t.wall_index[t.run == r][0])]
        if w.bond == "stack":
            continue
        brick = catalog().brick(w.brick)
        need = max(0.4 * brick.height, EN_LAP)
        low = rep.lap[rep.run == r] < need - 1e-6
        if np.any(low):
            walls = set(t.wall[t.run == r].tolist())
            said = [x for x in layout.warnings if "lap the course below by less than" in x
                    and any(f"wall {v!r}" in x for v in walls) and " mm, in course " in x]
            assert said, f"run {r}: lap {rep.lap[rep.run == r].min() * 1e3:.1f} mm without a warning"


def check_trade(plan, layout) -> None:
    """The trade's rules a header-bond or set-out wall keeps (issue 15): no overlaps, nothing in
    an opening, supports (a short one warned), no piece under the minimum cut, every lap under
    EN 1996-1-1 8.1.4 warned with its figure."""
    check_no_overlap(plan, layout)
    check_no_intrusion(plan, layout)
    check_supported(plan, layout, warned=True)
    check_cuts(plan, layout)
    check_en_laps_warned(plan, layout)


def check_all(plan, layout) -> None:
    check_no_overlap(plan, layout)
    check_no_intrusion(plan, layout)
    check_supported(plan, layout)
    check_envelope(plan, layout)
    check_perpends(plan, layout)
    check_cuts(plan, layout)
    # gauge reports (an opening's built sill or head off the drawn one), movement-joint positions
    # and slender free-standing walls are about the plan, not rules the layout broke (issue 15)
    # laps under the EN 1996-1-1 minimum may be left where the geometry allows no better, but
    # each such wall is warned with the figure (issue 15)
    check_en_laps_warned(plan, layout)
    broken = [w for w in layout.warnings if not w.startswith(PLAN_NOTICES)
              and "perpends less than a quarter brick apart" not in w and "lap the course below by less than" not in w]
    assert not broken, broken
