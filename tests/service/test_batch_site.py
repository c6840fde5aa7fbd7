"""Site files and sweeps: validation names the field, sweeps multiply points, keys are stable."""
from __future__ import annotations

import json
from pathlib import Path

import pytest
from typer.testing import CliRunner

from service.batch.site import SiteError, expand, load_site, parse_sweep
from service.cli import app

ROOT = Path(__file__).resolve().parents[2]
SITES = ROOT / "data" / "sites"


def _site(tmp_path: Path, **overrides) -> Path:
    plan = tmp_path / "plan.json"
    plan.write_text(json.dumps({"schema": "wallbuilder/plan@1"}))
    doc = {"schema": "wallbuilder/site@1", "name": "t", "plans": ["plan.json"], **overrides}
    path = tmp_path / "site.json"
    path.write_text(json.dumps(doc))
    return path


def test_every_shipped_site_loads() -> None:
    files = sorted(SITES.glob("*.json"))
    assert len(files) >= 5
    readme = (SITES / "README.md").read_text()
    for f in files:
        doc, plans, robot = load_site(f)
        assert plans and all(p.is_file() for p in plans)
        assert robot is not None and robot.is_file()
        assert f"`{f.name}`" in readme, f"{f.name} has no line in data/sites/README.md"


@pytest.mark.parametrize("overrides, path", [
    ({"schema": "wallbuilder/site@2"}, "schema"),
    ({"plans": []}, "plans"),
    ({"plans": ["missing.json"]}, "plans[0]"),
    ({"options": {"drive": "abb"}}, "options.drive"),
    ({"options": {"speed_scale": 0}}, "options.speed_scale"),
    ({"options": {"colour": 1}}, "options.colour"),
    ({"robot": "nope.yaml"}, "robot"),
])
def test_bad_site_names_the_field(tmp_path: Path, overrides: dict, path: str) -> None:
    with pytest.raises(SiteError) as err:
        load_site(_site(tmp_path, **overrides))
    assert err.value.path == path


def test_not_json_is_a_clear_error(tmp_path: Path) -> None:
    p = tmp_path / "s.json"
    p.write_text("{nope")
    with pytest.raises(SiteError, match="not valid JSON"):
        load_site(p)


def test_sweep_multiplies_points_with_distinct_keys(tmp_path: Path) -> None:
    site = _site(tmp_path)
    points = expand([site], parse_sweep(["speed_scale=0.5,1.0", "drive=keb,ls600"]))
    assert len(points) == 4
    assert len({p.key for p in points}) == 4
    assert {(p.options.speed_scale, p.options.drive) for p in points} == {
        (0.5, "keb"), (0.5, "ls600"), (1.0, "keb"), (1.0, "ls600")}


@pytest.mark.parametrize("spec", ["speed_scale", "nope=1,2", "speed_scale=fast", "drive=abb", "=1"])
def test_bad_sweep_is_rejected_before_running(spec: str) -> None:
    with pytest.raises(SiteError) as err:
        parse_sweep([spec])
    assert err.value.path == "--sweep"


def test_cli_bad_arguments_exit_2(tmp_path: Path) -> None:
    runner = CliRunner()
    site = _site(tmp_path)
    assert runner.invoke(app, ["batch", str(site), "--engine", "spark", "--out", str(tmp_path / "o")]).exit_code == 2
    assert runner.invoke(app, ["batch", str(site), "--sweep", "nope=1", "--out", str(tmp_path / "o")]).exit_code == 2
    res = runner.invoke(app, ["batch", str(tmp_path / "missing.json"), "--out", str(tmp_path / "o")])
    assert res.exit_code == 2 and "cannot read site file" in res.output
