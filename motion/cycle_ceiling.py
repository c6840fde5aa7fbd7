"""The slew ceiling beside a straight wall: a true lower bound of the mean brick cycle over every
station beside the wall, every pallet spot and every applicator mount clear of the masonry
(issue 18: is 300 bricks/h reachable on the garden wall at all?).

The bound rests on the slew joint theta1 alone, which needs no pick point (so it holds for any
pallet spot, any number of pallets and any slot):

- on the vertical lines (approach, retract) theta1 stands still, and the arm is at rest at the
  grip and the release; so from the release (theta1 at the place's angle, at rest) to the mortar
  pass's start (its angle and rate fixed by the mount and the mortar rule) theta1 makes one move
  whose moving time is the return plus the transfer (the pick's fixed work is spliced out: theta1
  rests there), at least the double-integrator least time from rest to the pass's rate
  (:func:`motion.cycle_feasibility._moving_time`, jerk ignored);
- from the pass's end (its rate) to the place (rest): transfer_place, likewise;
- each leg takes at least its slowest joint, so the three transfers take at least these two
  theta1 times; the fixed work (:func:`motion.cycle_feasibility.fixed_phases`) is added as it is.
  The travel is the wrapped angle (the joint may only go further), either sense, the pass run
  either way: each only weakens the bound. Both times are nondecreasing in the travel, so a
  smaller travel never gives a larger time (what the cells below rest on).

Stations (plan view, wall frame: the wall's centreline on the x axis from ``wall_x`` [m]): the
vehicle's centre at (s, side * (thickness / 2 + margin + gap + width / 2)), its yaw one of the
``headings`` relative to the wall, either side, any s and any gap in [0, ``max_gap``] (the
candidates' 0.05 m least gap relaxed to 0). (s, gap) is sampled at the centres of cells
(``step`` along, ``gap_step`` across [m]); a station anywhere in a cell is within ``delta`` (the
cell's half diagonal) of its centre, the heading fixed, so the bound of a cell takes, at its centre:

- a mount as clear when its body (:class:`CeilingGeometry`) misses the finished wall shrunk by
  half a cell (``step / 2`` at the ends, ``gap_step / 2`` at the faces) and the masonry check's
  clearance ``shrink`` (the body within half a cell of one clear of the wall misses the shrunk
  wall);
- a place as reachable when its distance from the theta1 axis is within ``delta`` of the arm's
  radial envelope (``r_lo``, ``r_hi``, the union over the courses);
- the place's angle less ``asin(delta / r)`` nearer the mount's.

Each brick's cycle is at least the least over the cells and mounts (its own best station: a
real station lays several, so the mean over the bricks is a bound of the mean cycle). Units: m,
rad, s; arm base frame unless said.

The pick spliced out lets the pallet stand anywhere on the slew's path, even on the wall;
:mod:`motion.cycle_pick_ceiling` keeps it where the site planner may set it, with the pick in
the legs, and finds about the same on the garden (8.40 s against 8.50 s: spots off the wall and
the vehicle lie on that path too), without this module's rest at the place's band top.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from motion.arm import Arm
from motion.cycle_feasibility import CycleWork, _moving_time, _pass_states, _separated, fixed_phases, line_rates

HEADINGS = (0.0, math.pi, math.pi / 4, -math.pi / 4)  # [rad] the stations' candidate yaws to the wall


@dataclass(frozen=True)
class CeilingGeometry:
    """The wall and the vehicle (SI): the wall's centreline from ``wall_x`` (x0, x1) [m] in its
    own frame, ``thickness`` and ``height`` [m] (from z 0); ``margin`` [m] the vehicle's least
    gap to the wall (the site rule's WALL_MARGIN); the vehicle's ``width`` [m], the arm base
    (x, y) [m] in the vehicle frame and its height ``base_z`` [m] above the wall's base; the
    applicator ``body`` (along beyond the pass, across, height) [m], ``body_gap`` [m] below the
    held brick of height ``brick_height`` [m]; ``shrink`` [m] the masonry check's clearance;
    ``length`` [m] the vehicle's footprint along (the pick ceiling's pallets keep off it,
    :mod:`motion.cycle_pick_ceiling`)."""

    wall_x: tuple[float, float]
    thickness: float
    height: float
    margin: float
    width: float
    arm_xy: tuple[float, float]
    base_z: float
    body: tuple[float, float, float]
    body_gap: float
    brick_height: float
    shrink: float = 0.0
    length: float = 0.0


@dataclass(frozen=True)
class Ceiling:
    """The bound: ``fixed_s`` [s] the fixed work, ``per_brick`` (N,) [s] each brick's least two
    theta1 moves, ``cycle_s`` [s] the mean cycle bound; ``best`` the (station, mount) giving the
    least brick bound: dict with side, heading [rad], s [m], gap [m], mount, slew [s]; ``delta``
    [m] the cells' half diagonal."""

    fixed_s: float
    per_brick: np.ndarray
    cycle_s: float
    best: dict
    delta: float

    @property
    def bricks_per_hour(self) -> float:
        return 3600.0 / self.cycle_s


