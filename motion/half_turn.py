"""The half turn a held brick is taken at (``CycleParams.symmetric_brick``): a brick is symmetric
under a half turn about the vertical, so each tool pose may be flipped by pi to keep the wrist roll
theta5 small, within the place turn limit from the pick; a tie (the two rolls' sizes within
``TIE_ROLL``: a pose straight across the column, theta5 = +-pi/2 either way) takes the roll nearer
the mortar pass's. Used by :mod:`motion.pickplace` (re-exported there) for the sampled cycle and the
batch estimate alike. Poses (4, 4) in the arm base frame, gripper vertical; angles [rad].
"""
from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np

from motion.arm import Arm
from motion.errors import UnreachableError

if TYPE_CHECKING:
    from motion.pickplace import CycleParams

TIE_ROLL = 0.02  # [rad] |theta5| of the two half turns this close: a tie (a base 10 mm off turns the column ~7 mrad)


def _lift(T: np.ndarray, dz: float) -> np.ndarray:
    T = T.copy()
    T[2, 3] += dz
    return T


def _flip(T: np.ndarray) -> np.ndarray:
    """The same brick pose turned by pi about the vertical (tool n axis)."""
    F = T.copy()
    F[:3, 1] = -T[:3, 1]
    F[:3, 2] = -T[:3, 2]
    return F


def tool_yaw(T: np.ndarray) -> np.ndarray:
    """[rad] the yaw of the brick held at tool pose(s) ``T`` (..., 4, 4) (gripper vertical,
    :meth:`motion.arm.Arm.brick_tool_pose`; a flip adds pi)."""
    T = np.asarray(T, float)
    return np.arctan2(-T[..., 1, 2], -T[..., 0, 2])


def _turn(T: np.ndarray, ref: np.ndarray | None) -> np.ndarray:
    """[rad] |yaw(T) - yaw(ref)| wrapped into [0, pi] (0 without ``ref``)."""
    if ref is None:
        return np.zeros(np.shape(T)[:-2])
    d = tool_yaw(T) - tool_yaw(ref)
    return np.abs(np.remainder(d + np.pi, 2 * np.pi) - np.pi)


def _pass_roll(arm: Arm, params: CycleParams, end: bool) -> float | None:
    """[rad] theta5 at the mortar pass's start (``end``: its end); None: no pass, out of reach."""
    if not params.mortar or params.mortar_station is None:
        return None
    try:
        A, B = _mortar_poses(arm, params)
        return float(arm.inverse(B if end else A)[4])
    except UnreachableError:
        return None


def _choose(arm: Arm, T: np.ndarray, params: CycleParams, lifts=(), ref: np.ndarray | None = None) -> np.ndarray:
    """T or its flip, whichever is reachable (also lifted by ``lifts``) with the smaller |theta5|;
    with ``ref`` (the pick's chosen tool pose) and ``params.place_turn_limit``, a flip that keeps
    the held brick's turn from ``ref`` within the limit comes first. A tie (|theta5| within
    ``TIE_ROLL``: straight across the column, +-pi/2 either way) takes the roll nearer the
    mortar pass's (a pick its start's, a place, ``ref`` given, its end's): the wrist does not
    turn half a turn to the pass and back, and a base measured a millimetre off chooses alike
    (session 16: the garden's planned base took the slow turn on ~20 bricks, 1.5-1.8 s a leg)."""
    cands = [T, _flip(T)] if params.symmetric_brick else [T]
    limit = params.place_turn_limit
    found, err = [], None
    for C in cands:
        try:
            q = arm.inverse(C)
            for dz in lifts:
                arm.inverse(_lift(C, dz))
        except UnreachableError as exc:
            err = exc
            continue
        over = 0.0 if ref is None or limit is None else float(_turn(C, ref) > limit + 1e-9)
        found.append((over, abs(q[4]), float(q[4]), C))
    if not found:
        raise err  # type: ignore[misc]
    if len(found) == 1:
        return found[0][3]
    (o0, a0, r0, C0), (o1, a1, r1, C1) = found
    if o0 != o1:
        return C0 if o0 < o1 else C1
    roll = _pass_roll(arm, params, ref is not None) if abs(a0 - a1) <= TIE_ROLL else None
    if roll is not None:
        return C1 if abs(r1 - roll) < abs(r0 - roll) else C0
    return C1 if a1 < a0 else C0


def _mortar_poses(arm: Arm, params: CycleParams) -> tuple[np.ndarray, np.ndarray]:
    x, y, z, yaw = params.mortar_station
    h = 0.5 * params.mortar_pass_length
    c, s = math.cos(yaw), math.sin(yaw)
    A = arm.brick_tool_pose(x - h * c, y - h * s, z, yaw)
    B = arm.brick_tool_pose(x + h * c, y + h * s, z, yaw)
    if params.symmetric_brick:
        try:
            qa = arm.inverse(A)
            arm.inverse(B)
            keep = abs(qa[4]) <= math.pi / 2
        except UnreachableError:
            keep = False
        if not keep:
            A, B = _flip(A), _flip(B)
    return A, B


def _flip_batch(T: np.ndarray) -> np.ndarray:
    F = T.copy()
    F[:, :3, 1:3] *= -1.0
    return F


def _choose_batch(arm: Arm, T: np.ndarray, params: CycleParams, lifts,
                  ref: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Vectorised :func:`_choose` (``ref`` (N, 4, 4) the picks' chosen poses): (poses (N,4,4),
    q (N,5), ok (N,))."""
    def reach(C):
        q, ok = arm.inverse_batch(C)
        for dz in lifts:
            L = C.copy()
            L[:, 2, 3] += dz
            ok &= arm.inverse_batch(L)[1]
        return q, ok
    q, ok = reach(T)
    if not params.symmetric_brick:
        return T, q, ok
    F = _flip_batch(T)
    qf, okf = reach(F)
    smaller = np.abs(qf[:, 4]) < np.abs(q[:, 4])
    roll = _pass_roll(arm, params, ref is not None)
    if roll is not None:  # a tie: the roll nearer the mortar pass's (module docstring)
        tie = np.abs(np.abs(qf[:, 4]) - np.abs(q[:, 4])) <= TIE_ROLL
        smaller = np.where(tie, np.abs(qf[:, 4] - roll) < np.abs(q[:, 4] - roll), smaller)
    if ref is not None and params.place_turn_limit is not None:
        lim = params.place_turn_limit + 1e-9
        over, over_f = _turn(T, ref) > lim, _turn(F, ref) > lim
        smaller = np.where(over == over_f, smaller, over & ~over_f)
    use_f = okf & (~ok | smaller)
    return np.where(use_f[:, None, None], F, T), np.where(use_f[:, None], qf, q), ok | okf
