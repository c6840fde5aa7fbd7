"""More stops where they save robot time (issues 17 and 18): rule :data:`RULE_TIME`
(``stations-shortest-robot-time``), applied with the site option ``stops: "fastest"``.
Frames: site frame [m, rad]; times [s].

The station search (:mod:`kbts.station_search`) gives the fewest stops (issue 17: each stop costs
a drive, localisation and levelling), and :mod:`kbts.station_cycles` moves each within
``RESEAT_RADIUS`` for its cycles. But a stop that lays a long stretch of wall swings the arm far
to its ends: on the garden wall (4.49 m, two stops) the admissible-pick bound is ~12.05 s a cycle
at the two stops and 8.40 s over any station beside the wall (:mod:`motion.cycle_pick_ceiling`).
The right objective is the total robot time: a stop is worth adding when the cycles it shortens
save more than it costs.

:func:`split_candidates` proposes, for each stop, its replacement by two stops in turn: near
each quarter point of the stop's bricks along their principal axis (arm base within
``SPLIT_WINDOW``, the stop's distance from the wall, any heading) the ``SPLIT_NEAR`` candidates
with the shortest estimated transfers for that half of the bricks, the stop itself among them,
in either order. The other stops keep exactly their bricks;
the stop's bricks are dealt between the two in build order, each to the stop whose arm base
is nearer, but to the earlier only when what it rests on of the stop went there too (a rake
between the two; lintels and lift gates then by the latest fit of the build order,
:func:`kbts.station_levels._latest_fit`). Each new
stop must be free and connected to the open site in the world as built up to and including
its bricks (it drives out), and localise on arrival, in the world built before it (the checks
of :func:`kbts.station_cycles.reseat_stops`);
every brick is in reach of its stop by construction. The proposals are ranked by the planner's
transfers estimate (:func:`kbts.station_cycles.station_cycles`, rest to rest) less the stop's
cost (its set-up and the longer drive, as :func:`motion.stop_time.stop_cost` times them: straight
drives turning at the start, :func:`_drive`).

:func:`fastest_stops` then builds ``CONFIRM`` proposals (the best of each stop first) as whole plans (pallets, routes,
collision repair, the schedule) and takes one only when the schedule's robot time
(``schedule.robot_hours``: the blended cycle estimate of :mod:`kbts.site_schedule`, which matches
the simulation within ~0.3 %, + each stop's drive and set-up, :mod:`motion.stop_time`) falls by at least
``MIN_GAIN``; it repeats on the new plan for up to ``MAX_ADDED`` more stops. So the plan taken is
never slower by the schedule's estimate than the fewest-stop plan, and lays the same bricks. The
record (``station_search.station_time``) names the rule, the stop counts and the robot time and
mean cycle before -> after, and each split taken.

Measured (session 9, this 2-core machine; ``wallbuilder simulate data/walls/garden-wall.json``,
246 bricks): ``stops: "fewest"`` 2 stops, 241 bricks/h whole run (247 cycles), mean cycle 14.59 s,
3,671 s simulated; ``"fastest"`` splits S2 (156 bricks, 2.75 m) into 2.75 m (60) and 3.26 m
(96): 3 stops, **248/h** (255 cycles), mean cycle 14.13 s, 3,569 s (-2.8 %); the schedule said
3,804 -> 3,696 s (-2.8 %), mean cycle 14.97 -> 14.28 s; accuracy within the issue's targets
(placement p95 0.37 -> 0.48 mm, arm max 0.194 -> 0.196 mm, path max 0.41 -> 0.44 mm). The
transfers estimate ranked that split last (2 s of 1,125 s saved): the schedule, not the
estimate, finds it, so the best split of each stop is built first (:func:`_to_build`). A 4th
stop (S1 split too) the schedule refuses (3,727 s: its cycles 14.15 s but 60 s a stop); a
forced 4-stop plan simulated 242/h (cycles 14.35 s), a forced 3-stop split of S1 232/h. The
simulated stop costs ~33 s with a turn on the spot and ~11 s for a short straight drive
(localise, level 0.84 s, fine positioning), against the schedule's ``STOP_OVERHEAD`` 60 s: with
the simulated cost the 4th stop would pay by some 1 %. Planning CPU with the rule: garden 3.7 ->
20 s (8 plans built), room 24 s (one valid split, refused: 8 stops kept).

Session 16 (the stops timed by :mod:`motion.stop_time`, garden 5.1 / 33.7 s against 4.9 / 33.2 s
simulated, and the half-turn ties of :mod:`motion.half_turn` fixed: schedule 13.99 s a cycle against
13.90 s simulated): every garden split is estimated slower (3,532-3,767 s against 3,480 s, cycles
14.13-15.07 s), so ``"fastest"`` keeps the two stops (259 / 252 bricks/h simulated, as ``"fewest"``);
planning CPU 12 -> 28 s (4 plans built).

Session 18 (the rule is the default, ``stops: "fastest"``): only each stop's best split by the
estimate is built (:func:`_to_build`); a stop whose split the schedule refused is not weighed again
while it keeps its candidate and bricks; the estimates are kept per candidate and bricks
(:func:`_cycles`); and a stop is not weighed where no candidate near it can stand in the world
before it (:func:`_may_stand`, exact: every pair holds one) or split it with the stop itself in
build order (:func:`_splits_with_itself`). Garden: the same split (S2 -> 60 + 96 bricks, schedule
3,013 -> 2,920 s), 8 -> 4 plans built, the rule's CPU 25.7 -> 14.1 s; house: 124 estimates, 9.5 s
-> none, 0.6 s (no deal along a wall keeps its lift gates); room: 2.5 s and one plan built (refused).

Where the plan gives its pallets the rule is
not applied (as :mod:`kbts.station_cycles`: the proposals' estimate weighs auto pallets).
"""
from __future__ import annotations

