"""A batch's jobs on several processes: bakes and files shared out, usd-core kept off the way.

usd-core takes about 0.15 s to import and 0.03 s more for its first file; numpy and the bake,
0.1 s. The parent plans without either (its start-up is under half a --jobs 1 batch's) and
forks every worker at once: one "quick" worker imports the bake and bakes, while the others,
"slow" ones, import the slow-starting writers (export.Format.slow_start), for which there is
nothing to write until the first bake. A batch with no slow-starting output has quick workers
only.

The workers meet at a board in shared memory: the jobs nobody has taken yet, and the state of
every job's every output. A worker takes a job, bakes it and writes its outputs one by one (a
slow worker the slow-starting ones first). It leaves on the board, with the job's clips in a
file, the outputs it cannot write (a quick worker's slow-starting ones), and all it has not
begun once another worker has nothing else to do. A worker takes outputs left on the board
before new jobs (a slow worker the slow-starting ones first). So the quick worker bakes while
the slow ones write its USD files, and at the end of a batch the workers finish within one file
of each other rather than one job.

Where there is no fork, a plain pool does the batch.
"""

from __future__ import annotations

import os
import pickle
import shutil
import signal
import sys
import tempfile
from dataclasses import dataclass, replace
from functools import partial
from pathlib import Path
from typing import BinaryIO

from . import batch, export, forked, interrupts
from .errors import QuadbakeError
from .settings import Settings

# Clips left on the board wait as files; past this many bytes of them, a quick worker writes
# the slow-starting outputs itself (paying the import once: a clip that large bakes for longer).
MOST_BYTES_LEFT = 64 * 2**20
# How often an idle worker looks whether its parent is still there, where the kernel does not
# tell it (no PR_SET_PDEATHSIG: not Linux).
IDLE_LOOK_S = 1.0

# The state of each output on the board.
KEPT = 0  # its job is untaken, or its baker holds it
LEFT = 1  # waiting for any worker that can write it; its job's clips are in the job's file
TAKEN = 2  # being written or written, or its job's bake failed

# What _Board.counts holds.
NEXT_JOB, QUICK_IDLE, SLOW_IDLE, BYTES_LEFT = range(4)


def run_all(jobs: list[batch.Job], workers: int, skeleton_name: str, settings: Settings,
            options: export.Options, measure: bool, tolerance_m: float | None):
    """Outcomes of every job in order, as they finish, on `workers` (>= 2) processes."""
    if not forked.can_fork():
        yield from _run_in_pool(jobs, workers, skeleton_name, settings, options, measure,
                                tolerance_m)
        return
    started: list[forked.Worker] = []
    with tempfile.TemporaryDirectory(prefix="quadbake-") as folder:
        board = _board(jobs, workers, skeleton_name, settings, options, measure, tolerance_m,
                       Path(folder))
        try:
            with interrupts.held():  # fork's hooks lose a Ctrl-C
                for member in range(workers):
                    started.append(forked.start(_worker, board, member, workers=started))
            yield from _collect(board, list(started))
        finally:
            # After a Ctrl-C, a SIGTERM or a worker's failure, stop the others (a second Ctrl-C
            # waits): SIGTERM unwinds a worker, so write_atomically removes a file it had begun.
            try:
                with interrupts.held():
                    forked.stop(started)
            finally:
                board.lock.close()


