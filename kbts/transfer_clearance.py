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
  picked from a pallet the rule set (up to ``TRANSFER_CHECK_MAX`` built, in evenly spread runs of
  consecutive cycles, :func:`_sample_runs`: each cycle is built, ~50 ms, the one before a run's
  first too; the house picks some 200 across), the held brick's box (grown by the clearance) against the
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

Session 12 (the blends kept above the masonry, :mod:`motion.blend_clear`): the check runs on
every cycle with ``scope="all"`` (the garden's 246; ~16 s) and builds the cycles chained as the
simulation runs them, each given the masonry laid before it (:meth:`_Cycler.masonry`, full-size
boxes, the rule's clearance), as :func:`sim.execute.phases.brick.plan_cycle` gives the bricks
placed so far. Before, with the free motions weighing the band tops alone, it found 24 of the
garden's 246 cycles touching with the rule's 10 mm (S2's top-course returns in the course below,
S1's and S2's transfers into a place low over its neighbours, S2's transfers to the mortar pass
over S1's finished stretch 30 mm into it); with the masonry 0, the cycles no longer (38 of their
free motions hold their height, all within the time the other joints take).

Session 14 (rule ``free-motion-rises-over-masonry``, :mod:`kbts.site_pallets_across`: the pallet
across serves the courses whose free motions rise over the wall where that pays; the garden's
S2 picks 135 bricks across, 88 before): where the check samples it takes runs of consecutive
cycles (:func:`_sample_runs`): evenly spread single cycles each had the one before them built too
(140 cycles built for 96 checked); now 79 built for 70 checked (main: 96 for 88), planning
``run_plan`` CPU 5.3 -> 5.1 s; angled 88 cycles built for its 88 picks across (77 for 74 before),
5.9 -> 6.6 s; house 131.2 -> 131.0 s (96 cycles built both). The clearing motions are no longer
where the check's time goes (session 13's held fallback, 1.3 s a call, was the lost branch's):
the cycles' straight lines (``motion.cartesian.moving_line``) take ~85 % of it.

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
FREE_CLEARANCE = 0.010  # [m] the free motions' clearance over the masonry where the catalogue has no rule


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


_TOPS: dict[int, tuple] = {}  # id(boxes) -> (boxes, their tops [m]): _box_tops


def _box_tops(boxes) -> np.ndarray:
    """(n,) the tops [m] of :func:`brick_boxes`' boxes plus ``CLEARANCE`` (the bricks as laid),
    kept for the last few box tuples (the site planner asks thousands of crossings of one)."""
    got = _TOPS.get(id(boxes))
    if got is None or got[0] is not boxes:
        C, E, _ = boxes
        got = (boxes, C[:, 2] + E[:, 2] + CLEARANCE)
        if len(_TOPS) >= 8:
            _TOPS.clear()
        _TOPS[id(boxes)] = got
    return got[1]


def crossing_clear(base, a, b, z_floor: float, boxes, mask: np.ndarray, grow: float) -> bool:
    """True when no box of ``boxes`` (:func:`brick_boxes`) selected by ``mask`` ((n,) bool, the
    masonry built by then) within the sector about the arm axis ``base`` ((x, y, z, yaw) of the
    arm base) between the free motion's ends ``a``, ``b`` ((x, y) site [m]), grown by ``grow``
    [m], reaches above ``z_floor`` [m] (the held brick's bed at the motion's lowest less the
    clearance). See the module docstring."""
    C, E, _ = boxes
    idx = np.flatnonzero(mask & (_box_tops(boxes) > z_floor))  # (the boxes of the masonry reaching above the floor)
    if idx.size == 0:
        return True
    c, e = C[idx], E[idx]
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
    plan rectangles by the separating axes (:func:`motion.blend_clear.plan_overlap`)."""
    from motion.blend_clear import plan_overlap

    dz = np.abs(P[:, None, 2] - C[None, :, 2])
    hit = dz < h[2] + E[None, :, 2]
    if not hit.any():
        return hit
    return hit & plan_overlap(P, yaw, h, C, E, Y)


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


TRANSFER_CHECK_MAX = 96  # cycles the plan's exact check of the picks across builds at most (runs evenly spread; ~50 ms each)
SCOPES = ("across", "all")


def check_transfers(plan, layout, site_plan, robot, catalog, max_cycles: int | None = TRANSFER_CHECK_MAX,
                    scope: str = "across") -> tuple[list[TransferCollision], int, int]:
    """(collisions, cycles checked, bricks in scope): the exact check (module docstring) of the
    bricks in ``scope`` ("across": those picked from a pallet the rule :data:`RULE_ACROSS` set;
    "all": every brick of the plan), their cycles as the program runs them (the station's mount
    and laying order, :mod:`kbts.station_work`; chained as the simulation chains blended cycles:
    each begins at rest at the previous brick's release with that brick's place retract, the
    station's first from rest above its pick), against the masonry laid before each; up to
    ``max_cycles`` of them, evenly spread over those bricks in the program's order when there
    are more (every one with ``max_cycles`` None; in runs of consecutive cycles, :func:`_sample_runs`,
    so that no more than ``max_cycles`` are built). Bricks whose cycle cannot be built are left
    to the program (which names them)."""
    from kbts.errors import RuleError
    from kbts.program import ParameterSets
    from kbts.station_work import brick_index, work_of

    if scope not in SCOPES:
        raise ValueError(f"scope must be one of {', '.join(SCOPES)}, got {scope!r}")
    across = {p.id for p in site_plan.pallets if p.rule == RULE_ACROSS}
    if scope == "across" and not across:
        return [], 0, 0
    b = layout.bricks
    index = brick_index(layout)
    picks = {p.brick_index: p for p in site_plan.picks}
    params_of = ParameterSets(catalog, plan, layout)
    # the program's order of every stop, and the bricks in scope in it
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
            for t, i in enumerate(order) if scope == "all" or picks[i].pallet in across]
    total = len(todo)
    if max_cycles is not None and total > max_cycles:
        todo = [todo[j] for j in _sample_runs(todo, max_cycles)]
    boxes = brick_boxes(plan, layout)
    laid_before_run = []
    laid = np.zeros(len(b), bool)
    for st, work, order in runs:
        laid_before_run.append(laid.copy())
        laid[order] = True
    out: list[TransferCollision] = []
    checked = 0
    cycler = _Cycler(robot, plan, layout, picks, params_of, catalog)
    for r, t in todo:
        st, work, order = runs[r]
        i = order[t]
        built = laid_before_run[r].copy()
        built[order[:t]] = True
        got = cycler.cycle(st, work, order, t, built, boxes)
        if got is None:
            continue
        cyc, base, clearance = got
        checked += 1
        size = (float(b.along[i]), float(b.across[i]), float(b.height[i]))
        hit = free_motion_hit(robot.arm, base, cyc, size, boxes, built, clearance)
        if hit is not None:
            out.append(TransferCollision(str(b.id[i]), st.id, hit[0], f"brick {b.id[hit[1]]}", hit[2]))
    return out, checked, total


CHECK_RUN = 8  # [cycles] consecutive cycles of a stop checked together where the check samples


def _sample_runs(todo: list[tuple[int, int]], max_cycles: int) -> np.ndarray:
    """Indices into ``todo`` ((run, position in the run's order) in the program's order) of the
    cycles the exact check builds when there are more than ``max_cycles``: runs of up to
    :data:`CHECK_RUN` consecutive cycles of one stop, evenly spread, so that the cycles built
    (each run's own and the one before its first, whose end the first chains on) are at most
    ``max_cycles``. (Evenly spread single cycles each need the one before them built too: the
    garden's 135 picks across cost 140 cycles built for 96 checked.)"""
    total = len(todo)
    n_runs = max(1, max_cycles // (CHECK_RUN + 1))
    starts = np.unique(np.linspace(0, max(total - CHECK_RUN, 0), n_runs).round().astype(int))
    out: list[int] = []
    for s0 in starts:
        for j in range(int(s0), min(int(s0) + CHECK_RUN, total)):
            if j > s0 and (todo[j][0] != todo[j - 1][0] or todo[j][1] != todo[j - 1][1] + 1):
                break  # (a run ends where the stop's next cycle is not in scope)
            out.append(j)
    return np.unique(np.asarray(out, int))


class _Cycler:
    """The blended cycles of a station's bricks as the simulation runs them
    (:func:`sim.execute.phases.brick.plan_cycle`): brick ``t`` of the station's order begins at
    rest at brick ``t - 1``'s release with its place retract (``after``), the first from rest
    above its own pick; cycles built in order are carried on, a brick checked on its own has
    the one before it built first."""

    def __init__(self, robot, plan, layout, picks, params_of, catalog):
        self.robot, self.plan, self.layout, self.picks = robot, plan, layout, picks
        self.params_of, self.catalog = params_of, catalog
        self.last: tuple | None = None  # (station id, t, the cycle) of the last one built

    def _params(self, work, i):
        from dataclasses import replace

        params = self.params_of(i).cycle
        if work.mount is not None:
            params = replace(params, mortar_station=tuple(work.mount.station))
        return params

    def _build(self, st, work, order, t, prev, built, boxes):
        from kbts.reach import arm_base_pose
        from motion.errors import MotionError
        from motion.pickplace import brick_cycle, tool_target

        arm, b, i = self.robot.arm, self.layout.bricks, order[t]
        base = arm_base_pose(self.robot.platform, np.array([[st.x, st.y, st.yaw]], float))[0]
        cb, sb = math.cos(base[3]), math.sin(base[3])
        masonry = self.masonry(base, built, boxes, i)

        def in_arm(pose, offset):
            x, y, z, yaw = tool_target(pose, offset)
            dx, dy = x - base[0], y - base[1]
            return arm.brick_tool_pose(cb * dx + sb * dy, -sb * dx + cb * dy, z - base[2], yaw - base[3])

        params = self._params(work, i)
        pick_T = in_arm(self.picks[i].pick_pose, params.pick_offset)
        place_T = in_arm((b.x[i], b.y[i], b.z[i], b.yaw[i]), params.place_offset)
        chain = params.transfer_method == "blend"
        tries = []
        if prev is not None and chain:
            tries.append(dict(start_q=prev.q[-1].copy(), after=prev.poses["place"]))
        if prev is not None:
            top = prev.poses["place"].copy()
            top[2, 3] += params.band if chain else params.retract_height
            try:
                tries.append(dict(start_q=arm.inverse(top)))
            except MotionError:
                pass
        if not tries:
            tries.append({})
        for kw in tries:
            try:
                return brick_cycle(arm, pick_T, place_T, params, retract=not chain, masonry=masonry, **kw), base, params
            except MotionError:
                continue
        return None

    def masonry(self, base, built, boxes, i):
        """The :class:`motion.blend_clear.Masonry` brick ``i``'s cycle keeps above: the boxes of
        ``boxes`` (:func:`brick_boxes`) selected by ``built`` (the masonry laid before it) at
        their full size, in the arm base frame of ``base`` ((x, y, z, yaw) site)."""
        from motion.blend_clear import Masonry

        C, E, Y = boxes
        idx = np.flatnonzero(built)
        c, s = math.cos(base[3]), math.sin(base[3])
        T_inv = np.array([[c, s, 0.0, -(c * base[0] + s * base[1])], [-s, c, 0.0, s * base[0] - c * base[1]],
                          [0.0, 0.0, 1.0, -base[2]], [0.0, 0.0, 0.0, 1.0]])
        b = self.layout.bricks
        rule = across_rule(self.catalog, str(b.brick[i]), self.params_of.mortar[str(b.wall[i])], 0.0)
        held = (float(b.along[i]), float(b.across[i]), float(b.height[i]))
        return Masonry.in_frame(T_inv, float(base[3]), C[idx], E[idx] + CLEARANCE, Y[idx], held,
                                rule.clearance if rule is not None else FREE_CLEARANCE)

    def cycle(self, st, work, order, t, built, boxes):
        """(cycle, arm base (x, y, z, yaw) site, the rule's clearance [m]) of brick ``order[t]``
        of station ``st`` (``built``: the masonry laid before it, ``boxes``: :func:`brick_boxes`),
        or None when it cannot be built."""
        prev = None
        if t > 0:
            if self.last is not None and self.last[0] == st.id and self.last[1] == t - 1:
                prev = self.last[2]
            else:
                before = built.copy()
                before[order[t - 1]] = False
                got = self._build(st, work, order, t - 1, None, before, boxes)
                prev = None if got is None else got[0]
        got = self._build(st, work, order, t, prev, built, boxes)
        if got is None:
            self.last = None
            return None
        cyc, base, params = got
        self.last = (st.id, t, cyc)
        i, b = order[t], self.layout.bricks
        rule = across_rule(self.catalog, str(b.brick[i]), self.params_of.mortar[str(b.wall[i])], params.band)
        return cyc, base, rule.clearance if rule is not None else 0.0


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
