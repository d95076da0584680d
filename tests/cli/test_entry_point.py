"""The installed entry point (and `python -m quadbake`, and a wheel installed apart from the
checkout): bakes, clean failures, byte-identical runs, no BLAS threads at start-up."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from quadbake.inputs import gait_file

from conftest import ROOT, SCRIPT


def entry_point(*args: str, cwd: Path) -> subprocess.CompletedProcess:
    return subprocess.run([str(SCRIPT), *args], capture_output=True, text=True, cwd=cwd,
                          timeout=120)


def test_the_installed_entry_point_bakes_and_fails_cleanly(tmp_path):
    assert SCRIPT.is_file(), "the console script is installed by `make test`"
    done = entry_point("--gait", "gaits/amble.yaml", "-o", str(tmp_path / "horse.glb"), cwd=ROOT)
    assert done.returncode == 0, done.stderr
    assert (tmp_path / "horse.glb").stat().st_size > 1000
    failed = entry_point("--gait", "amble", "--cycles", "-1", "-o", str(tmp_path / "x.glb"),
                         cwd=tmp_path)
    assert failed.returncode == 2 and len(failed.stderr.splitlines()) == 1
    assert "Traceback" not in failed.stderr
    # The command ends without the interpreter's clean-up: what it printed must still arrive.
    printed = entry_point("--print-spec-reference", cwd=tmp_path)
    assert printed.returncode == 0 and printed.stdout == gait_file.reference_text()
    module = subprocess.run([sys.executable, "-m", "quadbake", "--list-presets"],
                            capture_output=True, text=True, cwd=tmp_path, timeout=120)
    assert module.returncode == 0 and "amble" in module.stdout and "horse" in module.stdout


@pytest.mark.parametrize("suffix", [".glb", ".gltf"])
def test_two_bakes_are_byte_identical(tmp_path, suffix):
    outputs = []
    for attempt in ("first", "second"):
        output = tmp_path / f"{attempt}{suffix}"
        report = tmp_path / f"{attempt}.json"
        done = entry_point("--gait", "trot", "--fps", "24", "--cycles", "2", "-o", str(output),
                           "--report", str(report), cwd=tmp_path)
        assert done.returncode == 0, done.stderr
        outputs.append((output.read_bytes(), json.loads(report.read_text())))
    assert outputs[0][0] == outputs[1][0]
    assert outputs[0][1] == outputs[1][1]


def test_an_installed_wheel_finds_its_presets_and_skeletons_by_name(tmp_path):
    """Built and installed apart from the checkout, `--gait amble` and the dog's
    `--skeleton dog --gait trot` still resolve, and a viewer page finds its three.js."""
    wheels = tmp_path / "wheels"
    # With the dev extras' hatchling: no build environment to make (2 s) on every run.
    subprocess.run([sys.executable, "-m", "pip", "wheel", "--quiet", "--no-deps",
                    "--no-build-isolation", "--disable-pip-version-check", "-w", str(wheels),
                    str(ROOT)], check=True, timeout=600)
    site = tmp_path / "site"
    subprocess.run([sys.executable, "-m", "pip", "install", "--quiet", "--no-deps",
                    "--disable-pip-version-check", "--target", str(site),
                    *map(str, wheels.glob("quadbake-*.whl"))], check=True, timeout=600)
    environment = {**os.environ, "PYTHONPATH": str(site)}
    code = ("import quadbake, sys; from quadbake import cli; "
            "print(quadbake.__file__, file=sys.stderr); cli.main()")
    for asked, output in ((["--gait", "amble", "--skeleton", "horse"], "horse.glb"),
                          (["--gait", "trot", "--skeleton", "dog"], "dog.glb"),
                          (["--gait", "trot"], "trot.html")):  # the viewer's files ship too
        done = subprocess.run([sys.executable, "-c", code, *asked, "-o", output],
                              capture_output=True, text=True, cwd=tmp_path, env=environment,
                              timeout=120)
        assert done.returncode == 0, done.stderr
        assert done.stderr.splitlines()[0].startswith(str(site))
        assert (tmp_path / output).is_file()
    page = (tmp_path / "trot.html").read_text(encoding="utf-8")
    assert "QUADBAKE_THREE" in page and "quadbakeViewer" in page and "MIT License" in page


def _threads_after(code: str, blas_threads: str | None) -> int:
    """Threads of a Python process once `code` ran, OPENBLAS_NUM_THREADS set as given."""
    environment = {key: value for key, value in os.environ.items()
                   if key != "OPENBLAS_NUM_THREADS"}
    if blas_threads is not None:
        environment["OPENBLAS_NUM_THREADS"] = blas_threads
    done = subprocess.run([sys.executable, "-c", f"{code}; import os; "
                           "print(len(os.listdir('/proc/self/task')))"], capture_output=True,
                          text=True, timeout=120, env=environment)
    assert done.returncode == 0, done.stderr
    return int(done.stdout)


def test_the_command_starts_no_blas_threads_unless_the_user_asks():
    """numpy's OpenBLAS starts a spinning thread per core (on 2 cores, 2 threads in all); the
    command's start-up leaves only its own, and a user's OPENBLAS_NUM_THREADS stands. (The
    command imports numpy only once it bakes.)"""
    assert _threads_after("import quadbake.cli, numpy", None) == 1
    assert (_threads_after("import quadbake.cli, numpy", "2")
            == _threads_after("import numpy", "2") == min(2, os.cpu_count()))
