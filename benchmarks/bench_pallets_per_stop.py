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
``--what-if-station-gap M``: every stop M from the wall's margin (the wall-side mounts then clear
the wall: measured, the estimate per brick falls ~12 % at 0.25 m, :mod:`motion.cycle_pick_ceiling`).

Run: ``PYTHONPATH=$PWD .venv/bin/python benchmarks/bench_pallets_per_stop.py [--groups 2 3 6] [--any-mount]``
(~1-2 min CPU).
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
from kbts.site_types import SiteError  # noqa: E402
from kbts.spec import parse_plan  # noqa: E402
from kbts.stack import slot_poses  # noqa: E402
from motion.robot import load_robot  # noqa: E402
from sim.run import plan_program  # noqa: E402


MAX_PERMUTED = 3  # groups placed in every order up to this many; more: three orders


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
    a = ap.parse_args(argv)
    if a.what_if_station_gap is not None:
        import kbts.stations as stations_mod

        stations_mod.STATION_GAPS = (a.what_if_station_gap,)
    plan = parse_plan(json.loads(Path(a.plan).read_text()))
    catalog, robot = Catalog.from_seed(), load_robot()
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
