"""The collision queries' fast paths (issue 17) answer as the plain ones: the first-hit
broad-phase callback as fcl's default one, segment_free (memo, end/middle footprint rejection,
the hull's prism without faces) as the bare swept hull with faces, and routes planned with them
as routes planned with the plain queries."""
from __future__ import annotations

import math

import fcl
import numpy as np
import pytest

from motion.route import plan_route
from motion.site_map import Footprint, SiteMap, pallet_object, prism, wall_object

FP = Footprint(1.6, 1.2)
BOUNDARY = [(-2, -2), (32, -2), (32, 32), (-2, 32)]
TOL_POINT = 1e-9  # [m]


def _site(seed: int, n: int = 25) -> SiteMap:
    rng = np.random.default_rng(seed)
    objs = [pallet_object(f"P{i}", *rng.uniform(1, 29, 2), rng.uniform(0, 3), 1.2, 1.0) for i in range(n)]
    objs.append(wall_object("W", (8, 15), (24, 15), 0.3, margin=0.1))
    return SiteMap(objs, FP, boundary=BOUNDARY)


def _plain_collides(site: SiteMap, obj) -> bool:
    cd = fcl.CollisionData(request=fcl.CollisionRequest())
    site.manager.collide(obj, cd, fcl.defaultCollisionCallback)
    return bool(cd.result.is_collision)


def _plain_segment_free(site: SiteMap, p, q, yaw) -> bool:
    if math.hypot(q[0] - p[0], q[1] - p[1]) < 1e-12:
        site._place(site._vehicle, p[0], p[1], yaw)
        return not _plain_collides(site, site._vehicle)
    return not _plain_collides(site, fcl.CollisionObject(prism(site._swept_polygon(p, q, yaw)), fcl.Transform()))


@pytest.mark.parametrize("seed", [0, 1])
def test_fast_queries_answer_as_the_plain_ones(seed):
    site = _site(seed)
    rng = np.random.default_rng(100 + seed)
    n_hit = n_free = 0
    for _ in range(400):
        yaw = float(rng.choice([0.0, math.pi / 2, rng.uniform(-math.pi, math.pi)]))
        p = rng.uniform(-1, 31, 2)
        q = p + rng.normal(0, 4.0, 2) * rng.choice([1.0, 0.05])
        site._place(site._vehicle, p[0], p[1], yaw)
        assert site._collides(site._vehicle) == _plain_collides(site, site._vehicle)
        want = _plain_segment_free(site, p, q, yaw)
        assert site.segment_free(p, q, yaw) == want
        assert site.segment_free(p, q, yaw) == want  # the memo's answer
        n_free += want
        n_hit += not want
    assert n_hit > 50 and n_free > 50  # both answers exercised


def test_a_drive_into_an_object_is_refused_without_building_the_hull(monkeypatch):
    site = _site(0)
    monkeypatch.setattr(SiteMap, "_swept", lambda *a: pytest.fail("swept hull built"))
    assert not site.segment_free((-1.0, 5.0), (-3.0, 5.0), 0.0)  # ends outside the boundary
    assert not site.segment_free((16.0, 12.0), (16.0, 18.0), 0.0)  # the middle on the wall


@pytest.mark.parametrize("seed", [3, 4])
def test_routes_with_the_fast_queries_equal_the_plain_ones(seed, monkeypatch):
    rng = np.random.default_rng(seed)
    site = _site(seed)
    poses = []
    while len(poses) < 6:
        p = np.r_[rng.uniform(0, 30, 2), rng.choice([0.0, math.pi / 2])]
        if site.is_free(*p)[0]:
            poses.append(p)
    pairs = list(zip(poses[::2], poses[1::2]))
    fast = [plan_route(_site(seed), a, b, seed=seed) for a, b in pairs]
    monkeypatch.setattr(SiteMap, "_collides", _plain_collides)
    monkeypatch.setattr(SiteMap, "segment_free", _plain_segment_free)
    plain = [plan_route(_site(seed), a, b, seed=seed) for a, b in pairs]
    for f, p in zip(fast, plain):
        assert f.method == p.method
        assert f.points.shape == p.points.shape
        np.testing.assert_allclose(f.points, p.points, rtol=0, atol=TOL_POINT)
        assert f.length == pytest.approx(p.length, abs=TOL_POINT)


