"""The paper's two tiers: sequences of gaits with transitions, animated values, the animator's
layer over the procedural base, and the root motion modes."""

from __future__ import annotations

import json

import numpy as np
import pytest
from click.testing import CliRunner

from quadbake import pipeline
from quadbake.settings import Settings
from quadbake import cli
from quadbake.rig import kinematics
from quadbake.analysis import metrics
from quadbake.rig import quat
from quadbake.inputs import resources
from quadbake.inputs import gait_file
from quadbake.rig.clip import Clip
from quadbake.errors import QuadbakeError

from conftest import horse, validate_gltf
from readers import gltf_document


def baked_spec(path_or_name, **settings) -> pipeline.BakeResult:
    gait = gait_file.load(resources.find_gait(str(path_or_name)))
    return pipeline.bake(gait, horse(), Settings(**settings))


def window(clip: Clip, start: float, end: float) -> Clip:
    keep = (clip.times >= start - 1e-9) & (clip.times <= end + 1e-9)
    return Clip(clip.name, clip.fps, clip.times[keep] - clip.times[keep][0],
                clip.local_translations[keep], clip.local_rotations[keep])


def rotation_steps(clip: Clip) -> np.ndarray:
    """(F - 1,) the largest frame-to-frame change of any joint's local rotation, degrees."""
    steps = quat.angle_between(clip.local_rotations[1:], clip.local_rotations[:-1])
    return np.degrees(steps.max(axis=1))


@pytest.fixture(scope="module")
def sequence():
    return baked_spec("walk_trot_canter")


def test_the_sequence_is_one_continuous_clip_with_planted_hooves(sequence):
    clip, report = sequence.clip, sequence.report
    assert clip.frame_count == 12 * 30 + 1
    assert np.array_equal(clip.times, np.arange(clip.frame_count) / 30)
    assert report["max_stance_slip_m"] < 1e-3
    assert report["lowest_hoof_height_m"] >= -1e-9
    assert all(leg["unreached_ik_frames"] == 0 for leg in report["legs"].values())
    hooves = metrics.joint_world_positions(clip, horse())[:, horse().hoof_joints]
    for leg in range(4):
        down = hooves[:, leg, 1] < metrics.CONTACT_HEIGHT
        for first, last in metrics.contact_runs(down):
            drift = np.linalg.norm(hooves[first:last + 1, leg] - hooves[first, leg], axis=-1)
            assert drift.max() < 1e-3, (leg, first)


def test_the_transitions_pop_no_joint_further_than_the_steady_gaits(sequence):
    steps = rotation_steps(sequence.clip)
    times = sequence.clip.times[1:]
    blending = ((times > 4.0) & (times <= 5.0)) | ((times > 8.0) & (times <= 9.0))
    steady = ((times > 1.0) & (times <= 4.0)) | ((times > 5.5) & (times <= 8.0)) | (times > 9.5)
    assert steps[blending].max() <= steps[steady].max() + 1e-6


def test_the_root_speed_changes_smoothly(sequence):
    root = sequence.clip.local_translations[:, 0, 2]
    speed = np.diff(root) * 30
    assert speed[:30].mean() == pytest.approx(1.5, rel=0.01)     # the walk
    assert speed[-30:].mean() == pytest.approx(5.5, rel=0.01)    # the canter
    assert np.abs(np.diff(speed)).max() * 30 < 10.0              # under 1 g of acceleration
    assert np.all(speed > 0)


def test_the_first_and_last_seconds_measure_as_the_gaits_they_are(sequence):
    walk = metrics.measure(window(sequence.clip, 0.0, 4.0), horse(), looping=False)
    assert walk["footfall_order"] == [["LH"], ["LF"], ["RH"], ["RF"]]
    assert walk["lateral_phase"] == pytest.approx(0.25, abs=0.03)
    assert 0.58 <= walk["duty_factor"]["fore"] <= 0.68 and walk["suspension_share"] == 0.0
    assert walk["stride_frequency_hz"] == pytest.approx(0.9, rel=0.02)
    canter = metrics.measure(window(sequence.clip, 9.0, 12.0), horse(), looping=False)
    assert canter["footfall_order"] == [["LH"], ["RH", "LF"], ["RF"]]
    assert canter["beats"] == 3 and canter["suspensions_per_stride"] == 1
    assert canter["stride_frequency_hz"] == pytest.approx(1.8, rel=0.02)
    assert canter["speed_m_s"] == pytest.approx(5.5, rel=0.01)


