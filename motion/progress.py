"""The progress-callback convention shared by every long operation.

A long operation accepts ``progress: Progress | None`` and calls it as
``progress(stage, done, total)``; the CLI draws it as a bar, the job engine stores it on the
job row. ``total`` may be 0 when unknown.
"""
from __future__ import annotations

from typing import Callable, Optional

Progress = Callable[[str, int, int], None]


def report(progress: Optional[Progress], stage: str, done: int, total: int) -> None:
    """Call ``progress`` if one was given."""
    if progress is not None:
        progress(stage, done, total)


Cancel = Callable[[], bool]


def check_cancel(cancel: Optional[Cancel], where: str = "") -> None:
    """Raise :class:`motion.errors.Cancelled` if ``cancel()`` says so.

    Long operations accept ``cancel: Cancel | None`` and call this between stages and items.
    """
    if cancel is not None and cancel():
        from motion.errors import Cancelled

        raise Cancelled(f"cancelled{' during ' + where if where else ''}")
