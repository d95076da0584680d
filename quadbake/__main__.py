"""The `quadbake` command's start (the console script's and `python -m quadbake`'s).

Ctrl-C and SIGTERM wait from here until the command's modules are imported. CPython drops a
KeyboardInterrupt raised in the callback that frees an import's module lock (it prints it as
ignored and goes on), so a Ctrl-C in the first few hundred milliseconds, while about 130 modules
import, could be lost and a batch run to its end. Blocked, it arrives once they are in place,
where the command answers it. Only `signal` is imported first; what runs before this module
(the interpreter's start, the console script, quadbake/__init__.py) cannot be held.
"""

import signal


def run() -> None:
    start_mask = None
    if hasattr(signal, "pthread_sigmask"):  # not on Windows: there, as it was
        start_mask = signal.pthread_sigmask(signal.SIG_BLOCK, {signal.SIGINT, signal.SIGTERM})
    from . import cli
    cli.run(start_mask)


if __name__ == "__main__":
    run()
