"""Clients generated from the live ``/openapi.json`` build and work.

The Python client (``openapi-python-client``) is generated into a temporary folder, every
module is imported, and a whole plan job is driven through it: upload, job, polling, result,
artifacts. The TypeScript types (``openapi-typescript``, checked with ``tsc --strict``) are
generated and compiled. Each generator is looked up on PATH (or in ``$OPENAPI_PYTHON_CLIENT``,
``$OPENAPI_TYPESCRIPT``, ``$TSC``); without it the test is skipped with the reason.
"""
from __future__ import annotations

import importlib
import os
import pkgutil
import shutil
import subprocess
import sys
import time
from pathlib import Path

import httpx
import pytest

from tests.service.conftest import ROOM, LiveService, make_key, prepare_database

GEN_TIMEOUT = 180  # [s] a generator run (the machine is shared)
JOB_TIMEOUT = 120  # [s] the room's plan job


def _tool(env: str, name: str) -> str | None:
    return os.environ.get(env) or shutil.which(name)


def _missing(what: str) -> None:
    """Skip without the generator; fail under CI (.ci/run installs them, `make generators`)."""
    msg = f"{what} is not installed (`make generators`, then put it on PATH or in its variable)"
    if os.environ.get("WALLBUILDER_REQUIRE_SERVICES") == "1":
        pytest.fail(msg + " (WALLBUILDER_REQUIRE_SERVICES=1: .ci/run should have installed it)", pytrace=False)
    pytest.skip(msg)


@pytest.fixture(scope="module")
def live(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("genclient")
    url = prepare_database(f"sqlite:///{tmp / 'live.db'}")
    svc = LiveService(url, tmp).start()
    svc.key = make_key(url, "genclient")
    svc.spec_path = tmp / "openapi.json"
    svc.spec_path.write_bytes(httpx.get(svc.base + "/openapi.json", timeout=30).content)
    try:
        yield svc
    finally:
        svc.kill()  # its own sqlite database: nothing to shut down gracefully


def test_operation_ids_are_resource_action(live):
    import json

    spec = json.loads(live.spec_path.read_text())
    ids = [op["operationId"] for ops in spec["paths"].values() for op in ops.values()]
    assert len(ids) == len(set(ids))
    for op_id in ids:
        resource, _, action = op_id.partition("-")
        assert resource in {"plans", "jobs", "materials", "keys", "health", "robot"} and action and "v1" not in action, op_id
    for ops in spec["paths"].values():  # one request content type per operation (generators need it)
        for op in ops.values():
            assert len(op.get("requestBody", {}).get("content", {})) <= 1, op["operationId"]


def test_python_client_generates_imports_and_runs_a_plan_job(live, tmp_path, monkeypatch):
    gen = _tool("OPENAPI_PYTHON_CLIENT", "openapi-python-client")
    if gen is None:
        _missing("openapi-python-client")
    out = tmp_path / "wbclient"
    env = {**os.environ, "PATH": f"{Path(gen).parent}{os.pathsep}{os.environ.get('PATH', '')}"}
    proc = subprocess.run([gen, "generate", "--path", str(live.spec_path), "--output-path", str(out), "--meta", "none"],
                          capture_output=True, text=True, timeout=GEN_TIMEOUT, env=env)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    monkeypatch.syspath_prepend(str(tmp_path))
    import wbclient.api

    for mod in pkgutil.walk_packages(wbclient.api.__path__, "wbclient.api."):
        importlib.import_module(mod.name)  # every generated module imports
    from wbclient import AuthenticatedClient
    from wbclient.api.jobs import (jobs_create_job, jobs_get_artifact, jobs_get_job, jobs_job_result,
                                   jobs_list_artifacts)
    from wbclient.api.plans import plans_get_plan, plans_upload_plan
    from wbclient.models import JobCreate, PlanOut, PlansUploadPlanBody
    from wbclient.types import File

    client = AuthenticatedClient(base_url=live.base, token=live.key, timeout=httpx.Timeout(60))
    with client as c:
        body = PlansUploadPlanBody(file=File(payload=ROOM.open("rb"), file_name="room.json",
                                             mime_type="application/json"))
        plan = plans_upload_plan.sync(client=c, body=body)
        assert isinstance(plan, PlanOut), plan
        assert plans_get_plan.sync(plan_id=plan.id, client=c).id == plan.id
        job = jobs_create_job.sync(client=c, body=JobCreate.from_dict({"plan_id": plan.id, "kind": "plan",
                                                                         "options": {"plots": False}}))
        assert job.state.value in ("queued", "running"), job
        deadline = time.monotonic() + JOB_TIMEOUT
        while job.state.value in ("queued", "running") and time.monotonic() < deadline:
            time.sleep(0.2)
            job = jobs_get_job.sync(job_id=job.id, client=c)
        assert job.state.value == "succeeded", (job, live.proc.tail())
        result = jobs_job_result.sync(job_id=job.id, client=c)
        bricks = result.plan["bricks"]
        assert result.kind.value == "plan" and len(bricks) > 0
        arts = jobs_list_artifacts.sync(job_id=job.id, client=c)
        names = {a.name for a in arts}
        assert "bricks.csv" in names, names
        raw = jobs_get_artifact.sync_detailed(job_id=job.id, name="bricks.csv", client=c)
        assert raw.status_code == 200
        assert len(raw.content.decode().strip().splitlines()) - 1 == len(bricks)
    for name in list(sys.modules):
        if name == "wbclient" or name.startswith("wbclient."):
            del sys.modules[name]


def test_typescript_types_generate_and_compile(live, tmp_path):
    ots, tsc = _tool("OPENAPI_TYPESCRIPT", "openapi-typescript"), _tool("TSC", "tsc")
    if ots is None or tsc is None:
        _missing("openapi-typescript or tsc")
    types = tmp_path / "wallbuilder.d.ts"
    proc = subprocess.run([ots, str(live.spec_path), "-o", str(types)], capture_output=True, text=True,
                          timeout=GEN_TIMEOUT)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    use = tmp_path / "use.ts"
    use.write_text(
        'import type { paths, operations } from "./wallbuilder";\n'
        'type Upload = operations["plans-upload_plan"]["requestBody"]["content"]["multipart/form-data"];\n'
        'const u: Upload = { file: "x" };\n'
        'type Job = paths["/v1/jobs/{job_id}"]["get"]["responses"][200]["content"]["application/json"];\n'
        'export const state = (j: Job): string => j.state;\n'
        'export { u };\n')
    proc = subprocess.run([tsc, "--noEmit", "--strict", "--skipLibCheck", "false", str(types), str(use)],
                          capture_output=True, text=True, timeout=GEN_TIMEOUT)
    assert proc.returncode == 0, proc.stdout + proc.stderr
