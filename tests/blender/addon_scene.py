# What the add-on's Blender scripts share: a factory-fresh Blender with the add-on
# installed and enabled, mesh objects of a face, and an object's evaluated vertices.
import bpy
import numpy as np


def start(addon):
    """Factory settings, the add-on installed from `addon` and enabled; returns the
    facedrive module (the system Python's, as the add-on imports it) and the add-on's."""
    bpy.ops.wm.read_factory_settings(use_empty=True)
    bpy.ops.preferences.addon_install(filepath=addon)
    bpy.ops.preferences.addon_enable(module="facedrive_addon")
    import facedrive
    import facedrive_addon
    return facedrive, facedrive_addon


def face_object(facedrive_addon, mesh, name):
    """A mesh object `name` of facedrive's `mesh` (Y-up), linked into the scene."""
    data = bpy.data.meshes.new(name)
    data.from_pydata(facedrive_addon.to_blender(mesh.vertices).tolist(), [], mesh.triangles.tolist())
    obj = bpy.data.objects.new(name, data)
    bpy.context.scene.collection.objects.link(obj)
    return obj


def evaluated_positions(facedrive_addon, obj):
    """`obj`'s vertices at the current frame, modifiers and shape keys applied, in facedrive's axes."""
    evaluated = obj.evaluated_get(bpy.context.evaluated_depsgraph_get())
    data = evaluated.to_mesh()
    co = np.empty(len(data.vertices) * 3, dtype=np.float32)
    data.vertices.foreach_get("co", co)
    evaluated.to_mesh_clear()
    return facedrive_addon.to_facedrive(co.reshape(-1, 3).astype(np.float64))
