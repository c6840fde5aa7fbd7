"""``wallbuilder robot export``: the robot description for other tools (URDF for ROS, MJCF)."""
from __future__ import annotations

from enum import Enum
from pathlib import Path
from typing import Optional

import typer
from rich.console import Console
from rich.markup import escape

from motion.errors import WallbuilderError

robot_app = typer.Typer(help="The robot description (data/robots/*.yaml) for other tools.", no_args_is_help=True)


class Format(str, Enum):
    urdf = "urdf"
    mjcf = "mjcf"


def export_text(fmt: str, robot_path: Optional[Path] = None) -> str:
    """The robot description ``robot_path`` (default: the shipped robot) as ``fmt`` text."""
    from motion.robot import load_robot

    robot = load_robot(robot_path)
    if fmt == "urdf":
        from motion.export_urdf import robot_urdf

        return robot_urdf(robot)
    from sim.export import robot_mjcf

    return robot_mjcf(robot)


@robot_app.command("export")
def export(
    fmt: Format = typer.Option(..., "--format", "-f", help="urdf (ROS: RViz, MoveIt) or mjcf (MuJoCo)."),
    out: Path = typer.Option(..., "--out", "-o", help="File to write.", dir_okay=False),
    robot: Optional[Path] = typer.Option(None, "--robot", help="Robot description YAML (default: the shipped robot).",
                                         exists=True, dir_okay=False),
) -> None:
    """Write the robot description as URDF or MJCF."""
    console = Console(stderr=True)
    try:
        text = export_text(fmt.value, robot)
    except WallbuilderError as exc:
        console.print(f"[bold red]error[/]: {escape(str(exc))}", highlight=False, soft_wrap=True)
        raise typer.Exit(code=2)
    try:
        out.write_text(text, encoding="utf-8")
    except OSError as exc:
        console.print(f"[bold red]error[/]: cannot write {escape(str(out))}: {escape(exc.strerror or str(exc))}")
        raise typer.Exit(code=2)
    console.print(f"wrote {escape(str(out))} ({fmt.value}, {len(text)} bytes)", highlight=False)


def write_trajectories(path: Path, cycles, source: str, rate_hz: float, robot=None) -> int:
    """Write ``cycles`` (:class:`motion.trajectory_io.Cycle`) to ``path``: ``.json`` is the ROS 2
    JointTrajectory-shaped document, anything else CSV; at ``rate_hz``; with the URDF's passive
    joints when ``robot`` is given. Returns the number of samples written."""
    from motion.trajectory_io import decimate, trajectories_csv, trajectories_json, with_passive

    cycles = [decimate(c, rate_hz) for c in cycles]
    if robot is not None:
        cycles = [with_passive(c, robot.arm) for c in cycles]
    if path.suffix.lower() == ".json":
        import json

        text = json.dumps(trajectories_json(cycles, source), separators=(",", ":"))
    else:
        text = trajectories_csv(cycles)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(text, encoding="utf-8")
    return sum(len(c.t) for c in cycles)


@robot_app.command("trajectories")
def trajectories(
    plan_file: Path = typer.Argument(..., metavar="PLAN", help="Wall plan (.json, .dxf or .ifc)."),
    out: Path = typer.Option(..., "--out", "-o", help="File to write: .json (ROS 2 JointTrajectory per cycle) "
                             "or .csv.", dir_okay=False),
    rate: float = typer.Option(100.0, "--rate", help="Samples per second [Hz] (the cycles are planned at the "
                               "servo rate)."),
    urdf_joints: bool = typer.Option(False, "--urdf-joints", help="Also the URDF's passive linkage joints "
                                     "(what robot_state_publisher needs to pose every link)."),
    max_cycles: Optional[int] = typer.Option(None, "--max-cycles", help="Only the first N brick cycles."),
    robot: Optional[Path] = typer.Option(None, "--robot", help="Robot description YAML (default: the shipped robot).",
                                         exists=True, dir_okay=False),
    database_url: Optional[str] = typer.Option(None, "--database-url", help="Overrides DATABASE_URL."),
) -> None:
    """Plan the site and the robot program, and write its brick cycles as joint trajectories."""
    console = Console(stderr=True)
    try:
        from kbts.importers import read_plan_file
        from kbts.pipeline import run_plan
        from kbts.program_trajectories import program_cycles
        from kbts.spec import check_plan, parse_plan
        from motion.robot import load_robot
        from service.cli.plan import _catalog

        if not rate > 0:
            raise typer.BadParameter("must be > 0", param_hint="--rate")
        rb = load_robot(robot)
        plan = parse_plan(read_plan_file(plan_file).plan)
        catalog, _ = _catalog(database_url, console)
        check_plan(plan, catalog)
        doc = run_plan(plan, catalog, robot=rb).document
        cycles, warnings = program_cycles(doc, rb, max_cycles=max_cycles)
        for w in warnings:
            console.print(f"[yellow]warning[/]: {escape(w)}", highlight=False)
        n = write_trajectories(out, cycles, "program", rate, rb if urdf_joints else None)
    except WallbuilderError as exc:
        console.print(f"[bold red]error[/]: {escape(str(plan_file))}: {escape(str(exc))}", highlight=False,
                      soft_wrap=True)
        raise typer.Exit(code=2)
    except OSError as exc:
        console.print(f"[bold red]error[/]: {escape(str(exc.filename or out))}: {escape(str(exc.strerror or exc))}",
                      highlight=False, soft_wrap=True)
        raise typer.Exit(code=2)
    console.print(f"wrote {escape(str(out))} ({len(cycles)} cycles, {n} samples)", highlight=False)


def register(app: typer.Typer) -> None:
    app.add_typer(robot_app, name="robot")
