"""The brick cycle: pick a brick from a pallet slot, apply mortar, place it in the wall.

Phases (``kind``: ``linear`` = Cartesian line through :mod:`motion.cartesian`, ``joint`` =
phase-synchronised PTP through :mod:`motion.profiles`, ``dwell`` = standing still)::

    return          joint   from start_q (e.g. the previous cycle's end) to above the pick
    pick_approach   linear  down approach_height onto the brick in its pallet slot
    grip            dwell   gripper closes (grip_time)
    pick_retract    linear  up retract_height
    transfer        joint   to the start of the mortar pass
    mortar_pass     linear  the brick's bed face passes over the applicator (mortar_pass_length
                            along the pass direction at mortar_speed)
    transfer_place  joint   to above the place pose
    place_approach  linear  down to settle_height above the place pose
    placement       linear  the last settle_height at placement_speed (into the mortar bed)
    release         dwell   gripper opens (release_time; blended: less what overlaps the retract's
                            first ``release_overlap``, :attr:`CycleParams.release_dwell`)
    place_retract   linear  up retract_height (blended cycles chained brick to brick: at the
                            start of the next cycle, see :func:`brick_cycle`'s ``after``)

All poses are tool poses (4, 4) in the arm base frame with the gripper vertical
(:meth:`motion.arm.Arm.brick_tool_pose`); the tool point is the held brick's centre. A brick is
symmetric under a half turn, so each pose may be flipped by pi about the vertical to keep the
roll axis theta5 small (``CycleParams.symmetric_brick``, :mod:`motion.half_turn`); a tie takes the roll nearer
the mortar pass's.

:func:`brick_cycle` builds the whole sampled joint trajectory of one brick (what the
simulation executes); :func:`cycle_times` computes the same durations and phase breakdown for
many bricks at once from the closed-form profile durations (no sampling), for planning and
the cycle-time / bricks-per-hour figures.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from motion.angles import wrap_angle
from motion.arm import Arm
from motion.cartesian import CartesianLimits, linear_move, start_time
from motion.contour_program import TransferLimits
from motion.contour_program import program as cycle_program
from motion.errors import UnreachableError
from motion.gear import gear_trajectory
from motion.half_turn import (TIE_ROLL, _choose, _choose_batch, _flip, _flip_batch, _mortar_poses,  # noqa: F401
                               _pass_roll, _turn, tool_yaw)
from motion.profiles import (
    DEFAULT_DT,
    JointTrajectory,
    ProfileError,
    concatenate,
    ptp,
    rest_to_rest_duration,
    sample_times,
)

TRANSFER_METHODS = ("ptp", "gear", "blend")
PHASES = ("return", "pick_approach", "grip", "pick_retract", "transfer", "mortar_pass",
          "transfer_place", "place_approach", "placement", "release", "place_retract")
KINDS = {"return": "joint", "pick_approach": "linear", "grip": "dwell", "pick_retract": "linear",
         "transfer": "joint", "mortar_pass": "linear", "transfer_place": "joint",
         "place_approach": "linear", "placement": "linear", "release": "dwell",
         "place_retract": "linear"}


@dataclass(frozen=True)
class CycleParams:
    """Application parameters of a brick cycle, SI units. The KBTS fills them from the
    technology rules (:func:`kbts.program.cycle_params`); these defaults are for tests and tools
    without a catalogue."""

    approach_height: float = 0.15  # [m] above pick and place poses before descending
    retract_height: float = 0.15  # [m] lift after grip / release
    settle_height: float = 0.02  # [m] final placement stroke
    linear: CartesianLimits = field(default_factory=CartesianLimits)  # approach lines (and retract: None below)
    retract: CartesianLimits | None = None  # the retract lines' limits (None: ``linear``)
    placement_speed: float = 0.03  # [m/s] final placement stroke speed
    mortar: bool = True  # do the mortar pass
    # mortar applicator on a bracket at the platform's right side: (x, y, z [m], pass yaw [rad])
    # of the held brick's centre at mid-pass, arm base frame (0.78 m from the column)
    mortar_station: tuple[float, float, float, float] = (-0.20, -0.75, 0.20, 0.0)
    mortar_pass_length: float = 0.30  # [m]
    mortar_speed: float = 0.10  # [m/s]
    transfer_speed: float = 1.0  # [-] fraction of the joint velocity limits for joint transfers (0, 1]
    transfer_acceleration: float | None = None  # [-] of the joint acceleration limits (None: transfer_speed^2)
    transfer_profile: str = "scurve"  # "scurve" | "trapezoid"
    # how the joint transfers run (technology rule trajectory_transfer): "ptp" the phase-
    # synchronised profile from rest to rest, "gear" the paper's electronic gear (motion.gear),
    # "blend" one jerk-limited motion through via points that stops only at the grip, the
    # placement and the release (motion.cycle_blend)
    transfer_method: str = "ptp"
    clearance_band: float | None = None  # [m] straight vertical lines above pick and place when blending (None: approach_height)
    grip_overlap: float = 0.0  # [m] the gripper starts closing this far above the pick (blending)
    # [m] the place retract's first metres that run while the jaws finish opening (blending): the
    # release dwell is release_time less the time the retract's fastest start takes over them
    # (:attr:`release_dwell`)
    release_overlap: float = 0.0
    grip_time: float = 0.4  # [s]
    release_time: float = 0.3  # [s]
    symmetric_brick: bool = True  # flip poses by pi about the vertical to minimise |theta5|
    # [rad] the held brick turns at most this much about the vertical between grip and release
    # where a half turn of the place allows it (technology rule place_turn_limit; None: each pose
    # on its own takes the half turn of the smaller |theta5|). The tool's error in the site frame
    # at the grip (the localisation's offset t) comes back at the release turned by that angle:
    # the brick lands |(I - R) t| = 2 |t| sin(turn / 2) off, 0 without a turn, 2 |t| after half a turn
    place_turn_limit: float | None = None
    support_dt: float = 0.01  # [s] Cartesian support-point interval
    dt: float = DEFAULT_DT  # [s] servo period
    # tool point relative to the brick's centre, brick frame (x along its length, z up) [m]:
    # applied to the pick and place poses by :func:`tool_target`
    pick_offset: tuple[float, float, float] = (0.0, 0.0, 0.0)
    place_offset: tuple[float, float, float] = (0.0, 0.0, 0.0)

    @property
    def retract_limits(self) -> CartesianLimits:
        return self.linear if self.retract is None else self.retract

    @property
    def transfer_scales(self) -> tuple[float, float, float]:
        """(velocity, acceleration, jerk) fractions of the joint limits for the transfers. The
        jerk fraction follows the acceleration's as a time scaling does (a^1.5: s^3 when the
        acceleration fraction is s^2). It used to be s^3 whatever the acceleration: with the
        rules' 0.8 speed and full acceleration (a standard brick's payload scaling) that held the
        transfers at half the description's jerk, which no rule asks for (issue 18: ~0.5 s a
        garden cycle)."""
        s = self.transfer_speed
        a = s * s if self.transfer_acceleration is None else self.transfer_acceleration
        return s, a, a ** 1.5

    def validate(self) -> None:
        """Raise :class:`ProfileError` naming the first parameter out of range (heights [m],
        speeds [m/s], times [s] must be finite; inf passed the sign checks and hung ruckig)."""
        for name in ("approach_height", "retract_height", "placement_speed", "mortar_pass_length",
                     "mortar_speed", "support_dt", "dt"):
            v = getattr(self, name)
            if not (_finite(v) and v > 0):
                raise ProfileError(f"{name} must be > 0 and finite, got {v}", path=name)
        for name in ("settle_height", "grip_time", "release_time"):
            v = getattr(self, name)
            if not (_finite(v) and v >= 0):
                raise ProfileError(f"{name} must be >= 0 and finite, got {v}", path=name)
        if not (len(self.mortar_station) == 4 and all(_finite(v) for v in self.mortar_station)):
            raise ProfileError("mortar_station must be 4 finite numbers (x, y, z [m], yaw [rad])",
                               path="mortar_station")
        if not self.settle_height < self.approach_height:
            raise ProfileError("settle_height must be below approach_height", path="settle_height")
        if not 0 < self.transfer_speed <= 1:
            raise ProfileError("transfer_speed must be in (0, 1]", path="transfer_speed")
        if self.place_turn_limit is not None and not (_finite(self.place_turn_limit) and self.place_turn_limit >= 0):
            raise ProfileError(f"place_turn_limit must be >= 0 and finite, got {self.place_turn_limit}",
                               path="place_turn_limit")
        if self.transfer_acceleration is not None and not 0 < self.transfer_acceleration <= 1:
            raise ProfileError("transfer_acceleration must be in (0, 1]", path="transfer_acceleration")
        for name in ("linear", "retract"):
            lim = getattr(self, name)
            if lim is not None and not all(_finite(v) and v > 0 for v in (lim.v, lim.a, lim.j)):
                raise ProfileError(f"{name} limits must be > 0 and finite", path=name)
        for name in ("pick_offset", "place_offset"):
            v = getattr(self, name)
            if not (len(v) == 3 and all(_finite(x) for x in v)):
                raise ProfileError(f"{name} must be 3 finite numbers [m]", path=name)
        if self.transfer_profile not in ("scurve", "trapezoid"):
            raise ProfileError("transfer_profile must be scurve or trapezoid", path="transfer_profile")
        if self.transfer_method not in TRANSFER_METHODS:
            raise ProfileError(f"transfer_method must be one of {', '.join(TRANSFER_METHODS)}", path="transfer_method")
        if self.clearance_band is not None and not (_finite(self.clearance_band)
                                                    and self.settle_height < self.clearance_band <= self.approach_height):
            raise ProfileError("clearance_band must be above settle_height and at most approach_height",
                               path="clearance_band")
        if not (_finite(self.grip_overlap) and self.grip_overlap >= 0):
            raise ProfileError("grip_overlap must be >= 0 and finite", path="grip_overlap")
        if not (_finite(self.release_overlap) and self.release_overlap >= 0):
            raise ProfileError("release_overlap must be >= 0 and finite", path="release_overlap")

    @property
    def release_dwell(self) -> float:
        """[s] how long the arm stands at the release before its place retract starts: the
        jaws' ``release_time`` less the time the retract (from rest, under its limits) takes
        at its fastest over its first ``release_overlap`` (blended cycles; the jaws finish
        opening while it runs; the other transfer methods wait the whole ``release_time``).
        A retract generated slower has risen less than ``release_overlap`` when the jaws are
        open."""
        if self.transfer_method != "blend" or self.release_overlap <= 0:
            return self.release_time
        ret = self.retract_limits
        return max(0.0, self.release_time - start_time(self.release_overlap, ret.v, ret.a, ret.j))

    @property
    def band(self) -> float:
        """[m] height of the straight lines above pick and place when blending."""
        return self.approach_height if self.clearance_band is None else self.clearance_band


def tool_target(pose, offset) -> tuple[float, float, float, float]:
    """The tool point's (x, y, z, yaw) [m, rad] for a brick at ``pose`` (its centre) with the
    tool ``offset`` (dx, dy, dz) [m] in the brick's frame (x along its length, z up)."""
    x, y, z, yaw = (float(v) for v in pose)
    c, s = math.cos(yaw), math.sin(yaw)
    dx, dy, dz = offset
    return x + c * dx - s * dy, y + s * dx + c * dy, z + dz, yaw


