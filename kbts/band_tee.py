"""A wall one and a half bricks thick set out from its T-junction (issue 15 items 5 and 6).

At a T-junction of two walls one and a half bricks thick the stem passes through to the far
face of the through wall in alternate courses (:func:`kbts.bond_bands.corner_offset`), and the
through wall leaves a gap for it there, its courses stopped a joint short of the stem's faces on
either side. Each side of the gap is then the stopped wall of an L corner whose partner is the
stem: set out from the stem's far face by the corner's offset, the gap's faces lie a quarter brick
from every perpend of the course that passes over the stem, and the stopped courses begin at them
with standard units. The through wall's grid from its free ends put the gap's faces wherever the
stem's offset fell (1.5-brick 3633.7 mm with a stem at 2521.2 mm: perpends lapping by 2 to 12.6 mm
beside the gap in every course, and more where the two ends' grids met mid-run). So a run free at
both ends with one T-junction (no movement joints, openings clear of the stem) is set out from the stem: the grid
left of it as a far end's mirror at the gap (:func:`kbts.bond_bands.mirror_anchor`), the grid right
of it as a start there, changing over the stem (where the course under or over a passing course is
the stem itself, not this wall); the free ends take the cuts a wall set out from a fixed point
takes. Laid both ways, the better kept (:func:`kbts.layout_setout.lay_with_tees`).
Lengths [m] along the run.
"""
from __future__ import annotations

import math

import numpy as np

from kbts import bond as bondmod
from kbts import bond_bands
from kbts import layout_band_joint as bj

TOL_CUT = 1e-4  # a grid change this far past a joint keeps that joint [m] (as kbts.run_context.TOL_CUT)


def applies(ctx, spans, movement: bool) -> bool:
    """Whether run ``ctx`` (a wall one and a half bricks thick) is set out from its T-junction:
    free at both ends, one T-junction (not a crossing), no movement joints, its openings
    ``spans`` (if any) each a brick clear of the stem's faces (the piers between them and the
    ends are laid from the stem's grids, the better of that and the ends' grids kept,
    :func:`kbts.layout_setout.lay_with_tees`)."""
    if not (ctx.bands and len(ctx.run.tees) == 1 and not ctx.run.tees[0].crossing and not movement and
            all(e.kind == "free" for e in ctx.run.ends)):
        return False
    t = ctx.run.tees[0]
    lo, hi = t.s - t.stem_thickness / 2 - ctx.l, t.s + t.stem_thickness / 2 + ctx.l
    return all(o.s1 <= lo or o.s0 >= hi for o in spans)


def set_out_from_tee(ctx) -> None:
    """Set ``ctx.zones`` (:func:`kbts.fill.zone_joints`, per (course, band)) to the grids set out
    from the run's T-junction and, where a head joint (and header joint) in the wall's range
    brings them together with the stop ends' grids of the free ends (:func:`fit_stop_ends`), from
    those too, meeting mid-way; else the free ends take the cuts (module docstring)."""
    ctx.tee_j0 = ctx.j
    if fit_stop_ends(ctx):
        _zones(ctx, True)
        ctx.tee_alts = [lambda c: (clear(c), _zones(c, False))]  # (the plain set-out: kbts.layout_setout)
    else:
        _zones(ctx, False)
    ctx.tee_set_out = True


def _anchors(ctx, k: int, leaf):
    """Course k's band ``leaf``: (pattern, start's grid anchor, the stem's left and right
    anchors, the far end's) [m]."""
    t = ctx.run.tees[0]
    j, ts = ctx.j, t.stem_thickness
    k_pass = 2 if t.stem_through_odd else 1  # (the run passes over the stem where the stem stops)
    gamma = bond_bands.corner_offset((k_pass + ctx.shift) % 2 == 1, ctx.l, j)
    pat = ctx.pattern(k, leaf)
    left = bond_bands.mirror_anchor(t.s + ts / 2 - gamma, j, pat.phase)
    right = t.s - ts / 2 + gamma - j / 2
    far = bond_bands.mirror_anchor(ctx.band_origin(1), j, pat.phase)
    return pat, ctx.band_origin(0) - j / 2, left, right, far


