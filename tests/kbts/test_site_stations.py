"""Stations chosen as a whole (issue 17 §1): the search over the greedy finds the optimum where
the greedy does not, and the lower bound is a bound (no plan beats it)."""
from __future__ import annotations

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as hst
from scipy.sparse import csr_matrix

from kbts.catalog import Catalog
from kbts.layout import layout_plan
from kbts.spec import check_plan, parse_plan
from kbts.site_types import SiteError
from kbts.station_search import optimise_stations
from kbts.stations import _plan_stations, cover_lower_bound, packing_lower_bound
from motion.site_map import Footprint, SiteMap

CAT = Catalog.from_seed()


def _one_wall(name: str, length_mm: float, height_mm: float):
    """(plan, layout) of one half-brick stretcher wall A from (0, 0) along +x."""
    plan = parse_plan({"schema": "wallbuilder/plan@1", "units": "mm", "name": name,
                       "defaults": {"brick": "uk-215x102.5x65", "mortar": "m4", "thickness": 102.5},
                       "walls": [{"id": "A", "start": [0, 0], "end": [length_mm, 0], "height": height_mm}]})
    check_plan(plan, CAT)
    return plan, layout_plan(plan, CAT)



def _greedy_trap():
    """A 10 m wall, 0.6 m high, and three stops: A reaches x <= 5.5 m, B x >= 4.3 m, C the
    middle 1.5-8.5 m. Unbuilding, C takes the most first (its stretch is the longest) and then
    A and B are both still needed: 3 stops. A then B lay it all (A's bricks rack back to 4.5 m
    at the bottom course, within B's reach): 2 stops, and no single stop reaches every brick,
    so 2 is the optimum."""
    plan, layout = _one_wall("trap", 10000, 600)
    x = layout.bricks.x
    reach = csr_matrix(np.array([x <= 5.5, x >= 4.3, (x >= 1.5) & (x <= 8.5)]))
    poses = np.array([[2.75, -1.5, 0.0], [7.2, -1.5, 0.0], [5.0, -1.5, 0.0]])
    world = SiteMap([], Footprint(1.6, 1.0), boundary=[(-5, -5), (15, -5), (15, 5), (-5, 5)])
    return layout, reach, poses, np.array([5.0, -4.0, 0.0]), (lambda laid, extra=(): world)


def _check_plan_valid(layout, reach, order, sets):
    b = layout.bricks
    n = len(b)
    pos = np.full(n, -1)
    k = 0
    for c, s in zip(order, sets):
        assert reach[c].toarray()[0][s].all()  # every brick from a stop that reaches it
        pos[s] = np.arange(k, k + len(s))
        k += len(s)
    assert (pos >= 0).all() and len(np.unique(pos)) == n
    for i in range(n):
        for s in b.supports_of(i):
            if s < n:
                assert pos[s] < pos[i]


def test_the_search_finds_the_optimum_where_the_greedy_does_not():
    layout, reach, poses, ref, world_at = _greedy_trap()
    greedy = _plan_stations(layout, reach, poses, ref, world_at)
    assert len(greedy[0]) == 3 and 2 in greedy[0]  # the trap works: C, then A and B
    best, tried = optimise_stations(layout, reach, poses, ref, world_at, None, greedy, time_budget=30.0)
    lower, how = cover_lower_bound(reach)
    assert lower == 2 and how.startswith("set cover") and how.endswith("(optimal)")
    assert len(best[0]) == lower
    assert sorted(best[0]) == [0, 1]
    _check_plan_valid(layout, reach, best[0], best[1])


def test_bounds_never_exceed_a_feasible_plan():
    layout, reach, poses, ref, world_at = _greedy_trap()
    assert packing_lower_bound(reach) <= 2
    rng = np.random.default_rng(5)
    for _ in range(20):  # random reach sets: the bound is at most any cover's size
        r = rng.random((8, 40)) < 0.3
        r[rng.integers(0, 8, 40), np.arange(40)] = True
        lb, _ = cover_lower_bound(csr_matrix(r))
        assert packing_lower_bound(csr_matrix(r)) <= lb
        # a greedy cover is a cover: never below the bound
        left, used = np.ones(40, bool), 0
        while left.any():
            c = int(np.argmax((r & left).sum(axis=1)))
            left &= ~r[c]
            used += 1
        assert lb <= used


