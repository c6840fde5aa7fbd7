"""``wallbuilder plan PLAN [-o layout.json] [--plot elevation.png]``: lay out a wall plan.

Reads the plan (JSON, DXF or IFC via :mod:`kbts.importers`), validates it against the
catalogue (the database's, or the seed files when the database has not been loaded yet),
lays it out (:func:`kbts.pipeline.run_plan`), prints a summary and writes the layout document
and the elevation drawing. Any expected error prints one red line, ``error: <file>: <json path>:
<message>``, and exits with status 2.
"""
from __future__ import annotations

import time
from pathlib import Path
from typing import Optional

import numpy as np
import typer
from rich.console import Console
from rich.markup import escape
from rich.table import Table

from motion.errors import WallbuilderError
from service.cli._progress import with_progress


def _catalog(database_url: Optional[str], console: Console):
    """The database catalogue, or the seed files' if the database has not been loaded."""
    from kbts.catalog import Catalog, load_catalog
    from kbts.errors import CatalogError

    if database_url is None:
        from service.settings import get_settings

        database_url = get_settings().database_url
    try:
        return load_catalog(database_url), "database"
    except CatalogError as exc:
        if exc.code != "catalog_not_initialised":
            raise
        return Catalog.from_seed(), "seed files; the database is not loaded"


def _summary(console: Console, plan, layout, elapsed: float, source: str) -> None:
    from kbts.bond import KINDS

    t = layout.bricks
    console.print(f"[bold]{escape(plan.name or 'plan')}[/]: {len(plan.walls)} walls, {len(t)} bricks, "
                  f"{len(layout.lintels)} lintels, laid out in {elapsed * 1e3:.0f} ms (catalogue: {source})",
                  highlight=False)
    walls = Table(title="Walls")
    for c in ("wall", "length [m]", "thickness [mm]", "bond", "courses", "height [m]", "built [m]", "bricks", "openings"):
        walls.add_column(escape(c), justify="right" if c not in ("wall", "bond") else "left")
    counts = {}
    if len(t):
        ids, n = np.unique(t.wall, return_counts=True)
        counts = dict(zip(ids.tolist(), n.tolist()))
    for w, info in zip(plan.walls, layout.walls):
        walls.add_row(escape(w.id), f"{w.length:.3f}", f"{w.thickness * 1e3:g}", w.bond, str(info.courses),
                      f"{w.height:.3f}", f"{info.built_height:.3f}", str(counts.get(w.id, 0)), str(len(w.openings)))
    console.print(walls)
    q = layout.quantities
    kinds = Table(title="Bricks by type and kind")
    kinds.add_column("brick")
    for k in (*KINDS, "total"):
        kinds.add_column(k, justify="right")
    for bid, d in q["bricks"].items():
        kinds.add_row(escape(bid), *(str(d.get(k, 0)) for k in (*KINDS, "total")))
    console.print(kinds)
    cuts = q["cuts"]
    if cuts["count"]:
        top = sorted(cuts["lengths_mm"].items(), key=lambda kv: -kv[1])[:8]
        console.print(f"cuts: {cuts['count']} (length mm x count: "
                      + ", ".join(f"{k} x {v}" for k, v in top) + (", ..." if len(cuts["lengths_mm"]) > 8 else "") + ")",
                      highlight=False)
    else:
        console.print("cuts: none", highlight=False)
    if q["lintels"]:
        console.print("lintels: " + ", ".join(f"{k} x {v}" for k, v in q["lintels"].items()), highlight=False)
    console.print(f"mortar: {q['mortar_m3']:.3f} m3    mass: {q['mass_kg']:.0f} kg "
                  f"(bricks {q['mass_breakdown_kg']['bricks']:.0f}, lintels {q['mass_breakdown_kg']['lintels']:.0f}, "
                  f"mortar {q['mass_breakdown_kg']['mortar']:.0f})", highlight=False)
    heights = sorted(set(round(v, 3) for v in layout.built_height.values()))
    console.print("built height: " + ", ".join(f"{h:.3f} m" for h in heights), highlight=False)
    for w in layout.warnings:
        console.print(f"[yellow]warning[/]: {escape(w)}", highlight=False)


