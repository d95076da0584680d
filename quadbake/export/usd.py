"""USD writer (.usda, .usdc, .usdz) via usd-core's UsdSkel. One clip per file: importers take
only the first bound animation.

The stage: +Y up, metres, time codes per second = frames per second = fps, integer time codes
0 .. F-1 with start and end set. Its default prim is a SkelRoot holding the Skeleton (joints as
paths, parents first; world bind transforms, local rest transforms), the SkelAnimation (every
joint's translation, rotation and scale at every time code) and the skinned proxy mesh, with
UsdSkel.BindingAPI applied to the skeleton (its animation source) and to the mesh. A .usdz is
the .usdc packaged by UsdUtils. usd-core is imported here only, when a USD file is written.
"""

from __future__ import annotations

import json
import os
import struct
import tempfile
from pathlib import Path

import numpy as np
from pxr import Gf, Sdf, Usd, UsdGeom, UsdSkel, Vt, Work

from ..files import write_atomically
from ..rig import quat
from ..rig.clip import Clip
from ..rig.proxy import proxy_mesh
from ..rig.skeleton import Skeleton, rest_model_transforms

# One thread: a clip's stage is too small for usd-core to share out, and the thread pool it
# starts at the first stage (one per core) spins after each use, taking the other core's time
# from a batch's other worker (about 20 ms a 14-preset batch). A user's own setting stands.
if "PXR_WORK_THREAD_LIMIT" not in os.environ:
    Work.SetConcurrencyLimit(1)


def joint_paths(skeleton: Skeleton) -> list[str]:
    """UsdSkel joint tokens: each joint's path from the root, e.g. 'root/pelvis/spine_1'."""
    paths: list[str] = []
    for joint, parent in enumerate(skeleton.parents):
        name = skeleton.joint_names[joint]
        paths.append(name if parent < 0 else f"{paths[parent]}/{name}")
    return paths


def _matrices(rotations: np.ndarray, translations: np.ndarray) -> Vt.Matrix4dArray:
    """(J, 4, 4) transforms in USD's row-vector layout (translation in the last row)."""
    matrices = np.zeros((len(rotations), 4, 4))
    matrices[:, :3, :3] = np.swapaxes(quat.to_matrix(rotations), -1, -2)
    matrices[:, 3, :3] = translations
    matrices[:, 3, 3] = 1.0
    return Vt.Matrix4dArray.FromNumpy(matrices)


def build(skeleton: Skeleton, clip: Clip) -> Usd.Stage:
    stage = Usd.Stage.CreateInMemory()
    UsdGeom.SetStageUpAxis(stage, UsdGeom.Tokens.y)
    UsdGeom.SetStageMetersPerUnit(stage, 1.0)
    stage.SetTimeCodesPerSecond(clip.fps)
    stage.SetFramesPerSecond(clip.fps)
    stage.SetStartTimeCode(0)
    stage.SetEndTimeCode(clip.frame_count - 1)
    # Layer metadata holds scalars; a list (the speed over time) or a mapping (the footfalls)
    # goes in as JSON text.
    stage.GetRootLayer().customLayerData = {"quadbake": {
        key: json.dumps(value) if isinstance(value, (list, dict)) else value
        for key, value in clip.metadata.items()}}

    root_path = Sdf.Path(f"/{skeleton.name}")
    skel_root = UsdSkel.Root.Define(stage, root_path)
    stage.SetDefaultPrim(skel_root.GetPrim())

    joints = Vt.TokenArray(joint_paths(skeleton))
    rest_positions, rest_rotations = rest_model_transforms(skeleton)
    skel = UsdSkel.Skeleton.Define(stage, root_path.AppendChild("Skeleton"))
    skel.CreateJointsAttr(joints)
    skel.CreateJointNamesAttr(Vt.TokenArray(list(skeleton.joint_names)))
    skel.CreateBindTransformsAttr(_matrices(rest_rotations, rest_positions))
    skel.CreateRestTransformsAttr(_matrices(skeleton.rest_rotations,
                                            skeleton.rest_translations))

    animation = UsdSkel.Animation.Define(stage, root_path.AppendChild(_prim_name(clip.name)))
    animation.CreateJointsAttr(joints)
    if "footfalls" in clip.metadata:  # on the animation itself, for tools that read its prim
        animation.GetPrim().SetCustomDataByKey("quadbake:footfalls",
                                               json.dumps(clip.metadata["footfalls"]))
    translations = animation.CreateTranslationsAttr()
    rotations = animation.CreateRotationsAttr()
    scales = animation.CreateScalesAttr()
    ones = Vt.Vec3hArray.FromNumpy(np.ones((skeleton.joint_count, 3), dtype=np.float16))
    local_translations = clip.local_translations.astype(np.float32)
    local_rotations = quat.normalize(clip.local_rotations).astype(np.float32)
    # Time codes count frames: whole at every frame, fractional at the keys between frames.
    codes = np.round((clip.times - clip.times[0]) * clip.fps, 9)
    for key, code in enumerate(codes.tolist()):
        translations.Set(Vt.Vec3fArray.FromNumpy(local_translations[key]), code)
        rotations.Set(Vt.QuatfArray.FromNumpy(local_rotations[key]), code)
        scales.Set(ones, code)
    skel_binding = UsdSkel.BindingAPI.Apply(skel.GetPrim())
    skel_binding.CreateAnimationSourceRel().SetTargets([animation.GetPath()])

    proxy = proxy_mesh(skeleton)
    mesh = UsdGeom.Mesh.Define(stage, root_path.AppendChild("Proxy"))
    mesh.CreatePointsAttr(Vt.Vec3fArray.FromNumpy(proxy.positions.astype(np.float32)))
    mesh.CreateNormalsAttr(Vt.Vec3fArray.FromNumpy(proxy.normals.astype(np.float32)))
    mesh.SetNormalsInterpolation(UsdGeom.Tokens.vertex)
    mesh.CreateFaceVertexCountsAttr(Vt.IntArray([3] * len(proxy.triangles)))
    mesh.CreateFaceVertexIndicesAttr(Vt.IntArray.FromNumpy(
        proxy.triangles.reshape(-1).astype(np.int32)))
    mesh.CreateSubdivisionSchemeAttr(UsdGeom.Tokens.none)
    low, high = proxy.positions.min(axis=0), proxy.positions.max(axis=0)
    mesh.CreateExtentAttr(Vt.Vec3fArray([Gf.Vec3f(*low), Gf.Vec3f(*high)]))
    mesh_binding = UsdSkel.BindingAPI.Apply(mesh.GetPrim())
    mesh_binding.CreateSkeletonRel().SetTargets([skel.GetPath()])
    # Up to four joints a vertex (elementSize 4), as the glTF's JOINTS_0 and WEIGHTS_0.
    influences = proxy.joints.shape[1]
    mesh_binding.CreateJointIndicesPrimvar(False, influences).Set(
        Vt.IntArray.FromNumpy(proxy.joints.reshape(-1).astype(np.int32)))
    mesh_binding.CreateJointWeightsPrimvar(False, influences).Set(
        Vt.FloatArray.FromNumpy(proxy.weights.reshape(-1).astype(np.float32)))
    mesh_binding.CreateGeomBindTransformAttr(Gf.Matrix4d(1.0))
    return stage