def test_the_bound_on_a_subset_of_the_bricks_is_still_a_bound():
    """Above MILP_MAX_BRICKS the cover is solved for the rarest-reached bricks and a spread of
    the rest: never more than a feasible cover of all of them, and it keeps the rare ones (a
    brick one stop alone reaches forces that stop)."""
    from kbts.stations import MILP_MAX_BRICKS

    rng = np.random.default_rng(11)
    n_b, n_c = 3 * MILP_MAX_BRICKS, 30
    r = rng.random((n_c, n_b)) < 0.2
    r[rng.integers(0, n_c, n_b), np.arange(n_b)] = True
    loners = np.arange(n_c) * 7 + 3  # brick 7c + 3 is reached by stop c alone: all 30 are needed
    r[:, loners] = False
    r[np.arange(n_c), loners] = True
    lb, how = cover_lower_bound(csr_matrix(r))
    assert "of" in how and lb == n_c


def test_the_search_replaying_the_unbuilding_finds_the_optimum_too():
    """With the greedy's unbuilding trace the search's repairs replay the steps before the
    dropped stop instead of planning them again: the same optimum, a valid plan."""
    layout, reach, poses, ref, world_at = _greedy_trap()
    trace: list = []
    greedy = _plan_stations(layout, reach, poses, ref, world_at, trace=trace)
    assert [int(t[0]) for t in trace][::-1] == [int(c) for c in greedy[0]]  # unbuilding order
    best, tried = optimise_stations(layout, reach, poses, ref, world_at, None, (*greedy, trace), time_budget=30.0)
    assert sorted(best[0]) == [0, 1] and tried >= 1
    _check_plan_valid(layout, reach, best[0], best[1])


def test_the_stop_elimination_drops_the_greedys_extra_stop():
    """The greedy's sequence A, B, C: without C every brick still has a stop reaching it, laid
    in order (A's before B's above them): the elimination finds it exactly, with no LNS repair."""
    from kbts.station_search import eliminate_stops

    layout, reach, poses, ref, world_at = _greedy_trap()
    greedy = _plan_stations(layout, reach, poses, ref, world_at)
    order, sets, lints, tries = eliminate_stops(layout, reach, poses, ref, world_at, None, *greedy)
    assert len(order) == 2 and 2 not in order and tries >= 1
    _check_plan_valid(layout, reach, order, sets)
    best, tried = optimise_stations(layout, reach, poses, ref, world_at, None, greedy, time_budget=30.0,
                                    max_repairs=0)
    assert sorted(best[0]) == [0, 1] and tried == 0


def test_the_search_is_bounded_by_work_and_reports_its_time_cap():
    """The same stations whatever the clock allows (the work budget decides); a search cut by
    the time cap says so and still returns a valid plan."""
    layout, reach, poses, ref, world_at = _greedy_trap()
    greedy = _plan_stations(layout, reach, poses, ref, world_at)
    runs = []
    for budget in (30.0, 300.0):
        info: dict = {}
        best, tried = optimise_stations(layout, reach, poses, ref, world_at, None, greedy, time_budget=budget,
                                        max_repairs=5, info=info)
        assert not info["time_capped"]
        runs.append((list(best[0]), [s.tolist() for s in best[1]], tried))
    assert runs[0] == runs[1]
    info = {}
    best, tried = optimise_stations(layout, reach, poses, ref, world_at, None, greedy, time_budget=0.0, info=info)
    assert info["time_capped"] and tried == 0
    _check_plan_valid(layout, reach, best[0], best[1])


