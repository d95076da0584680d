"""FBX written through Blender's exporter (formats/fbx.py, bpy run from .venv-blender through
QUADBAKE_BPY_PYTHON, as a user without quadbake[fbx] in their own environment would), read
back by Blender's FBX importer and by assimp (Debian's assimp-utils): every joint where
quadbake's forward kinematics puts it, at the keys and between them; one take per clip, named
and sized as the clip; a --rig bake onto Rigify's horse likewise."""

from __future__ import annotations

import os
import re
import shutil
import subprocess

import numpy as np
import pytest

import quadbake
from quadbake.rig import kinematics, playback
from quadbake.rig.clip import on_frames

from conftest import ROOT, horse
from served import BLENDER_PYTHON, blender_probe
from test_blender import to_blender
from test_rigify import rigs  # noqa: F401 (the Rigify rigs, built once)

pytestmark = pytest.mark.tools

GAITS = ("trot", "gallop")


@pytest.fixture(scope="module", autouse=True)
def bpy_python():
    assert BLENDER_PYTHON.is_file(), "run `make test`: it installs bpy into .venv-blender"
    before = os.environ.get("QUADBAKE_BPY_PYTHON")
    os.environ["QUADBAKE_BPY_PYTHON"] = str(BLENDER_PYTHON)
    yield
    if before is None:
        del os.environ["QUADBAKE_BPY_PYTHON"]
    else:
        os.environ["QUADBAKE_BPY_PYTHON"] = before


@pytest.fixture(scope="module")
def two_takes(tmp_path_factory, bpy_python):
    """The trot and the gallop in one FBX, as `quadbake --gait trot --gait gallop -o x.fbx`
    writes them (no fps chosen: both at the rate the gallop needs)."""
    path = tmp_path_factory.mktemp("fbx") / "two.fbx"
    (outcome,) = quadbake.bake_batch(list(GAITS), str(path))
    assert not outcome.errors, outcome.errors
    rates = {fps for fps, _, _ in outcome.bvh_rates}
    assert len(rates) == 1
    return path, rates.pop()


def _joint_paths(seen: dict, names: list[str], frames: list[float]) -> np.ndarray:
    return np.array([[seen["heads"][str(frame)][name] for name in names] for frame in frames])


@pytest.mark.parametrize("gait", GAITS)
def test_blender_reads_each_take_back_at_and_between_its_keys(two_takes, gait):
    path, fps = two_takes
    clip = quadbake.bake(gait, fps=fps).clip  # what the batch baked for the FBX
    framed = on_frames(clip)
    frames = clip.frame_count
    keys = list(range(frames))
    between = [key + 0.5 for key in range(frames - 1)]
    seen = _probe(path, fps, keys + between, f"horse|{gait}")
    names = list(horse().joint_names)
    assert sorted(seen["bones"]) == sorted(names)  # no leaf bones
    takes = {action["name"]: action["frame_range"] for action in seen["actions"]}
    assert takes == {f"horse|{name}": [0.0, float(quadbake.bake(name, fps=fps).clip.frame_count
                                                   - 1)] for name in GAITS}
    assert seen["scene_fps"] == fps
    expected, _ = kinematics.forward_kinematics(horse().parents, framed.local_translations,
                                                framed.local_rotations)
    at_keys = _joint_paths(seen, names, keys)
    assert np.abs(at_keys - to_blender(expected)).max() < 1e-3
    times = np.array(between) / fps
    translations, rotations = playback.sample(clip.times, clip.local_translations,
                                              clip.local_rotations, times)
    played, _ = kinematics.forward_kinematics(horse().parents, translations, rotations)
    worst = np.abs(_joint_paths(seen, names, between) - to_blender(played)).max()
    print(gait, f"at {fps} fps: {worst * 1e3:.3f} mm between keys")
    assert worst < 1e-3


def _probe(path, fps, frames, action, turns: bool = False):
    """blender_import, playing the named action (`turns`: each bone's turn from its rest)."""
    return blender_probe(path, fps, frames, "--action", action, *(["--turns"] if turns else []),
                         timeout=300)


def test_assimp_lists_its_bones_and_takes(two_takes):
    path, _ = two_takes
    assimp = shutil.which("assimp")
    assert assimp, "assimp is missing: `make test` installs Debian's assimp-utils"
    done = subprocess.run([assimp, "info", str(path)], capture_output=True, text=True,
                          timeout=120)
    assert done.returncode == 0, done.stderr
    text = done.stdout
    assert re.search(r"^Animations:\s+2$", text, re.M)
    assert re.search(r"^Bones:\s+42$", text, re.M) and horse().joint_count == 42
    named = text.split("Named Animations:")[1].split("Node hierarchy:")[0]
    assert re.findall(r"'([^']+)'", named) == list(GAITS)
    hierarchy = text.split("Node hierarchy:")[1]
    nodes = set(re.findall(r"[\u2500-\u257f ]+([A-Za-z0-9_]+)", hierarchy))
    assert set(horse().joint_names) <= nodes


