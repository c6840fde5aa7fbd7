"""The arm against what is built (issue 17 §3): every brick's place move of a site plan
checked with FCL against the masonry laid before it, the lintels set by then, the pallets on
site and the vehicle itself (:func:`check_place_moves`, in the program's laying order), and one
brick's move against a given world (:func:`probe_brick`, the local repair's check).

What a place move is as geometry (the arm's links, the gripper and the held brick at the
move's ``SAMPLES`` heights) and the numpy cull before FCL are :mod:`kbts.arm_probes`. Against:
every brick laid before it (boxes ``CLEARANCE`` smaller), the lintels set at earlier stops, the
pallets on site at the stop (deck and full stack) and the vehicle's body (its footprint up to
``DECK_GAP`` below the arm base). Frames: site frame [m, rad].

The mortar applicator's body (issue 18, :mod:`kbts.applicator_body`): a box (the description's
``mortar_applicator.body``) under the held brick's bed at mid-pass on the
station's mount (:mod:`kbts.station_work`), checked against the place moves' probes
(:func:`check_place_moves`, "touches applicator") and against the masonry of the whole plan
(:func:`applicator_hits`: a mount whose body meets a wall is never chosen,
:func:`kbts.applicator.choose_mount`).

Not checked here (say so, do not pretend): the joint-space transfers between pallet, mortar
applicator and the place approach (``motion.pickplace`` plans them as PTP moves or blends; those
of bricks picked from a pallet across the wall are checked by :mod:`kbts.transfer_clearance`), the lintels
set at the same stop (the check adds them after the stop's bricks), and the exact link shapes
(:mod:`kbts.arm_probes`).
"""
from __future__ import annotations

import logging
import math
from dataclasses import dataclass

import numpy as np

from kbts.applicator_body import (APPLICATOR_GAP, APPLICATOR_SIZE, applicator_box,  # noqa: F401 (re-exported)
                                  applicator_geometry, applicator_hits)
from kbts.arm_probes import (DECK_GAP, GRIPPER_RADIUS, LINK_RADIUS, SAMPLES, _Boxes, _BoxWorld,  # noqa: F401
                             _half, _may_touch, _may_touch_each, _Prober, _ProbeShapes)
from kbts.collision_shapes import CLEARANCE, _box, _capsule, _lintel_box, _lintel_geometry, _World  # noqa: F401

log = logging.getLogger(__name__)

@dataclass(frozen=True)
class Collision:
    """A brick whose place move touches something: the brick, its station, what it touches, the
    height above the place pose [m] where it does."""

    brick: str
    station: str
    with_: str
    height: float

    def to_json(self) -> dict:
        return {"brick": self.brick, "station": self.station, "with": self.with_, "height_m": self.height}





def _applicator_world(robot, st, mount, params, brick_height: float) -> "_BoxWorld":
    """The applicator's body at station ``st`` on ``mount`` (:class:`kbts.applicator.MountChoice`)."""
    w = _BoxWorld()
    if mount is not None and params.mortar:
        app = robot.mortar_applicator
        w.add_box(*applicator_geometry(robot.platform, (st.x, st.y, st.yaw), mount.station, params.mortar_pass_length,
                                       brick_height, app.body, app.body_gap), "applicator")
    return w


def check_place_moves(plan, layout, site_plan, robot, catalog, prober: "_Prober | None" = None
                      ) -> tuple[list[Collision], int]:
    """(collisions, place-move samples checked) for every brick of ``site_plan`` (module
    docstring), in the program's laying order (:mod:`kbts.station_work`, as the site planner handed it on), the
    applicator on the station's mount; ``prober``: a :class:`_Prober` of the same plan, layout
    and robot to reuse (it keeps the moves it has solved)."""
    from kbts.errors import RuleError
    from kbts.program import ParameterSets
    from kbts.station_work import work_of

    b = layout.bricks
    index = {str(bid): i for i, bid in enumerate(b.id)}
    lintels = {lt.id: lt for lt in layout.lintels}
    pr = prober or _Prober(plan, layout, robot)
    built = _BoxWorld()
    collisions: list[Collision] = []
    checked = 0
    order = {st.id: k for k, st in enumerate(site_plan.stations)}
    params_of = ParameterSets(catalog, plan, layout)
    picks = {p.brick_index: p for p in getattr(site_plan, "picks", ())}
    for k, st in enumerate(site_plan.stations):
        idx = np.array([index[bid] for bid in st.bricks], int)
        local = _local_world(pr, site_plan, catalog, order, k, (st.x, st.y, st.yaw))
        if len(idx) == 0:
            continue
        app = _BoxWorld()
        if all(int(i) in picks for i in idx):  # (a plan without pallets: the build order, no applicator)
            try:
                work = work_of(site_plan, st, robot, layout, picks, params_of, index)
                mount, so = work.mount, work.order
                idx = np.array(so.bricks, int)
                app = _applicator_world(robot, st, mount, params_of(int(idx[0])).cycle, float(b.height[idx[0]]))
            except RuleError:  # no rules for the bricks: the program refuses them, naming the rule
                pass
        pose = (st.x, st.y, st.yaw)
        pr.solve(pose, idx)
        solved = [pr.geometry(pose, int(i)) for i in idx]
        # the cull's boxes at this stop, in one set: what was built before it near the stop's
        # probes, the vehicle, pallets and applicator, then the stop's own bricks in laying
        # order (brick t sees the first t of them); only a brick the cull does not clear is
        # asked of FCL, against the worlds themselves (the same first contact)
        lo = np.min([g[1].bounds()[0] for g in solved], axis=0)
        hi = np.max([g[1].bounds()[1] for g in solved], axis=0)
        own = [pr.brick_geometry(int(i)) for i in idx]
        boxes = _Boxes.join([built.boxes().within(lo, hi), local.boxes(), app.boxes(),
                             _Boxes.of([g[1] for g in own], [_half(g[0]) for g in own], [g[2] for g in own])])
        fixed = len(boxes) - len(idx)
        may = _may_touch_each([g[1] for g in solved], boxes, fixed + np.arange(len(idx)))  # (the cull, all at once)
        for t, (i, g) in enumerate(zip(idx, solved)):
            if may[t]:
                hit, n = pr.first_hit_at(pose, int(i), (built, local, app))
            else:
                hit, n = None, g[2]
            checked += n
            if hit:
                collisions.append(Collision(str(b.id[i]), st.id, hit[0], hit[1]))
            built.add_shape(*pr.brick_box(int(i)), *own[t], f"brick {b.id[i]}")
        for lid in st.lintels:
            built.add_box(*_lintel_geometry(lintels[lid]), f"lintel {lid}")
    return collisions, checked


