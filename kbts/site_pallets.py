"""Pallets and picks along a site plan's stops (:mod:`kbts.site` §5): for each stop, in build
order, the pallet every brick is picked from (a given one, a part-used one kept from the last
stop by rule :data:`kbts.pallet_reuse.RULE_PALLET_KEPT`, a full one swapped onto an emptied
one's spot, or a new one placed by :func:`kbts.pallet_place._place_pallet`), the slot taken (top
layer first, :mod:`kbts.stack`), the :class:`kbts.site_types.Station` and
:class:`kbts.site_types.Pick` records, and which pallets are on site around each stop (the
drive worlds of :mod:`kbts.site_build`). A pallet across the wall the stop builds (rule
``pallet-across-wall``, :mod:`kbts.transfer_clearance`) is picked from only for the bricks whose
free motions over the masonry then clear it, or rise over it where that pays (rule
``free-motion-rises-over-masonry``, :mod:`kbts.site_pallets_across`); the others take the next
pallet, or a new one. Site frame, [m], [rad]."""
from __future__ import annotations

import logging
from dataclasses import replace
from typing import Sequence

import numpy as np

from kbts.applicator_body import mount_clearance
from kbts.pallet_place import _place_pallet, arm_points
from kbts.pallet_reuse import ReuseDecision, reuse_failure
from kbts.reach import reach_matrix
from kbts.site_context import SiteContext
from kbts.site_pallets_across import AcrossPallets
from kbts.site_types import Pick, SiteError, Station
from kbts.site_world import built_walls, drivable, wall_occluders
from kbts.stack import PlacedPallet, StackState, slot_poses
from motion.progress import check_cancel, report
from motion.site_map import SiteMap, SiteObject, pallet_object

log = logging.getLogger(__name__)

# [m] the drives past a pallet keep this clearance (where their ends have it): more than the 2 mm
# the route planner's visibility path keeps (motion.route_legs.VIS_PAD); a gap the footprint fits
# to the ulp is no way to drive (the duplex's S23 -> S24 past P71 and P73, refused by the router)
DRIVE_CLEARANCE = 0.01


