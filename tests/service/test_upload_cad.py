"""Issue 14 through the service: an uploaded two-storey IFC is laid by a plan job, both
storeys in one plan, bottom up, each wall with its storey (the job runs kbts.pipeline.run_plan,
as the CLI does); the CAD importers choose masonry from the service's own catalogue, so a unit
an admin added is used."""
from __future__ import annotations

import pytest

from tests.service.conftest import auth


@pytest.mark.parametrize("db_url", ["sqlite"], indirect=True)
def test_two_storey_upload_gives_a_layout(api) -> None:
    from service.jobs import run_job
    from tests.kbts.test_import_storeys import two_storey_ifc

    h = auth(api.key_a)
    r = api.post("/v1/plans", files={"file": ("two.ifc", two_storey_ifc(), "application/octet-stream")}, headers=h)
    assert r.status_code == 201, r.text
    job = api.post("/v1/jobs", json={"plan_id": r.json()["id"], "kind": "plan"}, headers=h).json()
    assert run_job(job["id"], api.url_db) == "succeeded", api.get(f"/v1/jobs/{job['id']}", headers=h).json()
    doc = api.get(f"/v1/jobs/{job['id']}/result", headers=h).json()["plan"]
    assert [(s["name"], len(s["walls"])) for s in doc["storeys"]] == [("EG", 2), ("OG", 2)]
    assert {w["storey"] for w in doc["walls"]} == {"EG", "OG"}
    storey_of = {w["id"]: w["storey"] for w in doc["walls"]}
    seq = {st: [b["seq"] for b in doc["bricks"] if storey_of[b["wall"]] == st] for st in ("EG", "OG")}
    assert seq["EG"] and seq["OG"] and max(seq["EG"]) < min(seq["OG"])
    assert "program" in doc  # the site and the robot program too


@pytest.mark.parametrize("db_url", ["sqlite"], indirect=True)
def test_a_unit_an_admin_added_is_chosen_for_an_uploaded_model(api) -> None:
    from tests.kbts.ifc_models import Model

    h, admin = auth(api.key_a), auth(api.admin)
    m = Model()
    m.wall("W150", (0, 0), (3, 0), 1.0, [("Brick", 0.150)])  # no seed unit lays a 150 mm clay leaf
    data = m.bytes()
    r = api.post("/v1/plans", files={"file": ("w.ifc", data, "application/octet-stream")}, headers=h)
    assert r.status_code == 422 and "no masonry to lay" in r.json()["error"]["message"], r.text
    brick = {"name": "Clay brick 300 x 150 x 65 mm", "length": 0.300, "width": 0.150, "height": 0.065, "mass": 5.0,
             "tolerance": 0.002, "min_cut_fraction": 0.25, "source": "test: added by an admin"}
    assert api.put("/v1/materials/bricks/test-clay-300x150x65", json=brick, headers=admin).status_code == 200
    try:
        r = api.post("/v1/plans", files={"file": ("w.ifc", data, "application/octet-stream")}, headers=h)
        assert r.status_code == 201, r.text
        doc = api.get(f"/v1/plans/{r.json()['id']}", headers=h).json()["document"]
        assert [w["brick"] for w in doc["walls"]] == ["test-clay-300x150x65"]
        assert abs(doc["walls"][0]["thickness"] - 0.150) < 1e-9
    finally:
        assert api.delete("/v1/materials/bricks/test-clay-300x150x65", headers=admin).status_code == 204