def _wall_across_the_site():
    """A 3 m wall, 1.2 m high, across a site 3.6 m wide: the vehicle (1.6 x 1.0 m) cannot get
    round its ends. The open site (``ref``) is south of it. Stops: N north of the middle
    (reaches every brick), S1 and S2 south (x <= 1.6 m, x >= 1.4 m). N reaches it all, so the
    plain set cover is 1; but a top brick's supports span the wall (the running bond spreads
    them half a brick per course), so once they stand N is cut off from the open site, and no
    plan can lay a top brick from N: with access the bound is 2."""
    from kbts.site_world import built_walls

    plan, layout = _one_wall("across", 3000, 1200)
    x = layout.bricks.x
    reach = csr_matrix(np.array([np.ones(len(x), bool), x <= 1.6, x >= 1.4]))
    poses = np.array([[1.5, 1.2, 0.0], [0.8, -1.2, 0.0], [2.2, -1.2, 0.0]])
    fp = Footprint(1.6, 1.0)
    boundary = [(-0.3, -4.0), (3.3, -4.0), (3.3, 4.0), (-0.3, 4.0)]

    def world_at(laid, extra=()):
        return SiteMap(built_walls(plan, layout, laid) + list(extra), fp, boundary=boundary)

    return layout, reach, poses, np.array([1.5, -3.0, 0.0]), world_at


def test_the_bound_counts_only_stops_the_vehicle_can_get_to():
    from kbts.station_bounds import access_restricted

    layout, reach, poses, ref, world_at = _wall_across_the_site()
    plain, _ = cover_lower_bound(reach)
    assert plain == 1

    def restrict(rows, rt):
        return access_restricted(layout, rt, rows, poses, ref, world_at)

    honest, how = cover_lower_bound(reach, restrict=restrict)
    assert honest == 2 and "access" in how
    # still a bound: the planner's own plan (which keeps the access rule) is no shorter
    order, sets, _ = _plan_stations(layout, reach, poses, ref, world_at)
    assert len(order) >= honest
    _check_plan_valid(layout, reach, order, sets)


def test_the_caps_bound_counts_access_on_the_top_course():
    """The caps (what nothing rests on) of the wall across the site are its top course; N,
    which reaches every brick, is cut off from the open site once a cap's supports stand, so
    the caps' cover is 2 (the plain cover 1), and the planner's plan is no shorter."""
    from kbts.station_bounds import cap_cover_bound, cap_rows

    layout, reach, poses, ref, world_at = _wall_across_the_site()
    b = layout.bricks
    caps = cap_rows(layout)
    top = b.z + b.height / 2
    assert len(caps) and np.allclose(top[caps], top.max())
    assert set(caps.tolist()) == set(np.flatnonzero(np.isclose(top, top.max())).tolist())
    lb, how = cap_cover_bound(layout, reach, poses, ref, world_at)
    assert lb == 2 and how.startswith("caps") and "access" in how
    order, sets, _ = _plan_stations(layout, reach, poses, ref, world_at)
    assert len(order) >= lb
    # without the wall in the way (every stop connected), the caps need only N
    free = SiteMap([], Footprint(1.6, 1.0), boundary=[(-5, -5), (15, -5), (15, 5), (-5, 5)])
    assert cap_cover_bound(layout, reach, poses, ref, lambda laid, extra=(): free)[0] == 1


def test_a_sill_under_a_lintel_is_no_cap():
    """The bricks under an opening rest nothing but must come before its lintel: not caps; the
    caps are the wall's top course only."""
    from kbts.station_bounds import cap_rows

    plan = parse_plan({"schema": "wallbuilder/plan@1", "units": "mm", "name": "window",
                       "defaults": {"brick": "uk-215x102.5x65", "mortar": "m4", "thickness": 102.5},
                       "walls": [{"id": "A", "start": [0, 0], "end": [3000, 0], "height": 1800,
                                  "openings": [{"id": "W1", "kind": "window", "offset": 1011.25, "width": 910, "sill": 600,
                                                "head": 1350}]}]})
    check_plan(plan, CAT)
    layout = layout_plan(plan, CAT)
    b = layout.bricks
    top = b.z + b.height / 2
    caps = cap_rows(layout)
    assert len(layout.lintels) == 1
    assert set(caps.tolist()) == set(np.flatnonzero(np.isclose(top, top.max())).tolist())


