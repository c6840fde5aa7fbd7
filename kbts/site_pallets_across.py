"""Pallets across the wall a stop builds (rule ``pallet-across-wall``, :mod:`kbts.transfer_clearance`)
and the rule :data:`RULE_RISE` (``free-motion-rises-over-masonry``, issue 18): the part of
:class:`kbts.site_pallets.SitePallets` that decides which bricks a pallet across the wall serves.

A brick picked from a pallet across the wall has its return and its transfers over the masonry
built by then. Where they clear it at the clearance band's height
(:func:`kbts.transfer_clearance.crossing_clear`, cheap and conservative) the pallet serves it as
before. Where they do not (the courses above the mortar pass: the garden's S2 courses 9-12), the
clearing motion (:mod:`motion.blend_clear`: the lift rises over the masonry while the swing runs,
phase-synchronised) keeps them clear at a cost in time: rule :data:`RULE_RISE` lets the pallet
serve the brick where that rise *pays*, that is where the rise's estimated extra time is less
than what the pallet across saves on the transfers against the best spot on the vehicle's side
(both estimated when the pallet is placed, :func:`kbts.pallet_place._place_pallet`). The rise's
time is the motion layer's clearing estimate (:func:`motion.cycle_estimate.clearing_extras`,
rest-to-rest legs kept above the masonry), the one the site schedule times the cycles with
(:mod:`kbts.site_schedule`): one estimate in the pallet choice, the schedule and so the stop
choice (:mod:`kbts.station_time` compares the scheduled robot time of whole plans). The across
spot's own cost in the spot ranking includes the mean rise of the stop's bricks it would serve.
Where the lift cannot rise high enough (its range) the brick takes a pallet on the vehicle's side.
The plan's exact check (``check_transfers``) samples the cycles as the simulation builds them.

Measured (session 14, this 2-core machine loaded; ``wallbuilder simulate data/walls/garden-wall.json``):
S2's pallet across serves 135 of its 156 bricks (88 before: courses 1-8), 47 of them rising
(estimated 0.084 s each on average, the pallet saving 0.56 s a brick); its top course and part
of course 11 (20 bricks) are refused (their rise estimated 0.7-1.1 s). 245 -> 249 bricks/h whole
run (252 -> 256 cycles), cycle mean 14.30 -> 14.05 s, p95 17.02 -> 16.34 s, bound 13.48 -> 13.23 s
(ratio 1.061), arm max 0.034 mm, placement p95 0.41 mm, path 0.253 mm, 0 contacts. The estimate
is pessimistic there: ``benchmarks/bench_across_lift.py`` builds those 20 cycles from the pallet
across, 1.69 s a cycle shorter in simulation (16.17 -> 14.48 s). Tried and reverted: each brick's
own saving against the best side spot when the pallet was placed (that brick's transfers alone):
247/h, cycle 14.14 s (it refuses bricks far along the wall from the pallet across). Planning CPU
(``run_plan``, loaded): angled 5.9 -> 6.6 s (its 88 picks across checked, 74 before), garden
5.3 -> 5.1 s, house 131.2 -> 131.0 s.

Session 15: the rise's estimate times the lift as :mod:`motion.blend_phase` moves it
(:func:`motion.cycle_estimate.clearing_time`; it was ~1.8x the built motion's extra on the top
courses: 1.06 s against 0.60 s for course 12 at slot 135). S2's pallet across now serves 155 of
its 156 bricks, 67 rising (estimated 0.052 s each on average); simulate 256/249 -> 259/252
bricks/h, cycle mean 14.05 -> 13.90 s, p95 16.34 -> 15.82 s, bound 13.23 -> 13.09 s.

Site frame, [m], [rad], [s]."""
from __future__ import annotations

import logging
import math
from dataclasses import dataclass, field, replace

import numpy as np

from kbts.stack import PlacedPallet, slot_poses

log = logging.getLogger(__name__)

