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

The mortar applicator's body (issue 18): a box (:data:`APPLICATOR_SIZE`, an assumption: the
description gives the mounts, not the body) under the held brick's bed at mid-pass on the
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

import fcl
import numpy as np

from kbts.reach import arm_base_pose, reach_arm

log = logging.getLogger(__name__)

LINK_RADIUS = 0.04  # [m] assumed half thickness of the arm's links (the description gives none)
GRIPPER_RADIUS = 0.05  # [m] the wrist and gripper body above the held brick
CLEARANCE = 0.002  # [m] boxes shrunk by this on every side (mortar joints are 10 mm)
DECK_GAP = 0.02  # [m] the vehicle's body ends this far below the arm base
SAMPLES = (0.0, 0.02, 0.06, 0.15)  # [m] heights above the place pose checked (approach 0.15 m)
# the applicator's body [m]: along the pass (beyond the pass length), across it, and its height
# under the held brick's bed (a nozzle block and its bracket; assumed)
APPLICATOR_SIZE = (0.10, 0.20, 0.25)
APPLICATOR_GAP = 0.005  # [m] between the held brick's bed face and the nozzle at mid-pass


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


def _box(size, center, yaw: float):
    """(FCL object, its geometry): a box of ``size`` [m] at ``center`` [m], turned by yaw [rad]."""
    c, s = math.cos(yaw), math.sin(yaw)
    rot = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
    g = fcl.Box(*[max(float(v), 1e-4) for v in size])
    return fcl.CollisionObject(g, fcl.Transform(rot, np.asarray(center, float))), g


def _capsule(a, b, r: float):
    """(FCL object, its geometry): a capsule from a to b (site frame, [m]) of radius r [m]
    (FCL's capsule lies along its z axis: the quaternion turns z onto b - a)."""
    dx, dy, dz = float(b[0] - a[0]), float(b[1] - a[1]), float(b[2] - a[2])
    n = math.sqrt(dx * dx + dy * dy + dz * dz)
    if n < 1e-9:
        quat = (1.0, 0.0, 0.0, 0.0)
    else:
        h = math.hypot(dx, dy)  # |z x d| / n ... axis (-dy, dx, 0) / h
        ang = math.atan2(h, dz)
        sh = math.sin(ang / 2)
        quat = (math.cos(ang / 2), -dy / h * sh, dx / h * sh, 0.0) if h > 1e-12 else \
            ((1.0, 0.0, 0.0, 0.0) if dz > 0 else (0.0, 1.0, 0.0, 0.0))
    g = fcl.Capsule(r, max(n, 1e-6))
    mid = ((a[0] + b[0]) / 2, (a[1] + b[1]) / 2, (a[2] + b[2]) / 2)
    return fcl.CollisionObject(g, fcl.Transform(np.array(quat), np.array(mid, float))), g


class _World:
    """An FCL broad-phase manager of objects that grows as bricks are laid; a hit is named by
    the geometry FCL reports in the contact."""

    def __init__(self) -> None:
        self.manager = fcl.DynamicAABBTreeCollisionManager()
        self.manager.setup()
        self.names: dict[int, str] = {}
        self.keep: list = []  # FCL holds raw pointers: keep the Python objects alive

    def add(self, obj: fcl.CollisionObject, geom, name: str) -> None:
        self.names[id(geom)] = name
        self.keep.append((obj, geom))
        self.manager.registerObject(obj)

    def hits(self, other: "_World", limit: int = 8) -> list[tuple[int, int]]:
        """Up to ``limit`` contacts between this world's objects and ``other``'s, as
        (geometry id here, geometry id there)."""
        if not self.keep or not other.keep:
            return []
        data = fcl.CollisionData(request=fcl.CollisionRequest(num_max_contacts=limit, enable_contact=True))
        self.manager.collide(other.manager, data, fcl.defaultCollisionCallback)
        out = []
        for c in data.result.contacts:
            a, b_ = id(c.o1), id(c.o2)
            if a in self.names and b_ in other.names:
                out.append((a, b_))
            elif b_ in self.names and a in other.names:
                out.append((b_, a))
        return out


