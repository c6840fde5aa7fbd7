"""``wallbuilder db upgrade`` / ``wallbuilder db current``: the Alembic migrations."""
from __future__ import annotations

import typer
from rich.console import Console

db_app = typer.Typer(help="The service database (Alembic migrations).", no_args_is_help=True)


@db_app.command("upgrade")
def upgrade(revision: str = typer.Argument("head", help="target revision")) -> None:
    """Apply the migrations to DATABASE_URL (default: var/wallbuilder.db)."""
    from service.migrate import upgrade as do_upgrade
    from service.settings import get_settings

    url = get_settings().database_url
    rev = do_upgrade(url, revision)
    Console().print(f"database [bold]{_safe(url)}[/] at revision [bold]{rev}[/]", highlight=False)


@db_app.command("current")
def current() -> None:
    """Print the database's current revision."""
    from service.migrate import current as cur
    from service.settings import get_settings

    Console().print(cur(get_settings().database_url) or "(not migrated)")


@db_app.command("revision")
def revision(message: str = typer.Option(..., "-m", "--message", help="what the migration changes")) -> None:
    """Autogenerate a migration from the models (service and catalogue) against DATABASE_URL,
    which must be at head. Review the file it writes under service/migrations/versions/."""
    from alembic import command

    from service.migrate import alembic_config
    from service.settings import get_settings

    command.revision(alembic_config(get_settings().database_url), message=message, autogenerate=True)


def _safe(url: str) -> str:
    """The URL without a password."""
    from sqlalchemy.engine import make_url

    return make_url(url).render_as_string(hide_password=True)


def register(app: typer.Typer) -> None:
    app.add_typer(db_app, name="db")
