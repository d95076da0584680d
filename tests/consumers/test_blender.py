"""Blender 5 (the bpy wheel, in .venv-blender) imports quadbake's glTF, USD and BVH files with its
own importers; what it builds must match quadbake's forward kinematics within 1 mm."""

from __future__ import annotations

import numpy as np
import pytest

from quadbake import export
from quadbake.rig import kinematics, proxy
from quadbake.rig.clip import on_frames

from conftest import baked, horse, skeleton_for, skinned_points
from served import blender_probe


def blender_import(path, fps: int, frames: list[int], meshes: bool = False,
                   turns: bool = False) -> dict:
    """What Blender builds from the file (tools/blender_probe.py); `meshes`: with its meshes'
    deformed vertices, UV layers and colours; `turns`: with each bone's rotation from rest."""
    flags = (["--meshes"] if meshes else []) + (["--turns"] if turns else [])
    return blender_probe(path, fps, frames, *flags, timeout=300)


def to_blender(positions: np.ndarray) -> np.ndarray:
    """quadbake's +Y up, +Z forward -> Blender's +Z up, -Y forward (both importers' default)."""
    x, y, z = np.moveaxis(positions, -1, 0)
    return np.stack([x, -z, y], axis=-1)


def assert_poses_match(seen: dict, clip, keys: list[int], first_frame: int, suffix: str):
    """Every horse joint Blender posed at each key's frame is where quadbake's forward
    kinematics puts it, within 1 mm (Blender's frames are the clip's; keys between play
    between)."""
    frames = on_frames(clip)
    expected, _ = kinematics.forward_kinematics(horse().parents, frames.local_translations,
                                                frames.local_rotations)
    for key in keys:
        heads = seen["heads"][str(first_frame + key)]
        for joint, name in enumerate(horse().joint_names):
            error = np.linalg.norm(np.array(heads[name]) - to_blender(expected[key, joint]))
            assert error < 1e-3, (suffix, key, name, error)


@pytest.mark.parametrize("suffix, first_frame", [("glb", 0), ("usdc", 0), ("bvh", 1)])
def test_blender_builds_the_armature_and_action_and_poses_match(tmp_path, suffix, first_frame):
    result = baked("trot", cycles=2)
    clip = result.clip
    path = tmp_path / f"trot.{suffix}"
    export.write(path, horse(), [clip])
    keys = [0, 5, 13, clip.frame_count - 1]
    seen = blender_import(path, clip.fps, [first_frame + key for key in keys])

    assert len(seen["armatures"]) == 1
    assert sorted(seen["bones"]) == sorted(horse().joint_names)
    (action,) = seen["actions"]
    assert seen["active_action"] == action["name"]
    assert action["frame_range"] == [first_frame, first_frame + clip.frame_count - 1]
    assert seen["scene_fps"] == clip.fps

    assert_poses_match(seen, clip, keys, first_frame, suffix)

    if suffix == "bvh":  # motion only: no mesh
        return
    # The smooth proxy, as Blender builds it: one closed mesh, smooth-shaded, a vertex group
    # per bone it moves, up to four on a vertex, deformed by the armature where linear blend
    # skinning of quadbake's pose puts each vertex.
    mesh = proxy.proxy_mesh(horse())
    frames = on_frames(clip)
    (body,) = [item for item in seen["shapes"] if item["armature"]]  # (and the bone shapes)
    assert body["vertices"] == len(mesh.positions)
    assert body["smooth"] and body["closed"]
    assert set(body["groups"]) >= {horse().joint_names[j] for j in np.unique(mesh.joints)
                                   if j > 0}
    assert 2 <= body["most_groups"] <= 4
    for key in keys:
        posed = np.array(body["posed"][str(first_frame + key)])
        expected_points = to_blender(skinned_points(mesh, horse(), frames.local_translations[key],
                                                    frames.local_rotations[key]))
        assert np.abs(posed - expected_points).max() < 1e-3, (suffix, key)


@pytest.mark.parametrize("gait, steering, suffix, first_frame", [
    ("trot", {"turn": -40.0}, "glb", 0), ("walk", {"slope": 8.0}, "usdc", 0),
    ("walk", {"turn": 30.0}, "bvh", 1)])
def test_blender_plays_turns_and_slopes_as_quadbake_does(tmp_path, gait, steering, suffix,
                                                        first_frame):
    """A turning clip (its root turning about +Y as it goes) and a climbing one (rising along
    the slope), through each of Blender's importers: every joint where quadbake's forward
    kinematics puts it, at frames across the clip."""
    import quadbake
    clip = quadbake.bake(gait, cycles=2, **steering).clip
    path = tmp_path / f"{gait}.{suffix}"
    export.write(path, horse(), [clip])
    keys = [0, 7, 16, clip.frame_count - 1]
    seen = blender_import(path, clip.fps, [first_frame + key for key in keys])
    assert_poses_match(seen, clip, keys, first_frame, suffix)