def test_the_rollouts_alone_find_the_optimum():
    """Without the elimination and the LNS, the rollouts over the unbuilding (A or B taken
    first instead of C) find the two-stop plan: they change the sequence itself."""
    layout, reach, poses, ref, world_at = _greedy_trap()
    trace: list = []
    greedy = _plan_stations(layout, reach, poses, ref, world_at, trace=trace)
    assert len(greedy[0]) == 3
    info: dict = {}
    best, tried = optimise_stations(layout, reach, poses, ref, world_at, None, (*greedy, trace), time_budget=30.0,
                                    max_repairs=0, info=info, eliminate=False)
    assert tried == 0 and info["rollouts"] >= 1
    assert sorted(best[0]) == [0, 1]
    _check_plan_valid(layout, reach, best[0], best[1])


def test_the_unbuilding_weighs_its_gain_by_the_bricks_weights():
    """The unbuilding's gain is the weighted count of what a stop takes away (``weight``): all
    ones is the plain count (the same plan); weighting the bricks only A reaches (x < 1.5 m)
    makes A the first pick of the unbuilding (the build's last stop), and B lays the rest under
    it: 2 stops where the plain count takes C first and needs 3."""
    layout, reach, poses, ref, world_at = _greedy_trap()
    plain = _plan_stations(layout, reach, poses, ref, world_at)
    ones = _plan_stations(layout, reach, poses, ref, world_at, weight=np.ones(len(layout.bricks)))
    assert plain[0] == ones[0] and all(np.array_equal(a, b) for a, b in zip(plain[1], ones[1]))
    w = np.where(layout.bricks.x < 1.5, 10.0, 1.0)
    order, sets, _ = _plan_stations(layout, reach, poses, ref, world_at, weight=w)
    assert len(plain[0]) == 3 and order == [1, 0]
    _check_plan_valid(layout, reach, order, sets)


def test_the_search_keeps_every_stop_reachable_in_the_world_it_leaves():
    """On the wall across the site (the vehicle cannot get round it), whatever the search's
    moves did, each stop is free and connected to the open site once its bricks are laid."""
    from kbts.site_world import connected_to

    layout, reach, poses, ref, world_at = _wall_across_the_site()
    trace: list = []
    greedy = _plan_stations(layout, reach, poses, ref, world_at, trace=trace)
    best, _ = optimise_stations(layout, reach, poses, ref, world_at, None, (*greedy, trace), time_budget=60.0)
    _check_plan_valid(layout, reach, best[0], best[1])
    n = len(layout.bricks)
    laid = np.zeros(n, bool)
    for c, s in zip(best[0], best[1]):
        laid[s] = True
        world = world_at(laid)
        assert not world.collides(*poses[c])
        assert connected_to(world, ref, poses[c][None])[0]
    assert laid.all()


def _room_of_two_stops():
    """The 3 m wall across the site (1.2 m high, the vehicle cannot get round it), the vehicle
    walled in north of it once every brick stands (the top course closes the room's last gap):
    north stops N1 (x <= 1.6 m), N2 (x >= 1.4 m) and N3 (every brick but the top course), and
    S south of it (the top course only). The optimum is N3 then S; planned with N1 and N2 only
    (N3 left out of the pool) the unbuilding alternates them: 8 stops in the room."""
    from kbts.site_world import built_walls

    plan, layout = _one_wall("room", 3000, 1200)
    b = layout.bricks
    x, top = b.x, b.z + b.height / 2
    caps = np.isclose(top, top.max())
    fp = Footprint(1.6, 1.0)
    boundary = [(-0.3, -4.0), (3.3, -4.0), (3.3, 4.0), (-0.3, 4.0)]
    walled = SiteMap(built_walls(plan, layout, np.ones(len(x), bool)), fp, boundary=boundary)
    open_site = SiteMap([], fp, boundary=boundary)

    def world_at(laid, extra=()):
        return walled if np.asarray(laid).all() else open_site

    reach = csr_matrix(np.array([(x <= 1.6) & ~caps, (x >= 1.4) & ~caps, ~caps, caps]))
    poses = np.array([[0.8, 1.2, 0.0], [2.2, 1.2, 0.0], [1.5, 1.2, 0.0], [1.5, -1.2, 0.0]])
    return layout, reach, poses, np.array([1.5, -3.0, 0.0]), world_at, walled


