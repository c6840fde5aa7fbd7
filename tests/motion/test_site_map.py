"""Collision world: footprint queries, swept drives, turns, blockers, boundary."""
from __future__ import annotations

import math

import numpy as np
import pytest
import shapely
from hypothesis import given, settings, strategies as st

from motion.site_map import (Footprint, SiteMap, SiteMapError, obstacle_object, pallet_object,
                             wall_object)

TOL_CLEARANCE = 1e-6  # [m]
FP = Footprint(1.0, 0.6)
BOUNDARY = [(-5, -5), (15, -5), (15, 10), (-5, 10)]


@pytest.fixture(scope="module")
def site() -> SiteMap:
    objs = [pallet_object("P1", 3, 0, 0, 1.2, 1.0),
            wall_object("W1", (0, 2), (6, 2), 0.2, margin=0.1),
            obstacle_object("O1", [(8, 0), (10, 0), (10, 3), (9, 3), (9, 1), (8, 1)])]  # L-shape
    return SiteMap(objs, FP, boundary=BOUNDARY)


def test_free_pose_and_clearance(site):
    ok, clr = site.is_free(3, 1.0, 0)  # footprint y in [0.7, 1.3]; pallet top 0.5, wall 1.8
    assert ok and clr == pytest.approx(0.2, abs=TOL_CLEARANCE)


def test_collisions_name_the_object(site):
    assert site.is_free(3, 0, 0) == (False, 0.0)
    assert site.blockers(3, 0.4, 0) == ["P1"]
    assert site.blockers(3, 1.9, 0) == ["W1"]  # wall margin counts
    assert site.blockers(-4.8, 0, 0) == ["boundary"]
    assert site.blockers(9.5, 2.0, 0) == ["O1"]  # the non-convex leg of the L


def test_nonconvex_obstacle_notch_is_free(site):
    # inside the L's notch (x 8..9, y 1..3) a small vehicle fits
    small = SiteMap([site.objects["O1"]], Footprint(0.5, 0.5))
    assert small.is_free(8.5, 2.0, 0)[0]
    assert not small.is_free(9.5, 2.0, 0)[0]


def test_yaw_matters(site):
    # 1 m long along x fits between pallet (x<=2.4) ... turned 90 deg it is 1 m along y
    assert site.is_free(2.05, -1.2, 0)[0] is True
    assert site.is_free(2.05, 0, math.pi / 2)[0] is True
    assert site.is_free(2.05, 0, 0)[0] is False


def test_segment_is_swept_not_sampled(site):
    # a drive through the pallet whose end poses are both free
    assert site.is_free(0, 0, 0)[0] and site.is_free(6, 0, 0)[0]
    assert not site.segment_free((0, 0), (6, 0), 0)
    assert site.segment_blockers((0, 0), (6, 0), 0) == ["P1"]
    assert site.segment_free((0, -1.5), (6, -1.5), 0)
    # diagonal drive that clips the pallet corner only mid-way
    assert not site.segment_free((1.5, -1.5), (4.5, 1.2), 0)


def test_rotation_on_the_spot(site):
    assert site.rotation_free(0, -2, 0, 3.0)
    assert not site.rotation_free(1.9, 0, 0, math.pi / 2)  # corner sweeps into the pallet
    assert site.rotation_blockers(1.9, 0, 0, math.pi / 2) == ["P1"]


def test_batch_matches_scalar(site):
    rng = np.random.default_rng(3)
    poses = np.c_[rng.uniform(-6, 16, 200), rng.uniform(-6, 11, 200), rng.uniform(-3, 3, 200)]
    ok, clr = site.is_free_batch(poses)
    for p, o, c in zip(poses[:40], ok[:40], clr[:40]):
        assert site.is_free(*p) == (bool(o), pytest.approx(c))
    assert ok.any() and (~ok).any()


