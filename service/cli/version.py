"""``wallbuilder version``."""
from __future__ import annotations

import typer

from service import __version__


def register(app: typer.Typer) -> None:
    @app.command("version")
    def version() -> None:
        """Print Wallbuilder's version."""
        typer.echo(__version__)
