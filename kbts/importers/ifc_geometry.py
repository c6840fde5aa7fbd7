"""True geometry of IFC elements from ifcopenshell's geometry kernel (``ifcopenshell.geom``).

For bodies that are not plain extrusions (clipped by half-spaces, booleans, B-reps, surface
models, mapped items of those, walls made of parts) the kernel gives a triangulated solid in
world coordinates [m] (the file's site frame, SI units; openings are *not* subtracted: their
own solids come separately). This module turns such a mesh into what a wall needs, in a frame
along the wall: extents along (``s``) and across (``t``) the axis, bottom and top [m], the
upper envelope ``top(s)`` (the real top of gables and sloped walls) and the volume [m^3].
"""
from __future__ import annotations

import logging
import multiprocessing
from dataclasses import dataclass

import numpy as np

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class Mesh:
    """A triangulated solid: ``verts`` (N, 3) [m] world coordinates, ``faces`` (M, 3) indices."""

    verts: np.ndarray
    faces: np.ndarray

    @property
    def volume(self) -> float:
        """Enclosed volume [m^3] (divergence theorem over the faces turned to one consistent
        winding: a surface-model body's faces come from the kernel in any orientation, and
        summed as they are they cancel: the duplex's party wall read 9.0 m^3 of its 25.8)."""
        if not len(self.faces):
            return 0.0
        v = self.verts - self.verts.mean(axis=0)
        f = consistent_winding(self.verts, self.faces)
        a, b, c = v[f[:, 0]], v[f[:, 1]], v[f[:, 2]]
        return float(abs(np.einsum("ij,ij->i", a, np.cross(b, c)).sum()) / 6.0)

    @property
    def closed(self) -> bool:
        """Whether every edge is shared by exactly two triangles (a solid, so ``volume`` holds)."""
        if not len(self.faces):
            return False
        f = _welded(self.verts, self.faces)  # the kernel splits vertices at normals
        e = np.sort(np.vstack([f[:, [0, 1]], f[:, [1, 2]], f[:, [2, 0]]]), axis=1)
        e = e[e[:, 0] != e[:, 1]]
        _, counts = np.unique(e, axis=0, return_counts=True)
        return bool(np.all(counts == 2))

    def merged(self, other: "Mesh") -> "Mesh":
        return Mesh(np.vstack([self.verts, other.verts]), np.vstack([self.faces, other.faces + len(self.verts)]))


def _welded(verts: np.ndarray, faces: np.ndarray) -> np.ndarray:
    """Faces over welded vertices (coincident ones, to 1 um, made one: the kernel splits them)."""
    key = np.round(verts / 1e-6).astype(np.int64)
    _, inv = np.unique(key, axis=0, return_inverse=True)
    return inv.reshape(-1)[faces]


def consistent_winding(verts: np.ndarray, faces: np.ndarray) -> np.ndarray:
    """``faces`` with some flipped so that every edge shared by two faces is run in opposite
    directions by them (one orientation per connected piece; breadth first over shared edges).
    Faces of an edge shared by more than two are left as they come."""
    f = _welded(verts, faces)
    n = len(f)
    edges = np.vstack([f[:, [0, 1]], f[:, [1, 2]], f[:, [2, 0]]])  # edge k of face i at row k*n + i
    key = np.sort(edges, axis=1)
    _, eid, counts = np.unique(key, axis=0, return_inverse=True, return_counts=True)
    eid = eid.reshape(-1)
    pairs: dict[int, list[int]] = {}
    for row in np.flatnonzero(counts[eid] == 2):
        pairs.setdefault(int(eid[row]), []).append(int(row))
    nbr: list[list[tuple[int, bool]]] = [[] for _ in range(n)]
    for r0, r1 in pairs.values():
        same = bool(edges[r0, 0] == edges[r1, 0])  # both faces run the edge the same way
        nbr[r0 % n].append((r1 % n, same))
        nbr[r1 % n].append((r0 % n, same))
    flip = np.zeros(n, bool)
    seen = np.zeros(n, bool)
    for start in range(n):
        if seen[start]:
            continue
        seen[start] = True
        stack = [start]
        while stack:
            i = stack.pop()
            for k, same in nbr[i]:
                if not seen[k]:
                    seen[k] = True
                    flip[k] = flip[i] ^ same
                    stack.append(k)
    out = faces.copy()
    out[flip] = out[flip][:, ::-1]
    return out


