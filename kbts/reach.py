"""Reach: which brick or slot poses the arm reaches from which vehicle poses (:mod:`kbts.site` §3).

Brick i is reachable from vehicle pose c when the arm's closed-form batch IK
(:meth:`motion.arm.Arm.inverse_batch`) solves the vertical-gripper tool pose of its centre, in
the arm base frame of the platform at c (deck at the nominal levelling stroke), with every
joint inside its limits by the margins a stop within the platform's stop tolerance needs
(:func:`reach_margins`). Frames: site frame (x, y, z [m], yaw [rad]).
"""
from __future__ import annotations

import itertools
import math

import numpy as np
from scipy.sparse import csr_matrix
from scipy.spatial import cKDTree

MAX_REACH_PREFILTER = 2.6  # [m] bricks farther than this from the arm axis are not tried
PAIR_CHUNK = 200_000  # pre-filtered (station, pose) pairs per batch-IK call (~30 MB of temporaries)


def arm_base_pose(platform, stations: np.ndarray) -> np.ndarray:
    """(M, 4) arm base (x, y, z [m], yaw [rad]) in the site frame for (M, 3) vehicle poses,
    the deck at the nominal levelling stroke (where the platform frame is defined), the
    vehicle on its floor (``platform.floor_z``: 0 on the site's ground)."""
    ax, ay, az, ayaw = platform.arm_base
    az = az + float(getattr(platform, "floor_z", 0.0))
    st = np.atleast_2d(stations)
    c, s = np.cos(st[:, 2]), np.sin(st[:, 2])
    return np.column_stack((st[:, 0] + c * ax - s * ay, st[:, 1] + s * ax + c * ay, np.full(len(st), az), st[:, 2] + ayaw))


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
    base_m = arm_base_pose(platform, stations)
    base = base_m[si]
    p = poses[pi]
    dx, dy = p[:, 0] - base[:, 0], p[:, 1] - base[:, 1]
    c, s = np.cos(base_m[:, 3])[si], np.sin(base_m[:, 3])[si]  # (per station, then per pair: the same values)
    lx, ly = c * dx + s * dy, -s * dx + c * dy
    # only the pairs inside the wrist's annulus go through the IK (the rest cannot pass it)
    r_lo, r_hi = wrist_annulus(arm)
    r2 = lx * lx + ly * ly
    k = np.flatnonzero((r2 >= r_lo * r_lo) & (r2 <= r_hi * r_hi))
    lx, ly = lx[k], ly[k]
    lz = p[k, 2] - base[k, 2]
    lyaw = p[k, 3] - base[k, 3]
    # the symmetric brick: yaw or yaw + pi, whichever needs the smaller roll theta5 = theta1 - yaw
    t1 = np.arctan2(ly, lx)
    r1 = np.abs(np.remainder(t1 - lyaw + np.pi, 2 * np.pi) - np.pi)
    lyaw = np.where(r1 <= np.pi / 2, lyaw, lyaw + np.pi)
    ok = np.zeros(len(si), bool)
    ok[k] = arm.brick_reachable_batch(np.c_[lx, ly, lz, lyaw])  # (inverse_batch of brick_tool_pose_batch)
    return ok


ANNULUS_SLACK = 1e-6  # [m] the wrist annulus of wrist_annulus is grown by this (rounding)


def wrist_annulus(arm) -> tuple[float, float]:
    """(r_lo, r_hi) [m]: a brick centre's horizontal distance from the arm axis outside this
    range fails :meth:`motion.arm.Arm.inverse_batch` for the vertical-gripper brick pose. The
    pose's roll axis is vertical, so the wrist point lies off the brick centre only by the
    tool's sideways offsets (``tool_offset[1:]``), and its radius r sets the pantograph's
    d3 = (r - pivot_r) / k, which must lie within its joint limits; grown by the offsets and
    ``ANNULUS_SLACK`` (conservative: the cull leaves every answer as it was)."""
    _, ts, ta = arm.tool_offset
    lo, hi = (float(v) for v in np.asarray(arm.joint_limits, float)[2])
    pad = abs(ts) + abs(ta) + ANNULUS_SLACK
    r_lo = arm.pivot_r + arm.k * (lo - 1e-6) - pad
    return max(r_lo, 0.0), arm.pivot_r + arm.k * (hi + 1e-6) + pad


def reach_pair_count(platform, stations: np.ndarray, poses: np.ndarray) -> int:
    """How many (station, pose) pairs pass the horizontal pre-filter (pose within
    ``MAX_REACH_PREFILTER`` of the arm axis): the work and, bounded above, the memory of
    :func:`reach_sets`. Counted with a k-d tree, nothing per pair is allocated."""
    if len(stations) == 0 or len(poses) == 0:
        return 0
    base = arm_base_pose(platform, stations)
    tree = cKDTree(np.asarray(poses, float)[:, :2])
    return int(np.sum(tree.query_ball_point(base[:, :2], MAX_REACH_PREFILTER, return_length=True)))


