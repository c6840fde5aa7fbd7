"""The station search's experiments (issue 17 §1), run through ``python benchmarks/bench_site.py
--only merges,relaxation,windows,passes`` (each slow: minutes on the house), split out of
:mod:`bench_site` (its routes, localisation, example sites and memory).

5. Merges of two stops anywhere in the search's sequence (issue 17 §1, ``--only merges``; slow:
   ~3 min on the house): the pairs whose bricks one candidate reaches (ignoring the order), the
   pairs and (candidate, place) tries whose replacement by one new stop keeps the build order
   (reach and order only: the latest fit, :mod:`kbts.station_levels`), and of those the ones
   whose every stop is still free, connected and localising (:func:`kbts.station_order.check_sequence`).

6. The search without access (issue 17 §1, ``--only relaxation``; slow: ~3 min on the house): the
   same search (greedy, elimination, LNS, region re-plans) with the vehicle driving through the
   walls and every stop localising (the world of :func:`kbts.site_world.connected_to` kept empty,
   ``admissible`` off): what the build order and the arm's reach alone cost. Then, on the
   bricks of three slices across the site (the first and last metre in x and 1.5 m in the middle,
   each with every brick it rests on), that search, a forward beam search over the build
   (:class:`kbts.station_exact._Sequences`, ``BEAM`` states), reach and order only; and the
   slices' bound (:func:`kbts.station_slices.slice_bound`: each slice with what it rests on
   within ``CLIP`` of it, its exact search, summed over the slices no candidate reaches two of),
   and those three slices packed by the LP with the plan's slices (the walls whole and sampled)
   and the caps (:func:`kbts.station_slices.slice_packing_bound`: slices sharing candidates too).

7. Windows of the search's stops (issue 17 §1, ``--only windows``; ~3 min on the house): for every
   ``--window`` consecutive stops of the plan, whether the bricks they lay can be laid by one stop
   fewer in the build order with reach alone (any candidate, the exact search of
   :mod:`kbts.station_exact`; the bricks before the window standing), and where they can, whether
   the sequence with that replacement passes access and localisation
   (:func:`kbts.station_order.check_sequence`): what a window LNS with the exact slice solver
   could still find. House (28 stops, session 13): windows of 3, 25 of 26 proven impossible in the
   relaxation, the other (stops 10-12) by 2 fails access (459 bricks at stop 10); windows of 4, 21 of 25
   impossible, 2 undecided, 2 (stops 9-12, 10-13) by 3 both failing access at the same stop: no window LNS.

8. Passes and weights (issue 17 §1, ``--only passes``; ~15 min on the house, loaded): the search (greedy,
   elimination, LNS, region re-plans) without access, as in 6, with the build split into passes
   (every brick whose top is above ``--pass-heights`` [m] after every brick below, site-wide:
   the lift gates of :mod:`kbts.station_lifts`, the unbuilding ranking all candidates, since with
   a gate the first 300 by reach can all be blocked), and with the unbuilding's gain weighted by
   each brick's rarity (``(mean reach / its reach) ** a``, ``--weights``, :func:`kbts.stations._plan_stations`
   ``weight``: bricks few candidates reach count more); then, with access, the weighted search and
   the unbuilding restricted to the relaxed plan's stops (the pool, falling back to any candidate).
   House (session 14): no passes 26 stops; passes at 1.0 m 38, at 1.35 m 36 (a stop lays a room's walls
   from the floor to the top: a pass line makes it come twice); weights a = 0.25, 0.5, 1: 26, 24,
   27 without access (0.4, 0.6, 0.75: 25 each in a first run); a = 0.5 with access 30 (greedy 33) against 28
   unweighted, the relaxed plan's 24 stops as the pool 32: the relaxation's better plan does not
   carry over to access (the entry gaps and the walls closing rooms), so nothing of it is planned:
   16 of the relaxed plan's 24 stops are shut in by the walls they leave (or stand in a wall's line).
   Also printed, the access rule in parts (the same search, all on the support cone): with access
   greedy 32, search 28; the stop's pose free and localising but connectivity dropped 27, 25;
   free and connected but not localising 36, 31 (the localisation's restriction happens to steer
   the greedy better): the vehicle's way into the rooms costs the stops, and the search's result
   moves by +-3 stops with such changes (a draw; none is planned).

9. Rule ``entry-gap`` (session 15, measured and removed: commit 7d6111e holds it and its ``--only gaps``):
   the unbuilding opened a room's entry gap on purpose where a stop inside it would take more than the
   best reachable one (the stretch whose cone the reachable stops lay with the fewest stops, its cone
   counted more until open). A constructed room: 3 -> 2 stops; the house: greedy + elimination 32/31 ->
   33-38 in every ratio and boost tried, the whole search 28 -> 31 stops and 54 -> 168 s CPU: a gap the
   vehicle fits through (1.45 m) carries most of its wall's upper half, which outside stops then lay.

10. The walls' bounds with each candidate split among the walls it reaches (session 17, ``--only shares``;
   ~3 min on the house): :func:`kbts.station_bound_shares.shares_bound` (a stop at c costs wall j the
   share of c's bricks on j; each wall's least weighted cost in the build order, summed) against the
   slices' packing, the weighted greedy's cost per wall (no search with these weights can prove more),
   and, per pair of walls, the candidates reaching both and the share of the first wall's bricks they
   reach. House (28 stops, bound 13): packing without the caps 10; the split 1.96 proven (143k nodes,
   7.7 s CPU), its ceiling 15.77 (N 3.13, S 2.46, E 2.42, SPINE 1.98, W 1.82, the cross walls 0.5-1);
   room 0.49 proven, ceiling 2.86 (its bound 8). Why: every pair of walls that bound a room is bridged,
   the candidates reaching both reach all of one wall at least (a cross wall's, 0.94-1.00) and of the
   other 0.34-1.00 (S and SPINE, 4.44 m apart: 157 candidates, all of S's bricks and 99 % of SPINE's): a room's half-width (2.05-2.2 m) is inside the arm's 2.35 m, so no
   wall has candidates of its own and any decomposition into walls that shares candidates out (the
   packing's weights, this split, or candidates made free) stays near the set cover; the toy of
   ``tests/kbts/test_station_bound_shares.py`` (two walls sharing one candidate) is where the split wins
   (5, the optimum, against the packing's 4).

11. Merges with re-seats (session 17, ``--only reseats``; ~6 min on the house): section 5's merges that
   keep the build order, and where one fails access at a stop, that stop re-seated (up to
   ``RESEAT_DEPTH`` stops in turn, ``RESEAT_TRIES`` candidates each, nearest first, reaching all the stop
   then lays). House (28 stops): 129 merges keep the order (pairs 3-24, 11-12, 11-21, 12-21, 19-20),
   0 pass after re-seating (67 s CPU); they end failing at the merged stop itself (65) or at another
   stop that no re-seat gets past (64: often one candidate alone reaches what it then lays). E.g. 3-24 (the room-4 stop at (4.91, 1.21) that comes twice)
   first fails at the tiny room's stop (its one brick S-c01-013 then becomes 170), which re-seats, and
   then at the merged stop (632 bricks, one candidate reaches them): no stop fewer by a merge.

12. The time-indexed model's LP and MILP (session 19, ``--only timeindexed``; ~15 min on the house,
   loaded): on each site's first-round bricks (reach and order only), the fractional set cover, the
   model's LP relaxation (y continuous: :func:`kbts.station_order.solve_order_model` ``relax``) and its
   MILP within ``TI_NODES`` nodes. The LP equals the fractional cover on every site (garden 1.5, room 2.0,
   yard 2.0: the theorem of :mod:`kbts.station_order`, so no LP of a time-indexed model, of bricks or of
   aggregated groups, bounds the stops above the set cover); the MILP counts the order only by
   branching (room, 157 bricks: 3, its plan 8). On the house's x < 1 m slice (3,223 bricks with what they
   rest on) sampled every 3rd course and brick (413 bricks, 279 columns): exact search 5+ (undecided at 5),
   MILP dual bound 5 after ~230-270 s CPU with a 7-stop solution on the sample, which lays 2,670 of the
   slice's 3,223 bricks (the search lays the slice in 8): the sample neither proves the search's 8 nor
   gives a plan below it. The packing as an integer program: 13 (its LP 12.14; every weighted slice's
   value proved). Parallel walls do not share their stops as the cover assumes: sampled every 4th course
   and brick, S alone 5 stops, SPINE 4, S and SPINE together at least 8 (7 proven impossible), N and
   SPINE at least 8; S, SPINE and N every 6th at least 10 (and with E and W too, 10+ in 1,000,000
   nodes, 150 s): the joint walls need nearly the sum of their own stops, but the exact search cannot
   prove the 14+ a bound above the packing would need.

13. Joint walls decided by CP-SAT (session 20, ``python benchmarks/bench_site_search.py --only cpsat``, needs
   OR-Tools, not a project dependency: skipped without it; ~12 min on the house, loaded): walls sampled
   together (reach and order only, the planner's layout scope), the exact search's bound in ``CP_NODES``
   nodes, then ``benchmarks/station_cpsat.py`` (a time-indexed model with the earliest fit and no idle stop
   as rows, CP-SAT's clause learning; each K from the search's bound infeasible or feasible within its
   deterministic work), and the plan's packing with those joint slices added. House: S+SPINE 4x4 9 (8
   infeasible in 7.5 units; the search 8+ in 300,000 nodes), N+SPINE 4x4 9, S+SPINE+N 6x6 10 (a 10-stop
   sequence: the search's 10+ was its optimum), S+SPINE+N 4x4 12+ (10 and 11 infeasible, 12 unknown in 120
   units), ALL 6x6 11+ (9 and 10 infeasible, 11 unknown in 120 units; with 400 units 11 is infeasible, 162
   units, and 12 unknown in 500, ~280 s CPU: 12+; with the 75 caps the packing weighs, access restricted, 11+
   in 120 units too); the packing 12.14 -> 13 with them as without: they weigh 0, their
   candidates being 6,453 to 9,072 of the 9,072 (module docstring of :mod:`kbts.station_packing`).
"""
from __future__ import annotations

