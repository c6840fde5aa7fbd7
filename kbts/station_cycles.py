"""The choice among stop sets of the same count by their brick cycles (issue 18, item 3): rule
:data:`RULE_STATION` (``station-shortest-cycles``). Frames: site frame [m, rad]; times [s].

The station search (:mod:`kbts.station_search`) minimises the stop count, then the drive; which
of the candidates beside a wall (``kbts.stations.STATION_GAPS`` from its margin, ``ALONG_STEP``
along it) lays a stop's bricks it leaves to the unbuilding's tie-breaks. Yet the gap decides the
cycle: close to the wall or far from it only the applicator mounts clear of the masonry are
left, and the slew between pallet, applicator and wall grows (measured on the garden, every stop
at 0.25 m: the planner's estimate 8.12 -> 7.30 s of transfers a brick).

:func:`reseat_stops` keeps the chosen sequence and what every stop lays, and moves a stop to a
candidate nearby (its wall's, any heading, within ``RESEAT_RADIUS``) whose summed estimated cycles
for those bricks are shorter: the estimate the pallet spots and the mounts are chosen by
(:class:`kbts.applicator.StationEstimate`, transfers per brick from the pallet spot
:func:`kbts.pallet_place._place_pallet` would take there, over the mounts clear of the masonry,
:func:`kbts.applicator_body.mount_clearance`), times the stop's bricks: the three transfers are
the part of a cycle the station changes (the lines, the grip, the mortar pass and the placement
are the same from any station). The new candidate must
keep every rule the stop kept: it reaches every brick of the stop; in the world as built up to
and including the stop (the most built one the vehicle meets there: freedom and access are
monotone in it) it is free and connected to the open site (it drives in and out); and it
localises on arrival, in the world built before it (the GDOP check of
:func:`kbts.site_build._localisation`). The bricks, their stops and so the build order and the lifts do
not change, and the stop count cannot grow: the rule only chooses among stop sets of the same
(the search's) count (and :func:`kbts.site.plan_site_work` keeps the search's stations should
the collision repair need a stop for these it does not for those). A stop moves only for at
least ``RESEAT_MIN_GAIN`` of its estimate. Where the plan gives its pallets the rule is not
applied (the estimate weighs the spot an auto pallet would take).
"""
from __future__ import annotations

import logging
import math

import numpy as np

from kbts.applicator import StationEstimate
from kbts.applicator_body import mount_clearance
from kbts.pallet_place import _place_pallet, arm_points
from kbts.site_types import SiteError
from kbts.site_world import connected_to
from kbts.stack import slot_poses

log = logging.getLogger(__name__)

RULE_STATION = "station-shortest-cycles"
# [m] a stop's alternatives: its wall's candidates this close, any heading (the other gaps, a step along)
RESEAT_RADIUS = 0.45
RESEAT_MIN_GAIN = 0.01  # a stop moves for at least this share of its summed cycle estimate


def station_cycles(ctx, cand: int, bricks: np.ndarray) -> float:
    """The summed estimated transfers [s] of the cycles laying ``bricks`` (brick indices) from
    candidate ``cand``: per brick type, the transfers per brick from the pallet spot
    :func:`kbts.pallet_place._place_pallet` takes there (on the finished site, no other pallets),
    with the best applicator mount clear of the masonry, times the bricks; inf when no pallet
    spot or no mount serves them. The arm's points are kept in ``ctx.memo["arm"]`` (what the
    pallets of :mod:`kbts.site_pallets` reuse for the chosen stop)."""
    robot, catalog, layout = ctx.robot, ctx.catalog, ctx.layout
    pose = ctx.cands.poses[cand]
    types = layout.bricks.brick[bricks].astype(str)
    total = 0.0
    memo = ctx.memo.setdefault("arm", {})
    for t in sorted(set(types.tolist())):
        work = ctx.poses[bricks[types == t]]
        key = (np.asarray(pose, float).tobytes(), work.tobytes(), work.shape)
        if key not in memo:
            memo[key] = arm_points(robot.arm, robot.platform, pose, work)
        clear = mount_clearance(layout, ctx.plan, robot, pose, catalog.brick(t).length, ctx.brick_h[t])
        try:
            p, _ = _place_pallet(0, t, catalog, pose[None], ctx.cands.side[cand:cand + 1], ctx.footprint, ctx.base_map,
                                 [], robot.arm, robot.platform, ctx.brick_h[t], 1, None, work=work, robot=robot,
                                 mount_clear=clear, arm_at=memo[key])
        except SiteError:
            return math.inf
        est = StationEstimate(robot, pose, work)
        cost, _ = est.best(slot_poses(p, ctx.brick_h[t], np.minimum(est.index, p.capacity - 1)), clear)
        total += cost * len(work)
    return total


