"""The game-style quadruped rigs of issue 26 (tools/game_rig.py, built by game_rigs.game_rig):
each builds, passes the Khronos glTF-Validator, keeps its own clips, and, read by the tests' own
skinning (readers.skinned_vertices, checked here against Blender's importer), stands at rest on
four soles at one level with its hip joint at the height it was designed for, in its own units.
The fox's hand-keyed treadmill walk has its planted paws' slide measured."""

from __future__ import annotations

from functools import cache

import numpy as np
import pytest

from conftest import validate_gltf
from game_rigs import (ANIMATIONS, FILE_UNITS_PER_M, HIP_HEIGHT_M, KINDS, LEGS, MAPS,
                       game_rig)
from readers import (gltf_document, gltf_skinned, load_gltf, skinned_vertices, vertex_joints,
                     world_matrices)
from served import blender_probe

# The only thing the validator says of Blender's files: the skinned mesh's node is a child of
# the armature's (whose transform a skinned mesh ignores, as the readers do).
BLENDER_WARNING = "NODE_SKINNED_MESH_NON_ROOT"


@cache
def at_rest(kind: str):
    """The rig's node names, its skinned vertices (V, 3) and its joints' world positions (N, 3)
    at rest in file units, and each vertex's strongest joint (V,) node index."""
    path = game_rig(kind)
    names = [node.name for node in load_gltf(path).nodes]
    return (names, skinned_vertices(path, None, [0.0])[0],
            world_matrices(path, None, [0.0])[0][:, :3, 3], vertex_joints(path))


def node_index(kind: str, name: str) -> int:
    names = at_rest(kind)[0]
    assert names.count(name) == 1, (name, names.count(name))
    return names.index(name)


def soles(kind: str, leg_joints) -> tuple[np.ndarray, np.ndarray]:
    """(V,) masks of the vertices the leg's last joint moves most, and of those of them that
    are its sole at rest: within 1 mm of their lowest."""
    _, rest, _, owner = at_rest(kind)
    owned = owner == node_index(kind, leg_joints[-1])
    return owned, owned & (rest[:, 1] < rest[owned, 1].min() + 1e-3 * FILE_UNITS_PER_M[kind])


@pytest.mark.parametrize("kind", KINDS)
def test_each_rig_builds_with_its_legs_skin_and_own_clips(kind):
    path = game_rig(kind)
    document = load_gltf(path)
    (skin,) = document.skins
    names = {document.nodes[j].name: j for j in skin.joints}
    parent_of = {child: i for i, node in enumerate(document.nodes) for child in node.children or []}
    for leg, joints in LEGS[kind].items():
        chain = [names[name] for name in joints]  # KeyError: a leg joint missing from the skin
        for above, below in zip(chain, chain[1:]):
            assert parent_of[below] == above, (leg, document.nodes[below].name)
    # The trunk as its map names it: pelvis, spine, neck and head one chain, the tail from the
    # pelvis.
    trunk = [MAPS[kind]["pelvis"], *MAPS[kind]["spine"], *MAPS[kind]["neck"], MAPS[kind]["head"]]
    for chain in (trunk, [MAPS[kind]["pelvis"], *MAPS[kind]["tail"]]):
        for above, below in zip(chain, chain[1:]):
            assert parent_of[names[below]] == names[above], (above, below)
    assert [a.name for a in document.animations] == list(ANIMATIONS[kind])
    # Every vertex weighted to one bone or, where bones meet, two (the bear's hind soles to
    # five at the backs of its hind feet, in two influence sets); the weights sum to 1.
    _, accessor = gltf_document(path)
    weights = np.concatenate([
        np.concatenate([accessor(getattr(primitive.attributes, f"WEIGHTS_{n}"))
                        for n in range(4)
                        if getattr(primitive.attributes, f"WEIGHTS_{n}", None) is not None],
                       axis=1)
        for mesh in document.meshes for primitive in mesh.primitives])
    assert np.abs(weights.sum(axis=1) - 1).max() < 1e-6
    influences = (weights > 0).sum(axis=1)
    assert set(influences) == ({1, 2, 5} if kind == "bear" else {1, 2}), set(influences)
    print(kind, "joints", len(skin.joints), "vertices", len(weights))


def test_the_khronos_validator_finds_no_errors_in_any_rig():
    paths = [game_rig(kind) for kind in KINDS]
    for path, report in zip(paths, validate_gltf(*paths)):
        assert report["errors"] == 0, report
        assert all(message.startswith(BLENDER_WARNING) for message in report["messages"]), \
            report


