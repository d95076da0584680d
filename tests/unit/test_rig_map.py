"""A rig without a map (inputs/rig_map.py): its parts found by its joints' names, else by the
skeleton's shape, on the small synthetic rigs of tests/synthetic_rigs.py (their joints and
boxes placed by hand, so what each part is is known from how they were built)."""

from __future__ import annotations

import numpy as np
import pytest

from quadbake.errors import QuadbakeError
from quadbake.inputs import rig_file, rig_map
from quadbake.rig.legs import LEG_NAMES

import synthetic_rigs
from synthetic_rigs import FAMILIES, quadruped

# Each part of quadruped()'s rigs by the index of its joints in the list it returns (root 0,
# pelvis 1, spine 2 and 3, neck 4, head 5, jaw 6, ears 7 and 8, tail 9 to 11, then the legs in
# LEG_NAMES' order, `fore` and `hind` joints each).


def expected(fore: int, hind: int, tail: bool = True) -> dict:
    start = 12 if tail else 9
    legs, at = {}, start
    for leg in LEG_NAMES:
        count = fore if leg.startswith("front") else hind
        legs[leg] = list(range(at, at + count))
        at += count
    return {"pelvis": 1, "spine": [2, 3], "neck": [4], "head": 5,
            "tail": [9, 10, 11] if tail else [], "legs": legs}


def found(path, joints) -> dict:
    """The parts rig_file reads the rig at `path` by, as indices into `joints`."""
    names = [name for name, _, _ in joints]
    read = rig_file._read(path)
    parts = rig_file._map(path, None, read).parts

    def index(name):
        return names.index(name)
    return {"pelvis": index(parts["pelvis"]), "spine": [index(n) for n in parts["spine"]],
            "neck": [index(n) for n in parts["neck"]], "head": index(parts["head"]),
            "tail": [index(n) for n in parts["tail"]],
            "legs": {leg: [index(n) for n in parts["legs"][leg]] for leg in LEG_NAMES}}


@pytest.mark.parametrize("family", sorted(FAMILIES))
@pytest.mark.parametrize("fore, hind", [(3, 4), (5, 5), (2, 2)])
def test_each_family_of_names_finds_every_part(tmp_path, family, fore, hind):
    joints = quadruped(family, fore, hind, clavicles_on_neck=family == "biped")
    path = synthetic_rigs.write(tmp_path / f"{family}.glb", joints)
    assert found(path, joints) == expected(fore, hind)
    reasons = rig_file._map(path, None, rig_file._read(path)).reasons
    assert all(reasons[f"legs.{leg}"].startswith("name: ") for leg in LEG_NAMES), reasons


def test_names_as_the_issue_spells_them():
    """The families' names, each read for its part and side."""
    cases = {"b_LeftUpperArm_09": ("fore", "left"), "b_RightLeg01_019": ("hind", "right"),
             "b_Hip_01": ("pelvis", None), "b_Spine01_02": ("spine", None),
             "Bip01 L Thigh": ("hind", "left"), "Bip01 L Calf": ("hind", "left"),
             "Bip01 L HorseLink": ("hind", "left"), "Bip01 R Foot": ("hind", "right"),
             "Bip01 L Toe0": ("hind", "left"), "Bip01 L UpperArm": ("fore", "left"),
             "Bip01 L Forearm": ("fore", "left"), "Bip01 R Hand": ("fore", "right"),
             "Bip01 L Finger0": ("fore", "left"), "Bip01 L Clavicle": ("fore", "left"),
             "Bip01 Pelvis": ("pelvis", None), "Bip01 Spine1": ("spine", None),
             "Bip01 Neck": ("neck", None), "Bip01 Head": ("head", None),
             "Bip01 Tail1": ("tail", None), "pelvis": ("pelvis", None),
             "spine_01": ("spine", None), "thigh_l": ("hind", "left"),
             "calf_r": ("hind", "right"), "foot_l": ("hind", "left"), "ball_l": ("hind", "left"),
             "upperarm_l": ("fore", "left"), "lowerarm_r": ("fore", "right"),
             "hand_l": ("fore", "left"), "clavicle_l": ("fore", "left"),
             "neck_01": ("neck", None), "head": ("head", None), "tail_01": ("tail", None),
             "upper_arm.L": ("fore", "left"), "shin.R": ("hind", "right"),
             "LeftUpLeg": ("hind", "left"), "RightForeArm": ("fore", "right"),
             "Thigh_L": ("hind", "left"), "l_thigh": ("hind", "left"),
             "r_upperarm": ("fore", "right"), "front_foot.L": ("fore", "left"),
             "ik_foot_l": ("helper", None), "LEFTUPPERARM": ("fore", "left"),
             "b_rightleg01_019": ("hind", "right"), "THIGH_L": ("hind", "left"),
             "Spine_Right_Twist": (None, "right"), "ear_l": (None, "left"), "b_Root_00": (None, None)}
    assert {name: (rig_map.named(name).part, rig_map.named(name).side) for name in cases} == cases


@pytest.mark.parametrize("fore, hind", [(3, 4), (2, 2), (5, 5)])
def test_an_unnamed_rig_is_mapped_by_its_shape(tmp_path, fore, hind):
    """joint_NN names say nothing: the same rig is found by where its chains end, pair and
    point."""
    joints = quadruped(None, fore, hind)
    path = synthetic_rigs.write(tmp_path / "unnamed.glb", joints)
    assert found(path, joints) == expected(fore, hind)
    reasons = rig_file._map(path, None, rig_file._read(path)).reasons
    assert reasons["legs.front_left"] == ("topology: ends at the ground nearer the head (its "
                                          "end stands higher), left of the midline")
    assert reasons["legs.hind_right"] == ("topology: ends at the ground nearer the tail, right "
                                          "of the midline")