def kernel_meshes(model, elements, *, scale: float | None = None, subtract_openings: bool = False) -> dict[int, Mesh]:
    """Meshes of ``elements`` by STEP id, from the geometry iterator in world coordinates [m].

    The kernel is asked for file units (``convert-back-units``) and the result scaled by
    ``scale`` (metres per file unit; default from ``ifcopenshell.util.unit``): its own unit
    conversion misses the length unit of some files (e.g. buildingSMART's IFC4X3 samples).
    Elements the kernel cannot build are missing from the result (the caller says why).
    """
    if scale is None:
        import ifcopenshell.util.unit

        scale = float(ifcopenshell.util.unit.calculate_unit_scale(model))
    import ifcopenshell.geom

    elements = list(elements)
    if not elements:
        return {}
    s = ifcopenshell.geom.settings()
    s.set("use-world-coords", True)
    s.set("disable-opening-subtractions", not subtract_openings)
    s.set("convert-back-units", True)
    out: dict[int, Mesh] = {}
    try:
        it = ifcopenshell.geom.iterator(s, model, max(1, min(2, multiprocessing.cpu_count())), include=elements)
        ok = it.initialize()
    except (RuntimeError, ValueError, TypeError) as exc:
        log.info("geometry kernel failed on %d elements: %s", len(elements), exc)
        return out
    while ok:
        try:
            sh = it.get()
            g = sh.geometry
            v = np.asarray(g.verts, float).reshape(-1, 3) * scale
            f = np.asarray(g.faces, int).reshape(-1, 3)
            if len(f) and np.all(np.isfinite(v)):
                out[int(sh.id)] = Mesh(v, f)
            ok = it.next()
        except (RuntimeError, ValueError, TypeError) as exc:  # the elements built so far are kept
            log.info("geometry kernel stopped after %d elements: %s", len(out), exc)
            break
    return out


@dataclass(frozen=True)
class Extents:
    """A body in a wall frame: origin ``a`` (x, y) [m], unit ``u`` along and ``n`` across (left)."""

    s0: float
    s1: float
    t0: float
    t1: float
    z0: float
    z1: float


def extents(points: np.ndarray, a: np.ndarray, u: np.ndarray, n: np.ndarray) -> Extents:
    """Extents of ``points`` (N, 3) [m] along ``u`` and ``n`` from ``a`` and in z."""
    d = points[:, :2] - a
    s, t = d @ u, d @ n
    return Extents(float(s.min()), float(s.max()), float(t.min()), float(t.max()),
                   float(points[:, 2].min()), float(points[:, 2].max()))


def top_profile(mesh: Mesh, a: np.ndarray, u: np.ndarray, samples: np.ndarray) -> np.ndarray:
    """The solid's top z [m] above each ``samples`` position s [m] along ``u`` from ``a``: the
    upper envelope of its triangle edges (NaN where the solid is absent)."""
    v = mesh.verts
    s = (v[:, :2] - a) @ u
    e = np.vstack([mesh.faces[:, [0, 1]], mesh.faces[:, [1, 2]], mesh.faces[:, [2, 0]]])
    sa, sb = s[e[:, 0]], s[e[:, 1]]
    za, zb = v[e[:, 0], 2], v[e[:, 1], 2]
    lo, hi = np.minimum(sa, sb), np.maximum(sa, sb)
    out = np.full(len(samples), np.nan)
    eps = 1e-9
    for i0 in range(0, len(samples), 256):
        q = samples[i0:i0 + 256][:, None]
        inside = (q >= lo - eps) & (q <= hi + eps)
        span = np.where(hi - lo > eps, hi - lo, 1.0)
        w = np.clip((q - np.where(sa <= sb, sa, sb)) / span, 0, 1)
        z_lo_end = np.where(sa <= sb, za, zb)
        z_hi_end = np.where(sa <= sb, zb, za)
        z = z_lo_end + w * (z_hi_end - z_lo_end)
        z = np.where(hi - lo > eps, z, np.maximum(za, zb))
        z = np.where(inside, z, -np.inf)
        m = z.max(axis=1)
        out[i0:i0 + 256] = np.where(np.isfinite(m), m, np.nan)
    return out


__all__ = ["Extents", "Mesh", "extents", "kernel_meshes", "top_profile"]