@pytest.mark.parametrize("kind", KINDS)
def test_each_rig_stands_at_rest_on_four_level_soles_at_its_hip_height(kind):
    """Through every node's transform, at rest: the four soles' lowest vertices within 1 mm of
    one level, no vertex below it, the hip joint HIP_HEIGHT_M above it (within 1 mm, in the
    file's units), every leg in one sagittal plane (its joints within 1 mm of one x), the left
    legs at +x, the fore legs toward +z; and the vertices each leg joint moves most around its
    bone, as a skin whose weights were mixed up is not: within a third of the hip height of the
    bone to the next joint, the last joint's within a quarter of it in plan and not over a tenth
    of it higher."""
    unit = FILE_UNITS_PER_M[kind]
    _, rest, joints, owner = at_rest(kind)
    lows = {}
    for leg, names in LEGS[kind].items():
        owned, _ = soles(kind, names)
        lows[leg] = rest[owned, 1].min()
        chain = joints[[node_index(kind, name) for name in names]]
        assert np.ptp(chain[:, 0]) < 1e-3 * unit, (leg, chain[:, 0])
        assert (chain[0, 0] > 0) == leg.endswith("left"), leg
        for number, name in enumerate(names[:-1]):
            moved = rest[owner == node_index(kind, name)]
            head, tail = chain[number], chain[number + 1]
            u = np.clip((moved - head) @ (tail - head) / np.sum((tail - head) ** 2), 0, 1)
            away = np.linalg.norm(moved - (head + u[:, None] * (tail - head)), axis=1).max()
            assert away < HIP_HEIGHT_M[kind] * unit / 3, (name, away / unit)
        plan = np.linalg.norm(rest[owned][:, [0, 2]] - chain[-1, [0, 2]], axis=1).max()
        assert plan < HIP_HEIGHT_M[kind] * unit / 4, (leg, plan / unit)
        assert rest[owned, 1].max() < chain[-1, 1] + HIP_HEIGHT_M[kind] * unit / 10, leg
    ground = min(lows.values())
    assert max(lows.values()) - ground < 1e-3 * unit, lows
    assert rest[:, 1].min() > ground - 1e-3 * unit
    front = joints[node_index(kind, LEGS[kind]["front_left"][0]), 2]
    hind = joints[node_index(kind, LEGS[kind]["hind_left"][0]), 2]
    assert front > hind
    for side in ("left", "right"):
        hip = joints[node_index(kind, LEGS[kind][f"hind_{side}"][0]), 1] - ground
        assert abs(hip - HIP_HEIGHT_M[kind] * unit) < 1e-3 * unit, (side, hip / unit)
    print(kind, f"hip joint {hip / unit:.4f} m up; soles at {ground / unit:+.5f} m")


@pytest.mark.parametrize("kind", KINDS)
def test_each_rigs_idle_keeps_its_paws_where_they_stand(kind):
    """Through the Idle (the spine breathing, the fore legs riding on it), sampled at 48 Hz:
    every foot's lowest vertex within 1 mm of the ground at rest, and every flat sole's
    vertices within 1 mm in plan of their place at rest (the toy's round feet roll a little
    instead)."""
    path, unit = game_rig(kind), FILE_UNITS_PER_M[kind]
    posed = skinned_vertices(path, "Idle", np.arange(97) / 48) / unit  # (F, V, 3) m
    ground = at_rest(kind)[1][:, 1].min() / unit
    rest = at_rest(kind)[1] / unit
    for leg, joints in LEGS[kind].items():
        owned, sole = soles(kind, joints)
        lowest = posed[:, owned, 1].min(axis=1)
        assert np.abs(lowest - ground).max() < 1e-3, (leg, np.abs(lowest - ground).max())
        if kind != "toy":
            moved = np.linalg.norm(posed[:, sole][..., [0, 2]] - rest[sole][:, [0, 2]], axis=-1)
            assert moved.max() < 1e-3, (leg, moved.max())


def test_the_units_quirks_are_in_the_files():
    """The fox: no scale node, a root node turned -90 degrees about X, its legs' bones along
    their joints' local +X, 100 file units a metre; the Biped horse: a 0.01 scale on its
    armature node over centimetre values; the others in metres, Y-up, no scale."""
    for kind in KINDS:
        document = load_gltf(game_rig(kind))
        scales = {node.name: node.scale for node in document.nodes
                  if node.scale and not np.allclose(node.scale, 1.0, atol=1e-4)}
        roots = [document.nodes[i] for i in document.scenes[document.scene or 0].nodes]
        if kind == "biped":
            assert scales == {"Armature": pytest.approx([0.01] * 3)}, scales
        else:
            assert scales == {}, (kind, scales)
        if kind == "fox":
            (root,) = roots
            assert root.name == "RootNode"
            assert root.rotation == pytest.approx([-np.sqrt(0.5), 0, 0, np.sqrt(0.5)])
            names = {node.name: node for node in document.nodes}
            for leg in LEGS["fox"].values():
                for below in leg[1:]:
                    offset = np.array(names[below].translation)
                    assert np.abs(offset[1:]).max() < 1e-3 * np.abs(offset[0]), (below, offset)
                    assert offset[0] > 5.0  # cm: a bone's length in the file's units
        else:
            assert all(not root.rotation or np.allclose(root.rotation, [0, 0, 0, 1])
                       for root in roots), kind
    hip = world_matrices(game_rig("biped"), None, [0.0])[0]
    armature = node_index("biped", "Armature")
    thigh = node_index("biped", LEGS["biped"]["hind_left"][0])
    in_armature = np.linalg.inv(hip[armature]) @ hip[thigh]
    assert in_armature[1, 3] == pytest.approx(132.0, abs=0.1)  # cm, under the 0.01 scale


