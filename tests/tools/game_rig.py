"""Run by Blender's Python (.venv-blender): build one game-style quadruped rig of the kinds
users buy or download (issue 26), with a skinned mesh (a few tapered prisms per bone, the rings
where bones meet weighted to both, the soles flat boxes on the ground), one plain material and
its own clips keyed in bpy, and export it with Blender's glTF exporter.

    python game_rig.py KIND OUT.glb     (KIND: fox, biped, unreal, toy, bear)

Each rig stands on its four feet at rest, its soles' lowest vertices on the ground, its legs in
their sagittal planes, head toward +Z and tail toward -Z of the file's world (Blender's -Y
forward, left side +X). Every rig has an `Idle` (the spine breathing, 2 s, the legs keyed so
the paws stay where they stand); the fox also has a hand-keyed treadmill walk `Walk_InPlace`
(1 s a stride, 5-7 keys per leg bone, the hip bobbing but not travelling, interpolated by
Blender's Bezier curves between keys). The exporter samples every clip at 24 fps.

The quirks, one a rig:
- fox: centimetre values with no scale node (the file says it is about 40 m tall), a Z-up
  skeleton under a -90 degree X rotation on a root node `RootNode`, bones pointing along their
  local X. Blender's exporter cannot write that directly (its bones point along local Y and it
  converts to Y-up itself), so the fox is built in Blender at 100x, exported without the Y-up
  conversion, and the glb is then rewritten here with json, struct and numpy (pygltflib is not
  in Blender's Python): a root node added above the armature, and every joint's frame turned a
  quarter turn about its local Z (nodes, animation keys and inverse bind matrices together, so
  the mesh stays bound exactly as before).
- biped: 3ds Max Biped names, centimetre bone and vertex values under a 0.01 scale on the
  armature node.
- unreal: Unreal names with a `root` bone on the ground, metres, Y-up as Blender exports.
- toy: 2-bone legs ending in round feet, Blender's `.L`/`.R` names, metres.
- bear: plantigrade (the whole hind foot flat on the ground), `l_`/`r_` prefixes, metres; the
  backs of its hind feet, at the ankle, weighted to five bones, so its skin has a second
  influence set.
"""

import json
import math
import struct
import sys

import bpy  # first: Blender's own modules below come with it
import bmesh  # noqa: E402
import numpy as np  # noqa: E402
from mathutils import Quaternion, Vector  # noqa: E402

FPS = 24


# --- the rigs, in metres: points (x, f, z) with x the animal's left, f forward, z up ------------

def tube(start, end, size0, size1, blend=True):
    """A tapered octagonal prism from start to end, half sizes (across, up) at each end; with
    blend its start ring is weighted to the bone's parent too."""
    return ("tube", start, end, size0, size1, blend)


def sole(x, back, front, top_back, top_front, half_width, top, blend=True, spread=None):
    """A foot's box: its bottom face flat on the ground (z = 0) from f = back to front, its top
    face at height top from top_back to top_front; with blend the top is weighted to the
    parent too; spread: the weights {bone: weight} of the top's back edge (at the ankle) if not
    the top's."""
    return ("sole", x, back, front, top_back, top_front, half_width, top, blend, spread)


def ball(centre, radius):
    """A round foot: a low-poly sphere whose lowest vertex touches z = centre.z - radius."""
    return ("ball", centre, radius)


def offset(point, df=0.0, dz=0.0, dx=0.0):
    return (point[0] + dx, point[1] + df, point[2] + dz)


def bone(name, parent, head, tail, pieces=(), deform=True):
    return {"name": name, "parent": parent, "head": head, "tail": tail, "pieces": list(pieces),
            "deform": deform}


def body_tube(head, tail, half_width, half_height, drop, blend=True):
    """The trunk around a spine bone that runs along the back: centred `drop` m below it."""
    return tube(offset(head, dz=-drop), offset(tail, dz=-drop), (half_width, half_height),
                (half_width, half_height), blend)


def mirrored(side_names, make):
    """Both sides of a leg: make(name_of, sign) with sign +1 on the left (+x)."""
    bones = []
    for names, sign in ((side_names[0], 1.0), (side_names[1], -1.0)):
        bones += make(names, sign)
    return bones


