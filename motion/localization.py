"""Auto-locating the platform from laser ranges to reflectors (issue 4 §5; the paper §2).

Once the platform stops, a laser scanner on it sweeps 360 deg in a horizontal plane and
measures the range (and bearing) to reflectors at known site positions. The pose
(x, y, yaw) of the platform frame is the nonlinear least-squares fit
(``scipy.optimize.least_squares``) of the measurement model

    laser position   l = (x, y) + R(yaw) m          (m: laser mount in the platform frame [m])
    range            d_i = |r_i - l|                [m] (horizontal: the sweep is planar)
    bearing          b_i = atan2(r_i - l) - yaw     [rad] in the platform frame

with residuals whitened by the sensor noise (range_std [m], bearing_std [rad]), so the
returned covariance (J^T J)^-1 is in real units [m^2, rad^2]. The initial guess is the
odometry pose when given, else a closed-form linear trilateration of the laser position plus
the circular mean of the bearing-implied headings.

Geometry checks (errors, never a wrong answer): fewer than 3 visible reflectors
(``too_few_reflectors``); reflectors (nearly) on one line (``near_collinear``); a geometric
dilution of precision above ``max_gdop`` (``poor_geometry``). GDOP is the classic
sqrt(trace((H^T H)^-1)) of the range-only position problem, H the unit line-of-sight rows.

Occlusion: a reflector is visible when the laser beam (laser -> reflector, in plan) crosses no
occluder taller than the beam (the lower of mount and reflector height), and it is within
``max_range``; walls, pallets and obstacles are the occluders (shapely ray casting).
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Sequence

import numpy as np
import shapely
from scipy.optimize import least_squares

from motion.angles import wrap_angle
from motion.errors import MotionError

COLLINEAR_TOL = 0.02  # [-] smallest/largest singular value of the centred reflector layout
MAX_GDOP = 20.0  # [-]
BEAM_END_GAP = 0.01  # [m] a beam stops this short of the reflector (reflectors sit on walls)


class LocalizationError(MotionError):
    """The pose cannot be determined reliably; ``code`` says why."""

    code = "localization_failed"


@dataclass(frozen=True)
class Occluder:
    """Something that can block the laser beam: polygon (N, 2) [m], height [m]."""

    id: str
    polygon: np.ndarray
    height: float


@dataclass(frozen=True)
class LaserScan:
    """What the scanner returned: reflector indices, ranges [m], bearings [rad, platform frame];
    ``sweeps``: how many 360 deg sweeps were averaged into it (see :func:`average_scans`)."""

    indices: np.ndarray
    ranges: np.ndarray
    bearings: np.ndarray
    sweeps: int = 1


def average_scans(scans: Sequence[LaserScan]) -> LaserScan:
    """Average several sweeps taken while the platform stands still (the scanner turns at
    ``scan_rate``, e.g. 10 Hz): per reflector seen in every sweep, the mean range and the
    circular mean bearing. :func:`localize` then divides the noise by sqrt(sweeps)."""
    if not scans:
        raise LocalizationError("no laser sweeps to average", code="too_few_reflectors")
    common = set(np.asarray(scans[0].indices).tolist())
    for sc in scans[1:]:
        common &= set(np.asarray(sc.indices).tolist())
    idx = np.array(sorted(common), int)
    r = np.zeros(len(idx))
    c = np.zeros(len(idx))
    sn = np.zeros(len(idx))
    for sc in scans:
        pos = {int(k): j for j, k in enumerate(sc.indices)}
        sel = [pos[int(k)] for k in idx]
        r += np.asarray(sc.ranges)[sel]
        c += np.cos(np.asarray(sc.bearings)[sel])
        sn += np.sin(np.asarray(sc.bearings)[sel])
    return LaserScan(idx, r / len(scans), np.arctan2(sn, c), sum(sc.sweeps for sc in scans))


@dataclass(frozen=True)
class PoseEstimate:
    """Least-squares pose (x [m], y [m], yaw [rad]), covariance (3, 3) [m^2, m rad, rad^2],
    GDOP [-], the reflector indices used, whitened residual RMS [-] and solver evaluations."""

    pose: np.ndarray
    covariance: np.ndarray
    gdop: float
    used: tuple[int, ...]
    residual_rms: float
    nfev: int

    @property
    def std(self) -> np.ndarray:
        """Standard deviations (x [m], y [m], yaw [rad])."""
        return np.sqrt(np.diag(self.covariance))




def laser_position(pose: Sequence[float], mount: Sequence[float]) -> np.ndarray:
    """(x, y) [m] of the laser for a platform pose and mount (x, y[, z]) in the platform frame."""
    x, y, yaw = pose
    c, s = math.cos(yaw), math.sin(yaw)
    return np.array([x + c * mount[0] - s * mount[1], y + s * mount[0] + c * mount[1]])


def visible_reflectors(pose: Sequence[float], reflectors: np.ndarray, mount: Sequence[float],
                       occluders: Sequence[Occluder] = (), max_range: float = math.inf) -> np.ndarray:
    """(M,) bool: which reflectors (M, 2 or 3) [m] the laser sees from ``pose``."""
    refl = np.atleast_2d(np.asarray(reflectors, float))
    lp = laser_position(pose, mount)
    mount_z = mount[2] if len(mount) > 2 else 0.0
    d = np.linalg.norm(refl[:, :2] - lp, axis=1)
    vis = d <= max_range
    if occluders:
        polys = [shapely.Polygon(o.polygon) for o in occluders]
        heights = np.array([o.height for o in occluders])
        tree = shapely.STRtree(polys)
        for i, r in enumerate(refl):
            if not vis[i]:
                continue
            u = (r[:2] - lp) / max(d[i], 1e-12)
            end = r[:2] - u * min(BEAM_END_GAP, d[i] / 2)
            beam = shapely.LineString([lp, end])
            beam_z = min(mount_z, r[2] if len(r) > 2 else mount_z)
            for k in tree.query(beam, predicate="intersects"):
                if heights[k] > beam_z:
                    vis[i] = False
                    break
    return vis


def simulate_scan(pose: Sequence[float], reflectors: np.ndarray, mount: Sequence[float], *,
                  range_std: float = 0.0, bearing_std: float = 0.0,
                  rng: np.random.Generator | None = None, occluders: Sequence[Occluder] = (),
                  max_range: float = math.inf) -> LaserScan:
    """Ranges/bearings to the visible reflectors from the true ``pose``, with Gaussian noise."""
    rng = rng or np.random.default_rng()
    refl = np.atleast_2d(np.asarray(reflectors, float))
    vis = visible_reflectors(pose, refl, mount, occluders, max_range)
    idx = np.flatnonzero(vis)
    lp = laser_position(pose, mount)
    diff = refl[idx, :2] - lp
    ranges = np.linalg.norm(diff, axis=1) + rng.normal(0.0, range_std, len(idx)) * (range_std > 0)
    bearings = wrap_angle(np.arctan2(diff[:, 1], diff[:, 0]) - pose[2]
                     + rng.normal(0.0, bearing_std, len(idx)) * (bearing_std > 0))
    return LaserScan(idx, ranges, bearings)


def gdop(laser_xy: Sequence[float], reflectors: np.ndarray) -> float:
    """Range-only GDOP [-] at the laser position: sqrt(trace((H^T H)^-1))."""
    diff = np.atleast_2d(reflectors)[:, :2] - np.asarray(laser_xy)[:2]
    h = diff / np.linalg.norm(diff, axis=1, keepdims=True)
    hth = h.T @ h
    if np.linalg.cond(hth) > 1e12:
        return math.inf
    return float(np.sqrt(np.trace(np.linalg.inv(hth))))


def _initial_guess(refl: np.ndarray, ranges: np.ndarray, bearings: np.ndarray,
                   mount: Sequence[float]) -> np.ndarray:
    """Linear trilateration of the laser position, circular-mean heading, then the platform."""
    r0, d0 = refl[0], ranges[0]
    a = 2 * (refl[1:] - r0)
    b = d0 ** 2 - ranges[1:] ** 2 + np.sum(refl[1:] ** 2, axis=1) - np.sum(r0 ** 2)
    lp = np.linalg.lstsq(a, b, rcond=None)[0]
    diff = refl - lp
    yaws = np.arctan2(diff[:, 1], diff[:, 0]) - bearings
    yaw = math.atan2(np.mean(np.sin(yaws)), np.mean(np.cos(yaws)))
    c, s = math.cos(yaw), math.sin(yaw)
    return np.array([lp[0] - (c * mount[0] - s * mount[1]), lp[1] - (s * mount[0] + c * mount[1]), yaw])


def localize(scan: LaserScan, reflectors: np.ndarray, mount: Sequence[float], *,
             range_std: float = 0.003, bearing_std: float = 0.0017,
             initial: Sequence[float] | None = None, max_gdop: float = MAX_GDOP,
             collinear_tol: float = COLLINEAR_TOL) -> PoseEstimate:
    """Estimate the platform pose from a scan (see the module docstring)."""
    refl_all = np.atleast_2d(np.asarray(reflectors, float))[:, :2]
    idx = np.asarray(scan.indices, int)
    if len(idx) < 3:
        raise LocalizationError(
            f"only {len(idx)} reflector(s) visible (need 3 or more to locate the platform)",
            code="too_few_reflectors")
    refl = refl_all[idx]
    centred = refl - refl.mean(axis=0)
    sv = np.linalg.svd(centred, compute_uv=False)
    if sv[0] <= 0 or sv[-1] / sv[0] < collinear_tol:
        raise LocalizationError(
            f"visible reflectors {idx.tolist()} are (nearly) collinear "
            f"(singular value ratio {sv[-1] / max(sv[0], 1e-300):.4f} < {collinear_tol})",
            code="near_collinear")
    ranges = np.asarray(scan.ranges, float)
    bearings = np.asarray(scan.bearings, float)
    range_std = range_std / math.sqrt(max(scan.sweeps, 1))
    bearing_std = bearing_std / math.sqrt(max(scan.sweeps, 1))
    x0 = np.asarray(initial, float) if initial is not None else _initial_guess(refl, ranges, bearings, mount)
    mx, my = float(mount[0]), float(mount[1])

    def residuals(p: np.ndarray) -> np.ndarray:
        c, s = math.cos(p[2]), math.sin(p[2])
        lx, ly = p[0] + c * mx - s * my, p[1] + s * mx + c * my
        dx, dy = refl[:, 0] - lx, refl[:, 1] - ly
        rr = (np.hypot(dx, dy) - ranges) / range_std
        rb = wrap_angle(np.arctan2(dy, dx) - p[2] - bearings) / bearing_std
        return np.r_[rr, rb]

    sol = least_squares(residuals, x0, method="lm", x_scale=[1.0, 1.0, 1.0])
    j = sol.jac
    jtj = j.T @ j
    if np.linalg.cond(jtj) > 1e14:
        raise LocalizationError("the pose is not observable from these reflectors", code="poor_geometry")
    cov = np.linalg.inv(jtj)
    pose = np.array([sol.x[0], sol.x[1], float(wrap_angle(sol.x[2]))])
    g = gdop(laser_position(pose, mount), refl)
    if g > max_gdop:
        raise LocalizationError(f"geometric dilution of precision {g:.1f} exceeds {max_gdop:.1f}",
                                code="poor_geometry")
    rms = float(np.sqrt(np.mean(sol.fun ** 2)))
    return PoseEstimate(pose, cov, g, tuple(int(i) for i in idx), rms, int(sol.nfev))


EDGES_MEMO = 50_000  # occluder polygons' edges kept by their vertices (occluder_edges: the worlds as built share most)
_EDGES: dict = {}


def occluder_edges(occluders: Sequence[Occluder]) -> tuple[np.ndarray, np.ndarray]:
    """The occluders' polygon edges as (E, 2, 2) segments [m] and their heights (E,) [m]."""
    segs, hs = [], []
    for o in occluders:
        poly = np.asarray(o.polygon, float)
        key = (poly.tobytes(), poly.shape)
        got = _EDGES.get(key)
        if got is None:
            p = poly[:, :2]
            got = np.stack([p, np.roll(p, -1, axis=0)], axis=1) if len(p) >= 2 else None
            if len(_EDGES) >= EDGES_MEMO:
                _EDGES.clear()
            _EDGES[key] = got
        if got is None:
            continue
        segs.append(got)
        hs.append(float(o.height))
    if not segs:
        return np.zeros((0, 2, 2)), np.zeros(0)
    return np.concatenate(segs), np.repeat(np.array(hs, float), [len(x) for x in segs])


