"""The arm against what is built (issue 17 §3): every brick's place move checked with FCL
against the masonry laid before it, the lintels set by then, the pallets on site and the
vehicle itself.

What is checked, per brick, at ``SAMPLES`` heights of the place move (the vertical line from
``approach_height`` above the place pose down to it, the last part of every cycle, where the
arm works next to the wall): the arm's configuration there (closed-form batch IK, the stop's
nominal pose), as capsules of radius ``LINK_RADIUS`` along its links O-E, E-G, C-F (the
pantograph) and G-H (the wrist), a capsule ``GRIPPER_RADIUS`` from the roll flange H down to
the top of the held brick, and the held brick itself (a box, ``CLEARANCE`` smaller than the
brick on every side so that its mortar joints with its neighbours are not contacts). Against:
every brick laid before it (boxes ``CLEARANCE`` smaller), the lintels set at earlier stops, the
pallets on site at the stop (deck and full stack) and the vehicle's body (its footprint up to
``DECK_GAP`` below the arm base). Frames: site frame [m, rad].

The mortar applicator's body (issue 18, :mod:`kbts.applicator_body`): a box (the description's
``mortar_applicator.body``) under the held brick's bed at mid-pass on the
station's mount (:func:`kbts.program.station_work`), checked against the place moves' probes
(:func:`check_place_moves`, "touches applicator") and against the masonry of the whole plan
(:func:`applicator_hits`: a mount whose body meets a wall is never chosen,
:func:`kbts.applicator.choose_mount`).

Not checked (say so, do not pretend): the joint-space transfers between pallet, mortar
applicator and the place approach (``motion.pickplace`` plans them as PTP moves), and the
exact link shapes: the robot description gives link lengths and masses but no cross-sections,
so ``LINK_RADIUS`` is an assumption of this module.
"""
from __future__ import annotations

import logging
import math
from dataclasses import dataclass

import numpy as np

from kbts.applicator_body import (APPLICATOR_GAP, APPLICATOR_SIZE, applicator_box,  # noqa: F401 (re-exported)
                                  applicator_geometry, applicator_hits)
from kbts.collision_shapes import CLEARANCE, _box, _capsule, _lintel_box, _lintel_geometry, _World  # noqa: F401
from kbts.reach import arm_base_pose, reach_arm

log = logging.getLogger(__name__)

LINK_RADIUS = 0.04  # [m] assumed half thickness of the arm's links (the description gives none)
GRIPPER_RADIUS = 0.05  # [m] the wrist and gripper body above the held brick
DECK_GAP = 0.02  # [m] the vehicle's body ends this far below the arm base
SAMPLES = (0.0, 0.02, 0.06, 0.15)  # [m] heights above the place pose checked (approach 0.15 m)


@dataclass(frozen=True)
class Collision:
    """A brick whose place move touches something: the brick, its station, what it touches, the
    height above the place pose [m] where it does."""

    brick: str
    station: str
    with_: str
    height: float

    def to_json(self) -> dict:
        return {"brick": self.brick, "station": self.station, "with": self.with_, "height_m": self.height}




CULL_EPS = 1e-3  # [m] the cull's boxes grown by this: FCL's contact tolerance is far below


@dataclass(frozen=True)
class _ProbeShapes:
    """The probes of one place move as plain geometry (site frame [m]) for the cull
    (:func:`_may_touch`): capsules (a, b, radius) and the held brick's boxes (centres, its
    shrunk ``size``, turned by ``yaw`` [rad])."""

    caps: list
    held: list
    size: tuple
    yaw: float

    def bounds(self) -> tuple[np.ndarray, np.ndarray]:
        """(lo, hi) [m]: an axis-aligned box holding every probe."""
        pts = [np.asarray(a, float) for a, _, _ in self.caps] + [np.asarray(b, float) for _, b, _ in self.caps]
        rad = [r for _, _, r in self.caps] * 2
        hr = 0.5 * math.sqrt(sum(float(v) ** 2 for v in self.size))
        pts += [np.asarray(c, float) for c in self.held]
        rad += [hr] * len(self.held)
        if not pts:
            return np.full(3, np.inf), np.full(3, -np.inf)
        P, R = np.array(pts), np.array(rad)[:, None]
        return (P - R).min(axis=0), (P + R).max(axis=0)


def _half(size) -> np.ndarray:
    """Half extents [m] of an FCL box made by :func:`_box` of ``size``."""
    return 0.5 * np.array([max(float(v), 1e-4) for v in size])