def test_the_sequence_is_validator_clean_and_plays_in_one_animation(tmp_path, sequence):
    from quadbake import export
    path = tmp_path / "walk_trot_canter.glb"
    export.write(path, horse(), [sequence.clip])
    (report,) = validate_gltf(path)
    assert (report["errors"], report["warnings"]) == (0, 0), report
    document, _ = gltf_document(path)
    assert [a.name for a in document.animations] == ["walk_trot_canter"]


def test_an_animated_speed_ramp_keeps_hooves_planted():
    result = baked_spec("walk_speed_up")
    assert result.clip.frame_count == 6 * 30 + 1
    assert result.report["max_stance_slip_m"] < 1e-3
    assert all(leg["unreached_ik_frames"] == 0 for leg in result.report["legs"].values())
    speed = np.diff(result.clip.local_translations[:, 0, 2]) * 30
    assert speed[0] == pytest.approx(1.3, abs=0.01) and speed[-1] == pytest.approx(1.7, abs=0.01)
    assert np.all(np.diff(speed) >= -1e-9)  # it only speeds up
    keys = result.clip.metadata["speed_keys_s_m_s"]
    assert keys[0] == [0.0, 1.3] and keys[-1][1] == pytest.approx(1.7)


LAYERED = """{walk}
user_layer:
  - joint: head
    rotate_deg: [-15, 0, 0]
    mode: add
    weight: {{0: 0, 1: 1, 3: 1, 4: 0}}
  - joint: pelvis
    translate_m: [0, -0.08, 0]
    weight: {{0: 1, 4: 1}}
"""


def test_the_layer_changes_only_its_joints_by_the_amount_asked(write_yaml):
    text = LAYERED.format(walk=resources.find_gait("walk").read_text())
    result = pipeline.bake(gait_file.load(write_yaml(text)), horse(), Settings(base_layer=True))
    clip, base = result.clip, result.base
    assert base.name == "walk_base" and clip.frame_count == 4 * 30 + 1
    head, pelvis = horse().index("head"), horse().index("pelvis")
    turned = np.degrees(quat.angle_between(clip.local_rotations[:, head],
                                           base.local_rotations[:, head]))
    seconds = clip.times
    assert turned[seconds == 0].max() < 1e-9
    assert np.allclose(turned[(seconds >= 1) & (seconds <= 3)], 15.0, atol=1e-6)
    assert np.all(turned <= 15.0 + 1e-6)
    lowered = clip.local_translations[:, pelvis, 1] - base.local_translations[:, pelvis, 1]
    assert np.allclose(lowered, -0.08)
    legs = {joint for leg in horse().legs for joint in leg.joints}
    body = [j for j in range(horse().joint_count) if j not in legs | {head, pelvis}]
    assert np.allclose(clip.local_rotations[:, body], base.local_rotations[:, body], atol=1e-12)
    # The lowered body still stands on planted hooves: the leg IK took it up.
    assert result.report["max_stance_slip_m"] < 1e-3
    assert all(leg["unreached_ik_frames"] == 0 for leg in result.report["legs"].values())
    hooves = horse().hoof_joints
    layered_hooves = metrics.joint_world_positions(clip, horse())[:, hooves]
    base_hooves = metrics.joint_world_positions(base, horse())[:, hooves]
    assert np.abs(layered_hooves - base_hooves).max() < 1e-6


