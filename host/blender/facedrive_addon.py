"""facedrive for Blender: animate the active mesh from a marker capture.

Object > facedrive: Animate from Capture. The mesh is rigged from the capture's neutral
frame (its markers aligned to the mesh and put on its nearest vertices, units inferred),
the whole capture is animated by facedrive (the `facedrive` Python module, which Debian's
Blender imports from the system Python), and the result goes onto the object as a mesh
cache (a PC2 file beside the .blend, read by a Mesh Cache modifier) or as shape keys (one
per frame, keyed), with the scene's frame rate set to the capture's; or the head's own
shape keys become the basis and are keyed per frame (a head without any given a
template's, carried across). A video (MP4, MOV, MKV, WebM, AVI) is a capture too: the mesh
gets a rig for videos (the 68 facial landmarks found on renders of it) and the video is
tracked and lifted onto it (facedrive's docs/VIDEO.md).

Install: Edit > Preferences > Add-ons > Install... and pick this file, or
    blender --background --python-expr "import bpy; bpy.ops.preferences.addon_install(filepath='facedrive_addon.py'); bpy.ops.preferences.addon_enable(module='facedrive_addon'); bpy.ops.wm.save_userpref()"
"""

bl_info = {
    "name": "facedrive",
    "author": "facedrive",
    "version": (0, 2, 0),
    "blender": (3, 4, 0),
    "location": "View3D > Object > facedrive: Animate from Capture",
    "description": "Animates a face mesh from sparse facial motion-capture markers (C3D, TRC, CSV) or a video",
    "category": "Animation",
}

import os
import re
import shutil
import tempfile

import bpy
import numpy as np
from bpy.props import EnumProperty, FloatProperty, StringProperty
from bpy_extras.io_utils import ImportHelper

# facedrive works Y-up (glTF, three.js, Maya, OBJ as Blender writes it); Blender is Z-up.
# Blender (x, y, z) is facedrive (x, z, -y).


def to_facedrive(points):
    return np.stack([points[:, 0], points[:, 2], -points[:, 1]], axis=1)


def to_blender(points):
    return np.stack([points[..., 0], -points[..., 2], points[..., 1]], axis=-1)


def write_obj(mesh, path, points=None):
    """The mesh's vertices (Y-up, Blender's order; or `points`, facedrive's axes) and its
    triangles as OBJ."""
    if points is None:
        vertices = np.empty(len(mesh.vertices) * 3, dtype=np.float32)
        mesh.vertices.foreach_get("co", vertices)
        points = to_facedrive(vertices.reshape(-1, 3).astype(np.float64))
    mesh.calc_loop_triangles()
    triangles = np.empty(len(mesh.loop_triangles) * 3, dtype=np.int32)
    mesh.loop_triangles.foreach_get("vertices", triangles)
    with open(path, "w") as f:
        f.writelines(f"v {x!r} {y!r} {z!r}\n" for x, y, z in points)
        f.writelines(f"f {a} {b} {c}\n" for a, b, c in triangles.reshape(-1, 3) + 1)


def empty_folder(path):
    """`path` as a new, empty folder (what an earlier run left there is gone)."""
    shutil.rmtree(path, ignore_errors=True)
    os.makedirs(path)


def work_folder(obj):
    """Beside the saved .blend (its rig and cache stay with it), else a temporary folder."""
    if bpy.data.filepath:
        folder = os.path.join(os.path.dirname(bpy.data.filepath), "facedrive_" + bpy.path.clean_name(obj.name))
        os.makedirs(folder, exist_ok=True)
        return folder
    return tempfile.mkdtemp(prefix="facedrive_")


def set_scene_rate(scene, rate_hz):
    fps = max(1, round(rate_hz))
    scene.render.fps = fps
    scene.render.fps_base = fps / rate_hz


def add_mesh_cache(obj, pc2, first_frame):
    modifier = obj.modifiers.get("facedrive") or obj.modifiers.new("facedrive", "MESH_CACHE")
    modifier.cache_format = "PC2"
    modifier.filepath = pc2
    modifier.frame_start = first_frame  # the cache's frame 0 at the scene's first frame
    modifier.time_mode = "FRAME"
    modifier.play_mode = "SCENE"
    # The cache is Y-up, in facedrive's axes: file (x, y, z) to Blender's (x, -z, y). Blender
    # 3.4's modifier reads these two as that mapping (tests/python/test_blender.py checks it).
    modifier.forward_axis = "POS_Z"
    modifier.up_axis = "NEG_Y"
    return modifier


def is_frame_key(key):
    """One of the keys add_shape_keys made (facedrive_0000, ...)."""
    return re.fullmatch(r"facedrive_\d{4}", key.name) is not None


