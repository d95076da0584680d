"""Batches on several processes (quadbake/parallel.py): the same files as on one, failures
reported like any other, and a stopped batch leaves no partial file and no process behind."""

from __future__ import annotations

import multiprocessing
import os
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import pytest
from click.testing import CliRunner

from quadbake import bake, batch, cli, export, interrupts, parallel
from quadbake.errors import QuadbakeError
from quadbake.export import usd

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


@pytest.mark.parametrize("formats, jobs, handed_bytes", [
    ("glb,usdc,bvh", "2", parallel.MOST_BYTES_HANDED),  # one quick worker, one slow
    ("usdc,glb", "3", parallel.MOST_BYTES_HANDED),  # two slow workers share the handed jobs
    ("glb,usdc,bvh", "2", 0),  # nothing may wait: the quick worker writes USD itself
    ("glb,bvh", "2", parallel.MOST_BYTES_HANDED),  # nothing slow-starting: quick workers only
])
def test_several_processes_write_the_same_files_as_one(tmp_path, monkeypatch, formats, jobs,
                                                       handed_bytes):
    monkeypatch.setattr(parallel, "MOST_BYTES_HANDED", handed_bytes)
    gaits = copy_gaits(tmp_path, ("trot", "gallop", "walk_trot_canter"))
    outputs = {}
    for count in ("1", jobs):
        out = tmp_path / f"out{count}"
        result = run("--gait", str(gaits), "-o", f"{out}/", "--format", formats, "--jobs", count)
        assert result.exit_code == 0, result.stderr
        outputs[count] = files_of(out)
    assert len(outputs["1"]) == 3 * len(formats.split(",")) and outputs["1"] == outputs[jobs]


def test_a_full_temporary_folder_leaves_the_usd_to_the_quick_worker(tmp_path, monkeypatch):
    def full(*args, **kwargs):
        raise OSError(28, "No space left on device")
    monkeypatch.setattr(parallel.pickle, "dumps", full)  # what a hand-over file is written from
    gaits = copy_gaits(tmp_path, ("walk", "trot"))
    for count in ("1", "2"):
        result = run("--gait", str(gaits), "-o", f"{tmp_path}/out{count}/", "--format",
                     "glb,usdc", "--jobs", count)
        assert result.exit_code == 0, result.stderr
    assert len(files_of(tmp_path / "out1")) == 4
    assert files_of(tmp_path / "out1") == files_of(tmp_path / "out2")


def test_a_batch_without_fork_runs_on_a_plain_pool(tmp_path, monkeypatch):
    monkeypatch.setattr(parallel, "can_fork", lambda: False)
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


def test_a_usd_write_that_fails_keeps_the_jobs_other_outputs(tmp_path, monkeypatch):
    def disk_full(path, *args, **kwargs):
        raise QuadbakeError("cannot write (No space left on device)", file=str(path))
    monkeypatch.setattr(usd, "write", disk_full)  # the workers fork with it
    gaits = copy_gaits(tmp_path, ("walk", "trot", "pace"))
    out = tmp_path / "out"
    result = run("--gait", str(gaits), "-o", f"{out}/", "--format", "glb,usdc,bvh",
                 "--jobs", "2")
    assert result.exit_code == 2
    assert set(files_of(out)) == {f"{name}.{suffix}" for name in ("walk", "trot", "pace")
                                  for suffix in ("glb", "bvh")}
    errors = [line for line in result.stderr.splitlines() if "error:" in line]
    assert [error.split("/")[-1] for error in errors] == [
        f"{name}.usdc: cannot write (No space left on device)" for name in ("pace", "trot",
                                                                            "walk")]


def test_a_job_handed_over_through_its_file_is_finished_as_at_home(tmp_path):
    job = batch.Job((ROOT / "gaits" / "trot.yaml",), ((tmp_path / "trot.glb", "glb"),
                                                      (tmp_path / "trot.usdc", "usdc")))
    settings, options = bake.Settings(), export.Options()
    at_home = batch.run(job, "horse", settings, options)
    home_usd = (tmp_path / "trot.usdc").read_bytes()
    context = multiprocessing.get_context("fork")
    shared = parallel._Shared([job], "horse", settings, options, False, None, slow_workers=1,
                              parent_pid=os.getpid(), folder=tmp_path,
                              next_job=context.Value("q", 0), bytes_handed=context.Value("q", 0),
                              handed=context.Queue())
    started = shared.start(0)
    assert started.rest == ((tmp_path / "trot.usdc", "usdc"),)
    assert shared.hand_over(0, started) and shared.handed.get(timeout=10) == 0
    assert shared.bytes_handed.value == started.clip_bytes > 0
    assert shared.take_over(0) == at_home
    assert (tmp_path / "trot.usdc").read_bytes() == home_usd
    assert shared.bytes_handed.value == 0 and not (tmp_path / "0.pickle").exists()


def test_a_ctrl_c_while_held_arrives_when_let_go():
    arrived = []
    with pytest.raises(KeyboardInterrupt):
        with interrupts.held():
            os.kill(os.getpid(), signal.SIGINT)
            time.sleep(0.05)
            arrived.append("not yet")
    assert arrived == ["not yet"]


def test_a_worker_that_dies_stops_the_batch_in_one_line(tmp_path, monkeypatch):
    monkeypatch.setattr(batch, "finish", lambda *args, **kwargs: os._exit(3))
    monkeypatch.setattr(tempfile, "tempdir", str(tmp_path))
    gaits = copy_gaits(tmp_path, ("walk", "trot", "pace"))
    out = tmp_path / "out"
    result = run("--gait", str(gaits), "-o", f"{out}/", "--format", "glb,usdc", "--jobs", "2")
    assert result.exit_code == 2
    assert result.stderr.strip().splitlines()[-1] == (
        "quadbake: error: a batch worker stopped (exit status 3) with 3 of 3 jobs unfinished")
    assert "Traceback" not in result.stderr
    assert not [path for path in out.iterdir() if ".partial" in path.name]
    assert not list(tmp_path.glob("quadbake-*"))  # the hand-over folder


def start_batch(tmp_path, jobs: str = "2"):
    """Every preset in three formats, 60 s clips (seconds of work), once its first file is in
    place; in a process group of its own, the hand-over folder under tmp_path/tmp."""
    out, folder = tmp_path / "out", tmp_path / "tmp"
    folder.mkdir()
    batch_run = subprocess.Popen(
        [SCRIPT, "--gait", str(ROOT / "gaits"), "-o", f"{out}/", "--format", "glb,usdc,bvh",
         "--fps", "60", "--seconds", "60", "--jobs", jobs],
        stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True, start_new_session=True,
        env={**os.environ, "TMPDIR": str(folder)})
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
    assert not list(folder.iterdir())  # the hand-over folder
    assert running_in_group(batch_run.pid) == []  # no worker is left in the batch's group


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
    assert not list(folder.iterdir())  # the hand-over folder
