"""Issue 15 item 6: lintels placed again against the course they bear on as laid
(kbts.layout_lintel_replace), EN 1996-1-1 8.1.4 laps at lintel ends (40 mm for 65 mm bricks)."""
from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from test_layout_invariants import check_all, lay  # noqa: E402

from kbts import layout_lintel_replace as replace_mod  # noqa: E402
from kbts.laps import measure_laps  # noqa: E402
from kbts.layout_lintel_ends import course_rules  # noqa: E402

EN = 0.040  # [m]
L_BRICK = 0.215  # [m]
UK = "uk-215x102.5x65"


def _doc(bond, thickness, walls):
    return {"units": "mm", "defaults": {"brick": UK, "mortar": "m4", "bond": bond, "thickness": thickness,
                                        "bed_joint": 10, "head_joint": 10, "head_joint_tolerance": 2},
            "walls": walls}


# the property sweep's plan p125 (benchmarks/bench_masonry_sweep.py, seed 15): a header-bond wall with two doors
HEADER_DOORS = _doc("header", 215, [{"id": "A", "start": [0, 0], "end": [3985.4, 0], "height": 914.4, "openings": [
    {"id": "A0", "kind": "door", "offset": 688.9, "width": 1077.4, "head": 504.9},
    {"id": "A1", "kind": "door", "offset": 2402.6, "width": 664.1, "head": 465.7}]}])
# p133: a header-bond L with a door; p160: an English wall one and a half bricks thick with a window
HEADER_L_DOOR = _doc("header", 215, [
    {"id": "A", "start": [0, 0], "end": [5735.7, 0], "height": 1878.1, "openings": []},
    {"id": "B", "start": [0, 0], "end": [0, 3383.3], "height": 1878.1, "openings": [
        {"id": "B0", "kind": "door", "offset": 951.4, "width": 666.1, "head": 414.0}]}])
BRICK15_WINDOW = _doc("english", 327.5, [{"id": "A", "start": [0, 0], "end": [5014.4, 0], "height": 1179.4,
                                          "openings": [{"id": "A0", "kind": "window", "offset": 1155.0,
                                                        "width": 628.2, "head": 795.8, "sill": 357.3}]}])


def _near_lintel(layout, lt, courses):
    """Laps [m] of the perpends within a brick of lintel ``lt``'s ends in ``courses``."""
    laps = measure_laps(layout.bricks, layout.lintels, 0.010)
    sel = ((laps.run == lt.run) & np.isin(laps.course, courses)
           & (np.minimum(np.abs(laps.s - lt.s0), np.abs(laps.s - lt.s1)) < L_BRICK))
    return laps.lap[sel]


def test_a_lintel_end_over_a_joint_of_the_course_as_laid_is_placed_again_to_lap_it():
    """Hand-traced: the 1500 mm lintel over door A0 (688.9 .. 1766.3 mm) bears on course 7,
    which the fill and the lap search lay with joints at 471 and 582 mm left of the door (a
    stop end's make-up cut moved them off the grid the lintel was placed for) and 1984 and
    2095 mm right of it. Placed on the predicted joints its end joints stood at 568.4 and
    2078.4 mm: laps of 13.0 and 17.3 mm, and the course over it 18.7 mm (10 perpends under the
    lap in the wall). Placed against course 7 as laid, an end joint is 40 mm or more from both
    joints of course 7 beside each end (at 421.9 .. 1921.9 mm: 416.9 mm, 55 mm clear of 471 mm;
    1926.9 mm, 57 mm clear of 1984 mm), and the courses over it are laid again."""
    plan, layout = lay(HEADER_DOORS)
    check_all(plan, layout)
    lt = next(x for x in layout.lintels if "A0" in x.id)
    near = _near_lintel(layout, lt, [lt.course])
    assert len(near) and near.min() >= EN - 1e-6, near
    laps = measure_laps(layout.bricks, layout.lintels, 0.010)
    assert int(np.sum(laps.lap < EN - 1e-6)) < 10  # (10 before)
    assert not [w for w in layout.warnings if "left open" in w]