import logging
import math

import numpy as np

from kbts.reach import arm_base_pose
from kbts.site_world import connected_to
from kbts.station_cycles import station_cycles
from kbts.station_levels import _latest_fit, _Levels

log = logging.getLogger(__name__)

RULE_TIME = "stations-shortest-robot-time"
MAX_ADDED = 4  # stops the rule may add to the fewest-stop plan
MIN_SPLIT = 8  # a stop with fewer bricks is not split
SPLIT_NEAR = 2  # candidates kept near each quarter point of a stop's bricks (the best for the bricks of that half)
SPLIT_WINDOW = 0.5  # [m] along the bricks: candidates whose arm base is this near a quarter point are weighed
CONFIRM = 4  # proposals per round built as whole plans and timed by the schedule (_to_build)
MIN_GAIN = 0.005  # share of the robot time a plan with more stops must save


def _levels(layout) -> _Levels:
    """The build order's levels with ``sup`` (CSR: row i the items brick i rests on or follows)."""
    lv = _Levels(layout)
    lv.sup = lv.dep.T.tocsr()
    return lv


def _near(ctx, cand: int, axis: np.ndarray, origin: np.ndarray, target: float) -> np.ndarray:
    """Candidates of ``cand``'s wall at its distance from the wall (across ``axis``, the bricks'
    principal direction), any heading, whose arm base lies within ``SPLIT_WINDOW`` along
    ``axis`` of ``target`` (from ``origin``)."""
    poses = ctx.cands.poses
    m = np.flatnonzero(ctx.cands.wall == ctx.cands.wall[cand])
    normal = np.array([-axis[1], axis[0]])
    across = (poses[m, :2] - poses[cand, :2]) @ normal
    m = m[np.abs(across) < 0.02]
    along = (arm_base_pose(ctx.robot.platform, poses[m])[:, :2] - origin) @ axis
    return m[np.abs(along - target) <= SPLIT_WINDOW + 1e-9]


def _axis(xy: np.ndarray) -> np.ndarray:
    """(2,) unit principal direction of the points ``xy`` ((N, 2); x when they are one point)."""
    c = xy - xy.mean(axis=0)
    if len(xy) < 2 or not np.any(c):
        return np.array([1.0, 0.0])
    _, vec = np.linalg.eigh(c.T @ c)
    return vec[:, -1]