def _finite(v) -> bool:
    try:
        return math.isfinite(v)
    except TypeError:  # not a number
        return False


@dataclass(frozen=True)
class Phase:
    name: str
    t0: float  # [s]
    t1: float  # [s]
    kind: str  # "linear" | "joint" | "dwell"
    method: str = ""  # what ran: "linear" (RMRC + cubic spline), "ptp", "gear", "blend", "dwell"

    @property
    def duration(self) -> float:
        return self.t1 - self.t0


@dataclass(frozen=True, eq=False)
class BrickCycle:
    """One brick's joint trajectory sampled at the servo period and its phases."""

    t: np.ndarray  # (N,) [s]
    q: np.ndarray  # (N, 5)
    qd: np.ndarray
    qdd: np.ndarray
    phases: tuple[Phase, ...]
    gripper: np.ndarray  # (N,) bool: closed on a brick
    poses: dict  # name -> (4, 4) key tool poses used
    # what the controller is loaded with: per phase its contour-buffer segment, relative to the
    # phase's start (motion.contour_program; RMRC support points for the lines)
    program: tuple = ()

    @property
    def duration(self) -> float:
        return float(self.t[-1])

    def phase(self, name: str) -> Phase:
        return next(p for p in self.phases if p.name == name)

    def breakdown(self) -> dict[str, float]:
        """Phase name -> duration [s]."""
        return {p.name: p.duration for p in self.phases}

    def methods(self) -> dict[str, str]:
        """Phase name -> the trajectory method that ran it."""
        return {p.name: p.method for p in self.phases}