def visible_batch(laser_xy: np.ndarray, reflectors: np.ndarray, mount_z: float,
                  occluders: Sequence[Occluder] = (), max_range: float = math.inf,
                  chunk: int = 2_000_000) -> np.ndarray:
    """(M, R) bool: which of R reflectors (x, y[, z]) [m] the laser at each of M positions
    (x, y) [m] sees: :func:`visible_reflectors` for many laser positions at once, in numpy.

    A beam (shortened by ``BEAM_END_GAP`` at the reflector) is blocked when it crosses (or
    touches) an edge of an occluder taller than the beam (the lower of ``mount_z`` and the
    reflector's height); laser and reflectors stand outside the occluders, so crossing an edge
    is the same as entering the polygon. Works in row blocks of about ``chunk`` beam-edge
    pairs, so memory stays bounded for any M (a 1 km wall has ~100,000 candidate stops)."""
    lp = np.atleast_2d(np.asarray(laser_xy, float))[:, :2]
    refl = np.atleast_2d(np.asarray(reflectors, float))
    m, r = len(lp), len(refl)
    if m == 0 or r == 0:
        return np.zeros((m, r), bool)
    rz = refl[:, 2] if refl.shape[1] > 2 else np.full(r, mount_z)
    beam_z = np.minimum(mount_z, rz)  # (R,)
    edges, heights = occluder_edges(occluders)
    low = ~(heights[None, :] > beam_z[:, None]).any(axis=0)  # edges no beam is below: they block none
    if low.any():
        edges, heights = edges[~low], heights[~low]
    a, b = edges[:, 0], edges[:, 1]  # (E, 2)
    ab = b - a
    tall = heights[None, :] > beam_z[:, None]  # (R, E) edges that block a beam at that height
    vis = np.zeros((m, r), bool)
    rows = max(1, chunk // max(1, r * max(len(edges), 1)))
    for m0 in range(0, m, rows):
        p0 = lp[m0:m0 + rows]
        d = refl[None, :, :2] - p0[:, None, :]  # (m', R, 2)
        dist = np.linalg.norm(d, axis=2)
        v = dist <= max_range
        if len(edges):
            u = d / np.maximum(dist, 1e-12)[..., None]
            q = (refl[None, :, :2] - u * np.minimum(BEAM_END_GAP, dist / 2)[..., None])[:, :, None, :]  # (m', R, 1, 2)
            p = p0[:, None, None, :]  # (m', 1, 1, 2)
            pq = q - p
            o1 = pq[..., 0] * (a[:, 1] - p[..., 1]) - pq[..., 1] * (a[:, 0] - p[..., 0])
            o2 = pq[..., 0] * (b[:, 1] - p[..., 1]) - pq[..., 1] * (b[:, 0] - p[..., 0])
            o3 = ab[:, 0] * (p[..., 1] - a[:, 1]) - ab[:, 1] * (p[..., 0] - a[:, 0])
            o4 = ab[:, 0] * (q[..., 1] - a[:, 1]) - ab[:, 1] * (q[..., 0] - a[:, 0])
            cross = (o1 * o2 <= 0) & (o3 * o4 <= 0) & tall[None]  # (m', R, E)
            v &= ~cross.any(axis=2)
        vis[m0:m0 + rows] = v
    return vis


def gdop_batch(laser_xy: np.ndarray, reflectors: np.ndarray, visible: np.ndarray,
               chunk: int = 2_000_000) -> np.ndarray:
    """(M,) range-only GDOP [-] (:func:`gdop`) at M laser positions (x, y) [m] from the
    reflectors each sees (``visible`` (M, R) bool); inf with fewer than 3 or a singular
    geometry. Row blocks of about ``chunk`` position-reflector pairs."""
    lp = np.atleast_2d(np.asarray(laser_xy, float))[:, :2]
    refl = np.atleast_2d(np.asarray(reflectors, float))[:, :2]
    out = np.full(len(lp), math.inf)
    rows = max(1, chunk // max(1, len(refl)))
    for m0 in range(0, len(lp), rows):
        d = refl[None, :, :] - lp[m0:m0 + rows, None, :]
        h = d / np.maximum(np.linalg.norm(d, axis=2, keepdims=True), 1e-12)
        w = np.asarray(visible[m0:m0 + rows], float)
        sxx = np.einsum("mr,mr->m", w, h[..., 0] ** 2)
        syy = np.einsum("mr,mr->m", w, h[..., 1] ** 2)
        sxy = np.einsum("mr,mr->m", w, h[..., 0] * h[..., 1])
        det = sxx * syy - sxy ** 2
        ok = (w.sum(axis=1) >= 3) & (det > 1e-12 * np.maximum(sxx + syy, 1e-300) ** 2)
        blk = out[m0:m0 + rows]
        blk[ok] = np.sqrt((sxx[ok] + syy[ok]) / det[ok])
    return out
