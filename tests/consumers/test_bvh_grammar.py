"""BVH files read by a reader written from the format's grammar (tests/readers.py), every
species' written with its own skeleton."""

from __future__ import annotations

import numpy as np
import pytest

from quadbake import export
from quadbake.rig import kinematics
from quadbake.rig.clip import on_frames
from quadbake.formats.bvh import ROTATION_CHANNELS

from conftest import PRESETS, SPECIES_STEADY, baked, skeleton_for
from readers import bvh_joint_paths, read_bvh


def fk(clip, rig):
    return kinematics.forward_kinematics(rig.parents, clip.local_translations,
                                         clip.local_rotations)[0]


@pytest.mark.parametrize("name", PRESETS + SPECIES_STEADY)
@pytest.mark.parametrize("units, scale", [("m", 1.0), ("cm", 100.0)])
def test_the_file_parses_and_replays_the_clip(tmp_path, name, units, scale):
    clip = baked(name, cycles=2).clip
    rig = skeleton_for(name)
    path = tmp_path / f"{name.replace('/', '_')}.bvh"
    export.write(path, rig, [clip], options=export.Options(bvh_units_per_metre=scale))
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
    order = [rig.index(n) for n in names]
    assert sorted(order) == list(range(rig.joint_count))
    assert np.allclose(positions, fk(on_frames(clip), rig)[:, order], atol=2e-5)
