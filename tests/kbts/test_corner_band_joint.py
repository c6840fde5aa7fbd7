"""Issue 15 items 5 and 6: a wall one and a half bricks thick at an L corner or a T-junction's stem
is set out from the partner's faces (kbts.bond_bands.corner_offset) and from its free far end, and
where the two grids meet the make-up offset broke the EN 1996-1-1 8.1.4 lap up the wall. The head
joint (and the header bands' joint) is fitted within the mortar's range and the wall's tolerance
so the two grids meet (kbts.layout_band_joint.fit_bonded_joints), or the leg is laid on from the
corner with its free end taking the cuts, whichever laps better. The through wall of a T is set
out from the stem's faces as two stopped walls of L corners (kbts.band_tee). Plans p013, p056 (L),
p012, p076 and p139 (T), p179 (L) of the masonry sweep (benchmarks/bench_masonry_sweep.py, seed 15)."""
from __future__ import annotations

import importlib
import importlib.util
import sys
from pathlib import Path

import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent))
from test_layout_invariants import EN_LAP, check_trade, lay  # noqa: E402

from kbts import layout_band_joint, layout_setout, run_context  # noqa: E402
from kbts.laps import measure_laps  # noqa: E402

TOL_JOINT = 1e-6  # [m]


def _plan(a: dict, b: dict, height: float) -> dict:
    return {"units": "mm", "defaults": {"brick": "uk-215x102.5x65", "mortar": "m4", "bond": "english",
                                        "thickness": 327.5, "bed_joint": 10, "head_joint": 10,
                                        "head_joint_tolerance": 2},
            "walls": [{"id": "A", "height": height, "openings": [], **a}, {"height": height, "openings": [], **b}]}


L13 = _plan({"start": [0, 0], "end": [4510.4, 0]}, {"id": "B", "start": [0, 0], "end": [0, 2924.2]}, 1212.1)
L179 = _plan({"start": [0, 0], "end": [3134.5, 0]}, {"id": "B", "start": [0, 0], "end": [0, 1280.5]}, 1825.3)
L56 = _plan({"start": [0, 0], "end": [2955.2, 0]}, {"id": "B", "start": [0, 0], "end": [0, 2421.9]}, 913.7)
T76 = _plan({"start": [0, 0], "end": [3633.7, 0]}, {"id": "S", "start": [2521.2, 0], "end": [2521.2, 2750.5]}, 965.6)
T139 = _plan({"start": [0, 0], "end": [5403.1, 0]}, {"id": "S", "start": [2005.0, 0], "end": [2005.0, 1247.4]}, 1212.1)
T12 = _plan({"start": [0, 0], "end": [5543.7, 0]}, {"id": "S", "start": [2361.2, 0], "end": [2361.2, 1637.4]}, 605.1)


def _under(layout, run: int | None = None) -> tuple[int, float]:
    """(perpends under the EN lap, least lap [m]) of the layout, or of one run of it."""
    rep = measure_laps(layout.bricks, layout.lintels, 0.010)
    sel = np.ones(len(rep), bool) if run is None else rep.run == run
    return int(np.sum(rep.lap[sel] < EN_LAP - 1e-6)), float(rep.lap[sel].min())


def _unfitted(doc, monkeypatch):
    with monkeypatch.context() as m:
        m.setattr(run_context, "fit_bonded_joints", lambda ctx: None, raising=False)
        return lay(doc)[1]


def _joints_in_range(layout, lo=0.008, hi=0.012) -> None:
    """Every head joint (the gap between neighbours along a band of a run's course) in [lo, hi] [m]."""
    b = layout.bricks
    mid = np.round((b.o0 + b.o1) / 2, 3)
    for r in np.unique(b.run):
        for k in np.unique(b.course):
            for band in np.unique(mid[(b.run == r) & (b.course == k)]):
                sel = (b.run == r) & (b.course == k) & (mid == band)
                o = np.argsort(b.s0[sel])
                gaps = b.s0[sel][o][1:] - b.s1[sel][o][:-1]
                gaps = gaps[gaps < 0.05]  # (a stem's gap or a corner's square is no joint)
                assert np.all((gaps > lo - TOL_JOINT) & (gaps < hi + TOL_JOINT)), (r, k, band, gaps)


