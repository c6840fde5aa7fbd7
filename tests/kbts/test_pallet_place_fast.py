"""The pallet spot checks' fast paths (kbts.pallet_place) against the plain computation they
replace: every spot's deck against the boundary, walls, pallets and the vehicle at once
(shapely's vectorised predicates) as one spot and one polygon at a time; the arm's points in
a window of x (sorted once) as every point; and the turn zone's piece polygons made once per
vertex array (motion.route_turns) as made afresh."""
from __future__ import annotations

import math

import numpy as np
import pytest
import shapely

from kbts.catalog import Catalog
from kbts.pallet_place import ARM_CLEARANCE, HELD_CLEARANCE, SPOT_CLASHES, _spot_clashes, arm_clear_of
from kbts.stack import PlacedPallet
import motion.route_turns as rt
from motion.route_turns import _PIECES, turn_free_zone
from motion.site_map import Footprint, SiteMap, box_corners, pallet_object, wall_object

CAT = Catalog.from_seed()
PTYPE = sorted(CAT.pallets.values(), key=lambda p: p.id)[0]


def _clash_plain(cands, boundary, statics, others, here) -> list[int]:
    """The first clash per spot as _place_pallet checked them before (one polygon, one
    predicate at a time)."""
    out = []
    for cand in cands:
        poly = shapely.Polygon(cand.footprint())
        if boundary is not None and not boundary.contains(poly):
            out.append(0)
        elif any(poly.intersects(o) for o in statics):
            out.append(1)
        elif any(poly.intersects(o) for o in others):
            out.append(2)
        elif poly.intersects(here):
            out.append(3)
        else:
            out.append(len(SPOT_CLASHES))
    return out


def _pallet(rng, x, y, yaw) -> PlacedPallet:
    return PlacedPallet("P1", PTYPE, "b", float(x), float(y), float(yaw))


@pytest.mark.parametrize("seed", range(8))
def test_the_spot_clashes_at_once_are_those_spot_by_spot(seed):
    """Random decks (on a grid of 5 cm and quarter turns too, so that edges touch exactly),
    walls, pallets and vehicles; with and without a boundary and other pallets."""
    rng = np.random.default_rng(seed)
    yaws = lambda k: np.where(rng.random(k) < 0.5, rng.choice([0.0, math.pi / 2, -math.pi, math.pi / 4], k),  # noqa: E731
                              rng.uniform(-math.pi, math.pi, k))
    n = int(rng.integers(1, 200))
    xy = np.where(rng.random((n, 2)) < 0.5, np.round(rng.uniform(-1, 9, (n, 2)) * 20) / 20, rng.uniform(-1, 9, (n, 2)))
    cands = [_pallet(rng, x, y, a) for (x, y), a in zip(xy, yaws(n))]
    walls = [shapely.Polygon(box_corners(*rng.uniform(0, 8, 2), rng.uniform(0.5, 5), 0.3, a)) for a in yaws(int(rng.integers(0, 12)))]
    others = [shapely.Polygon(_pallet(rng, *rng.uniform(0, 8, 2), a).footprint()).buffer(0.09)
              for a in yaws(int(rng.integers(0, 4)))]
    here = shapely.Polygon(box_corners(*rng.uniform(2, 6, 2), 1.6, 1.0, float(yaws(1)[0]))).buffer(0.09)
    boundary = None if seed % 3 == 0 else shapely.Polygon([(0, 0), (8.5, 0), (8.5, 4), (4, 8), (0, 8)])
    got = _spot_clashes(cands, boundary, walls, others, here)
    assert got.tolist() == _clash_plain(cands, boundary, walls, others, here)
    assert len(set(got.tolist())) > 2  # (several outcomes)


