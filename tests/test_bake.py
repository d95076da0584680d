"""Invariants of every baked preset, measured from the clip by forward kinematics, and the gaits
measured against the paper and the published horse figures."""

from __future__ import annotations

import numpy as np
import pytest

from quadbake import pipeline
from quadbake.settings import Settings
from quadbake.rig import clip
from quadbake.rig import kinematics
from quadbake.analysis import metrics
from quadbake.inputs import resources
from quadbake.inputs import gait_file

from conftest import PRESETS, REFERENCE, baked, horse

LEGS = ("front_left", "front_right", "hind_left", "hind_right")


@pytest.fixture(params=PRESETS)
def preset(request):
    return request.param


def test_key_times_are_k_over_fps_with_both_ends(preset):
    result = baked(preset, fps=24, cycles=2)
    frames = result.report["frames_per_stride"]
    assert np.array_equal(result.clip.times, np.arange(2 * frames + 1) / 24)
    assert np.all(np.diff(result.clip.times) > 0)


def test_planted_hooves_do_not_slip_and_never_go_below_ground(preset):
    result = baked(preset, cycles=2)
    hooves = metrics.joint_world_positions(result.clip, horse())[:, horse().hoof_joints]
    assert hooves[..., 1].min() >= -1e-9
    for leg, name in enumerate(LEGS):
        assert result.report["legs"][name]["unreached_ik_frames"] == 0
        on_ground = hooves[:-1, leg, 1] < metrics.CONTACT_HEIGHT
        for first, last in metrics.contact_runs(on_ground):
            slip = np.linalg.norm(hooves[first:last + 1, leg] - hooves[first, leg], axis=-1)
            assert slip.max() < 1e-3, (preset, name, first)
        assert result.report["legs"][name]["max_stance_slip_m"] < 1e-3


def test_rotations_are_unit_and_hemisphere_continuous(preset):
    rotations = baked(preset).clip.local_rotations
    assert np.allclose(np.linalg.norm(rotations, axis=-1), 1.0, atol=1e-12)
    assert np.all(np.sum(rotations[1:] * rotations[:-1], axis=-1) > 0)


def test_the_clip_loops_exactly(preset):
    result = baked(preset, cycles=3)
    clip_ = result.clip
    positions, rotations = kinematics.forward_kinematics(
        horse().parents, clip_.local_translations, clip_.local_rotations)
    relative = positions - positions[:, :1]
    assert np.max(np.abs(relative[-1] - relative[0])) < 1e-9
    assert np.max(quat_angle(rotations[-1], rotations[0])) < 1e-6
    travel = clip_.local_translations[-1, 0] - clip_.local_translations[0, 0]
    assert np.allclose(travel, [0, 0, 3 * result.report["asked"]["stride_length_m"]])
    assert result.report["loop_seam_error_m"] < 1e-9


def quat_angle(a, b):
    from quadbake.rig import quat
    return quat.angle_between(a, b)


def test_frames_computed_one_at_a_time_equal_all_at_once(preset):
    gait = gait_file.load(resources.find_gait(preset))
    track, times, _ = pipeline.sampling(gait, Settings())
    together = pipeline.pose(track, horse(), times)
    for index in (0, 3, len(times) // 2, len(times) - 1):
        alone = pipeline.pose(track, horse(), times[index:index + 1])
        assert np.allclose(alone.local_rotations[0], together.local_rotations[index],
                           atol=1e-12)
        assert np.allclose(alone.local_translations[0], together.local_translations[index],
                           atol=1e-12)


def test_in_place_keeps_the_root_and_the_pose(preset):
    travelling, in_place = baked(preset), baked(preset, root_motion="in_place")
    assert np.all(in_place.clip.local_translations[:, 0] == 0.0)
    assert np.array_equal(in_place.clip.local_rotations, travelling.clip.local_rotations)
    assert np.array_equal(in_place.clip.local_translations[:, 1:],
                          travelling.clip.local_translations[:, 1:])
    assert in_place.clip.metadata["root_motion"] == "in_place"
    assert in_place.clip.metadata["speed_m_s"] == gait_file.load(resources.find_gait(preset)).speed
    # Measured in the world the metadata describes, in place still plants its hooves.
    for name in LEGS:
        assert in_place.report["legs"][name]["max_stance_slip_m"] < 1e-3


def lateral_phase(report) -> float:
    legs = report["legs"]
    return (legs["front_left"]["touchdown_phase"] - legs["hind_left"]["touchdown_phase"]) % 1.0


def test_the_amble_measures_as_the_paper_sets_it():
    report = baked("amble").report
    frame = 1.0 / report["frames_per_stride"]
    for name in LEGS:
        assert abs(report["legs"][name]["duty_factor"] - 3 / 8) <= frame + 1e-12
    landings = {name: report["legs"][name]["touchdown_phase"] for name in LEGS}
    # The paper's impact phases in eighths: FR 1, BL 3, FL 5, BR 7 -> that order, 2/8 apart.
    order = sorted(LEGS, key=landings.get)
    assert order == ["front_right", "hind_left", "front_left", "hind_right"]
    spacing = np.diff([landings[name] for name in order])
    assert np.all(np.abs(spacing - 2 / 8) <= frame + 1e-12)
    assert abs(landings["front_right"] - 1 / 8) <= frame + 1e-12
    assert abs(lateral_phase(report) - REFERENCE["gaits"]["amble"]["lateral_phase"]) <= frame


@pytest.mark.parametrize("gait", ["walk", "trot"])
def test_walk_and_trot_match_the_published_duty_factor_and_lateral_phase(gait):
    report = baked(gait).report
    published = REFERENCE["gaits"][gait]
    frame = 1.0 / report["frames_per_stride"]
    low, high = published["duty_factor"]
    for name in LEGS:
        assert low - frame <= report["legs"][name]["duty_factor"] <= high + frame, name
    assert abs(lateral_phase(report) - published["lateral_phase"]) <= frame
    assert (published["stride_hz"][0] <= report["stride_frequency_hz"]
            <= published["stride_hz"][1])
    assert published["speed_m_s"][0] <= report["speed_m_s"] <= published["speed_m_s"][1]


def test_the_stride_is_rounded_to_whole_frames():
    timing = clip.loop_timing(4 / (2 * np.pi), 30, 2)
    assert timing.frames_per_stride == 47
    assert timing.key_count == 95
    assert timing.stride_frequency == pytest.approx(30 / 47)
    assert clip.loop_timing(100.0, 30, 1).frames_per_stride == 2


def test_an_unreachable_gait_is_counted_not_hidden(write_yaml):
    text = resources.find_gait("trot").read_text().replace("speed_m_s: 3.25", "speed_m_s: 9.0")
    result = pipeline.bake(gait_file.load(write_yaml(text)), horse(), Settings())
    unreached = [result.report["legs"][name]["unreached_ik_frames"] for name in LEGS]
    assert sum(unreached) > 0
    assert np.all(np.isfinite(result.clip.local_rotations))
