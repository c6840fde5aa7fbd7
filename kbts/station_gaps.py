"""Rule ``entry-gap``: the unbuilding opens a room's entry gap on purpose (issue 17 §1). Frames:
site frame [m]; counts, no units.

The station search plans the build backwards (:func:`kbts.stations._plan_stations`: from the
finished walls, each step the stop that can take most bricks away now, free and reachable from
the open site in the world as it stands). A stop inside a room the standing walls close is not
reachable, so the unbuilding takes what it can from outside and enters a room only once some
stretch of one of its walls happens to be gone down to the floor. Forward, that is: the room's
last inside stop leaves by a gap, and the gap and every brick resting on it (its *cone*: over a
half-brick bond it widens half a brick a course each side, is carried over lintels and through
the bonded junctions) are laid after it, from the next region. Without a plan for it the cone
goes piecemeal to whatever stops come, and the stops inside the rooms, which in the relaxation
without access lay a room's walls floor to top (26 stops on the house against 28 with access;
16 of its better plan's 24 stops shut in by the walls they leave, ``benchmarks/bench_site.py
--only passes``), cannot be chosen when they would take the most.

**The rule.** At a step where a candidate inside a closed room (free in the world as it stands,
not connected to the open site) could take more bricks away than the best reachable one, the
unbuilding *opens* that room: of the wall stretches near it (``GAP_RADIUS``) wide enough for the
vehicle to pass (its width, the walls' margin on either side and ``GAP_SLACK``) and whose standing
cone bricks the stops reachable now all reach, the one whose cone the fewest of those stops cover
(a greedy cover, among the ``GAP_COVERS`` with the fewest cone bricks standing; then the fewest
bricks) and whose removal alone would connect the candidate (checked exactly:
:func:`kbts.site_world.connected_to` in that world) is the room's entry gap, and the
gain of the stops that take its cone's bricks away counts them ``1 + GAP_BOOST`` times, until the
gap is open (the room's stops are then chosen on their own gain) or a step takes none of it (the
gap is given up). Reversed: the room's inside stops come first, the gap stays open until the last
of them, and its cone is laid from the stops of the next region, which take it with their own
bricks. The rule only steers the choice: every stop is still checked free, connected and
localising in the world it leaves, so the plan's guarantees are those of the unbuilding.

**Measured: the planner does not use it** (``benchmarks/bench_site.py --only gaps``; session 15,
the house, the greedy and elimination on the support cone, ``GAP_RATIO`` / ``GAP_BOOST``): 1/1 36
and 33 stops, 1/3 34 and 32, 1.5/1 37 and 34, 2/3 38 and 36, 2/10 35 and 34, 2.5/3 35 and 32,
against 32 and 31 without the rule (ratios 3 and 6 never open a room); opening rooms only while
the best reachable stop stands in a room (``from_rooms``: rooms opened from rooms, the first one
from outside as the unbuilding finds it) 1/1 35 and 34, 1/3 38 and 33, 1.5/3 38 and 33, 1/10 35
and 32; the whole search (greedy, elimination, LNS, region re-plans, every unbuilding with the
rule) at 1/3: 31 stops in 168 s CPU against 28 in 54 s (216 openings, 184 given up); the room 8
either way. One reading (not measured further): opening a room early in the unbuilding (its
gap closed late in the build) gives the gap's cone, whose upper courses the room's own stops would
lay with their walls, to stops in the next region that reach only the gap's wall; the cone of a
gap wide enough for the vehicle (1.45 m at the floor; the doors, 0.91-1.135 m, are narrower) spans
most of a wall's upper half and, through the bonded junctions, the walls beside it; and the greedy
moves by several stops under any such change (ratio 2: one opening, given up, and 38). What the rule shows
is where it holds: a constructed room (tests/kbts/test_station_gaps.py) where the greedy takes
the longest stretch outside first and needs a stop more, and the rule lays it in the optimum's 2.
``_plan_stations(gaps=...)`` and :func:`kbts.station_search.optimise_stations` ``gaps`` take it
(the benchmark passes it; the site planner passes none).

The cone of a stretch is worked out once per layout for every stretch (``GAP_STEP`` apart along
each wall), as the items transitively resting on its bricks in the finished walls; in the
unbuilding the bricks standing are support-closed (a brick goes only after what rests on it), so
the cone standing is the finished cone restricted to what stands.
"""
from __future__ import annotations

import numpy as np
from scipy.sparse import csr_matrix

