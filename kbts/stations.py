"""Vehicle stations: candidates beside the walls, the lower bound, and the choice of stops
keeping the build order (:mod:`kbts.site` §2, §4). Frames: site frame [m, rad]."""
from __future__ import annotations

import logging
import math
from dataclasses import dataclass
from typing import Sequence

import numpy as np

from kbts.reach import MAX_REACH_PREFILTER, _local, arm_base_pose, reach_row
from kbts.site_types import SiteError
from kbts.station_takeaway import _remove_now, _take_by_levels  # noqa: F401 (re-exported)
from kbts.station_lifts import (RULE_LIFT, _lift_gates, item_lifts, lift_order_ok,  # noqa: F401 (re-exported)
                                 without_lifts)
from kbts.site_world import WALL_MARGIN, connected_to
from kbts.tie_order import tie_order_pairs
from kbts.station_cover import (BOUND_NODES, BOUND_TIME_CAP, MILP_MAX_BRICKS, cover_lower_bound,  # noqa: F401
                                packing_lower_bound)  # (re-exported)
from motion.progress import check_cancel, report
from motion.site_map import Footprint

log = logging.getLogger(__name__)

STATION_GAPS = (0.05, 0.25, 0.45)  # [m] vehicle side to the wall's margin
ALONG_STEP = 0.25  # [m] candidate spacing along a wall
CANDIDATE_HEADINGS = (0.0, math.pi, math.pi / 4, -math.pi / 4)  # [rad] vehicle yaw relative to the wall
NEAR_BEST = 1.0  # stops laying at least this share of the best count are ties (the nearest wins); measured: 0.98 gave 47 stops on house.json, 1.0 gives 35


@dataclass
class _Candidates:
    poses: np.ndarray  # (M, 3)
    side: np.ndarray  # (M,) +1: the wall is on the vehicle's left, -1: right
    wall: np.ndarray  # (M,) wall index


def _candidates(plan, footprint: Footprint) -> _Candidates:
    poses, side, wall = [], [], []
    hl = footprint.length / 2
    for wi, w in enumerate(plan.walls):
        ux, uy = w.direction
        nx, ny = -uy, ux
        n_along = int(math.floor((w.length + 2 * hl) / ALONG_STEP)) + 1
        along = np.linspace(-hl, w.length + hl, max(n_along, 2))
        for sgn in (1.0, -1.0):  # wall side: +1 vehicle on the wall's left (normal side)
            for gap in STATION_GAPS:
                off = w.thickness / 2 + WALL_MARGIN + gap + footprint.width / 2
                cx = w.start[0] + along * ux + sgn * off * nx
                cy = w.start[1] + along * uy + sgn * off * ny
                for heading in CANDIDATE_HEADINGS:
                    yaw = math.remainder(w.yaw + heading, 2 * math.pi)
                    # which side of the vehicle is the wall on: left when (wall - vehicle) . left > 0
                    left = (-math.sin(yaw), math.cos(yaw))
                    wall_side = 1.0 if (-sgn * nx) * left[0] + (-sgn * ny) * left[1] > 0 else -1.0
                    poses.append(np.c_[cx, cy, np.full(len(cx), yaw)])
                    side.append(np.full(len(cx), wall_side))
                    wall.append(np.full(len(cx), wi))
    return _Candidates(np.vstack(poses), np.concatenate(side), np.concatenate(wall))


def _lower_bound(plan, layout, reach) -> tuple[int, float]:
    """(stations lower bound, longest stretch [m] one stop covers); ``reach`` sparse (M, N)."""
    b = layout.bricks
    walls = {w.id: w for w in plan.walls}
    # along-wall coordinate of each brick centre
    along = np.empty(len(b))
    wall_ix = np.zeros(len(b), np.int64)
    for k, (wid, w) in enumerate(walls.items()):
        m = b.wall == wid
        ux, uy = w.direction
        along[m] = (b.x[m] - w.start[0]) * ux + (b.y[m] - w.start[1]) * uy
        wall_ix[m] = k
    stretch = 0.0
    rows = 20_000  # row blocks: the per-pair temporaries stay a few tens of MB on any wall
    for r0 in range(0, reach.shape[0], rows):
        coo = reach[r0:r0 + rows].tocoo()
        if coo.nnz == 0:
            continue
        key = coo.row.astype(np.int64) * len(walls) + wall_ix[coo.col]
        a = along[coo.col]
        # per (candidate, wall): the reached bricks' along span, max - min (unbuffered ufunc.at
        # on the dense key range: the same figures as sorting, ~50x faster on a house)
        hi = np.full(coo.shape[0] * len(walls), -np.inf)
        lo = np.full(len(hi), np.inf)
        np.maximum.at(hi, key, a)
        np.minimum.at(lo, key, a)
        used = hi > -np.inf
        stretch = max(stretch, float(np.max(hi[used] - lo[used])))
    total = sum(w.length for w in plan.walls)
    if stretch <= 0:
        return len(plan.walls), stretch
    return int(math.ceil(total / stretch - 1e-9)), stretch


