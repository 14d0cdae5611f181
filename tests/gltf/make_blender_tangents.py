"""Writes blender/tangents.gltf (+ .bin, flat_normal.png): MikkTSpace tangents as Blender's own
glTF exporter computes and writes them, the independent check of lightpack's tangents
(tests/unit/gltf_test.cpp strips TANGENT, recomputes, compares). Suzanne (smooth, the UVs of her
left half mirrored, so w = -1 there) and a torus, each with a normal map; both triangulated first,
so that Blender's MikkTSpace sees the triangles the file carries (on quads it splits each its own way).
Run with Debian's blender (not a test dependency: the files are committed):
  blender -b --factory-startup --python tests/gltf/make_blender_tangents.py"""
import os
import bpy

out = os.path.join(os.path.dirname(os.path.abspath(__file__)), "blender", "tangents.gltf")
os.makedirs(os.path.dirname(out), exist_ok=True)
bpy.ops.wm.read_factory_settings(use_empty=True)

image = bpy.data.images.new("flat_normal", 4, 4)
image.pixels = [0.5, 0.5, 1.0, 1.0] * 16
image.filepath_raw = os.path.join(os.path.dirname(out), "flat_normal.png")
image.file_format = "PNG"
image.save()

material = bpy.data.materials.new("normal_mapped")
material.use_nodes = True
nodes, links = material.node_tree.nodes, material.node_tree.links
texture = nodes.new("ShaderNodeTexImage")
texture.image = image
image.colorspace_settings.name = "Non-Color"
normal_map = nodes.new("ShaderNodeNormalMap")
links.new(texture.outputs["Color"], normal_map.inputs["Color"])
links.new(normal_map.outputs["Normal"], nodes["Principled BSDF"].inputs["Normal"])

bpy.ops.mesh.primitive_monkey_add(location=(-1.5, 0, 0))
bpy.ops.object.shade_smooth()
monkey = bpy.context.object.data
for polygon in monkey.polygons:
    if polygon.center.x < 0:
        for loop in polygon.loop_indices:
            uv = monkey.uv_layers.active.data[loop].uv
            uv.x = 1 - uv.x
bpy.ops.mesh.primitive_torus_add(location=(1.5, 0, 0), generate_uvs=True)
bpy.ops.object.shade_smooth()
for obj in bpy.data.objects:
    obj.data.materials.append(material)
    modifier = obj.modifiers.new("triangulate", "TRIANGULATE")
    modifier.quad_method, modifier.keep_custom_normals = "FIXED", True

bpy.ops.export_scene.gltf(filepath=out, export_format="GLTF_SEPARATE", export_apply=True, export_tangents=True, export_normals=True,
                          export_texcoords=True, export_materials="EXPORT", export_cameras=False, export_lights=False)
