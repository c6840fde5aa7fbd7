"""Issue 15 item 6 at T-junctions: an English-bond wall free at both ends with a stem butting it.
From a free end the bond's grid puts the stem's gap wherever the stem's offset falls; a gap face
next to a joint of the header course over or under it broke the EN 1996-1-1 8.1.4 lap in every
course the stem passes (kbts.layout_setout.lay_with_tees lays the run again with its grid moved
onto the gap's joints and keeps that where it laps better). Plans of the masonry sweep
(benchmarks/bench_masonry_sweep.py, seed 15: p065, p182, p196)."""
from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent))
from test_layout_invariants import EN_LAP, check_trade, lay  # noqa: E402

from kbts import layout_setout  # noqa: E402
from kbts.laps import measure_laps  # noqa: E402


def _tee(length, stem_at, stem_len, height):
    return {"units": "mm", "defaults": {"brick": "uk-215x102.5x65", "mortar": "m4", "bond": "english", "thickness": 215,
                                        "bed_joint": 10, "head_joint": 10, "head_joint_tolerance": 2},
            "walls": [{"id": "A", "start": [0, 0], "end": [length, 0], "height": height, "openings": []},
                      {"id": "S", "start": [stem_at, 0], "end": [stem_at, stem_len], "height": height, "openings": []}]}


TEES = {"p065": (_tee(3839.5, 1183.1, 1928.8, 977.4), 12), "p182": (_tee(5870.0, 2736.0, 1708.3, 644.4), 8),
        "p196": (_tee(4600.9, 3098.7, 2020.5, 1284.6), 16)}


def _under(layout) -> tuple[int, float]:
    rep = measure_laps(layout.bricks, layout.lintels, 0.010)
    return int(np.sum(rep.lap < EN_LAP - 1e-6)), rep.min


@pytest.mark.parametrize("name", sorted(TEES))
def test_english_tee_laps_where_the_grid_is_moved_onto_the_stem(name, monkeypatch):
    """Laid from its free end only (the grid not moved), the run keeps perpends under 40 mm
    beside the stem's gap (1.9, 10.2 and 5.0 mm, warned); with the grid moved onto a joint
    beside the gap every perpend laps by 40 mm, with no piece under the minimum cut, no
    overlap and every brick supported (check_trade)."""
    doc, before = TEES[name]
    with monkeypatch.context() as m:
        m.setattr(layout_setout, "tee_shifts", lambda ctx: [])
        _, old = lay(doc)
    assert _under(old)[0] == before
    plan, layout = lay(doc)
    n, least = _under(layout)
    assert n == 0 and least >= EN_LAP - 1e-6
    assert not any("EN 1996-1-1 8.1.4" in w for w in layout.warnings)
    check_trade(plan, layout)


def _ctx(doc):
    """The context of the run holding a tee, made as kbts.layout.layout_plan makes it."""
    from kbts.catalog import Catalog
    from kbts.junctions import find_junctions
    from kbts.layout import _wall_geoms
    from kbts.layout_model import LayoutOptions
    from kbts.run_context import make_ctx
    from kbts.run_corners import english_corners
    from kbts.spec import parse_plan

    plan = parse_plan(doc)
    geoms, bricks = _wall_geoms(plan, Catalog.from_seed())
    junc = find_junctions(geoms)
    course_shifts, outer = english_corners(plan, junc, bricks)
    r = next(i for i, run in enumerate(junc.runs) if run.tees)
    return make_ctx(plan, bricks, junc, r, LayoutOptions(), course_shifts, outer)


def test_tee_shifts_put_a_grid_joint_beside_the_gap():
    """Each move puts a head joint of course 1's or 2's grid at a joint beside the stem's gap;
    a header-bond tee gets none (its run measured alone reads laps beside the stem that the
    layout does not have: moved, the 3000 mm header tee took 36 -> 54 cuts with every lap
    already at 40 mm)."""
    from kbts import bond as bondmod

    ctx = _ctx(TEES["p065"][0])
    t = ctx.run.tees[0]
    faces = [t.s - t.stem_thickness / 2 - ctx.j / 2, t.s + t.stem_thickness / 2 + ctx.j / 2]
    shifts = layout_setout.tee_shifts(ctx)
    assert shifts and all(abs(d) >= 1e-3 for d in shifts)
    for d in shifts:
        hit = False
        for k in (1, 2):
            g, _ = bondmod.grid_joints(ctx.pattern(k), ctx.g0 + d, faces[0] - 0.5, faces[1] + 0.5)
            hit = hit or bool(np.min(np.abs(g[:, None] - np.asarray(faces)[None, :])) < 1e-6)
        assert hit
    header = {"units": "mm", "defaults": {"brick": "uk-215x102.5x65", "mortar": "m4", "bond": "header", "thickness": 215},
              "walls": [{"id": "A", "start": [0, 0], "end": [3000, 0], "height": 900},
                        {"id": "S", "start": [1500, 0], "end": [1500, 1500], "height": 900}]}
    assert layout_setout.tee_shifts(_ctx(header)) == []
    _, layout = lay(header)
    assert layout.quantities["cuts"]["count"] <= 36
