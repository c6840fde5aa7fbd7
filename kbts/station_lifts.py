"""The day's lift as precedence between the stops (rule ``masonry-lift``, issue 15 "Beyond the
defects", issue 17 §4): which lift-k items must be laid before the lift-(k + 1) items, site-wide
or wall by wall. Counts, no units.

The layout gives each item (bricks, then lintels) its lift: the day's height band of its wall
(``lift_per_day``, :func:`kbts.masonry_checks.lifts`). What the rule protects is fresh mortar:
a brick of lift k + 1 must not load the lift-k bricks under it on the day they are laid. That
is a rule on the *support cone* (the items a brick rests on, bonded junctions included, since
a junction brick rests on the other wall's courses), and the schedule keeps it exactly
(:mod:`kbts.site_schedule`: a brick waits for the next work day while a lower-lift item it
rests on was laid today). The stop order only has to make that cheap, and keep a day's work on
a wall ending racked back: the built part is always support-closed (every item after what it
rests on), so the end of a course never reaches past the course under it, which in a bond with
half-brick laps is a step of at least half a brick a course (racked back, never toothed: a
toothed end would leave a course resting on bricks not yet laid).

**Scopes** (``lift_scope``, kept in the layout's ``masonry`` dict, :func:`with_lift_scope`):

* ``"site"``: every item of lift k before any item of lift k + 1 across the site. The strongest
  form: each lift is one day's round of the whole site, a stop lays more than one lift only where
  it ends one and begins the next, and the stop bound counts the lifts
  (:func:`kbts.station_bounds.lift_cover_bound`). A vehicle that must be inside a room to lay
  its upper walls cannot keep it once the first lift closes the room (the house).
* ``"wall"``: per wall, every item of its lift k before any of its lift k + 1: no wall is raised
  past a lift line before the whole wall has reached it. It serves walls that are not bonded to
  each other; where they are (corners, T-junctions) it is hardly weaker than the site scope: a
  cross wall's upper lift at a junction rests on the through wall's upper courses there, which
  wait for the through wall's whole first lift, and so for the room it closes (measured: the
  house cannot be planned wall by wall either). A bonded group's scope is the site's again on a
  house (all its walls are one group), so it is not offered.
* ``"cone"``: no gate between the stops: the stops keep the supports (and the courses under a
  lintel), and the rule is kept where it acts, on the support cone, by the schedule (a brick
  waits for the next work day while a lower-lift item it rests on, bonded junctions included,
  was laid today). Within a stop the bricks go lift by lift (:mod:`kbts.program_order`), so a
  stop waits at most once per lift boundary, and only where its upper lift rests on its own
  (or that day's) lower lift.

The planner tries ``"site"``, then ``"wall"``, then ``"cone"`` (:func:`plan_by_lifts`): every
plan keeps the rule, the stronger scopes with fewer waits. Each boundary between consecutive
lifts of a group (the site, or a wall) is one *gate* item in the support order
(:func:`_lift_gates`), laid after every item of the lower lift and before every item of the upper
one: linear in the items, where the pairs would be quadratic; a gate is laid by any stop (as a
lintel is)."""
from __future__ import annotations

from dataclasses import replace

import numpy as np

RULE_LIFT = "masonry-lift"  # the catalogue's lift_per_day rule: the stops lay lift by lift
LIFT_SCOPES = ("site", "wall", "cone")


def item_lifts(layout) -> np.ndarray:
    """(n + L,) the day's lift of each item (bricks, then lintels; 1 = first) as the layout's
    ``lift_per_day`` rule (``masonry-lift``) set it; all 1 without the rule."""
    b = layout.bricks
    bl = np.ones(len(b), np.int64) if b.lift is None else np.asarray(b.lift, np.int64)
    return np.r_[bl, np.array([int(getattr(lt, "lift", 1)) for lt in layout.lintels], np.int64)]


def lift_scope(layout) -> str:
    """The scope the stops keep the lifts in (module docstring): ``"site"`` unless
    :func:`with_lift_scope` set another."""
    m = getattr(layout, "masonry", None)
    return m.get("lift_scope", "site") if isinstance(m, dict) else "site"


def with_lift_scope(layout, scope: str):
    """``layout`` whose stops keep the lifts in ``scope`` (``"site"`` or ``"wall"``)."""
    if scope not in LIFT_SCOPES:
        raise ValueError(f"lift scope must be one of {LIFT_SCOPES}, not {scope!r}")
    return replace(layout, masonry={**(layout.masonry or {}), "lift_scope": scope})


def without_lifts(layout):
    """``layout`` with every item in lift 1: the stations keep the supports and the courses under
    a lintel only, and nothing else knows of the lifts (the schedule neither: for the cone scope,
    which keeps them there, :func:`with_lift_scope`)."""
    return replace(layout, bricks=replace(layout.bricks, lift=None),
                   lintels=[replace(lt, lift=1) for lt in layout.lintels])