@dataclass(frozen=True)
class _Board:
    """What every worker inherits at fork: the batch, and the board where the workers meet.

    Outputs are numbered job by job in the jobs' order of outputs ("slots"); workers are the
    lock's members, numbered from 0, the quick ones first. Everything shared is read and changed
    with `lock` held; its bells wake idle workers.
    """

    jobs: list[batch.Job]
    skeleton_name: str
    settings: Settings
    options: export.Options
    measure: bool
    tolerance_m: float | None
    parent_pid: int
    folder: Path  # <job>.pickle: the job's batch.Baked while outputs of it are left
    first_slot: list[int]  # of each job, and one past the last slot
    slot_job: list[int]
    slot_is_slow: list[bool]  # slow-starting format
    slow_formats: list[str]  # each slow worker imports their writers first
    quick_workers: int
    lock: forked.Lock
    states: memoryview  # KEPT, LEFT or TAKEN, for every slot
    # [the index of the first job nobody has taken, quick workers idle, slow workers idle,
    # bytes of the job files in `folder`]
    counts: memoryview
    file_bytes: memoryview  # of each job's file, 0 while it has none

    def writes_slow(self, member: int) -> bool:
        return member >= self.quick_workers

    def output(self, slot: int) -> tuple[Path, str]:
        job = self.slot_job[slot]
        return self.jobs[job].outputs[slot - self.first_slot[job]]

    def job_slots(self, job: int) -> range:
        return range(self.first_slot[job], self.first_slot[job + 1])

    def job_file(self, job: int) -> Path:
        return self.folder / f"{job}.pickle"

    def next_task(self, member: int) -> tuple | None:
        """What this worker does next: ("write", slot, its job's file opened or why it could
        not be) for an output left on the board, else ("bake", job) for a job nobody has taken;
        None when nothing is left. Waits while a baker may yet leave an output this worker
        can write."""
        writes_slow = self.writes_slow(member)
        with self.lock:
            while True:
                slot = self._left_slot(writes_slow)
                if slot is not None:
                    self.states[slot] = TAKEN
                    return "write", slot, self._open_job_file(self.slot_job[slot])
                if self.counts[NEXT_JOB] < len(self.jobs):
                    self.counts[NEXT_JOB] += 1
                    return "bake", self.counts[NEXT_JOB] - 1
                if not self._may_be_left(writes_slow):
                    return None
                idle = SLOW_IDLE if writes_slow else QUICK_IDLE
                self.counts[idle] += 1
                self.lock.wait(member, IDLE_LOOK_S)
                self.counts[idle] -= 1
                interrupts.exit_if_orphaned(self.parent_pid)

    def someone_idle_for(self, slots: list[int]) -> bool:
        """Is a worker waiting that could write one of these?"""
        with self.lock:
            return self.counts[SLOW_IDLE] > 0 or (self.counts[QUICK_IDLE] > 0 and not all(
                self.slot_is_slow[slot] for slot in slots))

    def leave(self, job: int, baked: batch.Baked, slots: list[int]) -> bool:
        """Put these outputs on the board, with the job's file written first where it has none;
        False (the baker keeps them) when that would pass MOST_BYTES_LEFT or the file cannot be
        written (a full temporary folder)."""
        written = 0  # bytes of the job's file, where this call writes it
        if not self.file_bytes[job]:
            with self.lock:  # before pickling: the clips' arrays are most of the file
                if self.counts[BYTES_LEFT] + _clip_bytes(baked) > MOST_BYTES_LEFT:
                    return False
            data = pickle.dumps(baked, protocol=5)
            try:
                self.job_file(job).write_bytes(data)
            except OSError:
                self.job_file(job).unlink(missing_ok=True)
                return False
            written = len(data)
        with self.lock:
            if written:
                self.counts[BYTES_LEFT] += written
                self.file_bytes[job] = written
            for slot in slots:
                self.states[slot] = LEFT
            self._wake_the_idle()
        return True

    def keep(self, slot: int) -> None:
        """The baker writes this output itself."""
        with self.lock:
            self.states[slot] = TAKEN
            self._forget_if_done(self.slot_job[slot])
            self._wake_the_idle()  # one waiting for it may stop

    def drop(self, job: int) -> None:
        """A failed bake: none of its outputs will be written."""
        with self.lock:
            for slot in self.job_slots(job):
                self.states[slot] = TAKEN
            self._wake_the_idle()

    def _left_slot(self, writes_slow: bool) -> int | None:
        # Outputs are left a few at a time, so finding the first in the bytes is quick.
        states, found = bytes(self.states), None
        slot = states.find(LEFT)
        while slot >= 0:
            if self.slot_is_slow[slot] == writes_slow:
                return slot  # only a slow worker can take a slow one; take those first
            if writes_slow and found is None:
                found = slot
            slot = states.find(LEFT, slot + 1)
        return found

    def _may_be_left(self, writes_slow: bool) -> bool:
        """Does a taken job's baker still hold an output this worker could write?"""
        states = bytes(self.states[:self.first_slot[self.counts[NEXT_JOB]]])
        slot = states.find(KEPT)
        while slot >= 0:
            if writes_slow or not self.slot_is_slow[slot]:
                return True
            slot = states.find(KEPT, slot + 1)
        return False

    def _open_job_file(self, job: int) -> BinaryIO | str:
        path = self.job_file(job)
        try:
            file = path.open("rb")
        except OSError as error:
            file = f"{path}: cannot read the job left on the board ({error.strerror})"
        self._forget_if_done(job)  # an open file stays readable
        return file

    def _forget_if_done(self, job: int) -> None:
        """Remove the job's file once none of its outputs is kept or left."""
        slots = self.job_slots(job)
        if not self.file_bytes[job] or \
                bytes(self.states[slots.start:slots.stop]).count(TAKEN) < len(slots):
            return
        self.counts[BYTES_LEFT] -= self.file_bytes[job]
        self.file_bytes[job] = 0
        self.job_file(job).unlink(missing_ok=True)

    def _wake_the_idle(self) -> None:
        if self.counts[QUICK_IDLE] or self.counts[SLOW_IDLE]:
            self.lock.ring()


def _clip_bytes(baked: batch.Baked) -> int:
    return sum(clip.times.nbytes + clip.local_translations.nbytes + clip.local_rotations.nbytes
               for clip in baked.clips + (baked.reduced or ()))