def test_no_lintel_placed_again_leaves_a_gap_open(monkeypatch):
    """Every placement tried leaves the pieces beside the lintel in its own courses none or
    no shorter than the minimum cut (a first version kept one that left a 20 mm gap open),
    and the lintels kept leave no gap open."""
    seen = []
    orig = replace_mod._lay_up

    def spy(plan, ctx, rr, lp, old, options, notes, need):
        for k in range(lp.course, min(ctx.n_courses, lp.course + lp.courses - 1) + 1):
            _, _, bounds, _, _ = course_rules(ctx, k)
            pmin = min(b[0] for b in bounds.values())
            for a, b, *_ in ctx.courses[k - 1]:
                assert not (1e-4 < b - a < pmin - 1e-7), (k, a, b, pmin)
        seen.append(lp)
        return orig(plan, ctx, rr, lp, old, options, notes, need)

    monkeypatch.setattr(replace_mod, "_lay_up", spy)
    for doc in (HEADER_DOORS, HEADER_L_DOOR, BRICK15_WINDOW):
        plan, layout = lay(doc)
        check_all(plan, layout)
        assert not [w for w in layout.warnings if "left open" in w]
    assert seen  # (lintels were placed again)


def test_a_placement_that_leaves_a_gap_is_not_kept(monkeypatch):
    """A placement that leaves a gap open beside the lintel is not kept, even where the run is
    taken to lap better with it: the 900 mm lintel over the door of a 1038 mm header-bond wall
    (266 .. 788 mm) moved to 30 .. 930 mm leaves 20 mm between the wall end and the joint
    beside it (the minimum cut is 46 mm), the fill notes the gap, and the lintel stays where it
    was placed (the first version kept such a retry: a 20 mm gap left open)."""
    from dataclasses import replace

    doc = _doc("header", 215, [{"id": "W1", "start": [0, 0], "end": [1038, 0], "height": 1300, "openings": [
        {"id": "O1", "kind": "door", "offset": 266, "width": 522, "head": 1050}]}])
    _, before = lay(doc)
    (lt0,) = before.lintels
    tried = []

    def gap(plan, ctx, lp, others, blocked, n, most=np.inf):
        g = replace(lp, s0=0.030, s1=0.030 + lp.type.length)
        tried.append(g)
        return [g]

    score_of = replace_mod.score_of

    def short(rr, need):  # (the wall laps: taken to have a perpend short at its lintel, so it is placed again)
        rep, score = score_of(rr, need)
        return rep, (score[0] + 1,) + tuple(score[1:])

    monkeypatch.setattr(replace_mod, "score_of", short)
    monkeypatch.setattr(replace_mod, "short_at", lambda ctx, rep, lp: True)
    monkeypatch.setattr(replace_mod, "placements", gap)
    monkeypatch.setattr(replace_mod, "_better", lambda new, old: True)
    plan, layout = lay(doc)
    assert tried
    (lt,) = layout.lintels
    assert abs(lt.s0 - lt0.s0) < 1e-9
    assert not [w for w in layout.warnings if "left open" in w]
    check_all(plan, layout)


# the property sweep's plan p091: a header-bond wall with two windows, the 1200 mm lintel over A0
# bearing on course 14 with about 100 mm each side (its ends can move 5 mm)
HEADER_WINDOWS = _doc("header", 215, [{"id": "A", "start": [0, 0], "end": [5693.0, 0], "height": 2321.1, "openings": [
    {"id": "A0", "kind": "window", "offset": 1132.7, "width": 994.7, "sill": 287.0, "head": 1094.4},
    {"id": "A1", "kind": "window", "offset": 3193.9, "width": 703.5, "sill": 514.1, "head": 1396.0}]}])


