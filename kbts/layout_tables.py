"""From laid courses to the layout's tables: brick columns, placed lintels, walls, quantities.

Vectorised per run: each run's pieces (starts, ends along the run [m]) become bricks in the
site frame (x, y, z [m], yaw [rad]); stretcher pieces give one brick per leaf, header pieces
one brick through the wall, and a header-course piece longer than a header (the pair of bats at
a header-bond stop end, :func:`kbts.stop_ends.bat_ends`) one brick per leaf.
"""
from __future__ import annotations

import numpy as np

from kbts import bond as bondmod
from kbts.errors import CatalogError
from kbts.junctions import Junctions
from kbts.layout_model import BrickTable, Lintel, WallInfo
from kbts.openings import LintelPlacement
from kbts.run_context import EPS, RunCtx, course_pitch, n_courses
from kbts.skew import clip_pieces, is_cut, plan_areas, skew_angle
from motion.angles import wrap_angle


def bricks_table(plan, ctxs: list[RunCtx], junc: Junctions) -> dict:
    """Columns of all bricks (unsorted), vectorised per run."""
    cols: dict[str, list] = {k: [] for k in (
        "run", "course", "s0", "s1", "o0", "o1", "header", "x", "y", "z", "yaw", "wall_index",
        "brick", "length", "along", "across", "kind", "height", "bed", "cut")}
    skew_dropped = [0, 0.0]
    for ctx in ctxs:
        run = ctx.run
        parts = [(k, c, pat) for k, (course_pieces, pat) in enumerate(ctx.pieces, start=1) for c in course_pieces]
        if not parts:
            continue
        s0, s1, o0, o1, hdr, course, cut, nd, lost = piece_geometry(ctx, parts)
        skew_dropped[0] += nd
        skew_dropped[1] += lost
        oc = (o0 + o1) / 2
        half_across = (o1 - o0) / 2
        n = len(s0)
        sc = (s0 + s1) / 2
        along = s1 - s0
        yaw = run.yaw + np.where(hdr, np.pi / 2, 0.0)
        yaw = wrap_angle(yaw)
        bounds = np.array([rw.s1 for rw in run.walls])
        wpos = np.minimum(np.searchsorted(bounds, sc - EPS), len(run.walls) - 1)
        widx = np.array([rw.index for rw in run.walls])[wpos]
        cols["run"].append(np.full(n, ctx.index))
        cols["course"].append(course)
        cols["s0"].append(s0)
        cols["s1"].append(s1)
        cols["o0"].append(oc - half_across)
        cols["o1"].append(oc + half_across)
        cols["header"].append(hdr)
        cols["x"].append(run.origin[0] + sc * run.u[0] + oc * run.n[0])
        cols["y"].append(run.origin[1] + sc * run.u[1] + oc * run.n[1])
        cols["z"].append(ctx.base_z + ctx.levels.under(course) + ctx.h / 2)
        cols["yaw"].append(yaw)
        cols["wall_index"].append(widx)
        cols["brick"].append(np.full(n, ctx.brick_id, dtype=object))
        cols["length"].append(np.where(hdr, 2 * half_across, along))
        cols["along"].append(along)
        cols["across"].append(2 * half_across)
        cols["kind"].append(piece_kinds(ctx, s0, s1, hdr, cut))
        cols["cut"].append(cut)
        cols["height"].append(np.full(n, ctx.h))
        cols["bed"].append(ctx.levels.bed_under(course))
    out = {}
    for k, v in cols.items():
        out[k] = np.concatenate(v) if v else np.empty(0)
    if not len(out["cut"]):
        out["cut"] = np.empty((0, 2, 3))
    out["skew_dropped"] = tuple(skew_dropped)
    out["kind"] = out["kind"].astype(np.int8)
    out["header"] = out["header"].astype(bool)
    for k in ("run", "course", "wall_index"):
        out[k] = out[k].astype(np.int64)
    wall_ids = np.array([w.id for w in plan.walls], dtype=object)
    out["wall"] = wall_ids[out["wall_index"]] if len(out["wall_index"]) else np.empty(0, dtype=object)
    # ids: per wall and course, numbered along the wall's own direction
    rev = np.array([next(rw.reversed for rw in junc.runs[junc.wall_run[i]].walls if rw.index == i)
                    for i in range(len(plan.walls))])
    if len(out["s0"]):
        t = (out["s0"] + out["s1"]) / 2
        t = np.where(rev[out["wall_index"]], -t, t)
        oc = (out["o0"] + out["o1"]) / 2
        order = np.lexsort((oc, t, out["course"], out["wall_index"]))
        wi, co = out["wall_index"][order], out["course"][order]
        new = np.ones(len(order), bool)
        new[1:] = (wi[1:] != wi[:-1]) | (co[1:] != co[:-1])
        starts = np.flatnonzero(new)
        grp = np.cumsum(new) - 1
        num = np.arange(len(order)) - starts[grp] + 1
        ids = np.empty(len(order), dtype=object)
        ids[order] = [f"{w}-c{c:02d}-{i:03d}" for w, c, i in zip(wall_ids[wi], co, num)]
        out["id"] = ids
    else:
        out["id"] = np.empty(0, dtype=object)
    return out


