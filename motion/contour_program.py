"""A planned motion's parts as a contour-buffer program (:mod:`motion.control.program`).

The planner (:mod:`motion.pickplace`, :mod:`motion.cycle_blend`) builds each phase of a brick
cycle as a joint trajectory; the controller does not take those samples but what the paper's
motion controller takes: per phase its definition, relative to where the phase starts.

- a Cartesian line (``linear``): its RMRC support points and their times (the
  :class:`~motion.profiles.SplineSupport` its trajectory was interpolated from) with the end
  velocity, as a :class:`~motion.control.program.Contour`; the controller draws the cubic
  spline through them, continuing from the previous phase's end velocity;
- a blended transfer (``blend``): its end state and the joint limits, a
  :class:`~motion.control.program.Blend` (ruckig in the controller, from the state the previous
  phase ends in); one whose lift holds its height over the masonry (``kind``
  :data:`motion.blend_clear.HELD_KIND`, no single ruckig segment) as a contour through its samples;
- a point-to-point transfer (``ptp``) / electronic gear (``gear``): the joint displacement,
  limits and profile, a :class:`~motion.control.program.PTP` / :class:`~motion.control.program.Gear`;
- a dwell: its duration.

A part with no support points and none of these methods goes in as a contour through its own
samples every ``support_dt`` (its shape kept within the spline's interpolation error).

Units: joint units (rad | m), /s, /s^2, /s^3; times [s].
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from motion.blend_clear import HELD_KIND
from motion.control.program import PTP, Blend, Contour, Dwell, Gear
from motion.profiles import JointTrajectory


@dataclass(frozen=True)
class TransferLimits:
    """The joint limits (n,) a cycle's transfers were planned under, their profile and the
    encoder resolutions (for the gear)."""

    v_max: np.ndarray
    a_max: np.ndarray
    j_max: np.ndarray
    profile: str = "scurve"
    resolution: np.ndarray | None = None


def _sampled_contour(name: str, tr: JointTrajectory, method: str, support_dt: float) -> Contour:
    step = max(1, int(round(support_dt / max(float(tr.t[1] - tr.t[0]), 1e-9)))) if len(tr.t) > 1 else 1
    idx = np.unique(np.concatenate([np.arange(0, len(tr.t), step), [len(tr.t) - 1]]))
    return Contour(name, tr.q[idx] - tr.q[0], tr.t[idx], tr.qd[-1].copy(), tr.qd[0].copy(), method)


def part_segment(name: str, tr: JointTrajectory, method: str, lim: TransferLimits, support_dt: float = 0.01):
    """The segment that makes the controller run part ``tr`` (planned by ``method``)."""
    if method == "dwell":
        return Dwell(name, tr.duration)
    delta = tr.q[-1] - tr.q[0]
    if method == "blend" and tr.kind != HELD_KIND:
        return Blend(name, delta, tr.qd[-1].copy(), tr.qdd[-1].copy(), lim.v_max, lim.a_max, lim.j_max)
    if method == "ptp":
        return PTP(name, delta, lim.v_max, lim.a_max, lim.j_max, lim.profile)
    if method == "gear":
        kind = "trapezoid" if lim.profile == "trapezoid" else "scurve"
        return Gear(name, delta, lim.v_max, lim.a_max, lim.j_max, kind)
    sup = tr.support
    if sup is None or len(sup.t) < 2:
        return _sampled_contour(name, tr, method, support_dt)
    return Contour(name, sup.q - sup.q[0], sup.t, sup.qd1.copy(), sup.qd0.copy(), method)


def program(parts, lim: TransferLimits, support_dt: float = 0.01) -> tuple:
    """The program of a cycle's ``parts`` (name, trajectory, holding, method), in order."""
    return tuple(part_segment(name, tr, method, lim, support_dt) for name, tr, _, method in parts)
