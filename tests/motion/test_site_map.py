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
