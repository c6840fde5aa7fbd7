"""What the site planner works out once and keeps (issue 17, planning time): every kept answer
equals the one worked out afresh — the walls as built (:func:`kbts.site_world.built_walls`),
the C-obstacles shared between maps (:func:`motion.visibility.c_obstacles`), the free space and
the turn zone kept on a map, the worlds kept by their laid bricks (``SiteContext.world_at``)."""
from __future__ import annotations

import json
import math

import numpy as np
import pytest
import shapely

from kbts.catalog import Catalog
from kbts.layout import layout_plan
from kbts.site_context import WORLD_MEMO, site_world
from kbts.site_options import SiteOptions
from kbts.site_world import WALL_MARGIN, built_walls, connected_to
from kbts.spec import check_plan, parse_plan
from motion.robot import load_robot
from motion.route_turns import turn_free_zone
from motion.site_map import Footprint, SiteMap, box_corners, convex_hull_2d, obstacle_object, pallet_object, wall_object
from motion.visibility import c_obstacle_polygons, c_obstacles

FP = Footprint(1.6, 1.2)


@pytest.fixture(scope="module")
def room(data_dir):
    cat = Catalog.from_seed()
    plan = parse_plan(json.loads((data_dir / "walls" / "room.json").read_text()))
    check_plan(plan, cat)
    return plan, layout_plan(plan, cat), cat


def _walls_direct(plan, layout, laid):
    """built_walls as first written: each wall's laid bricks by a mask over all bricks."""
    b = layout.bricks
    out = []
    for w in plan.walls:
        m = laid & (b.wall == w.id)
        if not m.any():
            continue
        ux, uy = w.direction
        a = (b.x[m] - w.start[0]) * ux + (b.y[m] - w.start[1]) * uy
        half = np.maximum(b.along[m], b.across[m]) / 2
        order = np.argsort(a - half, kind="stable")
        lo, hi = (a - half)[order], (a + half)[order]
        reach = np.maximum.accumulate(hi)
        new = np.r_[True, lo[1:] > reach[:-1] + 1e-3]
        starts = np.flatnonzero(new)
        ends = np.r_[starts[1:], len(lo)] - 1
        top = float(np.max(b.z[m] + b.height[m] / 2))
        for k, (lo_k, hi_k) in enumerate(zip(lo[starts], reach[ends])):
            p0 = (w.start[0] + ux * lo_k, w.start[1] + uy * lo_k)
            p1 = (w.start[0] + ux * hi_k, w.start[1] + uy * hi_k)
            out.append(wall_object(w.id if k == 0 else f"{w.id}#{k + 1}", p0, p1, w.thickness, WALL_MARGIN, top))
    return out


def test_built_walls_from_kept_rows_equal_the_direct_masks(room):
    plan, layout, _ = room
    n = len(layout.bricks)
    rng = np.random.default_rng(7)
    draws = [np.zeros(n, bool), np.ones(n, bool)] + [np.arange(n) < rng.integers(1, n) for _ in range(6)] \
        + [rng.random(n) < p for p in (0.05, 0.3, 0.7)]
    for laid in draws:
        got, want = built_walls(plan, layout, laid), _walls_direct(plan, layout, laid)
        assert [o.id for o in got] == [o.id for o in want]
        for g, w in zip(got, want):
            assert np.allclose(g.polygon, w.polygon, atol=1e-12) and math.isclose(g.height, w.height)


def _maps():
    """Two maps sharing a wall and an obstacle, the second with a pallet more."""
    shared = [wall_object("W", (0, 0), (6, 0), 0.24, 0.1, 1.0),
              obstacle_object("O", [(2, 3), (4, 3), (3, 5)], 1.0)]
    a = SiteMap(shared, FP, boundary=[(-5, -5), (12, -5), (12, 10), (-5, 10)])
    b = SiteMap(shared + [pallet_object("P", 8, 4, 0.3, 1.2, 0.8)], FP, boundary=[(-5, -5), (12, -5), (12, 10), (-5, 10)])
    return a, b


@pytest.mark.parametrize("yaw", [0.0, 0.7, math.pi / 2, -2.1])
def test_shared_c_obstacles_equal_fresh_hulls(yaw):
    for site in _maps():
        hl, hw = site.footprint.half_extents
        off = box_corners(0.0, 0.0, 2 * hl, 2 * hw, yaw)
        fresh = [convex_hull_2d((pc.polygon[:, None, :] + off[None]).reshape(-1, 2)) for pc in site.pieces]
        got = c_obstacles(site, yaw)
        assert len(got) == len(fresh) == len(site.pieces)
        for g, f in zip(got, fresh):
            assert g.shape == f.shape and np.allclose(g, f, atol=1e-12)
        polys = c_obstacle_polygons(site, yaw)
        assert all(p.equals(shapely.Polygon(f)) for p, f in zip(polys, fresh))


