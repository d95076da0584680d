"""The motion on the user's own character (`--rig FILE.glb`, inputs/rig_file.py): a skinned glTF
file read in, the clip baked onto its joints and the file written back with everything it had.

The rigs here are quadbake's own horse file made strange as files from elsewhere are: its joints
renamed (a rig map names them), exported in centimetres under an armature scaled by 0.01, and
turned to face -Z, or standing off the origin, each with rest rotations on every joint (Blender's
bones point along +Y)."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pygltflib as gl
import pytest
import yaml

from quadbake import api, export
from quadbake.formats import gltf
from quadbake.inputs.skeleton_file import fit
from quadbake.rig import quat
from quadbake.rig.clip import on_frames
from quadbake.rig.kinematics import forward_kinematics

from conftest import ROOT, horse, validate_gltf
from readers import glb_json, gltf_document, gltf_skinned, placed, usd_joint_paths, usd_skinned_points

TURN = quat.from_euler_xyz(np.radians([20.0, 35.0, -50.0]))  # each joint's own axes, turned


def strange(tmp_path, name: str, rename: bool = False, scale: float = 1.0,
            facing_back: bool = False, move=(0.0, 0.0, 0.0), node_scale: float | None = None):
    """quadbake's horse file (its proxy mesh and skin, no animation) rewritten: every joint's axes turned by TURN (its offsets
    and its children's rewritten so every joint stands where it did), joints renamed `bone_*`,
    translations in 1/scale units under an armature node scaled by `scale`, turned to face -Z;
    the inverse bind matrices remade for it, so its mesh binds as before. `node_scale`: the
    armature node's scale where it is not `scale` (1: centimetres with no scale node, the
    mesh then binding 100 times smaller than the skeleton)."""
    node_scale = scale if node_scale is None else node_scale
    source = tmp_path / "plain.glb"
    export.write(source, horse(), [])  # a rig with its mesh and skin, and no animation
    document = gl.GLTF2().load(str(source))
    blob = bytearray(document.binary_blob())
    skin = document.skins[0]
    joints = list(skin.joints)
    armature = next(i for i, node in enumerate(document.nodes)
                    if node.children and node.children[0] == joints[0])
    rig = horse()
    positions, _ = forward_kinematics(rig.parents, rig.rest_translations[None],
                                      rig.rest_rotations[None])
    positions = positions[0]
    for joint, node_index in enumerate(joints):
        node = document.nodes[node_index]
        parent = rig.parents[joint]
        above = positions[parent] if parent >= 0 else np.zeros(3)
        parent_turn = TURN if parent >= 0 else quat.IDENTITY
        offset = quat.rotate(quat.conjugate(parent_turn), positions[joint] - above) / scale
        node.translation = [float(v) for v in offset]
        node.rotation = [float(v) for v in (TURN if parent < 0 else quat.IDENTITY)]
        if rename:
            node.name = f"bone_{node.name}"
    turn = quat.about_y(np.pi) if facing_back else quat.IDENTITY
    document.nodes[armature].scale = [node_scale] * 3
    document.nodes[armature].rotation = [float(v) for v in turn]
    document.nodes[armature].translation = [float(v) for v in move]
    # The joints' world rest transforms, and their inverses as the new bind matrices.
    world_rotation = quat.multiply(turn, TURN)
    matrices = []
    for joint in range(len(joints)):
        rotation = quat.to_matrix(world_rotation) * node_scale
        matrix = np.eye(4)
        matrix[:3, :3] = rotation
        matrix[:3, 3] = quat.rotate(turn, positions[joint]) * (node_scale / scale) + np.array(move)
        matrices.append(np.linalg.inv(matrix).T.reshape(16))
    accessor = document.accessors[skin.inverseBindMatrices]
    view = document.bufferViews[accessor.bufferView]
    start = (view.byteOffset or 0) + (accessor.byteOffset or 0)
    blob[start:start + 64 * len(joints)] = np.array(matrices, dtype="<f4").tobytes()
    document.set_binary_blob(bytes(blob))
    path = tmp_path / f"{name}.glb"
    document.save_binary(str(path))
    return path


def rig_map(tmp_path, prefix: str = "bone_", contact: str = "mesh"):
    template = horse()

    def named(joints) -> str:
        return "[" + ", ".join(prefix + template.joint_names[j] for j in joints) + "]"
    lines = [f"pelvis: {prefix}pelvis", f"spine: {named(template.spine)}",
             f"neck: {named(template.neck)}", f"head: {prefix}head",
             f"tail: {named(template.tail)}", "legs:"]
    lines += [f"  {leg.name}: {named(leg.joints)}" for leg in template.legs]
    lines.append(f"contact: {contact}")
    path = tmp_path / "map.yaml"
    path.write_text("\n".join(lines) + "\n")
    return path


def world_joints(path, name: str = "trot"):
    """The animation's joint world positions (F, J, 3) m as a viewer plays it (the armature's
    transform included), at its whole frames, and the joints' names."""
    rig, clips = gltf.read(path, measured=False)
    clip = on_frames(next(clip for clip in clips if clip.name == name))
    document = gl.GLTF2().load(str(path))
    armature = next(node for node in document.nodes
                    if node.children and document.nodes[node.children[0]].name == rig.joint_names[0])
    scale = (armature.scale or [1.0])[0]
    turn = np.array(armature.rotation or quat.IDENTITY)
    local, _ = forward_kinematics(rig.parents, clip.local_translations, clip.local_rotations)
    return (scale * quat.rotate(turn, local) + np.array(armature.translation or [0.0] * 3),
            rig.joint_names)


