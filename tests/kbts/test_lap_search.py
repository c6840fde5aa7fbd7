"""Issue 15 item 6: laps under EN 1996-1-1 8.1.4 (max(0.4 x unit height, 40 mm)) the laid
courses still left are searched for (kbts.layout_lap_search, kbts.layout_pier_search): laid to
the lap where an arrangement is found, or warned with the figure and the arrangements tried."""
from __future__ import annotations

import functools
import sys
from pathlib import Path

import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent))
from test_layout_invariants import EN_LAP, check_trade, lay  # noqa: E402

from kbts import layout_setout  # noqa: E402
from kbts import layout_pier_search as ps  # noqa: E402
from kbts.laps import measure_laps  # noqa: E402

UK = "uk-215x102.5x65"


def _doc(walls, bond="header", thickness=215):
    return {"units": "mm", "defaults": {"brick": UK, "mortar": "m4", "bond": bond, "thickness": thickness,
                                        "bed_joint": 10, "head_joint": 10, "head_joint_tolerance": 2}, "walls": walls}


HEADER_2444 = _doc([{"id": "W", "start": [0, 0], "end": [2444, 0], "height": 1300,
                     "openings": [{"id": "N1", "offset": 250, "width": 500, "sill": 450, "head": 1050}]}])
HEADER_TEE = {"units": "mm", "defaults": {"brick": UK, "mortar": "m4", "bond": "header", "thickness": 215},
              "walls": [{"id": "A", "start": [0, 0], "end": [3000, 0], "height": 900},
                        {"id": "S", "start": [1500, 0], "end": [1500, 1500], "height": 900}]}
BRICK_15 = _doc([{"id": "W", "start": [0, 0], "end": [3000, 0], "height": 1200,
                  "openings": [{"id": "D1", "kind": "door", "offset": 1050, "width": 900, "head": 975}]}],
                bond="english", thickness=327.5)


def _under(layout) -> tuple[int, float]:
    rep = measure_laps(layout.bricks, layout.lintels, 0.010)
    return int(np.sum(rep.lap < EN_LAP - 1e-6)), rep.min


def _without_search(doc, monkeypatch):
    """The plan laid without the lap search (nor the tee set-out, which lays the header tee
    to the lap by moving its grid: kbts.layout_setout.lay_with_tees, nor the lintels placed
    again after the search, which search near them: kbts.layout_lintel_replace)."""
    with monkeypatch.context() as m:
        m.setattr(layout_setout, "search_laps", lambda *a: ([], set()))
        m.setattr(layout_setout, "relay_lintels", lambda plan, ctx, lts, warns, relaid, *a: (lts, warns, relaid))
        m.setattr(layout_setout, "tee_shifts", lambda ctx: [])
        return lay(doc)


@pytest.mark.parametrize("doc,before", [(HEADER_2444, 3), (HEADER_TEE, 4)], ids=["header-2444", "header-tee"])
def test_the_search_lays_the_last_perpends_to_the_en_lap(doc, before, monkeypatch):
    """Header bond 2444 mm with a 500 mm window 250 mm from its end: the pier's reveal over the
    sill course's joint (24.2 mm) and the far reveal (29.8 mm) had no place once the courses
    under them were laid; the tee's courses beside the stem 37.5 mm. Re-laid (the 250 mm pier by
    every arrangement of its eight courses, the rest of the run set out course by course to its
    reveals and lintel ends), every perpend laps by 40 mm, no piece under the minimum cut."""
    _, old = _without_search(doc, monkeypatch)
    assert _under(old)[0] == before
    plan, layout = lay(doc)
    n, least = _under(layout)
    assert n == 0 and least >= EN_LAP - 1e-6
    assert not [w for w in layout.warnings if "lap the course below" in w]
    check_trade(plan, layout)


NF_3740 = {"units": "mm", "defaults": {"brick": "de-nf-240x115x71", "mortar": "m4", "bond": "english", "thickness": 365,
                                      "bed_joint": 12, "head_joint": 10, "head_joint_tolerance": 2},
           "walls": [{"id": "W", "start": [0, 0], "end": [3740, 0], "height": 1500,
                      "openings": [{"id": "F1", "offset": 1245, "width": 1010, "sill": 415, "head": 1162}]}]}


@functools.lru_cache(maxsize=1)
def _nf_laid():
    """The NF wall laid once for the two tests that read it (a few seconds of layout)."""
    return lay(NF_3740)