def _local_world(pr: _Prober, site_plan, catalog, order: dict, k: int, pose) -> "_BoxWorld":
    """What stands around stop k besides the masonry: the vehicle and the pallets on site then."""
    local = _BoxWorld()
    local.add_box(*pr.vehicle_geometry(pose), "vehicle")
    for p in site_plan.pallets:
        first, last = site_plan.pallet_life.get(p.id, (None, None))
        if first is None or not (order[first] <= k <= order[last]):
            continue
        h = p.type.height + p.type.layers * catalog.brick(p.brick).height
        local.add_box((p.type.length, p.type.width, h), (p.x, p.y, p.z + h / 2), p.yaw, f"pallet {p.id}")
    return local


PROBE_MARGIN = 0.25  # [m] beyond the probes' points: gripper radius 0.05 + half a held brick's diagonal 0.12 + slack


def probe_brick(plan, layout, robot, pose, i: int, built: np.ndarray, lintels_set: np.ndarray,
                local: "_World | None" = None, prober: "_Prober | None" = None) -> tuple[str, float] | None:
    """Brick i's place move from vehicle ``pose`` (x, y, yaw) against the bricks ``built``
    ((n,) bool), the lintels ``lintels_set`` ((L,) bool) and ``local`` (the vehicle, pallets:
    :func:`_local_world`; None: the vehicle alone). Only the bricks and lintels near the
    probes (their points' box grown by ``PROBE_MARGIN`` and a brick's half diagonal) are built
    into the FCL world. Returns (what touches what, height [m]) or None."""
    pr = prober or _Prober(plan, layout, robot)
    b = layout.bricks
    _, shapes, _, pr.extent = pr.geometry(pose, int(i))
    # only what lies near the probes can touch them: their points' box, grown by the largest
    # reach of a probe beyond its points (the gripper's radius, half a held brick) and of a
    # brick beyond its centre
    lo, hi = pr.extent
    m = PROBE_MARGIN + 0.5 * float(np.max(np.hypot(b.along, b.across)))
    near = np.flatnonzero(built & (b.x >= lo[0] - m) & (b.x <= hi[0] + m) & (b.y >= lo[1] - m) & (b.y <= hi[1] + m)
                          & (b.z >= lo[2] - m) & (b.z <= hi[2] + m))
    lts = []
    for li in np.flatnonzero(lintels_set):
        lt = layout.lintels[li]
        r = m + 0.5 * math.hypot(lt.length, lt.width) + lt.height
        if lo[0] - r <= lt.x <= hi[0] + r and lo[1] - r <= lt.y <= hi[1] + r and lo[2] - r <= lt.z <= hi[2] + r:
            lts.append(lt)
    world = _World()
    # the FCL world only when the cull finds a box the probes may touch (else no contact there)
    c, e, yaw = pr.brick_arrays(near)
    if lts:
        geo = [_lintel_geometry(lt) for lt in lts]
        c = np.r_[c, [np.asarray(g[1], float) for g in geo]]
        e = np.r_[e, [_half(g[0]) for g in geo]]
        yaw = np.r_[yaw, [float(g[2]) for g in geo]]
    if len(c) and _may_touch(shapes, c, e, yaw):
        for j in near:
            world.add(*pr.brick_box(int(j)), f"brick {b.id[j]}")
        for lt in lts:
            world.add(*_lintel_box(lt), f"lintel {lt.id}")
    if local is None:
        local = _World()
        local.add_box(*pr.vehicle_geometry(pose), "vehicle")
    return pr.first_hit_at(pose, int(i), (world, local))[0]
