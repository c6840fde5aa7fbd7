"""The latest fit of a fixed sequence of stops (kbts.station_levels): the bit-mask form, the row
form and the edited rows of the elimination's moves give the same fit, which is the latest
assignment that keeps the build order (checked against its definition on a real layout)."""
from __future__ import annotations

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as hst

from kbts.catalog import Catalog
from kbts.layout import layout_plan
from kbts.spec import check_plan, parse_plan
from kbts.station_levels import MASK_STOPS, EditedRows, _fit, _fit_rows, _Levels

CAT = Catalog.from_seed()


def _corner_layout():
    """Two walls bonded at a corner with a window (lintel) in one: supports, a lintel and the
    bricks under it, about 500 items."""
    plan = parse_plan({"schema": "wallbuilder/plan@1", "units": "mm", "name": "corner",
                       "defaults": {"brick": "uk-215x102.5x65", "mortar": "m4", "thickness": 102.5},
                       "walls": [{"id": "A", "start": [0, 0], "end": [3000, 0], "height": 1500,
                                  "openings": [{"id": "W1", "kind": "window", "offset": 1011.25, "width": 910,
                                                "sill": 450, "head": 1125}]},
                                 {"id": "B", "start": [3000, 0], "end": [3000, 2000], "height": 1500}]})
    check_plan(plan, CAT)
    return layout_plan(plan, CAT)


LAYOUT = _corner_layout()
LV = _Levels(LAYOUT)


def _random_rows(rng, k: int, p: float) -> np.ndarray:
    a = np.ones((k, LV.items), bool)
    a[:, :LV.n] = rng.random((k, LV.n)) < p
    return a


def _is_latest_fit(lv, allowed, out) -> bool:
    """The definition, item by item: every item at an allowed stop no later than each of its
    dependents, and at the latest such stop."""
    dep = lv.dep
    for i in range(lv.items):
        deps = dep.indices[dep.indptr[i]:dep.indptr[i + 1]]
        ub = min([allowed.shape[0] - 1] + [int(out[d]) for d in deps])
        ok = np.flatnonzero(allowed[:ub + 1, i])
        if len(ok) == 0 or out[i] != ok[-1]:
            return False
    return True


@settings(max_examples=40, deadline=None)
@given(seed=hst.integers(0, 2**32 - 1), k=hst.integers(1, MASK_STOPS + 8), p=hst.floats(0.05, 0.95))
def test_the_mask_fit_equals_the_row_fit(seed, k, p):
    rng = np.random.default_rng(seed)
    a = _random_rows(rng, k, p)
    for go_on in (False, True):
        got, fail = _fit(LV, a, go_on)
        want, want_fail = _fit_rows(LV, a, go_on)
        assert np.array_equal(fail, want_fail)
        assert np.array_equal(got, want)
    out, fail = _fit(LV, a, False)
    if len(fail) == 0:
        assert _is_latest_fit(LV, a, out)


@settings(max_examples=40, deadline=None)
@given(seed=hst.integers(0, 2**32 - 1), k=hst.integers(3, MASK_STOPS + 2), p=hst.floats(0.1, 0.9))
def test_edited_rows_fit_as_the_rows_they_stand_for(seed, k, p):
    """Deleting stops and inserting new rows by shifting bit masks fits exactly as building
    the new (K, items) rows (np.delete, np.insert) and fitting those."""
    rng = np.random.default_rng(seed)
    a = _random_rows(rng, k, p)
    rows = EditedRows(LV, a)
    dels = sorted(rng.choice(k, size=int(rng.integers(1, min(3, k - 1) + 1)), replace=False).tolist())
    left = k - len(dels)
    ins = []
    for _ in range(int(rng.integers(0, 3))):
        pos = int(rng.integers(0, left + len(ins) + 1))
        ins.append((pos, _random_rows(rng, 1, p)[0]))
    ins.sort(key=lambda t: t[0])
    want_rows = np.delete(a, dels, axis=0)
    for pos, row in ins:
        want_rows = np.insert(want_rows, pos, row, axis=0)
    for go_on in (False, True):
        got, fail = rows.fit(dels, ins, go_on)
        want, want_fail = _fit_rows(LV, want_rows, go_on)
        assert np.array_equal(fail, want_fail) and np.array_equal(got, want)


@settings(max_examples=30, deadline=None)
@given(seed=hst.integers(0, 2**32 - 1), c=hst.integers(1, 70), p=hst.floats(0.05, 0.9))  # (over 64: the bool rows)
def test_taking_away_level_by_level_equals_the_fixpoint(seed, c, p):
    """kbts.stations._remove_now: one pass over the dependency levels gives what the
    round-by-round fixpoint gives, for any walls standing and any stops' reach."""
    from scipy.sparse import csr_matrix

    from kbts.stations import _dependent_levels, _remove_now, _support_matrix

    rng = np.random.default_rng(seed)
    sup, _ = _support_matrix(LAYOUT)
    dep = sup.T.tocsr()
    level = _dependent_levels(sup)
    assert (level >= 0).all() and np.array_equal(level, LV.level)
    n = len(LAYOUT.bricks)
    present = rng.random(sup.shape[0]) < rng.uniform(0.3, 1.0)
    rows = csr_matrix(rng.random((c, n)) < p)
    cols, gone = _remove_now(dep, rows, present, n)
    cols2, gone2 = _remove_now(dep, rows, present, n, level)
    assert np.array_equal(cols, cols2) and np.array_equal(gone, gone2)