def piece_geometry(ctx: RunCtx, parts: list) -> tuple:
    """The bricks of course pieces ``parts`` [(course, (starts, ends, elements, leaf), pattern)]
    of run ``ctx``, in its frame: (s0, s1 along the run, o0, o1 across it [m], header [bool],
    course, skew cuts (n, 2, 3) (:func:`kbts.skew.clip_pieces`), pieces dropped at skew ends,
    their area [m^2]). Brick by brick (a skew end's small pieces merge only within their course),
    so the pieces of one course give that course's bricks as the whole run does."""
    run = ctx.run
    leaf_o, _ = bondmod.leaves(ctx.thickness, ctx.w, ctx.j_nominal)
    nl = len(leaf_o)
    st = np.concatenate([c[0] for _, c, _ in parts])
    en = np.concatenate([c[1] for _, c, _ in parts])
    kk = np.concatenate([np.full(len(c[0]), k) for k, c, _ in parts])
    lf = np.concatenate([np.full(len(c[0]), -1 if c[3] is None else c[3]) for _, c, _ in parts])
    if ctx.bands:  # a wall one and a half bricks thick: each band has its own pattern
        pats: dict = {}
        for k, c, _ in parts:
            if (k, c[3]) not in pats:
                pats[(k, c[3])] = ctx.pattern(k, c[3])
        parts = [(k, c, pats[(k, c[3])]) for k, c, _ in parts]
    is_h = np.concatenate([np.asarray(pat.elements, dtype=object)[c[2]] == "H" for _, c, pat in parts])
    if not ctx.bands and nl > 1:
        # a header-course piece longer than a header: a pair of bats side by side, one brick
        # per leaf (a header-bond stop end, kbts.stop_ends.bat_ends)
        is_h &= (en - st) <= ctx.w + 1e-6
    # stretchers: one brick per leaf (or on their own leaf); headers: one brick through the wall
    s_idx = np.flatnonzero(~is_h & (lf < 0))
    l_idx = np.flatnonzero(~is_h & (lf >= 0))
    h_idx = np.flatnonzero(is_h)
    s0 = np.concatenate((np.repeat(st[s_idx], nl), st[l_idx], st[h_idx]))
    s1 = np.concatenate((np.repeat(en[s_idx], nl), en[l_idx], en[h_idx]))
    course = np.concatenate((np.repeat(kk[s_idx], nl), kk[l_idx], kk[h_idx]))
    hdr = np.concatenate((np.zeros(len(s_idx) * nl + len(l_idx), bool), np.ones(len(h_idx), bool)))
    oc = np.concatenate((np.tile(leaf_o, len(s_idx)), leaf_o[np.minimum(lf[l_idx], nl - 1)],
                         np.zeros(len(h_idx))))
    half_across = np.where(hdr, min(ctx.l, ctx.thickness) / 2, ctx.w / 2)
    if ctx.bands:
        # bands: stretchers and headers each on their band's centre (kbts.bond_bands)
        if len(s_idx):
            raise ValueError(f"run {ctx.index}: a stretcher piece of a two-band course has no band")
        idx = np.concatenate((l_idx, h_idx))
        band_o = np.zeros((ctx.n_courses, 2))
        for k in np.unique(kk[idx]).tolist():
            band_o[k - 1] = ctx.band(k, 0).offset, ctx.band(k, 1).offset
        oc = band_o[kk[idx] - 1, lf[idx]]
    # oblique junctions: the end units cut on the skew (kbts.skew)
    skews = [e.skew for e in run.ends if e.skew is not None]
    keep, s0, s1, o0, o1, cut, nd, lost = clip_pieces(
        skews, s0, s1, oc - half_across, oc + half_across, hdr, course, np.where(hdr, ctx.w, ctx.l),
        max(ctx.min_cut * ctx.l, ctx.min_cut_length))
    return s0[keep], s1[keep], o0[keep], o1[keep], hdr[keep], course[keep], cut[keep], nd, lost


