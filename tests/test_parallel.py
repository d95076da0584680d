"""Batches on several processes (quadbake/parallel.py): the same files as on one, failures
reported like any other, and a stopped batch leaves no partial file and no process behind."""

from __future__ import annotations

import os
import pickle
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import pytest
from click.testing import CliRunner

from quadbake import pipeline
from quadbake.settings import Settings
from quadbake import batch
from quadbake import cli
from quadbake import export
from quadbake import interrupts
from quadbake import parallel
from quadbake.errors import QuadbakeError
from quadbake.export import gltf, usd

from conftest import ROOT

SCRIPT = os.path.join(os.path.dirname(sys.executable), "quadbake")


def run(*args: str):
    return CliRunner().invoke(cli.main, list(args))


def copy_gaits(tmp_path, names, broken: bool = False):
    gaits = tmp_path / "gaits"
    gaits.mkdir()
    for name in names:
        (gaits / f"{name}.yaml").write_text((ROOT / "gaits" / f"{name}.yaml").read_text())
    if broken:
        (gaits / "broken.yaml").write_text("speed_m_s: 2\nstride_frequency_hz: 1\n")
    return gaits


def files_of(folder):
    return {path.name: path.read_bytes() for path in folder.iterdir()}


@pytest.mark.parametrize("formats, jobs, bytes_left", [
    ("glb,usdc,bvh", "2", parallel.MOST_BYTES_LEFT),  # one quick worker, one slow
    ("usdc,glb", "3", parallel.MOST_BYTES_LEFT),  # one quick worker, two slow
    ("glb,usdc,bvh", "2", 0),  # nothing may be left on the board
    ("glb,bvh", "2", parallel.MOST_BYTES_LEFT),  # nothing slow-starting: two quick workers
])
def test_several_processes_write_the_same_files_as_one(tmp_path, monkeypatch, formats, jobs,
                                                       bytes_left):
    monkeypatch.setattr(parallel, "MOST_BYTES_LEFT", bytes_left)
    gaits = copy_gaits(tmp_path, ("trot", "gallop", "walk_trot_canter"))
    outputs = {}
    for count in ("1", jobs):
        out = tmp_path / f"out{count}"
        result = run("--gait", str(gaits), "-o", f"{out}/", "--format", formats, "--jobs", count)
        assert result.exit_code == 0, result.stderr
        outputs[count] = files_of(out)
    assert len(outputs["1"]) == 3 * len(formats.split(",")) and outputs["1"] == outputs[jobs]


def test_a_batchs_parent_forks_its_workers_without_numpy_or_usd_core(tmp_path):
    # Its workers import what they need at once, side by side; the parent only plans and waits.
    out = tmp_path / "out"
    code = ("import sys\nfrom quadbake import cli\ntry:\n"
            f"    cli.main(['--gait', 'walk', '--gait', 'trot', '-o', '{out}/', '--format',"
            " 'glb,usdc', '--jobs', '2'])\n"
            "except SystemExit as done:\n    assert done.code == 0\n"
            "print(sorted(name for name in ('numpy', 'pxr', 'yaml', 'quadbake.bake')"
            " if name in sys.modules))\n")
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          timeout=120)
    assert done.stdout.strip() == "[]", done.stderr
    assert sorted(files_of(out)) == ["trot.glb", "trot.usdc", "walk.glb", "walk.usdc"]


def test_a_batch_without_fork_runs_on_a_plain_pool(tmp_path, monkeypatch):
    monkeypatch.setattr(forked, "can_fork", lambda: False)
    gaits = copy_gaits(tmp_path, ("walk", "trot"))
    result = run("--gait", str(gaits), "-o", f"{tmp_path}/out/", "--format", "glb,usdc",
                 "--jobs", "2")
    assert result.exit_code == 0, result.stderr
    assert sorted(files_of(tmp_path / "out")) == ["trot.glb", "trot.usdc", "walk.glb",
                                                  "walk.usdc"]


@pytest.mark.parametrize("formats, jobs", [("glb,bvh", "1"), ("glb,usdc", "2")])
def test_a_failing_gait_is_named_and_the_others_still_written(tmp_path, formats, jobs):
    gaits = copy_gaits(tmp_path, ("walk", "trot"), broken=True)
    out = tmp_path / "out"
    result = run("--gait", str(gaits), "-o", f"{out}/", "--format", formats, "--jobs", jobs)
    assert result.exit_code == 2
    suffixes = formats.split(",")
    assert set(files_of(out)) == {f"{name}.{suffix}" for name in ("walk", "trot")
                                  for suffix in suffixes}
    errors = [line for line in result.stderr.splitlines() if "error:" in line]
    assert len(errors) == 1 and "broken.yaml" in errors[0] and "legs" in errors[0]
    assert result.stderr.strip().splitlines()[-1].endswith("failed: broken")