def test_the_stops_are_grouped_by_the_room_they_stand_in():
    from kbts.station_search import stop_regions

    layout, reach, poses, ref, world_at = _wall_across_the_site()
    full = world_at(np.ones(len(layout.bricks), bool))
    in_wall = np.array([1.5, 0.0, 0.0])  # on the wall's line: the finished wall covers it
    stops = np.vstack([poses[[1, 0, 2]], in_wall, poses[0] + [0.3, 0.0, 0.0]])
    assert stop_regions(full, ref, stops) == [[0, 2], [1, 4], [3]]
    none_open = np.array([[1.5, 1.2, 0.0]])  # only a room's stop: the open site's group is empty
    assert stop_regions(full, ref, none_open) == [[], [0]]


def test_a_rooms_stops_replanned_at_once_where_no_single_drop_helps():
    """Region re-plan (kbts.station_search.region_stations): with N1 or N2 dropped alone the
    unbuilding falls back to N3 but keeps the other: 3 stops; with the room's stops dropped
    together it takes N3 alone: N3 then S, the optimum, a valid plan in which every stop is
    free and connected to the open site once its bricks are laid."""
    from kbts.site_world import connected_to
    from kbts.station_search import region_stations

    layout, reach, poses, ref, world_at, walled = _room_of_two_stops()
    pool = np.array([True, True, False, True])
    first = _plan_stations(layout, reach, poses, ref, world_at, pool=pool)
    assert len(first[0]) > 3 and set(first[0]) == {0, 1, 3}
    for k in (0, 1):
        without = pool.copy()
        without[k] = False
        assert len(_plan_stations(layout, reach, poses, ref, world_at, pool=without)[0]) == 3
    info: dict = {}
    best, _, tried = region_stations(layout, reach, poses, ref, world_at, None, first, None, lambda sol: sol,
                                     float("inf"), 0, info)
    assert [int(c) for c in best[0]] == [2, 3] and tried >= 1 and not info
    _check_plan_valid(layout, reach, best[0], best[1])
    laid = np.zeros(len(layout.bricks), bool)
    for c, s in zip(best[0], best[1]):
        laid[s] = True
        world = world_at(laid)
        assert not world.collides(*poses[c]) and connected_to(world, ref, poses[c][None])[0]


def test_region_replans_stay_within_their_budget():
    from kbts.station_search import region_stations

    layout, reach, poses, ref, world_at, _ = _room_of_two_stops()
    first = _plan_stations(layout, reach, poses, ref, world_at, pool=np.array([True, True, False, True]))
    best, _, tried = region_stations(layout, reach, poses, ref, world_at, None, first, None, lambda sol: sol,
                                     float("inf"), 0, {}, max_repairs=0)
    assert tried == 0 and best is first


def test_region_replans_go_round_the_groups_after_a_gain(monkeypatch):
    """After a re-plan that gains, the next re-plan drops the group after the one that gained
    (the groups formed again on the new plan), not the first group again; the re-plans end once
    every group of the incumbent has been tried without a gain (house, session 20: 29 -> 27
    stops within the same budget of 16 re-plans)."""
    import types

    import kbts.station_search as ss

    dropped: list[int] = []

    def regions(world, ref, stop_poses):  # no stop on the open site, each in a room of its own
        return [[]] + [[k] for k in range(len(stop_poses))]

    def plan(layout, reach, poses, ref, world_at, admissible=None, pool=None, trace=None, checks=None):
        seq = [10, 11, 12, 13] if not dropped else last[0]
        gone = [c for c in seq if not pool[c]]
        assert len(gone) == 1
        dropped.append(gone[0])
        if gone[0] == 11 and dropped.count(11) == 1:  # the one gain: the stop 11 re-planned away
            last[0] = [10, 12, 13]
            return [10, 12, 13], [np.array([k]) for k in range(3)], {}
        return list(seq) + [9], [np.array([k]) for k in range(len(seq) + 1)], {}  # one stop more: no gain

    last = [[10, 11, 12, 13]]
    monkeypatch.setattr(ss, "stop_regions", regions)
    monkeypatch.setattr(ss, "_plan_stations", plan)
    layout = types.SimpleNamespace(bricks=np.zeros(4))
    first = ([10, 11, 12, 13], [np.array([k]) for k in range(4)], {})
    best, _, tried = ss.region_stations(layout, None, np.zeros((14, 3)), None, lambda laid: None, None, first, None,
                                        lambda sol: sol, float("inf"), 0, {}, max_repairs=20)
    assert best[0] == [10, 12, 13]
    assert dropped == [10, 11, 13, 10, 12] and tried == 5


