"""Keeping a part-used pallet for the next stop (:mod:`kbts.site` §5): the pallet must pass, at
the new stop, the checks a new pallet passes there (:func:`kbts.pallet_place._place_pallet`).
Frames: site frame [m, rad].

A pallet set for stop k - 1 that still holds bricks may stay on site for stop k instead of a
new one being set down. Rule :data:`RULE_PALLET_KEPT` decides: it is kept only when, from stop
k, in this order (cheapest first, the first failure named):

1. its deck is ``0.9 * PALLET_GAP`` clear of the vehicle's footprint at stop k
   (``"on the station"``);
2. clear of the other pallets on site at stop k, those set down there before this decision
   included (``"on another pallet"``);
3. clear of the arm placing the stop's bricks of its type (:func:`kbts.pallet_place.arm_clear_of`,
   its full stack; ``"in the arm's way"``);
4. its next slot within the arm's reach by the batch IK (``"slots out of reach"``): every pick
   from a pallet is checked so, and when a slot further down is out of reach the stop gets a
   new pallet for the rest, so every slot it picks is in reach (a new pallet has all its slots
   in reach);
5. the drive from stop k to stop k + 1 still possible with it on site
   (``"blocking the drive to the next stop"``; the drive into stop k was checked when it was set);
6. for a pallet across the wall, the stop's first brick of its type may be picked from it there
   (:meth:`kbts.site_pallets_across.AcrossPallets.across_clear`: its free motions clear the
   masonry, or rise over it where that pays; ``"across the wall: "`` and why not).

The boundary, walls and obstacles are not re-checked: they do not move, and the pallet was
placed clear of them. When a check fails the planner sets a new pallet (the crew moves what was
left onto it: ``continues`` in the output) and the decision, with the failed check, is listed
(:class:`ReuseDecision`, ``pallet_reuse`` in the plan output).
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Callable, Sequence

import numpy as np
import shapely

from kbts.pallet_place import PALLET_GAP, arm_clear_of, arm_points
from kbts.stack import PlacedPallet, layer_height

RULE_PALLET_KEPT = "pallet-kept-if-valid-at-next-stop"


@dataclass(frozen=True)
class ReuseDecision:
    """Whether pallet ``pallet`` (of brick ``brick``, set for an earlier stop) stays on site for
    station ``station``: ``kept``, and when not, the check that failed (``why``) and the pallet
    picked from instead (``instead``); ``rule``: :data:`RULE_PALLET_KEPT`."""

    pallet: str
    station: str
    kept: bool
    why: str | None = None
    brick: str = ""
    instead: str | None = None  # not kept: the pallet the stop picks those bricks from instead
    rule: str = RULE_PALLET_KEPT

    def to_json(self) -> dict:
        return {"pallet": self.pallet, "station": self.station, "kept": self.kept, "rule": self.rule,
                **({"why": self.why} if self.why else {}), **({"instead": self.instead} if self.instead else {})}


def reuse_failure(p: PlacedPallet, station: np.ndarray, footprint, others: Sequence[PlacedPallet], arm, platform,
                  work: np.ndarray, brick_height: float, slots_ok: Callable[[], bool],
                  drive_ok: Callable[[], bool], arm_at: Callable[[], tuple] | None = None) -> str | None:
    """The first check (module docstring) pallet ``p`` fails at the vehicle pose ``station``
    (x, y [m], yaw [rad]), or None when it may be kept. ``others``: the other pallets on site
    there; ``work``: the (N, 4) site-frame poses of the stop's bricks of its type; ``slots_ok``
    and ``drive_ok``: the costly checks (its next slot in reach, the next drive), called last;
    ``arm_at``: gives :func:`kbts.pallet_place.arm_points` of ``work`` from ``station`` (a caller
    deciding on several pallets at one stop works it out once; None: worked out here)."""
    poly = shapely.Polygon(p.footprint())
    if poly.intersects(shapely.Polygon(footprint.corners(*station)).buffer(0.9 * PALLET_GAP)):
        return "on the station"
    if any(poly.intersects(shapely.Polygon(q.footprint()).buffer(0.9 * PALLET_GAP)) for q in others if q.id != p.id):
        return "on another pallet"
    if len(work):
        stack_h = p.type.height + p.type.layers * layer_height(p.type, brick_height)
        pts = arm_at() if arm_at is not None else arm_points(arm, platform, station, work)
        if not arm_clear_of(pts, p, stack_h):
            return "in the arm's way"
    if not slots_ok():
        return "slots out of reach"
    if not drive_ok():
        return "blocking the drive to the next stop"
    return None