class SitePallets(AcrossPallets):
    """The pallets, picks and stations of one set of stops (``seq_stations``: candidate per
    stop; ``lay_sets``: the bricks each lays, build order; ``lintel_at``: stop -> lintels).
    :meth:`plan` fills ``pallets``, ``picks``, ``stations`` and the pallets' lives."""

    def __init__(self, ctx: SiteContext, seq_stations, lay_sets, lintel_at):
        self.ctx = ctx
        self.seq_stations, self.lay_sets, self.lintel_at = seq_stations, lay_sets, lintel_at
        self.st_poses = ctx.cands.poses[seq_stations]
        self.st_side = ctx.cands.side[seq_stations]
        given = ctx.given_pallets
        self.pallets: list[PlacedPallet] = list(given)
        self.stock = StackState({p.id: p for p in self.pallets})
        self.pallet_bricks: dict[str, list[str]] = {p.id: [] for p in self.pallets}
        # auto pallets live from the stop they are set for to the last stop that picks from them
        self.life: dict[str, list[int]] = {p.id: [0, len(self.st_poses) - 1] for p in given}
        self.slot_reach: dict[tuple[int, str], np.ndarray] = {}
        self.replaces: dict[str, str] = {}  # a pallet set on the spot of an emptied one
        self.replaced: set[str] = set()
        self.moved_from: dict[str, str] = {}  # a placement continuing a pallet taken away part-used
        self.reuse: list[ReuseDecision] = []  # part-used pallets kept for the next stop, or not (and why)
        self.reuse_seen: dict[tuple[int, str], ReuseDecision] = {}
        self.picks: list[Pick] = []
        self.stations: list[Station] = []
        self.first_visit: dict[int, str] = {}
        self.lintel_station: dict[str, str] = {}
        start = ctx.start
        self.stops = ([start] if start is not None else []) + list(self.st_poses)
        self.off = 1 if start is not None else 0  # stop k is stops[k + off]
        self.stop_of = np.full(ctx.n, len(lay_sets), np.int64)  # the stop that lays each brick
        for k, got in enumerate(lay_sets):
            self.stop_of[got] = k
        self.walls_before: dict[int, list] = {}  # stop k -> the walls as built before it (built_walls)
        self.walls_key: dict[int, tuple] = {}  # stop k -> those walls' geometry (world_key)
        self.at_stop: set[str] = set()  # set down and taken away while the vehicle stands at its stop
        self.arm_seen: dict[tuple[int, str], tuple] = {}  # (stop, brick type) -> the arm placing them
        self.across_fallback: list[tuple[str, str]] = []  # (brick, pallet across) taken for want of a free spot
        self.cleared: dict[str, int] = {}  # pallet id -> the stop during which the crew takes it away for room
        # rule free-motion-rises-over-masonry (kbts.site_pallets_across)
        self.across_saving: dict[str, float] = {}  # pallet across -> the transfers it saves per brick [s]
        self.across_mount: dict[str, str] = {}  # pallet across -> the applicator mount its spot was weighed with
        self.rise_seen: dict[tuple, float] = {}  # (stop, pallet, x, y, brick, slot, mount) -> the rise [s]
        self.rising: dict[int, tuple[int, str, float]] = {}  # brick -> (stop, pallet, its rise [s])

    # the world around the stops ---------------------------------------------------------
    def laid_before(self, k: int) -> np.ndarray:
        """(n,) bool: laid before stop k (one (n,) array at a time, not one per stop)."""
        return self.stop_of < k

    def _walls(self, k: int) -> list:
        """The walls as built before stop k (built_walls), worked out once per stop."""
        if k not in self.walls_before:
            self.walls_before[k] = built_walls(self.ctx.plan, self.ctx.layout, self.laid_before(k))
            self.walls_key[k] = tuple((o.id, o.polygon.tobytes(), o.height) for o in self.walls_before[k])
        return self.walls_before[k]

    def world_before(self, k: int, extra: Sequence[SiteObject]) -> SiteMap:
        """``world_at(laid_before(k), extra)``, the stop's built walls worked out once."""
        return self.ctx.world_with(self._walls(k), extra)

    def world_key(self, k: int, pallets: Sequence[PlacedPallet]) -> tuple:
        """What ``world_before(k, objs(pallets))`` is made of, in order (the walls as built
        before stop k, then the auto pallets' footprints; not the pallets' ids, which no
        answer about the world depends on): equal keys, equal worlds."""
        self._walls(k)
        return self.walls_key[k], tuple((p.x, p.y, p.yaw, p.type.length, p.type.width) for p in pallets
                                        if p not in self.ctx.given_pallets)

    def alive(self, k: int, all_: bool = False) -> list[PlacedPallet]:
        """Pallets on site around stop k (for driving: without those set down at the stop; with
        ``all_``, for the spots and the laser at the stop, without those taken away during it
        to make room, :meth:`clear_dead`)."""
        return [p for p in self.pallets if self.life[p.id][0] <= k <= self.life[p.id][1]
                and (all_ or p.id not in self.at_stop) and not (all_ and self.cleared.get(p.id, k + 1) <= k)]

    def localises_with(self, k: int, cand: PlacedPallet) -> bool:
        """False when stop k localises on arrival (walls built before it, the pallets on site
        then) but no longer with ``cand``'s full stack in the laser's way: a pallet must not
        hide a reflector the stop needs (the program's check, :func:`kbts.program._occluders_at`,
        counts the pallets; the stops were chosen without them)."""
        loc = self.ctx.loc
        if loc is None:
            return True
        from kbts.stack import full_stack_height
        from motion.localization import Occluder

        def stack(p):
            return Occluder(p.id, np.asarray(p.footprint(), float),
                            p.z + full_stack_height(p.type, self.ctx.brick_h.get(p.brick, 0.065)))

        # (with those the crew takes away during the stop, clear_dead: the program counts every
        # pallet whose life covers the stop, and the vehicle arrives with them there)
        here = self.alive(k, True) + [p for p in self.pallets if self.cleared.get(p.id) == k]
        occ = wall_occluders(self.ctx.plan, self.ctx.layout, self.laid_before(k)) + [stack(p) for p in here]
        pose = np.asarray(self.st_poses[k], float)[None]
        if not loc.admissible(pose, occ)[0]:
            return True  # (it does not localise anyway: the program warns)
        return bool(loc.admissible(pose, occ + [stack(cand)])[0])

    def objs(self, ps) -> list[SiteObject]:
        """The site objects of the auto pallets ``ps`` (given pallets are in the fixed world)."""
        return [pallet_object(p.id, p.x, p.y, p.yaw, p.type.length, p.type.width) for p in ps
                if p not in self.ctx.given_pallets]

    def reachable_slots(self, k: int, p: PlacedPallet) -> np.ndarray:
        """(capacity,) bool: the slots of pallet p the arm reaches from stop k."""
        key = (k, p.id)
        if key not in self.slot_reach:
            # a function of the stop's pose and the pallet's: kept across the plans the
            # collision repair rebuilds
            gkey = (np.asarray(self.st_poses[k], float).tobytes(), p.type.id, p.brick, p.x, p.y, p.yaw)
            memo = self.ctx.memo.setdefault("slot_reach", {})
            if gkey not in memo:
                slots = slot_poses(p, self.ctx.brick_h[p.brick], np.arange(p.capacity))
                arm, platform = self.ctx.robot.arm, self.ctx.robot.platform
                memo[gkey] = reach_matrix(arm, platform, self.st_poses[k:k + 1], slots)[0]
            self.slot_reach[key] = memo[gkey]
        return self.slot_reach[key]

    def drive_ok(self, k_from: int, k_to: int, extra: list[PlacedPallet]) -> bool:
        """Can the vehicle drive stop k_from -> k_to (k_from -1: the start) with the pallets
        alive then, plus ``extra``?"""
        if k_from < 0 and self.ctx.start is None:
            return True
        a, c = self.stops[k_from + self.off], self.stops[k_to + self.off]
        present = {p.id: p for p in self.alive(max(k_from, 0)) + self.alive(k_to) + extra}
        # the same drive in the same world is asked again in the plans the collision repair
        # rebuilds (and for each pallet weighed at a stop): answered once
        key = (np.asarray(a, float).tobytes(), np.asarray(c, float).tobytes(), self.world_key(k_to, list(present.values())))
        memo = self.ctx.memo.setdefault("drive", {})
        if key not in memo:
            memo[key] = drivable(self.world_before(k_to, self.objs(present.values())), a, c, self.ctx.ref,
                                 DRIVE_CLEARANCE)
        return memo[key]

    # choosing the pallet of each pick -----------------------------------------------------
    def continue_leftover(self, p: PlacedPallet, k: int) -> None:
        """The crew brings what is left on a pallet taken away earlier rather than a full one."""
        for q in self.pallets:
            if (q is not p and q.brick == p.brick and q not in self.ctx.given_pallets and self.life[q.id][1] < k
                    and q.type.id == p.type.id and 0 < self.stock.remaining(q.id) < q.capacity):
                self.stock.transfer(q.id, p.id)
                self.moved_from[p.id] = q.id
                return

    def work_of(self, k: int, t: str) -> np.ndarray:
        """(N, 4) site-frame poses of the bricks of type t stop k lays."""
        b = self.ctx.layout.bricks
        return self.ctx.poses[[i for i in self.lay_sets[k] if str(b.brick[i]) == t]]

    def arm_at(self, k: int, t: str) -> tuple:
        """Where the arm is placing stop k's bricks of type t (kbts.pallet_place.arm_points),
        worked out once for every pallet weighed there."""
        if (k, t) not in self.arm_seen:
            # the same stop laying the same bricks in the plans the collision repair rebuilds:
            # worked out once per plan_site_work
            work = self.work_of(k, t)
            key = (np.asarray(self.st_poses[k], float).tobytes(), work.tobytes(), work.shape)
            memo = self.ctx.memo.setdefault("arm", {})
            if key not in memo:
                robot = self.ctx.robot
                memo[key] = arm_points(robot.arm, robot.platform, self.st_poses[k], work)
            self.arm_seen[(k, t)] = memo[key]
        return self.arm_seen[(k, t)]

    def keep_for(self, p: PlacedPallet, k: int, across_why: str | None = None) -> bool:
        """Rule RULE_PALLET_KEPT (kbts.pallet_reuse): pallet p, set for stop k - 1, stays for
        stop k only when it passes there the checks of a new pallet; decided once per stop.
        Its slots: the next one in reach (each pick is checked so, a new pallet follows when
        a slot further down is not). ``across_why``: why the stop's first brick of its type
        may not be picked from it across the wall (:meth:`across_clear`), the last check."""
        key = (k, p.id)
        if key not in self.reuse_seen:
            ctx = self.ctx
            why = reuse_failure(p, self.st_poses[k], ctx.footprint, self.alive(k, True), ctx.robot.arm,
                                ctx.robot.platform, self.work_of(k, p.brick), ctx.brick_h[p.brick],
                                lambda: bool(self.reachable_slots(k, p)[self.stock.peek(p.id)]),
                                lambda: k + 1 >= len(self.st_poses) or self.drive_ok(k, k + 1, [p]),
                                lambda: self.arm_at(k, p.brick))
            if why is None and across_why is not None:
                why = f"across the wall: {across_why}"
            self.reuse_seen[key] = ReuseDecision(p.id, f"S{k + 1}", why is None, why, p.brick)
            self.reuse.append(self.reuse_seen[key])
        return self.reuse_seen[key].kept

    def keep_candidate(self, p: PlacedPallet, k: int) -> bool:
        """Pallet p, an auto pallet set for stop k - 1 and on site to its end, may be kept for
        stop k (:meth:`keep_for` decides)."""
        return (self.life[p.id][1] == k - 1 and p not in self.ctx.given_pallets and p.id not in self.at_stop
                and p.id not in self.cleared)

    def _add(self, p: PlacedPallet, k: int) -> None:
        self.pallets.append(p)
        self.life[p.id] = [k, k]
        self.stock.pallets[p.id] = p
        self.pallet_bricks[p.id] = []

    def _place_key(self, k: int, t: str, work: np.ndarray) -> tuple:
        """Everything :func:`kbts.pallet_place._place_pallet` at stop k for brick type t reads
        besides the plan's constants: the stop's pose and side, its neighbours' poses (the
        drives in and out), the walls as built before it and the next, the pallets on site
        around the stops k - 1, k, k + 1 (all of them, and those the vehicle drives among),
        the new pallet's number and the bricks it serves."""
        def state(ps):
            return tuple((p.id, p.type.id, p.brick, p.x, p.y, p.yaw, p.rule, p.note) for p in ps)

        n = len(self.st_poses)
        around = [np.asarray(self.stops[j + self.off], float).tobytes() if 0 <= j + self.off < len(self.stops)
                  and j < n else None for j in (k - 1, k, k + 1)]
        walls = [self.world_key(j, [])[0] if j < n else None for j in (k, k + 1)]
        return (t, tuple(around), float(self.st_side[k]), tuple(walls), state(self.alive(k, True)),
                state(self.alive(max(k - 1, 0))), state(self.alive(k)), state(self.alive(k + 1)),
                len(self.pallets) + 1, np.asarray(work, float).tobytes(), np.shape(work))

    def pallet_for(self, k: int, t: str, i: int | None = None) -> PlacedPallet:
        """The pallet stop k picks its next brick of type t (brick i, when given) from."""
        from kbts.transfer_clearance import RULE_ACROSS

        ctx, given_pallets, life, stock = self.ctx, self.ctx.given_pallets, self.life, self.stock
        skipped: list[PlacedPallet] = []  # pallets across the wall this brick's transfers would not clear
        strict = ctx.memo.get("across_strict", True)  # False: kbts.site's fallback, the check not applied
        for p in self.pallets:
            # a pallet taken away before the last stop is never picked from again (cheapest test first)
            if p.brick != t or life[p.id][1] < k - 1 or stock.remaining(p.id) <= 0:
                continue
            why = (self.across_clear(k, p, i, stock.peek(p.id), saving=self.saving_at(k, p))
                   if p.rule == RULE_ACROSS and i is not None and strict else None)
            if why is not None:
                if life[p.id][1] >= k and self.reachable_slots(k, p)[stock.peek(p.id)]:
                    skipped.append(p)  # (on site at this stop: the fallback when no other spot is free)
                elif self.keep_candidate(p, k):  # (set for the stop before: the decision is listed)
                    self.keep_for(p, k, across_why=why)
                continue  # across the wall: this brick's transfers would not clear the masonry
            if life[p.id][1] >= k:
                if self.reachable_slots(k, p)[stock.peek(p.id)]:
                    return p
                continue
            if self.keep_candidate(p, k) and self.keep_for(p, k):
                life[p.id][1] = k
                return p
        st_poses = self.st_poses
        if ctx.given:
            raise SiteError(f"station at ({st_poses[k][0]:.2f}, {st_poses[k][1]:.2f}) m needs brick {t} but no "
                            f"given pallet of it with bricks left is within reach", code="pallets_exhausted",
                            path="pallets")

        # an emptied pallet at this stop is swapped for a full one on the same spot
        for p in reversed(self.pallets):
            if (p.brick == t and life[p.id][1] == k and stock.remaining(p.id) == 0 and p not in given_pallets
                    and p.id not in self.replaced):
                q = PlacedPallet(f"P{len(self.pallets) + 1}", p.type, t, p.x, p.y, p.yaw, p.rule, p.note, p.z)
                if p.rule == RULE_ACROSS and i is not None and self.across_clear(
                        k, q, i, 0, mount=self.across_mount.get(p.id), saving=self.across_saving.get(p.id)) is not None:
                    continue  # (not on a spot across the wall whose transfers no longer clear)
                self.replaced.add(p.id)
                if not self.reachable_slots(k, q).all():
                    continue
                self._add(q, k)
                self.replaces[q.id] = p.id
                if p.id in self.across_saving:  # (the same spot: the same saving)
                    self.across_saving[q.id], self.across_mount[q.id] = self.across_saving[p.id], self.across_mount[p.id]
                if p.id in self.at_stop:
                    self.at_stop.add(q.id)
                self.continue_leftover(q, k)
                return q

        def drivable_with(cand: PlacedPallet) -> bool:
            return self.drive_ok(k - 1, k, [cand]) and (k + 1 >= len(st_poses) or self.drive_ok(k, k + 1, [cand]))

        robot, catalog = ctx.robot, ctx.catalog
        work = self.work_of(k, t)  # weighs the spots (issue 18), over the mounts clear of the masonry
        # the spot is a function of what this key holds (the stop and its neighbours, the
        # walls then, the pallets on site then, the bricks it lays): the plans the collision
        # repair rebuilds ask mostly the same, answered once per plan_site_work
        across = self.across_for(k, t, i) if i is not None and not ctx.given else None
        nxt = self.next_work(k, t) if i is not None and not ctx.given and len(work) else None
        memo = ctx.memo.setdefault("place_pallet", {})

        def place():
            key = self._place_key(k, t, work) + ((None,) if across is None else (int(i), self.world_key(k, [])[0]))
            key += (None,) if nxt is None else (nxt[0], nxt[1], nxt[2].tobytes())
            if key not in memo:
                clear = mount_clearance(ctx.layout, ctx.plan, robot, st_poses[k], catalog.brick(t).length, ctx.brick_h[t])
                held = next((self.across_mount[p.id] for p in self.pallets if p.id in self.across_mount
                             and self.life[p.id][0] == k and self.across_mount[p.id] is not None
                             and clear(self.across_mount[p.id])), None)
                if held is not None:  # the stop's pallet across weighed its mount: the program clamps on it
                    # (it picks most of the stop's bricks), so the stop's next pallet is placed for it too
                    clear = (lambda m: (lambda name: name == m))(held)
                got = _place_pallet(k, t, catalog, st_poses, self.st_side, ctx.footprint, ctx.base_map,
                                    self.alive(k, True), robot.arm, robot.platform, ctx.brick_h[t],
                                    len(self.pallets) + 1, drivable_with, work=work, robot=robot,
                                    mount_clear=clear, arm_at=self.arm_at(k, t) if len(work) else None,
                                    in_sight=lambda cand: self.localises_with(k, cand), across=across,
                                    after=None if nxt is None else self.next_weigh(k, t, nxt))
                memo[key] = (got, None if across is None else dict(across.chosen))
            got, chosen = memo[key]
            if across is not None:
                across.chosen = dict(chosen)
            return got

        try:
            try:
                got = place()
            except SiteError as exc:
                # no free spot: the crew first takes away the pallets on site that this stop can no
                # longer pick from (emptied, or the next slot out of the arm's reach), and the spot
                # is looked for again (duplex Level 2, a small room: two block pallets, one dead)
                if exc.code != "no_pallet_spot" or not self.clear_dead(k):
                    raise
                got = place()
        except SiteError as exc:
            if exc.code != "no_pallet_spot":
                raise
            if not skipped:
                raise self._no_spot(k, t, exc) from None
            # no free spot left for another pallet: the brick is picked from the pallet across
            # after all, and the plan's exact check (kbts.transfer_clearance) names it if its
            # free motion touches the masonry (before the rule every such pick went unchecked)
            p = skipped[0]
            self.across_fallback.append((str(ctx.layout.bricks.id[i]), p.id))
            log.info("stop %d: brick %s picked across the wall from %s for want of a spot (%s)", k,
                     ctx.layout.bricks.id[i], p.id, exc.message)
            return p
        p, stays = got
        self.took_across(across, p)
        self._add(p, k)
        if not stays:
            self.at_stop.add(p.id)
        self.continue_leftover(p, k)
        return p

    def next_work(self, k: int, t: str) -> tuple[int, int, np.ndarray] | None:
        """Rule pallet-spot-serves-next-stop (kbts.pallet_next): (the bricks of type t stop k
        has still to lay; the first slot the next stop would take from a new pallet of type t set
        now: those bricks past its first slot, which is below the top when the crew moves a
        part-used pallet's bricks onto it (:meth:`continue_leftover`); the (m, 4) poses of the next stop's
        bricks of type t the pallet would have left for, build order), or None when there is no
        next stop or none left for it."""
        from kbts.pallet_place import _pallet_type_for

        if k + 1 >= len(self.st_poses):
            return None
        b = self.ctx.layout.bricks
        done = {pk.brick_index for pk in self.picks}
        here = sum(1 for j in self.lay_sets[k] if str(b.brick[j]) == t and int(j) not in done)
        pt = _pallet_type_for(self.ctx.catalog, t)
        cap = pt.rows * pt.columns * pt.layers
        start = cap - self.leftover(k, t, pt.id, cap)
        nxt = self.work_of(k + 1, t)[:max(cap - start - here, 0)]
        return (here, start + here, nxt) if here > 0 and len(nxt) else None

    def leftover(self, k: int, t: str, type_id: str, cap: int) -> int:
        """The bricks a new pallet of type t (pallet type ``type_id``, ``cap`` slots) set at stop
        k starts with: what :meth:`continue_leftover` would move onto it, else ``cap``."""
        for q in self.pallets:
            if (q.brick == t and q not in self.ctx.given_pallets and self.life[q.id][1] < k
                    and q.type.id == type_id and 0 < self.stock.remaining(q.id) < q.capacity):
                return self.stock.remaining(q.id)
        return cap

    def next_weigh(self, k: int, t: str, nxt: tuple[int, int, np.ndarray]):
        """The ``after`` of kbts.pallet_place._place_pallet at stop k for brick type t
        (kbts.pallet_next.next_stop_weigh) for :meth:`next_work`'s ``nxt``."""
        from kbts.pallet_next import next_stop_weigh

        ctx = self.ctx
        return next_stop_weigh(k, self.st_poses, ctx.footprint, ctx.robot, ctx.brick_h[t], nxt[2], nxt[0], nxt[1],
                               self.arm_at(k + 1, t))

    def clear_dead(self, k: int) -> bool:
        """The crew takes away, during stop k, the auto pallets on site then that the stop no
        longer picks from (emptied, their next slot out of the arm's reach from stop k, or no
        brick of theirs left for the stop to lay): their spots are free for the next pallet
        (:meth:`alive` with ``all_``), they leave before the vehicle does (``at_stop``: not in
        the drive out) and are never kept for a later stop (what is left on one comes back on
        the next new pallet of its brick, :meth:`continue_leftover`). True when one was taken
        away."""
        b = self.ctx.layout.bricks
        done = {pk.brick_index for pk in self.picks}
        needed = {str(b.brick[j]) for j in self.lay_sets[k] if int(j) not in done}  # (the brick in hand included)
        dead = [p for p in self.alive(k, True) if p not in self.ctx.given_pallets and p.id not in self.cleared
                and (p.brick not in needed or self.stock.remaining(p.id) <= 0
                     or not self.reachable_slots(k, p)[self.stock.peek(p.id)])]
        for p in dead:
            self.cleared[p.id] = k
            self.at_stop.add(p.id)
            self.life[p.id][1] = k
        if dead:
            log.info("stop %d: pallet(s) %s taken away to make room", k, ", ".join(p.id for p in dead))
        return bool(dead)

    def _no_spot(self, k: int, t: str, exc: SiteError) -> SiteError:
        """The refusal for want of a spot at stop k for brick type t, carrying the bricks of that
        type the stop has still to lay (``bricks``: layout indices): site option
        ``unreachable: "crew"`` (:mod:`kbts.site`) leaves them and what rests on them to the crew."""
        b = self.ctx.layout.bricks
        done = {pk.brick_index for pk in self.picks}
        left = [int(j) for j in self.lay_sets[k] if str(b.brick[j]) == t and int(j) not in done]
        err = SiteError(exc.message + f" (stop S{k + 1}, {len(left)} brick(s) of it left to lay there; site option "
                        "unreachable=crew leaves them to the crew)", code="no_pallet_spot", path=exc.path)
        err.bricks = np.asarray(left, int)
        err.candidate = int(self.seq_stations[k])  # (kbts.site.forbid_spotless: the stop's candidate)
        return err

    # the stops in order ------------------------------------------------------------------
    def plan(self, warnings: list[str]) -> None:
        """Every stop's picks and its :class:`Station`, in order; warnings for revisits and
        pallets that end with bricks left."""
        ctx = self.ctx
        b, layout = ctx.layout.bricks, ctx.layout
        st_poses = self.st_poses
        slot_table: dict[str, np.ndarray] = {}  # pallet id -> (capacity, 4) its slots' pick poses
        for k, (cidx, got) in enumerate(zip(self.seq_stations, self.lay_sets)):
            check_cancel(ctx.cancel, "site planning")
            report(ctx.progress, "site: pallets", k, len(st_poses))
            sid = f"S{k + 1}"
            used: list[str] = []
            for i in got:  # in build order
                t = str(b.brick[i])
                p = self.pallet_for(k, t, int(i))
                for j, d in enumerate(self.reuse):  # a pallet not kept: what the stop picks from instead
                    if d.station == sid and not d.kept and d.brick == t and d.instead is None:
                        self.reuse[j] = replace(d, instead=p.id)
                slot = self.stock.take(p.id)
                self.note_pick(k, p, int(i), int(slot))
                if p.id not in slot_table:  # every slot's pose of the pallet, once
                    slot_table[p.id] = slot_poses(p, ctx.brick_h[t], np.arange(p.capacity))
                pose = slot_table[p.id][slot]
                if p.id not in used:
                    used.append(p.id)
                self.pallet_bricks[p.id].append(str(b.id[i]))
                self.picks.append(Pick(int(i), str(b.id[i]), sid, p.id, int(slot), tuple(float(v) for v in pose)))
            lints = tuple(layout.lintels[li].id for li in self.lintel_at.get(k, []))
            for lid in lints:
                self.lintel_station[lid] = sid
            self.stations.append(Station(sid, float(st_poses[k][0]), float(st_poses[k][1]), float(st_poses[k][2]),
                                         tuple(str(b.id[i]) for i in got), tuple(used), lints,
                                         self.first_visit.get(int(cidx))))
            self.first_visit.setdefault(int(cidx), sid)
        if any(s_.revisit_of for s_ in self.stations):
            warnings.append(f"{sum(1 for s_ in self.stations if s_.revisit_of)} station(s) revisited to keep the "
                            "build order")
        left = {p.id: self.stock.remaining(p.id) for p in self.pallets
                if self.stock.remaining(p.id) and p not in ctx.given_pallets}
        if left:
            warnings.append(f"{len(left)} pallet(s) end with bricks left ({sum(left.values())} bricks)")
        if self.cleared:
            warnings.append(f"{len(self.cleared)} pallet(s) taken away during their stop to make room for the next "
                            "(no free spot else; what is left on them comes back on the next pallet of their brick): "
                            + ", ".join(f"{pid} at S{k + 1}" for pid, k in self.cleared.items()))
        if self.across_fallback:
            warnings.append(f"{len(self.across_fallback)} brick(s) picked from a pallet across the wall although the "
                            "planner's check (rule pallet-across-wall) did not clear their transfers: no free spot "
                            "for another pallet at their stop (the exact check, arm_collision.transfers_colliding, "
                            "samples them)")