def test_reach_counts_from_the_column_form_equal_the_matrix_product():
    """The elimination's counts of bricks each candidate reaches (kbts.station_search._reach_count)
    are those of ``reach @ indicator`` (float32), repeats counted as in a column sum."""
    from kbts.station_search import _reach_count

    rng = np.random.default_rng(3)
    for _ in range(40):
        m, n = int(rng.integers(1, 30)), int(rng.integers(1, 50))
        r = csr_matrix(rng.random((m, n)) < 0.3)
        want = rng.random(n) < 0.5
        got = _reach_count(r, np.flatnonzero(want))
        assert got.dtype == np.float32 and np.array_equal(got, r @ want.astype(np.float32))
        cols = rng.integers(0, n, int(rng.integers(0, 8)))
        assert np.array_equal(_reach_count(r, cols), np.asarray(r[:, cols].sum(axis=1)).ravel())


def _random_site(seed: int):
    """A small random site: one wall (1.5-3.5 m long, 0.45-0.9 m high) across a site the
    vehicle cannot get round, the open site south of it, and 3-6 stops north or south of it
    (most south), each reaching the bricks of a random stretch (some only below the top
    course), every brick reached by a south stop (and perhaps by a north one: a room's stop,
    cut off once the wall stands)."""
    from kbts.site_world import built_walls

    rng = np.random.default_rng(seed)
    length = float(rng.uniform(1500, 3500))
    plan, layout = _one_wall(f"r{seed}", length, float(rng.choice([450, 600, 750, 900])))
    b = layout.bricks
    x, top = b.x, b.z + b.height / 2
    caps = np.isclose(top, top.max())
    m = int(rng.integers(3, 7))
    rows, poses = [], []
    for _ in range(m):
        a_, w = rng.uniform(-0.2, length / 1000), rng.uniform(0.9, length / 1000 + 0.4)
        row = (x >= a_) & (x <= a_ + w)
        if rng.random() < 0.3:
            row &= ~caps
        rows.append(row)
        side = 1.2 if poses and rng.random() < 0.3 else -1.2  # the first stop south
        poses.append([min(max(a_ + w / 2, 0.6), length / 1000 - 0.6), side, 0.0])
    r = np.array(rows)
    south = np.flatnonzero(np.array(poses)[:, 1] < 0)
    lost = ~r[south].any(axis=0)  # (every brick from the open side too: else mostly no plan)
    r[rng.choice(south, int(lost.sum())), np.flatnonzero(lost)] = True
    fp = Footprint(1.6, 1.0)
    boundary = [(-0.4, -4.0), (length / 1000 + 0.4, -4.0), (length / 1000 + 0.4, 4.0), (-0.4, 4.0)]

    def world_at(laid, extra=()):
        return SiteMap(built_walls(plan, layout, laid) + list(extra), fp, boundary=boundary)

    return layout, csr_matrix(r), np.array(poses), np.array([length / 2000, -3.0, 0.0]), world_at


