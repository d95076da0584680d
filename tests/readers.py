"""Readers that get joint world positions out of each format the way a consumer would, written
from the formats' own definitions, not from quadbake's writers."""

from __future__ import annotations

import math
import re
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pygltflib

# --- glTF -------------------------------------------------------------------------------------

_COMPONENTS = {5126: "<f4", 5121: "u1", 5123: "<u2", 5125: "<u4"}
_WIDTHS = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4, "MAT4": 16}


def gltf_document(path: Path):
    """(document, accessor(index) -> numpy array) for a .glb or a .gltf with embedded buffer."""
    document = pygltflib.GLTF2().load(str(path))
    blob = document.binary_blob()
    if blob is None:
        blob = document.decode_data_uri(document.buffers[0].uri)

    def accessor(index):
        info = document.accessors[index]
        view = document.bufferViews[info.bufferView]
        width = _WIDTHS[info.type]
        data = np.frombuffer(blob, dtype=_COMPONENTS[info.componentType],
                             count=info.count * width,
                             offset=view.byteOffset + (info.byteOffset or 0))
        return data.reshape(info.count, width) if width > 1 else data
    return document, accessor


def trs_matrix(translation, rotation) -> np.ndarray:
    x, y, z, w = rotation
    m = np.eye(4)
    m[:3, :3] = [[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                 [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                 [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]]
    m[:3, 3] = translation
    return m


def node_globals(document, locals_: dict) -> dict:
    out = {}

    def walk(node, parent):
        out[node] = parent @ locals_[node]
        for child in document.nodes[node].children or []:
            walk(child, out[node])
    for root in document.scenes[document.scene].nodes:
        walk(root, np.eye(4))
    return out


def gltf_key_times(path: Path, animation: int = 0) -> np.ndarray:
    """(K,) s: the key times of one animation's first sampler (quadbake's share one input)."""
    document, accessor = gltf_document(path)
    clip = document.animations[animation]
    return np.asarray(accessor(clip.samplers[0].input), dtype=float)


def gltf_joint_paths(path: Path, animation: int = 0) -> tuple[list[str], np.ndarray]:
    """Joint names and world positions (F, J, 3) at each key of one animation."""
    document, accessor = gltf_document(path)
    skin = document.skins[0]
    clip = document.animations[animation]
    keys = {(c.target.node, c.target.path): accessor(clip.samplers[c.sampler].output)
            for c in clip.channels}
    frames = len(accessor(clip.samplers[0].input))
    out = np.zeros((frames, len(skin.joints), 3))
    for frame in range(frames):
        locals_ = {}
        for node in range(len(document.nodes)):
            n = document.nodes[node]
            translation = keys.get((node, "translation"), [n.translation or [0, 0, 0]])
            rotation = keys.get((node, "rotation"), [n.rotation or [0, 0, 0, 1]])
            locals_[node] = trs_matrix(translation[min(frame, len(translation) - 1)],
                                       rotation[min(frame, len(rotation) - 1)])
        globals_ = node_globals(document, locals_)
        out[frame] = [globals_[joint][:3, 3] for joint in skin.joints]
    return [document.nodes[j].name for j in skin.joints], out


def _slerp(a, b, u):
    """Independent of quadbake: spherical interpolation of unit quaternions (x, y, z, w)."""
    dot = float(np.dot(a, b))
    if dot < 0:
        b, dot = -b, -dot
    if dot > 0.9999995:
        q = a + u * (b - a)
        return q / np.linalg.norm(q)
    theta = math.acos(dot)
    return (math.sin((1 - u) * theta) * a + math.sin(u * theta) * b) / math.sin(theta)


def played_from_file(path, times, animation: int = 0):
    """Each channel of the file's animation (the first by default) sampled at `times` as a
    LINEAR importer would: (F, J, 3) translations and (F, J, 4) rotations in skin joint order,
    and how many keys its samplers hold."""
    document, accessor = gltf_document(path)
    skin = document.skins[0]
    animation = document.animations[animation]
    translations = np.zeros((len(times), len(skin.joints), 3))
    rotations = np.zeros((len(times), len(skin.joints), 4))
    for channel in animation.channels:
        sampler = animation.samplers[channel.sampler]
        key_times = accessor(sampler.input).astype(float)
        keys = accessor(sampler.output).astype(float)
        joint = skin.joints.index(channel.target.node)
        for f, t in enumerate(times):
            k = min(max(int(np.searchsorted(key_times, t, side="right")) - 1, 0),
                    len(key_times) - 2)
            u = min(max((t - key_times[k]) / (key_times[k + 1] - key_times[k]), 0.0), 1.0)
            if channel.target.path == "translation":
                translations[f, joint] = keys[k] + u * (keys[k + 1] - keys[k])
            else:
                rotations[f, joint] = _slerp(keys[k], keys[k + 1], u)
    return translations, rotations, sum(len(accessor(s.input)) for s in animation.samplers)


def gltf_skinned(source: Path, baked: Path, name: str, fps: int
                 ) -> tuple[np.ndarray, np.ndarray]:
    """The source rig's mesh (its one primitive) at each whole frame of the animation `name` of
    `baked` (a file with the source's nodes and skin, and that animation): (F, V, 3) world
    positions as glTF defines skinning (each influence's joint world matrix times its inverse
    bind matrix, weighted), and the (4, 4) world matrix of the node the skin's joints hang
    from (its armature)."""
    document, accessor = gltf_document(source)
    (primitive,) = document.meshes[0].primitives
    points = np.c_[accessor(primitive.attributes.POSITION).astype(float),
                   np.ones(document.accessors[primitive.attributes.POSITION].count)]
    slots = accessor(primitive.attributes.JOINTS_0).astype(int)
    weights = accessor(primitive.attributes.WEIGHTS_0).astype(float)
    skin = document.skins[0]
    inverse_binds = np.swapaxes(accessor(skin.inverseBindMatrices).reshape(-1, 4, 4), 1, 2)
    out, out_accessor = gltf_document(baked)
    animation = next(a for a in out.animations if a.name == name)
    times = out_accessor(animation.samplers[0].input).astype(float)
    frames = np.flatnonzero(np.isclose(times * fps, np.round(times * fps), atol=1e-4))
    keys = {(c.target.node, c.target.path): out_accessor(animation.samplers[c.sampler].output)
            for c in animation.channels}
    parent_of = {child: i for i, node in enumerate(out.nodes) for child in node.children or []}
    armature = parent_of[next(j for j in skin.joints if parent_of.get(j) not in skin.joints)]
    posed = []
    for frame in frames:
        locals_ = {}
        for index, node in enumerate(out.nodes):
            translation, rotation = ((keys[index, path][frame] if (index, path) in keys
                                      else rest) for path, rest in (
                ("translation", node.translation or [0, 0, 0]),
                ("rotation", node.rotation or [0, 0, 0, 1])))
            locals_[index] = trs_matrix(translation, rotation) @ np.diag(
                list(node.scale or [1, 1, 1]) + [1])
        world = node_globals(out, locals_)
        skinning = np.array([world[joint] @ inverse_binds[slot]
                             for slot, joint in enumerate(skin.joints)])  # (S, 4, 4)
        posed.append(np.einsum("vk,vkab,vb->va", weights, skinning[slots], points)[:, :3])
    return np.array(posed), world[armature]


def placed(world: np.ndarray, armature: np.ndarray, rig) -> np.ndarray:
    """Points (..., 3) of a rig file's world taken into quadbake's frame, where its USD and BVH
    stand: the armature's (4, 4) world transform undone, then the placement quadbake read the
    rig with (rig.rig_file: placed = scale * turn(model) + shift) applied."""
    user = rig.rig_file
    placing = trs_matrix(user.shift, user.turn)
    placing[:3, :3] *= user.scale
    matrix = placing @ np.linalg.inv(armature)
    return world @ matrix[:3, :3].T + matrix[:3, 3]


# --- USD --------------------------------------------------------------------------------------

def _skel_query(path: Path):
    """(stage, UsdSkel.Cache populated from its default prim, the SkeletonQuery of its
    skeleton)."""
    from pxr import Usd, UsdSkel
    stage = Usd.Stage.Open(str(path))
    cache = UsdSkel.Cache()
    cache.Populate(UsdSkel.Root(stage.GetDefaultPrim()), Usd.PrimDefaultPredicate)
    skeleton = UsdSkel.Skeleton([p for p in stage.Traverse() if p.IsA(UsdSkel.Skeleton)][0])
    return stage, cache, cache.GetSkelQuery(skeleton)


def usd_joint_paths(path: Path, codes=None) -> tuple[list[str], np.ndarray]:
    """Joint names and skeleton-space positions (F, J, 3) at every whole time code from start to
    end, or at `codes` (fractional ones included), via UsdSkel."""
    stage, cache, query = _skel_query(path)
    start, end = int(stage.GetStartTimeCode()), int(stage.GetEndTimeCode())
    codes = range(start, end + 1) if codes is None else [float(code) for code in codes]
    out = np.array([[list(matrix.ExtractTranslation())
                     for matrix in query.ComputeJointSkelTransforms(time)]
                    for time in codes])
    names = [str(token).split("/")[-1] for token in query.GetJointOrder()]
    return names, out


def usd_skinned_points(path: Path) -> dict[str, np.ndarray]:
    """Each skinned mesh's points (F, V, 3) at every whole time code, skinned by UsdSkel's own
    queries (its skinning transforms and linear blend skinning), by mesh prim name."""
    from pxr import UsdGeom, Vt
    stage, cache, query = _skel_query(path)
    start, end = int(stage.GetStartTimeCode()), int(stage.GetEndTimeCode())
    out = {}
    for prim in (p for p in stage.Traverse() if p.IsA(UsdGeom.Mesh)):
        skinning = cache.GetSkinningQuery(prim)
        frames = []
        for time in range(start, end + 1):
            points = Vt.Vec3fArray(UsdGeom.Mesh(prim).GetPointsAttr().Get())
            assert skinning.ComputeSkinnedPoints(query.ComputeSkinningTransforms(time), points,
                                                 time)
            frames.append(np.array(points))
        out[prim.GetName()] = np.array(frames)
    return out


# --- BVH --------------------------------------------------------------------------------------

@dataclass
class BvhJoint:
    name: str
    parent: int
    offset: np.ndarray
    channels: list[str]
    end_site: np.ndarray | None = None


@dataclass
class Bvh:
    joints: list[BvhJoint]
    frame_time: float
    frame_time_text: str
    motion: np.ndarray  # (frames, channels)
    declared_frames: int
    line_widths: list[int]


def read_bvh(path: Path) -> Bvh:
    """Parse a BVH file from the format's grammar:

        HIERARCHY (ROOT|JOINT) name { OFFSET x y z CHANNELS n c1..cn (JOINT ...)* [End Site
        { OFFSET x y z }] }  MOTION Frames: n Frame Time: t  then n lines of numbers.
    """
    text = path.read_text(encoding="ascii")
    head, motion_text = re.split(r"^MOTION\s*$", text, maxsplit=1, flags=re.M)
    tokens = head.split()
    assert tokens[0] == "HIERARCHY"
    joints: list[BvhJoint] = []
    stack: list[int] = []
    position = 1
    roots = 0
    while position < len(tokens):
        token = tokens[position]
        if token in ("ROOT", "JOINT"):
            roots += token == "ROOT"
            name = tokens[position + 1]
            assert tokens[position + 2] == "{"
            assert tokens[position + 3] == "OFFSET"
            offset = np.array([float(v) for v in tokens[position + 4:position + 7]])
            assert tokens[position + 7] == "CHANNELS"
            count = int(tokens[position + 8])
            channels = tokens[position + 9:position + 9 + count]
            joints.append(BvhJoint(name, stack[-1] if stack else -1, offset, channels))
            stack.append(len(joints) - 1)
            position += 9 + count
        elif token == "End":
            assert tokens[position + 1] == "Site" and tokens[position + 2] == "{"
            assert tokens[position + 3] == "OFFSET" and tokens[position + 7] == "}"
            joints[stack[-1]].end_site = np.array(
                [float(v) for v in tokens[position + 4:position + 7]])
            position += 8
        elif token == "}":
            stack.pop()
            position += 1
        else:
            raise AssertionError(f"unexpected token {token!r}")
    assert roots == 1 and not stack
    lines = [line for line in motion_text.strip().splitlines()]
    frames_match = re.fullmatch(r"Frames:\s*(\d+)", lines[0].strip())
    time_match = re.fullmatch(r"Frame Time:\s*(\S+)", lines[1].strip())
    assert frames_match and time_match
    rows = [line.split() for line in lines[2:]]
    return Bvh(joints, float(time_match.group(1)), time_match.group(1),
               np.array(rows, dtype=float), int(frames_match.group(1)),
               [len(row) for row in rows])


def _axis_matrix(axis: str, degrees: np.ndarray) -> np.ndarray:
    angle = np.radians(degrees)
    c, s = np.cos(angle), np.sin(angle)
    m = np.zeros(angle.shape + (3, 3))
    i = "XYZ".index(axis)
    j, k = (i + 1) % 3, (i + 2) % 3
    m[..., i, i] = 1
    m[..., j, j] = c
    m[..., k, k] = c
    m[..., j, k] = -s
    m[..., k, j] = s
    return m


def bvh_joint_paths(bvh: Bvh, scale: float = 1.0) -> tuple[list[str], np.ndarray]:
    """Joint names and world positions (F, J, 3) in metres (file units / scale).

    Channels apply in the order listed: rotation = product of the listed axis rotations, left to
    right; position channels replace the offset.
    """
    frames = len(bvh.motion)
    column = 0
    world_rotation = []
    world_position = []
    for joint in bvh.joints:
        translation = np.broadcast_to(joint.offset, (frames, 3)).copy()
        rotation = np.broadcast_to(np.eye(3), (frames, 3, 3)).copy()
        for channel in joint.channels:
            values = bvh.motion[:, column]
            column += 1
            if channel.endswith("position"):
                translation[:, "XYZ".index(channel[0])] = values
            else:
                rotation = rotation @ _axis_matrix(channel[0], values)
        if joint.parent < 0:
            world_rotation.append(rotation)
            world_position.append(translation)
        else:
            parent_rotation = world_rotation[joint.parent]
            world_position.append(world_position[joint.parent]
                                  + np.einsum("fab,fb->fa", parent_rotation, translation))
            world_rotation.append(parent_rotation @ rotation)
    return [joint.name for joint in bvh.joints], np.stack(world_position, axis=1) / scale


def glb_json(path) -> dict:
    """A .glb file's JSON chunk, as written."""
    import json
    import struct
    data = Path(path).read_bytes()
    length = struct.unpack_from("<I", data, 12)[0]
    return json.loads(data[20:20 + length])
