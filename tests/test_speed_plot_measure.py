"""Asking for a speed instead of a gait, drawing the gait, and measuring existing files."""

from __future__ import annotations

import json
import sys

import pytest
from click.testing import CliRunner

from quadbake import cli
from quadbake import export
from quadbake.analysis import metrics
from quadbake.inputs import skeleton_file
from quadbake.rig import skeleton
from quadbake.model import speed
from quadbake.export import gltf

from conftest import REFERENCE, baked, horse


def run(*args: str):
    return CliRunner().invoke(cli.main, list(args))


@pytest.mark.parametrize("metres_per_second, gait", [
    (1.2, "walk"), (2.0, "walk"), (2.5, "trot"), (4.5, "trot"), (6.0, "canter"),
    (7.5, "canter"), (9.0, "gallop"), (14.0, "gallop")])
def test_speed_picks_the_gait_and_sets_the_stride_by_dynamic_similarity(
        tmp_path, metres_per_second, gait):
    report_path = tmp_path / "report.json"
    result = run("--speed", str(metres_per_second), "-o", str(tmp_path / "horse.glb"),
                 "--report", str(report_path))
    assert result.exit_code == 0, result.stderr
    (report,) = json.loads(report_path.read_text())["clips"]
    assert report["gait"] == gait
    hip = skeleton.hip_height(horse())
    froude = metres_per_second ** 2 / (metrics.GRAVITY * hip)
    law = 2.3 * hip * froude ** 0.3  # the reference's lambda / h = 2.3 * Froude^0.3
    assert report["speed_m_s"] == pytest.approx(metres_per_second, rel=1e-6)
    # The stride rounds to whole frames at 30 fps: the measured stride is within a frame's worth.
    assert report["stride_length_m"] == pytest.approx(law, rel=1 / 15)
    assert report["froude"] == pytest.approx(froude, rel=1e-6)
    assert all(leg["unreached_ik_frames"] == 0 for leg in report["legs"].values())
    assert report["max_stance_slip_m"] < 1e-3
    walking = gait == "walk"
    assert (min(report["duty_factor"].values()) > 0.5) == walking


def test_the_bands_follow_the_reference_walk_to_trot_froude():
    hip = skeleton.hip_height(horse())
    transition = REFERENCE["gaits"]["walk"]["walk_to_trot_froude"]
    at = (transition * metrics.GRAVITY * hip) ** 0.5
    assert speed.gait_for(at * 0.99, hip) == "walk" and speed.gait_for(at * 1.01, hip) == "trot"


def test_duty_factor_falls_with_speed_as_measured_at_the_trot():
    """J Exp Biol 209:455: trot duty factor 0.47 at Froude 0.5 to 0.39 at Froude 1.0."""
    hip = skeleton.hip_height(horse())
    from quadbake.inputs import resources
    from quadbake.inputs import gait_file
    trot = gait_file.load(resources.find_gait("trot"))
    duties = [speed.at_speed(trot, (fr * metrics.GRAVITY * hip) ** 0.5, hip).legs[0].duty_factor
              for fr in (0.5, 1.0)]
    assert duties[1] / duties[0] == pytest.approx(0.39 / 0.47, rel=0.03)


@pytest.mark.parametrize("args, words", [
    (["--speed", "40", "-o", "x.glb"], "out of range"),
    (["--speed", "0.1", "-o", "x.glb"], "out of range"),
    (["--speed", "fast", "-o", "x.glb"], "--speed"),
])
def test_bad_speeds(tmp_path, monkeypatch, args, words):
    monkeypatch.chdir(tmp_path)
    result = run(*args)
    assert result.exit_code == 2 and words in result.stderr and len(result.stderr.splitlines()) == 1
    assert list(tmp_path.iterdir()) == []


def test_plots_are_png_diagrams_for_one_clip_or_a_folder(tmp_path):
    single = tmp_path / "walk.png"
    assert run("--gait", "walk", "-o", str(tmp_path / "walk.glb"), "--plot",
               str(single)).exit_code == 0
    assert single.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and single.stat().st_size > 10000
    out = tmp_path / "out"
    result = run("--gait", "walk", "--gait", "trot", "-o", f"{out}/", "--plot", f"{out}/")
    assert result.exit_code == 0, result.stderr
    assert {p.name for p in out.iterdir()} == {"walk.glb", "trot.glb", "walk.png", "trot.png"}
    bad = run("--gait", "walk", "--gait", "trot", "-o", f"{out}/", "--plot", "one.png")
    assert bad.exit_code == 2 and "give a folder" in bad.stderr