def radial_envelope(arm: Arm, heights, band: float, step: float = 0.005, r_max: float = 4.0) -> tuple[float, float]:
    """(r_lo, r_hi) [m]: every place at ``heights`` (brick centres, arm frame) with its band top
    reachable (gripper vertical, brick radial) lies this far from the theta1 axis, to ``step``
    (the envelope is widened by a step each side)."""
    r = np.arange(step, r_max, step)
    ok_any = np.zeros(len(r), bool)
    for z in heights:
        ok_z = np.ones(len(r), bool)
        for dz in (0.0, band):
            P = np.c_[r, np.zeros(len(r)), np.full(len(r), z + dz), np.zeros(len(r))]
            ok_z &= arm.inverse_batch(arm.brick_tool_pose_batch(P))[1]
        ok_any |= ok_z
    if not ok_any.any():
        raise ValueError("no brick height is reachable at any radius")
    return float(r[ok_any].min() - step), float(r[ok_any].max() + step)


def _d3_table(arm: Arm, z: float, r_lo: float, r_hi: float, step: float = 0.005):
    """(r, d3, slope): d3 [m] of a brick at radius r [m] (height ``z``, gripper vertical) on a
    table from ``r_lo`` to ``r_hi`` and the table's largest |d d3 / d r| (the arm's d3 moves the
    wrist radially: d3 depends on r alone)."""
    r = np.arange(max(r_lo, step), r_hi + step, step)
    q, ok = arm.inverse_batch(arm.brick_tool_pose_batch(np.c_[r, np.zeros(len(r)), np.full(len(r), z), np.zeros(len(r))]))
    r, d3 = r[ok], q[ok, 2]
    slope = float(np.max(np.abs(np.diff(d3) / np.diff(r)))) if len(r) > 1 else 1.0
    return r, d3, slope


def lift_times(arm: Arm, work: CycleWork, mount_z: float, pick_heights, place_heights) -> tuple[np.ndarray, np.ndarray]:
    """The lift d2 (it depends on the height alone): (return + transfer [s] per place height, the
    least over the pick layers; transfer_place [s] per place height), from the place band top at
    rest to a pick band top moving down at the approach speed, up from it at the retract speed
    to the pass (d2 at rest on the horizontal pass), and from the pass to the place band top
    moving down (:func:`motion.cycle_feasibility._moving_time`, the scaled limits)."""
    sv, sa, _ = work.scales
    V, A = float(arm.v_max[1] * sv), float(arm.a_max[1] * sa)
    r0 = 0.9  # [m] any radius in reach: d2 does not depend on it

    def d2(z, up, speed):
        q, qd, ok = line_rates(arm, np.c_[np.full(len(z), r0), np.zeros(len(z)), z, np.zeros(len(z))],
                               [0.0, 0.0, 1.0 if up else -1.0], speed)
        if not ok.all():
            raise ValueError(f"a height is out of reach at r = {r0} m: {np.asarray(z)[~ok]}")
        return q[:, 1], qd[:, 1]

    zl = np.asarray(place_heights, float) + work.band
    zp = np.asarray(pick_heights, float) + work.band
    ql, vl = d2(zl, False, work.approach_speed)
    qpd, vpd = d2(zp, False, work.approach_speed)
    qpu, vpu = d2(zp, True, work.retract_speed)
    qm, _ = d2(np.array([mount_z]), False, work.approach_speed)
    ret = _moving_time(qpd[None, :] - ql[:, None], 0.0, vpd[None, :], V, A)
    tr = _moving_time(qm[0] - qpu, vpu, 0.0, V, A)
    tp = _moving_time(ql - qm[0], 0.0, vl, V, A)
    return (ret + tr[None, :]).min(axis=1), tp