def test_a_rig_bake_to_fbx_plays_its_joints_where_quadbake_puts_them(rigs, tmp_path):
    """`--rig` onto Rigify's horse (its deform rig), written to FBX: Blender's FBX importer
    builds a bone per joint of the rig, one take named as the clip, and every bone stands at
    every frame where quadbake's forward kinematics of the same bake (in the rig's own glTF
    placement) puts it, within 1 mm."""
    import pygltflib as gl

    from quadbake import api
    from quadbake.formats import gltf
    from quadbake.rig import quat

    rig = api.load_skeleton(rigs["horse", "deform"])
    result = api.bake("trot", skeleton=rig, fps=120)
    glb, fbx = tmp_path / "horse_trot.glb", tmp_path / "horse_trot.fbx"
    result.save(glb)
    result.save(fbx)
    file_rig, clips = gltf.read(glb, measured=False)
    clip = on_frames(next(clip for clip in clips if clip.name == "trot"))
    positions, _ = kinematics.forward_kinematics(file_rig.parents, clip.local_translations,
                                                 clip.local_rotations)
    document = gl.GLTF2().load(str(glb))
    armature = next(node for node in document.nodes if node.name == "rig")
    turn = np.array(armature.rotation or quat.IDENTITY)
    scale = (armature.scale or [1.0])[0]
    world = scale * quat.rotate(turn, positions) + np.array(armature.translation or [0, 0, 0])
    frames = list(range(clip.frame_count))
    seen = _probe(fbx, 120, frames, "rig|trot")
    assert [action["name"] for action in seen["actions"]] == ["rig|trot"]
    assert seen["actions"][0]["frame_range"] == [0.0, float(clip.frame_count - 1)]
    bones = [name for name in file_rig.joint_names if name in seen["bones"]]
    assert len(bones) == len(seen["bones"]) >= 40
    theirs = _joint_paths(seen, bones, frames)
    ours = to_blender(world[:, [file_rig.index(name) for name in bones]])
    assert np.abs(theirs - ours).max() < 1e-3


def test_two_bakes_write_the_same_bytes(two_takes, tmp_path):
    path, _ = two_takes
    again = tmp_path / "again.fbx"
    (outcome,) = quadbake.bake_batch(list(GAITS), str(again))
    assert not outcome.errors
    assert again.read_bytes() == path.read_bytes()


LEGS = ("front_left", "front_right", "hind_left", "hind_right")


