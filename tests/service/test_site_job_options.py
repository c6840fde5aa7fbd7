"""The site planner's options in the plan job's strict options model (issue 19; kbts.site_options):
checked at POST with 422 naming the field, shared by the batch site files, and reaching the
site planner of a running job."""
from __future__ import annotations

import pytest

from tests.service.conftest import SMALL_PLAN, auth


@pytest.mark.parametrize("site, path", [
    ({"hours_per_day": 30}, "options.site.hours_per_day"),
    ({"hours_per_day": "8"}, "options.site.hours_per_day"),  # strict: no string to number
    ({"days_per_week": 8}, "options.site.days_per_week"),
    ({"days_per_week": 5.5}, "options.site.days_per_week"),
    ({"reflectors": "maybe"}, "options.site.reflectors"),
    ({"collisions": "ignore"}, "options.site.collisions"),
    ({"memory_limit": 10}, "options.site.memory_limit"),
    ({"placement_tolerance": float("nan")}, "options.site.placement_tolerance"),
    ({"share_arm": 0.5}, "options.site.share_arm"),  # the shares no longer sum to 1
    ({"warp": 1}, "options.site.warp"),
    ("yes", "options.site"),
    ([], "options.site"),
])
def test_bad_site_options_are_refused_naming_the_field(site, path):
    from service.errors import InvalidRequest
    from service.jobs.options import check_job_options

    for kind in ("plan", "simulate"):
        with pytest.raises(InvalidRequest) as e:
            check_job_options(kind, {"site": site})
        assert e.value.path == path, (e.value.path, e.value.message)
        assert e.value.code in ("invalid_option", "unknown_option")


def test_site_options_become_the_planners_options():
    from kbts.site_options import SiteOptions
    from service.jobs.options import check_job_options, site_options

    opts = check_job_options("plan", {"site": {"reflectors": "auto", "hours_per_day": 6, "days_per_week": 4,
                                               "share_arm": 0.1, "share_grip": 0.3}})
    got = site_options(opts)
    assert got == SiteOptions(reflectors="auto", hours_per_day=6.0, days_per_week=4, share_arm=0.1, share_grip=0.3)
    assert site_options(check_job_options("plan", {"site": True})) is None
    assert site_options(check_job_options("plan", {})) is None
    assert site_options(check_job_options("plan", {"site": {}})) == SiteOptions()


def test_api_refuses_bad_site_options_with_422(api):
    h = auth(api.key_a)
    plan = api.post("/v1/plans", content=SMALL_PLAN.read_bytes(), headers={**h, "Content-Type": "application/json"}).json()
    r = api.post("/v1/jobs", json={"plan_id": plan["id"], "kind": "plan", "options": {"site": {"days_per_week": 9}}},
                 headers=h)
    assert r.status_code == 422, r.text
    assert r.json()["error"]["path"] == "options.site.days_per_week"


def test_a_plan_job_plans_the_site_with_its_options(api, monkeypatch):
    """The work calendar given in the job's options is the one the site planner used."""
    import kbts.site
    from service.jobs import run_job

    seen = []
    plan_site_work = kbts.site.plan_site_work

    def recording(*a, **kw):
        seen.append(kw.get("options"))
        return plan_site_work(*a, **kw)

    monkeypatch.setattr(kbts.site, "plan_site_work", recording)
    h = auth(api.key_a)
    plan = api.post("/v1/plans", content=SMALL_PLAN.read_bytes(), headers={**h, "Content-Type": "application/json"}).json()
    job = api.post("/v1/jobs", json={"plan_id": plan["id"], "kind": "plan", "options": {
        "plots": False, "site": {"hours_per_day": 3.5, "days_per_week": 2, "collisions": "off"}}}, headers=h).json()
    assert run_job(job["id"], api.url_db) == "succeeded"
    assert len(seen) == 1 and seen[0].hours_per_day == 3.5 and seen[0].collisions == "off"
    doc = api.get(f"/v1/jobs/{job['id']}/result?part=plan", headers=h).json()
    schedule = doc["site_summary"]["schedule"]
    assert (schedule["hours_per_day"], schedule["days_per_week"]) == (3.5, 2)
    assert doc["site_summary"]["arm_collision"]["samples_checked"] == 0  # the check was off


