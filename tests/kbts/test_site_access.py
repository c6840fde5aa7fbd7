"""The vehicle's access (issue 17, the house's "no collision-free route from S14 to S15"): what
the site planner calls drivable (:func:`kbts.site_world.connected_to`, :func:`drivable`), the
route planner drives (:func:`motion.route.plan_route`). A half turn (yaw + pi: the arm sits off
the vehicle's centre, so it is another stop) needs a spot to turn; the house's pallets had been
set where they left none, because a pose at yaw + pi counted as reachable without turning."""
from __future__ import annotations

import math

import numpy as np
import pytest
import shapely

from kbts.site_world import connected_to, drivable
from motion.route import RouteError, plan_route
from motion.site_map import Footprint, SiteMap, obstacle_object, pallet_object

FP = Footprint(1.6, 1.2)  # the robot's platform (turn disc radius 1.0 m)


def _corridor(open_end: bool) -> SiteMap:
    """A corridor 1.5 m wide along x (the vehicle fits lengthwise, cannot turn in it), closed at
    x = 0; at x = 8 it opens into a yard 6 m square (where it can turn) when ``open_end``, else
    it is closed there too."""
    objs = [obstacle_object("N", [(-1, 0.75), (8, 0.75), (8, 3), (-1, 3)]),
            obstacle_object("S", [(-1, -3), (8, -3), (8, -0.75), (-1, -0.75)]),
            obstacle_object("W", [(-1, -0.75), (0, -0.75), (0, 0.75), (-1, 0.75)])]
    if not open_end:
        objs.append(obstacle_object("E", [(8, -3), (9, -3), (9, 3), (8, 3)]))
    return SiteMap(objs, FP, boundary=[(-2, -6), (15, -6), (15, 6), (-2, 6)])


def test_a_half_turn_needs_a_spot_to_turn():
    a = np.array([2.0, 0.0, 0.0])
    flipped = np.array([4.0, 0.0, math.pi])
    ahead = np.array([4.0, 0.0, 0.0])
    closed = _corridor(open_end=False)
    got = connected_to(closed, a, np.array([ahead, flipped]))
    assert got.tolist() == [True, False]  # the same component at yaw and yaw + pi, but no turn
    assert not drivable(closed, a, flipped)
    with pytest.raises(RouteError):
        plan_route(closed, a, flipped)
    plan_route(closed, a, ahead)
    opened = _corridor(open_end=True)
    assert connected_to(opened, a, np.array([ahead, flipped])).tolist() == [True, True]
    r = plan_route(opened, a, flipped)
    assert r.rotations and all(opened.rotation_free(t.at[0], t.at[1], t.yaw_from, t.yaw_to) for t in r.rotations)


def test_stops_joined_by_way_of_the_open_site_are_driven_so():
    """Corridor A along x (only yaw 0 fits), a pocket to turn in, a corridor at 30 deg (only
    about 30 deg fits), a pocket, corridor B along y: no single turn joins a stop in A to one in
    B, and no two turns through the route planner's fixed yaws; both stops are connected to the
    open site's reference pose in the 30 deg corridor, so :func:`drivable` says yes and the
    route, given that pose's yaw (``via_yaws``), drives by way of it."""
    ang = math.pi / 6
    p1 = np.array([8.0, 0.0])
    p2 = p1 + 8 * np.array([math.cos(ang), math.sin(ang)])
    free = shapely.union_all([shapely.box(0, -0.7, 8, 0.7), shapely.Point(*p1).buffer(1.3),
                              shapely.LineString([p1, p2]).buffer(0.7, cap_style="flat"),
                              shapely.Point(*p2).buffer(1.3), shapely.box(p2[0] - 0.7, p2[1], p2[0] + 0.7, p2[1] + 8)])
    site = SiteMap([], FP, boundary=list(free.exterior.coords)[:-1])
    a = np.array([2.0, 0.0, 0.0])
    c = np.array([p2[0], p2[1] + 6, math.pi / 2])
    ref = np.r_[(p1 + p2) / 2, ang]
    assert not connected_to(site, a, c[None])[0]
    assert drivable(site, a, c, ref)
    with pytest.raises(RouteError):
        plan_route(site, a, c)
    r = plan_route(site, a, c, via_yaws=(ang,))
    assert len(r.rotations) == 2
    for st in r.steps:  # every drive free, every turn free
        if hasattr(st, "heading"):
            assert site.segment_free(st.start, st.end, st.yaw)
        else:
            assert site.rotation_free(st.at[0], st.at[1], st.yaw_from, st.yaw_to)


def test_what_is_called_drivable_is_driven():
    """Random pallets in a yard with a room: whenever :func:`drivable` says yes (directly or by
    way of the open site), :func:`plan_route` finds the route."""
    rng = np.random.default_rng(3)
    room = [obstacle_object("RS", [(2, 2), (9, 2), (9, 2.2), (2, 2.2)]),
            obstacle_object("RN", [(2, 8.8), (9, 8.8), (9, 9), (2, 9)]),
            obstacle_object("RW", [(2, 2.2), (2.2, 2.2), (2.2, 8.8), (2, 8.8)]),
            obstacle_object("RE1", [(8.8, 2.2), (9, 2.2), (9, 4.5), (8.8, 4.5)]),  # a door 2.1 m wide
            obstacle_object("RE2", [(8.8, 6.6), (9, 6.6), (9, 8.8), (8.8, 8.8)])]
    yaws = (0.0, math.pi / 2, math.pi, -math.pi / 2)
    ref = np.array([13.0, 12.0, 0.0])
    said, driven = 0, 0
    for case in range(8):
        pallets = [pallet_object(f"P{k}", *rng.uniform(1, 14, 2), float(rng.choice(yaws)), 1.2, 0.8)
                   for k in range(6)]
        site = SiteMap(room + pallets, FP, boundary=[(-1, -1), (15, -1), (15, 14), (-1, 14)])
        poses = []
        while len(poses) < 6:
            p = np.r_[rng.uniform(0, 14, 2), rng.choice(yaws)]
            if not site.collides(*p):
                poses.append(p)
        for a, c in zip(poses[:-1], poses[1:]):
            if drivable(site, a, c, ref):
                said += 1
                plan_route(site, a, c, via_yaws=(float(ref[2]),))  # raises if it cannot
                driven += 1
    assert said >= 10 and driven == said


def test_batch_collisions_equal_the_fcl_ones():
    """SiteMap.collides_batch (shapely, all poses at once: the stations' freedom checks) says
    what SiteMap.collides (FCL, one pose) says."""
    from motion.site_map import wall_object

    rng = np.random.default_rng(1)
    objs = [pallet_object(f"P{i}", *rng.uniform(0, 20, 2), rng.uniform(0, math.pi), 1.2, 0.8) for i in range(30)]
    objs.append(wall_object("W", (2, 2), (15, 9), 0.1025, 0.1, 2.0))
    site = SiteMap(objs, FP, boundary=[(-2, -2), (22, -2), (22, 22), (-2, 22)])
    poses = np.c_[rng.uniform(-3, 23, (1500, 2)), rng.uniform(-math.pi, math.pi, 1500)]
    one = np.array([site.collides(*p) for p in poses])
    assert 0.2 < one.mean() < 0.8
    assert np.array_equal(site.collides_batch(poses), one)
    assert np.array_equal(site.is_free_batch(poses, with_clearance=False)[0], ~one)
