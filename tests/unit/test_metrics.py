"""The metrics module (quadbake/analysis/metrics.py) on synthetic clips whose answers are known by
construction, and on a glTF file read back (`--measure`) against the bake's own figures."""

from __future__ import annotations

import json

import numpy as np
import pytest

from quadbake.analysis import metrics
from quadbake.rig.clip import Clip
from quadbake.rig.skeleton import Rig
from quadbake import export

from conftest import baked, horse


NAMES = ("root", "pelvis", "head", "front_hoof_l", "front_hoof_r", "hind_hoof_l", "hind_hoof_r")


PARENTS = np.array([-1, 0, 1, 0, 0, 0, 0])


HOOVES = {"front_left": 3, "front_right": 4, "hind_left": 5, "hind_right": 6}


def synthetic(phases: dict, duty: float, speed: float = 2.0, strides: int = 2,
              frames_per_stride: int = 200, in_place: bool = False,
              slip: float = 0.0) -> tuple[Clip, Rig]:
    """Hooves planted for `duty` of a 1 s stride from their phase, swinging one stride on an arc;
    the pelvis (1 m high: the leg length) bobs 10 mm twice a stride, the head 30 mm twice.
    `slip` (m) drags the left fore forward across each of its stances."""
    frames = strides * frames_per_stride + 1
    times = np.arange(frames) / frames_per_stride
    stride = speed * 1.0
    translations = np.zeros((frames, len(NAMES), 3))
    root_z = np.zeros(frames) if in_place else speed * times
    translations[:, 0, 2] = root_z
    translations[:, 1, 1] = 1.0 + 0.01 * np.cos(2 * np.pi * 2 * times)
    translations[:, 2, 1] = 0.5 + 0.02 * np.cos(2 * np.pi * 2 * times)
    for name, joint in HOOVES.items():
        since = times - phases[name]
        index = np.floor(since)
        phase = since - index
        swing = np.clip((phase - duty) / (1 - duty), 0, 1)
        z = stride * (index + phases[name]) + stride * swing
        if name == "front_left":
            z = z + slip * np.where(phase < duty, phase / duty, 1.0)
        height = np.where(phase < duty, 0.0, 0.1 * np.sin(np.pi * swing))
        world = np.stack([np.full(frames, 0.2), height, z], axis=-1)
        if in_place:
            world[:, 2] -= speed * times
        translations[:, joint] = world - translations[:, 0]
        translations[:, joint, 0] = 0.2
    rotations = np.zeros((frames, len(NAMES), 4))
    rotations[..., 3] = 1.0
    rig = Rig("test", NAMES, PARENTS, translations[0], rotations[0])
    return Clip("test", frames_per_stride, times, translations, rotations), rig


TROT = {"hind_left": 0.0, "front_right": 0.0, "hind_right": 0.5, "front_left": 0.5}


WALK = {"hind_left": 0.0, "front_left": 0.25, "hind_right": 0.5, "front_right": 0.75}


CANTER = {"hind_left": 0.0, "hind_right": 0.2, "front_left": 0.2, "front_right": 0.4}


@pytest.mark.parametrize("in_place", [False, True])
def test_a_synthetic_trot_measures_as_built(in_place):
    clip, rig = synthetic(TROT, duty=0.4, in_place=in_place)
    measured = metrics.measure(clip, rig)
    assert measured["strides"] == 2
    assert measured["stride_frequency_hz"] == pytest.approx(1.0)
    assert measured["speed_m_s"] == pytest.approx(2.0, abs=1e-6)
    assert measured["stride_length_m"] == pytest.approx(2.0, abs=1e-6)
    assert measured["leg_length_m"] == pytest.approx(1.01)  # the pelvis at rest: frame 0
    assert measured["froude"] == pytest.approx(4.0 / (9.81 * 1.01), rel=1e-6)
    for name, leg in measured["legs"].items():
        assert leg["duty_factor"] == pytest.approx(0.4, abs=0.003)
        assert leg["touchdown_phase"] == pytest.approx(TROT[name], abs=0.003)
        assert leg["max_stance_slip_m"] < 1e-9
    assert measured["lateral_phase"] == pytest.approx(0.5, abs=0.003)
    assert measured["footfall_order"] == [["LH", "RF"], ["RH", "LF"]]
    assert measured["beats"] == 2
    assert measured["suspension_share"] == pytest.approx(0.2, abs=0.005)
    assert measured["suspensions_per_stride"] == 2
    assert measured["head_nods_per_stride"] == 2
    assert measured["trunk_bounces_per_stride"] == 2
    assert measured["trunk_vertical_mm"] == pytest.approx(20.0, abs=0.1)
    assert measured["loop_seam_error_m"] < 1e-12