def lowered_as_rig(source, map_path=None):
    """The plain horse's trot, its trunk as low as baking it on the rig `source` carries it:
    the bake the rig's joints must follow."""
    preset = api.load_gait("trot")
    drop = preset.trunk_height - fit(preset, api.load_skeleton(source, map_path)).trunk_height
    assert drop >= 0.0
    return api.bake(replace(preset, trunk_height=preset.trunk_height - drop))


MOVE = (1.0, 0.5, 2.0)  # an armature standing off the origin, its ground at y 0.5


@pytest.mark.tools  # the npm tools of tests/tools
@pytest.mark.parametrize("case", ["renamed", "centimetres", "facing_back", "moved"])
def test_a_strange_rig_gets_the_trot_its_mesh_and_skin_untouched(tmp_path, cli_run, case):
    rename = case == "renamed"
    scale = 0.01 if case == "centimetres" else 1.0
    move = MOVE if case == "moved" else (0.0, 0.0, 0.0)
    source = strange(tmp_path, case, rename=rename, scale=scale,
                     facing_back=case == "facing_back", move=move)
    out = tmp_path / f"{case}_trot.glb"
    arguments = ["--gait", "trot", "--rig", source, "-o", out]
    if rename:
        arguments += ["--rig-map", rig_map(tmp_path, contact="[0, 0, 0]")]
    result = cli_run(*arguments)
    assert result.exit_code == 0, result.stderr
    (report,) = validate_gltf(out)
    assert (report["errors"], report["warnings"], report["infos"], report["hints"]) == \
        (0, 0, 0, 0), report
    before, after = glb_json(source), glb_json(out)
    for part in ("nodes", "meshes", "skins", "materials", "scenes"):
        assert before.get(part) == after.get(part), part
    old = gl.GLTF2().load(str(source)).binary_blob()
    # Its mesh's and skin's bytes as they were.
    assert gl.GLTF2().load(str(out)).binary_blob()[:len(old)] == old
    # The joints move as the plain bake's, turned and placed as the rig stands (its trunk as
    # low as the rig carries it: a user's rig reaches its stances by rig/reach.py's rule).
    positions, names = world_joints(out)
    plain = lowered_as_rig(source, rig_map(tmp_path, contact="[0, 0, 0]") if rename else None)
    expected, _ = forward_kinematics(horse().parents, on_frames(plain.clip).local_translations,
                                     on_frames(plain.clip).local_rotations)
    if case == "facing_back":
        expected = quat.rotate(quat.about_y(np.pi), expected)
    expected = expected + np.array(move)
    prefix = "bone_" if rename else ""
    order = [names.index(prefix + name) for name in horse().joint_names]
    assert np.abs(positions[:, order] - expected).max() < 2e-4
    hooves = positions[:, [names.index(prefix + horse().joint_names[j])
                           for j in horse().hoof_joints]]
    hooves = hooves - np.array(move)  # on the rig's own ground
    down = hooves[..., 1] < 1e-3
    for leg in range(4):
        runs = np.flatnonzero(np.diff(np.concatenate([[0], down[:, leg], [0]]).astype(int)))
        for start, stop in zip(runs[::2], runs[1::2]):
            spread = np.ptp(hooves[start:stop, leg][:, [0, 2]], axis=0).max()
            assert spread < 1e-3, (case, leg, spread)
    assert hooves[..., 1].min() > -1e-3


