"""Run by Blender's Python (.venv-blender): import a glb with Blender's own importer and render
it with the Workbench engine to two PNGs, a three-quarter view from the front left and an
orthographic side view from the left on a grey ground, to look at a test rig by eye.

    python render_rig.py FILE.glb OUT_PREFIX [ANIMATION SECONDS]

writes OUT_PREFIX_34.png and OUT_PREFIX_side.png; with ANIMATION and SECONDS, the rig posed at
that time of that clip (Blender's importer keys it at the scene's 24 fps).
"""

import sys

import bpy  # first: Blender's own modules below come with it
from mathutils import Vector  # noqa: E402

args = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else sys.argv[1:]
path, prefix = args[0], args[1]
bpy.ops.wm.read_factory_settings(use_empty=True)
scene = bpy.context.scene
bpy.ops.import_scene.gltf(filepath=path)
rig = next(obj for obj in bpy.data.objects if obj.type == "ARMATURE")
if len(args) > 2:
    name, seconds = args[2], float(args[3])
    action = next(a for a in bpy.data.actions if a.name.split("_Armature")[0] == name
                  or a.name.startswith(name))
    rig.animation_data.action = action
    if action.slots:
        rig.animation_data.action_slot = action.slots[0]
    scene.frame_set(round(seconds * scene.render.fps))
else:
    if rig.animation_data:
        rig.animation_data.action = None
    for bone in rig.pose.bones:  # the rest pose: no clip applied
        bone.matrix_basis.identity()
bpy.context.view_layer.update()
depsgraph = bpy.context.evaluated_depsgraph_get()
points = []
for obj in bpy.data.objects:
    if obj.type == "MESH" and obj.find_armature() is not None:  # not the bone shapes
        evaluated = obj.evaluated_get(depsgraph)
        points += [evaluated.matrix_world @ v.co for v in evaluated.to_mesh().vertices]
low = Vector([min(p[i] for p in points) for i in range(3)])
high = Vector([max(p[i] for p in points) for i in range(3)])
centre, size = (low + high) / 2, max(high - low)
print("QUADBAKE_RENDER bounds", tuple(round(c, 4) for c in low), tuple(round(c, 4) for c in high))

bpy.ops.mesh.primitive_plane_add(size=size * 4, location=(centre.x, centre.y, 0.0))
ground = bpy.context.object
ground.location.z = low.z if low.z < 0 else 0.0
shade = bpy.data.materials.new("ground")
shade.diffuse_color = (0.6, 0.6, 0.6, 1.0)
ground.data.materials.append(shade)
scene.render.engine = "BLENDER_WORKBENCH"
scene.display.shading.light = "STUDIO"
scene.display.shading.color_type = "MATERIAL"
scene.display.shading.show_shadows = True
scene.display.shading.show_cavity = True
scene.render.resolution_x, scene.render.resolution_y = 900, 600
camera_data = bpy.data.cameras.new("camera")
camera = bpy.data.objects.new("camera", camera_data)
scene.collection.objects.link(camera)
scene.camera = camera


def look(at: Vector, frm: Vector) -> None:
    camera.location = frm
    camera.rotation_euler = (at - frm).to_track_quat("-Z", "Y").to_euler()


camera_data.lens = 50
look(centre, centre + Vector((1.3, -1.5, 0.7)) * size)
scene.render.filepath = prefix + "_34.png"
bpy.ops.render.render(write_still=True)
camera_data.type = "ORTHO"
# The picture is 3:2; ortho_scale spans its width.
camera_data.ortho_scale = 1.1 * max(high.y - low.y, 1.5 * (high.z - low.z))
look(Vector((centre.x, centre.y, centre.z)), Vector((centre.x + 3 * size, centre.y, centre.z)))
scene.render.filepath = prefix + "_side.png"
bpy.ops.render.render(write_still=True)
