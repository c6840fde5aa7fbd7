"""The order of the bricks within a station (issue 18 item 3, issue 17 item 3): swings that do
not reach over the courses already built.

A brick cycle swings the arm twice between the lines: ``transfer_place`` from the end of the
mortar pass to above the place, holding the brick, and ``return`` from above the place to the
next pick, empty. The slew theta1 carries the gripper over whatever lies between the two angles,
and the vertical axis moves at the same time, so a brick already laid there in the same course
(or higher) is passed over at a few centimetres, or, where the swing descends, through. The site
plan lays a station's bricks in build order (course by course, along each run), which at a stop
beside the wall's middle swings over half of each course.

:data:`RULE_ORDER` (``station-order-clear-swings``) orders them again, keeping every brick after
the bricks and lintels it rests on: lift by lift (the masonry ``lift_per_day`` rule,
``masonry-lift``), and within a lift course level by course level (bricks of one level never
rest on each other), and within a level greedily the brick whose loaded swing from the
applicator passes over the fewest built bricks of its level or higher, ties to the brick
farthest (in slew) from the applicator (which lays a course from its far ends towards the
applicator, so that the loaded swing never crosses it), then to the build order. A second
greedy also weighs the empty return to the pallet before the slew; of the two and the build
order, the order with the fewest (loaded, then empty) swings over built bricks is laid. Angles are the arm's theta1 above each brick's clearance band at the
station (closed-form batch IK), the applicator's at the end of its pass; a built brick is in a
swing's way when its centre's slew lies strictly between the swing's ends and its radius within
the swing's radii (``RADIAL_MARGIN``). The pallet slots are taken in the site plan's order (top
layer first): the k-th brick of a type laid at the station takes the k-th slot its type used
there.

Place moves over the stop's own courses (issue 17 §3): given the pairs where laying brick a
would touch brick b of the same stop once b is built (:mod:`kbts.station_contacts`, the
collision check's probes and FCL), a is laid before b wherever b is not among a's supports
(directly or through other such pairs) and b is not of an earlier lift; a brick that others
must wait for is laid by the lowest level of those waiting on it, so it goes in as soon as its
own supports are laid and the course it would reach through follows. A pair the order cannot
keep is counted (``place_contacts.left``) and left to the collision check, which names it.

Cycle time: the swings' lengths change little (the pallet slots and the place poses do not move;
only which place precedes which pick), see ``benchmarks/bench_cycle.py``.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from kbts.applicator import to_arm_frame
from motion.cycle_estimate import brick_joints, mortar_joints

RULE_ORDER = "station-order-clear-swings"
RULE_BUILD = "station-order-build-order"  # no applicator angle to order by: the site plan's order
RADIAL_MARGIN = 0.15  # [m] a built brick this far beyond a swing's radii is out of its way
LEVEL_TOL = 1e-3  # [m] bricks whose undersides differ by less are on one level


@dataclass(frozen=True)
class StationOrder:
    """A station's laying order: ``bricks`` (layout indices), the site plan's ``picks`` for them
    re-dealt in that order (the k-th brick of a type takes the k-th slot of its type), the rule,
    and the swings over built bricks (loaded, empty) in the build order and in this one."""

    bricks: tuple[int, ...]
    picks: tuple
    rule: str
    swings_over_before: tuple[int, int]
    swings_over_after: tuple[int, int]
    place_contacts: tuple[int, int] = (0, 0)  # (pairs the order avoids, pairs it cannot) of the stop's own bricks

    def to_json(self) -> dict:
        d = {"rule": self.rule,
             "swings_over_built": {"build_order": {"loaded": self.swings_over_before[0],
                                                   "empty": self.swings_over_before[1]},
                                   "laid": {"loaded": self.swings_over_after[0],
                                            "empty": self.swings_over_after[1]}}}
        if any(self.place_contacts):
            d["place_contacts"] = {"avoided": self.place_contacts[0], "left": self.place_contacts[1]}
        return d


def _in_way(theta: np.ndarray, radius: np.ndarray, a: np.ndarray, ra: np.ndarray) -> np.ndarray:
    """(n, n) bool: brick j's centre (theta[j], radius[j]) lies in the swing from (a[i], ra[i])
    to brick i (theta[i], radius[i]), strictly between its ends in slew."""
    lo, hi = np.minimum(a, theta)[:, None], np.maximum(a, theta)[:, None]
    rlo = np.minimum(ra, radius)[:, None] - RADIAL_MARGIN
    rhi = np.maximum(ra, radius)[:, None] + RADIAL_MARGIN
    t, r = theta[None, :], radius[None, :]
    way = (t > lo) & (t < hi) & (r >= rlo) & (r <= rhi)
    np.fill_diagonal(way, False)
    return way


def count_swings_over(order, loaded: np.ndarray, empty: np.ndarray) -> tuple[int, int]:
    """(loaded, empty) swings' built bricks in the way over the laying ``order`` (positions
    into the matrices of :func:`order_station`)."""
    built = np.zeros(len(loaded), bool)
    n_l = n_e = 0
    for i in order:
        n_l += int(loaded[i] @ built)
        built[i] = True
        n_e += int(empty[i] @ built)
    return n_l, n_e


def order_station(robot, station, bricks, picks, layout, band: float, mortar: tuple | None,
                  pass_length: float, contacts=None) -> StationOrder:
    """The laying order of a station's ``bricks`` (layout indices, build order) with the site
    plan's ``picks`` (same order) from the vehicle at ``station`` (x, y, yaw) (module
    docstring); ``mortar``: the applicator's pose (x, y, z, yaw) in the arm base frame (None:
    no mortar pass: the build order stays). ``contacts``: pairs (a, b) of positions into
    ``bricks`` where laying a would touch b built (:func:`kbts.station_contacts.own_contacts`):
    a is laid before b wherever the supports and the lift allow (:func:`_contact_edges`)."""
    b = layout.bricks
    idx = np.asarray(bricks, int)
    n = len(idx)
    if n < 2 or mortar is None:
        return StationOrder(tuple(int(i) for i in idx), tuple(picks), RULE_BUILD, (0, 0), (0, 0))
    arm, platform = robot.arm, robot.platform
    places = to_arm_frame(platform, station, np.c_[b.x[idx], b.y[idx], b.z[idx], b.yaw[idx]])
    pk = to_arm_frame(platform, station, np.array([p.pick_pose for p in picks], float))
    lift = np.array([0.0, 0.0, band, 0.0])
    ql, okl = brick_joints(arm, places + lift)
    qp, okp = brick_joints(arm, pk + lift)
    m = mortar_joints(arm, mortar, pass_length)
    if m is None or not (okl.all() and okp.all()):
        return StationOrder(tuple(int(i) for i in idx), tuple(picks), RULE_BUILD, (0, 0), (0, 0))
    theta, radius = ql[:, 0], np.hypot(places[:, 0], places[:, 1])
    mx, my, _, myaw = (float(v) for v in mortar)
    th_m = float(m[1][0])  # the loaded swing leaves the pass's end
    r_m = float(np.hypot(mx + 0.5 * pass_length * np.cos(myaw), my + 0.5 * pass_length * np.sin(myaw)))
    # the empty return of brick i goes to its type's picks at this stop (their mean slew)
    types = np.array([str(b.brick[i]) for i in idx])
    th_pick = np.empty(n)
    r_pick = np.empty(n)
    rp = np.hypot(pk[:, 0], pk[:, 1])
    for t in set(types.tolist()):
        sel = types == t
        th_pick[sel], r_pick[sel] = qp[sel, 0].mean(), rp[sel].mean()
    zb = b.z[idx] - 0.5 * b.height[idx]
    zt = b.z[idx] + 0.5 * b.height[idx]
    high = zt[None, :] > zb[:, None] + LEVEL_TOL  # j is of i's level or higher
    loaded = _in_way(theta, radius, np.full(n, th_m), np.full(n, r_m)) & high
    empty = _in_way(theta, radius, th_pick, r_pick) & high
    # precedence within the station: a brick after its supports laid here, and after the
    # supports here of the lintels it rests on
    pos = {int(i): k for k, i in enumerate(idx)}
    nb = len(b)
    need: list[set[int]] = []
    for i in idx:
        s: set[int] = set()
        for j in b.supports_of(int(i)):
            j = int(j)
            if j < nb:
                if j in pos:
                    s.add(pos[j])
            else:
                s.update(pos[int(k)] for k in layout.lintels[j - nb].supports if int(k) in pos)
        need.append(s)
    level = np.round(zb / LEVEL_TOL).astype(np.int64)
    lift_i = np.zeros(n, np.int64) if b.lift is None else np.asarray(b.lift, np.int64)[idx]
    far = np.abs(theta - th_m)
    loaded_i, empty_i = loaded.astype(np.int64), empty.astype(np.int64)
    first, left = _contact_edges(need, contacts or (), lift_i)
    for a, c in first:
        need[c].add(a)
    level = _contact_levels(level, first)

    dependents: list[list[int]] = [[] for _ in range(n)]
    for k, s in enumerate(need):
        for j in s:
            dependents[j].append(k)
    n_need = np.array([len(s) for s in need], np.int64)

    def greedy(weigh_empty: bool) -> list[int] | None:
        done = np.zeros(n, bool)
        unmet = n_need.copy()  # needs of each brick not laid yet: ready when none is left
        order: list[int] = []
        for _ in range(n):
            ready = ~done & (unmet == 0)
            if not ready.any():  # the build order was not a valid one here
                return None
            ready &= lift_i == lift_i[ready].min()  # lift by lift (rule masonry-lift)
            cand = np.flatnonzero(ready & (level == level[ready].min()))
            n_l = loaded_i[cand] @ done
            n_e = empty_i[cand] @ done if weigh_empty else np.zeros(len(cand), np.int64)
            k = int(cand[np.lexsort((cand, -far[cand], n_e, n_l))[0]])
            order.append(k)
            done[k] = True
            for d in dependents[k]:
                unmet[d] -= 1
        return order

    # the loaded swings first: far ends first keeps them clear; weighing the empty returns in
    # the same step can cost a loaded swing later (a greedy's myopia), so both are tried
    before = count_swings_over(range(n), loaded, empty)
    order, after_c = list(range(n)), before
    if first and any(a > c for a, c in first):  # the build order lays a brick over one it must not
        order, after_c = None, (np.inf, np.inf)
    for cand_order in (greedy(False), greedy(True)):
        if cand_order is not None:
            c = count_swings_over(cand_order, loaded, empty)
            if c < after_c:
                order, after_c = cand_order, c
    if order is None:  # no greedy finished (a build order that was not a valid one here): as before
        order, after_c = list(range(n)), before
    new_bricks = tuple(int(idx[k]) for k in order)
    # re-deal the slots: per type in the site plan's order
    slots: dict[str, list] = {}
    for t, p in zip(types, picks):
        slots.setdefault(t, []).append(p)
    taken = {t: 0 for t in slots}
    new_picks = []
    for k in order:
        t = types[k]
        p = slots[t][taken[t]]
        taken[t] += 1
        new_picks.append(p)
    return StationOrder(new_bricks, tuple(new_picks), RULE_ORDER, before, after_c, (len(first), len(left)))


def _contact_edges(need: list[set[int]], contacts, lift: np.ndarray) -> tuple[list, list]:
    """(edges taken, pairs left) of the contact pairs (a, b) (laying a touches b built): a pair
    whose b rests on a (through the supports) is kept by any order and dropped; an edge a
    before b is taken unless b must come before a already (a needs b through the
    supports or the edges taken: it would close a cycle) or a lies in a later lift than b
    (the station lays lift by lift). ``need``: each position's prerequisites (not changed)."""
    pre = [set(s) for s in need]
    anc = _ancestors(need)
    taken, left = [], []
    for a, c in sorted(set((int(a), int(c)) for a, c in contacts)):
        if a == c or anc[c, a]:  # (c rests on a, directly or not: laid after it anyway)
            continue
        if lift[a] > lift[c] or _requires(pre, a, c):
            left.append((a, c))
            continue
        pre[c].add(a)
        taken.append((a, c))
    return taken, left