@pytest.mark.parametrize("case", ["centimetres", "facing_back", "moved"])
def test_a_strange_rigs_usd_skins_its_mesh_as_its_gltf_does(tmp_path, cli_run, case):
    """The rig's USD: its mesh, skinned by UsdSkel at every frame, stands where glTF's skinning
    of the same bake (written back into the rig's glb) puts it, in quadbake's frame, within
    0.1 mm: the bind pose read from its inverse bind matrices (here in centimetres, under a
    turned or moved armature, every joint's axes turned) and its joints remapped; and every
    joint stands as the plain horse's bake does, on the ground, facing +Z."""
    scale = 0.01 if case == "centimetres" else 1.0
    source = strange(tmp_path, case, scale=scale, facing_back=case == "facing_back",
                     move=MOVE if case == "moved" else (0.0, 0.0, 0.0))
    out, glb = tmp_path / f"{case}_trot.usda", tmp_path / f"{case}_trot.glb"
    for path in (out, glb):
        result = cli_run("--gait", "trot", "--rig", source, "-o", path)
        assert result.exit_code == 0, result.stderr
    rig = api.load_skeleton(source)
    world, armature = gltf_skinned(source, glb, "trot", 30)
    (skinned,) = usd_skinned_points(out).values()
    assert skinned.shape == world.shape
    assert np.abs(skinned - placed(world, armature, rig)).max() < 1e-4
    names, positions = usd_joint_paths(out)
    plain = lowered_as_rig(source)
    expected, _ = forward_kinematics(horse().parents, on_frames(plain.clip).local_translations,
                                     on_frames(plain.clip).local_rotations)
    order = [names.index(name) for name in horse().joint_names]
    assert np.abs(positions[:, order] - expected).max() < 2e-4


def test_a_rig_whose_mesh_usd_cannot_hold_is_one_line_and_no_file(tmp_path, cli_run):
    source = strange(tmp_path, "lines")
    document = gl.GLTF2().load(str(source))
    document.meshes[0].primitives[0].mode = 1  # lines
    document.save_binary(str(source))
    out = tmp_path / "out.usdc"
    result = cli_run("--gait", "trot", "--rig", source, "-o", out)
    assert result.exit_code == 2
    assert result.stderr.strip().splitlines() == [
        f"quadbake: error: {source}: mesh 'horse_proxy' draws other primitives than triangles "
        "(mode 1); expected triangles (mode 4)"]
    assert not out.exists()
    assert cli_run("--gait", "trot", "--rig", source, "-o", tmp_path / "out.bvh").exit_code == 0


def test_a_rig_map_finds_the_contacts_on_the_mesh(tmp_path):
    """contact: mesh puts each leg's contact at the front of the lowest skinned vertices of its
    last bone: the proxy hoof's sole lies flat on the ground and ends at the toe, the hoof
    joint, so the contact is the toe: standing flat, the joint is on the ground, and breaking
    over about it, it stays there (a contact found at the heel would swing it below)."""
    source = strange(tmp_path, "renamed", rename=True)
    rig = api.load_skeleton(source, rig_map(tmp_path))
    result = api.bake("trot", skeleton=rig, fps=30)
    assert result.warnings() == []
    hoof = rig.index("bone_front_hoof_l")
    positions, _ = forward_kinematics(rig.parents, result.clip.local_translations,
                                      result.clip.local_rotations)
    height = positions[:, hoof, 1]
    flat = np.abs(height) < 1e-3  # standing flat on the sole
    assert flat.sum() > 5
    assert height.min() > -1e-3


