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


def _no_local_constants() -> None:
    """Hypothesis (>= 6.13x) mixes into its draws (p = 0.05-0.15 per draw) the literals of every
    project module imported so far (``providers._get_local_constants``). Which modules are
    imported depends on which tests were collected and ran before, so even a derandomised test
    drew other examples in a long run than alone (the bonded-corner rooms property failed only
    after other modules). Pin that pool empty: a seeded test then draws the same examples in any
    order and any selection (Hypothesis' own built-in constants still apply)."""
    try:
        from hypothesis.internal.conjecture import providers
        from hypothesis.internal.constants_ast import Constants
    except ImportError:  # pragma: no cover - an older Hypothesis has no local constants
        return
    if hasattr(providers, "_get_local_constants"):
        empty = Constants()
        providers._get_local_constants = lambda: empty
        providers.CONSTANTS_CACHE.cache.clear()


if settings().derandomize:
    _no_local_constants()


@pytest.fixture(scope="session")
def root() -> Path:
    return ROOT


@pytest.fixture(scope="session")
def data_dir() -> Path:
    return DATA


# Modules that take minutes, slowest first. Under pytest-xdist (`make test`: -n 2 --dist loadfile,
# each module on one worker) they are handed out first, longest first, so that the other worker
# is not left idle at the end while one of them runs; a serial run keeps pytest's order. Only
# the order changes: nothing is skipped. (Session 8: the whole suite under -n 2 at load 6-8,
# each module's wall time summed over its tests [s] (CPU of the process and its waited children
# in brackets); the service modules' servers and browsers are only in the wall time. Refresh
# when a module grows.)
FIRST_UNDER_XDIST = (
    "tests/service/test_live.py",            # 244 (62) live service and CLI, in subprocesses
    "tests/service/test_batch_cli.py",       # 163 (49) wallbuilder batch end to end, in subprocesses
    "tests/kbts/test_program.py",            # 146 (48) with the house, now in benchmarks/ (session 14)
    "tests/kbts/test_real_cad.py",           # the duplex laid once (60 s on CI, session 13: twice)
    "tests/service/test_console_browser.py",  # 144 (41; 85 s with the service killed after each test)
    "tests/service/test_batch_render.py",    # 77 (14)
    "tests/service/test_console_daily.py",   # 133 (45; 67 s with the service killed after each test)
    "tests/test_docs.py",                    # 62 (20) the README samples, in subprocesses
    "tests/sim/test_run.py",                 # 58 (21) simulates the room
    "tests/service/test_schema_fuzz.py",     # 50 (16)
    "tests/kbts/test_header_reveals.py",     # 48 (17) the header-bond property (110 s on CI, session
                                             # 13, at 20 examples; 4 since session 14)
    "tests/service/test_jobs.py",            # 46 (16)
    "tests/service/test_batch_celery.py",    # 46 (10)
    "tests/service/test_upload_cad.py",      # 45 (9)
    "tests/service/test_hostile_input.py",   # 42 (14)
    "tests/service/test_job_limits.py",      # 41 (7)
)


def pytest_collection_modifyitems(config, items) -> None:
    if not hasattr(config, "workerinput"):  # not an xdist worker
        return
    rank = {path: k for k, path in enumerate(FIRST_UNDER_XDIST)}

    def key(item) -> int:
        path = Path(str(item.path)).resolve().relative_to(ROOT).as_posix()
        return rank.get(path, len(rank))

    items.sort(key=key)  # stable: the tests of a module keep their order


def _planned_for_robot(name: str):
    """data/walls/<name> checked and planned for the default robot with the seed catalogue:
    :func:`kbts.pipeline.run_plan`'s PlanOutput (layout, document, site, program)."""
    import json

    from kbts.catalog import Catalog
    from kbts.pipeline import run_plan
    from kbts.spec import check_plan, parse_plan
    from motion.robot import load_robot

    catalog = Catalog.from_seed()
    plan = parse_plan(json.loads((DATA / "walls" / name).read_text()))
    check_plan(plan, catalog)
    return run_plan(plan, catalog, robot=load_robot())


@pytest.fixture(scope="session")
def room_for_robot():
    """The room example (data/walls/room.json) planned for the default robot with the seed
    catalogue: :func:`kbts.pipeline.run_plan`'s PlanOutput (layout, document, site, program),
    ~10-20 s of CPU, planned once per test process for the modules that check or simulate it.
    Read it, do not change it (the program is frozen; copy the document before editing)."""
    return _planned_for_robot("room.json")


@pytest.fixture(scope="session")
def garden_for_robot():
    """The garden wall (data/walls/garden-wall.json) planned like :func:`room_for_robot`, once
    per test process for the modules that read its program (program, its order, drawings).
    Read it, do not change it."""
    return _planned_for_robot("garden-wall.json")
