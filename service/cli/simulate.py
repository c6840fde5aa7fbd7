"""``wallbuilder simulate PLAN [-o sim.json] [--drive keb|ls600] [--seed N] [--plots DIR]
[--trace FILE] [--render DIR]``: build the plan in the MuJoCo simulation (issue 5 section 4).

Reads and validates the plan like ``wallbuilder plan``, runs :func:`sim.run.run_simulation`
(layout, site, homing, stations, brick cycles through the control core at 1 kHz), prints a
summary, writes the ``wallbuilder/simulation@1`` document, the figures (``--plots``), the
25 Hz trace (``--trace``) and PNG frames (``--render``, when an OpenGL backend is available;
otherwise it says so and carries on). Expected errors: one red line and exit status 2.
"""
from __future__ import annotations

import dataclasses
import json
from pathlib import Path
from typing import List, Optional

import typer
from rich.console import Console
from rich.markup import escape
from rich.table import Table

from motion.errors import WallbuilderError
from service.cli._progress import with_progress


def register(app: typer.Typer) -> None:
    @app.command("simulate")
    def simulate_cmd(
        plan_file: Path = typer.Argument(..., metavar="PLAN", help="Wall plan (.json, .dxf or .ifc)."),
        output: Optional[Path] = typer.Option(None, "-o", "--output", help="Write sim.json here."),
        drive: Optional[str] = typer.Option(None, "--drive", help="Converter preset for every axis: keb | ls600 "
                                            "(default: the robot description's per-axis presets)."),
        seed: int = typer.Option(0, "--seed", help="Seed of every noise source."),
        plots: Optional[Path] = typer.Option(None, "--plots", help="Write the figures into this directory."),
        trace: Optional[Path] = typer.Option(None, "--trace", help="Write the 25 Hz replay trace (JSON) here."),
        trajectories: Optional[Path] = typer.Option(None, "--trajectories", help="Write the executed brick cycles "
                                                    "as joint trajectories here: .json (ROS 2 JointTrajectory "
                                                    "per cycle) or .csv (commanded, 100 Hz)."),
        render: Optional[Path] = typer.Option(None, "--render", help="Write PNG frames of the build here."),
        render_every: int = typer.Option(1, "--render-every", help="A frame every N bricks."),
        max_bricks: Optional[int] = typer.Option(None, "--max-bricks", help="Simulate only the first N bricks."),
        bricks_per_station: Optional[int] = typer.Option(None, "--bricks-per-station",
                                                         help="Simulate only the first N bricks of every station."),
        range_noise: Optional[float] = typer.Option(None, "--range-noise", help="Laser range noise std [m]."),
        fault: List[str] = typer.Option([], "--fault", help="Inject a fault: jam:axis=d3,brick=2,at=3 | "
                                        "lost_reflector:reflector=0[,station=S2] | estop:brick=1,at=4"),
        site_option: List[str] = typer.Option([], "--site-option", help="A site planner option NAME=VALUE "
                                              "(a job's options.site, docs/api.md: hours_per_day=6, "
                                              "reflectors=given, ...); repeatable."),
        database_url: Optional[str] = typer.Option(None, "--database-url", help="Overrides DATABASE_URL."),
        robot_file: Optional[Path] = typer.Option(None, "--robot", help="Robot description (default: "
                                                  "WALLBUILDER_ROBOT, else the repo's)."),
        quiet: bool = typer.Option(False, "-q", "--quiet", help="No progress bar."),
    ) -> None:
        """Simulate building a wall plan with the robot; report accuracy and speed."""
        console = Console(width=140)
        err = Console(stderr=True)
        writer = None
        if render is not None:
            from sim.render import gl_available

            ok, why = gl_available()
            if ok:
                from sim.render import FrameWriter

                writer = FrameWriter(render)
            else:
                console.print(f"[yellow]warning[/]: --render: no frames: {why}; carrying on", highlight=False)
        try:
            from kbts.importers import read_plan_file
            from kbts.spec import check_plan, parse_plan
            from motion.robot import load_robot
            from service.cli.plan import _catalog
            from kbts.pipeline import run_plan
            from service.jobs.options import check_job_options, site_options, to_sim_options
            from sim.run import SimOptions, run_simulation

            catalog, source = _catalog(database_url, console)
            imported = read_plan_file(plan_file, catalog=catalog)  # CAD units from this catalogue
            for w in imported.warnings:
                console.print(f"[yellow]warning[/]: {plan_file}: {w}", highlight=False)
            plan = parse_plan(imported.plan)
            check_plan(plan, catalog)
            from service.settings import get_settings

            robot = load_robot(robot_file or get_settings().robot_path)
            # the API's strict model, its bounds and messages (service.jobs.options)
            site = parse_site_options(site_option) if site_option else None
            given = {"site": site, "drive": drive, "seed": seed, "range_noise": range_noise, "max_bricks": max_bricks,
                     "bricks_per_station": bricks_per_station, "faults": list(fault), "trace": trace is not None,
                     "series": plots is not None or trajectories is not None, "render_every": render_every if writer else 0}
            try:
                job_opts = {k: v for k, v in given.items() if v is not None}
                opts = to_sim_options(job_opts, plots=plots is not None, prefix="option")
                planner = site_options(check_job_options("simulate", job_opts, prefix="option"), prefix="option")
            except WallbuilderError as exc:  # name the option as this command spells it
                raise type(exc)(exc.message, code=exc.code, path=_cli_option(exc.path)) from None
            opts = dataclasses.replace(opts, render_size=SimOptions.render_size)
            res = with_progress(console, "simulate", quiet,
                                lambda **kw: run_simulation(run_plan(plan, catalog, robot=robot, site_options=planner,
                                                                     **kw).program, robot, opts,
                                                           frame_hook=writer, **kw))
            doc = res.document
            _summary(console, doc)
            if output is not None:
                output.parent.mkdir(parents=True, exist_ok=True)
                output.write_text(json.dumps(doc, indent=1))
                console.print(f"wrote {output}", highlight=False)
            if plots is not None and res.series is not None:
                from sim.plots import write_plots

                for p in write_plots(res.series, plots, title=plan.name or ""):
                    console.print(f"wrote {p}", highlight=False)
            if trace is not None and res.trace is not None:
                trace.parent.mkdir(parents=True, exist_ok=True)
                trace.write_text(json.dumps(res.trace, separators=(",", ":")))
                console.print(f"wrote {trace} ({len(res.trace['frames'])} frames at 25 Hz)", highlight=False)
            if trajectories is not None and res.series is not None:
                from motion.trajectory_io import cycles_from_series
                from service.cli.robot import write_trajectories

                ends = [(b["id"], b.get("station"), b["time_s"]) for b in doc.get("bricks", [])
                        if b.get("placed") and b.get("time_s") is not None]
                cycles = cycles_from_series(res.series, ends)
                n = write_trajectories(trajectories, cycles, "simulation", 100.0)
                console.print(f"wrote {trajectories} ({len(cycles)} cycles, {n} samples)", highlight=False)
            if writer is not None:
                console.print(f"wrote {writer.count} frames into {render}", highlight=False)
        except WallbuilderError as exc:
            err.print(f"[bold red]error[/]: {plan_file}: {exc}", highlight=False, soft_wrap=True)
            raise typer.Exit(code=2)
        except OSError as exc:
            err.print(f"[bold red]error[/]: {exc.filename or plan_file}: {exc.strerror or exc}", highlight=False,
                      soft_wrap=True)
            raise typer.Exit(code=2)
        finally:
            if writer is not None:
                writer.close()