def add_shape_keys(obj, positions, first_frame):
    """One shape key per frame, at 1 on its frame and 0 on the frames beside it (an earlier
    run's replaced)."""
    if obj.data.shape_keys is None:
        obj.shape_key_add(name="Basis", from_mix=False)
    for key in [k for k in obj.data.shape_keys.key_blocks if is_frame_key(k)]:
        obj.shape_key_remove(key)
    for k, frame in enumerate(positions):
        key = obj.shape_key_add(name=f"facedrive_{k:04d}", from_mix=False)
        key.data.foreach_set("co", frame.astype(np.float32).ravel())
        for f, value in ((first_frame + k - 1, 0.0), (first_frame + k, 1.0), (first_frame + k + 1, 0.0)):
            key.value = value
            key.keyframe_insert("value", frame=f)


def own_shape_keys(obj):
    """The object's shape keys other than its Basis and the per-frame keys facedrive made."""
    keys = obj.data.shape_keys
    return [] if keys is None else [k for k in keys.key_blocks if k != keys.reference_key and not is_frame_key(k)]


def write_shape_keys(obj, folder):
    """Each shape key as an OBJ of the mesh with its positions (facedrive's folder basis);
    returns the file stems in order and the keys' positions (Y-up), (K, V, 3)."""
    empty_folder(folder)
    stems, shapes = [], []
    for key in own_shape_keys(obj):
        co = np.empty(len(key.data) * 3, dtype=np.float32)
        key.data.foreach_get("co", co)
        stem = re.sub(r"[^A-Za-z0-9_.-]", "_", key.name) or "key"
        while stem in stems:  # names that clean to the same file
            stem += "_"
        stems.append(stem)
        shapes.append(to_facedrive(co.reshape(-1, 3).astype(np.float64)))
        write_obj(obj.data, os.path.join(folder, stem + ".obj"), shapes[-1])
    return stems, np.array(shapes)


def add_transferred_keys(facedrive, obj, folder):
    """The shapes `facedrive.transfer` wrote to `folder` (an OBJ each) as the object's own,
    named shape keys."""
    if obj.data.shape_keys is None:
        obj.shape_key_add(name="Basis", from_mix=False)
    for name in sorted(os.listdir(folder)):
        stem, extension = os.path.splitext(name)
        if extension.lower() != ".obj":
            continue
        key = obj.shape_key_add(name=stem, from_mix=False)
        key.data.foreach_set("co", to_blender(facedrive.read_mesh(os.path.join(folder, name)).vertices).astype(np.float32).ravel())


def key_values(obj, names_by_stem, stems, weights, first_frame):
    """Each of the object's shape keys keyed to its weight on every frame."""
    keys = obj.data.shape_keys
    keys.animation_data_create()
    action = keys.animation_data.action or bpy.data.actions.new(obj.name + "_facedrive")
    keys.animation_data.action = action
    frames = first_frame + np.arange(len(weights), dtype=np.float32)
    for column, stem in enumerate(stems):
        path = f'key_blocks["{bpy.utils.escape_identifier(names_by_stem[stem])}"].value'
        curve = action.fcurves.find(path) or action.fcurves.new(path)
        curve.keyframe_points.clear()
        curve.keyframe_points.add(len(weights))
        curve.keyframe_points.foreach_set("co", np.stack([frames, weights[:, column].astype(np.float32)], axis=1).ravel())
        for point in curve.keyframe_points:
            point.interpolation = "LINEAR"
        curve.update()


def animate_object(obj, capture, output, method, backend, scene, fov=45.0, template=""):
    """Rigs and animates `obj` from the capture file (a video's camera `fov` degrees
    vertically; a head without shape keys of its own given `template`'s, carried across);
    returns (frames, the report's line)."""
    import facedrive  # the system Python's, or one the user installed into Blender's

    folder = work_folder(obj)
    mesh_path = os.path.join(folder, "face.obj")
    write_obj(obj.data, mesh_path)
    rig_path = os.path.join(folder, "rig.json")
    own = output in ("OWN_KEYS", "OWN_KEYS_ONLY")
    if own and not own_shape_keys(obj):
        if not template:
            raise facedrive.Error(f"{obj.name} has no shape keys of its own to drive: give a Template (a head with shapes, "
                                  "e.g. a .glb with morph targets) to carry onto it, or choose another output")
        transferred = os.path.join(folder, "transferred")
        shutil.rmtree(transferred, ignore_errors=True)
        facedrive.transfer(bpy.path.abspath(template), mesh_path, transferred)  # a folder of OBJ shapes, named
        add_transferred_keys(facedrive, obj, transferred)
    shapes = os.path.join(folder, "shapes") if own else None
    if own:  # the object's own shape keys are the rig's basis
        stems, keyed_positions = write_shape_keys(obj, shapes)
        names = {stem: key.name for stem, key in zip(stems, own_shape_keys(obj))}
    video = facedrive.is_video(capture)
    if video:  # its 68 facial landmarks found on renders of the mesh
        report = facedrive.rig(mesh_path, video=capture, out=rig_path, blendshapes=shapes)
    else:
        report = facedrive.rig(mesh_path, capture, rig_path, blendshapes=shapes)
    rig = facedrive.load_rig(rig_path)
    if own:
        method = "BLENDSHAPES_ONLY" if output == "OWN_KEYS_ONLY" else "BLENDSHAPES"
    cache = os.path.join(folder, "face.pc2") if output == "MESH_CACHE" else None
    take = facedrive.animate(rig, capture, out=cache, method=None if method == "DEFAULT" else method.lower().replace("_", "-"),
                             backend=backend.lower(), fov=fov if video else None)
    if take.rate_hz:
        set_scene_rate(scene, take.rate_hz)
    scene.frame_end = scene.frame_start + len(take.positions) - 1
    if output == "MESH_CACHE":
        add_mesh_cache(obj, cache, scene.frame_start)
    elif own:
        order = [rig.shape_names.index(stem) for stem in stems]  # the rig's basis order to the keys'
        weights = take.weights[:, order]
        key_values(obj, names, stems, weights, scene.frame_start)
        if output == "OWN_KEYS":  # what the shapes leave (the face through every marker): a corrective key per frame
            rest = facedrive.read_mesh(mesh_path).vertices
            shaped = rest + np.einsum("fk,kvc->fvc", weights.astype(np.float64), keyed_positions - rest)
            add_shape_keys(obj, to_blender(rest + (take.positions - shaped)), scene.frame_start)
    else:
        add_shape_keys(obj, to_blender(take.positions), scene.frame_start)
    line = (f"facedrive: {len(take.positions)} frames, {len(report.features)} features, method {take.method}, "
            f"mesh {report.units} ({report.units_how})")
    return len(take.positions), line


