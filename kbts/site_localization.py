"""Every stop localises (issue 17 §2): the error budget, which stops see enough reflectors
with a good enough geometry, and reflector posts proposed where the plan's do not suffice.

**Budget.** A brick's placement error (p95 radial, ``placement_tolerance`` [m], 2 mm) is shared
in variance between localisation, levelling, the arm and the grip
(:class:`kbts.site_options.SiteOptions`). For an isotropic 2-D normal error of per-axis
standard deviation s the radial p95 is ``P95_RADIAL`` s, so localisation may have

    s_loc = placement_tolerance * sqrt(share_localisation) / P95_RADIAL        [m, per axis]

The range-only fix from ``sweeps`` averaged laser sweeps of range noise sigma_r [m] has
position covariance sigma_r^2 / sweeps (H^T H)^-1, whose trace is sigma_r^2 GDOP^2 / sweeps
(:func:`motion.localization.gdop`); per axis that is sigma_r GDOP / sqrt(2 sweeps). A stop is
valid when at least 3 reflectors are visible and

    GDOP <= gdop_limit = s_loc sqrt(2 sweeps) / sigma_r.

(2 mm, share 0.5, 20 sweeps (2 s at 10 Hz), 1 mm noise: 3.66; 3 mm noise: 1.22.)

**Visibility** is that of :func:`motion.localization.visible_batch`: the laser sweeps a plane at
its mount height, reflectors reach it (posts), walls as built by then and the site's obstacles
taller than the beam block it. Pallets are not counted here (they are placed after the stops
are chosen); the program's localisation check counts them.

**Posts** (``reflectors: "auto"``): candidate posts every ``POST_SPACING`` on the site
boundary (just outside it: never in the vehicle's or a pallet's way) and along both faces of
every wall and beyond its ends, ``POST_WALL_GAP`` off the face (inside the wall margin the
vehicle keeps, so no station or pallet lands on one), as tall as the beam plane. Chosen
greedily against the finished walls (the worst case for every stop): each step the post that
lets the most bricks be reached from a valid stop, ties broken by how many more reflectors the
not-yet-valid stops that reach bricks would see; until every brick is reachable from a valid
stop or ``MAX_POSTS``. Where the station search then finds bricks no stop can lay and localise
at, the posts are chosen again counting, for each brick, only the stops that the finished walls
leave free and connected to the open site, where it has one (:func:`usable_reach`; the search
judges stops in that conservative world; :meth:`kbts.site_context.SiteContext.repropose_posts`):
counting the stops at a finished wall's ends, three posts "covered" a plain 5.5 m wall whose
usable stops then could not localise, and the plan was refused. (Not used first: on the room
example the posts it chooses localise the stops less well, 10 stops against 8.)
"""
from __future__ import annotations

import logging
import math
from dataclasses import dataclass, replace
from typing import Sequence

import numpy as np
import shapely

from motion.localization import Occluder, gdop_batch, visible_batch

log = logging.getLogger(__name__)

P95_RADIAL = math.sqrt(-2.0 * math.log(0.05))  # [-] radial p95 of a 2-D normal / its per-axis std
MIN_REFLECTORS = 3
POST_SPACING = 2.0  # [m] between candidate posts
POST_WALL_GAP = 0.05  # [m] candidate post to the wall face (within the vehicle's WALL_MARGIN)
POST_OUTSIDE = 0.05  # [m] boundary posts stand this far outside the site polygon
MAX_POSTS = 60
POSTS_WARNING = "reflector post(s) proposed (reflector_posts)"  # the warning that lists how many


def gdop_limit(options, range_std: float) -> float:
    """The largest GDOP [-] a stop may have under the error budget (module docstring)."""
    s_loc = options.placement_tolerance * math.sqrt(options.share_localisation) / P95_RADIAL
    return s_loc * math.sqrt(2.0 * options.localise_sweeps) / range_std


