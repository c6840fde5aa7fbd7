"""Routes: never collide (checked independently of the planner), near the visibility optimum,
straight segments with turns at stops, infeasible -> error naming stations and blocker."""
from __future__ import annotations

import math

import numpy as np
import pytest
import shapely

from motion.route import RouteError, Rotation, Segment, plan_route, polyline_length
from motion.site_map import Footprint, SiteMap, pallet_object, wall_object
from motion.visibility import shortest_path

FP = Footprint(1.6, 1.2)
BOUNDARY = [(-2, -2), (32, -2), (32, 32), (-2, 32)]
TOL_LENGTH = 0.02  # [-] route length within 2 % of the exact optimum
TOL_ENDPOINT = 1e-9  # [m]


def _random_site(n: int, seed: int) -> SiteMap:
    rng = np.random.default_rng(seed)
    objs = [pallet_object(f"P{i}", *rng.uniform(1, 29, 2), rng.uniform(0, 3), 1.2, 1.0) for i in range(n)]
    return SiteMap(objs, FP, boundary=BOUNDARY)


def _free_pose(site: SiteMap, rng) -> np.ndarray:
    while True:
        p = np.r_[rng.uniform(0, 30, 2), rng.choice([0.0, math.pi / 2])]
        if site.is_free(*p)[0] and site.clearance(*p) > 0.3:
            return p


def _independent_check(site: SiteMap, route) -> None:
    """Shapely (not FCL, not the planner): every drive's swept footprint misses every object,
    the body yaw is constant while driving, turns happen at the ends and are free."""
    hl, hw = FP.half_extents
    obstacles = shapely.union_all([shapely.Polygon(o.polygon) for o in site.objects.values()
                                   if o.kind != "boundary"])
    inside = shapely.Polygon(BOUNDARY)
    yaw = route.start[2]
    pos = np.array(route.start[:2])
    for step in route.steps:
        if isinstance(step, Rotation):
            assert np.allclose(step.at, pos, atol=TOL_ENDPOINT)
            assert math.isclose(step.yaw_from, yaw, abs_tol=1e-9)
            for t in np.linspace(0, 1, 50):
                y = step.yaw_from + t * ((step.yaw_to - step.yaw_from + math.pi) % (2 * math.pi) - math.pi)
                fp = shapely.Polygon(FP.corners(*step.at, y))
                assert not fp.intersects(obstacles) and inside.contains(fp)
            yaw = step.yaw_to
        else:
            assert isinstance(step, Segment)
            assert np.allclose(step.start, pos, atol=TOL_ENDPOINT)
            assert math.isclose(step.yaw, yaw, abs_tol=1e-12)
            d = np.subtract(step.end, step.start)
            assert math.isclose(step.heading, math.atan2(d[1], d[0]), abs_tol=1e-12)
            swept = shapely.convex_hull(shapely.MultiPoint(np.vstack([FP.corners(*step.start, yaw),
                                                                      FP.corners(*step.end, yaw)])))
            assert not swept.intersects(obstacles), f"segment {step} collides"
            assert inside.contains(swept)
            pos = np.array(step.end)
    assert np.allclose(pos, route.goal[:2], atol=TOL_ENDPOINT)
    assert math.isclose((yaw - route.goal[2] + math.pi) % (2 * math.pi) - math.pi, 0, abs_tol=1e-9)
    assert route.length == pytest.approx(sum(s.length for s in route.segments))


@pytest.mark.parametrize("n,seed", [(0, 1), (10, 2), (50, 3)])
def test_routes_never_collide_and_are_near_optimal(n, seed):
    site = _random_site(n, seed)
    rng = np.random.default_rng(seed + 100)
    for _ in range(4):
        s, g = _free_pose(site, rng), _free_pose(site, rng)
        try:
            r = plan_route(site, s, g, from_id="S1", to_id="S2")
        except RouteError as exc:  # genuinely enclosed goal: the optimum must agree
            assert shortest_path(site, s, g, g[2]) is None and shortest_path(site, s, g, s[2]) is None
            assert exc.blocking
            continue
        _independent_check(site, r)
        opt = shortest_path(site, s, g, r.travel_yaw)
        assert opt is not None and r.length >= opt.length - 1e-9
        assert r.length <= opt.length * (1 + TOL_LENGTH)
        assert r.planning_time_s > 0
        js = r.to_json()
        assert js["from"] == "S1" and js["to"] == "S2" and js["segments"]


def test_ompl_only_path_is_valid_too():
    site = _random_site(30, 7)
    rng = np.random.default_rng(8)
    s, g = _free_pose(site, rng), _free_pose(site, rng)
    for refine in ("none", "tighten"):
        r = plan_route(site, s, g, refine=refine)
        _independent_check(site, r)
        assert r.method in ("direct", "ompl", "ompl+tighten")
        assert r.length <= r.ompl_length + 1e-9