def fox():
    """A red fox (Vulpes vulpes): hip joint 0.38 m up, shoulder joint 0.33 m, body 0.55 m."""
    hip, s1, s2, s3 = (0, -0.20, 0.40), (0, -0.10, 0.405), (0, 0.04, 0.40), (0, 0.17, 0.41)
    neck, head, nose = (0, 0.25, 0.47), (0, 0.32, 0.47), (0, 0.42, 0.44)
    bones = [
        bone("b_Hip_01", None, hip, s1, [body_tube(offset(hip, df=-0.04), s1, 0.055, 0.065,
                                                   0.03, blend=False)]),
        bone("b_Spine01_02", "b_Hip_01", s1, s2, [body_tube(s1, s2, 0.06, 0.07, 0.035)]),
        bone("b_Spine02_03", "b_Spine01_02", s2, s3,
             [body_tube(s2, offset(s3, df=0.02), 0.065, 0.08, 0.045)]),
        bone("b_Neck_04", "b_Spine02_03", s3, neck,
             [tube(offset(s3, dz=-0.03), neck, (0.045, 0.06), (0.04, 0.045))]),
        bone("b_Head_05", "b_Neck_04", neck, head, [
            tube(offset(neck, df=-0.01), offset(head, df=0.01), (0.05, 0.045), (0.045, 0.04)),
            tube(offset(head, dz=-0.01), nose, (0.03, 0.028), (0.01, 0.01), blend=False),
            tube((0.03, 0.27, 0.50), (0.045, 0.26, 0.58), (0.022, 0.008), (0.003, 0.003),
                 blend=False),
            tube((-0.03, 0.27, 0.50), (-0.045, 0.26, 0.58), (0.022, 0.008), (0.003, 0.003),
                 blend=False)]),
    ]
    right_arm = ("b_RightUpperArm_06", "b_RightForeArm_07", "b_RightHand_08")
    left_arm = ("b_LeftUpperArm_09", "b_LeftForeArm_010", "b_LeftHand_011")

    def fore(names, sign):
        x = 0.05 * sign
        shoulder, elbow, wrist, tip = (x, 0.15, 0.33), (x, 0.09, 0.20), (x, 0.14, 0.055), \
            (x, 0.185, 0.012)
        return [bone(names[0], "b_Spine02_03", shoulder, elbow,
                     [tube(offset(shoulder, dz=0.03), elbow, (0.03, 0.045), (0.022, 0.025))]),
                bone(names[1], names[0], elbow, wrist,
                     [tube(elbow, wrist, (0.02, 0.022), (0.015, 0.015))]),
                bone(names[2], names[1], wrist, tip,
                     [sole(x, 0.125, 0.20, 0.125, 0.155, 0.018, 0.06)])]
    bones += mirrored((left_arm, right_arm), fore)
    t1, t2, t3 = (0, -0.33, 0.36), (0, -0.44, 0.31), (0, -0.56, 0.27)
    bones += [bone("b_Tail01_012", "b_Hip_01", offset(hip, df=-0.02), t1,
                   [tube(offset(hip, df=-0.02), t1, (0.025, 0.025), (0.045, 0.045))]),
              bone("b_Tail02_013", "b_Tail01_012", t1, t2,
                   [tube(t1, t2, (0.045, 0.045), (0.05, 0.05))]),
              bone("b_Tail03_014", "b_Tail02_013", t2, t3,
                   [tube(t2, t3, (0.05, 0.05), (0.012, 0.012))])]
    left_leg = ("b_LeftLeg01_015", "b_LeftLeg02_016", "b_LeftFoot01_017", "b_LeftFoot02_018")
    right_leg = ("b_RightLeg01_019", "b_RightLeg02_020", "b_RightFoot01_021",
                 "b_RightFoot02_022")

    def hind(names, sign):
        x = 0.045 * sign
        hip_joint, stifle, hock, ball_, tip = (x, -0.20, 0.38), (x, -0.13, 0.25), \
            (x, -0.23, 0.115), (x, -0.205, 0.025), (x, -0.16, 0.01)
        return [bone(names[0], "b_Hip_01", hip_joint, stifle,
                     [tube(offset(hip_joint, dz=0.02), stifle, (0.035, 0.055), (0.025, 0.03))]),
                bone(names[1], names[0], stifle, hock,
                     [tube(stifle, hock, (0.022, 0.025), (0.015, 0.016))]),
                bone(names[2], names[1], hock, ball_,
                     [tube(hock, ball_, (0.014, 0.014), (0.013, 0.012))]),
                bone(names[3], names[2], ball_, tip,
                     [sole(x, -0.215, -0.15, -0.215, -0.185, 0.018, 0.032)])]
    bones += mirrored((left_leg, right_leg), hind)
    return bones


def biped():
    """A light horse with 3ds Max Biped's names: hip joint 1.32 m up, withers 1.48 m, as the
    bundled horse template (quadbake/skeletons/horse.yaml) places its joints."""
    pelvis, s1, s2, neck, poll, muzzle = (0, -0.56, 1.42), (0, -0.25, 1.43), (0, 0.15, 1.42), \
        (0, 0.50, 1.46), (0, 0.88, 1.86), (0, 1.20, 1.42)
    bones = [
        bone("Bip01", None, pelvis, offset(pelvis, df=0.15), deform=False),
        bone("Bip01 Pelvis", "Bip01", pelvis, s1,
             [body_tube(offset(pelvis, df=-0.16), s1, 0.25, 0.27, 0.14, blend=False)]),
        bone("Bip01 Spine", "Bip01 Pelvis", s1, s2, [body_tube(s1, s2, 0.26, 0.30, 0.17)]),
        bone("Bip01 Spine1", "Bip01 Spine", s2, neck,
             [body_tube(s2, offset(neck, df=0.08), 0.24, 0.32, 0.2)]),
        bone("Bip01 Neck", "Bip01 Spine1", neck, poll,
             [tube(offset(neck, dz=-0.1), poll, (0.09, 0.22), (0.06, 0.11))]),
        bone("Bip01 Head", "Bip01 Neck", poll, muzzle, [
            tube(offset(poll, df=-0.03), muzzle, (0.1, 0.12), (0.06, 0.07)),
            tube((0.05, 0.86, 1.92), (0.06, 0.84, 2.04), (0.03, 0.015), (0.005, 0.005),
                 blend=False),
            tube((-0.05, 0.86, 1.92), (-0.06, 0.84, 2.04), (0.03, 0.015), (0.005, 0.005),
                 blend=False)]),
    ]
    t0, t1, t2 = (0, -0.78, 1.36), (0, -0.86, 1.05), (0, -0.88, 0.70)
    bones += [bone("Bip01 Tail", "Bip01 Pelvis", (0, -0.70, 1.42), t0,
                   [tube((0, -0.70, 1.42), t0, (0.05, 0.05), (0.06, 0.06))]),
              bone("Bip01 Tail1", "Bip01 Tail", t0, t1, [tube(t0, t1, (0.06, 0.06),
                                                              (0.08, 0.06))]),
              bone("Bip01 Tail2", "Bip01 Tail1", t1, t2, [tube(t1, t2, (0.08, 0.06),
                                                               (0.04, 0.03))])]

    def fore(side, sign):
        x, name = 0.19 * sign, lambda part: f"Bip01 {side} {part}"
        top, shoulder, elbow, knee, fetlock, coronet, toe = (x, 0.36, 1.48), \
            (x, 0.60, 1.10), (x, 0.40, 0.88), (x, 0.38, 0.48), (x, 0.38, 0.17), \
            (x, 0.44, 0.08), (x, 0.50, 0.015)
        return [bone(name("Clavicle"), "Bip01 Spine1", top, shoulder,
                     [tube(offset(top, dz=-0.08), shoulder, (0.07, 0.14), (0.085, 0.12))]),
                bone(name("UpperArm"), name("Clavicle"), shoulder, elbow,
                     [tube(shoulder, offset(elbow, df=-0.04), (0.08, 0.1), (0.07, 0.09))]),
                bone(name("Forearm"), name("UpperArm"), elbow, knee,
                     [tube(elbow, knee, (0.065, 0.08), (0.04, 0.045))]),
                bone(name("Hand"), name("Forearm"), knee, fetlock,
                     [tube(knee, fetlock, (0.035, 0.04), (0.035, 0.04))]),
                bone(name("Finger0"), name("Hand"), fetlock, coronet,
                     [tube(fetlock, coronet, (0.035, 0.04), (0.032, 0.035))]),
                bone(name("Finger01"), name("Finger0"), coronet, toe,
                     [sole(x, 0.36, 0.51, 0.38, 0.45, 0.055, 0.085)])]

    def hind(side, sign):
        x, name = 0.2 * sign, lambda part: f"Bip01 {side} {part}"
        hip, stifle, hock, fetlock, coronet, toe = (x, -0.64, 1.32), (x, -0.47, 1.01), \
            (x, -0.775, 0.567), (x, -0.714, 0.171), (x, -0.665, 0.08), (x, -0.60, 0.015)
        return [bone(name("Thigh"), "Bip01 Pelvis", hip, stifle,
                     [tube(offset(hip, dz=0.05), stifle, (0.11, 0.16), (0.08, 0.1))]),
                bone(name("Calf"), name("Thigh"), stifle, hock,
                     [tube(stifle, hock, (0.07, 0.08), (0.04, 0.05))]),
                bone(name("HorseLink"), name("Calf"), hock, fetlock,
                     [tube(hock, fetlock, (0.035, 0.045), (0.035, 0.04))]),
                bone(name("Foot"), name("HorseLink"), fetlock, coronet,
                     [tube(fetlock, coronet, (0.035, 0.04), (0.032, 0.035))]),
                bone(name("Toe0"), name("Foot"), coronet, toe,
                     [sole(x, -0.735, -0.59, -0.715, -0.64, 0.055, 0.085)])]
    bones += mirrored(("L", "R"), fore) + mirrored(("L", "R"), hind)
    return bones