CREW_HINT = (" (site option unreachable=crew lays the rest and lists these for the crew to lay by hand)")


def _unreachable_error(layout, arm, platform, cands: _Candidates, poses: np.ndarray, idx: np.ndarray) -> SiteError:
    b = layout.bricks
    base = arm_base_pose(platform, cands.poses)
    lines = []
    for i in idx[:20]:
        d = np.hypot(base[:, 0] - poses[i, 0], base[:, 1] - poses[i, 1])
        k = int(np.argmin(d)) if len(d) else -1
        if k < 0:
            lines.append(f"{b.id[i]}: no collision-free station")
            continue
        dz = poses[i, 2] - base[k, 2]
        why = []
        if d[k] > MAX_REACH_PREFILTER:
            why.append(f"nearest free station's arm axis {d[k]:.2f} m away")
        T = arm.brick_tool_pose(*_local(base[k], poses[i]))
        reason = arm.unreachable_reason(T)
        why.append(f"from the nearest station ({cands.poses[k][0]:.2f}, {cands.poses[k][1]:.2f}) m: "
                   f"{reason or 'pallet slot out of reach'} (height {dz:+.2f} m above the arm base)")
        lines.append(f"{b.id[i]}: " + "; ".join(why))
    more = f" (and {len(idx) - 20} more)" if len(idx) > 20 else ""
    exc = SiteError(f"{len(idx)} brick(s) cannot be reached from any station{CREW_HINT}: " + " | ".join(lines) + more,
                    code="unreachable_bricks")
    exc.bricks = np.asarray(idx, int)  # the layout indices (options.site.unreachable "crew" lays the rest)
    return exc



def _under_lintels(layout) -> tuple[np.ndarray, np.ndarray]:
    """(lintel item indices, brick indices): every brick of the lintel's wall below it within
    its length, i.e. the sill and the courses under the opening, and its bearings' columns.

    They are laid before the lintel (and so before the wall above its head), so that the arm
    never reaches through an opening under built masonry to lay a sill brick (issue 17 §3:
    in the house, sill bricks were laid after the wall over the window head)."""
    b = layout.bricks
    n = len(b)
    rows, cols = [], []
    for li, lt in enumerate(layout.lintels):
        m = np.flatnonzero(b.wall == lt.wall)
        if len(m) == 0:
            continue
        c, s_ = math.cos(lt.yaw), math.sin(lt.yaw)
        dx, dy = b.x[m] - lt.x, b.y[m] - lt.y
        along = dx * c + dy * s_
        below = m[(np.abs(along) < lt.length / 2) & (b.z[m] + b.height[m] / 2 <= lt.z - lt.height / 2 + 1e-6)]
        rows.append(np.full(len(below), n + li, np.int64))
        cols.append(below.astype(np.int64))
    if not rows:
        return np.zeros(0, np.int64), np.zeros(0, np.int64)
    return np.concatenate(rows), np.concatenate(cols)


def _support_matrix(layout):
    """Sparse S (items x items), S[i, s] = 1 when item s must be laid before item i (items:
    bricks, then lintels, then the lift gates of :func:`_lift_gates`): s supports i, s lies
    under lintel i (:func:`_under_lintels`), or s is of an earlier lift (rule ``masonry-lift``,
    through the gates); and the count per item."""
    from scipy.sparse import csr_matrix

    b = layout.bricks
    n = len(b)
    grows, gcols, gates = _lift_gates(layout)
    items = n + len(layout.lintels) + gates
    rows = np.repeat(np.arange(n), np.diff(b.support_ptr))
    cols = b.support_idx.astype(np.int64)
    lrows = [n + li for li, lt in enumerate(layout.lintels) for _ in lt.supports]
    lcols = [s_ for lt in layout.lintels for s_ in lt.supports]
    urows, ucols = _under_lintels(layout)
    trows, tcols = tie_order_pairs(layout)  # a tied cavity wall's leaves rise together
    rr = np.r_[rows, np.asarray(lrows, np.int64), urows, grows, trows]
    cc = np.r_[cols, np.asarray(lcols, np.int64), ucols, gcols, tcols]
    sup = csr_matrix((np.ones(len(rr), np.float32), (rr, cc)), shape=(items, items))
    sup.data[:] = 1.0  # duplicates (a bearing brick both supports and lies under) count once
    return sup, np.asarray(sup.sum(axis=1)).ravel()


