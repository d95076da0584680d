"""A proxy body for the skeleton: one box per bone, rigidly bound to its joint.

Importers build armatures and clips only from a skin that a mesh uses (Unreal, Blender, Godot), so
every file ships this small mesh. Format-free: writers turn it into their own mesh types.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from . import quat
from .skeleton import Skeleton, rest_model_transforms

# Box thickness as a share of its bone's length, within these bounds (m); trunk, neck and head
# joints are thicker so the proxy reads as a horse.
THICKNESS_SHARE = 0.3
THINNEST, THICKEST = 0.03, 0.12
TRUNK_THICKNESS, NECK_THICKNESS, HEAD_THICKNESS = 0.34, 0.18, 0.16

# The 6 faces of a unit box as corner indices (corner bit 0: along the bone, 1: side, 2: up),
# wound counter-clockwise seen from outside.
_FACES = np.array([[0, 4, 6, 2], [1, 3, 7, 5], [0, 1, 5, 4], [2, 6, 7, 3], [0, 2, 3, 1],
                   [4, 5, 7, 6]])


@dataclass(frozen=True)
class ProxyMesh:
    """Triangles in the model-space rest pose.

    positions (V, 3) m, normals (V, 3) unit, joints (V,) the one joint each vertex follows,
    triangles (T, 3) vertex indices, counter-clockwise from outside.
    """

    positions: np.ndarray
    normals: np.ndarray
    joints: np.ndarray
    triangles: np.ndarray


def proxy_mesh(skeleton: Skeleton) -> ProxyMesh:
    rest_positions, rest_rotations = rest_model_transforms(skeleton)
    thick = {skeleton.pelvis: TRUNK_THICKNESS, skeleton.head: HEAD_THICKNESS}
    thick.update({joint: TRUNK_THICKNESS for joint in skeleton.spine})
    thick.update({joint: NECK_THICKNESS for joint in skeleton.neck})
    positions, normals, joints, triangles = [], [], [], []
    for joint in range(1, skeleton.joint_count):  # the root is a ground marker, not a bone
        start = rest_positions[joint]
        bone = quat.rotate(rest_rotations[joint], skeleton.tips[joint])
        length = float(np.linalg.norm(bone))
        if length < 1e-6:
            continue
        along = bone / length
        helper = np.array([0.0, 1.0, 0.0]) if abs(along[1]) < 0.9 else np.array([0.0, 0.0, 1.0])
        side = np.cross(helper, along)
        side /= np.linalg.norm(side)
        up = np.cross(along, side)
        width = thick.get(joint, float(np.clip(THICKNESS_SHARE * length, THINNEST, THICKEST)))
        corners = np.array([start + along * length * (c & 1) + side * width * ((c >> 1 & 1) - 0.5)
                            + up * width * ((c >> 2 & 1) - 0.5) for c in range(8)])
        for face in _FACES:
            quad = corners[face]
            normal = np.cross(quad[1] - quad[0], quad[2] - quad[0])
            base = len(positions) * 4
            positions.append(quad)
            normals.append(np.broadcast_to(normal / np.linalg.norm(normal), (4, 3)))
            joints.append(np.full(4, joint))
            triangles.extend([[base, base + 1, base + 2], [base, base + 2, base + 3]])
    return ProxyMesh(np.concatenate(positions), np.concatenate(normals),
                     np.concatenate(joints), np.array(triangles, dtype=np.int64))