def test_the_lap_warning_names_what_was_searched(monkeypatch):
    """Where no arrangement is found (the NF wall one and a half bricks thick with the search
    alone, its pier's column not re-laid: the 1245 mm pier beside its window,
    test_nf_pier_cannot_lap_the_course_under_its_sill), the warning keeps the figure and says
    what the search tried; before, only the figure."""
    from kbts import layout_lap_column

    _, old = _without_search(NF_3740, monkeypatch)
    (w_old,) = [w for w in old.warnings if "lap the course below" in w]
    assert "search" not in w_old
    monkeypatch.setattr(layout_lap_column, "MAX_COLUMNS", 0)
    plan, layout = lay(NF_3740)
    (w,) = [w for w in layout.warnings if "lap the course below" in w]
    assert " mm, in course " in w and "the geometry allows no better within the search" in w
    assert "re-laid whole" in w and "from the bottom up and from the top down" in w
    assert "both bands of both course types at once" in w
    check_trade(plan, layout)


def _band_reachable(a, b, pmin, pmax, j, forb, lap, step=0.0005):
    """Independent of the project: whether one band of pieces ``pmin`` to ``pmax`` long with
    joints ``j`` can fill [a, b] with every joint at least ``lap`` from ``forb`` (a lattice of
    ``step``, reachability of joint positions) [m]."""
    xs = np.arange(a, b + 1e-12, step)
    okj = np.min(np.abs(xs[:, None] - np.asarray(forb)[None, :]), axis=1) >= lap - 1e-9
    reach = np.zeros(len(xs), bool)
    first = xs - a - j / 2
    reach |= okj & (first >= pmin - 1e-9) & (first <= pmax + 1e-9)
    for i in range(len(xs)):
        if reach[i]:
            ln = xs - xs[i] - j
            reach |= okj & (ln >= pmin - 1e-9) & (ln <= pmax + 1e-9)
    last = b - xs - j / 2
    return bool(np.any(reach & (last >= pmin - 1e-9) & (last <= pmax + 1e-9)))


def test_nf_pier_cannot_lap_the_course_under_its_sill():
    """The 1.5-brick NF wall's 1245 mm pier (a stop end and the window's reveal; NF headers
    52.5-115 mm, 10 mm joints) over course 5, the full course under the sill, laid as the bond
    sets it out from the stop end (header band: a closer, then headers, joints at 57.5 + 125 n
    mm). Proof: the header band of the pier's course over it keeps 40 mm from those joints, so
    its joints lie in the windows [97.5, 142.5] + 125 n mm, one in each (two in one are under
    52.5 + 10 mm apart, skipping one needs more than 115 + 10 mm); its first joint is at most
    120 mm (a piece of at most 115 mm from the stop end) and each next at most 125 mm further,
    so its ninth is at most 1120 mm, while the last piece to the reveal (at most 115 mm) needs a
    joint at 1125 mm or beyond, and the tenth window starts at 1222.5 mm, leaving under 52.5 mm
    to the reveal (with course 5's joints 35 mm nearer the stop end, or 40 mm further from it, the
    windows fit). So no arrangement of the pier laps course 5 as laid, whichever course type
    stands on it: the lap search alone leaves the lap warning with its figure (5.0 mm) for
    that course 5; laid alone (no course under or over it) the pier has arrangements. Both
    checked here by an exhaustive search independent of the project and by
    kbts.layout_band_pier.solve. The courses under the sill and over the head re-laid with the
    pier (kbts.layout_lap_column) lap: test_nf_pier_laps_with_its_column_re_laid."""
    from kbts import layout_band_pier as bp

    below = 0.0575 + 0.125 * np.arange(10)
    assert not _band_reachable(0.0, 1.245, 0.0525, 0.115, 0.010, below, 0.040)
    assert _band_reachable(0.0, 1.245, 0.0525, 0.115, 0.010, below - 0.035, 0.040)  # (35 mm nearer the stop end: it fits)
    h = bp.Rows(0.0525, 0.115, 0.010, (0.115, 0.0525))
    s = bp.Rows(0.060, 0.240, 0.010, (0.240, 0.115, 0.1775))
    none = np.empty(0)
    assert bp.solve(0.0, 1.245, h, s, 0.040, (below, none)) is None
    assert bp.solve(0.0, 1.245, h, s, 0.040, (none, below)) is None
    assert bp.solve(0.0, 1.245, h, s, 0.040, (none, none)) is not None


