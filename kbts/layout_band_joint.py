"""The head joint of a wall one and a half bricks thick stopped at both ends (issue 15 items 6, 8).

Such a run is set out from each end as a stop end (:mod:`kbts.bond_bands`), and where the two
grids meet (``RunCtx.far_cut``) each band takes up the grids' offset in one make-up piece a
course. The bands' joints lie a quarter brick apart course to course (m / 4, m = l + j: 56 mm
for UK bricks), so EN 1996-1-1 8.1.4's 40 mm leaves (m / 4 - 40 mm) for an offset: where the
make-up pieces of consecutive courses stand at different places (they do: each band's grid
changes at its own joint), a perpend between them laps by m / 4 less the offset, and an offset
farther than that from a whole number of half-brick pitches (header bands: a header and its
joint; stretcher bands: half a stretcher pitch, a half bat) leaves perpends short in every
course, which no re-lay of the pieces can mend (1.5-brick English 5004 mm, 10 mm joints: 64 mm
over 44 headers, 7.7 mm laps up the middle of the wall, 13 perpends under 40 mm). The head joint
may take any value in the mortar's range within the wall's tolerance (``RunCtx.head_range``):
:func:`fit_band_joint` takes the joint, on a 0.1 mm step, whose largest band offset is the
smallest (the nominal joint where that is within :data:`OFF_OK` already, the nearest to nominal
among equals). Not every such run laps better so (the offset is not all: a run's openings set
its courses out too, 1.5-brick 3000 mm with a door: 0 -> 4 perpends under the lap fitted): the
run is laid with the joint fitted and, where perpends are left short, with it as it was too
(:func:`unfit_band_joint`), and the better kept (:func:`kbts.layout_setout.lay_with_tees`).
Runs with openings keep their joint (:func:`kbts.run_context.make_ctx`): their lintel and pier
searches make the second lay dear (the 800 mm band pier of a 2600 mm wall: 0.9 -> 53 s of layout
CPU for the same bricks).
Lengths [m].
"""
from __future__ import annotations

import numpy as np

STEP = 1e-4  # candidate head joints 0.1 mm apart [m]
OFF_OK = 2e-3  # a largest offset this small needs no other joint [m]
GAIN = 2e-3  # another joint is taken where it brings the largest offset down this much [m]


def band_offset(ctx) -> float:
    """The largest offset [m] between the start's and the far end's grids over the bands of
    both course types of ``ctx`` (as set: ``j``, ``g0``, ``g1``), each from the nearest whole
    number of half-brick pitches (:data:`module docstring <kbts.layout_band_joint>`)."""
    worst = 0.0
    for k in (1, 2):
        for leaf in (0, 1):
            pat = ctx.pattern(k, leaf)
            far = ctx.far_anchor(k, leaf)
            if far is None:
                return 0.0
            d = far - ctx.g0
            p = pat.period if pat.elements == ("H",) else pat.period / 2
            worst = max(worst, abs(d - p * round(d / p)))
    return worst


def _set(ctx, j: float) -> None:
    ctx.j = j
    ctx.g0 = round(ctx.band_origin(0) - j / 2, 9)
    ctx.g1 = round(ctx.band_origin(1) + j / 2, 9)


def fit_band_joint(ctx) -> None:
    """Set ``ctx.j`` (and the grids' anchors ``g0``, ``g1`` with it) of a run one and a half bricks
    thick free at both ends to the head joint in ``ctx.head_range`` whose :func:`band_offset`
    is the least (module docstring); unchanged where the joint as set is within :data:`OFF_OK`
    or no joint gains :data:`GAIN` on it."""
    j0 = ctx.j
    now = band_offset(ctx)
    if now <= OFF_OK:
        return
    lo, hi = ctx.head_range
    if not (np.isfinite(lo) and np.isfinite(hi)) or hi - lo < STEP:
        return
    best, best_off = j0, now
    for j in sorted(np.arange(lo, hi + 1e-12, STEP), key=lambda x: abs(x - j0)):
        _set(ctx, float(j))
        off = band_offset(ctx)
        if off < best_off - 1e-6:
            best, best_off = float(j), off
    if best_off > now - GAIN:
        best = j0
    _set(ctx, best)
    if best != j0:
        ctx.joint_unfitted = j0


def unfit_band_joint(ctx) -> None:
    """Put back the head joint :func:`fit_band_joint` changed on ``ctx`` (and the grids' anchors)."""
    if ctx.joint_unfitted is not None:
        _set(ctx, ctx.joint_unfitted)
        ctx.joint_unfitted = None
