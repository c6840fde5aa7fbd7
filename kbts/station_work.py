"""A station's work: the mortar applicator's mount and the laying order of its bricks, worked out
once per station and handed to everything that runs the station's bricks.

The program (:func:`kbts.program.build_program`), the site schedule's cycle times
(:mod:`kbts.site_schedule`) and the arm collision check (:mod:`kbts.arm_collision`) all run a
station's bricks the same way: from the applicator on the mount :func:`station_mount` chooses
(:func:`kbts.applicator.choose_mount`), in the order :func:`kbts.program_order.order_station`
gives (with the collision check on, laying each brick before the stop's bricks its place move
would touch: :mod:`kbts.station_contacts`). :func:`plan_station_work` computes that once per station of a site plan
(:class:`StationWork`, keyed by station id); the site planner keeps it on the plan
(``SitePlan.station_work``) and the callers take it from there. A :class:`StationWork` records
the bricks and picks it was worked out for, so a caller given a plan whose station has changed
since (:meth:`StationWork.fits`) works it out again rather than running a stale order.

Site frame, [m], [rad]; the mount's pose in the arm base frame.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True, eq=False)
class StationWork:
    """Station ``station``'s applicator ``mount`` (:class:`kbts.applicator.MountChoice`, None
    without bricks or without a mortar pass) and laying ``order``
    (:class:`kbts.program_order.StationOrder`), worked out for its ``bricks`` (ids, the site
    plan's order) with the site plan's ``picks`` of them (:class:`kbts.site_types.Pick`, same
    order)."""

    station: str
    mount: object
    order: object
    bricks: tuple[str, ...]
    picks: tuple

    def fits(self, st, picks: dict) -> bool:
        """True when station ``st`` still lays the bricks this was worked out for, from the same
        picks (``picks``: brick index -> the site plan's pick)."""
        if st.id != self.station or tuple(st.bricks) != self.bricks:
            return False
        return tuple(picks.get(p.brick_index) for p in self.picks) == self.picks


def brick_index(layout) -> dict[str, int]:
    """Brick id -> layout row."""
    return {str(bid): i for i, bid in enumerate(layout.bricks.id)}


def station_work(robot, st, layout, picks: dict, params_of, index_of: dict | None = None,
                 prober=None) -> StationWork:
    """The :class:`StationWork` of station ``st`` of a site plan; ``picks``: brick index -> the
    site plan's :class:`kbts.site_types.Pick`; ``params_of``: :class:`kbts.program.ParameterSets`;
    ``index_of``: :func:`brick_index` of the layout (made here when not given); ``prober``: a
    :class:`kbts.arm_probes._Prober` of the plan: the order then lays each brick before the
    stop's bricks its place move would touch (:func:`kbts.station_contacts.own_contacts`);
    None: the place moves are not weighed (the collision check is off)."""
    from kbts.pallet_slots import deal_station
    from kbts.program_order import order_station

    b = layout.bricks
    index_of = brick_index(layout) if index_of is None else index_of
    idx = [index_of[bid] for bid in st.bricks]
    pk = [picks[i] for i in idx]
    mount = station_mount(robot, st, pk, b, idx, params_of, prober)
    pose = (st.x, st.y, st.yaw)
    if not idx:
        order = order_station(robot, pose, idx, pk, layout, 0.0, None, 0.0)
    else:
        cyc = params_of(idx[0]).cycle

        def ordered(contacts=None):
            return order_station(robot, pose, idx, pk, layout, cyc.band, None if mount is None else tuple(mount.station),
                                 cyc.mortar_pass_length, contacts)

        order = ordered() if prober is None else _clear_order(prober, pose, idx, layout, ordered)
        order = deal_station(robot, pose, order, layout, cyc, mount)  # rule pallet-slot-shortest-transfers
    return StationWork(st.id, mount, order, tuple(st.bricks), tuple(pk))


CONTACT_ROUNDS = 4  # rounds of contact pairs for the bricks an order lays ahead of lower ones


def _clear_order(prober, pose, idx, layout, ordered):
    """The stop's order (``ordered(contacts)``: :func:`kbts.program_order.order_station`) with
    the pairs of :func:`kbts.station_contacts.own_contacts`: first each brick against the stop's
    bricks not above it; then, while the order lays some bricks before lower ones
    (:func:`kbts.station_contacts.early`), the moves that touch those too (a brick laid ahead
    may stand beside or over a later place), up to ``CONTACT_ROUNDS`` rounds."""
    from kbts.station_contacts import early, own_contacts

    pairs = set(own_contacts(prober, pose, idx))
    order = ordered(sorted(pairs))
    seen = np.zeros(len(idx), bool)
    for _ in range(CONTACT_ROUNDS):
        ahead = early(idx, order.bricks, layout) & ~seen
        if not ahead.any():
            break
        seen |= ahead
        more = set(own_contacts(prober, pose, idx, among=ahead)) - pairs
        if not more:
            break
        pairs |= more
        order = ordered(sorted(pairs))
    return order


def plan_station_work(robot, site_plan, layout, params_of, prober=None) -> dict[str, StationWork]:
    """Station id -> :class:`StationWork` for every station of ``site_plan`` (all of whose bricks
    have picks); ``prober``: as :func:`station_work`. Raises :class:`kbts.errors.RuleError` as
    :class:`kbts.program.ParameterSets`."""
    picks = {p.brick_index: p for p in site_plan.picks}
    index_of = brick_index(layout)
    return {st.id: station_work(robot, st, layout, picks, params_of, index_of, prober) for st in site_plan.stations}


def work_of(site_plan, st, robot, layout, picks: dict, params_of, index_of: dict | None = None,
            prober=None) -> StationWork:
    """Station ``st``'s work as the site planner handed it on (``site_plan.station_work``), or
    worked out here (with ``prober``: as :func:`station_work`) when the plan carries none for it
    or the station changed since."""
    got = (getattr(site_plan, "station_work", None) or {}).get(st.id)
    if got is not None and got.fits(st, picks):
        return got
    return station_work(robot, st, layout, picks, params_of, index_of, prober)


def station_mount(robot, st, picks, b, idx, params_of, prober=None):
    """The station's mortar applicator mount (:func:`kbts.applicator.choose_mount`), weighed with
    the first brick's cycle parameters (pass length, clearance band, transfer fractions); None
    without bricks or without a mortar pass. ``picks``: the site plan's picks of the bricks
    ``idx`` (layout indices); ``params_of``: :class:`kbts.program.ParameterSets`; ``prober``
    (:class:`kbts.arm_collision._Prober`): a mount is taken only where the arm's place moves
    of the stop's bricks clear the applicator's body on it, while one does (an applicator beside
    the wall's end made the arm touch it at the end bricks from the stop; the collision repair
    then spread them over new stops)."""
    from kbts.applicator import choose_mount
    from kbts.applicator_body import applicator_hits

    if not idx:
        return None
    cyc = params_of(idx[0]).cycle
    if not cyc.mortar:
        return None
    places = np.c_[b.x[idx], b.y[idx], b.z[idx], b.yaw[idx]].astype(float)
    pk = np.array([p.pick_pose for p in picks], float)
    pose = (st.x, st.y, st.yaw)
    app = robot.mortar_applicator
    h = float(b.height[idx[0]])

    def clear(name: str) -> bool:  # the applicator's body clear of the plan's masonry (finished)
        return applicator_hits(params_of.layout, params_of.plan, robot.platform, pose,
                               app.in_arm_frame(name, robot.platform.arm_base), cyc.mortar_pass_length, h,
                               app.body, app.body_gap) is None

    def arm_clear(name: str) -> bool:  # and of the arm's place moves from this stop
        from kbts.arm_probes import _BoxWorld
        from kbts.applicator_body import applicator_geometry

        body = _BoxWorld()
        body.add_box(*applicator_geometry(robot.platform, pose, app.in_arm_frame(name, robot.platform.arm_base),
                                          cyc.mortar_pass_length, h, app.body, app.body_gap), "applicator")
        prober.solve(pose, idx)
        # the cull of every place move against the body at once (as the plan's check does,
        # kbts.arm_collision): FCL only for the moves it does not clear (the same answer)
        from kbts.arm_probes import _may_touch_each

        boxes = body.boxes()
        may = _may_touch_each([prober.geometry(pose, int(i))[1] for i in idx], boxes, np.full(len(idx), len(boxes)))
        return all(prober.first_hit_at(pose, int(i), (body,))[0] is None for i, m in zip(idx, may) if m)

    seen: dict[str, bool] = {}

    def both(name: str) -> bool:
        if name not in seen:
            seen[name] = clear(name) and arm_clear(name)
        return seen[name]

    args = (robot, pose, pk, places, cyc.mortar_pass_length, cyc.band, cyc.transfer_scales)
    # rule mortar-pass-either-way: the pass may also run against the mount's yaw
    either = bool(params_of(idx[0]).technology.mortar_pass_either_way.value)
    if prober is not None:
        got = choose_mount(*args, both, either_way=either)
        if math.isfinite(got.transfers_s) and both(got.name):
            return got
    return choose_mount(*args, clear, either_way=either)
