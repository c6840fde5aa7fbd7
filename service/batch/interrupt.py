"""Ctrl-C during a batch is a request to stop, read by the runner between its steps, not an
exception raised wherever the main thread happens to be.

Python turns SIGINT into ``KeyboardInterrupt`` at the next bytecode boundary of the main thread:
half way through SQLAlchemy's connection check-in (whose queue's ``Condition.__enter__`` can
return the exception with the pool's lock taken and never released), through rich's progress
bookkeeping, or between writing a file and renaming it. The batch's clean-up then runs on that
broken state, and can wait on it for ever. While a batch runs, :class:`StopRequest` handles the
first SIGINT by setting a flag (nothing else: a signal handler that takes a lock can deadlock
with the code it interrupted); the runner reads the flag between polls (``POLL_S``), cancels the
jobs still running and shuts its engine down. A second SIGINT raises ``KeyboardInterrupt`` as
usual (the user insists); the CLI's exit timer (:func:`exit_after`) ends the process at the
latest a fixed time after the first.

The handler is installed only in the main thread and only over Python's own default handler: a
caller that ignores SIGINT, or handles it itself, keeps its choice.
"""
from __future__ import annotations

import os
import signal
import threading
from types import FrameType


class StopRequest:
    """Set by the first SIGINT while active (``with StopRequest() as stop:``), or by
    :meth:`request`; ``requested`` is read by the batch between steps."""

    def __init__(self) -> None:
        self.requested = False
        self.signals = 0  # SIGINTs received while active
        self._previous = None
        self._installed = False

    def request(self) -> None:
        self.requested = True

    def _on_sigint(self, signum: int, frame: FrameType | None) -> None:
        self.signals += 1
        if self.requested:  # the second Ctrl-C: the usual KeyboardInterrupt
            raise KeyboardInterrupt
        self.requested = True

    def __enter__(self) -> StopRequest:
        if (threading.current_thread() is threading.main_thread()
                and signal.getsignal(signal.SIGINT) is signal.default_int_handler):
            self._previous = signal.signal(signal.SIGINT, self._on_sigint)
            self._installed = True
        return self

    def __exit__(self, *exc) -> None:
        if self._installed:
            signal.signal(signal.SIGINT, self._previous)
            self._installed = False


def exit_after(seconds: float, message: str = "interrupted: clean-up did not finish, exiting\n") -> threading.Timer:
    """End the process (exit status 1) in ``seconds`` unless it ended before: a daemon timer,
    the last resort after Ctrl-C whatever the clean-up waits for. It writes ``message`` to file
    descriptor 2 itself: ``sys.stderr`` may be rich's redirection, whose console lock the stuck
    main thread may hold."""

    def hard_exit() -> None:
        try:
            os.write(2, message.encode())
        finally:
            os._exit(1)

    timer = threading.Timer(seconds, hard_exit)
    timer.daemon = True
    timer.start()
    return timer
