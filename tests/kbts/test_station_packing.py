"""The slices' packing bound (issue 17 §1, kbts.station_packing): any weights under which no
candidate carries more than 1 make the weighted sum of the slices' build-order bounds a lower
bound on the stops; it never exceeds the exact optimum nor the stops of a plan found, and it
counts the build order where the set cover and the sum over disjoint slices cannot."""
from __future__ import annotations

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as hst
from scipy.sparse import csr_matrix

from kbts.catalog import Catalog
from kbts.layout import layout_plan
from kbts.spec import check_plan, parse_plan
from kbts.station_exact import fewest_stops
from kbts.station_packing import packing_bound
from kbts.stations import _plan_stations, cover_lower_bound
from motion.site_map import Footprint, SiteMap
from tests.kbts.test_site_stations import _check_plan_valid

CAT = Catalog.from_seed()


def _closure(n: int, before: np.ndarray, after: np.ndarray) -> np.ndarray:
    """(n, n) bool: c[a, b] when a must come before b, transitively."""
    c = np.zeros((n, n), bool)
    c[before, after] = True
    for k in range(n):
        c |= c[:, [k]] & c[[k], :]
    return c


def _slice_stops(reach: np.ndarray, clo: np.ndarray, rows: np.ndarray, k_max: int) -> tuple[int, bool]:
    """The fewest stops that lay ``rows`` in the order the closure keeps between them."""
    sub = clo[np.ix_(rows, rows)]
    b, a = np.nonzero(sub)
    got, seq, _ = fewest_stops(csr_matrix(reach[rows]), b, a, k_max=k_max, node_limit=50_000)
    return got, seq is not None


@settings(max_examples=60, deadline=None)
@given(seed=hst.integers(0, 2**31 - 1))
def test_the_packing_never_exceeds_the_exact_optimum(seed):
    """On random small instances (bricks, precedence, candidates' reach, random slices and
    single bricks), the packing bound is at most the fewest stops of the whole, proven by the
    exact search, and at least the sum over slices no candidate reaches two of."""
    rng = np.random.default_rng(seed)
    n, m = int(rng.integers(4, 10)), int(rng.integers(2, 6))
    pairs = [(i, j) for i in range(n) for j in range(i + 1, n) if rng.random() < 0.25]
    before = np.array([p[0] for p in pairs], np.int64)
    after = np.array([p[1] for p in pairs], np.int64)
    reach = rng.random((n, m)) < 0.4
    reach[np.arange(n), rng.integers(0, m, n)] = True  # every brick reached
    opt, seq, _ = fewest_stops(csr_matrix(reach), before, after, k_max=n, node_limit=200_000)
    assert seq is not None  # (one stop per brick in order always works: the optimum is proven)
    clo = _closure(n, before, after)
    cands, values = [], []
    for _ in range(int(rng.integers(1, 5))):
        rows = np.flatnonzero(rng.random(n) < 0.5)
        if len(rows) == 0:
            continue
        got, _ = _slice_stops(reach, clo, rows, n)
        cands.append(np.flatnonzero(reach[rows].any(axis=0)))
        values.append(got)
    for i in rng.choice(n, int(rng.integers(0, n)), replace=False):
        cands.append(np.flatnonzero(reach[i]))
        values.append(1)
    bound, w, value = packing_bound(cands, values, m)
    assert bound <= opt
    load = np.zeros(m)
    for c, x in zip(cands, w):
        load[c] += x
    assert load.max(initial=0.0) <= 1.0 + 1e-9 and (w >= 0).all()
    taken, disjoint = np.zeros(m, bool), 0
    for c, v in zip(cands, values):
        if not taken[c].any():
            taken[c], disjoint = True, disjoint + v
    assert disjoint <= bound


def test_three_walls_sharing_candidates_pairwise():
    """No two of the three slices can be summed (each pair shares a candidate), yet the LP
    packs them half each with the single bricks only one candidate reaches: 6 + 1.5 -> 8,
    above the set cover's 6 and the disjoint slices' 3, and at most a plan's 9."""
    layout, reach, poses, ref, world_at = _three_walls()
    from kbts.station_slices import slice_bound, slice_packing_bound

    b = layout.bricks
    walls = [b.wall == w for w in ("A", "B", "C")]
    cover, _ = cover_lower_bound(reach)
    disjoint, _, _ = slice_bound(layout, reach, walls, k_max=12)
    rt = reach.T.tocsr()
    bound, how, fig = slice_packing_bound(layout, reach, walls, k_max=12,
                                          singles=(np.arange(len(b)), rt))
    assert fig["values"] == [3, 3, 3] and all(fig["proved"])
    assert (cover, disjoint, bound) == (6, 3, 8) and "packed" in how
    alone, _, _ = slice_packing_bound(layout, reach, walls, k_max=12)  # the walls alone: half each
    assert alone == 5
    trace: list = []
    greedy = _plan_stations(layout, reach, poses, ref, world_at, trace=trace)
    _check_plan_valid(layout, reach, greedy[0], greedy[1])
    assert len(greedy[0]) == 9


