"""Run by Blender's Python (the bpy wheel in .venv-blender): import one file with Blender's own
importer and print, as JSON, what Blender built.

    python blender_probe.py FILE FPS FRAMES_JSON

Prints {"armatures": [...], "bones": [...], "actions": [{"name", "frame_range"}],
"heads": {frame: {bone: [x, y, z]}}} with bone heads in Blender's world space (Z up, metres)
at each requested scene frame of the armature's active action.
"""

import json
import sys

import bpy

path, fps, frames = sys.argv[1], int(sys.argv[2]), json.loads(sys.argv[3])
bpy.ops.wm.read_factory_settings(use_empty=True)
scene = bpy.context.scene
scene.render.fps, scene.render.fps_base = fps, 1.0
if path.endswith((".glb", ".gltf")):
    bpy.ops.import_scene.gltf(filepath=path)
elif path.endswith((".usd", ".usda", ".usdc", ".usdz")):
    bpy.ops.wm.usd_import(filepath=path)
elif path.endswith(".bvh"):
    bpy.ops.import_anim.bvh(filepath=path, update_scene_fps=True, update_scene_duration=True)
else:
    raise SystemExit(f"unknown file type: {path}")

armatures = [obj for obj in scene.objects if obj.type == "ARMATURE"]
result = {
    "armatures": [obj.name for obj in armatures],
    "bones": [bone.name for bone in armatures[0].data.bones] if armatures else [],
    "actions": [{"name": action.name, "frame_range": list(action.frame_range)}
                for action in bpy.data.actions],
    "active_action": (armatures[0].animation_data.action.name
                      if armatures and armatures[0].animation_data
                      and armatures[0].animation_data.action else None),
    "scene_fps": scene.render.fps / scene.render.fps_base,
    "heads": {},
}
if armatures:
    armature = armatures[0]
    for frame in frames:
        whole = int(frame // 1)
        scene.frame_set(whole, subframe=frame - whole)
        result["heads"][str(frame)] = {
            bone.name: list(armature.matrix_world @ bone.head) for bone in armature.pose.bones}
print("QUADBAKE_PROBE " + json.dumps(result))
