"""Issue 14 (500-wall model): the speed-ups change no brick.

The repair's window re-split (:func:`kbts.fill.resplit`) is memoised on its exact question,
keeping only the forbidden joints the answer can depend on: the memoised answer must be the
one a fresh search over all of them gives, first time and from the cache."""
from __future__ import annotations

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from kbts import fill


@settings(max_examples=150, deadline=None)
@given(x0=st.floats(-2.0, 2.0), span=st.floats(0.05, 1.2), n=st.integers(1, 5),
       forb=st.lists(st.floats(-4.0, 6.0), max_size=30), q=st.floats(0.0, 0.06),
       reach=st.one_of(st.none(), st.floats(0.0, 0.06)), std=st.booleans())
def test_memoised_resplit_is_a_fresh_search(x0, span, n, forb, q, reach, std):
    forb = np.unique(np.round(np.asarray(forb, float), 4))
    r = None if reach is None else np.full(len(forb), reach)
    s = np.array([0.215, 0.1025, 0.15875]) if std else np.empty(0)
    args = (x0, x0 + span, n, 0.05, 0.215, 0.01, forb, q, s, r)
    fill._RESPLIT_CACHE.clear()
    fresh = fill._resplit(*args)
    for _ in range(2):  # computed, then from the cache
        got = fill.resplit(*args)
        assert (got is None) == (fresh is None)
        if fresh is not None:
            assert np.array_equal(got, fresh)


@settings(max_examples=100, deadline=None)
@given(x0=st.floats(-2.0, 2.0), gaps=st.lists(st.floats(0.03, 0.3), min_size=1, max_size=8), std=st.booleans(),
       snap=st.booleans())
def test_plain_float_cut_count_is_the_arrays(x0, gaps, std, snap):
    """The repair counts cuts on plain floats (:func:`kbts.fill._cuts`): the same count as the
    array form (pieces not within TOL_STANDARD of a standard length), also for pieces at a
    standard length and just off it."""
    s = np.array([0.215, 0.1025, 0.15875]) if std else np.empty(0)
    j = 0.01
    if snap and std:
        gaps = [s[i % 3] + (0.0009 if i % 2 else -0.0011) for i in range(len(gaps))]
    x1 = x0 + sum(gaps) + j * (len(gaps) - 1)
    ys = x0 + np.cumsum(np.asarray(gaps[:-1]) + j) - j / 2
    st_ = np.concatenate(([x0], ys + j / 2))
    en = np.concatenate((ys - j / 2, [x1]))
    want = int(np.sum(1.0 - fill._standard(en - st_, s)))
    assert fill._cuts(x0, x1, ys, j, s.tolist()) == want
