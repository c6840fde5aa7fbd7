"""Pallet stacks: slot poses (top layer first), site transform, depletion, moving leftovers."""
from __future__ import annotations

import math

import numpy as np
import pytest

from kbts.catalog import Catalog
from kbts.stack import PlacedPallet, StackError, StackState, slot_local, slot_poses

CAT = Catalog.from_seed()
PT = CAT.pallet("euro-1200x800")
BRICK_H = CAT.brick("uk-215x102.5x65").height
TOL = 1e-12  # [m]


def test_slots_are_distinct_top_layer_first_and_on_the_deck():
    loc = slot_local(PT, BRICK_H, np.arange(PT.capacity))
    assert len({tuple(np.round(r[:3], 9)) for r in loc}) == PT.capacity
    per_layer = PT.rows * PT.columns
    z = loc[:, 2]
    assert np.all(np.diff(z) <= TOL)  # never goes up
    assert z[0] == pytest.approx(PT.height + (PT.layers - 0.5) * PT.layer_height)
    assert z[-1] == pytest.approx(PT.height + 0.5 * PT.layer_height)
    assert np.allclose(z[:per_layer], z[0])
    # slot centres within the deck (pattern centred)
    assert np.all(np.abs(loc[:, 0]) <= PT.length / 2) and np.all(np.abs(loc[:, 1]) <= PT.width / 2)
    assert np.allclose(loc[:, 0].mean(), 0) and np.allclose(loc[:, 1].mean(), 0)


def test_site_transform_and_orientation():
    p = PlacedPallet("P1", PT, "uk-215x102.5x65", 5.0, 2.0, math.pi / 2)
    loc = slot_local(PT, BRICK_H, [0, 7])
    site = slot_poses(p, BRICK_H, [0, 7])
    assert site[:, 0] == pytest.approx(5.0 - loc[:, 1])
    assert site[:, 1] == pytest.approx(2.0 + loc[:, 0])
    assert site[:, 2] == pytest.approx(loc[:, 2])
    assert site[0, 3] == pytest.approx(math.pi / 2)  # length_x: the brick along the pallet's x
    nf = CAT.pallet("euro-1200x800-nf")
    assert slot_local(nf, 0.071, 0)[0, 3] == pytest.approx(math.pi / 2)  # length_y


def test_depletion_and_transfer():
    a = PlacedPallet("P1", PT, "uk", 0, 0, 0)
    b = PlacedPallet("P2", PT, "uk", 3, 0, 0)
    st = StackState({"P1": a, "P2": b})
    assert [st.take("P1") for _ in range(3)] == [0, 1, 2]
    assert st.remaining("P1") == PT.capacity - 3
    st.transfer("P1", "P2")
    assert st.peek("P2") == 3 and st.remaining("P1") == 0
    with pytest.raises(StackError):
        st.take("P1")
    with pytest.raises(StackError):
        st.take("P9")
    with pytest.raises(StackError):
        slot_local(PT, BRICK_H, PT.capacity)