def _three_walls():
    """Three half-brick walls 1 m long and three courses high, 20 m apart; per wall P reaches
    its first and third course, Q its second (each wall P, Q, P: 3 stops), and X_AB, X_BC,
    X_CA each reach the first brick of two walls' first course (useless for a plan, but no two
    walls share no candidate)."""
    plan = parse_plan({"schema": "wallbuilder/plan@1", "units": "mm", "name": "three",
                       "defaults": {"brick": "uk-215x102.5x65", "mortar": "m4", "thickness": 102.5},
                       "walls": [{"id": w, "start": [x, 0], "end": [x + 1000, 0], "height": 225}
                                 for w, x in (("A", 0), ("B", 20000), ("C", 40000))]})
    check_plan(plan, CAT)
    layout = layout_plan(plan, CAT)
    b = layout.bricks
    course = np.round((b.z - b.z.min()) / 0.075).astype(int)
    rows, poses = [], []
    first = {}
    for k, wall in enumerate(("A", "B", "C")):
        on = b.wall == wall
        rows += [on & (course != 1), on & (course == 1)]
        poses += [[20.0 * k + 0.5, -1.5, 0.0], [20.0 * k + 0.5, 1.5, 0.0]]
        first[wall] = int(np.flatnonzero(on & (course == 0))[0])
    for u, v, x in (("A", "B", 10.5), ("B", "C", 30.5), ("C", "A", 20.5)):
        row = np.zeros(len(b), bool)
        row[[first[u], first[v]]] = True
        rows.append(row)
        poses.append([x, -3.0, 0.0])
    world = SiteMap([], Footprint(1.6, 1.0), boundary=[(-5, -5), (46, -5), (46, 5), (-5, 5)])
    return layout, csr_matrix(np.array(rows)), np.array(poses), np.array([20.0, -4.0, 0.0]), \
        (lambda laid, extra=(): world)


def test_weights_over_the_limit_are_scaled_back():
    """A slice whose candidates are another's too: the weights share each candidate's 1."""
    bound, w, value = packing_bound([np.array([0, 1]), np.array([1, 2]), np.array([2])], [4, 4, 1], 3)
    assert bound == 5 and abs(value - 5.0) < 1e-6 and w[0] + w[1] <= 1 + 1e-9 and w[1] + w[2] <= 1 + 1e-9


def test_the_search_reports_the_build_order_bound_above_the_caps():
    """kbts.station_search._cap_bound (the planner's bound where its stops end above the bound
    it was given): on two far walls each needing P, Q, P the caps' cover says 2, the set cover
    4, and the walls' slices in the build order, packed, 6: the plan's, reported with how."""
    from kbts.station_bounds import cap_cover_bound
    from kbts.station_search import _cap_bound
    from tests.kbts.test_site_stations import _two_far_walls

    layout, reach, poses, ref, world_at = _two_far_walls()
    assert cap_cover_bound(layout, reach, poses, ref, world_at)[0] == 2
    info: dict = {}
    _cap_bound(layout, reach, poses, ref, world_at, None, info, 6)
    assert info["order_bound"] == 6 and info["build_order_bound"]["bound"] == 6
    assert "slices packed" in info["order_bound_by"] and "A 3 x 1.00" in info["order_bound_by"]


@settings(max_examples=6, deadline=None)
@given(seed=hst.integers(0, 2**31 - 1))
def test_the_build_order_bound_never_exceeds_a_plan_found(seed):
    """On small random sites (a wall across the site, stops on both sides, access binding), the
    walls' slices and the caps packed never exceed the stops of the greedy's plan, a valid one,
    nor the fewest stops of the whole site's relaxation (kbts.station_exact, access restricted:
    every plan is one of its sequences, and the packing's proof holds for any of them)."""
    from hypothesis import assume

    from kbts.site_types import SiteError
    from kbts.station_bounds import cap_reach
    from kbts.station_slices import build_order_bound, wall_slices
    from tests.kbts.test_site_stations import _random_site

    layout, reach, poses, ref, world_at = _random_site(seed)
    try:
        greedy = _plan_stations(layout, reach, poses, ref, world_at)
    except SiteError:
        assume(False)
    _check_plan_valid(layout, reach, greedy[0], greedy[1])
    found = len(greedy[0])
    caps = cap_reach(layout, reach, poses, ref, world_at)
    bound, _, fig = build_order_bound(layout, reach, found, singles=caps, node_limit=5_000)
    assert bound <= found and len(fig["values"]) == len(wall_slices(layout))
    assert fig["value"] <= found + 1e-6
    from kbts.station_bounds import access_restricted, support_closure
    from kbts.station_exact import fewest_stops

    n = len(layout.bricks)
    rt, _ = access_restricted(layout, reach.T.tocsr(), np.arange(n), poses, ref, world_at, max_rows=n)
    coo = support_closure(layout, np.arange(n)).tocoo()
    keep = coo.col < n
    exact, seq, _ = fewest_stops(rt, coo.col[keep], coo.row[keep], k_max=found, node_limit=5_000)
    if seq is not None:  # (proven: the relaxation's optimum)
        assert bound <= exact


def test_the_slices_past_the_work_budget_are_left_out():
    """build_order_bound's work budget (search nodes over all slices, no clock): with none left
    every slice is left out and only the caps count (still a bound); a wall longer than a
    segment is sliced in segments."""
    from kbts.station_bounds import cap_reach
    from kbts.station_slices import build_order_bound, wall_slices
    from tests.kbts.test_site_stations import _two_far_walls, _one_wall

    layout, reach, poses, ref, world_at = _two_far_walls()
    caps = cap_reach(layout, reach, poses, ref, world_at)
    full, _, fig = build_order_bound(layout, reach, 6, singles=caps)
    assert (full, fig["left_out"]) == (6, 0)
    none, how, fig = build_order_bound(layout, reach, 6, singles=caps, work=0)
    assert none == 2 and fig["left_out"] == len(fig["values"]) and fig["nodes"] == 0 and "no slice" in how
    _, long_wall = _one_wall("long", 4000, 150)
    names = [nm for nm, _ in wall_slices(long_wall, samples=(), whole=10_000, segment=1.5)]
    assert sorted(names) == ["A[0]", "A[1]", "A[2]"]