def _laps_by_en_in_range(plan, layout):
    """Every perpend of the plan laps by the EN lap, the trade's rules kept, every head joint
    within 8 to 12 mm."""
    n, least = _under(layout)
    assert n == 0 and least >= EN_LAP - 1e-6
    check_trade(plan, layout)
    _joints_in_range(layout)


@pytest.mark.parametrize("doc,before", [(L13, 15), (L179, 23)], ids=["L-4510x2924", "L-3134x1280"])
def test_L_corner_leg_laps_by_en_with_its_joint_fitted(doc, before, monkeypatch):
    """L 4510.4 x 2924.2 mm: with 10 mm joints the leg B keeps 15 perpends under 40 mm where its
    corner's grid meets its free end's (warned); fitted, every perpend laps by 40 mm. L 3134.5 x
    1280.5 mm: the long leg's grids cannot be brought together within 8 to 12 mm (23 under 40 mm):
    laid on from the corner, its free end taking the cuts, every perpend laps. Each head joint
    within 8 to 12 mm, no piece under the minimum cut, no overlap, all supported."""
    old = _unfitted(doc, monkeypatch)
    assert _under(old)[0] == before
    _laps_by_en_in_range(*lay(doc))


@pytest.mark.parametrize("doc,run", [(L56, 1), (T12, 1)], ids=["L-2955x2422-legB", "T-stem-1637"])
def test_corner_or_stem_fit_leaves_fewer_short_perpends(doc, run, monkeypatch):
    """The leg of an L (2421.9 mm) and the stem of a T (1637.4 mm): fitted, fewer perpends under
    the EN lap than with 10 mm joints (22 -> 11, 14 -> 7 measured) and no more cuts, the trade's
    rules kept and every head joint within 8 to 12 mm. (The fit alone: both laid without the
    free ends' re-lay, kbts.band_free_end, which trades cuts for the laps it mends.)"""
    monkeypatch.setattr(layout_setout, "relay_free_ends", lambda plan, ctx, lts, junc, short, relaid: (short, relaid))
    old = _unfitted(doc, monkeypatch)
    plan, layout = lay(doc)
    assert _under(layout, run)[0] < _under(old, run)[0]
    assert layout.quantities["cuts"]["count"] <= old.quantities["cuts"]["count"]
    check_trade(plan, layout)
    _joints_in_range(layout)


def test_fit_bonded_joints_keeps_the_header_joint_near_english():
    """The fit's header joint stays within 1 mm of kbts.bond.english_header_joint of its head
    joint, both within the wall's range, and the grids then meet with a lap loss under 16 mm
    (m / 4 - 40 mm), less than with the nominal joint."""
    from kbts.bond import english_header_joint
    seen = []
    orig = getattr(run_context, "fit_bonded_joints", lambda ctx: None)

    bands = ((1, 0), (2, 1), (1, 1), (2, 0))

    def spy(ctx):
        before = layout_band_joint._loss(ctx, bands)
        orig(ctx)
        seen.append((ctx.index, ctx.j, ctx.header_fit, ctx.head_range, ctx.shift))
        if ctx.header_fit is not None:
            after = layout_band_joint._loss(ctx, bands)
            assert after <= layout_band_joint.LOSS_OK and after < before - layout_band_joint.GAIN
    with pytest.MonkeyPatch.context() as mp:
        mp.setattr(run_context, "fit_bonded_joints", spy, raising=False)
        lay(L13)
    fitted = [s for s in seen if s[2] is not None]
    assert fitted
    for _, j, jh, (lo, hi), _ in fitted:
        assert lo - TOL_JOINT <= j <= hi + TOL_JOINT and lo - TOL_JOINT <= jh <= hi + TOL_JOINT
        assert abs(jh - english_header_joint(0.215, 0.1025, j)) <= 1e-3 + TOL_JOINT