def _ancestors(need: list[set[int]]) -> np.ndarray:
    """(n, n) bool: [i, j] where position i needs j first, directly or through others."""
    n = len(need)
    anc = np.zeros((n, n), bool)
    done = np.zeros(n, bool)
    for i in range(n):  # depth first, each position once its prerequisites are done
        stack = [i]
        while stack:
            k = stack[-1]
            if done[k]:
                stack.pop()
                continue
            todo = [j for j in need[k] if not done[j]]
            if todo:
                stack.extend(todo)
                continue
            for j in need[k]:
                anc[k, j] = True
                anc[k] |= anc[j]
            done[k] = True
            stack.pop()
    return anc


def _requires(pre: list[set[int]], a: int, c: int) -> bool:
    """Does position ``a`` need ``c`` first, directly or through others (``pre``)?"""
    seen = {a}
    stack = [a]
    while stack:
        for j in pre[stack.pop()]:
            if j == c:
                return True
            if j not in seen:
                seen.add(j)
                stack.append(j)
    return False


def _contact_levels(level: np.ndarray, edges) -> np.ndarray:
    """The levels the greedy lays by, with each brick that must precede others (``edges``: a
    before b) brought down to the lowest level of those waiting on it (transitively): it is
    laid as soon as it is ready in that level's round, and what waits on it right after."""
    out = level.copy()
    changed = bool(edges)
    while changed:
        changed = False
        for a, c in edges:
            if out[c] < out[a]:
                out[a] = out[c]
                changed = True
    return out