def test_a_rig_map_that_cannot_be_read_says_which_part_is_wrong(tmp_path, cli_run):
    """(A rig that cannot be mapped at all: tests/unit/test_rig_map.py.)"""
    source = strange(tmp_path, "renamed", rename=True)
    broken = rig_map(tmp_path)
    broken.write_text(broken.read_text().replace("head: bone_head", "head: bone_haed"))
    result = cli_run("--gait", "trot", "--rig", source, "--rig-map", broken,
                     "-o", tmp_path / "out.glb")
    assert result.exit_code == 2 and "did you mean 'bone_head'" in result.stderr
    assert f"{broken}:4: head" in result.stderr
    assert not (tmp_path / "out.glb").exists()
    good = rig_map(tmp_path).read_text()
    lines = good.splitlines()
    left = next(line for line in lines if line.startswith("  front_left:"))
    right = next(line for line in lines if line.startswith("  front_right:"))
    for text, words in ((good.replace(right, left.replace("front_left", "front_right")),
                         "is legs.front_left's too"),
                        (good.replace(left, "  front_left: [" + ", ".join(reversed(
                            left.split("[")[1].rstrip("]").split(", "))) + "]"),
                         "is above")):
        broken.write_text(text)
        result = cli_run("--gait", "trot", "--rig", source, "--rig-map", broken,
                         "-o", tmp_path / "out.glb")
        assert result.exit_code == 2 and words in result.stderr, result.stderr
        assert len(result.stderr.strip().splitlines()) == 1


@pytest.mark.parametrize("case", ["template", "renamed"])
def test_the_printed_rig_map_is_the_one_quadbake_reads_the_rig_by(tmp_path, cli_run, case):
    """A rig named as quadbake's template, or renamed (found by rig_map.py): its printed map,
    every line commented with why, loads back and bakes the same file byte for byte."""
    source = (strange(tmp_path, "centimetres", scale=0.01) if case == "template"
              else strange(tmp_path, "renamed", rename=True))
    printed = cli_run("--rig", source, "--print-rig-map")
    assert printed.exit_code == 0, printed.stderr
    prefix = "" if case == "template" else "bone_"
    assert f"pelvis: {prefix}pelvis " in printed.stdout and "species: horse " in printed.stdout
    assert all("#" in line for line in printed.stdout.splitlines()), printed.stdout
    reason = ("name: the joints of quadbake's horse template" if case == "template"
              else "name: bone_hind_femur_l is a left femur")
    assert f"  hind_left: [{prefix}hind_femur_l, {prefix}hind_tibia_l, " in printed.stdout
    assert reason in printed.stdout
    written = tmp_path / "map.yaml"
    written.write_text(printed.stdout)
    outputs = []
    for extra in ([], ["--rig-map", written]):
        out = tmp_path / f"out{len(outputs)}.glb"
        assert cli_run("--gait", "walk", "--rig", source, *extra, "-o", out).exit_code == 0
        outputs.append(out.read_bytes())
    assert outputs[0] == outputs[1]


def half_horse(tmp_path):
    """quadbake's horse file (its proxy mesh and skin, no animation) at half its size: the
    node above its joints scaled by 0.5, as an exporter scales a rig (a 0.66 m hip)."""
    source = tmp_path / "plain.glb"
    export.write(source, horse(), [])
    document = gl.GLTF2().load(str(source))
    top = document.skins[0].joints[0]
    armature = next(i for i, node in enumerate(document.nodes) if top in (node.children or []))
    document.nodes[armature].scale = [0.5] * 3
    path = tmp_path / "half.glb"
    document.save_binary(str(path))
    return path


@pytest.mark.parametrize("pinned", [False, True])
def test_a_pinned_gait_keeps_its_speed_and_stride_frequency_on_a_rig_of_half_the_size(
        tmp_path, pinned):
    """The walk on a horse of half the size: carried by dynamic similarity, it walks
    sqrt(0.5) as fast at 1 / sqrt(0.5) the strides a second; with `scale_to_size: false` at
    the spec's own speed and stride frequency. Both read from the file: one stride's duration
    (its last key time) and the travel of the rig's top joint, in the armature's metres (half
    the file's units)."""
    text = (ROOT / "gaits" / "walk.yaml").read_text()
    written = yaml.safe_load(text)
    spec = tmp_path / "walk.yaml"
    spec.write_text(text + ("scale_to_size: false\n" if pinned else ""))
    out = tmp_path / "out.glb"
    api.bake(str(spec), skeleton=str(half_horse(tmp_path)), fps=30).save(out)
    document, accessor = gltf_document(out)
    (animation,) = [a for a in document.animations if a.name == "walk"]
    top = document.nodes.index(next(n for n in document.nodes if n.name == "root"))
    (channel,) = [c for c in animation.channels
                  if c.target.node == top and c.target.path == "translation"]
    times = accessor(animation.samplers[channel.sampler].input)
    travel = np.ptp(accessor(animation.samplers[channel.sampler].output)[:, 2]) * 0.5
    frequency, speed = 1.0 / float(times[-1]), travel / float(times[-1])
    similar = 1.0 if pinned else np.sqrt(0.5)  # speed with sqrt(hip height), frequency 1 / it
    # A looping clip's stride is a whole number of frames (docs/gaits.md): the nearest to the asked.
    asked = written["stride_frequency_hz"] / similar
    assert frequency == pytest.approx(30 / round(30 / asked), rel=1e-6)
    assert speed == pytest.approx(written["speed_m_s"] * similar, rel=1e-4)