def unreal():
    """A Labrador-sized dog with Unreal's names: hip joint 0.52 m up, withers 0.58 m."""
    pelvis, s1, s2, s3, chest = (0, -0.30, 0.56), (0, -0.18, 0.57), (0, -0.03, 0.57), \
        (0, 0.12, 0.57), (0, 0.25, 0.58)
    neck, head, nose = (0, 0.36, 0.70), (0, 0.45, 0.71), (0, 0.58, 0.66)
    bones = [
        bone("root", None, (0, 0, 0), (0, 0.15, 0), deform=False),
        bone("pelvis", "root", pelvis, s1,
             [body_tube(offset(pelvis, df=-0.05), s1, 0.08, 0.09, 0.05, blend=False)]),
        bone("spine_01", "pelvis", s1, s2, [body_tube(s1, s2, 0.085, 0.1, 0.06)]),
        bone("spine_02", "spine_01", s2, s3, [body_tube(s2, s3, 0.09, 0.11, 0.07)]),
        bone("spine_03", "spine_02", s3, chest,
             [body_tube(s3, offset(chest, df=0.03), 0.09, 0.12, 0.08)]),
        bone("neck_01", "spine_03", chest, neck,
             [tube(offset(chest, dz=-0.04), neck, (0.06, 0.08), (0.05, 0.06))]),
        bone("head", "neck_01", neck, head, [
            tube(offset(neck, df=-0.02), offset(head, df=0.01), (0.065, 0.065), (0.06, 0.06)),
            tube(offset(head, dz=-0.015), nose, (0.04, 0.04), (0.025, 0.022), blend=False),
            tube((0.05, 0.38, 0.74), (0.075, 0.40, 0.66), (0.025, 0.008), (0.02, 0.005),
                 blend=False),
            tube((-0.05, 0.38, 0.74), (-0.075, 0.40, 0.66), (0.025, 0.008), (0.02, 0.005),
                 blend=False)]),
    ]
    t1, t2, t3 = (0, -0.45, 0.55), (0, -0.58, 0.50), (0, -0.70, 0.43)
    bones += [bone("tail_01", "pelvis", (0, -0.33, 0.56), t1,
                   [tube((0, -0.33, 0.56), t1, (0.025, 0.025), (0.02, 0.02))]),
              bone("tail_02", "tail_01", t1, t2, [tube(t1, t2, (0.02, 0.02), (0.016, 0.016))]),
              bone("tail_03", "tail_02", t2, t3, [tube(t2, t3, (0.016, 0.016),
                                                      (0.008, 0.008))])]

    def fore(side, sign):
        x = 0.075 * sign
        shoulder, elbow, wrist, knuckle, tip = (x, 0.24, 0.46), (x, 0.19, 0.29), \
            (x, 0.21, 0.08), (x, 0.235, 0.028), (x, 0.285, 0.012)
        return [bone(f"upperarm_{side}", "spine_03", shoulder, elbow,
                     [tube(offset(shoulder, dz=0.04), elbow, (0.04, 0.07), (0.03, 0.035))]),
                bone(f"lowerarm_{side}", f"upperarm_{side}", elbow, wrist,
                     [tube(elbow, wrist, (0.028, 0.03), (0.018, 0.02))]),
                bone(f"hand_{side}", f"lowerarm_{side}", wrist, knuckle,
                     [tube(wrist, knuckle, (0.018, 0.018), (0.016, 0.013))]),
                bone(f"hand_ball_{side}", f"hand_{side}", knuckle, tip,
                     [sole(x, 0.215, 0.298, 0.22, 0.26, 0.025, 0.035)])]

    def hind(side, sign):
        x = 0.065 * sign
        hip, stifle, hock, ball_, tip = (x, -0.29, 0.52), (x, -0.20, 0.34), \
            (x, -0.33, 0.15), (x, -0.30, 0.03), (x, -0.25, 0.012)
        return [bone(f"thigh_{side}", "pelvis", hip, stifle,
                     [tube(offset(hip, dz=0.03), stifle, (0.05, 0.08), (0.035, 0.04))]),
                bone(f"calf_{side}", f"thigh_{side}", stifle, hock,
                     [tube(stifle, hock, (0.03, 0.035), (0.018, 0.02))]),
                bone(f"foot_{side}", f"calf_{side}", hock, ball_,
                     [tube(hock, ball_, (0.018, 0.018), (0.016, 0.014))]),
                bone(f"ball_{side}", f"foot_{side}", ball_, tip,
                     [sole(x, -0.315, -0.238, -0.31, -0.28, 0.024, 0.035)])]
    bones += mirrored(("l", "r"), fore) + mirrored(("l", "r"), hind)
    return bones