def _may_touch(sh: _ProbeShapes, c: np.ndarray, e: np.ndarray, yaw: np.ndarray) -> bool:
    """False only when none of the probes ``sh`` can touch any of the boxes (centres ``c``
    (m, 3), half extents ``e`` (m, 3), yaw ``yaw`` (m,), site frame [m, rad]): a conservative
    and exact-enough cull in numpy before FCL (a capsule against the box grown by its radius
    and :data:`CULL_EPS`, slab test; the held brick's box by the separating axes of two boxes
    turned about z). True means: ask FCL."""
    if len(c) == 0 or (not sh.caps and not sh.held):
        return False
    lo, hi = sh.bounds()
    R = np.sqrt((e * e).sum(axis=1)) + CULL_EPS
    near = np.all((c >= lo - R[:, None]) & (c <= hi + R[:, None]), axis=1)
    if not near.any():
        return False
    c, e, yaw = c[near], e[near], yaw[near]
    cy, sy = np.cos(yaw), np.sin(yaw)
    if sh.caps:
        A = np.array([a for a, _, _ in sh.caps], float)[:, None, :] - c[None]  # (k, m, 3)
        B = np.array([b for _, b, _ in sh.caps], float)[:, None, :] - c[None]
        r = np.array([r for _, _, r in sh.caps], float)[:, None, None]

        def local(P):  # into the box frames
            return np.stack([cy * P[..., 0] + sy * P[..., 1], -sy * P[..., 0] + cy * P[..., 1], P[..., 2]], axis=-1)
        pa, pb = local(A), local(B)
        d = pb - pa
        H = e[None] + r + CULL_EPS
        flat = np.abs(d) < 1e-12
        with np.errstate(divide="ignore", invalid="ignore"):
            t1 = np.where(flat, -np.inf, (-H - pa) / np.where(flat, 1.0, d))
            t2 = np.where(flat, np.inf, (H - pa) / np.where(flat, 1.0, d))
        inside_flat = np.all(~flat | (np.abs(pa) <= H), axis=-1)
        tmin = np.maximum(np.minimum(t1, t2).max(axis=-1), 0.0)
        tmax = np.minimum(np.maximum(t1, t2).min(axis=-1), 1.0)
        if np.any(inside_flat & (tmin <= tmax)):
            return True
    if sh.held:
        h = _half(sh.size)
        hc, hs = math.cos(sh.yaw), math.sin(sh.yaw)
        D = c[None] - np.array(sh.held, float)[:, None, :]  # (k, m, 3)
        sep = np.abs(D[..., 2]) > h[2] + e[None, :, 2] + CULL_EPS
        for ux, uy in ((hc, hs), (-hs, hc)):  # the held brick's axes
            rb = e[None, :, 0] * np.abs(ux * cy + uy * sy) + e[None, :, 1] * np.abs(-ux * sy + uy * cy)
            ra = h[0] * abs(ux * hc + uy * hs) + h[1] * abs(-ux * hs + uy * hc)
            sep |= np.abs(D[..., 0] * ux + D[..., 1] * uy) > ra + rb + CULL_EPS
        for j, (ux, uy) in enumerate(((cy, sy), (-sy, cy))):  # the built boxes' axes (their radius: e_x, e_y)
            ra = h[0] * np.abs(ux * hc + uy * hs) + h[1] * np.abs(-ux * hs + uy * hc)
            sep |= np.abs(D[..., 0] * ux[None] + D[..., 1] * uy[None]) > ra[None] + e[None, :, j] + CULL_EPS
        if np.any(~sep):
            return True
    return False


