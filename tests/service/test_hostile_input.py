"""Hostile input from a client with a valid key: every one is a 4xx naming what was wrong,
never a 500 (issue 19), on SQLite and PostgreSQL."""
from __future__ import annotations

import json

import pytest

from tests.service.conftest import SMALL_PLAN, auth
from tests.service.test_api import error_of, upload

PLAN_BYTES = SMALL_PLAN.read_bytes()
DEEP = 1000  # nesting levels of the hostile documents
BIG_INT = "9" * 5000


def deep_json(levels: int) -> str:
    return "[" * levels + "]" * levels


def post_json(api, path, text, key):
    return api.post(path, content=text.encode(), headers={**auth(key), "Content-Type": "application/json"})


# --- item 5: nesting depth and number size -------------------------------------------------------

@pytest.mark.parametrize("path", ["/v1/plans", "/v1/jobs"])
def test_deep_json_body_is_a_422(api, path):
    r = post_json(api, path, deep_json(DEEP), api.key_a)
    assert r.status_code == 422, r.text
    assert error_of(r)["code"] == "json_too_deep"
    # inside an otherwise valid request too
    doc = {"plan_id": "x", "kind": "simulate", "options": {"params": json.loads(deep_json(200))}}
    r = post_json(api, path, json.dumps(doc), api.key_a)
    assert r.status_code == 422 and error_of(r)["code"] == "json_too_deep", r.text


def test_deep_json_in_multipart_options_is_a_422(api):
    r = api.post("/v1/plans", files={"file": ("a.json", PLAN_BYTES, "application/json")},
                 data={"options": deep_json(DEEP)}, headers=auth(api.key_a))
    assert r.status_code == 422, r.text
    assert error_of(r) == {**error_of(r), "code": "json_too_deep", "path": "options"}


def test_deep_json_into_materials_is_a_422(api):
    r = api.put("/v1/materials/bricks/x", content=('{"a":' * DEEP + "1" + "}" * DEEP).encode(),
                headers={**auth(api.admin), "Content-Type": "application/json"})
    assert r.status_code == 422 and error_of(r)["code"] == "json_too_deep", r.text


@pytest.mark.parametrize("path", ["/v1/plans", "/v1/jobs"])
def test_huge_integer_is_a_422(api, path):
    body = '{"plan_id": "x", "units": "m", "options": {"seed": %s}}' % BIG_INT
    r = post_json(api, path, body, api.key_a)
    assert r.status_code == 422, r.text
    assert error_of(r)["code"] == "number_too_large"
    r = api.post("/v1/plans", files={"file": ("a.json", PLAN_BYTES, "application/json")},
                 data={"options": '{"thickness": %s}' % BIG_INT}, headers=auth(api.key_a))
    assert r.status_code == 422 and error_of(r)["code"] == "number_too_large", r.text


def test_nesting_depth_ignores_brackets_in_strings():
    from service.api.safejson import nesting_depth

    assert nesting_depth(b'{"a": "[[[[[[[[[[", "b": [1, [2]]}') == 3
    assert nesting_depth(b'"\\"[[["') == 0
    assert nesting_depth(deep_json(7).encode()) == 7
    assert nesting_depth(b"17") == 0


# --- item 4: what the database cannot store ----------------------------------------------------

@pytest.mark.parametrize("path", ["/v1/plans/%00", "/v1/jobs/%00", "/v1/jobs/%00/result", "/v1/jobs/%00/artifacts",
                                  "/v1/jobs?plan_id=%00", "/v1/materials/bricks/%00", "/v1/plans/a%00b"])
def test_nul_in_path_or_query_is_a_422(api, path):
    r = api.get(path, headers=auth(api.key_a))
    assert r.status_code == 422, r.text
    assert error_of(r)["path"].startswith(("path:", "query:")), r.text


def test_nul_in_json_names_the_field(api):
    r = api.post("/v1/jobs", json={"plan_id": "x\u0000"}, headers=auth(api.key_a))
    assert r.status_code == 422 and error_of(r)["path"] == "plan_id", r.text
    doc = json.loads(PLAN_BYTES)
    doc["name"] = "evil\u0000name"
    r = api.post("/v1/plans", json=doc, headers=auth(api.key_a))
    assert r.status_code == 422, r.text
    assert error_of(r) == {**error_of(r), "code": "nul_character", "path": "name"}
    doc = json.loads(PLAN_BYTES)
    doc["walls"][1]["openings"][0]["id"] = "w\u0000"
    r = api.post("/v1/plans", json=doc, headers=auth(api.key_a))
    assert r.status_code == 422 and error_of(r)["path"] == "walls[1].openings[0].id", r.text


