"""``GET /v1/robot``: the robot's geometry for drawing it (the console's 3D replay).

Read-only, from the robot description the jobs use (``WALLBUILDER_ROBOT``, default
``data/robots/construction-robot.yaml``, loaded by :func:`motion.robot.load_robot`): the arm's
linkage constants (the kinematics of :mod:`motion.arm`), the joints' names and ranges, the
platform's footprint, deck and arm base, the wheels and the gripper, and the sizes of the
MuJoCo model's link geoms (:mod:`sim.model`'s choices, repeated here as drawing sizes). SI
units: m, rad; frames as in :mod:`motion.arm` (arm base frame) and the robot description
(platform frame: origin at the footprint centre on the floor, x forward, z up).
"""
from __future__ import annotations

from functools import lru_cache
from pathlib import Path

from fastapi import APIRouter, Request

from service.api.deps import PrincipalDep
from service.schemas import ErrorBody

router = APIRouter(tags=["robot"])

# [m] radii / half sizes of the drawn links: the MuJoCo model's geoms (sim/model.py _add_arm)
DRAW_SIZES = {"column_radius": 0.12, "link_radius": 0.03, "short_link_radius": 0.025, "wrist_radius": 0.04,
              "carriage_half": [0.05, 0.08, 0.05], "slider_half": [0.03, 0.05, 0.03],
              "gripper_half": [0.02, 0.06, 0.15], "jaw_half_yz": [0.08, 0.01], "jaw_offset": 0.06}


@lru_cache(maxsize=4)
def robot_geometry(path: str) -> dict:
    """The drawing geometry of the robot described at ``path`` (see the module docstring)."""
    from motion.robot import load_robot

    r = load_robot(Path(path))
    arm, pf, lev = r.arm, r.platform, r.leveling
    return {
        "name": r.name,
        "arm": {
            "l": arm.l, "L": arm.L, "pivot_r": arm.pivot_r, "pivot_z": arm.pivot_z,
            "wrist_d": arm.wrist_d, "tool_offset": list(arm.tool_offset),
            "joints": [{"name": n, "min": float(lo), "max": float(hi),
                        "home": None if arm.home is None else float(arm.home[i])}
                       for i, (n, (lo, hi)) in enumerate(zip(arm.names, arm.joint_limits))],
            "links": [{"name": ln.name, "length": ln.length} for ln in r.arm_links],
        },
        "platform": {
            "length": pf.length, "width": pf.width, "height": pf.height, "arm_base": list(pf.arm_base),
            "wheel_radius": pf.wheel_radius, "wheel_width": pf.wheel_width,
            "wheels": [{"name": w.name, "position": list(w.position), "driven": w.driven} for w in pf.wheels],
            "stroke_nominal": lev.stroke_nominal,
            "jacks": [list(map(float, p)) for p in lev.positions],
            "laser_mount": list(r.sensors.laser.mount),
        },
        "gripper": {"finger_length": r.gripper.finger_length, "opening_max": r.gripper.opening_max},
        "draw": DRAW_SIZES,
    }


@router.get("/robot", responses={401: {"model": ErrorBody}, 429: {"model": ErrorBody}})
def get_robot(request: Request, principal: PrincipalDep) -> dict:
    """The robot's geometry for drawing it: arm linkage constants and joint ranges (the
    kinematics of ``motion/arm.py``), platform, wheels, gripper, link drawing sizes [m, rad]."""
    return robot_geometry(str(request.app.state.settings.robot_path))