def toy():
    """A stylised toy animal: 2-bone legs on round feet, hip joint 0.30 m up, a big head."""
    hips, chest, neck, head, top = (0, -0.12, 0.34), (0, 0.0, 0.35), (0, 0.12, 0.36), \
        (0, 0.17, 0.45), (0, 0.20, 0.58)
    bones = [
        bone("hips", None, hips, chest,
             [tube(offset(hips, df=-0.06), chest, (0.1, 0.09), (0.11, 0.1), blend=False)]),
        bone("chest", "hips", chest, neck,
             [tube(chest, offset(neck, df=0.05), (0.11, 0.1), (0.1, 0.095))]),
        bone("neck", "chest", neck, head, [tube(neck, head, (0.06, 0.06), (0.06, 0.06))]),
        bone("head", "neck", head, top, [
            tube((0, 0.17, 0.50), (0, 0.30, 0.50), (0.11, 0.1), (0.1, 0.09)),
            tube((0, 0.29, 0.47), (0, 0.36, 0.46), (0.05, 0.04), (0.04, 0.035), blend=False),
            tube((0.07, 0.20, 0.58), (0.09, 0.19, 0.68), (0.035, 0.012), (0.02, 0.008),
                 blend=False),
            tube((-0.07, 0.20, 0.58), (-0.09, 0.19, 0.68), (0.035, 0.012), (0.02, 0.008),
                 blend=False)]),
        bone("tail", "hips", (0, -0.17, 0.36), (0, -0.27, 0.46),
             [tube((0, -0.17, 0.36), (0, -0.27, 0.46), (0.03, 0.03), (0.015, 0.015))]),
    ]

    def legs(side, sign):
        x, out = 0.07 * sign, []
        for end, parent, f in (("front", "chest", 0.11), ("back", "hips", -0.10)):
            upper, knee, foot = (x, f, 0.30), (x, f + 0.015, 0.165), (x, f, 0.045)
            out += [bone(f"leg_{end}.{side}", parent, upper, knee,
                         [tube(offset(upper, dz=0.03), knee, (0.045, 0.05), (0.038, 0.04))]),
                    bone(f"leg_{end}_lower.{side}", f"leg_{end}.{side}", knee, foot,
                         [tube(knee, foot, (0.038, 0.04), (0.035, 0.035)), ball(foot, 0.045)])]
        return out
    return bones + mirrored(("L", "R"), legs)


def bear():
    """A brown bear (Ursus arctos), plantigrade: hip joint 0.92 m up, the hind foot's whole sole
    (0.38 m, heel to toe) on the ground."""
    pelvis, s1, s2, chest, neck, head, nose = (0, -0.50, 0.98), (0, -0.30, 1.0), \
        (0, -0.05, 1.02), (0, 0.20, 1.05), (0, 0.42, 1.04), (0, 0.64, 1.02), (0, 0.88, 0.94)
    bones = [
        bone("Pelvis", None, pelvis, s1,
             [body_tube(offset(pelvis, df=-0.1), s1, 0.25, 0.26, 0.1, blend=False)]),
        bone("Spine1", "Pelvis", s1, s2, [body_tube(s1, s2, 0.28, 0.3, 0.14)]),
        bone("Spine2", "Spine1", s2, chest, [body_tube(s2, chest, 0.29, 0.32, 0.17)]),
        bone("Chest", "Spine2", chest, neck,
             [body_tube(chest, offset(neck, df=0.05), 0.27, 0.32, 0.2)]),
        bone("Neck", "Chest", neck, head,
             [tube(offset(neck, dz=-0.08), head, (0.17, 0.2), (0.14, 0.15))]),
        bone("Head", "Neck", head, nose, [
            tube(offset(head, df=-0.02), offset(head, df=0.12), (0.15, 0.14), (0.12, 0.12)),
            tube((0, 0.74, 0.98), nose, (0.08, 0.07), (0.05, 0.045), blend=False),
            tube((0.1, 0.62, 1.12), (0.12, 0.61, 1.19), (0.04, 0.02), (0.03, 0.015),
                 blend=False),
            tube((-0.1, 0.62, 1.12), (-0.12, 0.61, 1.19), (0.04, 0.02), (0.03, 0.015),
                 blend=False)]),
        bone("Tail", "Pelvis", (0, -0.58, 0.97), (0, -0.66, 0.92),
             [tube((0, -0.58, 0.97), (0, -0.66, 0.92), (0.05, 0.05), (0.03, 0.03))]),
    ]

    def fore(side, sign):
        x = 0.22 * sign
        shoulder, elbow, wrist, knuckle, tip = (x, 0.38, 0.80), (x, 0.30, 0.45), \
            (x, 0.36, 0.09), (x, 0.47, 0.04), (x, 0.56, 0.03)
        return [bone(f"{side}_UpperArm", "Chest", shoulder, elbow,
                     [tube(offset(shoulder, dz=0.08), elbow, (0.11, 0.16), (0.09, 0.1))]),
                bone(f"{side}_ForeArm", f"{side}_UpperArm", elbow, wrist,
                     [tube(elbow, wrist, (0.09, 0.1), (0.075, 0.075))]),
                bone(f"{side}_Hand", f"{side}_ForeArm", wrist, knuckle,
                     [sole(x, 0.30, 0.47, 0.31, 0.44, 0.085, 0.11)]),
                bone(f"{side}_Fingers", f"{side}_Hand", knuckle, tip,
                     [sole(x, 0.47, 0.58, 0.47, 0.54, 0.09, 0.06)])]

    def hind(side, sign):
        x = 0.20 * sign
        hip, knee, ankle, ball_, tip = (x, -0.48, 0.92), (x, -0.40, 0.50), (x, -0.49, 0.08), \
            (x, -0.27, 0.04), (x, -0.18, 0.03)
        return [bone(f"{side}_Thigh", "Pelvis", hip, knee,
                     [tube(offset(hip, dz=0.08), knee, (0.13, 0.18), (0.1, 0.11))]),
                bone(f"{side}_Shin", f"{side}_Thigh", knee, ankle,
                     [tube(knee, offset(ankle, dz=0.03), (0.09, 0.1), (0.07, 0.07))]),
                # The foot's back at the ankle spread over five bones, as automatic weights
                # leave a joint's surroundings: the exporter writes JOINTS_1 and WEIGHTS_1 for
                # it. The sole's bottom is the foot's alone, as an artist weights a sole that
                # stands flat (spread over the shin, the thigh and the pelvis, it sank 43 mm as
                # the shin turned over it in stance).
                bone(f"{side}_Foot", f"{side}_Shin", ankle, ball_,
                     [sole(x, -0.55, -0.27, -0.53, -0.28, 0.08, 0.10,
                           spread={f"{side}_Foot": 0.45, f"{side}_Shin": 0.4,
                                   f"{side}_Toe": 0.05, f"{side}_Thigh": 0.05, "Pelvis": 0.05})]),
                bone(f"{side}_Toe", f"{side}_Foot", ball_, tip,
                     [sole(x, -0.27, -0.16, -0.27, -0.19, 0.085, 0.06)])]
    return bones + mirrored(("l", "r"), fore) + mirrored(("l", "r"), hind)


