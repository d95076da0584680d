"""Worker processes by fork (quadbake/forked.py): messages back, exit statuses, the lock and its
bell, and stopping."""

from __future__ import annotations

import os
import signal
import time

from quadbake import forked


def received(workers):
    """Every message from every worker, then each worker ended."""
    return [(worker.pid, message) for worker, message in forked.receive(list(workers))]


def test_messages_arrive_whole_and_in_order_then_the_end():
    def target(send):
        send("first")
        send(bytes(3 * 2**20))  # far more than a pipe holds
        send(("last", 3))

    worker = forked.start(target, workers=[])
    assert received([worker]) == [(worker.pid, "first"), (worker.pid, bytes(3 * 2**20)),
                                  (worker.pid, ("last", 3)), (worker.pid, None)]
    assert worker.exit_code == 0


def test_a_failing_worker_ends_with_its_status_and_a_traceback(capfd):
    def fails(send):
        raise ValueError("no good")

    def exits(send):
        raise SystemExit(7)

    workers = [forked.start(fails, workers=[])]
    workers.append(forked.start(exits, workers=workers))
    received(workers)
    assert [worker.exit_code for worker in workers] == [1, 7]
    assert "ValueError: no good" in capfd.readouterr().err


def test_the_lock_keeps_out_another_process_until_let_go(tmp_path):
    lock = forked.Lock(str(tmp_path / "lock"))

    def target(send):
        with lock:
            send(time.monotonic())

    with lock:
        worker = forked.start(target, workers=[])
        time.sleep(0.1)
        let_go = time.monotonic()
    (_, taken), _ = received([worker])
    assert taken >= let_go


def test_the_bell_wakes_a_waiting_process(tmp_path):
    lock = forked.Lock(str(tmp_path / "lock"))
    counts = forked.shared_memory(8).cast("q")

    def target(send):
        with lock:
            counts[0] = 1
            while counts[0] != 2:
                lock.wait()
        send("woken")

    worker = forked.start(target, workers=[])
    deadline = time.monotonic() + 30
    while True:  # until the worker waits
        with lock:
            if counts[0] == 1 and lock._waiting[0] == 1:
                counts[0] = 2
                lock.ring()
                break
        assert time.monotonic() < deadline
        time.sleep(0.001)
    assert received([worker]) == [(worker.pid, "woken"), (worker.pid, None)]


def test_stop_ends_a_worker_that_waits_for_ever(tmp_path):
    lock = forked.Lock(str(tmp_path / "lock"))

    def target(send):
        send("waiting")
        with lock:
            lock.wait()

    worker = forked.start(target, workers=[])
    messages = forked.receive([worker])
    assert next(messages) == (worker, "waiting")
    forked.stop([worker])
    assert worker.exit_code == -signal.SIGTERM
    assert not _running(worker.pid)


def _running(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    return True
