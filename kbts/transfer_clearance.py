"""The arm's free motions over the masonry (issue 18): the rule :data:`RULE_ACROSS`
(``pallet-across-wall``, ``data/materials/masonry_rules.yaml``) lets a stop's pallet stand on the
far side of the wall it builds, so the arm picks over the masonry; what keeps those picks clear.

Between the brick cycle's straight lines the arm moves freely (:mod:`motion.cycle_blend`): the
return from the place's band top to the pick's, the transfer from the pick's band top to the
mortar pass, and the transfer to the place. Those blends never run lower than the lower of the
band tops they join less ``BAND_TOL`` (2 mm; the blend is refused otherwise), and the wrist hangs
vertically over the held brick (the tool point, the brick's centre, lies under the roll flange:
:meth:`motion.arm.Arm.linkage_points_batch`), so its links stand above the brick. A pallet beside
the vehicle is picked without crossing the wall; one across it is picked over the masonry built
by then, which the clearance band alone does not keep clear (the place moves' check,
:mod:`kbts.arm_collision`, covers the vertical lines only). Two checks:

- :func:`crossing_clear`, the site planner's (:mod:`kbts.site_pallets`, per brick picked from a
  pallet across the wall, cheap and conservative): the free motion's plan path lies within the
  sector about the arm's axis between its ends (theta1 moves within its range, no wrap through
  the back), grown by the held brick's half diagonal and ``SECTOR_SLACK``; its lowest point is
  the lower band top less ``BAND_TOL``. Clear when every box built by then in that grown sector
  has its top below the held brick's bed there less the rule's clearance. The return is weighed
  with the open jaws as a held brick (their tips reach the brick's bed when gripping);
- :func:`check_transfers`, the plan's (``SitePlan.transfer_collisions``): the sampled blended
  cycles the program runs (every ``SAMPLE_DT`` of the return and the transfers) of the bricks
  picked from a pallet the rule set (up to ``TRANSFER_CHECK_MAX``, evenly spread: each cycle is
  built, ~50 ms; the house picks some 200 across), the held brick's box (grown by the clearance) against the
  boxes of the masonry laid before it in the program's order (``CLEARANCE`` smaller), exact
  oriented-box overlap in plan and of the heights.

Measured (session 11, this 2-core machine loaded; ``wallbuilder simulate data/walls/garden-wall.json``):
before the rule the garden's S2 picked 155 bricks from a pallet across the wall (taken by the
transfers estimate, unchecked); the exact check finds 49 of their returns touching the masonry
(45 with no clearance, the open jaws down to 4.6 mm into the course just laid: the return's blend
may run down to the pick's lower band top as soon as it leaves the place's, which the band does
not keep clear; S1's 90 picks from the vehicle's side show it too, 12 returns, so that part is
the blend's, not the pallet's) and one 44 mm into S1's finished stretch. With the rule the pallet
across serves S2's courses 1-8 (88 bricks, no contact), its courses 9-12 come from a pallet on the
vehicle's side: 252 -> 245 bricks/h whole run, cycle 13.89 -> 14.30 s (the schedule's estimate:
14.32 s unchecked, 14.48 s with the rule, 14.55 s with no pallet across at all). 300/h would need
the transfers lifted over the wall (the mortar pass at 0.75 m stands below the finished 0.9 m).

Not checked here: the links against the masonry (above the brick, see above), the pallets' stacks
against the free motions (the place moves' check has them). Units: m, rad, s; site frame unless
said.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from kbts.collision_shapes import CLEARANCE

RULE_ACROSS = "pallet-across-wall"
BAND_TOL = 0.002  # [m] motion.cycle_blend.BAND_TOL: a blend dips at most this below the lower band top it joins
SECTOR_SLACK = 0.05  # [m] the plan path's room beyond the sector of its ends (blends between moving states)
SAMPLE_DT = 0.02  # [s] the exact check's samples along the free motions
FREE_PHASES = ("return", "transfer", "transfer_place")


@dataclass(frozen=True)
class AcrossRule:
    """Rule :data:`RULE_ACROSS` as resolved for a brick: ``clearance`` [m] of the held brick's
    bed over the masonry, ``max_wall_height`` [m] the finished wall's highest, ``band`` [m] the
    clearance band of the cycle (the lines' height above pick and place)."""

    clearance: float
    max_wall_height: float
    band: float


def across_rule(catalog, brick: str, mortar: str, band: float) -> AcrossRule | None:
    """The rule for ``brick`` laid in ``mortar`` (None when the catalogue has no such rule: no
    pallet across a wall)."""
    from kbts.catalog.rules import resolve_masonry

    m = resolve_masonry(catalog, brick, mortar)
    if m.pallet_across_clearance is None or m.pallet_across_max_wall_height is None:
        return None
    return AcrossRule(float(m.pallet_across_clearance.value), float(m.pallet_across_max_wall_height.value),
                      float(band))


def brick_boxes(plan, layout) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(centres (n, 3), half extents (n, 3), yaws (n,)) of every brick's box, ``CLEARANCE``
    smaller on every side (its joints with its neighbours are no contacts) [m, rad]."""
    b = layout.bricks
    wall_yaw = {w.id: float(w.yaw) for w in plan.walls}
    size = np.c_[b.along, b.across, b.height].astype(float) - 2 * CLEARANCE
    yaw = np.array([wall_yaw[str(w)] for w in b.wall], float)
    return np.c_[b.x, b.y, b.z].astype(float), 0.5 * np.maximum(size, 1e-4), yaw


def _wrap(a):
    return (np.asarray(a, float) + math.pi) % (2 * math.pi) - math.pi


def crossing_clear(base, a, b, z_floor: float, boxes, mask: np.ndarray, grow: float) -> bool:
    """True when no box of ``boxes`` (:func:`brick_boxes`) selected by ``mask`` ((n,) bool, the
    masonry built by then) within the sector about the arm axis ``base`` ((x, y, z, yaw) of the
    arm base) between the free motion's ends ``a``, ``b`` ((x, y) site [m]), grown by ``grow``
    [m], reaches above ``z_floor`` [m] (the held brick's bed at the motion's lowest less the
    clearance). See the module docstring."""
    idx = np.flatnonzero(mask)
    if idx.size == 0:
        return True
    C, E, _ = boxes
    c, e = C[idx], E[idx]
    top = c[:, 2] + e[:, 2] + CLEARANCE
    idx_hi = top > z_floor
    if not idx_hi.any():
        return True
    c, e = c[idx_hi], e[idx_hi]
    bx, by, byaw = float(base[0]), float(base[1]), float(base[3])
    ends = np.array([a, b], float)[:, :2]
    r_end = np.hypot(ends[:, 0] - bx, ends[:, 1] - by)
    ang_end = _wrap(np.arctan2(ends[:, 1] - by, ends[:, 0] - bx) - byaw)
    lo_a, hi_a = float(ang_end.min()), float(ang_end.max())
    rc = np.hypot(c[:, 0] - bx, c[:, 1] - by)
    ac = _wrap(np.arctan2(c[:, 1] - by, c[:, 0] - bx) - byaw)
    hb = np.hypot(e[:, 0], e[:, 1])  # the box's plan radius about its centre
    g = grow + hb
    radial = (rc + g >= r_end.min()) & (rc - g <= r_end.max())
    off = np.maximum(0.0, np.maximum(lo_a - ac, ac - hi_a))  # angle outside the ends' interval
    near_axis = rc <= g
    ang_ok = near_axis | (np.sin(np.minimum(off, math.pi / 2)) * rc <= g)
    return not bool((radial & ang_ok).any())


def _sat_overlap(P, yaw, h, C, E, Y) -> np.ndarray:
    """(M, n) bool: the boxes about centres ``P`` (M, 3), turned by ``yaw`` (M,), half extents
    ``h`` (3,) overlap the boxes (``C`` (n, 3), ``E`` (n, 3), ``Y`` (n,)): heights, then the
    plan rectangles by the separating axes."""
    dz = np.abs(P[:, None, 2] - C[None, :, 2])
    hit = dz < h[2] + E[None, :, 2]
    if not hit.any():
        return hit
    d = C[None, :, :2] - P[:, None, :2]  # (M, n, 2)
    ua = np.stack([np.cos(yaw), np.sin(yaw)], -1)[:, None, :]  # (M, 1, 2)
    va = np.stack([-np.sin(yaw), np.cos(yaw)], -1)[:, None, :]
    ub = np.stack([np.cos(Y), np.sin(Y)], -1)[None]  # (1, n, 2)
    vb = np.stack([-np.sin(Y), np.cos(Y)], -1)[None]
    ea, eb = (h[0], h[1]), (E[None, :, 0], E[None, :, 1])
    for ax in (ua, va, ub, vb):
        proj_d = np.abs((d * ax).sum(-1))
        ra = ea[0] * np.abs((ua * ax).sum(-1)) + ea[1] * np.abs((va * ax).sum(-1))
        rb = eb[0] * np.abs((ub * ax).sum(-1)) + eb[1] * np.abs((vb * ax).sum(-1))
        hit &= proj_d < ra + rb
    return hit


def free_motion_hit(arm, base, cycle, size, boxes, mask: np.ndarray, clearance: float, names=None
                    ) -> tuple[str, int, float] | None:
    """The first contact of the held brick (``size`` (along, across, height) [m], grown by
    ``clearance`` on every side) along the free motions (:data:`FREE_PHASES`) of ``cycle`` (a
    :class:`motion.pickplace.BrickCycle`, arm base frame) from the arm base ``base`` ((x, y, z,
    yaw) site) with the boxes of ``boxes`` selected by ``mask``: (phase, box index, height of the
    brick's bed above the site floor [m]) or None."""
    from motion.pickplace import tool_yaw

    idx = np.flatnonzero(mask)
    if idx.size == 0:
        return None
    C, E, Y = boxes
    bx, by, bz, byaw = (float(v) for v in base)
    cb, sb = math.cos(byaw), math.sin(byaw)
    h = 0.5 * np.asarray(size, float) + clearance
    for ph in cycle.phases:
        if ph.name not in FREE_PHASES:
            continue
        k = np.flatnonzero((cycle.t >= ph.t0 - 1e-9) & (cycle.t <= ph.t1 + 1e-9))
        if k.size == 0:
            continue
        step = max(1, int(round(SAMPLE_DT / max(float(cycle.t[1] - cycle.t[0]), 1e-6))))
        k = np.r_[k[::step], k[-1]]
        T = arm.forward_batch(cycle.q[k])
        p = T[:, :3, 3]
        P = np.c_[bx + cb * p[:, 0] - sb * p[:, 1], by + sb * p[:, 0] + cb * p[:, 1], bz + p[:, 2]]
        yaw = tool_yaw(T) + byaw
        lo, hi = P.min(axis=0) - h.max() - 0.3, P.max(axis=0) + h.max() + 0.3
        near = idx[np.all((C[idx] >= lo) & (C[idx] <= hi), axis=1)]
        if near.size == 0:
            continue
        hit = _sat_overlap(P, yaw, h, C[near], E[near], Y[near])
        if hit.any():
            m, j = np.argwhere(hit)[0]
            return ph.name, int(near[j]), float(P[m, 2] - 0.5 * size[2])
    return None


@dataclass(frozen=True)
class TransferCollision:
    """A brick whose free motion (``phase``) touches ``with_`` (a laid brick) with the held brick
    (or the open jaws) at ``height`` [m] (its bed above the site floor)."""

    brick: str
    station: str
    phase: str
    with_: str
    height: float

    def to_json(self) -> dict:
        return {"brick": self.brick, "station": self.station, "phase": self.phase, "with": self.with_,
                "height_m": self.height}


TRANSFER_CHECK_MAX = 96  # cycles the plan's exact check builds at most (evenly spread over the bricks picked across; ~50 ms each)


def check_transfers(plan, layout, site_plan, robot, catalog, max_cycles: int = TRANSFER_CHECK_MAX
                    ) -> tuple[list[TransferCollision], int, int]:
    """(collisions, cycles checked, bricks picked across): the exact check (module docstring)
    of the bricks picked from a pallet the rule :data:`RULE_ACROSS` set, their cycles as the
    program runs them (the station's mount and laying order, :mod:`kbts.station_work`; each
    from rest at the band top of the stop's brick laid before it), against the masonry laid
    before each; up to ``max_cycles`` of them, evenly spread over those bricks in the program's
    order when there are more (every one with ``max_cycles`` None). Bricks whose cycle cannot
    be built are left to the program (which names them)."""
    from dataclasses import replace

    from kbts.errors import RuleError
    from kbts.program import ParameterSets
    from kbts.reach import arm_base_pose
    from kbts.station_work import brick_index, work_of
    from motion.errors import MotionError
    from motion.pickplace import brick_cycle, tool_target

    across = {p.id for p in site_plan.pallets if p.rule == RULE_ACROSS}
    if not across:
        return [], 0, 0
    arm = robot.arm
    b = layout.bricks
    index = brick_index(layout)
    picks = {p.brick_index: p for p in site_plan.picks}
    params_of = ParameterSets(catalog, plan, layout)
    # the program's order of every stop, and the bricks picked across in it
    runs = []
    for st in site_plan.stations:
        idx = [index[bid] for bid in st.bricks]
        if not idx:
            continue
        try:
            work = work_of(site_plan, st, robot, layout, picks, params_of, index)
        except RuleError:
            runs.append((st, None, idx))
            continue
        runs.append((st, work, [int(i) for i in work.order.bricks]))
    todo = [(r, t) for r, (st, work, order) in enumerate(runs) if work is not None
            for t, i in enumerate(order) if picks[i].pallet in across]
    total = len(todo)
    if max_cycles is not None and total > max_cycles:
        todo = [todo[j] for j in np.unique(np.linspace(0, total - 1, max_cycles).round().astype(int))]
    boxes = brick_boxes(plan, layout)
    laid_before_run = []
    laid = np.zeros(len(b), bool)
    for st, work, order in runs:
        laid_before_run.append(laid.copy())
        laid[order] = True
    out: list[TransferCollision] = []
    checked = 0
    for r, t in todo:
        st, work, order = runs[r]
        i = order[t]
        base = arm_base_pose(robot.platform, np.array([[st.x, st.y, st.yaw]], float))[0]
        cb, sb = math.cos(base[3]), math.sin(base[3])

        def in_arm(pose, offset):
            x, y, z, yaw = tool_target(pose, offset)
            dx, dy = x - base[0], y - base[1]
            return arm.brick_tool_pose(cb * dx + sb * dy, -sb * dx + cb * dy, z - base[2], yaw - base[3])

        params = params_of(i).cycle
        if work.mount is not None:
            params = replace(params, mortar_station=tuple(work.mount.station))
        rule = across_rule(catalog, str(b.brick[i]), params_of.mortar[str(b.wall[i])], params.band)
        clearance = rule.clearance if rule is not None else 0.0
        q0 = None
        if t > 0:  # from rest at the band top of the brick laid before it (where its cycle ended)
            j = order[t - 1]
            top = in_arm((b.x[j], b.y[j], b.z[j] + params.band, b.yaw[j]), params_of(j).cycle.place_offset)
            try:
                q0 = arm.inverse(top)
            except MotionError:
                q0 = None
        try:
            cyc = brick_cycle(arm, in_arm(picks[i].pick_pose, params.pick_offset),
                              in_arm((b.x[i], b.y[i], b.z[i], b.yaw[i]), params.place_offset), params, start_q=q0)
        except MotionError:
            continue
        checked += 1
        built = laid_before_run[r].copy()
        built[order[:t]] = True
        size = (float(b.along[i]), float(b.across[i]), float(b.height[i]))
        hit = free_motion_hit(arm, base, cyc, size, boxes, built, clearance)
        if hit is not None:
            out.append(TransferCollision(str(b.id[i]), st.id, hit[0], f"brick {b.id[hit[1]]}", hit[2]))
    return out, checked, total


def report_transfer_collisions(out, collisions_option: str) -> None:
    """Every brick of ``out`` (a :class:`kbts.site_plan.SitePlan`) whose free motion over the wall
    touches the masonry named: an error with ``collisions: "error"``, else a warning."""
    from kbts.site_types import SiteError

    cols = out.transfer_collisions
    if not cols:
        return
    names = "; ".join(f"brick {c.brick} at station {c.station}: {c.phase} touches {c.with_}" for c in cols)
    msg = (f"{len(cols)} brick(s) picked from a pallet across the wall with the arm's free motion touching the "
           f"masonry (rule {RULE_ACROSS}): {names}")
    if collisions_option == "error":
        raise SiteError(msg, code="transfer_collision")
    out.warnings.append(msg)
