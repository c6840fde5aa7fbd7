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

import math

import numpy as np

from motion.arm import Arm
from motion.clear_lift import PROFILE_SAMPLES, phased_times as _phased_times, r2r as _r2r
from motion.profiles import rest_to_rest_duration, rest_to_rest_position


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
    b = np.array([[x - h * c, y - h * s, z, yaw], [x + h * c, y + h * s, z, yaw]])
    # one half turn for the whole pass, the start's (as motion.half_turn._mortar_poses builds it):
    # the roll runs on along the line, it does not flip between its ends
    t1 = math.atan2(b[0, 1], b[0, 0])
    if abs(math.remainder(t1 - yaw, 2 * math.pi)) > math.pi / 2:
        b[:, 3] += math.pi
    q, ok = arm.inverse_batch(arm.brick_tool_pose_batch(b))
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


CLEAR_SAMPLES = 24  # points along a free leg's joint-space line where the masonry's floor is taken
LIFT = 1  # the lift joint d2
HOLD_OVERSHOOTS = (0.0, 0.015, 0.04)  # [m] held tool heights over the floor tried, as motion.blend_clear.OVERSHOOTS


def clearing_time(arm: Arm, qa: np.ndarray, qb: np.ndarray, masonry, scales=(1.0, 1.0, 1.0)) -> tuple[float, float]:
    """(the rest-to-rest time of the free leg qa -> qb (5,) [s] as :func:`leg_times` gives it,
    the estimated time of the same leg kept above ``masonry`` (a
    :class:`motion.blend_clear.Masonry` in the arm base frame; None: the first)).

    The leg's joint-space line is sampled; where the tool (the held box, or the open jaws)
    passes below the masonry's floor and that floor is higher than both ends (a leg over a
    wall), the leg is timed as :func:`motion.blend_phase.phased_segment` builds it (issue 18,
    session 15; the session 13 estimate made the swing wait until the lift was all the way up
    and descend only after the last floor, ~1.8x the built extra on the garden's top courses):
    the other joints run their own rest-to-rest move (the slowest's profile, their way along
    the line in proportion); the lift rises at once to rest at a height above the highest floor
    (or :data:`HOLD_OVERSHOOTS` higher: the shortest is kept) and the swing waits only as long
    as it would reach a floor before the rising lift is above it; the lift starts down as late
    as every floor still ahead lets it (:func:`_phased_time`). inf where the lift would rise
    past its range. An estimate like the rest of this module (``tests/motion/
    test_cycle_estimate_masonry.py`` compares it with the built motion), not a bound."""
    from motion.pickplace import tool_yaw  # noqa: PLC0415

    sv, sa, sj = scales
    v, a, j = arm.v_max * sv, arm.a_max * sa, arm.j_max * sj
    qa, qb = np.asarray(qa, float), np.asarray(qb, float)
    per = rest_to_rest_duration(np.abs(qb - qa), v, a, j)
    t_all = float(per.max())
    if masonry is None or len(masonry.centres) == 0:
        return t_all, t_all
    s = np.linspace(0.0, 1.0, CLEAR_SAMPLES)
    Q = qa[None, :] + s[:, None] * (qb - qa)[None, :]
    T = arm.forward_batch(Q)
    g = masonry.floor(T[:, :3, 3], tool_yaw(T), floor_below=CLEAR_FLOOR_BELOW)
    return _clear_over(arm, qa, qb, per, Q, T, g, (v, a, j))


CLEAR_FLOOR_BELOW = 1.0  # [m] clearing_time's floor_below (Masonry.floor): boxes lower than that under a leg are not weighed