def _deal(lv, ctx, seq, cur, k, a, b, bricks):
    """(items,) stop per item of ``seq`` with stop ``k`` replaced by ``a`` then ``b`` (the other
    stops keep their bricks ``cur``), and the new sequence. ``bricks`` (stop ``k``'s, in build
    order) are dealt in that order, each to the stop whose arm base is nearer where it reaches
    it, but to ``a`` (the earlier) only when everything of the stop it rests on went to ``a``:
    a rake between the two. The lintels and lift gates follow by the latest fit; None when a
    brick neither reaches nor the fit exists."""
    n, reach = ctx.n, ctx.reach
    new = seq[:k] + [a, b] + seq[k + 1:]
    base = arm_base_pose(ctx.robot.platform, ctx.cands.poses[[a, b]])[:, :2]
    xy = ctx.poses[bricks, :2]
    prefer_a = np.hypot(*(xy - base[0]).T) <= np.hypot(*(xy - base[1]).T)
    ra, rb = np.zeros(n, bool), np.zeros(n, bool)
    ra[reach[a].indices] = True
    rb[reach[b].indices] = True
    sup = lv.sup
    to = np.full(n, -1, np.int64)  # 0: a, 1: b, -1: not this stop's
    for j, i in enumerate(bricks):
        rests = sup.indices[sup.indptr[i]:sup.indptr[i + 1]]
        rests = rests[rests < n]
        on_b = bool((to[rests] == 1).any())
        if ra[i] and not on_b and (prefer_a[j] or not rb[i]):
            to[i] = 0
        elif rb[i]:
            to[i] = 1
        else:
            return None, new
    allowed = np.ones((len(new), lv.items), bool)
    old_row = np.where(np.arange(len(new)) <= k, np.arange(len(new)), np.arange(len(new)) - 1)
    allowed[:, :n] = cur[:n][None, :] == old_row[:, None]  # every other brick at its own stop
    allowed[k, :n] = to == 0
    allowed[k + 1, :n] = to == 1
    return _latest_fit(lv, allowed), new


def _stop_ok(ctx, c: int, before: np.ndarray, after: np.ndarray) -> bool:
    """Free and connected to the open site in the world with ``after`` built (its own bricks
    laid: it drives out), and localising on arrival, with ``before`` built (the checks of
    :func:`kbts.station_cycles.reseat_stops`; (n,) bool each)."""
    world = ctx.world_at(after)
    pose = ctx.cands.poses[c]
    if world.collides(*pose) or not bool(connected_to(world, ctx.ref, pose[None])[0]):
        return False
    return ctx.adm is None or bool(ctx.adm(ctx.world_at(before), before, np.array([c]))[0])


def _may_stand(ctx, cands: np.ndarray, before: np.ndarray) -> np.ndarray:
    """(len(cands),) bool: free, connected to the open site and localising in the world with
    ``before`` ((n,) bool) built. Either stop of a split of stop k needs this with ``before``
    the bricks of the stops before k: the world it is checked in (:func:`_stop_ok`) holds at
    least those, and freedom, access and sight only fall as walls rise."""
    world = ctx.world_at(before)
    poses = ctx.cands.poses[cands]
    ok = np.array([not world.collides(*p) for p in poses], bool)
    if ok.any():
        ok[ok] = connected_to(world, ctx.ref, poses[ok])
    if ok.any() and ctx.adm is not None:
        ok[ok] = ctx.adm(world, before, cands[ok])
    return ok


def _splits_with_itself(lv, ctx, seq, cur, k: int, bricks: np.ndarray, pools) -> bool:
    """Whether a candidate of the first pool, before the stop ``seq[k]`` itself, or of the second,
    after it, takes a share of its bricks in build order (:func:`_deal` fits: no estimate
    needed). A stop where none does is not weighed: the pairs of two pool candidates then failed
    too where measured (the house: each stop lays courses on both sides of a lift gate of rule
    masonry-lift, and every deal along the wall breaks it: 100 of 100 pairs, 124 estimates of
    the pools, ~9 s of CPU, for no proposal)."""
    c = int(seq[k])
    for j, (pool, _) in enumerate(pools):
        for x in pool:
            if int(x) == c:
                continue
            a, b = (int(x), c) if j == 0 else (c, int(x))
            if _deal(lv, ctx, seq, cur, k, a, b, bricks)[0] is not None:
                return True
    return False


def _drive(ctx, seq: list[int]) -> float:
    """[s] the straight drives between consecutive stops (from the start when there is one),
    each turning on the spot at its start (:func:`motion.stop_time.direct_route_time`)."""
    from motion.stop_time import direct_route_time  # noqa: PLC0415

    p = ctx.cands.poses[seq]
    if ctx.start is not None:
        p = np.vstack([np.asarray(ctx.start, float)[None, :3], p])
    return float(sum(direct_route_time(ctx.robot, a, b) for a, b in zip(p[:-1], p[1:])))


def _setup(ctx) -> float:
    """[s] an added stop's set-up (:func:`motion.stop_time.setup_time`, with its correction)."""
    from kbts.program import LOCALIZE_TIME  # noqa: PLC0415
    from motion.stop_time import setup_time  # noqa: PLC0415

    return setup_time(ctx.robot, max(1, int(round(LOCALIZE_TIME * ctx.robot.sensors.laser.scan_rate))), 1)


