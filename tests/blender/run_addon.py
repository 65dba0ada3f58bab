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

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import addon_scene  # noqa: E402

args = sys.argv[sys.argv.index("--") + 1:]
addon, face, capture, out, frames, work = args[:6]
fov = float(args[6]) if len(args) > 6 else 45.0  # a video's camera, as the panel's field sets it
frames = [int(k) for k in frames.split(",")]
facedrive, facedrive_addon = addon_scene.start(addon)
mesh = facedrive.read_mesh(face)
scene = bpy.context.scene
objects = {output: addon_scene.face_object(facedrive_addon, mesh, output) for output in ("MESH_CACHE", "SHAPE_KEYS")}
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
        report["positions"][output][str(k)] = addon_scene.evaluated_positions(facedrive_addon, obj).tolist()
with open(out, "w") as f:
    json.dump(report, f)