def test_the_course_a_lintel_bears_on_is_laid_again_with_the_courses_over_it():
    """Hand-traced (p091): the fill lays course 14, under the lintel over A0 (1030.2 ..
    2230.2 mm), with its joints clear of the lintel's end joint at 1025.2 mm; to do so it moves
    them by 28 mm from 503 mm on (pieces of 70 and 47 mm), so that course 14 lapped course 13 by
    25 to 27 mm over five perpends and course 15 over it by 1 to 32 mm: 21 of the wall's 22
    perpends under the lap were in a course a lintel bears on, its own or the one over it. The
    courses from the lintel's up were laid again and the course it bears on was not. Laid again
    from the bearing course up, course 14 left of A0 laps course 13 by the EN lap and the
    perpends short in those courses are fewer than half (6 here; left: no header module from
    the wall end to a lintel end that can move only 5 mm)."""
    plan, layout = lay(HEADER_WINDOWS)
    check_all(plan, layout)
    laps = measure_laps(layout.bricks, layout.lintels, 0.010)
    short = laps.lap < EN - 1e-6
    at = np.zeros(len(laps.lap), bool)
    for lt in layout.lintels:
        at |= (laps.course >= lt.course - 1) & (laps.course <= lt.course + lt.courses)
    assert int(np.sum(short & at)) < 10, laps.lap[short & at]  # (21 before)
    lt = next(x for x in layout.lintels if "A0" in x.id)
    left = (laps.course == lt.course - 1) & (laps.s < lt.s0) & (laps.s > lt.s0 - 2 * L_BRICK)
    assert np.any(left) and laps.lap[left].min() >= EN - 1e-6, laps.lap[left]  # (25.3 mm before)
    assert not [w for w in layout.warnings if "left open" in w]


def test_a_lintel_left_where_it_is_is_tried_with_its_bearing_course_laid_again(monkeypatch):
    """The lintel as placed is the first placement tried (only its bearing course and the
    courses over it laid again), and each placement lays the courses from the bearing course up."""
    seen = []
    orig = replace_mod._lay_up

    def spy(plan, ctx, rr, lp, old, options, notes, need):
        laid, kept = orig(plan, ctx, rr, lp, old, options, notes, need)
        seen.append((lp, min(laid) if laid else None))
        return laid, kept

    monkeypatch.setattr(replace_mod, "_lay_up", spy)
    plan, layout = lay(HEADER_DOORS)
    check_all(plan, layout)
    assert seen
    lp0, first = seen[0]
    assert first == lp0.course - 1


def test_a_lintel_that_can_move_only_millimetres_is_tried_in_the_next_catalogue_lengths():
    """Hand-traced (p091): the 1200 mm lintel over A0 (994.7 mm wide) bears 100 to 105.3 mm
    each side, so its end joint beside the wall's header pier can sit only at 1022.4 .. 1027.7
    mm, where the headers from the wall end (9 headers and joints of 12.1 mm, a joint out of the
    8 .. 12 mm range) leave a cut pair under the lap; 6 perpends stayed short in the courses at
    the lintels. The next catalogue lengths (1500 and 1800 mm, 215 x 65) are tried too, bearing
    at most the minimum and a brick (100 + 225 mm) each side: a 1500 mm one is kept, and the
    courses at it lap better."""
    plan, layout = lay(HEADER_WINDOWS)
    check_all(plan, layout)
    lt = next(x for x in layout.lintels if "A0" in x.id)
    op0, op1 = 1.1327, 1.1327 + 0.9947
    assert lt.length > 1.2 + 1e-6, lt.length
    for bearing in (op0 - lt.s0, lt.s1 - op1):
        assert 0.1 - 1e-6 <= bearing <= 0.1 + L_BRICK + 0.010 + 1e-6, bearing
    laps = measure_laps(layout.bricks, layout.lintels, 0.010)
    at = np.zeros(len(laps.lap), bool)
    for x in layout.lintels:
        at |= (laps.course >= x.course - 1) & (laps.course <= x.course + x.courses)
    assert int(np.sum((laps.lap < EN - 1e-6) & at)) < 6, laps.lap[(laps.lap < EN - 1e-6) & at]  # (6 with 1200 mm)
    assert not [w for w in layout.warnings if "left open" in w]


