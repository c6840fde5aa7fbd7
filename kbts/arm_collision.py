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


def check_place_moves(plan, layout, site_plan, robot, catalog) -> tuple[list[Collision], int]:
    """(collisions, place-move samples checked) for every brick of ``site_plan`` (module
    docstring), in build order."""
    b = layout.bricks
    arm, platform = robot.arm, robot.platform
    index = {str(bid): i for i, bid in enumerate(b.id)}
    lintels = {lt.id: lt for lt in layout.lintels}
    built = _World()
    collisions: list[Collision] = []
    checked = 0
    iarm = reach_arm(arm, platform)
    deck_z = float(platform.arm_base[2]) - DECK_GAP
    order = {st.id: k for k, st in enumerate(site_plan.stations)}
    wall_yaw = {w.id: float(w.yaw) for w in plan.walls}
    for k, st in enumerate(site_plan.stations):
        idx = np.array([index[bid] for bid in st.bricks], int)
        # what stands around the stop: the vehicle and the pallets on site then
        local = _World()
        local.add(*_box((platform.length, platform.width, deck_z), (st.x, st.y, deck_z / 2), st.yaw), "vehicle")
        for p in site_plan.pallets:
            first, last = site_plan.pallet_life.get(p.id, (None, None))
            if first is None or not (order[first] <= k <= order[last]):
                continue
            h = p.type.height + p.type.layers * catalog.brick(p.brick).height
            local.add(*_box((p.type.length, p.type.width, h), (p.x, p.y, h / 2), p.yaw), f"pallet {p.id}")
        if len(idx) == 0:
            continue
        base = arm_base_pose(platform, np.array([[st.x, st.y, st.yaw]]))[0]
        c, s = math.cos(base[3]), math.sin(base[3])
        rot = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
        for i in idx:
            bid = str(b.id[i])
            dx, dy = float(b.x[i] - base[0]), float(b.y[i] - base[1])
            lx, ly = c * dx + s * dy, -s * dx + c * dy
            lz = float(b.z[i] - base[2])
            lyaw = arm.brick_yaw_for(lx, ly, float(b.yaw[i] - base[3]))
            T = arm.brick_tool_pose_batch(np.array([[lx, ly, lz + h, lyaw] for h in SAMPLES]))
            q, ok = iarm.inverse_batch(T)
            size = (float(b.along[i]) - 2 * CLEARANCE, float(b.across[i]) - 2 * CLEARANCE,
                    float(b.height[i]) - 2 * CLEARANCE)
            probes = _World()
            part_of: dict[int, tuple[str, float]] = {}
            for h, qq, good in zip(SAMPLES, q, ok):
                if not good:
                    continue
                checked += 1
                pts = arm.linkage_points(qq)
                w = {n: rot @ v + base[:3] for n, v in pts.items()}
                top = w["P"] + np.array([0.0, 0.0, size[2] / 2 + CLEARANCE + GRIPPER_RADIUS])
                for (obj, geom), part in ((_capsule(w["O"], w["E"], LINK_RADIUS), "link O-E"),
                                          (_capsule(w["E"], w["G"], LINK_RADIUS), "link E-G"),
                                          (_capsule(w["C"], w["F"], LINK_RADIUS), "link C-F"),
                                          (_capsule(w["G"], w["H"], LINK_RADIUS), "wrist"),
                                          (_capsule(w["H"], top, GRIPPER_RADIUS), "gripper"),
                                          (_box(size, (b.x[i], b.y[i], b.z[i] + h), wall_yaw[str(b.wall[i])]),
                                           "held brick")):
                    probes.add(obj, geom, part)
                    part_of[id(geom)] = (part, float(h))
            hit = None
            for world in (built, local):
                for g_probe, g_world in probes.hits(world, limit=8):
                    part, h = part_of[g_probe]
                    what = world.names[g_world]
                    if part == "link O-E" and what == "vehicle":  # the column stands on the deck
                        continue
                    hit = Collision(bid, st.id, f"{part} touches {what}", h)
                    break
                if hit:
                    break
            if hit:
                collisions.append(hit)
            built.add(*_box(size, (b.x[i], b.y[i], b.z[i]), wall_yaw[str(b.wall[i])]), f"brick {bid}")
        for lid in st.lintels:
            lt = lintels[lid]
            built.add(*_box((lt.length - 2 * CLEARANCE, lt.width - 2 * CLEARANCE, lt.height - 2 * CLEARANCE),
                           (lt.x, lt.y, lt.z), lt.yaw), f"lintel {lid}")
    return collisions, checked
