"""Run by Blender's Python (the bpy wheel in .venv-blender): import one file with Blender's own
importer and print, as JSON, what Blender built.

    python blender_probe.py FILE FPS FRAMES_JSON [--meshes] [--turns] [--action NAME]
                            [--defaults]
    python blender_probe.py --serve

Prints {"armatures": [...], "bones": [...], "actions": [{"name", "frame_range"}],
"heads": {frame: {bone: [x, y, z]}}, "tails": {frame: {bone: [x, y, z]}}} with bone heads and
tails in Blender's world space (Z up, metres) at each requested scene frame of the armature's
active action. With --meshes also "meshes": {object: {"uv_layers": [...], "base_colors":
[[r, g, b, a] of each material's Principled BSDF]}} and "vertices": {frame: {object: [[x, y, z]
of every vertex, deformed by its modifiers]}}. With --turns also "turns": {frame: {bone: 3 x 3
rotation, world space, of the bone from its rest pose}}. Always "shapes": [...] too: for each
mesh its vertex count, vertex groups, the most groups on one vertex, whether every face is
shaded smooth, whether its edges all join two faces (closed), whether an armature deforms it,
and its vertices as the armature deforms them at each frame ("posed": {frame: [[x, y, z], ...]},
world space). With --action NAME, the armature plays that imported action instead of the one
the importer made active. With --defaults an FBX is imported with every option of Blender's
FBX importer at its default (its takes then start at frame 1, `anim_offset`), as a user's
plain File > Import does.

With --serve it probes many files, one after another, in this one process: each line of stdin
is a JSON [FILE, FPS, FRAMES, [flags]], answered by its line "QUADBAKE_PROBE {...}", or
"QUADBAKE_PROBE {"failed": the traceback}" if the probe raised. Each probe starts from
Blender's factory settings with no data, as a fresh process does; what the process saves is
Blender's start-up, most of a second a probe.
"""

import json
import sys
import traceback

import bpy


def probe(path: str, fps: int, frames: list, flags: list[str]) -> dict:
    """What Blender builds from the file, as the module's docstring says."""
    with_meshes, with_turns = "--meshes" in flags, "--turns" in flags
    bpy.ops.wm.read_factory_settings(use_empty=True)
    scene = bpy.context.scene
    scene.render.fps, scene.render.fps_base = fps, 1.0
    if path.endswith((".glb", ".gltf")):
        bpy.ops.import_scene.gltf(filepath=path)
    elif path.endswith((".usd", ".usda", ".usdc", ".usdz")):
        bpy.ops.wm.usd_import(filepath=path)
    elif path.endswith(".fbx") and "--defaults" in flags:
        bpy.ops.import_scene.fbx(filepath=path)
    elif path.endswith(".fbx"):
        # Takes from frame 0, as the clip counts them (the importer offsets them by 1 by default).
        bpy.ops.import_scene.fbx(filepath=path, use_custom_props=True, anim_offset=0.0)
    elif path.endswith(".bvh"):
        bpy.ops.import_anim.bvh(filepath=path, update_scene_fps=True, update_scene_duration=True)
    else:
        raise SystemExit(f"unknown file type: {path}")

    armatures = [obj for obj in scene.objects if obj.type == "ARMATURE"]
    if "--action" in flags:
        chosen = bpy.data.actions[flags[flags.index("--action") + 1]]
        armatures[0].animation_data.action = chosen
        if chosen.slots:
            armatures[0].animation_data.action_slot = chosen.slots[0]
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
        "tails": {},
    }
    meshes = [obj for obj in scene.objects if obj.type == "MESH"] if with_meshes else []
    if with_meshes:
        def base_color(material):
            shader = next((node for node in material.node_tree.nodes
                           if node.type == "BSDF_PRINCIPLED"), None) if material.node_tree else None
            return list(shader.inputs["Base Color"].default_value) if shader else None
        result["meshes"] = {obj.name: {"uv_layers": [layer.name for layer in obj.data.uv_layers],
                                       "base_colors": [base_color(material)
                                                       for material in obj.data.materials]}
                            for obj in meshes}
        result["vertices"] = {}
    if armatures:
        armature = armatures[0]
        for frame in frames:
            whole = int(frame // 1)
            scene.frame_set(whole, subframe=frame - whole)
            result["heads"][str(frame)] = {
                bone.name: list(armature.matrix_world @ bone.head) for bone in armature.pose.bones}
            result["tails"][str(frame)] = {
                bone.name: list(armature.matrix_world @ bone.tail) for bone in armature.pose.bones}
            if with_turns:
                world = armature.matrix_world
                result.setdefault("turns", {})[str(frame)] = {
                    bone.name: [list(row) for row in (world @ bone.matrix
                                                      @ bone.bone.matrix_local.inverted()
                                                      @ world.inverted()).to_3x3()]
                    for bone in armature.pose.bones}
            if with_meshes:
                depsgraph = bpy.context.evaluated_depsgraph_get()
                result["vertices"][str(frame)] = {}
                for obj in meshes:
                    evaluated = obj.evaluated_get(depsgraph)
                    deformed = evaluated.to_mesh()
                    result["vertices"][str(frame)][obj.name] = [
                        list(evaluated.matrix_world @ vertex.co) for vertex in deformed.vertices]
                    evaluated.to_mesh_clear()
    result["shapes"] = []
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
        result["shapes"].append(seen)
    return result


if sys.argv[1] == "--serve":
    for line in sys.stdin:
        path, fps, frames, flags = json.loads(line)
        try:
            answer = probe(path, int(fps), frames, flags)
        except Exception:
            answer = {"failed": traceback.format_exc()}
        # From a line of its own: Blender's C code may have left a line unfinished on stdout.
        print("\nQUADBAKE_PROBE " + json.dumps(answer), flush=True)
else:
    result = probe(sys.argv[1], int(sys.argv[2]), json.loads(sys.argv[3]), sys.argv[4:])
    print("QUADBAKE_PROBE " + json.dumps(result))