def clearing_times(arm: Arm, qa: np.ndarray, qb: np.ndarray, floors, scales=(1.0, 1.0, 1.0)
                   ) -> tuple[np.ndarray, np.ndarray]:
    """:func:`clearing_time` of L legs ``qa`` -> ``qb`` (L, 5) at once: ((L,) plain, (L,) kept
    above the masonry) [s], the same numbers. ``floors(P, yaw, above)`` gives the legs' masonry
    floors (L, S) at their sampled tool points ``P`` (L, S, 3) and held yaws (L, S), as
    :meth:`motion.blend_clear.Masonry.floor` with ``floor_below`` :data:`CLEAR_FLOOR_BELOW`
    would for each leg's masonry (-inf throughout for a leg with none:
    :func:`motion.blend_clear.leg_floors`); it may leave -inf throughout a leg l under which no
    floor is higher than ``above[l]`` (L,), the higher of its ends' tool heights (such a leg is
    not timed over the masonry whatever its floors: ``leg_floors``' ``above``). The legs are
    sampled, the arm's forward kinematics and the floors taken in one batch; only a leg that
    passes below a floor higher than both its ends is timed on its own."""
    from motion.pickplace import tool_yaw  # noqa: PLC0415

    sv, sa, sj = scales
    v, a, j = arm.v_max * sv, arm.a_max * sa, arm.j_max * sj
    qa, qb = np.asarray(qa, float).reshape(-1, 5), np.asarray(qb, float).reshape(-1, 5)
    L = len(qa)
    per = rest_to_rest_duration(np.abs(qb - qa), v, a, j)  # (L, 5)
    plain = per.max(axis=1) if L else np.zeros(0)
    clear = plain.copy()
    if L == 0:
        return plain, clear
    s = np.linspace(0.0, 1.0, CLEAR_SAMPLES)
    Q = qa[:, None, :] + s[None, :, None] * (qb - qa)[:, None, :]  # (L, S, 5)
    T = arm.forward_batch(Q.reshape(-1, 5)).reshape(L, CLEAR_SAMPLES, 4, 4)
    z = T[:, :, 2, 3]
    ends = np.maximum(z[:, 0], z[:, -1])
    g = np.asarray(floors(T[:, :, :3, 3], tool_yaw(T), ends), float)
    some = (g > z).any(axis=1) & (g.max(axis=1) > ends)
    for l_ in np.flatnonzero(some):
        clear[l_] = _clear_over(arm, qa[l_], qb[l_], per[l_], Q[l_], T[l_], g[l_], (v, a, j))[1]
    return plain, clear


def _clear_over(arm: Arm, qa, qb, per, Q, T, g, limits) -> tuple[float, float]:
    """:func:`clearing_time` of the leg qa -> qb (5,) from its joints' rest-to-rest times
    ``per`` (5,), its samples ``Q`` (S, 5), their tool poses ``T`` (S, 4, 4) and the masonry's
    floor there ``g`` (S,), under the scaled limits ``limits`` (v, a, j) (5,) each."""
    v, a, j = limits
    s = np.linspace(0.0, 1.0, CLEAR_SAMPLES)
    t_all = float(per.max())
    below = np.flatnonzero(g > T[:, 2, 3])
    if below.size == 0 or float(g.max()) <= max(float(T[0, 2, 3]), float(T[-1, 2, 3])):
        # nothing under the leg, or nothing higher than its higher end: the blend keeps that end's
        # height while over the masonry, which the swing's own time covers (measured on the garden:
        # such held motions take no longer than the plain blend)
        return t_all, t_all
    on = np.isfinite(g)
    req = Q[on, LIFT] + (g[on] - T[on, 2, 3]) / arm.k  # the least lift position over each floor
    top = max(float(req.max()), float(qa[LIFT]), float(qb[LIFT]))
    hi = float(arm.joint_limits[LIFT][1])
    if top > hi:
        return t_all, math.inf  # the lift cannot rise over it (motion.blend_clear refuses such a leg)
    H = [i for i in range(len(qa)) if i != LIFT]
    h = H[int(np.argmax(per[H]))]  # the slowest other joint: the swing's pace
    t_swing = _reach_times(abs(float(qb[h] - qa[h])), v[h], a[h], j[h], s[on])
    lift = (v[LIFT], a[LIFT], j[LIFT])
    holds = []
    for rise in HOLD_OVERSHOOTS:
        hold = top + rise / arm.k
        if hold > hi:
            break
        holds.append(hold)
    best = min(_phased_times(qa[LIFT], qb[LIFT], holds, req, t_swing, float(per[H].max()), *lift), default=math.inf)
    return t_all, max(best, t_all)


def _reach_times(D: float, v: float, a: float, j: float, frac: np.ndarray) -> np.ndarray:
    """(M,) [s] the times at which the rest-to-rest move of ``D``
    (:func:`motion.profiles.rest_to_rest_position`) has covered the fractions ``frac`` (M,) of
    its way."""
    T = _r2r(D, v, a, j)
    if D <= 0 or T <= 0:
        return np.zeros(np.shape(frac))
    tt = np.linspace(0.0, T, PROFILE_SAMPLES)
    return np.interp(np.clip(frac, 0.0, 1.0) * D, rest_to_rest_position(D, v, a, j, tt), tt)


