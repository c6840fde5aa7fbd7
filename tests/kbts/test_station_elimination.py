"""The stop elimination's shortcuts (kbts.station_elimination) against the plain computation:
the candidates reaching a set of bricks from the rarest bricks' columns as from the counts, the
row hits as the matrix product, and the whole elimination with its fits batched and its stop
checks ordered (known answers, new stops, the latest first) as one fit and one check at a time
in sequence order: the same stops, bricks and tries."""
from __future__ import annotations

import numpy as np
import pytest
from scipy.sparse import csr_matrix

import kbts.station_elimination as se
from kbts.catalog import Catalog
from kbts.layout import layout_plan
from kbts.site_world import built_walls
from kbts.spec import check_plan, parse_plan
from kbts.station_levels import _latest_fit, _Levels
from motion.site_map import Footprint, SiteMap
from tests.other_ties import OtherTies

CAT = Catalog.from_seed()


@pytest.mark.parametrize("seed", range(6))
def test_the_candidates_reaching_every_brick_are_those_the_counts_give(seed):
    """:func:`_reaching_all` (the rarest bricks' candidates intersected, the few left checked on
    their rows, else the counts) equals the count test on every branch: few and many candidates,
    bricks none reaches together, and with the shrink and the row check cut short."""
    rng = np.random.default_rng(seed)
    m_n, n = int(rng.integers(5, 80)), int(rng.integers(20, 120))
    r = rng.random((m_n, n)) < rng.uniform(0.3, 0.97)
    reach = csr_matrix(r)
    for shrink, small in ((8, 16), (0, 0), (1, 2), (50, 100)):
        se.REACH_ALL_SHRINK, se.REACH_ALL_SMALL = shrink, small
        try:
            for _ in range(8):
                bricks = rng.choice(n, size=int(rng.integers(1, 12)), replace=False)
                want = np.flatnonzero(se._reach_count(reach, bricks) >= len(bricks) - 0.5)
                assert np.array_equal(se._reaching_all(reach, bricks), want)
                assert np.array_equal(r[:, bricks].all(axis=1).nonzero()[0], want)
        finally:
            se.REACH_ALL_SHRINK, se.REACH_ALL_SMALL = 8, 16


def test_the_row_hits_are_the_product():
    rng = np.random.default_rng(3)
    r = rng.random((30, 70)) < 0.4
    reach = csr_matrix(r)
    mask = rng.random(70) < 0.5
    cands = rng.choice(30, size=9, replace=False)
    want = np.asarray(reach[cands] @ mask.astype(np.float32)).ravel()
    assert np.array_equal(se._row_hits(reach, cands, mask), want)


def _wall_site(seed: int):
    """An 8 m wall, 0.9 m high, 20 candidates along both sides reaching random stretches, and a
    redundant sequence of 12 of them (bricks by its latest fit); ``admissible`` refuses a
    candidate by a rule of its index and the bricks laid (so that moves whose fit passes fail
    their stop checks, at different stops)."""
    plan = parse_plan({"schema": "wallbuilder/plan@1", "units": "mm", "name": "w",
                       "defaults": {"brick": "uk-215x102.5x65", "mortar": "m4", "thickness": 102.5},
                       "walls": [{"id": "A", "start": [0, 0], "end": [8000, 0], "height": 900}]})
    check_plan(plan, CAT)
    layout = layout_plan(plan, CAT)
    x = layout.bricks.x
    n = len(x)
    rng = np.random.default_rng(seed)
    m_n = 20
    lo = rng.uniform(-1, 7, m_n)
    hi = lo + rng.uniform(3, 6, m_n)
    reach = csr_matrix(np.array([(x >= a) & (x <= b) for a, b in zip(lo, hi)]))
    poses = np.c_[(lo + hi) / 2, np.where(np.arange(m_n) % 2, 1.3, -1.3), np.zeros(m_n)]
    fp = Footprint(1.6, 1.0)
    boundary = [(-4, -5), (12, -5), (12, 5), (-4, 5)]

    def world_at(laid, extra=()):
        return SiteMap(built_walls(plan, layout, laid) + list(extra), fp, boundary=boundary)

    refused = []

    def admissible(world, laid, rows):
        ok = (np.asarray(rows) * 7 + int(laid.sum()) // 9) % 3 != 0
        refused.append(int((~ok).sum()))
        return ok

    lv = _Levels(layout)
    for _ in range(20):
        seq = rng.choice(m_n, size=12).tolist()
        allowed = np.ones((len(seq), lv.items), bool)
        allowed[:, :n] = reach[seq].toarray()
        cur = _latest_fit(lv, allowed)
        if cur is not None:
            break
    assert cur is not None  # (a sequence that lays the wall)
    sets = [np.flatnonzero(cur[:n] == k) for k in range(len(seq))]
    lints = {k: v for k in range(len(seq)) if (v := np.flatnonzero(cur[n:n + len(layout.lintels)] == k).tolist())}
    return layout, reach, poses, np.array([4.0, -4.0, 0.0]), world_at, admissible, (seq, sets, lints), refused


@pytest.mark.parametrize("seed", [1, 3, 7, 8])
def test_the_elimination_with_its_shortcuts_equals_the_plain_one(seed, monkeypatch):
    layout, reach, poses, ref, world_at, admissible, start, refused = _wall_site(seed)
    runs = []
    for fast, most_items in ((False, se.FIT_BATCH_ITEMS), (True, se.FIT_BATCH_ITEMS), (True, 1500)):
        monkeypatch.setattr(se, "FAIL_FIRST", fast)
        monkeypatch.setattr(se, "FIT_BATCH", (4, 64) if fast else (1, 1))
        monkeypatch.setattr(se, "FIT_BATCH_ITEMS", most_items)  # (1500: batches of 3, the items' cap)
        refused.clear()
        order, sets, lints, tries = se.eliminate_stops(layout, reach, poses, ref, world_at, admissible, *start)
        runs.append((order, [s.tolist() for s in sets], lints, tries))
        if not fast:
            assert sum(refused) > 0  # (some stop check failed: the order of the checks is tried)
    assert runs[0] == runs[1] == runs[2]
    assert len(runs[0][0]) < len(start[0]) and runs[0][3] > 4  # (stops dropped, more than one batch)


@pytest.mark.parametrize("seed", [1, 3, 7, 8])
def test_the_elimination_does_not_depend_on_how_the_machine_orders_ties(seed, monkeypatch):
    """The same stops whatever order the machine's sort gives equal keys (the house gave other
    stations with numpy confined to its baseline loops than with AVX2: the merge moves' candidates
    were ranked by an unstable argsort of reach counts, which tie)."""
    layout, reach, poses, ref, world_at, admissible, start, _ = _wall_site(seed)
    runs = []
    for other in (False, True):
        if other:
            monkeypatch.setattr(se, "np", OtherTies())
        order, sets, lints, tries = se.eliminate_stops(layout, reach, poses, ref, world_at, admissible, *start)
        runs.append((order, [s.tolist() for s in sets], lints, tries))
    assert runs[0] == runs[1]