class _Prober:
    """The place move of one brick from one stop as FCL probes (module docstring)."""

    def __init__(self, plan, layout, robot) -> None:
        self.b = layout.bricks
        self.arm, self.platform = robot.arm, robot.platform
        self.iarm = reach_arm(self.arm, self.platform)
        self.deck_z = float(self.platform.arm_base[2]) - DECK_GAP
        self.wall_yaw = {w.id: float(w.yaw) for w in plan.walls}
        self._cache: dict = {}

    def size(self, i: int) -> tuple[float, float, float]:
        b = self.b
        return (float(b.along[i]) - 2 * CLEARANCE, float(b.across[i]) - 2 * CLEARANCE,
                float(b.height[i]) - 2 * CLEARANCE)

    def brick_box(self, i: int):
        b = self.b
        return _box(self.size(i), (b.x[i], b.y[i], b.z[i]), self.wall_yaw[str(b.wall[i])])

    def vehicle_geometry(self, pose) -> tuple:
        """(size, centre, yaw) [m, rad] of the vehicle's body at ``pose`` (x, y, yaw)."""
        return ((self.platform.length, self.platform.width, self.deck_z), (pose[0], pose[1], self.deck_z / 2),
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
        if got is not None:
            return got
        b, arm = self.b, self.arm
        base = arm_base_pose(self.platform, np.array([pose], float))[0]
        c, s = math.cos(base[3]), math.sin(base[3])
        rot = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
        dx, dy = float(b.x[i] - base[0]), float(b.y[i] - base[1])
        lx, ly = c * dx + s * dy, -s * dx + c * dy
        lz = float(b.z[i] - base[2])
        lyaw = arm.brick_yaw_for(lx, ly, float(b.yaw[i] - base[3]))
        T = arm.brick_tool_pose_batch(np.array([[lx, ly, lz + h, lyaw] for h in SAMPLES]))
        q, ok = self.iarm.inverse_batch(T)
        size = self.size(i)
        yaw = self.wall_yaw[str(b.wall[i])]
        items: list = []
        n = 0
        caps: list = []  # (a, b, radius) of the capsule probes, site frame [m] (the cull, _may_touch)
        heldc: list = []  # centres of the held brick's boxes [m]
        extent = [np.array([b.x[i], b.y[i], b.z[i]], float)] * 2  # (lo, hi) [m] of the probes' points
        for h, qq, good in zip(SAMPLES, q, ok):
            if not good:
                continue
            n += 1
            pts = arm.linkage_points(qq)
            w = {k: rot @ v + base[:3] for k, v in pts.items()}
            allp = np.array(list(w.values()))
            extent = [np.minimum(extent[0], allp.min(axis=0)), np.maximum(extent[1], allp.max(axis=0))]
            top = w["P"] + np.array([0.0, 0.0, size[2] / 2 + CLEARANCE + GRIPPER_RADIUS])
            centre = (float(b.x[i]), float(b.y[i]), float(b.z[i] + h))
            for a_, b_, r, part in ((w["O"], w["E"], LINK_RADIUS, "link O-E"), (w["E"], w["G"], LINK_RADIUS, "link E-G"),
                                    (w["C"], w["F"], LINK_RADIUS, "link C-F"), (w["G"], w["H"], LINK_RADIUS, "wrist"),
                                    (w["H"], top, GRIPPER_RADIUS, "gripper")):
                items.append(("capsule", (a_, b_, r), part, float(h)))
                caps.append((a_, b_, r))
            items.append(("box", (size, centre, yaw), "held brick", float(h)))
            heldc.append(centre)
        shapes = _ProbeShapes(caps, heldc, size, yaw)
        got = (items, shapes, n, extent)
        self._cache[key] = got
        return got

    def probes(self, pose, i: int) -> tuple["_World", dict, int]:
        """(probes, geometry id -> (part, height [m]), samples) of brick i's place move from
        the vehicle pose (x, y, yaw)."""
        items, self.shapes, n, self.extent = self.geometry(pose, i)
        return self.fcl_probes(items) + (n,)

    @staticmethod
    def fcl_probes(items) -> tuple["_World", dict]:
        """The FCL world of probes ``items`` (:meth:`geometry`) and geometry id -> (part, height)."""
        probes = _World()
        part_of: dict[int, tuple[str, float]] = {}
        for kind, args, part, h in items:
            obj, geom = _capsule(*args) if kind == "capsule" else _box(*args)
            probes.add(obj, geom, part)
            part_of[id(geom)] = (part, h)
        return probes, part_of

    def first_hit_at(self, pose, i: int, worlds) -> tuple[tuple[str, float] | None, int]:
        """(:meth:`first_hit` of brick i's place move from ``pose`` against ``worlds``, samples);
        no FCL probes are made when every world is empty (nothing to touch)."""
        items, self.shapes, n, self.extent = self.geometry(pose, i)
        live = [w for w in worlds if w.keep]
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


def _applicator_world(robot, st, mount, params, brick_height: float) -> "_World":
    """The applicator's body at station ``st`` on ``mount`` (:class:`kbts.applicator.MountChoice`)."""
    w = _World()
    if mount is not None and params.mortar:
        app = robot.mortar_applicator
        w.add_box(*applicator_geometry(robot.platform, (st.x, st.y, st.yaw), mount.station, params.mortar_pass_length,
                                       brick_height, app.body, app.body_gap), "applicator")
    return w


def check_place_moves(plan, layout, site_plan, robot, catalog, prober: "_Prober | None" = None
                      ) -> tuple[list[Collision], int]:
    """(collisions, place-move samples checked) for every brick of ``site_plan`` (module
    docstring), in the program's laying order (:func:`kbts.program.station_work`), the
    applicator on the station's mount; ``prober``: a :class:`_Prober` of the same plan, layout
    and robot to reuse (it keeps the moves it has solved)."""
    from kbts.errors import RuleError
    from kbts.program import ParameterSets, station_work

    b = layout.bricks
    index = {str(bid): i for i, bid in enumerate(b.id)}
    lintels = {lt.id: lt for lt in layout.lintels}
    pr = prober or _Prober(plan, layout, robot)
    built = _World()
    collisions: list[Collision] = []
    checked = 0
    order = {st.id: k for k, st in enumerate(site_plan.stations)}
    params_of = ParameterSets(catalog, plan, layout)
    picks = {p.brick_index: p for p in getattr(site_plan, "picks", ())}
    for k, st in enumerate(site_plan.stations):
        idx = np.array([index[bid] for bid in st.bricks], int)
        local = _local_world(pr, site_plan, catalog, order, k, (st.x, st.y, st.yaw))
        if len(idx) == 0:
            continue
        app = _World()
        if all(int(i) in picks for i in idx):  # (a plan without pallets: the build order, no applicator)
            try:
                mount, so = station_work(robot, st, layout, picks, params_of)
                idx = np.array(so.bricks, int)
                app = _applicator_world(robot, st, mount, params_of(int(idx[0])).cycle, float(b.height[idx[0]]))
            except RuleError:  # no rules for the bricks: the program refuses them, naming the rule
                pass
        for i in idx:
            hit, n = pr.first_hit_at((st.x, st.y, st.yaw), int(i), (built, local, app))
            checked += n
            if hit:
                collisions.append(Collision(str(b.id[i]), st.id, hit[0], hit[1]))
            built.add(*pr.brick_box(int(i)), f"brick {b.id[i]}")
        for lid in st.lintels:
            built.add(*_lintel_box(lintels[lid]), f"lintel {lid}")
    return collisions, checked


def _local_world(pr: _Prober, site_plan, catalog, order: dict, k: int, pose) -> "_World":
    """What stands around stop k besides the masonry: the vehicle and the pallets on site then."""
    local = _World()
    local.add_box(*pr.vehicle_geometry(pose), "vehicle")
    for p in site_plan.pallets:
        first, last = site_plan.pallet_life.get(p.id, (None, None))
        if first is None or not (order[first] <= k <= order[last]):
            continue
        h = p.type.height + p.type.layers * catalog.brick(p.brick).height
        local.add_box((p.type.length, p.type.width, h), (p.x, p.y, h / 2), p.yaw, f"pallet {p.id}")
    return local


PROBE_MARGIN = 0.25  # [m] beyond the probes' points: gripper radius 0.05 + half a held brick's diagonal 0.12 + slack


def probe_brick(plan, layout, robot, pose, i: int, built: np.ndarray, lintels_set: np.ndarray,
                local: "_World | None" = None, prober: "_Prober | None" = None) -> tuple[str, float] | None:
    """Brick i's place move from vehicle ``pose`` (x, y, yaw) against the bricks ``built``
    ((n,) bool), the lintels ``lintels_set`` ((L,) bool) and ``local`` (the vehicle, pallets:
    :func:`_local_world`; None: the vehicle alone). Only the bricks and lintels near the
    probes (their points' box grown by ``PROBE_MARGIN`` and a brick's half diagonal) are built
    into the FCL world. Returns (what touches what, height [m]) or None."""
    pr = prober or _Prober(plan, layout, robot)
    b = layout.bricks
    _, shapes, _, pr.extent = pr.geometry(pose, int(i))
    # only what lies near the probes can touch them: their points' box, grown by the largest
    # reach of a probe beyond its points (the gripper's radius, half a held brick) and of a
    # brick beyond its centre
    lo, hi = pr.extent
    m = PROBE_MARGIN + 0.5 * float(np.max(np.hypot(b.along, b.across)))
    near = np.flatnonzero(built & (b.x >= lo[0] - m) & (b.x <= hi[0] + m) & (b.y >= lo[1] - m) & (b.y <= hi[1] + m)
                          & (b.z >= lo[2] - m) & (b.z <= hi[2] + m))
    lts = []
    for li in np.flatnonzero(lintels_set):
        lt = layout.lintels[li]
        r = m + 0.5 * math.hypot(lt.length, lt.width) + lt.height
        if lo[0] - r <= lt.x <= hi[0] + r and lo[1] - r <= lt.y <= hi[1] + r and lo[2] - r <= lt.z <= hi[2] + r:
            lts.append(lt)
    world = _World()
    # the FCL world only when the cull finds a box the probes may touch (else no contact there)
    geo = [(pr.size(int(j)), (b.x[j], b.y[j], b.z[j]), pr.wall_yaw[str(b.wall[j])]) for j in near] + \
        [_lintel_geometry(lt) for lt in lts]
    if geo and _may_touch(shapes, np.array([np.asarray(g[1], float) for g in geo]),
                          np.array([_half(g[0]) for g in geo]), np.array([float(g[2]) for g in geo])):
        for j in near:
            world.add(*pr.brick_box(int(j)), f"brick {b.id[j]}")
        for lt in lts:
            world.add(*_lintel_box(lt), f"lintel {lt.id}")
    if local is None:
        local = _World()
        local.add_box(*pr.vehicle_geometry(pose), "vehicle")
    return pr.first_hit_at(pose, int(i), (world, local))[0]
