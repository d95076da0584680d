"""Batches on several processes (quadbake/parallel.py, a standard process pool): the same files
as on one, failures reported like any other, and a stopped batch leaves no partial file and no
process behind."""

from __future__ import annotations

import contextlib
import multiprocessing
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from quadbake import batch, parallel
from quadbake.errors import QuadbakeError
from quadbake.formats import gltf, usd

from conftest import ROOT, SCRIPT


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


@pytest.mark.parametrize("formats, jobs", [
    ("glb,usdc,bvh", "2"),
    ("usdc,glb", "3"),  # a worker a job
    ("gltf,usda,usdz", "2"),
    ("glb,bvh", "2"),  # no USD: no worker imports usd-core
])
def test_several_processes_write_the_same_files_as_one(tmp_path, cli_run, formats, jobs):
    gaits = copy_gaits(tmp_path, ("trot", "gallop", "walk_trot_canter"))
    outputs = {}
    for count in ("1", jobs):
        out = tmp_path / f"out{count}"
        result = cli_run("--gait", str(gaits), "-o", f"{out}/", "--format", formats,
                         "--jobs", count)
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
            "print(sorted(name for name in ('numpy', 'pxr', 'yaml', 'quadbake.pipeline')"
            " if name in sys.modules))\n")
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          timeout=120)
    assert done.stdout.strip() == "[]", done.stderr
    assert sorted(files_of(out)) == ["trot.glb", "trot.usdc", "walk.glb", "walk.usdc"]


def test_a_batch_without_fork_runs_on_a_plain_pool(tmp_path, monkeypatch, cli_run):
    # As on Windows: no fork; the pool's default context starts its workers afresh (spawn).
    get_context = multiprocessing.get_context

    def no_fork(method=None):
        if method == "fork":
            raise ValueError("cannot find context for 'fork'")
        return get_context(method or "spawn")
    monkeypatch.setattr(multiprocessing, "get_all_start_methods", lambda: ["spawn"])
    monkeypatch.setattr(multiprocessing, "get_context", no_fork)
    gaits = copy_gaits(tmp_path, ("walk", "trot"))
    result = cli_run("--gait", str(gaits), "-o", f"{tmp_path}/out/", "--format", "glb,usdc",
                     "--jobs", "2")
    assert result.exit_code == 0, result.stderr
    assert sorted(files_of(tmp_path / "out")) == ["trot.glb", "trot.usdc", "walk.glb",
                                                  "walk.usdc"]


@pytest.mark.parametrize("formats, jobs", [("glb,bvh", "1"), ("glb,usdc", "2")])
def test_a_failing_gait_is_named_and_the_others_still_written(tmp_path, cli_run, formats, jobs):
    gaits = copy_gaits(tmp_path, ("walk", "trot"), broken=True)
    out = tmp_path / "out"
    result = cli_run("--gait", str(gaits), "-o", f"{out}/", "--format", formats, "--jobs", jobs)
    assert result.exit_code == 2
    suffixes = formats.split(",")
    assert set(files_of(out)) == {f"{name}.{suffix}" for name in ("walk", "trot")
                                  for suffix in suffixes}
    errors = [line for line in result.stderr.splitlines() if "error:" in line]
    assert len(errors) == 1 and "broken.yaml" in errors[0] and "legs" in errors[0]
    assert result.stderr.strip().splitlines()[-1].endswith("failed: broken")


@pytest.mark.parametrize("failing, jobs", [(usd, "2"), (usd, "1"), (gltf, "2"), (gltf, "1")])
def test_an_output_that_fails_keeps_the_jobs_other_outputs(tmp_path, monkeypatch, cli_run,
                                                           failing, jobs):
    def disk_full(path, *args, **kwargs):
        raise QuadbakeError("cannot write (No space left on device)", file=str(path))
    monkeypatch.setattr(failing, "write", disk_full)  # the workers fork with it
    suffix = "usdc" if failing is usd else "glb"
    gaits = copy_gaits(tmp_path, ("walk", "trot", "pace"))
    out = tmp_path / "out"
    result = cli_run("--gait", str(gaits), "-o", f"{out}/", "--format", "glb,usdc,bvh",
                     "--jobs", jobs)
    assert result.exit_code == 2
    assert set(files_of(out)) == {f"{name}.{kept}" for name in ("walk", "trot", "pace")
                                  for kept in {"glb", "usdc", "bvh"} - {suffix}}
    errors = [line for line in result.stderr.splitlines() if "error:" in line]
    assert [error.split("/")[-1] for error in errors] == [
        f"{name}.{suffix}: cannot write (No space left on device)" for name in ("pace", "trot",
                                                                                "walk")]


