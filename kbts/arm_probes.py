"""A brick's place move as geometry (issue 17 §3), for the collision checks of
:mod:`kbts.arm_collision` and :mod:`kbts.station_contacts`: the probes and the numpy cull
before FCL.

What is probed, per brick, at ``SAMPLES`` heights of the place move (the vertical line from
``approach_height`` above the place pose down to it, the last part of every cycle, where the
arm works next to the wall): the arm's configuration there (closed-form batch IK, the stop's
nominal pose), as capsules of radius ``LINK_RADIUS`` along its links O-E, E-G, C-F (the
pantograph) and G-H (the wrist), a capsule ``GRIPPER_RADIUS`` from the roll flange H down to
the top of the held brick, and the held brick itself (a box, ``CLEARANCE`` smaller than the
brick on every side so that its mortar joints with its neighbours are not contacts)
(:class:`_Prober`, which keeps each (pose, brick) it has solved). The cull
(:func:`_may_touch`) is conservative: it only clears what FCL cannot find touching (boxes
grown by ``CULL_EPS``); a :class:`_BoxWorld` keeps its boxes' geometry for it. Site frame [m, rad].

The robot description gives link lengths and masses but no cross-sections, so
``LINK_RADIUS`` is an assumption of this module.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cached_property

import numpy as np

from kbts.collision_shapes import CLEARANCE, _box, _capsule, _prism, _World
from kbts.reach import arm_base_pose, reach_arm

LINK_RADIUS = 0.04  # [m] assumed half thickness of the arm's links (the description gives none)
GRIPPER_RADIUS = 0.05  # [m] the wrist and gripper body above the held brick
DECK_GAP = 0.02  # [m] the vehicle's body ends this far below the arm base
SAMPLES = (0.0, 0.02, 0.06, 0.15)  # [m] heights above the place pose checked (approach 0.15 m)

CULL_EPS = 1e-3  # [m] the cull's boxes grown by this: FCL's contact tolerance is far below
FEW_PAIRS = 24  # (probe, box) pairs up to which the exact test runs in plain floats, not numpy


@dataclass(frozen=True)
class _ProbeShapes:
    """The probes of one place move as plain geometry (site frame [m]) for the cull
    (:func:`_may_touch`): capsules (a, b, radius) and the held brick's boxes (centres, its
    shrunk ``size``, turned by ``yaw`` [rad])."""

    caps: list
    held: list
    size: tuple
    yaw: float

    @cached_property
    def capsule_arrays(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(ends a (3, k), ends b (3, k), radii (k,)) [m] of the capsules (axis-major)."""
        if not self.caps:
            return np.zeros((3, 0)), np.zeros((3, 0)), np.zeros(0)
        return (np.array([a for a, _, _ in self.caps], float).T.copy(),
                np.array([b for _, b, _ in self.caps], float).T.copy(), np.array([r for _, _, r in self.caps], float))

    @cached_property
    def probe_boxes(self) -> tuple[np.ndarray, np.ndarray]:
        """(lo (3, k), hi (3, k)) [m]: each probe's axis-aligned box, the capsules first, then the
        held brick's boxes (their half diagonal's cube)."""
        A, B, r = self.capsule_arrays
        H = np.asarray(self.held, float).reshape(-1, 3).T
        hr = float(np.sqrt(_half(self.size) @ _half(self.size))) if self.held else 0.0
        return (np.concatenate([np.minimum(A, B) - r, H - hr], axis=1),
                np.concatenate([np.maximum(A, B) + r, H + hr], axis=1))

    def bounds(self) -> tuple[np.ndarray, np.ndarray]:
        """(lo, hi) [m]: an axis-aligned box holding every probe."""
        return self._bounds

    @cached_property
    def _bounds(self) -> tuple[np.ndarray, np.ndarray]:
        if not self.caps and not self.held:
            return np.full(3, np.inf), np.full(3, -np.inf)
        lo, hi = self.probe_boxes
        return lo.min(axis=1), hi.max(axis=1)


def _half(size) -> np.ndarray:
    """Half extents [m] of an FCL box made by :func:`_box` of ``size``."""
    return 0.5 * np.array([max(float(v), 1e-4) for v in size])


