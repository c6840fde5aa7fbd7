"""Reflector posts for the stops whose pallets hide the laser's view (:mod:`kbts.site`).

With ``reflectors: "auto"`` the posts are proposed before any pallet stands
(:func:`kbts.site_localization.site_localiser`), and a pallet spot that hides a reflector a stop
needs is taken only when every admissible spot does (:func:`kbts.pallet_place._place_pallet`;
duplex Level 2, a small room: stop S31 then saw 1 reflector). For such a stop the crew sets one
post more: :func:`posts_for_pallets` checks each stop on arrival as the program does (the walls
built before it, every pallet whose life covers it, deck plus full stack of its brick,
:func:`kbts.program._occluders_at`) and proposes posts (:func:`kbts.site_localization.propose_posts`)
for those that do not localise, added to the plan's reflectors and posts."""
from __future__ import annotations

from dataclasses import replace

import numpy as np
from scipy.sparse import csr_matrix

from kbts.site_localization import POSTS_WARNING, post_candidates, propose_posts
from kbts.site_world import wall_occluders
from motion.localization import Occluder


def _stops_occluders(ctx, out, k: int, laid: np.ndarray) -> list:
    from kbts.stack import full_stack_height

    order = {st.id: j for j, st in enumerate(out.stations)}
    occ = wall_occluders(ctx.plan, ctx.layout, laid)
    for p in out.pallets:
        first, last = out.pallet_life.get(p.id, (None, None))
        if first is None or not (order[first] <= k <= order[last]):
            continue
        occ.append(Occluder(p.id, np.asarray(p.footprint(), float),
                            p.z + full_stack_height(p.type, ctx.catalog.brick(p.brick).height)))
    return occ


def posts_for_pallets(ctx, out) -> int:
    """Posts added to ``out`` (a :class:`kbts.site_plan.SitePlan` of ``ctx``) so that every stop
    that localises without its pallets does with them; returns how many (0 unless
    ``reflectors: "auto"``)."""
    loc = ctx.loc
    if loc is None or ctx.opts.reflector_mode != "auto" or not out.stations:
        return 0
    index = {str(bid): i for i, bid in enumerate(ctx.layout.bricks.id)}
    laid = np.zeros(ctx.n, bool)
    added = []
    cands = post_candidates(ctx.plan, loc.mount[2])
    for k, st in enumerate(out.stations):
        pose = np.array([[st.x, st.y, st.yaw]])
        occ = _stops_occluders(ctx, out, k, laid)
        if loc.admissible(pose, wall_occluders(ctx.plan, ctx.layout, laid))[0] and not loc.admissible(pose, occ)[0]:
            posts, _ = propose_posts(loc, pose, csr_matrix(np.ones((1, 1), np.float32)), occ, cands)
            if len(posts):
                loc = replace(loc, reflectors=np.r_[loc.reflectors, posts])
                added.append(posts)
        laid[[index[b] for b in st.bricks if b in index]] = True
    if not added:
        return 0
    new = np.vstack(added)
    ctx.loc = loc
    out.reflectors = loc.reflectors
    out.reflector_posts = new if out.reflector_posts is None else np.r_[out.reflector_posts, new]
    out.warnings.append(f"{len(new)} more {POSTS_WARNING} for stop(s) whose pallets hide the laser's view "
                        "(no other spot for them)")
    return len(new)


__all__ = ["posts_for_pallets"]