def _board(jobs: list[batch.Job], workers: int, skeleton_name: str, settings: Settings,
           options: export.Options, measure: bool, tolerance_m: float | None,
           folder: Path) -> _Board:
    first_slot, slot_job, slot_is_slow, slow_formats = [0], [], [], set()
    for index, job in enumerate(jobs):
        first_slot.append(first_slot[-1] + len(job.outputs))
        slot_job.extend([index] * len(job.outputs))
        for _, name in job.outputs:
            slot_is_slow.append(export.FORMATS[name].slow_start)
            if slot_is_slow[-1]:
                slow_formats.add(name)
    return _Board(jobs, skeleton_name, settings, options, measure, tolerance_m, os.getpid(),
                  folder, first_slot, slot_job, slot_is_slow, sorted(slow_formats),
                  quick_workers=1 if slow_formats else workers,
                  lock=forked.Lock(str(folder / "board.lock"), workers),
                  states=forked.shared_memory(len(slot_job)),
                  counts=forked.shared_memory(4 * 8).cast("q"),
                  file_bytes=forked.shared_memory(8 * len(jobs)).cast("q"))


def _work(board: _Board, member: int, send) -> None:
    """Take tasks from the board until none is left. Each result goes back as ("baked", job,
    its batch.Baked without clips) or ("wrote", slot, the error line or None)."""
    while (task := board.next_task(member)) is not None:
        if task[0] == "bake":
            _bake(board, task[1], member, send)
            continue
        _, slot, file = task
        if isinstance(file, str):
            send(("wrote", slot, file))
            continue
        with file:
            baked = pickle.load(file)
        send(("wrote", slot, batch.write_output(baked, board.output(slot), board.options)))


def _bake(board: _Board, job: int, member: int, send) -> None:
    """Bake a job and write its outputs (a slow worker the slow-starting ones first), leaving
    on the board those this worker cannot write and, once another worker is idle, the rest."""
    baked = batch.bake_job(board.jobs[job], board.skeleton_name, board.settings, board.measure,
                           board.tolerance_m)
    send(("baked", job, replace(baked, rig=None, clips=(), reduced=None)))
    if baked.error is not None:
        board.drop(job)
        return
    slots = list(board.job_slots(job))
    if board.writes_slow(member):
        slots.sort(key=lambda slot: not board.slot_is_slow[slot])
    else:
        slow = [slot for slot in slots if board.slot_is_slow[slot]]
        if slow and board.leave(job, baked, slow):
            slots = [slot for slot in slots if slot not in slow]
    for position, slot in enumerate(slots):
        rest = slots[position:]
        if board.someone_idle_for(rest) and board.leave(job, baked, rest):
            return
        board.keep(slot)
        send(("wrote", slot, batch.write_output(baked, board.output(slot), board.options)))


def _worker(send, board: _Board, member: int) -> None:
    # Ctrl-C reaches the whole process group; the parent alone answers it, with SIGTERM, which
    # unwinds a worker like an exception.
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, interrupts.exit_on_terminate)
    interrupts.release()
    try:
        interrupts.stop_with_parent(board.parent_pid)
        if board.writes_slow(member):  # while the quick worker bakes
            for name in board.slow_formats:
                export.import_writer(name)
        _work(board, member, send)
    except BrokenPipeError:  # the parent is gone: nobody wants the rest
        sys.exit(1)
    finally:
        if os.getppid() != board.parent_pid:  # nor will it remove the jobs' files
            shutil.rmtree(board.folder, ignore_errors=True)


def _collect(board: _Board, live: list[forked.Worker]):
    """Outcomes in job order from the workers' messages."""
    count = len(board.jobs)
    baked: dict[int, batch.Baked] = {}
    errors: dict[int, str | None] = {}  # of each slot written or failed
    next_index = 0

    def done(job: int) -> bool:
        return job in baked and (baked[job].error is not None or all(
            slot in errors for slot in board.job_slots(job)))

    def unfinished() -> str:
        left = sum(not done(job) for job in range(next_index, count))
        return f"{left} of {count} jobs unfinished"

    for worker, message in forked.receive(live):
        if message is None:  # that worker is done, or died
            if worker.exit_code != 0:
                how = (f"signal {-worker.exit_code}" if worker.exit_code < 0
                       else f"exit status {worker.exit_code}")
                raise QuadbakeError(f"a batch worker stopped ({how}) with {unfinished()}")
            continue
        kind, index, result = message
        (baked if kind == "baked" else errors)[index] = result
        while next_index < count and done(next_index):
            yield batch.outcome(baked.pop(next_index), tuple(
                errors.pop(slot, None) for slot in board.job_slots(next_index)))
            next_index += 1
    if next_index < count:
        raise QuadbakeError(f"the batch's workers stopped with {unfinished()}")


def _run_in_pool(jobs, workers, skeleton_name, settings, options, measure, tolerance_m):
    from concurrent.futures import ProcessPoolExecutor  # 7 ms to import: only without fork
    with ProcessPoolExecutor(max_workers=workers) as pool:
        yield from pool.map(partial(batch.run, skeleton_name=skeleton_name, settings=settings,
                                    options=options, measure=measure, tolerance_m=tolerance_m),
                            jobs)
