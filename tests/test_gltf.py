"""glTF files as importers read them: the Khronos validator, and the document itself decoded
independently of the writer (node TRS, skin, accessors)."""

from __future__ import annotations

import numpy as np
import pygltflib
import pytest

from quadbake import export, metrics

from conftest import PRESETS, baked, horse, validate_gltf

_COMPONENTS = {5126: "<f4", 5121: "u1", 5123: "<u2", 5125: "<u4"}
_WIDTHS = {"SCALAR": 1, "VEC3": 3, "VEC4": 4, "MAT4": 16}


@pytest.fixture(scope="module")
def preset_files(tmp_path_factory):
    folder = tmp_path_factory.mktemp("gltf")
    paths = []
    for name in PRESETS:
        for suffix in (".glb", ".gltf"):
            path = folder / f"{name}{suffix}"
            export.write(path, horse(), [baked(name).clip])
            paths.append(path)
    in_place = folder / "walk_in_place.glb"
    export.write(in_place, horse(), [baked("walk", in_place=True).clip])
    return paths + [in_place]


def test_the_khronos_validator_reports_nothing(preset_files):
    reports = validate_gltf(*preset_files)
    assert len(reports) == len(preset_files)
    for report in reports:
        assert (report["errors"], report["warnings"]) == (0, 0), report
        assert report["infos"] == 0 and report["hints"] == 0, report


def read(path):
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


def matrix(translation, rotation):
    x, y, z, w = rotation
    m = np.eye(4)
    m[:3, :3] = [[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                 [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                 [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]]
    m[:3, 3] = translation
    return m


def global_transforms(document, transforms):
    """{node: 4x4} for every node below the scene's roots, from per-node local matrices."""
    out = {}

    def walk(node, parent):
        out[node] = parent @ transforms[node]
        for child in document.nodes[node].children or []:
            walk(child, out[node])
    for root in document.scenes[document.scene].nodes:
        walk(root, np.eye(4))
    return out


@pytest.mark.parametrize("name", PRESETS)
def test_document_follows_the_import_rules(tmp_path, name):
    path = tmp_path / f"{name}.glb"
    export.write(path, horse(), [baked(name).clip])
    document, accessor = read(path)
    rig = horse()
    assert not document.extensionsUsed and not document.extensionsRequired
    names = [node.name for node in document.nodes]
    assert len(set(names)) == len(names) and all(n.isascii() for n in names)

    # The skinned proxy mesh at the scene root, untransformed; joints under a named node.
    roots = document.scenes[document.scene].nodes
    meshes = [n for n in roots if document.nodes[n].mesh is not None]
    assert len(meshes) == 1
    mesh_node = document.nodes[meshes[0]]
    assert mesh_node.skin == 0 and not mesh_node.translation and not mesh_node.rotation
    skin = document.skins[0]
    assert [names[j] for j in skin.joints] == list(rig.joint_names)
    armature = [n for n in roots if n not in meshes][0]
    assert document.nodes[armature].children == [skin.joints[0]]
    assert all(document.nodes[j].matrix is None for j in skin.joints)

    # Inverse bind matrices: exactly the inverses of each joint's global rest transform.
    locals_ = {n: matrix(document.nodes[n].translation or [0, 0, 0],
                         document.nodes[n].rotation or [0, 0, 0, 1])
               for n in range(len(document.nodes))}
    globals_ = global_transforms(document, locals_)
    inverse_binds = accessor(skin.inverseBindMatrices).reshape(-1, 4, 4).transpose(0, 2, 1)
    for joint, ibm in zip(skin.joints, inverse_binds):
        assert np.allclose(ibm @ globals_[joint], np.eye(4), atol=1e-6)
        assert list(ibm[3]) == [0, 0, 0, 1]

    # Skin weights: one rigid influence per vertex, weights summing to 1.
    primitive = document.meshes[0].primitives[0]
    weights = accessor(primitive.attributes.WEIGHTS_0)
    influences = accessor(primitive.attributes.JOINTS_0)
    assert np.allclose(weights.sum(axis=1), 1.0)
    assert np.all(influences[:, 1:] == 0) and np.all(weights[:, 1:] == 0)

    # One named animation keying every joint's translation and rotation, LINEAR, on one
    # time accessor whose bounds are the float32 times themselves.
    assert len(document.animations) == 1
    animation = document.animations[0]
    assert animation.name == name
    targets = [(channel.target.node, channel.target.path) for channel in animation.channels]
    assert len(set(targets)) == len(targets)
    assert set(targets) == {(j, p) for j in skin.joints for p in ("translation", "rotation")}
    inputs = {sampler.input for sampler in animation.samplers}
    assert len(inputs) == 1 and all(s.interpolation == "LINEAR" for s in animation.samplers)
    times = accessor(inputs.pop())
    time_accessor = document.accessors[animation.samplers[0].input]
    assert time_accessor.min == [float(times[0])] and time_accessor.max == [float(times[-1])]
    assert all(type(value) is float for value in time_accessor.min + time_accessor.max)
    for view in document.bufferViews:
        assert view.byteOffset % 4 == 0 and view.byteStride is None


@pytest.mark.parametrize("name", PRESETS)
def test_the_file_replays_the_clip(tmp_path, name):
    """Forward kinematics on the file's own keys lands the hooves where the clip does."""
    path = tmp_path / f"{name}.gltf"
    result = baked(name)
    export.write(path, horse(), [result.clip])
    document, accessor = read(path)
    skin = document.skins[0]
    animation = document.animations[0]
    keys = {(c.target.node, c.target.path): accessor(animation.samplers[c.sampler].output)
            for c in animation.channels}
    expected = metrics.hoof_world_positions(result.clip, horse())
    hoof_nodes = [skin.joints[j] for j in horse().hoof_joints]
    for frame in (0, len(result.clip.times) // 3, len(result.clip.times) - 1):
        transforms = {n: np.eye(4) for n in range(len(document.nodes))}
        for (node, path_), values in keys.items():
            if path_ == "rotation":
                transforms[node] = matrix(keys[(node, "translation")][frame], values[frame])
        positions = global_transforms(document, transforms)
        for leg, node in enumerate(hoof_nodes):
            assert np.allclose(positions[node][:3, 3], expected[frame, leg], atol=1e-5)