# The rig's colour (linear RGBA), its Blender units a metre (100: centimetres), the armature
# object's scale, and whether the file is rewritten Z-up with bones along X.
KINDS = {
    "fox": (fox, (0.75, 0.25, 0.04, 1.0), 100.0, 1.0),
    "biped": (biped, (0.30, 0.16, 0.07, 1.0), 100.0, 0.01),
    "unreal": (unreal, (0.55, 0.45, 0.30, 1.0), 1.0, 1.0),
    "toy": (toy, (0.15, 0.45, 0.85, 1.0), 1.0, 1.0),
    "bear": (bear, (0.22, 0.12, 0.06, 1.0), 1.0, 1.0),
}


# --- building in Blender ----------------------------------------------------------------------

def to_blender(point, unit):
    """(x left, f forward, z up) m -> Blender's armature space (x, -f, z) in its units."""
    return Vector((point[0], -point[1], point[2])) * unit


def build_armature(bones, unit, scale):
    data = bpy.data.armatures.new("Armature")
    rig = bpy.data.objects.new("Armature", data)
    bpy.context.collection.objects.link(rig)
    rig.scale = (scale, scale, scale)
    bpy.context.view_layer.objects.active = rig
    bpy.ops.object.mode_set(mode="EDIT")
    for spec in bones:
        edit = data.edit_bones.new(spec["name"])
        edit.head, edit.tail = to_blender(spec["head"], unit), to_blender(spec["tail"], unit)
        edit.roll = 0.0
        edit.use_deform = spec["deform"]
        if spec["parent"]:
            edit.parent = data.edit_bones[spec["parent"]]
    bpy.ops.object.mode_set(mode="OBJECT")
    return rig


def octagon(size):
    """(8, 2) points of an octagon with half sizes (across, up)."""
    angles = np.radians(22.5 + 45.0 * np.arange(8))
    return np.stack([np.cos(angles) * size[0], np.sin(angles) * size[1]], axis=1)


def build_mesh(bones, rig, unit, colour):
    """The skinned body: every bone's pieces, each vertex weighted to one bone or, in a ring
    where a bone meets its parent, 0.6 to it and 0.4 to its parent (weights sum to 1)."""
    mesh = bpy.data.meshes.new("body")
    body = bpy.data.objects.new("body", mesh)
    bpy.context.collection.objects.link(body)
    body.parent = rig
    parent_of = {spec["name"]: spec["parent"] for spec in bones}
    deforms = [spec["name"] for spec in bones if spec["deform"]]
    group = {name: body.vertex_groups.new(name=name).index for name in deforms}
    built = bmesh.new()
    deform = built.verts.layers.deform.verify()  # each vertex's weights, kept on the vertex

    def ring_weight(name, blended):
        parent = parent_of[name]
        if blended and parent in group:
            return {name: 0.6, parent: 0.4}
        return {name: 1.0}

    def weigh(verts, weight):
        for vert in verts:
            for name, value in weight.items():
                vert[deform][group[name]] = value

    def add(points, weight):
        verts = [built.verts.new(to_blender(p, unit)) for p in points]
        weigh(verts, weight)
        return verts

    for spec in bones:
        name = spec["name"]
        for piece in spec["pieces"]:
            if piece[0] == "tube":
                _, start, end, size0, size1, blend = piece
                start, end = np.array(start, float), np.array(end, float)
                along = (end - start) / np.linalg.norm(end - start)
                across = np.array([1.0, 0.0, 0.0])
                up = np.cross(along, across)
                up /= np.linalg.norm(up)
                across = np.cross(up, along)
                rings = []
                for u in (0.0, 0.5, 1.0):
                    size = (1 - u) * np.array(size0) + u * np.array(size1)
                    centre = start + u * (end - start)
                    points = [centre + a * across + b * up for a, b in octagon(size)]
                    rings.append(add(points, ring_weight(name, blend and u == 0.0)))
                for first, second in zip(rings, rings[1:]):
                    for k in range(8):
                        built.faces.new([first[k], first[(k + 1) % 8], second[(k + 1) % 8],
                                         second[k]])
                built.faces.new(rings[0][::-1])
                built.faces.new(rings[-1])
            elif piece[0] == "sole":
                _, x, back, front, top_back, top_front, half_width, top, blend, spread = piece
                bottom = add([(x - half_width, back, 0.0), (x + half_width, back, 0.0),
                              (x + half_width, front, 0.0), (x - half_width, front, 0.0)],
                             {name: 1.0})
                upper = add([(x - half_width, top_back, top), (x + half_width, top_back, top)],
                            spread or ring_weight(name, blend)) + \
                    add([(x + half_width, top_front, top), (x - half_width, top_front, top)],
                        ring_weight(name, blend))
                built.faces.new(bottom[::-1])
                built.faces.new(upper)
                for k in range(4):
                    built.faces.new([bottom[k], bottom[(k + 1) % 4], upper[(k + 1) % 4],
                                     upper[k]])
            else:
                _, centre, radius = piece
                made = bmesh.ops.create_uvsphere(built, u_segments=12, v_segments=6,
                                                 radius=radius * unit)
                for vert in made["verts"]:
                    vert.co += to_blender(centre, unit)
                weigh(made["verts"], {name: 1.0})
    built.to_mesh(mesh)
    built.free()
    assert all(len(vertex.groups) for vertex in mesh.vertices)
    coat = bpy.data.materials.new("coat")
    coat.use_nodes = True
    shader = coat.node_tree.nodes["Principled BSDF"]
    shader.inputs["Base Color"].default_value = colour
    shader.inputs["Metallic"].default_value = 0.0
    shader.inputs["Roughness"].default_value = 0.8
    coat.diffuse_color = colour  # what the Workbench renderer shows
    mesh.materials.append(coat)
    for polygon in mesh.polygons:
        polygon.use_smooth = False
    body.modifiers.new("armature", "ARMATURE").object = rig
    return body


