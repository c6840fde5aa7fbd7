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
# the order changes: nothing is skipped. (Session 15: each module run serially, one process per
# test directory, on the 2 cores at load 8-12 (four other helpers): the tests' summed wall time
# [s], ~3x a quiet machine's; the service modules' servers and browsers are in the wall time, a
# session fixture planned there (the room, the garden) in the first module of a process that
# asks for it. Refresh when a module grows.)
FIRST_UNDER_XDIST = (
    "tests/service/test_live.py",            # 264 (398 with the room, session 14) live service, CLI, celery
    "tests/service/test_jobs.py",            # ~230 the job function in-process, both backends
    "tests/service/test_console_daily.py",   # ~180 Chromium (+ the axe audit's job on CI)
    "tests/kbts/test_station_time.py",       # ~150 the garden's stops split and planned ("fastest")
    "tests/service/test_console_browser.py",  # ~150 Chromium against a live service
    "tests/kbts/test_arm_collision.py",      # 135 (the room, when first planned here)
    "tests/sim/test_run.py",                 # ~130 simulates the garden (the room's stops)
    "tests/service/test_batch_cli.py",       # ~130 wallbuilder batch end to end, in subprocesses
    "tests/service/test_hostile_input.py",   # 103
    "tests/kbts/test_real_cad.py",           # 81 the duplex laid once
    # (session 19, CPU s of a whole run at load ~9, its children's included: modules not listed before)
    "tests/kbts/test_transfer_clearance.py",  # 44 CPU (the garden's exact transfer checks)
    "tests/service/test_batch_celery.py",    # 20 CPU and celery workers' start-up
    "tests/kbts/test_lap_search.py",         # 24 CPU
    "tests/motion/test_blend_clear.py",      # 22 CPU
    "tests/test_docs.py",                    # the README samples, in subprocesses (62 in session 8)
    "tests/kbts/test_header_reveals.py",     # 69 the header-bond property (4 examples)
    "tests/kbts/test_bond_bands.py",         # 64
    "tests/sim/test_program_rules.py",       # 18 CPU (session 19) the garden planned with an edited rule
    "tests/kbts/test_program.py",            # 58 (the house's order in benchmarks/ since session 14)
    "tests/sim/test_native_tick.py",         # 58
    "tests/service/test_job_render.py",      # ~50 (77 with the garden's plan)
    "tests/service/test_schema_fuzz.py",     # 50 (session 8)
    "tests/service/test_upload_cad.py",      # 45 (session 8)
    "tests/service/test_batch_render.py",    # ~40 (64 with the garden's plan)
    "tests/service/test_job_limits.py",      # 38
)


def pytest_collection_modifyitems(config, items) -> None:
    if not hasattr(config, "workerinput"):  # not an xdist worker
        return
    rank = {path: k for k, path in enumerate(FIRST_UNDER_XDIST)}

    def key(item) -> int:
        path = Path(str(item.path)).resolve().relative_to(ROOT).as_posix()
        return rank.get(path, len(rank))

    items.sort(key=key)  # stable: the tests of a module keep their order


def _planned_for_robot(name: str | dict):
    """data/walls/<name> (or the plan document ``name``) checked and planned for the default
    robot with the seed catalogue: :func:`kbts.pipeline.run_plan`'s PlanOutput (layout,
    document, site, program)."""
    import json

    from kbts.catalog import Catalog
    from kbts.pipeline import run_plan
    from kbts.spec import check_plan, parse_plan
    from motion.robot import load_robot

    catalog = Catalog.from_seed()
    doc = name if isinstance(name, dict) else json.loads((DATA / "walls" / name).read_text())
    plan = parse_plan(doc)
    check_plan(plan, catalog)
    return run_plan(plan, catalog, robot=load_robot())


def _once_per_session(request, tmp_path_factory, key: str, make):
    """``make()`` once per test session. Under pytest-xdist the first worker to ask computes it
    and leaves it pickled in the session's temporary folder (shared by the workers, new each
    session), the others wait for it (a file lock) and load that copy (the room, 3.4 MB: ~0.2 s,
    where planning it again cost ~15 s of CPU); a serial run just calls ``make()``."""
    if not hasattr(request.config, "workerinput"):
        return make()
    import fcntl
    import os
    import pickle

    shared = tmp_path_factory.getbasetemp().parent  # <session temp>/popen-gwN -> <session temp>
    path = shared / f"{key}.pickle"
    with open(shared / f"{key}.lock", "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)  # released when the file closes
        if path.exists():
            return pickle.loads(path.read_bytes())
        obj = make()
        tmp = path.with_suffix(f".{os.getpid()}.tmp")
        tmp.write_bytes(pickle.dumps(obj, pickle.HIGHEST_PROTOCOL))  # (SiteMap: its __reduce__)
        os.replace(tmp, path)
        return obj


@pytest.fixture(scope="session")
def room_for_robot(request, tmp_path_factory):
    """The room example (data/walls/room.json) planned for the default robot with the seed
    catalogue: :func:`kbts.pipeline.run_plan`'s PlanOutput (layout, document, site, program),
    ~10-20 s of CPU, planned once per test session (:func:`_once_per_session`: the xdist workers
    share one plan) for the modules that check or simulate it.
    Read it, do not change it (the program is frozen; copy the document before editing)."""
    return _once_per_session(request, tmp_path_factory, "room_for_robot", lambda: _planned_for_robot("room.json"))


@pytest.fixture(scope="session")
def garden_for_robot(request, tmp_path_factory):
    """The garden wall (data/walls/garden-wall.json) planned like :func:`room_for_robot`, once
    per test session for the modules that read its program (program, its order, drawings).
    Read it, do not change it."""
    return _once_per_session(request, tmp_path_factory, "garden_for_robot",
                             lambda: _planned_for_robot("garden-wall.json"))


@pytest.fixture(scope="session")
def turned_u_for_robot(request, tmp_path_factory):
    """tests/plans.py's turned U (three low walls off the site's axes, 4 stops) planned like
    :func:`room_for_robot` (~7 s of CPU), once per test session for the modules that check its
    stops (the mount choice) or simulate them (the stop corrections). Read it, do not change it."""
    from tests.plans import turned_u

    return _once_per_session(request, tmp_path_factory, "turned_u_for_robot",
                             lambda: _planned_for_robot(turned_u()))
