"""The ``wallbuilder plan`` pipeline: a validated plan and the catalogue to the output document.

:func:`plan_site` is what the CLI and the service's plan job call. Today it lays the plan out
(:func:`kbts.layout.layout_plan`: bricks, lintels, supports, build order) and returns the
``wallbuilder/layout@1`` document; the site planner adds pallets, stations, routes and the
robot program to the same document when a ``robot`` is given. :func:`run_plan` returns the
:class:`kbts.layout.Layout`, the site plan and the typed :class:`kbts.program.Program` as well,
for callers that also print, plot or simulate it (the simulator runs that program: the site is
planned once).
"""
from __future__ import annotations

import logging
from dataclasses import dataclass

from kbts.layout import Layout, LayoutOptions, layout_plan
from motion.progress import Cancel, Progress, check_cancel

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class PlanOutput:
    """The laid-out plan and its output document."""

    layout: Layout
    document: dict
    site: object = None  # kbts.site.SitePlan when a robot was given
    program: object = None  # kbts.program.Program when a robot was given


def run_plan(plan, catalog, robot=None, progress: Progress | None = None, cancel: Cancel | None = None,
             options: LayoutOptions | None = None, site_options=None) -> PlanOutput:
    """Lay out ``plan`` (:class:`kbts.spec.WallPlan`, already checked against ``catalog``);
    ``site_options``: the site planner's (:class:`kbts.site_options.SiteOptions` or its dict)."""
    layout = layout_plan(plan, catalog, progress=progress, cancel=cancel, options=options)
    check_cancel(cancel, "plan")
    document = layout.to_json()
    site = program = None
    if robot is not None:  # pallets, stations, routes, program (issue 4 §7)
        from kbts.program import build_program
        from kbts.site import plan_site_work

        site = plan_site_work(plan, layout, catalog, robot, progress=progress, cancel=cancel, options=site_options)
        document.update(site.to_json())
        program = build_program(plan, layout, site, catalog, robot)
        document.update(program.to_json())
        document["warnings"] = list(document.get("warnings", [])) + site.warnings + list(program.warnings)
    return PlanOutput(layout, document, site, program)


def plan_site(plan, catalog, robot=None, progress: Progress | None = None, cancel: Cancel | None = None) -> dict:
    """The whole ``wallbuilder plan`` output document for ``plan`` (see the module docstring)."""
    return run_plan(plan, catalog, robot=robot, progress=progress, cancel=cancel).document