@settings(max_examples=60, deadline=None)
@given(x=st.floats(-4, 14), y=st.floats(-4, 9), yaw=st.floats(-3.2, 3.2))
def test_fcl_agrees_with_shapely(site, x, y, yaw):
    """FCL's answer equals an independent polygon-overlap test (away from touching)."""
    fp = shapely.Polygon(FP.corners(x, y, yaw))
    shapes = [shapely.Polygon(o.polygon) for o in site.objects.values() if o.kind != "boundary"]
    site_area = shapely.Polygon(BOUNDARY)
    overlap = max([s.intersection(fp).area for s in shapes] + [fp.difference(site_area).area])
    gap = min([s.distance(fp) for s in shapes] + [site_area.exterior.distance(fp)])
    if overlap > 1e-6:
        assert site.collides(x, y, yaw)
    elif gap > 1e-6:
        assert not site.collides(x, y, yaw)


def test_bad_geometry_is_an_error():
    with pytest.raises(SiteMapError):
        SiteMap([obstacle_object("bad", [(0, 0), (1, 1)])], FP)
    with pytest.raises(SiteMapError):
        Footprint(0, 1)
    with pytest.raises(SiteMapError):
        SiteMap([pallet_object("P", 0, 0, 0, 1, 1), pallet_object("P", 5, 0, 0, 1, 1)], FP)


def test_many_pallets_broadphase():
    rng = np.random.default_rng(0)
    objs = [pallet_object(f"P{i}", *rng.uniform(0, 50, 2), rng.uniform(0, 3), 1.2, 1.0) for i in range(300)]
    m = SiteMap(objs, FP)
    poses = np.c_[rng.uniform(0, 50, 300), rng.uniform(0, 50, 300), np.zeros(300)]
    ok, _ = m.is_free_batch(poses, with_clearance=False)
    polys = [shapely.Polygon(o.polygon) for o in objs]
    tree = shapely.STRtree(polys)
    for p, o in zip(poses, ok):
        fp = shapely.Polygon(FP.corners(*p))
        hits = [k for k in tree.query(fp) if polys[k].intersection(fp).area > 1e-9]
        assert o == (not hits)


def test_hull_keeps_corners_of_points_equal_but_for_an_ulp():
    """A pallet turned 90 deg plus the vehicle's corner offsets gives coordinates that differ
    by an ulp (-2.2445454545454546 and -2.244545454545454); before HULL_SNAP the chain started
    on the ulp-outlier mid-edge and dropped two corners of the 1.2 x 0.8 m pallet's C-obstacle
    (4.8 m^2 for 5.76: the IfcOpenHouse route refused, 'blocked by P12')."""
    from motion.site_map import box_corners, convex_hull_2d

    off = box_corners(0.0, 0.0, 1.6, 1.2, math.pi)  # the vehicle's corners at yaw pi
    rng = np.random.default_rng(0)
    for cx, cy in [(-1.0445454545454544, 4.0675)] + [tuple(v) for v in rng.uniform(-10, 10, (300, 2))]:
        for yaw in (-math.pi / 2, math.pi / 2, math.pi):
            pts = (box_corners(cx, cy, 1.2, 0.8, yaw)[:, None, :] + off[None]).reshape(-1, 2)
            hull = shapely.Polygon(convex_hull_2d(pts))
            assert hull.area == pytest.approx(2.4 * 2.4 if abs(yaw) < 3 else 2.8 * 2.0, abs=1e-6), (cx, cy, yaw)


def test_c_obstacle_covers_every_colliding_pose_of_a_turned_pallet():
    """Poses where FCL says the vehicle touches a pallet turned -90 deg lie in its C-obstacle
    (the drive check, kbts.site_world.connected_to, is made of these)."""
    from motion.visibility import c_obstacle_polygons

    site = SiteMap([pallet_object("P12", -1.0445454545454544, 4.0675, -math.pi / 2, 1.2, 0.8)], Footprint(1.6, 1.2))
    c_obst = shapely.union_all(c_obstacle_polygons(site, math.pi))
    xs, ys = np.meshgrid(np.linspace(-2.2, 0.1, 24), np.linspace(2.9, 5.2, 24))
    for x, y in zip(xs.ravel(), ys.ravel()):
        assert site.collides(x, y, math.pi)
        assert c_obst.covers(shapely.Point(x, y)), (x, y)