def test_turn_at_a_stop_and_direct_drive():
    site = SiteMap([], FP, boundary=BOUNDARY)
    r = plan_route(site, (2, 2, 0), (10, 2, math.pi / 2))
    assert r.method == "direct" and len(r.segments) == 1 and len(r.rotations) == 1
    _independent_check(site, r)


def test_detour_around_a_wall():
    site = SiteMap([wall_object("W1", (10, -2), (10, 20), 0.3, margin=0.1)], FP, boundary=BOUNDARY)
    r = plan_route(site, (5, 5, 0), (15, 5, 0), from_id="S1", to_id="S2")
    _independent_check(site, r)
    opt = shortest_path(site, (5, 5), (15, 5), 0.0)
    assert r.length == pytest.approx(opt.length, rel=TOL_LENGTH)
    assert max(p[1] for p in r.points) > 20  # around the free end


def test_infeasible_route_names_stations_and_blocker():
    wall = wall_object("W7", (10, -3), (10, 33), 0.3)  # splits the site
    site = SiteMap([wall, pallet_object("P1", 4, 20, 0, 1.2, 1.0)], FP, boundary=BOUNDARY)
    with pytest.raises(RouteError) as exc:
        plan_route(site, (5, 5, 0), (15, 5, 0), from_id="S3", to_id="S4", time_limit=0.05)
    assert exc.value.code == "route_infeasible"
    assert "S3" in str(exc.value) and "S4" in str(exc.value) and "W7" in str(exc.value)
    assert exc.value.blocking == ["W7"]
    assert exc.value.to_dict()["from"] == "S3"


def test_station_in_collision_is_an_error():
    site = SiteMap([pallet_object("P9", 5, 5, 0, 1.2, 1.0)], FP, boundary=BOUNDARY)
    with pytest.raises(RouteError) as exc:
        plan_route(site, (1, 1, 0), (5, 5.5, 0), from_id="S1", to_id="S2")
    assert exc.value.code == "pose_in_collision" and "P9" in str(exc.value)


def test_visibility_optimum_is_exact_on_a_known_case():
    # one box obstacle between start and goal: optimum = over a C-obstacle corner pair
    site = SiteMap([pallet_object("P", 10, 10, 0, 2.0, 2.0)], Footprint(1.0, 1.0))
    v = shortest_path(site, (5, 10), (15, 10), 0.0)
    # C-obstacle: square of side 3 at (10, 10); path via (8.5, 11.5) and (11.5, 11.5)
    expected = 2 * math.hypot(3.5, 1.5) + 3.0
    assert v.length == pytest.approx(expected, abs=1e-9)
    assert polyline_length(v.points) == pytest.approx(v.length)


def test_a_leg_search_ends_on_its_iteration_budget_not_the_clock(monkeypatch):
    """An RRTConnect solve ends after RRT_ITERATIONS iterations (the same leg on any machine and
    under any load); the wall clock is only a safety net, counted when it ends a solve."""
    import time

    from motion import route_legs

    wall = wall_object("W7", (10, -3), (10, 33), 0.3)  # splits the site: no leg across
    site = SiteMap([wall], FP, boundary=BOUNDARY)
    monkeypatch.setattr(route_legs, "RRT_ITERATIONS", 300)
    pts, st = route_legs._ompl_plan(site, np.array([5.0, 5.0]), np.array([15.0, 5.0]), 0.0, 1e3, 0)
    assert pts is None and st["rrt_iterations"] == 301 and "time_capped" not in st
    pts, st = route_legs._ompl_plan(site, np.array([5.0, 5.0]), np.array([15.0, 5.0]), 0.0, 1e-9, 0)
    assert pts is None and st["time_capped"] == 1 and st["rrt_iterations"] < 301

    # a slower machine (every validity check 50 us late) finds the same detour
    open_site = SiteMap([wall_object("W1", (10, -2), (10, 20), 0.3, margin=0.1)], FP, boundary=BOUNDARY)
    a, b = np.array([5.0, 5.0]), np.array([15.0, 5.0])
    fast, _ = route_legs._ompl_plan(open_site, a, b, 0.0, 0.25, 3)
    collides = open_site.collides

    def slow(*args):
        time.sleep(5e-5)
        return collides(*args)

    monkeypatch.setattr(open_site, "collides", slow)
    late, _ = route_legs._ompl_plan(open_site, a, b, 0.0, 0.25, 3)
    assert fast is not None and late is not None
    np.testing.assert_allclose(late, fast, atol=1e-9)
