"""Suite-wide fixtures. Tests mirror the packages: tests/motion, tests/kbts, tests/sim, tests/service."""
from __future__ import annotations

import os
from pathlib import Path

import pytest
from hypothesis import HealthCheck, settings

ROOT = Path(__file__).resolve().parents[1]
DATA = ROOT / "data"

os.environ.setdefault("MPLBACKEND", "Agg")

# Property tests run the same examples on every machine and never time out on a busy one
# (CI shares 2 cores): no deadline, no example database carried between runs, derandomised.
# HYPOTHESIS_PROFILE=explore searches afresh with more examples.
settings.register_profile("wallbuilder", deadline=None, database=None, derandomize=True,
                          suppress_health_check=[HealthCheck.too_slow])
settings.register_profile("explore", deadline=None, max_examples=500,
                          suppress_health_check=[HealthCheck.too_slow])
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "wallbuilder"))


@pytest.fixture(scope="session")
def root() -> Path:
    return ROOT


@pytest.fixture(scope="session")
def data_dir() -> Path:
    return DATA
