"""The bundled horse follows the paper's rig and a riding horse's proportions; broken templates
are clear errors."""

from __future__ import annotations

import re

import numpy as np
import pytest

from quadbake.rig import proxy
from quadbake.inputs import resources
from quadbake.inputs import skeleton_file
from quadbake.rig import skeleton
from quadbake.rig import legs
from quadbake.errors import QuadbakeError

from conftest import horse

HORSE_TEXT = resources.find_skeleton("horse").read_text()


def test_horse_hierarchy_follows_the_paper():
    rig = horse()
    names = rig.joint_names
    assert names[0] == "root" and rig.parents[0] == -1
    assert names[rig.pelvis] == "pelvis" and rig.parents[rig.pelvis] == 0
    assert len(rig.spine) >= 4 and len(rig.neck) >= 3 and len(rig.tail) >= 5
    assert names[rig.head] == "head"
    assert all(parent < joint for joint, parent in enumerate(rig.parents))
    fore = [names[j] for j in rig.legs[0].joints]
    hind = [names[j] for j in rig.legs[2].joints]
    assert fore == ["front_scapula_l", "front_humerus_l", "front_radius_l", "front_carpus_l",
                    "front_cannon_l", "front_pastern_l", "front_hoof_l"]
    assert hind == ["hind_femur_l", "hind_tibia_l", "hind_hock_l", "hind_cannon_l",
                    "hind_pastern_l", "hind_hoof_l"]
    assert [names[j] for j in rig.hoof_joints] == list(legs.HOOF_JOINTS)
    assert all(re.fullmatch(r"[A-Za-z0-9_]+", name) for name in names)
    assert len(set(names)) == len(names)
    sided = [name for name in names if name.endswith(("_l", "_r"))]
    assert {name[:-2] for name in sided if name.endswith("_l")} == \
        {name[:-2] for name in sided if name.endswith("_r")}


def test_horse_proportions():
    rig = horse()
    positions, _ = skeleton.rest_model_transforms(rig)
    assert np.allclose(positions[rig.hoof_joints, 1], 0.0, atol=1e-9)
    mesh = proxy.proxy_mesh(rig)
    chest_z = positions[rig.spine[-1], 2]
    over_withers = mesh.positions[np.abs(mesh.positions[:, 2] - chest_z) < 0.15]
    assert 1.5 <= over_withers[:, 1].max() <= 1.7  # withers about 1.6 m
    assert 1.0 <= skeleton.hip_height(rig) <= 1.4
    left = positions[[j for j, n in enumerate(rig.joint_names) if n.endswith("_l")]]
    right = positions[[j for j, n in enumerate(rig.joint_names) if n.endswith("_r")]]
    assert np.allclose(left * [-1, 1, 1], right) and np.all(left[:, 0] > 0)  # left is +X


def test_proxy_mesh_faces_point_outward_and_bind_rigidly():
    mesh = proxy.proxy_mesh(horse())
    boxes = mesh.positions.reshape(-1, 6, 4, 3)
    centres = boxes.mean(axis=(1, 2))
    outward = np.einsum("bfi,bfi->bf", mesh.normals.reshape(-1, 6, 4, 3)[:, :, 0],
                        boxes.mean(axis=2) - centres[:, None])
    assert np.all(outward > 0)
    assert set(mesh.joints) == set(range(1, horse().joint_count))


def _broken(write_yaml, old: str, new: str):
    assert old in HORSE_TEXT
    path = write_yaml(HORSE_TEXT.replace(old, new, 1), "rig.yaml")
    with pytest.raises(QuadbakeError) as caught:
        skeleton_file.load(path)
    return caught.value


@pytest.mark.parametrize("old, new, key, words", [
    ("{name: spine_2, parent: spine_1,", "{name: spine_2, parnt: spine_1,", "joints[3].parnt",
     "did you mean 'parent'"),
    ("{name: spine_2, parent: spine_1,", "{name: spine_2, parent: spine_9,", "joints[3].parent",
     "'spine_9' is not a joint listed before"),
    ("{name: spine_2,", "{name: spine-2,", "joints[3].name", "ASCII letters"),
    ("{name: spine_2,", "{name: spine_1,", "joints[3].name", "given twice"),
    ("offset: [0, 1.42, -0.56]", "offset: [0, 1.42]", "joints[1].offset", "list of 3 numbers"),
    ("offset: [0, 1.42, -0.56]", "offset: [0, 1.43, -0.56]", "legs.front_left",
     "expected 0 (on the ground)"),
    ("  head: head ", "  heed: head ", "body.heed", "did you mean 'head'"),
    ("[neck_1, neck_2, neck_3]", "[neck_1, neck_3]", "body.neck[1]", "not a child of 'neck_1'"),
    ("front_pastern_l, front_hoof_l]", "front_pastern_l]", "legs.front_left",
     "expected 7"),
    ("  hind_right:", "  hind_rihgt:", "legs.hind_rihgt", "did you mean 'hind_right'"),
])
def test_broken_templates(write_yaml, old, new, key, words):
    error = _broken(write_yaml, old, new)
    assert error.key == key and words in error.message
    assert error.file.endswith("rig.yaml")
    if key != "legs.front_left" or "ground" not in words:
        assert error.line is not None


def test_leg_joints_must_lie_in_the_leg_plane(write_yaml):
    error = _broken(write_yaml, "{name: front_carpus_l, parent: front_radius_l, offset: [0,",
                    "{name: front_carpus_l, parent: front_radius_l, offset: [0.05,")
    assert error.key == "legs.front_left[3]" and "sideways" in error.message
