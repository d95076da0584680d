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
import pytest
from pxr import Usd, UsdGeom, UsdShade, UsdSkel, UsdValidation

from quadbake import api
from quadbake.formats import gltf
from quadbake.rig import quat
from quadbake.rig.clip import on_frames
from quadbake.rig.kinematics import forward_kinematics
from quadbake.rig.skeleton import rest_model_transforms

from conftest import TOOLS, validate_gltf
from readers import (glb_json, gltf_document, gltf_skinned, load_gltf, placed,
                     played_from_file, read_bvh, trs_matrix)
from served import BLENDER_PYTHON
from test_blender import blender_import, to_blender

# (Rigify metarig, a gait of its species): the horse's walk, trot and gallop; the dog's on the
# wolf and on the basic quadruped (its bones named as the wolf's, its fore digits longer); the
# cat's on the cat. Every one of them reaches each stance's ends (no warning).
CASES = [(kind, gait) for kind in ("horse", "wolf", "cat", "basic_quadruped")
         for gait in ("walk", "trot", "gallop")]
# The species whose presets each Rigify metarig takes.
SPECIES = {"horse": "horse", "wolf": "dog", "cat": "cat", "basic_quadruped": "dog"}


class RigifyRigs:
    """rigs[kind, "metarig" | "deform"]: the path of that rig, built with its pair by Blender
    the first time a test asks for either. Built on demand, not all at once: test_fbx.py uses
    only the horse, and the wolf and the cat take 7 s each to build."""

    def __init__(self, folder):
        self.folder = folder
        self.made = {}

    def __getitem__(self, key):
        kind = key[0]
        if key not in self.made:
            paths = self.folder / f"{kind}_metarig.glb", self.folder / f"{kind}_deform.glb"
            assert BLENDER_PYTHON.is_file(), "run `make test`: it installs bpy into .venv-blender"
            done = subprocess.run([str(BLENDER_PYTHON), str(TOOLS / "rigify_rig.py"), kind,
                                   *map(str, paths)], capture_output=True, text=True,
                                  timeout=600)
            assert done.returncode == 0, done.stderr[-2000:]
            self.made[kind, "metarig"], self.made[kind, "deform"] = paths
        return self.made[key]


@pytest.fixture(scope="module")
def rigs(tmp_path_factory):
    return RigifyRigs(tmp_path_factory.mktemp("rigify"))


def contacts_in_world(path, rig, name: str):
    """Each leg's contact (F, L, 3) m in the world as a viewer plays the file's animation
    `name`, and at rest (L, 3): where docs/rigs.md says it is, the front (within 2 mm, along the
    way the rig faces, pelvis to head) of the lowest (within 2 mm) of the mesh's vertices its
    last bone moves (weighted 0.5 or more), found in the file at rest and carried by that
    joint's world transform (the armature's included), read from the file alone."""
    file_rig, clips = gltf.read(path, measured=False)
    clip = on_frames(next(clip for clip in clips if clip.name == name))
    document, accessor = gltf_document(path)
    parent_of = {child: i for i, node in enumerate(document.nodes) for child in node.children or []}
    skin = document.skins[0]
    top = next(parent_of[j] for j in skin.joints if parent_of.get(j) not in skin.joints)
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

    def in_world(points):
        return scale * quat.rotate(turn, points) + move

    def joint(number: int) -> int:
        return file_rig.index(rig.joint_names[number])
    rest = in_world(positions[-1])
    facing = (rest[joint(rig.head)] - rest[joint(rig.pelvis)])[[0, 2]]
    facing /= np.linalg.norm(facing)
    # The mesh's vertices stand in its bind space, which skinning takes into each joint's frame
    # by that joint's inverse bind matrix; Blender binds at the rest pose, so that space is the
    # world at rest.
    (primitive,) = document.meshes[0].primitives
    vertices = accessor(primitive.attributes.POSITION).astype(float)
    slots = accessor(primitive.attributes.JOINTS_0).astype(int)
    weights = accessor(primitive.attributes.WEIGHTS_0).astype(float)
    inverse_binds = np.swapaxes(accessor(skin.inverseBindMatrices).reshape(-1, 4, 4), 1, 2)
    names = [document.nodes[node].name for node in skin.joints]
    points = []
    for leg in rig.legs:
        slot = names.index(rig.joint_names[leg.joints[-1]])
        moved = vertices[np.where(slots == slot, weights, 0.0).sum(axis=1) >= 0.5]
        low = moved[moved[:, 1] <= moved[:, 1].min() + 0.002]
        ahead = low[:, [0, 2]] @ facing
        sole = low[ahead >= ahead.max() - 0.002].mean(axis=0)
        offset = (inverse_binds[slot] @ np.append(sole, 1.0))[:3]  # in the joint's frame
        last = joint(leg.joints[-1])
        points.append(in_world(positions[:, last] + quat.rotate(rotations[:, last], offset)))
    points = np.stack(points, axis=1)
    return points[:-1], points[-1]


