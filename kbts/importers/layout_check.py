"""Checks of a laid-out import: overlapping bricks, laid masonry volume.

- :func:`overlapping_pairs`: brick pairs whose boxes (centre x, y, z, the brick's own yaw,
  extents along and across it, height) interpenetrate by more than ``tol`` [m] (separating-axis test in
  plan for bricks whose heights overlap); pieces cut on the skew (:mod:`kbts.skew`) are tested
  with their true outlines (each outline shrunk by ``tol``, then intersected).
- :func:`laid_volume`: bricks with their bed and head joints [m^3], the masonry volume to
  compare with the geometry kernel's wall volume (a skew piece's bed is its outline's area,
  its head joint along its bounding box).

Storeys are laid as one plan (:mod:`kbts.storeys`, :func:`kbts.pipeline.run_plan`).
"""
from __future__ import annotations

import numpy as np

TOL_OVERLAP = 1e-3  # [m] penetration below this is touching, not overlapping


def overlapping_pairs(t, tol: float = TOL_OVERLAP) -> int:
    """Number of brick pairs of table ``t`` (:class:`kbts.layout.BrickTable`) that overlap."""
    n = len(t)
    if n < 2:
        return 0
    from scipy.spatial import cKDTree

    x, y, z = np.asarray(t.x), np.asarray(t.y), np.asarray(t.z)
    along, across, h, yaw = np.asarray(t.along), np.asarray(t.across), np.asarray(t.height), np.asarray(t.yaw)
    header = np.asarray(getattr(t, "header", np.zeros(n, bool)), bool)
    # yaw is the brick's own heading: a header is turned across its wall
    along, across = np.where(header, across, along), np.where(header, along, across)
    rad = 0.5 * np.hypot(along, across)
    tree = cKDTree(np.c_[x, y, z])
    pairs = tree.query_pairs(r=float(2 * max(rad.max(), h.max())), output_type="ndarray")
    if not len(pairs):
        return 0
    i, j = pairs[:, 0], pairs[:, 1]
    keep = (np.abs(z[i] - z[j]) < (h[i] + h[j]) / 2 - tol) & (np.hypot(x[i] - x[j], y[i] - y[j]) < rad[i] + rad[j] - tol)
    i, j = i[keep], j[keep]
    if not len(i):
        return 0
    ui = np.stack([np.cos(yaw[i]), np.sin(yaw[i])], 1)
    uj = np.stack([np.cos(yaw[j]), np.sin(yaw[j])], 1)
    axes = [ui, np.stack([-ui[:, 1], ui[:, 0]], 1), uj, np.stack([-uj[:, 1], uj[:, 0]], 1)]
    d = np.stack([x[j] - x[i], y[j] - y[i]], 1)
    sep = np.zeros(len(i), bool)
    for ax in axes:
        def half(u, a, c):
            nn = np.stack([-u[:, 1], u[:, 0]], 1)
            return 0.5 * (a * np.abs(np.sum(u * ax, 1)) + c * np.abs(np.sum(nn * ax, 1)))
        ri = half(ui, along[i], across[i])
        rj = half(uj, along[j], across[j])
        sep |= np.abs(np.sum(d * ax, 1)) >= ri + rj - tol
    from kbts.skew import is_cut, outlines

    skew = is_cut(getattr(t, "cut", None), n)
    hit = np.flatnonzero(~sep)
    recheck = hit[skew[i[hit]] | skew[j[hit]]]
    if not len(recheck):
        return int(len(hit))
    import shapely

    def poly(k: int):
        return shapely.Polygon(outlines(t, [k])[0]).buffer(-tol / 2, join_style="mitre")

    clear = sum(1 for q in recheck if poly(int(i[q])).intersection(poly(int(j[q]))).area <= tol * tol)
    return int(len(hit) - clear)


def laid_volume(t, plan, sources: set | None = None) -> float:
    """Volume of the bricks of ``t`` with their joints (head joint along, bed joint under),
    joints from each brick's wall in ``plan`` [m^3]; only walls whose ``source`` is in
    ``sources`` when given."""
    if not len(t):
        return 0.0
    bed = {w.id: w.bed_joint for w in plan.walls}
    head = {w.id: w.head_joint for w in plan.walls}
    walls = np.asarray(t.wall)
    if sources is not None:
        keep = {w.id for w in plan.walls if w.source in sources}
        m = np.array([w in keep for w in walls], bool)
        if not m.any():
            return 0.0
        walls = walls[m]
        cut = getattr(t, "cut", None)
        t = type("T", (), {k: np.asarray(getattr(t, k))[m] for k in ("along", "across", "height", "x", "y", "yaw", "header")})
        t.cut = None if cut is None else np.asarray(cut)[m]
    from kbts.skew import plan_areas

    b = np.array([bed[w] for w in walls])
    j = np.array([head[w] for w in walls])
    # the bed area as cut, and the head joint beside it (along its blank's width)
    return float(np.sum((plan_areas(t) + j * np.asarray(t.across)) * (np.asarray(t.height) + b)))


def lintel_volume(layout, plan, sources: set | None = None) -> float:
    """Volume of the layout's lintels with their bed joint [m^3] (they are part of the wall:
    the kernel's solid holds them); only walls whose ``source`` is in ``sources`` when given."""
    walls = {w.id: w for w in plan.walls}
    out = 0.0
    for lt in layout.lintels:
        w = walls.get(lt.wall)
        if w is None or (sources is not None and w.source not in sources):
            continue
        out += lt.length * lt.width * (lt.height + w.bed_joint)
    return out


__all__ = ["TOL_OVERLAP", "laid_volume", "lintel_volume", "overlapping_pairs"]
