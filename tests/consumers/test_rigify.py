"""Rigs no one here made: Blender's Rigify quadruped metarigs (horse, wolf, cat), built in bpy
with a skinned mesh, and the deform-only rigs Rigify generates from them (every leg its own root,
upper leg bones split in `.001` segments), each baked onto with `--rig` and recognised without a
map. The files keep their mesh and skin byte for byte, pass the glTF-Validator, and their
contacts (on the mesh: the lowest skinned vertices of each leg's last bone) stay planted in the
file as a viewer plays it, and in Blender."""

from __future__ import annotations

import json
import subprocess

import numpy as np
import pygltflib as gl
import pytest

from quadbake import api
from quadbake.export import gltf
from quadbake.rig import quat
from quadbake.rig.clip import on_frames
from quadbake.rig.kinematics import forward_kinematics
from quadbake.rig.skeleton import rest_model_transforms

from conftest import TOOLS, validate_gltf
from readers import glb_json
from test_blender import BLENDER_PYTHON, blender_import, to_blender

# (Rigify metarig, a gait of its species): the horse's trot and gallop, the dog's trot and
# gallop on the wolf, the cat's gallop on the cat.
CASES = [("horse", "trot"), ("horse", "gallop"), ("wolf", "trot"), ("wolf", "gallop"),
         ("cat", "gallop")]


@pytest.fixture(scope="module")
def rigs(tmp_path_factory):
    folder = tmp_path_factory.mktemp("rigify")
    made = {}
    for kind in ("horse", "wolf", "cat"):
        paths = folder / f"{kind}_metarig.glb", folder / f"{kind}_deform.glb"
        assert BLENDER_PYTHON.is_file(), "run `make test`: it installs bpy into .venv-blender"
        done = subprocess.run([str(BLENDER_PYTHON), str(TOOLS / "rigify_rig.py"), kind,
                               *map(str, paths)], capture_output=True, text=True, timeout=600)
        assert done.returncode == 0, done.stderr[-2000:]
        made[kind, "metarig"], made[kind, "deform"] = paths
    return made


def contacts_in_world(path, rig, name: str):
    """Each leg's contact (F, L, 3) m in the world as a viewer plays the file's animation
    `name`: its last joint's world transform (the armature's included) applied to the contact's
    offset in that joint's frame, as the rig map found it; and at rest (L, 3)."""
    file_rig, clips = gltf.read(path, measured=False)
    clip = on_frames(next(clip for clip in clips if clip.name == name))
    document = gl.GLTF2().load(str(path))
    parent_of = {child: i for i, node in enumerate(document.nodes) for child in node.children or []}
    skin_joints = document.skins[0].joints
    top = next(parent_of[j] for j in skin_joints if parent_of.get(j) not in skin_joints)
    scale, turn, move = 1.0, quat.IDENTITY, np.zeros(3)
    while top is not None:
        node = document.nodes[top]
        s = (node.scale or [1.0])[0]
        r = np.array(node.rotation or quat.IDENTITY)
        move = np.array(node.translation or [0.0, 0.0, 0.0]) + quat.rotate(r, s * move)
        turn, scale = quat.multiply(r, turn), scale * s
        top = parent_of.get(top)
    # The clip's frames, then the rig's rest pose (the ground its contacts stand on).
    positions, rotations = forward_kinematics(
        file_rig.parents, np.concatenate([clip.local_translations,
                                          file_rig.rest_translations[None]]),
        np.concatenate([clip.local_rotations, file_rig.rest_rotations[None]]))
    canonical = rig.canonical
    canonical_rest, _ = rest_model_transforms(canonical)
    rig_rest, rig_rotations = rest_model_transforms(rig)
    points = []
    for leg, canonical_leg in zip(rig.legs, canonical.legs):
        last = leg.joints[-1]
        offset = quat.rotate(quat.conjugate(rig_rotations[last]),
                             canonical_rest[canonical_leg.joint("hoof")] - rig_rest[last])
        joint = file_rig.index(rig.joint_names[last])
        local = positions[:, joint] + quat.rotate(rotations[:, joint],
                                                  offset / rig.rig_file.scale)
        points.append(scale * quat.rotate(turn, local) + move)
    points = np.stack(points, axis=1)
    return points[:-1], points[-1]


