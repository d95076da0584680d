"""The command line through click's runner: good bakes and what they say, the report, in-place
root motion in the file, the spec reference."""

from __future__ import annotations

import json

import pytest


def test_bake_by_preset_name_writes_the_file_and_says_so(tmp_path, cli_run):
    output = tmp_path / "horse.glb"
    result = cli_run("--gait", "amble", "-o", str(output))
    assert result.exit_code == 0, result.stderr
    assert output.read_bytes()[:4] == b"glTF"
    assert f"wrote {output}" in result.stderr and result.stdout == ""
    assert [p.name for p in tmp_path.iterdir()] == ["horse.glb"]  # no temporary left


def test_report_holds_what_the_bake_measured(tmp_path, cli_run):
    report = tmp_path / "walk.json"
    result = cli_run("--gait", "walk", "--fps", "60", "--cycles", "2", "--report", str(report),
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


def test_in_place_records_the_speed_in_the_file(tmp_path, cli_run):
    import pygltflib
    output = tmp_path / "walk.gltf"
    assert cli_run("--gait", "walk", "--in-place", "-o", str(output)).exit_code == 0
    extras = pygltflib.GLTF2().load(str(output)).animations[0].extras
    assert extras["root_motion"] == "in-place" and extras["speed_m_s"] == 1.5


def test_an_in_place_sequence_records_its_changing_speed(tmp_path, cli_run):
    output = tmp_path / "seq.gltf"
    result = cli_run("--gait", "walk_trot_canter", "--root-motion", "in-place", "-o",
                     str(output))
    assert result.exit_code == 0, result.stderr
    extras = json.loads(output.read_text())["animations"][0]["extras"]
    assert extras["root_motion"] == "in-place"
    speeds = dict((t, v) for t, v in extras["speed_keys_s_m_s"])
    assert speeds[0.0] == pytest.approx(1.5) and speeds[12.0] == pytest.approx(5.5)


def test_the_spec_reference_prints_every_section(cli_run):
    result = cli_run("--print-spec-reference")
    assert result.exit_code == 0
    for key in ("paper_motion_frequency:", "m_osc_deg:", "l_osc_m:", "head_oscillation:",
                "tail_swing:", "impact_phase:", "impact_duration:", "lift_m:"):
        assert key in result.stdout
