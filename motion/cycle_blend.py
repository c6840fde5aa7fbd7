"""The blended brick cycle: stop only where the work needs the arm at rest.

Only the grip, the placement into the mortar and the release need the arm at rest (issue 18).
Everything between is one jerk-limited motion through via states:

    place_retract   linear  (``after``: the previous brick's retract, up its band from rest at
                            its release to the band's top at the retract speed)
    return          blend   from the start (rest, or the previous retract's top at speed) into
                            the pick line, moving down
    pick_approach   linear  the clearance band above the pick, from the approach speed to rest
    grip            dwell   the gripper closes (shortened by the part of the closing that
                            overlaps the approach's last ``grip_overlap`` metres)
    pick_retract    linear  up the band from rest to the retract speed
    transfer        blend   into the mortar pass at the pass speed
    mortar_pass     linear  the pass at its constant speed (the applicator rule's speed)
    transfer_place  blend   into the place line, moving down
    place_approach  linear  down the band to settle_height, slowing to the placement speed
    placement       linear  the last settle_height at the placement speed, to rest
    release         dwell   the jaws open (shortened by the part of the opening that overlaps the
                            retract's first ``release_overlap`` metres:
                            :attr:`motion.pickplace.CycleParams.release_dwell`)
    place_retract   linear  up the band, to rest (the cycle's end; without ``retract`` the
                            cycle ends at the release and the next cycle begins with this line)

Chained cycles (``after``, ``retract=False``) do not stop between bricks either: the place
retract of brick i and the return to the pick of brick i+1 are one motion through the retract's
top at speed. The arm is at rest at every release anyway, so a cycle that runs from the end of
the previous release to the end of its own is loaded into the controller as one program that
starts and ends at rest, and the controller's program is the same as for any other cycle.

Straight lines (``linear``): RMRC support points joined by a cubic spline whose end velocities
are the joint rates of the line's end speeds (:func:`motion.cartesian.moving_line`), kept
inside the clearance band where the gripper is near the pallet or the wall. Free motion
(``blend``): time-synchronised ruckig segments between the lines' end states
(:func:`motion.blend.segment`), continuous in position, velocity and acceleration, within the
joints' speed, acceleration and jerk limits (scaled by the transfer fractions) and the joint
range, and never lower than the band tops they join (they must not cut into the band); given
the masonry laid so far, they keep the held brick (the open jaws on the return) above it
(:func:`motion.blend_clear.clear_segment`: where the plain blend would run down into it, the
lift rises first, holds and descends last). When a
via speed cannot be reached the cycle is built again with lower via speeds, down to rest.

Units: m, rad, s; poses (4, 4) in the arm base frame.
"""
from __future__ import annotations

import logging

import numpy as np

from motion.arm import Arm
from motion.blend import State, within
from motion.blend_clear import Masonry, clear_segment
from motion.cartesian import CartesianLimits, moving_line, reachable_speed
from motion.errors import UnreachableError
from motion.profiles import JointTrajectory, ProfileError

log = logging.getLogger(__name__)

VIA_FACTORS = (1.0, 0.5, 0.25, 0.0)  # via speeds tried, as fractions of the line speeds
BAND_TOL = 0.002  # [m] a blend may dip this far below the lower of the band tops it joins


def _with_v(lim: CartesianLimits, v: float) -> CartesianLimits:
    return CartesianLimits(v=v, a=lim.a, j=lim.j, omega=lim.omega, alpha=lim.alpha, zeta=lim.zeta)


def _overlap_time(tr: JointTrajectory, arm: Arm, end: np.ndarray, distance: float) -> float:
    """Time [s] the trajectory spends within ``distance`` [m] of the tool point ``end``."""
    if distance <= 0:
        return 0.0
    P = arm.forward_batch(tr.q[::5])[:, :3, 3]
    far = np.flatnonzero(np.linalg.norm(P - end, axis=1) > distance)
    if far.size == 0:
        return tr.duration
    return max(0.0, tr.duration - float(tr.t[::5][far[-1]]))


