"""The mortar applicator's body (issue 18): a box (the robot description's
``mortar_applicator.body`` and ``body_gap``, :class:`motion.robot_applicator.MortarApplicatorSpec`)
under the held brick at mid-pass, checked with FCL against the plan's masonry so that a mount
whose body meets a wall is never chosen (:func:`kbts.applicator.choose_mount`, through
:func:`kbts.program.station_mount`). Site frame, [m], [rad]."""
from __future__ import annotations

import math

import numpy as np

from kbts.collision_shapes import CLEARANCE, _box, _lintel_box, _World
from kbts.reach import arm_base_pose
from motion.robot_applicator import DEFAULT_BODY, DEFAULT_BODY_GAP

APPLICATOR_SIZE = DEFAULT_BODY  # [m] the body of a description that gives none
APPLICATOR_GAP = DEFAULT_BODY_GAP  # [m]


def applicator_geometry(platform, pose, station, pass_length: float, brick_height: float,
                        body=APPLICATOR_SIZE, gap: float = APPLICATOR_GAP):
    """(size, centre, yaw) [m, rad] of the applicator's body for the vehicle at ``pose`` (x, y, yaw)
    with the held brick's centre at mid-pass ``station`` (x, y, z, yaw) in the arm base frame
    (:attr:`motion.pickplace.CycleParams.mortar_station`), site frame [m]; ``body`` (along,
    across, height) [m] and ``gap`` [m] from the description's ``mortar_applicator``."""
    base = arm_base_pose(platform, np.array([pose], float))[0]
    c, s = math.cos(base[3]), math.sin(base[3])
    x, y, z, yaw = (float(v) for v in station)
    sx, sy = base[0] + c * x - s * y, base[1] + s * x + c * y
    L, W, H = body
    top = base[2] + z - 0.5 * brick_height - gap
    return (pass_length + L, W, H), (sx, sy, top - 0.5 * H), base[3] + yaw


def applicator_box(platform, pose, station, pass_length: float, brick_height: float,
                   body=APPLICATOR_SIZE, gap: float = APPLICATOR_GAP):
    """(FCL object, geometry) of the applicator's body (:func:`applicator_geometry`)."""
    return _box(*applicator_geometry(platform, pose, station, pass_length, brick_height, body, gap))


def applicator_hits(layout, plan, platform, pose, station, pass_length: float, brick_height: float,
                    body=APPLICATOR_SIZE, gap: float = APPLICATOR_GAP) -> str | None:
    """What of the plan's masonry (every brick and lintel, the walls finished) the applicator's
    body meets for the vehicle at ``pose`` on the mount at ``station`` (arm base frame), or None."""
    b = layout.bricks
    obj, geom = applicator_box(platform, pose, station, pass_length, brick_height, body, gap)
    centre = np.asarray(obj.getTranslation(), float)
    r = 0.5 * math.hypot(pass_length + body[0], body[1]) + \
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


def mount_clearance(layout, plan, robot, pose, pass_length: float, brick_height: float):
    """mount name -> True when the applicator's body on that deck mount of ``robot``'s
    description is clear of the plan's masonry (:func:`applicator_hits`) for the vehicle at
    ``pose`` (x, y, yaw) [m, rad]; each mount checked once, when first asked. What the site
    planner weighs pallet spots with (:func:`kbts.pallet_place._place_pallet`): the program
    clamps the applicator only on a clear mount (:func:`kbts.applicator.choose_mount`), so a
    spot that is short only with a blocked mount is not short at all."""
    app, platform = robot.mortar_applicator, robot.platform
    seen: dict[str, bool] = {}

    def clear(name: str) -> bool:
        if name not in seen:
            seen[name] = applicator_hits(layout, plan, platform, pose, app.in_arm_frame(name, platform.arm_base),
                                         pass_length, brick_height, app.body, app.body_gap) is None
        return seen[name]
    return clear
