"""The exact search over stop sequences (issue 17 §1, :mod:`kbts.station_exact`): the fewest
stops that lay a set of bricks in the build order, checked against every sequence, and the room
planned at its bound."""
from __future__ import annotations

import itertools

import numpy as np
import pytest
from scipy.sparse import csr_matrix

from kbts.station_exact import fewest_stops


def _earliest(lays: np.ndarray, pred: list[list[int]], seq) -> np.ndarray:
    """Bricks standing after ``seq`` (each stop lays what it reaches once its predecessors stand,
    repeated until nothing more: the slow reference)."""
    laid = np.zeros(lays.shape[1], bool)
    for c in seq:
        grew = True
        while grew:
            grew = False
            for i in range(lays.shape[1]):
                if not laid[i] and lays[c, i] and all(laid[p] for p in pred[i]):
                    laid[i] = grew = True
    return laid


def _brute(lays: np.ndarray, pred, k_max: int) -> int:
    """The fewest stops of any sequence (every sequence up to ``k_max`` tried), ``k_max`` + 1 if none."""
    for k in range(1, k_max + 1):
        for seq in itertools.product(range(lays.shape[0]), repeat=k):
            if _earliest(lays, pred, seq).all():
                return k
    return k_max + 1


def _instance(rng, s_n: int, c_n: int):
    """Random bricks on a random DAG (each brick on up to two earlier ones) reached by random
    candidates, every brick by at least one."""
    lays = rng.random((c_n, s_n)) < 0.4
    for i in range(s_n):
        if not lays[:, i].any():
            lays[rng.integers(c_n), i] = True
    pred = [sorted(set(rng.choice(i, size=min(i, int(rng.integers(0, 3))), replace=False).tolist())) if i else []
            for i in range(s_n)]
    before = np.array([p for i in range(s_n) for p in pred[i]], np.int64)
    after = np.array([i for i in range(s_n) for _ in pred[i]], np.int64)
    return lays, pred, before, after


def test_the_fewest_stops_equal_those_of_every_sequence_tried():
    """On 150 random instances (up to 9 bricks, 4 candidates, 4 stops) the search's answer is the
    fewest stops of any sequence, found by trying them all, and its sequence lays everything:
    the pruning (independent swaps, packing, states met before) loses no sequence."""
    rng = np.random.default_rng(7)
    above = 0
    for _ in range(150):
        s_n, c_n = int(rng.integers(2, 10)), int(rng.integers(2, 5))
        lays, pred, before, after = _instance(rng, s_n, c_n)
        want = _brute(lays, pred, 4)
        got, seq, _ = fewest_stops(csr_matrix(lays.T), before, after, k_max=4)
        assert got == want
        if got <= 4:
            assert len(seq) == got and _earliest(lays, pred, seq).all()
        above += want > 2
    assert above >= 10  # the instances need the order, not just a cover


def test_the_order_needs_a_third_stop_the_cover_does_not():
    """Bricks 0 (only A reaches it) and 1 (only B), brick 2 on both (A only), brick 3 on 2 (B
    only): A and B cover every brick, but whichever comes first must come back: B, A, B."""
    lays = np.array([[1, 0, 1, 0], [0, 1, 0, 1]], bool)
    got, seq, _ = fewest_stops(csr_matrix(lays.T), np.array([0, 1, 2]), np.array([2, 2, 3]), k_max=5)
    assert (got, seq) == (3, [1, 0, 1])
    # a brick no candidate reaches: no number of stops
    got, seq, _ = fewest_stops(csr_matrix(np.array([[1, 0], [0, 0]], bool)), np.zeros(0), np.zeros(0), k_max=5)
    assert got == 6 and seq is None


def test_the_node_budget_gives_a_bound_not_an_answer():
    """With too few nodes the search stops early: the first stop count it did not rule out, never
    more than the true fewest."""
    rng = np.random.default_rng(3)
    lays, pred, before, after = _instance(rng, 9, 4)
    full, _, _ = fewest_stops(csr_matrix(lays.T), before, after, k_max=6)
    for budget in (1, 3, 10):
        got, _, nodes = fewest_stops(csr_matrix(lays.T), before, after, k_max=6, node_limit=budget)
        assert 1 <= got <= full and nodes <= budget + 1


@pytest.mark.slow
def test_the_room_is_planned_at_its_bound(room_for_robot):
    """The room (data/walls/room.json, two lifts kept site-wide): the lift bound with each lift's
    fewest stops in the build order (lift 2: six, from outside the closed room) equals the stops
    of its plan."""
    sp = room_for_robot.site
    assert sp.search["lift_scope"] == "site"
    assert "exact" in sp.search["lower_bound_by"]
    assert len(sp.stations) == sp.lower_bound


def _plain_packing(lays: np.ndarray, unlaid: np.ndarray, above) -> int:
    """The packing by its definition: the unlaid rows' distinct candidate sets, fewest
    candidates first (then the set as a number), each taken when it shares no candidate with
    those taken; stopped once more than ``above`` are taken."""
    masks = sorted({sum(1 << int(c) for c in np.flatnonzero(lays[:, i])) for i in unlaid},
                   key=lambda m: (bin(m).count("1"), m))
    used, k = 0, 0
    for m in masks:
        if m & used == 0:
            used |= m
            k += 1
            if above is not None and k > above:
                break
    return k


@pytest.mark.parametrize("c_n", [5, 40, 90])  # (over 64 candidates: the masks are Python ints)
def test_the_packing_from_the_rows_places_is_the_plain_greedy(c_n):
    """:meth:`_Sequences.packing` walks the unlaid rows' places among the distinct masks (a
    presence array, not np.unique): the same count as the greedy over the distinct masks."""
    from kbts.station_exact import _Sequences

    rng = np.random.default_rng(c_n)
    for _ in range(6):
        lays, pred, before, after = _instance(rng, 60, c_n)
        lays &= rng.random(lays.shape) < 0.3
        lays[rng.integers(c_n, size=60), np.arange(60)] = True
        sq = _Sequences(csr_matrix(lays.T), before, after)
        for _ in range(10):
            unlaid = np.flatnonzero(rng.random(60) < rng.uniform(0.1, 1.0))
            above = None if rng.random() < 0.3 else int(rng.integers(0, 8))
            assert sq.packing(unlaid, above) == _plain_packing(lays, unlaid, above)