def _dependent_levels(sup) -> np.ndarray:
    """(items,) int: 0 for an item nothing must be laid after, else 1 + the highest level of
    the items that must be laid after it (``sup``: :func:`_support_matrix`); -1 on a cycle. An
    item's dependents all have lower levels."""
    sup_c = sup.tocsr()
    left = np.diff(sup.T.tocsr().indptr).astype(np.int64)  # dependents not yet levelled
    level = np.full(sup.shape[0], -1, np.int64)
    frontier = np.flatnonzero(left == 0)
    lv = 0
    while len(frontier):
        level[frontier] = lv
        rows = sup_c[frontier]
        left -= np.bincount(rows.indices, minlength=len(left))
        cand = np.unique(rows.indices)
        frontier = cand[(left[cand] == 0) & (level[cand] < 0)]
        lv += 1
    return level


_CSC_CACHE: dict[int, tuple] = {}  # id(reach) -> (weak reference to it, its shape and nnz, its CSC copy)


def _csc_of(reach):
    """``reach.tocsc()``, converted once per reach matrix (the search plans the stops a few
    dozen times on the same 8 M entry house reach; each conversion ~30 ms). The reach is not
    modified after :func:`kbts.reach.reach_sets` builds it; shape and nnz are checked anyway."""
    import weakref

    got = _CSC_CACHE.get(id(reach))
    if got is not None and got[0]() is reach and got[1] == (reach.shape, reach.nnz):
        return got[2]
    csc = reach.tocsc()
    try:
        _CSC_CACHE[id(reach)] = (weakref.ref(reach), (reach.shape, reach.nnz), csc)
        weakref.finalize(reach, _CSC_CACHE.pop, id(reach), None)  # the copy goes with the matrix
    except TypeError:  # (not weakly referable: no cache)
        pass
    return csc


CHECK_WORLDS = 2000  # worlds whose candidate checks _plan_stations' ``checks`` keeps (2 x M bool each)
ADMISSIBLE_BLOCK = 2000  # candidates checked (free, drivable, localising) per call, best first
EVAL_CHUNK = 48  # candidates whose gain is computed at once (then the rest is pruned by its bound)