import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from benchmarks.bench_site import _example_context  # noqa: E402
from motion.robot import load_robot  # noqa: E402


MERGE_CANDIDATES = 4  # candidates tried per pair of stops (those reaching the most of both stops' bricks)


def bench_merges(names: list[str]) -> None:
    """Section 5 of the module docstring: for each example site, every pair of stops (k, j) of
    the search's sequence is replaced by one new stop at each of ``MERGE_CANDIDATES`` candidates
    (those that reach the bricks only k or j reach, most of both stops' bricks first), at every
    place in the sequence."""
    from kbts.site_stops import choose_stops
    from kbts.station_levels import _latest_fit, _Levels
    from kbts.station_order import check_sequence

    robot = load_robot()
    print("merges of two stops anywhere in the search's sequence into one new stop (before the collision repair):")
    print(f"{'site':>13} {'stops':>5} {'pairs':>6} {'one reaches':>11} {'tries':>6} {'order ok':>8} {'pairs ok':>8} "
          f"{'access ok':>9} {'cpu s':>6}")
    for name in names:
        cat, plan, layout, ctx, sb = _example_context(name, robot)
        ch = choose_stops(ctx, sb)
        c0 = time.process_time()
        order, sets, lay, reach = [int(c) for c in ch.searched], ch.sets, sb.lay, ctx.reach
        n, k_n = len(lay.bricks), len(order)
        lv = _Levels(lay)
        allowed = np.ones((k_n, lv.items), bool)
        allowed[:, :n] = reach[order].toarray() > 0
        cur = np.full(n, -1)
        cnt = np.zeros((k_n, reach.shape[0]))
        for k, s_ in enumerate(sets):
            cur[s_] = k
            ind = np.zeros(n, np.float32)
            ind[s_] = 1.0
            cnt[k] = reach @ ind
        size = np.array([len(s_) for s_ in sets])
        full = cnt >= size[:, None] - 0.5
        one = sum(bool((full[k] & full[j]).any()) for k in range(k_n) for j in range(k + 1, k_n))
        tries, feas = 0, []
        for k in range(k_n):
            for j in range(k + 1, k_n):
                rest = np.delete(allowed, [k, j], axis=0)
                both = (cur == k) | (cur == j)
                need = both & ~rest[:, :n].any(axis=0)
                cands = np.flatnonzero(reach @ need.astype(np.float32) >= need.sum() - 0.5)
                cands = cands[np.argsort(-(cnt[k] + cnt[j])[cands], kind="stable")][:MERGE_CANDIDATES]
                for c in cands:
                    row = np.ones(lv.items, bool)
                    row[:n] = reach[int(c)].toarray().ravel() > 0
                    for p in range(k_n - 1):
                        tries += 1
                        if _latest_fit(lv, np.insert(rest, p, row, axis=0)) is not None:
                            feas.append((k, j, int(c), p))
        ok = 0
        for k, j, c, p in feas:
            seq = [o for i, o in enumerate(order) if i not in (k, j)]
            res, _, _ = check_sequence(lv, reach, ctx.cands.poses, ctx.ref, ctx.world_at, ctx.adm,
                                       seq[:p] + [c] + seq[p:])
            ok += res is not None
        print(f"{name:>13} {k_n:>5} {k_n * (k_n - 1) // 2:>6} {one:>11} {tries:>6} {len(feas):>8} "
              f"{len({(k, j) for k, j, _, _ in feas}):>8} {ok:>9} {time.process_time() - c0:>6.1f}", flush=True)
    print("  one reaches: pairs whose bricks one candidate reaches (ignoring the order); order ok: tries "
          "(pair, candidate, place) whose sequence lays every brick in the build order (reach and order only); "
          "pairs ok: the pairs among them; access ok: tries whose every stop is also free, connected to the open "
          "site and localising in the world it leaves (each such try would save a stop)")