def test_batch_site_files_take_the_same_site_options():
    from types import SimpleNamespace

    from pydantic import ValidationError

    from service.batch.runner import job_request
    from service.batch.site import RunOptions

    kind, options = job_request(SimpleNamespace(options=RunOptions(simulate=False, site={"days_per_week": 6})))
    assert (kind, options) == ("plan", {"site": {"days_per_week": 6}})
    kind, options = job_request(SimpleNamespace(options=RunOptions(site={"reflectors": "given"})))
    assert kind == "simulate" and options["site"] == {"reflectors": "given"}
    with pytest.raises(ValidationError) as e:
        RunOptions(site={"days_per_week": 0})
    assert "options.site.days_per_week" in str(e.value)


def test_cli_simulate_takes_site_options(monkeypatch, tmp_path):
    """``wallbuilder simulate --site-option NAME=VALUE``: the same model, errors naming the flag."""
    from typer.testing import CliRunner

    import kbts.site
    from service.cli import app
    from tests.service.conftest import DATA

    plan = str(DATA / "walls" / "garden-wall.json")
    r = CliRunner().invoke(app, ["simulate", plan, "--site-option", "days_per_week=9", "-q"])
    assert r.exit_code == 2 and "--site-option.days_per_week" in r.output, r.output
    r = CliRunner().invoke(app, ["simulate", plan, "--site-option", "hours", "-q"])
    assert r.exit_code == 2 and "NAME=VALUE" in r.output, r.output
    seen = []
    plan_site_work = kbts.site.plan_site_work

    def recording(*a, **kw):
        seen.append(kw.get("options"))
        return plan_site_work(*a, **kw)

    monkeypatch.setattr(kbts.site, "plan_site_work", recording)
    # (stops=fewest: the options' way through is under test, not the split for robot time)
    r = CliRunner().invoke(app, ["simulate", plan, "--max-bricks", "1", "--site-option", "hours_per_day=5.5",
                                 "--site-option", "collisions=off", "--site-option", "stops=fewest", "-q",
                                 "-o", str(tmp_path / "sim.json")])
    assert r.exit_code == 0, r.output
    assert seen and seen[0].hours_per_day == 5.5 and seen[0].collisions == "off" and seen[0].stops == "fewest"


def test_cli_plan_takes_site_options(tmp_path):
    """``wallbuilder plan --site-option NAME=VALUE`` plans the site with them (it implies --site);
    bad values name the flag as this command spells it."""
    import json

    from typer.testing import CliRunner

    from service.cli import app
    from tests.service.conftest import DATA

    plan = str(DATA / "walls" / "garden-wall.json")
    r = CliRunner().invoke(app, ["plan", plan, "--site-option", "hours_per_day=30", "-q"])
    assert r.exit_code == 2 and "--site-option.hours_per_day" in r.output, r.output
    r = CliRunner().invoke(app, ["plan", plan, "--site-option", "bogus=1", "-q"])
    assert r.exit_code == 2 and "--site-option.bogus" in r.output, r.output
    out = tmp_path / "plan.json"
    r = CliRunner().invoke(app, ["plan", plan, "--site-option", "hours_per_day=4", "--site-option", "stops=fewest",
                                 "-q", "-o", str(out)])
    assert r.exit_code == 0, r.output
    summary = json.loads(out.read_text())["site_summary"]
    assert summary["schedule"]["hours_per_day"] == 4.0
    assert "station_time" not in summary["station_search"]  # stops=fewest: no split for robot time weighed
