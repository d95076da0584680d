"""A batch's jobs on several processes, with usd-core imported once.

usd-core takes about 0.15 s to import and 0.03 s more for its first file. In a plain process
pool every worker pays that at the same moment, so all of it lands on the batch's wall time.
Here the parent forks one "quick" worker first, which starts baking at once while the parent
imports the slow-starting writers (export.Format.slow_start); the other, "slow", workers are
forked after that and inherit the import. The quick worker bakes each job it takes and writes
its other outputs, then hands the job, clips and all, to the slow workers for the slow-starting
outputs. Those take handed jobs before new ones, and whole jobs when none is waiting, so the
load evens out. A batch with no slow-starting output has quick workers only.

Fork is what passes the import on; where there is none, a plain pool does the batch.
"""

from __future__ import annotations

import multiprocessing
import os
import pickle
import queue
import shutil
import signal
import sys
import tempfile
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass
from functools import partial
from multiprocessing import connection
from pathlib import Path
from typing import Any

from . import bake, batch, export, interrupts
from .errors import QuadbakeError

# Handed jobs wait as files; past this many bytes of them, the quick worker writes the slow
# outputs itself (paying the import once: a clip that large bakes for longer than that).
MOST_BYTES_HANDED = 64 * 2**20


def can_fork() -> bool:
    return "fork" in multiprocessing.get_all_start_methods()


def run_all(jobs: list[batch.Job], workers: int, skeleton_name: str, settings: bake.Settings,
            options: export.Options, measure: bool, tolerance_m: float | None):
    """Outcomes of every job in order, as they finish, on `workers` (>= 2) processes."""
    if not can_fork():
        yield from _run_in_pool(jobs, workers, skeleton_name, settings, options, measure,
                                tolerance_m)
        return
    slow = sorted({name for job in jobs for _, name in job.outputs
                   if export.FORMATS[name].slow_start})
    quick_workers = 1 if slow else workers
    context = multiprocessing.get_context("fork")
    processes, readers = [], []
    with tempfile.TemporaryDirectory(prefix="quadbake-") as folder:
        shared = _Shared(jobs, skeleton_name, settings, options, measure, tolerance_m,
                         slow_workers=workers - quick_workers, parent_pid=os.getpid(),
                         folder=Path(folder), next_job=context.Value("q", 0),
                         bytes_handed=context.Value("q", 0), handed=context.Queue())

        def fork(role) -> None:
            reader, writer = context.Pipe(duplex=False)
            # The worker closes every reader it inherits, so that a parent gone leaves its pipe
            # with no reader (BrokenPipeError) rather than one nobody reads (a hang when full).
            process = context.Process(target=_worker,
                                      args=(role, shared, writer, (*readers, reader)))
            process.start()
            writer.close()  # the worker's end: closed here, so later forks do not hold it
            processes.append(process)
            readers.append(reader)

        try:
            with interrupts.held():  # fork's hooks, like usd-core's import, lose a Ctrl-C
                for _ in range(quick_workers):
                    fork(_quick)
                for name in slow:  # while the quick worker bakes
                    export.import_writer(name)
                for _ in range(workers - quick_workers):
                    fork(_slow)
            yield from _collect(len(jobs), dict(zip(readers, processes)))
            for process in processes:
                process.join()
        finally:
            # After a Ctrl-C, a SIGTERM or a worker's failure, stop the others (a second Ctrl-C
            # waits): SIGTERM unwinds a worker, so write_atomically removes a file it had begun.
            with interrupts.held():
                for process in processes:
                    if process.is_alive():
                        process.terminate()
                for process in processes:
                    process.join()


