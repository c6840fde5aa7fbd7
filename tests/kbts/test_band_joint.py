"""Issue 15 items 6 and 8: a wall one and a half bricks thick stopped at both ends takes up its
length's offset from the bond's module where the grids from its two ends meet; an offset far from
a whole number of half-brick pitches broke the EN 1996-1-1 8.1.4 lap up the middle of the wall in
every course, which no re-lay mends. The head joint is chosen within the mortar's range and the
wall's tolerance so that the two grids meet (kbts.layout_band_joint). Plans p121 and p141 of the
masonry sweep (benchmarks/bench_masonry_sweep.py, seed 15)."""
from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent))
from test_layout_invariants import EN_LAP, check_trade, lay  # noqa: E402

from kbts import run_context  # noqa: E402
from kbts.laps import measure_laps  # noqa: E402


def _wall(length, height):
    return {"units": "mm", "defaults": {"brick": "uk-215x102.5x65", "mortar": "m4", "bond": "english",
                                        "thickness": 327.5, "bed_joint": 10, "head_joint": 10,
                                        "head_joint_tolerance": 2},
            "walls": [{"id": "A", "start": [0, 0], "end": [length, 0], "height": height, "openings": []}]}


WALLS = {"p121": (_wall(5004.0, 1087.1), 13), "p141": (_wall(4532.8, 1910.0), 24)}


def _under(layout) -> tuple[int, float]:
    rep = measure_laps(layout.bricks, layout.lintels, 0.010)
    return int(np.sum(rep.lap < EN_LAP - 1e-6)), rep.min


@pytest.mark.parametrize("name", sorted(WALLS))
def test_band_joint_brings_the_two_ends_grids_together(name, monkeypatch):
    """With the nominal 10 mm joint the make-up pieces mid-wall leave perpends under 40 mm in
    most courses (warned); with the joint fitted (within 8 to 12 mm) every perpend laps by 40 mm,
    with fewer cut pieces, no piece under the minimum cut, no overlap and every brick supported
    (check_trade), every head joint within the range."""
    doc, before = WALLS[name]
    with monkeypatch.context() as m:
        m.setattr(run_context, "fit_band_joint", lambda ctx: None)
        _, old = lay(doc)
    assert _under(old)[0] == before
    plan, layout = lay(doc)
    n, least = _under(layout)
    assert n == 0 and least >= EN_LAP - 1e-6
    assert layout.quantities["cuts"]["count"] < old.quantities["cuts"]["count"]
    check_trade(plan, layout)
    b = layout.bricks
    for k in np.unique(b.course):  # head joints (gaps between neighbours in a band) within 8 to 12 mm
        for band in np.unique(np.round((b.o0 + b.o1) / 2, 3)):
            sel = (b.course == k) & (np.abs((b.o0 + b.o1) / 2 - band) < 1e-3)
            s0, s1 = np.sort(b.s0[sel]), np.sort(b.s1[sel])
            gaps = s0[1:] - s1[:-1]
            assert np.all((gaps > 0.008 - 1e-6) & (gaps < 0.012 + 1e-6))