@settings(max_examples=12, deadline=None)
@given(seed=hst.integers(0, 2**31 - 1))
def test_every_bound_is_at_most_the_stops_of_any_plan_found(seed):
    """The bounds are bounds (issue 17 §1, a property): on small random sites (the wall across
    the site, stops on both sides) the set cover with access restricted, the caps' cover and
    the exact search in build order (kbts.station_exact, on the access-restricted reach) never
    exceed the stops of the greedy's plan or of the search's, both valid plans; nor does the
    build-order MILP's bound the search reports on such small sites."""
    from hypothesis import assume

    from kbts.site_types import SiteError
    from kbts.station_bounds import access_restricted, cap_cover_bound, support_closure
    from kbts.station_exact import fewest_stops

    layout, reach, poses, ref, world_at = _random_site(seed)
    try:
        trace: list = []
        greedy = _plan_stations(layout, reach, poses, ref, world_at, trace=trace)
    except SiteError:
        assume(False)  # no plan keeps the access rule on this draw
    info: dict = {}  # (the time cap only shortens the search: any valid plan's stops bound the bounds)
    best, _ = optimise_stations(layout, reach, poses, ref, world_at, None, (*greedy, trace), time_budget=3.0,
                                info=info)
    _check_plan_valid(layout, reach, best[0], best[1])
    found = min(len(greedy[0]), len(best[0]))
    assert info.get("order_bound", 0) <= found  # the build-order MILP's (kbts.station_order)
    n = len(layout.bricks)

    def restrict(rows, rt):
        return access_restricted(layout, rt, rows, poses, ref, world_at, max_rows=n)

    cover, _ = cover_lower_bound(reach, restrict=restrict)
    caps, _ = cap_cover_bound(layout, reach, poses, ref, world_at)
    assert cover <= found and caps <= found
    rt, _ = restrict(np.arange(n), reach.T.tocsr())
    clo = support_closure(layout, np.arange(n))
    coo = clo.tocoo()
    keep = coo.col < n  # brick-on-brick precedence (lintels are every stop's)
    exact, seq, _ = fewest_stops(rt, coo.col[keep], coo.row[keep], k_max=found, node_limit=20_000)
    assert exact <= found
    from kbts.station_slices import slice_bound  # (slices without a shared candidate are summed; others left out)

    x = layout.bricks.x
    sliced, _, _ = slice_bound(layout, reach, [x < 0.5, x > x.max() - 0.5], k_max=found, node_limit=20_000,
                               restrict=restrict)
    assert sliced <= found


def _two_far_walls():
    """Two half-brick walls 1 m long and three courses high, 20 m apart, and per wall two
    candidates: P reaches its first and third course, Q its second. Each wall needs P, Q, P in
    that order (the third course rests on the second, the second on the first): 3 stops a
    wall, 6 in all, while the set cover is 2 a wall (P and Q reach every brick)."""
    plan = parse_plan({"schema": "wallbuilder/plan@1", "units": "mm", "name": "far",
                       "defaults": {"brick": "uk-215x102.5x65", "mortar": "m4", "thickness": 102.5},
                       "walls": [{"id": "A", "start": [0, 0], "end": [1000, 0], "height": 225},
                                 {"id": "B", "start": [20000, 0], "end": [21000, 0], "height": 225}]})
    check_plan(plan, CAT)
    layout = layout_plan(plan, CAT)
    b = layout.bricks
    course = np.round((b.z - b.z.min()) / 0.075).astype(int)
    rows = []
    for wall in ("A", "B"):
        on = b.wall == wall
        rows += [on & (course != 1), on & (course == 1)]
    reach = csr_matrix(np.array(rows))
    poses = np.array([[0.5, -1.5, 0.0], [0.5, 1.5, 0.0], [20.5, -1.5, 0.0], [20.5, 1.5, 0.0]])
    world = SiteMap([], Footprint(1.6, 1.0), boundary=[(-5, -5), (26, -5), (26, 5), (-5, 5)])
    return layout, reach, poses, np.array([10.0, -4.0, 0.0]), (lambda laid, extra=(): world)


def test_the_slice_bound_counts_the_build_order_where_the_cover_cannot():
    """kbts.station_slices.slice_bound: two slices no candidate reaches both of, each needing
    P, Q, P in the build order: 3 + 3 = 6 stops, the plan's, where the set cover says 4."""
    from kbts.station_slices import slice_bound

    layout, reach, poses, ref, world_at = _two_far_walls()
    b = layout.bricks
    assert sorted(set(np.round((b.z - b.z.min()) / 0.075).astype(int).tolist())) == [0, 1, 2]
    cover, _ = cover_lower_bound(reach)
    assert cover == 4
    bound, how, parts = slice_bound(layout, reach, [b.wall == "A", b.wall == "B"], k_max=10)
    assert (bound, parts) == (6, [(0, 3, True), (1, 3, True)]) and "slices" in how
    trace: list = []
    greedy = _plan_stations(layout, reach, poses, ref, world_at, trace=trace)
    _check_plan_valid(layout, reach, greedy[0], greedy[1])
    assert len(greedy[0]) == 6


