"""Local repair of arm collisions (kbts.site_repair): a colliding brick moves, with what must
move along, to another stop it is clear from; the build order holds; stops that cannot take it
are not used; a new stop is inserted when no stop of the plan will do."""
from __future__ import annotations

import numpy as np
from scipy.sparse import csr_matrix

from kbts.site_repair import repair_collisions
from tests.kbts.test_site_stations import _check_plan_valid, _greedy_trap


def _two_stop_plan():
    layout, reach, poses, ref, world_at = _greedy_trap()
    from kbts.station_search import optimise_stations
    from kbts.stations import _plan_stations

    greedy = _plan_stations(layout, reach, poses, ref, world_at)
    best, _ = optimise_stations(layout, reach, poses, ref, world_at, None, greedy, time_budget=30.0)
    return layout, reach, poses, best


def test_a_colliding_brick_moves_to_a_stop_it_is_clear_from_and_the_order_holds():
    layout, reach, poses, (order, sets, lintel_at) = _two_stop_plan()
    assert len(order) == 2
    b = layout.bricks
    x = b.x
    # a brick of the first stop that the second stop reaches too (4.3 m <= x <= 5.5 m), low down
    k0 = 0
    mine = sets[k0]
    shared = mine[(x[mine] >= 4.6) & (x[mine] <= 5.3)]
    i = int(shared[np.argmin(b.z[shared])])
    probed = []

    def probe(pose, brick, built, lset, j):
        probed.append((brick, j))
        assert not built[brick]  # the brick itself is not yet built when it is laid
        return "link E-G touches brick X" if (brick == i and j == k0) else None

    reach_ok = reach.tolil()
    reach_ok[order[k0], i] = False  # the pair found to collide
    new_order, new_sets, _, stuck = repair_collisions(layout, reach_ok.tocsr(), poses, list(order), list(sets),
                                                      dict(lintel_at), [(k0, i)], probe,
                                                      stop_ok=lambda c, laid: True)
    assert stuck == []
    assert probed and probed[0][0] == i and probed[0][1] != k0
    where = next(k for k, s in enumerate(new_sets) if i in s)
    assert new_order[where] != order[k0]
    _check_plan_valid(layout, reach, new_order, new_sets)
    assert sum(len(s) for s in new_sets) == len(b)


def test_a_brick_no_stop_takes_clear_is_reported_not_moved():
    layout, reach, poses, (order, sets, lintel_at) = _two_stop_plan()
    i = int(sets[0][0])
    new_order, new_sets, _, stuck = repair_collisions(layout, reach, poses, list(order), list(sets), dict(lintel_at),
                                                      [(0, i)], lambda *a: "gripper touches pallet P1",
                                                      stop_ok=lambda c, laid: True)
    assert stuck == [i]
    assert [list(s) for s in new_sets] == [list(s) for s in sets]


def test_a_new_stop_is_inserted_when_no_stop_of_the_plan_will_do():
    """Only a third candidate, not in the plan, is clear: the brick (and what rests on it at its
    stop) is laid from a new stop right after its own, and the order holds."""
    layout, reach, poses, (order, sets, lintel_at) = _two_stop_plan()
    b = layout.bricks
    extra = np.ones((1, reach.shape[1]), bool)  # a candidate reaching every brick
    reach3 = csr_matrix(np.vstack([reach.toarray(), extra]))
    poses3 = np.vstack([poses, [[5.0, -2.5, 0.0]]])
    new_c = reach3.shape[0] - 1
    k0 = 0
    i = int(sets[k0][np.argmax(b.z[sets[k0]])])  # a top brick: nothing rests on it

    def probe(pose, brick, built, lset, j):
        return None if np.allclose(pose, poses3[new_c]) else "wrist touches brick Z"

    new_order, new_sets, _, stuck = repair_collisions(layout, reach3, poses3, list(order), list(sets),
                                                      dict(lintel_at), [(k0, i)], probe,
                                                      stop_ok=lambda c, laid: True)
    assert stuck == []
    assert new_order == [order[0], new_c, order[1]]
    assert list(new_sets[1]) == [i]
    _check_plan_valid(layout, reach3, new_order, new_sets)


def test_the_brick_it_touches_is_laid_later_when_the_brick_cannot_move():
    """The greedy's three stops; brick i (stop 1) touches built brick x (stop 0) and is clear
    from nowhere else: x and what rests on it at stops 0 and 1 go to stop 2, after i."""
    layout, reach, poses, ref, world_at = _greedy_trap()
    from kbts.stations import _plan_stations

    order, sets, lintel_at = _plan_stations(layout, reach, poses, ref, world_at)
    assert len(order) == 3
    b = layout.bricks
    wide = reach.toarray()
    wide[order[2]] = True  # stop 2 reaches everything (so what moves with x is reachable)
    reach = csr_matrix(wide)
    x = int(sets[0][np.argmax(b.x[sets[0]])])  # the end of stop 0's stretch
    i = int(sets[1][0])

    def probe(pose, brick, built, lset, j):
        if brick == i:
            return "link C-F touches brick X" if (j != 1 or built[x]) else None
        return None

    new_order, new_sets, _, stuck = repair_collisions(layout, reach, poses, list(order), list(sets), dict(lintel_at),
                                                      [(1, i)], probe, stop_ok=None, blockers={i: x})
    assert stuck == []
    assert x in new_sets[2] and x not in new_sets[0] and i in new_sets[1]
    _check_plan_valid(layout, reach, new_order, new_sets)