def laser_positions(poses: np.ndarray, mount: Sequence[float]) -> np.ndarray:
    """(M, 2) laser (x, y) [m] for (M, 3) platform poses (x, y, yaw)."""
    p = np.atleast_2d(np.asarray(poses, float))
    c, s = np.cos(p[:, 2]), np.sin(p[:, 2])
    return np.column_stack((p[:, 0] + c * mount[0] - s * mount[1], p[:, 1] + s * mount[0] + c * mount[1]))


@dataclass(frozen=True)
class Localiser:
    """Reflectors (R, 3) [m], the laser (mount (x, y, z) [m] in the platform frame, max range
    [m]), the site's fixed occluders, and the GDOP limit."""

    reflectors: np.ndarray
    mount: tuple[float, float, float]
    max_range: float
    fixed: tuple[Occluder, ...]
    limit: float

    def quality(self, poses: np.ndarray, occluders: Sequence[Occluder] = ()) -> tuple[np.ndarray, np.ndarray]:
        """(visible count (M,), GDOP (M,) [-], inf below 3) from (M, 3) poses with ``occluders``
        (the walls as built) besides the fixed ones."""
        lp = laser_positions(poses, self.mount)
        vis = visible_batch(lp, self.reflectors, self.mount[2], list(self.fixed) + list(occluders), self.max_range)
        return vis.sum(axis=1), gdop_batch(lp, self.reflectors, vis)

    def admissible(self, poses: np.ndarray, occluders: Sequence[Occluder] = ()) -> np.ndarray:
        """(M,) bool: at least ``MIN_REFLECTORS`` visible and the GDOP within the limit."""
        nv, g = self.quality(poses, occluders)
        return (nv >= MIN_REFLECTORS) & (g <= self.limit)