def _fit_loss(ctx, bands) -> float:
    """The largest lap loss [m] where the stop ends' grids meet the stem's (:func:`kbts.layout_band_joint.meet_loss`)."""
    lo = ctx.head_range[0]
    worst = 0.0
    for k, leaf in bands:
        pat, start, left, right, far = _anchors(ctx, k, leaf)
        worst = max(worst, bj.meet_loss(pat, left - start, lo), bj.meet_loss(pat, far - right, lo))
    return worst


def fit_stop_ends(ctx) -> bool:
    """Set the head joint and the header bands' joint (as :func:`kbts.layout_band_joint.fit_bonded_joints`)
    that bring the free ends' stop-end grids onto the stem's on both sides with the least lap
    loss; False (and the joint unchanged) where no joint leaves a loss under
    :data:`kbts.layout_band_joint.LOSS_OK`."""
    lo, hi = ctx.head_range
    if not (np.isfinite(lo) and np.isfinite(hi)):
        return False
    sb, hb = bj.S_BANDS, bj.H_BANDS
    if ctx.shift % 2:
        sb, hb = tuple((3 - k, lf) for k, lf in sb), tuple((3 - k, lf) for k, lf in hb)
    j0 = ctx.j
    best = (math.inf, j0, None)
    for j in sorted(np.arange(lo, hi + 1e-12, bj.STEP), key=lambda x: abs(x - j0)):
        bj.set_joints(ctx, float(j), None)
        ls = _fit_loss(ctx, sb)
        if ls >= best[0] - 1e-6:
            continue
        je = bondmod.english_header_joint(ctx.l, ctx.w, ctx.j)
        for jh in sorted(np.arange(max(lo, je - bj.H_FIT), min(hi, je + bj.H_FIT) + 1e-12, bj.H_STEP), key=lambda x: abs(x - je)):
            ctx.header_fit = float(jh)
            loss = max(ls, _fit_loss(ctx, hb), bj._drift(ctx, float(jh)))
            if loss < best[0] - 1e-6:
                best = (loss, float(j), float(jh))
    if best[0] > bj.LOSS_OK:
        bj.set_joints(ctx, j0, None)
        return False
    bj.set_joints(ctx, best[1], best[2])
    return True


def _zones(ctx, stops: bool) -> None:
    """``ctx.zones`` from the stem's grids, with the free ends' stop-end grids where ``stops``
    (each switching just past its grid's joint nearest the middle of the pier, as
    :meth:`kbts.run_context.RunCtx.far_cut`)."""
    t = ctx.run.tees[0]
    ts = t.stem_thickness
    zones: dict = {}
    for k in range(1, ctx.n_courses + 1):
        for leaf in (0, 1, None):
            pat, start, left, right, far = _anchors(ctx, k, leaf)
            if stops:
                zs = [(-math.inf, start), (_switch(pat, start, (t.s - ts / 2) / 2), left), (t.s, right),
                      (_switch(pat, right, (t.s + ts / 2 + ctx.run.length) / 2), far)]
            else:
                zs = [(-math.inf, left), (t.s, right)]
            out = [zs[0]]
            for x, g in zs[1:]:
                d = (g - out[-1][1]) / pat.period
                if abs(d - round(d)) * pat.period >= 1e-4:  # (the same grid: no change)
                    out.append((x, round(g, 9)))
            zones[(k, leaf)] = [(x, round(g, 9)) for x, g in out]
    ctx.zones = zones


def _switch(pat, anchor: float, x: float) -> float:
    """Just past the joint of the grid at ``anchor`` nearest ``x`` [m]."""
    g, _ = bondmod.grid_joints(pat, anchor, x - pat.period, x + pat.period)
    return float(g[np.argmin(np.abs(g - x))]) + TOL_CUT if len(g) else x


def clear(ctx) -> None:
    """Lay run ``ctx`` from its ends' grids again with its joint as it was (undo :func:`set_out_from_tee`)."""
    bj.set_joints(ctx, getattr(ctx, "tee_j0", ctx.j), None)
    ctx.zones = None
    ctx.tee_set_out = False
