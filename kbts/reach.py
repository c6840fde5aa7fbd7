"""Reach: which brick or slot poses the arm reaches from which vehicle poses (:mod:`kbts.site` §3).

Brick i is reachable from vehicle pose c when the arm's closed-form batch IK
(:meth:`motion.arm.Arm.inverse_batch`) solves the vertical-gripper tool pose of its centre, in
the arm base frame of the platform at c (deck at the nominal levelling stroke), with every
joint inside its limits by the margins a stop within the platform's stop tolerance needs
(:func:`reach_margins`). Frames: site frame (x, y, z [m], yaw [rad]).
"""
from __future__ import annotations

import math

import numpy as np

MAX_REACH_PREFILTER = 2.6  # [m] bricks farther than this from the arm axis are not tried


def arm_base_pose(platform, stations: np.ndarray) -> np.ndarray:
    """(M, 4) arm base (x, y, z [m], yaw [rad]) in the site frame for (M, 3) vehicle poses,
    the deck at the nominal levelling stroke (where the platform frame is defined)."""
    ax, ay, az, ayaw = platform.arm_base
    st = np.atleast_2d(stations)
    c, s = np.cos(st[:, 2]), np.sin(st[:, 2])
    return np.c_[st[:, 0] + c * ax - s * ay, st[:, 1] + s * ax + c * ay, np.full(len(st), az), st[:, 2] + ayaw]


LEVEL_TOLERANCE = 0.003  # [m] height of the arm base after levelling, and localisation, at a stop
TILT_TOLERANCE = 0.005   # [rad] residual platform tilt after levelling


def reach_margins(arm, platform) -> np.ndarray:
    """(5,) joint margins [rad | m] that keep a brick reachable when the vehicle stops anywhere
    within its stop tolerance (``platform.stop_tolerance``, ``stop_yaw_tolerance``) of the
    planned pose: a horizontal offset e moves the wrist radius by up to e, i.e. d3 by e / k
    (the pantograph), and the slew by up to e / r at the smallest wrist radius r; the yaw
    tolerance adds to the slew and the roll; levelling leaves ``LEVEL_TOLERANCE`` in height
    (d2 by / k) and ``TILT_TOLERANCE`` of tilt (the wrist pitch)."""
    e = float(getattr(platform, "stop_tolerance", 0.0)) + LEVEL_TOLERANCE
    yaw = float(getattr(platform, "stop_yaw_tolerance", 0.0))
    k = arm.k
    r_min = max(arm.pivot_r + k * float(arm.joint_limits[2, 0]), 0.1)
    slew = yaw + e / r_min
    return np.array([slew, LEVEL_TOLERANCE / k, e / k, TILT_TOLERANCE, slew])


_REACH_ARMS: dict = {}


def reach_arm(arm, platform):
    """The arm the planner checks reach with: its joint ranges shrunk by :func:`reach_margins`."""
    key = (id(arm), id(platform))
    hit = _REACH_ARMS.get(key)
    if hit is None or hit[0] is not arm or hit[1] is not platform:
        hit = (arm, platform, arm.with_margin(reach_margins(arm, platform)))
        if len(_REACH_ARMS) > 16:
            _REACH_ARMS.clear()
        _REACH_ARMS[key] = hit
    return hit[2]


def reach_pairs(arm, platform, stations: np.ndarray, poses: np.ndarray,
                si: np.ndarray, pi: np.ndarray) -> np.ndarray:
    """IK reachability of pose pi[k] (rows of (N, 4) ``poses``: x, y, z, yaw site frame) from
    station si[k] (rows of (M, 3)), inside the stop-tolerance margins (:func:`reach_arm`).
    Returns (K,) bool."""
    if len(si) == 0:
        return np.zeros(0, bool)
    arm = reach_arm(arm, platform)
    base = arm_base_pose(platform, stations)[si]
    p = poses[pi]
    dx, dy = p[:, 0] - base[:, 0], p[:, 1] - base[:, 1]
    c, s = np.cos(base[:, 3]), np.sin(base[:, 3])
    lx, ly = c * dx + s * dy, -s * dx + c * dy
    lz = p[:, 2] - base[:, 2]
    lyaw = p[:, 3] - base[:, 3]
    # the symmetric brick: yaw or yaw + pi, whichever needs the smaller roll theta5 = theta1 - yaw
    t1 = np.arctan2(ly, lx)
    r1 = np.abs(np.remainder(t1 - lyaw + np.pi, 2 * np.pi) - np.pi)
    lyaw = np.where(r1 <= np.pi / 2, lyaw, lyaw + np.pi)
    T = arm.brick_tool_pose_batch(np.c_[lx, ly, lz, lyaw])
    _, ok = arm.inverse_batch(T)
    return ok


def reach_matrix(arm, platform, stations: np.ndarray, poses: np.ndarray) -> np.ndarray:
    """(M, N) bool: pose n reachable from station m (pre-filtered by horizontal distance)."""
    base = arm_base_pose(platform, stations)
    out = np.zeros((len(stations), len(poses)), bool)
    # candidates in row blocks of ~2 M pairs: the (rows, N) distance temporaries stay ~16 MB
    # (all candidates x all bricks of a house at once were ~2 GB)
    rows = max(1, 2_000_000 // max(1, len(poses)))
    chunk = 200_000
    r2 = MAX_REACH_PREFILTER ** 2
    for m0 in range(0, len(stations), rows):
        b = base[m0:m0 + rows]
        dx = poses[None, :, 0] - b[:, None, 0]
        dy = poses[None, :, 1] - b[:, None, 1]
        si, pi = np.nonzero(dx * dx + dy * dy <= r2)
        si += m0
        for k in range(0, len(si), chunk):
            ok = reach_pairs(arm, platform, stations, poses, si[k:k + chunk], pi[k:k + chunk])
            out[si[k:k + chunk][ok], pi[k:k + chunk][ok]] = True
    return out


def _local(base: np.ndarray, pose: np.ndarray) -> tuple[float, float, float, float]:
    dx, dy = pose[0] - base[0], pose[1] - base[1]
    c, s = math.cos(base[3]), math.sin(base[3])
    lx, ly = c * dx + s * dy, -s * dx + c * dy
    return lx, ly, pose[2] - base[2], pose[3] - base[3]