def _curves(path) -> dict:
    """{take: {model: {property: {"flags", "times", "values"}}}}: the animated user properties
    Blender's FBX parser reads from the file (tests/tools/fbx_curves.py)."""
    import json
    done = subprocess.run([str(BLENDER_PYTHON), str(ROOT / "tests" / "tools" / "fbx_curves.py"),
                           str(path)], capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr[-2000:]
    line = next(line for line in done.stdout.splitlines() if line.startswith("QUADBAKE_PROBE "))
    return json.loads(line.split(" ", 1)[1])


def _assert_contacts_follow_the_footfalls(curves: dict, clip, fps: int) -> dict[str, np.ndarray]:
    """Each leg's contact and height animated (user properties, flags A and U), keyed at every
    frame of the clip; the contact 1 inside each stance the clip's footfalls state and 0 away
    from them (a millisecond either side of their ends). Returns each leg's contact values."""
    assert sorted(curves) == sorted([f"contact_{leg}" for leg in LEGS]
                                    + [f"height_{leg}" for leg in LEGS])
    at = np.arange(clip.frame_count) / fps  # (F,) s
    contacts = {}
    for leg in LEGS:
        contact, height = curves[f"contact_{leg}"], curves[f"height_{leg}"]
        assert "A" in contact["flags"] and "U" in contact["flags"]
        assert np.allclose(contact["times"], at, atol=1e-9)
        assert np.allclose(height["times"], at, atol=1e-9)
        values = np.array(contact["values"])
        assert set(values.tolist()) == {0.0, 1.0}
        near = np.zeros(len(at), dtype=bool)  # within a millisecond of a stance
        for touchdown, liftoff in clip.metadata["footfalls"][leg]:
            inside = (at > touchdown + 1e-3) & (at < liftoff - 1e-3) if liftoff > touchdown \
                else (at > touchdown + 1e-3) | (at < liftoff - 1e-3)
            assert values[inside].min() == 1.0
            near |= (at > touchdown - 1e-3) & (at < liftoff + 1e-3) if liftoff > touchdown \
                else (at > touchdown - 1e-3) | (at < liftoff + 1e-3)
        assert (~near).any() and values[~near].max() == 0.0
        contacts[leg] = values
    return contacts


def test_each_take_animates_the_legs_contacts_and_heights_on_the_root(two_takes):
    """Read by Blender's FBX parser (tests/tools/fbx_curves.py): on the root bone's node, per
    take, an animatable user property per leg's contact and height, keyed at every frame: the
    contact 1 inside each stance the footfalls state and 0 outside, the height that of the
    leg's hoof by quadbake's forward kinematics (within 1 um), low while it is down."""
    path, fps = two_takes
    found = _curves(path)
    assert sorted(found) == sorted(GAITS)
    for gait in GAITS:
        (model, curves), = found[gait].items()
        assert model == "root"
        clip = on_frames(quadbake.bake(gait, fps=fps).clip)
        contacts = _assert_contacts_follow_the_footfalls(curves, clip, fps)
        positions, _ = kinematics.forward_kinematics(horse().parents, clip.local_translations,
                                                     clip.local_rotations)
        for leg, hoof in zip(LEGS, horse().hoof_joints):
            values, heights = contacts[leg], np.array(curves[f"height_{leg}"]["values"])
            assert np.abs(heights - positions[:, hoof, 1]).max() < 1e-6
            assert heights[values == 1.0].max() < 0.01 < heights[values == 0.0].max()


def test_a_rig_bake_to_fbx_animates_the_contacts_on_the_rigs_first_bone(rigs, tmp_path,
                                                                        cli_run):
    """`--gait trot --rig R.glb -o x.fbx` onto Rigify's horse (its deform rig, which has no
    root bone: every leg and the spine start at the armature), no --fps: Blender's FBX parser
    finds each leg's contact and height animated on one bone, the first bone Blender's FBX
    importer builds (the rig's top spine bone), keyed at every frame of the take. Each contact
    is 1 inside each stance the footfalls of the same bake state and 0 away from them. Each
    height is that of the leg's contact, the tail of its last bone, as Blender's importer
    poses the file: the same at every frame but for the one lift quadbake stood the rig on
    its ground with (7.6 mm here), within 0.1 mm, and within 2 mm of that ground while down."""
    from quadbake import api
    from quadbake.rig import quat
    from quadbake.rig.skeleton import rest_model_transforms
    source = rigs["horse", "deform"]
    out = tmp_path / "horse_trot.fbx"
    done = cli_run("--gait", "trot", "--rig", source, "-o", out)
    assert done.exit_code == 0, done.stderr
    found = _curves(out)
    assert list(found) == ["trot"]
    (model, curves), = found["trot"].items()
    times = np.array(curves["contact_front_left"]["times"])
    fps = round(1.0 / (times[1] - times[0]))
    assert fps in (60, 120, 240) and f"at {fps} fps" in done.stderr
    rig = api.load_skeleton(source)
    clip = on_frames(api.bake("trot", skeleton=rig, fps=fps).clip)
    frames = list(range(clip.frame_count))
    seen = _probe(out, fps, frames, "rig|trot", turns=True)
    assert model == seen["bones"][0] and model in rig.joint_names
    contacts = _assert_contacts_follow_the_footfalls(curves, clip, fps)
    _, rest_rotations = rest_model_transforms(rig)  # (J, 4): the placement turns none here
    lifts = []
    for leg, last in zip(LEGS, (chain.joints[-1] for chain in rig.legs)):
        name = rig.joint_names[last]
        # The contact in Blender: the bone's head plus the end of its bone at rest (world
        # space), turned as Blender turned the bone from its rest. (Blender's own tails are
        # not the rig's: its importer points and sizes bones by its own rules.)
        tip = to_blender(quat.rotate(rest_rotations[last], rig.tips[last]))  # (3,) m
        blender = np.array([(np.array(seen["heads"][str(frame)][name])
                             + np.array(seen["turns"][str(frame)][name]) @ tip)[2]
                            for frame in frames])  # (F,) m, Z up
        values, heights = contacts[leg], np.array(curves[f"height_{leg}"]["values"])
        lift = heights - blender  # (F,) m
        print(leg, name, f"lift {lift.mean() * 1e3:.2f} mm, within {np.ptp(lift) * 1e3:.4f}")
        assert np.ptp(lift) < 1e-4
        lifts.append(lift.mean())
        assert np.abs(heights[values == 1.0]).max() < 2e-3  # down: at the ground
        assert heights[values == 0.0].max() > 0.05  # up: lifted in swing
    assert np.ptp(lifts) < 1e-4
