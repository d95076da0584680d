"""How a rig's own clips are played between their keys (inputs/rig_clips.played), against
values worked by hand from the glTF 2.0 specification's interpolation rules."""

from __future__ import annotations

import numpy as np
import pytest

from quadbake import api, batch
from quadbake.formats import gltf
from quadbake.inputs import rig_clips, rig_file
from quadbake.inputs.rig_clips import _rate, played
from quadbake.rig.clip import Clip


def test_linear_translations_are_interpolated_and_held_beyond_the_keys():
    times = np.array([1.0, 3.0])
    values = np.array([[0.0, 0.0, 0.0], [2.0, -4.0, 6.0]])
    at = np.array([0.0, 1.0, 1.5, 3.0, 5.0])
    assert played(times, values, "LINEAR", at) == pytest.approx(np.array(
        [[0, 0, 0], [0, 0, 0], [0.5, -1, 1.5], [2, -4, 6], [2, -4, 6]], dtype=float))


def test_linear_rotations_slerp_the_short_way_round():
    # 0 and 90 degrees about Y, the second given as its negative: halfway is 45 degrees.
    half = np.sqrt(0.5)
    keys = np.array([[0.0, 0.0, 0.0, 1.0], [0.0, -half, 0.0, -half]])
    middle = played(np.array([0.0, 1.0]), keys, "LINEAR", np.array([0.5]), rotation=True)[0]
    angle = np.radians(22.5)  # half of 45 degrees, as quaternions halve angles
    assert np.abs(middle) == pytest.approx([0.0, np.sin(angle), 0.0, np.cos(angle)])


def test_step_holds_each_key_until_the_next():
    times = np.array([0.0, 1.0, 2.0])
    values = np.array([[1.0], [5.0], [9.0]])
    at = np.array([0.0, 0.99, 1.0, 1.5, 2.0, 3.0])
    assert played(times, values, "STEP", at)[:, 0] == pytest.approx([1, 1, 5, 5, 9, 9])


def test_cubic_spline_follows_the_hermite_curve_with_tangents_per_second():
    # Keys at 0 s (value 0, out-tangent 1 per second) and 2 s (value 1, in-tangent 0). At 1 s,
    # s = 0.5: (s^3 - 2 s^2 + s) * 2 s * 1 + (-2 s^3 + 3 s^2) * 1 = 0.25 + 0.5.
    outputs = np.array([[9.0], [0.0], [1.0],    # key 0: in-tangent (unused), value, out-tangent
                        [0.0], [1.0], [9.0]])   # key 1: in-tangent, value, out-tangent (unused)
    values = played(np.array([0.0, 2.0]), outputs, "CUBICSPLINE", np.array([0.0, 1.0, 2.0]))
    assert values[:, 0] == pytest.approx([0.0, 0.75, 1.0])


def test_sampling_rate_ends_on_the_last_key():
    assert _rate(1.0) == 60
    assert _rate(0.35) == 60
    assert _rate(25 / 24) == 72  # 25 frame steps at 24 fps: 75 at 72 fps, none whole at 60-71


def test_a_pose_of_one_key_is_read_as_a_clip_standing_for_a_frame(tmp_path):
    """A rig file whose animation keys one time (a pose): a clip of two frames 1/60 s apart,
    both that pose, which the rig's measure reads as a standing clip."""
    horse = tmp_path / "horse.glb"
    api.bake("walk").save(horse)  # a skinned rig quadbake recognises without a map
    rig = api.load_skeleton(horse)
    clip = api.bake("walk", rig).clip
    pose = Clip("pose", clip.fps, clip.times[:1], clip.local_translations[:1],
                clip.local_rotations[:1], {})
    out = tmp_path / "pose.glb"
    gltf.write_onto(out, rig, [pose])
    read = next(c for c in rig_clips.read(api.load_skeleton(out)) if c.name == "pose")
    assert read.times == pytest.approx([0.0, 1 / 60])
    assert read.local_rotations[0] == pytest.approx(read.local_rotations[1])
    rig_map = tmp_path / "map.yaml"
    rig_map.write_text(rig_file.guessed_map(horse))
    entry = next(e for e in batch.measure_rigs([out], rig_map) if e["clip"] == "pose")
    # The walk's first pose: each foot down throughout (duty 1) or never (a fore in swing).
    assert entry["in_place"] and entry["speed_m_s"] == 0.0
    assert sorted(leg["duty_factor"] for leg in entry["legs"].values()) == [0.0, 1.0, 1.0, 1.0]
