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


def release_pose(arm: Arm, T, params, pick_T=None) -> np.ndarray:
    """(4, 4) the tool pose a cycle placing at ``T`` (4, 4) releases its brick at: the half turn
    :func:`motion.pickplace.brick_cycle` chooses (its ``poses["place"]``, given the cycle's
    ``pick_T`` under ``params.place_turn_limit``). A chained blended cycle begins there, at rest:
    the next cycle's ``after``."""
    from motion.pickplace import _choose

    lifts = (params.approach_height, params.retract_height)
    ref = None
    if pick_T is not None and params.place_turn_limit is not None:
        ref = _choose(arm, np.asarray(pick_T, float), params, lifts)
    return _choose(arm, np.asarray(T, float), params, lifts + (params.settle_height,), ref=ref)


def band_top_joints(arm: Arm, T, params, pick_T=None) -> np.ndarray:
    """(5,) the joints at the top of the clearance band above tool pose ``T`` (4, 4), the
    half-turn of :func:`release_pose` (given the cycle's ``pick_T``): where a cycle placing at
    ``T`` leaves the arm once its place retract has run."""
    from motion.pickplace import _lift

    return arm.inverse(_lift(release_pose(arm, T, params, pick_T), params.band))


def blend_ratios(arm: Arm, cases) -> dict[str, float]:
    """Phase name -> (blended / stopped duration) summed over ``cases``: (pick_T, place_T
    (4, 4) tool poses in the arm base frame, start_q (5,) or None, the stopped cycle's phase
    durations {name: [s]}, the blended cycle's :class:`motion.pickplace.CycleParams`[, after])
    each; every blended cycle (:func:`motion.pickplace.brick_cycle`) is built and measured. With
    ``after`` (4, 4; the previous brick's :func:`release_pose`, ``start_q`` its joints there) the
    cycle is built as the executor chains it: it begins with that brick's place retract blended
    into the return and ends at its own release, so the ``place_retract`` ratio is the chained
    retract's (the stopped durations' ``place_retract`` is the previous brick's). A phase
    missing from the cases keeps the ratio 1."""
    from motion.pickplace import brick_cycle

    blended: dict[str, float] = {}
    stopped: dict[str, float] = {}
    for case in cases:
        pick_T, place_T, q0, stop, params = case[:5]
        after = case[5] if len(case) > 5 else None
        cyc = brick_cycle(arm, pick_T, place_T, params, start_q=q0, after=after, retract=after is None)
        for name, d in cyc.breakdown().items():
            if name in stop:
                blended[name] = blended.get(name, 0.0) + d
                stopped[name] = stopped.get(name, 0.0) + float(stop[name])
    return {k: blended[k] / stopped[k] for k in stopped if stopped[k] > 0}


def apply_ratios(ct, ratios: dict[str, float], alone=None):
    """The :class:`motion.pickplace.CycleTimes` ``ct`` with each phase scaled by its ratio
    (:func:`blend_ratios`). ``alone`` (N,) bool: the bricks whose place retract runs on its own,
    from rest to rest (a station's last brick, before a lintel): their ``place_retract`` keeps
    the stopped duration (what :func:`motion.pickplace.retract_cycle` runs); the others' is the
    chained retract's (ratio ``place_retract``)."""
    from motion.pickplace import CycleTimes

    phases = {k: v * ratios.get(k, 1.0) for k, v in ct.phases.items()}
    if alone is not None and "place_retract" in phases:
        phases["place_retract"] = np.where(np.asarray(alone, bool), ct.phases["place_retract"],
                                           phases["place_retract"])
    total = np.sum(np.stack(list(phases.values())), axis=0) if phases else ct.duration
    return CycleTimes(total, phases, ct.ok, ct.reason)


def chained_case(arm: Arm, pick_T, place_T, prev_pick_T, prev_place_T, stop: dict, params) -> tuple:
    """A :func:`blend_ratios` case of the cycle picking ``pick_T`` and placing ``place_T`` (4, 4)
    chained after the cycle of ``prev_pick_T`` / ``prev_place_T`` at the same stop (it begins
    with that brick's retract from rest at its release); ``stop`` its stopped phase durations."""
    after = release_pose(arm, prev_place_T, params, prev_pick_T)
    return (pick_T, place_T, arm.inverse(after), stop, params, after)


def calibration_rows(n: int, chainable, count: int = CALIBRATION_BRICKS) -> np.ndarray:
    """Indices of ``count`` rows evenly spread over the ``n`` candidates, taken among
    the ``chainable`` ones (n,) bool (a cycle of the same stop before them) where there are any:
    most cycles run chained, and a chained cycle's retract and return are what the calibration
    must measure."""
    chainable = np.asarray(chainable, bool)
    pool = np.flatnonzero(chainable) if chainable.any() else np.arange(n)
    if pool.size == 0:
        return pool
    k = np.unique(np.linspace(0, pool.size - 1, min(pool.size, count)).round().astype(int))
    return pool[k]


def blended_cycle_times(arm: Arm, pick_T, place_T, params, start_q=None, chain: bool = False,
                        last_alone: bool = True):
    """:func:`motion.pickplace.cycle_times` of blended cycles (``params.transfer_method ==
    "blend"``), which stop only at the grip, the placement and the release.

    The stop-at-every-phase durations (:func:`stop_params`) are computed for every brick in
    closed form, then scaled phase by phase by what blending saves on ``CALIBRATION_BRICKS``
    bricks (evenly spread over the reachable ones) whose blended cycle (:mod:`motion.cycle_blend`)
    is built and measured (:func:`blend_ratios`): an estimate (a few per cent,
    ``tests/motion/test_cycle_estimate.py``), not a bound. With ``chain`` the cycles run as the
    executor chains them at one stop (:mod:`sim.execute.phases.brick`): each after the first
    begins with the previous brick's place retract blended into its return, so the calibration
    builds chained cycles and every retract but the last is the chained one's; ``last_alone``:
    the last brick's retract runs on its own (the stop's last brick; False: the next cycle, at
    the same stop, takes it). Without ``chain`` every cycle starts from ``start_q`` at rest and
    retracts on its own."""
    from motion.pickplace import cycle_times

    ct = cycle_times(arm, pick_T, place_T, stop_params(params), start_q=start_q, chain=chain)
    pick_T = np.asarray(pick_T, float).reshape(-1, 4, 4)
    place_T = np.asarray(place_T, float).reshape(-1, 4, 4)
    good = np.flatnonzero(ct.ok)
    if good.size == 0:
        return ct
    chainable = np.zeros(good.size, bool)
    chainable[1:] = chain
    cases = []
    for j in calibration_rows(good.size, chainable):
        i = good[j]
        stop = {k: v[i] for k, v in ct.phases.items()}
        if chainable[j]:
            p = good[j - 1]
            stop["place_retract"] = ct.phases["place_retract"][p]  # the previous brick's, run here
            cases.append(chained_case(arm, pick_T[i], place_T[i], pick_T[p], place_T[p], stop, params))
        else:
            q0 = None if start_q is None else np.asarray(start_q, float)
            cases.append((pick_T[i], place_T[i], q0, stop, params))
    alone = np.ones(len(ct.ok), bool)
    if chain:
        alone[:] = False
        if last_alone:
            alone[good[-1]] = True
    return apply_ratios(ct, blend_ratios(arm, cases), alone)
