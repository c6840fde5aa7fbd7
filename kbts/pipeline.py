"""The ``wallbuilder plan`` pipeline: a validated plan and the catalogue to the output document.

:func:`plan_site` is what the CLI and the service's plan job call. Today it lays the plan out
(:func:`kbts.layout.layout_plan`: bricks, lintels, supports, build order) and returns the
``wallbuilder/layout@1`` document; the site planner adds pallets, stations, routes and the
robot program to the same document when a ``robot`` is given. :func:`run_plan` returns the
:class:`kbts.layout.Layout`, the site plan and the typed :class:`kbts.program.Program` as well,
for callers that also print, plot or simulate it (the simulator runs that program: the site is
planned once).

Storeys: a plan whose walls stand on each other (the storeys of a CAD import) is laid as one
plan, bottom up (:mod:`kbts.storeys`): walls that another stands on keep the whole courses
below it and are finished with a levelling course of units cut to height that reaches it
(:mod:`kbts.levelling`), each wall of the document keeps its ``storey``, and the document lists the
``storeys`` bottom up. With a robot, the site planner is given the whole plan, the vehicle on one
floor (:mod:`kbts.site_floor`: ``site.floor``, else the walls' base when it stands off the ground,
else the site's ground); a storey is planned on its own with the vehicle on its slab (the
``storeys`` import option, ``--storey`` in the CLI, writes its ``site.floor``).
"""
from __future__ import annotations

import logging
from dataclasses import dataclass

from kbts.errors import KbtsError
from kbts.layout import Layout, LayoutOptions, layout_plan
from kbts.levelling import apply as apply_levelling
from kbts.storeys import cap_stacked, storey_groups, storeys_doc
from motion.progress import Cancel, Progress, check_cancel

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class PlanOutput:
    """The laid-out plan and its output document."""

    layout: Layout
    document: dict
    site: object = None  # kbts.site.SitePlan when a robot was given
    program: object = None  # kbts.program.Program when a robot was given
    plan: object = None  # the kbts.spec.WallPlan laid (stacked walls cut to whole courses and their levelling course)


def run_plan(plan, catalog, robot=None, progress: Progress | None = None, cancel: Cancel | None = None,
             options: LayoutOptions | None = None, site_options=None) -> PlanOutput:
    """Lay out ``plan`` (:class:`kbts.spec.WallPlan`, already checked against ``catalog``), all
    its storeys bottom up (see the module docstring); ``site_options``: the site planner's
    (:class:`kbts.site_options.SiteOptions` or its dict)."""
    groups = storey_groups(plan)
    plan, stack_warnings, levelling = cap_stacked(plan, catalog)
    layout = layout_plan(plan, catalog, progress=progress, cancel=cancel, options=options)
    layout, level_warnings = apply_levelling(layout, plan, levelling, catalog)
    stack_warnings = stack_warnings + level_warnings
    if levelling:  # the laid plan's walls end where their levelling course does
        plan = plan.model_copy(update={"walls": [w.plain() if hasattr(w, "plain") else w for w in plan.walls]})
    if stack_warnings:
        layout.warnings[:0] = stack_warnings
    check_cancel(cancel, "plan")
    document = layout.to_json()
    storey = {w.id: w.storey for w in plan.walls}
    for w in document["walls"]:
        w["storey"] = storey.get(w["id"])
    if len(groups) > 1 or groups[0][0] is not None:
        document["storeys"] = storeys_doc(plan, layout)
    site = program = None
    if robot is not None:  # pallets, stations, routes, program (issue 4 §7)
        from kbts.program import build_program
        from kbts.site import plan_site_work

        try:
            site = plan_site_work(plan, layout, catalog, robot, progress=progress, cancel=cancel, options=site_options)
        except KbtsError as exc:
            if exc.code != "unreachable_bricks" or len(groups) < 2:
                raise
            names = ", ".join(repr(g[0]) for g in groups)
            raise type(exc)(f"{exc.message} (the plan has {len(groups)} storeys, {names}, and the vehicle stands on one "
                            "floor, the lowest: plan each storey on its own, the vehicle on its floor (the storeys import "
                            "option, wallbuilder plan --storey NAME; site.floor in a JSON plan))",
                            code=exc.code, path=exc.path) from None
        document.update(site.to_json())
        # the robot's program lays what the site plan gives it (without the crew's bricks, if any)
        program = build_program(plan, site.layout if site.layout is not None else layout, site, catalog, robot)
        document.update(program.to_json())
        document["warnings"] = list(document.get("warnings", [])) + site.warnings + list(program.warnings)
    return PlanOutput(layout, document, site, program, plan)


def plan_site(plan, catalog, robot=None, progress: Progress | None = None, cancel: Cancel | None = None) -> dict:
    """The whole ``wallbuilder plan`` output document for ``plan`` (see the module docstring)."""
    return run_plan(plan, catalog, robot=robot, progress=progress, cancel=cancel).document
