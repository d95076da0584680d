"""How far a user's rig must carry its trunk below its rest height so that each leg reaches the
ends of the stances a gait asks of it.

A leg in stance holds its hoof on the ground from half a stance ahead of its rest place to half a
stance behind (procedural.toe_targets): speed x duty factor / stride frequency / 2 m each way.
At those ends the leg's root, `height` m over the fetlock at rest and `ahead` m behind it, must be
within the leg's comfortable reach R:

    (height + trunk_height - drop)^2 + (|ahead| + half_stance)^2 <= R^2

For a fore leg the root is the shoulder blade's top, on the trunk: in stance the blade takes the
stride (kinematics.solve_legs), swinging the point of shoulder along, until it comes within
BLADE_CLEARANCE of straight in line with the leg below; so R = |blade + leg| at that clearance,
the leg from the point of shoulder to the fetlock at its length. For a hind leg the root is the
hip and R the length of the chain from the femur to the fetlock. Each is taken at a share of its
longest: the margin the model's solve keeps (the soft bounds at the ends of the blade's swing and
the knee's, the trunk's bounce), found on Rigify's rigs: at a fore share of 0.94 every walk, trot
and gallop of the wolf, cat and basic quadruped (metarig and deform rig) is reached at 30 and 60
fps, at 0.95 a gallop frame is not; 0.93 keeps a step of margin.

The bundled skeletons' presets set their own trunk height for their legs (their `height_m` says
so); the rule is for users' rigs (inputs/skeleton_file.fit), whose legs stand as their makers
drew them.
"""

from __future__ import annotations

import numpy as np

from .kinematics import BLADE_CLEARANCE
from .skeleton import Skeleton, rest_model_transforms

FORE_SHARE = 0.93  # of the fore leg's longest reach from the blade's top (see above)
HIND_SHARE = 0.97  # of the hind leg's chain, femur to fetlock


def stance_reach(skeleton: Skeleton) -> np.ndarray:
    """(L, 3) m per leg of a canonical skeleton (legs exactly their roles, no rest rotations):
    its root's height over its fetlock in stance (at rest, and as much again as its contact
    stands above the ground at rest: a rig's higher soles, 3 mm on Rigify's hind legs, are set
    down on it), how far the fetlock stands ahead of the root (negative behind), and its
    comfortable reach (the share of its longest)."""
    positions, _ = rest_model_transforms(skeleton)
    rows = []
    for leg in skeleton.legs:
        joints = list(leg.joints)
        fetlock = leg.joint("pastern")
        first = leg.joint("humerus") if leg.is_fore else leg.joint("femur")
        chain = positions[joints[joints.index(first):joints.index(fetlock) + 1]]
        length = float(np.linalg.norm(np.diff(chain, axis=0), axis=1).sum())
        if leg.is_fore:
            root = leg.joint("scapula")
            blade = float(np.linalg.norm(positions[first] - positions[root]))
            longest = np.sqrt(blade ** 2 + length ** 2
                              + 2.0 * blade * length * np.cos(BLADE_CLEARANCE))
            share = FORE_SHARE
        else:
            root, longest, share = first, length, HIND_SHARE
        sole = positions[leg.joint("hoof"), 1]  # the contact's height above the ground
        rows.append((positions[root, 1] - positions[fetlock, 1] + sole,
                     positions[fetlock, 2] - positions[root, 2], share * longest))
    return np.array(rows, dtype=float)


def drop(reach: np.ndarray, trunk_height: float, half_stances: np.ndarray) -> float:
    """The least drop (m, >= 0) of the trunk that lets every leg reach both ends of its stance:
    reach (L, 3) from stance_reach; trunk_height m (the gait's own, negative lower);
    half_stances (L,) m, how far ahead of and behind its rest place each hoof is planted."""
    height, ahead, longest = reach.T
    along = np.abs(ahead) + half_stances
    # A stance longer than the leg's reach would need the trunk on the ground: as low as the
    # fetlocks, no lower.
    standing = np.sqrt(np.maximum(longest ** 2 - along ** 2, 0.0))
    return float(max(0.0, np.max(height + trunk_height - standing)))