# --- clips ------------------------------------------------------------------------------------

def new_action(rig, name):
    """An action of that name made the armature's active one (pose keys go into it)."""
    action = bpy.data.actions.new(name)
    rig.animation_data.action = action
    return action


def stash(rig, action):
    """Keep the action in an NLA track of its own, as Blender's Action editor 'stash' does, so
    the exporter writes it as a glTF animation."""
    track = rig.animation_data.nla_tracks.new()
    track.name = action.name
    strip = track.strips.new(action.name, int(action.frame_range[0]), action)
    strip.mute = False
    rig.animation_data.action = None


def turn_about(rig, name, axis, degrees):
    """Rotation of a pose bone about an armature-space axis (x, y, z), as its local quaternion
    (legs and spine turn about the side axis, so parents' turns about it commute)."""
    rest = rig.data.bones[name].matrix_local.to_3x3()
    return Quaternion(rest.inverted() @ Vector(axis), math.radians(degrees))


def key_rotation(rig, name, frame, rotation):
    pose = rig.pose.bones[name]
    pose.rotation_mode = "QUATERNION"
    pose.rotation_quaternion = rotation
    pose.keyframe_insert("rotation_quaternion", frame=frame)


def idle(rig, bones):
    """`Idle`, 2 s: the spine's bones and the neck breathe about the side axis, 1.5 degrees
    each way in turn (keys at 0, 1 and 2 s), the legs keyed at those frames so their paws stay
    where they stand (each solved as pose_leg does, its root carried by the spine's turns)."""
    new_action(rig, "Idle")
    spine = [spec["name"] for spec in bones
             if any(word in spec["name"].lower() for word in ("spine", "chest", "neck"))]
    spec = {b["name"]: b for b in bones}
    for frame, sign in ((0, 0.0), (FPS, 1.0), (2 * FPS, 0.0)):
        # Turns in the side view's (f, z) plane, counter-clockwise positive: a turn about
        # Blender's +X is clockwise there.
        local = {name: -1.5 * sign * (-1) ** number for number, name in enumerate(spine)}
        angle, head = {}, {}
        for b in bones:  # parents first: each bone's head carried by the turns above it
            parent, rest = b["parent"], np.array(b["head"], float)[1:]
            if parent is None:
                angle[b["name"]], head[b["name"]] = local.get(b["name"], 0.0), rest
                continue
            turn = math.radians(angle[parent])
            offset = rest - np.array(spec[parent]["head"], float)[1:]
            head[b["name"]] = head[parent] + np.array(
                [math.cos(turn) * offset[0] - math.sin(turn) * offset[1],
                 math.sin(turn) * offset[0] + math.cos(turn) * offset[1]])
            angle[b["name"]] = angle[parent] + local.get(b["name"], 0.0)
        for name in spine:
            key_rotation(rig, name, frame, turn_about(rig, name, (1, 0, 0), -local[name]))
        for names in leg_chains(bones):
            pose_leg(rig, spec, names, head[names[0]], angle[spec[names[0]]["parent"]],
                     pivot(spec, names), 0.0, frame)
    stash(rig, bpy.data.actions["Idle"])


def leg_chains(bones):
    """Each leg's bones, root to tip: the bones off the midline (x != 0) above each foot, a
    foot being a bone with a sole or a round foot."""
    spec = {b["name"]: b for b in bones}
    chains = []
    for b in bones:
        if b["pieces"] and b["pieces"][-1][0] in ("sole", "ball") and not any(
                other["parent"] == b["name"] for other in bones):
            chain = [b["name"]]
            while spec[chain[0]]["parent"] and spec[spec[chain[0]]["parent"]]["head"][0] != 0:
                chain.insert(0, spec[chain[0]]["parent"])
            chains.append(chain)
    return chains


def pivot(spec, names):
    """(f, z) m at rest of the point a paw turns about on the ground: its sole's front edge,
    or a round foot's centre."""
    last = spec[names[-1]]
    piece = last["pieces"][-1]
    if piece[0] == "sole":
        return np.array([piece[3], 0.0])
    return np.array(piece[1], float)[1:]


def pose_leg(rig, spec, names, root, parent_angle, tip, turn_degrees, frame):
    """Key one leg at a frame in its sagittal plane: a shoulder blade (a `Clavicle`) first keeps
    its rest direction in the world; the paw's bones below the next two turn as one by
    turn_degrees about its pivot, put at tip (f, z) m; those two bones reach the paw. root: the
    leg's first joint (f, z) m, parent_angle: the turn in degrees of the bone it hangs from,
    both as posed (counter-clockwise positive in the side view)."""
    lead = 1 if "clavicle" in names[0].lower() else 0
    heads = [np.array(spec[n]["head"], float)[1:] for n in names] + \
        [np.array(spec[names[-1]]["tail"], float)[1:]]
    start, middle, end = heads[lead], heads[lead + 1], heads[lead + 2]
    lengths = [np.linalg.norm(middle - start), np.linalg.norm(end - middle)]
    bend = 1.0 if np.cross(end - start, middle - start) > 0 else -1.0
    paw_vector = pivot(spec, names) - end
    turn = math.radians(turn_degrees)
    c, s = math.cos(turn), math.sin(turn)
    wrist = tip - np.array([c * paw_vector[0] - s * paw_vector[1],
                            s * paw_vector[0] + c * paw_vector[1]])
    reach_from = root + (start - heads[0])  # the blade keeps its direction: the arm's root moves
    assert np.linalg.norm(wrist - reach_from) < 0.995 * sum(lengths), (names[0], frame)
    knee = two_bone(reach_from, wrist, lengths, bend)
    upper = math.degrees(heading(knee - reach_from) - heading(middle - start))
    lower = math.degrees(heading(wrist - knee) - heading(end - middle))
    locals_ = [0.0 - parent_angle] if lead else []
    locals_ += [upper - (0.0 if lead else parent_angle), lower - upper]
    if len(names) > lead + 2:
        locals_ += [turn_degrees - lower] + [0.0] * (len(names) - lead - 3)
    for name, local in zip(names, locals_):
        key_rotation(rig, name, frame, turn_about(rig, name, (1, 0, 0), -local))