def _alternatives(ctx, cand: int) -> np.ndarray:
    """Candidates of ``cand``'s wall (any heading) within ``RESEAT_RADIUS`` of it, nearest first
    (not itself)."""
    poses = ctx.cands.poses
    m = np.flatnonzero(ctx.cands.wall == ctx.cands.wall[cand])
    d = np.hypot(poses[m, 0] - poses[cand, 0], poses[m, 1] - poses[cand, 1])
    keep = (d <= RESEAT_RADIUS + 1e-9) & (m != cand)
    return m[keep][np.argsort(d[keep], kind="stable")]


def reseat_stops(ctx, seq: list[int], sets: list[np.ndarray]) -> tuple[list[int], dict]:
    """The stops moved to the candidates nearby with the shortest summed cycle estimates
    (module docstring, rule :data:`RULE_STATION`): returns the new candidate per stop and the
    rule's record (``rule``, ``moved`` stops, ``estimated_cycles_s`` before -> after over the
    stops, ``stops``: per moved stop its index, candidates and estimates). Same stops' bricks,
    same count."""
    if ctx.given:  # the plan's own pallets: the estimate's auto spot says nothing about them
        return [int(c) for c in seq], {"rule": RULE_STATION, "moved": 0, "estimated_cycles_s": None, "stops": [],
                                       "skipped": "the plan gives its pallets"}
    reach, poses, n = ctx.reach, ctx.cands.poses, ctx.n
    stop_of = np.full(n, len(sets), np.int64)
    for k, s_ in enumerate(sets):
        stop_of[np.asarray(s_, np.int64)] = k
    out = [int(c) for c in seq]
    before = after = 0.0
    moved: list[dict] = []
    for k, c in enumerate(out):
        bricks = np.asarray(sets[k], np.int64)
        if len(bricks) == 0:
            continue
        alts = _alternatives(ctx, c)
        if len(alts):  # every brick of the stop in reach
            sub = reach[alts][:, bricks]
            alts = alts[np.asarray(sub.sum(axis=1)).ravel() == len(bricks)]
        if len(alts):  # free and connected to the open site with its own bricks laid (it drives out)
            world = ctx.world_at(stop_of <= k)
            ok, _ = world.is_free_batch(poses[alts], with_clearance=False)
            alts = alts[ok]
            if len(alts):
                alts = alts[connected_to(world, ctx.ref, poses[alts])]
        if len(alts) and ctx.adm is not None:  # localising on arrival (kbts.site_build._localisation)
            before_k = stop_of < k
            alts = alts[ctx.adm(ctx.world_at(before_k), before_k, alts)]
        base = station_cycles(ctx, c, bricks)
        best, best_t = c, base
        for a in alts:
            t = station_cycles(ctx, int(a), bricks)
            if t < best_t:
                best, best_t = int(a), t
        if math.isfinite(base):
            before += base
            if best != c and best_t <= (1.0 - RESEAT_MIN_GAIN) * base:
                moved.append({"stop": k, "from": [round(float(v), 3) for v in poses[c]],
                              "to": [round(float(v), 3) for v in poses[best]],
                              "estimated_cycles_s": [round(base, 2), round(best_t, 2)],
                              "alternatives": int(len(alts))})
                out[k] = best
                after += best_t
            else:
                after += base
    log.info("%s: %d of %d stops moved, estimated cycles %.1f -> %.1f s", RULE_STATION, len(moved), len(out),
             before, after)
    return out, {"rule": RULE_STATION, "moved": len(moved), "estimated_cycles_s": [round(before, 1), round(after, 1)],
                 "stops": moved}
