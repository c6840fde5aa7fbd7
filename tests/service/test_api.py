"""The HTTP contract of /v1 on both SQLite and PostgreSQL (in-process; jobs run with run_job)."""
from __future__ import annotations

import json

import pytest

from tests.service.conftest import SMALL_PLAN, auth

PLAN_BYTES = SMALL_PLAN.read_bytes()


def error_of(r) -> dict:
    body = r.json()
    assert set(body) == {"error"}, body
    assert set(body["error"]) == {"code", "message", "path"}, body
    return body["error"]


def upload(client, key, data=PLAN_BYTES) -> dict:
    r = client.post("/v1/plans", content=data, headers={**auth(key), "Content-Type": "application/json"})
    assert r.status_code == 201, r.text
    return r.json()


def test_health_needs_no_key(api):
    r = api.get("/v1/health")
    assert r.status_code == 200
    body = r.json()
    assert body["database"]["ok"] is True
    assert body["pipeline"]["plan_validation"] is True
    assert body["pipeline"]["compiled_servo_tick"] is True   # make test builds the C extensions


def test_plans_need_a_valid_key(api):
    r = api.get("/v1/plans")
    assert r.status_code == 401 and error_of(r)["code"] == "missing_api_key"
    assert r.headers["www-authenticate"] == "Bearer"
    r = api.get("/v1/plans", headers=auth("wb_not-a-key"))
    assert r.status_code == 401 and error_of(r)["code"] == "invalid_api_key"


def test_upload_json_body_and_multipart(api):
    plan = upload(api, api.key_a)
    assert plan["source_format"] == "json" and plan["summary"]["walls"] == 2
    r = api.post("/v1/plans", files={"file": ("angled.json", PLAN_BYTES, "application/json")}, headers=auth(api.key_a))
    assert r.status_code == 201, r.text
    assert r.headers["location"] == f"/v1/plans/{r.json()['id']}"
    got = api.get(f"/v1/plans/{plan['id']}", headers=auth(api.key_a)).json()
    assert got["document"] == json.loads(PLAN_BYTES)


def test_validation_error_names_the_json_path(api):
    doc = json.loads(PLAN_BYTES)
    doc["walls"][1]["openings"][0]["width"] = -5
    r = api.post("/v1/plans", json=doc, headers=auth(api.key_a))
    assert r.status_code == 422
    assert error_of(r)["path"] == "walls[1].openings[0].width"


def test_unknown_brick_is_a_422_with_did_you_mean(api):
    doc = json.loads(PLAN_BYTES)
    doc["defaults"]["brick"] = doc["defaults"]["brick"] + "x"
    r = api.post("/v1/plans", json=doc, headers=auth(api.key_a))
    assert r.status_code == 422, r.text
    assert "did you mean" in error_of(r)["message"]


def test_malformed_json(api):
    r = api.post("/v1/plans", content=b'{"walls": [', headers={**auth(api.key_a), "Content-Type": "application/json"})
    assert r.status_code == 422 and error_of(r)["code"] == "malformed_json"
    r = api.post("/v1/jobs", content=b"{nope", headers={**auth(api.key_a), "Content-Type": "application/json"})
    assert r.status_code == 422 and error_of(r)["code"] == "malformed_json"


@pytest.mark.parametrize("ctype", ["text/csv", "application/xml", "image/png"])
def test_wrong_request_content_type(api, ctype):
    r = api.post("/v1/plans", content=PLAN_BYTES, headers={**auth(api.key_a), "Content-Type": ctype})
    assert r.status_code == 415 and error_of(r)["code"] == "unsupported_media_type"


def test_wrong_file_types(api):
    h = auth(api.key_a)
    r = api.post("/v1/plans", files={"file": ("plan.json", PLAN_BYTES, "image/png")}, headers=h)
    assert r.status_code == 415 and error_of(r)["code"] == "content_type_mismatch"
    r = api.post("/v1/plans", files={"file": ("plan.ifc", PLAN_BYTES, "application/octet-stream")}, headers=h)
    assert r.status_code == 415 and error_of(r)["code"] == "content_mismatch"
    r = api.post("/v1/plans", files={"file": ("plan.exe", b"MZ..", "application/octet-stream")}, headers=h)
    assert r.status_code == 415 and error_of(r)["code"] == "unsupported_format"
    r = api.post("/v1/plans", files={"other": ("plan.json", PLAN_BYTES, "application/json")}, headers=h)
    assert r.status_code == 422 and error_of(r)["path"] == "file"


