"""``wallbuilder keys create --tenant NAME [--admin]`` and ``wallbuilder keys dev``."""
from __future__ import annotations

import os

import typer
from rich.console import Console

keys_app = typer.Typer(help="API keys (stored hashed; a new key is printed once).", no_args_is_help=True)

DEV_TENANT = "dev"


@keys_app.command("create")
def create(
    tenant: str = typer.Option(..., "--tenant", help="tenant name (created if new)"),
    admin: bool = typer.Option(False, "--admin", help="may write the materials catalogue"),
    quiet: bool = typer.Option(False, "--quiet", "-q", help="print only the key"),
) -> None:
    """Create an API key for TENANT and print it (it cannot be shown again)."""
    from service import crud
    from service.db import session_scope
    from service.settings import get_settings

    with session_scope(get_settings().database_url) as s:
        _, plain = crud.create_api_key(s, tenant, admin=admin)
    if quiet:
        typer.echo(plain)
    else:
        Console().print(f"API key for tenant [bold]{tenant}[/]{' (admin)' if admin else ''}:\n{plain}\n"
                        "Store it now: only its hash is kept.", highlight=False)


@keys_app.command("list")
def list_keys(tenant: str = typer.Option(None, "--tenant", help="only this tenant's keys")) -> None:
    """List API keys: id, tenant, prefix, admin, created, revoked (never the keys themselves)."""
    from rich.table import Table

    from service import crud
    from service.db import session_scope
    from service.settings import get_settings

    table = Table("id", "tenant", "prefix", "admin", "created (UTC)", "revoked (UTC)")
    with session_scope(get_settings().database_url) as s:
        for key, name in crud.list_api_keys(s, tenant):
            table.add_row(key.id, name, key.prefix, "yes" if key.admin else "",
                          f"{key.created_at:%Y-%m-%d %H:%M:%S}",
                          f"{key.revoked_at:%Y-%m-%d %H:%M:%S}" if key.revoked_at else "")
    Console(width=140).print(table)


@keys_app.command("revoke")
def revoke(key: str = typer.Argument(..., help="the key's id (from `keys list`) or its prefix, wb_xxxxxxx")) -> None:
    """Revoke an API key. It stops working at once for new connections to a server that has
    not seen it, and within REVOKE_DELAY_S (5 s) in running servers that have it cached."""
    from motion.errors import WallbuilderError
    from service import crud
    from service.db import session_scope
    from service.security import REVOKE_DELAY_S
    from service.settings import get_settings

    try:
        with session_scope(get_settings().database_url) as s:
            row = crud.revoke_api_key(s, key)
            kid, prefix = row.id, row.prefix
    except WallbuilderError as exc:
        Console(stderr=True).print(f"[bold red]error[/]: {exc.message}", highlight=False)
        raise typer.Exit(2)
    Console().print(f"revoked key {kid} ({prefix}...); running servers drop it within {REVOKE_DELAY_S:g} s",
                    highlight=False)


@keys_app.command("dev")
def dev() -> None:
    """On first start, create the development tenant and an admin key (kept in var/dev-api-key);
    print how to use it."""
    from service import crud
    from service.db import session_scope
    from service.settings import get_settings

    settings = get_settings()
    path = settings.var_dir / "dev-api-key"
    key = path.read_text().strip() if path.exists() else ""
    if key:
        with session_scope(settings.database_url) as s:
            if crud.principal_for_key(s, key) is None:
                key = ""
    if not key:
        with session_scope(settings.database_url) as s:
            _, key = crud.create_api_key(s, DEV_TENANT, admin=True)
        path.parent.mkdir(parents=True, exist_ok=True)
        fd = os.open(path, os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o600)
        with os.fdopen(fd, "w") as f:
            f.write(key + "\n")
    base = f"http://{settings.host}:{settings.port}"
    auth = f"-H 'Authorization: Bearer {key}'"
    Console(soft_wrap=True).print(
        f"development tenant [bold]{DEV_TENANT}[/], admin key (kept in {path}):\n  {key}\n"
        f"try:\n"
        f"  curl {base}/v1/health\n"
        f"  curl {auth} -F file=@data/walls/room.json {base}/v1/plans          # -> plan id\n"
        f"  curl {auth} -H 'Content-Type: application/json' -d '{{\"plan_id\": \"<id>\", \"kind\": \"plan\"}}' "
        f"{base}/v1/jobs   # -> job id\n"
        f"  curl {auth} {base}/v1/jobs/<job id>/events     # follow it; then .../result, .../artifacts\n"
        f"  API docs: {base}/docs    console: {base}/", highlight=False, markup=True)


def register(app: typer.Typer) -> None:
    app.add_typer(keys_app, name="keys")