def test_kept_free_space_and_turn_zone_answer_as_a_fresh_map():
    a, b = _maps()
    poses = np.array([[8.0, 1.5, 0.0], [-3.0, 8.0, math.pi / 2], [8.0, 4.0, 0.0], [3.0, -2.5, 0.4]])
    ref = np.array([-3.0, -3.0, 0.0])
    for site in (a, b):
        first = connected_to(site, ref, poses)
        again = connected_to(site, ref, poses)  # from what the map kept
        fresh = connected_to(site.with_objects([]), ref, poses)  # a new map, nothing kept
        assert first.tolist() == again.tolist() == fresh.tolist()
        assert turn_free_zone(site).equals(turn_free_zone(site.with_objects([])))
    assert connected_to(a, ref, poses)[2] and not connected_to(b, ref, poses)[2]  # the pallet is there


def test_world_at_keeps_worlds_by_their_laid_bricks(room):
    plan, layout, cat = room
    ctx = site_world(plan, layout, cat, load_robot(), SiteOptions())
    n = ctx.n
    laid = np.arange(n) < n // 2
    w1 = ctx.world_at(laid)
    assert ctx.world_at(laid.copy()) is w1
    fresh = ctx.world_with(built_walls(plan, layout, laid))
    assert sorted(w1.objects) == sorted(fresh.objects)
    for k, o in fresh.objects.items():
        assert np.allclose(w1.objects[k].polygon, o.polygon)
    other = ctx.world_at(np.arange(n) < n // 3)
    assert other is not w1 and sum(o.kind == "wall" for o in other.objects.values()) > 0
    extra = [pallet_object("X", 1.0, 1.0, 0.0, 1.2, 0.8)]
    assert ctx.world_at(laid, extra) is not w1 and "X" in ctx.world_at(laid, extra).objects
    for k in range(WORLD_MEMO + 2):  # the oldest are let go, the memo stays bounded
        ctx.world_at(np.arange(n) < k + 1)
    assert len(ctx._worlds) <= WORLD_MEMO


def _same_objects(got, want):
    assert [(o.id, o.kind) for o in got] == [(o.id, o.kind) for o in want]
    for g, w in zip(got, want):
        assert g.polygon.shape == w.polygon.shape
        assert np.allclose(g.polygon, w.polygon, rtol=0, atol=1e-12) and math.isclose(g.height, w.height)


def test_walls_kept_wall_by_wall_equal_the_whole_answer_worked_out_afresh(room):
    """built_walls keeps each wall's footprints by that wall's laid bricks (and the margin):
    worlds sharing most walls, asked in any order and at both margins, give what the plain
    computation (no memo at all) gives; so do the laser's occluders kept by their laid bricks."""
    from kbts.site_world import _built_walls, _wall_rows, wall_occluders
    from motion.localization import Occluder

    plan, layout, _ = room
    n = len(layout.bricks)
    rng = np.random.default_rng(17)
    base = rng.random(n) < 0.5
    draws = [base.copy() for _ in range(8)]
    for d in draws[1:]:
        d[rng.integers(0, n, 3)] ^= True  # a few bricks changed: most walls as before
    draws += [np.arange(n) < k for k in (1, n // 3, n)] + [base]
    rows = _wall_rows(plan, layout)[0]
    for margin in (WALL_MARGIN, 0.0, WALL_MARGIN):
        for laid in draws + draws[::-1]:
            _wall_rows(plan, layout)[1].clear()  # the whole answers forgotten: the walls' memo answers
            _same_objects(built_walls(plan, layout, laid, margin), _built_walls(plan, rows, laid, margin, None))
    assert len(_wall_rows(plan, layout)[2]) > 0
    for laid in draws:
        want = [Occluder(o.id, o.polygon, o.height) for o in _built_walls(plan, rows, laid, 0.0, None)]
        for _ in range(2):  # worked out, then kept
            got = wall_occluders(plan, layout, laid)
            assert [o.id for o in got] == [o.id for o in want]
            assert all(np.allclose(g.polygon, w.polygon, rtol=0, atol=1e-12) and math.isclose(g.height, w.height)
                       for g, w in zip(got, want))