RULE_RISE = "free-motion-rises-over-masonry"
PLACE_NEIGHBOURHOOD = 0.35  # [m] the place's course within this of it: the band's to keep clear (the across check's return)
RISE_SAMPLE = 12  # bricks of a stop whose rise is estimated for an across spot's rank (evenly spread)


@dataclass
class AcrossSpots:
    """Rule RULE_ACROSS at a stop for :func:`kbts.pallet_place._place_pallet`: ``spots`` (x, y, yaw)
    site frame across the wall; ``ok(cand, mount, saving)`` None where the spot may be taken
    (else why not; ``saving`` [s] the transfers per brick it saves against the best spot on the
    vehicle's side); ``crosses(cand)`` True for a spot across a wall from the arm; ``extra(cand,
    mount)`` the mean rise [s] per brick of the stop's bricks it would serve (rule RULE_RISE; None:
    no rise weighed); ``chosen``: filled with (pallet id, saving [s], mount) of the spot taken."""

    spots: list
    ok: object
    crosses: object
    extra: object = None
    chosen: dict = field(default_factory=dict)

    def __getitem__(self, j):  # (spots, ok, crosses) as the triple it was
        return (self.spots, self.ok, self.crosses)[j]


class AcrossPallets:
    """Mixin of :class:`kbts.site_pallets.SitePallets`: pallets across the wall and the rise."""

    # set by SitePallets.__init__: across_saving (pallet id -> [s]), across_mount (pallet id -> mount),
    # rise_seen ((stop, pallet, x, y, brick, slot) -> [s]), rising (brick index -> (stop, pallet, [s]))

    def across_rule_of(self, i: int):
        """Rule RULE_ACROSS for brick i (its brick type, its wall's mortar, the rules' clearance
        band), None when the catalogue has none; once per (brick, mortar)."""
        from kbts.transfer_clearance import across_rule

        ctx = self.ctx
        b = ctx.layout.bricks
        memo = ctx.memo.setdefault("across_rule", {})
        mortar = {w.id: w.mortar for w in ctx.plan.walls}[str(b.wall[i])]
        key = (str(b.brick[i]), mortar)
        if key not in memo:
            try:
                band = self._params(i).band
                memo[key] = across_rule(ctx.catalog, key[0], mortar, band)
            except Exception as exc:  # no technology rules for the brick: no pallet across (the program names it)
                log.debug("no rule %s for brick %s: %s", "pallet-across-wall", b.id[i], exc)
                memo[key] = None
        return memo[key]

    def _params(self, i: int):
        """Brick i's cycle parameters (:class:`kbts.program.ParameterSets`, once per plan)."""
        from kbts.program import ParameterSets

        ctx = self.ctx
        if "parameter_sets" not in ctx.memo:
            ctx.memo["parameter_sets"] = ParameterSets(ctx.catalog, ctx.plan, ctx.layout)
        return ctx.memo["parameter_sets"](i).cycle

    def built_for(self, k: int, i: int) -> np.ndarray:
        """(n,) bool: the masonry standing when stop k lays brick i, as the across check weighs it:
        what was built before the stop, and the stop's bricks laid before i in build order or in
        i's course or below (the program may reorder a course)."""
        got = self.laid_before(k).copy()
        own = np.asarray(self.lay_sets[k], np.int64)
        pos = int(np.flatnonzero(own == i)[0]) if (own == i).any() else len(own)
        got[own[:pos]] = True
        z = self.ctx.layout.bricks.z
        got[own[np.asarray(z[own], float) <= float(z[i]) + 1e-3]] = True
        got[i] = False
        return got

    def _boxes(self):
        from kbts.transfer_clearance import brick_boxes

        ctx = self.ctx
        if "brick_boxes" not in ctx.memo:
            ctx.memo["brick_boxes"] = brick_boxes(ctx.plan, ctx.layout)
        return ctx.memo["brick_boxes"]

    def crossing_why(self, k: int, p: PlacedPallet, i: int, slot: int) -> str | None:
        """None when brick i, picked by stop k from slot ``slot`` of pallet p across the wall,
        has its return and its transfers to every mortar applicator mount clear of the masonry
        then at the band's height (:func:`kbts.transfer_clearance.crossing_clear`); else why not."""
        from kbts.reach import arm_base_pose
        from kbts.transfer_clearance import BAND_TOL, crossing_clear

        ctx = self.ctx
        rule = self.across_rule_of(i)
        if rule is None:
            return "no rule pallet-across-wall"
        b = ctx.layout.bricks
        boxes = self._boxes()
        base = arm_base_pose(ctx.robot.platform, np.asarray(self.st_poses[k], float)[None])[0]
        pick = slot_poses(p, ctx.brick_h[p.brick], np.array([slot]))[0]
        h = float(b.height[i])
        hd = 0.5 * float(np.hypot(b.along[i], b.across[i]))
        grow = hd + rule.clearance + 0.05
        built = self.built_for(k, i)
        place = (float(b.x[i]), float(b.y[i]), float(b.z[i]))
        z_pick = float(pick[2]) + rule.band
        floor = min(place[2] + rule.band, z_pick) - BAND_TOL - h / 2 - rule.clearance
        # the return leaves the place up its band, which keeps the place's own course there clear
        # as for a pallet on the vehicle's side (the blend's semantics, motion.cycle_blend): weighed
        # here is the masonry higher than the place's brick, and the course's away from the place
        same = (np.abs(np.asarray(b.z, float) - place[2]) < 1e-3) & (np.hypot(np.asarray(b.x, float) - place[0],
                                                                              np.asarray(b.y, float) - place[1])
                                                                     < PLACE_NEIGHBOURHOOD)
        if not crossing_clear(base, place[:2], pick[:2], floor, boxes, built & ~same, grow):
            return "the return over the wall not clear of the masonry"
        app = ctx.robot.mortar_applicator
        cb, sb = np.cos(base[3]), np.sin(base[3])
        for name in app.mounts:
            mx, my, mz, _ = app.in_arm_frame(name, ctx.robot.platform.arm_base)
            m_site = (base[0] + cb * mx - sb * my, base[1] + sb * mx + cb * my)
            floor = min(z_pick, base[2] + mz) - BAND_TOL - h / 2 - rule.clearance
            if not crossing_clear(base, pick[:2], m_site, floor, boxes, built, grow):
                return "the transfer over the wall not clear of the masonry"
        return None

    def across_clear(self, k: int, p: PlacedPallet, i: int, slot: int, mount: str | None = None,
                     saving: float | None = None) -> str | None:
        """None when stop k may pick brick i from slot ``slot`` of pallet p across the wall: its
        free motions clear the masonry at the band's height (:meth:`crossing_why`), or rule
        :data:`RULE_RISE`: they rise over it (the clearing motion) and the rise's estimated time
        (:meth:`rise_extra`, with the applicator on ``mount``) is less than ``saving`` [s] (the
        transfers the pallet saves per brick; None: the pallet's own, recorded when it was placed,
        none for a pallet not placed across by the planner). Else why not."""
        why = self.crossing_why(k, p, i, slot)
        if why is None or why == "no rule pallet-across-wall":
            return why
        saving = self.across_saving.get(p.id) if saving is None else saving
        if saving is None:
            return why
        mount = self.across_mount.get(p.id) if mount is None else mount
        extra = self.rise_extra(k, p, i, slot, mount)
        if math.isnan(extra):  # (a pose of the cycle beyond the arm: no rise to weigh)
            return why + f" (slot {slot} or the place out of the arm's reach from this stop)"
        if not math.isfinite(extra):
            return why + " (the lift cannot rise over it: beyond its range)"
        if extra > saving:
            return why + f" (the rise over it, {extra:.2f} s, does not pay: the pallet across saves {saving:.2f} s)"
        return None

    def saving_at(self, k: int, p: PlacedPallet) -> float | None:
        """[s] what pallet p across the wall saves per brick on stop k's transfers (rule
        RULE_RISE weighs a rise against it): the saving recorded when it was placed (None: not
        placed across by the planner), at a later stop that keeps it too.

        Tried and reverted (session 16): at a later stop, its saving against the best spot on the
        vehicle's side from that stop (the spot search's estimates; p's from its next slot). On the
        garden's ``stops: "fastest"`` split (S2 2.75 m / S3 3.26 m, P2 set across for S2 and kept
        by S3) P2's saving falls from 2.35 s (S2's) to 0.28 s at S3, the rise rule sends S3's top
        courses to a new side pallet, the split no longer pays and the plan goes back to 2 stops:
        schedule 3396.2 -> 3480.0 s; simulated 265.9/257.2 -> 259.0/251.5 bricks/h, cycle 13.54 ->
        13.90 s (``benchmarks/bench_stop_designs.py --site-option stops=fastest --sim``). The
        estimate does not see what a second pallet at the stop costs in the schedule
        (kbts.pallet_next's docstring); ``stops: "fewest"`` was unchanged (3480.0 s)."""
        return self.across_saving.get(p.id)

    def rise_extra(self, k: int, p: PlacedPallet, i: int, slot: int, mount: str | None) -> float:
        """[s] the estimated extra time of brick i's free motions (return from its own place's
        band top, transfer to the mortar pass on ``mount`` (None: the default), transfer to the
        place) kept above the masonry standing then (:meth:`built_for`) when stop k picks it from
        slot ``slot`` of pallet p (:func:`motion.cycle_estimate.clearing_extras`, the schedule's
        estimate); nan where a pose (the slot, the place or its band's top) is out of the arm's
        reach, inf where the lift cannot rise high enough (its range)."""
        from kbts.collision_shapes import CLEARANCE
        from kbts.reach import arm_base_pose
        from motion.blend_clear import Masonry
        from motion.cycle_estimate import clearing_extras
        from motion.errors import MotionError, UnreachableError
        from motion.pickplace import tool_target

        key = (k, p.id, round(p.x, 4), round(p.y, 4), int(i), int(slot), mount)
        if key in self.rise_seen:
            return self.rise_seen[key]
        ctx = self.ctx
        arm, platform, app = ctx.robot.arm, ctx.robot.platform, ctx.robot.mortar_applicator
        b = ctx.layout.bricks
        rule = self.across_rule_of(i)
        params = self._params(i)
        params = replace(params, mortar_station=tuple(app.in_arm_frame(mount or app.default, platform.arm_base)))
        base = arm_base_pose(platform, np.asarray(self.st_poses[k], float)[None])[0]
        cb, sb = math.cos(base[3]), math.sin(base[3])

        def in_arm(pose, offset):
            x, y, z, yaw = tool_target(pose, offset)
            dx, dy = x - base[0], y - base[1]
            return arm.brick_tool_pose(cb * dx + sb * dy, -sb * dx + cb * dy, z - base[2], yaw - base[3])

        pick_T = in_arm(slot_poses(p, ctx.brick_h[p.brick], np.array([slot]))[0], params.pick_offset)
        place_T = in_arm((b.x[i], b.y[i], b.z[i], b.yaw[i]), params.place_offset)
        C, E, Y = self._boxes()
        built = self.built_for(k, i)
        T_inv = np.array([[cb, sb, 0.0, -(cb * base[0] + sb * base[1])], [-sb, cb, 0.0, sb * base[0] - cb * base[1]],
                          [0.0, 0.0, 1.0, -base[2]], [0.0, 0.0, 0.0, 1.0]])
        held = (float(b.along[i]), float(b.across[i]), float(b.height[i]))
        masonry = Masonry.in_frame(T_inv, float(base[3]), C[built], E[built] + CLEARANCE, Y[built], held,
                                   rule.clearance)
        top = place_T.copy()
        top[2, 3] += params.band
        try:
            start_q = arm.inverse(top)
            ex = clearing_extras(arm, pick_T[None], place_T[None], params, lambda j: masonry, start_q=start_q)
            # (clearing_extras: nan out of reach, inf beyond the lift's range)
            extra = float(sum(float(v[0]) for v in ex.values()))
        except UnreachableError:
            extra = math.nan
        except MotionError:
            extra = math.inf
        self.rise_seen[key] = extra
        return extra

    def rise_mean(self, k: int, t: str, cand: PlacedPallet, mount: str | None) -> float:
        """[s] the mean rise (:meth:`rise_extra`) per brick of type t stop k lays, were they all
        picked from ``cand`` across the wall (up to :data:`RISE_SAMPLE` of them evenly spread, each
        from the slot it would take; those clear at the band's height 0, those the lift cannot
        rise for left out: they take a pallet on the vehicle's side)."""
        b = self.ctx.layout.bricks
        own = [int(j) for j in self.lay_sets[k] if str(b.brick[j]) == t]
        if not own:
            return 0.0
        pick = np.unique(np.linspace(0, len(own) - 1, min(len(own), RISE_SAMPLE)).round().astype(int))
        vals = []
        for j in pick:
            slot = int(min(j, cand.capacity - 1))
            if self.crossing_why(k, cand, own[j], slot) is None:
                vals.append(0.0)
                continue
            e = self.rise_extra(k, cand, own[j], slot, mount)
            if math.isfinite(e):
                vals.append(e)
        return float(np.mean(vals)) if vals else 0.0

    def note_pick(self, k: int, p: PlacedPallet, i: int, slot: int) -> None:
        """Record brick i's pick (stop k, pallet p, slot) under rule RULE_RISE where its free
        motions rise over the masonry (:meth:`across_clear` let it so)."""
        from kbts.transfer_clearance import RULE_ACROSS

        if p.rule != RULE_ACROSS or p.id not in self.across_saving:
            return
        key = (k, p.id, round(p.x, 4), round(p.y, 4), int(i), int(slot), self.across_mount.get(p.id))
        if key in self.rise_seen and self.crossing_why(k, p, i, slot) is not None:
            self.rising[int(i)] = (k, p.id, self.rise_seen[key])

    def rise_record(self) -> dict:
        """site_summary.free_motion_rise: the rule, the bricks picked across the wall whose free
        motions rise over the masonry, their estimated extra time, the pallets' savings."""
        b = self.ctx.layout.bricks
        extras = [e for _, _, e in self.rising.values()]
        return {"rule": RULE_RISE, "bricks": len(self.rising),
                "estimated_extra_s": round(float(sum(extras)), 3),
                "mean_extra_s": round(float(np.mean(extras)), 3) if extras else 0.0,
                "pallets": {pid: {"saving_s_per_brick": round(float(s), 3) if math.isfinite(s) else None,
                                  "mount": self.across_mount.get(pid),
                                  "bricks_rising": sum(1 for _, q, _ in self.rising.values() if q == pid)}
                            for pid, s in self.across_saving.items()},
                "first_bricks": [str(b.id[i]) for i in sorted(self.rising)[:5]]}

    def standing_by(self, k: int) -> dict[str, float]:
        """Wall id -> the top [m] of its masonry laid before or at stop k (walls with none left out)."""
        memo = self.__dict__.setdefault("_standing", {})
        if k not in memo:
            b = self.ctx.layout.bricks
            up = np.flatnonzero(self.stop_of <= k)
            top: dict[str, float] = {}
            for w, z, h in zip(np.asarray(b.wall)[up], np.asarray(b.z, float)[up], np.asarray(b.height, float)[up]):
                top[str(w)] = max(top.get(str(w), -np.inf), float(z + h / 2))
            memo[k] = top
        return memo[k]

    def across_for(self, k: int, t: str, i: int) -> AcrossSpots:
        """The :class:`AcrossSpots` of rule RULE_ACROSS for the new pallet of brick type t that
        stop k needs for brick i (:func:`kbts.pallet_place._place_pallet`'s ``across``):
        ``crosses`` tells a spot across a wall from the arm (its deck's centre reached over the
        footprint of a wall with masonry standing by the end of the stop, :meth:`standing_by`),
        ``ok`` None where such a spot may be taken (that masonry no higher than the rule allows,
        brick i's free motions clear, or rise where that pays: :meth:`across_clear`), else why
        not; ``extra`` the mean rise of the stop's bricks (:meth:`rise_mean`); without the rule
        no spots, and every spot across a wall refused."""
        import shapely

        from kbts.pallet_place import _pallet_type_for, across_spots
        from kbts.reach import arm_base_pose
        from kbts.site_world import WALL_MARGIN, wall_footprint
        from kbts.transfer_clearance import RULE_ACROSS

        ctx = self.ctx
        base = arm_base_pose(ctx.robot.platform, np.asarray(self.st_poses[k], float)[None])[0]
        if "wall_polys" not in ctx.memo:
            ctx.memo["wall_polys"] = {w.id: shapely.Polygon(wall_footprint(w, 0.0).polygon) for w in ctx.plan.walls}
        polys = ctx.memo["wall_polys"]
        standing = self.standing_by(k)

        def over(cand) -> list[float]:
            # the heights the walls between the arm and the deck's centre reach by the end of the stop
            line = shapely.LineString([(base[0], base[1]), (cand.x, cand.y)])
            return [top for wid, top in standing.items() if line.intersects(polys[wid])]

        def crosses(cand) -> bool:
            return bool(over(cand))

        rule = self.across_rule_of(i)
        if rule is None:
            return AcrossSpots([], (lambda cand, mount=None, saving=None: "no rule pallet-across-wall"), crosses)
        if any(p.rule == RULE_ACROSS and p.brick == t and self.life[p.id][0] == k for p in self.pallets):
            # one pallet across a stop and brick type: the bricks its transfers do not clear take a
            # pallet on the vehicle's side (a new full pallet across for each would crowd the site)
            return AcrossSpots([], (lambda cand, mount=None, saving=None: "a pallet across the wall at this stop "
                                    "already"), crosses)
        b = ctx.layout.bricks
        walls = [w for w in ctx.plan.walls if w.id == str(b.wall[i])]
        spots = across_spots(_pallet_type_for(ctx.catalog, t), walls, base[:2], WALL_MARGIN, rule.max_wall_height)
        strict = ctx.memo.get("across_strict", True)

        def ok(cand, mount=None, saving=None):
            if not strict:
                return None  # (kbts.site's fallback: as before the rule, unchecked; the exact check samples it)
            if max(over(cand)) > rule.max_wall_height:
                return "across a wall higher than rule pallet-across-wall allows"
            # a new full pallet gives slot 0 first (kbts.stack)
            return self.across_clear(k, cand, i, 0, mount=mount, saving=math.inf if saving is None else saving)

        def extra(cand, mount=None):
            return self.rise_mean(k, t, cand, mount) if strict else 0.0
        return AcrossSpots(spots, ok, crosses, extra)

    def took_across(self, across: AcrossSpots | None, p: PlacedPallet) -> None:
        """After :func:`kbts.pallet_place._place_pallet`: the saving and mount of the pallet across
        it placed (rule RULE_RISE weighs the later bricks' rises against them)."""
        if across is None or across.chosen.get("id") != p.id:
            return
        self.across_saving[p.id] = float(across.chosen["saving"])
        self.across_mount[p.id] = across.chosen["mount"]
