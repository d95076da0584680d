"""glTF 2.0 writer (.glb and .gltf) via pygltflib.

What makes the file import cleanly (DESIGN.md, "glTF"): a skinned proxy mesh at the scene root,
untransformed; the joints under a named non-joint node; one skin listing every joint, root first,
with exact inverse bind matrices; TRS joints; per clip one named animation keying every joint's
translation and rotation, LINEAR, on one shared time accessor whose min/max equal the written
float32 values; 4-byte aligned buffer views without byteStride; no extensions. A .gltf embeds its
buffer as a data URI so that one file is one atomic write.
"""

from __future__ import annotations

import base64
from pathlib import Path

import numpy as np
import pygltflib as gl

from .. import __version__, quat
from ..clip import Clip
from ..files import write_bytes
from ..proxy import proxy_mesh
from ..skeleton import Skeleton, rest_model_transforms

_FLOAT, _UNSIGNED_BYTE, _UNSIGNED_SHORT, _UNSIGNED_INT = 5126, 5121, 5123, 5125
_ARRAY_BUFFER, _ELEMENT_ARRAY_BUFFER = 34962, 34963
_TYPES = {1: "SCALAR", 3: "VEC3", 4: "VEC4", 16: "MAT4"}
_DTYPES = {_FLOAT: "<f4", _UNSIGNED_BYTE: "u1", _UNSIGNED_SHORT: "<u2", _UNSIGNED_INT: "<u4"}


class _Blob:
    """Accumulates accessors, each in its own 4-byte aligned buffer view of one buffer."""

    def __init__(self) -> None:
        self.parts: list[bytes] = []
        self.length = 0
        self.views: list[gl.BufferView] = []
        self.accessors: list[gl.Accessor] = []

    def add(self, values: np.ndarray, component: int, target: int | None = None,
            bounds: bool = False) -> int:
        """Append values (count, width) or (count,); returns the accessor index."""
        data = np.ascontiguousarray(values, dtype=_DTYPES[component])
        count = data.shape[0]
        width = 1 if data.ndim == 1 else int(np.prod(data.shape[1:]))
        raw = data.tobytes()
        self.views.append(gl.BufferView(buffer=0, byteOffset=self.length, byteLength=len(raw),
                                        target=target))
        padding = -len(raw) % 4
        self.parts.append(raw + b"\0" * padding)
        self.length += len(raw) + padding
        flat = data.reshape(count, width)
        accessor = gl.Accessor(bufferView=len(self.views) - 1, componentType=component,
                               count=count, type=_TYPES[width])
        if bounds:
            accessor.min = [float(value) for value in flat.min(axis=0)]
            accessor.max = [float(value) for value in flat.max(axis=0)]
        self.accessors.append(accessor)
        return len(self.accessors) - 1

    def data(self) -> bytes:
        return b"".join(self.parts)


def inverse_bind_matrices(skeleton: Skeleton) -> np.ndarray:
    """(J, 4, 4) inverses of each joint's model-space rest transform, row-major, float64."""
    positions, rotations = rest_model_transforms(skeleton)
    inverse_rotations = np.swapaxes(quat.to_matrix(rotations), -1, -2)
    matrices = np.zeros((skeleton.joint_count, 4, 4))
    matrices[:, :3, :3] = inverse_rotations
    matrices[:, :3, 3] = -np.einsum("jab,jb->ja", inverse_rotations, positions)
    matrices[:, 3, 3] = 1.0
    return matrices


