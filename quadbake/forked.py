"""Worker processes by fork, and what they share: memory, a lock with a bell for each, and a pipe
back to the parent for each.

The standard library's multiprocessing does all this too, but its import, its shared objects and
its start-up cost a batch about 10 ms before the first worker bakes (of a 0.7 s batch), where
these system calls take about 2 ms.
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
import time

from . import interrupts

_LENGTH = struct.Struct("<Q")  # of each message on a pipe, before its pickle
STOP_WAIT_S = 10.0  # for stopped workers to unwind before they are killed


def can_fork() -> bool:
    return hasattr(os, "fork")


def shared_memory(size: int) -> memoryview:
    """Zeroed bytes that the processes forked afterwards share with this one."""
    return memoryview(mmap.mmap(-1, max(size, 1)))


class Lock:
    """A lock between processes forked after it is made, with a bell for each of its `members`
    (numbered from 0) to wait on.

    A POSIX record lock on a file of its own: held by a process, not inherited by its forks, and
    let go by the kernel when its holder dies. A member waits on a pipe of its own, so that a
    ring meant for one cannot wake another.
    """

    def __init__(self, path: str, members: int):
        self._file = os.open(path, os.O_RDWR | os.O_CREAT, 0o600)
        self._waiting = shared_memory(members)  # 1 where that member waits
        self._bells = [os.pipe() for _ in range(members)]
        for reader, _ in self._bells:
            os.set_blocking(reader, False)

    def __enter__(self) -> Lock:
        fcntl.lockf(self._file, fcntl.LOCK_EX)
        return self

    def __exit__(self, *_exception) -> None:
        fcntl.lockf(self._file, fcntl.LOCK_UN)

    def wait(self, member: int, timeout_s: float) -> None:
        """Let go of the lock until this member's bell rings or `timeout_s` passes, then take it
        again (held on entry)."""
        reader = self._bells[member][0]
        self._waiting[member] = 1
        self.__exit__()
        try:
            select.select([reader], [], [], timeout_s)
        finally:
            self.__enter__()
            self._waiting[member] = 0
            try:
                os.read(reader, 64)  # this wait's ring, if it came: not the next wait's
            except BlockingIOError:
                pass

    def ring(self) -> None:
        """Wake every member that waits (lock held)."""
        for member, waiting in enumerate(self._waiting):
            if waiting:
                self._waiting[member] = 0
                os.write(self._bells[member][1], b"\0")

    def close(self) -> None:
        """Close this process's file and pipes of the lock (each fork has its own)."""
        os.close(self._file)
        for pipe in self._bells:
            for end in pipe:
                os.close(end)


class Worker:
    """A forked process, as its parent sees it."""

    def __init__(self, pid: int, reader: int):
        self.pid = pid
        self.reader = reader  # the parent's end of the worker's pipe; -1 once closed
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
        status = interrupts.exit_status(stop)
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
                worker.reader = -1
                worker.exit_code = _exit_code(worker)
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
    """SIGTERM every worker not yet ended and wait for them all: STOP_WAIT_S at most, then
    SIGKILL (a worker that lost the SIGTERM, in code that loses exceptions, would bake on)."""
    for worker in workers:
        if worker.exit_code is None:
            _signal(worker, signal.SIGTERM)
    deadline = time.monotonic() + STOP_WAIT_S
    for worker in workers:
        while worker.exit_code is None and time.monotonic() < deadline:
            worker.exit_code = _exit_code(worker, os.WNOHANG)
            if worker.exit_code is None:
                time.sleep(0.005)
        if worker.exit_code is None:
            _signal(worker, signal.SIGKILL)
            worker.exit_code = _exit_code(worker)
        if worker.reader >= 0:
            os.close(worker.reader)
            worker.reader = -1


def _signal(worker: Worker, number: int) -> None:
    try:
        os.kill(worker.pid, number)
    except ProcessLookupError:  # ended, not yet waited for
        pass


def _exit_code(worker: Worker, options: int = 0) -> int | None:
    """Its exit code once it has ended (None for os.WNOHANG while it runs); a worker already
    waited for by a `receive` that was stopped before it kept the code ends with 0."""
    try:
        pid, status = os.waitpid(worker.pid, options)
    except ChildProcessError:
        return 0
    return os.waitstatus_to_exitcode(status) if pid else None
