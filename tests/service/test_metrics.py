"""``GET /metrics``: Prometheus text with requests by route template and status, jobs by kind
and state, job durations, queue depth and workers per engine; aggregated over tenants (no
tenant, plan or job id in it); behind a bearer token when WALLBUILDER_METRICS_TOKEN is set."""
from __future__ import annotations

from prometheus_client.parser import text_string_to_metric_families

from tests.service.conftest import SMALL_PLAN, auth


def _scrape(api, **headers) -> tuple[str, dict]:
    r = api.get("/metrics", headers=headers)
    assert r.status_code == 200, r.text
    assert r.headers["content-type"].startswith("text/plain")
    samples = {}
    for fam in text_string_to_metric_families(r.text):
        for s in fam.samples:
            samples[(s.name, tuple(sorted(s.labels.items())))] = s.value
    return r.text, samples


def _value(samples, name, **labels) -> float:
    return samples.get((name, tuple(sorted(labels.items()))), 0.0)


def _upload(api, key) -> str:
    r = api.post("/v1/plans", files={"file": ("a.json", SMALL_PLAN.read_bytes(), "application/json")},
                 headers=auth(key))
    assert r.status_code == 201, r.text
    return r.json()["id"]


def test_requests_are_counted_by_route_template_and_status(api):
    h = auth(api.key_a)
    _, before = _scrape(api)
    api.get("/v1/jobs/no-such-job", headers=h)
    api.get("/v1/jobs/no-such-job", headers=h)
    api.get("/v1/health")
    api.get("/v1/definitely/not/a/route")
    api.request("BREW", "/v1/health")  # a client's own method name is not a label value
    text, after = _scrape(api)
    key = dict(method="GET", route="/v1/jobs/{job_id}", status="404")
    assert _value(after, "wallbuilder_http_requests_total", **key) - _value(before, "wallbuilder_http_requests_total",
                                                                            **key) == 2
    assert _value(after, "wallbuilder_http_requests_total", method="GET", route="unmatched", status="404") >= 1
    assert _value(after, "wallbuilder_http_request_duration_seconds_count", method="GET",
                  route="/v1/health") >= 1
    assert "no-such-job" not in text and "definitely" not in text and "BREW" not in text
    assert _value(after, "wallbuilder_http_requests_total", method="other", route="/v1/health", status="405") >= 1


def test_jobs_by_kind_and_state_and_queue_depth_without_tenant_data(api):
    ids = []
    for key in (api.key_a, api.key_b):
        plan_id = _upload(api, key)
        r = api.post("/v1/jobs", json={"plan_id": plan_id, "options": {"plots": False, "site": False}},
                     headers=auth(key))
        assert r.status_code == 202, r.text
        ids += [plan_id, r.json()["id"]]
    text, samples = _scrape(api)
    assert _value(samples, "wallbuilder_jobs", kind="plan", state="queued") >= 2
    assert _value(samples, "wallbuilder_job_queue_depth", engine="local") >= 2
    for secret in ids + [api.key_a, api.key_b, "alpha-", "beta-"]:
        assert secret not in text


def test_finished_jobs_feed_the_duration_histogram(api):
    from service.jobs import run_job

    h = auth(api.key_a)
    plan_id = _upload(api, api.key_a)
    job = api.post("/v1/jobs", json={"plan_id": plan_id, "options": {"plots": False, "site": False}}, headers=h).json()
    _, before = _scrape(api)
    assert run_job(job["id"], api.url_db) == "succeeded"
    _, after = _scrape(api)
    name = "wallbuilder_job_duration_seconds_count"
    assert _value(after, name, kind="plan", state="succeeded") - _value(before, name, kind="plan",
                                                                        state="succeeded") == 1
    assert _value(after, "wallbuilder_job_duration_seconds_sum", kind="plan", state="succeeded") > 0
    inf = _value(after, "wallbuilder_job_duration_seconds_bucket", kind="plan", state="succeeded", le="+Inf")
    assert inf == _value(after, name, kind="plan", state="succeeded")
    _, again = _scrape(api)  # a job is observed once, not at every scrape
    assert _value(again, name, kind="plan", state="succeeded") == _value(after, name, kind="plan", state="succeeded")


def test_worker_counts_of_a_local_pool(api):
    class Pool:
        name = "local"
        workers = 3

        def running_jobs(self):
            return {"j1"}

    api.app_.state.engine = Pool()
    _, samples = _scrape(api)
    assert _value(samples, "wallbuilder_workers", engine="local", state="busy") == 1
    assert _value(samples, "wallbuilder_workers", engine="local", state="idle") == 2


def test_token_guards_the_scrape_when_set(api, monkeypatch):
    monkeypatch.setenv("WALLBUILDER_METRICS_TOKEN", "s3cret-scrape")
    assert api.get("/metrics").status_code == 401
    assert api.get("/metrics", headers={"Authorization": "Bearer wrong"}).status_code == 401
    assert api.get("/metrics", headers=auth(api.key_a)).status_code == 401  # an API key is not the token
    r = api.get("/metrics", headers={"Authorization": "Bearer s3cret-scrape"})
    assert r.status_code == 200 and "wallbuilder_jobs" in r.text


def test_metrics_is_not_in_the_openapi_document(api):
    assert "/metrics" not in api.get("/openapi.json").json()["paths"]
