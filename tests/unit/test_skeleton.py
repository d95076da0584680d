"""The bundled horse (quadbake/rig/skeleton.py, legs.py) follows the paper's rig and a riding
horse's proportions."""

from __future__ import annotations

import re

import numpy as np

from quadbake.rig import proxy, skeleton, legs

from conftest import horse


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