def _clear_plain(points, pallet, stack_height) -> bool:
    """arm_clear_of on every point (the code before its x window)."""
    cp, sp = math.cos(pallet.yaw), math.sin(pallet.yaw)
    hx, hy = pallet.type.length / 2, pallet.type.width / 2
    for P, margin in zip(points, (ARM_CLEARANCE, HELD_CLEARANCE)):
        x, y = P[:, 0] - pallet.x, P[:, 1] - pallet.y
        u, v = cp * x + sp * y, -sp * x + cp * y
        if np.any((np.abs(u) < hx + margin) & (np.abs(v) < hy + margin) & (P[:, 2] < pallet.z + stack_height + margin)):
            return False
    return True


@pytest.mark.parametrize("seed", range(6))
def test_the_arm_clear_check_in_a_window_is_the_check_on_every_point(seed):
    """Random arm points and pallets, some of the points just inside and just outside a deck's
    grown edges (where a window cut too tight would differ)."""
    rng = np.random.default_rng(seed)
    links = rng.uniform([-8, -8, 0], [8, 8, 2], (int(rng.integers(0, 400)), 3))
    held = rng.uniform([-8, -8, 0], [8, 8, 2], (int(rng.integers(1, 40)), 3))
    answers = []
    for _ in range(60):
        p = _pallet(rng, *rng.uniform(-3, 3, 2), rng.choice([0.0, math.pi / 2, rng.uniform(-math.pi, math.pi)]))
        # points on the deck's grown edges (corners of the box, a hair in and out)
        cp, sp = math.cos(p.yaw), math.sin(p.yaw)
        edge = []
        for k, margin in enumerate((ARM_CLEARANCE, HELD_CLEARANCE)):
            a, b = p.type.length / 2 + margin, p.type.width / 2 + margin
            for su, sv in ((1, 1), (1, -1), (-1, 1), (-1, -1)):
                for f in ((1 - 1e-12, 1 + 1e-12, 0.999, 1.0) if rng.random() < 0.3 else (1 + 1e-12, 1.0, 1.001)):
                    u, v = su * a * f, sv * b * f
                    edge.append((k, p.x + cp * u - sp * v, p.y + sp * u + cp * v))
        pick = rng.random(len(edge)) < 0.15
        lk = np.array([[e[1], e[2], 0.1] for e, s in zip(edge, pick) if s and e[0] == 0]).reshape(-1, 3)
        hk = np.array([[e[1], e[2], 0.1] for e, s in zip(edge, pick) if s and e[0] == 1]).reshape(-1, 3)
        pts = (np.r_[links, lk], np.r_[held, hk])
        h = float(rng.uniform(0.0, 1.5))
        want = _clear_plain(pts, p, h)
        assert arm_clear_of(pts, p, h) == want
        assert arm_clear_of(pts, p, h) == want  # (again, from the memo's sorted points)
        answers.append(want)
    assert len(set(answers)) == 2


@pytest.mark.parametrize("seed", range(4))
def test_the_turn_zone_from_kept_piece_polygons_is_the_zone_made_afresh(seed):
    rng = np.random.default_rng(seed)
    fp = Footprint(1.6, 1.0)
    objs = [wall_object(f"W{i}", rng.uniform(0, 10, 2), rng.uniform(0, 10, 2), 0.3, 0.1) for i in range(6)]
    objs += [pallet_object(f"P{i}", *rng.uniform(0, 10, 2), rng.uniform(0, math.pi), 1.2, 0.8) for i in range(4)]
    boundary = [(-1, -1), (11, -1), (11, 11), (-1, 11)]
    _PIECES.clear()
    fresh = turn_free_zone(SiteMap(objs, fp, boundary=boundary))
    assert len(_PIECES) > 0
    rt._ZONES.clear()
    kept = turn_free_zone(SiteMap(objs, fp, boundary=boundary))
    assert shapely.equals_exact(fresh, kept, 0.0) and fresh.wkb == kept.wkb