def test_nf_pier_laps_with_its_column_re_laid(monkeypatch):
    """The NF wall's 1245 mm pier (test_nf_pier_cannot_lap_the_course_under_its_sill) laid in
    both bands at once and the courses under the sill (1-5, 3740 mm each, one band pier of two
    course types over the whole wall) and over the head (15-18) re-laid with it
    (kbts.layout_lap_column): every perpend laps by the EN 1996-1-1 lap in every band it lies
    over, no lap warning, the trade's rules kept; the course under the sill no longer on the
    stop end's grid (its header joints were at 57.5 + 125 n mm). Before: 9 perpends of the pier
    at 5.0 mm, warned."""
    from kbts import layout_lap_column

    monkeypatch.setattr(layout_lap_column, "MAX_COLUMNS", 0)
    _, old = lay(NF_3740)
    assert _under(old)[0] == 9 and _under(old)[1] == pytest.approx(0.005, abs=1e-4)
    monkeypatch.undo()
    plan, layout = _nf_laid()
    n, least = _under(layout)
    assert n == 0 and least >= EN_LAP - 1e-6
    assert not [w for w in layout.warnings if "lap the course below" in w]
    check_trade(plan, layout)
    t = layout.bricks
    c5 = (t.course == 5) & t.header & (t.s1 < 1.245)
    hj = np.sort(t.s1[c5])[:-1] + 0.005
    below = 0.0575 + 0.125 * np.arange(10)
    assert not np.allclose(hj[:9], below[:9], atol=1.5e-3)


def test_pier_search_by_hand():
    """A 250 mm header pier between two stop ends (9 mm joints, pieces 46.75-102.5 mm, a pair
    of three-quarter bats up to 161.25 mm at a stop end), eight courses, under a lintel joint at
    102.5 mm: a chain exists (by hand: a bat pair to 157.75 mm and a header, joint 162.25 mm,
    under the lintel; a header and a bat pair, joint 102.5 mm, below it; and so on), every
    course's joints 40 mm from the next course's, the top course's from the lintel's. Over a
    course with joints at 103 and 147 mm none does: two pieces put their joint within 84.25-165.75
    mm, three their first within 51.25-165.75 mm and the second at most 111.5 mm further, and
    every such joint falls within 40 mm of 103 or 147 mm or leaves the last piece over a bat pair."""
    std = np.array([0.1025, 0.04675, 0.16125])
    pier = ps.arrangements(0.0, 0.250, 0.04675, 0.1025, 0.009, (0.16125, 0.16125), std)
    got = ps.solve(pier, 8, np.empty(0), np.array([0.1025]), 0.040)
    assert got is not None and len(got) == 8
    for n0, n1 in zip(got, got[1:]):
        a = pier.joints[n0][~np.isnan(pier.joints[n0])]
        b = pier.joints[n1][~np.isnan(pier.joints[n1])]
        if len(a) and len(b):
            assert np.min(np.abs(a[:, None] - b[None, :])) >= 0.040 - 1e-9
    top = pier.joints[got[-1]][~np.isnan(pier.joints[got[-1]])]
    assert np.all(np.abs(top - 0.1025) >= 0.040 - 1e-9)
    for n in got:
        st, en = pier.split(n)
        assert abs(st[0]) < 1e-9 and abs(en[-1] - 0.250) < 1e-9
        assert np.all(en - st >= 0.04675 - 1e-9) and np.all(en - st <= 0.16125 + 1e-9)
        assert np.all((en - st)[1:-1] <= 0.1025 + 1e-9)
    # two joints below 44 mm apart, nothing above: no course fits over them
    assert ps.solve(pier, 1, np.array([0.103, 0.147]), np.empty(0), 0.040) is None


def test_with_the_laps_the_same_fewer_cuts_win():
    """Issue 15 item 8 in the lap search: a re-lay is scored laps first (perpends under the lap,
    their sum short, the least lap), then the pieces cut, then those cut to no standard length;
    the old score weighed laps only, so a re-lay with 60 more cuts and the same laps was as good."""
    from kbts.layout_lap_search import _better, _no_worse

    laps = (0, 0.0, 0.0405)
    assert _better(laps + (80, 60), laps + (103, 87))
    assert not _better(laps + (103, 87), laps + (80, 60))
    assert _better(laps + (80, 59), laps + (80, 60))  # as many cuts, fewer odd ones
    assert _better((0, 0.0, 0.040, 120, 100), (2, 0.026, 0.024, 66, 34))  # laps first, whatever the cuts
    assert not _better((1, 0.01, 0.030, 10, 5), (0, 0.0, 0.040, 90, 80))
    # putting a course back as laid: kept where the laps hold (at the lap or no worse) and it cuts fewer
    assert _no_worse((0, 0.0, 0.041, 70, 50), (0, 0.0, 0.0405, 90, 80), 0.040)
    assert not _no_worse((1, 0.002, 0.038, 70, 50), (0, 0.0, 0.0405, 90, 80), 0.040)
    assert not _no_worse((0, 0.0, 0.045, 90, 80), (0, 0.0, 0.0405, 90, 80), 0.040)


