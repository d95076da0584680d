"""A user's own character's body: the meshes of a rig file, skinned to the skeleton's joints
with several influences a vertex, and their materials. Format-free: the rig's reader
(inputs/rig_file.body) fills it from a glTF file, writers turn it into their own mesh types
(formats/usd.py). quadbake's own skeletons ship the proxy body of rig/proxy.py instead.

Every position is in the skeleton's model space (m; +Y up, facing +Z: where the rig was placed
in quadbake's frame), as the mesh stands in its bind pose: a vertex follows joint j by
model(j) @ inverse(bind_transforms[j]), model(j) the joint's posed model transform.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Material:
    """A metallic-roughness surface by its factors alone (the reader leaves textures out).

    base_color: (4,) linear RGBA, 0..1; metallic and roughness 0..1; double_sided: both sides
    drawn."""

    name: str
    base_color: np.ndarray
    metallic: float
    roughness: float
    double_sided: bool


@dataclass(frozen=True)
class SkinnedMesh:
    """One surface of the body: triangles, each vertex moved by up to K joints.

    positions (V, 3) m and normals (V, 3) unit (or None), model space, bind pose; triangles
    (T, 3) vertex indices, counter-clockwise seen from outside; uvs (V, 2) texture coordinates,
    v up from the image's bottom edge (or None); joints (V, K) the skeleton's joint indices and
    weights (V, K) their shares, summing to 1 a vertex (unused slots: joint 0, weight 0);
    material: an index into Body.materials, or None."""

    name: str
    positions: np.ndarray
    normals: np.ndarray | None
    triangles: np.ndarray
    uvs: np.ndarray | None
    joints: np.ndarray
    weights: np.ndarray
    material: int | None


@dataclass(frozen=True)
class Body:
    """The meshes, their materials and the pose they are bound in: bind_transforms (J, 4, 4)
    each joint's model-space transform in the bind pose (column vectors: the translation in
    the last column), in the skeleton's joint order."""

    meshes: tuple[SkinnedMesh, ...]
    materials: tuple[Material, ...]
    bind_transforms: np.ndarray


@dataclass(frozen=True)
class FootMesh:
    """The mesh of one foot of a rig (its vertices below the wrist or hock), as its joints
    carry it: vertex v follows joint joints[v, k] with weight weights[v, k], standing at
    offsets[v, k] (m) in that joint's frame, so a pose puts it at the weighted sum of each
    joint's model transform applied to its offset (linear blend skinning, as glTF defines it).

    offsets (V, K, 3) m; joints (V, K) the skeleton's joint indices; weights (V, K), summing to
    1 a vertex (unused slots: joint 0, weight 0); rest (V, 3) m: where the rest pose puts each
    vertex, model space."""

    offsets: np.ndarray
    joints: np.ndarray
    weights: np.ndarray
    rest: np.ndarray
