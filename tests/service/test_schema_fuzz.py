"""Schemathesis against the live service's /openapi.json, bounded by a count of examples (not by
the clock, so a loaded machine tests the same cases as a quiet one): every operation, positive
and negative cases, no 5xx anywhere, responses (status, content type, body) conform to the
schema. WALLBUILDER_FUZZ_EXAMPLES raises the count for a longer exploratory run."""
from __future__ import annotations

import os
import time

import pytest
import schemathesis
from schemathesis import GenerationMode
from hypothesis import HealthCheck, Phase, given, settings
from hypothesis.errors import Unsatisfiable
from schemathesis.checks import not_a_server_error
from schemathesis.specs.openapi.checks import (
    content_type_conformance,
    response_schema_conformance,
    status_code_conformance,
)

from tests.service.conftest import SMALL_PLAN, LiveService, auth, make_key, prepare_database

EXAMPLES_PER_OPERATION = int(os.environ.get("WALLBUILDER_FUZZ_EXAMPLES", "3"))
CHECKS = [not_a_server_error, status_code_conformance, content_type_conformance, response_schema_conformance]


@pytest.fixture(scope="module", params=["sqlite", "postgresql"])
def live(request, tmp_path_factory):
    """The live service on each database, called with an admin key (so the catalogue's writes
    and the key routes are fuzzed too). PostgreSQL refuses what SQLite stores (NUL characters,
    strings longer than their column, NaN in JSON): issue 19 item 4."""
    tmp = tmp_path_factory.mktemp("fuzz")
    if request.param == "sqlite":
        url = prepare_database(f"sqlite:///{tmp / 'fuzz.db'}")
    else:
        from tests.service.conftest import _prepared

        url = _prepared.get("postgresql") or prepare_database(request.getfixturevalue("pg_schema_url"))
        _prepared["postgresql"] = url
    key = make_key(url, f"fuzz-{request.param}-{tmp.name}", admin=True)
    svc = LiveService(url, tmp, WALLBUILDER_WORKERS="1").start()
    with svc.client(key) as c:  # a plan and a job, so that some generated ids may exist
        plan = c.post("/v1/plans", files={"file": ("a.json", SMALL_PLAN.read_bytes(), "application/json")}).json()
        c.post("/v1/jobs", json={"plan_id": plan["id"]})
    yield svc, key
    if request.param == "sqlite":
        svc.kill()  # its own database: no graceful stop needed (~5 s)
    else:
        svc.stop()  # the process's shared PostgreSQL database: leave no job behind half-handled


def test_openapi_fuzz_no_5xx_and_conformant(live):
    svc, key = live
    schema = schemathesis.openapi.from_url(f"{svc.base}/openapi.json")
    start = time.monotonic()
    tested, failures = [], []
    for result in schema.get_all_operations():
        op = result.ok()
        if op.path.endswith("/events"):
            continue  # a stream of a live job; covered by test_live / test_api

        for mode in (GenerationMode.POSITIVE, GenerationMode.NEGATIVE):

            @settings(max_examples=EXAMPLES_PER_OPERATION, deadline=None, database=None, derandomize=True,
                      phases=[Phase.explicit, Phase.generate], suppress_health_check=list(HealthCheck))
            @given(case=op.as_strategy(generation_mode=mode))
            def run(case):
                case.call_and_validate(base_url=svc.base, headers=auth(key), checks=CHECKS, timeout=20)

            try:
                run()
            except Unsatisfiable:  # nothing to negate (an operation without inputs)
                pass
            except Exception as exc:  # collect every operation's failure, report them together
                failures.append(f"{mode.value} {op.method.upper()} {op.path}: {str(exc)[:1500]}")
        tested.append(f"{op.method.upper()} {op.path}")
    print(f"schemathesis: {len(tested)} operations x {EXAMPLES_PER_OPERATION} examples, {time.monotonic() - start:.1f} s")
    assert len(tested) >= 20, tested  # every operation of the API but the event streams
    assert not failures, "\n\n".join(failures)