def test_header_2444_keeps_the_lap_with_fewer_cuts():
    """The 2444 mm header wall: session 12's search brought every perpend to 40 mm by re-laying
    the whole run, at 91 cuts (34 before the search). Re-laid cut-first (standard pieces before
    clearance beyond the lap, each course put back or re-laid again where that cuts fewer and the
    laps hold, the run re-set keeping courses that lap as laid where that does better) it keeps
    the lap with at most 80 (74 measured)."""
    plan, layout = lay(HEADER_2444)
    n, least = _under(layout)
    assert n == 0 and least >= EN_LAP - 1e-6
    assert layout.quantities["cuts"]["count"] <= 80
    check_trade(plan, layout)


def test_one_and_a_half_brick_lintel_centred_where_its_ends_cannot_lap():
    """The 3000 mm 1.5-brick wall's 1200 mm lintel over its 900 mm door was placed on the
    predicted joints of the courses under and over it, 13.5 mm off centre (913.5-2113.5 mm):
    the course beside it then had a 903.5 mm pier whose header band's joints, one in each window
    between the joints of the courses under and over it (a closer, then headers from the stop
    end), could not reach the lintel (the ninth window ends 5 mm short of where its last piece
    fits): 3 perpends under 40 mm, least 13.0 mm, warned. Laid again with the lintel centred
    (kbts.layout_setout.lay_and_search), both piers beside it take whole headers and every
    perpend laps every band below by 40 mm or more (42.0 measured), with fewer cuts (61 -> 57)."""
    plan, layout = lay(BRICK_15)
    n, least = _under(layout)
    assert n == 0 and least >= EN_LAP - 1e-6
    (lt,) = layout.lintels
    assert abs(lt.s0 - 0.900) < 1e-6 and abs(lt.s1 - 2.100) < 1e-6
    assert not [w for w in layout.warnings if "lap the course below" in w]
    assert layout.quantities["cuts"]["count"] <= 59
    check_trade(plan, layout)


def test_one_and_a_half_brick_bands_are_re_laid_on_their_own():
    """A course one and a half bricks thick has two band segments over a pier: the search re-laid
    only the first band that could be re-laid, so a short lap in the other band was never moved
    (5 perpends under 40 mm, measured over every band below, kbts.laps). Each band on its own too:
    at most 3 (the lintel's end over the door, 13 mm, stayed until session 15 laid the wall again
    with its lintel centred: 0, test_one_and_a_half_brick_lintel_centred_where_its_ends_cannot_lap)."""
    plan, layout = lay(BRICK_15)
    n, _ = _under(layout)
    assert n <= 3
    check_trade(plan, layout)


BRICK_15_PIER = _doc([{"id": "W", "start": [0, 0], "end": [2600, 0], "height": 1500,
                       "openings": [{"id": "D", "kind": "door", "offset": 800, "width": 900, "sill": 0, "head": 1400}]}],
                     bond="english", thickness=327.5)


def test_one_and_a_half_brick_pier_laps_over_both_bands(monkeypatch):
    """An 800 mm pier of a one-and-a-half-brick English wall (a stop end and the door's reveal,
    3.56 quarter modules apart): the bands re-laid one at a time left its perpends 22 mm from
    those of the course below (18 in the pier, 36 in the wall, least 10 mm). Both bands of both
    course types laid at once (kbts.layout_band_pier), every perpend laps every band below by
    40 mm, no piece under the minimum cut."""
    plan, layout = lay(BRICK_15_PIER)
    n, least = _under(layout)
    assert n == 0 and least >= EN_LAP - 1e-6
    # the stretcher bands' joints anywhere 40 mm clear of the other course type's header joints
    # (not only on their own course's header joints) and the header bands of the DP's best end
    # states, each with its stretcher bands: 117 -> 109 cuts, the laps kept
    assert layout.quantities["cuts"]["count"] <= 112
    check_trade(plan, layout)


