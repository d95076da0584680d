"""Sequences of gaits with transitions, and animated values (quadbake/model/timeline.py): one
continuous clip on planted hooves, blends that pop no joint, a smooth change of speed, each gait
measuring as itself."""

from __future__ import annotations

import numpy as np
import pytest

from quadbake.analysis import metrics
from quadbake.rig import quat
from quadbake.rig.clip import Clip, on_frames

from conftest import baked_spec, horse, validate_gltf
from readers import gltf_document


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
    clip, report = on_frames(sequence.clip), sequence.report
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
    frames = on_frames(sequence.clip)
    steps = rotation_steps(frames)
    times = frames.times[1:]
    blending = ((times > 4.0) & (times <= 5.0)) | ((times > 8.0) & (times <= 9.0))
    steady = ((times > 1.0) & (times <= 4.0)) | ((times > 5.5) & (times <= 8.0)) | (times > 9.5)
    assert steps[blending].max() <= steps[steady].max() + 1e-6


def test_the_root_speed_changes_smoothly(sequence):
    root = on_frames(sequence.clip).local_translations[:, 0, 2]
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
    speed = np.diff(on_frames(result.clip).local_translations[:, 0, 2]) * 30
    assert speed[0] == pytest.approx(1.3, abs=0.01) and speed[-1] == pytest.approx(1.7, abs=0.01)
    assert np.all(np.diff(speed) >= -1e-9)  # it only speeds up
    keys = result.clip.metadata["speed_keys_s_m_s"]
    assert keys[0] == [0.0, 1.3] and keys[-1][1] == pytest.approx(1.7)
