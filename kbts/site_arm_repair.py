"""The arm-collision rounds of site planning (:mod:`kbts.site` §8): from a plan whose place
moves collide (:func:`kbts.arm_collision.check_place_moves`), one round of moving a stop whole
to a nearby pose its colliding bricks are clear from (:mod:`kbts.site_reseat`), else the colliding
bricks to stops they are clear from (:func:`kbts.site_repair.repair_collisions`, with the pairs
known to collide taken out of the reach and every new stop checked free, drivable from the open
site and localising), and the warning or error naming what still collides."""
from __future__ import annotations

import logging

import numpy as np
from scipy.sparse import csr_matrix

from kbts.arm_collision import _local_world, probe_brick
from kbts.site_context import SiteContext
from kbts.site_plan import SitePlan
from kbts.site_repair import repair_collisions
from kbts.site_reseat import reseat_colliding_stops
from kbts.site_stops import StopBound
from kbts.site_types import SiteError
from kbts.site_world import connected_to

log = logging.getLogger(__name__)


def repair_round(ctx: SiteContext, sb: StopBound, out: SitePlan, seq: list[int], sets, lintel_at,
                 bad_pairs: set[tuple[int, int]], prober) -> tuple[list[int], list, dict, int, int]:
    """One round: (stops, bricks per stop, stop -> lintels, bricks colliding, bricks not
    moved). ``bad_pairs`` ((candidate, brick) known to collide) grows by this plan's."""
    layout, n = ctx.layout, ctx.n
    b = layout.bricks
    index = {str(bid): i for i, bid in enumerate(b.id)}
    k_of = {st.id: k for k, st in enumerate(out.stations)}
    colliding = sorted(((k_of[c.station], index[c.brick]) for c in out.collisions), key=lambda t: t[1])
    bad_pairs |= {(out.station_candidates[k], i) for k, i in colliding}
    reach = ctx.reach
    coo = reach.tocoo()
    bad_keys = np.array([r * n + c for r, c in bad_pairs], np.int64)
    drop = np.isin(coo.row.astype(np.int64) * n + coo.col, bad_keys)
    reach_ok = csr_matrix((coo.data[~drop], (coo.row[~drop], coo.col[~drop])), shape=reach.shape)
    order_ids = {st.id: k for k, st in enumerate(out.stations)}

    def probe(pose, i, built, lset, j):
        local = _local_world(prober, out, ctx.catalog, order_ids, j, pose)
        return probe_brick(ctx.plan, layout, ctx.robot, pose, i, built, lset, local, prober)

    adm = ctx.adm

    def stop_ok(c, laid):
        pose = ctx.cands.poses[c]
        world = ctx.world_at(laid)
        if world.collides(*pose) or not connected_to(world, ctx.ref, pose[None])[0]:
            return False
        return adm is None or bool(adm(world, laid, np.array([c]))[0])

    def leaves_ok(c, laid):
        pose = ctx.cands.poses[c]
        world = ctx.world_at(laid)
        return not world.collides(*pose) and bool(connected_to(world, ctx.ref, pose[None])[0])

    blockers = {index[c.brick]: index.get(c.with_.split(" touches brick ", 1)[1])
                for c in out.collisions if " touches brick " in c.with_}
    seq, reseated = reseat_colliding_stops(reach_ok, ctx.cands.poses, list(seq), sets, lintel_at, colliding, probe,
                                           stop_ok, leaves_ok, n, len(layout.lintels))
    n_colliding = len(colliding)
    if reseated:  # a stop moved whole: its bricks are checked again in the rebuilt plan
        k_brick = {int(i): k for k, s_ in enumerate(sets) for i in np.asarray(s_, np.int64)}
        colliding = [(k, i) for k, i in colliding if k_brick.get(i, k) not in reseated]
    seq, sets, lintel_at, stuck = repair_collisions(sb.lay, reach_ok, ctx.cands.poses, list(seq), sets, lintel_at,
                                                    colliding, probe, stop_ok, blockers, leaves_ok)
    log.info("arm collisions at %d bricks: %d stop(s) moved whole, %d bricks moved to another stop, %d not",
             n_colliding, len(reseated), len(colliding) - len(stuck), len(stuck))
    return seq, sets, lintel_at, n_colliding, len(stuck)


def report_collisions(out: SitePlan, rounds: int, collisions_option: str) -> None:
    """Every brick still colliding named (with the stop, what the arm touches and why it stays:
    no stop of the plan lays it clear, the brick it touches cannot be laid after it, and no new
    stop after its own reaches it clear): an error with ``collisions: "error"``, else a warning."""
    if not out.collisions:
        return
    why = (f"not repaired in {rounds} round(s) of kbts.site_repair (no other or new stop lays it clear, and the "
           "brick it touches cannot be laid after it)")
    names = "; ".join(f"brick {c.brick} at station {c.station}: {c.with_}" for c in out.collisions)
    if collisions_option == "error":
        raise SiteError(f"{len(out.collisions)} brick(s) cannot be placed without the arm touching what "
                        f"is built, a pallet or the vehicle ({why}): {names}", code="arm_collision")
    out.warnings.append(f"{len(out.collisions)} brick(s) placed with the arm touching what is built, a pallet "
                        f"or the vehicle ({why}): {names}")