from kbts.site_world import WALL_MARGIN, _wall_rows, connected_to
from kbts.stations import _dependent_levels, _remove_now

RULE_ENTRY_GAP = "entry-gap"
GAP_BOOST = 3.0  # a cone brick counts 1 + this in the gain while its room is opened
GAP_RATIO = 1.0  # a room is opened where a stop in it would take more than this times the best reachable one
GAP_STEP = 0.25  # [m] stretches tried along each wall
GAP_SLACK = 0.05  # [m] the stretch's width beyond the vehicle's and the walls' margins
GAP_RADIUS = 6.0  # [m] stretches whose middle is this near the shut-in candidate (a room's diagonal)
GAP_TESTS = 6  # stretches checked exactly per opening, fewest stops to lay the cone first, then fewest bricks
GAP_COVERS = 24  # stretches (fewest cone bricks first) whose cone's cover by the reachable stops is counted
SHUT_RANK = 400  # shut-in candidates looked at per step, most bricks in reach first
SHUT_EVAL = 48  # and of them evaluated (the take-away of kbts.stations._remove_now)


class EntryGaps:
    """The rule's stretches of ``plan``'s walls for a vehicle ``width`` [m] wide, and which
    candidates (``poses`` (M, 3)) stand in a room of the finished site (``in_room``: not free or
    not connected to the open site at ``ref`` in ``finished``, the world with every wall built).
    Cones per layout (:meth:`cones`)."""

    def __init__(self, plan, width: float, poses: np.ndarray, ref: np.ndarray, finished, margin: float = WALL_MARGIN):
        self.plan = plan
        self.width = float(width) + 2 * margin + GAP_SLACK
        free = finished.is_free_batch(poses, with_clearance=False)[0]
        ok = np.zeros(len(poses), bool)
        ok[free] = connected_to(finished, ref, poses[free])
        self.in_room = ~ok
        self._cones: dict[int, tuple] = {}
        self.ratio, self.boost = GAP_RATIO, GAP_BOOST  # (the module's figures; a benchmark may set others)
        self.from_rooms = False  # True: a room is opened only while the best reachable stop stands in a room
        self.opened = 0  # rooms the unbuildings began to open (figures for the search's record)
        self.given_up = 0  # of them, given up (a step took none of the cone)

    @property
    def rooms(self) -> bool:
        """Some candidate stands in a room (else the rule has nothing to do)."""
        return bool(self.in_room.any())

    def cones(self, layout, dep: csr_matrix):
        """(centres (W, 2) [m], cones (W, items) CSR bool) of every stretch: its bricks and every
        item resting on them, transitively (``dep[s, i]``: s must be laid before i)."""
        key = id(layout)
        got = self._cones.get(key)
        if got is not None and got[0] is layout:
            return got[1], got[2]
        rows, _ = _wall_rows(self.plan, layout)
        n_items = dep.shape[0]
        centres, cols = [], []
        for w, (idx, a, half, _) in zip(self.plan.walls, rows):
            if len(idx) == 0 or w.length < self.width:
                continue
            lo = np.unique(np.r_[np.arange(0.0, w.length - self.width, GAP_STEP), w.length - self.width])
            ux, uy = w.direction
            for l0 in lo:
                l1 = l0 + self.width
                col = idx[(a + half > l0 + 1e-3) & (a - half < l1 - 1e-3)]
                if len(col) == 0:
                    continue
                mid = (l0 + l1) / 2
                centres.append((w.start[0] + ux * mid, w.start[1] + uy * mid))
                cols.append(col)
        if not cols:
            out = (np.zeros((0, 2)), csr_matrix((0, n_items), dtype=bool))
        else:
            x = np.zeros((n_items, len(cols)), np.float32)
            for j, col in enumerate(cols):
                x[col, j] = 1.0
            sup = dep.T.tocsr().astype(np.float32)  # sup[i, s]: s is laid before i
            level = _dependent_levels(sup)
            if (level < 0).any():
                raise ValueError("the build order has a cycle")
            for lv in range(int(level.max()), -1, -1):  # supports before what rests on them
                at = np.flatnonzero(level == lv)
                got = sup[at] @ x
                x[at] = np.maximum(x[at], np.minimum(got, 1.0))
            out = (np.asarray(centres, float), csr_matrix(x.T > 0.5))
        self._cones[key] = (layout, *out)
        return out

    def shut_in_best(self, dep, reach, poses: np.ndarray, ref: np.ndarray, world_at, present: np.ndarray, level,
                     ranked: np.ndarray) -> tuple[int, int] | None:
        """(candidate, bricks it could take away now) of the best candidate standing in a room the
        walls as they stand (``present`` items) shut (free there, not connected to the open site
        ``ref``), among the ``SHUT_RANK`` first of ``ranked`` (the unbuilding's candidates, most
        standing bricks in reach first) in a room of the finished site, the first ``SHUT_EVAL``
        of them free and shut in evaluated (:func:`kbts.stations._remove_now`, ``dep`` and
        ``level`` as there); None when there is none."""
        n = reach.shape[1]
        cand = ranked[self.in_room[ranked]][:SHUT_RANK]
        if len(cand) == 0:
            return None
        world = world_at(present[:n])
        cand = cand[world.is_free_batch(poses[cand], with_clearance=False)[0]]
        if len(cand) == 0:
            return None
        cand = cand[~connected_to(world, ref, poses[cand])][:SHUT_EVAL]
        if len(cand) == 0:
            return None
        cols, gone = _remove_now(dep, reach[cand], present, n, level)
        gain = gone[cols < n].sum(axis=0)
        j = int(np.argmax(gain))
        return (int(cand[j]), int(gain[j])) if gain[j] > 0 else None

    def opening(self, layout, dep, reach, c: int, poses: np.ndarray, present: np.ndarray, world_at,
                ref: np.ndarray, skip: set) -> tuple[int, np.ndarray] | None:
        """(stretch, its cone's standing items (items,) bool) whose removal alone connects
        candidate ``c`` to the open site, of the stretches near ``c`` (not in ``skip``) whose
        standing cone bricks some stop free and connected to the open site now reaches (``reach``
        (M, n)), the one with the fewest; None when none of the ``GAP_TESTS`` cheapest does."""
        centres, cone = self.cones(layout, dep)
        if len(centres) == 0:
            return None
        n = len(layout.bricks)
        near = np.flatnonzero(np.hypot(centres[:, 0] - poses[c, 0], centres[:, 1] - poses[c, 1]) <= GAP_RADIUS)
        near = np.array([j for j in near if int(j) not in skip], np.int64)
        if len(near) == 0:
            return None
        world = world_at(present[:n])
        free = np.flatnonzero(world.is_free_batch(poses, with_clearance=False)[0])
        out = free[connected_to(world, ref, poses[free])]
        served = np.zeros(n, bool)  # the bricks a stop reachable now reaches
        served[reach[out].indices] = True
        sub = cone[near][:, :n]
        stand = present[:n].astype(np.float32)
        cost = np.asarray(sub @ stand).ravel()
        unserved = np.asarray(sub @ (stand * ~served)).ravel()
        keep = (cost > 0.5) & (unserved < 0.5)  # (cost 0: already open, something else shuts ``c`` in)
        near, cost = near[keep], cost[keep]
        near, cost = near[np.argsort(cost, kind="stable")][:GAP_COVERS], np.sort(cost, kind="stable")[:GAP_COVERS]
        covers = np.array([_cover_count(reach, out, cone, int(j), present, n) for j in near], np.int64)
        for j in near[np.lexsort((cost, covers))][:GAP_TESTS]:
            items = np.zeros(len(present), bool)
            items[cone.indices[cone.indptr[j]:cone.indptr[j + 1]]] = True
            items &= present
            if connected_to(world_at(present[:n] & ~items[:n]), ref, poses[c][None])[0]:
                return int(j), items
            skip.add(int(j))
        return None


def _cover_count(reach, out: np.ndarray, cone, j: int, present: np.ndarray, n: int) -> int:
    """How many of the stops ``out`` a greedy set cover takes to reach every standing brick of
    stretch ``j``'s cone (the stops that would lay it, order left out)."""
    items = cone.indices[cone.indptr[j]:cone.indptr[j + 1]]
    items = items[(items < n)]
    items = items[present[items]]
    if len(items) == 0:
        return 0
    sub = reach[out][:, items].tocsr()
    left = np.ones(len(items), bool)
    k = 0
    while left.any():
        got = np.asarray(sub @ left.astype(np.float32)).ravel()
        best = int(np.argmax(got))
        if got[best] < 0.5:
            return 1 << 30
        left[sub.indices[sub.indptr[best]:sub.indptr[best + 1]]] = False
        k += 1
    return k


__all__ = ["EntryGaps", "GAP_BOOST", "RULE_ENTRY_GAP"]
