"""Which of a stop's own bricks each of its place moves would touch (issue 17 §3): the pairs
(a, b) where the arm laying brick a (its links, gripper and held brick over the place move, as
:mod:`kbts.arm_probes` probes it) touches brick b of the same stop once b is built. The
stop's laying order (:func:`kbts.program_order.order_station`) then lays a before b wherever
the bricks' supports allow, so that no place move reaches over or through a course the same
stop has just built: in the house, a vehicle outside a through wall (or in the next room)
laying the butting wall's top courses beyond it dips the pantograph's lower bar (link C-F)
into the through wall's top courses near the junction when those are laid first.

A pair is found as the collision check finds a contact, so that an order these pairs allow
is clear of the stop's own bricks in the check itself: the probes of
:class:`kbts.arm_probes._Prober` (from the stop's nominal pose, the same cache), a
conservative numpy cull (:func:`candidate_pairs`, each box grown by
:data:`kbts.arm_probes.CULL_EPS`), then FCL for every (move, brick) pair the cull keeps, on
the same FCL shapes. What the stop's bricks meet elsewhere (earlier stops' masonry, pallets, the vehicle, the applicator)
is left to the check and the repair (:mod:`kbts.site_repair`). Site frame [m, rad].
"""
from __future__ import annotations

import fcl
import numpy as np

from kbts.arm_probes import _Boxes, _boxes_meet, _capsules_meet, _half, _overlaps, _ProbeShapes
from kbts.collision_shapes import _box
from kbts.program_order import LEVEL_TOL


def own_contacts(prober, pose, bricks, among: np.ndarray | None = None) -> list[tuple[int, int]]:
    """The pairs (a, b) of positions into ``bricks`` (layout indices of one stop) where brick
    a's place move from the vehicle ``pose`` (x, y, yaw) touches brick b built (module
    docstring), b not above a (its underside at most ``LEVEL_TOL`` higher: a brick above is
    laid after a wherever the order follows its levels, and the move down onto a brick meets
    every brick over it, thousands of pairs that say nothing); ``among`` ((n,) bool over
    ``bricks``): instead, only the pairs whose b is marked, whatever its height (the bricks an
    order lays before lower ones: :func:`early`); ``prober``: a
    :class:`kbts.arm_probes._Prober` of the plan (it keeps the moves it solves, for the check
    after). The cull runs over all the stop's probes and bricks at once (:func:`candidate_pairs`),
    FCL on the pairs it keeps."""
    idx = [int(i) for i in bricks]
    if len(idx) < 2:
        return []
    prober.solve(pose, idx)
    geo = [prober.brick_geometry(i) for i in idx]
    boxes = _Boxes.of([g[1] for g in geo], [_half(g[0]) for g in geo], [g[2] for g in geo])
    b = prober.b
    bottom = np.asarray(b.z[idx] - 0.5 * b.height[idx], float)
    solved = [prober.geometry(pose, i) for i in idx]
    cand = candidate_pairs([g[1] for g in solved], boxes, bottom, among)
    pairs: list[tuple[int, int]] = []
    request = fcl.CollisionRequest()
    probes: dict[int, list] = {}
    objs: dict[int, tuple] = {}
    for a, bq in cand:
        if a not in probes:
            probes[a] = [prober.fcl_probe(item) for item in solved[a][0]]
        if bq not in objs:
            objs[bq] = _box(*geo[bq])
        ob = objs[bq][0]
        if any(fcl.collide(p[0], ob, request, fcl.CollisionResult()) > 0 for p in probes[a]):
            pairs.append((a, bq))
    return pairs


def candidate_pairs(shapes: list[_ProbeShapes], boxes: _Boxes, bottom: np.ndarray,
                    among: np.ndarray | None = None) -> list[tuple[int, int]]:
    """The (a, b) pairs, sorted, where a probe of place move a (``shapes[a]``) may touch box b
    (``boxes``, one per move, in the same order) with b not above a (``bottom`` [m]: each box's
    underside; b's at most ``LEVEL_TOL`` above a's; or, given ``among``, b marked there) and
    b != a: the cull of
    :func:`kbts.arm_probes._may_touch` (each box as the cube of its half diagonal against
    each probe's axis-aligned box, then a capsule's slab test against the box grown by its
    radius and the held brick's separating axes, all grown by ``CULL_EPS``: conservative), over
    every probe of every move at once."""
    caps = [sh.capsule_arrays for sh in shapes]
    kc = np.array([c[2].shape[0] for c in caps], np.int64)
    A = np.concatenate([c[0] for c in caps], axis=1)
    B = np.concatenate([c[1] for c in caps], axis=1)
    r = np.concatenate([c[2] for c in caps])
    cap_of = np.repeat(np.arange(len(shapes)), kc)
    held = [np.asarray(sh.held, float).reshape(-1, 3) for sh in shapes]
    kh = np.array([len(h) for h in held], np.int64)
    H = np.concatenate(held, axis=0).T if len(held) else np.zeros((3, 0))
    held_of = np.repeat(np.arange(len(shapes)), kh)
    half = np.array([_half(sh.size) for sh in shapes], float).T  # (3, moves)
    yaw = np.array([sh.yaw for sh in shapes], float)
    out: set[tuple[int, int]] = set()

    def keep(rows, cols, of):
        own = of[rows]
        ok = (cols != own) & (among[cols] if among is not None else bottom[cols] <= bottom[own] + LEVEL_TOL)
        return rows[ok], cols[ok]

    rows, cols = keep(*_overlaps(np.minimum(A, B) - r, np.maximum(A, B) + r, boxes), cap_of)
    if len(rows):
        meet = _capsules_meet(A, B, r, rows, boxes, cols)
        out.update(zip(cap_of[rows[meet]].tolist(), cols[meet].tolist()))
    hr = np.sqrt((half * half).sum(axis=0))[held_of]
    rows, cols = keep(*_overlaps(H - hr, H + hr, boxes), held_of)
    if len(rows):
        a = held_of[rows]
        c, ee, yw = boxes.c, boxes.e, boxes.yaw
        meet = _boxes_meet(half[:, a], np.cos(yaw[a]), np.sin(yaw[a]), c[0, cols] - H[0, rows],
                           c[1, cols] - H[1, rows], c[2, cols] - H[2, rows], ee[0, cols], ee[1, cols], ee[2, cols],
                           np.cos(yw[cols]), np.sin(yw[cols]))
        out.update(zip(a[meet].tolist(), cols[meet].tolist()))
    return sorted(out)


def early(bricks, order, layout) -> np.ndarray:
    """(n,) bool over ``bricks`` (layout indices): the bricks the laying ``order`` (the same
    indices, reordered) lays before a brick of a lower level (its underside more than
    ``LEVEL_TOL`` lower): a later place move may come down beside or under them."""
    b = layout.bricks
    pos = {int(i): k for k, i in enumerate(bricks)}
    bottom = np.array([float(b.z[i] - 0.5 * b.height[i]) for i in order])
    later_low = np.minimum.accumulate(np.r_[bottom[::-1], np.inf])[::-1][1:]  # lowest underside after each
    out = np.zeros(len(pos), bool)
    out[[pos[int(i)] for i in order]] = bottom > later_low + LEVEL_TOL
    return out