@dataclass(frozen=True, eq=False)
class _Boxes:
    """Boxes turned about z only, axis-major for the cull: centres ``c`` (3, m), half extents
    ``e`` (3, m), yaws (m,), and each one's cube of its half diagonal plus :data:`CULL_EPS`
    [``lo``, ``hi``] (3, m). Site frame [m, rad]."""

    c: np.ndarray
    e: np.ndarray
    yaw: np.ndarray
    lo: np.ndarray
    hi: np.ndarray

    @staticmethod
    def of(c, e, yaw) -> "_Boxes":
        """From centres ``c`` (m, 3), half extents ``e`` (m, 3) and yaws (m,)."""
        c = np.asarray(c, float).reshape(-1, 3).T.copy()
        e = np.asarray(e, float).reshape(-1, 3).T.copy()
        r = np.sqrt((e * e).sum(axis=0)) + CULL_EPS
        return _Boxes(c, e, np.asarray(yaw, float).reshape(-1), c - r, c + r)

    def __len__(self) -> int:
        return len(self.yaw)

    def first(self, m: int) -> "_Boxes":
        """The first ``m`` boxes (views)."""
        return _Boxes(self.c[:, :m], self.e[:, :m], self.yaw[:m], self.lo[:, :m], self.hi[:, :m])

    def within(self, lo, hi) -> "_Boxes":
        """The boxes whose cube overlaps the axis-aligned box [``lo``, ``hi``] [m] (all that can
        touch anything inside it)."""
        ok = np.ones(len(self), bool)
        for d in range(3):
            ok &= (self.hi[d] >= lo[d]) & (self.lo[d] <= hi[d])
        k = np.flatnonzero(ok)
        return _Boxes(self.c[:, k], self.e[:, k], self.yaw[k], self.lo[:, k], self.hi[:, k])

    @staticmethod
    def join(parts: list) -> "_Boxes":
        return _Boxes(*(np.concatenate([getattr(p, f) for p in parts], axis=-1) for f in ("c", "e", "yaw", "lo", "hi")))


def _capsule_meets_box(a, b, r: float, c, e, yaw: float) -> bool:
    """May the capsule a-b of radius ``r`` touch the box at ``c`` of half extents ``e`` turned by
    ``yaw``? The slab test of the segment against the box grown by ``r`` and :data:`CULL_EPS`
    (conservative). Site frame [m, rad]."""
    cy, sy = math.cos(yaw), math.sin(yaw)
    ax, ay, az = float(a[0] - c[0]), float(a[1] - c[1]), float(a[2] - c[2])
    bx, by, bz = float(b[0] - c[0]), float(b[1] - c[1]), float(b[2] - c[2])
    pa = (cy * ax + sy * ay, -sy * ax + cy * ay, az)
    pb = (cy * bx + sy * by, -sy * bx + cy * by, bz)
    tmin, tmax = 0.0, 1.0
    for d in range(3):
        H = float(e[d]) + r + CULL_EPS
        dd = pb[d] - pa[d]
        if abs(dd) < 1e-12:
            if abs(pa[d]) > H:
                return False
            continue
        t1, t2 = (-H - pa[d]) / dd, (H - pa[d]) / dd
        tmin, tmax = max(tmin, min(t1, t2)), min(tmax, max(t1, t2))
    return tmin <= tmax


def _boxes_meet(h, hc: float, hs: float, dx, dy, dz, ex, ey, ez, cy, sy):
    """The separating-axis test of two boxes turned about z (the held brick's half extents ``h``
    turned to (``hc``, ``hs``); the other's ``ex, ey, ez`` turned to (``cy``, ``sy``); the
    centres ``dx, dy, dz`` apart; numpy arrays), grown by :data:`CULL_EPS`: False where an axis
    separates them."""
    sep = abs(dz) > h[2] + ez + CULL_EPS
    for ux, uy in ((hc, hs), (-hs, hc)):  # the held brick's axes
        rb = ex * abs(ux * cy + uy * sy) + ey * abs(-ux * sy + uy * cy)
        ra = h[0] * abs(ux * hc + uy * hs) + h[1] * abs(-ux * hs + uy * hc)
        sep = sep | (abs(dx * ux + dy * uy) > ra + rb + CULL_EPS)
    for ej, (ux, uy) in ((ex, (cy, sy)), (ey, (-sy, cy))):  # the other box's axes (its radius: e_x, e_y)
        ra = h[0] * abs(ux * hc + uy * hs) + h[1] * abs(-ux * hs + uy * hc)
        sep = sep | (abs(dx * ux + dy * uy) > ra + ej + CULL_EPS)
    return ~sep