def test_upload_over_the_limit_is_413_while_reading(api):
    limit = api.app_.state.settings.upload_limit_bytes
    h = {**auth(api.key_a), "Content-Type": "application/json"}
    r = api.post("/v1/plans", content=b" " * (limit + 1), headers=h)  # declared length
    assert r.status_code == 413 and error_of(r)["code"] == "payload_too_large"
    sent = {"n": 0}

    def chunks():  # no Content-Length: the limit must be enforced as the bytes arrive
        for _ in range(limit // (1 << 20) + 2):
            sent["n"] += 1 << 20
            yield b" " * (1 << 20)

    r = api.post("/v1/plans", content=chunks(), headers=h)
    assert r.status_code == 413
    r = api.post("/v1/plans", files={"file": ("big.json", b" " * (limit + 10), "application/json")},
                 headers=auth(api.key_a))
    assert r.status_code == 413


def test_pagination(api):
    ids = [upload(api, api.key_a)["id"] for _ in range(5)]
    page = api.get("/v1/plans?limit=2", headers=auth(api.key_a)).json()
    assert page["total"] == 5 and len(page["items"]) == 2 and page["next"]
    seen = []
    url = "/v1/plans?limit=2"
    while url:
        page = api.get(url, headers=auth(api.key_a)).json()
        seen += [p["id"] for p in page["items"]]
        url = page["next"]
    assert sorted(seen) == sorted(ids)
    r = api.get("/v1/plans?limit=0", headers=auth(api.key_a))
    assert r.status_code == 422 and error_of(r)["path"] == "query:limit"


def test_tenant_isolation(api):
    a, b = api.key_a, api.key_b
    plan = upload(api, a)
    job = api.post("/v1/jobs", json={"plan_id": plan["id"]}, headers=auth(a)).json()
    for url in (f"/v1/plans/{plan['id']}", f"/v1/jobs/{job['id']}", f"/v1/jobs/{job['id']}/result",
                f"/v1/jobs/{job['id']}/artifacts", f"/v1/jobs/{job['id']}/events",
                f"/v1/jobs/{job['id']}/artifacts/report.json"):
        r = api.get(url, headers=auth(b))
        assert r.status_code == 404, (url, r.status_code)
    assert api.delete(f"/v1/plans/{plan['id']}", headers=auth(b)).status_code == 404
    assert api.post(f"/v1/jobs/{job['id']}/cancel", headers=auth(b)).status_code == 404
    r = api.post("/v1/jobs", json={"plan_id": plan["id"]}, headers=auth(b))
    assert r.status_code == 404
    assert api.get("/v1/plans", headers=auth(b)).json()["total"] == 0
    assert api.get("/v1/jobs", headers=auth(b)).json()["total"] == 0


def test_idempotency_key(api):
    plan = upload(api, api.key_a)
    h = {**auth(api.key_a), "Idempotency-Key": "build-1"}
    r1 = api.post("/v1/jobs", json={"plan_id": plan["id"], "kind": "plan"}, headers=h)
    r2 = api.post("/v1/jobs", json={"plan_id": plan["id"], "kind": "plan"}, headers=h)
    assert r1.status_code == r2.status_code == 202
    assert r1.json()["id"] == r2.json()["id"]
    assert r1.headers["location"] == f"/v1/jobs/{r1.json()['id']}"
    r3 = api.post("/v1/jobs", json={"plan_id": plan["id"], "kind": "simulate"}, headers=h)
    assert r3.status_code == 422 and error_of(r3)["code"] == "idempotency_key_reused"
    # the same key is independent per tenant
    plan_b = upload(api, api.key_b)
    rb = api.post("/v1/jobs", json={"plan_id": plan_b["id"]}, headers={**auth(api.key_b), "Idempotency-Key": "build-1"})
    assert rb.status_code == 202 and rb.json()["id"] != r1.json()["id"]
    assert api.app_.state.engine.submitted.count(r1.json()["id"]) == 1


def test_job_fields_filters_cancel_and_result_409(api):
    plan = upload(api, api.key_a)
    h = auth(api.key_a)
    job = api.post("/v1/jobs", json={"plan_id": plan["id"]}, headers=h).json()
    assert {"id", "plan_id", "kind", "state", "stage", "progress", "created_at", "started_at", "finished_at",
            "error", "links"} <= set(job)
    assert job["state"] == "queued" and job["progress"] == 0
    r = api.get(f"/v1/jobs/{job['id']}/result", headers=h)
    assert r.status_code == 409 and error_of(r)["code"] == "result_not_ready"
    assert api.delete(f"/v1/plans/{plan['id']}", headers=h).status_code == 409
    assert api.get(f"/v1/jobs?state=queued&plan_id={plan['id']}", headers=h).json()["total"] == 1
    assert api.get(f"/v1/jobs?state=running&plan_id={plan['id']}", headers=h).json()["total"] == 0
    assert api.get("/v1/jobs?state=bogus", headers=h).status_code == 422
    c = api.post(f"/v1/jobs/{job['id']}/cancel", headers=h)
    assert c.status_code == 200 and c.json()["state"] == "cancelled"
    assert api.post(f"/v1/jobs/{job['id']}/cancel", headers=h).status_code == 409
    assert api.get(f"/v1/jobs/{job['id']}/result", headers=h).status_code == 409
    events = api.get(f"/v1/jobs/{job['id']}/events", headers=h)
    assert events.headers["content-type"].startswith("text/event-stream")
    assert "event: job" in events.text and "event: end" in events.text
    # a plan with a (finished) job is archived, not erased: the job stays readable (issue 16)
    r = api.delete(f"/v1/plans/{plan['id']}", headers=h)
    assert r.status_code == 200 and r.json() == {"id": plan["id"], "outcome": "archived", "jobs": 1,
                                                 "results": 0, "artifacts": 0}
    assert api.get(f"/v1/jobs/{job['id']}", headers=h).status_code == 200
    assert api.get(f"/v1/plans/{plan['id']}", headers=h).json()["archived_at"] is not None
    assert plan["id"] not in {p["id"] for p in api.get("/v1/plans", headers=h).json()["items"]}
    assert plan["id"] in {p["id"] for p in api.get("/v1/plans?archived=true", headers=h).json()["items"]}
    r = api.post("/v1/jobs", json={"plan_id": plan["id"]}, headers=h)
    assert r.status_code == 409 and error_of(r)["code"] == "plan_archived"
    # a plan without jobs is deleted
    bare = upload(api, api.key_a)
    r = api.delete(f"/v1/plans/{bare['id']}", headers=h)
    assert r.status_code == 200 and r.json()["outcome"] == "deleted"
    assert api.get(f"/v1/plans/{bare['id']}", headers=h).status_code == 404


def test_unknown_ids_are_404(api):
    h = auth(api.key_a)
    for method, url in (("GET", "/v1/plans/nope"), ("DELETE", "/v1/plans/nope"), ("GET", "/v1/jobs/nope"),
                        ("POST", "/v1/jobs/nope/cancel"), ("GET", "/v1/jobs/nope/result"),
                        ("GET", "/v1/jobs/nope/artifacts"), ("GET", "/v1/materials/bricks/nope"),
                        ("GET", "/v1/nothing-here")):
        r = api.request(method, url, headers=h)
        assert r.status_code == 404, url
        error_of(r)


def test_materials_read_and_admin_writes(api):
    h, admin = auth(api.key_a), auth(api.admin)
    bricks = api.get("/v1/materials/bricks", headers=h).json()
    assert bricks and all("length" in b for b in bricks)
    one = dict(bricks[0])
    one_id = one.pop("id")
    assert api.get(f"/v1/materials/bricks/{one_id}", headers=h).json()["length"] == one["length"]
    new = {**one, "name": "test brick", "length": 0.3}
    r = api.put("/v1/materials/bricks/test-brick-1", json=new, headers=h)
    assert r.status_code == 403 and error_of(r)["code"] == "admin_required"
    r = api.put("/v1/materials/bricks/test-brick-1", json=new, headers=admin)
    assert r.status_code == 200, r.text
    assert api.get("/v1/materials/bricks/test-brick-1", headers=h).json()["length"] == 0.3
    r = api.put("/v1/materials/bricks/test-brick-1", json={**new, "length": "long"}, headers=admin)
    assert r.status_code == 422 and error_of(r)["path"] == "length"
    r = api.put("/v1/materials/bricks/test-brick-1", json={**new, "colour": "red"}, headers=admin)
    assert r.status_code == 422
    assert api.delete("/v1/materials/bricks/test-brick-1", headers=h).status_code == 403
    assert api.delete("/v1/materials/bricks/test-brick-1", headers=admin).status_code == 204
    assert api.get("/v1/materials/bricks/test-brick-1", headers=h).status_code == 404
    assert api.get("/v1/materials/gravel", headers=h).status_code == 422


def test_rate_limit_429(db_url, settings_env):
    from fastapi.testclient import TestClient

    from service.app import create_app
    from tests.service.conftest import make_key

    settings = settings_env(db_url, WALLBUILDER_RATE_LIMIT="1", WALLBUILDER_RATE_BURST="5")
    key = make_key(db_url, "ratelimited")
    with TestClient(create_app(settings, start_engine=False)) as c:
        codes = [c.get("/v1/plans", headers=auth(key)).status_code for _ in range(8)]
    assert codes[:5] == [200] * 5 and 429 in codes[5:]
    with TestClient(create_app(settings, start_engine=False)) as c:
        for _ in range(6):
            r = c.get("/v1/plans", headers=auth(key))
        assert r.status_code == 429 and int(r.headers["retry-after"]) >= 1
        assert r.json()["error"]["code"] == "rate_limited"


def test_a_bug_is_a_clean_500(api, monkeypatch):
    from service import crud

    def broken(*a, **k):
        raise RuntimeError("secret internal detail")

    monkeypatch.setattr(crud, "list_plans", broken)
    r = api.get("/v1/plans", headers=auth(api.key_a))
    assert r.status_code == 500
    err = error_of(r)
    assert err["code"] == "internal_error"
    assert "secret" not in r.text and "Traceback" not in r.text


def test_job_options_are_checked(api):
    plan = upload(api, api.key_a)
    h = auth(api.key_a)
    r = api.post("/v1/jobs", json={"plan_id": plan["id"], "options": {"colour": "red"}}, headers=h)
    assert r.status_code == 422 and error_of(r)["path"] == "options.colour"
    r = api.post("/v1/jobs", json={"plan_id": plan["id"], "options": {"plots": "yes"}}, headers=h)
    assert r.status_code == 422 and error_of(r)["path"] == "options.plots"
    assert api.post("/v1/jobs", json={"plan_id": plan["id"], "options": {"plots": False}}, headers=h).status_code == 202
