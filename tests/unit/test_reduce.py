"""glTF key reduction (quadbake/reduce.py): every joint within the tolerance as a LINEAR
importer plays the file, the loop kept closed, levers, and fitted keys."""

from __future__ import annotations

import numpy as np
import pytest

from quadbake.rig import kinematics, quat
from quadbake import reduce

from conftest import baked, horse, validate_gltf
from readers import gltf_document, played_from_file


@pytest.mark.tools  # the npm tools of tests/tools
def test_key_reduction_keeps_every_joint_within_the_tolerance(tmp_path, cli_run):
    clip = baked("trot", fps=60, cycles=3).clip
    full, reduced = tmp_path / "full.glb", tmp_path / "reduced.glb"
    assert cli_run("--gait", "trot", "--fps", "60", "--cycles", "3", "-o", str(full)).exit_code == 0
    result = cli_run("--gait", "trot", "--fps", "60", "--cycles", "3", "--tolerance", "1", "-o",
                     str(reduced))
    assert result.exit_code == 0, result.stderr
    reports = validate_gltf(full, reduced)
    assert all((r["errors"], r["warnings"]) == (0, 0) for r in reports), reports
    translations, rotations, keys = played_from_file(reduced, clip.times.astype(np.float32))
    got = kinematics.forward_kinematics(horse().parents, translations, rotations)[0]
    want = kinematics.forward_kinematics(horse().parents, clip.local_translations,
                                         clip.local_rotations)[0]
    error = np.linalg.norm(got - want, axis=-1).max()
    assert error <= 1e-3 + 1e-5  # the bound, plus float32 storage
    _, _, all_keys = played_from_file(full, clip.times[:2])
    assert keys * 3.5 <= all_keys  # 3.94x on these 3 strides; the benchmark's 10 s trot: 4x
    assert reduced.stat().st_size < 0.7 * full.stat().st_size  # the proxy mesh stays as it was
    document, _ = gltf_document(reduced)
    extras = document.animations[0].extras["key_reduction"]
    assert extras["max_error_mm"] <= 1.0 and extras["keys_after"] == keys
    # The loop stays closed: every channel's first and last keys hold the baked samples (fitted
    # keys elsewhere need not).
    first_last = played_from_file(reduced, clip.times[[0, -1]].astype(np.float32))
    assert np.allclose(first_last[0][:, 1:], clip.local_translations[[0, -1], 1:], atol=1e-6)
    assert np.allclose(first_last[0][:, 0], clip.local_translations[[0, -1], 0], atol=1e-5)
    assert np.allclose(np.abs(np.sum(first_last[1] * clip.local_rotations[[0, -1]], axis=-1)),
                       1.0, atol=1e-6)


def test_reduction_levers_reach_the_farthest_descendant():
    lever = reduce.levers(horse())
    assert lever[horse().index("front_hoof_l")] == 0.0
    assert lever[horse().index("front_pastern_l")] == pytest.approx(
        np.linalg.norm(horse().rest_translations[horse().index("front_hoof_l")]))
    assert lever[0] > lever[horse().pelvis] - 1e-9


def test_fitted_keys_follow_a_curve_closer_than_its_samples():
    frames = np.arange(121)
    angle = 2 * np.pi * frames / 40  # three periods of a swing of 0.5 rad
    translations = np.stack([np.sin(angle), np.cos(angle), 0 * angle], axis=-1)
    rotations = quat.about_x(0.5 * np.sin(angle))
    kept = frames % 5 == 0
    times = frames / 60.0
    for values, rotation, fitted in (
            (translations, False, reduce._fitted_translations(translations, kept, times)),
            (rotations, True, reduce._fitted_rotations(rotations, kept, times))):
        def error(keys):
            played = reduce._played(keys, kept, rotation, times)
            return (quat.angle_between(played, values) if rotation
                    else np.linalg.norm(played - values, axis=-1)).max()
        assert error(fitted) < 0.85 * error(values)  # 0.81x and 0.73x measured
        assert np.allclose(fitted[[0, -1]], values[[0, -1]])  # the ends hold


def test_keys_are_played_by_their_times_not_their_count():
    """A clip's keys may be uneven (keys between frames): a motion linear in time, keyed at
    uneven times, is played back exactly from its two ends alone."""
    times = np.cumsum(np.r_[0.0, np.random.default_rng(3).uniform(0.005, 0.05, 40)])
    values = np.stack([2.0 * times, -times, 0 * times], axis=-1)
    ends = np.zeros(len(times), dtype=bool)
    ends[[0, -1]] = True
    assert np.allclose(reduce._played(values, ends, False, times), values, atol=1e-12)
    rotations = quat.about_x(0.8 * times / times[-1])
    assert np.allclose(np.abs(np.sum(reduce._played(rotations, ends, True, times) * rotations,
                                     axis=-1)), 1.0, atol=1e-12)
