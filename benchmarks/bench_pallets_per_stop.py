"""Several pallets per stop on the garden wall (issue 18, item 3), estimated before building it:
would a pallet beside each group of a stop's bricks shorten the swings enough (>= 5 % of the
cycle) to be worth a rule?

The planner's own pallet placement (:func:`kbts.pallet_place._place_pallet`, every check a
pallet passes today: boundary, walls, obstacles, other pallets, the vehicle, the arm placing the
bricks, every slot in reach) is re-run at each stop, with the arguments the planner gave it,
for G groups of the stop's bricks split along the wall (by their coordinate along the vehicle's
heading), each group picking from the top of its own pallet:

- *placed in turn*: each group's pallet at the best spot left by those placed before it (they
  are obstacles to it), over every order of the groups and every applicator mount clear of the
  masonry there (one mount per stop, as the program clamps one; more than :data:`MAX_PERMUTED` groups: along the wall
  either way and from the middle out); the least estimate is taken;
- *each on its own* (a ceiling): each group's pallet at its own best spot as if the others were
  not there (they may overlap; the arm placing the other groups is not checked against it).

The drives are not checked (``--drives`` checks them, but the stop's own pallet is then still
on site and blocks its own spot). Each is compared with today's one pallet by the stop's
estimated transfers (:class:`kbts.applicator.StationEstimate`: return + transfer +
transfer_place, the slowest joint rest-to-rest, :mod:`motion.cycle_estimate`). The estimate is
rest-to-rest; the simulated blended swings are shorter by about the same share, so the cycle's
gain is the estimated gain scaled by (simulated swings / estimate of today's picks), from
``--sim-swings`` and ``--sim-cycle`` (the garden's `wallbuilder simulate` figures).

Last, today's picks with each mount whatever its clearance (the applicator's body would meet the
masonry on the wall side at these stops), to show where the time is bound.

``--any-mount``: the same with the pallets placed for every mount, its clearance ignored (a
what-if of stops standing further from the wall; one pallet is then also re-placed).
``--bound``: the planner's admissible spots at each stop ranked by its estimate and by the
admissible-pick bound of the stop with that spot's slots (each brick the best of the sampled
slots at any of their layers: a loose bound); then, at the spot taken, the bound with each slot
used once: the planner's own dealing (the program's ``Pick`` task per brick: its dealt slot) and the least dealing of each
layer's slots to that layer's bricks (an assignment, top layer first kept); two pallets among the
:data:`TWO_SPOTS` spots best by the bound, each slot once (the first k bricks' slots of one deck,
the rest of the other's, every k, dealt at the least bound with the layer order relaxed: a lower
bound, the two decks not checked against each other), one deck alone the same way beside it; and
two spots each brick from the better with the slots shared (the loose form). Measured on the
garden at its stops 0.25 m from the wall (rule ``station-shortest-cycles``; ~50 s CPU): the spot
taken is the bound's best at both stops (10.82 / 11.41 s, slots shared); each slot once
11.68 / 12.86 s with the planner's dealing (the program's ``Pick`` tasks; read from the site's
slots before dealing it was 11.76 / 12.84 s, mean 12.45 s), 11.48 / 12.44 s with the least
dealing, mean 12.43 s (290/h) and 12.09 s (298/h); two pallets, each slot once, 12.07 -> 12.05 s (298 -> 299/h;
slots shared 11.20 -> 11.17 s). So with one or two pallets 300/h is excluded at these stops by
the bound (barely, before the ~2 % of drives), and a second pallet gains < 0.3 % (the estimate,
``--groups 2 3``: +2.1 % placed in turn, +0.2 % each on its own).
``--what-if-station-gap M``: every stop M from the wall's margin (the wall-side mounts then clear
the wall: measured, the estimate per brick falls ~12 % at 0.25 m, :mod:`motion.cycle_pick_ceiling`).

Run: ``PYTHONPATH=$PWD .venv/bin/python benchmarks/bench_pallets_per_stop.py [--groups 2 3 6] [--any-mount]``
(~1-2 min CPU; ``--bound`` ~1 min).
"""
from __future__ import annotations