@pytest.mark.parametrize("failing, jobs", [(usd, "2"), (usd, "1"), (gltf, "2"), (gltf, "1")])
def test_an_output_that_fails_keeps_the_jobs_other_outputs(tmp_path, monkeypatch, failing, jobs):
    def disk_full(path, *args, **kwargs):
        raise QuadbakeError("cannot write (No space left on device)", file=str(path))
    monkeypatch.setattr(failing, "write", disk_full)  # the workers fork with it
    suffix = "usdc" if failing is usd else "glb"
    gaits = copy_gaits(tmp_path, ("walk", "trot", "pace"))
    out = tmp_path / "out"
    result = run("--gait", str(gaits), "-o", f"{out}/", "--format", "glb,usdc,bvh",
                 "--jobs", jobs)
    assert result.exit_code == 2
    assert set(files_of(out)) == {f"{name}.{kept}" for name in ("walk", "trot", "pace")
                                  for kept in {"glb", "usdc", "bvh"} - {suffix}}
    errors = [line for line in result.stderr.splitlines() if "error:" in line]
    assert [error.split("/")[-1] for error in errors] == [
        f"{name}.{suffix}: cannot write (No space left on device)" for name in ("pace", "trot",
                                                                                "walk")]


QUICK, SLOW = 0, 1  # the members of a board for two workers with USD to write


def board_for(tmp_path, formats=("glb", "usdc", "bvh")):
    """A board for two workers of one job, the trot in `formats` into tmp_path/out, its files
    in tmp_path."""
    (tmp_path / "out").mkdir()
    job = batch.Job((ROOT / "gaits" / "trot.yaml",),
                    tuple((tmp_path / "out" / f"trot.{name}", name) for name in formats))
    board = parallel._board([job], 2, "horse", Settings(), export.Options(), False, None,
                            tmp_path)
    return job, board


def files_at_home(tmp_path, job):
    """The job's files from one process, by name."""
    home = tmp_path / "home"
    home.mkdir()
    batch.run(batch.Job(job.gaits, tuple((home / path.name, name) for path, name in job.outputs)),
              "horse", Settings(), export.Options())
    return files_of(home)


def test_a_quick_worker_leaves_the_usd_on_the_board_and_writes_the_rest(tmp_path):
    job, board = board_for(tmp_path)
    sent = []
    assert board.next_task(QUICK) == ("bake", 0)
    parallel._bake(board, 0, QUICK, sent.append)
    glb, usdc, bvh = range(3)
    assert [(kind, index) for kind, index, _ in sent] == [("baked", 0), ("wrote", glb),
                                                         ("wrote", bvh)]
    assert list(board.states) == [parallel.TAKEN, parallel.LEFT, parallel.TAKEN]
    file_bytes = board.job_file(0).stat().st_size
    assert board.counts[parallel.BYTES_LEFT] == board.file_bytes[0] == file_bytes > 0
    assert board.next_task(QUICK) is None  # a quick worker cannot write it
    kind, slot, file = board.next_task(SLOW)
    assert (kind, slot) == ("write", usdc)
    assert not board.job_file(0).exists()  # the last output taken: removed, and read while open
    assert board.counts[parallel.BYTES_LEFT] == board.file_bytes[0] == 0
    with file:
        baked = pickle.load(file)
    assert batch.write_output(baked, board.output(slot), board.options) is None
    assert board.next_task(SLOW) is None
    assert files_of(tmp_path / "out") == files_at_home(tmp_path, job)


def test_with_a_worker_idle_a_baker_leaves_every_output_it_has_not_begun(tmp_path):
    job, board = board_for(tmp_path)
    board.counts[parallel.QUICK_IDLE] = 1  # as though the quick worker waited
    sent = []
    assert board.next_task(SLOW) == ("bake", 0)
    parallel._bake(board, 0, SLOW, sent.append)
    assert [kind for kind, _, _ in sent] == ["baked"]
    assert list(board.states) == [parallel.LEFT] * 3
    board.counts[parallel.QUICK_IDLE] = 0
    taken = [board.next_task(QUICK), board.next_task(SLOW), board.next_task(SLOW)]
    assert [slot for _, slot, _ in taken] == [0, 1, 2]  # glb; then usdc, a slow one, first
    for _, slot, file in taken:
        with file:
            assert batch.write_output(pickle.load(file), board.output(slot), board.options) \
                is None
    assert not board.job_file(0).exists() and board.next_task(QUICK) is None
    assert files_of(tmp_path / "out") == files_at_home(tmp_path, job)