def test_a_stop_that_takes_bricks_from_a_later_one_must_still_drive_out():
    # The raytracer floor plan (shared/realworld/cad) failed at its routes: a repair moved bricks
    # to an earlier stop standing in the gap of a wall, which then closed round the vehicle
    # ("the vehicle at S5 overlaps W3#2"). The earlier stop is checked with its new bricks built.
    layout, reach, poses, (order, sets, lintel_at) = _two_stop_plan()
    b = layout.bricks
    later = sets[1]
    first_reach = reach.tocsr()[order[0]].indices
    shared = later[np.isin(later, first_reach)]
    i = int(shared[np.argmin(b.z[shared])])
    reach_ok = reach.tolil()
    reach_ok[order[1], i] = False  # the pair found to collide
    reach_ok = reach_ok.tocsr()

    def probe(pose, brick, built, lset, j):
        return "link E-G touches brick X" if (brick == i and j == 1) else None

    asked = []

    def boxed_in(c, laid):
        asked.append((c, bool(laid[i])))
        return c != order[0]

    for leaves_ok, moved in ((None, True), (boxed_in, False)):
        new_order, new_sets, _, stuck = repair_collisions(layout, reach_ok, poses, list(order), list(sets),
                                                          dict(lintel_at), [(1, i)], probe,
                                                          stop_ok=lambda c, laid: True, leaves_ok=leaves_ok)
        at_first = i in new_sets[0] and new_order[0] == order[0]
        assert at_first == moved
    assert (order[0], True) in asked  # asked with the moved brick built


def test_a_stop_whose_arm_touches_the_vehicle_moves_whole_instead_of_splitting():
    # A 2.24 m wall without localisation: from the greedy's one stop five bricks touched the
    # vehicle's own applicator, and the repair spread them over two new stops (3 stops); the
    # same stop a little further along lays them all clear.
    import json

    from kbts.catalog import Catalog
    from kbts.layout import layout_plan
    from kbts.site import plan_site_work
    from kbts.spec import check_plan, parse_plan
    from motion.robot import load_robot

    cat = Catalog.from_seed()
    doc = {"schema": "wallbuilder/plan@1", "units": "mm", "name": "short wall",
           "defaults": {"brick": "uk-215x102.5x65", "mortar": "m4", "thickness": 102.5},
           "walls": [{"id": "W1", "start": [0, 0], "end": [2240, 0], "height": 450}]}
    plan = parse_plan(json.loads(json.dumps(doc)))
    check_plan(plan, cat)
    # (the fewest stops: the repair's choice is what is checked, not a split for time)
    sp = plan_site_work(plan, layout_plan(plan, cat), cat, load_robot(),
                        options={"reflectors": "off", "stops": "fewest"})
    assert len(sp.stations) == 1
    assert sp.collisions == []


def test_a_stop_moves_whole_only_where_its_colliding_bricks_probe_clear():
    from kbts.site_reseat import RESEAT_RADIUS, reseat_colliding_stops

    # one stop (candidate 0) laying bricks 0-3; candidates 1 (0.6 m away) and 2 (beyond the
    # radius) reach them all, candidate 3 (0.3 m away) all but brick 3
    poses = np.array([[0.0, 0.0, 0.0], [0.6, 0.0, 0.0], [RESEAT_RADIUS + 0.5, 0.0, 0.0], [0.3, 0.0, 0.0]])
    reach = csr_matrix(np.array([[1, 1, 1, 1], [1, 1, 1, 1], [1, 1, 1, 1], [1, 1, 1, 0]], bool))
    order, sets, n = [0], [np.arange(4)], 4
    probed = []

    def probe_clear_at(c):
        def probe(pose, brick, built, lset, j):
            probed.append((tuple(pose), brick))
            assert not built[brick] and built[:brick].all()  # the stop's bricks before it are built
            return None if np.allclose(pose, poses[c]) else "link E-G touches applicator"
        return probe

    ok = (lambda c, laid: True)
    seq, moved = reseat_colliding_stops(reach, poses, order, sets, {}, [(0, 2)], probe_clear_at(1), ok, ok, n, 0)
    assert moved == {0} and seq == [1]
    assert all(p != tuple(poses[3]) for p, _ in probed)  # candidate 3 does not reach brick 3
    seq, moved = reseat_colliding_stops(reach, poses, order, sets, {}, [(0, 2)], probe_clear_at(2), ok, ok, n, 0)
    assert moved == set() and seq == [0]  # clear only beyond the radius: another stop's work
    seq, moved = reseat_colliding_stops(reach, poses, order, sets, {}, [(0, 2)], probe_clear_at(1), ok,
                                        lambda c, laid: c != 1, n, 0)
    assert moved == set() and seq == [0]  # the vehicle there could not drive out