import argparse
import itertools
import json
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

import kbts.site_pallets as site_mod  # noqa: E402  (where the site planner calls _place_pallet)
from kbts.applicator import StationEstimate  # noqa: E402
from kbts.catalog import Catalog  # noqa: E402
from kbts.program import Pick  # noqa: E402
from kbts.site_types import SiteError  # noqa: E402
from kbts.spec import parse_plan  # noqa: E402
from kbts.stack import slot_poses  # noqa: E402
from motion.robot import load_robot  # noqa: E402
from sim.run import plan_program  # noqa: E402


MAX_PERMUTED = 3  # groups placed in every order up to this many; more: three orders
TWO_SPOTS = 6  # --bound: two pallets tried among this many of a stop's spots best by the bound


def split_along(work: np.ndarray, station, g: int) -> list[np.ndarray]:
    """Indices of ``work`` ((N, 4) site frame) in ``g`` groups along the vehicle's heading at
    ``station`` (x, y, yaw), each in build order."""
    x, y, yaw = (float(v) for v in station[:3])
    along = (work[:, 0] - x) * np.cos(yaw) + (work[:, 1] - y) * np.sin(yaw)
    return [np.sort(grp) for grp in np.array_split(np.argsort(along, kind="stable"), g)]


def grouped(place, call, robot, est, groups, independent, mounts, drives):
    """(least mean transfers [s], mount, pallets) over the mounts and group orders, or None."""
    args, kw = call
    k, t, cat, st_poses, st_side, footprint, base_map, others, arm, platform, bh, number = args[:12]
    work = kw["work"]
    best = None
    n = len(groups)
    if independent:
        orders = [tuple(range(n))]
    elif n <= MAX_PERMUTED:
        orders = list(itertools.permutations(range(n)))
    else:  # along the wall either way, and from the middle out
        mid = sorted(range(n), key=lambda i: abs(i - (n - 1) / 2))
        orders = [tuple(range(n)), tuple(reversed(range(n))), tuple(mid)]
    for perm in orders:
        for m in mounts:
            only = (lambda n, m=m: n == m)
            placed, mine = list(others), []
            picks = np.zeros((len(work), 4))
            try:
                for gi in perm:
                    grp = groups[gi]
                    p, _ = place(k, t, cat, st_poses, st_side, footprint, base_map, placed, arm, platform, bh,
                                 number + len(mine), kw.get("drivable") if drives else None, work=work[grp],
                                 robot=robot, mount_clear=only)
                    mine.append(p)
                    if not independent:
                        placed.append(p)
                    slots = slot_poses(p, bh, np.arange(p.capacity))
                    picks[grp] = slots[np.minimum(np.arange(len(grp)), p.capacity - 1)]
            except SiteError:
                continue
            cost, mount = est.best(picks[est.index], only)
            if best is None or cost < best[0]:
                best = (cost, mount, mine)
        if independent:
            break
    return best


