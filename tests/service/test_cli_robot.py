"""``wallbuilder robot export --format urdf|mjcf -o FILE``."""
from __future__ import annotations

import xml.etree.ElementTree as ET

import pytest
from typer.testing import CliRunner

from service.cli import app


@pytest.mark.parametrize("fmt, root", [("urdf", "robot"), ("mjcf", "mujoco")])
def test_robot_export_writes_the_file(tmp_path, fmt, root):
    out = tmp_path / f"robot.{fmt}"
    res = CliRunner().invoke(app, ["robot", "export", "--format", fmt, "-o", str(out)])
    assert res.exit_code == 0, res.output
    assert ET.parse(out).getroot().tag == root


def test_robot_export_rejects_an_unknown_format(tmp_path):
    res = CliRunner().invoke(app, ["robot", "export", "--format", "sdf", "-o", str(tmp_path / "x")])
    assert res.exit_code == 2
    assert "sdf" in res.output


def test_robot_export_reports_a_bad_description(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("schema: wallbuilder/robot@1\nname: x\n")
    res = CliRunner().invoke(app, ["robot", "export", "--format", "urdf", "-o", str(tmp_path / "r.urdf"),
                                   "--robot", str(bad)])
    assert res.exit_code == 2
    assert "error" in res.output and "missing section" in res.output
