"""The time-optimal lower bound of a brick cycle: its geometric path at the fastest feasible
speed (issue 18, item 4).

The cycle's joint path q(s) (the executed trajectory's samples, parameterised by their own
length) is re-timed as fast as the limits allow: time-optimal path parameterisation by the
numerical-integration method (forward pass at the largest path acceleration, backward pass at
the largest deceleration, both under the maximum-velocity curve; Bobrow / Shin-McKay, the
method TOPP-RA refines). The limits are the ones the cycle must respect:

- per joint |qd| <= v_max and |qdd| <= a_max of the robot description scaled by the rules'
  transfer fractions (the payload-scaling rule's speed and acceleration: the structure
  vibrates at higher ones, paper section 4);
- on the straight lines the tool speed cap of the technology rule of that line (approach,
  retract, mortar pass, placement), a process limit, not a robot one;
- rest at the grip and the release (their dwell times added as they are).

Jerk is not limited here, so the bound is a true lower bound: no jerk-limited trajectory along
the same path under the same limits is faster. Units: s, rad, m.
"""
from __future__ import annotations

import numpy as np

from motion.arm import Arm

DECIMATE = 10  # path samples used: every 10th servo sample (10 ms)
EPS = 1e-12


def _accel_bounds(qp: np.ndarray, qpp: np.ndarray, a: np.ndarray, x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(lowest, highest) path acceleration u with |q' u + q'' x| <= a at every point: (N,), (N,)."""
    with np.errstate(divide="ignore", invalid="ignore"):
        b1 = (-a - qpp * x[:, None]) / qp
        b2 = (a - qpp * x[:, None]) / qp
    mv = np.abs(qp) > 1e-9
    lo = np.where(mv, np.minimum(b1, b2), -np.inf).max(axis=1)
    hi = np.where(mv, np.maximum(b1, b2), np.inf).min(axis=1)
    # an axis not moving along the path at this point must still keep |q'' x| <= a
    bad = np.any(~mv & (np.abs(qpp) * x[:, None] > a + 1e-12), axis=1)
    return np.where(bad, np.inf, lo), np.where(bad, -np.inf, hi)


def path_time(Q: np.ndarray, v: np.ndarray, a: np.ndarray, x_cap: np.ndarray | None = None,
              qd_ends: tuple[np.ndarray, np.ndarray] | None = None) -> float:
    """Least time [s] to traverse the joint path Q (N, n) from rest to rest (or from and to the
    joint velocities ``qd_ends`` (start (n,), end (n,)) along it) under |qd| <= v, |qdd| <= a per
    axis and the optional cap on the squared path speed ``x_cap`` (N,)."""
    Q = np.asarray(Q, dtype=float)
    step = np.max(np.abs(np.diff(Q, axis=0)) / v, axis=1)
    keep = np.concatenate([[True], step > 1e-10])
    Q = Q[keep]
    if x_cap is not None:
        x_cap = np.asarray(x_cap, float)[keep]
    if len(Q) < 3:
        return 0.0
    s = np.concatenate([[0.0], np.cumsum(np.max(np.abs(np.diff(Q, axis=0)) / v, axis=1))])
    ds = np.diff(s)
    qp = np.gradient(Q, s, axis=0)
    qpp = np.gradient(qp, s, axis=0)
    with np.errstate(divide="ignore"):
        xv = np.min(np.where(np.abs(qp) > 1e-12, (v / np.abs(qp)) ** 2, np.inf), axis=1)
    if x_cap is not None:
        xv = np.minimum(xv, x_cap)
    # the acceleration limit's maximum-velocity curve: bisection on x per point
    lo_x, hi_x = np.zeros(len(Q)), xv.copy()
    lo_u, hi_u = _accel_bounds(qp, qpp, a, hi_x)
    ok_top = lo_u <= hi_u
    for _ in range(40):
        mid = 0.5 * (lo_x + hi_x)
        l, h = _accel_bounds(qp, qpp, a, mid)
        feas = l <= h
        lo_x = np.where(feas, mid, lo_x)
        hi_x = np.where(feas, hi_x, mid)
    xmax = np.where(ok_top, xv, lo_x)
    N = len(Q)
    qp_l, qpp_l, a_l, xm, ds_l = qp.tolist(), qpp.tolist(), a.tolist(), xmax.tolist(), ds.tolist()

    def u_range(i: int, xi: float) -> tuple[float, float]:
        lo, hi = -np.inf, np.inf
        for qk, qkk, ak in zip(qp_l[i], qpp_l[i], a_l):
            if abs(qk) > 1e-9:
                b1, b2 = (-ak - qkk * xi) / qk, (ak - qkk * xi) / qk
                lo, hi = max(lo, min(b1, b2)), min(hi, max(b1, b2))
        return lo, hi

    x0 = x1 = 0.0
    if qd_ends is not None:  # the squared path speed at the ends: qd = q' s_dot along the dominant axis
        x0, x1 = (min(float(xm[i]), _path_speed2(qp[i], np.asarray(w, float))) for i, w in ((0, qd_ends[0]),
                                                                                          (-1, qd_ends[1])))
    x = [0.0] * N
    x[0] = x0
    for i in range(N - 1):  # forward: fastest acceleration
        _, h = u_range(i, x[i])
        x[i + 1] = min(xm[i + 1], max(x[i] + 2.0 * ds_l[i] * max(h, 0.0), 0.0))
    x[-1] = min(x[-1], x1)
    for i in range(N - 2, -1, -1):  # backward: fastest deceleration
        lo, _ = u_range(i + 1, x[i + 1])
        x[i] = min(x[i], x[i + 1] - 2.0 * ds_l[i] * min(lo, 0.0))
    x = np.asarray(x)
    r = np.sqrt(np.maximum(x, 0.0))
    den = r[:-1] + r[1:]
    return float(np.sum(np.where(den > EPS, 2.0 * ds / np.maximum(den, EPS), 0.0)))


def _path_speed2(qp: np.ndarray, qd: np.ndarray) -> float:
    """The squared path speed s_dot^2 of the joint velocity ``qd`` along the path tangent ``qp``."""
    j = int(np.argmax(np.abs(qp)))
    return float((qd[j] / qp[j]) ** 2) if abs(qp[j]) > 1e-12 else 0.0


def free_motion_bound(tr, v: np.ndarray, a: np.ndarray) -> float:
    """The time-optimal duration [s] of the free motion ``tr``'s own joint path (a
    JointTrajectory) from its start to its end velocity under |qd| <= v, |qdd| <= a (no jerk
    limit: a lower bound of any jerk-limited motion along that path)."""
    idx = np.unique(np.r_[np.arange(0, len(tr.t), DECIMATE), len(tr.t) - 1])
    return path_time(tr.q[idx], np.asarray(v, float), np.asarray(a, float), qd_ends=(tr.qd[0], tr.qd[-1]))


def _line_caps(params) -> dict[str, float]:
    """Tool speed caps [m/s] of the straight-line phases from the cycle parameters."""
    ret = params.retract_limits.v
    return {"pick_approach": params.linear.v, "pick_retract": ret, "mortar_pass": params.mortar_speed,
            "place_approach": params.linear.v, "placement": params.placement_speed, "place_retract": ret}


def cycle_bound(arm: Arm, cycle, params) -> float:
    """The time-optimal duration [s] of ``cycle``'s geometric path (a
    :class:`motion.pickplace.BrickCycle`) under the limits above, with its dwells."""
    sv, sa, _ = params.transfer_scales
    v, a = arm.v_max * sv, arm.a_max * sa
    caps = _line_caps(params)
    total = 0.0
    chunk: list[tuple[np.ndarray, np.ndarray]] = []

    def flush() -> float:
        if not chunk:
            return 0.0
        Q = np.concatenate([c[0] for c in chunk])
        X = np.concatenate([c[1] for c in chunk])
        chunk.clear()
        return path_time(Q, v, a, X)

    dt = float(cycle.t[1] - cycle.t[0]) if len(cycle.t) > 1 else 0.001
    for ph in cycle.phases:
        if ph.kind == "dwell":
            total += flush() + ph.duration
            continue
        i0 = int(round(ph.t0 / dt))
        i1 = int(round(ph.t1 / dt))
        idx = np.unique(np.concatenate([np.arange(i0, i1, DECIMATE), [i1]]))
        idx = idx[idx < len(cycle.t)]
        Q = cycle.q[idx]
        if ph.name in caps:
            P = arm.forward_batch(Q)[:, :3, 3]
            # tool speed = |dp/ds| sdot with s the path's own parameter (joint step over v)
            s_step = np.max(np.abs(np.diff(Q, axis=0)) / v, axis=1)
            p_step = np.linalg.norm(np.diff(P, axis=0), axis=1)
            with np.errstate(divide="ignore", invalid="ignore"):
                g = np.where(s_step > 1e-12, p_step / s_step, 0.0)
            g = np.concatenate([g[:1], np.maximum(g[:-1], g[1:]), g[-1:]]) if len(g) else np.zeros(len(Q))
            with np.errstate(divide="ignore"):
                X = np.where(g > 1e-12, (caps[ph.name] / g) ** 2, np.inf)
        else:
            X = np.full(len(Q), np.inf)
        if chunk:
            Q, X = Q[1:], X[1:]
        chunk.append((Q, X))
    return total + flush()
