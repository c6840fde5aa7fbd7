"""The work of one site point: plan every wall plan of the site, then simulate it.

This is the batch's job function; it runs in a worker process (local engine) or on a Celery
worker, and uses the same library calls as the service's jobs and the ``plan``/``simulate``
commands, so a batch result equals what those give for the same plan and options.
"""
from __future__ import annotations

import logging
from typing import Any

from motion.progress import Progress, report
from service.batch.site import SitePoint

log = logging.getLogger(__name__)


def _catalog():
    """The materials catalogue: the configured database when seeded, else the seed files."""
    from kbts.catalog import Catalog, load_catalog
    from service.settings import get_settings

    try:
        return load_catalog(get_settings().database_url)
    except Exception as exc:  # an unseeded or absent database is normal for a batch run
        log.info("catalogue database not usable (%s); using the seed files", exc)
        return Catalog.from_seed()


def _sim_options(point: SitePoint):
    from sim.run import SimOptions

    o = point.options
    fields = getattr(SimOptions, "__dataclass_fields__", None) or getattr(SimOptions, "model_fields", {})
    wanted = {
        "drive": o.drive, "profile": o.profile, "speed_scale": o.speed_scale,
        "range_noise_mm": o.range_noise_mm, "range_noise": o.range_noise_mm / 1000.0,
        "bearing_noise_deg": o.bearing_noise_deg, "seed": o.seed, "max_bricks": o.max_bricks,
    }
    return SimOptions(**{k: v for k, v in wanted.items() if k in fields})


def _wall_geometry(plan, catalog) -> list[dict[str, Any]]:
    """What the report needs to draw each wall: axis, thickness, height, course height [m]."""
    walls = []
    for w in plan.walls:
        brick = catalog.brick(w.brick)
        walls.append({"id": w.id, "start": [float(w.start[0]), float(w.start[1])],
                      "end": [float(w.end[0]), float(w.end[1])], "thickness": float(w.thickness),
                      "height": float(w.height), "base_z": float(w.base_z),
                      "course_height": float(brick.height + w.bed_joint)})
    return walls


def _reflectors(plan) -> list[list[float]]:
    site = getattr(plan, "site", None)
    return [[float(c) for c in r] for r in (getattr(site, "reflectors", None) or [])]


def execute_point(point: SitePoint, progress: Progress | None = None) -> dict[str, Any]:
    """Plan (and, if the options say so, simulate) each plan of ``point``; the result document."""
    from kbts.importers import read_plan_file
    from kbts.pipeline import plan_site
    from kbts.spec import check_plan, parse_plan
    from motion.robot import load_robot

    catalog = _catalog()
    robot = load_robot(point.robot) if point.robot else load_robot()
    plans_out = []
    for i, path in enumerate(point.plans):
        stage = f"plan {i + 1}/{len(point.plans)}"
        report(progress, stage, 0, 1)
        imported = read_plan_file(path)
        plan = parse_plan(imported.plan)
        check_plan(plan, catalog)
        plan_doc = plan_site(plan, catalog, robot=robot, progress=progress)
        entry: dict[str, Any] = {"plan": path.name, "name": plan.name, "import_warnings": list(imported.warnings),
                                 "walls": _wall_geometry(plan, catalog), "reflectors": _reflectors(plan),
                                 "plan_output": plan_doc, "simulation": None}
        if point.options.simulate:
            from sim.run import simulate_plan

            entry["simulation"] = simulate_plan(plan, catalog, robot, _sim_options(point), progress=progress)
        plans_out.append(entry)
    return {
        "schema": "wallbuilder/batch-result@1",
        "site": point.name,
        "key": point.key,
        "site_file": str(point.site_path),
        "options": point.options.model_dump(),
        "sweep": dict(point.sweep),
        "plans": plans_out,
    }
