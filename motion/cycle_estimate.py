"""A fast estimate of a brick cycle's transfers, for choosing where things stand (issue 18, item 3).

The site planner and the program generator compare many candidate pallet spots and mortar
applicator mounts; building and sampling a blended cycle (:mod:`motion.cycle_blend`) for each
would take seconds. This module estimates the three free transfers of a cycle from the joint
positions alone:

    return          place (above the band) -> pick (above the band)
    transfer        pick (above the band)  -> mortar pass start
    transfer_place  mortar pass end        -> place (above the band)

each as the slowest joint's rest-to-rest time (:func:`motion.profiles.rest_to_rest_duration`)
under the joint limits scaled by the transfer fractions (what the blend respects). The blend is
faster than rest-to-rest, but by a similar share on every leg, so the estimate ranks layouts
the way the executed cycle does; it is an estimate, not a bound (:mod:`motion.cycle_bound` is
the bound). Poses are brick centres (x, y, z [m], yaw [rad]) in the arm base frame; a brick is
symmetric under a half turn, so the yaw with the smaller wrist roll is used.
"""
from __future__ import annotations

import numpy as np

from motion.arm import Arm
from motion.profiles import rest_to_rest_duration


def brick_joints(arm: Arm, xyzyaw) -> tuple[np.ndarray, np.ndarray]:
    """(q (N, 5), ok (N,)) holding bricks at (N, 4) arm-frame poses, gripper vertical (the
    half-turn yaw that keeps the wrist roll smaller)."""
    b = np.atleast_2d(np.asarray(xyzyaw, float)).copy()
    t1 = np.arctan2(b[:, 1], b[:, 0])
    roll = np.abs(np.remainder(t1 - b[:, 3] + np.pi, 2 * np.pi) - np.pi)
    b[:, 3] = np.where(roll <= np.pi / 2, b[:, 3], b[:, 3] + np.pi)
    return arm.inverse_batch(arm.brick_tool_pose_batch(b))


def mortar_joints(arm: Arm, station, pass_length: float) -> tuple[np.ndarray, np.ndarray] | None:
    """(q at the pass's start (5,), q at its end (5,)) for an applicator at ``station`` (x, y, z,
    pass yaw) in the arm base frame, or None when the arm does not reach the pass."""
    x, y, z, yaw = (float(v) for v in station)
    h = 0.5 * pass_length
    c, s = np.cos(yaw), np.sin(yaw)
    q, ok = brick_joints(arm, [[x - h * c, y - h * s, z, yaw], [x + h * c, y + h * s, z, yaw]])
    if not ok.all():
        return None
    return q[0], q[1]


def leg_times(arm: Arm, qa: np.ndarray, qb: np.ndarray, scales=(1.0, 1.0, 1.0)) -> np.ndarray:
    """(N,) [s] rest-to-rest time of the slowest joint from qa (N, 5) to qb (N, 5) (or (5,)),
    under the joint limits scaled by ``scales`` (velocity, acceleration, jerk fractions)."""
    sv, sa, sj = scales
    d = np.abs(np.atleast_2d(qb) - np.atleast_2d(qa))
    t = rest_to_rest_duration(d, arm.v_max * sv, arm.a_max * sa, arm.j_max * sj)
    return t.max(axis=1)


def transfer_times(arm: Arm, picks, places, mortar: tuple[np.ndarray, np.ndarray] | None,
                   band: float = 0.0, scales=(1.0, 1.0, 1.0)) -> np.ndarray:
    """(N,) [s] estimated transfer time (return + transfer + transfer_place) of the cycles
    picking ``picks[i]`` and placing ``places[i]`` ((N, 4) arm-frame brick poses; the return
    into pick i comes from place i, which over a station's cycles sums the same as from place
    i - 1 when the pallet lies to one side of the work), through the mortar pass ``mortar``
    (:func:`mortar_joints`; None: no pass), the lines' ``band`` [m] above pick and place.
    Unreachable poses cost inf."""
    qp, okp = line_top_joints(arm, picks, band)
    ql, okl = line_top_joints(arm, places, band)
    return np.where(okp & okl, transfer_times_q(arm, qp, ql, mortar, scales), np.inf)


def line_top_joints(arm: Arm, poses, band: float) -> tuple[np.ndarray, np.ndarray]:
    """:func:`brick_joints` of (N, 4) arm-frame brick poses lifted by ``band`` [m]."""
    p = np.atleast_2d(np.asarray(poses, float)).copy()
    p[:, 2] += band
    return brick_joints(arm, p)


