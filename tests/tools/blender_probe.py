"""Run by Blender's Python (the bpy wheel in .venv-blender): import one file with Blender's own
importer and print, as JSON, what Blender built.

    python blender_probe.py FILE FPS FRAMES_JSON

Prints {"armatures": [...], "bones": [...], "actions": [{"name", "frame_range"}],
"heads": {frame: {bone: [x, y, z]}}, "meshes": [...]} with bone heads in Blender's world space
(Z up, metres) at each requested scene frame of the armature's active action, and for each mesh
its vertex count, vertex groups, the most groups on one vertex, whether every face is shaded
smooth, whether its edges all join two faces (closed), and its vertices as the armature deforms
them at each frame ("posed": {frame: [[x, y, z], ...]}, world space).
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
result["meshes"] = []
for obj in (obj for obj in scene.objects if obj.type == "MESH"):
    mesh = obj.data
    edges = {}
    for polygon in mesh.polygons:
        for key in polygon.edge_keys:
            edges[key] = edges.get(key, 0) + 1
    seen = {"name": obj.name, "vertices": len(mesh.vertices),
            "groups": sorted(group.name for group in obj.vertex_groups),
            "most_groups": max((len([g for g in v.groups if g.weight > 0])
                                for v in mesh.vertices), default=0),
            "smooth": all(polygon.use_smooth for polygon in mesh.polygons),
            "closed": all(count == 2 for count in edges.values()),
            "armature": any(m.type == "ARMATURE" and m.object is not None
                            for m in obj.modifiers),
            "posed": {}}
    for frame in frames:
        whole = int(frame // 1)
        scene.frame_set(whole, subframe=frame - whole)
        evaluated = obj.evaluated_get(bpy.context.evaluated_depsgraph_get())
        data = evaluated.to_mesh()
        seen["posed"][str(frame)] = [list(evaluated.matrix_world @ v.co) for v in data.vertices]
        evaluated.to_mesh_clear()
    result["meshes"].append(seen)
print("QUADBAKE_PROBE " + json.dumps(result))