class _Prober:
    """The place move of one brick from one stop as FCL probes (module docstring)."""

    def __init__(self, plan, layout, robot) -> None:
        self.b = layout.bricks
        self.arm, self.platform = robot.arm, robot.platform
        self.iarm = reach_arm(self.arm, self.platform)
        self.deck_z = float(self.platform.arm_base[2]) - DECK_GAP
        self.wall_yaw = {w.id: float(w.yaw) for w in plan.walls}

    def size(self, i: int) -> tuple[float, float, float]:
        b = self.b
        return (float(b.along[i]) - 2 * CLEARANCE, float(b.across[i]) - 2 * CLEARANCE,
                float(b.height[i]) - 2 * CLEARANCE)

    def brick_box(self, i: int):
        b = self.b
        return _box(self.size(i), (b.x[i], b.y[i], b.z[i]), self.wall_yaw[str(b.wall[i])])

    def vehicle(self, pose) -> tuple:
        return _box((self.platform.length, self.platform.width, self.deck_z), (pose[0], pose[1], self.deck_z / 2),
                    pose[2])

    def probes(self, pose, i: int) -> tuple["_World", dict, int]:
        """(probes, geometry id -> (part, height [m]), samples) of brick i's place move from
        the vehicle pose (x, y, yaw)."""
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
        probes = _World()
        part_of: dict[int, tuple[str, float]] = {}
        n = 0
        self.extent = [np.array([b.x[i], b.y[i], b.z[i]], float)] * 2  # (lo, hi) [m] of the probes' points
        for h, qq, good in zip(SAMPLES, q, ok):
            if not good:
                continue
            n += 1
            pts = arm.linkage_points(qq)
            w = {k: rot @ v + base[:3] for k, v in pts.items()}
            allp = np.array(list(w.values()))
            self.extent = [np.minimum(self.extent[0], allp.min(axis=0)), np.maximum(self.extent[1], allp.max(axis=0))]
            top = w["P"] + np.array([0.0, 0.0, size[2] / 2 + CLEARANCE + GRIPPER_RADIUS])
            for (obj, geom), part in ((_capsule(w["O"], w["E"], LINK_RADIUS), "link O-E"),
                                      (_capsule(w["E"], w["G"], LINK_RADIUS), "link E-G"),
                                      (_capsule(w["C"], w["F"], LINK_RADIUS), "link C-F"),
                                      (_capsule(w["G"], w["H"], LINK_RADIUS), "wrist"),
                                      (_capsule(w["H"], top, GRIPPER_RADIUS), "gripper"),
                                      (_box(size, (b.x[i], b.y[i], b.z[i] + h), self.wall_yaw[str(b.wall[i])]),
                                       "held brick")):
                probes.add(obj, geom, part)
                part_of[id(geom)] = (part, float(h))
        return probes, part_of, n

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


def applicator_box(platform, pose, station, pass_length: float, brick_height: float):
    """(FCL object, geometry) of the applicator's body for the vehicle at ``pose`` (x, y, yaw)
    with the held brick's centre at mid-pass ``station`` (x, y, z, yaw) in the arm base frame
    (:attr:`motion.pickplace.CycleParams.mortar_station`), site frame [m]."""
    base = arm_base_pose(platform, np.array([pose], float))[0]
    c, s = math.cos(base[3]), math.sin(base[3])
    x, y, z, yaw = (float(v) for v in station)
    sx, sy = base[0] + c * x - s * y, base[1] + s * x + c * y
    L, W, H = APPLICATOR_SIZE
    top = base[2] + z - 0.5 * brick_height - APPLICATOR_GAP
    return _box((pass_length + L, W, H), (sx, sy, top - 0.5 * H), base[3] + yaw)


def applicator_hits(layout, plan, platform, pose, station, pass_length: float, brick_height: float) -> str | None:
    """What of the plan's masonry (every brick and lintel, the walls finished) the applicator's
    body meets for the vehicle at ``pose`` on the mount at ``station`` (arm base frame), or None."""
    b = layout.bricks
    obj, geom = applicator_box(platform, pose, station, pass_length, brick_height)
    centre = np.asarray(obj.getTranslation(), float)
    r = 0.5 * math.hypot(pass_length + APPLICATOR_SIZE[0], APPLICATOR_SIZE[1]) + \
        0.5 * float(np.max(np.hypot(b.along, b.across))) if len(b) else 0.0
    near = np.flatnonzero((np.abs(b.x - centre[0]) <= r) & (np.abs(b.y - centre[1]) <= r)) if len(b) else []
    mine, world = _World(), _World()
    mine.add(obj, geom, "applicator")
    wall_yaw = {w.id: float(w.yaw) for w in plan.walls}
    for j in near:
        size = (float(b.along[j]) - 2 * CLEARANCE, float(b.across[j]) - 2 * CLEARANCE, float(b.height[j]) - 2 * CLEARANCE)
        world.add(*_box(size, (b.x[j], b.y[j], b.z[j]), wall_yaw[str(b.wall[j])]), f"brick {b.id[j]}")
    for lt in layout.lintels:
        if abs(lt.x - centre[0]) <= r + lt.length and abs(lt.y - centre[1]) <= r + lt.length:
            world.add(*_lintel_box(lt), f"lintel {lt.id}")
    hits = mine.hits(world, limit=1)
    return world.names[hits[0][1]] if hits else None