def test_nul_in_multipart_options_names_the_field(api):
    r = api.post("/v1/plans", files={"file": ("a.json", PLAN_BYTES, "application/json")},
                 data={"options": '{"wall_layer": "a\\u0000"}'}, headers=auth(api.key_a))
    assert r.status_code == 422, r.text
    assert error_of(r)["path"] == "options.wall_layer"


def test_over_long_strings_are_422s_or_cut_to_fit(api):
    from service.api.uploads import MAX_FILENAME

    r = api.post("/v1/plans", files={"file": ("a" * 300 + ".json", PLAN_BYTES, "application/json")},
                 headers=auth(api.key_a))
    assert r.status_code == 201, r.text  # a file name is cut to fit, its suffix kept
    assert len(r.json()["filename"]) == MAX_FILENAME and r.json()["filename"].endswith(".json")
    r = api.put(f"/v1/materials/bricks/{'b' * 300}", json={"name": "x"}, headers=auth(api.admin))
    assert r.status_code == 422 and error_of(r)["path"] == "path:item_id", r.text
    for path in (f"/v1/materials/bricks/{'b' * 300}", f"/v1/plans/{'p' * 300}", f"/v1/jobs/{'j' * 300}",
                 f"/v1/jobs?plan_id={'p' * 300}"):
        r = api.get(path, headers=auth(api.key_a))
        assert r.status_code == 422 and error_of(r)["path"] in ("path:item_id", "path:plan_id", "path:job_id",
                                                                  "query:plan_id"), (path, r.text)


def test_material_text_fields_are_bounded_by_their_columns(api):
    brick = api.get("/v1/materials/bricks", headers=auth(api.key_a)).json()[0]
    r = api.put(f"/v1/materials/bricks/{brick['id']}", json={**brick, "name": "n" * 300}, headers=auth(api.admin))
    assert r.status_code == 422 and error_of(r)["path"] == "name", r.text
    r = api.put(f"/v1/materials/bricks/{brick['id']}", json={**brick, "name": "a\u0000"}, headers=auth(api.admin))
    assert r.status_code == 422 and error_of(r)["path"] == "name", r.text


@pytest.mark.parametrize("value", ["NaN", "Infinity", "-Infinity"])
def test_nan_in_simulate_options_is_a_422_naming_it(api, value):
    plan = upload(api, api.key_a)
    body = '{"plan_id": "%s", "kind": "simulate", "options": {"range_noise": %s}}' % (plan["id"], value)
    r = post_json(api, "/v1/jobs", body, api.key_a)
    assert r.status_code == 422, r.text
    assert error_of(r)["path"] == "options.range_noise"


# --- item 11: file names -----------------------------------------------------------------------

@pytest.mark.parametrize("given,stored", [("../../../../tmp/x.json", "x.json"), ("..\\..\\evil.json", "evil.json"),
                                          ("a:b|c.json", "a_b_c.json"),
                                          (".hidden.json", "hidden.json")])
def test_multipart_file_names_keep_a_safe_base_name(api, given, stored):
    r = api.post("/v1/plans", files={"file": (given, PLAN_BYTES, "application/json")}, headers=auth(api.key_a))
    assert r.status_code == 201, r.text
    assert r.json()["filename"] == stored


def test_crlf_in_a_raw_multipart_file_name_is_dropped(api):
    boundary = "xYzZY"
    body = (f"--{boundary}\r\nContent-Disposition: form-data; name=\"file\"; filename=\"a\rb\nc.json\"\r\n"
            f"Content-Type: application/json\r\n\r\n").encode() + PLAN_BYTES + f"\r\n--{boundary}--\r\n".encode()
    r = api.post("/v1/plans", content=body, headers={**auth(api.key_a),
                                                      "Content-Type": f"multipart/form-data; boundary={boundary}"})
    assert r.status_code in (201, 422), r.text
    if r.status_code == 201:
        assert not set(r.json()["filename"]) & set("\r\n")


def test_safe_filename_properties():
    from hypothesis import given as hgiven, settings, strategies as st

    from service.api.uploads import MAX_FILENAME, safe_filename

    @settings(max_examples=200, deadline=None)
    @hgiven(st.text(max_size=400))
    def check(name):
        out = safe_filename(name)
        assert len(out) <= MAX_FILENAME
        assert not set(out) & set("/\\\r\n\x00")
        assert not out.startswith(".")

    check()