def write(path: Path, skeleton: Skeleton, clips: list[Clip], format_name: str = "usdc",
          options=None) -> None:
    (clip,) = clips
    stage = build(skeleton, clip)
    if format_name != "usdz":
        write_atomically(path, lambda temporary: _export(stage, temporary, format_name))
        return

    def package(temporary: Path) -> None:
        from pxr import UsdUtils  # only the packager: 20 ms more start-up for every USD bake
        with tempfile.TemporaryDirectory() as folder:
            layer = Path(folder) / f"{path.stem}.usdc"
            _export(stage, layer, "usdc")
            if not UsdUtils.CreateNewUsdzPackage(Sdf.AssetPath(str(layer)), str(temporary)):
                raise OSError(5, "usd-core could not package the .usdz")
        clear_zip_times(temporary)
    write_atomically(path, package)


# 1980-01-01 00:00, the earliest DOS date a zip can hold.
_DOS_DATE, _DOS_TIME = (0 << 9) | (1 << 5) | 1, 0


def clear_zip_times(path: Path) -> None:
    """Set every entry's modification time in a zip (a .usdz) to one fixed date, in place.

    The packager stamps the time of writing, which would make two bakes differ; the patch keeps
    every byte offset (a .usdz's 64-byte data alignment included).
    """
    data = bytearray(path.read_bytes())
    end = data.rfind(b"PK\x05\x06")
    entries = struct.unpack_from("<H", data, end + 10)[0]
    offset = struct.unpack_from("<I", data, end + 16)[0]
    for _ in range(entries):
        if data[offset:offset + 4] != b"PK\x01\x02":
            raise OSError(5, "unexpected .usdz layout")
        struct.pack_into("<HH", data, offset + 12, _DOS_TIME, _DOS_DATE)
        name_length, extra_length, comment_length = struct.unpack_from("<HHH", data, offset + 28)
        local = struct.unpack_from("<I", data, offset + 42)[0]
        struct.pack_into("<HH", data, local + 10, _DOS_TIME, _DOS_DATE)
        offset += 46 + name_length + extra_length + comment_length
    path.write_bytes(bytes(data))


def _export(stage: Usd.Stage, path: Path, format_name: str) -> None:
    if not stage.GetRootLayer().Export(str(path), args={"format": format_name}):
        raise OSError(5, f"usd-core could not write the .{format_name}")


def _prim_name(name: str) -> str:
    """A valid prim name from a clip name (letters, digits, '_'; not starting with a digit)."""
    cleaned = "".join(c if c.isascii() and (c.isalnum() or c == "_") else "_" for c in name)
    return cleaned if cleaned and not cleaned[0].isdigit() else f"clip_{cleaned}"
