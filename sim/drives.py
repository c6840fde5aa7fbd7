r"""Frequency-converter (drive) models: the control core's speed command -> joint force.

The robot description's ``control`` section makes the control core's output a **speed
reference** ``u`` [rad/s | m/s] per axis, as on the real machine, where the NI motion
controller's analog output goes to a frequency converter that closes the speed loop. Each
converter preset in ``drives`` (``keb``, ``ls600``) gives the parameters that matter::

    u(t) --[x (1 + ripple(t))]--[dead time: delay]--> w_ref
    tau = clamp( kp (w_ref - qd) + ki integral(w_ref - qd) dt, -tau_max, +tau_max )   (PI speed loop)
    kp = J_eff wb,  ki = kp wb / 4,  wb = 2 pi speed_loop_bandwidth   (the integral's corner at a
                                                                        quarter of the bandwidth)
    tau_max = torque_limit * gear_ratio   (revolute)  |  torque_limit * 2 pi / lead  (ball screw)
    ripple(t) = sqrt(2) * speed_ripple * sin(2 pi ripple_frequency t + phi_axis)

``J_eff`` is the axis' effective inertia in the MuJoCo model, closed-chain constraints
included and the other axes held (measured with unit-force probes and ``mj_forward``), the
largest over a grid of the linkage's range (:func:`tuning_inertia`): the converter's speed
loop is tuned to the axis it drives, as commissioning does. The KEB preset holds speed (high
bandwidth, short delay, 0.5 % ripple); the LS-600 preset (low bandwidth, 6 ms, 6 % ripple at
3 Hz) reaches the position, since the controller's position loop closes around it, but its
speed fluctuates: the paper's figs. 7 and 8.

The PI speed loop is the usual converter speed controller: its integral holds gravity loads
(the levelling jacks carry the whole machine) with no steady speed error. Everything but the
ripple runs inside MuJoCo (C), as two actuators per axis fed the same speed reference: the P
part (gain ``kp``, bias ``-kp qd``: MuJoCo's implicit integrator treats it implicitly, so it is
stable at any gain) and the I part (integrator dynamics, ``act`` = the integrated reference,
gain ``ki``, bias ``-ki q``); the joint's ``actfrcrange`` clamps their sum to the torque limit,
and MuJoCo 4's actuator ``delay`` (a ctrl history buffer) is the dead time. The ripple is one
vectorised multiply per tick in :mod:`sim.plant`, from a table computed in blocks
(:class:`RippleTable`).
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
    """The drive of one axis, in joint units: ki [N m/rad | N/m], kp [N m s/rad | N s/m],
    tau_max [N m | N], delay [s], ripple amplitude [-] (peak, relative), ripple frequency [Hz],
    phase [rad]."""

    axis: str
    preset: str
    ki: float
    kp: float
    tau_max: float
    delay: float
    ripple_amp: float
    ripple_freq: float
    phase: float


def joint_force_limit(drive, axis_spec) -> float:
    """Joint-side force/torque limit [N m | N] from the motor-side torque limit [N m]."""
    enc = axis_spec.encoder
    if enc.lead is not None:
        return drive.torque_limit * 2.0 * math.pi / enc.lead
    return drive.torque_limit * (enc.gear_ratio or 1.0)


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


def _force_probes(sim_model, F: float = 10.0) -> tuple[np.ndarray, np.ndarray]:
    """``(a0 (nv,), B (nv, N))``: the joint accelerations where the machine stands, at rest with
    the drives passive (their gains and biases zeroed for the probe), and their change per unit
    force on each driven axis, from probes of ``F`` [N m | N] with ``mj_forward`` on a copy of
    the state."""
    model, data = sim_model.model, sim_model.data
    G = sim_model.trn_V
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
    _, B = _force_probes(sim_model)
    A = axis_jacobian(sim_model) @ B
    return np.diag(np.linalg.inv(A))


def holding_forces(sim_model) -> np.ndarray:
    """(N,) axis forces [N m | N] that hold the machine still where it stands (gravity and the
    closed chain): least squares ``qacc(f) = 0`` over all dofs, from unit-force probes."""
    a0, B = _force_probes(sim_model)
    f, *_ = np.linalg.lstsq(B, -a0, rcond=None)
    return f


def preload(sim_model) -> None:
    """Start every drive's speed-loop integral at the force that holds its axis (a servo
    enabled with the brakes on, so releasing them does not drop the arm)."""
    f = holding_forces(sim_model)
    ki = np.array([sim_model.model.actuator_gainprm[a, 0] for a in sim_model.actuator_i])
    sim_model.sync_drive_states()
    sim_model.data.act[sim_model.act_adr] += f / ki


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


def axis_drives(sim_model, override: str | None = None, seed: int = 0) -> list[AxisDrive]:
    """The drive of every driven axis of ``sim_model`` (in its axis order)."""
    robot = sim_model.robot
    J = tuning_inertia(sim_model)
    rng = np.random.default_rng(seed)
    out = []
    for name, spec, j in zip(sim_model.axis_names, sim_model.axis_specs(), J):
        key = preset_for(robot, spec, override)
        dr = robot.drives[key]
        out.append(AxisDrive(
            axis=name, preset=key,
            kp=float(j) * 2.0 * math.pi * dr.speed_loop_bandwidth,
            ki=float(j) * (2.0 * math.pi * dr.speed_loop_bandwidth) ** 2 / 4.0,
            tau_max=joint_force_limit(dr, spec),
            delay=dr.delay,
            ripple_amp=math.sqrt(2.0) * dr.speed_ripple,
            ripple_freq=dr.ripple_frequency,
            phase=float(rng.uniform(0, 2 * math.pi)),
        ))
    return out


def apply_drives(sim_model, drives: list[AxisDrive]) -> None:
    """Install the drives in the model: speed-loop gain and bias, force limit and dead time
    (the dead time sizes MuJoCo's history buffer, so this recompiles; state is kept)."""
    sim_model.drive_params = {d.axis: d for d in drives}
    sim_model.recompile()


class RippleTable:
    """Per-tick speed-reference multipliers ``1 + ripple(t)`` (n_axes,), computed in blocks of
    ``block`` ticks so the servo loop only indexes a row."""

    def __init__(self, drives: list[AxisDrive], dt: float, block: int = 2000) -> None:
        self.amp = np.array([d.ripple_amp for d in drives])
        self.w = 2.0 * math.pi * np.array([d.ripple_freq for d in drives])
        self.phase = np.array([d.phase for d in drives])
        self.dt = dt
        self.block = block
        self.start = -(10 ** 12)  # no block yet
        self.rows = np.ones((block, len(drives)))
        self.row_views = list(self.rows)  # one view per row: indexing a list makes no object

    def block_at(self, tick: int) -> np.ndarray:
        """The block of rows that contains ``tick``; row ``tick - start``."""
        start = (tick // self.block) * self.block
        if start != self.start:
            t = (start + np.arange(self.block))[:, None] * self.dt
            np.multiply(self.amp, np.sin(self.w * t + self.phase), out=self.rows)
            self.rows += 1.0
            self.start = start
        return self.rows