def piece_kinds(ctx: RunCtx, s0: np.ndarray, s1: np.ndarray, hdr: np.ndarray, cut: np.ndarray) -> np.ndarray:
    """Kind codes (:data:`kbts.bond.KINDS`) of bricks [s0, s1] of run ``ctx``: a piece cut on the
    skew is a cut piece."""
    skewed = np.any(cut[:, :, :2] != 0, axis=(1, 2))
    return np.where(skewed, bondmod.KIND_CODE["cut"], bondmod.classify(s1 - s0, hdr, ctx.l, ctx.w, ctx.j_nominal))


def placed_lintels(plan, ctxs: list[RunCtx], placements: list[LintelPlacement]) -> list[Lintel]:
    out = []
    by_run = {}
    for ctx in ctxs:
        for rw in ctx.run.walls:
            by_run[rw.index] = ctx
    for lp in placements:
        ctx = by_run[lp.wall_index]
        run = ctx.run
        sc = (lp.s0 + lp.s1) / 2
        xy = run.origin + sc * run.u
        zb = ctx.base_z + ctx.levels.under(lp.course)
        out.append(Lintel(
            id=lp.id, wall=plan.walls[lp.wall_index].id, wall_index=lp.wall_index, opening=lp.opening.id,
            type=lp.type.id, run=ctx.index, length=lp.type.length, width=lp.type.width, height=lp.type.height,
            mass=lp.type.mass, x=float(xy[0]), y=float(xy[1]), z=zb + lp.type.height / 2, yaw=run.yaw,
            s0=lp.s0, s1=lp.s1, course=lp.course, courses=lp.courses, bearing=lp.bearing,
            openings=lp.openings or (lp.opening.id,)))
    return out


def wall_infos(plan, bricks, junc: Junctions, ctxs: list[RunCtx] | None = None) -> list[WallInfo]:
    """Each wall as laid; its built height is the top of its last course on the run's levels."""
    by_run = {c.index: c for c in ctxs or []}
    out = []
    for i, w in enumerate(plan.walls):
        b = bricks[i]
        r = junc.wall_run[i]
        rw = next(m for m in junc.runs[r].walls if m.index == i)
        n = n_courses(w, b)
        out.append(WallInfo(
            w.id, i, r, rw.s0, rw.s1, rw.reversed, w.base_z, w.height,
            by_run[r].levels.top(n) if r in by_run else n * course_pitch(w, b), w.thickness, n,
            b.height, w.bed_joint, w.head_joint,
            tuple((o.id, o.offset, o.width, o.sill, o.head) for o in w.openings)))
    return out