# --- item 6: job options checked at POST, one strict model per kind -----------------------------

BAD_SIM_OPTIONS = [
    ({"max_bricks": -1}, "options.max_bricks"), ({"drive": "warp"}, "options.drive"),
    ({"series_decimate": 0}, "options.series_decimate"), ({"path_sample_ticks": 0}, "options.path_sample_ticks"),
    ({"params": {"evil": 1}}, "options.params.evil"), ({"seed": -5}, "options.seed"),
    ({"bricks_per_station": 0}, "options.bricks_per_station"), ({"seed": 2**80}, "options.seed"),
    ({"home": "x"}, "options.home"), ({"encoder_offsets": {"d3": 1e300}}, "options.encoder_offsets"),
    ({"trace": "yes"}, "options.trace"), ({"slip": 1e308}, "options.slip"), ({"seed": 1.5}, "options.seed"),
    ({"max_bricks": True}, "options.max_bricks"), ({"faults": ["warp:axis=d3"]}, "options.faults[0]"),
    ({"faults": [{"kind": "jam", "brick": -1}]}, "options.faults[0].brick"),
    ({"params": {"approach_height": 0.01, "settle_height": 0.05}}, "options.params.settle_height"),
    ({"render_size": [1, 1]}, "options.render_size"), ({"plots": 1}, "options.plots"),
]


@pytest.mark.parametrize("options,path", BAD_SIM_OPTIONS, ids=[p for _, p in BAD_SIM_OPTIONS])
def test_bad_simulate_options_are_422_at_post(api, options, path):
    plan = upload(api, api.key_a)
    r = api.post("/v1/jobs", json={"plan_id": plan["id"], "kind": "simulate", "options": options},
                 headers=auth(api.key_a))
    assert r.status_code == 422, r.text
    err = error_of(r)
    assert err["path"] == path and err["code"] in ("invalid_option", "unknown_option"), err
    assert api.get("/v1/jobs", headers=auth(api.key_a)).json()["total"] == 0  # no row was written


def test_plan_jobs_take_only_plots_and_site(api):
    plan = upload(api, api.key_a)
    r = api.post("/v1/jobs", json={"plan_id": plan["id"], "options": {"seed": 1}}, headers=auth(api.key_a))
    assert r.status_code == 422 and error_of(r) == {**error_of(r), "code": "unknown_option", "path": "options.seed"}
    r = api.post("/v1/jobs", json={"plan_id": plan["id"], "options": {"site": "no"}}, headers=auth(api.key_a))
    assert r.status_code == 422 and error_of(r)["path"] == "options.site"


def test_good_simulate_options_build_sim_options():
    from service.jobs.options import to_sim_options

    opts = to_sim_options({"drive": "keb", "seed": 7, "range_noise": 0.002, "faults": ["jam:axis=d3,brick=2,at=3"],
                           "params": {"transfer_speed": 0.5}, "render_every": 2, "max_bricks": 3}, plots=False)
    assert opts.seed == 7 and opts.drive == "keb" and opts.series is False
    assert opts.faults[0].axis == "d3" and opts.params == {"transfer_speed": 0.5}
    assert opts.render_every == 2 and len(opts.render_size) == 2


def test_nesting_depth_with_escapes_and_digit_runs():
    from service.api.safejson import MAX_INT_DIGITS, longest_digit_run, nesting_depth

    assert nesting_depth(b'{"a\\"[[": [[1]], "b": "\\\\"}') == 3
    assert nesting_depth(b'["[", "]]]]", [[[]]]]') == 4
    assert longest_digit_run(b'{"id": "%s"}' % (b"1" * 100)) == 0  # in a string: fine
    assert longest_digit_run(b'{"n": %s}' % (b"1" * (MAX_INT_DIGITS + 5))) == MAX_INT_DIGITS + 5


# --- item 7: the registered media types of each format -------------------------------------------

@pytest.mark.parametrize("name,ctype", [("angled.ifc", None), ("angled.ifc", "application/p21"),
                                        ("angled.ifc", "model/step"), ("angled.dxf", None),
                                        ("angled.dxf", "image/vnd.dxf")])
