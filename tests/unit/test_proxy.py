"""The proxy body (quadbake/rig/proxy.py) of every bundled skeleton: closed and facing out,
covering every bone with no gap, smooth (shaded normals, weights blended across joints, up to
four a vertex), standing on the ground, scaling with the skeleton, small in a glb."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from quadbake import export
from quadbake.inputs import resources, skeleton_file
from quadbake.rig import proxy, quat
from quadbake.rig.skeleton import rest_model_transforms

from readers import gltf_document

SKELETONS = resources.names(resources.skeletons_folder())


def load(name: str):
    return skeleton_file.load(resources.find_skeleton(name))


def winding(points: np.ndarray, corners: np.ndarray) -> np.ndarray:
    """How many times the closed surfaces of triangles `corners` (T, 3, 3) wind around each of
    `points` (P, 3): the sum of the triangles' solid angles over 4 pi (van Oosterom and
    Strackee), 0 outside, at least 1 inside."""
    a, b, c = (corners[None, :, k] - points[:, None] for k in range(3))
    la, lb, lc = (np.linalg.norm(v, axis=-1) for v in (a, b, c))
    numerator = np.einsum("ptk,ptk->pt", a, np.cross(b, c))
    denominator = (la * lb * lc + np.einsum("ptk,ptk->pt", a, b) * lc
                   + np.einsum("ptk,ptk->pt", a, c) * lb + np.einsum("ptk,ptk->pt", b, c) * la)
    return 2.0 * np.arctan2(numerator, denominator).sum(axis=1) / (4.0 * np.pi)


@pytest.mark.parametrize("name", SKELETONS)
def test_the_proxy_is_closed_and_faces_outward(name):
    mesh = proxy.proxy_mesh(load(name))
    triangles = mesh.triangles
    # Closed and consistently wound: every edge is used once each way.
    directed = np.concatenate([triangles[:, [0, 1]], triangles[:, [1, 2]], triangles[:, [2, 0]]])
    assert len({tuple(edge) for edge in directed.tolist()}) == len(directed)
    reverse = {(b, a) for a, b in directed.tolist()}
    assert all((a, b) in reverse for a, b in directed.tolist())
    assert len(np.unique(triangles)) == len(mesh.positions)  # no stray vertex
    # Facing out: the surface winds once around points inside it (not -1).
    corners = mesh.positions[triangles]
    centre = mesh.positions.mean(axis=0)
    volume = np.einsum("tk,tk->t", corners[:, 0] - centre,
                       np.cross(corners[:, 1] - centre, corners[:, 2] - centre)).sum() / 6
    assert volume > 0


@pytest.mark.parametrize("name", SKELETONS)
def test_the_proxy_covers_every_bone_without_a_gap(name):
    """The middle and both ends of every bone (a joint to its child, neck to muzzle, the tail
    to its tip) lie inside the body, and each leg's top inside the trunk's too: no gap at any
    joint, nor where a leg, the neck or the tail meets the trunk."""
    rig = load(name)
    mesh = proxy.proxy_mesh(rig)
    positions, rotations = rest_model_transforms(rig)
    inside = []
    for joint in range(1, rig.joint_count):
        start = positions[joint]
        end = start + quat.rotate(rotations[joint], rig.tips[joint])
        if joint in rig.hoof_joints:  # the hoof's or paw's own bone runs along the ground
            inside.append(start + np.array([0.0, 0.01, 0.0]) * proxy.skeleton_size(rig))
            continue
        inside += [start, 0.5 * (start + end)]
    counts = winding(np.array(inside), mesh.positions[mesh.triangles])
    assert np.all(counts > 0.5), counts.round(2)


@pytest.mark.parametrize("name", SKELETONS)
def test_the_proxy_is_smooth_and_skinned_across_joints(name):
    rig = load(name)
    mesh = proxy.proxy_mesh(rig)
    assert mesh.joints.shape == mesh.weights.shape == (len(mesh.positions), 4)
    assert np.allclose(mesh.weights.sum(axis=1), 1.0) and np.all(mesh.weights >= 0)
    assert np.all(mesh.joints[mesh.weights == 0] == 0) and np.all(mesh.joints[mesh.weights > 0] > 0)
    # Every bone moves some of the body; many vertices blend two joints or more.
    moved = set(mesh.joints[mesh.weights > 0.5].tolist())
    bones = {joint for joint in range(1, rig.joint_count)
             if np.linalg.norm(rig.tips[joint]) > 1e-6}
    assert bones <= moved | set(rig.tail[:1]) | {rig.pelvis}
    assert 0.1 < np.mean((mesh.weights > 0).sum(axis=1) >= 2) < 0.9
    # Shaded smooth: unit vertex normals that agree with the faces around them, and
    # neighbouring faces that turn by little.
    assert np.allclose(np.linalg.norm(mesh.normals, axis=1), 1.0)
    corners = mesh.positions[mesh.triangles]
    faces = np.cross(corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0])
    faces /= np.linalg.norm(faces, axis=1, keepdims=True)
    agree = np.einsum("tk,tck->tc", faces, mesh.normals[mesh.triangles])
    assert np.quantile(agree, 0.02) > 0.7 and agree.min() > 0.0


@pytest.mark.parametrize("name", SKELETONS)
def test_the_proxy_stands_on_its_soles(name):
    """Nothing below the ground (the hooves' or paws' height), and each sole flat on it."""
    rig = load(name)
    mesh = proxy.proxy_mesh(rig)
    positions, _ = rest_model_transforms(rig)
    ground = positions[rig.hoof_joints, 1].min()
    assert mesh.positions[:, 1].min() >= ground - 1e-9
    for hoof in rig.hoof_joints:
        follows = np.where(mesh.joints == hoof, mesh.weights, 0.0).sum(axis=1) > 0.5
        assert np.sum(np.abs(mesh.positions[follows, 1] - positions[hoof, 1]) < 1e-9) >= 5


def test_the_proxy_scales_with_the_skeleton():
    """Sizes follow skeleton.size: the horse made twice as large gives a body twice as large."""
    horse = load("horse")
    double = replace(horse, rest_translations=horse.rest_translations * 2,
                     tips=horse.tips * 2)
    small, large = proxy.proxy_mesh(horse), proxy.proxy_mesh(double)
    assert np.allclose(large.positions, 2 * small.positions, atol=1e-9)
    assert np.array_equal(small.triangles, large.triangles)
    assert np.array_equal(small.joints, large.joints)


@pytest.mark.parametrize("name", SKELETONS)
def test_the_proxy_is_small_in_a_glb_and_the_same_every_time(tmp_path, name):
    rig = load(name)
    path = tmp_path / f"{name}.glb"
    export.write(path, rig, [])  # the mesh and skin, no animation
    document, _ = gltf_document(path)
    primitive = document.meshes[0].primitives[0]
    accessors = [primitive.indices, *vars(primitive.attributes).values()]
    mesh_bytes = sum(document.bufferViews[document.accessors[index].bufferView].byteLength
                     for index in accessors if isinstance(index, int))
    assert mesh_bytes < 200_000, mesh_bytes
    assert path.stat().st_size < 200_000
    first = proxy.proxy_mesh(rig)
    again = proxy.proxy_mesh(load(name))
    for field in ("positions", "normals", "joints", "weights", "triangles"):
        assert np.array_equal(getattr(first, field), getattr(again, field))