def _exits(*args, **kwargs):
    os._exit(3)


def _is_killed(*args, **kwargs):
    os.kill(os.getpid(), signal.SIGKILL)


@pytest.mark.parametrize("dies", [_exits, _is_killed])
def test_a_worker_that_dies_stops_the_batch_in_one_line(tmp_path, monkeypatch, cli_run, dies):
    monkeypatch.setattr(batch, "write_output", dies)  # in the forked workers
    gaits = copy_gaits(tmp_path, ("walk", "trot", "pace"))
    out = tmp_path / "out"
    result = cli_run("--gait", str(gaits), "-o", f"{out}/", "--format", "glb,usdc",
                     "--jobs", "2")
    assert result.exit_code == 2
    lines = result.stderr.strip().splitlines()
    assert [line for line in lines if "error:" in line] == lines[-1:]
    assert lines[-1] == "quadbake: error: a batch worker stopped with 3 of 3 jobs unfinished"
    assert "Traceback" not in result.stderr


def test_an_aborted_batch_leaves_no_file_descriptor_open(tmp_path, monkeypatch, cli_run):
    monkeypatch.setattr(batch, "write_output", _exits)
    gaits = copy_gaits(tmp_path, ("walk", "trot"))
    before = len(os.listdir("/proc/self/fd"))
    for _ in range(2):
        result = cli_run("--gait", str(gaits), "-o", f"{tmp_path}/out/", "--format",
                         "glb,usdc", "--jobs", "2")
        assert result.exit_code == 2
    assert len(os.listdir("/proc/self/fd")) == before


def launch_batch(tmp_path, jobs: str = "2"):
    """Every preset in three formats, 60 s clips (seconds of work), just started; in a process
    group of its own, its temporary folder tmp_path/tmp."""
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


def partial_files(out: Path) -> list[Path]:
    return list(out.glob(".*.partial.*")) if out.exists() else []


@pytest.mark.parametrize("how, jobs, status", [
    ("ctrl-c", "2", 2),  # the terminal signals the whole process group
    ("sigterm", "2", 128 + signal.SIGTERM),  # a CI job cancelled, say: the parent alone
    ("sigterm", "1", 128 + signal.SIGTERM),
])
def test_a_stopped_batch_leaves_no_partial_file_and_no_process(tmp_path, how, jobs, status):
    batch_run, out, folder = start_batch(tmp_path, jobs)
    written = set(out.iterdir())
    signalled = time.monotonic()
    if how == "ctrl-c":
        os.killpg(batch_run.pid, signal.SIGINT)
    else:
        batch_run.send_signal(signal.SIGTERM)
    _, stderr = batch_run.communicate(timeout=60)
    took = time.monotonic() - signalled
    assert batch_run.returncode == status, stderr
    # Stopped then: the workers unwound on their SIGTERM, not baking on until the kill.
    new = sorted(path.name for path in set(out.iterdir()) - written)
    assert len(new) <= 2, new
    assert took < parallel.STOP_WAIT_S / 2, took
    if how == "ctrl-c":
        assert stderr.strip().endswith("quadbake: error: aborted")
    assert "Traceback" not in stderr
    assert partial_files(out) == []
    assert not list(folder.iterdir())  # nothing left in the temporary folder either
    assert running_in_group(batch_run.pid) == []  # no worker is left in the batch's group


# The command as its console script runs it, with a probe first in sys.meta_path. At the first
# import of module POINT (in the parent; "worker:" before it: in a worker) it sends Ctrl-C to
# the process group from inside a weakref callback, where CPython drops a KeyboardInterrupt (it
# prints it as ignored and goes on), as it does in the callback that frees an import's lock.
# LOG, if given, gets each module the parent imports and whether Ctrl-C was blocked then.
AT_AN_IMPORT = r"""
import os, signal, sys, weakref
point, log = sys.argv.pop(1), sys.argv.pop(1)
in_worker, module = point.startswith("worker:"), point.split(":")[-1]
parent = os.getpid()
sent = []

def ctrl_c_in_a_callback():
    class Token:
        pass
    token = Token()
    ref = weakref.ref(token, lambda _: os.killpg(0, signal.SIGINT))
    del token

class AtImport:
    def find_spec(self, name, path=None, target=None):
        if log and os.getpid() == parent:
            blocked = signal.SIGINT in signal.pthread_sigmask(signal.SIG_BLOCK, [])
            with open(log, "a") as file:
                file.write(f"{name} {blocked}\n")
        if name == module and not sent and (os.getpid() != parent) == in_worker:
            sent.append(name)
            ctrl_c_in_a_callback()
        return None

sys.meta_path.insert(0, AtImport())
sys.argv[0] = "quadbake"
from quadbake.__main__ import run
run()
"""

