"""The BVH writer (quadbake/formats/bvh.py): joints depth first, and blocks of frames that join
seamlessly. (Files read back by the format's grammar: consumers/test_bvh_grammar.py.)"""

from __future__ import annotations

import numpy as np

from quadbake.rig import kinematics
from quadbake.formats import bvh
from quadbake.rig.clip import on_frames

from conftest import baked, horse
from readers import bvh_joint_paths, read_bvh


def test_joints_are_depth_first():
    from quadbake.formats.bvh import depth_first
    order = depth_first(horse())
    parents = horse().parents
    seen = []
    for joint in order:
        assert joint == 0 or parents[joint] in seen
        if seen and parents[joint] != seen[-1]:
            # A jump back up the tree happens only once the previous subtree is finished.
            assert all(j in seen for j in horse().children(seen[-1]))
        seen.append(joint)


def test_bvh_blocks_join_seamlessly(tmp_path, monkeypatch):
    clip = on_frames(baked("gallop", fps=60, cycles=3).clip)  # BVH holds the frames alone
    monkeypatch.setattr(bvh, "_BLOCK", 25)
    path = tmp_path / "gallop.bvh"
    bvh.write(path, horse(), [clip])
    names, positions = bvh_joint_paths(read_bvh(path))
    expected = kinematics.forward_kinematics(horse().parents, clip.local_translations,
                                             clip.local_rotations)[0]
    order = [horse().index(name) for name in names]
    assert np.allclose(positions, expected[:, order], atol=2e-5)