def _plan_stations(layout, reach, poses: np.ndarray, ref: np.ndarray, world_at, admissible=None,
                   cancel=None, progress=None, top_k: int = 300, pool: np.ndarray | None = None,
                   trace: list | None = None, replay: tuple[list, int] | None = None,
                   force: int | None = None, weight: np.ndarray | None = None, checks: dict | None = None,
                   ) -> tuple[list[int], list[np.ndarray], dict[int, list[int]]]:
    """Choose the stops by planning the build backwards, as unbuilding the finished walls.

    Start from every brick laid and the vehicle on the open site (``ref``). Each step picks the
    stop that is free and drivable from the open site in the world as it stands
    (``world_at(present)``: the walls still standing), passes ``admissible(world, present,
    cands) -> (C,) bool`` (e.g. it localises; see :mod:`kbts.site_localization`), and can take
    away the most bricks now (reachable, and every brick or lintel resting on them already
    gone); among those laying at least ``NEAR_BEST`` of the best, the nearest to the previous
    pick. Reversed, this is the build: at every stop the walls are lower than in the world the
    stop was chosen in, so (obstacles only grow) each stop is reachable from the open site when
    the vehicle drives there and after its bricks are laid; the vehicle never walls itself in,
    and the build order is kept (a brick's supports are laid at an earlier stop or earlier at
    the same one), lift by lift (rule ``masonry-lift``: every item of a lift before any of the
next, through the gates of :func:`_lift_gates`, which every stop "reaches" as it does a
lintel: one stop may end a lift and begin the next). Fewest stops first (greedy), then
driving distance (nearest).

    ``reach``: sparse (M, n) CSR (:func:`kbts.reach.reach_sets`). Freedom, drivability and
    ``admissible`` are monotone in the unbuilding (the world only shrinks: fewer obstacles,
    fewer occluders), so a candidate found admissible stays so and is not checked again;
    candidates are checked best first until ``top_k`` admissible ones are found, so a long
    wall costs a few thousand checks per stop, not all candidates.

    ``pool`` ((M,) bool): choose among these candidates while one of them can take bricks
    away, any other only when none can (the repair step of :func:`kbts.station_search.optimise_stations`).

    ``trace``: a list the unbuilding's steps are appended to, (candidate, items taken, the
    candidates known admissible then), in unbuilding order; ``replay`` (a trace, m): start
    from its first m steps instead of choosing them again (the search's repair: the steps
    before the dropped stop was chosen stay as they were).

    ``force``: the first step (after the replay) is this candidate when it is admissible and
    can take bricks away (the search's rollouts, :func:`kbts.station_search.pilot_stations`).

    ``checks`` (a dict, or None): the candidates' checks (free, drivable, ``admissible``) kept
    per world (its bricks standing) across the calls on the same site (same ``poses``, ``ref``,
    ``world_at`` and ``admissible``: the search's repairs meet the same worlds again); each
    check is a function of the candidate and the world alone, so sharing it changes no result.

    ``weight`` ((n,) float > 0, no units): the gain is the weighted count of the bricks a stop
    takes away (the plain count without it; all ones gives the same plan). The planner passes
    none; ``benchmarks/bench_site.py --only passes`` measures rarity weights (the house without
    access 26 -> 24 stops, with access 28 -> 30: :mod:`kbts.station_search`).

    Returns (candidate index per stop, brick indices per stop in build order, stop -> lintel
    indices), in build order."""
    b = layout.bricks
    n = len(b)
    sup, _ = _support_matrix(layout)
    dep = sup.T.tocsr()  # dep[s, i] = 1 when s supports i
    items = sup.shape[0]
    level = _dependent_levels(sup)
    level = level if (level >= 0).all() else None  # (a cycle: the round-by-round fixpoint)
    present = np.ones(items, bool)
    known = np.zeros(len(poses), bool)  # admissible in the world now (and so from now on)
    prev = None
    order: list[int] = []
    sets: list[np.ndarray] = []
    lints: list[list[int]] = []
    if replay is not None:
        steps, upto = replay
        for c, taken, known_then in steps[:upto]:
            order.append(int(c))
            sets.append(np.sort(taken[taken < n]))
            lints.append(sorted((taken[taken >= n] - n).tolist()))
            present[taken] = False
            prev = poses[c]
            if trace is not None:
                trace.append((c, taken, known_then))
        if upto:
            known |= steps[upto - 1][2]
    def best_of(ranked: np.ndarray, upper: np.ndarray):
        """(chosen candidate, the items it takes away, how many bricks) among the first
        ``top_k`` admissible of the ranked candidate indices, or None when none is admissible
        or can take anything away. ``upper`` (per candidate: the present bricks it reaches)
        bounds a candidate's gain, and ``ranked`` is sorted by it: candidates are evaluated in
        chunks, and once the best gain exceeds the next bound the rest cannot win (the same
        choice as evaluating all of them, for a fraction of the work)."""
        world = None
        seen = None
        if checks is not None:  # this world's checks (kept across calls: ``checks``)
            key = np.packbits(present[:n]).tobytes()
            seen = checks.pop(key, None) or (np.zeros(len(poses), bool), np.zeros(len(poses), bool))
            checks[key] = seen  # (the most recent last)
            if len(checks) > CHECK_WORLDS:
                del checks[next(iter(checks))]
        results = []
        best = 0
        counted = 0
        pos = 0
        while pos < len(ranked) and counted < top_k:
            if best > 0 and upper[ranked[pos]] < NEAR_BEST * best:
                break
            block = ranked[pos:pos + ADMISSIBLE_BLOCK]
            pos += len(block)
            unk = block[~known[block]]
            if len(unk):
                done, good = seen if seen is not None else (np.zeros(len(poses), bool), np.zeros(len(poses), bool))
                new = unk[~done[unk]]
                if len(new):
                    if world is None:
                        world = world_at(present[:n])
                    ok, _ = world.is_free_batch(poses[new], with_clearance=False)
                    sel = new[ok]
                    if len(sel):
                        sel = sel[connected_to(world, ref, poses[sel])]
                    if len(sel) and admissible is not None:
                        sel = sel[admissible(world, present[:n], sel)]
                    done[new] = True
                    good[sel] = True
                known[unk[good[unk]]] = True
            hit = block[known[block]]
            for h0 in range(0, len(hit), EVAL_CHUNK):
                ch = hit[h0:h0 + EVAL_CHUNK][:top_k - counted]
                counted += len(ch)
                if best > 0:
                    ch = ch[upper[ch] >= NEAR_BEST * best]
                if len(ch) == 0:
                    break
                cols, gone = _remove_now(dep, reach[ch], present, n, level)
                gain = gone[cols < n].sum(axis=0) if weight is None else \
                    weight[cols[cols < n]] @ gone[cols < n]
                results.append((ch, cols, gone, gain))
                best = max(best, float(gain.max()))
                if counted >= top_k:
                    break
            if best > 0 and counted < top_k and pos < len(ranked) and upper[ranked[pos]] < NEAR_BEST * best:
                break
        if best == 0:
            return None
        cand = np.concatenate([r[0] for r in results])
        gain = np.concatenate([r[3] for r in results])
        top = np.flatnonzero(gain >= NEAR_BEST * best)
        if prev is not None:
            d = np.hypot(poses[cand[top], 0] - prev[0], poses[cand[top], 1] - prev[1])
            j = int(top[int(np.argmin(d))])
        else:
            j = int(top[int(np.argmax(gain[top]))])
        for ch, cols, gone, g in results:  # the chosen one's chunk
            if j < len(ch):
                return int(ch[j]), cols[gone[:, j]], int(gone[cols < n, j].sum())
            j -= len(ch)
        raise AssertionError("unreachable")

    reach_cols = _csc_of(reach)  # to keep ``upper`` up to date per step (the full product: 15 ms on a house)
    count = np.asarray(reach @ present[:n].astype(np.float32), np.float64).ravel()  # per candidate: bricks
    wb = None if weight is None else np.asarray(weight, np.float64)  # (its gain's bound: ``upper``)
    upper = count if wb is None else np.asarray(reach @ (wb * present[:n]), np.float64).ravel()
    while present[:n].any():
        check_cancel(cancel, "station selection")
        report(progress, "site: stations", int((~present[:n]).sum()), n)
        ranked = np.flatnonzero(count > 0.5)
        ranked = ranked[np.argsort(-upper[ranked], kind="stable")]
        pick = best_of(ranked[pool[ranked]], upper) if pool is not None else None
        if force is not None:
            pick = best_of(np.array([force], np.int64), upper) if count[force] > 0.5 else None
            force = None
        if pick is None:  # no pool stop can take anything away now: any stop (the repair)
            pick = best_of(ranked, upper)
        if pick is None:
            break
        c, taken, got = pick
        log.debug("unbuilding: stop at %s takes %d bricks", np.round(poses[c], 2).tolist(), got)
        order.append(c)
        sets.append(np.sort(taken[taken < n]))
        lints.append(sorted((taken[taken >= n] - n).tolist()))
        present[taken] = False
        tb = taken[taken < n]
        if len(tb):  # per candidate: the present bricks it reaches
            count -= np.asarray(reach_cols[:, tb].sum(axis=1), np.float64).ravel()  # (upper too, unweighted)
            if wb is not None:
                upper -= np.asarray(reach_cols[:, tb] @ wb[tb], np.float64).ravel()
        prev = poses[c]
        if trace is not None:
            trace.append((c, taken, known.copy()))
    if present[:n].any():
        left = np.flatnonzero(present[:n])
        lift = item_lifts(layout)[:n][left]
        top = int(lift.max())
        stuck = b.id[left[lift == top]][:20]  # the highest lift's: what the lower lifts wait for
        of_lift = f" ({int((lift == top).sum())} of lift {top}, the rest of lower lifts waiting for them)" \
            if (lift < top).any() else ""
        exc = SiteError(f"{len(left)} brick(s){of_lift} cannot be laid from any station the vehicle can "
                        "drive to while keeping the build order" + (" and localise at" if admissible else "")
                        + CREW_HINT + ": " + ", ".join(map(str, stuck)), code="unreachable_bricks")
        exc.bricks = np.asarray(left, int)
        raise exc
    order.reverse()
    sets.reverse()
    lints.reverse()
    n_lint = len(layout.lintels)  # (the lift gates go along as items, not lintels)
    order, sets, lints = _absorb_small_stops(dep, n, reach, order, sets, lints, n_lint=n_lint)
    lints = [[x for x in v if x < n_lint] for v in lints]
    return order, sets, {k: v for k, v in enumerate(lints) if v}


