"""Sequences of gaits with transitions, and animated values (quadbake/model/timeline.py): one
continuous clip on planted hooves, blends that pop no joint, a smooth change of speed, each gait
measuring as itself."""

from __future__ import annotations

import numpy as np
import pytest

from quadbake.analysis import metrics
from quadbake.model import timeline
from quadbake.rig import quat
from quadbake.rig.clip import Clip, on_frames

from conftest import ALL_PRESETS, PRESETS, baked_spec, horse, validate_gltf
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


def test_after_a_change_the_body_moves_in_step_with_the_new_gaits_footfalls():
    """The trot bounces twice a stride and the canter rocks once: after the blend the canter's
    rocking falls with its footfalls as in the canter alone. Its trunk height and pitch, at
    each stride phase (which places the legs), match the steady canter's at that phase to a
    millimetre and a tenth of a degree (before, the rocking kept whatever fraction of a cycle
    the trot had left it at)."""
    from quadbake.api import load_gait
    fps = 240
    steady = on_frames(baked_spec("canter", fps=fps).clip)
    clip = on_frames(baked_spec("walk_trot_canter", fps=fps).clip)
    track = timeline.track_of(load_gait("walk_trot_canter"))
    late = clip.times >= 10.0
    phase = track.stride_phase(clip.times[late]) % 1.0

    def pitch(rotations: np.ndarray) -> np.ndarray:
        return np.degrees(2 * np.arctan2(rotations[:, 1, 0], rotations[:, 1, 3]))

    at = phase / load_gait("canter").stride_frequency
    steady_pitch = np.interp(at, steady.times, pitch(steady.local_rotations))
    steady_height = np.interp(at, steady.times, steady.local_translations[:, 1, 1])
    assert np.abs(pitch(clip.local_rotations[late]) - steady_pitch).max() < 0.1
    assert np.abs(clip.local_translations[late, 1, 1] - steady_height).max() < 1e-3


@pytest.mark.tools  # the npm tools of tests/tools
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


# Every bundled clip that is not a steady locomotion preset: the sequences and the stand.
CHANGING = [name for name in ALL_PRESETS if name not in PRESETS]


@pytest.mark.parametrize("name", CHANGING)
def test_hooves_are_lifted_and_set_down_never_slid(name):
    """Over every bundled sequence, a start and a stop, a turn and slopes included: each stretch
    a hoof spends on the ground (its toe below 1 mm) it spends in one place, at every frame; the
    report says so; no leg falls short."""
    result = baked_spec(name)
    clip = on_frames(result.clip)
    hooves = metrics.joint_world_positions(clip, horse())[:, horse().hoof_joints]
    heights = metrics.ground_of(clip).heights(hooves)  # on a slope, above it
    for leg in range(4):
        down = heights[:, leg] < metrics.CONTACT_HEIGHT
        for first, last in metrics.contact_runs(down):
            drift = np.linalg.norm(hooves[first:last + 1, leg] - hooves[first, leg], axis=-1)
            assert drift.max() < 1e-3, (name, leg, clip.times[first], drift.max())
    assert result.report["max_stance_slip_m"] < 1e-3
    assert all(leg["unreached_ik_frames"] == 0 for leg in result.report["legs"].values())


def test_a_horse_that_starts_and_stops_steps_off_and_halts():
    """stand -> walk -> stand: the root stands still at both ends and walks between; every hoof
    is lifted (its toe well off the ground) to walk, and all four are down at the end."""
    result = baked_spec("stand_walk_stand")
    clip = on_frames(result.clip)
    root = clip.local_translations[:, 0, 2]
    assert np.ptp(root[clip.times <= 1.0]) == 0.0 and np.ptp(root[clip.times >= 8.0]) < 1e-6
    assert root[-1] > 4.0  # about four seconds of walking at 1.5 m/s, and the blends
    toes = metrics.joint_world_positions(clip, horse())[:, horse().hoof_joints, 1]
    assert np.all(toes.max(axis=0) > 0.05)
    assert np.all(toes[-1] < metrics.CONTACT_HEIGHT)


