# Imports a .glb with the glTF importer that Blender bundles and writes, as JSON, the
# scene's frame rate, the frame of every key of the shape-key animation, and the mesh's
# vertex positions (glTF axes, metres) at the requested samples of the animation.
#   blender --background --factory-startup --python-exit-code 1 --python import_glb.py -- FACE.glb OUT.json 0,10,20
import json
import sys

import numpy

# Blender 3.4's importer still calls numpy.bool, which numpy 1.24 removed.
if not hasattr(numpy, "bool"):
    numpy.bool = bool

import bpy  # noqa: E402

glb, out, samples = sys.argv[sys.argv.index("--") + 1:][:3]
samples = [int(s) for s in samples.split(",")]
bpy.ops.wm.read_factory_settings(use_empty=True)
bpy.ops.import_scene.gltf(filepath=glb)
mesh = next(o for o in bpy.context.scene.objects if o.type == "MESH")
keys = mesh.data.shape_keys
curves = keys.animation_data.action.fcurves
key_frames = sorted({round(p.co.x, 6) for c in curves for p in c.keyframe_points})
scene = bpy.context.scene
positions = []
for k in samples:
    frame = key_frames[k]
    scene.frame_set(int(frame), subframe=frame - int(frame))
    evaluated = mesh.evaluated_get(bpy.context.evaluated_depsgraph_get())
    data = evaluated.to_mesh()
    world = mesh.matrix_world
    flat = []
    for v in data.vertices:
        p = world @ v.co
        flat += [p.x, p.z, -p.y]  # Blender's Z up back to glTF's Y up
    evaluated.to_mesh_clear()
    positions.append(flat)
ranges = [[kb.slider_min, kb.slider_max] for kb in keys.key_blocks[1:]]
with open(out, "w") as f:
    json.dump({"fps": scene.render.fps / scene.render.fps_base, "key_frames": key_frames, "shape_keys": len(keys.key_blocks) - 1,
               "shape_key_names": [kb.name for kb in keys.key_blocks[1:]],
               "slider_ranges": ranges, "vertex_count": len(mesh.data.vertices), "positions": positions}, f)