def rank_by_bound(plan, catalog, robot) -> None:
    """Print, at each stop of the plan, the planner's admissible pallet spots ranked by its
    estimate (:class:`kbts.applicator.StationEstimate`, what ``pallet-spot-shortest-transfers``
    takes) and by the admissible-pick bound of the stop where it stands with that spot's slots
    (:func:`motion.cycle_pick_ceiling.wall_pick_ceiling`, the best mount clear there): does the
    spot taken for time leave time on the table at that stop? One straight wall (the garden)."""
    import math

    from scipy.optimize import linear_sum_assignment

    import kbts.applicator as app_mod
    import kbts.pallet_place as pp_mod
    from benchmarks import bench_cycle as bc
    from kbts.applicator import to_arm_frame
    from kbts.stack import slot_poses as slot_poses_of
    from motion import cycle_feasibility as feas
    from motion import cycle_pick_ceiling as pc

    seen, decks = [], []
    orig, orig_slots = app_mod.StationEstimate.best_many, pp_mod.slot_poses

    def spy(self, picks_list, allowed=None):
        got = orig(self, picks_list, allowed)
        # the spots weighed: the last len(picks_list) decks whose slots were asked for picks_list
        cds = [cd for cd, n in decks if n == len(picks_list[0])][-len(picks_list):]
        seen.append((tuple(self.station), picks_list, got, allowed, cds))
        decks.clear()
        return got

    def spy_slots(pallet, brick_height, n):
        decks.append((pallet, len(np.atleast_1d(n))))
        return orig_slots(pallet, brick_height, n)
    app_mod.StationEstimate.best_many, pp_mod.slot_poses = spy, spy_slots
    try:
        out = plan_program(plan, catalog, robot)
    finally:
        app_mod.StationEstimate.best_many, pp_mod.slot_poses = orig, orig_slots
    su = bc._setup(plan, catalog, robot, out.layout)
    geo, along = bc._wall_geometry(plan, su, robot)
    pl, app = robot.platform, robot.mortar_applicator
    B = np.c_[along, su.b.z - pl.arm_base[2]]
    index = {str(bid): i for i, bid in enumerate(su.b.id)}
    (wall,) = plan.walls
    ux, uy = wall.direction
    w = feas.work_of(su.cyc)
    print("the planner's pallet spots at each stop, by its estimate and by the admissible-pick bound there:")
    totals = [0.0, 0.0, 0.0, 0, 0.0, 0.0, 0.0, 0.0]
    for st in out.site.stations:
        calls = [c for c in seen if np.allclose(c[0], (st.x, st.y, st.yaw))]
        if not calls:
            continue
        _, picks_list, got, allowed, cds = calls[0]
        idx = [index[x] for x in st.bricks]
        heading = math.remainder(st.yaw - wall.yaw, 2 * math.pi)
        ax, ay = pl.arm_base[0], pl.arm_base[1]
        base_s = (st.x + math.cos(st.yaw) * ax - math.sin(st.yaw) * ay - wall.start[0]) * ux + \
            (st.y + math.sin(st.yaw) * ax + math.cos(st.yaw) * ay - wall.start[1]) * uy
        across = -(st.x - wall.start[0]) * uy + (st.y - wall.start[1]) * ux
        gap = abs(across) - geo.thickness / 2 - geo.margin - geo.width / 2
        kw = dict(step=0.04, gap_step=0.02, max_gap=gap + 0.02, headings=(heading,), station_s=base_s,
                  sides=(1.0 if across > 0 else -1.0,))
        mounts = {m: app.in_arm_frame(m, pl.arm_base) for m in app.mounts if allowed is None or allowed(m)}
        rows, per_spot = [], []
        t0 = time.process_time()
        for picks, (cost, _) in zip(picks_list, got):
            if not math.isfinite(cost):
                continue
            pk = to_arm_frame(pl, (st.x, st.y, st.yaw), np.asarray(picks, float))
            best, per = math.inf, {}
            for name, m in mounts.items():
                try:
                    f = pc.wall_pick_ceiling(robot.arm, {name: m}, w, geo, bc._pallet_clearance(su, False),
                                             B[idx], np.unique(np.round(pk[:, 2], 4)), picks=pk, **kw)
                except ValueError:  # the mount's pass out of reach or its body on the wall here
                    continue
                best = min(best, f.cycle_s)
                per[name] = f.fixed_s + f.per_brick
            rows.append((cost, best))
            per_spot.append(per)
        est = np.array([r[0] for r in rows])
        bnd = np.array([r[1] for r in rows])
        taken = int(np.argmin(est))
        rank = np.corrcoef(np.argsort(np.argsort(est)), np.argsort(np.argsort(bnd)))[0, 1]
        print(f"  {st.id}: {len(rows)} spots; the spot taken (estimate {est[taken]:.2f} s): bound {bnd[taken]:.2f} s; "
              f"the bound's best spot {bnd.min():.2f} s (estimate {est[int(np.argmin(bnd))]:.2f} s); rank "
              f"correlation {rank:.2f}   [{time.process_time() - t0:.0f} s CPU]")
        # the planned pallet's slots the stop's bricks take (each once, top layer first): the bound of
        # the planner's dealing, and the least bound of dealing each layer's slots to its bricks
        t1 = time.process_time()
        # the program's Pick tasks: the slots as dealt (kbts.pallet_slots), not the site's picks before dealing
        pose = {t.brick: t.pose for t in out.program.tasks if isinstance(t, Pick) and t.station == st.id}
        pk = to_arm_frame(pl, (st.x, st.y, st.yaw), np.array([pose[x] for x in st.bricks], float))
        m_best = min(per_spot[taken], key=lambda m: float(per_spot[taken][m].mean()))
        each = [pc.wall_pick_ceiling(robot.arm, {m_best: mounts[m_best]}, w, geo, bc._pallet_clearance(su, False),
                                     B[idx], pk[j:j + 1, 2], picks=pk[j:j + 1], **kw) for j in range(len(pk))]
        C, fixed_s = np.column_stack([f.per_brick for f in each]), each[0].fixed_s  # C[brick, its slot] [s]
        cost = 0.0
        for z in np.unique(np.round(pk[:, 2], 4)):
            rows_z = np.flatnonzero(np.isclose(pk[:, 2], z, atol=1e-4))
            r, c = linear_sum_assignment(C[np.ix_(rows_z, rows_z)])
            cost += float(C[rows_z[r], rows_z[c]].sum())
        dealt, planned = fixed_s + cost / len(idx), fixed_s + float(np.diag(C).mean())
        print(f"    its pallet, each slot once (mount {m_best}): bound with the planner's dealing {planned:.2f} s "
              f"({3600 / planned:.0f}/h), each layer's slots dealt to its bricks at the least bound {dealt:.2f} s "
              f"({3600 / dealt:.0f}/h; slots shared, any layer {bnd[taken]:.2f} s)   [{time.process_time() - t1:.0f} s CPU]")
        totals[5] += planned * len(idx)
        totals[4] += dealt * len(idx)
        # two of the bound's best spots, each slot once: the first k bricks' slots of one deck and the
        # rest of the other's (top layer first on each), dealt to the bricks at the least bound with
        # the layer order relaxed (so a lower bound; one deck alone the same way beside it)
        t1 = time.process_time()
        finite = [i for i in np.argsort(bnd)[:TWO_SPOTS] if math.isfinite(bnd[i])]
        live = [i for i, (cost, _) in enumerate(got) if math.isfinite(cost)]  # rows index the finite spots
        full = {}
        for i in finite:
            sk = to_arm_frame(pl, (st.x, st.y, st.yaw), slot_poses_of(cds[live[i]], su.bt.height, np.arange(len(idx))))
            full[i] = np.column_stack([pc.wall_pick_ceiling(robot.arm, {m_best: mounts[m_best]}, w, geo,
                                                            bc._pallet_clearance(su, False), B[idx], sk[j:j + 1, 2],
                                                            picks=sk[j:j + 1], **kw).per_brick for j in range(len(sk))])

        def relaxed(Cs):
            r, c = linear_sum_assignment(Cs)
            return fixed_s + float(Cs[r, c].mean())
        one = min(relaxed(full[i]) for i in finite)
        two, n_b = one, len(idx)
        for a, b in itertools.combinations(finite, 2):
            for k in range(n_b + 1):
                two = min(two, relaxed(np.hstack([full[a][:, :k], full[b][:, :n_b - k]])))
        print(f"    the bound's best {len(finite)} spots, each slot once, the layer order relaxed (mount {m_best}): one "
              f"pallet {one:.2f} s, two pallets {two:.2f} s (not checked against each other)   "
              f"[{time.process_time() - t1:.0f} s CPU]")
        totals[6] += one * len(idx)
        totals[7] += two * len(idx)
        pair = two_pallet_bound(per_spot)
        if pair is not None:
            print(f"    two of these spots, each brick from the better one (one mount; the two not checked against "
                  f"each other: a ceiling): bound {pair[0]:.2f} s on {pair[1]} (one spot {bnd.min():.2f} s)")
        totals[0] += bnd[taken] * len(idx)
        totals[1] += bnd.min() * len(idx)
        totals[2] += (pair[0] if pair is not None else bnd.min()) * len(idx)
        totals[3] += len(idx)
    if totals[3]:
        n = totals[3]
        print(f"  mean over the stops' bricks: the spots taken >= {totals[0] / n:.2f} s ({3600 * n / totals[0]:.0f}/h); "
              f"the bound's best spot >= {totals[1] / n:.2f} s ({3600 * n / totals[1]:.0f}/h); the best two spots >= "
              f"{totals[2] / n:.2f} s ({3600 * n / totals[2]:.0f}/h); the spots taken, each slot once: the planner's "
              f"dealing >= {totals[5] / n:.2f} s ({3600 * n / totals[5]:.0f}/h), the least dealing >= "
              f"{totals[4] / n:.2f} s ({3600 * n / totals[4]:.0f}/h); each slot once, the layer order relaxed: one "
              f"pallet >= {totals[6] / n:.2f} s ({3600 * n / totals[6]:.0f}/h), two >= {totals[7] / n:.2f} s "
              f"({3600 * n / totals[7]:.0f}/h)")


