"""Issue 15 item 6: the free end of a wall one and a half bricks thick set out from a fixed point
(an L corner, a T-junction's stem faces) whose grid does not meet the free end's stop end: each
band's last pieces were cut to the length left, and the two course types' header bands ended
with joints 0.3 to 13 mm apart in every course (warned; the lap search, course by course, found
no better). Re-laid at once, both bands of both course types over the last few pitches
(kbts.band_free_end), every perpend laps by EN 1996-1-1 8.1.4. Plans p035 (T), p056 and p067 (L)
of the masonry sweep (benchmarks/bench_masonry_sweep.py, seed 15)."""
from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent))
from test_corner_band_joint import L56, T43, _joints_in_range, _laps_by_en_in_range, _plan, _under  # noqa: E402
from test_layout_invariants import EN_LAP, check_trade, lay  # noqa: E402

from kbts import band_free_end, layout_setout  # noqa: E402
from kbts.laps import measure_laps  # noqa: E402

T35 = _plan({"start": [0, 0], "end": [2246.8, 0]}, {"id": "S", "start": [1057.1, 0], "end": [1057.1, 1962.5]}, 639.8)
L67 = _plan({"start": [0, 0], "end": [1115.0, 0]}, {"id": "B", "start": [0, 0], "end": [0, 1633.0]}, 2053.6)


def _as_laid(doc, monkeypatch):
    with monkeypatch.context() as m:
        m.setattr(layout_setout, "relay_free_ends", lambda plan, ctx, lts, junc, short, relaid: (short, relaid))
        return lay(doc)[1]


@pytest.mark.parametrize("doc,run,before", [(T35, 0, 8), (L56, 1, 11), (L67, 1, 26)],
                         ids=["T-2247-stem-1057", "L-2955x2422-legB", "L-1115x1633-legB"])
def test_free_end_relaid_laps_by_en(doc, run, before, monkeypatch):
    """As laid, ``before`` perpends of the run miss the EN lap near its free end (T 2246.8 mm:
    13 mm; L legs: 0.4 and 6 mm). Re-laid, every perpend of the plan laps by 40 mm, no piece
    under the minimum cut, no overlap, all supported, every head joint within 8 to 12 mm."""
    old = _as_laid(doc, monkeypatch)
    assert _under(old, run)[0] == before
    _laps_by_en_in_range(*lay(doc))


def test_free_end_pieces_fill_the_end():
    """Every course of the T's through wall still ends at its free end (2246.8 mm) in both bands,
    its pieces end to end with head joints, none longer than a stretcher."""
    _, layout = lay(T35)
    b = layout.bricks
    sel = b.run == 0
    assert np.all(b.s1[sel] - b.s0[sel] <= 0.215 + 1e-6)
    mid = np.round((b.o0 + b.o1) / 2, 3)
    for k in np.unique(b.course[sel]):
        for band in np.unique(mid[sel & (b.course == k)]):
            m = sel & (b.course == k) & (mid == band)
            assert abs(float(b.s1[m].max()) - 2.2468) < 1e-4, (k, band)


def _short_near(layout, s: float, reach: float = 0.6) -> int:
    """Perpends under the EN lap within ``reach`` of ``s`` along run 0 [m]."""
    rep = measure_laps(layout.bricks, layout.lintels, 0.010)
    sel = (rep.run == 0) & (np.abs(rep.s - s) < reach)
    return int(np.sum(rep.lap[sel] < EN_LAP - 1e-6))


def test_free_end_courses_set_a_little_apart_relaid_as_one(monkeypatch):
    """The far free end (4164 mm) of the T with a door (sweep p043): the lap search left the odd
    courses' stretcher band starting 0.4 to 1.1 mm apart course to course, so held exactly alike
    no stack of more than 4 courses was re-laid, the next course alone found no arrangement and
    14 perpends there lapped by 4 mm. Courses within kbts.band_free_end.TOL_ALIKE (1.5 mm) laid
    as one, the difference taken up in a head joint, every perpend there laps by 40 mm and the
    plan fewer in all; the trade's rules kept, every head joint within 8 to 12 mm."""
    with monkeypatch.context() as m:
        m.setattr(band_free_end, "TOL_ALIKE", 1e-4, raising=False)  # (alike to 0.1 mm, as before)
        _, old = lay(T43)
    plan, layout = lay(T43)
    assert _short_near(old, 4.164) == 14
    assert _short_near(layout, 4.164) == 0
    (n0, m0), (n1, m1) = _under(old), _under(layout)
    assert n1 < n0 and m1 >= m0 - 1e-6
    check_trade(plan, layout)
    _joints_in_range(layout)


def test_common_start_keeps_the_head_joint_in_range():
    """Courses of a type a little apart start at their middle, moved so every head joint before it
    stays in the range; none where they are farther apart than TOL_ALIKE or no joint fits [m]."""
    rng = (0.008, 0.012)
    assert band_free_end._common_start([1.0, 1.001], [0.99, 0.991], rng) == pytest.approx(1.0005)
    assert band_free_end._common_start([1.0, 1.001], [0.9895, 0.991], rng) == pytest.approx(1.0005)
    assert band_free_end._common_start([1.0, 1.001], [0.992, 0.993], rng) == pytest.approx(1.001)
    assert band_free_end._common_start([1.0, 1.002], [0.99, 0.992], rng) is None
    assert band_free_end._common_start([1.0, 1.0014], [0.9855, 0.9914], rng) is None