def test_band_pier_by_hand():
    """The 800 mm pier (UK bricks, headers 46.25-102.5 mm with 10 mm joints, stretchers
    53.75-215 mm): one header band's joints alternate with the other type's, every pair at least
    40 mm apart (the grid from each end alone leaves 17 mm where the two meet), each band's pieces
    within bounds and its stretcher band's joints on its own header joints. Kept clear of joints
    of the course under it; none where two of those stand 44 mm apart mid-pier (the type's own
    joints, at most a header and a joint, 112.5 mm, apart, cannot keep 40 mm from both)."""
    from kbts import layout_band_pier as bp

    h = bp.Rows(0.04625, 0.1025, 0.010, (0.1025, 0.04625))
    s = bp.Rows(0.05375, 0.215, 0.010, (0.215, 0.1025, 0.15875))
    below = np.array([0.1075, 0.2200, 0.3325])
    got = bp.solve(0.0, 0.8, h, s, 0.040, (below, np.empty(0)))
    assert got is not None
    hj = [np.asarray(x) for x in got.header]
    assert np.min(np.abs(hj[0][:, None] - hj[1][None, :])) >= 0.040 - 1e-9
    assert np.min(np.abs(hj[0][:, None] - below[None, :])) >= 0.040 - 1e-9
    for t in (0, 1):  # a stretcher band's joints clear of the other type's header joints (the bands over and under it)
        sj = np.asarray(got.stretcher[t])
        assert np.min(np.abs(sj[:, None] - hj[1 - t][None, :])) >= 0.040 - 1e-9
        if t == 0:
            assert np.min(np.abs(sj[:, None] - below[None, :])) >= 0.040 - 1e-9
        for band, r in (("H", h), ("S", s)):
            st, en = got.pieces(t, band, h.j, s.j)
            assert abs(st[0]) < 1e-9 and abs(en[-1] - 0.8) < 1e-9
            assert np.all(en - st >= r.pmin - 1e-9) and np.all(en - st <= r.pmax + 1e-9)
    assert bp.solve(0.0, 0.8, h, s, 0.040, (np.array([0.378, 0.422]), np.empty(0))) is None
    # the fewest cuts (issue 15 item 8): 800 mm needs a cut in each of the four bands at least
    # (no sum of standard pieces and joints makes it); 5 (8 with the stretcher joints on the
    # header joints and the header bands' optimum alone); the 1050 mm pier of the 3000 mm
    # wall none (5 before): header bands of whole headers and a closer, stretcher bands of
    # whole stretchers, half and three-quarter bats
    assert got.cuts <= 5
    whole = bp.solve(0.0, 1.05, h, s, 0.040, (np.empty(0), np.empty(0)))
    assert whole is not None and whole.cuts == 0


FLEMISH_3470 = _doc([{"id": "W", "start": [0, 0], "end": [3470, 0], "height": 1500,
                      "openings": [{"id": "D1", "kind": "door", "offset": 600, "width": 900, "head": 1050},
                                   {"id": "N1", "offset": 2100, "width": 900, "sill": 450, "head": 1050}]}],
                    bond="flemish", thickness=215)


def test_flemish_courses_are_re_laid_in_their_order_of_headers_and_stretchers(monkeypatch):
    """A 3470 mm Flemish wall with a door and a window: a perpend of the course over the window's
    lintel stood 37.2 mm from the course below, and the search left courses of two elements as
    laid. Re-laid keeping their headers and stretchers in order (kbts.fill.relay_sequence), every
    perpend laps by 40 mm, and every course has its headers and stretchers in the order laid."""
    _, old = _without_search(FLEMISH_3470, monkeypatch)
    assert _under(old)[0] == 1
    plan, layout = lay(FLEMISH_3470)
    n, least = _under(layout)
    assert n == 0 and least >= EN_LAP - 1e-6
    check_trade(plan, layout)

    def order(t, k):  # the front leaf's elements along course k (headers run through it)
        sel = (t.course == k) & (t.header | (t.o0 < 0))
        return t.header[sel][np.argsort(t.s0[sel])].tolist()
    moved = 0
    for k in np.unique(layout.bricks.course):
        assert order(layout.bricks, k) == order(old.bricks, k)
        moved += not np.allclose(np.sort(layout.bricks.s0[layout.bricks.course == k]),
                                 np.sort(old.bricks.s0[old.bricks.course == k]))
    assert moved >= 1
