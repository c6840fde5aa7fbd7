"""A stop moved whole to a nearby candidate from which its place moves are clear (issue 17 §3:
"choose the station and the approach so that none collides").

:mod:`kbts.site_repair` moves colliding bricks one by one to other or new stops; where the arm
touches the vehicle's own applicator or a pallet from one pose, the same bricks are often clear
from a pose a few decimetres away, and moving the whole stop there costs no stop at all (a 2.24 m
wall planned without localisation: one stop, five bricks touching the applicator, repaired into
three stops before this move). A stop is moved only to a candidate that reaches every brick it
lays (the reach without the pairs known to collide), is free, drivable from the open site and
localising when the vehicle arrives (``stop_ok``), and still free and connected to the open site
when it leaves (``leaves_ok``), and from which every colliding brick of the stop probes clear
(:func:`kbts.arm_collision.probe_brick`); the caller rebuilds the plan (pallets, routes, the full
collision check; :func:`kbts.site.plan_site_work` keeps the round's plan with the fewest collisions,
then stops). Frames: site frame [m, rad].
"""
from __future__ import annotations

import logging
import math

import numpy as np

log = logging.getLogger(__name__)

RESEAT_TRIES = 8  # candidates (nearest first, spread) tried per stop
RESEAT_RADIUS = 1.5  # [m] a stop moves at most this far: further, it is another stop's work
SPREAD = 0.2  # [m] candidates tried are this far apart (or differ in heading)


def _nearest_spread(poses: np.ndarray, cands: np.ndarray, here: np.ndarray) -> list[int]:
    """Up to RESEAT_TRIES of ``cands`` within RESEAT_RADIUS of ``here``, nearest first, no two
    closer than SPREAD with the same heading."""
    d = np.hypot(poses[cands, 0] - here[0], poses[cands, 1] - here[1])
    cands, d = cands[d <= RESEAT_RADIUS], d[d <= RESEAT_RADIUS]
    tried: list[int] = []
    for c in cands[np.argsort(d, kind="stable")]:
        if len(tried) >= RESEAT_TRIES:
            break
        p = poses[c]
        if any(math.hypot(*(poses[t, :2] - p[:2])) < SPREAD
               and abs(math.remainder(poses[t, 2] - p[2], 2 * math.pi)) < 0.1 for t in tried):
            continue
        tried.append(int(c))
    return tried


def reseat_colliding_stops(reach_ok, poses: np.ndarray, order: list[int], sets: list[np.ndarray],
                           lintel_at: dict[int, list[int]], colliding: list[tuple[int, int]], probe,
                           stop_ok, leaves_ok, n: int, n_lint: int) -> tuple[list[int], set[int]]:
    """(order with stops moved, the stops moved). ``colliding``: (stop k, brick index) pairs;
    ``reach_ok`` sparse (M, n); ``probe(pose, i, built (n,) bool, lintels_set (L,) bool, stop j)
    -> hit or None``; ``stop_ok(candidate, laid (n,) bool)``, ``leaves_ok(candidate, laid)`` as in
    :func:`kbts.site_repair.repair_collisions`; ``n`` bricks, ``n_lint`` lintels (a stop's probes
    see the lintels set at earlier stops; the rebuilt plan's check sees them all). Build order: a stop's bricks in
    index order, stops in ``order``'s."""
    stop = np.full(n, -1, np.int64)
    for k, s_ in enumerate(sets):
        stop[np.asarray(s_, np.int64)] = k
    lstop = np.full(n_lint, np.iinfo(np.int64).max, np.int64)
    for k, v in lintel_at.items():
        lstop[np.asarray(v, np.int64)] = k
    by_stop: dict[int, list[int]] = {}
    for k, i in colliding:
        by_stop.setdefault(int(stop[i]) if stop[i] >= 0 else int(k), []).append(int(i))
    order = list(order)
    moved: set[int] = set()
    csc = reach_ok.tocsc()
    for k, bricks in sorted(by_stop.items()):
        if k < 0 or k >= len(order) or not len(sets[k]):
            continue
        mine = np.asarray(sets[k], np.int64)
        sub = csc[:, mine]
        full = np.flatnonzero(sub.getnnz(axis=1) == len(mine))
        full = full[full != order[k]]
        if len(full) == 0:
            continue
        before, through = stop < k, (stop <= k) & (stop >= 0)
        lset_k = lstop < k
        for c in _nearest_spread(poses, full, poses[order[k]]):
            if not stop_ok(c, before) or (leaves_ok is not None and not leaves_ok(c, through)):
                continue
            clear = all(probe(poses[c], i, before | ((stop == k) & (np.arange(n) < i)), lset_k, k) is None
                        for i in sorted(bricks))
            if clear:
                log.debug("collision repair: stop %d moved whole from candidate %d to %d", k, order[k], c)
                order[k] = c
                moved.add(k)
                break
    return order, moved