def test_blender_builds_the_dogs_armature_and_poses_match(tmp_path):
    """Another species' skeleton (paws, a digitigrade leg) through Blender's glTF importer: the
    dog's bones, by its own names, and its trot posed as quadbake's forward kinematics."""
    rig = skeleton_for("dog/trot")
    clip = baked("dog/trot", cycles=2).clip
    path = tmp_path / "dog_trot.glb"
    export.write(path, rig, [clip])
    keys = [0, 5, 13, clip.frame_count - 1]
    seen = blender_import(path, clip.fps, keys)

    assert len(seen["armatures"]) == 1
    assert sorted(seen["bones"]) == sorted(rig.joint_names)
    (action,) = seen["actions"]
    assert seen["active_action"] == action["name"]
    assert action["frame_range"] == [0, clip.frame_count - 1]
    assert seen["scene_fps"] == clip.fps

    frames = on_frames(clip)
    expected, _ = kinematics.forward_kinematics(rig.parents, frames.local_translations,
                                                frames.local_rotations)
    for key in keys:
        heads = seen["heads"][str(key)]
        for joint, name in enumerate(rig.joint_names):
            error = np.linalg.norm(np.array(heads[name]) - to_blender(expected[key, joint]))
            assert error < 1e-3, (key, name, error)

def test_blender_makes_one_action_per_clip_of_a_gltf(tmp_path):
    path = tmp_path / "horse.glb"
    clips = [baked("walk").clip, baked("trot").clip]
    export.write(path, horse(), clips)
    seen = blender_import(path, 30, [0])
    ranges = {action["name"]: action["frame_range"] for action in seen["actions"]}
    assert len(ranges) == 2
    for clip in clips:
        (name,) = [action for action in ranges if action.startswith(clip.name)]
        assert ranges[name] == [0, clip.frame_count - 1]


def test_blender_plays_the_walk_trot_canter_sequence(tmp_path):
    """The sequence preset, dropped into Blender: one action over the whole 12 s, poses matching
    quadbake's through both gait changes."""
    from quadbake import pipeline
    from quadbake.settings import Settings
    from quadbake.inputs import resources
    from quadbake.inputs import gait_file
    result = pipeline.bake(gait_file.load(resources.find_gait("walk_trot_canter")), horse(),
                       Settings())
    clip = result.clip
    path = tmp_path / "walk_trot_canter.glb"
    export.write(path, horse(), [clip])
    keys = [0, 135, 150, 255, 270, clip.frame_count - 1]  # inside each blend and at the ends
    seen = blender_import(path, clip.fps, keys)
    (action,) = seen["actions"]
    assert action["frame_range"] == [0, clip.frame_count - 1]
    frames = on_frames(clip)
    expected, _ = kinematics.forward_kinematics(horse().parents, frames.local_translations,
                                                frames.local_rotations)
    for key in keys:
        heads = seen["heads"][str(key)]
        for joint, name in enumerate(horse().joint_names):
            assert np.linalg.norm(np.array(heads[name]) - to_blender(expected[key, joint])) < 1e-3


def test_blender_plays_a_reduced_clip_within_the_tolerance(tmp_path):
    """Fitted keys at uneven times, as Blender's importer turns them into curves: every bone at
    every frame within the 1 mm asked of the baked pose (plus Blender's float32 maths)."""
    from quadbake import reduce
    clip = baked("trot", fps=60, cycles=2).clip
    reduced = reduce.reduce_keys(clip, horse(), 1e-3)
    assert (reduced.metadata["key_reduction"]["keys_after"] * 3
            < reduced.metadata["key_reduction"]["keys_before"])
    path = tmp_path / "trot_reduced.glb"
    export.write(path, horse(), [reduced])
    frames = list(range(clip.frame_count))
    seen = blender_import(path, clip.fps, frames)
    baked_frames = on_frames(clip)
    expected, _ = kinematics.forward_kinematics(horse().parents, baked_frames.local_translations,
                                                baked_frames.local_rotations)
    worst = max(np.linalg.norm(np.array(seen["heads"][str(frame)][name])
                               - to_blender(expected[frame, joint]))
                for frame in frames for joint, name in enumerate(horse().joint_names))
    assert worst < 1e-3 + 1e-5, worst
