"""The animator's layer (the paper's second tier) composed over the procedural base.

Entries on joints that carry the feet (root, pelvis, spine: everything but the legs) are composed
before the leg IK, so the hooves stay planted when an animator lowers or turns the body; entries
on leg joints are composed after it, as the last word on that joint.
"""

from __future__ import annotations

import difflib
from dataclasses import dataclass

import numpy as np

from ..errors import QuadbakeError
from ..rig import quat
from ..rig.skeleton import Skeleton
from .spec import LayerEntry


@dataclass(frozen=True)
class Alias:
    """A template joint the layer may name, on the canonical skeleton a retargeted template is
    baked on (rig/retarget.py): the canonical joint, or None for a joint the model does not
    drive (its entries are composed on the template's clip afterwards); its rest orientation
    and its parent's, in model space (x, y, z, w), which turn the entry into the canonical
    joint's frames."""

    joint: int | None
    frame: np.ndarray
    parent_frame: np.ndarray
    # A joint the model does not drive with joints it drives below it (a split humerus): the
    # driven joint it rides on, where an entry belongs instead (turning it after the leg IK
    # would slide the hoof).
    rides_on: str | None = None


# An entry placed on a joint: (joint index, entry, weight (F,), frame, parent frame (4,)).
Placed = tuple[int, LayerEntry, np.ndarray, np.ndarray, np.ndarray]


def split(layer: list[tuple[LayerEntry, np.ndarray]], skeleton: Skeleton,
          aliases: dict[str, Alias] | None = None) -> tuple[list[Placed], list[Placed]]:
    """(before IK, after IK) lists of (joint index, entry, weight (F,), frame, parent frame)
    from (entry, weight) pairs; an unknown joint is an error naming the spec line. With
    `aliases` (a retargeted template's joints), entries name the template's joints; those the
    model does not drive are left out."""
    leg_joints = {joint for leg in skeleton.legs for joint in leg.joints}
    names = list(aliases) if aliases is not None else list(skeleton.joint_names)
    before: list[Placed] = []
    after: list[Placed] = []
    for entry, weight in layer:
        if entry.joint not in names:
            close = difflib.get_close_matches(entry.joint, names, n=1)
            hint = f"; did you mean {close[0]!r}?" if close else ""
            raise QuadbakeError(f"{entry.joint!r} is not a joint of skeleton "
                                f"{skeleton.name!r}{hint}", file=entry.where[0],
                                line=entry.where[1], key=f"{entry.key}.joint")
        if aliases is None:
            joint, frame, parent_frame = skeleton.index(entry.joint), quat.IDENTITY, quat.IDENTITY
        else:
            alias = aliases[entry.joint]
            if alias.rides_on is not None:
                raise QuadbakeError(f"{entry.joint!r} carries joints the model drives but is "
                                    "not one of them; expected a layer on the joint it rides "
                                    f"on, {alias.rides_on!r}", file=entry.where[0],
                                    line=entry.where[1], key=f"{entry.key}.joint")
            if alias.joint is None:
                continue
            joint, frame, parent_frame = alias.joint, alias.frame, alias.parent_frame
        (after if joint in leg_joints else before).append((joint, entry, weight, frame,
                                                           parent_frame))
    return before, after


def compose(entries: list[Placed], skeleton: Skeleton, translations: np.ndarray,
            rotations: np.ndarray) -> None:
    """Compose layer entries, (joint, entry, weight (F,) 0..1, frame, parent frame), into
    local translations (F, J, 3) and rotations (F, J, 4), in place.

    add: the entry's rotation turns the joint further in its own frame, its translation moves it;
    replace: the joint takes the entry's rotation on its rest rotation and its offset from rest.
    Either way by its weight at each frame (0: the base, 1: the layer in full). The entry's
    rotation is about the axes of `frame` and its translation along `parent_frame`'s (both
    identity but for a retargeted template's joints, whose frames the canonical joints lack).
    """
    for joint, entry, weight, frame, parent_frame in entries:
        turn = quat.multiply(quat.multiply(frame, quat.from_euler_xyz(np.array(entry.rotate))),
                             quat.conjugate(frame))
        move = quat.rotate(parent_frame, np.array(entry.translate))
        if entry.mode == "add":
            rotations[:, joint] = quat.multiply(rotations[:, joint],
                                                quat.slerp(quat.IDENTITY, turn, weight))
            translations[:, joint] += weight[:, None] * move
        else:
            target = quat.multiply(skeleton.rest_rotations[joint], turn)
            rotations[:, joint] = quat.slerp(rotations[:, joint], target, weight)
            goal = skeleton.rest_translations[joint] + move
            translations[:, joint] += weight[:, None] * (goal - translations[:, joint])