def assert_planted(heights: np.ndarray, across: np.ndarray, ground: float) -> None:
    """Contacts at heights (F, L) m, moving across the ground (F, L, 2), never below the ground
    by over 1 mm, and planted: every leg touches down on it (within 1 mm), the soles that stand
    higher at rest than the lowest (by 1.6-3 mm on Rigify's rigs) too, and in each run of frames
    a contact stays within 1 mm of the ground, it moves less than 1 mm across it."""
    assert heights.min() > ground - 1e-3
    down = heights < ground + 1e-3
    assert down.any(axis=0).all(), heights.min(axis=0) - ground
    for leg in range(heights.shape[1]):
        edges = np.flatnonzero(np.diff(np.concatenate([[0], down[:, leg], [0]]).astype(int)))
        for start, stop in zip(edges[::2], edges[1::2]):
            assert np.ptp(across[start:stop, leg], axis=0).max() < 1e-3, (leg, start, stop)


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
    old = load_gltf(source).binary_blob()
    assert load_gltf(out).binary_blob()[:len(old)] == old
    (report,) = json.loads((tmp_path / "report.json").read_text())["clips"]
    species = SPECIES[kind]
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
    # Each leg's last bone stays on the end of the bone above it, within 2.5 mm: a leg that
    # splays out of its sagittal plane (the wolf's fore legs, by 1.6 cm) is solved in it, its
    # joints' sideways offsets carried on the turning canonical joints (2.1 mm at most, in the
    # wolf's walk, its trunk 9.7 cm lower than the dog's walk carried to its size).
    file_rig, clips = gltf.read(out, measured=False)
    clip = next(clip for clip in clips if clip.name == gait)
    for leg in rig.legs:
        joint = file_rig.index(rig.joint_names[leg.joints[-1]])
        drift = np.abs(clip.local_translations[:, joint] - file_rig.rest_translations[joint])
        assert drift.max() * rig.rig_file.scale < 2.5e-3, (rig.joint_names[leg.joints[-1]],
                                                          drift.max())
    points, rest = contacts_in_world(out, rig, gait)
    assert_planted(points[..., 1], points[..., [0, 2]], rest[:, 1].min())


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
    document = load_gltf(out)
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


# USD of a rig, one format each: the horse's trot, the dog's trot on the wolf, the cat's gallop.
USD_CASES = [("horse", "trot", "usdc"), ("wolf", "trot", "usda"), ("cat", "gallop", "usdz")]