def _lift(T: np.ndarray, dz: float) -> np.ndarray:
    T = T.copy()
    T[2, 3] += dz
    return T


def _dwell(q: np.ndarray, duration: float, dt: float) -> JointTrajectory:
    t = sample_times(duration, dt)
    z = np.zeros((len(t), q.size))
    return JointTrajectory(t, np.repeat(q[None], len(t), 0), z, z.copy(), kind="dwell")


def brick_cycle(arm: Arm, pick_T, place_T, params: CycleParams = CycleParams(), start_q=None,
                after=None, retract: bool = True, masonry=None) -> BrickCycle:
    """The whole joint trajectory of one brick from pick pose to place pose (tool poses (4, 4),
    arm base frame, gripper vertical). ``start_q`` (5,): where the arm is when the cycle begins
    (default: already above the pick). Blended cycles only (``transfer_method`` "blend"):
    ``after`` (4, 4) the previous brick's place tool pose (its ``poses["place"]``) where the arm
    stands at rest, ``start_q`` its joints: the cycle begins with that brick's place retract
    blended into the return without stopping at its top (:mod:`motion.cycle_blend`; poses
    ``after_place``, ``after_retract``); ``retract=False``: the cycle ends at the release (the
    next cycle retracts); ``masonry`` (:class:`motion.blend_clear.Masonry`, arm base frame): the
    laid bricks the blended free motions keep above. Raises UnreachableError / ProfileError."""
    params.validate()
    if (after is not None or not retract) and params.transfer_method != "blend":
        raise ProfileError("only blended cycles chain through the place retract (after / retract=False)",
                           path="transfer_method")
    pick = _choose(arm, np.asarray(pick_T, dtype=float), params, (params.approach_height, params.retract_height))
    place = _choose(arm, np.asarray(place_T, dtype=float), params,
                    (params.approach_height, params.retract_height, params.settle_height), ref=pick)
    lin = params.linear
    slow = CartesianLimits(v=params.placement_speed, a=lin.a, j=lin.j, omega=lin.omega, alpha=lin.alpha, zeta=lin.zeta)
    mortar = CartesianLimits(v=params.mortar_speed, a=lin.a, j=lin.j, omega=lin.omega, alpha=lin.alpha, zeta=lin.zeta)
    poses = {
        "pick_above": _lift(pick, params.approach_height), "pick": pick,
        "pick_retract": _lift(pick, params.retract_height),
        "place_above": _lift(place, params.approach_height),
        "place_settle": _lift(place, params.settle_height), "place": place,
        "place_retract": _lift(place, params.retract_height),
    }
    if params.mortar:
        poses["mortar_start"], poses["mortar_end"] = _mortar_poses(arm, params)
    sd, dt = params.support_dt, params.dt
    if params.transfer_method == "blend":
        from motion.cycle_blend import blended_parts  # noqa: PLC0415 (it imports this module's users only)

        band = params.band
        for k, base_T, dz in (("pick_above", pick, band), ("pick_retract", pick, band),
                              ("place_above", place, band), ("place_retract", place, band)):
            poses[k] = _lift(base_T, dz)
        if after is not None:
            after = np.asarray(after, dtype=float)
            poses["after_place"], poses["after_retract"] = after, _lift(after, band)
        return _assemble(blended_parts(arm, poses, params, start_q, retract, masonry), poses, dt,
                         _transfer_limits(arm, params))
    parts: list[tuple[str, JointTrajectory, bool, str]] = []

    sv, sa, sj = params.transfer_scales
    ret = params.retract_limits

    def joint(name: str, qa: np.ndarray, qb: np.ndarray, holding: bool) -> None:
        if params.transfer_method == "gear":
            kind = "trapezoid" if params.transfer_profile == "trapezoid" else "scurve"
            tr = gear_trajectory(qa, qb, arm.resolution, arm.v_max * sv, arm.a_max * sa, arm.j_max * sj,
                                 kind=kind, dt=dt)
        else:
            tr = ptp(qa, qb, arm.v_max * sv, arm.a_max * sa, arm.j_max * sj,
                     kind=params.transfer_profile, sync="phase", dt=dt)
        parts.append((name, tr, holding, params.transfer_method))

    def line(name: str, Ta: np.ndarray, Tb: np.ndarray, limits: CartesianLimits, q0, holding: bool) -> np.ndarray:
        # the paper's trajectory planner: RMRC support points, cubic spline (contouring)
        mv = linear_move(arm, Ta, Tb, limits, method="rmrc", q0=q0, support_dt=sd, dt=dt)
        parts.append((name, mv.trajectory, holding, "linear"))
        return mv.trajectory.q[-1]

    # theta1 and theta5 ranges are narrower than 2 pi, so every pose has one joint solution
    q_pick_above = arm.inverse(poses["pick_above"])
    if start_q is not None:
        joint("return", np.asarray(start_q, dtype=float), q_pick_above, False)
    q = line("pick_approach", poses["pick_above"], pick, lin, q_pick_above, False)
    parts.append(("grip", _dwell(q, params.grip_time, dt), True, "dwell"))
    q = line("pick_retract", pick, poses["pick_retract"], ret, q, True)
    if params.mortar:
        q_ms = arm.inverse(poses["mortar_start"])
        joint("transfer", q, q_ms, True)
        q = line("mortar_pass", poses["mortar_start"], poses["mortar_end"], mortar, q_ms, True)
    q_pa = arm.inverse(poses["place_above"])
    joint("transfer_place" if params.mortar else "transfer", q, q_pa, True)
    q = line("place_approach", poses["place_above"], poses["place_settle"], lin, q_pa, True)
    if params.settle_height > 0:
        q = line("placement", poses["place_settle"], place, slow, q, True)
    parts.append(("release", _dwell(q, params.release_time, dt), False, "dwell"))
    line("place_retract", place, poses["place_retract"], ret, q, False)
    return _assemble(parts, poses, dt, _transfer_limits(arm, params))