def test_a_hoof_moves_only_as_far_as_its_swing_lets_it_and_lifts_before_the_body_outruns_it():
    grid = np.arange(-500, 1001) / 100.0              # -5..10 s
    speed = np.where(grid < 5.0, 0.0, 1.0)            # stands until 5 s, then walks at 1 m/s
    travel = np.concatenate([[0.0], np.cumsum(0.5 * (speed[1:] + speed[:-1]) / 100.0)])
    # Stances from -4 s to 0 s, from 0 s (after a swing of no length) to 6 s, from 6.5 s to 7 s.
    touchdown, liftoff = np.array([-4.0, 0.0, 6.5]), np.array([0.0, 6.0, 7.0])
    planted, lifted = timeline.planted_spots(touchdown, liftoff, grid, travel, speed, 0.0 * grid,
                                             reach=0.4)
    # The hoof that never lifted stays where it stood, and lifts once the body is 0.4 m past
    # it (at 5.4 s), not at 6 s ...
    assert planted[1] == planted[0] == 0.0
    assert lifted[1] == pytest.approx(5.4, abs=0.011)
    # ... so its swing lasts 1.1 s and lands it where a steady stance would: half the stance's
    # travel ahead of the body.
    assert planted[2] == pytest.approx(np.interp(6.5, grid, travel) + 0.25)
    # Where the body stops during a stance, the hoof lands where the body will stand.
    stopping = 1.0 - speed
    stops = np.concatenate([[0.0], np.cumsum(0.5 * (stopping[1:] + stopping[:-1]) / 100.0)])
    spots, _ = timeline.planted_spots(np.array([4.8]), np.array([9.0]), grid, stops, stopping,
                                      0.0 * grid, reach=0.4)
    assert spots[0] == pytest.approx(stops[-1], abs=1e-9)


@pytest.mark.parametrize("duty", [0.75, 0.8])
def test_a_small_animals_quick_steady_steps_are_whole_steps(tmp_path, duty):
    """A cat walking slowly with long stances at its own cadence (1.9 strides a second) swings
    each hoof in 0.11-0.13 s, quicker than the hurried-swing ramp a
    horse's sequences use (timeline.LIFT_RAMP_S): each steady swing still carries its hoof the
    whole stride, so no planted hoof slips and the loop closes (at duty 0.8 they slipped 32 mm
    and the loop opened 48 mm when the ramp held for every gait). Measured from the clip's keys
    by forward kinematics."""
    from quadbake.api import bake
    from quadbake.inputs import resources
    text = resources.find_gait("cat/walk").read_text()
    text = text.replace("impact_duration: 0.62", f"impact_duration: {duty}").replace(
        "speed_m_s: 0.65", "speed_m_s: 0.3")
    spec = tmp_path / "slow_cat_walk.yaml"
    spec.write_text(text)
    result = bake(str(spec), skeleton="cat")
    steady = result.track.segments[0].spec
    assert (1.0 - steady.legs[0].duty_factor) / steady.stride_frequency < timeline.LIFT_RAMP_S
    clip = on_frames(result.clip)
    positions = metrics.joint_world_positions(clip, result.skeleton)
    hooves = positions[:, result.skeleton.hoof_joints]
    down = hooves[..., 1] < 1e-6
    for leg in range(hooves.shape[1]):
        for first, last in metrics.contact_runs(down[:, leg]):
            drift = np.linalg.norm(hooves[first:last + 1, leg] - hooves[first, leg], axis=-1)
            assert drift.max() < 1e-6, (duty, leg)
    travelled = positions[-1, 0] - positions[0, 0]
    assert np.abs((positions[-1] - travelled) - positions[0]).max() < 1e-6
