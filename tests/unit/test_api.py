"""The public Python API (quadbake/api.py, quadbake/__init__.py) and its documentation."""

from __future__ import annotations

import dataclasses
import re
import subprocess
import sys

import pytest
from click.testing import CliRunner

import quadbake
from quadbake import cli

from conftest import ROOT
from readers import read_bvh


def python_blocks(path) -> list[str]:
    return re.findall(r"```python\n(.*?)```", path.read_text(), re.S)


@pytest.mark.parametrize("document", ["docs/index.md", "docs/api.md"])
def test_the_documented_examples_run(tmp_path, document):
    blocks = python_blocks(ROOT / document)
    assert blocks, f"{document} shows no Python example"
    for block in blocks:
        done = subprocess.run([sys.executable, "-c", block], cwd=tmp_path, capture_output=True,
                              text=True, timeout=300)
        assert done.returncode == 0, done.stderr
    assert (tmp_path / "trot.glb").stat().st_size > 0


def test_import_quadbake_is_light():
    code = ("import sys, quadbake; heavy = [m for m in ('numpy', 'yaml', 'pxr', 'click', "
            "'quadbake.pipeline') if m in sys.modules]; print(heavy)")
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          check=True)
    assert done.stdout.strip() == "[]"


def test_every_public_name_is_documented_and_has_a_docstring():
    documented = (ROOT / "docs" / "api.md").read_text()
    for name in quadbake.__all__:
        assert re.search(rf"^### `(quadbake\.)?{re.escape(name)}\b", documented, re.M), name
        if name != "__version__":
            assert getattr(quadbake, name).__doc__, name
    with pytest.raises(AttributeError):
        quadbake.no_such_name  # noqa: B018


def test_dir_lists_every_public_name_before_any_is_loaded():
    # A fresh interpreter: here the names are loaded already. dir() is what editors and the
    # REPL complete from; the lazy names are not module globals until first used.
    code = ("import sys, quadbake; names = dir(quadbake); "
            "print([n for n in quadbake.__all__ if n not in names], 'numpy' in sys.modules)")
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          check=True)
    assert done.stdout.strip() == "[] False"


def test_a_bake_saved_from_the_api_is_the_file_the_command_writes(tmp_path):
    quadbake.bake("trot", fps=60, cycles=2).save(tmp_path / "api.glb")
    quadbake.bake("walk", root_motion="in-place", fps=30).save(tmp_path / "api.bvh",
                                                              bvh_units="cm")
    runner = CliRunner()
    for arguments, name in ((["--gait", "trot", "--fps", "60", "--cycles", "2"], "api.glb"),
                            # A BVH at the fps asked for (without one, its own: below).
                            (["--gait", "walk", "--in-place", "--bvh-units", "cm", "--fps", "30"],
                             "api.bvh")):
        target = tmp_path / f"cli{name[3:]}"
        assert runner.invoke(cli.main, arguments + ["-o", str(target)]).exit_code == 0
        assert target.read_bytes() == (tmp_path / name).read_bytes()


def test_a_bvh_with_no_fps_is_the_bake_at_the_rate_its_summary_names(tmp_path):
    """With no --fps a BVH is baked at a rate of its own: the walk's at 60 fps, the file
    `bake(fps=60)` saves, and its summary line says so."""
    quadbake.bake("walk", fps=60).save(tmp_path / "api.bvh")
    done = CliRunner().invoke(cli.main, ["--gait", "walk", "-o", str(tmp_path / "cli.bvh")])
    assert done.exit_code == 0, done.output
    assert (tmp_path / "cli.bvh").read_bytes() == (tmp_path / "api.bvh").read_bytes()
    assert "at 60 fps, the lowest of 60, 120, 240 holding planted hooves" in done.output


@pytest.mark.parametrize("gait, rate", [("walk", 60), ("trot", 120)])
def test_a_bvh_saved_from_a_bake_with_no_fps_is_at_the_commands_rate(tmp_path, gait, rate):
    """`bake(gait).save("x.bvh")` with no fps writes the file the command line writes with no
    --fps: at the lowest of 60, 120 and 240 fps whose frames hold the planted hooves, which
    the command's summary names (walk 60, trot 120). The clip itself stays at 30 fps, and an
    fps given is kept for a BVH too."""
    result = quadbake.bake(gait)
    result.save(tmp_path / "api.bvh")
    done = CliRunner().invoke(cli.main, ["--gait", gait, "-o", str(tmp_path / "cli.bvh")])
    assert done.exit_code == 0, done.output
    assert f"at {rate} fps, the lowest of 60, 120, 240 holding planted hooves" in done.output
    assert (tmp_path / "api.bvh").read_bytes() == (tmp_path / "cli.bvh").read_bytes()
    assert read_bvh(tmp_path / "api.bvh").frame_time == pytest.approx(1 / rate, rel=1e-9)
    assert result.clip.fps == 30
    quadbake.bake(gait, fps=30).save(tmp_path / "thirty.bvh")
    assert read_bvh(tmp_path / "thirty.bvh").frame_time == pytest.approx(1 / 30, rel=1e-9)


