"""The application program's brick cycles as joint trajectories (the nominal plan, no simulation).

For every ``place`` task of a plan output's ``program`` (``wallbuilder plan --site``), in build
order: the arm base frame from the station's planned pose (``stations[].x, y, yaw``, levelled
at the nominal stroke) and the platform's ``arm_base``; the pick pose of the same brick's
``pick`` task and the place pose, both turned into that frame as gripper-vertical tool poses
(:meth:`motion.arm.Arm.brick_tool_pose`); then :func:`motion.pickplace.brick_cycle` samples the
cycle at the servo period, starting where the previous cycle ended (the arm's home for the
first), exactly as the simulation plans it before executing: with the cycle parameters of the
task's ``parameters`` entry in ``parameter_sets`` (:func:`kbts.program.cycle_params_of`), so
the trajectories are what the technology rules say; the blended free motions keep above the
bricks placed before (the document's ``bricks``, :class:`motion.blend_clear.Masonry`, as the
simulation gives them) and the lintels set before (a ``set_lintel`` task: the document's
``lintels`` entry of that id). A brick the arm cannot reach from its planned stop is skipped and named
in the returned warnings.

The cycles go out through :mod:`motion.trajectory_io` (CSV, ROS 2 JointTrajectory JSON).
"""
from __future__ import annotations

import logging
import math

import numpy as np

from kbts.errors import KbtsError
from kbts.program import cycle_params_of
from motion.arm import Arm
from motion.blend_clear import Masonry
from motion.errors import MotionError, UnreachableError
from motion.pickplace import CycleParams, brick_cycle
from motion.trajectory_io import Cycle

log = logging.getLogger(__name__)


def _platform(x: float, y: float, yaw: float, z: float = 0.0) -> np.ndarray:
    """(4, 4) the platform frame at (x, y, yaw) on the floor at level ``z`` [m], site frame."""
    c, s = math.cos(yaw), math.sin(yaw)
    return np.array([[c, -s, 0, x], [s, c, 0, y], [0, 0, 1, z], [0, 0, 0, 1.0]])


def program_cycles(document: dict, robot, params: CycleParams | None = None,
                   max_cycles: int | None = None) -> tuple[list[Cycle], list[str]]:
    """(cycles, warnings) of the plan output ``document``'s program (see the module docstring).
    ``params`` overrides the rules' cycle parameters for every brick."""
    program = document.get("program")
    stations = {st["id"]: st for st in document.get("stations") or []}
    if not isinstance(program, list) or not stations:
        raise KbtsError("the plan output has no robot program: plan it with the site (wallbuilder plan --site)",
                        code="no_program", path="program")
    arm: Arm = robot.arm
    sets = document.get("parameter_sets") or {}
    resolved: dict[str, CycleParams] = {}
    A = robot.platform.arm_base_matrix
    # the floor the vehicle stands on (the document's ``floor``; the site's ground without one)
    floor_z = float((document.get("floor") or {}).get("z", robot.platform.floor_z) or 0.0)
    picks: dict[str, list] = {}
    cycles: list[Cycle] = []
    warnings: list[str] = []
    q = np.asarray(arm.home if arm.home is not None else arm.joint_limits.mean(axis=1), dtype=float)
    t0 = 0.0
    boxes = {str(b["id"]): b for b in document.get("bricks") or [] if all(k in b for k in _BOX_KEYS)}
    lintels = {str(lt["id"]): _lintel_box(lt) for lt in document.get("lintels") or []
               if all(k in lt for k in _LINTEL_KEYS)}
    laid: list[dict] = []
    for task in program:
        kind = task.get("task")
        if kind == "pick":
            picks[task["brick"]] = task["pose"]
            continue
        if kind == "set_lintel":  # the crew sets it: from now on the free motions keep above it too
            if str(task.get("lintel")) in lintels:
                laid.append(lintels[str(task["lintel"])])
            continue
        if kind != "place":
            continue
        if max_cycles is not None and len(cycles) >= max_cycles:
            break
        bid, sid = task["brick"], task["station"]
        st = stations[sid]
        T_base = _platform(float(st["x"]), float(st["y"]), float(st["yaw"]), floor_z) @ A
        Tinv = np.linalg.inv(T_base)
        base_yaw = math.atan2(T_base[1, 0], T_base[0, 0])

        def in_arm(pose):
            x, y, z, yaw = (float(v) for v in pose)
            p = Tinv @ np.array([x, y, z, 1.0])
            return Arm.brick_tool_pose(p[0], p[1], p[2], yaw - base_yaw)

        if bid not in picks:
            warnings.append(f"brick {bid}: no pick task before its place task; skipped")
            continue
        key = str(task.get("parameters", "")).split("#")[0]  # "<brick>/<mortar>#place"
        if params is None and key not in resolved:
            if key not in sets:
                raise KbtsError(f"task {bid}: parameters {key!r} is not in parameter_sets", code="no_parameter_set",
                                path="parameter_sets")
            resolved[key] = cycle_params_of(sets[key])
        try:
            cyc = brick_cycle(arm, in_arm(picks[bid]), in_arm(task["pose"]), params or resolved[key], start_q=q,
                              masonry=_masonry(laid, boxes.get(bid), Tinv, base_yaw))
        except (UnreachableError, MotionError) as exc:
            warnings.append(f"brick {bid} at station {sid}: {exc.message}; skipped")
            continue
        if bid in boxes:
            laid.append(boxes[bid])
        cycles.append(Cycle(bid, sid, t0, cyc.t, cyc.q, cyc.qd, cyc.qdd))
        t0 += cyc.duration
        q = cyc.q[-1].copy()
    log.info("program trajectories: %d cycles, %.1f s of arm motion, %d skipped", len(cycles), t0, len(warnings))
    return cycles, warnings


_BOX_KEYS = ("x", "y", "z", "yaw", "along", "width", "height")
_LINTEL_KEYS = ("x", "y", "z", "yaw", "length", "width", "height")


def _lintel_box(lt: dict) -> dict:
    """The document's ``lintels`` entry as a box like a brick's (its length along its yaw)."""
    return {"x": lt["x"], "y": lt["y"], "z": lt["z"], "yaw": lt["yaw"], "along": lt["length"],
            "width": lt["width"], "height": lt["height"]}


def _masonry(laid: list[dict], held: dict | None, T_inv: np.ndarray, base_yaw: float) -> Masonry | None:
    """The bricks ``laid`` (the document's ``bricks`` entries) in the arm base frame (``T_inv``:
    site -> arm base, ``base_yaw`` [rad]) for the cycle of brick ``held``; None before the first
    or without the brick's size."""
    if not laid or held is None:
        return None
    B = np.array([[float(b[k]) for k in _BOX_KEYS] for b in laid])
    return Masonry.in_frame(T_inv, base_yaw, B[:, :3], 0.5 * B[:, 4:7], B[:, 3],
                            (float(held["along"]), float(held["width"]), float(held["height"])))