@pytest.mark.parametrize("which", ["metarig", "deform"])
@pytest.mark.parametrize("kind, gait, suffix", USD_CASES)
def test_usd_of_a_rigify_rig_holds_its_skinned_mesh_and_blender_plays_it_planted(
        rigs, tmp_path, cli_run, kind, gait, suffix, which):
    """`--rig R.glb -o out.usd*`: every OpenUSD validator passes; the stage holds the rig's
    joints by their names under quadbake's root, its mesh (vertices, triangles, UVs, two
    influences where the box meets the bone above) and its material's colour; Blender's USD
    importer deforms every vertex where glTF's skinning of the same bake puts it, within 1 mm,
    and the contacts (the front of each last bone's sole) stay planted and above the ground."""
    source = rigs[kind, which]
    out, glb = tmp_path / f"{kind}_{which}_{gait}.{suffix}", tmp_path / "same.glb"
    for path in (out, glb):
        result = cli_run("--gait", gait, "--rig", source, "-o", path)
        assert result.exit_code == 0, result.stderr
        assert "warning" not in result.stderr, result.stderr
    validators = UsdValidation.ValidationRegistry().GetOrLoadAllValidators()
    errors = UsdValidation.ValidationContext(validators).Validate(Usd.Stage.Open(str(out)))
    assert [error.GetMessage() for error in errors] == []

    stage = Usd.Stage.Open(str(out))
    document, accessor = gltf_document(source)
    skin_names = [document.nodes[joint].name for joint in document.skins[0].joints]
    (skeleton,) = [UsdSkel.Skeleton(p) for p in stage.Traverse() if p.IsA(UsdSkel.Skeleton)]
    names = list(skeleton.GetJointNamesAttr().Get())
    assert names[0] == "quadbake_root" and sorted(names[1:]) == sorted(skin_names)
    (mesh,) = [UsdGeom.Mesh(p) for p in stage.Traverse() if p.IsA(UsdGeom.Mesh)]
    (primitive,) = document.meshes[0].primitives
    vertices = document.accessors[primitive.attributes.POSITION].count
    assert len(mesh.GetPointsAttr().Get()) == vertices
    assert len(mesh.GetFaceVertexIndicesAttr().Get()) == document.accessors[
        primitive.indices].count
    st = UsdGeom.PrimvarsAPI(mesh).GetPrimvar("st")
    uvs = accessor(primitive.attributes.TEXCOORD_0)
    assert np.allclose(np.array(st.Get()), uvs * [1, -1] + [0, 1])  # glTF's v runs down
    binding = UsdSkel.BindingAPI(mesh)
    weights = np.array(binding.GetJointWeightsPrimvar().Get()).reshape(vertices, -1)
    assert ((weights > 0).sum(axis=1) == 2).sum() > vertices // 4  # the blended corners
    material, _ = UsdShade.MaterialBindingAPI(mesh.GetPrim()).ComputeBoundMaterial()
    shader = material.ComputeSurfaceSource()[0]
    color = document.materials[0].pbrMetallicRoughness.baseColorFactor
    assert np.allclose(shader.GetInput("diffuseColor").Get(), color[:3])

    rig = api.load_skeleton(source)
    clip = on_frames(api.bake(gait, skeleton=rig).clip)
    frames = list(range(clip.frame_count))
    seen = blender_import(out, clip.fps, frames, meshes=True)
    assert sorted(seen["bones"]) == sorted(usd_names(skeleton))
    ((name, built),) = seen["meshes"].items()
    assert built["uv_layers"] and np.allclose(built["base_colors"][0], color, atol=1e-6)
    theirs = np.array([seen["vertices"][str(frame)][name] for frame in frames])
    expected = to_blender(placed(*gltf_skinned(source, glb, gait, clip.fps), rig))
    assert expected.shape == theirs.shape
    assert np.abs(theirs - expected).max() < 1e-3

    # The contacts, as docs/rigs.md says where they are: the front of the lowest vertices each
    # leg's last bone moves (weighted 0.5 or more), in Blender's Z-up world.
    indices = np.array(binding.GetJointIndicesPrimvar().Get()).reshape(vertices, -1)
    rest = np.array(mesh.GetPointsAttr().Get())
    contacts, picked = [], []
    for leg in rig.legs:
        joint = names.index(rig.joint_names[leg.joints[-1]])
        moved = np.flatnonzero(np.where(indices == joint, weights, 0.0).sum(axis=1) >= 0.5)
        low = moved[rest[moved, 1] <= rest[moved, 1].min() + 0.002]
        front = low[rest[low, 2] >= rest[low, 2].max() - 0.002]
        contacts.append(theirs[:, front].mean(axis=1))
        picked.append(front)
    contacts = np.stack(contacts, axis=1)  # (F, L, 3)
    ground = min(float(rest[front, 1].mean()) for front in picked)  # the lowest, at rest
    assert_planted(contacts[..., 2], contacts[..., :2], ground)


def usd_names(skeleton) -> list[str]:
    """The bone names Blender's USD importer gives: each joint path's last element."""
    return [str(path).rsplit("/", 1)[-1] for path in skeleton.GetJointsAttr().Get()]


