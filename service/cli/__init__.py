"""The ``wallbuilder`` command line (Typer + rich).

Every module in this package that defines ``register(app: typer.Typer)`` adds its commands;
new commands go in their own module (``service/cli/plan.py`` holds ``wallbuilder plan``).
The CLI is the only place that prints; library code logs.
"""
from __future__ import annotations

import importlib
import pkgutil

import typer

app = typer.Typer(
    name="wallbuilder",
    help="Wallbuilder: wall plans to brick layouts, robot programs and simulated builds.",
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
)


@app.callback()
def _root() -> None:
    """Wallbuilder: wall plans to brick layouts, robot programs and simulated builds."""


def _register_commands() -> None:
    for info in sorted(pkgutil.iter_modules(__path__), key=lambda m: m.name):
        if info.name.startswith("_"):
            continue
        module = importlib.import_module(f"{__name__}.{info.name}")
        register = getattr(module, "register", None)
        if register is not None:
            register(app)


_register_commands()


def main() -> None:
    """Console-script entry point."""
    app()
