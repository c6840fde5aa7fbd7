"""Site option ``unreachable: "crew"`` (:mod:`kbts.site`): what the robot cannot lay is left to
the crew instead of refusing the whole plan. A refusal that names its bricks
(``SiteError.bricks``, layout indices: :data:`CREW_WHY` gives the codes and the reason listed),
and, once a plan is made, the bricks whose place move still touches what is built, a pallet or
the vehicle after the collision repair (``SitePlan.collisions``), are taken out with every item
resting on them (:mod:`kbts.layout_subset`) and the site planned again for the rest, up to
:data:`CREW_ROUNDS` times; the plan lists them (``SitePlan.unreachable``: brick, why) and the
robot's program runs ``SitePlan.layout``."""
from __future__ import annotations

from typing import Callable

import numpy as np

from kbts.site_plan import SitePlan
from kbts.site_types import SiteError

CREW_ROUNDS = 3  # plans tried with more bricks left to the crew (each refusal names more)
CREW_WHY = {  # the refusals unreachable=crew answers by leaving their bricks to the crew, and why
    "unreachable_bricks": "no stop the vehicle can drive to (keeping the build order) reaches it and localises",
    "no_pallet_spot": "no free spot for its pallet within the arm's reach of its stop",
    "arm_collision": "the arm touches what is built, a pallet or the vehicle placing it from every stop the "
                     "collision repair tried",
}


def crew_can_take(exc: SiteError) -> bool:
    """True for a refusal unreachable=crew answers (its code in :data:`CREW_WHY`, its bricks named)."""
    return exc.code in CREW_WHY and getattr(exc, "bricks", None) is not None


def collided(out: SitePlan, layout) -> SiteError | None:
    """The bricks of ``out`` still colliding after the repair, as a refusal naming them (indices
    into ``layout``, the one ``out`` was planned for), or None."""
    if not out.collisions:
        return None
    index = {str(bid): i for i, bid in enumerate(layout.bricks.id)}
    names = "; ".join(f"brick {c.brick} at station {c.station}: {c.with_}" for c in out.collisions[:5])
    err = SiteError(f"{len(out.collisions)} brick(s) cannot be placed without the arm touching what is built, a "
                    f"pallet or the vehicle: {names}", code="arm_collision")
    err.bricks = np.asarray(sorted({index[c.brick] for c in out.collisions}), int)
    return err


def for_the_crew(layout, plan_once: Callable, exc: SiteError, first: SitePlan | None = None) -> SitePlan:
    """The plan without the bricks ``exc`` names (and, round by round, those the next plans name)
    and what rests on them; ``plan_once(sub_layout)`` plans the site for a layout. ``first``: the
    plan ``exc`` was raised for, when there is one (its collisions): returned, with its warnings,
    when no round gives a plan (a refusal with no plan at all is raised again); a round refused
    for another reason (a route, say) leaves the plan of the round before."""
    from kbts.layout_subset import resting_on, subset_layout

    b = layout.bricks
    direct = np.zeros(len(b), bool)  # bricks the robot cannot lay (the refusals' own)
    why = np.full(len(b), "", object)  # their reason (CREW_WHY)
    keep_idx = np.arange(len(b))  # the current sub-layout's bricks in the whole layout
    best = None  # (plan, its sub-layout, gone, gone lintels): the last plan made, still colliding
    for _ in range(CREW_ROUNDS):
        hit = keep_idx[np.asarray(exc.bricks, int)]
        direct[hit] = True
        why[hit] = CREW_WHY[exc.code]
        gone, gone_lt = resting_on(layout, np.flatnonzero(direct))
        if gone.all():
            break
        sub_keep = np.flatnonzero(~gone)
        sub = subset_layout(layout, ~gone, ~gone_lt)
        try:
            out = plan_once(sub)
        except SiteError as again:
            if not crew_can_take(again):
                if best is not None or first is not None:
                    break  # (the plan of the round before stands, its collisions warned)
                raise
            exc, keep_idx = again, sub_keep
            continue
        keep_idx = sub_keep
        best = (out, sub, gone, gone_lt)
        again = collided(out, sub)
        if again is None:
            break
        exc = again
    if best is None:
        if first is not None:
            return first
        raise exc
    out, sub, gone, gone_lt = best
    out.layout = sub
    ids = np.asarray(b.id).astype(str)
    direct &= gone
    out.unreachable = ([{"brick": i, "why": w} for i, w in zip(ids[direct], why[direct])]
                       + [{"brick": i, "why": "rests on a brick the robot cannot lay"} for i in ids[gone & ~direct]])
    lts = [lt.id for lt, g in zip(layout.lintels, gone_lt) if g]
    counts = {w: int((why[direct] == w).sum()) for w in CREW_WHY.values() if (why[direct] == w).any()}
    out.warnings.append(f"{int(gone.sum())} brick(s) left for the crew to lay by hand (unreachable_bricks): "
                        + ", ".join(f"{c}: {w}" for w, c in counts.items())
                        + f"; {int((gone & ~direct).sum())} resting on them"
                        + (f"; lintel(s) {', '.join(lts)} with them" if lts else "")
                        + "; first: " + ", ".join(ids[gone][:10]))
    out.search["crew_bricks"] = int(gone.sum())
    out.search["crew_why"] = counts
    return out


__all__ = ["CREW_ROUNDS", "CREW_WHY", "collided", "crew_can_take", "for_the_crew"]
