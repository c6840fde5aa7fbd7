"""Header bond: the courses over lintels and the first course over a sill lap by the EN lap
(issue 15 item 6; kbts.layout_header). Walls a brick's length thick, all headers, a door and a
window with its sill on a course line; figures of benchmarks/bench_masonry.py."""
from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent))
from test_layout_invariants import (EN_LAP, check_cuts, check_no_overlap, check_trade, lay)  # noqa: E402

from kbts import layout_setout  # noqa: E402
from kbts.fill import relay  # noqa: E402
from kbts.laps import measure_laps  # noqa: E402


def _plan(length, door, window):
    return {"units": "mm", "defaults": {"brick": "uk-215x102.5x65", "mortar": "m4", "bond": "header", "thickness": 215,
                                        "bed_joint": 10, "head_joint": 10, "head_joint_tolerance": 2},
            "walls": [{"id": "W", "start": [0, 0], "end": [length, 0], "height": 1500, "openings": [
                {"id": "D1", "kind": "door", "offset": door[0], "width": door[1], "head": 1050},
                {"id": "N1", "offset": window[0], "width": window[1], "sill": 450, "head": 1050}]}]}


def _under(layout):
    rep = measure_laps(layout.bricks, layout.lintels, 0.010)
    return int(np.sum(rep.lap < EN_LAP - 1e-6)), rep.min


# (before: laid without the set-out from the faces; with the stop ends' bat pairs, which take the
# closer's joint away, 34 -> 25 and 21 -> 20 of them, kbts.stop_ends.bat_ends)
@pytest.mark.parametrize("length,door,window,before", [(3000, (450, 900), (1900, 600), 19),
                                                        (2800, (300, 760), (1700, 700), 25),
                                                        (4210, (1000, 840), (2600, 1000), 20)])
def test_courses_over_the_lintels_and_the_sill_meet_the_en_lap(length, door, window, before, monkeypatch):
    """Hand-traced on the 3000 mm wall: laid from the bottom up, the sill course (course 6) had
    no place 40 mm from both a reveal of course 7 and the joints of course 5 (the reveal fell
    mid-gap of course 5), and the course over the lintels carried the lintel ends' phase into
    the wall's grid with straight joints (19 perpends under 40 mm, the least 6.4 mm). Set out
    from the faces down and re-laid whole where needed, every perpend laps by 40 mm; the make-up
    cuts are spread along the courses, none under the minimum cut."""
    doc = _plan(length, door, window)
    with monkeypatch.context() as m:
        m.setattr(layout_setout, "_with", lambda ctx, **f: (setattr(ctx, "pier_pairs", f.get("pier_pairs", ctx.pier_pairs))
                                                          or ctx))
        m.setattr(layout_setout, "search_laps", lambda *a: ([], set()))  # (nor the last search, kbts.layout_lap_search)
        # (nor the lintels placed again after it, kbts.layout_lintel_replace)
        m.setattr(layout_setout, "relay_lintels", lambda plan, ctx, lts, warns, relaid, *a: (lts, warns, relaid))
        _, plain = lay(doc)
    assert _under(plain)[0] == before
    plan, layout = lay(doc)
    n, least = _under(layout)
    assert n == 0 and least >= EN_LAP - 1e-6
    check_trade(plan, layout)


def test_header_wall_laps_better_where_the_set_out_cannot_reach_the_lap(monkeypatch):
    """The set-out from the faces is kept only for fewer perpends under the lap, never more
    (the 3470 mm wall: 27 -> 0, its lintels placed where the pier between them can be set out:
    test_header_pier_stack); stop ends keep an end piece the next course can lap (a closer-like
    or header-like piece, not 62.5-86.3 mm: kbts.layout_header.stop_bans)."""
    doc = _plan(3470, (600, 900), (2100, 900))
    with monkeypatch.context() as m:
        m.setattr(layout_setout, "_with", lambda ctx, **f: (setattr(ctx, "pier_pairs", f.get("pier_pairs", ctx.pier_pairs))
                                                          or ctx))
        m.setattr(layout_setout, "search_laps", lambda *a: ([], set()))  # (nor the last search, kbts.layout_lap_search)
        # (nor the lintels placed again after it, kbts.layout_lintel_replace)
        m.setattr(layout_setout, "relay_lintels", lambda plan, ctx, lts, warns, relaid, *a: (lts, warns, relaid))
        _, plain = lay(doc)
    plan, layout = lay(doc)
    assert _under(layout)[0] < _under(plain)[0] == 25  # (27 before the stop ends' bat pairs)
    check_no_overlap(plan, layout)
    check_cuts(plan, layout)


def test_relay_spreads_a_shortfall_over_the_segment():
    """kbts.fill.relay, hand check: 1000 mm between two stop ends with 10 mm joints is 8
    headers and 7 joints (890 mm) plus 110 mm: 9 pieces, none under 70 mm (2 x 40 - 10) inside,
    closers allowed at the ends, every joint 40 mm from the perpends given (250 and 640 mm)."""
    forb = np.array([0.250, 0.640])
    st, en = relay(0.0, 1.0, 0.070, (0.046, 0.046), 0.1025, 0.010, forb, 0.040, np.array([0.1025, 0.04625]))
    pieces = en - st
    y = (en[:-1] + st[1:]) / 2
    assert abs(st[0]) < 1e-9 and abs(en[-1] - 1.0) < 1e-9
    assert np.allclose(st[1:] - en[:-1], 0.010)
    assert np.all(pieces <= 0.1025 + 1e-9) and np.all(pieces[1:-1] >= 0.070 - 1e-9) and np.all(pieces >= 0.046 - 1e-9)
    assert np.min(np.abs(y[:, None] - forb[None, :])) >= 0.040 - 1e-9
    assert relay(0.0, 0.2, 0.070, (0.070, 0.070), 0.1025, 0.010, np.array([0.1]), 0.040) is None  # no joint 40 mm off