def blended_parts(arm: Arm, poses: dict, params, start_q=None, retract: bool = True,
                  masonry: Masonry | None = None) -> list[tuple[str, JointTrajectory, bool, str]]:
    """The cycle's parts (name, trajectory, holding a brick, method) for the key ``poses``
    (built by :func:`motion.pickplace.brick_cycle` with the band as approach and retract
    heights; with ``after_place`` and ``after_retract``, the previous brick's place pose and its
    band's top, the cycle begins with that brick's retract from rest at ``start_q`` (its joints
    at the release) blended into the return). ``retract``: end with this brick's own place
    retract (at rest); False: end at the release. ``masonry``: the laid bricks the free motions
    keep above (:func:`motion.blend_clear.clear_segment`; None: the band tops alone). Raises
    UnreachableError / ProfileError."""
    last_exc: Exception | None = None
    for f in VIA_FACTORS:
        try:
            return _build(arm, poses, params, start_q, f, retract, masonry)
        except (ProfileError, UnreachableError) as exc:
            last_exc = exc
            log.debug("blended cycle with via factor %.2f failed: %s", f, exc)
    raise last_exc  # type: ignore[misc]


def _build(arm: Arm, poses: dict, params, start_q, f: float, retract: bool = True,
           masonry: Masonry | None = None) -> list:
    sv, sa, sj = params.transfer_scales
    vj, aj, jj = arm.v_max * sv, arm.a_max * sa, arm.j_max * sj
    lo, hi = arm.joint_limits[:, 0], arm.joint_limits[:, 1]
    lin, ret = params.linear, params.retract_limits
    slow = _with_v(lin, params.placement_speed)
    sd, dt = params.support_dt, params.dt
    parts: list[tuple[str, JointTrajectory, bool, str]] = []

    def line(Ta, Tb, v0, v1, lim, q0, settle=None):
        mv, t_s = moving_line(arm, Ta, Tb, v0, v1, lim, q0=q0, support_dt=sd, dt=dt, settle=settle)
        return mv.trajectory, t_s

    def free(name, a: State, b: State, holding: bool, z_floor: float) -> None:
        tr = clear_segment(arm, a, b, vj, aj, jj, dt=dt, masonry=masonry, name=name)
        if not within(tr, vj, aj, lo, hi):
            raise ProfileError(f"{name}: the blend leaves the joint limits", path=name)
        z = arm.forward_batch(tr.q[::10])[:, 2, 3]
        if float(z.min()) < z_floor - BAND_TOL:
            raise ProfileError(f"{name}: the blend cuts into the clearance band", path=name)
        parts.append((name, tr, holding, "blend"))

    z = {k: float(T[2, 3]) for k, T in poses.items()}
    band = float(np.linalg.norm(poses["pick_above"][:3, 3] - poses["pick"][:3, 3]))
    # the band's lines must start or stop within their length: 90 % of the reachable speed
    v_in = f * min(lin.v, 0.9 * reachable_speed(band, lin.a, lin.j))
    v_out = f * min(ret.v, 0.9 * reachable_speed(band, ret.a, ret.j))
    band_l = float(np.linalg.norm(poses["place_above"][:3, 3] - poses["place"][:3, 3])) - params.settle_height
    v_in_l = f * min(lin.v, 0.9 * reachable_speed(max(band_l, 1e-4), lin.a, lin.j) + params.placement_speed)
    # the lines first: their end states are the blends' via states
    q_pa = arm.inverse(poses["pick_above"])
    pick_in, _ = line(poses["pick_above"], poses["pick"], v_in, 0.0, lin, q_pa)
    pick_out, _ = line(poses["pick"], poses["pick_retract"], 0.0, v_out, ret, pick_in.q[-1])
    mortar = None
    if params.mortar:
        vm = params.mortar_speed if f > 0 else 0.0
        mortar = _mortar_line(arm, poses["mortar_start"], poses["mortar_end"], vm, _with_v(lin, params.mortar_speed),
                              sd, dt)
    settle = params.settle_height
    q_la = arm.inverse(poses["place_above"])
    if settle > 0:
        place_in, t_settle = line(poses["place_above"], poses["place"], v_in_l, 0.0, lin, q_la,
                                  settle=(settle, params.placement_speed, slow))
    else:
        place_in, t_settle = line(poses["place_above"], poses["place"], v_in, 0.0, lin, q_la)
    place_out = line(poses["place"], poses["place_retract"], 0.0, 0.0, ret, place_in.q[-1])[0] if retract else None

    if "after_place" in poses:
        if start_q is None:
            raise ProfileError("a cycle after a release needs the arm's joints there (start_q)", path="start_q")
        # the previous brick's retract: straight up its band (its top at the retract's via speed)
        band_a = float(np.linalg.norm(poses["after_retract"][:3, 3] - poses["after_place"][:3, 3]))
        v_top = f * min(ret.v, 0.9 * reachable_speed(band_a, ret.a, ret.j))
        lead, _ = line(poses["after_place"], poses["after_retract"], 0.0, v_top, ret, np.asarray(start_q, float))
        parts.append(("place_retract", lead, False, "linear"))
        free("return", State.last(lead), State.first(pick_in), False, min(z["after_retract"], z["pick_above"]))
    elif start_q is not None:
        z_start = float(arm.forward(np.asarray(start_q, float))[2, 3])
        free("return", State.rest(start_q), State.first(pick_in), False, min(z_start, z["pick_above"]))
    parts.append(("pick_approach", pick_in, False, "linear"))
    overlap = min(params.grip_time, _overlap_time(pick_in, arm, poses["pick"][:3, 3], params.grip_overlap))
    parts.append(("grip", _dwell(pick_in.q[-1], params.grip_time - overlap, dt), True, "dwell"))
    parts.append(("pick_retract", pick_out, True, "linear"))
    prev = pick_out
    if mortar is not None:
        free("transfer", State.last(prev), State.first(mortar), True, min(z["pick_retract"], z["mortar_start"]))
        parts.append(("mortar_pass", mortar, True, "linear"))
        prev = mortar
    free("transfer_place" if mortar is not None else "transfer", State.last(prev), State.first(place_in), True,
         min(z["mortar_end"] if mortar is not None else z["pick_retract"], z["place_above"]))
    if settle > 0:
        k = int(round(t_settle / dt))
        k = min(max(k, 1), len(place_in.t) - 2)
        a_part, b_part = place_in.split(k)  # each keeps its support points (the contour buffer's input)
        parts.append(("place_approach", a_part, True, "linear"))
        parts.append(("placement", b_part, True, "linear"))
    else:
        parts.append(("place_approach", place_in, True, "linear"))
    parts.append(("release", _dwell(place_in.q[-1], params.release_dwell, dt), False, "dwell"))
    if place_out is not None:
        parts.append(("place_retract", place_out, False, "linear"))
    return parts


