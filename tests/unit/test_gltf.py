"""The glTF writer and reader (quadbake/formats/gltf.py): the document decoded independently of
the writer (node TRS, skin, accessors), its keys replaying the clip, several clips as one
animation each, and files read back at their own key spacing. (The Khronos validator over every
preset: consumers/test_gltf_validator.py.)"""

from __future__ import annotations

import json

import numpy as np
import pytest

from quadbake import export
from quadbake.rig import kinematics
from quadbake.rig.clip import on_frames
from quadbake.analysis import metrics
from quadbake.formats import gltf

from conftest import PRESETS, baked, horse, validate_gltf
from readers import gltf_document, gltf_joint_paths, node_globals, trs_matrix


@pytest.mark.parametrize("name", PRESETS)
def test_document_follows_the_import_rules(tmp_path, name):
    path = tmp_path / f"{name}.glb"
    export.write(path, horse(), [baked(name).clip])
    document, accessor = gltf_document(path)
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
    locals_ = {n: trs_matrix(document.nodes[n].translation or [0, 0, 0],
                             document.nodes[n].rotation or [0, 0, 0, 1])
               for n in range(len(document.nodes))}
    globals_ = node_globals(document, locals_)
    inverse_binds = accessor(skin.inverseBindMatrices).reshape(-1, 4, 4).transpose(0, 2, 1)
    for joint, ibm in zip(skin.joints, inverse_binds):
        assert np.allclose(ibm @ globals_[joint], np.eye(4), atol=1e-6)
        assert list(ibm[3]) == [0, 0, 0, 1]

    # Skin weights: up to four influences a vertex, weights summing to 1, the largest first;
    # unused slots joint 0 with weight 0; no joint twice in a vertex; the root moves nothing.
    primitive = document.meshes[0].primitives[0]
    weights = accessor(primitive.attributes.WEIGHTS_0)
    influences = accessor(primitive.attributes.JOINTS_0)
    assert weights.shape[1] == influences.shape[1] == 4
    assert np.allclose(weights.sum(axis=1), 1.0, atol=1e-6) and np.all(weights >= 0)
    assert np.all(np.diff(weights, axis=1) <= 0)
    assert np.all(influences[weights == 0] == 0) and np.all(influences[weights > 0] > 0)
    used = np.where(weights > 0, influences, -np.arange(4))  # distinct stand-ins for unused
    assert all(len(set(row)) == 4 for row in used)
    assert (weights > 0).sum(axis=1).max() >= 2  # smooth across joints, not rigid
    # A neutral material on the proxy (not glTF's default white metal).
    material = document.materials[primitive.material]
    assert material.pbrMetallicRoughness.metallicFactor == 0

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
    """Forward kinematics on the file's own keys puts every joint where the clip does."""
    path = tmp_path / f"{name}.gltf"
    result = baked(name)
    export.write(path, horse(), [result.clip])
    names, positions = gltf_joint_paths(path)
    assert names == list(horse().joint_names)
    expected, _ = kinematics.forward_kinematics(horse().parents, result.clip.local_translations,
                                                result.clip.local_rotations)
    assert np.allclose(positions, expected, atol=1e-5)


@pytest.mark.tools  # the npm tools of tests/tools
def test_several_clips_in_one_file_are_one_animation_each(tmp_path):
    path = tmp_path / "horse.glb"
    clips = [baked("walk").clip, baked("trot").clip, baked("amble").clip]
    export.write(path, horse(), clips)
    (report,) = validate_gltf(path)
    assert (report["errors"], report["warnings"], report["infos"]) == (0, 0, 0), report
    document, accessor = gltf_document(path)
    assert [a.name for a in document.animations] == ["walk", "trot", "amble"]
    for index, clip in enumerate(clips):
        animation = document.animations[index]
        assert len(animation.channels) == 2 * horse().joint_count
        assert np.array_equal(accessor(animation.samplers[0].input),
                              clip.times.astype(np.float32))
        _, positions = gltf_joint_paths(path, index)
        expected, _ = kinematics.forward_kinematics(horse().parents, clip.local_translations,
                                                    clip.local_rotations)
        assert np.allclose(positions, expected, atol=1e-5)


def test_measure_resamples_a_foreign_layout(tmp_path):
    """A file keyed at half the frames it was baked at is resampled at its own spacing."""
    clip = on_frames(baked("trot", fps=60, cycles=2).clip)
    sparse = type(clip)(clip.name, 30, clip.times[::2], clip.local_translations[::2],
                        clip.local_rotations[::2])
    path = tmp_path / "sparse.gltf"
    export.write(path, horse(), [sparse])
    rig, (read,) = gltf.read(path)
    assert read.fps == 30 and read.frame_count == sparse.frame_count
    assert rig.joint_names == horse().joint_names
    figures = metrics.measure(read, rig)
    assert figures["stride_frequency_hz"] == pytest.approx(1.5, rel=1e-3)
    assert figures["beats"] == 2


def test_a_document_reads_what_the_file_leaves_out_as_none(tmp_path):
    """open_document reads the file's JSON by attribute: a property the file leaves out is None
    (a node's rotation, a skin's inverse bind matrices), the document's lists [] where absent
    (no animations), and an animation's extras stay a dict."""
    path = tmp_path / "rig.gltf"
    path.write_text(json.dumps({
        "asset": {"version": "2.0"}, "nodes": [{"name": "root", "children": [1]},
                                               {"name": "leg", "translation": [0, 1, 0]}],
        "skins": [{"joints": [0, 1]}], "buffers": [{"byteLength": 0, "uri": "data:application/"
                                                    "octet-stream;base64,"}]}))
    document, blob = gltf.open_document(path)
    assert document.nodes[1].translation == [0, 1, 0] and document.nodes[1].rotation is None
    assert document.nodes[0].children == [1] and document.skins[0].inverseBindMatrices is None
    assert document.animations == [] and document.materials == [] and blob == b""
    path.write_text(json.dumps({**json.loads(path.read_text()), "animations": [
        {"channels": [], "samplers": [], "extras": {"fps": 30}}]}))
    assert gltf.open_document(path)[0].animations[0].extras == {"fps": 30}