def _crossing_plain(base, a, b, z_floor, boxes, mask, grow) -> bool:
    """kbts.transfer_clearance.crossing_clear as it was (every masked box gathered, then its top)."""
    from kbts.transfer_clearance import CLEARANCE, _wrap

    idx = np.flatnonzero(mask)
    if idx.size == 0:
        return True
    C, E, _ = boxes
    c, e = C[idx], E[idx]
    top = c[:, 2] + e[:, 2] + CLEARANCE
    idx_hi = top > z_floor
    if not idx_hi.any():
        return True
    c, e = c[idx_hi], e[idx_hi]
    bx, by, byaw = float(base[0]), float(base[1]), float(base[3])
    ends = np.array([a, b], float)[:, :2]
    r_end = np.hypot(ends[:, 0] - bx, ends[:, 1] - by)
    ang_end = _wrap(np.arctan2(ends[:, 1] - by, ends[:, 0] - bx) - byaw)
    lo_a, hi_a = float(ang_end.min()), float(ang_end.max())
    rc = np.hypot(c[:, 0] - bx, c[:, 1] - by)
    ac = _wrap(np.arctan2(c[:, 1] - by, c[:, 0] - bx) - byaw)
    g = grow + np.hypot(e[:, 0], e[:, 1])
    radial = (rc + g >= r_end.min()) & (rc - g <= r_end.max())
    off = np.maximum(0.0, np.maximum(lo_a - ac, ac - hi_a))
    ang_ok = (rc <= g) | (np.sin(np.minimum(off, math.pi / 2)) * rc <= g)
    return not bool((radial & ang_ok).any())


@pytest.mark.parametrize("seed", range(4))
def test_the_crossing_check_on_the_boxes_above_the_floor_is_the_check_on_every_box(seed):
    """kbts.transfer_clearance.crossing_clear with the tops kept per box tuple, against the check
    that gathers every masked box first; floors at the boxes' own tops too (ties)."""
    from kbts.transfer_clearance import CLEARANCE, crossing_clear

    rng = np.random.default_rng(seed)
    n = int(rng.integers(1, 800))
    C = np.c_[rng.uniform(-4, 4, (n, 2)), rng.choice(np.arange(0, 2.0, 0.0625), n)]
    E = np.c_[rng.uniform(0.05, 0.15, (n, 2)), np.full(n, 0.03)]
    boxes = (C, E, rng.uniform(-math.pi, math.pi, n))
    tops = C[:, 2] + E[:, 2] + CLEARANCE
    answers = []
    for _ in range(80):
        base = (*rng.uniform(-1, 1, 2), 0.5, rng.uniform(-math.pi, math.pi))
        a, b = rng.uniform(-4, 4, 2), rng.uniform(-4, 4, 2)
        z = float(rng.choice(tops)) if rng.random() < 0.4 else float(rng.uniform(0, 2.2))
        mask = rng.random(n) < rng.uniform(0, 1)
        grow = float(rng.uniform(0, 0.3))
        want = _crossing_plain(base, a, b, z, boxes, mask, grow)
        assert crossing_clear(base, a, b, z, boxes, mask, grow) == want
        answers.append(want)
    assert len(set(answers)) == 2