def test_no_longer_lintel_without_a_catalogue():
    """Without a catalogue (a caller that has none) no longer lintel is tried."""
    from types import SimpleNamespace

    ctx = SimpleNamespace(h=0.065, bed=0.010)
    assert replace_mod._longer(None, ctx, None) == []


def test_the_courses_laid_again_over_a_lintel_get_the_lap_search_cut_pass():
    """p133 (a header-bond L, a door in wall B): its 900 mm door lintel, placed again as a
    1200 mm one, brings the wall's 16 perpends under the lap to none, but the courses over it
    laid again by the fill, each against the one under it, carried the bond's shift up to the
    top course: 154 cuts where the wall had 88. The lap search's cut pass over the courses
    laid again (segments put back as laid, or re-laid with the fewest cuts that lap) keeps the
    laps and cuts fewer."""
    plan, layout = lay(HEADER_L_DOOR)
    check_all(plan, layout)
    laps = measure_laps(layout.bricks, layout.lintels, 0.010)
    assert int(np.sum(laps.lap < EN - 1e-6)) == 0, laps.lap[laps.lap < EN - 1e-6]  # (16 before)
    assert layout.quantities["cuts"]["count"] < 150  # (154 without the cut pass)
    assert not [w for w in layout.warnings if "left open" in w]


def test_a_header_bond_lintel_is_tried_where_the_pieces_beside_it_are_whole_headers():
    """Hand-traced (p091): the 1500 mm lintel over A0 placed at 824.2 .. 2324.2 mm (bearing
    308 mm) leaves course 15 a pier of 860.4 mm less a joint from its right end to A1's
    reveal at 3193.9 mm: not a whole number of headers with joints in 8 .. 12 mm (7 headers
    need 23.8 mm joints, 8 need 5.8 mm), so the fill cuts it, and 4 perpends at the lintels lap
    by less than 40 mm. The placements tried now include those whose pieces beside the lintel
    are whole headers on the module (kbts.stop_ends.module_joint): at 918.7 .. 2418.7 mm the
    pier to A1's reveal is 765.9 mm, 7 headers with 8.07 mm joints, and 3 perpends at the
    lintels are short. Whole headers with joints of 12 mm beside the left end as well drift
    2.7 mm a header off the 9.3 mm joints of the course over them: that placement laps worse
    (9.0 mm at least, against 12.8 mm) and is not kept."""
    plan, layout = lay(HEADER_WINDOWS)
    check_all(plan, layout)
    lt = next(x for x in layout.lintels if "A0" in x.id)
    t = layout.bricks
    m = (t.run == lt.run) & (t.course == lt.course) & (t.s0 > lt.s1 - 1e-6) & (t.s1 < 3.1939 + 1e-6)
    st, en = np.sort(t.s0[m]), np.sort(t.s1[m])
    assert len(st) >= 6 and np.all(np.abs((en - st) - 0.1025) < 1e-6), en - st  # (cut pieces there before)
    gaps = st[1:] - en[:-1]
    assert np.all((gaps > 0.008 - 1e-6) & (gaps < 0.012 + 1e-6)), gaps
    laps = measure_laps(layout.bricks, layout.lintels, 0.010)
    at = np.zeros(len(laps.lap), bool)
    for x in layout.lintels:
        at |= (laps.course >= x.course - 1) & (laps.course <= x.course + x.courses)
    assert int(np.sum((laps.lap < EN - 1e-6) & at)) < 4, laps.lap[(laps.lap < EN - 1e-6) & at]  # (4 before)
    assert laps.lap[laps.lap < EN - 1e-6].min() >= 0.0128 - 1e-4  # (no smaller than before)
    assert not [w for w in layout.warnings if "left open" in w]


def test_on_module_is_a_whole_number_of_headers_within_the_joint_range():
    """7 headers with 8.07 mm joints make 765.9 mm; 909.4 mm needs 12.77 mm (8) or 32 mm (7)."""
    class Ctx:
        w, j, head_range = 0.1025, 0.0093, (0.008, 0.012)
    got = replace_mod._on_module(Ctx, np.array([0.7659, 0.9094, np.inf, -0.01]), 0.04)
    assert got.tolist() == [True, False, False, False]
