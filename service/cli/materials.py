"""``wallbuilder materials load`` and ``wallbuilder materials list``: the materials catalogue."""
from __future__ import annotations

from enum import Enum
from pathlib import Path
from typing import Optional

import typer
from rich.console import Console
from rich.markup import escape
from rich.table import Table

from motion.errors import WallbuilderError

materials_app = typer.Typer(help="The materials catalogue (bricks, mortars, pallets, lintels, rules).",
                            no_args_is_help=True)


class Kind(str, Enum):
    bricks = "bricks"
    mortars = "mortars"
    pallets = "pallets"
    lintels = "lintels"
    rules = "rules"


def _url(database_url: Optional[str]) -> str:
    if database_url:
        return database_url
    from service.settings import get_settings

    return get_settings().database_url


def _fail(console: Console, exc: WallbuilderError) -> None:
    console.print(f"[bold red]error[/]: {escape(str(exc))}", highlight=False, soft_wrap=True)
    raise typer.Exit(code=2)


def _mm(v: Optional[float]) -> str:
    return "-" if v is None else f"{v * 1e3:g}"


def _table(catalog, kind: str) -> Table:
    if kind == "bricks":
        t = Table(title="Brick types (mm, kg)")
        for c in ("id", "name", "L", "W", "H", "mass", "tol", "min cut"):
            t.add_column(c)
        for b in catalog.bricks.values():
            t.add_row(b.id, b.name, _mm(b.length), _mm(b.width), _mm(b.height), f"{b.mass:g}", _mm(b.tolerance),
                      f"{b.min_cut_fraction:g}")
    elif kind == "mortars":
        t = Table(title="Mortar types (mm, kg/m3, s)")
        for c in ("id", "name", "bed joint", "head joint", "density", "open time"):
            t.add_column(c)
        for m in catalog.mortars.values():
            t.add_row(m.id, m.name, f"{_mm(m.bed_joint_min)}-{_mm(m.bed_joint_max)}",
                      f"{_mm(m.head_joint_min)}-{_mm(m.head_joint_max)}", f"{m.density:g}", f"{m.open_time_s:g}")
    elif kind == "pallets":
        t = Table(title="Pallet types (mm)")
        for c in ("id", "brick", "L x W x deck", "rows x cols x layers", "pitch x / y", "capacity"):
            t.add_column(c)
        for p in catalog.pallets.values():
            t.add_row(p.id, p.brick or "any", f"{_mm(p.length)} x {_mm(p.width)} x {_mm(p.height)}",
                      f"{p.rows} x {p.columns} x {p.layers}", f"{_mm(p.slot_pitch_x)} / {_mm(p.slot_pitch_y)}",
                      str(p.capacity))
    elif kind == "lintels":
        t = Table(title="Lintel types (mm, kg)")
        for c in ("id", "material", "L", "W", "H", "min bearing", "max span", "mass"):
            t.add_column(c)
        for lt in sorted(catalog.lintels.values(), key=lambda x: (x.id.rsplit("-", 1)[0], x.length)):
            t.add_row(lt.id, lt.material, _mm(lt.length), _mm(lt.width), _mm(lt.height), _mm(lt.min_bearing),
                      _mm(lt.max_span), f"{lt.mass:g}")
    else:
        t = Table(title="Technology rules")
        for c in ("id", "brick", "mortar", "parameters", "source"):
            t.add_column(c)
        for r in catalog.rules.values():
            t.add_row(r.id, r.brick or "any", r.mortar or "any", ", ".join(sorted(r.parameters)), r.source)
    return t


@materials_app.command("load")
def load(
    database_url: Optional[str] = typer.Option(None, "--database-url", help="Overrides DATABASE_URL."),
    seed_dir: Optional[Path] = typer.Option(None, "--seed-dir", help="Seed files (default: data/materials)."),
) -> None:
    """Create the catalogue tables if missing and load the seed materials (idempotent)."""
    from kbts.catalog.db import seed_database

    console = Console()
    try:
        counts = seed_database(_url(database_url), seed_dir)
    except WallbuilderError as exc:
        _fail(console, exc)
    console.print("catalogue loaded: " + ", ".join(f"{n} {k}" for k, n in counts.items()), highlight=False)


@materials_app.command("list")
def list_(
    kind: Optional[Kind] = typer.Option(None, "--kind", help="Only this kind."),
    database_url: Optional[str] = typer.Option(None, "--database-url", help="Overrides DATABASE_URL."),
) -> None:
    """List the catalogue's entries from the database."""
    from kbts.catalog.db import load_catalog

    console = Console(width=200)
    try:
        catalog = load_catalog(_url(database_url))
    except WallbuilderError as exc:
        _fail(console, exc)
    for k in ([kind.value] if kind else [k.value for k in Kind]):
        console.print(_table(catalog, k))


def register(app: typer.Typer) -> None:
    app.add_typer(materials_app, name="materials")