def _visible_plain(laser_xy, reflectors, mount_z, occluders, max_range):
    """motion.localization.visible_batch as it was (every occluder edge in the crossing test)."""
    from motion.localization import BEAM_END_GAP, occluder_edges

    lp = np.atleast_2d(np.asarray(laser_xy, float))[:, :2]
    refl = np.atleast_2d(np.asarray(reflectors, float))
    rz = refl[:, 2] if refl.shape[1] > 2 else np.full(len(refl), mount_z)
    beam_z = np.minimum(mount_z, rz)
    edges, heights = occluder_edges(occluders)
    a, b = edges[:, 0], edges[:, 1]
    ab = b - a
    tall = heights[None, :] > beam_z[:, None]
    d = refl[None, :, :2] - lp[:, None, :]
    dist = np.linalg.norm(d, axis=2)
    v = dist <= max_range
    if len(edges):
        u = d / np.maximum(dist, 1e-12)[..., None]
        q = (refl[None, :, :2] - u * np.minimum(BEAM_END_GAP, dist / 2)[..., None])[:, :, None, :]
        p = lp[:, None, None, :]
        pq = q - p
        o1 = pq[..., 0] * (a[:, 1] - p[..., 1]) - pq[..., 1] * (a[:, 0] - p[..., 0])
        o2 = pq[..., 0] * (b[:, 1] - p[..., 1]) - pq[..., 1] * (b[:, 0] - p[..., 0])
        o3 = ab[:, 0] * (p[..., 1] - a[:, 1]) - ab[:, 1] * (p[..., 0] - a[:, 0])
        o4 = ab[:, 0] * (q[..., 1] - a[:, 1]) - ab[:, 1] * (q[..., 0] - a[:, 0])
        v &= ~((o1 * o2 <= 0) & (o3 * o4 <= 0) & tall[None]).any(axis=2)
    return v


@pytest.mark.parametrize("seed", range(6))
def test_the_beams_past_the_low_edges_are_the_beams_past_every_edge(seed):
    """motion.localization.visible_batch leaves out the occluder edges lower than every beam:
    the same visibility as testing every edge (walls low and tall, reflectors at several heights,
    some at the laser's own; small chunks too)."""
    from motion.localization import Occluder, visible_batch

    rng = np.random.default_rng(seed)
    occ = [Occluder(f"W{i}", box_corners(*rng.uniform(0, 10, 2), rng.uniform(0.5, 4), 0.3, rng.uniform(0, math.pi)),
                    float(rng.choice([0.2, 0.9, 1.2, 1.5, 2.4]))) for i in range(int(rng.integers(0, 25)))]
    r = int(rng.integers(1, 9))
    refl = np.c_[rng.uniform(-2, 12, (r, 2)), rng.choice([1.0, 1.2, 2.5], r)] if seed % 2 else rng.uniform(-2, 12, (r, 2))
    lps = rng.uniform(0, 10, (int(rng.integers(1, 300)), 2))
    for mount_z in (1.2, 0.5):
        want = _visible_plain(lps, refl, mount_z, occ, 12.0)
        assert np.array_equal(visible_batch(lps, refl, mount_z, occ, 12.0), want)
        assert np.array_equal(visible_batch(lps, refl, mount_z, occ, 12.0, chunk=500), want)


def test_the_occluder_edges_kept_per_polygon_are_the_edges_made_afresh():
    """motion.localization.occluder_edges with each polygon's edges kept (by its vertices)
    against the edges made from the polygons again (triangles, boxes, a degenerate one-point
    polygon left out; the same polygon at two heights)."""
    from motion import localization as lz

    rng = np.random.default_rng(5)
    polys = [rng.uniform(0, 5, (k, 2)) for k in (3, 4, 4, 1, 5)] + [rng.uniform(0, 5, (4, 3))]
    occ = [lz.Occluder(f"O{i}", p, float(h)) for i, (p, h) in enumerate(zip(polys, (0.5, 1.0, 2.0, 1.0, 1.5, 0.7)))]
    occ.append(lz.Occluder("again", polys[1], 3.0))

    def plain(occs):
        segs, hs = [], []
        for o in occs:
            p = np.asarray(o.polygon, float)[:, :2]
            if len(p) < 2:
                continue
            segs.append(np.stack([p, np.roll(p, -1, axis=0)], axis=1))
            hs.append(np.full(len(p), float(o.height)))
        return np.concatenate(segs), np.concatenate(hs)

    lz._EDGES.clear()
    for _ in range(2):  # (made, then kept)
        got, want = lz.occluder_edges(occ), plain(occ)
        assert np.array_equal(got[0], want[0]) and np.array_equal(got[1], want[1])
    assert lz.occluder_edges([])[0].shape == (0, 2, 2)
