"""``wallbuilder serve`` (the REST service) and ``wallbuilder worker`` (a Celery job worker)."""
from __future__ import annotations

import logging
import os
from typing import Optional

import typer


def _logging(level: str) -> None:
    logging.basicConfig(level=getattr(logging, level.upper(), logging.INFO),
                        format="%(asctime)s %(levelname)s %(name)s: %(message)s")


def register(app: typer.Typer) -> None:
    @app.command("serve")
    def serve(
        host: Optional[str] = typer.Option(None, help="bind address (default WALLBUILDER_HOST, 127.0.0.1)"),
        port: Optional[int] = typer.Option(None, help="port (default WALLBUILDER_PORT, 8000)"),
        engine: Optional[str] = typer.Option(None, help="job engine: local | celery (default WALLBUILDER_ENGINE)"),
        log_level: str = typer.Option("info", help="uvicorn log level"),
    ) -> None:
        """Run the REST API (one uvicorn worker; the local engine's pool lives inside it)."""
        import uvicorn

        from service.settings import get_settings

        _logging(log_level)

        if engine:
            os.environ["WALLBUILDER_ENGINE"] = engine
            get_settings.cache_clear()
        settings = get_settings()
        from service.app import create_app

        uvicorn.run(create_app(settings), host=host or settings.host, port=port or settings.port,
                    log_level=log_level, access_log=False, timeout_graceful_shutdown=5)

    @app.command("worker")
    def worker(
        concurrency: int = typer.Option(0, help="job processes (0: one per core)"),
        queue: Optional[str] = typer.Option(None, help="queue name (default WALLBUILDER_QUEUE)"),
        loglevel: str = typer.Option("INFO", help="Celery log level"),
    ) -> None:
        """Run a Celery worker for the ``celery`` engine (broker: WALLBUILDER_BROKER_URL)."""
        from service.jobs.celery_engine import worker_main
        from service.settings import get_settings

        _logging(loglevel)

        settings = get_settings()
        worker_main(concurrency or os.cpu_count() or 1, queue or settings.celery_queue, loglevel)