def turned(joints, turn_deg: float):
    """The rig turned about +Y: it faces another way, each leg on its own side still."""
    angle = np.radians(turn_deg)
    rotation = np.array([[np.cos(angle), 0, np.sin(angle)], [0, 1, 0],
                         [-np.sin(angle), 0, np.cos(angle)]])
    return [(name, parent, rotation @ position) for name, parent, position in joints]


@pytest.mark.parametrize("turn_deg", [180.0, 90.0, -60.0])
def test_a_rig_facing_elsewhere_keeps_its_left_legs_left(tmp_path, turn_deg):
    joints = turned(quadruped(None), turn_deg)
    path = synthetic_rigs.write(tmp_path / "turned.glb", joints)
    assert found(path, joints) == expected(3, 4)


def test_a_z_up_rig_in_centimetres_is_found_as_the_same(tmp_path):
    """Z-up under a -90 degree turn about X (the file's joints along Z), in centimetres with
    no scale node: named or not, the same parts."""
    for family in ("fox", None):
        joints = quadruped(family)
        path = synthetic_rigs.write(tmp_path / "fox_cm.glb", joints, unit_m=0.01, z_up=True)
        assert found(path, joints) == expected(3, 4)


def test_a_leg_renamed_out_of_recognition_is_found_by_its_shape(tmp_path):
    legs = expected(3, 4)["legs"]
    joints = quadruped("unreal", rename={index: f"bone_{index}" for index in legs["front_right"]})
    path = synthetic_rigs.write(tmp_path / "renamed.glb", joints)
    assert found(path, joints) == expected(3, 4)
    reasons = rig_file._map(path, None, rig_file._read(path)).reasons
    assert reasons["legs.front_right"].startswith("topology: ")


def test_a_rig_without_a_tail_has_none(tmp_path):
    joints = quadruped(None, tail=False)
    path = synthetic_rigs.write(tmp_path / "tailless.glb", joints)
    assert found(path, joints) == expected(3, 4, tail=False)


def test_a_leg_that_cannot_be_found_names_it_and_the_joints_considered(tmp_path):
    """Three legs: the names find no right fore leg, nor does the shape (three chains reach
    the ground): one error naming legs.front_right and what was looked at."""
    joints = quadruped("unreal", legs=("fore_l", "hind_l", "hind_r"))
    path = synthetic_rigs.write(tmp_path / "three.glb", joints)
    with pytest.raises(QuadbakeError) as raised:
        rig_file._map(path, None, rig_file._read(path))
    assert raised.value.key == "legs.front_right"
    assert raised.value.message.startswith(
        "not found: by name (joints named for it: none) nor by shape (3 of the leaf joints "
        "tail_03, ball_l, ball_r, jaw, ear_l, ear_r, hand_l end near the ground: ball_l, "
        "ball_r, hand_l); expected a side and a leg word in its joints' names")


def test_two_legs_named_for_one_side_are_told_apart_by_shape(tmp_path):
    """Both fore legs named `_l` (a mirror gone wrong): the names cannot tell them apart; the
    shape does, and says so."""
    legs = expected(3, 4)["legs"]
    joints = quadruped("unreal")
    joints = quadruped("unreal", rename={index: joints[index][0].replace("_r", "_l_2")
                                         for index in legs["front_right"]})
    path = synthetic_rigs.write(tmp_path / "mirrored.glb", joints)
    assert found(path, joints) == expected(3, 4)
    reasons = rig_file._map(path, None, rig_file._read(path)).reasons
    assert reasons["legs.front_right"].startswith("topology: ")


def test_a_rigify_cat_missing_bones_is_mapped_by_names_and_shape(tmp_path):
    """Named as Rigify's cat metarig (`r_toe.L` marks it) but short of its spine.003 and
    neck bones (on main: KeyError 'spine'): not taken as Rigify's, but found by its names
    (`f_toe.L` carried below `hand.L`) and shape (the pelvis `spine`, the head `spine.006`)."""
    joints = synthetic_rigs.renamed(quadruped("blender", fore=5, hind=4), {
        "hips": "spine", "spine": "spine.001", "chest": "spine.002", "neck": "spine.004",
        "head": "spine.006", "front_toe.L": "f_toe.L", "front_toe.R": "f_toe.R",
        "toe.L": "r_toe.L", "toe.R": "r_toe.R"})
    path = synthetic_rigs.write(tmp_path / "cat.glb", joints)
    assert found(path, joints) == expected(5, 4)
    reasons = rig_file._map(path, None, rig_file._read(path)).reasons
    assert reasons["pelvis"] == "topology: where the hind legs meet"
    assert reasons["legs.front_left"] == "name: shoulder.L is a left shoulder"


@pytest.mark.parametrize("first, count, blade", [
    ("l_UpperArm", 5, False),      # upper arm, forearm, hand and two finger bones
    ("front_scapula_l", 4, True),  # a blade by name at any length from three
    ("Bip01 L Clavicle", 6, True),
    ("upper_arm.L", 4, False),
    ("front_leg_0", 5, True),      # no word for it: quadbake's and Rigify's legs of five or more
])
def test_a_fore_legs_first_joint_is_a_blade_by_its_name_before_its_length(first, count,
                                                                          blade):
    # A straight leg hanging down (its first bone runs down, not forward): the shape says no
    # blade, so only the name or the length can say there is one.
    names = [first] + [f"joint_{n}" for n in range(1, count)]
    placed = np.array([[0.0, 1.0 - 0.2 * n, 0.0] for n in range(count)])
    assert rig_file._has_blade(list(range(count)), placed, names) is blade