CLIP = 3.0  # [m] the slices' bound keeps what a slice rests on this far beyond it in x (house: the two end slices then share no candidate; with all of it, 892)
BEAM = 30  # states kept per depth by the relaxation's forward beam search (x-slices of the house: 1, 8, 30 give 9, 9, 8)


def _beam_stops(sq, width: int, depth_max: int = 40):
    """Fewest stops a forward beam search finds for the relaxation ``sq``
    (:class:`kbts.station_exact._Sequences`): every state expanded by the ``width`` candidates
    laying the most, the ``width`` states with the most bricks standing kept. None if not within
    ``depth_max`` stops."""
    states = [np.zeros(sq.s_n, bool)]
    for depth in range(1, depth_max + 1):
        nxt: dict[bytes, np.ndarray] = {}
        for laid in states:
            news = sq.lay_all(laid)
            gain = news.sum(axis=1)
            for c in np.argsort(-gain, kind="stable")[:width]:
                if gain[c] > laid.sum():
                    nxt.setdefault(news[c].tobytes(), news[c])
        if not nxt:
            return None
        states = sorted(nxt.values(), key=lambda v: -int(v.sum()))[:width]
        if states[0].all():
            return depth
    return None


def bench_relaxation(names: list[str]) -> None:
    """Section 6 of the module docstring."""
    from kbts.layout_subset import subset_layout
    from kbts.site_stops import choose_stops
    from kbts.station_bounds import support_closure
    from kbts.station_bounds import cap_reach
    from kbts.station_slices import PACK_NODES, SLICE_NODES, slice_bound, slice_packing_bound, wall_slices
    from kbts.station_exact import _Sequences
    from kbts.station_order import _columns, _reduced_precedence
    from kbts.station_search import optimise_stations
    from kbts.stations import _plan_stations

    robot = load_robot()
    print("the station search with and without access (reach and build order only), and on slices of the site:")
    for name in names:
        cat, plan, layout, ctx, sb = _example_context(name, robot)
        c0 = time.process_time()
        ch = choose_stops(ctx, sb)
        c1 = time.process_time()
        lay, reach, poses = sb.lay, ctx.reach, ctx.cands.poses
        empty = (lambda laid: ctx.open_map)  # the vehicle drives through the walls

        def relaxed(lay_, reach_):
            tr: list = []
            g = _plan_stations(lay_, reach_, poses, ctx.ref, empty, trace=tr)
            best, _ = optimise_stations(lay_, reach_, poses, ctx.ref, empty, None, (*g, tr), 600.0, 0,
                                        max_repairs=ctx.opts.optimise_repairs)
            return len(best[0])

        free = relaxed(lay, reach)
        print(f"  {name:>13}: with access {len(ch.searched)} stops ({c1 - c0:.1f} s CPU), without access "
              f"{free} ({time.process_time() - c1:.1f} s CPU), lower bound {sb.lower} ({sb.bound_how})", flush=True)
        b = lay.bricks
        n = len(b)
        lo, hi = float(b.x.min()), float(b.x.max())
        mid = (lo + hi) / 2
        slices = [(f"x < {lo + 1:.1f} m", b.x < lo + 1.0, b.x < lo + 1.0 + CLIP),
                  (f"x > {hi - 1:.1f} m", b.x > hi - 1.0, b.x > hi - 1.0 - CLIP),
                  (f"x {mid - 0.75:.1f}-{mid + 0.75:.1f} m", np.abs(b.x - mid) < 0.75, np.abs(b.x - mid) < 0.75 + CLIP)]
        clipped = []
        for tag, m, clip in slices:
            c0 = time.process_time()
            clo = support_closure(lay, np.flatnonzero(m))
            keep = m.copy()
            keep[clo.indices[clo.indices < n]] = True
            clipped.append(keep & clip)
            lk = np.zeros(len(lay.lintels), bool)
            li = clo.indices[clo.indices >= n] - n
            lk[li[li < len(lay.lintels)]] = True
            cols = np.flatnonzero(keep)
            sub_reach = reach[:, cols].tocsr()
            got = relaxed(subset_layout(lay, keep, lk), sub_reach)
            a, _ = _columns(sub_reach.T.tocsr(), np.asarray(sub_reach.getnnz(axis=1)))
            before, after = _reduced_precedence(support_closure(lay, cols)[:, :n], cols)
            beam = _beam_stops(_Sequences(a, before, after), BEAM)
            print(f"  {'':>13}  slice {tag:>14}: {len(cols):>5} bricks with what they rest on, search {got}, "
                  f"beam {beam} ({time.process_time() - c0:.1f} s CPU)", flush=True)
        c0 = time.process_time()
        bound, how, parts = slice_bound(lay, reach, clipped, k_max=len(ch.searched),
                                        node_limit=SLICE_NODES)
        each = ", ".join(f"{slices[j][0]} {p}{'' if ok else '+'}" for j, p, ok in parts)
        c1 = time.process_time()
        caps = cap_reach(lay, reach, poses, ctx.ref, ctx.world_at, ctx.adm)
        walls = wall_slices(lay)
        packed, how_p, _ = slice_packing_bound(lay, reach, clipped + [m for _, m in walls], k_max=len(ch.searched),
                                               node_limit=PACK_NODES, singles=caps)
        print(f"  {'':>13}  slice bound (each slice with what it rests on within {CLIP:.0f} m, exact search, "
              f"{SLICE_NODES} nodes a slice; the slices no candidate reaches two of): {bound} = {each} ({c1 - c0:.1f} s CPU; '+': at least)", flush=True)
        print(f"  {'':>13}  the same slices, the walls' ({len(walls)}) and the caps packed: {packed} "
              f"({time.process_time() - c1:.1f} s CPU; the clipped slices {PACK_NODES} nodes each): {how_p}", flush=True)