def _wrap(x, period: float):
    return np.abs(np.remainder(x + period / 2, period) - period / 2)


def wall_ceiling(arm: Arm, mounts: dict, work: CycleWork, geo: CeilingGeometry, bricks, pick_heights,
                 step: float = 0.04, gap_step: float = 0.01, max_gap: float | None = None,
                 headings=HEADINGS) -> Ceiling:
    """The slew ceiling (module docstring) for ``bricks`` ((N, 2): x along the wall [m], wall
    frame; z of the centre, arm frame [m]) picked from pallet layers at ``pick_heights`` (brick
    centres, arm frame [m]), the applicator on any of ``mounts`` (name -> (x, y, z, pass yaw) arm
    frame) whose body clears the wall there; gaps up to ``max_gap`` [m] (None: as far as any
    brick is in reach)."""
    sv, sa, _ = work.scales
    V = arm.v_max * sv
    A = arm.a_max * sa
    B = np.atleast_2d(np.asarray(bricks, float))
    heights = np.unique(np.round(B[:, 1], 6))
    bx, inverse = np.unique(np.round(B[:, 0], 6), return_inverse=True)  # theta1, d3, roll: x alone
    course = np.searchsorted(heights, np.round(B[:, 1], 6))
    r_lo, r_hi = radial_envelope(arm, heights, work.band)
    rt, d3t, d3_slope = _d3_table(arm, float(heights.mean()), r_lo, r_hi)
    delta = math.hypot(step / 2, gap_step / 2)
    x0, x1 = geo.wall_x
    s = np.arange(x0 - r_hi - 3.0, x1 + r_hi + 3.0, step) + step / 2
    # no gap beyond the reach: the wall's near face is then further than r_hi from the arm
    gaps = np.arange(0.0, r_hi + delta if max_gap is None else max_gap, gap_step) + gap_step / 2
    passes, lifts = {}, {}
    for name, m in mounts.items():
        qm, vm = _pass_states(arm, m, work)
        if qm is None:
            continue
        # either way along the pass: (start joints, start rates, end joints, end rates)
        passes[name] = [(qm[0], vm[0], qm[1], vm[1]), (qm[1], -vm[1], qm[0], -vm[0])]
        lifts[name] = lift_times(arm, work, m[2], pick_heights, heights)
    if not passes:
        raise ValueError("no applicator mount has a reachable pass")
    per = np.full((len(bx), len(heights)), np.inf)
    best = {"transfers": math.inf}
    # a station in a cell is at most step / 2 along and gap_step / 2 across the wall from its centre
    sa_, sc_ = step / 2 + geo.shrink, gap_step / 2 + geo.shrink
    wall_poly = np.array([[x0 + sa_, -geo.thickness / 2 + sc_], [x1 - sa_, -geo.thickness / 2 + sc_],
                          [x1 - sa_, geo.thickness / 2 - sc_], [x0 + sa_, geo.thickness / 2 - sc_]])
    ax_, ay_ = geo.arm_xy

    def mt(d, w0, w1, j):  # either sense, nondecreasing in |d|
        d = np.abs(d)
        return np.minimum(_moving_time(d, w0, w1, V[j], A[j]), _moving_time(-d, w0, w1, V[j], A[j]))

    for side in (1.0, -1.0):
        for h in headings:
            c, sn = math.cos(h), math.sin(h)
            for gap in gaps:
                off = side * (geo.thickness / 2 + geo.margin + gap + geo.width / 2)
                base = np.c_[s + c * ax_ - sn * ay_, np.full(len(s), off + sn * ax_ + c * ay_)]  # (S, 2) wall frame
                # the bricks in the arm frame: R(-h) (brick - base)
                dx = bx[None, :] - base[:, 0:1]
                dy = -base[:, 1:2] + np.zeros_like(dx)
                px, py = c * dx + sn * dy, -sn * dx + c * dy
                r = np.hypot(px, py)
                reach = (r >= r_lo - delta) & (r <= r_hi + delta) & (r > delta)
                rows = reach.any(axis=1)  # the stops reaching some brick
                if not rows.any():
                    continue
                base, px, py, r, reach, srow = base[rows], px[rows], py[rows], r[rows], reach[rows], s[rows]
                th1 = np.arctan2(py, px)
                roll = th1 + h  # theta5 = theta1 - yaw, the wall's yaw -h in the arm frame (mod pi)
                d3 = np.interp(r, rt, d3t)
                slack = np.arcsin(np.clip(delta / np.maximum(r, 1e-9), 0.0, 1.0))
                slack3 = 1.01 * d3_slope * delta + np.where((r < rt[0]) | (r > rt[-1]), np.inf, 0.0)
                for name, mount in mounts.items():
                    if name not in passes:
                        continue
                    ok = reach & _body_clear(base, h, mount, work, geo, wall_poly)[:, None]
                    if not ok.any():
                        continue
                    lift_rt, lift_tp = lifts[name]
                    for qa, va, qb, vb in passes[name]:
                        # return + transfer: the spliced moves from the place (rest) to the pass start
                        c1 = mt(np.maximum(_wrap(qa[0] - th1, 2 * math.pi) - slack, 0.0), 0.0, va[0], 0)
                        c3 = mt(np.maximum(np.abs(qa[2] - d3) - slack3, 0.0), 0.0, va[2], 2)
                        c5 = mt(np.maximum(_wrap(qa[4] - roll, math.pi) - slack, 0.0), 0.0, va[4], 4)
                        # transfer_place: from the pass end to the place (theta1, d3, roll at rest there)
                        p1 = mt(np.maximum(_wrap(th1 - qb[0], 2 * math.pi) - slack, 0.0), vb[0], 0.0, 0)
                        p3 = mt(np.maximum(np.abs(d3 - qb[2]) - slack3, 0.0), vb[2], 0.0, 2)
                        p5 = mt(np.maximum(_wrap(roll - qb[4], math.pi) - slack, 0.0), vb[4], 0.0, 4)
                        spl = np.maximum(np.maximum(c1, c3), c5)  # (S, X)
                        plc = np.maximum(np.maximum(p1, p3), p5)
                        T = np.maximum(spl[:, :, None], lift_rt[None, None, :]) + \
                            np.maximum(plc[:, :, None], lift_tp[None, None, :])  # (S, X, courses)
                        T = np.where(ok[:, :, None], T, np.inf)
                        per = np.minimum(per, T.min(axis=0))
                        i, j, k = np.unravel_index(int(T.argmin()), T.shape)
                        if T[i, j, k] < best["transfers"]:
                            best = {"transfers": float(T[i, j, k]), "side": side, "heading": h, "s": float(srow[i]),
                                    "gap": float(gap), "mount": name, "brick_x": float(bx[j]),
                                    "brick_z": float(heights[k])}
    pb = per[inverse, course]
    if not np.isfinite(pb).all():
        raise ValueError("a brick is out of reach of every station with a clear mount")
    fixed_s = sum(fixed_phases(work).values())
    return Ceiling(fixed_s, pb, fixed_s + float(pb.mean()), best, delta)