def count_quantities(plan, catalog, t: BrickTable, lintels: list[Lintel], ctxs: list[RunCtx]) -> dict:
    """Counts by brick type and kind, cuts (``lengths_mm``: the length along the wall each is cut
    to; ``sizes_mm``: "long side x short side" of each piece as cut), mortar volume [m^3] and
    mass [kg]."""
    bricks: dict[str, dict[str, int]] = {}
    mass = 0.0
    bed_area = plan_areas(t) if len(t) else np.empty(0)  # as cut (skew pieces: their outline)
    mortar = 0.0
    for bid in sorted(set(t.brick.tolist())):
        sel = t.brick == bid
        counts = np.bincount(t.kind[sel], minlength=len(bondmod.KINDS))
        d = {k: int(c) for k, c in zip(bondmod.KINDS, counts)}
        d["total"] = int(sel.sum())
        bricks[bid] = d
        bt = catalog.brick(bid)
        vol_frac = bed_area[sel] / (bt.length * bt.width)
        mass += float(bt.mass * vol_frac.sum())
    # mortar: each brick's bed joint under it and one head joint beside it, plus collar joints
    j = np.array([c.j for c in ctxs])[t.run] if len(t) else np.empty(0)
    bed = np.array([c.bed for c in ctxs])[t.run] if len(t) else np.empty(0)
    if len(t):
        mortar = float(np.sum((bed_area + j * t.across) * (t.height + bed) - bed_area * t.height))
        for c in ctxs:
            leaf_o, gap = bondmod.leaves(c.thickness, c.w, c.j_nominal)
            if c.bands:
                # one collar joint (the head joint) between the two bands of each course, as
                # long as its stretcher band
                sel = (t.run == c.index) & ~t.header
                mortar += float(np.sum(t.along[sel] * c.j_nominal * (c.h + c.bed)))
            elif gap > 0:
                sel = (t.run == c.index) & ~t.header
                mortar += float(np.sum(t.along[sel] * gap * (c.h + c.bed))) * (len(leaf_o) - 1) / len(leaf_o)
    density = {}
    for w in plan.walls:
        try:
            density[w.mortar] = catalog.mortar(w.mortar).density
        except CatalogError:
            density[w.mortar] = 0.0
    rho = float(np.mean(list(density.values()))) if density else 0.0
    lintel_counts: dict[str, int] = {}
    for lt in lintels:
        lintel_counts[lt.type] = lintel_counts.get(lt.type, 0) + 1
        mass += lt.mass
    cut = t.kind == bondmod.KIND_CODE["cut"]
    # a cut piece's size as cut: its long side and its short side (a header cut lengthwise keeps
    # the brick's length and is as wide as it runs along the wall) [mm]
    lens_mm = np.round(t.along[cut] * 1e3, 1)
    uniq, cnt = np.unique(lens_mm, return_counts=True)
    long_mm = np.round(np.where(t.header[cut], t.length[cut], t.along[cut]) * 1e3, 1)
    short_mm = np.round(np.where(t.header[cut], t.along[cut], t.across[cut]) * 1e3, 1)
    sizes: dict[str, int] = {}
    for a, b in zip(long_mm.tolist(), short_mm.tolist()):
        key = f"{a:g} x {b:g}"
        sizes[key] = sizes.get(key, 0) + 1
    # pieces cut on the skew (oblique junctions): "long side / short side x width @ angle", the
    # sides along the unit's length at its two faces, the angle of the cut to a square one [mm, deg]
    skew = np.flatnonzero(is_cut(t.cut, len(t))) if len(t) else np.empty(0, int)
    skew_sizes: dict[str, int] = {}
    for i in skew.tolist():
        hdr = bool(t.header[i])
        own_len, own_w = (t.across[i], t.along[i]) if hdr else (t.along[i], t.across[i])
        short = max(0.0, 2 * bed_area[i] / own_w - own_len)
        key = (f"{own_len * 1e3:.1f}/{short * 1e3:.1f} x {own_w * 1e3:.1f} @ "
               f"{np.degrees(skew_angle(t.cut[i], hdr)):.1f} deg")
        skew_sizes[key] = skew_sizes.get(key, 0) + 1
    brick_mass = mass - sum(lt.mass for lt in lintels)
    return {
        "bricks": bricks,
        "lintels": lintel_counts,
        "cuts": {"count": int(cut.sum()), "lengths_mm": {f"{u:g}": int(c) for u, c in zip(uniq, cnt)},
                 "sizes_mm": dict(sorted(sizes.items())),
                 "skew": {"count": int(len(skew)), "sizes_mm": dict(sorted(skew_sizes.items()))}},
        "mortar_m3": round(mortar, 6),
        "mass_kg": round(mass + mortar * rho, 3),
        "mass_breakdown_kg": {"bricks": round(brick_mass, 3), "lintels": round(sum(lt.mass for lt in lintels), 3),
                              "mortar": round(mortar * rho, 3)},
    }