@dataclass(frozen=True)
class _Shared:
    """What every worker inherits at fork: the batch, and where the workers meet."""

    jobs: list[batch.Job]
    skeleton_name: str
    settings: bake.Settings
    options: export.Options
    measure: bool
    tolerance_m: float | None
    slow_workers: int
    parent_pid: int
    # Each handed job's batch.Started as <index>.pickle: through the queue's pipe, 64 KB at a
    # time, a clip cost both ends a process switch and a wait for the GIL at every chunk.
    folder: Path
    next_job: Any  # multiprocessing.Value: the index of the first job nobody has taken
    bytes_handed: Any  # multiprocessing.Value: of the clips in `folder`
    handed: Any  # multiprocessing.Queue: each handed job's index, then None per slow worker

    def take(self) -> int | None:
        with self.next_job.get_lock():
            index = self.next_job.value
            self.next_job.value += 1
        return index if index < len(self.jobs) else None

    def start(self, index: int) -> batch.Started:
        return batch.start(self.jobs[index], self.skeleton_name, self.settings, self.options,
                           self.measure, self.tolerance_m)

    def finish(self, started: batch.Started) -> batch.Outcome:
        return batch.finish(started, self.options, self.tolerance_m)

    def hand_over(self, index: int, started: batch.Started) -> bool:
        """Leave a started job to the slow workers, unless too many bytes wait already or the
        file cannot be written (a full temporary folder)."""
        with self.bytes_handed.get_lock():
            if self.bytes_handed.value + started.clip_bytes > MOST_BYTES_HANDED:
                return False
            self.bytes_handed.value += started.clip_bytes
        path = self.folder / f"{index}.pickle"
        try:
            path.write_bytes(pickle.dumps(started, protocol=5))
        except OSError:
            path.unlink(missing_ok=True)
            with self.bytes_handed.get_lock():
                self.bytes_handed.value -= started.clip_bytes
            return False
        self.handed.put(index)
        return True

    def take_over(self, index: int) -> batch.Outcome:
        path = self.folder / f"{index}.pickle"
        try:
            started = pickle.loads(path.read_bytes())
        except OSError as error:
            return batch.Outcome(self.jobs[index], (), (), (),
                                 f"{path}: cannot read the job handed over ({error.strerror})")
        path.unlink()
        with self.bytes_handed.get_lock():
            self.bytes_handed.value -= started.clip_bytes
        return self.finish(started)


def _quick(shared: _Shared, send) -> None:
    """Take jobs until none is left, handing over each one's slow-starting outputs."""
    try:
        while (index := shared.take()) is not None:
            started = shared.start(index)
            if not (started.rest and shared.slow_workers and shared.hand_over(index, started)):
                send((index, shared.finish(started)))
    finally:  # even when stopped, so that no slow worker waits for ever
        for _ in range(shared.slow_workers):
            shared.handed.put(None)  # behind every handed job: one producer, first in first out


def _slow(shared: _Shared, send) -> None:
    """Finish handed jobs first, whole new jobs when none waits, then the rest handed."""
    while True:
        try:
            index = shared.handed.get_nowait()
        except queue.Empty:
            index = shared.take()
            if index is not None:
                send((index, shared.finish(shared.start(index))))
                continue
            index = shared.handed.get()
        if index is None:  # the quick worker has taken its last job
            return
        send((index, shared.take_over(index)))


def _worker(role, shared: _Shared, writer: connection.Connection, inherited_readers) -> None:
    # Ctrl-C reaches the whole process group; the parent alone answers it, with SIGTERM, which
    # unwinds a worker like an exception. Each outcome goes back as (job index, batch.Outcome).
    for reader in inherited_readers:
        reader.close()
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, interrupts.exit_on_terminate)
    interrupts.release()
    try:
        interrupts.stop_with_parent(shared.parent_pid)
        role(shared, writer.send)
    except BrokenPipeError:  # the parent is gone: nobody wants the rest
        sys.exit(1)
    finally:
        if os.getppid() != shared.parent_pid:  # nor will it remove the handed jobs
            shutil.rmtree(shared.folder, ignore_errors=True)
    writer.close()


def _collect(count: int, live: dict):
    """Outcomes in job order from the workers' pipes (reader -> process)."""
    waiting: dict[int, batch.Outcome] = {}
    next_index = 0

    def unfinished() -> str:
        return f"{count - next_index - len(waiting)} of {count} jobs unfinished"

    while next_index < count:
        if not live:
            raise QuadbakeError(f"the batch's workers stopped with {unfinished()}")
        for reader in connection.wait(list(live)):
            try:
                index, outcome = reader.recv()
            except EOFError:  # that worker is done, or died
                process = live.pop(reader)
                process.join()
                if process.exitcode != 0:
                    how = (f"signal {-process.exitcode}" if process.exitcode < 0
                           else f"exit status {process.exitcode}")
                    raise QuadbakeError(f"a batch worker stopped ({how}) with "
                                        f"{unfinished()}") from None
                continue
            waiting[index] = outcome
        while next_index in waiting:
            yield waiting.pop(next_index)
            next_index += 1


def _run_in_pool(jobs, workers, skeleton_name, settings, options, measure, tolerance_m):
    with ProcessPoolExecutor(max_workers=workers) as pool:
        yield from pool.map(partial(batch.run, skeleton_name=skeleton_name, settings=settings,
                                    options=options, measure=measure, tolerance_m=tolerance_m),
                            jobs)