def retract_cycle(arm: Arm, place_T, params: CycleParams, start_q=None) -> BrickCycle:
    """The place retract on its own: from rest at the place tool pose ``place_T`` (4, 4, arm
    base frame; a cycle's ``poses["place"]``) straight up the band (blended cycles;
    ``retract_height`` otherwise) to rest, ``start_q`` the joints there (default: the inverse).
    What a chained blended cycle leaves for the next one, run when there is none (the station's
    last brick). Raises UnreachableError / ProfileError."""
    params.validate()
    place = np.asarray(place_T, dtype=float)
    top = _lift(place, params.band if params.transfer_method == "blend" else params.retract_height)
    q0 = arm.inverse(place) if start_q is None else np.asarray(start_q, dtype=float)
    mv = linear_move(arm, place, top, params.retract_limits, method="rmrc", q0=q0, support_dt=params.support_dt,
                     dt=params.dt)
    return _assemble([("place_retract", mv.trajectory, False, "linear")], {"place": place, "place_retract": top},
                     params.dt, _transfer_limits(arm, params))


def _transfer_limits(arm: Arm, params: CycleParams) -> TransferLimits:
    sv, sa, sj = params.transfer_scales
    return TransferLimits(arm.v_max * sv, arm.a_max * sa, arm.j_max * sj, params.transfer_profile, arm.resolution)