def test_a_speed_on_a_rig_is_bounded_by_its_size(tmp_path, cli_run):
    """A horse of half the size (a 0.66 m hip) gallops up to 17 * sqrt(0.5) = 12.0 m/s, the
    bundled horse's top speed at the same Froude number: 13 m/s is one line naming that bound
    and the hip height, exit 2; 11 m/s bakes."""
    rig = half_horse(tmp_path)
    out = tmp_path / "out.glb"
    result = cli_run("--gait", "gallop", "--rig", rig, "--speed", "13", "-o", out)
    assert result.exit_code == 2 and len(result.stderr.splitlines()) == 1, result.stderr
    assert "13 m/s is out of range; expected 0.212 to 12 m/s at a 0.66 m hip height" \
        in result.stderr, result.stderr
    assert not out.exists()
    result = cli_run("--gait", "gallop", "--rig", rig, "--speed", "11", "-o", out)
    assert result.exit_code == 0, result.stderr


def test_a_rotation_matrix_gives_back_its_quaternion():
    """Nodes given as matrices are read, and written back as TRS, through quat.from_matrix:
    every rotation, half turns included."""
    rng = np.random.default_rng(7)
    turns = quat.normalize(rng.normal(size=(200, 4)))
    turns = np.concatenate([turns, quat.about_x(np.array([np.pi])), quat.about_y(
        np.array([np.pi])), quat.about_z(np.array([np.pi]))])
    for turn in turns:
        back = quat.from_matrix(quat.to_matrix(turn))
        assert min(np.abs(back - turn).max(), np.abs(back + turn).max()) < 1e-9


def test_quadbakes_own_species_files_are_read_as_their_species(tmp_path, cli_run):
    """The digitigrade templates share their joints' names: the file's skin names which."""
    for species in ("dog", "lion"):
        rig = tmp_path / f"{species}.glb"
        export.write(rig, api.load_skeleton(species), [])
        printed = cli_run("--rig", rig, "--print-rig-map")
        assert f"species: {species}" in printed.stdout, printed.stdout
    baked = api.bake("trot", skeleton=tmp_path / "dog.glb", fps=30)
    assert baked.report["stride_frequency_hz"] == pytest.approx(
        api.bake("trot", skeleton="dog", fps=30).report["stride_frequency_hz"])


def test_a_rig_map_without_a_rig_is_an_error_and_loop_names_keep_the_checks(tmp_path):
    with pytest.raises(api.QuadbakeError, match="maps a rig's joints"):
        api.bake("trot", rig_map=tmp_path / "map.yaml")
    # Named for Godot, a clip is still checked against its gait's published figures (a trot at
    # 9 m/s: its duty factors below the published).
    plain = api.bake("trot", speed=9).warnings()
    named = api.bake("trot", speed=9, godot_loop_names=True).warnings()
    assert any("duty factor" in line for line in plain)
    assert [line.split(": ", 1)[1] for line in named] == \
        [line.split(": ", 1)[1] for line in plain]
    assert api.bake("stand").clip.metadata["footfalls"]["front_left"] == [[0.0, 4.0]]


def test_a_batch_reads_its_rig_once_and_a_rewritten_rig_again(tmp_path, monkeypatch):
    """The batch's parent asks for the rig's species and each job for the rig: one read (on
    one process) serves them all, until the file changes."""
    from quadbake.inputs import rig_file
    source = strange(tmp_path, "plain")
    reads = []
    load = rig_file.load
    monkeypatch.setattr(rig_file, "load", lambda *args: reads.append(args) or load(*args))
    api.bake_batch(["walk", "trot", "gallop"], f"{tmp_path / 'out'}/", skeleton=source, jobs=1)
    assert sorted(p.name for p in (tmp_path / "out").iterdir()) == [
        "gallop.glb", "trot.glb", "walk.glb"]
    assert len(reads) == 1
    strange(tmp_path, "plain", scale=0.01)  # the same file, rewritten
    rig = api.load_skeleton(source)
    assert len(reads) == 2 and rig.rig_file.scale == pytest.approx(0.01)
