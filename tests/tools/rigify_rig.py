"""Run by Blender's Python (.venv-blender): build one of Rigify's quadruped metarigs, give it a
skinned mesh (a box along every deform bone, moved by its bone, the corners at its head a little
by the bone above too; a UV map and one material of a plain colour), export it to glb, generate
the Rigify rig from it, bind the mesh to the rig's DEF- bones and export that rig too, deform
bones only, as a game developer would hand either to quadbake.

    python rigify_rig.py KIND METARIG.glb DEFORM.glb   (KIND: horse, wolf, cat, basic_quadruped)
"""

import sys

import bpy  # first: Blender's own modules below come with it
import addon_utils  # noqa: E402
import bmesh  # noqa: E402
from mathutils import Vector  # noqa: E402

# The mesh's colour (linear RGBA), as Blender's glTF exporter writes it in baseColorFactor.
COAT_RGBA = (0.42, 0.25, 0.12, 1.0)
kind, metarig_path, deform_path = sys.argv[-3:]
bpy.ops.wm.read_factory_settings(use_empty=True)
addon_utils.enable("rigify", default_set=True)
getattr(bpy.ops.object, f"armature_{kind}_metarig_add")()
metarig = bpy.context.object

# One box per deform bone, a quarter of its length thick, in that bone's vertex group.
mesh = bpy.data.meshes.new("body")
body = bpy.data.objects.new("body", mesh)
bpy.context.collection.objects.link(body)
built = bmesh.new()
groups = []
for bone in metarig.data.bones:
    if not bone.use_deform:
        continue
    head, tail = Vector(bone.head_local), Vector(bone.tail_local)
    along = tail - head
    width = max(0.25 * along.length, 0.01)
    side = along.cross(Vector((0, 0, 1)))
    if side.length < 1e-6:
        side = along.cross(Vector((1, 0, 0)))
    side = side.normalized() * width / 2
    up = side.cross(along).normalized() * width / 2
    corners = [built.verts.new(point + s * side + u * up)
               for point in (head, tail) for s in (-1, 1) for u in (-1, 1)]
    for face in ((0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4),
                 (1, 5, 7, 3)):
        built.faces.new([corners[i] for i in face])
    groups.append((bone.name, len(built.verts) - 8))
# Each box face's corners at the corners of the unit square: a UV map a texture could use.
uv_layer = built.loops.layers.uv.new("UVMap")
for face in built.faces:
    for loop, corner in zip(face.loops, ((0, 0), (1, 0), (1, 1), (0, 1))):
        loop[uv_layer].uv = corner
built.to_mesh(mesh)
built.free()
coat = bpy.data.materials.new("coat")
coat.use_nodes = True
shader = coat.node_tree.nodes["Principled BSDF"]
shader.inputs["Base Color"].default_value = COAT_RGBA
shader.inputs["Metallic"].default_value = 0.0
shader.inputs["Roughness"].default_value = 0.8
mesh.materials.append(coat)
for name, first in groups:
    group = body.vertex_groups.new(name=name)
    group.add(list(range(first, first + 8)), 1.0, "REPLACE")
# The four corners at each bone's head also follow the deform bone above it, a little (Blender
# exports them weighted 0.8 / 0.2): two influences a vertex there, as a smooth skin has.
for name, first in groups:
    parent = metarig.data.bones[name].parent
    if parent is not None and parent.use_deform:
        body.vertex_groups[parent.name].add(list(range(first, first + 4)), 0.25, "ADD")
modifier = body.modifiers.new("armature", "ARMATURE")
modifier.object = metarig
body.parent = metarig


def export(path: str, deform_only: bool) -> None:
    bpy.ops.export_scene.gltf(filepath=path, export_format="GLB", export_animations=False,
                              export_def_bones=deform_only, export_apply=False)


export(metarig_path, False)
bpy.context.view_layer.objects.active = metarig
metarig.select_set(True)
bpy.ops.pose.rigify_generate()
rig = next(obj for obj in bpy.data.objects if obj.type == "ARMATURE" and obj is not metarig)
for group in body.vertex_groups:
    group.name = f"DEF-{group.name}"
modifier.object = rig
body.parent = rig
bpy.data.objects.remove(metarig)
for widget in [obj for obj in bpy.data.objects if obj.name.startswith("WGT-")]:
    bpy.data.objects.remove(widget)  # Rigify's control shapes: not part of the character
export(deform_path, True)
print("QUADBAKE_RIGIFY", rig.name, len([b for b in rig.data.bones if b.use_deform]))