def _box_meets_box(h, hc: float, hs: float, dx: float, dy: float, dz: float, ex: float, ey: float, ez: float,
                   cy: float, sy: float) -> bool:
    """:func:`_boxes_meet` for one pair in floats, stopping at the first axis that separates."""
    if abs(dz) > h[2] + ez + CULL_EPS:
        return False
    for ux, uy in ((hc, hs), (-hs, hc)):  # the held brick's axes
        rb = ex * abs(ux * cy + uy * sy) + ey * abs(-ux * sy + uy * cy)
        ra = h[0] * abs(ux * hc + uy * hs) + h[1] * abs(-ux * hs + uy * hc)
        if abs(dx * ux + dy * uy) > ra + rb + CULL_EPS:
            return False
    for ej, ux, uy in ((ex, cy, sy), (ey, -sy, cy)):  # the other box's axes
        ra = h[0] * abs(ux * hc + uy * hs) + h[1] * abs(-ux * hs + uy * hc)
        if abs(dx * ux + dy * uy) > ra + ej + CULL_EPS:
            return False
    return True


def _may_touch(sh: _ProbeShapes, c, e=None, yaw=None) -> bool:
    """False only when none of the probes ``sh`` can touch any of the boxes (:class:`_Boxes`
    ``c``, or centres ``c`` (m, 3), half extents ``e`` (m, 3), yaw ``yaw`` (m,), site frame [m,
    rad]): a conservative and exact-enough cull in numpy before FCL. A box is taken as the cube
    of its half diagonal (plus :data:`CULL_EPS`) and kept only where it overlaps a probe's own
    axis-aligned box; those (probe, box) pairs are then tested: a capsule against the box grown
    by its radius and :data:`CULL_EPS` (slab test), the held brick's box by the separating axes
    of two boxes turned about z. True means: ask FCL."""
    boxes = c if isinstance(c, _Boxes) else _Boxes.of(c, e, yaw)
    if len(boxes) == 0 or (not sh.caps and not sh.held):
        return False
    boxes = boxes.within(*sh.bounds())  # near all the probes first: the pairs' arrays stay small
    if len(boxes) == 0:
        return False
    pi, mi = _probe_box_pairs(sh, boxes)
    if not len(pi):
        return False
    A, B, r = sh.capsule_arrays
    kc = len(r)
    cap = pi < kc
    c, ee, yw = boxes.c, boxes.e, boxes.yaw
    if cap.any():
        ki, bi = pi[cap], mi[cap]
        if len(ki) <= FEW_PAIRS:
            if any(_capsule_meets_box(A[:, p], B[:, p], float(r[p]), c[:, q], ee[:, q], float(yw[q]))
                   for p, q in zip(ki.tolist(), bi.tolist())):
                return True
        elif np.any(_capsules_meet(A, B, r, ki, boxes, bi)):
            return True
    if (~cap).any():
        ki, bi = pi[~cap] - kc, mi[~cap]
        h = _half(sh.size)
        hc, hs = math.cos(sh.yaw), math.sin(sh.yaw)
        Hc = np.asarray(sh.held, float).reshape(-1, 3)
        if len(ki) <= FEW_PAIRS:
            h = tuple(float(v) for v in h)
            for p, q in zip(ki.tolist(), bi.tolist()):
                cq = c[:, q]
                if _box_meets_box(h, hc, hs, float(cq[0] - Hc[p, 0]), float(cq[1] - Hc[p, 1]), float(cq[2] - Hc[p, 2]),
                               float(ee[0, q]), float(ee[1, q]), float(ee[2, q]), math.cos(float(yw[q])),
                               math.sin(float(yw[q]))):
                    return True
        elif np.any(_held_meets(sh, ki, boxes, bi)):
            return True
    return False