def test_plotting_without_matplotlib_says_how_to_install_it(tmp_path, monkeypatch):
    monkeypatch.setitem(sys.modules, "matplotlib", None)
    result = run("--gait", "walk", "-o", str(tmp_path / "walk.glb"), "--plot",
                 str(tmp_path / "walk.png"))
    assert result.exit_code == 2
    assert "pip install 'quadbake[plot]'" in result.stderr
    assert not (tmp_path / "walk.png").exists()


def test_measure_reads_a_gltf_back_and_gives_the_bakes_figures(tmp_path):
    path = tmp_path / "horse.glb"
    clips = [baked("walk", fps=60).clip, baked("canter", fps=60).clip]
    export.write(path, horse(), clips)
    result = run("--measure", str(path))
    assert result.exit_code == 0, result.stderr
    measured = json.loads(result.stdout)["clips"]
    assert [entry["clip"] for entry in measured] == ["walk", "canter"]
    for entry, name in zip(measured, ("walk", "canter")):
        expected = baked(name, fps=60).report
        assert entry["fps"] == 60 and entry["frames"] == expected["frames"]
        for key in ("stride_frequency_hz", "speed_m_s", "froude", "suspension_share"):
            assert entry[key] == pytest.approx(expected[key], rel=1e-3, abs=1e-3), key
        assert entry["footfall_order"] == expected["footfall_order"]
        for leg in entry["legs"]:
            assert entry["legs"][leg]["duty_factor"] == pytest.approx(
                expected["legs"][leg]["duty_factor"], abs=2e-3)


def test_measure_resamples_a_foreign_layout(tmp_path):
    """A file keyed at half the frames it was baked at is resampled at its own spacing."""
    clip = baked("trot", fps=60, cycles=2).clip
    sparse = type(clip)(clip.name, 30, clip.times[::2], clip.local_translations[::2],
                        clip.local_rotations[::2])
    path = tmp_path / "sparse.gltf"
    export.write(path, horse(), [sparse])
    rig, (read,) = gltf.read(path)
    assert read.fps == 30 and read.frame_count == sparse.frame_count
    assert rig.joint_names == horse().joint_names
    figures = metrics.measure(read, rig)
    assert figures["stride_frequency_hz"] == pytest.approx(1.5, rel=1e-3)
    assert figures["beats"] == 2


@pytest.mark.parametrize("content, words", [
    (b"not a gltf", "not a readable glTF"),
])
def test_measure_rejects_what_it_cannot_read(tmp_path, content, words):
    path = tmp_path / "broken.glb"
    path.write_bytes(content)
    result = run("--measure", str(path))
    assert result.exit_code == 2 and words in result.stderr
    missing = run("--measure", str(tmp_path / "none.glb"))
    assert missing.exit_code == 2 and "no such file" in missing.stderr


def test_measure_reads_a_file_another_tool_rewrote(tmp_path):
    """gltfpack (npm, installed by the Makefile) resamples and quantizes the keys; measuring its
    file still finds the gait."""
    import shutil
    import subprocess
    from conftest import TOOLS
    packer = TOOLS / "node_modules" / "gltfpack" / "cli.js"
    assert packer.is_file(), "run `make test`: it installs gltfpack into tests/tools"
    source, packed = tmp_path / "trot.glb", tmp_path / "packed.glb"
    export.write(source, horse(), [baked("trot", fps=60, cycles=2).clip])
    subprocess.run([shutil.which("node"), str(packer), "-i", str(source), "-o", str(packed)],
                   check=True, capture_output=True, timeout=120)
    result = run("--measure", str(packed))
    assert result.exit_code == 0, result.stderr
    (entry,) = json.loads(result.stdout)["clips"]
    assert entry["stride_frequency_hz"] == pytest.approx(1.5, rel=0.02)
    assert entry["footfall_order"] == [["LH", "RF"], ["RH", "LF"]]
    assert entry["speed_m_s"] == pytest.approx(3.25, rel=0.02)