def test_a_slice_sharing_a_candidate_with_an_earlier_one_is_left_out():
    """The sum is a bound only over slices no candidate reaches two of: the second slice (the
    same wall again) is dropped, not counted twice."""
    from kbts.station_slices import slice_bound

    layout, reach, _, _, _ = _two_far_walls()
    b = layout.bricks
    bound, _, parts = slice_bound(layout, reach, [b.wall == "A", b.wall == "A"], k_max=10)
    assert (bound, parts) == (3, [(0, 3, True)])


def test_the_checks_kept_per_world_change_no_unbuilding():
    """_plan_stations ``checks`` (the candidates' checks kept per world across calls): the
    unbuildings of the walled-in room and the wall across the site, plain, with each pool and
    with a forced first stop, with and without a localisation filter, one dict shared by all
    the calls of one filter, give what each gives alone."""
    def late_only(world, present, sel):  # candidate 2 localises only once half the bricks are gone
        return ~((np.asarray(sel) == 2) & (present.mean() > 0.5))

    for layout, reach, poses, ref, world_at in (_room_of_two_stops()[:5], _wall_across_the_site()):
        m = len(poses)
        runs = [{}] + [{"pool": np.arange(m) != k} for k in range(m)] + [{"force": k} for k in range(m)]
        for adm in (None, late_only):
            checks: dict = {}
            for _ in range(2):  # (the second round on a warm dict)
                for kw in runs:
                    want = _outcome(layout, reach, poses, ref, world_at, admissible=adm, **kw)
                    assert _outcome(layout, reach, poses, ref, world_at, admissible=adm, checks=checks, **kw) == want
            assert checks


def _outcome(*args, **kw):
    """_plan_stations' stops, bricks (as lists) and lintels, or its error's message."""
    try:
        order, sets, lints = _plan_stations(*args, **kw)
    except SiteError as exc:
        return exc.message
    return order, [s.tolist() for s in sets], lints


def _cover_case():
    """12 candidates over 30 bricks, seeded: every brick reached by 2-4 candidates."""
    rng = np.random.default_rng(7)
    m = np.zeros((12, 30), bool)
    for i in range(30):
        m[rng.choice(12, size=rng.integers(2, 5), replace=False), i] = True
    return csr_matrix(m)


def test_the_cover_bound_is_the_same_whatever_its_time_limit():
    """Its nodes are the budget, the clock only a safety cap: a time limit of 0 s and of 100 s
    give the same bound, found the same way, and neither says it hit the cap."""
    reach = _cover_case()
    got = [cover_lower_bound(reach, t) for t in (0.0, 100.0)]
    assert got[0] == got[1]
    assert "time cap" not in got[0][1]


def test_a_cover_bound_cut_by_its_clock_says_so(monkeypatch):
    """When the MILP stops on the clock (its safety cap) before its nodes, the bound is its dual
    bound (still valid) and how it was found says "time cap" (the site plan then warns); stopped
    by its nodes, it does not."""
    import time
    from types import SimpleNamespace

    import scipy.optimize

    from kbts.station_cover import BOUND_TIME_CAP

    reach = csr_matrix(np.ones((3, 4), bool))  # (packing: 1)
    monkeypatch.setattr(scipy.optimize, "milp",
                        lambda **kw: SimpleNamespace(status=1, fun=None, x=None, mip_dual_bound=2.3))
    for elapsed, capped in ((0.0, False), (BOUND_TIME_CAP, True)):
        clock = iter([0.0, elapsed])
        with monkeypatch.context() as m:
            m.setattr(time, "monotonic", lambda: next(clock))
            lb, how = cover_lower_bound(reach, 1.0)
        assert lb == 3
        assert ("time cap" in how) == capped, how
