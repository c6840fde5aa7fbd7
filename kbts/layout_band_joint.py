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
A run with an L corner or a stem's end (:func:`fit_bonded_joints`) has its start's grid fixed by
the partner's faces: the head joint and the header bands' joint are fitted together (signed
offsets, :func:`meet_loss`), and the run is laid too with the stretchers' joint alone fitted and
with the corner's grid run on to its free end (no mirror there), the best kept.
Such a run with openings (:func:`run_on`) is laid first with the corner's grid run on to its
free end and then as it was (the far end's mirror meeting the corner's grid in the widest
opening's courses): its joint is not fitted (measured, sweep p030, p049, p099, p127 of
``benchmarks/bench_masonry_sweep.py``: no fitted joint laid fewer perpends under the lap than
the joint as it was or the run-on grid, 1.5-brick L leg 3692.1 mm with a 483 mm door: fitted
14, as it was 6 (least lap 15.4 mm, over the door where the grids meet), run on 0), and the
second lay is made only where the first leaves perpends short (:func:`kbts.layout_setout._fitted_or_not`).
Lengths [m].
"""
from __future__ import annotations

import numpy as np

from kbts import bond as bondmod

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
        ctx.header_fit = None
        _set(ctx, ctx.joint_unfitted)
        ctx.joint_unfitted = None


TOL_MEET = 1e-4  # 0.1 mm: grids this far apart where they meet keep the start's joint (as kbts.run_context.TOL_CUT) [m]
TOL_WHOLE = 1.5e-3  # a make-up space this much under a unit is the unit in joints that much narrower (as kbts.bond.TOL_KIND) [m]
H_FIT = 1e-3  # the header bands' joint kept within this of kbts.bond.english_header_joint [m] (as kbts.bond_bands.TOL_FIT)
H_STEP = 5e-5  # candidate header joints 0.05 mm apart [m]
LOSS_OK = 16e-3  # a lap loss up to m / 4 - 40 mm (UK bricks) keeps EN 1996-1-1 8.1.4: a fit that leaves more is not taken [m]


def _loss(ctx, bands: tuple) -> float:
    """The largest lap loss [m] where the start's and the far end's grids of ``ctx`` meet over
    ``bands`` ((course type 1 or 2, leaf), ...): each band's signed offset from the nearest
    whole number of half-brick pitches (module docstring). Where the grids meet on a whole unit
    (a header, or a stretcher a whole pitch on), a space longer than the unit cannot be laid
    (the fill splits it into two slivers' worth: a joint mid-unit over and under) and one up to
    :data:`TOL_WHOLE` short is the unit only where the joints beside it may close that much
    (``ctx.head_range``): either counts as the worst loss, half a pitch."""
    worst = 0.0
    lo = ctx.head_range[0]
    for k, leaf in bands:
        pat = ctx.pattern(k, leaf)
        far = ctx.far_anchor(k, leaf)
        if far is None:
            return 0.0
        worst = max(worst, meet_loss(pat, far - ctx.g0, lo))
    return worst


def meet_loss(pat, d: float, lo: float) -> float:
    """The lap loss [m] where a grid of pattern ``pat`` meets one anchored ``d`` [m] farther on
    (:func:`_loss`), head joints down to ``lo`` [m]."""
    header = pat.elements == ("H",)
    p = pat.period if header else pat.period / 2
    n = int(round(d / p))
    s = d - p * n
    if header or n % 2 == 0:
        if s > TOL_MEET or (-TOL_WHOLE <= s < -TOL_MEET and (pat.period - pat.alongs[0]) - abs(s) < lo - 1e-9):
            s = p / 2
    return abs(s)


def _drift(ctx, jh: float) -> float:
    """How far [m] header joints ``jh`` off :func:`kbts.bond.english_header_joint` move the header
    bands' perpends from the stretcher bands' on the way from either end to mid-run."""
    return abs(jh - bondmod.english_header_joint(ctx.l, ctx.w, ctx.j)) * (ctx.run.length / 2) / (ctx.w + jh)


S_BANDS = ((1, 0), (2, 1))  # (course type, leaf) of the stretcher bands (kbts.bond_bands, no shift)
H_BANDS = ((1, 1), (2, 0))


def fit_bonded_joints(ctx) -> None:
    """Set the head joint ``ctx.j`` (0.1 mm steps in ``ctx.head_range``) and the header bands'
    joint ``ctx.header_fit`` (0.05 mm steps within :data:`H_FIT` of
    :func:`kbts.bond.english_header_joint` and in the range) of a run one and a half bricks thick
    with a corner or a stem's end (no openings, no T-junctions) so that the grid set out from the
    corner and the one from the run's far end meet with the least lap loss (:func:`_loss`, and the
    headers' drift from the stretchers, :func:`_drift`): at an L corner or a stem the start's grid
    is fixed by the partner's faces (:func:`kbts.bond_bands.corner_offset`), so the stretchers'
    joint alone cannot bring the header bands on too (the two take different pitches; 1.5-brick
    L 1391.5 x 2008.5 mm: 14 perpends under 40 mm with 10 mm joints, none fitted). Unchanged where
    the grids meet within :data:`OFF_OK` already, or no fit gains :data:`GAIN` or leaves a loss
    under :data:`LOSS_OK`. The two walls of a corner are fitted each on its own: their joints
    meet only across the corner's square, units laid at right angles."""
    if ctx.shift % 2:  # (the bands' course types swap with the shift: name the stretcher bands as laid)
        sb, hb = tuple((3 - k, leaf) for k, leaf in S_BANDS), tuple((3 - k, leaf) for k, leaf in H_BANDS)
    else:
        sb, hb = S_BANDS, H_BANDS
    j0 = ctx.j
    now = _loss(ctx, sb + hb)
    if now <= OFF_OK:
        return
    lo, hi = ctx.head_range
    if not (np.isfinite(lo) and np.isfinite(hi)) or hi - lo < STEP:
        return
    best = (now, j0, None)
    for j in sorted(np.arange(lo, hi + 1e-12, STEP), key=lambda x: abs(x - j0)):
        ctx.header_fit = None
        _set(ctx, float(j))
        ls = _loss(ctx, sb)
        if ls >= best[0] - 1e-6:
            continue
        je = bondmod.english_header_joint(ctx.l, ctx.w, ctx.j)
        for jh in sorted(np.arange(max(lo, je - H_FIT), min(hi, je + H_FIT) + 1e-12, H_STEP), key=lambda x: abs(x - je)):
            ctx.header_fit = float(jh)
            loss = max(ls, _loss(ctx, hb), _drift(ctx, float(jh)))
            if loss < best[0] - 1e-6:
                best = (loss, float(j), float(jh))
    ctx.header_fit = None
    alts = []
    if best[0] <= now - GAIN and best[0] <= LOSS_OK:
        alts.append((best[1], best[2]))
    # (the stretchers' joint alone, brought to the least offset as for free walls: the lap
    # search sometimes mends what a larger offset leaves, 1.5-brick L leg 2924.2 mm: 15 -> 0
    # perpends under 40 mm at 12 mm joints, offset 34 mm)
    _set(ctx, j0)
    fit_band_joint(ctx)
    if ctx.joint_unfitted is not None and all(abs(ctx.j - a) > 1e-9 or b is not None for a, b in alts):
        alts.append((ctx.j, None))
    ctx.joint_unfitted = None
    _set(ctx, j0)
    # (and the far end not mirrored: the corner's grid run on to the free end, which takes the
    # cuts a wall set out from a fixed point takes, where no joint in the range brings the two
    # grids together; 1.5-brick L leg 1280.5 mm against a 3134.5 mm one: 23 -> 0 under 40 mm)
    fits = [(a, b, True) for a, b in alts]
    set_joints(ctx, *(fits[0] if fits else (j0, None, True)))
    if fits:
        ctx.joint_unfitted = j0
    ctx.joint_alts = fits[1:] + [(j0, None, False)]


def set_joints(ctx, j: float, jh: float | None, mirror: bool = True) -> None:
    """Set the head joint ``j`` and the header bands' fitted joint ``jh`` (None: none) of ``ctx``
    (and the grids' anchors with them) [m]; not ``mirror``: no far end's grid (``g1`` None)."""
    ctx.header_fit = None
    _set(ctx, j)
    ctx.header_fit = jh
    if not mirror:
        ctx.g1 = None


def run_on_applies(ctx, spans, movement: bool) -> bool:
    """Whether run ``ctx`` (one and a half bricks thick) is laid first with its corner's grid run
    on to its free end (:func:`run_on`): a corner or a stem's end at its start, its far end
    free, openings ``spans``, no T-junctions, no movement joints."""
    ends = ctx.run.ends
    return bool(ctx.bands and spans and not ctx.run.tees and not movement and ends[0].kind in ("corner", "stem")
                and ends[1].kind == "free")


def run_on(ctx) -> None:
    """Lay run ``ctx`` with the corner's grid run on to the free end (``g1`` None: the free end
    takes the cuts a wall set out from a fixed point takes, and no make-up piece is laid over or
    under the widest opening), and as it was (the far end's mirror, ``ctx.joint_alts``) where
    that laps better (module docstring). Call once ``ctx.cut_at`` is set."""
    ctx.joint_alts = [(ctx.j, ctx.header_fit, True)]
    ctx.g1 = None
