"""The animator's layer (the paper's second tier) composed over the procedural base.

Entries on joints that carry the feet (root, pelvis, spine: everything but the legs) are composed
before the leg IK, so the hooves stay planted when an animator lowers or turns the body; entries
on leg joints are composed after it, as the last word on that joint.
"""

from __future__ import annotations

import difflib

import numpy as np

from ..errors import QuadbakeError
from ..rig import quat
from ..rig.skeleton import Skeleton
from .spec import LayerEntry


def split(layer: list[tuple[LayerEntry, np.ndarray]], skeleton: Skeleton) -> tuple[list, list]:
    """(before IK, after IK) lists of (joint index, entry, weight (F,)) from (entry, weight)
    pairs; an unknown joint is an error naming the spec line."""
    leg_joints = {joint for leg in skeleton.legs for joint in leg.joints}
    before, after = [], []
    for entry, weight in layer:
        if entry.joint not in skeleton.joint_names:
            close = difflib.get_close_matches(entry.joint, skeleton.joint_names, n=1)
            hint = f"; did you mean {close[0]!r}?" if close else ""
            raise QuadbakeError(f"{entry.joint!r} is not a joint of skeleton "
                                f"{skeleton.name!r}{hint}", file=entry.where[0],
                                line=entry.where[1], key=f"{entry.key}.joint")
        joint = skeleton.index(entry.joint)
        (after if joint in leg_joints else before).append((joint, entry, weight))
    return before, after


def compose(entries: list, skeleton: Skeleton, translations: np.ndarray,
            rotations: np.ndarray) -> None:
    """Compose layer entries, (joint, entry, weight (F,) 0..1), into local translations
    (F, J, 3) and rotations (F, J, 4), in place.

    add: the entry's rotation turns the joint further in its own frame, its translation moves it;
    replace: the joint takes the entry's rotation on its rest rotation and its offset from rest.
    Either way by its weight at each frame (0: the base, 1: the layer in full).
    """
    for joint, entry, weight in entries:
        turn = quat.from_euler_xyz(np.array(entry.rotate))
        move = np.array(entry.translate)
        if entry.mode == "add":
            rotations[:, joint] = quat.multiply(rotations[:, joint],
                                                quat.slerp(quat.IDENTITY, turn, weight))
            translations[:, joint] += weight[:, None] * move
        else:
            target = quat.multiply(skeleton.rest_rotations[joint], turn)
            rotations[:, joint] = quat.slerp(rotations[:, joint], target, weight)
            goal = skeleton.rest_translations[joint] + move
            translations[:, joint] += weight[:, None] * (goal - translations[:, joint])