def _absorb_small_stops(dep, n: int, reach, order: list[int], sets: list[np.ndarray],
                        lints: list[list[int]], small: float = 0.5, horizon: int = 12, n_lint: int | None = None):
    """Fold stops that lay few bricks (under ``small`` of the largest) into one of the next
    ``horizon`` stops, moving along whatever rests on them and is laid in between, when the
    receiving stop reaches all of it. Laying bricks later keeps every guarantee of
    :func:`_plan_stations`: the world at the stops in between only gets smaller (the vehicle
    still gets through) and is unchanged from the receiving stop on; the build order holds
    (within a stop bricks go in build order). ``lints``: the non-brick items per stop, minus
    ``n``: lintels (below ``n_lint``, all of them when None) and the lift gates after them."""
    n_lint = dep.shape[0] - n if n_lint is None else n_lint
    biggest = max((len(x) for x in sets), default=0)
    adj: dict[int, list[int]] = {}  # item -> what rests on it (dep's row as a list, made on first use)
    k = 0
    while k < len(order):
        if len(sets[k]) >= small * biggest or len(order) == 1:
            k += 1
            continue
        stop_of = np.full(dep.shape[0], -1, int)
        for j, (bs, ls) in enumerate(zip(sets, lints)):
            stop_of[bs] = j
            stop_of[np.asarray(ls, int) + n] = j
        stop_at = stop_of.tolist()  # (plain ints: the walk below looks up one item at a time)
        done = False
        # what moves along with stop k to stop j: its items and, transitively, what rests on
        # them and is laid between k and j; grown as j goes up (items blocked at stop j join
        # once j is passed)
        moving = set(np.r_[sets[k], np.asarray(lints[k], int) + n].astype(int).tolist())
        frontier = list(moving)
        blocked: dict[int, list[int]] = {}
        for j in range(k + 1, min(k + 1 + horizon, len(order))):
            for d in blocked.pop(j - 1, []):
                if d not in moving:
                    moving.add(d)
                    frontier.append(d)
            while frontier:
                item = frontier.pop()
                nbrs = adj.get(item)
                if nbrs is None:
                    nbrs = adj[item] = dep.indices[dep.indptr[item]:dep.indptr[item + 1]].tolist()
                for d in nbrs:
                    if d in moving:
                        continue
                    sd = stop_at[d]
                    if k < sd < j:
                        moving.add(d)
                        frontier.append(d)
                    elif sd >= j:
                        blocked.setdefault(int(sd), []).append(d)
            mv = np.array(sorted(moving), int)
            bricks_mv = mv[mv < n]
            if not np.isin(bricks_mv, reach_row(reach, order[j]), assume_unique=True).all():
                continue
            for jj in range(k, j):
                sets[jj] = np.setdiff1d(sets[jj], bricks_mv)
                lints[jj] = [x for x in lints[jj] if x + n not in moving]
            sets[j] = np.union1d(sets[j], bricks_mv)
            lints[j] = sorted(set(lints[j]) | {int(x) - n for x in mv[mv >= n]})
            keep = [jj for jj in range(len(order)) if len(sets[jj]) or any(x < n_lint for x in lints[jj])]
            for jj in range(len(order)):  # lift gates left alone at a stop go to the next stop kept
                if jj not in keep and lints[jj]:  # (or the last one before): the order holds either way
                    to = next((q for q in keep if q > jj), None)
                    to = max(q for q in keep if q < jj) if to is None else to
                    lints[to] = sorted(set(lints[to]) | set(lints[jj]))
            order = [order[jj] for jj in keep]
            sets = [sets[jj] for jj in keep]
            lints = [lints[jj] for jj in keep]
            done = True
            break
        if not done:
            k += 1
    return order, sets, lints



def _outside_reference(plan, cands: _Candidates) -> np.ndarray:
    """Without a given start, stations must be reachable from the open site: the candidate
    farthest from the centroid of the walls' midpoints is taken to be outside."""
    mids = np.array([[(w.start[0] + w.end[0]) / 2, (w.start[1] + w.end[1]) / 2] for w in plan.walls])
    c = mids.mean(axis=0)
    return cands.poses[int(np.argmax(np.linalg.norm(cands.poses[:, :2] - c, axis=1)))]



def _drive_length(poses: np.ndarray, order: Sequence[int]) -> float:
    """[m] straight-line length through the stops in order (the route's proxy)."""
    p = poses[np.asarray(order, int), :2]
    return float(np.sum(np.hypot(*np.diff(p, axis=0).T))) if len(p) > 1 else 0.0