def _applicator_world(robot, st, mount, params, brick_height: float) -> "_World":
    """The applicator's body at station ``st`` on ``mount`` (:class:`kbts.applicator.MountChoice`)."""
    w = _World()
    if mount is not None and params.mortar:
        w.add(*applicator_box(robot.platform, (st.x, st.y, st.yaw), mount.station, params.mortar_pass_length,
                              brick_height), "applicator")
    return w


def check_place_moves(plan, layout, site_plan, robot, catalog) -> tuple[list[Collision], int]:
    """(collisions, place-move samples checked) for every brick of ``site_plan`` (module
    docstring), in the program's laying order (:func:`kbts.program.station_work`), the
    applicator on the station's mount."""
    from kbts.errors import RuleError
    from kbts.program import ParameterSets, station_work

    b = layout.bricks
    index = {str(bid): i for i, bid in enumerate(b.id)}
    lintels = {lt.id: lt for lt in layout.lintels}
    pr = _Prober(plan, layout, robot)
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
            probes, part_of, n = pr.probes((st.x, st.y, st.yaw), int(i))
            checked += n
            hit = pr.first_hit(probes, part_of, (built, local, app))
            if hit:
                collisions.append(Collision(str(b.id[i]), st.id, hit[0], hit[1]))
            built.add(*pr.brick_box(int(i)), f"brick {b.id[i]}")
        for lid in st.lintels:
            built.add(*_lintel_box(lintels[lid]), f"lintel {lid}")
    return collisions, checked


def _lintel_box(lt):
    return _box((lt.length - 2 * CLEARANCE, lt.width - 2 * CLEARANCE, lt.height - 2 * CLEARANCE),
                (lt.x, lt.y, lt.z), lt.yaw)


def _local_world(pr: _Prober, site_plan, catalog, order: dict, k: int, pose) -> "_World":
    """What stands around stop k besides the masonry: the vehicle and the pallets on site then."""
    local = _World()
    local.add(*pr.vehicle(pose), "vehicle")
    for p in site_plan.pallets:
        first, last = site_plan.pallet_life.get(p.id, (None, None))
        if first is None or not (order[first] <= k <= order[last]):
            continue
        h = p.type.height + p.type.layers * catalog.brick(p.brick).height
        local.add(*_box((p.type.length, p.type.width, h), (p.x, p.y, h / 2), p.yaw), f"pallet {p.id}")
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
    probes, part_of, _ = pr.probes(pose, int(i))
    # only what lies near the probes can touch them: their points' box, grown by the largest
    # reach of a probe beyond its points (the gripper's radius, half a held brick) and of a
    # brick beyond its centre
    lo, hi = pr.extent
    m = PROBE_MARGIN + 0.5 * float(np.max(np.hypot(b.along, b.across)))
    near = np.flatnonzero(built & (b.x >= lo[0] - m) & (b.x <= hi[0] + m) & (b.y >= lo[1] - m) & (b.y <= hi[1] + m)
                          & (b.z >= lo[2] - m) & (b.z <= hi[2] + m))
    world = _World()
    for j in near:
        world.add(*pr.brick_box(int(j)), f"brick {b.id[j]}")
    for li in np.flatnonzero(lintels_set):
        lt = layout.lintels[li]
        r = m + 0.5 * math.hypot(lt.length, lt.width) + lt.height
        if lo[0] - r <= lt.x <= hi[0] + r and lo[1] - r <= lt.y <= hi[1] + r and lo[2] - r <= lt.z <= hi[2] + r:
            world.add(*_lintel_box(lt), f"lintel {lt.id}")
    if local is None:
        local = _World()
        local.add(*pr.vehicle(pose), "vehicle")
    return pr.first_hit(probes, part_of, (world, local))
