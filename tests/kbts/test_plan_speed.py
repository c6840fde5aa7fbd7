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