def _taken_by_definition(dep, rows, present, n, cols, c):
    """Stop c's take-away by its definition, item by item to a fixpoint: a present item the
    stop reaches (bricks by ``rows``, every other item always) goes once every present item
    resting on it has gone."""
    reached = set(rows[c].indices.tolist()) if rows[c].nnz else set()
    gone: set[int] = set()
    grew = True
    while grew:
        grew = False
        for i in cols.tolist():
            if i in gone or not present[i] or (i < n and i not in reached):
                continue
            deps = dep.indices[dep.indptr[i]:dep.indptr[i + 1]].tolist()
            if all(not present[d] or d in gone for d in deps):
                gone.add(i)
                grew = True
    return gone


@settings(max_examples=25, deadline=None)
@given(seed=hst.integers(0, 2**32 - 1), c=hst.integers(1, 6), p=hst.floats(0.05, 0.9))
def test_taking_away_is_its_definition(seed, c, p):
    """kbts.stations._remove_now (the level pass, :func:`kbts.stations._take_by_levels`, and the
    fixpoint) gives each stop exactly the items of the definition: present, reached, and
    nothing present resting on them that does not go too."""
    from scipy.sparse import csr_matrix

    from kbts.stations import _dependent_levels, _remove_now, _support_matrix

    rng = np.random.default_rng(seed)
    sup, _ = _support_matrix(LAYOUT)
    dep = sup.T.tocsr()
    level = _dependent_levels(sup)
    n = len(LAYOUT.bricks)
    present = rng.random(sup.shape[0]) < rng.uniform(0.3, 1.0)
    rows = csr_matrix(rng.random((c, n)) < p)
    for lv in (None, level):
        cols, gone = _remove_now(dep, rows, present, n, lv)
        for j in range(c):
            assert set(cols[gone[:, j]].tolist()) == _taken_by_definition(dep, rows, present, n, cols, j)


@settings(max_examples=20, deadline=None)
@given(seed=hst.integers(0, 2**32 - 1), k=hst.integers(1, 60))
def test_the_support_closure_from_bits_is_the_frontiers(seed, k):
    """kbts.station_bounds.support_closure (each item's predecessors as bit rows, kept in the
    layout) gives the frontier's products' closure, array for array, on any bricks of the
    corner (its lintel and the bricks under it included), asked twice (the kept bits)."""
    from kbts.station_bounds import _closure_by_products, support_closure

    rows = np.random.default_rng(seed).choice(LV.n, size=k, replace=False)
    rows = np.r_[rows[rows != np.argmax(LAYOUT.bricks.z)], np.argmax(LAYOUT.bricks.z)]  # (a top brick: rests on much)
    want = _closure_by_products(LAYOUT, rows)
    for _ in range(2):
        got = support_closure(LAYOUT, rows)
        assert got.shape == want.shape and got.dtype == want.dtype
        assert np.array_equal(got.indptr, want.indptr) and np.array_equal(got.indices, want.indices)
    assert want.nnz > 0


@settings(max_examples=30, deadline=None)
@given(seed=hst.integers(0, 2**32 - 1), k=hst.integers(3, MASK_STOPS + 2), p=hst.floats(0.1, 0.9),
       many=hst.integers(1, 12))
def test_many_edited_fits_at_once_equal_each_alone(seed, k, p, many):
    """:meth:`EditedRows.fit_many` (every edit's masks fitted level by level together, the
    failed ones dropped as they fail) gives each edit the fit :meth:`EditedRows.fit` gives it
    alone: the same stops (None for a failed fit without go_on) and the same failed items."""
    rng = np.random.default_rng(seed)
    a = _random_rows(rng, k, p)
    rows = EditedRows(LV, a)
    edits = []
    for _ in range(many):
        dels = sorted(rng.choice(k, size=int(rng.integers(0, min(3, k - 1) + 1)), replace=False).tolist())
        ins = sorted(((int(rng.integers(0, k - len(dels) + 1)), _random_rows(rng, 1, p)[0])
                      for _ in range(int(rng.integers(0, 3)))), key=lambda t: t[0])
        edits.append((dels, [(pos + i, row) for i, (pos, row) in enumerate(ins)]))
    for go_on in (False, True):
        for (dels, ins), (got, fail) in zip(edits, rows.fit_many(edits, go_on)):
            want, want_fail = rows.fit(dels, ins, go_on)
            assert np.array_equal(fail, want_fail)
            assert (got is None and len(fail) and not go_on) or np.array_equal(got, want)