def _phased_time(qa: float, qb: float, hold: float, req: np.ndarray, t_swing: np.ndarray, T_swing: float,
                 v: float, a: float, j: float) -> float:
    """[s] the phased clearing motion's time (:func:`motion.blend_phase.phased_segment`): the
    lift from ``qa`` up to rest at ``hold`` [m] and down to ``qb``, over the swing that reaches
    the floors needing the lift at ``req`` (M,) [m] at ``t_swing`` (M,) [s] of its own
    ``T_swing`` [s]. The swing waits (from its first floor the lift is not yet above) the
    longest the rising lift is late; the lift starts down once every floor still ahead lies
    below its descent, and not before it is up."""
    D_up, D_dn = hold - qa, hold - qb
    up = _r2r(D_up, v, a, j)
    dn = _r2r(D_dn, v, a, j)
    tt = np.linspace(0.0, up, PROFILE_SAMPLES)
    rise = np.interp(req - qa, rest_to_rest_position(D_up, v, a, j, tt), tt)  # the lift above req from then
    rise = np.where(req <= qa, 0.0, rise)
    late = np.maximum(rise - t_swing, 0.0)
    wait = float(late.max(initial=0.0))
    if wait > 0:
        first = int(np.flatnonzero(late > 0)[0])
        t_swing = np.where(np.arange(len(t_swing)) >= first, t_swing + wait, t_swing)
    td = np.linspace(0.0, dn, PROFILE_SAMPLES)
    # the descent stays above req until the way it has covered reaches hold - req
    fall = np.interp(hold - req, rest_to_rest_position(D_dn, v, a, j, td), td)
    fall = np.where(req <= qb, np.inf, fall)
    t_down = max(float((t_swing - fall).max(initial=-np.inf)), up)
    return max(T_swing + wait, t_down + dn)


FREE_LEGS = ("return", "transfer", "transfer_place")


def free_leg_ends(arm: Arm, pick_T, place_T, params):
    """The joint ends of the N cycles' free legs: ``(q_pick, q_place, mortar, ok)``, the (N, 5)
    joints at the band's top over each pick and place (the half turns chosen as
    :func:`motion.pickplace.cycle_times` chooses them), the mortar pass's (start, end) joints
    (None: no pass, or out of reach) and the (N,) mask of cycles whose poses are all in reach.
    ``pick_T``, ``place_T``: (N, 4, 4) tool poses, arm base frame."""
    from motion.pickplace import _choose_batch, _mortar_poses  # noqa: PLC0415

    pick_T = np.asarray(pick_T, float).reshape(-1, 4, 4)
    place_T = np.asarray(place_T, float).reshape(-1, 4, 4)
    band = params.band
    pick, _, ok_p = _choose_batch(arm, pick_T, params, (band,))
    place, _, ok_l = _choose_batch(arm, place_T, params, (band,), ref=pick)

    def top(T):
        L = T.copy()
        L[:, 2, 3] += band
        return arm.inverse_batch(L)

    (q_pick, okp), (q_place, okl) = top(pick), top(place)
    mortar = None
    if params.mortar:
        try:
            A, B = _mortar_poses(arm, params)
            mortar = (arm.inverse(A), arm.inverse(B))
        except Exception:  # noqa: BLE001 (out of reach: the cycle times say so)
            mortar = None
    return q_pick, q_place, mortar, ok_p & ok_l & okp & okl


def clearing_extras(arm: Arm, pick_T, place_T, params, masonry_of, start_q=None) -> dict[str, np.ndarray]:
    """{free leg: (N,) [s]} the extra rest-to-rest time the legs of the N cycles picking
    ``pick_T`` and placing ``place_T`` ((N, 4, 4) tool poses, arm base frame, chained as
    :func:`motion.pickplace.cycle_times` chains them from ``start_q``) take to keep above the
    masonry laid before each (``masonry_of(i)``: a :class:`motion.blend_clear.Masonry` or None)
    (:func:`clearing_time`); 0 where nothing is under them, nan where a pose is out of reach.

    With a plain ``masonry_of`` the answer is kept per arm (:data:`EXTRAS_MEMO` of them), keyed
    by a digest of every input (the poses, the parameters, ``start_q`` and each cycle's masonry):
    the site planner's pallet spots ask the same cycle over the same masonry again (the house:
    155 of 629 asks); a repeat gets a copy of the same numbers."""
    key = None
    if getattr(masonry_of, "floors", None) is None:
        key = _extras_key(pick_T, place_T, params, masonry_of, start_q)
        memo = arm.__dict__.setdefault("_clearing_extras", {})
        if key in memo:
            return {k: v.copy() for k, v in memo[key].items()}
    out = _clearing_extras(arm, pick_T, place_T, params, masonry_of, start_q)
    if key is not None:
        if len(memo) >= EXTRAS_MEMO:
            del memo[next(iter(memo))]
        memo[key] = {k: v.copy() for k, v in out.items()}
    return out


EXTRAS_MEMO = 4096  # clearing_extras answers kept per arm


