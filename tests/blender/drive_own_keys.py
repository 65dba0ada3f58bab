# Installs and enables the facedrive add-on in a factory-fresh Blender, makes a mesh object
# of FACE.obj with a shape key per OBJ of SHAPES (as an artist's head carries its own), and
# drives its own keys with the add-on's operator twice: with what they leave in corrective
# keys (OWN_KEYS) and the keys alone (OWN_KEYS_ONLY); and a third object without keys
# (TRANSFERRED), given TEMPLATE's shapes by the operator's transfer, then driven as OWN_KEYS.
# Writes as JSON, per object, the keys' values and the evaluated vertices (facedrive's Y-up
# axes) at the requested capture frames.
#   blender --background --factory-startup --python-use-system-env --python-exit-code 1 \
#       --python drive_own_keys.py -- ADDON.py FACE.obj SHAPES TEMPLATE.glb CAPTURE OUT.json 0,10,20 WORK_DIR
import json
import os
import sys

import bpy
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import addon_scene  # noqa: E402

addon, face, shapes, template, capture, out, frames, work = sys.argv[sys.argv.index("--") + 1:][:8]
frames = [int(k) for k in frames.split(",")]
facedrive, facedrive_addon = addon_scene.start(addon)
mesh = facedrive.read_mesh(face)
scene = bpy.context.scene
objects = {}
for output in ("OWN_KEYS", "OWN_KEYS_ONLY", "TRANSFERRED"):
    obj = objects[output] = addon_scene.face_object(facedrive_addon, mesh, output)
    if output == "TRANSFERRED":
        continue
    obj.shape_key_add(name="Basis", from_mix=False)
    for name in sorted(os.listdir(shapes)):
        key = obj.shape_key_add(name="shape " + os.path.splitext(name)[0], from_mix=False)  # a name no file may carry
        key.data.foreach_set("co", facedrive_addon.to_blender(facedrive.read_mesh(os.path.join(shapes, name)).vertices).astype(np.float32).ravel())
bpy.ops.wm.save_as_mainfile(filepath=os.path.join(work, "scene.blend"))  # the add-on works beside it
for output, obj in objects.items():
    bpy.context.view_layer.objects.active = obj
    if output == "TRANSFERRED":
        result = bpy.ops.facedrive.animate(filepath=capture, output="OWN_KEYS", template=template)
    else:
        result = bpy.ops.facedrive.animate(filepath=capture, output=output)
    assert result == {"FINISHED"}, (output, result)

# Asked to drive keys it does not have, with no template: refused in the UI, nothing added.
bare = addon_scene.face_object(facedrive_addon, mesh, "NO_KEYS")
bpy.context.view_layer.objects.active = bare
try:  # an operator that reports an error raises it to a script (the UI shows it in the status bar)
    bpy.ops.facedrive.animate(filepath=capture, output="OWN_KEYS")
    refused = ""
except RuntimeError as e:
    refused = str(e)
report = {"frame_start": scene.frame_start, "frame_end": scene.frame_end, "objects": {},
          "refused": refused, "bare_keys": bare.data.shape_keys is not None}
for output, obj in objects.items():
    keys = [k for k in obj.data.shape_keys.key_blocks if k != obj.data.shape_keys.reference_key]
    entry = {"modifiers": [m.type for m in obj.modifiers], "keys": [k.name for k in keys], "values": {}, "positions": {}}
    for k in frames:
        scene.frame_set(scene.frame_start + k)
        entry["values"][str(k)] = [key.value for key in keys]
        entry["positions"][str(k)] = addon_scene.evaluated_positions(facedrive_addon, obj).tolist()
    report["objects"][output] = entry
with open(out, "w") as f:
    json.dump(report, f)