def _assemble(parts: list, poses: dict, dt: float, lim: TransferLimits | None = None) -> BrickCycle:
    """One BrickCycle from its parts (name, trajectory, holding, method) in order (and, with
    the transfers' limits ``lim``, the controller's program of them)."""
    traj = concatenate([p for _, p, _, _ in parts], dt, kind="brick_cycle")
    phases, grip = [], np.zeros(len(traj.t), dtype=bool)
    t0, i0 = 0.0, 0
    for k, (name, p, holding, method) in enumerate(parts):
        t1 = t0 + p.duration
        n = len(p) - (0 if k == 0 else 1)
        grip[i0:i0 + n] = holding
        i0 += n
        phases.append(Phase(name, t0, t1, KINDS[name], method))
        t0 = t1
    prog = () if lim is None else cycle_program(parts, lim)
    return BrickCycle(traj.t, traj.q, traj.qd, traj.qdd, tuple(phases), grip, poses, prog)


# ---------------------------------------------------------------------------- batch timing
@dataclass(frozen=True, eq=False)
class CycleTimes:
    """Durations [s] of many brick cycles: ``duration`` (N,), ``phases`` name -> (N,),
    ``ok`` (N,) reachable, ``reason`` per brick (None when ok)."""

    duration: np.ndarray
    phases: dict[str, np.ndarray]
    ok: np.ndarray
    reason: list

    @property
    def mean(self) -> float:
        return float(np.mean(self.duration[self.ok])) if self.ok.any() else float("nan")


