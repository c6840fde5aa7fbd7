"""A transient rich progress bar around one pipeline call (``wallbuilder plan`` / ``simulate``)."""
from __future__ import annotations

from typing import Callable, TypeVar

from rich.console import Console
from rich.progress import BarColumn, Progress, TextColumn, TimeElapsedColumn

T = TypeVar("T")


def with_progress(console: Console, label: str, quiet: bool, run: Callable[..., T]) -> T:
    """``run(progress=...)`` with a bar fed by the pipeline's ``progress(stage, done, total)``
    callback (its stage as the bar's label); ``run()`` alone when ``quiet``."""
    if quiet:
        return run()
    with Progress(TextColumn("{task.description}"), BarColumn(), TimeElapsedColumn(),
                  console=console, transient=True) as bar:
        task = bar.add_task(label, total=None)

        def progress(stage: str, done: int, total: int) -> None:
            bar.update(task, description=stage, completed=done, total=total or None)

        return run(progress=progress)