def _summary(console: Console, doc: dict) -> None:
    t = Table(title="Simulated build")
    t.add_column("figure")
    t.add_column("value", justify="right")
    pe, ae = doc["placement_error_mm"], doc["arm_positioning_error_mm"]
    rows = [
        ("bricks placed / planned", f"{doc['bricks_placed']} / {doc['bricks_planned']}"),
        ("placement error [mm] max / p95 / mean", f"{pe['max']:.3f} / {pe['p95']:.3f} / {pe['mean']:.3f}"),
        ("arm positioning error [mm] max / p95", f"{ae['max']:.3f} / {ae['p95']:.3f}"),
        ("path error [mm] max", f"{doc['path_error_mm']['max']:.3f}"),
        ("cycle time [s] mean / p95", f"{doc['cycle_time_s']['mean']:.2f} / {doc['cycle_time_s']['p95']:.2f}"),
        ("bricks per hour (cycles / whole run)", f"{doc['bricks_per_hour']:.0f} / "
                                                  f"{doc.get('bricks_per_hour_overall', 0):.0f}"),
        ("simulated / wall time [s]", f"{doc['sim_time_s']:.1f} / {doc['wall_time_s']:.1f}"),
        ("realtime factor", f"{doc['realtime_factor']:.1f}"),
        ("drive", str(doc.get("drive"))),
    ]
    bound = doc.get("cycle_bound_s") or {}
    if bound:
        rows.insert(5, ("time-optimal bound [s] mean / cycle ratio", f"{bound['mean']:.2f} / {bound['cycle_ratio']:.3f}"))
    for r in rows:
        t.add_row(escape(r[0]), r[1])
    console.print(t)
    phases = doc.get("cycle_phases") or {}
    if phases:
        pt = Table(title="Brick cycle: where the time goes")
        for col, just in (("phase", "left"), ("mean [s]", "right"), ("share", "right"), ("method", "left")):
            pt.add_column(col, justify=just)
        for name, ph in phases.items():
            pt.add_row(name, f"{ph['mean_s']:.2f}", f"{100 * ph['share']:.0f} %", ph["method"])
        console.print(pt)
    for f in doc["faults"]:
        console.print(f"[red]fault[/] {f['kind']}: {f['message']}", highlight=False)
    for w in doc.get("warnings", []):
        console.print(f"[yellow]warning[/]: {w}", highlight=False)