@pytest.mark.parametrize("which", ["metarig", "deform"])
@pytest.mark.parametrize("kind, gait", [("horse", "trot"), ("wolf", "trot"), ("cat", "gallop")])
def test_bvh_of_a_rigify_rig_holds_its_skeleton_and_blender_plays_it_planted(
        rigs, tmp_path, cli_run, kind, gait, which):
    """`--rig R.glb -o out.bvh`: the rig's joints by their names and rest offsets under
    quadbake's root (BVH has one ROOT; a Rigify deform rig has a top joint per leg), each leg's
    last bone ending at its contact; imported by Blender's BVH importer, every bone and every
    contact stands at each frame where quadbake's forward kinematics puts it, within 1 mm, and
    the contacts stay planted and above the ground at the frames (BVH holds no more)."""
    source = rigs[kind, which]
    out = tmp_path / f"{kind}_{which}_{gait}.bvh"
    result = cli_run("--gait", gait, "--rig", source, "-o", out)
    assert result.exit_code == 0, result.stderr
    for line in result.stderr.splitlines():  # BVH's frames alone: its one warning, where due
        assert "warning" not in line or "between its frames" in line, line
    rig = api.load_skeleton(source)
    bvh = read_bvh(out)
    parent_of = {joint.name: bvh.joints[joint.parent].name if joint.parent >= 0 else None
                 for joint in bvh.joints}
    assert parent_of == {name: rig.joint_names[parent] if parent >= 0 else None
                         for name, parent in zip(rig.joint_names, rig.parents)}
    # No --fps: the BVH is baked at the lowest of 60, 120 and 240 fps that holds its hooves.
    fps = round(1.0 / bvh.frame_time)
    assert fps in (60, 120, 240) and f"at {fps} fps" in result.stderr
    clip = on_frames(api.bake(gait, skeleton=rig, fps=fps).clip)
    positions, rotations = forward_kinematics(rig.parents, clip.local_translations,
                                              clip.local_rotations)
    lasts = [leg.joints[-1] for leg in rig.legs]
    ours = positions[:, lasts] + quat.rotate(rotations[:, lasts], rig.tips[lasts])  # contacts
    frames = list(range(clip.frame_count))
    seen = blender_import(out, clip.fps, [frame + 1 for frame in frames], turns=True)
    assert sorted(seen["bones"]) == sorted(rig.joint_names)
    heads = np.array([[seen["heads"][str(frame + 1)][name] for name in rig.joint_names]
                      for frame in frames])
    assert np.abs(heads - to_blender(positions)).max() < 1e-3
    # A contact in Blender: its bone's head plus the contact's offset turned as the bone turned
    # from its rest, where BVH's joint frames all lie along the world's axes.
    theirs = np.array([[heads[frame, joint] + np.array(seen["turns"][str(frame + 1)][
        rig.joint_names[joint]]) @ to_blender(rig.tips[joint]) for joint in lasts]
        for frame in frames])
    assert np.abs(theirs - to_blender(ours)).max() < 1e-3
    assert_planted(theirs[..., 2], theirs[..., :2], 0.0)  # quadbake's ground: the lowest contact


def test_tolerance_on_a_rigify_rig_holds_its_joints_and_contacts(rigs, tmp_path, cli_run):
    """`--tolerance 1` on a rig: the file keeps a third of the keys or fewer, adds nothing to
    what the validator says of the rig, and played back as a LINEAR importer plays it (slerp
    for rotations) at every key of the full bake, every joint and every contact (11 cm below
    the hoof joints of Rigify's horse) stands within 1 mm of where the full bake puts it."""
    source = rigs["horse", "deform"]
    full, reduced = tmp_path / "full.glb", tmp_path / "reduced.glb"
    for path, extra in ((full, []), (reduced, ["--tolerance", "1"])):
        result = cli_run("--gait", "trot", "--fps", "60", "--cycles", "2", "--rig", source,
                         *extra, "-o", path)
        assert result.exit_code == 0, result.stderr
        assert "warning" not in result.stderr, result.stderr
    before_report, after_report = validate_gltf(source, reduced)
    assert after_report["errors"] == 0
    assert set(after_report["messages"]) <= set(before_report["messages"]), after_report
    document, accessor = gltf_document(full)
    animation = next(number for number, a in enumerate(document.animations) if a.name == "trot")
    times = accessor(document.animations[animation].samplers[0].input)
    rig = api.load_skeleton(source)
    skin = document.skins[0]
    parent_of = {child: i for i, node in enumerate(document.nodes) for child in node.children or []}
    slot_of = {node: slot for slot, node in enumerate(skin.joints)}
    tips = np.zeros((len(skin.joints), 3))  # the contacts, in the file's units and frames
    for leg in rig.legs:
        last = leg.joints[-1]
        tips[skin.joints.index(rig.rig_file.nodes[last])] = rig.tips[last] / rig.rig_file.scale

    def played(path):
        """Every joint's and contact's position (F, 2 S, 3) in the armature's frame."""
        translations, rotations, keys = played_from_file(path, times, animation)
        world = {}

        def place(slot):
            if slot not in world:
                parent = slot_of.get(parent_of.get(skin.joints[slot]))
                matrix = np.array([trs_matrix(t, r) for t, r in zip(translations[:, slot],
                                                                   rotations[:, slot])])
                world[slot] = matrix if parent is None else place(parent) @ matrix
            return world[slot]
        matrices = np.stack([place(slot) for slot in range(len(skin.joints))], axis=1)
        ends = np.einsum("fjab,jb->fja", matrices, np.c_[tips, np.ones(len(tips))])[..., :3]
        return np.concatenate([matrices[..., :3, 3], ends], axis=1), keys

    (got, kept), (want, every) = played(reduced), played(full)
    assert kept * 3 <= every
    error = np.linalg.norm(got - want, axis=-1).max() * rig.rig_file.scale
    assert error <= 1e-3 + 1e-5  # the bound, plus float32 storage