def two_bone(root, target, lengths, bend):
    """The middle joint (2,) of a two-bone chain from root reaching target in its plane, bent
    toward the side `bend` (+1: counter-clockwise of root->target), the reach clamped."""
    d = target - root
    reach = min(max(np.linalg.norm(d), abs(lengths[0] - lengths[1]) + 1e-6),
                sum(lengths) - 1e-6)
    cos_root = (lengths[0] ** 2 + reach ** 2 - lengths[1] ** 2) / (2 * lengths[0] * reach)
    angle = math.atan2(d[1], d[0]) + bend * math.acos(min(max(cos_root, -1.0), 1.0))
    return root + lengths[0] * np.array([math.cos(angle), math.sin(angle)])


def heading(vector):
    return math.atan2(vector[1], vector[0])


def walk(rig, bones):
    """`Walk_InPlace`: a lateral-sequence walk on a treadmill, 1 s a stride, as an animator keys
    it. Each leg is keyed at its own poses (touchdown, two in stance, lift-off, mid swing, and
    the loop's frames 0 and 24, 5 to 7 keys), rounded to whole frames; each pose is solved in
    the leg's sagittal plane: the paw's bones kept rigid at rest in stance, folded in swing,
    the upper two bones reaching it. Blender's Bezier curves between the keys, and the
    animator's few millimetres off at each stance key, leave the planted paws sliding a little:
    a clip to measure. The hip bobs 5 mm twice a stride and never travels; the tail sways."""
    new_action(rig, "Walk_InPlace")
    unit = 100.0
    speed, duty = 0.30, 0.65  # m/s of the treadmill; the stance's share of the stride
    reach = speed * duty / 2  # m: the paw's travel either side of its rest spot
    # (names root to tip, touchdown phase, lift m, the paw's fold in swing and its heel's lift
    # over the toe at lift-off in degrees (clockwise in the side view, seen from the left),
    # the animator's error at the three stance keys m)
    legs = [(("b_LeftLeg01_015", "b_LeftLeg02_016", "b_LeftFoot01_017", "b_LeftFoot02_018"),
             0.0, 0.045, -30.0, -15.0, (0.004, -0.003, 0.005)),
            (("b_LeftUpperArm_09", "b_LeftForeArm_010", "b_LeftHand_011"),
             0.25, 0.05, -40.0, -25.0, (-0.003, 0.005, -0.004)),
            (("b_RightLeg01_019", "b_RightLeg02_020", "b_RightFoot01_021", "b_RightFoot02_022"),
             0.5, 0.045, -30.0, -15.0, (0.002, -0.005, 0.003)),
            (("b_RightUpperArm_06", "b_RightForeArm_07", "b_RightHand_08"),
             0.75, 0.05, -40.0, -25.0, (-0.005, 0.002, -0.004))]
    spec = {b["name"]: b for b in bones}

    def bob(t):  # m: the hip's rise, lowest twice a stride
        return -0.005 * math.cos(4 * math.pi * t)

    def paw(t, touchdown, lift, fold, heel, off):
        """(forward, up) m of the paw's toe (its sole's front edge) from its rest spot, and the
        paw's turn about it in degrees: none through most of the stance, the heel lifting over
        the toe in its last 40 %, folded in swing."""
        u = (t - touchdown) % 1.0
        if u < duty:
            stance = u / duty
            key = min(range(3), key=lambda k: abs(stance - k / 2))
            return reach - 2 * reach * stance + off[key], 0.0, \
                heel * max(0.0, (stance - 0.6) / 0.4)
        swing = (u - duty) / (1 - duty)
        ease = swing * swing * (3 - 2 * swing)
        return -reach + 2 * reach * ease, lift * math.sin(math.pi * swing), \
            heel * (1 - ease) + fold * math.sin(math.pi * swing)

    for names, touchdown, lift, fold, heel, off in legs:
        fractions = [0.0, touchdown, touchdown + duty / 3, touchdown + 2 * duty / 3,
                     touchdown + duty, touchdown + duty + (1 - duty) / 2, 1.0]
        frames = sorted({round((f % 1.0 if f not in (0.0, 1.0) else f) * FPS)
                         for f in fractions})
        for frame in frames:
            t = frame / FPS
            forward, up, folded = paw(t, touchdown, lift, fold, heel, off)
            root = np.array(spec[names[0]]["head"], float)[1:] + np.array([0.0, bob(t)])
            pose_leg(rig, spec, names, root, 0.0, pivot(spec, names) + np.array([forward, up]),
                     folded, frame)
    hip = rig.pose.bones["b_Hip_01"]
    rest_hip = rig.data.bones["b_Hip_01"].matrix_local.to_3x3()
    for frame in range(0, FPS + 1, 3):
        hip.location = rest_hip.inverted() @ Vector((0.0, 0.0, bob(frame / FPS) * unit))
        hip.keyframe_insert("location", frame=frame)
    for frame in range(0, FPS + 1, 6):
        sway = 8.0 * math.sin(2 * math.pi * frame / FPS)
        for name in ("b_Tail01_012", "b_Tail02_013", "b_Tail03_014"):
            key_rotation(rig, name, frame, turn_about(rig, name, (0, 0, 1), sway))
        nod = 2.0 * math.cos(4 * math.pi * frame / FPS)
        key_rotation(rig, "b_Neck_04", frame, turn_about(rig, "b_Neck_04", (1, 0, 0), nod))
    stash(rig, bpy.data.actions["Walk_InPlace"])