def test_where_the_jobs_file_cannot_be_written_the_quick_worker_writes_the_usd(tmp_path,
                                                                               monkeypatch):
    # As in a full temporary folder.
    monkeypatch.setattr(parallel._Board, "job_file",
                        lambda board, job: tmp_path / "missing" / f"{job}.pickle")
    job, board = board_for(tmp_path)
    sent = []
    assert board.next_task(QUICK) == ("bake", 0)
    parallel._bake(board, 0, QUICK, sent.append)
    assert [(kind, index, error) for kind, index, error in sent[1:]] == [
        ("wrote", 0, None), ("wrote", 1, None), ("wrote", 2, None)]
    assert list(board.states) == [parallel.TAKEN] * 3
    assert board.counts[parallel.BYTES_LEFT] == 0 and board.next_task(SLOW) is None
    assert files_of(tmp_path / "out") == files_at_home(tmp_path, job)


def test_a_job_file_gone_fails_that_output_in_one_line(tmp_path):
    job, board = board_for(tmp_path)
    assert board.next_task(QUICK) == ("bake", 0)
    parallel._bake(board, 0, QUICK, [].append)
    board.job_file(0).unlink()  # a disk error, say
    kind, slot, error = board.next_task(SLOW)
    assert (kind, slot) == ("write", 1)
    assert error.startswith(f"{board.job_file(0)}: cannot read the job left on the board")
    assert board.counts[parallel.BYTES_LEFT] == 0 and board.next_task(SLOW) is None


def test_a_ctrl_c_while_held_arrives_when_let_go():
    arrived = []
    with pytest.raises(KeyboardInterrupt):
        with interrupts.held():
            os.kill(os.getpid(), signal.SIGINT)
            time.sleep(0.05)
            arrived.append("not yet")
    assert arrived == ["not yet"]


def test_a_worker_that_dies_stops_the_batch_in_one_line(tmp_path, monkeypatch):
    monkeypatch.setattr(batch, "write_output", lambda *args, **kwargs: os._exit(3))
    monkeypatch.setattr(tempfile, "tempdir", str(tmp_path))
    gaits = copy_gaits(tmp_path, ("walk", "trot", "pace"))
    out = tmp_path / "out"
    result = run("--gait", str(gaits), "-o", f"{out}/", "--format", "glb,usdc", "--jobs", "2")
    assert result.exit_code == 2
    assert result.stderr.strip().splitlines()[-1] == (
        "quadbake: error: a batch worker stopped (exit status 3) with 3 of 3 jobs unfinished")
    assert "Traceback" not in result.stderr
    assert not list(tmp_path.glob("quadbake-*"))  # the folder of the jobs' files


def test_an_aborted_batch_leaves_no_file_descriptor_open(tmp_path, monkeypatch):
    monkeypatch.setattr(batch, "write_output", lambda *args, **kwargs: os._exit(3))
    gaits = copy_gaits(tmp_path, ("walk", "trot"))
    before = len(os.listdir("/proc/self/fd"))
    for _ in range(2):
        result = run("--gait", str(gaits), "-o", f"{tmp_path}/out/", "--format", "glb,usdc",
                     "--jobs", "2")
        assert result.exit_code == 2
    assert len(os.listdir("/proc/self/fd")) == before


def launch_batch(tmp_path, jobs: str = "2"):
    """Every preset in three formats, 60 s clips (seconds of work), just started; in a process
    group of its own, the folder of its jobs' files under tmp_path/tmp."""
    out, folder = tmp_path / "out", tmp_path / "tmp"
    folder.mkdir()
    batch_run = subprocess.Popen(
        [SCRIPT, "--gait", str(ROOT / "gaits"), "-o", f"{out}/", "--format", "glb,usdc,bvh",
         "--fps", "60", "--seconds", "60", "--jobs", jobs],
        stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True, start_new_session=True,
        env={**os.environ, "TMPDIR": str(folder)})
    return batch_run, out, folder


def start_batch(tmp_path, jobs: str = "2"):
    """launch_batch's batch, once its first file is in place."""
    batch_run, out, folder = launch_batch(tmp_path, jobs)
    while not (out.is_dir() and any(out.iterdir())):
        assert batch_run.poll() is None, batch_run.stderr.read()
        time.sleep(0.01)
    return batch_run, out, folder