def _probe_box_pairs(sh: _ProbeShapes, boxes: "_Boxes") -> tuple[np.ndarray, np.ndarray]:
    """(probe, box) index pairs whose axis-aligned boxes overlap: the probes' own boxes
    (:attr:`_ProbeShapes.probe_boxes`: the capsules first, then the held brick's) against each
    box's cube of its half diagonal plus :data:`CULL_EPS`."""
    plo, phi = sh.probe_boxes
    ov = np.ones((plo.shape[1], len(boxes)), bool)
    for d in range(3):
        ov &= (boxes.hi[d] >= plo[d][:, None]) & (boxes.lo[d] <= phi[d][:, None])
    return np.nonzero(ov)


def _capsules_meet(A, B, r, ki, boxes: "_Boxes", bi) -> np.ndarray:
    """(k,) bool: may capsule ``ki[t]`` (ends ``A``, ``B`` (3, *), radii ``r``) touch box
    ``bi[t]`` of ``boxes``? The slab test of :func:`_capsule_meets_box` over the pairs in
    numpy (conservative). Site frame [m, rad]."""
    c, ee, yw = boxes.c, boxes.e, boxes.yaw
    cy, sy = np.cos(yw[bi]), np.sin(yw[bi])
    a = [A[d, ki] - c[d, bi] for d in range(3)]
    b = [B[d, ki] - c[d, bi] for d in range(3)]
    pa = (cy * a[0] + sy * a[1], -sy * a[0] + cy * a[1], a[2])  # into the boxes' frames
    pb = (cy * b[0] + sy * b[1], -sy * b[0] + cy * b[1], b[2])
    tmin, tmax = np.zeros(len(ki)), np.ones(len(ki))
    inside = np.ones(len(ki), bool)
    for d in range(3):
        H = ee[d, bi] + r[ki] + CULL_EPS
        dd = pb[d] - pa[d]
        flat = np.abs(dd) < 1e-12
        with np.errstate(divide="ignore", invalid="ignore"):
            t1 = np.where(flat, -np.inf, (-H - pa[d]) / np.where(flat, 1.0, dd))
            t2 = np.where(flat, np.inf, (H - pa[d]) / np.where(flat, 1.0, dd))
        inside &= ~flat | (np.abs(pa[d]) <= H)
        tmin = np.maximum(tmin, np.minimum(t1, t2))
        tmax = np.minimum(tmax, np.maximum(t1, t2))
    return inside & (tmin <= tmax)


def _held_meets(sh: "_ProbeShapes", ki, boxes: "_Boxes", bi) -> np.ndarray:
    """(k,) bool: may the held brick's box ``ki[t]`` of ``sh`` touch box ``bi[t]`` of
    ``boxes``? (:func:`_boxes_meet` over the pairs.)"""
    c, ee, yw = boxes.c, boxes.e, boxes.yaw
    Hc = np.asarray(sh.held, float).reshape(-1, 3)
    return _boxes_meet(_half(sh.size), math.cos(sh.yaw), math.sin(sh.yaw), c[0, bi] - Hc[ki, 0], c[1, bi] - Hc[ki, 1],
                       c[2, bi] - Hc[ki, 2], ee[0, bi], ee[1, bi], ee[2, bi], np.cos(yw[bi]), np.sin(yw[bi]))