def test_a_synthetic_walk_has_four_beats_and_no_suspension():
    clip, rig = synthetic(WALK, duty=0.65, frames_per_stride=30)  # coarse sampling too
    measured = metrics.measure(clip, rig)
    assert measured["footfall_order"] == [["LH"], ["LF"], ["RH"], ["RF"]]
    assert measured["beats"] == 4 and measured["suspensions_per_stride"] == 0
    assert measured["lateral_phase"] == pytest.approx(0.25, abs=0.01)
    for leg in measured["legs"].values():
        assert leg["duty_factor"] == pytest.approx(0.65, abs=0.01)


def test_a_synthetic_canter_starts_after_its_suspension():
    phases = {"hind_left": 0.3, "hind_right": 0.5, "front_left": 0.5, "front_right": 0.7}
    clip, rig = synthetic(phases, duty=0.35)
    measured = metrics.measure(clip, rig)
    assert measured["footfall_order"] == [["LH"], ["RH", "LF"], ["RF"]]
    assert measured["beats"] == 3 and measured["suspensions_per_stride"] == 1
    assert measured["suspension_share"] == pytest.approx(1 - 0.75, abs=0.005)


def test_slip_is_measured_in_the_world():
    clip, rig = synthetic(TROT, duty=0.4, slip=0.005)
    legs = metrics.measure(clip, rig)["legs"]
    assert legs["front_left"]["max_stance_slip_m"] == pytest.approx(0.005, abs=1e-4)
    assert legs["front_right"]["max_stance_slip_m"] < 1e-9


def test_a_hoof_settling_onto_its_spot_is_no_slip():
    """A hoof's last descent onto its spot, inside the contact height, moves it straight down:
    no slide along the ground (the gallop's front right reported 0.625 mm so, its toe at the
    key before landing 0.625 mm over the spot). Within that contact, a drag along the ground
    still counts."""
    clip, rig = synthetic(TROT, duty=0.4)
    translations = clip.local_translations.copy()
    hoof = HOOVES["front_right"]
    landed = np.nonzero((translations[1:, hoof, 1] == 0) & (translations[:-1, hoof, 1] > 0))[0] + 1
    translations[landed, hoof, 1] = 0.0006  # each landing key still 0.6 mm over the spot
    settling = Clip("settling", clip.fps, clip.times, translations, clip.local_rotations)
    assert metrics.measure(settling, rig)["legs"]["front_right"]["max_stance_slip_m"] < 1e-9
    translations[landed, hoof, 2] -= 0.0006  # and 0.6 mm short of it
    dragged = Clip("dragged", clip.fps, clip.times, translations, clip.local_rotations)
    assert metrics.measure(dragged, rig)["legs"]["front_right"]["max_stance_slip_m"] == \
        pytest.approx(0.0006, abs=1e-6)


def test_a_standing_clip_has_every_hoof_down():
    clip, rig = synthetic(TROT, duty=0.4, speed=0.0)
    translations = clip.local_translations.copy()
    translations[:, 3:, 1] = 0.0
    standing = Clip("stand", clip.fps, clip.times, translations, clip.local_rotations)
    measured = metrics.measure(standing, rig)
    assert all(leg["duty_factor"] == 1.0 for leg in measured["legs"].values())
    assert measured["speed_m_s"] == 0.0 and measured["suspension_share"] == 0.0


def test_measure_reads_a_gltf_back_and_gives_the_bakes_figures(tmp_path, cli_run):
    path = tmp_path / "horse.glb"
    clips = [baked("walk", fps=60).clip, baked("canter", fps=60).clip]
    export.write(path, horse(), clips)
    result = cli_run("--measure", str(path))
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


def test_a_hoof_sliding_in_a_stance_at_the_clips_start_is_measured_too():
    """A clip that does not loop is timed over its whole stances, but its slip is measured over
    every stretch a hoof is down, the stances cut off by its ends included (a sequence leaving a
    stand would otherwise slide a hoof unseen)."""
    clip, rig = synthetic(WALK, duty=0.65)
    first_stance = clip.times < 0.6  # the left hind lands at 0: down until 0.65 s
    translations = np.array(clip.local_translations)
    translations[first_stance, HOOVES["hind_left"], 2] += 0.05 * clip.times[first_stance]
    sliding = type(clip)(clip.name, clip.fps, clip.times, translations, clip.local_rotations)
    assert metrics.measure(clip, rig, looping=False)["max_stance_slip_m"] < 1e-9
    measured = metrics.measure(sliding, rig, looping=False)
    assert measured["legs"]["hind_left"]["max_stance_slip_m"] == pytest.approx(0.05 * 0.6,
                                                                               rel=0.02)
    assert measured["max_stance_slip_m"] == measured["legs"]["hind_left"]["max_stance_slip_m"]


@pytest.mark.parametrize("count", [1, 2, 3, 4, 9, 10])
def test_the_median_is_numpys(count):
    """metrics._median (which spares a bake numpy.ma's import) gives np.median's value, of an
    odd and an even count alike."""
    values = np.random.default_rng(count).normal(size=count) * 1e-3
    assert metrics._median(values) == float(np.median(values))