def test_registered_types_are_accepted(api, name, ctype):
    """``None``: the type Python clients send, from ``mimetypes`` (application/p21 for .ifc)."""
    import mimetypes

    from tests.service.conftest import DATA

    ctype = ctype or mimetypes.guess_type(name)[0]
    r = api.post("/v1/plans", files={"file": (name, (DATA / "cad" / name).read_bytes(), ctype)},
                 headers=auth(api.key_a))
    assert r.status_code == 201, r.text


# --- item 9: failed authentications are rate-limited per client address ---------------------------

def test_wrong_keys_are_rate_limited_per_address(db_url, settings_env):
    from fastapi.testclient import TestClient

    from service.app import create_app
    from tests.service.conftest import make_key

    burst = 5
    settings = settings_env(db_url, WALLBUILDER_RATE_LIMIT="0", WALLBUILDER_AUTH_FAIL_BURST=str(burst),
                            WALLBUILDER_AUTH_FAIL_RATE="0.01")
    good = make_key(db_url, "ratelimit")
    with TestClient(create_app(settings, start_engine=False), raise_server_exceptions=False) as c:
        lookups = []
        import service.api.deps as deps

        real = deps._lookup_key
        deps._lookup_key = lambda url, plain: lookups.append(plain) or real(url, plain)
        try:
            codes = [c.get("/v1/plans", headers=auth(f"wb_wrong{i}")).status_code for i in range(burst + 5)]
        finally:
            deps._lookup_key = real
        assert codes == [401] * burst + [429] * 5, codes
        assert len(lookups) == burst  # refused ones cost no database lookup
        r = c.get("/v1/plans", headers=auth("wb_wrong"))
        assert r.status_code == 429 and error_of(r)["code"] == "auth_rate_limited" and int(r.headers["retry-after"]) >= 1
        # a good key already known to this process still works from the same address? it was never
        # looked up here, so it waits too: the limit is on the address, before the lookup
        assert c.get("/v1/plans", headers=auth(good)).status_code == 429
    with TestClient(create_app(settings, start_engine=False), raise_server_exceptions=False) as c:
        assert c.get("/v1/plans", headers=auth(good)).status_code == 200  # another process: own table


# --- item 8: revoking keys -------------------------------------------------------------------------

def test_admin_revokes_a_key_and_it_stops_at_once(api):
    h = auth(api.admin)
    assert api.get("/v1/plans", headers=auth(api.key_a)).status_code == 200  # cached now
    keys = api.get("/v1/keys", headers=h).json()
    assert {k["admin"] for k in keys} == {True, False} and all(k["revoked_at"] is None for k in keys)
    target = next(k for k in keys if not k["admin"])
    assert api.key_a.startswith(target["prefix"])
    assert api.get("/v1/keys", headers=auth(api.key_a)).status_code == 403  # not an admin key
    r = api.post(f"/v1/keys/{target['id']}/revoke", headers=h)
    assert r.status_code == 200 and r.json()["revoked_at"] is not None, r.text
    r = api.get("/v1/plans", headers=auth(api.key_a))
    assert r.status_code == 401 and error_of(r)["code"] == "invalid_api_key"
    assert api.post(f"/v1/keys/{target['id']}/revoke", headers=h).status_code == 200  # again: no-op
    # another tenant's key is not this admin's to revoke (and is not told apart from no key)
    other = next(k for k in api.get("/v1/keys", headers=h).json() if k["admin"])
    assert api.post("/v1/keys/0123456789abcdef0123456789abcdef/revoke", headers=h).status_code == 404
    assert other["revoked_at"] is None


def test_cli_lists_and_revokes_keys(db_url, settings_env):
    from typer.testing import CliRunner

    from service import crud
    from service.cli import app
    from service.db import session_scope
    from tests.service.conftest import make_key

    settings_env(db_url)
    plain = make_key(db_url, "cli-revoke")
    runner = CliRunner()
    out = runner.invoke(app, ["keys", "list", "--tenant", "cli-revoke"])
    assert out.exit_code == 0 and plain[:10] in out.output, out.output
    out = runner.invoke(app, ["keys", "revoke", plain[:10]])
    assert out.exit_code == 0, out.output
    with session_scope(db_url) as s:
        assert crud.principal_for_key(s, plain) is None
    assert runner.invoke(app, ["keys", "revoke", "wb_nosuchk"]).exit_code == 2


# --- item 3: results streamed as stored, and by part -------------------------------------------

