"""Exact shortest path for the translating vehicle: a visibility graph (issue 4 §4).

The optimality anchor for :mod:`motion.route`. The platform drives at constant yaw, so its
configuration space at that yaw is the plane minus the C-obstacles: each convex piece of
every site object (see :class:`motion.site_map.SiteMap`) Minkowski-summed with the footprint
rectangle rotated to the yaw (the convex hull of all vertex + corner sums). The shortest path
among polygonal obstacles bends only at obstacle vertices, so Dijkstra over the graph of
mutually visible vertices (plus start and goal) gives the exact optimum.

Why hand-written: no maintained Python library builds visibility graphs over arbitrary
polygons with touching allowed (pyvisgraph is unmaintained and float-fragile). Shapely's
STRtree prunes the (segment, obstacle) pairs; the exact test is a vectorised Cyrus-Beck clip
of each open segment against each candidate convex C-obstacle (interior shrunk by
``EPS_INTERIOR`` so that paths may graze obstacle boundaries). scipy's Dijkstra searches it.

``upper_bound`` [m] (the length of any known feasible path) prunes exactly: every point of a
path no longer than it lies in the ellipse with foci start and goal and that major axis, so
vertices and obstacles outside the ellipse cannot be on the optimum.

The result touches C-obstacle boundaries (it is the infimum); a real route keeps a little
clearance, so route length / visibility length >= 1.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import shapely
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import dijkstra

from motion.site_map import SiteMap, box_corners, convex_hull_2d

EPS_INTERIOR = 1e-7  # [m] segments may come this close inside a C-obstacle (grazing = free)
HULL_CACHE = 50_000  # C-obstacle hulls kept ((piece, footprint offsets) -> hull; some 30 MB at most)
_HULLS: dict[tuple, list] = {}  # (piece, offsets) -> [hull, shapely polygon or None]


@dataclass(frozen=True)
class VisibilityPath:
    """Shortest path: ``points`` (K, 2) [m] from start to goal, ``length`` [m]."""

    points: np.ndarray
    length: float


def c_obstacles(site: SiteMap, yaw: float, pad: float = 0.0) -> list[np.ndarray]:
    """Convex C-obstacles (CCW (k, 2) [m]) of the footprint at ``yaw`` [rad], the footprint
    grown by ``pad`` [m] on every side."""
    return [e[0] for e in _c_obstacle_entries(site, yaw, pad)]


def c_obstacle_polygons(site: SiteMap, yaw: float, pad: float = 0.0) -> list:
    """:func:`c_obstacles` as shapely polygons (each made once per hull: shapely geometries do
    not change, so maps sharing a piece share its polygon)."""
    out = []
    for e in _c_obstacle_entries(site, yaw, pad):
        if e[1] is None:
            e[1] = shapely.Polygon(e[0])
        out.append(e[1])
    return out


def _c_obstacle_entries(site: SiteMap, yaw: float, pad: float) -> list[list]:
    """[hull, its shapely polygon or None] per piece of ``site``, cached per map and yaw."""
    key = (round(float(yaw), 12), round(float(pad), 12))
    cache = site.__dict__.setdefault("_c_obstacles_cache", {})
    if key in cache:
        return cache[key]
    hl, hw = site.footprint.half_extents
    offsets = box_corners(0.0, 0.0, 2 * (hl + pad), 2 * (hw + pad), yaw)
    # the same piece at the same yaw has the same C-obstacle in every map (the site planner builds
    # a map per world as built, and most pieces repeat): each hull worked out once
    okey = offsets.tobytes()
    if len(_HULLS) > HULL_CACHE:
        _HULLS.clear()
    out = []
    for pc in site.pieces:
        hkey = (pc.polygon.tobytes(), pc.polygon.shape, okey)
        entry = _HULLS.get(hkey)
        if entry is None:
            pts = (pc.polygon[:, None, :] + offsets[None, :, :]).reshape(-1, 2)
            entry = _HULLS[hkey] = [convex_hull_2d(pts), None]
        out.append(entry)
    if len(cache) > 16:
        cache.clear()
    cache[key] = out
    return out


def _halfplanes(polys: list[np.ndarray]) -> tuple[np.ndarray, np.ndarray]:
    """Outward normals (M, E, 2) and offsets (M, E) with n.x < c inside; padding rows are
    never-binding (n = 0, c = +1)."""
    e_max = max(len(p) for p in polys)
    normals = np.zeros((len(polys), e_max, 2))
    offs = np.ones((len(polys), e_max))
    for i, p in enumerate(polys):
        d = np.roll(p, -1, axis=0) - p
        n = np.c_[d[:, 1], -d[:, 0]]  # outward for CCW
        n /= np.linalg.norm(n, axis=1, keepdims=True)
        normals[i, : len(p)] = n
        offs[i, : len(p)] = np.einsum("ij,ij->i", n, p) - EPS_INTERIOR
    return normals, offs


def _blocked(p: np.ndarray, q: np.ndarray, normals: np.ndarray, offs: np.ndarray) -> np.ndarray:
    """For candidate rows (segment p->q, one polygon each): does the open segment enter the
    (shrunk) polygon's interior? p, q (K, 2); normals (K, E, 2); offs (K, E)."""
    d = q - p
    a = np.einsum("ked,kd->ke", normals, d)
    b = offs - np.einsum("ked,kd->ke", normals, p)
    with np.errstate(divide="ignore", invalid="ignore"):
        r = b / a
    tmax = np.min(np.where(a > 0, r, np.inf), axis=1)
    tmin = np.max(np.where(a < 0, r, -np.inf), axis=1)
    parallel_out = np.any((a == 0) & (b <= 0), axis=1)
    return (np.minimum(tmax, 1.0) > np.maximum(tmin, 0.0)) & ~parallel_out


