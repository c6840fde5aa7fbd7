"""The operator console: static assets shipped in ``service/static`` and served at ``/``.

The page uses only the public ``/v1`` API (the browser sends the API key as a Bearer token);
nothing here touches the database. The 3D view's bundle (``static/vendor/viewer.js``) is built
from ``console/`` with ``make console`` (npm: three.js + esbuild) and committed, so running the
service needs no Node.js and nothing is fetched at run time.
"""
from __future__ import annotations

from pathlib import Path

from fastapi import FastAPI
from fastapi.responses import FileResponse
from fastapi.staticfiles import StaticFiles

STATIC_DIR = Path(__file__).resolve().parent / "static"


def mount_console(app: FastAPI) -> None:
    """Serve the console page at ``/`` and its assets under ``/console/``."""
    app.mount("/console", StaticFiles(directory=STATIC_DIR), name="console")

    @app.get("/", include_in_schema=False)
    def console_page() -> FileResponse:
        return FileResponse(STATIC_DIR / "index.html", media_type="text/html",
                            headers={"Cache-Control": "no-cache"})