class FACEDRIVE_OT_animate(bpy.types.Operator, ImportHelper):
    """Rig the active mesh from a capture's neutral frame (or for a video) and animate it from the whole capture"""
    bl_idname = "facedrive.animate"
    bl_label = "facedrive: Animate from Capture"
    bl_options = {"REGISTER", "UNDO"}

    filter_glob: StringProperty(default="*.c3d;*.trc;*.csv;*.mp4;*.mov;*.mkv;*.webm;*.avi;*.m4v", options={"HIDDEN"})
    output: EnumProperty(name="Output", items=[
        ("MESH_CACHE", "Mesh cache", "A PC2 point cache beside the .blend, read by a Mesh Cache modifier"),
        ("SHAPE_KEYS", "Shape keys", "One shape key per frame, keyed (kept in the .blend; heavy for long takes)"),
        ("OWN_KEYS", "Its own shape keys", "The object's shape keys are the basis and are keyed per frame; what they leave "
         "(the face passing through every marker) in one corrective shape key per frame"),
        ("OWN_KEYS_ONLY", "Its own shape keys only", "The object's shape keys keyed per frame, nothing else (blendshapes-only)"),
    ], default="MESH_CACHE")
    method: EnumProperty(name="Method", items=[
        ("DEFAULT", "Default", "The face's own expressions where the rig has them, else biharmonic"),
        ("BIHARMONIC", "Biharmonic", ""), ("HYBRID", "Hybrid (the paper's)", ""),
        ("BLENDSHAPES", "Blendshapes", ""), ("BLENDSHAPES_ONLY", "Blendshapes only", ""),
    ], default="DEFAULT")
    backend: EnumProperty(name="Evaluator", items=[("CPU", "CPU", ""), ("VULKAN", "Vulkan", "")], default="CPU")
    template: StringProperty(name="Template", subtype="FILE_PATH",
                             description="For a head without shape keys: a head with shapes (a .glb with morph targets) whose "
                             "shapes facedrive transfer carries onto it as real, named shape keys")
    fov: FloatProperty(name="Field of view", description="A video's camera: its vertical field of view in degrees (a webcam's 45; "
                       "facedrive's renders 28.65)", default=45.0, min=1.0, max=170.0)

    @classmethod
    def poll(cls, context):
        return context.active_object is not None and context.active_object.type == "MESH"

    def execute(self, context):
        try:
            import facedrive
        except ImportError as e:
            self.report({"ERROR"}, f"facedrive: the Python module is not installed where Blender's Python finds it ({e})")
            return {"CANCELLED"}
        try:
            _, line = animate_object(context.active_object, self.filepath, self.output, self.method, self.backend, context.scene, self.fov,
                                     self.template)
        except facedrive.Error as e:
            self.report({"ERROR"}, f"facedrive: {e}")
            return {"CANCELLED"}
        except (OSError, ValueError) as e:  # a folder that cannot be written, a file that is not what it says
            self.report({"ERROR"}, f"facedrive: {type(e).__name__}: {e}")
            return {"CANCELLED"}
        self.report({"INFO"}, line)
        return {"FINISHED"}


def menu(self, context):
    self.layout.operator(FACEDRIVE_OT_animate.bl_idname)


def register():
    bpy.utils.register_class(FACEDRIVE_OT_animate)
    bpy.types.VIEW3D_MT_object.append(menu)


def unregister():
    bpy.types.VIEW3D_MT_object.remove(menu)
    bpy.utils.unregister_class(FACEDRIVE_OT_animate)