BATCH = ("trot", "gallop", "walk_trot_canter", "pace")


def launch_at_an_import(tmp_path, point: str, log: str = ""):
    """A batch of BATCH, 20 s clips at 60 fps in three formats on two workers (8 s of work
    here), through AT_AN_IMPORT; in a process group of its own, its temporary folder
    tmp_path/tmp."""
    out, folder = tmp_path / "out", tmp_path / "tmp"
    folder.mkdir()
    gaits = [argument for name in BATCH for argument in ("--gait", name)]
    batch_run = subprocess.Popen(
        [sys.executable, "-c", AT_AN_IMPORT, point, log, *gaits, "-o", f"{out}/", "--format",
         "glb,usdc,bvh", "--fps", "60", "--seconds", "20", "--jobs", "2"],
        stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True, start_new_session=True,
        env={**os.environ, "TMPDIR": str(folder)})
    return batch_run, out, folder


@pytest.mark.parametrize("point", [
    "click",  # the command's start: about 130 modules import in the parent
    "multiprocessing.synchronize",  # the pool is made
    "multiprocessing.popen_fork",  # the pool forks its first worker
    "worker:quadbake.pipeline",  # a worker imports the bake
    "click._termui_impl",  # the first job is done: the progress bar is drawn
])
def test_a_ctrl_c_where_python_would_drop_it_stops_the_batch(tmp_path, point):
    # Lost, the batch would run to its end: exit 0 with all 12 files.
    batch_run, out, folder = launch_at_an_import(tmp_path, point)
    try:
        _, stderr = batch_run.communicate(timeout=120)
    finally:
        with contextlib.suppress(ProcessLookupError):
            os.killpg(batch_run.pid, signal.SIGKILL)
    assert batch_run.returncode == 2, stderr
    assert stderr.strip().endswith("quadbake: error: aborted"), stderr
    assert "Traceback" not in stderr and "Exception ignored" not in stderr
    written = sorted(path.name for path in out.iterdir()) if out.exists() else []
    assert len(written) < 3 * len(BATCH), written
    assert running_in_group(batch_run.pid) == []
    assert partial_files(out) == []
    assert not list(folder.iterdir())


def test_the_command_imports_with_ctrl_c_held_from_its_start(tmp_path):
    # Every module the parent imports after quadbake/__main__.py, through click's parsing,
    # the batch's plan, the pool's start and the progress bar; before it, only what the console
    # script's own `from quadbake.__main__ import run` brings.
    log = tmp_path / "imports.txt"
    batch_run, out, folder = launch_at_an_import(tmp_path, "no-such-module", str(log))
    _, stderr = batch_run.communicate(timeout=120)
    assert batch_run.returncode == 0, stderr
    imports = [line.split() for line in log.read_text().splitlines()]
    names = [name for name, _ in imports]
    start = names.index("quadbake.__main__") + 1
    assert names[0] == "quadbake" and len(names[:start]) <= 6, names[:start]
    assert {"click", "quadbake.cli", "quadbake.parallel", "multiprocessing.synchronize",
            "click._termui_impl"} <= set(names[start:])
    assert [name for name, blocked in imports[start:] if blocked != "True"] == []


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="the kernel's parent-death "
                    "signal and /proc are Linux's")
def test_workers_stop_when_the_parent_is_killed(tmp_path):
    batch_run, out, folder = start_batch(tmp_path)
    written = set(out.iterdir())
    batch_run.kill()
    batch_run.wait(timeout=60)
    deadline = time.monotonic() + 30
    while running_in_group(batch_run.pid) and time.monotonic() < deadline:
        time.sleep(0.01)
    try:
        assert running_in_group(batch_run.pid) == []
    finally:  # should the workers bake on alone, not past this test
        with contextlib.suppress(ProcessLookupError):
            os.killpg(batch_run.pid, signal.SIGKILL)
    assert len(set(out.iterdir()) - written) <= 2  # stopped then, not baking on alone
    assert partial_files(out) == []
    assert not list(folder.iterdir())
