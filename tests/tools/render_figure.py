"""Run by Blender's Python (.venv-blender): import a baked glb with Blender's own importer, pose
it at a time of one of its clips and render it with the Workbench engine to one PNG, a
three-quarter view from the front left on a grey ground at the rest pose's ground (height 0), the
whole mesh in the frame. The pictures of docs/rigs.md (tests/tools/rig_figures.py runs it).

    python render_figure.py FILE.glb OUT.png ANIMATION SECONDS

The scene runs at 30 fps before the import, so Blender keys the clip on quadbake's own frames;
SECONDS may fall between them (a subframe). The ground is not moved to meet the mesh: a foot
below it is cut by it. Prints the mesh's bounds (Blender's axes, +Z up, file units).
"""

import math
import sys

import bpy  # first: Blender's own modules below come with it
from mathutils import Vector  # noqa: E402

args = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else sys.argv[1:]
path, out, name, seconds = args[0], args[1], args[2], float(args[3])
bpy.ops.wm.read_factory_settings(use_empty=True)
scene = bpy.context.scene
scene.render.fps, scene.render.fps_base = 30, 1.0
bpy.ops.import_scene.gltf(filepath=path)
rig = next(obj for obj in bpy.data.objects if obj.type == "ARMATURE")
action = next(a for a in bpy.data.actions if a.name.split("_Armature")[0] == name)
rig.animation_data.action = action
if action.slots:
    rig.animation_data.action_slot = action.slots[0]
frame = seconds * scene.render.fps
scene.frame_set(int(math.floor(frame)), subframe=frame - math.floor(frame))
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
print("QUADBAKE_FIGURE bounds", tuple(round(c, 4) for c in low), tuple(round(c, 4) for c in high))

bpy.ops.mesh.primitive_plane_add(size=size * 6, location=(centre.x, centre.y, 0.0))
shade = bpy.data.materials.new("ground")
shade.diffuse_color = (0.62, 0.62, 0.62, 1.0)
bpy.context.object.data.materials.append(shade)
scene.render.engine = "BLENDER_WORKBENCH"
scene.display.shading.light = "STUDIO"
scene.display.shading.color_type = "MATERIAL"
scene.display.shading.show_shadows = True
scene.display.shading.show_cavity = False
scene.render.resolution_x, scene.render.resolution_y = 720, 480
scene.render.image_settings.color_mode = "RGB"
scene.world = bpy.data.worlds.new("sky")
scene.world.color = (1.0, 1.0, 1.0)
scene.view_settings.view_transform = "Standard"
camera_data = bpy.data.cameras.new("camera")
camera_data.lens = 50
camera = bpy.data.objects.new("camera", camera_data)
scene.collection.objects.link(camera)
scene.camera = camera

# From the front left (the rig faces glTF's +Z, Blender's -Y; its left is +X), a little above;
# aimed at the middle of the mesh as the camera sees it, and backed off until every vertex is
# inside 90 % of the picture.
direction = Vector((1.3, -1.5, 0.75)).normalized()
# The sensor's width spans the picture's: the tangents of the half angles of view, 90 % of them.
limits = (0.9 * camera_data.sensor_width / 2 / camera_data.lens,)
limits += (limits[0] * scene.render.resolution_y / scene.render.resolution_x,)
aim, distance = centre.copy(), 0.5 * size
for _ in range(3):
    while True:
        camera.location = aim + direction * distance
        camera.rotation_euler = (aim - camera.location).to_track_quat("-Z", "Y").to_euler()
        bpy.context.view_layer.update()
        view = camera.matrix_world.inverted()
        seen = [view @ point for point in points]
        spread = [[p[axis] / -p.z for p in seen] for axis in (0, 1)]
        if all(-p.z > 0 for p in seen) and all(
                max(abs(min(values)), abs(max(values))) < limit
                for values, limit in zip(spread, limits)):
            break
        distance *= 1.03
    # Move the aim sideways and up in the view by the middle of what it sees, then refit.
    middle = [(min(values) + max(values)) / 2 * distance for values in spread]
    rotation = camera.matrix_world.to_3x3()
    aim = aim + rotation @ Vector((middle[0], middle[1], 0.0))
    distance = 0.5 * size
scene.render.filepath = out
bpy.ops.render.render(write_still=True)
