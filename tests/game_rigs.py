"""The game-style quadruped rigs of issue 26 (tools/game_rig.py), each built by Blender's
Python once and kept in .pytest_cache/game_rigs/<the script's hash>/ (not committed), so a
changed script rebuilds them. What each rig is meant to be is stated here, from the design, so
tests can hold the files to it: the legs' joints root to tip, the hip joint's height and the
file's units."""

from __future__ import annotations

import hashlib
import os
import subprocess
from functools import cache
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
SCRIPT = ROOT / "tests" / "tools" / "game_rig.py"
BLENDER_PYTHON = ROOT / ".venv-blender" / "bin" / "python"
CACHE = ROOT / ".pytest_cache" / "game_rigs"

KINDS = ("fox", "biped", "unreal", "toy", "bear")

# Each leg's joints, root to tip (the last one carries the sole), by leg.
LEGS = {
    "fox": {
        "front_left": ("b_LeftUpperArm_09", "b_LeftForeArm_010", "b_LeftHand_011"),
        "front_right": ("b_RightUpperArm_06", "b_RightForeArm_07", "b_RightHand_08"),
        "hind_left": ("b_LeftLeg01_015", "b_LeftLeg02_016", "b_LeftFoot01_017",
                      "b_LeftFoot02_018"),
        "hind_right": ("b_RightLeg01_019", "b_RightLeg02_020", "b_RightFoot01_021",
                       "b_RightFoot02_022"),
    },
    "biped": {
        f"{end}_{side}": tuple(f"Bip01 {side[0].upper()} {part}" for part in parts)
        for end, parts in (("front", ("Clavicle", "UpperArm", "Forearm", "Hand", "Finger0",
                                      "Finger01")),
                           ("hind", ("Thigh", "Calf", "HorseLink", "Foot", "Toe0")))
        for side in ("left", "right")
    },
    "unreal": {
        f"{end}_{side}": tuple(f"{part}_{side[0]}" for part in parts)
        for end, parts in (("front", ("upperarm", "lowerarm", "hand", "hand_ball")),
                           ("hind", ("thigh", "calf", "foot", "ball")))
        for side in ("left", "right")
    },
    "toy": {
        f"{end}_{side}": (f"leg_{part}.{side[0].upper()}", f"leg_{part}_lower.{side[0].upper()}")
        for end, part in (("front", "front"), ("hind", "back")) for side in ("left", "right")
    },
    "bear": {
        f"{end}_{side}": tuple(f"{side[0]}_{part}" for part in parts)
        for end, parts in (("front", ("UpperArm", "ForeArm", "Hand", "Fingers")),
                           ("hind", ("Thigh", "Shin", "Foot", "Toe")))
        for side in ("left", "right")
    },
}

# Each rig's map as a rig map file (`--rig-map`) would give it, as designed: what automatic
# mapping should find. Species: whose presets suit it (no plantigrade species is bundled: the
# bear is given the lion's, the nearest in size and build).
MAPS = {
    "fox": {"pelvis": "b_Hip_01", "spine": ["b_Spine01_02", "b_Spine02_03"],
            "neck": ["b_Neck_04"], "head": "b_Head_05",
            "tail": ["b_Tail01_012", "b_Tail02_013", "b_Tail03_014"], "species": "dog"},
    "biped": {"pelvis": "Bip01 Pelvis", "spine": ["Bip01 Spine", "Bip01 Spine1"],
              "neck": ["Bip01 Neck"], "head": "Bip01 Head",
              "tail": ["Bip01 Tail", "Bip01 Tail1", "Bip01 Tail2"], "species": "horse"},
    "unreal": {"pelvis": "pelvis", "spine": ["spine_01", "spine_02", "spine_03"],
               "neck": ["neck_01"], "head": "head", "tail": ["tail_01", "tail_02", "tail_03"],
               "species": "dog"},
    "toy": {"pelvis": "hips", "spine": ["chest"], "neck": ["neck"], "head": "head",
            "tail": ["tail"], "species": "dog"},
    "bear": {"pelvis": "Pelvis", "spine": ["Spine1", "Spine2", "Chest"], "neck": ["Neck"],
             "head": "Head", "tail": ["Tail"], "species": "lion"},
}
for _kind, _map in MAPS.items():
    _map["legs"] = {leg: list(joints) for leg, joints in LEGS[_kind].items()}

# m: the hind legs' first joint (the hip joint) above the soles at rest, as designed.
HIP_HEIGHT_M = {"fox": 0.38, "biped": 1.32, "unreal": 0.52, "toy": 0.30, "bear": 0.92}

# The file's world units a metre: the fox is written in centimetres with no scale node; the
# Biped horse in centimetres under a 0.01 scale on its armature node, so in metres in the world.
FILE_UNITS_PER_M = {"fox": 100.0, "biped": 1.0, "unreal": 1.0, "toy": 1.0, "bear": 1.0}

# Each rig's own clips; the fox's in-place walk keys 1 s a stride.
ANIMATIONS = {kind: ("Idle",) for kind in KINDS} | {"fox": ("Idle", "Walk_InPlace")}


@cache
def game_rig(kind: str) -> Path:
    """The glb of one rig (a kind of KINDS), built by Blender's Python if the cache lacks it."""
    assert kind in KINDS, kind
    digest = hashlib.sha256(SCRIPT.read_bytes()).hexdigest()[:16]
    path = CACHE / digest / f"{kind}.glb"
    if path.is_file():
        return path
    assert BLENDER_PYTHON.is_file(), "run `make test`: it installs bpy into .venv-blender"
    path.parent.mkdir(parents=True, exist_ok=True)
    # Written beside the cached name and renamed, so a run cut short leaves no half file.
    partial = path.with_name(f"{kind}.{os.getpid()}.partial.glb")
    done = subprocess.run([str(BLENDER_PYTHON), str(SCRIPT), kind, str(partial)],
                          capture_output=True, text=True, timeout=600)
    assert done.returncode == 0 and partial.is_file(), done.stderr[-2000:]
    os.replace(partial, path)
    return path