def _line_durations(P0: np.ndarray, P1: np.ndarray, yaw0, yaw1, lim: CartesianLimits) -> np.ndarray:
    """Duration of linear moves between brick poses (vertical gripper): (N,)."""
    dist = np.linalg.norm(P1 - P0, axis=-1)
    ang = np.abs(wrap_angle(np.asarray(yaw1, dtype=float) - np.asarray(yaw0, dtype=float)))
    with np.errstate(divide="ignore"):
        uv = np.minimum(np.where(dist > 0, lim.v / dist, np.inf), np.where(ang > 0, lim.omega / ang, np.inf))
        ua = np.minimum(np.where(dist > 0, lim.a / dist, np.inf), np.where(ang > 0, lim.alpha / ang, np.inf))
        uj = np.minimum(np.where(dist > 0, lim.j / dist, np.inf), np.where(ang > 0, lim.zeta / ang, np.inf))
    moving = np.isfinite(uv)
    T = rest_to_rest_duration(1.0, np.where(moving, uv, 1.0), np.where(moving, ua, 1.0), np.where(moving, uj, 1.0))
    return np.where(moving, T, 0.0)


def _joint_durations(qa: np.ndarray, qb: np.ndarray, arm: Arm, params: CycleParams) -> np.ndarray:
    """Phase-synchronised PTP durations (N,) between joint rows."""
    sv, sa, sj = params.transfer_scales
    d = np.abs(qb - qa)
    v, a, j = arm.v_max * sv, arm.a_max * sa, arm.j_max * sj
    if params.transfer_profile == "trapezoid":
        j = np.full(5, np.inf)
    with np.errstate(divide="ignore"):
        uv = np.min(np.where(d > 0, v / d, np.inf), axis=1)
        ua = np.min(np.where(d > 0, a / d, np.inf), axis=1)
        uj = np.min(np.where(d > 0, j / d, np.inf), axis=1)
    moving = np.isfinite(uv)
    T = rest_to_rest_duration(1.0, np.where(moving, uv, 1.0), np.where(moving, ua, 1.0),
                              np.where(moving & np.isfinite(uj), uj, np.inf))
    return np.where(np.max(d, axis=1) > 1e-12, T, 0.0)