def _may_touch_each(shapes: list, boxes: "_Boxes", limit) -> np.ndarray:
    """(n,) bool: :func:`_may_touch` of each move's probes ``shapes[a]`` against the first
    ``limit[a]`` boxes of ``boxes`` (the check's stop: what was there before it, then the
    stop's own bricks in laying order), for all the moves at once: the probes' axis-aligned
    boxes against the boxes' cubes (:func:`_overlaps`), then the same pair tests
    (:func:`_capsules_meet`, :func:`_boxes_meet`); as conservative as :func:`_may_touch`."""
    n = len(shapes)
    out = np.zeros(n, bool)
    if n == 0 or len(boxes) == 0:
        return out
    limit = np.asarray(limit, np.int64)
    caps = [sh.capsule_arrays for sh in shapes]
    kc = np.array([c[2].shape[0] for c in caps], np.int64)
    cap_of = np.repeat(np.arange(n), kc)
    if len(cap_of):
        A = np.concatenate([c[0] for c in caps], axis=1)
        B = np.concatenate([c[1] for c in caps], axis=1)
        r = np.concatenate([c[2] for c in caps])
        rows, cols = _overlaps(np.minimum(A, B) - r, np.maximum(A, B) + r, boxes)
        keep = cols < limit[cap_of[rows]]
        rows, cols = rows[keep], cols[keep]
        if len(rows):
            out[cap_of[rows[_capsules_meet(A, B, r, rows, boxes, cols)]]] = True
    held = [np.asarray(sh.held, float).reshape(-1, 3) for sh in shapes]
    held_of = np.repeat(np.arange(n), [len(h) for h in held])
    if len(held_of):
        H = np.concatenate(held, axis=0).T
        half = np.array([_half(sh.size) for sh in shapes], float).T  # (3, moves)
        yaw = np.array([sh.yaw for sh in shapes], float)
        hr = np.sqrt((half * half).sum(axis=0))[held_of]
        rows, cols = _overlaps(H - hr, H + hr, boxes)
        keep = cols < limit[held_of[rows]]
        rows, cols = rows[keep], cols[keep]
        if len(rows):
            a = held_of[rows]
            c, ee, yw = boxes.c, boxes.e, boxes.yaw
            meet = _boxes_meet(half[:, a], np.cos(yaw[a]), np.sin(yaw[a]), c[0, cols] - H[0, rows],
                               c[1, cols] - H[1, rows], c[2, cols] - H[2, rows], ee[0, cols], ee[1, cols],
                               ee[2, cols], np.cos(yw[cols]), np.sin(yw[cols]))
            out[a[meet]] = True
    return out


OVERLAP_CHUNK = 2048  # probes per block of the cull's (probe, box) overlap matrix


def _overlaps(lo: np.ndarray, hi: np.ndarray, boxes: "_Boxes") -> tuple[np.ndarray, np.ndarray]:
    """(probe, box) index pairs whose axis-aligned boxes overlap: probes' [``lo``, ``hi``] (3, k)
    against each box's cube [``boxes.lo``, ``boxes.hi``], in blocks of ``OVERLAP_CHUNK`` probes."""
    rows, cols = [], []
    for s0 in range(0, lo.shape[1], OVERLAP_CHUNK):
        s1 = min(lo.shape[1], s0 + OVERLAP_CHUNK)
        # only the boxes that overlap the block's own bounding box can overlap one of its probes
        near = np.ones(len(boxes), bool)
        for d in range(3):
            near &= (boxes.hi[d] >= np.fmin.reduce(lo[d, s0:s1])) & (boxes.lo[d] <= np.fmax.reduce(hi[d, s0:s1]))
        near = np.flatnonzero(near)
        ov = np.ones((s1 - s0, len(near)), bool)
        for d in range(3):
            ov &= (boxes.hi[d, near] >= lo[d, s0:s1, None]) & (boxes.lo[d, near] <= hi[d, s0:s1, None])
        r_, c_ = np.nonzero(ov)
        rows.append(r_ + s0)
        cols.append(near[c_])
    if not rows:
        return np.zeros(0, np.int64), np.zeros(0, np.int64)
    return np.concatenate(rows), np.concatenate(cols)