WINDOW_NODES = 4000  # exact-search nodes per window of bench_windows (house, 3 stops: 25 of 26 proven impossible in 2-639)


def bench_windows(names: list[str], width: int) -> None:
    """Section 7 of the module docstring."""
    from kbts.site_stops import choose_stops
    from kbts.station_bounds import support_closure
    from kbts.station_exact import fewest_stops
    from kbts.station_levels import _Levels
    from kbts.station_order import _columns, _reduced_precedence, check_sequence

    robot = load_robot()
    print(f"windows of {width} consecutive stops laid by {width - 1} (reach and build order; then access):")
    for name in names:
        cat, plan, layout, ctx, sb = _example_context(name, robot)
        ch = choose_stops(ctx, sb)
        lay, n = sb.lay, len(sb.lay.bricks)
        seq = [int(c) for c in ch.searched]
        rt_all = ctx.reach.T.tocsr()
        full = np.asarray(ctx.reach.getnnz(axis=1))
        lv = _Levels(lay)
        tally = {"impossible": 0, "undecided": 0, "relaxed": 0, "passes": 0}
        c0 = time.process_time()
        for k in range(len(seq) - width + 1):
            rows = np.unique(np.concatenate([np.asarray(s_) for s_ in ch.sets[k:k + width]]))
            rows = rows[rows < n]
            a, keep = _columns(rt_all[rows], full)
            before, after = _reduced_precedence(support_closure(lay, rows)[:, :n], rows)
            got, sq, _ = fewest_stops(a, before, after, k_max=width - 1, node_limit=WINDOW_NODES)
            if sq is None:
                tally["impossible" if got > width - 1 else "undecided"] += 1
                continue
            tally["relaxed"] += 1
            new = seq[:k] + [int(keep[c]) for c in sq] + seq[k + width:]
            res, failed, bad = check_sequence(lv, ctx.reach, ctx.cands.poses, ctx.ref, ctx.world_at, ctx.adm, new)
            tally["passes"] += res is not None
            print(f"  {name:>13}: stops {k}-{k + width - 1} by {len(sq)} in the relaxation; "
                  + ("passes access" if res is not None else f"fails at stop {bad} ({len(failed)} bricks)"), flush=True)
        print(f"  {name:>13}: {len(seq)} stops, {len(seq) - width + 1} windows: {tally['impossible']} proven impossible, "
              f"{tally['undecided']} undecided ({WINDOW_NODES} nodes), {tally['relaxed']} with fewer stops in the "
              f"relaxation, {tally['passes']} of them passing access ({time.process_time() - c0:.1f} s CPU)", flush=True)


PASS_TOP_K = 20_000  # candidates the passes' unbuilding ranks (with a pass gate the default 300 can all be blocked)


def bench_passes(names: list[str], heights: list[list[float]], weights: list[float]) -> None:
    """Section 8 of the module docstring."""
    from dataclasses import replace

    import kbts.station_elimination as elim_mod
    import kbts.station_search as search_mod
    import kbts.stations as stations_mod
    from kbts.station_lifts import with_lift_scope, without_lifts
    from kbts.station_search import optimise_stations
    from kbts.stations import _plan_stations

    robot = load_robot()
    print("the search without access with the build in passes (site-wide height lines) and with rarity weights:")
    for name in names:
        cat, plan, layout, ctx, sb = _example_context(name, robot)
        poses = ctx.cands.poses
        free_world = (lambda laid: ctx.open_map)  # the vehicle drives through the walls
        cone = with_lift_scope(without_lifts(layout), "cone")
        nreach = np.asarray(ctx.reach.getnnz(axis=0), np.float64)

        def search(lay, weight=None, access=False, pool=None, top_k=300, localise=True, connect=True):
            world_at, adm = (ctx.world_at, ctx.adm if localise else None) if access else (free_world, None)
            planner = search_mod._plan_stations
            conn = {m: m.connected_to for m in (stations_mod, elim_mod)}
            if not connect:  # every free pose counts as connected to the open site
                for m in conn:
                    m.connected_to = lambda world, ref, p: np.ones(len(p), bool)

            def plan_(*a, **k):  # the search's repairs plan with the same weights and ranking
                k.setdefault("weight", weight)
                k.setdefault("top_k", top_k)
                return _plan_stations(*a, **k)
            c0 = time.process_time()
            tr: list = []
            try:
                g = plan_(lay, ctx.reach, poses, ctx.ref, world_at, admissible=adm, trace=tr, pool=pool)
                search_mod._plan_stations = plan_
                best, _ = optimise_stations(lay, ctx.reach, poses, ctx.ref, world_at, adm, (*g, tr), 900.0, 0,
                                            max_repairs=ctx.opts.optimise_repairs)
            except Exception as exc:  # (a pass line the vehicle cannot keep)
                return None, f"fails: {str(exc)[:80]}"
            finally:
                search_mod._plan_stations = planner
                for m, f in conn.items():
                    m.connected_to = f
            return best, f"greedy {len(g[0])}, search {len(best[0])} ({time.process_time() - c0:.1f} s CPU)"

        _, txt = search(cone)
        print(f"  {name:>13}: no passes: {txt}", flush=True)
        for tag, kw in (("with access", {}), ("the pose free and localising, not connected", {"connect": False}),
                        ("free and connected, not localising", {"localise": False})):
            _, txt = search(cone, access=True, **kw)
            print(f"  {name:>13}: {tag}: {txt}", flush=True)
        zt = layout.bricks.z + layout.bricks.height / 2
        for hs in heights:
            lift = 1 + sum((zt > h + 1e-6).astype(np.int64) for h in hs)
            lints = [replace(lt, lift=int(1 + sum(lt.z > h for h in hs))) for lt in layout.lintels]
            lay = with_lift_scope(replace(layout, bricks=replace(layout.bricks, lift=lift), lintels=lints), "site")
            _, txt = search(lay, top_k=PASS_TOP_K)
            print(f"  {name:>13}: passes at {', '.join(f'{h:.2f}' for h in hs)} m: {txt}", flush=True)
        best_w = None
        for a in weights:
            w = (nreach.mean() / np.maximum(nreach, 1)) ** a
            w /= w.mean()
            got, txt = search(cone, weight=w)
            print(f"  {name:>13}: weights a = {a:g}: {txt}", flush=True)
            if got is not None and (best_w is None or len(got[0]) < len(best_w[1][0])):
                best_w = (w, got, a)
        if best_w is None:
            continue
        w, relaxed, a = best_w
        _, txt = search(cone, weight=w, access=True)
        print(f"  {name:>13}: with access, weights a = {a:g}: {txt}", flush=True)
        pool = np.zeros(len(poses), bool)
        pool[list(relaxed[0])] = True
        _, txt = search(cone, access=True, pool=pool)
        print(f"  {name:>13}: with access, the relaxed plan's {len(relaxed[0])} stops as the pool: {txt}", flush=True)


