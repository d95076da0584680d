"""Bakes (quadbake/pipeline/): invariants of every baked steady preset, measured from the clip
by forward kinematics (key times, planted hooves, unit rotations, an exact loop), frames posed
one at a time, in pieces or all at once, clip lengths and the root motion modes."""

from __future__ import annotations

import numpy as np
import pytest

from quadbake import pipeline
from quadbake.pipeline import keying, posing
from quadbake.settings import Settings
from quadbake.rig import kinematics, playback
from quadbake.rig.clip import on_frames
from quadbake.analysis import metrics
from quadbake.inputs import resources, gait_file

from conftest import ALL_PRESETS, PRESETS, baked, baked_spec, horse


LEGS = ("front_left", "front_right", "hind_left", "hind_right")


@pytest.fixture(params=PRESETS)
def preset(request):
    return request.param


def test_every_frame_k_over_fps_is_a_key_with_both_ends(preset):
    result = baked(preset, fps=24, cycles=2)
    frames = result.report["frames_per_stride"]
    times = result.clip.times
    assert np.all(np.diff(times) > 0)
    assert times[0] == 0.0 and times[-1] == 2 * frames / 24
    assert np.array_equal(on_frames(result.clip).times, np.arange(2 * frames + 1) / 24)
    assert np.isin(np.arange(2 * frames + 1) / 24, times).all()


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
    track, times, _ = pipeline.sampling(gait, Settings(), horse().joint_count)
    together = posing.pose(track, horse(), times)
    for index in (0, 3, len(times) // 2, len(times) - 1):
        alone = posing.pose(track, horse(), times[index:index + 1])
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
    assert in_place.clip.metadata["root_motion"] == "in-place"
    assert in_place.clip.metadata["speed_m_s"] == gait_file.load(resources.find_gait(preset)).speed
    # Measured in the world the metadata describes, in place still plants its hooves.
    for name in LEGS:
        assert in_place.report["legs"][name]["max_stance_slip_m"] < 1e-3


def test_an_unreachable_gait_is_counted_not_hidden(write_yaml):
    text = resources.find_gait("trot").read_text().replace("speed_m_s: 3.25", "speed_m_s: 9.0")
    result = pipeline.bake(gait_file.load(write_yaml(text)), horse(), Settings())
    unreached = [result.report["legs"][name]["unreached_ik_frames"] for name in LEGS]
    assert sum(unreached) > 0
    assert np.all(np.isfinite(result.clip.local_rotations))


def test_seconds_gives_a_steady_gait_the_nearest_whole_strides():
    result = pipeline.bake(gait_file.load(resources.find_gait("trot")), horse(),
                       Settings(fps=60, seconds=10.0))
    assert result.frames_per_stride == 40 and result.clip.frame_count == 15 * 40 + 1


def test_a_clip_posed_in_pieces_equals_one_posed_at_once(monkeypatch):
    gait = gait_file.load(resources.find_gait("walk_trot_canter"))
    track, times, _ = pipeline.sampling(gait, Settings(), horse().joint_count)
    whole = pipeline.pose_in_chunks(track, horse(), times)
    monkeypatch.setattr(keying, "CHUNK_FRAMES", 37)
    pieces = pipeline.pose_in_chunks(track, horse(), times)
    assert np.allclose(pieces.local_translations, whole.local_translations, atol=1e-12)
    assert np.allclose(pieces.local_rotations, whole.local_rotations, atol=1e-12)
    assert np.all(np.sum(pieces.local_rotations[1:] * pieces.local_rotations[:-1], -1) > 0)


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
        travel = np.zeros(result.clip.key_count) if carrier is None else (
            result.clip.local_translations[:, carrier, 2]
            - result.clip.local_translations[0, carrier, 2])
        poses[mode] = positions - travel[:, None, None] * np.array([0.0, 0.0, 1.0])
        assert result.clip.metadata["root_motion"] == mode.replace("_", "-")
        if mode != "travel":
            assert np.all(result.clip.local_translations[:, 0] == 0.0)
    # Every joint but the root, which in two of the modes stays behind by design.
    assert np.allclose(poses["travel"][:, 1:], poses["in_place"][:, 1:], atol=1e-9)
    assert np.allclose(poses["travel"][:, 1:], poses["pelvis"][:, 1:], atol=1e-9)


@pytest.mark.parametrize("fps", [30, 24])
@pytest.mark.parametrize("gait", ALL_PRESETS)
def test_between_keys_as_an_engine_plays_them_planted_hooves_hold_within_a_millimetre(
        gait, fps):
    """Played as engines play a clip (translations linearly, rotations by slerp, joint by joint)
    at 19 points of every span, far more finely than the bake checks them: no planted hoof
    strays 1 mm from its spot, no toe sinks 1 mm below the ground. Every preset and sequence, at
    the default fps and at 24."""
    clip = baked(gait, fps=fps).clip
    drift, sink = playback.hoof_strays(horse().parents, horse().hoof_joints,
                                       clip.local_translations, clip.local_rotations,
                                       played_at=tuple(np.linspace(0.05, 0.95, 19)),
                                       ground=metrics.ground_of(clip))
    assert drift.max() <= 1e-3 and sink.max() <= 1e-3, (drift.max(), sink.max())


def test_the_keys_between_frames_are_what_holds_them():
    """The frames alone let the gallop's planted hooves drift and sink by centimetres."""
    frames = on_frames(baked("gallop").clip)
    drift, sink = playback.hoof_strays(horse().parents, horse().hoof_joints,
                                       frames.local_translations, frames.local_rotations)
    assert drift.max() > 0.01 and sink.max() > 0.01
    report = baked("gallop").report["between_keys"]
    assert report["frames"]["sink_mm"] > 10 and report["keys"]["sink_mm"] < 1


def test_hoof_strays_measure_the_pose_an_engine_plays():
    """hoof_strays (matrices over the hooves' chains alone, every span at once) against the
    clip played point by point with playback.sample and the whole skeleton's quaternion forward
    kinematics: drift and sink agree to a nanometre, in planted spans and landing ones."""
    clip, rig = baked("gallop").clip, horse()
    translations, rotations, times = clip.local_translations, clip.local_rotations, clip.times
    points, near_landing = (0.25, 0.5, 0.75), (0.1, 0.9)
    drift, sink = playback.hoof_strays(rig.parents, rig.hoof_joints, translations, rotations,
                                       played_at=points, also_where_landing=near_landing)
    toes = kinematics.forward_kinematics(rig.parents, translations,
                                         rotations)[0][:, rig.hoof_joints]
    first, last = toes[:-1], toes[1:]
    first_down = first[..., 1] < playback.PLANTED_HEIGHT
    last_down = last[..., 1] < playback.PLANTED_HEIGHT
    planted, landing = first_down & last_down, np.any(first_down != last_down, axis=1)
    assert planted.any() and landing.any()
    want_drift, want_sink = np.zeros(planted.shape), np.zeros(planted.shape)
    for point in points + near_landing:
        at = times[:-1] + point * np.diff(times)
        played = kinematics.forward_kinematics(rig.parents, *playback.sample(
            times, translations, rotations, at))[0][:, rig.hoof_joints]
        used = (np.ones(len(at), dtype=bool) if point in points else landing)[:, None]
        off_chord = np.linalg.norm(played - (first + point * (last - first)), axis=-1)
        want_drift = np.where(used & planted, np.maximum(want_drift, off_chord), want_drift)
        want_sink = np.where(used, np.maximum(want_sink, -played[..., 1]), want_sink)
    assert want_drift.max() > 1e-4
    assert np.abs(drift - want_drift).max() < 1e-9
    assert np.abs(sink - want_sink).max() < 1e-9


def test_sink_beyond_keys_counts_only_what_playing_between_them_adds():
    """A toe 10 mm deep at both keys of a span that dips 0.3 mm more half way (its leg swings
    from +theta to -theta about z, so slerp passes through upright): the plain sink is the
    whole 10.3 mm, the sink beyond the keys 0.3 mm. The split counts the second (a foot that
    stands in the ground at its keys needs no more keys)."""
    length, depth, dip = 0.1, 0.010, 0.0003
    theta = np.arccos(1.0 - dip / length)  # the toe is length (1 - cos theta) higher at the keys
    # Root (joint 0) above the toe (joint 1), which hangs length below it.
    translations = np.zeros((2, 2, 3))
    translations[:, 1] = [0.0, -length, 0.0]
    translations[:, 0, 1] = length * np.cos(theta) - depth
    translations[:, 0, 0] = [-length * np.sin(theta), length * np.sin(theta)]  # toe at x = 0
    rotations = np.zeros((2, 2, 4))
    rotations[..., 3] = 1.0
    rotations[:, 0] = [[0.0, 0.0, np.sin(angle / 2), np.cos(angle / 2)]
                       for angle in (theta, -theta)]
    parents, toe = np.array([-1, 0]), np.array([1])
    _, sink = playback.hoof_strays(parents, toe, translations, rotations, played_at=(0.5,))
    _, added = playback.hoof_strays(parents, toe, translations, rotations, played_at=(0.5,),
                                    sink_beyond_keys=True)
    assert sink[0, 0] == pytest.approx(depth + dip, abs=1e-9)
    assert added[0, 0] == pytest.approx(dip, abs=1e-9)


@pytest.mark.parametrize("species", ["horse", "dog", "cat", "cheetah", "greyhound", "lion"])
def test_the_trunk_posed_before_the_leg_solve_is_all_the_solve_reads(species):
    """Before the legs are solved, only the leg roots and the joints above them are posed (the
    others NaN: posing._girdle_kinematics). A solve that read another joint would put NaN into
    the pose. So every pose of every bundled skeleton, over a stride of its first gait, is
    finite."""
    from quadbake.api import bake
    name = resources.names(resources.gaits_folder() if species == "horse"
                           else resources.species_folder(species))[0]
    result = bake(name if species == "horse" else f"{species}/{name}", fps=60)
    assert np.isfinite(result.clip.local_translations).all(), name
    assert np.isfinite(result.clip.local_rotations).all(), name