@pytest.mark.parametrize("kind, clip", [("fox", "Walk_InPlace"), ("bear", "Idle")])
def test_the_skinned_reader_agrees_with_blender_and_the_older_reader(kind, clip):
    """readers.skinned_vertices, at a key and between keys (24 a second), puts every vertex
    where Blender's importer deforms it, within 0.01 mm (the fox in centimetres, its root node
    turned; the bear's hind soles in two influence sets), and, on the fox (one influence set),
    at every key where the older readers.gltf_skinned does."""
    path, unit = game_rig(kind), FILE_UNITS_PER_M[kind]
    frames = [6, 12.5]
    seen = blender_probe(path, 24, frames, "--action", clip, timeout=300)
    (body,) = [shape for shape in seen["shapes"] if shape["armature"]]
    ours = skinned_vertices(path, clip, np.array(frames) / 24)
    for frame, mine in zip(frames, ours):
        x, y, z = np.array(body["posed"][str(frame)]).T
        theirs = np.stack([x, z, -y], axis=1)  # Blender's Z up -> glTF's Y up
        assert np.abs(mine - theirs).max() < 1e-5 * unit, frame
    if kind != "fox":
        return
    older, _ = gltf_skinned(path, path, "Walk_InPlace", 24)
    keys = skinned_vertices(path, "Walk_InPlace", np.arange(len(older)) / 24)
    assert np.abs(keys - older).max() < 1e-4  # cm (the older reader holds scales at rest)


def runs(mask: np.ndarray) -> list[np.ndarray]:
    """The frame numbers of each run of True in a looping mask (a run may wrap past the end)."""
    if mask.all():
        return [np.arange(len(mask))]
    first = int(np.flatnonzero(~mask)[0])
    rolled = np.concatenate([[0], np.roll(mask, -first).astype(int), [0]])
    edges = np.flatnonzero(np.diff(rolled))
    return [(np.arange(start, stop) + first) % len(mask)
            for start, stop in zip(edges[::2], edges[1::2])]


def test_the_fox_walk_in_place_is_a_treadmill_walk_whose_paws_slide():
    """Sampled at 240 Hz over its 1 s stride: the hip bobs but does not travel (within 1 mm in
    plan); each paw's toe (the front edge of its sole) is planted once a stride (within 5 mm of
    the ground: 1.3 % of the hip height) for 50 to 80 % of it, and the ground speed that best
    keeps the planted toes still is near the 0.30 m/s keyed. What remains is the clip's foot
    slide: each step's largest distance between two of the toe's places on that moving ground."""
    path, unit, rate = game_rig("fox"), FILE_UNITS_PER_M["fox"], 240
    times = np.arange(rate) / rate
    posed = skinned_vertices(path, "Walk_InPlace", times) / unit  # (F, V, 3) m
    rest = skinned_vertices(path, None, [0.0])[0] / unit
    hip = world_matrices(path, "Walk_InPlace", times)[:, node_index("fox", "b_Hip_01"), :3, 3]
    assert np.ptp(hip[:, [0, 2]] / unit, axis=0).max() < 1e-3
    steps = []
    for leg, joints in LEGS["fox"].items():
        _, sole = soles("fox", joints)
        toe = sole & (rest[:, 2] > rest[sole, 2].max() - 1e-3)
        height = posed[:, toe, 1].min(axis=1)
        (planted,) = runs(height < 0.005)  # one stance a stride
        assert 0.5 < len(planted) / rate < 0.8, (leg, len(planted) / rate)
        # Times carried on past the loop's end, so a stance that wraps is one run.
        elapsed = times[planted[0]] + np.arange(len(planted)) / rate
        steps.append((leg, elapsed, posed[planted][:, toe][..., [0, 2]].mean(axis=1)))
    # The animal walks toward +z on a ground standing still: a toe's place there is its place
    # on the treadmill plus speed x time; least squares over every planted frame.
    along = sum(((p[:, 1] - p[:, 1].mean()) * (t - t.mean())).sum() for _, t, p in steps)
    spread = sum(((t - t.mean()) ** 2).sum() for _, t, _ in steps)
    speed = -along / spread
    assert 0.25 < speed < 0.35, speed
    slides = {}
    for leg, elapsed, places in steps:
        grounded = places + np.outer(speed * elapsed, [0.0, 1.0])
        slides[leg] = np.linalg.norm(grounded[:, None] - grounded[None], axis=-1).max()
    print(f"fox Walk_InPlace: ground speed {speed:.3f} m/s; slide a step "
          + ", ".join(f"{leg} {1000 * slide:.1f} mm" for leg, slide in slides.items()))
    # A hand-keyed clip: its eased keys leave every planted toe sliding, by centimetres.
    assert all(0.005 < slide < 0.1 for slide in slides.values()), slides
