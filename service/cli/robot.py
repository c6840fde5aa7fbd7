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


def register(app: typer.Typer) -> None:
    app.add_typer(robot_app, name="robot")