def post_candidates(plan, mount_z: float, spacing: float = POST_SPACING) -> np.ndarray:
    """(P, 3) candidate reflector posts [m] (module docstring), at the beam's height."""
    pts: list[tuple[float, float]] = []
    if plan.site.boundary:
        ring = shapely.Polygon(plan.site.boundary).buffer(POST_OUTSIDE, join_style="mitre").exterior
    else:
        xs = [c for w in plan.walls for c in (w.start[0], w.end[0])]
        ys = [c for w in plan.walls for c in (w.start[1], w.end[1])]
        ring = shapely.box(min(xs) - 3, min(ys) - 3, max(xs) + 3, max(ys) + 3).exterior
    k = max(4, int(ring.length // spacing))
    pts += [(p.x, p.y) for p in (ring.interpolate(i * ring.length / k) for i in range(k))]
    walls = []
    for w in plan.walls:
        ux, uy = w.direction
        nx, ny = -uy, ux
        h = w.thickness / 2
        walls.append(shapely.LineString([(w.start[0] - ux * h, w.start[1] - uy * h),
                                         (w.end[0] + ux * h, w.end[1] + uy * h)]).buffer(h, cap_style="flat"))
        off = h + POST_WALL_GAP
        n_al = max(2, int(math.ceil((w.length + 2 * off) / spacing)) + 1)
        for a in np.linspace(-off, w.length + off, n_al):
            for sg in (1.0, -1.0):
                pts.append((w.start[0] + ux * a + sg * nx * off, w.start[1] + uy * a + sg * ny * off))
    pts_a = np.asarray(pts, float)
    keep = np.ones(len(pts_a), bool)
    blockers = walls + [shapely.Polygon(o.polygon) for o in plan.site.obstacles]
    if blockers:
        u = shapely.union_all(blockers).buffer(0.02)
        keep &= ~shapely.contains_xy(u, pts_a[:, 0], pts_a[:, 1])
    pts_a = pts_a[keep]
    # one post per spot (wall-end candidates of walls meeting at a corner coincide)
    key = np.round(pts_a / 0.05).astype(np.int64)
    _, first = np.unique(key, axis=0, return_index=True)
    pts_a = pts_a[np.sort(first)]
    return np.c_[pts_a, np.full(len(pts_a), mount_z)]


def propose_posts(loc: Localiser, poses: np.ndarray, reach, occluders: Sequence[Occluder],
                  candidates: np.ndarray, max_posts: int = MAX_POSTS) -> tuple[np.ndarray, int]:
    """Greedy reflector posts (module docstring) for stations ``poses`` (M, 3) with sparse
    brick reach (M, n), in the world of ``occluders`` (the finished walls). Returns (posts
    (K, 3), bricks still not reachable from a valid stop)."""
    n = reach.shape[1]
    allocc = list(loc.fixed) + list(occluders)
    if len(loc.reflectors):
        base_ok = loc.admissible(poses, occluders)
    else:
        base_ok = np.zeros(len(poses), bool)
    covered0 = (reach.T.tocsr().astype(np.float32) @ base_ok.astype(np.float32)) > 0.5
    if covered0.all():
        return np.zeros((0, 3)), 0
    # only the stops that reach a brick not yet covered matter (on a long wall with good
    # reflectors, a few; the rest stay covered whatever posts are added)
    need = ~base_ok & (reach @ (~covered0).astype(np.float32) > 0.5)
    idx = np.flatnonzero(need)
    reach = reach[idx]
    poses = np.asarray(poses, float)[idx]
    lp = laser_positions(poses, loc.mount)
    vis_g = visible_batch(lp, loc.reflectors, loc.mount[2], allocc, loc.max_range)
    vis_p = visible_batch(lp, candidates, loc.mount[2], allocc, loc.max_range)  # (M, P)

    def hh(refl: np.ndarray) -> np.ndarray:  # (M, R, 3): hx^2, hy^2, hx hy
        d = refl[None, :, :2] - lp[:, None, :]
        h = d / np.maximum(np.linalg.norm(d, axis=2, keepdims=True), 1e-12)
        return np.stack([h[..., 0] ** 2, h[..., 1] ** 2, h[..., 0] * h[..., 1]], axis=2)

    acc = (np.einsum("mr,mrk->mk", vis_g.astype(float), hh(loc.reflectors)) if len(loc.reflectors)
           else np.zeros((len(lp), 3)))
    nvis = vis_g.sum(axis=1).astype(float)
    reach_t = reach.T.tocsr().astype(np.float32)  # (n, M)
    weight = np.asarray(reach.sum(axis=1)).ravel().astype(float)  # bricks per station

    def valid(a: np.ndarray, nv: np.ndarray) -> np.ndarray:
        det = a[..., 0] * a[..., 1] - a[..., 2] ** 2
        with np.errstate(divide="ignore", invalid="ignore"):
            g = np.where(det > 1e-12, np.sqrt((a[..., 0] + a[..., 1]) / det), np.inf)
        return (nv >= MIN_REFLECTORS) & (g <= loc.limit)

    ok = valid(acc, nvis)
    covered = covered0 | ((reach_t @ ok.astype(np.float32)) > 0.5)
    chosen: list[int] = []
    avail = np.ones(len(candidates), bool)
    while not covered.all() and len(chosen) < max_posts and avail.any():
        best, best_score = -1, (0, 0.0)
        for p0 in range(0, len(candidates), 64):
            ps = np.arange(p0, min(p0 + 64, len(candidates)))
            ps = ps[avail[ps]]
            if len(ps) == 0:
                continue
            v = vis_p[:, ps]  # (M, p)
            a = acc[:, None, :] + v[..., None] * hh(candidates[ps])
            nv = nvis[:, None] + v
            okp = valid(a, nv)  # (M, p)
            cov = (reach_t @ okp.astype(np.float32)) > 0.5  # (n, p)
            new = (cov & ~covered[:, None]).sum(axis=0)
            short = ~ok & (nvis < MIN_REFLECTORS)
            tie = (weight[short, None] * v[short]).sum(axis=0)
            for j, pj in enumerate(ps):
                score = (int(new[j]), float(tie[j]))
                if score > best_score:
                    best, best_score = int(pj), score
        if best < 0:
            break
        chosen.append(best)
        avail[best] = False
        acc += vis_p[:, best, None] * hh(candidates[best:best + 1])[:, 0]
        nvis += vis_p[:, best]
        ok = valid(acc, nvis)
        covered = covered0 | ((reach_t @ ok.astype(np.float32)) > 0.5)
        log.debug("reflector post %d at %s: %d of %d bricks reachable from a valid stop",
                  len(chosen), np.round(candidates[best], 2).tolist(), int(covered.sum()), n)
    return candidates[chosen], int((~covered).sum())


def usable_reach(reach, usable: np.ndarray):
    """``reach`` (sparse (M, n)) keeping, for each brick that some ``usable`` stop reaches, only
    the usable stops: the posts are chosen against the finished walls, where a stop that the
    built walls close off or box in cannot be taken (the station search's conservative world,
    :func:`kbts.stations._plan_stations`); a brick no usable stop reaches keeps all its stops
    (it is laid while the walls round it are still low). Counting such stops let three posts
    "cover" a 5.5 m wall whose stops then could not localise."""
    from scipy.sparse import diags

    r = reach.tocsr()
    u = np.asarray(usable, bool)
    r_u = diags(u.astype(np.float32)) @ r
    by_usable = np.asarray(r_u.sum(axis=0)).ravel() > 0
    r_rest = diags((~u).astype(np.float32)) @ r @ diags((~by_usable).astype(np.float32))
    out = (r_u + r_rest).tocsr()
    out.eliminate_zeros()
    return out.astype(reach.dtype)


def site_localiser(plan, layout, robot, opts, cands, reach, warnings: list[str], usable=None):
    """(:class:`Localiser` or None, proposed posts (K, 3) [m]) for the
    site options: the plan's reflectors, plus posts when ``reflectors`` is "auto" and they
    cannot localise a stop for every brick (against the finished walls). ``usable``: (M,)
    bool, the stops free and connected to the open site with every wall finished: only those
    count where a brick has one (:func:`usable_reach`); None: every candidate counts."""
    refl = np.asarray(plan.site.reflector_points, float).reshape(-1, 3) if plan.site.reflector_points else np.zeros((0, 3))
    posts = np.zeros((0, 3))
    if opts.reflector_mode == "off" or (len(refl) == 0 and opts.reflector_mode == "given"):
        if opts.reflector_mode != "off":
            warnings.append("the plan gives no reflectors: stops are not checked for localisation")
        return None, posts
    from kbts.site_world import wall_occluders

    laser = robot.sensors.laser
    range_std = opts.laser_range_noise or laser.range_noise_std
    # the laser and the obstacles stand on the vehicle's floor (site frame: raised by its level)
    floor_z = float(robot.platform.floor_z)
    fixed = tuple(Occluder(o.id, np.asarray(o.polygon, float), floor_z + o.height) for o in plan.site.obstacles)
    loc = Localiser(refl, robot.laser_mount_site, float(laser.max_range), fixed,
                    gdop_limit(opts, range_std))
    if opts.reflector_mode == "auto":
        final = wall_occluders(plan, layout, np.ones(len(layout.bricks), bool))
        target = reach if usable is None else usable_reach(reach, usable)
        posts, left = propose_posts(loc, cands.poses, target, final, post_candidates(plan, loc.mount[2]))
        if len(posts):
            loc = replace(loc, reflectors=np.r_[refl, posts])
            warnings.append(f"{len(posts)} {POSTS_WARNING} so that every stop "
                            f"localises (GDOP limit {loc.limit:.2f} from the error budget)")
        if left:
            log.info("%d bricks are not reachable from a stop that localises even with the proposed posts", left)
    return loc, posts
