"""Worker processes by fork (quadbake/forked.py): messages back, exit statuses, the lock and its
bell, and stopping."""

from __future__ import annotations

import os
import signal
import time

from quadbake import forked, interrupts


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
    lock = forked.Lock(str(tmp_path / "lock"), 1)

    def target(send):
        with lock:
            send(time.monotonic())

    with lock:
        worker = forked.start(target, workers=[])
        time.sleep(0.1)
        let_go = time.monotonic()
    (_, taken), _ = received([worker])
    assert taken >= let_go


def test_a_process_that_dies_holding_the_lock_lets_it_go(tmp_path):
    lock = forked.Lock(str(tmp_path / "lock"), 1)

    def target(send):
        lock.__enter__()
        os._exit(3)

    worker = forked.start(target, workers=[])
    received([worker])
    assert worker.exit_code == 3
    with lock:  # no wait for ever
        pass


def wait_until_waiting(lock, member):
    deadline = time.monotonic() + 30
    while True:
        with lock:
            if lock._waiting[member]:
                return
        assert time.monotonic() < deadline
        time.sleep(0.001)


def test_a_ring_wakes_the_members_waiting_then_and_no_other(tmp_path):
    lock = forked.Lock(str(tmp_path / "lock"), 2)

    def target(send, member):
        with lock:
            started = time.monotonic()
            lock.wait(member, 30.0 if member == 0 else 0.2)
        send(time.monotonic() - started)

    first = forked.start(target, 0, workers=[])
    wait_until_waiting(lock, 0)
    with lock:
        lock.ring()
    second = forked.start(target, 1, workers=[first])  # waits after the ring
    waits = {pid: wait for pid, wait in received([first, second]) if wait is not None}
    assert waits[first.pid] < 10  # rung, not timed out
    assert waits[second.pid] >= 0.19  # timed out: the ring was not for it


def test_stop_ends_a_waiting_worker_that_unwinds_on_sigterm(tmp_path):
    lock = forked.Lock(str(tmp_path / "lock"), 1)

    def target(send):
        signal.signal(signal.SIGTERM, interrupts.exit_on_terminate)
        with lock:
            lock.wait(0, 60.0)
        send("woken")

    worker = forked.start(target, workers=[])
    wait_until_waiting(lock, 0)
    forked.stop([worker])
    assert worker.exit_code == 128 + signal.SIGTERM
    with lock:  # let go as it unwound
        pass


def test_stop_kills_a_worker_that_ignores_sigterm(tmp_path, monkeypatch):
    monkeypatch.setattr(forked, "STOP_WAIT_S", 0.2)

    def target(send):
        signal.signal(signal.SIGTERM, signal.SIG_IGN)
        send("ignoring")
        time.sleep(60)

    worker = forked.start(target, workers=[])
    assert next(forked.receive([worker])) == (worker, "ignoring")
    forked.stop([worker])
    assert worker.exit_code == -signal.SIGKILL and worker.reader == -1