def _greedy_cost(sq, cost: np.ndarray) -> float:
    """The cost of the weighted greedy's sequence (each stop the column laying the most new bricks
    per cost) on ``sq`` (:class:`kbts.station_exact._Sequences`): an upper bound on the least cost."""
    laid, total = np.zeros(sq.s_n, bool), 0.0
    while not laid.all():
        news = sq.lay_all(laid)
        adds = (news & ~laid[None, :]).sum(axis=1)
        c = int(np.argmax(adds / np.maximum(cost, 1e-9)))
        total += float(cost[c])
        laid = news[c]
    return total


def bench_shares(names: list[str]) -> None:
    """Section 10 of the module docstring: the split bound (:mod:`kbts.station_bound_shares`)
    against the slices' packing (without the caps, and the planner's with them), the weighted
    greedy's cost per wall (the most any search could prove with these weights), and the walls
    that candidates bridge (per pair of walls: the candidates reaching both, and the share of the
    first wall's bricks those candidates reach)."""
    from kbts.site_stops import choose_stops
    from kbts.station_bound_shares import segment_masks, shares_bound, wall_shares, weighted_columns
    from kbts.station_bounds import support_closure
    from kbts.station_exact import _Sequences
    from kbts.station_order import _reduced_precedence
    from kbts.station_slices import build_order_bound, wall_slices

    robot = load_robot()
    for name in names:
        cat, plan, layout, ctx, sb = _example_context(name, robot)
        ch = choose_stops(ctx, sb)
        lay, reach = sb.lay, ctx.reach
        n = len(lay.bricks)
        c0 = time.process_time()
        packed, _, pfig = build_order_bound(lay, reach, len(ch.seq))
        c1 = time.process_time()
        bound, how, fig = shares_bound(lay, reach)
        c2 = time.process_time()
        by = ch.search.get("lower_bound_by", "")[:60]
        print(f"{name}: {len(ch.seq)} stops; the planner's bound {sb.lower} ({by}...)")
        print(f"  slices packed, no caps: {packed} (LP {pfig['value']:.2f}, {c1 - c0:.1f} s CPU)")
        print(f"  split among the walls: {bound} ({fig['value']:.2f} proven, {fig['nodes']} nodes, "
              f"{c2 - c1:.1f} s CPU): {how}")
        parts = segment_masks(lay)
        keys = sorted(parts)
        share = wall_shares(reach, [parts[k] for k in keys])
        rt_all = reach.T.tocsr()
        ceiling: dict[str, float] = {}
        for nm, m in wall_slices(lay):
            base = nm.split("/")[0]
            rows = np.flatnonzero(m)
            rt = rt_all[rows]
            cs = np.unique(rt.indices)
            before, after = _reduced_precedence(support_closure(lay, rows)[:, :n], rows)
            a, cost, _ = weighted_columns(rt[:, cs], share[cs, keys.index(base)])
            ceiling[base] = max(ceiling.get(base, 0.0), _greedy_cost(_Sequences(a, before, after), cost))
        print(f"  weighted greedy per wall (the split's ceiling with these weights): "
              + ", ".join(f"{k} {v:.2f}" for k, v in sorted(ceiling.items(), key=lambda kv: -kv[1]))
              + f" = {sum(ceiling.values()):.2f}")
        r = reach.tocsr()
        by = {k: np.asarray(r[:, np.flatnonzero(parts[k])].getnnz(axis=1) > 0).ravel() for k in keys}
        lines = []
        for k in keys:
            for j in keys:
                both = by[k] & by[j]
                if j == k or not both.any():
                    continue
                got = np.asarray(r[np.flatnonzero(both)].getnnz(axis=0) > 0).ravel()
                lines.append(f"{k}-{j} {int(both.sum())} {float((got & parts[k]).sum()) / parts[k].sum():.2f}")
        print("  walls bridged (pair, candidates reaching both, share of the first wall they reach): "
              + "; ".join(lines))


RESEAT_DEPTH = 3  # stops re-seated one after another behind a merge (bench_merge_reseats)
RESEAT_TRIES = 40  # candidates tried per re-seated stop (nearest first, among those reaching all it then lays)


