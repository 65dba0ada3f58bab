# Installs and enables the facedrive add-on in a factory-fresh Blender, makes a mesh object
# of FACE.obj twice, animates one into a mesh cache and one into shape keys with the
# add-on's operator, and writes as JSON the scene's rate and frame range and both objects'
# evaluated vertices (facedrive's Y-up axes) at the requested capture frames.
#   blender --background --factory-startup --python-use-system-env --python-exit-code 1 \
#       --python run_addon.py -- ADDON.py FACE.obj CAPTURE OUT.json 0,10,20 WORK_DIR [FOV]
import json
import os
import sys

import bpy
import numpy as np

args = sys.argv[sys.argv.index("--") + 1:]
addon, face, capture, out, frames, work = args[:6]
fov = float(args[6]) if len(args) > 6 else 45.0  # a video's camera, as the panel's field sets it
frames = [int(k) for k in frames.split(",")]
bpy.ops.wm.read_factory_settings(use_empty=True)
bpy.ops.preferences.addon_install(filepath=addon)
bpy.ops.preferences.addon_enable(module="facedrive_addon")
import facedrive  # noqa: E402  (the system Python's, as the add-on imports it)
import facedrive_addon  # noqa: E402

mesh = facedrive.read_mesh(face)
scene = bpy.context.scene
objects = {}
for output in ("MESH_CACHE", "SHAPE_KEYS"):
    data = bpy.data.meshes.new(output)
    data.from_pydata(facedrive_addon.to_blender(mesh.vertices).tolist(), [], mesh.triangles.tolist())
    obj = bpy.data.objects.new(output, data)
    scene.collection.objects.link(obj)
    objects[output] = obj
bpy.ops.wm.save_as_mainfile(filepath=os.path.join(work, "scene.blend"))  # the add-on works beside it
for output, obj in objects.items():
    bpy.context.view_layer.objects.active = obj
    result = bpy.ops.facedrive.animate(filepath=capture, output=output, fov=fov)
    assert result == {"FINISHED"}, (output, result)

report = {"fps": scene.render.fps, "fps_base": scene.render.fps_base, "frame_start": scene.frame_start, "frame_end": scene.frame_end,
          "modifiers": [m.type for m in objects["MESH_CACHE"].modifiers],
          "shape_keys": len(objects["SHAPE_KEYS"].data.shape_keys.key_blocks), "positions": {}}
for output, obj in objects.items():
    report["positions"][output] = {}
    for k in frames:
        scene.frame_set(scene.frame_start + k)
        evaluated = obj.evaluated_get(bpy.context.evaluated_depsgraph_get())
        data = evaluated.to_mesh()
        co = np.empty(len(data.vertices) * 3, dtype=np.float32)
        data.vertices.foreach_get("co", co)
        evaluated.to_mesh_clear()
        report["positions"][output][str(k)] = facedrive_addon.to_facedrive(co.reshape(-1, 3).astype(np.float64)).tolist()
with open(out, "w") as f:
    json.dump(report, f)
