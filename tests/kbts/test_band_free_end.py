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
from test_corner_band_joint import L56, _laps_by_en_in_range, _plan, _under  # noqa: E402
from test_layout_invariants import lay  # noqa: E402

from kbts import layout_setout  # noqa: E402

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