def test_each_gait_of_a_sequence_keeps_its_own_layer(write_yaml):
    """A gait's layer plays while that gait does, in and out with the blends (keyed weights
    from the gait's own start); the sequence's layer lies over the whole clip."""
    write_yaml(resources.find_gait("walk").read_text()
               + "user_layer:\n  - joint: head\n    rotate_deg: [-15, 0, 0]\n", "low.yaml")
    write_yaml(resources.find_gait("trot").read_text()
               + "user_layer:\n  - joint: tail_1\n    rotate_deg: [20, 0, 0]\n"
                 "    weight: {0: 0, 2: 0, 3: 1}\n", "tail_up.yaml")
    path = write_yaml("sequence:\n  - gait: low.yaml\n    seconds: 3\n"
                      "  - gait: tail_up.yaml\n    seconds: 5\n    blend: 1\n"
                      "user_layer:\n  - joint: pelvis\n    translate_m: [0, -0.05, 0]\n",
                      "sequence.yaml")
    result = pipeline.bake(gait_file.load(path), horse(), Settings(fps=30, base_layer=True))
    clip, base, seconds = result.clip, result.base, result.clip.times

    def turned(joint: str) -> np.ndarray:
        index = horse().index(joint)
        return np.degrees(quat.angle_between(clip.local_rotations[:, index],
                                             base.local_rotations[:, index]))

    head, tail = turned("head"), turned("tail_1")
    assert np.allclose(head[seconds <= 3], 15.0, atol=1e-6)  # the walk, before its blend out
    assert np.all(head[seconds >= 4] < 1e-6)  # the trot, after the blend
    assert np.all(np.diff(head[(seconds >= 3) & (seconds <= 4)]) < 0)  # fading out
    assert np.all(tail[seconds <= 5] < 1e-6)  # its weight holds 0 until 2 s into the trot
    assert np.allclose(tail[seconds >= 6], 20.0, atol=1e-6)
    pelvis = horse().index("pelvis")
    assert np.allclose(clip.local_translations[:, pelvis, 1]
                       - base.local_translations[:, pelvis, 1], -0.05)


def test_an_unknown_joint_in_a_sequenced_gaits_layer_names_that_gait(write_yaml):
    text = resources.find_gait("walk").read_text() + "user_layer:\n  - joint: heed\n"
    gait = write_yaml(text, "low.yaml")
    path = write_yaml("sequence:\n  - gait: low.yaml\n    seconds: 3\n", "sequence.yaml")
    with pytest.raises(QuadbakeError) as caught:
        pipeline.bake(gait_file.load(path), horse(), Settings())
    assert caught.value.one_line().startswith(
        f"{gait}:{len(text.splitlines())}: user_layer[0].joint: 'heed' is not a joint")


def test_a_replacing_layer_takes_the_joint_over(write_yaml):
    text = resources.find_gait("trot").read_text() + (
        "user_layer:\n  - joint: tail_1\n    rotate_deg: [40, 0, 0]\n    mode: replace\n")
    result = pipeline.bake(gait_file.load(write_yaml(text)), horse(), Settings(seconds=2))
    tail = horse().index("tail_1")
    assert np.allclose(np.abs(np.sum(result.clip.local_rotations[:, tail]
                                     * quat.about_x(np.radians(40.0)), axis=-1)), 1.0)


@pytest.mark.parametrize("gait", ["trot", "walk_trot_canter"])
def test_every_root_motion_mode_gives_the_same_model_space_pose(gait):
    poses = {}
    for mode in ("travel", "in_place", "pelvis"):
        result = baked_spec(gait, root_motion=mode)
        positions, _ = kinematics.forward_kinematics(horse().parents,
                                                     result.clip.local_translations,
                                                     result.clip.local_rotations)
        # The forward travel each mode puts where it puts it: root, pelvis, or nowhere.
        carrier = {"travel": 0, "pelvis": horse().pelvis, "in_place": None}[mode]
        travel = np.zeros(result.clip.frame_count) if carrier is None else (
            result.clip.local_translations[:, carrier, 2]
            - result.clip.local_translations[0, carrier, 2])
        poses[mode] = positions - travel[:, None, None] * np.array([0.0, 0.0, 1.0])
        assert result.clip.metadata["root_motion"] == mode
        if mode != "travel":
            assert np.all(result.clip.local_translations[:, 0] == 0.0)
    # Every joint but the root, which in two of the modes stays behind by design.
    assert np.allclose(poses["travel"][:, 1:], poses["in_place"][:, 1:], atol=1e-9)
    assert np.allclose(poses["travel"][:, 1:], poses["pelvis"][:, 1:], atol=1e-9)


def test_the_standing_horse_keeps_all_four_hooves_down():
    result = baked_spec("stand")
    assert all(leg["duty_factor"] == 1.0 for leg in result.report["legs"].values())
    assert result.report["speed_m_s"] == pytest.approx(0.0, abs=1e-9)
    hooves = metrics.joint_world_positions(result.clip, horse())[:, horse().hoof_joints]
    assert np.abs(hooves - hooves[0]).max() < 1e-9
    head = metrics.joint_world_positions(result.clip, horse())[:, horse().head, 1]
    assert np.ptp(head) > 0.01  # breathing and head motion