def bench_merge_reseats(names: list[str]) -> None:
    """Section 11 of the module docstring: each merge of two stops that keeps the build order
    (section 5's tries, the latest fit) and fails access at a stop, that stop re-seated at a
    candidate reaching all it then lays (``RESEAT_TRIES`` nearest), and again at the next stop
    that fails, up to ``RESEAT_DEPTH`` stops: whether any sequence of one stop fewer passes."""
    from kbts.site_stops import choose_stops
    from kbts.station_levels import _latest_fit, _Levels
    from kbts.station_order import check_sequence

    robot = load_robot()
    for name in names:
        cat, plan, layout, ctx, sb = _example_context(name, robot)
        ch = choose_stops(ctx, sb)
        c0 = time.process_time()
        order, sets, lay, reach = [int(c) for c in ch.searched], ch.sets, sb.lay, ctx.reach
        n, k_n, poses = len(lay.bricks), len(order), ctx.cands.poses
        lv = _Levels(lay)
        r32 = reach.tocsr().astype(np.float32)

        def reaching(bricks):
            ind = np.zeros(n, np.float32)
            ind[bricks] = 1.0
            return r32 @ ind

        def check(seq):
            return check_sequence(lv, reach, poses, ctx.ref, ctx.world_at, ctx.adm, seq)

        reached = reach[order].toarray() > 0
        tries, passed, fails = 0, 0, {}
        for k in range(k_n):
            for j in range(k + 1, k_n):  # (section 5's candidates: reaching what only k or j reach, most of both first)
                both = np.union1d(sets[k], sets[j])
                only = np.intersect1d(both, np.flatnonzero(~np.delete(reached, [k, j], axis=0).any(axis=0)))
                cnt = reaching(only)
                cands = np.flatnonzero(cnt >= len(only) - 0.5)
                most = reaching(sets[k]) + reaching(sets[j])
                cands = cands[np.argsort(-most[cands], kind="stable")][:MERGE_CANDIDATES]
                rest = [o for i, o in enumerate(order) if i not in (k, j)]
                for c in cands:
                    for p in range(k_n - 1):
                        seq = rest[:p] + [int(c)] + rest[p:]
                        allowed = np.ones((k_n - 1, lv.items), bool)
                        allowed[:, :n] = reach[seq].toarray() > 0
                        if _latest_fit(lv, allowed) is None:
                            continue
                        tries += 1
                        res, fb, fk = check(seq)
                        for _ in range(RESEAT_DEPTH):
                            if res is not None or fk < 0:
                                break
                            alt = np.flatnonzero(reaching(fb) >= len(fb) - 0.5)
                            alt = alt[alt != seq[fk]]
                            alt = alt[np.argsort(np.hypot(*(poses[alt, :2] - poses[seq[fk], :2]).T),
                                                 kind="stable")][:RESEAT_TRIES]
                            nxt = None
                            for a in alt:
                                s2 = list(seq)
                                s2[fk] = int(a)
                                r2, fb2, fk2 = check(s2)
                                if r2 is not None or fk2 > fk:
                                    nxt = (s2, r2, fb2, fk2)
                                    break
                            if nxt is None:
                                break
                            seq, res, fb, fk = nxt
                        if res is not None:
                            passed += 1
                        else:
                            key = (k, j, "new" if seq[fk] == int(c) and fk == p else "other")
                            fails[key] = fails.get(key, 0) + 1
        print(f"{name}: {k_n} stops; merges keeping the build order {tries}, passing access after re-seating up to "
              f"{RESEAT_DEPTH} stops {passed} ({time.process_time() - c0:.0f} s CPU); still failing (pair, at "
              "the merged stop or another): " + ", ".join(f"{k}-{j} {w} {v}" for (k, j, w), v in sorted(fails.items())),
              flush=True)


TI_SLICE = (3, 3)  # (every k-th course, every j-th brick) of the house's x < 1 m slice in bench_time_indexed
TI_NODES = 5000  # HiGHS branch-and-bound nodes of bench_time_indexed's MILPs
TI_SECONDS = 600.0  # [s] their safety cap on the clock (the house's slice: ~270 s CPU on a loaded machine)


def bench_time_indexed(names: list[str]) -> None:
    """Section 12 of the module docstring: the time-indexed model of :mod:`kbts.station_order` (reach
    and order only) on each site's first-round bricks (:func:`kbts.station_order.initial_rows`): the
    fractional set cover, the model's LP relaxation at the plan's stops as slots (equal to it: the
    theorem of :mod:`kbts.station_order`), and its MILP's dual bound within ``TI_NODES`` nodes;
    on the house also the x < 1 m slice (with what it rests on) sampled by ``TI_SLICE``: the exact
    search, the MILP, and the MILP's sequence tried on the whole slice (reach and order only)."""
    from scipy.optimize import linprog

    from kbts.site_stops import choose_stops
    from kbts.station_bounds import support_closure
    from kbts.station_exact import _Sequences, fewest_stops
    from kbts.station_order import _columns, _reduced_precedence, initial_rows, solve_order_model

    robot = load_robot()
    print("the time-indexed model (reach and order only): fractional cover, its LP relaxation, its MILP:")
    for name in names:
        cat, plan, layout, ctx, sb = _example_context(name, robot)
        ch = choose_stops(ctx, sb)
        lay, reach = sb.lay, ctx.reach
        n = len(lay.bricks)
        full_count = np.asarray(reach.getnnz(axis=1))

        def model(rows):
            a, cand = _columns(reach.T.tocsr()[rows], full_count)
            before, after = _reduced_precedence(support_closure(lay, rows)[:, :n], rows)
            return a, cand, before, after

        rows = initial_rows(reach)
        a, cand, before, after = model(rows)
        cover = linprog(np.ones(a.shape[1]), A_ub=-a.toarray(), b_ub=-np.ones(a.shape[0]), bounds=(0, 1),
                        method="highs").fun
        c0 = time.process_time()
        lp, _, _ = solve_order_model(a, before, after, len(ch.searched), relax=True)
        c1 = time.process_time()
        lb, cols, status = solve_order_model(a, before, after, len(ch.searched), TI_NODES, TI_SECONDS)
        print(f"  {name:>13}: {len(ch.searched)} stops, bound {sb.lower}; {len(rows)} bricks, {a.shape[1]} columns, "
              f"{len(before)} pairs: fractional cover {cover:.3f}, time-indexed LP {lp:.3f} ({c1 - c0:.1f} s CPU), "
              f"MILP {lb} ({status}, {len(cols) if cols else '-'} stops found, {time.process_time() - c1:.1f} s CPU)",
              flush=True)
        if name != "house":
            continue
        _packing_integral(lay, reach, ctx, len(ch.searched))
        _joint_walls(lay, reach)
        b = lay.bricks
        m = b.x < float(b.x.min()) + 1.0
        clo = support_closure(lay, np.flatnonzero(m))
        keep = m.copy()
        keep[clo.indices[clo.indices < n]] = True
        course, along = np.asarray(b.course), (np.asarray(b.s0) + np.asarray(b.s1)) / 2
        samp = np.zeros(n, bool)
        for w in sorted(set(b.wall[keep].tolist())):
            on = np.flatnonzero(keep & (b.wall == w))
            cs = np.unique(course[on])
            for c in cs:
                if (c - cs[0]) % TI_SLICE[0] == 0 or c == cs[-1]:
                    r = on[course[on] == c]
                    samp[r[np.argsort(along[r], kind="stable")][::TI_SLICE[1]]] = True
        rows = np.flatnonzero(samp)
        a, cand, before, after = model(rows)
        c0 = time.process_time()
        got, seq, nodes = fewest_stops(a, before, after, k_max=len(ch.searched), node_limit=20_000)
        c1 = time.process_time()
        lb, cols, status = solve_order_model(a, before, after, 8, TI_NODES, TI_SECONDS)
        c2 = time.process_time()
        laid_all = "-"
        if cols:
            whole = np.flatnonzero(keep)
            bf, af = _reduced_precedence(support_closure(lay, whole)[:, :n], whole)
            sq = _Sequences(reach.T.tocsr()[whole][:, [int(cand[c]) for c in cols]].tocsr(), bf, af)
            laid = np.zeros(len(whole), bool)
            for k in range(len(cols)):
                laid = sq.lay_all(laid)[k]
            laid_all = f"{int(laid.sum())} of {len(whole)}"
        print(f"  {'':>13}  x < 1 m slice ({int(keep.sum())} bricks with what they rest on) sampled every "
              f"{TI_SLICE[0]} courses, {TI_SLICE[1]} bricks: {len(rows)} bricks, {a.shape[1]} columns; exact search "
              f"{got}{'' if seq is not None else '+'} ({nodes} nodes, {c1 - c0:.1f} s CPU), MILP (8 slots) {lb} ({status}, "
              f"{len(cols) if cols else '-'} stops found, {c2 - c1:.1f} s CPU); its sequence lays {laid_all} of the "
              "whole slice", flush=True)