def _extras_key(pick_T, place_T, params, masonry_of, start_q) -> bytes:
    """A digest of :func:`clearing_extras`' inputs with a plain ``masonry_of``: the poses, the
    parameters (their repr: every field, floats to the last digit), ``start_q`` and the masonry
    of every cycle (its boxes, held brick and clearance; None where it has none)."""
    import hashlib  # noqa: PLC0415

    pick_T = np.asarray(pick_T, float).reshape(-1, 4, 4)
    h = hashlib.blake2b(digest_size=20)
    h.update(pick_T.tobytes())
    h.update(np.asarray(place_T, float).reshape(-1, 4, 4).tobytes())
    h.update(repr(params).encode())
    h.update(b"-" if start_q is None else np.asarray(start_q, float).tobytes())
    seen: dict[int, int] = {}
    alive = []  # (each masonry kept until the digest is done: no id is reused meanwhile)
    for i in range(len(pick_T)):
        m = masonry_of(i)
        alive.append(m)
        if m is None:
            h.update(b"none")
        elif id(m) in seen:  # (the same object as cycle seen[id]'s)
            h.update(b"same%d" % seen[id(m)])
        else:
            seen[id(m)] = i
            for x in (m.centres, m.half, m.yaw):
                x = np.ascontiguousarray(x, float)
                h.update(repr(x.shape).encode())
                h.update(x.tobytes())
            h.update(repr((tuple(float(v) for v in m.held), float(m.clearance))).encode())
    return h.digest()


def _clearing_extras(arm: Arm, pick_T, place_T, params, masonry_of, start_q=None) -> dict[str, np.ndarray]:
    q_pick, q_place, mortar, ok = free_leg_ends(arm, pick_T, place_T, params)
    N = len(q_pick)
    out = {name: np.zeros(N) for name in FREE_LEGS}
    scales = params.transfer_scales
    batch = getattr(masonry_of, "floors", None)  # (the site schedule's: every brick's masonry at once)
    legs: list[tuple[str, int, np.ndarray, np.ndarray]] = []
    owner: list = []  # each leg's masonry (plain masonry_of), or its row (batch)
    for i in range(N):
        if not ok[i]:
            for name in FREE_LEGS:
                out[name][i] = np.nan
            continue
        if batch is None:
            m = masonry_of(i)
            if m is None or len(m.centres) == 0:
                continue
        elif not masonry_of.any_laid(i):
            continue
        prev = q_place[i - 1] if i > 0 else (None if start_q is None else np.asarray(start_q, float))
        ends = {"return": (prev, q_pick[i])}
        if mortar is not None:
            ends["transfer"] = (q_pick[i], mortar[0])
            ends["transfer_place"] = (mortar[1], q_place[i])
        else:
            ends["transfer"] = (q_pick[i], q_place[i])
        for name, (qa, qb) in ends.items():
            if qa is None:
                continue
            legs.append((name, i, qa, qb))
            owner.append(i if batch is not None else m)
    if not legs:
        return out

    def floors(P, yaw, above):
        if batch is not None:
            return batch(np.asarray(owner, np.int64), P, yaw, CLEAR_FLOOR_BELOW, above=above)
        from motion.blend_clear import leg_floors  # noqa: PLC0415

        g = np.full(P.shape[:2], -np.inf)
        groups: dict[int, list[int]] = {}
        for l_, m in enumerate(owner):
            groups.setdefault(id(m), []).append(l_)
        for rows in groups.values():
            m = owner[rows[0]]
            g[rows] = leg_floors(P[rows], yaw[rows], m.centres, m.half, m.yaw, np.tile(m.held, (len(rows), 1)),
                                 m.clearance, CLEAR_FLOOR_BELOW, above=above[rows])
        return g

    plain, clear = clearing_times(arm, np.array([lg[2] for lg in legs]), np.array([lg[3] for lg in legs]), floors,
                                  scales)
    for (name, i, _, _), p_, c_ in zip(legs, plain, clear):
        out[name][i] = c_ - p_
    return out


def add_extras(ct, extras: dict[str, np.ndarray], ratios: dict[str, float] | None = None):
    """The :class:`motion.pickplace.CycleTimes` ``ct`` with each free leg longer by its extra
    (:func:`clearing_extras`), scaled like the leg itself by its blend ratio (``ratios``:
    :func:`blend_ratios`; None: stopped cycles, 1)."""
    from motion.pickplace import CycleTimes  # noqa: PLC0415

    phases = dict(ct.phases)
    total = np.asarray(ct.duration, float).copy()
    for name, x in extras.items():
        if name not in phases:
            continue
        # (nan: out of reach, inf: beyond the lift; the cycle times or the program say so)
        add = np.nan_to_num(np.asarray(x, float), nan=0.0, posinf=0.0) * (1.0 if ratios is None else ratios.get(name, 1.0))
        phases[name] = phases[name] + add
        total = total + add
    return CycleTimes(total, phases, ct.ok, ct.reason)
