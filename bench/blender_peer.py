"""Run by Blender's Python (.venv-blender): the Blender-scripted peer of a quadbake bake, as a
Blender user would script it. It builds the skeleton as an armature, keys every bone's pose at
every frame with keyframe_insert, and exports the action with Blender's glTF exporter.

    python blender_peer.py POSE.npz OUT.glb

POSE.npz holds what quadbake's model gave (bench/benchmark.py writes it, untimed): joint
`names` (J,), `parents` (J,), `rest_positions` (J, 3) m and `rest_rotations` (J, 4) (x, y, z, w)
in model space, local `translations` (F, J, 3) and `rotations` (F, J, 4) at every frame, and
`fps`. So the peer is given the model's work for free: its time is Blender's keying and writing.
"""

import sys

import bpy  # first: Blender's own modules below come with it
import numpy as np
from mathutils import Matrix, Quaternion, Vector  # noqa: E402

pose_path, out_path = sys.argv[-2:]
pose = np.load(pose_path)
names = [str(name) for name in pose["names"]]
parents = pose["parents"]
rest_positions, rest_rotations = pose["rest_positions"], pose["rest_rotations"]
translations, rotations = pose["translations"], pose["rotations"]
fps = int(pose["fps"])


def quaternion(q) -> Quaternion:
    return Quaternion((float(q[3]), float(q[0]), float(q[1]), float(q[2])))  # (w, x, y, z)


bpy.ops.wm.read_factory_settings(use_empty=True)
scene = bpy.context.scene
scene.render.fps, scene.render.fps_base = fps, 1.0
scene.frame_start, scene.frame_end = 1, len(translations)
armature = bpy.data.armatures.new("horse")
rig = bpy.data.objects.new("horse", armature)
scene.collection.objects.link(rig)
bpy.context.view_layer.objects.active = rig
# Each bone's rest frame is its joint's model frame (a bone points along its local +Y).
rest = [Matrix.Translation(Vector(rest_positions[j].tolist()))
        @ quaternion(rest_rotations[j]).to_matrix().to_4x4() for j in range(len(names))]
bpy.ops.object.mode_set(mode="EDIT")
for joint, name in enumerate(names):
    bone = armature.edit_bones.new(name)
    bone.length = 0.05
    bone.matrix = rest[joint]
    if parents[joint] >= 0:
        bone.parent = armature.edit_bones[names[parents[joint]]]
bpy.ops.object.mode_set(mode="POSE")
# A pose bone's basis is its local transform off its rest, in its rest frame: the local
# transform's, relative to the rest local transform (rest(parent)^-1 rest(joint)).
rest_local = [rest[j] if parents[j] < 0 else rest[parents[j]].inverted() @ rest[j]
              for j in range(len(names))]
bones = [rig.pose.bones[name] for name in names]
for bone in bones:
    bone.rotation_mode = "QUATERNION"
for frame in range(len(translations)):
    for joint, bone in enumerate(bones):
        local = (Matrix.Translation(Vector(translations[frame, joint].tolist()))
                 @ quaternion(rotations[frame, joint]).to_matrix().to_4x4())
        basis = rest_local[joint].inverted() @ local
        location, turn, _ = basis.decompose()
        bone.location, bone.rotation_quaternion = location, turn
        bone.keyframe_insert("location", frame=frame + 1)
        bone.keyframe_insert("rotation_quaternion", frame=frame + 1)
bpy.ops.object.mode_set(mode="OBJECT")
bpy.ops.export_scene.gltf(filepath=out_path, export_format="GLB", export_animations=True)
