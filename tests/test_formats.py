"""Every format together: the same clip gives the same hoof paths in each, files are
byte-identical from bake to bake, and whole folders bake in one call."""

from __future__ import annotations

import os
import subprocess
import sys

import numpy as np
import pytest
from click.testing import CliRunner

from quadbake import cli
from quadbake import export

from conftest import ALL_PRESETS, PRESETS, ROOT, baked, horse, validate_gltf
from readers import bvh_joint_paths, gltf_joint_paths, read_bvh, usd_joint_paths

FORMATS = ("glb", "gltf", "usda", "usdc", "usdz", "bvh")


def run(*args: str):
    return CliRunner().invoke(cli.main, list(args))


@pytest.mark.parametrize("name", PRESETS)
def test_the_same_gait_has_the_same_hoof_paths_in_every_format(tmp_path, name):
    clip = baked(name, cycles=2).clip
    paths = {}
    for suffix in ("glb", "usdc", "bvh"):
        paths[suffix] = tmp_path / f"{name}.{suffix}"
        export.write(paths[suffix], horse(), [clip])
    hooves = list(horse().hoof_joints)
    names, gltf_positions = gltf_joint_paths(paths["glb"])
    gltf_hooves = gltf_positions[:, hooves]
    usd_names, usd_positions = usd_joint_paths(paths["usdc"])
    assert usd_names == names
    bvh_names, bvh_positions = bvh_joint_paths(read_bvh(paths["bvh"]))
    bvh_hooves = bvh_positions[:, [bvh_names.index(names[h]) for h in hooves]]
    assert gltf_hooves.shape == (clip.frame_count, 4, 3)
    assert np.abs(usd_positions[:, hooves] - gltf_hooves).max() < 1e-3
    assert np.abs(bvh_hooves - gltf_hooves).max() < 1e-3


@pytest.mark.parametrize("suffix", FORMATS)
def test_two_bakes_give_byte_identical_files(tmp_path, suffix):
    contents = []
    for attempt in ("a", "b"):
        (tmp_path / attempt).mkdir()
        output = tmp_path / attempt / f"walk.{suffix}"
        assert run("--gait", "walk", "--cycles", "2", "-o", str(output)).exit_code == 0
        contents.append(output.read_bytes())
    assert contents[0] == contents[1]


def test_a_folder_of_gaits_bakes_every_preset_in_every_format(tmp_path):
    out = tmp_path / "out"
    report = tmp_path / "report.json"
    result = run("--gait", str(ROOT / "gaits"), "-o", f"{out}/", "--format",
                 "glb,usdc,usdz,bvh", "--report", str(report))
    assert result.exit_code == 0, result.stderr
    expected = {f"{name}.{suffix}" for name in ALL_PRESETS for suffix in ("glb", "usdc", "usdz",
                                                                       "bvh")}
    assert {path.name for path in out.iterdir()} == expected
    assert result.stderr.strip().splitlines()[-1].startswith(
        f"quadbake: wrote {len(expected)} files for {len(ALL_PRESETS)} of {len(ALL_PRESETS)} gaits")
    reports = validate_gltf(*sorted(out.glob("*.glb")))
    assert all((r["errors"], r["warnings"]) == (0, 0) for r in reports)
    import json
    assert [clip["gait"] for clip in json.loads(report.read_text())["clips"]] == ALL_PRESETS


def test_one_gait_into_a_folder_and_format_overrides_the_suffix(tmp_path):
    assert run("--gait", "amble", "-o", f"{tmp_path}/", "--format", "usda").exit_code == 0
    assert (tmp_path / "amble.usda").read_text().startswith("#usda 1.0")
    several = run("--gait", "walk", "-o", f"{tmp_path}/many/", "--format", "glb,usdz,bvh")
    assert several.exit_code == 0, several.stderr
    assert {p.name for p in (tmp_path / "many").iterdir()} == {"walk.glb", "walk.usdz",
                                                                "walk.bvh"}
    assert several.stderr.count("walk.") == 3
    odd = tmp_path / "horse.anim"
    assert run("--gait", "amble", "-o", str(odd), "--format", "glb").exit_code == 0
    assert odd.read_bytes()[:4] == b"glTF"


@pytest.mark.parametrize("args, words", [
    (["--gait", "walk", "--gait", "trot", "-o", "two.usdc"], "give a folder"),
    (["--gait", "walk", "--gait", "trot", "-o", "two.bvh"], "give a folder"),
    (["--gait", "walk", "-o", "x.glb", "--format", "glb,bvh"], "need a folder"),
    (["--gait", "walk", "-o", "out/", "--format", "glb,fbx"], "unknown output format 'fbx'"),
    (["--gait", "walk", "-o", "x"], "has no suffix"),
    (["--gait", "walk", "--gait", "walk", "-o", "out/"], "same files"),
])
def test_impossible_combinations_are_clear_errors(tmp_path, monkeypatch, args, words):
    monkeypatch.chdir(tmp_path)
    result = run(*args)
    assert result.exit_code == 2
    assert len(result.stderr.splitlines()) == 1 and words in result.stderr, result.stderr
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("suffix, wants_pxr", [("glb", False), ("bvh", False), ("usdc", True)])
def test_only_usd_bakes_import_usd_core(tmp_path, suffix, wants_pxr):
    code = ("import sys\nfrom quadbake import cli\ntry:\n"
            f"    cli.main(['--gait', 'walk', '-o', {str(tmp_path / ('x.' + suffix))!r}])\n"
            "except SystemExit as done:\n    assert done.code == 0\n"
            "print('pxr' in sys.modules)\n")
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          timeout=120)
    assert done.stdout.strip() == str(wants_pxr), done.stderr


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
