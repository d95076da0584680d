"""How a bake stops when asked to: Ctrl-C (SIGINT) and SIGTERM.

Some code loses an exception raised inside it: usd-core's module loader and Python's at-fork
hooks each report one as a warning and carry on, so a Ctrl-C arriving there would be ignored
and the bake go on. Such code runs with both signals held; they arrive when it is done.
"""

from __future__ import annotations

import signal
import sys
import threading
from contextlib import contextmanager

STOPPING = {signal.SIGINT, signal.SIGTERM}


@contextmanager
def held():
    """Within: Ctrl-C and SIGTERM wait (where the system can hold signals back)."""
    if not hasattr(signal, "pthread_sigmask"):
        yield
        return
    previous = signal.pthread_sigmask(signal.SIG_BLOCK, STOPPING)
    try:
        yield
    finally:
        signal.pthread_sigmask(signal.SIG_SETMASK, previous)


def release() -> None:
    """Let them in again in a process forked while they were held (it inherits the mask)."""
    if hasattr(signal, "pthread_sigmask"):
        signal.pthread_sigmask(signal.SIG_UNBLOCK, STOPPING)


def exit_on_terminate(signal_number: int, _frame) -> None:
    """A SIGTERM handler: unwind as an exception (so temporary files are removed), status 143."""
    sys.exit(128 + signal_number)


@contextmanager
def terminate_unwinds():
    """Within: SIGTERM (a CI job cancelled, say) raises SystemExit. Signal handlers can be set
    from the main thread only; elsewhere, as it was."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    previous = signal.signal(signal.SIGTERM, exit_on_terminate)
    try:
        yield
    finally:
        signal.signal(signal.SIGTERM, previous)