#: the job option each of this command's flags sets (service.jobs.options), for error paths
CLI_FLAGS = {"drive": "--drive", "seed": "--seed", "range_noise": "--range-noise", "max_bricks": "--max-bricks",
             "bricks_per_station": "--bricks-per-station", "faults": "--fault", "trace": "--trace",
             "series": "--plots", "render_every": "--render-every", "site": "--site-option"}


def parse_site_options(items: list[str]) -> dict:
    """``["hours_per_day=6", "reflectors=given"]`` -> ``{"hours_per_day": 6, "reflectors": "given"}``:
    each value read as JSON (a number, true/false, null), else kept as a string; the strict
    job options model then checks them (``--site-option.hours_per_day`` in its errors)."""
    import json as _json

    from service.errors import InvalidRequest

    out: dict = {}
    for item in items:
        name, eq, value = item.partition("=")
        if not eq or not name.strip():
            raise InvalidRequest(f"--site-option takes NAME=VALUE, not {item!r}", code="invalid_option",
                                 path="--site-option")
        try:
            out[name.strip()] = _json.loads(value)
        except ValueError:
            out[name.strip()] = value
    return out


def _cli_option(path: str | None) -> str | None:
    """``option.range_noise`` -> ``--range-noise``; ``option.faults[1]`` -> ``--fault[1]``."""
    if not path or not path.startswith("option."):
        return path
    rest = path.removeprefix("option.")
    name, sep, tail = rest.partition("[") if "[" in rest.split(".")[0] else rest.partition(".")
    flag = CLI_FLAGS.get(name)
    return path if flag is None else flag + (sep + tail if sep == "[" else (f".{tail}" if tail else ""))