@pytest.mark.parametrize("doc,before", [(T76, 34), (T139, 59)], ids=["T-3634-stem-2521", "T-5403-stem-2005"])
def test_tee_through_wall_set_out_from_the_stem_laps_by_en(doc, before, monkeypatch):
    """The through wall of a 1.5-brick T, its grid from its free ends: perpends beside the stem's
    gap (and where the two ends' grids met) lap by 2 to 13 mm in every course (34 and 59 under
    40 mm, warned). Set out from the stem's faces, every perpend of the plan laps by 40 mm, the
    trade's rules kept, every head joint within 8 to 12 mm."""
    with monkeypatch.context() as m:
        if importlib.util.find_spec("kbts.band_tee") is not None:
            m.setattr(importlib.import_module("kbts.band_tee"), "applies", lambda *a: False)
        _, old = lay(doc)
    assert _under(old)[0] == before
    _laps_by_en_in_range(*lay(doc))


def _door(oid: str, offset: float, width: float, head: float) -> dict:
    return {"id": oid, "kind": "door", "offset": offset, "width": width, "head": head}


L49 = _plan({"start": [0, 0], "end": [3692.1, 0], "openings": [_door("A0", 475.3, 483.1, 424.7)]},
            {"id": "B", "start": [0, 0], "end": [0, 2551.4]}, 837.3)
L99 = _plan({"start": [0, 0], "end": [3707.4, 0]},
            {"id": "B", "start": [0, 0], "end": [0, 3567.9], "openings": [_door("B0", 1092.3, 572.3, 575.6)]}, 979.9)


@pytest.mark.parametrize("doc,run,before", [(L49, 0, 6), (L99, 1, 21)], ids=["L-3692-door-legA", "L-3568-door-legB"])
def test_corner_leg_with_a_door_laid_on_from_the_corner_laps_by_en(doc, run, before, monkeypatch):
    """The leg of a 1.5-brick L with a door (sweep p049, p099): with its free end's grid mirrored,
    the two grids meet over the door (courses over its lintel: 15.4 mm laps; and 0.8 mm beside the
    reveal) and 6 and 21 perpends miss the EN lap. Laid on from the corner, its free end taking
    the cuts (kbts.layout_band_joint.run_on), every perpend of the plan laps by 40 mm, the trade's
    rules kept, every head joint within 8 to 12 mm."""
    with monkeypatch.context() as m:
        m.setattr(run_context, "run_on_applies", lambda *a: False, raising=False)
        _, old = lay(doc)
    assert _under(old, run)[0] == before
    _laps_by_en_in_range(*lay(doc))


T43 = _plan({"start": [0, 0], "end": [4164.0, 0], "openings": [_door("A0", 516.7, 1161.3, 623.9)]},
            {"id": "S", "start": [2645.6, 0], "end": [2645.6, 1807.7]}, 1091.8)


def test_tee_through_wall_with_a_door_set_out_from_the_stem(monkeypatch):
    """The through wall of a 1.5-brick T with a door in its first pier (sweep p043): laid from
    its free ends' grids, perpends beside the stem's gap lap by 2 to 6 mm in every course (34
    under 40 mm in the plan). Set out from the stem's faces as without openings (the door a
    brick clear of the stem, kbts.band_tee.applies), fewer perpends miss the lap (26 measured;
    12 with its far free end re-laid, kbts.band_free_end) and the least lap is no smaller; the
    trade's rules kept, every head joint within 8 to 12 mm."""
    band_tee = importlib.import_module("kbts.band_tee")
    orig = band_tee.applies
    with monkeypatch.context() as m:
        m.setattr(band_tee, "applies", lambda ctx, spans, movement: not spans and orig(ctx, spans, movement))
        _, old = lay(T43)
    plan, layout = lay(T43)
    (n0, m0), (n1, m1) = _under(old), _under(layout)
    assert n0 == 34 and n1 < n0 and m1 >= m0 - 1e-6
    check_trade(plan, layout)
    _joints_in_range(layout)
