"""Skeleton templates (quadbake/inputs/skeleton_file.py): broken templates are clear errors
naming file, line and key."""

from __future__ import annotations

import pytest

from quadbake.inputs import resources, skeleton_file
from quadbake.errors import QuadbakeError


HORSE_TEXT = resources.find_skeleton("horse").read_text()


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
    assert error.key == "legs.front_left.carpus" and "sideways" in error.message


@pytest.mark.parametrize("name", resources.names(resources.skeletons_folder()))
def test_a_bundled_templates_joints_are_its_name_entries(name):
    # A rig file is matched against a bundled template by these entries before the template is
    # read (inputs/rig_file._recognised): they must be its joints' names, all of them.
    from quadbake.inputs.rig_file import _TEMPLATE_JOINT
    path = resources.find_skeleton(name)
    assert _TEMPLATE_JOINT.findall(path.read_text()) == list(skeleton_file.load(path).joint_names)