def _packing_integral(lay, reach, ctx, stops: int) -> None:
    """The build-order bound's packing (:func:`kbts.station_slices.build_order_bound`: the walls'
    slices and the caps) as the integer program its LP is the dual of: min sum_c m_c over whole
    stop counts m_c per candidate with sum over C_j of m_c >= L_j for every slice j (valid: m_c the
    plan's stops at c, :mod:`kbts.station_packing`'s proof), identical candidate patterns merged;
    printed beside the LP and how many of the weighted slices' L_j the exact search proved (a
    proved L_j is that slice's optimum: no search raises it)."""
    from scipy.optimize import Bounds, LinearConstraint, milp
    from scipy.sparse import csc_matrix

    from kbts.station_bounds import cap_reach
    from kbts.station_packing import packing_bound
    from kbts.station_slices import PACK_MAX_CANDS, PACK_NODES, PACK_WORK, slice_value, wall_slices

    c0 = time.process_time()
    caps = cap_reach(lay, reach, ctx.cands.poses, ctx.ref, ctx.world_at, ctx.adm)
    rt_all, full_count = reach.T.tocsr(), np.asarray(reach.getnnz(axis=1))
    cands, values, proved, spent = [], [], [], 0
    for _, m in wall_slices(lay):
        rows = np.flatnonzero(m)
        budget = min(PACK_NODES, PACK_WORK - spent)
        if budget <= 0 or len(np.unique(rt_all[rows].indices)) > PACK_MAX_CANDS:
            continue
        got, ok, cs, used = slice_value(lay, rt_all, full_count, rows, stops, budget)
        spent += used
        cands.append(cs)
        values.append(got)
        proved.append(ok)
    k = len(cands)
    srt = caps[1].tocsr()
    cands += [srt.indices[srt.indptr[i]:srt.indptr[i + 1]] for i in range(srt.shape[0])]
    values += [1] * srt.shape[0]
    lp_bound, w, lp = packing_bound(cands, values, reach.shape[0])
    cols = [np.unique(np.asarray(c, np.int64)) for c in cands]
    a = csc_matrix((np.ones(sum(len(c) for c in cols)), np.concatenate(cols), np.r_[0, np.cumsum([len(c) for c in cols])]),
                   shape=(reach.shape[0], len(cols))).tocsr()
    a = a[a.getnnz(axis=1) > 0]
    pat: dict[bytes, int] = {}
    for r in range(a.shape[0]):
        pat.setdefault(a.indices[a.indptr[r]:a.indptr[r + 1]].tobytes(), r)
    at = a[sorted(pat.values())].T.tocsr()
    res = milp(c=np.ones(at.shape[1]), constraints=LinearConstraint(at, lb=np.asarray(values, float), ub=np.inf),
               integrality=np.ones(at.shape[1]), bounds=Bounds(0, np.inf),
               options={"node_limit": TI_NODES, "time_limit": TI_SECONDS, "disp": False})
    ip = f"{res.fun:.0f} (optimal)" if res.status == 0 else f"dual {getattr(res, 'mip_dual_bound', float('nan')):.2f}"
    heavy = [j for j in range(k) if w[j] > 1e-9]
    print(f"  {'':>13}  the build-order packing ({k} slices, {len(values) - k} caps; {at.shape[1]} candidate patterns): "
          f"LP {lp:.2f} -> {lp_bound}, integer program {ip}; the weighted slices' L_j proved {sum(proved[j] for j in heavy)} "
          f"of {len(heavy)} ({time.process_time() - c0:.1f} s CPU)", flush=True)


JOINT_WALLS = ((("S",), 4, 300_000), (("SPINE",), 4, 300_000), (("S", "SPINE"), 4, 300_000),
               (("N", "SPINE"), 4, 300_000), (("S", "SPINE", "N"), 6, 500_000))  # (walls, every k-th course and
# brick, exact-search nodes) of _joint_walls (house: 5, 4, 8+, 8+, 10+; ~25 s CPU in all)


def _joint_walls(lay, reach) -> None:
    """Whether parallel walls share their stops (what the cover and the packing assume): the
    exact search (:func:`kbts.station_exact.fewest_stops`, reach and order only) on each wall
    sampled alone and on walls sampled together (every k-th course and brick of each), the
    joint value against the walls' own."""
    from kbts.station_bounds import support_closure
    from kbts.station_exact import fewest_stops
    from kbts.station_order import _columns, _reduced_precedence

    n = len(lay.bricks)
    full_count = np.asarray(reach.getnnz(axis=1))
    out = []
    for walls, k, nodes in JOINT_WALLS:
        rows = np.flatnonzero(_sample_walls(lay, walls, k))
        a, _ = _columns(reach.T.tocsr()[rows], full_count)
        before, after = _reduced_precedence(support_closure(lay, rows)[:, :n], rows)
        c0 = time.process_time()
        got, seq, used = fewest_stops(a, before, after, k_max=40, node_limit=nodes)
        out.append(f"{'+'.join(walls)} {k}x{k} ({len(rows)} bricks) {got}{'' if seq is not None else '+'} "
                   f"({used} nodes, {time.process_time() - c0:.1f} s)")
    print(f"  {'':>13}  walls alone and together (exact search, reach and order; '+': at least): " + ", ".join(out),
          flush=True)


