"""The command line through click's runner and through the installed entry point: good bakes,
one-line errors for every kind of bad input, no file left behind, determinism, wheels."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest
from click.testing import CliRunner

from quadbake import cli
from quadbake.inputs import gait_file

from conftest import ROOT

SCRIPT = Path(sys.executable).parent / "quadbake"
GOOD_SPEC = (ROOT / "gaits" / "trot.yaml").read_text()


def run(*args: str):
    return CliRunner().invoke(cli.main, list(args))


def test_bake_by_preset_name_writes_the_file_and_says_so(tmp_path):
    output = tmp_path / "horse.glb"
    result = run("--gait", "amble", "-o", str(output))
    assert result.exit_code == 0, result.stderr
    assert output.read_bytes()[:4] == b"glTF"
    assert f"wrote {output}" in result.stderr and result.stdout == ""
    assert [p.name for p in tmp_path.iterdir()] == ["horse.glb"]  # no temporary left


def test_report_holds_what_the_bake_measured(tmp_path):
    report = tmp_path / "walk.json"
    result = run("--gait", "walk", "--fps", "60", "--cycles", "2", "--report", str(report),
                 "-o", str(tmp_path / "walk.glb"))
    assert result.exit_code == 0, result.stderr
    document = json.loads(report.read_text())
    (measured,) = document["clips"]
    assert measured["gait"] == "walk" and measured["fps"] == 60 and measured["strides"] == 2
    assert set(measured["legs"]) == {"front_left", "front_right", "hind_left", "hind_right"}
    for leg in measured["legs"].values():
        assert set(leg) >= {"duty_factor", "touchdown_phase", "max_stance_slip_m",
                            "unreached_ik_frames"}
        assert 0.6 <= leg["duty_factor"] <= 0.7 and leg["max_stance_slip_m"] < 1e-3
    assert measured["stride_length_m"] == pytest.approx(
        measured["speed_m_s"] / measured["stride_frequency_hz"])
    assert 0.1 < measured["froude"] < 0.3


def test_in_place_records_the_speed_in_the_file(tmp_path):
    import pygltflib
    output = tmp_path / "walk.gltf"
    assert run("--gait", "walk", "--in-place", "-o", str(output)).exit_code == 0
    extras = pygltflib.GLTF2().load(str(output)).animations[0].extras
    assert extras["root_motion"] == "in_place" and extras["speed_m_s"] == 1.5


def test_the_spec_reference_prints_every_section():
    result = run("--print-spec-reference")
    assert result.exit_code == 0
    for key in ("paper_motion_frequency:", "m_osc_deg:", "l_osc_m:", "head_oscillation:",
                "tail_swing:", "impact_phase:", "impact_duration:", "lift_m:"):
        assert key in result.stdout


def bad_inputs(tmp_path: Path):
    def spec_file(text: str) -> str:
        path = tmp_path / f"bad{len(list(tmp_path.glob('bad*.yaml')))}.yaml"
        path.write_text(text)
        return str(path)
    out = str(tmp_path / "out.glb")
    return {
        "missing gait file": (["--gait", str(tmp_path / "nope.yaml"), "-o", out], "no such file"),
        "unknown preset": (["--gait", "gallopp", "-o", out], "no bundled gait"),
        "yaml syntax": (["--gait", spec_file(GOOD_SPEC + "body: [\n"), "-o", out],
                        "YAML syntax error"),
        "misspelt key": (["--gait", spec_file(GOOD_SPEC.replace("speed_m_s", "speedm_s")), "-o",
                          out], "did you mean 'speed_m_s'"),
        "out of range": (["--gait", spec_file(GOOD_SPEC.replace("lift_m: 0.12", "lift_m: 3")),
                          "-o", out], "out of range"),
        "bad option": (["--gait", "trot", "--fsp", "30", "-o", out], "--fsp"),
        "bad value": (["--gait", "trot", "--fps", "0", "-o", out], "--fps"),
        "unknown format": (["--gait", "trot", "-o", str(tmp_path / "out.fbx")],
                           "unknown output format"),
        "missing output": (["--gait", "trot"], "missing -o"),
        "missing folder": (["--gait", "trot", "-o", str(tmp_path / "no" / "out.glb")],
                           "does not exist"),
        "folder output is a file": (["--gait", "trot", "-o", spec_file("x") + "/"],
                                    "expected a folder"),
        "unknown skeleton": (["--gait", "trot", "--skeleton", "zebra", "-o", out],
                             "no bundled skeleton"),
        "report not json": (["--gait", "trot", "--report", str(tmp_path / "r.txt"), "-o", out],
                            "expected a .json file"),
        "tolerance below float32": (["--gait", "trot", "--tolerance", "0.0001", "-o", out],
                                    "--tolerance"),
    }


CASES = ["missing gait file", "unknown preset", "yaml syntax", "misspelt key", "out of range",
         "bad option", "bad value", "unknown format", "missing output", "missing folder",
         "folder output is a file", "unknown skeleton", "report not json",
         "tolerance below float32"]


@pytest.mark.parametrize("case", CASES)
def test_bad_input_is_one_line_exit_2_and_no_file(tmp_path, case):
    args, words = bad_inputs(tmp_path)[case]
    result = run(*args)
    assert result.exit_code == 2, (result.stdout, result.stderr)
    lines = result.stderr.splitlines()
    assert len(lines) == 1 and lines[0].startswith("quadbake: error: "), result.stderr
    assert words in lines[0]
    assert "Traceback" not in result.stderr and result.stdout == ""
    assert not (tmp_path / "out.glb").exists() and not (tmp_path / "out.fbx").exists()
    assert [p.name for p in tmp_path.iterdir() if p.name.startswith(".")] == []


def test_a_failed_run_never_clobbers_an_existing_file(tmp_path):
    output = tmp_path / "horse.glb"
    output.write_bytes(b"keep me")
    bad = tmp_path / "bad.yaml"
    bad.write_text(GOOD_SPEC.replace("speed_m_s: 3.25", "speed_m_s: -3"))
    assert run("--gait", str(bad), "-o", str(output)).exit_code == 2
    assert output.read_bytes() == b"keep me"


def test_a_failed_write_leaves_no_partial_file(tmp_path):
    from quadbake.files import write_atomically

    def half_then_fail(temporary: Path) -> None:
        temporary.write_bytes(b"half a fi")
        raise OSError(28, "No space left on device")
    output = tmp_path / "horse.glb"
    output.write_bytes(b"keep me")
    with pytest.raises(Exception, match="No space left on device"):
        write_atomically(output, half_then_fail)
    assert output.read_bytes() == b"keep me"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["horse.glb"]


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
    """Built and installed apart from the checkout, `--gait amble` still resolves."""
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
    done = subprocess.run([sys.executable, "-c", code, "--gait", "amble", "--skeleton", "horse",
                           "-o", "horse.glb"], capture_output=True, text=True, cwd=tmp_path,
                          env=environment, timeout=120)
    assert done.returncode == 0, done.stderr
    assert done.stderr.splitlines()[0].startswith(str(site))
    assert (tmp_path / "horse.glb").is_file()