@pytest.mark.parametrize("text, key, words", [
    ("sequence:\n  - gait: walk\n    seconds: 2\n  - gait: gallopp\n    seconds: 2\n",
     "sequence[1].gait", "no bundled gait"),
    ("sequence:\n  - gait: walk\n    seconds: 2\n  - gait: trot\n    seconds: 1\n    blend: 2\n",
     "sequence[1].blend", "longer than"),
    ("sequence:\n  - gait: walk\n    seconds: 2\n    blend: 1\n", "sequence[0].blend",
     "nothing to blend from"),
    ("sequence:\n  - gait: walk\n    secnds: 2\n", "sequence[0].secnds", "did you mean"),
    ("sequence:\n  - gait: walk_trot_canter\n    seconds: 2\n", "sequence[0].gait",
     "is a sequence"),
    ("sequence: []\n", "sequence", "expected a list"),
])
def test_bad_sequences(write_yaml, text, key, words):
    with pytest.raises(QuadbakeError) as caught:
        gait_file.load(write_yaml(text))
    assert caught.value.key == key and words in caught.value.message


@pytest.mark.parametrize("addition, key, words", [
    ("user_layer:\n  - joint: head\n    mode: multiply\n", "user_layer[0].mode", "add or replace"),
    ("user_layer:\n  - jiont: head\n", "user_layer[0].jiont", "did you mean 'joint'"),
    ("user_layer:\n  - joint: head\n    weight: {0: 0, 1: 2}\n", "user_layer[0].weight[1]",
     "out of range"),
])
def test_bad_layers_and_keys(write_yaml, addition, key, words):
    text = resources.find_gait("walk").read_text() + addition
    with pytest.raises(QuadbakeError) as caught:
        gait_file.load(write_yaml(text))
    assert caught.value.key == key and words in caught.value.message


@pytest.mark.parametrize("old, new, key, words", [
    ("speed_m_s: 1.5 ", "speed_m_s: {2: 1.5, 1: 1.6} ", "speed_m_s", "out of order"),
    ("speed_m_s: 1.5 ", "speed_m_s: {0: 1.5, 4: 30} ", "speed_m_s[4]", "out of range"),
    ("speed_m_s: 1.5 ", "speed_m_s: {} ", "speed_m_s", "has no keys"),
    ("cycle: 1 ", "cycle: {0: 1} ", "cycle", "not a number"),
])
def test_bad_animated_values(write_yaml, old, new, key, words):
    text = resources.find_gait("walk").read_text()
    assert old in text
    with pytest.raises(QuadbakeError) as caught:
        gait_file.load(write_yaml(text.replace(old, new)))
    assert caught.value.key == key and words in caught.value.message


def test_an_unknown_layer_joint_is_named_with_its_line(write_yaml):
    text = resources.find_gait("walk").read_text() + "user_layer:\n  - joint: heed\n"
    path = write_yaml(text)
    result = CliRunner().invoke(cli.main, ["--gait", str(path), "-o", str(path.with_suffix(
        ".glb"))])
    assert result.exit_code == 2
    line = len(text.splitlines())
    assert f"{path}:{line}: user_layer[0].joint: 'heed' is not a joint" in result.stderr
    assert "did you mean 'head'" in result.stderr


def test_layers_write_the_base_beside_the_layered_clip(tmp_path, write_yaml):
    text = LAYERED.format(walk=resources.find_gait("walk").read_text())
    source = write_yaml(text)
    output = tmp_path / "walk.glb"
    result = CliRunner().invoke(cli.main, ["--gait", str(source), "--layers", "-o", str(output)])
    assert result.exit_code == 0, result.stderr
    document, _ = gltf_document(output)
    assert [a.name for a in document.animations] == ["walk", "walk_base"]
    bvh = CliRunner().invoke(cli.main, ["--gait", str(source), "--layers", "-o",
                                        str(tmp_path / "walk.bvh")])
    assert bvh.exit_code == 2 and "--layers" in bvh.stderr


def test_an_in_place_sequence_records_its_changing_speed(tmp_path):
    output = tmp_path / "seq.gltf"
    result = CliRunner().invoke(cli.main, ["--gait", "walk_trot_canter", "--root-motion",
                                           "in-place", "-o", str(output)])
    assert result.exit_code == 0, result.stderr
    extras = json.loads(output.read_text())["animations"][0]["extras"]
    assert extras["root_motion"] == "in_place"
    speeds = dict((t, v) for t, v in extras["speed_keys_s_m_s"])
    assert speeds[0.0] == pytest.approx(1.5) and speeds[12.0] == pytest.approx(5.5)
