"""BVH files read by a reader written from the format's grammar (tests/readers.py), and the
Euler decomposition behind them."""

from __future__ import annotations

import math

import numpy as np
import pytest

from quadbake import export
from quadbake.rig import kinematics
from quadbake.rig import quat
from quadbake.export.bvh import ROTATION_CHANNELS

from conftest import PRESETS, baked, horse
from readers import bvh_joint_paths, read_bvh


def fk(clip):
    return kinematics.forward_kinematics(horse().parents, clip.local_translations,
                                         clip.local_rotations)[0]


@pytest.mark.parametrize("name", PRESETS)
@pytest.mark.parametrize("units, scale", [("m", 1.0), ("cm", 100.0)])
def test_the_file_parses_and_replays_the_clip(tmp_path, name, units, scale):
    clip = baked(name, cycles=2).clip
    path = tmp_path / f"{name}.bvh"
    export.write(path, horse(), [clip], options=export.Options(bvh_units_per_metre=scale))
    bvh = read_bvh(path)
    assert bvh.declared_frames == len(bvh.motion) == clip.frame_count
    channels = sum(len(joint.channels) for joint in bvh.joints)
    assert set(bvh.line_widths) == {channels}
    assert bvh.frame_time == pytest.approx(1 / clip.fps, rel=1e-9)
    assert len(bvh.frame_time_text.replace("0.", "").lstrip("0")) >= 7
    assert {" ".join(j.channels[-3:]) for j in bvh.joints} == {ROTATION_CHANNELS}
    assert bvh.joints[0].name == "root" and len(bvh.joints[0].channels) == 6
    assert all(len(j.channels) in (3, 6) for j in bvh.joints)
    leaves = [j for i, j in enumerate(bvh.joints) if all(k.parent != i for k in bvh.joints)]
    assert leaves and all(j.end_site is not None for j in leaves)
    names, positions = bvh_joint_paths(bvh, scale)
    order = [horse().index(n) for n in names]
    assert sorted(order) == list(range(horse().joint_count))
    assert np.allclose(positions, fk(clip)[:, order], atol=2e-5)


def test_joints_are_depth_first():
    from quadbake.export.bvh import depth_first
    order = depth_first(horse())
    parents = horse().parents
    seen = []
    for joint in order:
        assert joint == 0 or parents[joint] in seen
        if seen and parents[joint] != seen[-1]:
            # A jump back up the tree happens only once the previous subtree is finished.
            assert all(j in seen for j in horse().children(seen[-1]))
        seen.append(joint)


def test_euler_angles_recompose_exactly_and_stay_continuous():
    rng = np.random.default_rng(3)
    rotations = quat.normalize(rng.normal(size=(300, 4)))
    angles = quat.euler_zyx_continuous(rotations)
    assert np.allclose(np.abs(np.sum(quat.from_euler_zyx(angles) * rotations, -1)), 1.0)
    # Through gimbal lock: y sweeps past 90 degrees while x and z wander.
    t = np.linspace(0.0, 1.0, 500)
    path = np.stack([0.3 * np.sin(5 * t), math.pi * t, 0.2 * np.cos(3 * t)], axis=-1)
    rotations = quat.from_euler_zyx(path)
    angles = quat.euler_zyx_continuous(rotations)
    assert np.allclose(np.abs(np.sum(quat.from_euler_zyx(angles) * rotations, -1)), 1.0)
    assert np.abs(np.diff(angles, axis=0)).max() < 0.02
    # Exactly locked frames, first and later: finite, recomposing, continuous.
    locked = quat.from_euler_zyx(np.array([[0.4, math.pi / 2, 0.1], [0.4, math.pi / 2, 0.2],
                                           [0.4, -math.pi / 2, 0.2]]))
    angles = quat.euler_zyx_continuous(locked)
    assert np.all(np.isfinite(angles))
    assert np.allclose(np.abs(np.sum(quat.from_euler_zyx(angles) * locked, -1)), 1.0)


def test_a_long_spin_unwraps_past_whole_turns():
    spin = quat.about_y(np.linspace(0, 6 * math.pi, 600))[:, None]
    angles = quat.euler_zyx_continuous(spin)
    assert np.abs(np.diff(angles, axis=0)).max() < 0.05
    assert np.allclose(np.abs(np.sum(quat.from_euler_zyx(angles) * spin, -1)), 1.0)