class _BoxWorld(_World):
    """A :class:`_World` of boxes turned about z only (bricks, lintels, the vehicle, pallets, the
    applicator) that also keeps their geometry for the cull (:class:`_Boxes`), so that a place
    move's probes are culled against it (:func:`_may_touch`) before any FCL object is made for
    them (:meth:`_Prober.first_hit_at`): a world the cull clears cannot be touched."""

    def __init__(self) -> None:
        super().__init__()
        # the boxes' cull geometry as :class:`_Boxes` columns (centre, half extents, yaw, cube
        # lo, hi [m, rad]), in buffers grown by doubling: a box added is one column written,
        # not every box made again (the check adds each brick after its move)
        self._n = 0
        self._buf = (np.zeros((3, 16)), np.zeros((3, 16)), np.zeros(16), np.zeros((3, 16)), np.zeros((3, 16)))

    def add_box(self, size, center, yaw: float, name: str) -> None:
        """A box of ``size`` [m] at ``center`` [m] turned by ``yaw`` [rad] (:func:`_box`)."""
        super().add_box(size, center, yaw, name)
        self._cull(size, center, yaw)

    def add_shape(self, obj, geom, size, center, yaw: float, name: str) -> None:
        """An FCL object (e.g. a skew-cut piece's prism, :meth:`_Prober.brick_box`) that lies
        inside the box ``size`` at ``center`` turned by ``yaw``, which the cull takes for it."""
        _World.add(self, obj, geom, name)
        self._cull(size, center, yaw)

    def _cull(self, size, center, yaw: float) -> None:
        one = _Boxes.of(np.asarray(center, float), _half(size), float(yaw))  # (the same arithmetic per box)
        if self._n == len(self._buf[2]):  # full: twice the room (views handed out keep the old buffers)
            self._buf = tuple(np.concatenate([b, np.zeros_like(b)], axis=-1) for b in self._buf)
        for b, v in zip(self._buf, (one.c, one.e, one.yaw, one.lo, one.hi)):
            b[..., self._n] = v[..., 0]
        self._n += 1

    def add(self, obj, geom, name: str) -> None:
        raise TypeError("a _BoxWorld holds boxes whose geometry it knows: use add_box")

    def boxes(self) -> _Boxes:
        """Its boxes for the cull (views of the first boxes of its buffers: a box added later
        does not change a set handed out before)."""
        n = self._n
        c, e, yaw, lo, hi = self._buf
        return _Boxes(c[:, :n], e[:, :n], yaw[:n], lo[:, :n], hi[:, :n])

    def may_touch(self, shapes: "_ProbeShapes") -> bool:
        """False only when no probe of ``shapes`` can touch a box of this world (:func:`_may_touch`)."""
        return self._n > 0 and _may_touch(shapes, self.boxes())


