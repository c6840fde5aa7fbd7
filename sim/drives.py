r"""Frequency-converter (drive) models: the control core's speed command -> joint force.

The robot description's ``control`` section makes the control core's output a **speed
reference** ``u`` [rad/s | m/s] per axis, as on the real machine, where the NI motion
controller's analog output goes to a frequency converter. The converters are speed drives
only: their internal position/PID (process) loops are off, as in the paper, and the position
loop closes in the motion controller. What makes the two converter presets in ``drives``
differ is their control, not an injected disturbance::

    u(t) --[sampled every reference_period, quantised to reference_bits]--> u_h
         --[dead time: delay]--> w_ref
    vector (KEB, sensorless vector control: the slip is estimated and compensated)
        tau = kp (w_ref - qd) + ki integral(w_ref - qd) dt          (speed PI on the estimate)
        kp = J_eff wb,  ki = kp wb / 4,  wb = 2 pi speed_loop_bandwidth
    v_f (LS-600, scalar V/f control: the stator frequency follows the reference, no feedback)
        tau = k_slip (w_ref - qd),  k_slip = n^2 torque_limit / (rated_slip rated_speed)
                                    (the induction motor's torque-slip line near synchronous speed)
    tau clamped to +-tau_max = torque_limit n;   n = gear_ratio (revolute) | 2 pi / lead (screw)
    quantum = 2 rated_speed / 2^reference_bits / n   [joint units/s]

So the V/f drive's speed drops by ``tau_load / k_slip`` under any load it carries (gravity, the
payload's inertia while accelerating) and nothing in the converter takes it back: only the
motion controller's position loop does, a position-loop time constant later. A heavier brick
is more load, so more slip and a larger speed deviation ("can lead to problems when the robot
is loaded with high payload"); the vector drive's integral supplies the load torque with no
steady speed error. The LS-600's coarse (10-bit), slowly scanned (4 ms) reference adds a
limit-cycle of one quantum at low speed. (``benchmarks/bench_paper.py`` prints the speed
deviation of both against payload.)

``J_eff`` is the axis' effective inertia in the MuJoCo model, closed-chain constraints
included and the other axes held (measured with unit-force probes and ``mj_forward``), the
largest over a grid of the linkage's range (:func:`tuning_inertia`): the vector drive's speed
loop is tuned to the axis it drives, as commissioning does.

Everything but the reference sampling runs inside MuJoCo (C), as two actuators per axis fed
the same speed reference: the P part (gain ``kp``, bias ``-kp qd``: MuJoCo's implicit
integrator treats it implicitly, so it is stable at any gain) and the I part (integrator
dynamics, ``act`` = the integrated reference, gain ``ki``, bias ``-ki q``; zero gain for V/f);
the joint's ``actfrcrange`` clamps their sum to the torque limit, and MuJoCo 4's actuator
``delay`` (a ctrl history buffer) is the dead time. The sample-and-quantise is a few
vectorised operations per tick in :mod:`sim.plant` (and its compiled step).
The converter's ``current_limit`` is not modelled separately: with no motor constant in the
description, the torque limit is the binding limit.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import mujoco
import numpy as np

from sim.errors import SimOptionsError

DRIVE_PRESETS = ("keb", "ls600")


@dataclass(frozen=True)
class AxisDrive:
    """The drive of one axis, in joint units: ``control`` ("vector" | "v_f"), ki [N m/rad | N/m],
    kp [N m s/rad | N s/m], tau_max [N m | N], delay [s], quantum [rad/s | m/s] (the speed
    reference's resolution), hold [ticks] (its update interval)."""

    axis: str
    preset: str
    control: str
    ki: float
    kp: float
    tau_max: float
    delay: float
    quantum: float
    hold: int


def motor_ratio(axis_spec) -> float:
    """Motor radians per joint unit [rad/rad | rad/m]: the gear ratio, or 2 pi / lead."""
    enc = axis_spec.encoder
    if enc.lead is not None:
        return 2.0 * math.pi / enc.lead
    return float(enc.gear_ratio or 1.0)


def joint_force_limit(drive, axis_spec) -> float:
    """Joint-side force/torque limit [N m | N] from the motor-side torque limit [N m]."""
    return drive.torque_limit * motor_ratio(axis_spec)


def preset_for(robot, axis_spec, override: str | None) -> str:
    """The preset of an axis: ``override`` (all axes) or the description's per-axis choice."""
    key = override or axis_spec.drive
    if key not in robot.drives:
        raise SimOptionsError(f"unknown drive preset {key!r} (have {sorted(robot.drives)})",
                              path="drive")
    return key


def axis_jacobian(sim_model) -> np.ndarray:
    """(N, nv): each driven axis' velocity as a linear map of the joint velocities (the axis'
    joint, or its transmission tendon); also the direction its drive force acts."""
    return sim_model.trn_V.copy()


def _force_probes(sim_model, F: float = 10.0, G: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
    """``(a0 (nv,), B (nv, N))``: the joint accelerations where the machine stands, at rest with
    the drives passive (their gains and biases zeroed for the probe), and their change per unit
    force on each driven axis (along the rows of ``G``, default the drives' coordinates), from
    probes of ``F`` [N m | N] with ``mj_forward`` on a copy of the state."""
    model, data = sim_model.model, sim_model.data
    G = sim_model.trn_V if G is None else G
    d = mujoco.MjData(model)
    d.qpos[:] = data.qpos
    d.act[:] = data.act
    d.eq_active[:] = data.eq_active
    saved_gain = model.actuator_gainprm.copy()
    saved_bias = model.actuator_biasprm.copy()
    model.actuator_gainprm[:, 0] = 0.0
    model.actuator_biasprm[:, :3] = 0.0
    try:
        mujoco.mj_forward(model, d)
        a0 = d.qacc.copy()
        B = np.empty((model.nv, len(G)))
        for i in range(len(G)):
            d.qfrc_applied[:] = F * G[i]
            mujoco.mj_forward(model, d)
            B[:, i] = (d.qacc - a0) / F
    finally:
        model.actuator_gainprm[:] = saved_gain
        model.actuator_biasprm[:] = saved_bias
    return a0, B


def effective_inertia(sim_model) -> np.ndarray:
    """Effective inertia [kg m^2 | kg] of each driven axis at the current state, with the other
    driven axes held (as their own speed loops hold them) and the passive linkage and the
    closed-chain constraints free: from unit-force probes (:func:`_force_probes`),
    ``A = d(axis acc)/d(axis force)`` (N, N) and ``J_i = (A^-1)_ii``."""
    J = _inertia_along(sim_model, sim_model.trn_V).copy()
    if sim_model.transmissions:  # the speed loop drives motor and link: the sum, as if rigid
        J_link = _inertia_along(sim_model, sim_model.hold_V)
        for n in sim_model.transmissions:
            i = sim_model.axis_names.index(n)
            J[i] += J_link[i]
    return J


def _inertia_along(sim_model, G: np.ndarray) -> np.ndarray:
    """``(A^-1)_ii`` with ``A = G d(qacc)/d(force along G)``: each row's effective inertia."""
    _, B = _force_probes(sim_model, G=G)
    A = G @ B
    return np.diag(np.linalg.inv(A))


def holding_forces(sim_model) -> np.ndarray:
    """(N,) axis forces [N m | N] that hold the machine still where it stands (gravity and the
    closed chain): least squares ``qacc(f) = 0`` over all dofs, from unit-force probes."""
    a0, B = _force_probes(sim_model, G=sim_model.hold_V)
    f, *_ = np.linalg.lstsq(B, -a0, rcond=None)
    return f


def preload(sim_model) -> None:
    """Start every vector drive's speed-loop integral at the force that holds its axis (a
    servo enabled with the brakes on, so releasing them does not drop the arm). A V/f drive
    has no integral: its axis sags at the slip speed until the motion controller's position
    loop asks for the speed that holds it."""
    f = holding_forces(sim_model)
    wind_up(sim_model, f)
    ki = np.array([sim_model.model.actuator_gainprm[a, 0] for a in sim_model.actuator_i])
    sim_model.sync_drive_states()
    has_i = ki > 0
    sim_model.data.act[sim_model.act_adr[has_i]] += f[has_i] / ki[has_i]


def wind_up(sim_model, f: np.ndarray) -> None:
    """Deflect every compliant transmission by the load ``f`` (N,) it carries [N m | N]: the
    motor joint sits ``f / stiffness`` (plus half the backlash, on the loaded side) behind the
    link, so the spring holds the link where it stands."""
    d = sim_model.data
    for k, name in zip(sim_model.motor_qpos, (n for n in sim_model.axis_names if n in sim_model.transmissions)):
        i = sim_model.axis_names.index(name)
        tr = sim_model.transmissions[name]
        link = float(sim_model.P_link[i] @ d.qpos)
        defl = f[i] / tr.stiffness
        if defl != 0.0:
            defl += math.copysign(0.5 * tr.backlash, defl)
        d.qpos[k] = link + defl
    mujoco.mj_forward(sim_model.model, d)


def tuning_inertia(sim_model, n: int = 3) -> np.ndarray:
    """The inertia each converter is tuned for: the largest effective inertia of its axis over
    an n x n grid of the linkage's (d2, d3) range (the pantograph's reflected inertia varies
    4-5x over the workspace), so the speed loop has at least its nominal bandwidth everywhere."""
    arm = sim_model.robot.arm
    d = sim_model.data
    saved = d.qpos.copy()
    lo, hi = arm.joint_limits[:, 0], arm.joint_limits[:, 1]
    home = arm.home if arm.home is not None else 0.5 * (lo + hi)
    J = effective_inertia(sim_model)
    try:
        for d2 in np.linspace(lo[1], hi[1], n + 2)[1:-1]:
            for d3 in np.linspace(lo[2], hi[2], n + 2)[1:-1]:
                q = np.array(home, dtype=float)
                q[1], q[2] = d2, d3
                if arm.is_singular(q, 0.02):
                    continue
                sim_model.set_arm(q)
                J = np.maximum(J, effective_inertia(sim_model))
    finally:
        d.qpos[:] = saved
        mujoco.mj_forward(sim_model.model, d)
    return J


def slip_stiffness(drive, axis_spec) -> float:
    """The V/f drive's joint-side torque per unit slip speed [N m s/rad | N s/m]: the motor's
    torque-slip line ``torque_limit / (rated_slip rated_speed)`` (rated torque at rated slip)
    reflected through the transmission (x n^2)."""
    n = motor_ratio(axis_spec)
    return drive.torque_limit / (drive.rated_slip * drive.rated_speed) * n * n


def axis_drives(sim_model, override: str | None = None, seed: int = 0) -> list[AxisDrive]:
    """The drive of every driven axis of ``sim_model`` (in its axis order). ``seed`` is unused
    (the drives are deterministic; kept for the plant's signature)."""
    robot = sim_model.robot
    J = tuning_inertia(sim_model)
    dt = sim_model.timestep
    out = []
    for name, spec, j in zip(sim_model.axis_names, sim_model.axis_specs(), J):
        key = preset_for(robot, spec, override)
        dr = robot.drives[key]
        if dr.control == "vector":
            wb = 2.0 * math.pi * dr.speed_loop_bandwidth
            kp, ki = float(j) * wb, float(j) * wb * wb / 4.0
        else:  # v_f: no speed feedback, the slip line only
            kp, ki = slip_stiffness(dr, spec), 0.0
        out.append(AxisDrive(
            axis=name, preset=key, control=dr.control, kp=kp, ki=ki,
            tau_max=joint_force_limit(dr, spec),
            delay=dr.delay,
            quantum=2.0 * dr.rated_speed / 2.0 ** dr.reference_bits / motor_ratio(spec),
            hold=max(1, int(round(dr.reference_period / dt))),
        ))
    return out


def apply_drives(sim_model, drives: list[AxisDrive]) -> None:
    """Install the drives in the model: speed-loop gain and bias, force limit and dead time
    (the dead time sizes MuJoCo's history buffer, so this recompiles; state is kept)."""
    sim_model.drive_params = {d.axis: d for d in drives}
    sim_model.recompile()


class ReferenceSampler:
    """The converters' speed-reference input: every ``hold`` ticks an axis takes the command,
    quantised to its ``quantum`` (round half to even), and holds it in between.

    ``masks[k % period]`` (a list of (N,) bool rows, ``period`` the lcm of the holds) says which
    axes sample at tick ``k``; ``held`` (N,) is the references the drives get."""

    def __init__(self, drives: list[AxisDrive]) -> None:
        self.quantum = np.array([d.quantum for d in drives], dtype=float)
        self.inv_quantum = 1.0 / self.quantum
        self.hold = np.array([d.hold for d in drives], dtype=np.int64)
        self.period = int(np.lcm.reduce(self.hold))
        k = np.arange(self.period)[:, None]
        self.mask_rows = np.ascontiguousarray(k % self.hold[None, :] == 0)
        self.masks = list(self.mask_rows)
        self.held = np.zeros(len(drives))
        self.tmp = np.zeros(len(drives))

    def sample(self, u: np.ndarray, k: int) -> np.ndarray:
        """The held references after tick ``k``'s sampling of ``u`` (same arithmetic as the
        compiled step: ``rint(u / q) q`` as ``rint(u * (1/q)) * q``)."""
        t = self.tmp
        np.multiply(u, self.inv_quantum, out=t)
        np.rint(t, out=t)
        np.multiply(t, self.quantum, out=t)
        np.copyto(self.held, t, where=self.masks[k % self.period])
        return self.held