def _cycles(ctx, cand: int, bricks: np.ndarray) -> float:
    """:func:`kbts.station_cycles.station_cycles` of ``bricks`` from ``cand``, kept in
    ``ctx.memo["split_cycles"]`` (it depends on nothing else: the finished site, no other
    pallets): a later round weighs the stops it did not split with the same figures."""
    memo = ctx.memo.setdefault("split_cycles", {})
    key = stop_key(cand, bricks)
    if key not in memo:
        memo[key] = station_cycles(ctx, int(cand), np.asarray(bricks, np.int64))
    return memo[key]


def stop_key(cand: int, bricks) -> tuple[int, bytes]:
    """A stop as the rule remembers it: its candidate and its bricks (in order)."""
    return int(cand), np.asarray(bricks, np.int64).tobytes()


def split_candidates(ctx, seq: list[int], sets: list[np.ndarray], lints: dict[int, list[int]],
                     lv: _Levels | None = None, skip: frozenset | set = frozenset()) -> list[dict]:
    """The valid splits of one stop into two (module docstring), best first by the estimated
    transfers saved less the added stop's cost: dicts with ``seq``, ``sets``, ``lints``,
    ``stop`` (the split one), ``key`` (its :func:`stop_key`), ``gain_s`` (estimated transfers
    before - after), ``cost_s``. The stops in ``skip`` (:func:`stop_key`) are not split."""
    lv = lv or _levels(ctx.layout)
    n = ctx.n
    seq = [int(c) for c in seq]
    cur = np.full(lv.items, -1, np.int64)
    for k, s_ in enumerate(sets):
        cur[np.asarray(s_, np.int64)] = k
    drive0, setup = _drive(ctx, seq), _setup(ctx)
    out, seen = [], set()
    for k, c in enumerate(seq):
        bricks = np.asarray(sets[k], np.int64)
        if len(bricks) < MIN_SPLIT or stop_key(c, bricks) in skip:
            continue
        xy = ctx.poses[bricks, :2]
        axis = _axis(xy)
        origin = xy.mean(axis=0)
        t = (xy - origin) @ axis
        mid = float(np.median(t))
        pools = []
        for q, half in ((0.25, bricks[t <= mid]), (0.75, bricks[t > mid])):
            pool = _near(ctx, c, axis, origin, float(np.quantile(t, q)))
            if len(pool) and len(half):  # in reach of all the half's bricks
                pool = pool[np.asarray(ctx.reach[pool][:, half].sum(axis=1)).ravel() == len(half)]
            pools.append((pool, half))
        others = np.setdiff1d(np.concatenate([p_ for p_, _ in pools]), [c])
        if not _may_stand(ctx, others, cur[:n] < k).any():
            continue  # every pair holds one of them: no split of this stop can be valid
        if not _splits_with_itself(lv, ctx, seq, cur, k, bricks, pools):
            continue
        base = _cycles(ctx, c, bricks)
        if not math.isfinite(base):
            continue
        near = []
        for pool, half in pools:  # best for the half's bricks first
            cost = [_cycles(ctx, int(a), half) for a in pool]
            near.append([int(pool[i]) for i in np.argsort(cost, kind="stable")[:SPLIT_NEAR]
                         if math.isfinite(cost[i])])
        pairs = {(x, y) for x in near[0] + [c] for y in near[1] + [c] if x != y}
        pairs |= {(y, x) for x, y in pairs}
        for a, b in sorted(pairs):
            fit, new = _deal(lv, ctx, seq, cur, k, a, b, bricks)
            if fit is None:
                continue
            ba, bb = bricks[fit[bricks] == k], bricks[fit[bricks] == k + 1]
            if len(ba) == 0 or len(bb) == 0:
                continue
            key = (k, a, b, ba.tobytes())
            if key in seen:
                continue
            seen.add(key)
            if not (_stop_ok(ctx, a, fit[:n] < k, fit[:n] <= k) and _stop_ok(ctx, b, fit[:n] <= k, fit[:n] <= k + 1)):
                continue
            after = _cycles(ctx, a, ba) + _cycles(ctx, b, bb)
            if not math.isfinite(after):
                continue
            cost = setup + max(0.0, _drive(ctx, new) - drive0)
            new_sets = [np.flatnonzero(fit[:n] == j) for j in range(len(new))]
            n_lint = len(ctx.layout.lintels)
            new_lints = {j: sorted(np.flatnonzero(fit[n:n + n_lint] == j).tolist()) for j in range(len(new))}
            out.append({"seq": new, "sets": new_sets, "lints": {j: v_ for j, v_ in new_lints.items() if v_},
                        "stop": k, "key": stop_key(c, bricks), "gain_s": base - after, "cost_s": cost,
                        "split": {"stop": k, "bricks": int(len(bricks)), "into": [int(len(ba)), int(len(bb))],
                                  "at": [[round(float(x), 3) for x in ctx.cands.poses[a]],
                                         [round(float(x), 3) for x in ctx.cands.poses[b]]],
                                  "estimated_transfers_s": [round(base, 1), round(after, 1)]}})
    out.sort(key=lambda d: -(d["gain_s"] - d["cost_s"]))
    return out


