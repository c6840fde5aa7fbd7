"""The suite's Hypothesis profile draws the same examples whatever ran or was imported before."""
from __future__ import annotations

import importlib


def test_no_project_literals_in_the_draws() -> None:
    """Hypothesis mixes the literals of imported project modules into its draws; which modules
    are imported depends on the tests run before, so the conftest pins that pool empty."""
    from hypothesis.internal.conjecture import providers

    importlib.import_module("kbts.layout")  # modules full of float and int literals
    importlib.import_module("kbts.gauge")
    pool = providers._get_local_constants()
    assert not pool.floats and not pool.integers and not pool.strings

