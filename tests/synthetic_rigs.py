"""Small game-style quadruped rigs written with pygltflib for the rig-mapping tests: joints only,
a box skinned to each (weight 1), named as one family of game rigs or not at all, in metres or
another unit, Y-up or Z-up under a turned armature node.

Their shape (metres, facing +Z, +Y up, left +X): a pelvis 0.5 m up, two spine joints to the
chest, a neck and a head with a jaw and two ears, a tail of three, fore legs from the chest (or
the neck, as 3ds Max's Biped hangs its clavicles) and hind legs from the pelvis, each leg's
joints spaced evenly down to 2 cm above the ground (its box reaching the ground), bent a little
at every other joint.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pygltflib as gl

BOX_M = 0.02  # each joint's box: this half size (m)

# Per family: each leg's names (fore from the clavicle, hind from the thigh: a leg of fewer
# than five takes them from the upper arm or thigh down), by side ("l" or "r").
FAMILIES = {
    "fox": (["Shoulder", "UpperArm", "ForeArm", "Hand", "Finger"],
            ["Leg01", "Leg02", "Foot01", "Foot02", "Toe"],
            lambda side, word: "b_" + {"l": "Left", "r": "Right"}[side] + word),
    "biped": (["Clavicle", "UpperArm", "Forearm", "Hand", "Finger0"],
              ["Thigh", "Calf", "HorseLink", "Foot", "Toe0"],
              lambda side, word: f"Bip01 {side.upper()} {word}"),
    "unreal": (["clavicle", "upperarm", "lowerarm", "hand", "finger"],
               ["thigh", "calf", "foot", "ball", "toe"],
               lambda side, word: f"{word}_{side}"),
    "blender": (["shoulder", "upper_arm", "forearm", "hand", "front_toe"],
                ["thigh", "shin", "foot", "toe", "toe_tip"],
                lambda side, word: f"{word}.{side.upper()}"),
    "prefix": (["Scapula", "Humerus", "Radius", "Wrist", "Finger"],
               ["Femur", "Tibia", "Ankle", "Foot", "Toe"],
               lambda side, word: f"{side.upper()}_{word}"),
}
BODIES = {
    "fox": ["b_Root", "b_Hip", "b_Spine01", "b_Spine02", "b_Neck", "b_Head", "b_Jaw",
            "b_LeftEar", "b_RightEar", "b_Tail01", "b_Tail02", "b_Tail03"],
    "biped": ["Bip01", "Bip01 Pelvis", "Bip01 Spine", "Bip01 Spine1", "Bip01 Neck", "Bip01 Head",
              "Bip01 Jaw", "Bip01 L Ear", "Bip01 R Ear", "Bip01 Tail", "Bip01 Tail1",
              "Bip01 Tail2"],
    "unreal": ["root", "pelvis", "spine_01", "spine_02", "neck_01", "head", "jaw", "ear_l",
               "ear_r", "tail_01", "tail_02", "tail_03"],
    "blender": ["root", "hips", "spine", "chest", "neck", "head", "jaw", "ear.L", "ear.R",
                "tail.001", "tail.002", "tail.003"],
    "prefix": ["Root", "Pelvis", "Spine1", "Spine2", "Neck", "Head", "Jaw", "L_Ear", "R_Ear",
               "Tail1", "Tail2", "Tail3"],
}


def quadruped(family: str | None = "fox", fore: int = 3, hind: int = 4,
              clavicles_on_neck: bool = False, legs=("fore_l", "fore_r", "hind_l", "hind_r"),
              tail: bool = True, rename: dict[int, str] | None = None):
    """The joints of a synthetic quadruped: a list of (name, parent name or None, position (3,)
    m). `family`: whose names (FAMILIES), None for `joint_NN` names. `fore`, `hind`: joints per
    leg (a fore leg of 5 starts at the clavicle). `legs`: the legs it has."""
    joints = []
    numbered = [0]

    def add(name, parent, position):
        if family == "fox":  # the Khronos fox's numbering: `_NN` after every name
            name = f"{name}_{numbered[0]:02d}"
        name = (rename or {}).get(numbered[0], name)
        numbered[0] += 1
        joints.append((name, parent, np.array(position, dtype=float)))
        return name
    body = BODIES.get(family) or [None] * 12
    body = [name or f"joint_{index}" for index, name in enumerate(body)]
    root = add(body[0], None, (0.0, 0.0, -0.1))
    pelvis = add(body[1], root, (0.0, 0.5, -0.35))
    spine = add(body[2], pelvis, (0.0, 0.52, -0.1))
    chest = add(body[3], spine, (0.0, 0.54, 0.15))
    neck = add(body[4], chest, (0.0, 0.62, 0.3))
    head = add(body[5], neck, (0.0, 0.72, 0.42))
    add(body[6], head, (0.0, 0.68, 0.5))
    add(body[7], head, (0.04, 0.8, 0.4))
    add(body[8], head, (-0.04, 0.8, 0.4))
    if tail:
        above = pelvis
        for index, position in enumerate([(0.0, 0.5, -0.5), (0.0, 0.47, -0.65),
                                          (0.0, 0.44, -0.8)]):
            above = add(body[9 + index], above, position)
    for leg in legs:
        part, side = leg.split("_")
        count = fore if part == "fore" else hind
        x = 0.08 if side == "l" else -0.08
        z = 0.18 if part == "fore" else -0.35
        top = 0.5 if part == "fore" else 0.46
        above = (neck if clavicles_on_neck else chest) if part == "fore" else pelvis
        for index, height in enumerate(np.linspace(top, BOX_M, count)):
            bend = 0.03 * (index % 2) * (1 if part == "fore" else -1)
            if family in FAMILIES:
                fores, hinds, spell = FAMILIES[family]
                words = fores[(0 if count >= 5 else 1):] if part == "fore" else hinds
                name = spell(side, words[index])
            else:
                name = f"joint_{len(joints)}"
            above = add(name, above, (x, height, z + bend))
    return joints


def write(path: Path, joints, unit_m: float = 1.0, node_scale: float = 1.0,
          z_up: bool = False, unskinned: tuple[str, ...] = ()) -> Path:
    """A .glb of `joints` (quadruped's list, metres): the lengths in units of `unit_m` metres
    under an armature node scaled by `node_scale` (the file then stands unit_m / node_scale
    times too large or small read in metres), Z-up under a -90 degree turn about X where
    `z_up`; a box skinned to each joint but those `unskinned`."""
    names = [name for name, _, _ in joints]
    world = np.array([position for _, _, position in joints]) / unit_m  # the file's scene units
    # The armature node's turn: -90 degrees about X takes Z-up to Y-up.
    turn = np.array([-np.sqrt(0.5), 0.0, 0.0, np.sqrt(0.5)]) if z_up else np.array([0, 0, 0, 1.0])
    rotation = _matrix(turn)
    armature = (rotation.T @ world.T).T / node_scale  # each joint in the armature's frame
    nodes = [gl.Node(name="Armature", rotation=[float(v) for v in turn],
                     scale=[node_scale] * 3, children=[])]
    for index, (name, parent, _) in enumerate(joints):
        above = armature[names.index(parent)] if parent is not None else np.zeros(3)
        nodes.append(gl.Node(name=name, translation=[float(v) for v in armature[index] - above]))
        if parent is None:
            nodes[0].children.append(index + 1)
        else:
            nodes[names.index(parent) + 1].children = (
                (nodes[names.index(parent) + 1].children or []) + [index + 1])
    # The boxes, in the scene's (bind) space: BOX_M about each joint.
    corners = np.array([[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)], float)
    faces = [(0, 1, 3), (0, 3, 2), (4, 6, 7), (4, 7, 5), (0, 4, 5), (0, 5, 1), (2, 3, 7),
             (2, 7, 6), (0, 2, 6), (0, 6, 4), (1, 5, 7), (1, 7, 3)]
    skinned = [index for index, name in enumerate(names) if name not in unskinned]
    positions = np.concatenate([world[index] + corners * BOX_M / unit_m for index in skinned])
    influences = np.repeat(np.array([[index, 0, 0, 0] for index in skinned], np.uint16), 8,
                           axis=0)
    weights = np.tile(np.array([1.0, 0.0, 0.0, 0.0], np.float32), (len(positions), 1))
    indices = np.concatenate([np.array(faces) + 8 * box for box in range(len(skinned))])
    binds = []
    for index in range(len(joints)):
        placed = np.eye(4)
        placed[:3, :3] = rotation * node_scale
        placed[:3, 3] = world[index]
        binds.append(np.linalg.inv(placed).T.reshape(16))  # column-major
    blocks = [positions.astype("<f4"), influences.astype("<u2"), weights.astype("<f4"),
              indices.astype("<u4").reshape(-1), np.array(binds, "<f4")]
    blob, views = b"", []
    for block in blocks:
        views.append(gl.BufferView(buffer=0, byteOffset=len(blob), byteLength=block.nbytes))
        blob += block.tobytes()
    lows, highs = positions.min(axis=0), positions.max(axis=0)
    accessors = [
        gl.Accessor(bufferView=0, componentType=gl.FLOAT, count=len(positions), type="VEC3",
                    min=[float(v) for v in lows], max=[float(v) for v in highs]),
        gl.Accessor(bufferView=1, componentType=gl.UNSIGNED_SHORT, count=len(positions),
                    type="VEC4"),
        gl.Accessor(bufferView=2, componentType=gl.FLOAT, count=len(positions), type="VEC4"),
        gl.Accessor(bufferView=3, componentType=gl.UNSIGNED_INT, count=len(indices) * 3,
                    type="SCALAR"),
        gl.Accessor(bufferView=4, componentType=gl.FLOAT, count=len(joints), type="MAT4"),
    ]
    mesh = gl.Mesh(name="body", primitives=[gl.Primitive(
        attributes=gl.Attributes(POSITION=0, JOINTS_0=1, WEIGHTS_0=2), indices=3)])
    nodes.append(gl.Node(name="body", mesh=0, skin=0))
    document = gl.GLTF2(
        asset=gl.Asset(version="2.0"), scene=0,
        scenes=[gl.Scene(nodes=[0, len(nodes) - 1])], nodes=nodes, meshes=[mesh],
        skins=[gl.Skin(name=path.stem, joints=list(range(1, len(joints) + 1)),
                       inverseBindMatrices=4)],
        accessors=accessors, bufferViews=views, buffers=[gl.Buffer(byteLength=len(blob))])
    document.set_binary_blob(blob)
    document.save_binary(str(path))
    return path


def _matrix(turn: np.ndarray) -> np.ndarray:
    x, y, z, w = turn
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                     [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                     [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])


def renamed(joints, names: dict[str, str]):
    """`joints` with some renamed (`names`: old to new), their children following."""
    return [(names.get(name, name), names.get(parent, parent), position)
            for name, parent, position in joints]