def transfer_times_q(arm: Arm, qp: np.ndarray, ql: np.ndarray, mortar, scales=(1.0, 1.0, 1.0)) -> np.ndarray:
    """:func:`transfer_times` from the joints at the tops of the pick and place lines (N, 5)."""
    t = leg_times(arm, ql, qp, scales)
    if mortar is None:
        return t + leg_times(arm, qp, ql, scales)
    return t + leg_times(arm, qp, mortar[0], scales) + leg_times(arm, mortar[1], ql, scales)


CALIBRATION_BRICKS = 3  # blended cycles built to calibrate blended_cycle_times


def stop_params(params):
    """The stop-at-every-phase cycle on the blended cycle's geometry: rest-to-rest lines of the
    clearance band (:attr:`motion.pickplace.CycleParams.band`) and PTP transfers between the
    band tops, whose durations :func:`motion.pickplace.cycle_times` gives in closed form."""
    from dataclasses import replace

    band = params.band
    return replace(params, transfer_method="ptp", approach_height=band, retract_height=band,
                   clearance_band=None)


def band_top_joints(arm: Arm, T, params, pick_T=None) -> np.ndarray:
    """(5,) the joints at the top of the clearance band above tool pose ``T`` (4, 4), the
    half-turn that :func:`motion.pickplace.brick_cycle` chooses (given the cycle's ``pick_T``
    under ``params.place_turn_limit``): where a cycle placing at ``T`` ends and the next one
    starts from."""
    from motion.pickplace import _choose, _lift

    band = params.band
    ref = None
    if pick_T is not None and params.place_turn_limit is not None:
        ref = _choose(arm, np.asarray(pick_T, float), params, (params.approach_height, params.retract_height))
    return arm.inverse(_lift(_choose(arm, np.asarray(T, float), params, (band,), ref=ref), band))


def blend_ratios(arm: Arm, cases) -> dict[str, float]:
    """Phase name -> (blended / stopped duration) summed over ``cases``: (pick_T, place_T
    (4, 4) tool poses in the arm base frame, start_q (5,) or None, the stopped cycle's phase
    durations {name: [s]}, the blended cycle's :class:`motion.pickplace.CycleParams`) each;
    every blended cycle (:func:`motion.pickplace.brick_cycle`) is built and measured. A phase
    missing from the cases keeps the ratio 1."""
    from motion.pickplace import brick_cycle

    blended: dict[str, float] = {}
    stopped: dict[str, float] = {}
    for pick_T, place_T, q0, stop, params in cases:
        cyc = brick_cycle(arm, pick_T, place_T, params, start_q=q0)
        for name, d in cyc.breakdown().items():
            if name in stop:
                blended[name] = blended.get(name, 0.0) + d
                stopped[name] = stopped.get(name, 0.0) + float(stop[name])
    return {k: blended[k] / stopped[k] for k in stopped if stopped[k] > 0}


def apply_ratios(ct, ratios: dict[str, float]):
    """The :class:`motion.pickplace.CycleTimes` ``ct`` with each phase scaled by its ratio
    (:func:`blend_ratios`)."""
    from motion.pickplace import CycleTimes

    phases = {k: v * ratios.get(k, 1.0) for k, v in ct.phases.items()}
    total = np.sum(np.stack(list(phases.values())), axis=0) if phases else ct.duration
    return CycleTimes(total, phases, ct.ok, ct.reason)


def blended_cycle_times(arm: Arm, pick_T, place_T, params, start_q=None, chain: bool = False):
    """:func:`motion.pickplace.cycle_times` of blended cycles (``params.transfer_method ==
    "blend"``), which stop only at the grip, the placement and the release.

    The stop-at-every-phase durations (:func:`stop_params`) are computed for every brick in
    closed form, then scaled phase by phase by what blending saves on ``CALIBRATION_BRICKS``
    bricks (evenly spread over the reachable ones) whose blended cycle (:mod:`motion.cycle_blend`)
    is built and measured (:func:`blend_ratios`): an estimate (a few per cent,
    ``tests/motion/test_cycle_estimate.py``), not a bound."""
    from motion.pickplace import cycle_times

    ct = cycle_times(arm, pick_T, place_T, stop_params(params), start_q=start_q, chain=chain)
    pick_T = np.asarray(pick_T, float).reshape(-1, 4, 4)
    place_T = np.asarray(place_T, float).reshape(-1, 4, 4)
    good = np.flatnonzero(ct.ok)
    if good.size == 0:
        return ct
    sample = np.unique(np.linspace(0, good.size - 1, min(good.size, CALIBRATION_BRICKS)).round().astype(int))
    cases = []
    for i in good[sample]:
        if chain and i > 0:
            q0 = band_top_joints(arm, place_T[i - 1], params, pick_T[i - 1])
        else:
            q0 = None if start_q is None else np.asarray(start_q, float)
        cases.append((pick_T[i], place_T[i], q0, {k: v[i] for k, v in ct.phases.items()}, params))
    return apply_ratios(ct, blend_ratios(arm, cases))