MORTAR_LINES = 32  # mortar passes kept per arm (_mortar_line)


def _mortar_line(arm: Arm, Ta, Tb, vm: float, lim: CartesianLimits, sd: float, dt: float) -> JointTrajectory:
    """The mortar pass's line ``Ta`` -> ``Tb`` entered and left at ``vm`` [m/s] (from the IK at
    its start): every cycle with the applicator on one mount runs the same pass, so it is built
    once per arm and mount (the RMRC conversion is most of a cycle's build) and each cycle gets
    its own copy of the arrays (the same numbers as building it again)."""
    from copy import deepcopy  # noqa: PLC0415

    Ta, Tb = np.asarray(Ta, float), np.asarray(Tb, float)
    key = (Ta.tobytes(), Tb.tobytes(), float(vm), lim, float(sd), float(dt))
    memo = arm.__dict__.setdefault("_mortar_lines", {})
    if key not in memo:
        mv, _ = moving_line(arm, Ta, Tb, vm, vm, lim, q0=arm.inverse(Ta), support_dt=sd, dt=dt)
        if len(memo) >= MORTAR_LINES:
            del memo[next(iter(memo))]
        memo[key] = mv.trajectory
    return deepcopy(memo[key])


def _dwell(q: np.ndarray, duration: float, dt: float) -> JointTrajectory:
    from motion.profiles import sample_times  # noqa: PLC0415

    t = sample_times(max(duration, 0.0), dt)
    zq = np.zeros((len(t), q.size))
    return JointTrajectory(t, np.repeat(q[None], len(t), 0), zq, zq.copy(), kind="dwell")