def build(skeleton: Skeleton, clips: list[Clip]) -> tuple[gl.GLTF2, bytes]:
    """The glTF document and its binary buffer."""
    blob = _Blob()
    joints = skeleton.joint_count
    mesh_node, armature_node, first_joint = 0, 1, 2
    taken = set(skeleton.joint_names)
    mesh_name = _unique(f"{skeleton.name}_proxy", taken)
    armature_name = _unique(skeleton.name, taken)

    nodes = [gl.Node(name=mesh_name, mesh=0, skin=0),
             gl.Node(name=armature_name, children=[first_joint])]
    for joint, name in enumerate(skeleton.joint_names):
        children = [first_joint + child for child in skeleton.children(joint)]
        nodes.append(gl.Node(name=name, children=children or [],
                             translation=[float(v) for v in skeleton.rest_translations[joint]],
                             rotation=[float(v) for v in skeleton.rest_rotations[joint]]))

    proxy = proxy_mesh(skeleton)
    influences = np.zeros((len(proxy.joints), 4))
    influences[:, 0] = proxy.joints
    weights = np.zeros((len(proxy.joints), 4))
    weights[:, 0] = 1.0
    index_type = _UNSIGNED_SHORT if len(proxy.positions) < 65536 else _UNSIGNED_INT
    attributes = gl.Attributes(
        POSITION=blob.add(proxy.positions, _FLOAT, _ARRAY_BUFFER, bounds=True),
        NORMAL=blob.add(proxy.normals, _FLOAT, _ARRAY_BUFFER),
        JOINTS_0=blob.add(influences, _UNSIGNED_BYTE if joints < 256 else _UNSIGNED_SHORT,
                          _ARRAY_BUFFER),
        WEIGHTS_0=blob.add(weights, _FLOAT, _ARRAY_BUFFER))
    indices = blob.add(proxy.triangles.reshape(-1), index_type, _ELEMENT_ARRAY_BUFFER,
                       bounds=True)
    mesh = gl.Mesh(name=mesh_name, primitives=[gl.Primitive(attributes=attributes,
                                                            indices=indices, mode=4)])
    # glTF matrices are column-major: the transpose of the row-major matrix, flattened.
    matrices = np.swapaxes(inverse_bind_matrices(skeleton), -1, -2).reshape(joints, 16)
    skin = gl.Skin(name=armature_name, joints=list(range(first_joint, first_joint + joints)),
                   skeleton=first_joint, inverseBindMatrices=blob.add(matrices, _FLOAT))

    animations = []
    names: set[str] = set()
    for clip in clips:
        times = blob.add(clip.times.astype(np.float32), _FLOAT, bounds=True)
        samplers, channels = [], []
        for joint in range(joints):
            for path, values in (("translation", clip.local_translations[:, joint]),
                                 ("rotation", quat.normalize(clip.local_rotations[:, joint]))):
                samplers.append(gl.AnimationSampler(input=times, output=blob.add(values, _FLOAT),
                                                    interpolation="LINEAR"))
                channels.append(gl.AnimationChannel(
                    sampler=len(samplers) - 1,
                    target=gl.AnimationChannelTarget(node=first_joint + joint, path=path)))
        animations.append(gl.Animation(name=_unique(clip.name, names), samplers=samplers,
                                       channels=channels, extras=dict(clip.metadata)))

    document = gl.GLTF2(
        asset=gl.Asset(version="2.0", generator=f"quadbake {__version__}"),
        scene=0, scenes=[gl.Scene(name=skeleton.name, nodes=[mesh_node, armature_node])],
        nodes=nodes, meshes=[mesh], skins=[skin], animations=animations,
        accessors=blob.accessors, bufferViews=blob.views,
        buffers=[gl.Buffer(byteLength=blob.length)])
    return document, blob.data()


def write(path: Path, skeleton: Skeleton, clips: list[Clip], format_name: str = "glb",
          options=None) -> None:
    document, data = build(skeleton, clips)
    if format_name == "gltf":
        document.buffers[0].uri = ("data:application/octet-stream;base64,"
                                   + base64.b64encode(data).decode("ascii"))
        write_bytes(path, document.gltf_to_json().encode("utf-8"))
    else:
        document.set_binary_blob(data)
        write_bytes(path, b"".join(document.save_to_bytes()))


def _unique(name: str, taken: set[str]) -> str:
    """name, or name_2, name_3 ... if taken; records the result as taken."""
    candidate, number = name, 1
    while candidate in taken:
        number += 1
        candidate = f"{name}_{number}"
    taken.add(candidate)
    return candidate
