"""The walls' build-order bounds with each candidate's stop split among the walls it reaches
(issue 17 §1, kbts.station_bound_shares): the weighted exact search equals the cheapest of every
sequence tried, and the bound never exceeds the exact optimum, where it counts a candidate two
walls share that the slices' packing cannot."""
from __future__ import annotations

import itertools

import numpy as np
from scipy.sparse import csr_matrix, vstack

from kbts.station_bound_shares import cheapest_stops, shares_bound, weighted_columns
from kbts.station_exact import fewest_stops
from tests.kbts.test_station_exact import _earliest, _instance


def _brute_cost(lays: np.ndarray, pred, cost: np.ndarray, k_max: int) -> float:
    """The least summed cost of any sequence of up to ``k_max`` stops that lays every brick."""
    best = np.inf
    for k in range(1, k_max + 1):
        for seq in itertools.product(range(lays.shape[0]), repeat=k):
            c = float(cost[list(seq)].sum())
            if c < best and _earliest(lays, pred, seq).all():
                best = c
    return best


def test_the_cheapest_stops_equal_those_of_every_sequence_tried():
    """On 60 random instances (up to 6 bricks, 3 candidates with costs 0.2-1) the IDA* search's
    answer is the least cost of any sequence (every one of up to 6 stops tried: a cheapest
    sequence lays a new brick at every stop, so it has no more stops than bricks), proved."""
    rng = np.random.default_rng(11)
    multi = 0
    for _ in range(60):
        s_n, c_n = int(rng.integers(2, 7)), 3
        lays, pred, before, after = _instance(rng, s_n, c_n)
        cost = rng.uniform(0.2, 1.0, c_n)
        want = _brute_cost(lays, pred, cost, s_n)
        got, ok, _ = cheapest_stops(csr_matrix(lays.T), cost, before, after, node_limit=100_000, step=1e-9)
        assert ok and abs(got - want) < 1e-6
        k, _, _ = fewest_stops(csr_matrix(lays.T), before, after, k_max=s_n)
        multi += k > 2
    assert multi >= 5  # (the order matters in some: more stops than two)


def test_a_small_budget_gives_a_bound_and_dominated_columns_go():
    """Spent early the search still answers a lower bound; of two columns one inside the other,
    the inner one goes only when it costs no less."""
    rng = np.random.default_rng(5)
    lays, pred, before, after = _instance(rng, 6, 3)
    cost = np.array([0.5, 0.7, 0.9])
    full, ok, _ = cheapest_stops(csr_matrix(lays.T), cost, before, after, node_limit=100_000, step=1e-9)
    assert ok
    for budget in (1, 3, 10):
        got, _, nodes = cheapest_stops(csr_matrix(lays.T), cost, before, after, node_limit=budget, step=1e-9)
        assert got <= full + 1e-9 and nodes <= budget + 1
    rt = csr_matrix(np.array([[1, 1], [1, 0]], bool))  # column 1 (row 0) inside column 0 (rows 0, 1)
    assert weighted_columns(rt, np.array([1.0, 1.0]))[2].tolist() == [0]
    assert weighted_columns(rt, np.array([1.0, 0.4]))[2].tolist() == [0, 1]


def test_a_candidate_two_walls_share_is_split_between_them():
    """Two far walls each needing P, Q, P (tests.kbts.test_site_stations._two_far_walls) and one
    more candidate X reaching both walls' middle course: the plan P_A, P_B, X, P_A, P_B has 5
    stops, the exact optimum of the whole site. The packing ties the walls' weights through X
    (w_A + w_B <= 1; with the sampled slices of P alone, 4); the split gives X half to each
    wall: 2.5 + 2.5 = 5, the optimum."""
    from kbts.station_bounds import support_closure
    from kbts.station_slices import build_order_bound
    from tests.kbts.test_site_stations import _two_far_walls

    layout, reach, _, _, _ = _two_far_walls()
    b = layout.bricks
    course = np.round((b.z - b.z.min()) / 0.075).astype(int)
    reach = vstack([reach, csr_matrix((course == 1)[None, :])]).tocsr()
    n = len(b)
    coo = support_closure(layout, np.arange(n)).tocoo()
    keep = coo.col < n
    exact, seq, _ = fewest_stops(reach.T.tocsr(), coo.col[keep], coo.row[keep], k_max=8)
    assert exact == 5 and seq is not None
    packed, _, _ = build_order_bound(layout, reach, 8)
    assert packed == 4
    bound, how, fig = shares_bound(layout, reach)
    assert bound == 5 and abs(fig["value"] - 5.0) < 1e-6 and "split among the walls" in how
    assert set(fig["walls"]) == {"A", "B"}


def test_the_bound_never_exceeds_the_relaxation_on_random_sites():
    """On small random sites (kbts tests' _random_site: one wall, stops both sides, access
    binding) the split bound, access restricted, never exceeds the fewest stops of the whole
    site's relaxation (exact, access restricted: every plan is one of its sequences)."""
    from kbts.station_bounds import access_restricted, support_closure
    from tests.kbts.test_site_stations import _random_site

    proved = 0
    for seed in (1, 2):
        layout, reach, poses, ref, world_at = _random_site(seed)
        n = len(layout.bricks)

        def restrict(rows, rt, _l=layout, _p=poses, _r=ref, _w=world_at):
            return access_restricted(_l, rt, rows, _p, _r, _w, max_rows=len(rows))

        bound, _, fig = shares_bound(layout, reach, restrict=restrict)
        rt, _ = access_restricted(layout, reach.T.tocsr(), np.arange(n), poses, ref, world_at, max_rows=n)
        coo = support_closure(layout, np.arange(n)).tocoo()
        keep = coo.col < n
        exact, seq, _ = fewest_stops(rt, coo.col[keep], coo.row[keep], k_max=12, node_limit=20_000)
        if seq is not None:
            assert fig["value"] <= exact + 1e-6 and bound <= exact
            proved += 1
    assert proved >= 1
