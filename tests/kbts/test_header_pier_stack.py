"""Header bond: a pier's stack of courses between a sill course and a lintel changes its
alternation where the two ends need it (issue 15 item 6; kbts.layout_header._pier_stack,
kbts.stop_ends.pier_pair ``parity``)."""
from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent))
from test_layout_invariants import (EN_LAP, check_cuts, check_en_laps_warned, check_no_overlap, check_trade,  # noqa: E402
                                    lay)

from kbts import courses, layout_setout  # noqa: E402
from kbts.laps import measure_laps  # noqa: E402
from kbts.stop_ends import pier_pair  # noqa: E402

W, J, PMIN = 0.1025, 0.0098, 0.046


def _laps_each_other(a, b, lap):
    return float(np.min(np.abs(a[:, None] - b[None, :]))) >= lap - 1e-6


@pytest.mark.parametrize("length", [0.470, 0.600, 0.812, 1.100])
def test_pier_pair_families_of_both_parities(length):
    """Hand check, 470 mm pier, 9.8 mm joints (the 3470 mm wall's end pier): the fewest gaps
    (7, odd) give closer-header against header-closer; 8 gaps (even) give a course with a
    closer at both ends (joints 51.25 mm from each end) against one with a header at both (one
    joint fewer). Both families lap by 40 mm course to course."""
    for parity in (0, 1):
        a, b = pier_pair(length, W, J, EN_LAP, PMIN, parity=parity)
        assert _laps_each_other(a, b, EN_LAP)
        assert a[0] == pytest.approx(W / 2)  # A starts with a closer
        assert b[0] > W / 2 + EN_LAP - 1e-6  # B with a header (or a longer piece)
        closer_last = (length - a[-1]) == pytest.approx(W / 2)
        assert closer_last == (parity == 0)  # even: A has a closer at its far end too
        assert (len(a) == len(b) + 1) == (parity == 0)
    n = pier_pair(length, W, J, EN_LAP, PMIN)
    same = [pier_pair(length, W, J, EN_LAP, PMIN, parity=p)[0] for p in (0, 1)]
    assert any(len(s) == len(n[0]) and np.allclose(s, n[0]) for s in same)  # the natural pair is one of them


def _wall_3470():
    return {"units": "mm", "defaults": {"brick": "uk-215x102.5x65", "mortar": "m4", "bond": "header",
                                        "thickness": 215, "bed_joint": 10, "head_joint": 10, "head_joint_tolerance": 2},
            "walls": [{"id": "W", "start": [0, 0], "end": [3470, 0], "height": 1500, "openings": [
                {"id": "D1", "kind": "door", "offset": 600, "width": 900, "head": 1050},
                {"id": "N1", "offset": 2100, "width": 900, "sill": 450, "head": 1050}]}]}


def _under(layout):
    rep = measure_laps(layout.bricks, layout.lintels, 0.010)
    return rep, int(np.sum(rep.lap < EN_LAP - 1e-6))


def test_end_pier_of_the_3470_wall_changes_its_alternation(monkeypatch):
    """Header 3470 mm (benchmarks/bench_masonry.py), its lintels placed as before the check of
    their bearings (the window's 1500 mm lintel at 1871.5-3371.5 mm): the pier from the
    window's reveal (3000 mm) to the wall end, courses 7-14, stands on the sill course (course 6
    runs under the reveal, so course 7 starts with a header there) and carries the lintel's end
    (its perpend at 3376.35 mm, course 15). Eight courses of the closer-header / header-closer
    pair put a header-closer course on top whose joint 3362.6 mm sat 13.75 mm from the lintel's
    end; re-laid against it, course 14 lay 0.6 mm over course 13. Set out as the pair of the
    other parity (header at both ends in course 7, closer at both in course 14) every perpend of
    the pier and of the lintel's end laps by 40 mm (11 -> 8 under the lap in the wall)."""
    monkeypatch.setattr(courses, "bearing_settable", lambda *a: (lambda s0, s1: True))
    # (nor the lintels placed again after the search, kbts.layout_lintel_replace: it moves the door's
    # lintel, 0.4175 -> 0.4365 m, 8 -> 7 under the lap; the pier's set-out is what is under test)
    monkeypatch.setattr(layout_setout, "relay_lintels", lambda plan, ctx, lts, warns, relaid, *a: (lts, warns, relaid))
    plan, layout = lay(_wall_3470())
    assert [round(lt.s0, 4) for lt in layout.lintels] == [0.4175, 1.8715]
    rep, n = _under(layout)
    pier = (rep.s > 3.000 + 0.020) & (rep.s < 3.470 - 0.020) & (rep.course >= 7) & (rep.course <= 15)
    # every course of the pier has perpends measured (fewer than 4 a course where the last search,
    # kbts.layout_lap_search, lays the pier with bat pairs at its stop ends: 25 of them)
    assert sorted(set(rep.course[pier].tolist())) == list(range(7, 16))
    assert rep.lap[pier].min() >= EN_LAP - 1e-6
    assert n <= 8
    t = layout.bricks
    c7 = (t.course == 7) & (t.s0 > 2.999)
    first = np.argmin(t.s0[c7])
    assert t.s1[c7][first] - t.s0[c7][first] > 0.073  # a header at the reveal over the sill course
    check_no_overlap(plan, layout)
    check_cuts(plan, layout)
    check_en_laps_warned(plan, layout)


def test_header_3470_lintels_where_the_pier_between_them_can_be_set_out():
    """Header 3470 mm: the door lintel ends 117.5 mm onto the 600 mm pier between the door and
    the window; the window's lintel, placed for the grid alone, began 254 mm further on, where
    no set-out of the pier's top course (pieces of at most a header, 102.5 mm) laps both lintel
    ends and the course under it: 0.4 mm over the door lintel's end, 11 perpends under the EN
    lap. Placed where the pier's course can be set out against both ends
    (kbts.layout_header.bearing_settable), and the pier's courses alternating down to the sill
    course so that the one over it has a header at the window's reveal
    (kbts.layout_header._stack_bans), every perpend of the wall laps by 40 mm; the window takes
    the 1200 mm lintel (it took the 1500 mm one)."""
    plan, layout = lay(_wall_3470())
    rep, n = _under(layout)
    assert n == 0 and rep.min >= EN_LAP - 1e-6
    lts = sorted(layout.lintels, key=lambda lt: lt.s0)
    assert lts[1].s1 - lts[1].s0 == pytest.approx(1.200)
    assert lts[1].s0 <= 2.100 - 0.100 + 1e-6 and lts[1].s1 >= 3.000 + 0.100 - 1e-6  # its 100 mm bearings
    check_trade(plan, layout)