@pytest.mark.parametrize("which", ["metarig", "deform"])
@pytest.mark.parametrize("kind, gait", CASES)
def test_rigify_rigs_take_their_species_gaits_untouched_and_planted(rigs, tmp_path, cli_run,
                                                                     kind, gait, which):
    source = rigs[kind, which]
    out = tmp_path / f"{kind}_{which}_{gait}.glb"
    result = cli_run("--gait", gait, "--rig", source, "-o", out, "--report",
                     tmp_path / "report.json")
    assert result.exit_code == 0, result.stderr
    assert "warning" not in result.stderr, result.stderr
    # Blender's exporter leaves the skinned mesh under the armature, which the validator warns
    # of in the rig's own file: the bake adds nothing to what it says.
    before_report, after_report = validate_gltf(source, out)
    assert after_report["errors"] == 0
    assert set(after_report["messages"]) <= set(before_report["messages"]), after_report
    assert after_report["warnings"] == before_report["warnings"]
    before, after = glb_json(source), glb_json(out)
    for part in ("nodes", "meshes", "skins", "materials", "images", "textures"):
        assert before.get(part) == after.get(part), part
    old = gl.GLTF2().load(str(source)).binary_blob()
    assert gl.GLTF2().load(str(out)).binary_blob()[:len(old)] == old
    (report,) = json.loads((tmp_path / "report.json").read_text())["clips"]
    species = {"horse": "horse", "wolf": "dog", "cat": "cat"}[kind]
    preset = api.load_gait(gait, species)
    expected_order = api.bake(preset, skeleton=species).report["footfall_order"]
    assert report["footfall_order"] == expected_order
    own = api.bake(preset, skeleton=species).report  # the preset on its own skeleton
    for limbs in ("fore", "hind"):
        assert report["duty_factor"][limbs] == pytest.approx(own["duty_factor"][limbs],
                                                             abs=0.03)
    assert report["lateral_phase"] == pytest.approx(own["lateral_phase"], abs=0.03)
    assert report["froude"] == pytest.approx(own["froude"], rel=0.05)  # strides to its size
    rig = api.load_skeleton(source)
    # Each leg's last bone stays on the end of the bone above it, within 2 mm: a leg that
    # splays out of its sagittal plane (the wolf's fore legs, by 1.6 cm) is solved in it, its
    # joints' sideways offsets carried on the turning canonical joints (1.1 mm at most).
    file_rig, clips = gltf.read(out, measured=False)
    clip = next(clip for clip in clips if clip.name == gait)
    for leg in rig.legs:
        joint = file_rig.index(rig.joint_names[leg.joints[-1]])
        drift = np.abs(clip.local_translations[:, joint] - file_rig.rest_translations[joint])
        assert drift.max() * rig.rig_file.scale < 2e-3, (rig.joint_names[leg.joints[-1]],
                                                          drift.max())
    points, rest = contacts_in_world(out, rig, gait)
    ground = rest[:, 1].min()  # the rig stands on its lowest contact
    assert points[..., 1].min() > ground - 1e-3
    down = points[..., 1] < ground + 1e-3
    for leg in range(4):
        edges = np.flatnonzero(np.diff(np.concatenate([[0], down[:, leg], [0]]).astype(int)))
        for start, stop in zip(edges[::2], edges[1::2]):
            assert np.ptp(points[start:stop, leg][:, [0, 2]], axis=0).max() < 1e-3


def test_blender_plays_the_rigify_horse_with_its_contacts_where_quadbake_puts_them(rigs,
                                                                                tmp_path):
    """Imported back into Blender, the deform rig's last leg bones stand where quadbake's
    forward kinematics of the file puts them, within 1 mm (the contacts ride on them)."""
    source = rigs["horse", "deform"]
    rig = api.load_skeleton(source)
    out = tmp_path / "horse_trot.glb"
    api.bake("trot", skeleton=rig, fps=30).save(out)
    file_rig, clips = gltf.read(out, measured=False)
    clip = on_frames(next(clip for clip in clips if clip.name == "trot"))
    frames = [0, 7, 13]
    seen = blender_import(out, 30, frames)
    positions, _ = forward_kinematics(file_rig.parents, clip.local_translations,
                                      clip.local_rotations)
    document = gl.GLTF2().load(str(out))
    armature = next(node for node in document.nodes if node.name == "rig")
    turn = np.array(armature.rotation or quat.IDENTITY)
    scale = (armature.scale or [1.0])[0]
    world = scale * quat.rotate(turn, positions) + np.array(armature.translation or [0, 0, 0])
    for frame in frames:
        for name in ("DEF-f_hoof.L", "DEF-r_hoof.R", "DEF-spine.001"):
            ours = to_blender(world[frame, file_rig.index(name)])
            theirs = np.array(seen["heads"][str(frame)][name])
            assert np.abs(ours - theirs).max() < 1e-3, (frame, name, ours, theirs)


@pytest.mark.parametrize("steering", [{"turn": -40.0}, {"slope": 8.0}])
def test_the_rigify_horse_turns_and_climbs_with_its_contacts_planted(rigs, tmp_path, steering):
    """Turning (the rig's own roots, every leg one, turning about +Y) and climbing, the
    deform rig's contacts stay planted as a viewer plays the file, none below the ground."""
    source = rigs["horse", "deform"]
    rig = api.load_skeleton(source)
    out = tmp_path / "horse_trot.glb"
    api.bake("trot", skeleton=rig, cycles=2, **steering).save(out)
    assert validate_gltf(out)[0]["errors"] == 0
    points, _ = contacts_in_world(out, rig, "trot")
    # The ground: a plane rising `rise` a metre along +Z (the way's heading). Each leg's
    # lowest reading of it must be the same plane, within 1 mm: every hoof stands on it.
    rise = np.tan(np.radians(steering.get("slope", 0.0)))
    above = points[..., 1] - rise * points[..., 2]
    assert np.ptp(above.min(axis=0)) < 1e-3, above.min(axis=0)
    heights = above - above.min()
    down = heights < 1e-3
    for leg in range(4):
        assert down[:, leg].any()
        edges = np.flatnonzero(np.diff(np.concatenate([[0], down[:, leg], [0]]).astype(int)))
        for start, stop in zip(edges[::2], edges[1::2]):
            assert np.ptp(points[start:stop, leg][:, [0, 2]], axis=0).max() < 1e-3