def _to_build(props: list[dict]) -> list[dict]:
    """The proposals built as plans: the best by the estimate of each stop split, ``CONFIRM``
    at most (the transfers estimate ranks splits of one stop well, not so well across stops: it
    weighs a fresh pallet at each stop's best spot; on the garden a stop's second and third
    splits by the estimate were built for nothing: 3,278 and 3,076 s against its first's 3,299 s
    and the other stop's 2,920 s)."""
    out, stops = [], set()
    for p in props:
        if p["stop"] not in stops:
            stops.add(p["stop"])
            out.append(p)
    return out[:CONFIRM]


def _figures(plan) -> tuple[float, float, int]:
    """(robot time [s], mean cycle [s], stops) of a built plan by its schedule."""
    s = plan.schedule or {}
    return float(s.get("robot_hours", math.inf)) * 3600.0, float(s.get("cycle_s_mean", math.nan)), len(plan.stations)


def fastest_stops(ctx, seq, sets, lints, built, build) -> tuple[object, dict]:
    """The plan with the least robot time by the schedule among the fewest-stop plan ``built``
    (of ``seq``, ``sets``, ``lints``) and those with up to ``MAX_ADDED`` stops split in
    (module docstring). ``build(seq, sets, lints)`` -> a built plan (pallets, routes, collision
    repair, schedule). Returns (the plan, the rule's record)."""
    t0, c0, k0 = _figures(built)
    if getattr(ctx, "given", False):  # the plan's own pallets: the proposals' estimate weighs auto pallets
        return built, {"rule": RULE_TIME, "stops": [k0, k0], "robot_time_s": [round(t0, 1)] * 2,
                       "cycle_s_mean": [round(c0, 3)] * 2, "plans_built": 0, "splits": [],
                       "skipped": "the plan gives its pallets"}
    lv = _levels(ctx.layout)
    best = built
    cur_t = t0
    seq, sets, lints = [int(c) for c in seq], list(sets), dict(lints)
    taken, tried = [], 0
    refused: set = set()  # stops (stop_key) whose best split a round built and found not to save MIN_GAIN
    for _ in range(MAX_ADDED):
        # the schedule judges: even a split the estimate calls slower
        props = split_candidates(ctx, seq, sets, lints, lv, skip=refused)
        better = None
        for p in _to_build(props):
            tried += 1
            plan = build(p["seq"], p["sets"], p["lints"])
            t, cyc, _ = _figures(plan)
            log.info("%s: split stop %d -> robot time %.0f s (now %.0f s), mean cycle %.3f s", RULE_TIME,
                     p["stop"], t, cur_t, cyc)
            if t > (1.0 - MIN_GAIN) * cur_t:
                if "key" in p:  # not split again while it keeps its candidate and bricks
                    refused.add(p["key"])
            elif better is None or t < better[0]:
                better = (t, p, plan)
        if better is None:
            break
        cur_t, p, best = better
        seq, sets, lints = p["seq"], p["sets"], p["lints"]
        taken.append(dict(p["split"], robot_time_s=round(cur_t, 1)))
    t1, c1, k1 = _figures(best)
    record = {"rule": RULE_TIME, "stops": [k0, k1], "robot_time_s": [round(t0, 1), round(t1, 1)],
              "cycle_s_mean": [round(c0, 3), round(c1, 3)], "plans_built": tried, "splits": taken}
    log.info("%s: %d -> %d stops, robot time %.0f -> %.0f s", RULE_TIME, k0, k1, t0, t1)
    return best, record