def test_saving_bvh_and_fbx_again_bakes_their_frames_once(tmp_path):
    """Where no fps was chosen, the frames of a BVH or FBX file are baked for it on the first
    save. Later saves write those frames again: the same bytes, with no second bake."""
    result = quadbake.bake("walk")
    bakes = []

    def counted():
        bakes.append(1)
        return result.for_frames()

    counting = dataclasses.replace(result, for_frames=counted)
    counting.save(tmp_path / "first.bvh")
    counting.save(tmp_path / "second.bvh")
    assert len(bakes) == 1
    assert (tmp_path / "first.bvh").read_bytes() == (tmp_path / "second.bvh").read_bytes()


def test_the_report_is_the_one_the_command_writes(tmp_path):
    result = quadbake.bake("canter", fps=30)
    report = tmp_path / "report.json"
    CliRunner().invoke(cli.main, ["--gait", "canter", "-o", str(tmp_path / "c.glb"),
                                  "--report", str(report)])
    import json
    assert json.loads(report.read_text())["clips"] == [json.loads(json.dumps(result.report))]
    assert quadbake.measure(tmp_path / "c.glb")[0]["footfall_order"] == \
        result.report["footfall_order"]


def test_a_spec_object_and_a_speed_bake_as_their_names_do():
    walk = quadbake.load_gait("walk")
    assert isinstance(walk, quadbake.GaitSpec)
    by_object = quadbake.bake(walk, skeleton=quadbake.load_skeleton("horse"))
    by_name = quadbake.bake("walk")
    assert (by_object.clip.local_rotations == by_name.clip.local_rotations).all()
    faster = quadbake.bake(walk, speed=1.8)
    assert faster.clip.metadata["speed_m_s"] == pytest.approx(1.8)
    assert quadbake.bake(speed=7.0).clip.name == "canter"


def test_the_librarys_errors_name_files_lines_keys_and_arguments_never_flags(write_yaml):
    sequence = write_yaml("sequence:\n  - gait: walk\n    seconds: 2\n  - gait: trott\n"
                          "    seconds: 2\n", "sequence.yaml")
    cases = [
        (lambda: quadbake.bake(sequence), f"{sequence}:4: sequence[1].gait: 'trott': no such"),
        (lambda: quadbake.bake("trott"), "trott: gait: no such file"),
        (lambda: quadbake.bake("trot", fps=0), "fps: 0 is out of range"),
        (lambda: quadbake.bake("trot", seconds=float("nan")), "seconds: nan is out of range"),
        (lambda: quadbake.bake("trot", root_motion="sideways"), "root_motion: 'sideways'"),
        (lambda: quadbake.bake("trot", skeleton="pony"), "pony: skeleton: no such file"),
        (lambda: quadbake.bake_batch("trot", "x.glb", jobs=0), "jobs: 0 is out of range"),
        (lambda: quadbake.bake_batch(["walk", "trot"], "x.bvh"), "x.bvh: bvh holds one clip"),
    ]
    for call, start in cases:
        with pytest.raises(quadbake.QuadbakeError) as caught:
            call()
        assert str(caught.value).startswith(start), str(caught.value)
        assert "--" not in str(caught.value)


def test_the_command_words_the_same_errors_as_its_flags(tmp_path):
    runner = CliRunner()
    for arguments, start in ((["--gait", "trott"], "trott: --gait: no such file"),
                             (["--gait", "trot", "--fps", "0"], "--fps: 0 is out of range"),
                             (["--gait", "trot", "--jobs", "0"], "--jobs: 0 is out of range")):
        result = runner.invoke(cli.main, arguments + ["-o", str(tmp_path / "x.glb")])
        assert result.exit_code == 2
        assert result.output.startswith(f"quadbake: error: {start}"), result.output
    assert not (tmp_path / "x.glb").exists()


def test_save_refuses_what_a_format_cannot_hold_and_writes_nothing(tmp_path):
    result = quadbake.bake("trot")
    with pytest.raises(quadbake.QuadbakeError, match="tolerance_mm reduces glTF keys"):
        result.save(tmp_path / "t.bvh", tolerance_mm=1.0)
    with pytest.raises(quadbake.QuadbakeError, match="unknown output format"):
        result.save(tmp_path / "t.obj")
    with pytest.raises(quadbake.QuadbakeError, match="bvh_units"):
        result.save(tmp_path / "t.bvh", bvh_units="inch")
    assert list(tmp_path.iterdir()) == []


def test_bake_batch_reports_each_outcome_in_order(tmp_path):
    seen = []
    outcomes = quadbake.bake_batch(["walk", "trot"], f"{tmp_path}/", formats=["glb", "bvh"],
                                   report=True, jobs=2,
                                   on_outcome=lambda *arguments: seen.append(arguments))
    assert [outcome.job.gaits[0].stem for outcome in outcomes] == ["walk", "trot"]
    assert [(finished, total) for _, finished, total in seen] == [(1, 2), (2, 2)]
    assert all(not outcome.errors and len(outcome.written) == 2 and outcome.reports
               for outcome in outcomes)


def test_a_speed_for_a_standing_gait_is_an_error_naming_the_argument():
    import quadbake
    with pytest.raises(quadbake.QuadbakeError) as caught:
        quadbake.bake("stand", speed=1.0)
    assert caught.value.argument == "speed" and "stands" in caught.value.message
