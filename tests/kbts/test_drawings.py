"""The drawings a site engineer reads (issue 16 item 5): the site plan has a scale bar, the site
frame marker and pallet labels with type and brick; the elevations of a plan share one scale
and carry the walls' dimensions and the openings' sill and head heights."""
from __future__ import annotations

import json

import matplotlib

from kbts.catalog import Catalog
from kbts.pipeline import run_plan
from kbts.spec import check_plan, parse_plan
from motion.robot import load_robot
from tests.service.conftest import DATA

CAT = Catalog.from_seed()
ROBOT = load_robot()


def _plan(name: str):
    plan = parse_plan(json.loads((DATA / "walls" / name).read_text()))
    check_plan(plan, CAT)
    return plan


def test_site_plan_has_scale_frame_and_pallet_labels(tmp_path, garden_for_robot) -> None:
    from kbts.site_plot import plot_site

    plan, out = _plan("garden-wall.json"), garden_for_robot
    with matplotlib.rc_context({"svg.fonttype": "none"}):  # text stays text in the SVG
        svg = plot_site(plan, out.layout, out.site, ROBOT, tmp_path / "site.svg").read_text()
    assert "y (site north)" in svg and " m</text>" in svg
    p = out.site.pallets[0]
    assert p.brick in svg and (getattr(p.type, "id", None) or str(p.type)) in svg
    for s in out.site.stations:
        assert f">{s.id}<" in svg


def test_elevations_share_one_scale_and_are_dimensioned() -> None:
    from kbts.plot import plot_elevations

    out = run_plan(_plan("room.json"), CAT)
    fig = plot_elevations(out.layout, label=False)
    axes = fig.axes
    assert len(axes) == len(out.layout.walls) > 1
    assert len({tuple(round(v, 9) for v in ax.get_xlim()) for ax in axes}) == 1  # the same scale
    texts = [t.get_text() for ax in axes for t in ax.texts]
    for w in out.layout.walls:
        assert f"{w.s1 - w.s0:.3f} m" in texts
    assert any(t.startswith("sill ") for t in texts) and any(t.startswith("head ") for t in texts)
    assert any(t.startswith("top ") for t in texts)
    matplotlib.pyplot.close(fig)
