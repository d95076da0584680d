"""Worker processes by fork, and what they share: memory, a lock with a doorbell, and a pipe back
to the parent for each.

The standard library's multiprocessing does all this too, but its import, its shared objects and
its start-up cost a batch about 10 ms before the first worker bakes (on a 0.7 s batch), where
these system calls take 1.5 ms.
"""

from __future__ import annotations

import fcntl
import mmap
import os
import pickle
import select
import signal
import struct
import sys

_LENGTH = struct.Struct("<Q")  # of each message on a pipe, before its pickle


def can_fork() -> bool:
    return hasattr(os, "fork")


def shared_memory(size: int) -> memoryview:
    """Zeroed bytes that the processes forked afterwards share with this one."""
    return memoryview(mmap.mmap(-1, max(size, 1)))


class Lock:
    """A lock between processes forked after it is made, with a doorbell for those who wait.

    A POSIX record lock on a file of its own: held by a process, not inherited by its forks, and
    let go by the kernel when its holder dies. Waiters count themselves in shared memory and
    block reading a pipe; ringing writes one byte for each of them.
    """

    def __init__(self, path: str):
        self._file = os.open(path, os.O_RDWR | os.O_CREAT, 0o600)
        self._waiting = shared_memory(8).cast("q")
        self._bell_reader, self._bell_writer = os.pipe()

    def __enter__(self) -> Lock:
        fcntl.lockf(self._file, fcntl.LOCK_EX)
        return self

    def __exit__(self, *_exception) -> None:
        fcntl.lockf(self._file, fcntl.LOCK_UN)

    def wait(self) -> None:
        """Let go of the lock until the bell rings, then take it again (held on entry)."""
        self._waiting[0] += 1
        self.__exit__()
        try:
            os.read(self._bell_reader, 1)
        finally:
            self.__enter__()

    def ring(self) -> None:
        """Wake every process that waits (lock held)."""
        if self._waiting[0]:
            os.write(self._bell_writer, b"\0" * self._waiting[0])
            self._waiting[0] = 0


class Worker:
    """A forked process, as its parent sees it."""

    def __init__(self, pid: int, reader: int):
        self.pid = pid
        self.reader = reader  # the parent's end of the worker's pipe
        self.exit_code: int | None = None  # once it has ended
        self.received = bytearray()  # of the next message, what has come so far


def start(target, *args, workers: list[Worker]) -> Worker:
    """Fork a process that calls target(send, *args), where send(message) pickles a message to
    the parent, and ends with target's exit status (1 and a traceback for an exception). The
    pipes of `workers` (forked before) are closed in it: a parent gone leaves each pipe with no
    reader, so a worker writing gets BrokenPipeError rather than hanging once the pipe is full.
    """
    reader, writer = os.pipe()
    for stream in (sys.stdout, sys.stderr):  # or the worker would write their buffers again
        stream.flush()
    pid = os.fork()
    if pid == 0:
        _run(target, args, writer, [reader] + [worker.reader for worker in workers])
    os.close(writer)
    return Worker(pid, reader)


def _run(target, args, writer: int, readers: list[int]) -> None:
    """The forked process, to its end: never back into the parent's code."""
    def send(message) -> None:
        data = pickle.dumps(message, protocol=5)
        view = memoryview(_LENGTH.pack(len(data)) + data)
        while view:
            view = view[os.write(writer, view):]

    status = 1
    try:
        for reader in readers:
            os.close(reader)
        target(send, *args)
        status = 0
    except SystemExit as stop:
        status = stop.code if isinstance(stop.code, int) else 0 if stop.code is None else 1
    except BaseException:
        import traceback  # 0.5 ms to import, for a failure
        traceback.print_exc()
    finally:
        try:
            sys.stdout.flush()
            sys.stderr.flush()
        finally:
            os._exit(status)  # not the parent's clean-up: its files and folders are its own


def receive(live: list[Worker]):
    """(worker, message) as messages arrive from the live workers, (worker, None) once a
    worker's pipe is closed and it has ended (its exit_code set; it leaves `live`)."""
    while live:
        ready, _, _ = select.select([worker.reader for worker in live], [], [])
        for worker in [worker for worker in live if worker.reader in ready]:
            data = os.read(worker.reader, 1 << 20)
            if not data:
                live.remove(worker)
                os.close(worker.reader)
                worker.exit_code = os.waitstatus_to_exitcode(os.waitpid(worker.pid, 0)[1])
                yield worker, None
                continue
            worker.received += data
            while len(worker.received) >= _LENGTH.size:
                (length,) = _LENGTH.unpack_from(worker.received)
                if len(worker.received) < _LENGTH.size + length:
                    break
                message = pickle.loads(worker.received[_LENGTH.size:_LENGTH.size + length])
                del worker.received[:_LENGTH.size + length]
                yield worker, message


def stop(workers: list[Worker]) -> None:
    """SIGTERM every worker not yet ended, and wait for them all."""
    for worker in workers:
        if worker.exit_code is None:
            try:
                os.kill(worker.pid, signal.SIGTERM)
            except ProcessLookupError:  # ended, not yet waited for
                pass
    for worker in workers:
        if worker.exit_code is None:
            worker.exit_code = os.waitstatus_to_exitcode(os.waitpid(worker.pid, 0)[1])
