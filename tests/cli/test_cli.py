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


def _failing_gait(tmp_path):
    """The walk with a key past the longest clip: the gait loads, its bake fails (exit 2)."""
    from quadbake.inputs import resources
    path = tmp_path / "bad.yaml"
    path.write_text(resources.find_gait("walk").read_text().replace(
        "stride_frequency_hz: 0.9 ", "stride_frequency_hz: {0: 1, 1e6: 2} "))
    return path


def test_a_failed_bake_writes_no_report(tmp_path, cli_run):
    report = tmp_path / "r.json"
    result = cli_run("--gait", str(_failing_gait(tmp_path)), "-o", str(tmp_path / "w.glb"),
                     "--report", str(report))
    assert result.exit_code == 2 and "past the longest clip" in result.stderr
    assert sorted(p.name for p in tmp_path.iterdir()) == ["bad.yaml"]  # nor a temporary


def test_a_batch_with_a_failed_gait_writes_no_report(tmp_path, cli_run):
    # The walk's clip is written; a report without the failed gait would read as the whole run.
    report = tmp_path / "r.json"
    result = cli_run("--gait", str(_failing_gait(tmp_path)), "--gait", "walk",
                     "-o", str(tmp_path / "out") + "/", "--report", str(report))
    assert result.exit_code == 2 and "failed: bad" in result.stderr
    assert [p.name for p in (tmp_path / "out").iterdir()] == ["walk.glb"]
    assert not report.exists()


def test_a_failed_bake_leaves_an_earlier_report_as_it_was(tmp_path, cli_run):
    report = tmp_path / "r.json"
    assert cli_run("--gait", "walk", "-o", str(tmp_path / "w.glb"), "--report",
                   str(report)).exit_code == 0
    before = report.read_bytes()
    assert json.loads(before)["clips"][0]["gait"] == "walk"
    result = cli_run("--gait", str(_failing_gait(tmp_path)), "-o", str(tmp_path / "w.glb"),
                     "--report", str(report))
    assert result.exit_code == 2 and report.read_bytes() == before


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