class _Prober:
    """The place move of one brick from one stop as FCL probes (module docstring)."""

    def __init__(self, plan, layout, robot) -> None:
        self.b = layout.bricks
        self.arm, self.platform = robot.arm, robot.platform
        self.iarm = reach_arm(self.arm, self.platform)
        self.deck_z = float(self.platform.arm_base[2]) - DECK_GAP
        self.wall_yaw = {w.id: float(w.yaw) for w in plan.walls}
        self._cache: dict = {}
        self._boxes: dict = {}  # brick -> its FCL box (object, geometry): bricks never move
        from kbts.skew import is_cut

        self._skew = is_cut(getattr(self.b, "cut", None), len(self.b))  # pieces cut on the skew
        self._arrays = None  # (centres (n, 3), half extents (n, 3), yaws (n,)) of every brick's box

    def size(self, i: int) -> tuple[float, float, float]:
        b = self.b
        return (float(b.along[i]) - 2 * CLEARANCE, float(b.across[i]) - 2 * CLEARANCE,
                float(b.height[i]) - 2 * CLEARANCE)

    def brick_geometry(self, i: int) -> tuple:
        """(size, centre, yaw) [m, rad] of brick i's box (``CLEARANCE`` smaller)."""
        b = self.b
        return self.size(i), (b.x[i], b.y[i], b.z[i]), self.wall_yaw[str(b.wall[i])]

    def brick_box(self, i: int):
        """Brick i's FCL box (object, geometry), made once and shared by the worlds of every
        probe (the collision repair probes the same built bricks thousands of times)."""
        got = self._boxes.get(i)
        if got is None:
            if self._skew[i]:  # its real outline: the box would overlap the piece it was cut against
                z = float(self.b.z[i])
                h = float(self.b.height[i]) / 2 - CLEARANCE
                got = _prism(self.skew_outline(i), z - h, z + h)
            else:
                got = _box(*self.brick_geometry(i))
            self._boxes[i] = got
        return got

    def skew_outline(self, i: int) -> np.ndarray:
        """(m, 2) the plan outline [m] of skew-cut brick i, ``CLEARANCE`` inside its cut faces."""
        import shapely

        from kbts.skew import outlines

        poly = shapely.Polygon(outlines(self.b, [i])[0]).buffer(-CLEARANCE, join_style="mitre")
        return np.asarray(poly.exterior.coords[:-1], float)

    def brick_arrays(self, idx: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(centres (k, 3), half extents (k, 3) as :func:`_half` of :meth:`size`, yaws (k,)) of
        the boxes of bricks ``idx`` [m, rad]."""
        if self._arrays is None:
            b = self.b
            size = np.c_[b.along, b.across, b.height] - 2 * CLEARANCE
            yaw = np.array([self.wall_yaw[str(w)] for w in b.wall], float)
            self._arrays = (np.c_[b.x, b.y, b.z].astype(float), 0.5 * np.maximum(size, 1e-4), yaw)
        c, e, yaw = self._arrays
        return c[idx], e[idx], yaw[idx]

    def vehicle_geometry(self, pose) -> tuple:
        """(size, centre, yaw) [m, rad] of the vehicle's body at ``pose`` (x, y, yaw)."""
        floor = float(getattr(self.platform, "floor_z", 0.0))  # the vehicle stands on its floor
        return ((self.platform.length, self.platform.width, self.deck_z), (pose[0], pose[1], floor + self.deck_z / 2),
                pose[2])

    def vehicle(self, pose) -> tuple:
        return _box(*self.vehicle_geometry(pose))

    def geometry(self, pose, i: int) -> tuple[list, _ProbeShapes, int, list]:
        """(probes as (kind, parameters, part, height [m]), the same as :class:`_ProbeShapes`,
        samples, (lo, hi) [m] of the probes' points) of brick i's place move from the vehicle
        pose (x, y, yaw); solved once per (pose, brick) and kept (the site planner checks a
        plan's moves again after a repair, most from the same stops)."""
        key = (tuple(float(v) for v in pose), int(i))
        got = self._cache.get(key)
        if got is None:
            self.solve(pose, [i])
            got = self._cache[key]
        return got

    def solve(self, pose, bricks) -> None:
        """Solve and keep (:meth:`geometry`) the place moves of ``bricks`` (layout indices) from
        the vehicle pose (x, y, yaw) not solved yet: one batch IK and one batch of linkage
        points for them all."""
        p = tuple(float(v) for v in pose)
        idx = np.array(list(dict.fromkeys(int(i) for i in bricks if (p, int(i)) not in self._cache)), int)
        if not len(idx):
            return
        b, arm = self.b, self.arm
        base = arm_base_pose(self.platform, np.array([pose], float))[0]
        c, s = math.cos(base[3]), math.sin(base[3])
        rot = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
        dx, dy = b.x[idx] - base[0], b.y[idx] - base[1]
        lx, ly = c * dx + s * dy, -s * dx + c * dy
        lz = b.z[idx] - base[2]
        lyaw = [arm.brick_yaw_for(float(x), float(y), float(w - base[3])) for x, y, w in zip(lx, ly, b.yaw[idx])]
        ns = len(SAMPLES)
        X = np.array([[x, y, z + h, w] for x, y, z, w in zip(lx, ly, lz, lyaw) for h in SAMPLES], float)
        q, ok = self.iarm.inverse_batch(arm.brick_tool_pose_batch(X))
        good = np.flatnonzero(ok)
        pts = {k: v @ rot.T + base[:3] for k, v in arm.linkage_points_batch(q[good]).items()}
        row = dict(zip(good.tolist(), range(len(good))))
        # the probes' points (all but D) of every solved sample: their lo and hi at once
        allp = np.stack([v for k, v in pts.items() if k != "D"])  # (points, samples, 3)
        pmin, pmax = allp.min(axis=0), allp.max(axis=0)
        pO, pC, pE, pF, pG, pH, pP = (pts[k] for k in "OCEFGHP")
        for n_i, i in enumerate(idx.tolist()):
            size = self.size(i)
            yaw = self.wall_yaw[str(b.wall[i])]
            items: list = []
            n = 0
            caps: list = []  # (a, b, radius) of the capsule probes, site frame [m] (the cull, _may_touch)
            heldc: list = []  # centres of the held brick's boxes [m]
            extent = [np.array([b.x[i], b.y[i], b.z[i]], float)] * 2  # (lo, hi) [m] of the probes' points
            lift = np.array([0.0, 0.0, size[2] / 2 + CLEARANCE + GRIPPER_RADIUS])
            for k_h, h in enumerate(SAMPLES):
                r_ = row.get(n_i * ns + k_h)
                if r_ is None:
                    continue
                n += 1
                extent = [np.minimum(extent[0], pmin[r_]), np.maximum(extent[1], pmax[r_])]
                wO, wC, wE, wF, wG, wH = pO[r_], pC[r_], pE[r_], pF[r_], pG[r_], pH[r_]
                top = pP[r_] + lift
                centre = (float(b.x[i]), float(b.y[i]), float(b.z[i] + h))
                for a_, b_, r, part in ((wO, wE, LINK_RADIUS, "link O-E"), (wE, wG, LINK_RADIUS, "link E-G"),
                                        (wC, wF, LINK_RADIUS, "link C-F"), (wG, wH, LINK_RADIUS, "wrist"),
                                        (wH, top, GRIPPER_RADIUS, "gripper")):
                    items.append(("capsule", (a_, b_, r), part, float(h)))
                    caps.append((a_, b_, r))
                if self._skew[i]:  # the held piece as cut (it lands in its outline)
                    hz = size[2] / 2
                    items.append(("prism", (self.skew_outline(i), centre[2] - hz, centre[2] + hz), "held brick",
                                  float(h)))
                else:
                    items.append(("box", (size, centre, yaw), "held brick", float(h)))
                heldc.append(centre)
            self._cache[(p, i)] = (items, _ProbeShapes(caps, heldc, size, yaw), n, extent)

    def probes(self, pose, i: int) -> tuple["_World", dict, int]:
        """(probes, geometry id -> (part, height [m]), samples) of brick i's place move from
        the vehicle pose (x, y, yaw)."""
        items, self.shapes, n, self.extent = self.geometry(pose, i)
        return self.fcl_probes(items) + (n,)

    @staticmethod
    def fcl_probe(item) -> tuple:
        """(FCL object, its geometry) of one probe ``item`` (kind, parameters, part, height)."""
        kind = item[0]
        return _capsule(*item[1]) if kind == "capsule" else _prism(*item[1]) if kind == "prism" else _box(*item[1])

    @staticmethod
    def fcl_probes(items) -> tuple["_World", dict]:
        """The FCL world of probes ``items`` (:meth:`geometry`) and geometry id -> (part, height)."""
        probes = _World()
        part_of: dict[int, tuple[str, float]] = {}
        for item in items:
            obj, geom = _Prober.fcl_probe(item)
            part, h = item[2], item[3]
            probes.add(obj, geom, part)
            part_of[id(geom)] = (part, h)
        return probes, part_of

    def first_hit_at(self, pose, i: int, worlds) -> tuple[tuple[str, float] | None, int]:
        """(:meth:`first_hit` of brick i's place move from ``pose`` against ``worlds``, samples);
        no FCL probes are made when every world is empty or, for a :class:`_BoxWorld`, cleared
        by the cull (nothing to touch)."""
        items, self.shapes, n, self.extent = self.geometry(pose, i)
        # a world of known boxes the cull clears cannot be touched: left out (first_hit
        # reports the first contact in the order of ``worlds``, so the answer is the same)
        live = [w for w in worlds if w.keep and (not isinstance(w, _BoxWorld) or w.may_touch(self.shapes))]
        if not live:
            return None, n
        probes, part_of = self.fcl_probes(items)
        return self.first_hit(probes, part_of, live), n

    @staticmethod
    def first_hit(probes: "_World", part_of: dict, worlds) -> tuple[str, float] | None:
        """(what touches what, height [m]) of the first contact with any of ``worlds``, or None."""
        for world in worlds:
            for g_probe, g_world in probes.hits(world, limit=8):
                part, h = part_of[g_probe]
                what = world.names[g_world]
                if part == "link O-E" and what == "vehicle":  # the column stands on the deck
                    continue
                return f"{part} touches {what}", h
        return None
