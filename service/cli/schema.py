"""``wallbuilder schema``: print the JSON Schema of the plan format (wallbuilder/plan@1)."""
from __future__ import annotations

import json

import typer


def register(app: typer.Typer) -> None:
    @app.command("schema")
    def schema() -> None:
        """Print the JSON Schema of a wall plan document."""
        from kbts.spec import plan_json_schema

        typer.echo(json.dumps(plan_json_schema(), indent=2))
