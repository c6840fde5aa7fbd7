"""A new pallet's spot weighed for the next stop too (issue 18, item 3): rule :data:`RULE_NEXT`
(``pallet-spot-serves-next-stop``). Frames: site frame [m, rad]; times [s].

A pallet holds more bricks than most stops lay (a euro pallet 350); what stop k leaves on it the
next stop k + 1 picks from when the pallet passes the checks of rule
``pallet-kept-if-valid-at-next-stop`` there (:mod:`kbts.pallet_reuse`), else stop k + 1 gets a
new pallet. :func:`kbts.pallet_place._place_pallet` ranks stop k's admissible spots by the
estimated transfers of stop k's cycles alone (:class:`kbts.applicator.StationEstimate`), so the
spot taken may be one stop k + 1 cannot pick from although another, about as good for stop k,
would serve both.

Found on the garden wall (``stops: "fastest"``'s proposal S1 / S2 at 2.75 m, 60 bricks / S3 at
3.26 m, 96 bricks; session 16): the pallet across the wall set for S2 at 2.45 m served S3 for 11
bricks, then its next slot left the arm's reach from S3 (the keep rule's check), and S3 got a new
pallet across (saving only 0.15 s a brick against its side spots, so rule
``free-motion-rises-over-masonry`` sent its top courses to a side pallet): schedule 3,658.5 s,
S3's cycles 14.79 s. The same pallet at 3.05 m (S2's estimate 0.21 s a brick worse) serves all 96
of S3's bricks: 3,555.5 s (S3 13.12 s, S2 14.82 s against 13.67 s): -2.8 %, where the two-stop plan
takes 3,644 s. The spot estimate did not see it: it called S3's bricks as fast from a new
pallet as from the shared one (7.2 s a brick both), the schedule (:mod:`kbts.site_schedule`)
1.6 s a cycle apart (one mount per stop, the rise rule, two or three pallets at a stop). Weighing
the next stop's bricks against the estimate of a new pallet there (tried first) so changed
nothing; the rule therefore prefers sharing by a bounded margin (with ``stops: "fastest"`` the
schedule then judges the plans made, :mod:`kbts.station_time`).

The rule: a spot of stop k from which the next stop can pick every one of the ``m`` bricks of
the type it lays that the pallet has left for it after stop k's ``here`` (the keep rule's checks
short of the drive out of stop k + 1, which it still checks: the deck clear of the vehicle at
stop k + 1 with the keep rule's gap and of the arm placing those bricks, every slot it would take
in the arm's reach by the batch IK) ranks ``SHARE_MARGIN * min(1, m / here)`` [s a brick]
better; the spot taken names the rule in its note when it had that term.
"""
from __future__ import annotations

import numpy as np
import shapely

from kbts.reach import reach_matrix
from kbts.stack import layer_height, slot_poses

RULE_NEXT = "pallet-spot-serves-next-stop"
SHARE_MARGIN = 0.3  # [s a brick of stop k] a spot the next stop keeps ranks this much better (module docstring)


def next_stop_weigh(k: int, st_poses, footprint, robot, brick_height: float, work_next: np.ndarray, here: int,
                    first: int, arm_at_next):
    """The ``after`` of :func:`kbts.pallet_place._place_pallet` at stop k (module docstring):
    a callable ``(cands) -> [(term [s], note or None)]`` for the spots ranked there, or
    None when there is nothing to weigh. ``st_poses``: the (K, 3) vehicle poses of the stops;
    ``work_next``: the (m, 4) site-frame poses of stop k + 1's bricks of the new pallet's type,
    build order, m at most what the pallet has left after stop k's ``here`` bricks; ``first``:
    the slot the next stop would take first (``here`` past the new pallet's first slot, which is
    below the top when the crew moves a part-used pallet's bricks onto it);
    ``arm_at_next``: :func:`kbts.pallet_place.arm_points` of stop k + 1's bricks of that type
    from stop k + 1."""
    from kbts.pallet_place import PALLET_GAP, arm_clear_of

    m = len(work_next)
    if m == 0 or here <= 0 or k + 1 >= len(st_poses):
        return None
    arm, platform = robot.arm, robot.platform
    there = shapely.Polygon(footprint.corners(*st_poses[k + 1])).buffer(0.9 * PALLET_GAP)
    term = -SHARE_MARGIN * min(1.0, m / here)

    def weigh(cands) -> list[tuple[float, str | None]]:
        out: list[tuple[float, str | None]] = [(0.0, None)] * len(cands)
        idx = []
        for j, c in enumerate(cands):
            stack_h = c.type.height + c.type.layers * layer_height(c.type, brick_height)
            if (first + m <= c.capacity and not shapely.Polygon(c.footprint()).intersects(there)
                    and arm_clear_of(arm_at_next, c, stack_h)):
                idx.append(j)
        if not idx:
            return out
        # every slot the next stop would take in the arm's reach from it (the keep rule's check)
        slots = np.concatenate([slot_poses(cands[j], brick_height, first + np.arange(m)) for j in idx])
        ok = reach_matrix(arm, platform, np.asarray(st_poses[k + 1:k + 2], float), slots)[0].reshape(len(idx), m)
        for j, good in zip(idx, ok.all(axis=1)):
            if good:
                out[j] = (term, f"the next stop picks its {m} bricks of it from it too (rule {RULE_NEXT}: ranked "
                                f"{-term:.2f} s a brick better)")
        return out
    return weigh