def running_in_group(group: int) -> list[int]:
    """Processes of a process group still running (a zombie waits on its parent, or on init once
    orphaned, however slow init is to reap it)."""
    running = []
    for stat in Path("/proc").glob("[0-9]*/stat"):
        try:
            fields = stat.read_text().rsplit(")", 1)[1].split()
        except OSError:  # gone meanwhile
            continue
        if int(fields[2]) == group and fields[0] != "Z":
            running.append(int(stat.parent.name))
    return running


@pytest.mark.parametrize("how, jobs, status", [
    ("ctrl-c", "2", 2),  # the terminal signals the whole process group
    ("sigterm", "2", 128 + signal.SIGTERM),  # a CI job cancelled, say: the parent alone
    ("sigterm", "1", 128 + signal.SIGTERM),
])
def test_a_stopped_batch_leaves_no_partial_file_and_no_process(tmp_path, how, jobs, status):
    batch_run, out, folder = start_batch(tmp_path, jobs)
    if how == "ctrl-c":
        os.killpg(batch_run.pid, signal.SIGINT)
    else:
        batch_run.send_signal(signal.SIGTERM)
    _, stderr = batch_run.communicate(timeout=60)
    assert batch_run.returncode == status, stderr
    if how == "ctrl-c":
        assert stderr.strip().endswith("quadbake: error: aborted")
    assert "Traceback" not in stderr
    assert not [path for path in out.iterdir() if ".partial" in path.name]
    assert not list(folder.iterdir())  # the folder of the jobs' files
    assert running_in_group(batch_run.pid) == []  # no worker is left in the batch's group


@pytest.mark.parametrize("delay_s", [0.05, 0.15])
def test_a_ctrl_c_while_the_workers_start_stops_the_batch(tmp_path, delay_s):
    # The parent plans, the workers import numpy, the bake and usd-core: code that loses an
    # exception raised inside it, so a stop must not depend on a worker's SIGTERM arriving.
    batch_run, out, folder = launch_batch(tmp_path)
    time.sleep(delay_s)
    os.killpg(batch_run.pid, signal.SIGINT)
    _, stderr = batch_run.communicate(timeout=60)
    assert batch_run.returncode != 0, stderr
    assert running_in_group(batch_run.pid) == []
    assert not out.exists() or not [path for path in out.iterdir() if ".partial" in path.name]
    assert not list(folder.iterdir())


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="the kernel's parent-death "
                    "signal and /proc are Linux's; elsewhere a worker stops at its next outcome")
def test_workers_stop_when_the_parent_is_killed(tmp_path):
    batch_run, out, folder = start_batch(tmp_path)
    written = set(out.iterdir())
    batch_run.kill()
    batch_run.wait(timeout=60)
    deadline = time.monotonic() + 30
    while running_in_group(batch_run.pid) and time.monotonic() < deadline:
        time.sleep(0.01)
    assert running_in_group(batch_run.pid) == []
    assert len(set(out.iterdir()) - written) <= 2  # stopped then, not baking on alone
    assert not [path for path in out.iterdir() if ".partial" in path.name]
    assert not list(folder.iterdir())  # the folder of the jobs' files


def test_an_idle_worker_stops_once_its_parent_is_gone_without_the_kernels_word(tmp_path):
    # As on systems with no parent-death signal: the worker that waits for the other's outputs
    # looks for its parent every parallel.IDLE_LOOK_S (here 0.05 s).
    out = tmp_path / "out"
    code = ("import sys, time\nfrom quadbake import batch, cli, interrupts, parallel\n"
            "interrupts.stop_with_parent = lambda parent_pid: None\n"
            "parallel.IDLE_LOOK_S = 0.05\n"
            "bake_job = batch.bake_job\n"
            "def slow(job, *args, **kwargs):\n"
            "    if job.gaits[0].stem == 'trot':\n        time.sleep(120)\n"
            "    return bake_job(job, *args, **kwargs)\n"
            "batch.bake_job = slow\n"
            f"sys.argv = ['quadbake', '--gait', 'walk', '--gait', 'trot', '-o', '{out}/',"
            " '--format', 'glb', '--jobs', '2']\n"
            "cli.run()\n")
    batch_run = subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.DEVNULL,
                                 stderr=subprocess.DEVNULL, start_new_session=True)
    try:
        while not (out / "walk.glb").exists():
            assert batch_run.poll() is None
            time.sleep(0.01)
        batch_run.kill()
        batch_run.wait(timeout=60)
        deadline = time.monotonic() + 10
        while len(running_in_group(batch_run.pid)) > 1 and time.monotonic() < deadline:
            time.sleep(0.01)
        assert len(running_in_group(batch_run.pid)) == 1  # the one still baking the trot
    finally:
        os.killpg(batch_run.pid, signal.SIGKILL)
