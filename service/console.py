"""The operator console: static assets shipped in ``service/static`` and served at ``/``.

The page uses only the public ``/v1`` API (the browser sends the API key as a Bearer token);
nothing here touches the database. The 3D view's bundle (``static/vendor/viewer.js``) is built
from ``console/`` with ``make console`` (npm: three.js + esbuild) and committed, so running the
service needs no Node.js and nothing is fetched at run time.

Caching: the page (``/``) is ``no-cache``; it names its assets under
``/console/<hash>/...``, where ``<hash>`` is the sha256 of every file under ``static/``, and those
answers are cached for a year (``immutable``): a new release has a new hash, so a browser never
runs stale scripts and never asks twice for the same ones. ``/console/...`` without the hash
still serves the files (revalidated by ETag).
"""
from __future__ import annotations

import hashlib
from pathlib import Path

from fastapi import FastAPI
from fastapi.responses import HTMLResponse
from fastapi.staticfiles import StaticFiles

STATIC_DIR = Path(__file__).resolve().parent / "static"
IMMUTABLE = "public, max-age=31536000, immutable"


def bundle_hash(directory: Path = STATIC_DIR) -> str:
    """12 hex digits of the sha256 over the static files' relative paths and contents."""
    h = hashlib.sha256()
    for f in sorted(p for p in directory.rglob("*") if p.is_file()):
        h.update(f.relative_to(directory).as_posix().encode() + b"\0" + f.read_bytes() + b"\0")
    return h.hexdigest()[:12]


class _Immutable(StaticFiles):
    """Static files under a content-hashed prefix: cached for a year."""

    def file_response(self, *args, **kwargs):
        resp = super().file_response(*args, **kwargs)
        resp.headers["Cache-Control"] = IMMUTABLE
        return resp


class _Revalidated(StaticFiles):
    def file_response(self, *args, **kwargs):
        resp = super().file_response(*args, **kwargs)
        resp.headers["Cache-Control"] = "no-cache"
        return resp


def mount_console(app: FastAPI) -> None:
    """Serve the console page at ``/`` and its assets under ``/console/<hash>/`` and ``/console/``."""
    digest = bundle_hash()
    prefix = f"/console/{digest}"
    page = (STATIC_DIR / "index.html").read_text().replace("/console/", prefix + "/")
    app.mount(prefix, _Immutable(directory=STATIC_DIR), name="console-hashed")
    app.mount("/console", _Revalidated(directory=STATIC_DIR), name="console")
    app.state.console_prefix = prefix

    @app.get("/", include_in_schema=False)
    def console_page() -> HTMLResponse:
        return HTMLResponse(page, headers={"Cache-Control": "no-cache"})