def lift_groups(layout) -> np.ndarray:
    """(n + L,) the group each item keeps its lifts within: all 0 (``"site"``) or its wall's
    index (``"wall"``)."""
    b = layout.bricks
    if lift_scope(layout) != "wall":
        return np.zeros(len(b) + len(layout.lintels), np.int64)
    return np.r_[np.asarray(b.wall_index, np.int64),
                 np.array([int(lt.wall_index) for lt in layout.lintels], np.int64)]


def _lift_gates(layout) -> tuple[np.ndarray, np.ndarray, int]:
    """The lift order as precedence (rule ``masonry-lift``, in the layout's scope): in each group
    (the site, or a wall) every item of lift k before every item of the group's next lift. One
    *gate* item per boundary between consecutive lifts of a group (items n + L + g, after the
    lintels), laid after every item of the lower lift and before every item of the upper one. A
    gate is laid by any stop (as a lintel is), so one stop may end a lift and begin the next.
    Returns (rows, cols, gates): S[rows, cols] = 1 entries."""
    n_items = len(layout.bricks) + len(layout.lintels)
    if lift_scope(layout) == "cone":  # the schedule keeps the rule (module docstring)
        return np.zeros(0, np.int64), np.zeros(0, np.int64), 0
    lift = item_lifts(layout)
    group = lift_groups(layout)
    rows, cols = [], []
    g = 0
    for grp in np.unique(group):
        in_g = group == grp
        levels = np.unique(lift[in_g])
        for lo, hi in zip(levels[:-1], levels[1:]):
            gate = n_items + g
            below, above = np.flatnonzero(in_g & (lift == lo)), np.flatnonzero(in_g & (lift == hi))
            rows += [np.full(len(below), gate, np.int64), above.astype(np.int64)]
            cols += [below.astype(np.int64), np.full(len(above), gate, np.int64)]
            g += 1
    if not rows:
        return np.zeros(0, np.int64), np.zeros(0, np.int64), 0
    return np.concatenate(rows), np.concatenate(cols), g


def lift_order_ok(layout_or_bricks, stop_of_brick: np.ndarray) -> bool:
    """True when the bricks' stops (``stop_of_brick`` (n,), in build order) keep the lift order
    of the layout's scope (a brick table alone: the site scope): in each group no brick of a lift
    at a stop before a stop laying a brick of an earlier lift of the group (within a stop the
    bricks go in build order, which lays lift by lift)."""
    layout = layout_or_bricks if hasattr(layout_or_bricks, "bricks") else None
    bricks = layout.bricks if layout is not None else layout_or_bricks
    if bricks.lift is None or (layout is not None and lift_scope(layout) == "cone"):
        return True
    lift = np.asarray(bricks.lift, np.int64)
    group = lift_groups(layout)[:len(bricks)] if layout is not None else np.zeros(len(bricks), np.int64)
    stop_of_brick = np.asarray(stop_of_brick)
    for grp in np.unique(group):
        in_g = group == grp
        last = -1
        for d in np.unique(lift[in_g]):
            s_ = stop_of_brick[in_g & (lift == d)]
            if len(s_) and s_.min() < last:
                return False
            last = max(last, int(s_.max()) if len(s_) else last)
    return True


def plan_by_lifts(layout, plan_fn):
    """Plan the stops lift by lift as far as the vehicle allows (module docstring): ``plan_fn(
    layout)`` (e.g. the unbuilding, :func:`kbts.stations._plan_stations`) for the site scope;
    where it fails on unreachable bricks (``SiteError`` ``unreachable_bricks``), the wall scope,
    then the cone scope. Returns (the layout planned for, ``plan_fn``'s result, a note on the
    scope taken or None for the site scope). A layout with one lift is planned as it is."""
    from kbts.site_types import SiteError

    if len(set(item_lifts(layout).tolist())) < 2:
        return layout, plan_fn(layout), None
    why = []
    for scope in ("site", "wall"):
        lay = layout if scope == "site" else with_lift_scope(layout, scope)
        try:
            got = plan_fn(lay)
        except SiteError as exc:
            if exc.code != "unreachable_bricks":
                raise
            why.append(f"site-wide ({exc.message})" if scope == "site" else f"wall by wall ({exc.message})")
            continue
        return lay, got, None if scope == "site" else f"{RULE_LIFT}: the stops keep the lifts wall by wall " \
                                                       f"(not {why[0]})"
    cone = with_lift_scope(layout, "cone")
    return cone, plan_fn(cone), (f"{RULE_LIFT}: the stops cannot keep the lifts {'; nor '.join(why)}; they keep "
                                 "the supports, and the schedule keeps the rule on each brick's support cone "
                                 "(a brick waits for the next work day while a lower-lift item it rests on was "
                                 "laid today)")
