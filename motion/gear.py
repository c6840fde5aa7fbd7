"""The paper's "electronic gear": a linear joint-space path from p_i to p_f.

The paper's steps (section 4; its equation 4 is garbled, this is the consistent reading):

1. Start from two trained joint configurations, initial ``p_i`` and final ``p_f`` (5,).
2. Path differences ``delta = p_f - p_i`` per axis.
3. Eq. 3: the master axis (MA) is the axis with the largest path difference,
   ``max(theta1_delta, d2_delta, d3_delta, theta4_delta, theta5_delta)`` in magnitude, as the
   paper writes it: the differences in their joint units (rad and m side by side), not in
   encoder counts.
4. The gear array ``GA = delta_i / delta_MA``: 1 for the master, in [-1, 1] for the slaves.
5. Eq. 4: the master advances in increments of ``delta_MA / n`` with ``n = |delta_MA| / res_MA``
   (one motor count of the master), ``MA_pos = MA_pos + delta_MA / n``; every slave follows
   ``SA_pos = SA_0 + (MA_pos - MA_0) * GA`` (rounded to whole counts of its own encoder; the
   paper's slaves have at least the master's resolution, so a slave may step more than one of
   its counts per master count), until the remaining difference to ``p_f`` is below one count;
   the last command is ``p_f`` itself.

:func:`gear_path` is that geometric sequence (one row per master count, vectorised).
:func:`gear_trajectory` drives the master count along a 1-axis profile (trapezoid or S-curve
from :mod:`motion.profiles`) whose limits keep every slave inside its own, and samples it at the
servo period: the result is the phase-synchronised profile's straight line, quantised to
encoder counts.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from motion.profiles import DEFAULT_DT, JointTrajectory, ProfileError, plan, sample_times

MAX_STEPS = 10_000_000  # master encoder counts in one geared move (gear_path holds a row per count)


@dataclass(frozen=True, eq=False)
class GearPlan:
    """Steps 2-4: ``delta`` (n,) [joint units], ``counts`` (n,) path in encoder counts (float),
    ``master`` index (largest |delta|, eq. 3), ``gear`` (n,) ratios delta_i / delta_MA (master 1),
    ``n_steps`` master increments (master encoder counts)."""

    p_i: np.ndarray
    p_f: np.ndarray
    resolution: np.ndarray
    delta: np.ndarray
    counts: np.ndarray
    master: int
    gear: np.ndarray
    n_steps: int


def gear_plan(p_i, p_f, resolution) -> GearPlan:
    """Steps 1-4 of the electronic gear for joints p_i -> p_f with encoder ``resolution``
    (n,) [joint units per count]."""
    p_i = np.asarray(p_i, dtype=float).ravel()
    p_f = np.asarray(p_f, dtype=float).ravel()
    res = np.broadcast_to(np.asarray(resolution, dtype=float), p_i.shape).copy()
    if p_f.shape != p_i.shape:
        raise ProfileError(f"p_i has {p_i.size} axes, p_f has {p_f.size}")
    if not np.all(res > 0) or not np.all(np.isfinite(res)):
        raise ProfileError("encoder resolutions must be > 0 and finite", path="resolution")
    if not (np.all(np.isfinite(p_i)) and np.all(np.isfinite(p_f))):
        raise ProfileError("positions must be finite")
    delta = p_f - p_i
    counts = delta / res
    master = int(np.argmax(np.abs(delta)))  # eq. 3: the largest path difference
    dm = delta[master]
    cm = counts[master]
    gear = delta / dm if dm != 0 else np.zeros_like(delta)
    gear[master] = 1.0
    if abs(cm) > MAX_STEPS:
        raise ProfileError(f"the move is {abs(cm):.3g} encoder counts of axis {master}, more than {MAX_STEPS:,}")
    return GearPlan(p_i, p_f, res, delta, counts, master, gear, int(np.rint(abs(cm))))


def gear_path(gp: GearPlan) -> np.ndarray:
    """Step 5 / eq. 4: joint positions (n_steps + 2, n): row k (0..n_steps) after k master
    increments (row 0 is p_i; row n_steps is within one count of p_f on every axis), then the
    final command p_f. Slaves are rounded to whole counts of their own encoders."""
    k = np.arange(gp.n_steps + 1, dtype=float)
    sgn = np.sign(gp.counts[gp.master]) or 1.0
    return np.concatenate([_geared(gp, sgn * k, snap=False), gp.p_f[None]])


def _geared(gp: GearPlan, master_counts: np.ndarray, snap: bool = True) -> np.ndarray:
    """Positions (len, n) for master offsets [counts] (signed, integer-valued); with ``snap``
    the positions at the end of the master path are the exact target p_f."""
    master_move = master_counts * gp.resolution[gp.master]  # [master joint units]
    slave_counts = np.rint(master_move[:, None] * gp.gear[None, :] / gp.resolution[None, :])
    q = gp.p_i[None, :] + slave_counts * gp.resolution[None, :]
    if snap:
        q[np.abs(master_counts) >= gp.n_steps] = gp.p_f  # remaining difference below one count
    return q


def gear_trajectory(p_i, p_f, resolution, v_max, a_max, j_max=None, *, kind: str = "trapezoid",
                    dt: float = DEFAULT_DT) -> JointTrajectory:
    """The electronic-gear move sampled at dt [s]: the master axis runs a ``kind`` profile
    (``"trapezoid"`` or ``"scurve"``) under the tightest of the axes' limits mapped onto it
    through the gear; each tick the master position is taken to whole counts and the slaves
    follow through the gear array. qd, qdd are the (unquantised) geared profile rates."""
    gp = gear_plan(p_i, p_f, resolution)
    n = gp.p_i.size
    if gp.n_steps == 0:
        t = np.zeros(1)
        return JointTrajectory(t, gp.p_f[None].copy(), np.zeros((1, n)), np.zeros((1, n)), kind="gear")
    v = np.broadcast_to(np.asarray(v_max, float), (n,))
    a = np.broadcast_to(np.asarray(a_max, float), (n,))
    # path parameter in master counts: c in [0, n_steps]; axis i moves gear_i * res_MA per count
    per_count = np.abs(gp.gear) * gp.resolution[gp.master]
    mv = per_count > 0
    cv = float(np.min(v[mv] / per_count[mv]))
    ca = float(np.min(a[mv] / per_count[mv]))
    cj = None
    if kind == "scurve":
        if j_max is None:
            raise ProfileError("an S-curve gear move needs j_max")
        jj = np.broadcast_to(np.asarray(j_max, float), (n,))
        cj = float(np.min(jj[mv] / per_count[mv]))
    # planned on the normalised path u = c / n_steps in [0, 1]: ruckig's jerk-limited solver
    # fails on hundreds of thousands of counts at jerks of ~1e6 counts/s^3 (the S-curve gear)
    N = float(gp.n_steps)
    prof = plan([0.0], [1.0], [cv / N], [ca / N], None if cj is None else [cj / N], kind=kind, sync="time")
    t = sample_times(prof.duration, dt)
    c, cd, cdd = (x * N for x in prof.evaluate(t))
    sgn = np.sign(gp.counts[gp.master])
    q = _geared(gp, sgn * np.rint(c[:, 0]))
    rate = sgn * gp.gear * gp.resolution[gp.master]  # joint units per master count
    return JointTrajectory(t, q, cd * rate[None, :], cdd * rate[None, :], kind=f"gear/{kind}")