def _sample_walls(lay, walls, k: int) -> np.ndarray:
    """(n,) bool: every k-th course (and the top one) of each wall of ``walls`` (names; ``("ALL",)``:
    every wall), every k-th brick along each of those courses."""
    b = lay.bricks
    course, along = np.asarray(b.course), (np.asarray(b.s0) + np.asarray(b.s1)) / 2
    m = np.zeros(len(b), bool)
    for w in (sorted(set(b.wall.tolist())) if tuple(walls) == ("ALL",) else walls):
        on = np.flatnonzero(b.wall == w)
        cs = np.unique(course[on])
        for c in cs:
            if (c - cs[0]) % k == 0 or c == cs[-1]:
                r = on[course[on] == c]
                m[r[np.argsort(along[r], kind="stable")][::k]] = True
    return m


CP_WALLS = ((("S", "SPINE"), 4, 1, 60.0), (("N", "SPINE"), 4, 1, 60.0), (("S", "SPINE", "N"), 6, 1, 60.0),
            (("S", "SPINE", "N"), 4, 2, 120.0), (("ALL",), 6, 2, 120.0))  # (walls, every k-th course and brick, K tried
# past the exact search's bound, CP-SAT's deterministic work per K) of bench_cp_sat
CP_NODES = 300_000  # exact-search nodes per slice of bench_cp_sat before CP-SAT takes over


def bench_cp_sat(names: list[str]) -> None:
    """Section 13 of the module docstring: on the house (the planner's layout scope), walls sampled
    together, the exact search's bound (:func:`kbts.station_exact.fewest_stops`, ``CP_NODES``) and from
    it CP-SAT's (``benchmarks/station_cpsat.py``: K proven infeasible, or feasible: the slice's optimum);
    then the plan's build-order packing (:func:`kbts.station_slices.build_order_bound`'s slices and the
    caps) with these joint slices added at CP-SAT's values. Skipped without OR-Tools."""
    from benchmarks.station_cpsat import cp_sat_available, cp_sat_fewest
    from kbts.site_stops import choose_stops
    from kbts.station_bounds import cap_reach, support_closure
    from kbts.station_exact import fewest_stops
    from kbts.station_order import _columns, _reduced_precedence
    from kbts.station_packing import packing_bound
    from kbts.station_slices import PACK_MAX_CANDS, PACK_NODES, PACK_WORK, slice_value, wall_slices

    if not cp_sat_available():
        print("CP-SAT: OR-Tools is not installed (pip install ortools; not a project dependency): skipped")
        return
    robot = load_robot()
    print("joint walls by the exact search, then CP-SAT (1 worker; reach and order only):")
    for name in names:
        if name != "house":
            continue
        cat, plan, layout, ctx, sb = _example_context(name, robot)
        ch = choose_stops(ctx, sb)
        lay, reach = sb.lay, ctx.reach
        n = len(lay.bricks)
        rt_all, full_count = reach.T.tocsr(), np.asarray(reach.getnnz(axis=1))
        joint = []
        for walls, k, extra, work in CP_WALLS:
            rows = np.flatnonzero(_sample_walls(lay, walls, k))
            a, _ = _columns(rt_all[rows], full_count)
            before, after = _reduced_precedence(support_closure(lay, rows)[:, :n], rows)
            c0 = time.process_time()
            got, seq, used = fewest_stops(a, before, after, k_max=len(ch.searched), node_limit=CP_NODES)
            c1 = time.process_time()
            if seq is not None:
                bound, optimal, tried = got, True, []
            else:
                bound, optimal, tried = cp_sat_fewest(a, before, after, got, got + extra, work)
            c2 = time.process_time()
            joint.append((bound, np.unique(rt_all[rows].indices)))
            steps = ", ".join(f"K {kk} {v} ({f['branches']:,} branches, {f['conflicts']:,} conflicts, "
                              f"{f['work']:.1f} units)" for kk, v, f in tried)
            print(f"  {'+'.join(walls):>14} {k}x{k}: {len(rows)} bricks, {a.shape[1]} columns, {len(before)} pairs; "
                  f"search {got}{'' if seq is not None else '+'} ({used:,} nodes, {c1 - c0:.1f} s CPU); CP-SAT "
                  f"{steps or '-'} ({c2 - c1:.1f} s CPU): {bound}{'' if optimal else '+'}", flush=True)
        caps = cap_reach(lay, reach, ctx.cands.poses, ctx.ref, ctx.world_at, ctx.adm)
        cands, values, spent = [], [], 0
        for _, m in wall_slices(lay):
            rows = np.flatnonzero(m)
            budget = min(PACK_NODES, PACK_WORK - spent)
            if budget <= 0 or len(np.unique(rt_all[rows].indices)) > PACK_MAX_CANDS:
                continue
            got, _, cs, used = slice_value(lay, rt_all, full_count, rows, len(ch.searched), budget)
            spent += used
            cands.append(cs)
            values.append(got)
        srt = caps[1].tocsr()
        capc = [srt.indices[srt.indptr[i]:srt.indptr[i + 1]] for i in range(srt.shape[0])]
        lb0, _, v0 = packing_bound(cands + capc, values + [1] * len(capc), reach.shape[0])
        lb1, w1, v1 = packing_bound(cands + [c for _, c in joint] + capc,
                                    values + [v for v, _ in joint] + [1] * len(capc), reach.shape[0])
        wj = w1[len(cands):len(cands) + len(joint)]
        print(f"  {'':>14}  the packing (walls' slices and caps) {v0:.2f} -> {lb0}; "
              f"with the joint slices {v1:.2f} -> {lb1} "
              f"(their weights {', '.join(f'{x:.2f}' for x in wj)}; their candidates "
              f"{', '.join(str(len(c)) for _, c in joint)} of {reach.shape[0]})", flush=True)


if __name__ == "__main__":  # (python benchmarks/bench_site_search.py --only cpsat [--sites house])
    import argparse

    ap = argparse.ArgumentParser()
    ap.add_argument("--only", default="cpsat")
    ap.add_argument("--sites", default="house")
    args = ap.parse_args()
    if "cpsat" in args.only.split(","):
        bench_cp_sat(args.sites.split(","))