def test_result_is_streamed_as_stored_and_by_part(api):
    from service.jobs import run_job

    plan = upload(api, api.key_a)
    h = auth(api.key_a)
    job = api.post("/v1/jobs", json={"plan_id": plan["id"], "options": {"plots": False, "site": False}},
                   headers=h).json()
    assert run_job(job["id"], api.url_db) == "succeeded"
    whole = api.get(f"/v1/jobs/{job['id']}/result", headers=h)
    assert whole.status_code == 200 and whole.headers["content-type"].startswith("application/json")
    doc = whole.json()
    assert doc["kind"] == "plan" and doc["plan"]["schema"] == "wallbuilder/layout@1"
    assert api.get(f"/v1/jobs/{job['id']}/result?part=plan", headers=h).json() == doc["plan"]
    assert api.get(f"/v1/jobs/{job['id']}/result?part=kind", headers=h).json() == "plan"
    assert api.get(f"/v1/jobs/{job['id']}/result?part=simulation", headers=h).json() is None
    r = api.get(f"/v1/jobs/{job['id']}/result?part=evil", headers=h)
    assert r.status_code == 422 and error_of(r)["path"] == "query:part"
    assert api.get(f"/v1/jobs/{job['id']}/result", headers=auth(api.key_b)).status_code == 404


def test_a_tenant_may_have_only_so_many_active_jobs(db_url, settings_env):
    from fastapi.testclient import TestClient

    from service.app import create_app
    from tests.service.conftest import make_key

    settings = settings_env(db_url, WALLBUILDER_RATE_LIMIT="0", WALLBUILDER_TENANT_MAX_JOBS="2")
    key, other = make_key(db_url, "quota-a"), make_key(db_url, "quota-b")
    with TestClient(create_app(settings, start_engine=False), raise_server_exceptions=False) as c:
        plan = upload(c, key)
        codes = [c.post("/v1/jobs", json={"plan_id": plan["id"]}, headers=auth(key)).status_code for _ in range(3)]
        assert codes == [202, 202, 429]
        r = c.post("/v1/jobs", json={"plan_id": plan["id"]}, headers=auth(key))
        assert error_of(r)["code"] == "too_many_jobs" and "retry-after" in r.headers
        first = c.get("/v1/jobs", headers=auth(key)).json()["items"][0]
        c.post(f"/v1/jobs/{first['id']}/cancel", headers=auth(key))
        assert c.post("/v1/jobs", json={"plan_id": plan["id"]}, headers=auth(key)).status_code == 202
        plan_b = upload(c, other)  # other tenants are not affected
        assert c.post("/v1/jobs", json={"plan_id": plan_b["id"]}, headers=auth(other)).status_code == 202


def test_a_tenant_may_store_only_so_many_bytes(db_url, settings_env):
    from fastapi.testclient import TestClient

    from service import crud
    from service.app import create_app
    from service.db import session_scope
    from service.security import hash_key
    from tests.service.conftest import make_key

    size = len(json.dumps(json.loads(PLAN_BYTES), separators=(",", ":")))
    settings = settings_env(db_url, WALLBUILDER_RATE_LIMIT="0", WALLBUILDER_TENANT_MAX_BYTES=str(int(size * 2.5)))
    key = make_key(db_url, f"store-{hash_key(str(id(settings)))[:6]}")
    with TestClient(create_app(settings, start_engine=False), raise_server_exceptions=False) as c:
        first = upload(c, key)
        upload(c, key)
        r = c.post("/v1/plans", content=PLAN_BYTES, headers={**auth(key), "Content-Type": "application/json"})
        assert r.status_code == 409 and error_of(r)["code"] == "storage_quota_exceeded", r.text
        with session_scope(db_url) as s:
            tenant = crud.principal_for_key(s, key).tenant_id
            assert crud.stored_bytes(s, tenant) == 2 * size
        gone = c.delete(f"/v1/plans/{first['id']}", headers=auth(key))
        assert gone.status_code == 200 and gone.json()["outcome"] == "deleted", gone.text  # no jobs: deleted
        upload(c, key)  # room again


def test_bulk_allocation_restores_the_collector_across_nested_holders():
    import gc

    from service.ingest import bulk_allocation

    assert gc.isenabled()
    with bulk_allocation():
        with bulk_allocation():
            assert not gc.isenabled()
        assert not gc.isenabled()
    assert gc.isenabled()
    try:
        with bulk_allocation():
            raise ValueError("a failed validation")
    except ValueError:
        pass
    assert gc.isenabled()