# [bytes] peak-memory model of site planning (whole process), fitted above benchmarks/bench_site.py's
# long walls: 232, 333, 445 MB measured at 75, 150, 300 m (4669, 9345, 18669 bricks)
MEMORY_BASE = 170 * 1024 ** 2  # interpreter, catalogue, robot, layout of a small plan
MEMORY_PER_BRICK = 13_000  # layout tables, supports, per-stop state, routes
MEMORY_PER_PAIR = 12  # reach pairs kept (int32 index + bool) and the per-block IK temporaries
MEMORY_PER_CANDIDATE = 200


def estimate_peak_memory(n_bricks: int, n_candidates: int, pairs: int) -> int:
    """[bytes] the peak memory site planning is expected to need (``MEMORY_*`` model)."""
    return int(MEMORY_BASE + MEMORY_PER_BRICK * n_bricks + MEMORY_PER_CANDIDATE * n_candidates
               + MEMORY_PER_PAIR * pairs)


def reach_sets(arm, platform, stations: np.ndarray, poses: np.ndarray) -> csr_matrix:
    """Sparse (M, N) bool CSR: pose n (rows of (N, 4) x, y, z, yaw, site frame) reachable from
    station m (rows of (M, 3) x, y, yaw) inside the stop-tolerance margins.

    Near-linear in the wall: a k-d tree over the poses' (x, y) gives each station the poses
    within ``MAX_REACH_PREFILTER`` of its arm axis, or the outer edge of the wrist's annulus
    (:func:`wrist_annulus`) when nearer (a few hundred bricks on any wall, however long),
    only those pairs go through the batch IK, and only the reachable ones are stored
    (int32 column indices). The dense M x N matrix this replaces grew with the wall length
    squared (issue 19 §2: 4.2 GB at 600 m)."""
    m, n = len(stations), len(poses)
    if m == 0 or n == 0:
        return csr_matrix((m, n), dtype=bool)
    poses = np.asarray(poses, float)
    base = arm_base_pose(platform, stations)
    tree = cKDTree(poses[:, :2])
    # no farther than the wrist's annulus reaches (nothing beyond it passes the IK)
    radius = min(MAX_REACH_PREFILTER, wrist_annulus(reach_arm(arm, platform))[1] + ANNULUS_SLACK)
    counts = tree.query_ball_point(base[:, :2], radius, return_length=True)
    row_counts = np.zeros(m, np.int64)
    cols_out = []
    m0 = 0
    while m0 < m:  # station blocks of about PAIR_CHUNK pre-filtered pairs
        csum = np.cumsum(counts[m0:])
        m1 = m0 + max(1, int(np.searchsorted(csum, PAIR_CHUNK, side="right")))
        lists = tree.query_ball_point(base[m0:m1, :2], radius)
        lens = counts[m0:m1]
        si = np.repeat(np.arange(m0, m1, dtype=np.int64), lens)
        pi = np.fromiter(itertools.chain.from_iterable(lists), np.int64, int(lens.sum()))
        ok = reach_pairs(arm, platform, stations, poses, si, pi)
        row_counts[m0:m1] = np.bincount(si[ok] - m0, minlength=m1 - m0)
        cols_out.append(pi[ok].astype(np.int32))  # row-major already: si is sorted
        m0 = m1
    # CSR directly from the row-sorted pairs: indptr from the row counts, no row array kept
    indptr = np.zeros(m + 1, np.int64)
    np.cumsum(row_counts, out=indptr[1:])
    cols = np.concatenate(cols_out)
    del cols_out
    out = csr_matrix((np.ones(len(cols), bool), cols, indptr), shape=(m, n))
    out.sort_indices()
    return out


def reach_matrix(arm, platform, stations: np.ndarray, poses: np.ndarray) -> np.ndarray:
    """(M, N) dense bool of :func:`reach_sets`, for small M x N (one stop against a pallet's
    slots)."""
    return reach_sets(arm, platform, stations, poses).toarray()


def reach_row(reach: csr_matrix, m: int) -> np.ndarray:
    """Column indices (sorted) reachable from row m of a :func:`reach_sets` matrix."""
    return reach.indices[reach.indptr[m]:reach.indptr[m + 1]]


def _local(base: np.ndarray, pose: np.ndarray) -> tuple[float, float, float, float]:
    dx, dy = pose[0] - base[0], pose[1] - base[1]
    c, s = math.cos(base[3]), math.sin(base[3])
    lx, ly = c * dx + s * dy, -s * dx + c * dy
    return lx, ly, pose[2] - base[2], pose[3] - base[3]