def two_pallet_bound(per_spot: list[dict]):
    """(least mean cycle bound [s], mount) over one mount and two of a stop's spots, each brick
    picked from the spot whose bound is the lower for it; ``per_spot``: per spot, mount ->
    (N,) [s] each brick's cycle bound with that spot's slots. None when no mount has a spot."""
    best = None
    for name in {m for per in per_spot for m in per}:
        P = np.array([per[name] for per in per_spot if name in per])
        pair = np.minimum(P[:, None, :], P[None, :, :]).mean(axis=2)
        v = float(pair.min())
        if best is None or v < best[0]:
            best = (v, name)
    return best


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--groups", type=int, nargs="+", default=[2, 3, 6])
    ap.add_argument("--plan", default=str(ROOT / "data" / "walls" / "garden-wall.json"))
    ap.add_argument("--drives", action="store_true", help="keep the drives possible too (see the docstring)")
    ap.add_argument("--sim-swings", type=float, default=9.59,
                    help="[s] simulated return + transfer + transfer_place a brick (garden, wallbuilder simulate)")
    ap.add_argument("--sim-cycle", type=float, default=16.36, help="[s] simulated cycle mean (garden)")
    ap.add_argument("--any-mount", action="store_true",
                    help="what-if: place the pallets (one and several) for every mount, its clearance to the "
                         "masonry ignored (as if the stop stood further from the wall; not a rule)")
    ap.add_argument("--what-if-station-gap", type=float, default=None, metavar="M",
                    help="what-if: every candidate stop M [m] from the wall's margin (kbts.stations.STATION_GAPS; "
                         "the garden's stops stand at 0.05 and 0.45): the wall-side mounts clear the wall")
    ap.add_argument("--bound", action="store_true",
                    help="only rank the planner's pallet spots at each stop by its estimate and by the "
                         "admissible-pick bound (motion.cycle_pick_ceiling) and stop")
    a = ap.parse_args(argv)
    if a.what_if_station_gap is not None:
        import kbts.stations as stations_mod

        stations_mod.STATION_GAPS = (a.what_if_station_gap,)
    plan = parse_plan(json.loads(Path(a.plan).read_text()))
    catalog, robot = Catalog.from_seed(), load_robot()
    if a.bound:
        rank_by_bound(plan, catalog, robot)
        return 0
    calls = []
    orig = site_mod._place_pallet

    def spy(*args, **kw):
        out = orig(*args, **kw)
        calls.append(((args, kw), out[0]))
        return out
    site_mod._place_pallet = spy
    t0 = time.process_time()
    try:
        out = plan_program(plan, catalog, robot)
    finally:
        site_mod._place_pallet = orig
    site, b = out.site, out.layout.bricks
    print(f"{plan.name}: {len(site.stations)} stops, {len(calls)} pallets placed by the planner "
          f"[{time.process_time() - t0:.0f} s CPU]")
    pick_of = {p.brick: p for p in site.picks}
    kind = {str(i): str(t) for i, t in zip(b.id, b.brick)}
    modes = [(g, ind) for ind in (False, True) for g in ([1] if a.any_mount else []) + a.groups]
    tot = {m: [0.0, 0.0] for m in modes}
    n_all, today_all, any_mount_all = 0, 0.0, 0.0
    for (args, kw), pallet in calls:
        k, t, st_poses, work = args[0], args[1], args[3], kw["work"]
        if work is None or len(work) == 0:
            continue
        st = site.stations[k]
        picks_now = np.array([pick_of[bid].pick_pose for bid in st.bricks if kind[bid] == t])
        if len(picks_now) != len(work):
            continue
        est = StationEstimate(robot, st_poses[k], work)
        clear = kw.get("mount_clear")
        c1, m1 = est.best(picks_now[est.index], clear)
        every = est.costs(picks_now[est.index])
        m_any = min(every, key=every.get)
        mounts = [m for m in robot.mortar_applicator.mounts if a.any_mount or clear is None or clear(m)]
        print(f"  S{k + 1} {len(work)} bricks of {t}: today's pallet {pallet.id} {c1:.2f} s a brick on {m1}; "
              f"any mount (clearance ignored): {every[m_any]:.2f} s on {m_any}")
        n_all += len(work)
        today_all += c1 * len(work)
        any_mount_all += every[m_any] * len(work)
        for g, ind in modes:
            t1 = time.process_time()
            r = grouped(orig, (args, kw), robot, est, split_along(work, st_poses[k], g), ind, mounts, a.drives)
            cost = c1 if r is None else r[0]
            what = "no spot for every group" if r is None else f"{r[0]:.2f} s on {r[1]} ({', '.join(f'({p.x:.2f}, {p.y:.2f})' for p in r[2])})"
            print(f"    {g} pallets {'each on its own' if ind else 'placed in turn'}: {what} "
                  f"[{time.process_time() - t1:.0f} s CPU]")
            tot[(g, ind)][0] += c1 * len(work)
            tot[(g, ind)][1] += cost * len(work)
    if not n_all:
        print("no stop with bricks")
        return 0
    share = a.sim_swings / (today_all / n_all)

    def cycle(before, after, label):
        gain = (before - after) * share
        c = a.sim_cycle - gain
        print(f"{label}: estimated transfers {before:.2f} -> {after:.2f} s a brick ({(after / before - 1) * 100:+.1f} %); "
              f"scaled ({share:.2f} x) swings {a.sim_swings:.2f} -> {a.sim_swings - gain:.2f} s, cycle "
              f"{a.sim_cycle:.2f} -> {c:.2f} s ({(c / a.sim_cycle - 1) * 100:+.1f} %), "
              f"{3600 / a.sim_cycle:.0f} -> {3600 / c:.0f} bricks/h (cycles alone)")
    for (g, ind), (before, after) in tot.items():
        cycle(before / n_all, after / n_all, f"{g} pallets a stop, {'each on its own (ceiling)' if ind else 'placed in turn'}")
    cycle(today_all / n_all, any_mount_all / n_all, "today's pallets, any mount (applicator clearance ignored)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