def _body_clear(base: np.ndarray, h: float, mount, work: CycleWork, geo: CeilingGeometry,
                wall_poly: np.ndarray) -> np.ndarray:
    """(S,) the applicator's body on ``mount`` misses ``wall_poly`` (4, 2) (the wall shrunk,
    wall frame) for arm bases at ``base`` (S, 2) with the vehicle's yaw ``h`` to the wall, or
    stands above or below the wall."""
    mx, my, mz, myaw = mount
    L, W, H = geo.body
    top = geo.base_z + mz - 0.5 * geo.brick_height - geo.body_gap
    if top - H >= geo.height - geo.shrink or top <= geo.shrink:
        return np.ones(len(base), bool)
    c, sn = math.cos(h), math.sin(h)
    cx, cy = base[:, 0] + c * mx - sn * my, base[:, 1] + sn * mx + c * my
    yaw = h + myaw
    half = np.array([0.5 * (work.pass_length + L), 0.5 * W])
    cc, ss = math.cos(yaw), math.sin(yaw)
    loc = np.array([[1, 1], [1, -1], [-1, -1], [-1, 1]]) * half @ np.array([[cc, -ss], [ss, cc]]).T
    # plan-view quick reject: centres further apart than the two half diagonals
    far = np.hypot(np.clip(cx, wall_poly[0, 0], wall_poly[1, 0]) - cx, np.clip(cy, wall_poly[0, 1], wall_poly[2, 1]) - cy) \
        > float(np.hypot(*half))
    out = far.copy()
    for i in np.flatnonzero(~far):
        out[i] = _separated(np.array([cx[i], cy[i]]) + loc, wall_poly)
    return out
