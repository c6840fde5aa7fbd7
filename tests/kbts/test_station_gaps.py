"""Rule ``entry-gap`` (kbts.station_gaps): the unbuilding opens a room's entry gap on purpose
where a stop inside the room would take more than any stop it can reach, and the gap's cone is
laid from outside after the room's stop."""
from __future__ import annotations

import numpy as np
from scipy.sparse import csr_matrix

from kbts.catalog import Catalog
from kbts.layout import layout_plan
from kbts.site_world import built_walls, connected_to
from kbts.spec import check_plan, parse_plan
from kbts.station_gaps import EntryGaps
from kbts.stations import _plan_stations, _support_matrix
from motion.site_map import Footprint, SiteMap

CAT = Catalog.from_seed()


def _room_behind_a_wall():
    """A 4 m wall, 0.75 m high (10 courses), across a site 4.6 m wide: the vehicle (1.6 x 1.0 m)
    cannot get round its ends, so north of it is a room once the wall stands. Stops: N in the
    room (reaches every brick), S1 south-west (x <= 2.2 m), S3 south of the middle (0.3-3.2 m,
    the longest stretch). Unbuilding without the rule, S3 takes the most first, then S1 opens
    the west end and N takes the rest: N, S1, S3 (3 stops). The gap at the west end has its
    whole cone within S1's reach: N lays all but it, then S1 the gap and its cone (2 stops; no
    single stop reaches every brick from where it can get out, so 2 is the optimum)."""
    plan = parse_plan({"schema": "wallbuilder/plan@1", "units": "mm", "name": "room-gap",
                       "defaults": {"brick": "uk-215x102.5x65", "mortar": "m4", "thickness": 102.5},
                       "walls": [{"id": "A", "start": [0, 0], "end": [4000, 0], "height": 750}]})
    check_plan(plan, CAT)
    layout = layout_plan(plan, CAT)
    x = layout.bricks.x
    fp = Footprint(1.6, 1.0)
    boundary = [(-0.3, -4.0), (4.3, -4.0), (4.3, 4.0), (-0.3, 4.0)]

    def world_at(laid, extra=()):
        return SiteMap(built_walls(plan, layout, laid) + list(extra), fp, boundary=boundary)

    reach = csr_matrix(np.array([np.ones(len(x), bool), x <= 2.2, (x >= 0.3) & (x <= 3.2)]))
    poses = np.array([[2.0, 1.2, np.pi / 2], [0.9, -1.2, 0.0], [1.75, -1.2, 0.0]])
    return plan, layout, reach, poses, np.array([2.0, -3.0, 0.0]), world_at, fp


def test_the_entry_gap_rule_saves_the_greedys_extra_stop():
    plan, layout, reach, poses, ref, world_at, fp = _room_behind_a_wall()
    n = len(layout.bricks)
    finished = world_at(np.ones(n, bool))
    assert not connected_to(finished, ref, poses[:1])[0]  # N is shut in by the finished wall
    plain = _plan_stations(layout, reach, poses, ref, world_at)
    assert plain[0] == [0, 1, 2]
    gaps = EntryGaps(plan, fp.width, poses, ref, finished)
    assert gaps.in_room.tolist() == [True, False, False]
    order, sets, _ = _plan_stations(layout, reach, poses, ref, world_at, gaps=gaps)
    assert order == [0, 1] and gaps.opened == 1 and gaps.given_up == 0
    # a valid plan: every brick once, from a stop reaching it, after what it rests on, and each
    # stop free and connected to the open site in the world it leaves
    b = layout.bricks
    stop_of = np.full(n, -1)
    for k, s in enumerate(sets):
        assert reach[order[k]].toarray()[0][s].all()
        stop_of[s] = k
    assert (stop_of >= 0).all() and sum(len(s) for s in sets) == n
    for i in range(n):
        for s_ in b.supports_of(i):
            if s_ < n:
                assert stop_of[s_] <= stop_of[i]
    laid = np.zeros(n, bool)
    for c, s in zip(order, sets):
        laid[s] = True
        world = world_at(laid)
        assert not world.collides(*poses[c]) and connected_to(world, ref, poses[c][None])[0]
    # the room's stop left the west end open: S1 lays the gap (the first course there) and its cone
    first = b.course[sets[1]] == b.course.min()
    assert first.any() and b.x[sets[1]][first].min() < 0.2


def test_a_stretchs_cone_is_what_rests_on_it_transitively():
    """The cones of the stretches (kbts.station_gaps.EntryGaps.cones): each holds its own first-
    course bricks and everything resting on them, racked out half a brick a course; nothing else."""
    plan, layout, reach, poses, ref, world_at, fp = _room_behind_a_wall()
    n = len(layout.bricks)
    gaps = EntryGaps(plan, fp.width, poses, ref, world_at(np.ones(n, bool)))
    sup, _ = _support_matrix(layout)
    dep = sup.T.tocsr()
    centres, cone = gaps.cones(layout, dep)
    assert len(centres) >= 10 and cone.shape == (len(centres), sup.shape[0])
    for j in (0, len(centres) // 2, len(centres) - 1):
        got = set(cone.indices[cone.indptr[j]:cone.indptr[j + 1]].tolist())
        # a breadth-first walk of what rests on the stretch's own bricks gives the same set
        seed = [i for i in got if not any(int(s_) in got for s_ in layout.bricks.supports_of(i) if s_ < n)]
        seen, todo = set(seed), list(seed)
        while todo:
            i = todo.pop()
            for d in dep.indices[dep.indptr[i]:dep.indptr[i + 1]].tolist():
                if d not in seen:
                    seen.add(d)
                    todo.append(d)
        assert seen == got