def register(app: typer.Typer) -> None:
    @app.command("plan")
    def plan_cmd(
        plan_file: Path = typer.Argument(..., metavar="PLAN", help="Wall plan (.json, .dxf or .ifc)."),
        output: Optional[Path] = typer.Option(None, "-o", "--output", help="Write the layout document (JSON) here."),
        plot: Optional[Path] = typer.Option(None, "--plot", help="Draw the wall elevations (PNG, SVG or PDF) here."),
        site: bool = typer.Option(False, "--site", help="Also plan pallets, stations, routes and the robot program."),
        plot_site: Optional[Path] = typer.Option(None, "--plot-site",
                                                 help="Draw the site plan (implies --site) here (PNG, SVG or PDF)."),
        robot_file: Optional[Path] = typer.Option(None, "--robot", help="Robot description (default: the repo's)."),
        ifc_out: Optional[Path] = typer.Option(None, "--ifc-out", help="Write the bricks and lintels as IFC here "
                                               "(into a copy of the source model when PLAN is .ifc)."),
        database_url: Optional[str] = typer.Option(None, "--database-url", help="Overrides DATABASE_URL."),
        quiet: bool = typer.Option(False, "-q", "--quiet", help="No progress bar."),
    ) -> None:
        """Lay out a wall plan: bricks, lintels, build order; print a summary."""
        from kbts.importers import read_plan_file
        from kbts.layout_io import write_layout
        from kbts.pipeline import run_plan
        from kbts.spec import check_plan, parse_plan

        console = Console(width=140)
        err = Console(stderr=True)
        try:
            from kbts.plot import check_plot_path

            for drawing in (plot, plot_site):  # fail on the file name before the layout runs
                if drawing is not None:
                    check_plot_path(drawing)
            imported = read_plan_file(plan_file)
            for w in imported.warnings:
                console.print(f"[yellow]warning[/]: {escape(str(plan_file))}: {escape(w)}", highlight=False)
            plan = parse_plan(imported.plan)
            catalog, source = _catalog(database_url, console)
            check_plan(plan, catalog)
            robot = None
            if site or plot_site is not None:
                from motion.robot import load_robot

                robot = load_robot(robot_file)
            t0 = time.perf_counter()
            out = with_progress(console, "layout", quiet, lambda **kw: run_plan(plan, catalog, robot=robot, **kw))
            elapsed = time.perf_counter() - t0
            _summary(console, plan, out.layout, elapsed, source)
            if out.site is not None:
                sp = out.site
                console.print(f"site: {len(sp.stations)} stations (lower bound {sp.lower_bound}), "
                              f"{len(sp.pallets)} pallet placements, driving {sum(r.length for r in sp.routes):.1f} m "
                              f"in {len(sp.routes)} routes", highlight=False)
                for w in sp.warnings:
                    console.print(f"[yellow]warning[/]: {escape(w)}", highlight=False)
            if output is not None:
                write_layout(out.document, output)
                console.print(f"wrote {escape(str(output))}", highlight=False)
            if ifc_out is not None:
                from kbts.export_ifc import write_layout_ifc

                source = plan_file.read_bytes() if plan_file.suffix.lower() == ".ifc" else None
                write_layout_ifc(out.document, ifc_out, source=source, plan=plan)
                console.print(f"wrote {escape(str(ifc_out))}", highlight=False)
            if plot is not None:
                from kbts.plot import plot_elevations

                plot_elevations(out.layout, plot)
                console.print(f"wrote {escape(str(plot))}", highlight=False)
            if plot_site is not None:
                from kbts.site_plot import plot_site as draw_site

                draw_site(plan, out.layout, out.site, robot, plot_site)
                console.print(f"wrote {escape(str(plot_site))}", highlight=False)
        except WallbuilderError as exc:
            # user text (ids, "[x, y, z]") must not be read as rich markup
            err.print(f"[bold red]error[/]: {escape(str(plan_file))}: {escape(str(exc))}", highlight=False,
                      soft_wrap=True)
            raise typer.Exit(code=2)
        except OSError as exc:
            err.print(f"[bold red]error[/]: {escape(str(exc.filename or plan_file))}: "
                      f"{escape(str(exc.strerror or exc))}", highlight=False, soft_wrap=True)
            raise typer.Exit(code=2)