# --- the fox's rewrite ------------------------------------------------------------------------

def quat_multiply(a, b):
    """Hamilton products of (..., 4) quaternions (x, y, z, w)."""
    ax, ay, az, aw = np.moveaxis(a, -1, 0)
    bx, by, bz, bw = np.moveaxis(b, -1, 0)
    return np.stack([aw * bx + ax * bw + ay * bz - az * by,
                     aw * by - ax * bz + ay * bw + az * bx,
                     aw * bz + ax * by - ay * bx + az * bw,
                     aw * bw - ax * bx - ay * by - az * bz], axis=-1)


def quat_rotate(q, v):
    """(..., 3) vectors turned by the unit quaternions q (..., 4)."""
    u, w = q[..., :3], q[..., 3:]
    t = 2.0 * np.cross(u, v)
    return v + w * t + np.cross(u, t)


def read_glb(path):
    data = open(path, "rb").read()
    length = struct.unpack_from("<I", data, 12)[0]
    document = json.loads(data[20:20 + length])
    blob = bytearray(data[28 + length:])
    return document, blob


def write_glb(path, document, blob):
    text = json.dumps(document, separators=(",", ":")).encode()
    text += b" " * (-len(text) % 4)
    blob = bytes(blob) + b"\0" * (-len(blob) % 4)
    total = 12 + 8 + len(text) + 8 + len(blob)
    with open(path, "wb") as out:
        out.write(struct.pack("<4sII", b"glTF", 2, total))
        out.write(struct.pack("<I4s", len(text), b"JSON") + text)
        out.write(struct.pack("<I4s", len(blob), b"BIN\0") + blob)


def float_view(document, blob, accessor, width):
    """A writable (count, width) float32 view of an accessor's data in the blob."""
    info = document["accessors"][accessor]
    assert info["componentType"] == 5126 and "byteStride" not in \
        document["bufferViews"][info["bufferView"]]
    view = document["bufferViews"][info["bufferView"]]
    start = view.get("byteOffset", 0) + info.get("byteOffset", 0)
    return np.frombuffer(blob, dtype="<f4", count=info["count"] * width,
                         offset=start).reshape(info["count"], width)


def rewrite_fox(path):
    """Z-up under a root node turned -90 degrees about X, every joint's axes turned so its bone
    points along local X. Each joint's frame G becomes G C, C a quarter turn about local Z
    (x' = y, the bone's direction in Blender): a joint's local rotation r becomes C^-1 r C
    (r C for the top joint, whose parent is the armature), its translation C^-1 t (t for the
    top joint), its inverse bind matrix C^-1 IBM, and each key likewise."""
    document, blob = read_glb(path)
    (skin,) = document["skins"]
    joints = set(skin["joints"])
    parent_of = {child: index for index, node in enumerate(document["nodes"])
                 for child in node.get("children", [])}
    half = math.sqrt(0.5)
    turn = np.array([0.0, 0.0, half, half])  # C: +90 degrees about Z, takes x to y
    undo = turn * np.array([-1, -1, -1, 1])

    def rotation(node, values):
        if parent_of.get(node) in joints:
            return quat_multiply(quat_multiply(undo, values), turn)
        return quat_multiply(values, turn)

    def translation(node, values):
        return quat_rotate(undo, values) if parent_of.get(node) in joints else values

    for index in joints:
        node = document["nodes"][index]
        node["rotation"] = rotation(index, np.array(node.get("rotation", [0, 0, 0, 1.0]))
                                    ).tolist()
        node["translation"] = translation(index, np.array(node.get("translation", [0, 0, 0.0]))
                                          ).tolist()
        assert np.allclose(node.get("scale", [1, 1, 1]), 1.0)
    for animation in document.get("animations", []):
        done = set()
        for channel in animation["channels"]:
            node, kind = channel["target"]["node"], channel["target"]["path"]
            sampler = animation["samplers"][channel["sampler"]]
            assert sampler.get("interpolation", "LINEAR") == "LINEAR"
            if node not in joints or kind == "scale" or sampler["output"] in done:
                continue
            done.add(sampler["output"])
            width = 4 if kind == "rotation" else 3
            values = float_view(document, blob, sampler["output"], width)
            changed = rotation(node, values.astype(float)) if kind == "rotation" else \
                translation(node, values.astype(float))
            values[:] = changed.astype("<f4")
            if kind == "translation":
                info = document["accessors"][sampler["output"]]
                if "min" in info:
                    info["min"], info["max"] = changed.min(0).tolist(), changed.max(0).tolist()
    binds = float_view(document, blob, skin["inverseBindMatrices"], 16)
    matrices = np.swapaxes(binds.reshape(-1, 4, 4), 1, 2).astype(float)  # column-major
    undo_matrix = np.eye(4)
    undo_matrix[:3, :3] = np.array(Quaternion((undo[3], *undo[:3])).to_matrix())
    binds[:] = np.swapaxes(undo_matrix @ matrices, 1, 2).reshape(-1, 16).astype("<f4")
    document["nodes"].append({"name": "RootNode", "rotation": [-half, 0.0, 0.0, half],
                              "children": document["scenes"][0]["nodes"]})
    document["scenes"][0]["nodes"] = [len(document["nodes"]) - 1]
    write_glb(path, document, blob)


def main():
    kind, out = sys.argv[-2:]
    make, colour, unit, scale = KINDS[kind]
    bpy.ops.wm.read_factory_settings(use_empty=True)
    scene = bpy.context.scene
    scene.render.fps = FPS
    bones = make()
    rig = build_armature(bones, unit, scale)
    body = build_mesh(bones, rig, unit, colour)
    rig.animation_data_create()
    idle(rig, bones)
    if kind == "fox":
        walk(rig, bones)
    bpy.ops.object.select_all(action="DESELECT")
    bpy.ops.export_scene.gltf(filepath=out, export_format="GLB", export_yup=kind != "fox",
                              export_animations=True, export_animation_mode="ACTIONS",
                              export_force_sampling=True, export_apply=False,
                              export_def_bones=False, export_optimize_animation_size=False,
                              export_all_influences=True)
    if kind == "fox":
        rewrite_fox(out)
    print("QUADBAKE_GAME_RIG", kind, len(bones), len(body.data.vertices))


main()