def cycle_times(arm: Arm, pick_T, place_T, params: CycleParams = CycleParams(), start_q=None,
                chain: bool = False) -> CycleTimes:
    """Durations and phase breakdown of N brick cycles at once (no trajectory sampling).

    pick_T, place_T: (N, 4, 4) tool poses. ``start_q`` (5,) adds the ``return`` phase from it
    to the first pick; with ``chain`` every later cycle returns from the previous cycle's end
    (bricks laid in sequence). Agrees with :func:`brick_cycle`'s phases to the servo period
    (the sampled trajectory rounds each phase up to whole periods) as long as no linear move
    has to be slowed for the joint limits (cycle_times does not check that). Blended cycles
    (``transfer_method`` "blend") do not stop between the grip, the placement and the release:
    their times come from :func:`motion.cycle_estimate.blended_cycle_times`.
    """
    params.validate()
    if params.transfer_method == "blend":
        from motion.cycle_estimate import blended_cycle_times  # noqa: PLC0415

        return blended_cycle_times(arm, pick_T, place_T, params, start_q=start_q, chain=chain)
    pick_T = np.asarray(pick_T, dtype=float).reshape(-1, 4, 4)
    place_T = np.asarray(place_T, dtype=float).reshape(-1, 4, 4)
    N = pick_T.shape[0]
    ah, rh, sh = params.approach_height, params.retract_height, params.settle_height
    pick, q_pick, ok_p = _choose_batch(arm, pick_T, params, (ah, rh))
    place, q_place, ok_l = _choose_batch(arm, place_T, params, (ah, rh, sh), ref=pick)
    ok = ok_p & ok_l
    lin = params.linear
    slow = CartesianLimits(v=params.placement_speed, a=lin.a, j=lin.j, omega=lin.omega, alpha=lin.alpha, zeta=lin.zeta)
    zero = np.zeros(N)
    vert = lambda h, lim=lin: _line_durations(np.zeros((1, 3)), np.array([[0.0, 0.0, h]]), 0.0, 0.0, lim)[0]  # noqa: E731
    ret = params.retract_limits
    ph: dict[str, np.ndarray] = {}

    def lifted(T, dz):
        L = T.copy()
        L[:, 2, 3] += dz
        return L

    q_pick_above, _ = arm.inverse_batch(lifted(pick, ah))
    q_pick_retract, _ = arm.inverse_batch(lifted(pick, rh))
    q_place_above, _ = arm.inverse_batch(lifted(place, ah))
    q_place_retract, _ = arm.inverse_batch(lifted(place, rh))
    if start_q is not None or chain:
        prev = np.empty((N, 5))
        prev[0] = np.asarray(start_q, dtype=float) if start_q is not None else q_pick_above[0]
        if chain and N > 1:
            prev[1:] = q_place_retract[:-1]
        elif N > 1:
            prev[1:] = prev[0]
        ph["return"] = _joint_durations(prev, q_pick_above, arm, params)
    ph["pick_approach"] = np.full(N, vert(ah))
    ph["grip"] = np.full(N, params.grip_time)
    ph["pick_retract"] = np.full(N, vert(rh, ret))
    if params.mortar:
        A, B = _mortar_poses(arm, params)
        qa, qb = arm.inverse(A), arm.inverse(B)
        ph["transfer"] = _joint_durations(q_pick_retract, np.repeat(qa[None], N, 0), arm, params)
        ya = math.atan2(-A[1, 2], -A[0, 2])
        mort = CartesianLimits(v=params.mortar_speed, a=lin.a, j=lin.j, omega=lin.omega, alpha=lin.alpha, zeta=lin.zeta)
        ph["mortar_pass"] = np.full(N, _line_durations(A[None, :3, 3], B[None, :3, 3], ya, ya, mort)[0])
        ph["transfer_place"] = _joint_durations(np.repeat(qb[None], N, 0), q_place_above, arm, params)
    else:
        ph["transfer"] = _joint_durations(q_pick_retract, q_place_above, arm, params)
    ph["place_approach"] = np.full(N, vert(ah - sh))
    if sh > 0:
        ph["placement"] = np.full(N, _line_durations(np.zeros((1, 3)), np.array([[0.0, 0.0, sh]]), 0.0, 0.0, slow)[0])
    ph["release"] = np.full(N, params.release_time)
    ph["place_retract"] = np.full(N, vert(rh, ret))
    ph = {k: np.where(ok, v, np.nan) for k, v in ph.items() if k in PHASES}
    total = np.sum(np.stack(list(ph.values())), axis=0) if ph else zero
    reasons: list = [None] * N
    for i in np.flatnonzero(~ok)[:1000]:
        for T in (pick_T[i], place_T[i]):
            for C in (T, _lift(T, ah), _lift(T, rh)):
                r = arm.unreachable_reason(C)
                if r and (not params.symmetric_brick or arm.unreachable_reason(_flip(C))):
                    reasons[i] = r
                    break
            if reasons[i]:
                break
        reasons[i] = reasons[i] or "outside_reach"
    return CycleTimes(total, ph, ok, reasons)