def _inside(points: np.ndarray, normals: np.ndarray, offs: np.ndarray) -> np.ndarray:
    """(N,) True when a point is strictly inside some (shrunk) polygon."""
    if len(normals) == 0:
        return np.zeros(len(points), bool)
    v = np.einsum("med,nd->nme", normals, points) - offs[None]
    return np.any(np.all(v < 0, axis=2), axis=1)


def shortest_path(site: SiteMap, start, goal, yaw: float,
                  upper_bound: float | None = None, pad: float = 0.0) -> VisibilityPath | None:
    """Exact shortest translation path [m] from ``start`` to ``goal`` (x, y) at constant
    ``yaw`` [rad], or None when they are not connected (or start/goal is inside an obstacle).
    ``upper_bound`` [m]: optional length of a known feasible path (exact pruning).
    ``pad`` [m]: grow the footprint (a path that keeps that clearance).

    Only bitangent edges are built (the reduced visibility graph: an edge that is not
    tangent to its end vertex's polygon cannot be on a shortest path)."""
    s = np.asarray(start, float)[:2]
    g = np.asarray(goal, float)[:2]
    polys = c_obstacles(site, yaw, pad)
    if np.allclose(s, g, atol=1e-12):
        return VisibilityPath(np.vstack([s, g]), 0.0)
    if upper_bound is not None:
        ub = upper_bound * (1 + 1e-9) + 1e-9
        keep = []
        for poly in polys:
            # a point x of the polygon inside the ellipse has |x-s| + |x-g| <= ub, and the
            # polygon's distances to s and g are no larger: so this test keeps every polygon
            # that meets the ellipse (and possibly a few more)
            ps = shapely.Polygon(poly)
            if ps.distance(shapely.Point(s)) + ps.distance(shapely.Point(g)) <= ub:
                keep.append(poly)
        polys = keep
    if polys:
        normals, offs = _halfplanes(polys)
    else:
        normals, offs = np.zeros((0, 1, 2)), np.zeros((0, 1))
    if _inside(np.vstack([s, g]), normals, offs).any():
        return None
    verts = np.vstack([s, g] + polys) if polys else np.vstack([s, g])
    # neighbours of each vertex on its polygon (start/goal: themselves = no constraint)
    prev = np.vstack([s, g] + [np.roll(p, 1, axis=0) for p in polys]) if polys else verts.copy()
    nxt = np.vstack([s, g] + [np.roll(p, -1, axis=0) for p in polys]) if polys else verts.copy()
    ok = np.ones(len(verts), bool)
    if upper_bound is not None:
        ok[2:] &= (np.linalg.norm(verts[2:] - s, axis=1) + np.linalg.norm(verts[2:] - g, axis=1)) <= ub
    cand = np.flatnonzero(ok[2:]) + 2
    ok[cand] = ~_inside(verts[cand], normals, offs)
    nodes, prev, nxt = verts[ok], prev[ok], nxt[ok]
    n = len(nodes)
    ii, jj = np.triu_indices(n, k=1)
    w = nodes[jj] - nodes[ii]

    def tangent(at: np.ndarray, d: np.ndarray) -> np.ndarray:
        a = prev[at] - nodes[at]
        b = nxt[at] - nodes[at]
        ca = d[:, 0] * a[:, 1] - d[:, 1] * a[:, 0]
        cb = d[:, 0] * b[:, 1] - d[:, 1] * b[:, 0]
        tol = 1e-12
        return ~(((ca > tol) & (cb < -tol)) | ((ca < -tol) & (cb > tol)))

    keep = tangent(ii, w) & tangent(jj, -w)
    ii, jj, w = ii[keep], jj[keep], w[keep]
    lens = np.linalg.norm(w, axis=1)
    if upper_bound is not None:
        # an edge on a path no longer than ub has both ends in the ellipse already (nodes
        # are filtered); also drop edges longer than ub
        m = lens <= ub
        ii, jj, lens = ii[m], jj[m], lens[m]
    free = np.ones(len(ii), bool)
    if polys and len(ii):
        tree = shapely.STRtree([shapely.Polygon(p) for p in polys])
        lines = shapely.linestrings(np.stack([nodes[ii], nodes[jj]], axis=1))
        seg_idx, poly_idx = tree.query(lines)
        chunk = 200_000
        for k in range(0, len(seg_idx), chunk):
            si, pi = seg_idx[k:k + chunk], poly_idx[k:k + chunk]
            bl = _blocked(nodes[ii[si]], nodes[jj[si]], normals[pi], offs[pi])
            free[si[bl]] = False
    ii, jj, lens = ii[free], jj[free], lens[free]
    graph = csr_matrix((np.r_[lens, lens], (np.r_[ii, jj], np.r_[jj, ii])), shape=(n, n))
    dist, pred = dijkstra(graph, directed=False, indices=0, return_predecessors=True)
    if not math.isfinite(dist[1]):
        return None
    path = [1]
    while path[-1] != 0:
        path.append(pred[path[-1]])
    pts = nodes[path[::-1]]
    return VisibilityPath(pts, float(dist[1]))