def test_kept_convex_pieces_equal_fresh_ones():
    """A map takes each object's convex pieces (and the boundary ring's) from the polygons seen
    before (motion.site_map._PIECES, _RINGS): the same pieces as worked out afresh, in order,
    whatever the object's id or kind; a bad polygon is still refused once others are kept."""
    import shapely

    import motion.site_map as sm

    objs = [sm.wall_object("W", (0, 0), (6, 0), 0.24, 0.1, 1.0),
            sm.obstacle_object("L", [(2, 3), (5, 3), (5, 4), (3, 4), (3, 6), (2, 6)], 1.0),  # concave
            sm.pallet_object("P", 8, 4, 0.3, 1.2, 0.8)]
    bound = [(-5, -5), (12, -5), (12, 10), (-5, 10)]
    fp = sm.Footprint(1.6, 1.2)
    sm._PIECES.clear()
    sm._RINGS.clear()
    first = sm.SiteMap(objs, fp, boundary=bound)
    again = sm.SiteMap([sm.SiteObject("other-" + o.id, "obstacle", o.polygon, 2.0) for o in objs], fp, boundary=bound)
    fresh = [pc for o in objs for pc in sm._convex_pieces(shapely.Polygon(o.polygon))]
    outline = shapely.Polygon(bound)
    x0, y0, x1, y1 = outline.bounds
    ring = shapely.box(x0 - sm.BOUNDARY_RING, y0 - sm.BOUNDARY_RING, x1 + sm.BOUNDARY_RING,
                       y1 + sm.BOUNDARY_RING).difference(outline)
    fresh += sm._convex_pieces(ring)
    for site in (first, again):
        assert len(site.pieces) == len(fresh)
        for pc, want in zip(site.pieces, fresh):
            assert pc.polygon.shape == want.shape and np.allclose(pc.polygon, want, rtol=0, atol=1e-12)
    assert [p.object_id for p in again.pieces[:len(fresh) - len(sm._convex_pieces(ring))]][0] == "other-W"
    assert not again.pieces[0].polygon.flags.writeable  # (shared by the maps: read-only)
    with pytest.raises(sm.SiteMapError):
        sm.SiteMap([sm.SiteObject("flat", "obstacle", np.array([(0, 0), (1, 0), (2, 0)], float), 1.0)], fp)


def test_a_pickled_map_answers_as_the_map():
    """A SiteMap pickles as what it is built from (its FCL objects do not pickle): the copy has
    the same objects, boundary and bounds and gives the same collision answers."""
    import pickle

    import motion.site_map as sm

    objs = [sm.wall_object("W", (0, 0), (6, 0), 0.24, 0.1, 1.0), sm.pallet_object("P", 3, 2, 0.3, 1.2, 0.8)]
    site = sm.SiteMap(objs, sm.Footprint(1.6, 1.2), boundary=[(-5, -5), (12, -5), (12, 10), (-5, 10)])
    copy = pickle.loads(pickle.dumps(site))
    assert sorted(copy.objects) == sorted(site.objects) and copy.bounds == site.bounds
    assert np.array_equal(copy.boundary, site.boundary)
    rng = np.random.default_rng(3)
    poses = np.column_stack([rng.uniform(-4, 11, 300), rng.uniform(-4, 9, 300), rng.uniform(-math.pi, math.pi, 300)])
    assert np.array_equal(copy.collides_batch(poses), site.collides_batch(poses))
    assert copy.collides_batch(poses).any() and not copy.collides_batch(poses).all()
