"""facedrive: a 3D face mesh animated from sparse facial motion-capture markers.

The engine of the `facedrive` command line, from Python: read meshes, captures and
blendshape bases; make, bake and load rigs; animate a whole capture into a
``(frames, vertices, 3)`` float32 array (and any file the command line writes) or frame
by frame; compare with dense truth; animate a library of takes on Dask (`batch`).
Arrays come back as numpy views of facedrive's own memory (no copies); arrays go in
through the buffer protocol.

    import facedrive
    report = facedrive.rig("face.obj", "take.c3d", "rig.json")
    rig = facedrive.load_rig("rig.json")
    take = facedrive.animate(rig, "take.c3d")
    take.positions.shape   # (frames, vertices, 3)

Errors raise facedrive.Error with the library's message; a message about one argument
starts with its keyword ("mocap_units: ...").
"""

from __future__ import annotations

import os
from dataclasses import dataclass, field
from typing import Dict, List, Mapping, Optional, Sequence, Tuple, Union

import numpy as np

from . import _facedrive
from ._facedrive import COARSE_VERTICES, Error
from ._batch import BatchSummary, batch

__version__: str = _facedrive.__version__
Error.__module__ = "facedrive"  # raised as facedrive.Error
Error.__doc__ = "facedrive's error: the library's message, naming the source, the place and the problem."

PathLike = Union[str, "os.PathLike[str]"]

__all__ = [
    "Error", "Mesh", "Capture", "Blendshapes", "PointCache", "Weights", "RigReport", "TransferReport", "BakeReport", "Rig",
    "Animation", "Animator", "Fidelity", "read_mesh", "read_capture", "write_capture", "read_blendshapes",
    "read_point_cache", "read_weights", "rig", "transfer", "bake", "load_rig", "animate", "compare_with_truth", "METHODS",
    "COARSE_VERTICES", "Landmarks", "track", "is_video", "batch", "BatchSummary",
]

#: COARSE_VERTICES: a head of more surface points has its precompute solved on a
#: simplified copy of this many (the default of bake's and load_rig's coarse_vertices).

#: Every deformation method's name.
METHODS: Tuple[str, ...] = ("biharmonic", "hybrid", "pbw", "rbf", "grbf", "blendshapes", "blendshapes-only")


def _path(p: Optional[PathLike]) -> str:
    return "" if p is None else os.fspath(p)


def _array(buffer) -> np.ndarray:
    """A numpy view of a facedrive buffer (it keeps the buffer alive)."""
    return np.asarray(buffer)


@dataclass
class Mesh:
    """A triangle mesh: vertices (V, 3) float64 and triangles (T, 3) int32, 0-based."""
    vertices: np.ndarray
    triangles: np.ndarray


@dataclass
class Capture:
    """Marker positions per frame, (frames, markers, 3) float64, NaN where a sample is missing."""
    labels: List[str]
    positions: np.ndarray
    rate_hz: Optional[float]
    units: Optional[str]
    first_frame: int = 0
    warnings: List[str] = field(default_factory=list)

    def track(self, label: str) -> np.ndarray:
        """One marker's (frames, 3) track."""
        return self.positions[:, self.labels.index(label), :]


@dataclass
class Landmarks:
    """A video's 68 facial landmarks (iBUG 300-W order and names), (frames, 68, 2) float64
    pixels from the top-left corner, NaN where no face was found; each frame's time."""
    labels: List[str]
    points: np.ndarray
    times: List[float]
    width: int
    height: int
    rate_hz: float
    fov_degrees: float
    frames_without_face: int
    seconds: float


@dataclass
class Blendshapes:
    """A basis: per shape, every vertex's offset from the rest mesh, (K, V, 3) float64."""
    names: List[str]
    deltas: np.ndarray


@dataclass
class PointCache:
    """A PC2 point cache: positions (frames, V, 3) float32."""
    positions: np.ndarray
    start_frame: float
    sample_rate: float


@dataclass
class Weights:
    """Blendshape weights per frame, (frames, K) float64; times in seconds (may be empty)."""
    names: List[str]
    times: List[float]
    weights: np.ndarray


@dataclass
class RigReport:
    """What `rig` decided: each feature (label, vertex, distance from the surface in mean
    marker spacings), the alignment, the units of both sides and how they were decided,
    the skull's markers, the basis."""
    path: str
    features: List[Tuple[str, int, float]]
    off_skin: List[Tuple[str, float]]
    marker_spacing: float
    rotation: np.ndarray
    scale: float
    scale_over_units: float
    translation: List[float]
    starts_tried: int
    units: str
    units_how: str
    mocap_units: str
    mocap_units_how: str
    stabilize: List[str]
    stabilize_how: str
    warnings: List[str]
    blendshapes: Optional[str]
    shapes: int
    silent_shapes: List[str]
    transfer: Optional["TransferReport"] = None
    views_with_face: int = 0  #: a rig for videos: the renders of the head the landmarks were found on


@dataclass
class TransferReport:
    """What `transfer` did: the template's placement on the head (scale, rotation,
    translation), the fit (the share of the template that reaches the head, its median
    and 90th-percentile distance in head edge lengths), the share of the head covered,
    and per shape its largest displacement on the head and on the template (head units)."""
    names: List[str]
    template_vertices: int
    head_vertices: int
    scale: float
    rotation: np.ndarray
    translation: List[float]
    head_edge: float
    residual_edges: float
    residual_p90_edges: float
    reached: float
    covered: float
    template_magnitude: List[float]
    head_magnitude: List[float]
    seconds: float


@dataclass
class BakeReport:
    vertices: int
    features: int
    shapes: int
    precompute: str
    precompute_s: float
    bytes: int


@dataclass
class Animation:
    """A whole take: vertex positions (frames, V, 3) float32; the blendshape weights
    (frames, K) float32 of a blendshape method, else None; the feature positions the plan
    made of the capture (frames, features, 3) float64, rig units, NaN where missing."""
    positions: np.ndarray
    weights: Optional[np.ndarray]
    features: np.ndarray
    rate_hz: Optional[float]
    method: str
    alpha: float
    blend_strength: Optional[float]
    notices: List[str]
    implausible_frames: List[int]
    max_displacement: float
    mocap_units: str
    stabilize: List[str]
    cleaning: Dict[str, Any]
    evaluator: str
    validation_messages: List[str]


@dataclass
class Fidelity:
    """Predicted frames against dense truth: figures over all vertices and over those that
    move (unexplained motion: 0 perfect, 1 no better than the rest pose), and each
    vertex's RMS error over the frames."""
    all: Dict[str, float]
    moving: Dict[str, float]
    vertex_rms: np.ndarray


def read_mesh(path: PathLike) -> Mesh:
    """A mesh from an OBJ or glTF (.glb, .gltf) file."""
    d = _facedrive.read_mesh(_path(path))
    return Mesh(_array(d["vertices"]), _array(d["triangles"]))


def read_capture(path: PathLike) -> Capture:
    """A marker capture from a C3D, TRC or CSV file."""
    d = _facedrive.read_capture(_path(path))
    return Capture(d["labels"], _array(d["positions"]), d["rate_hz"], d["units"], d["first_frame"], d["warnings"])


def write_capture(capture: Capture, path: PathLike) -> None:
    """Writes a capture as CSV or TRC (by the extension), atomically; NaN is a missing sample."""
    _facedrive.write_capture(list(capture.labels), np.asarray(capture.positions), _path(path), capture.rate_hz, capture.units or "")


def read_blendshapes(path: PathLike, mesh: PathLike) -> Blendshapes:
    """The blendshapes at `path` (a glTF file with morph targets, or a folder of OBJ
    shapes) for the mesh at `mesh`."""
    d = _facedrive.read_blendshapes(_path(path), _path(mesh))
    return Blendshapes(d["names"], _array(d["deltas"]))


def read_point_cache(path: PathLike) -> PointCache:
    """A PC2 point cache (`animate`'s .pc2, or dense truth)."""
    d = _facedrive.read_point_cache(_path(path))
    return PointCache(_array(d["positions"]), d["start_frame"], d["sample_rate"])


def read_weights(path: PathLike) -> Weights:
    """Blendshape weights: animate's weights CSV, or a glTF file's morph-target animation."""
    d = _facedrive.read_weights(_path(path))
    return Weights(d["names"], d["times"], _array(d["weights"]))


def _joined(value: Union[None, str, Sequence[str]]) -> str:
    """A list option as the library takes it: a string as it is, names comma-separated, None empty."""
    if value is None:
        return ""
    return value if isinstance(value, str) else ",".join(value)


def _transfer_report(d) -> "TransferReport":
    d["rotation"] = _array(d["rotation"])
    return TransferReport(**d)


def transfer(template: PathLike, mesh: PathLike, out: PathLike, *, template_blendshapes: Optional[PathLike] = None,
             landmarks: Optional[Sequence[Tuple[int, int]]] = None, reach: Optional[float] = None) -> TransferReport:
    """Carries the blendshapes of `template` (a glTF file with morph targets, or a mesh with
    `template_blendshapes`) onto the head `mesh`, as `facedrive transfer` does, writing
    `out` (.glb, or a folder of OBJ shapes). `landmarks`: (template vertex, head vertex)
    pairs, three or more; `reach`: how far from the fitted template its shapes hold fully."""
    return _transfer_report(_facedrive.transfer(_path(template), _path(mesh), _path(out),
                                                template_blendshapes=_path(template_blendshapes),
                                                landmarks=list(landmarks or []), reach=reach or 0.0))


def rig(mesh: PathLike, mocap: Optional[PathLike] = None, out: Optional[PathLike] = None, *,
        blendshapes: Optional[PathLike] = None, template: Optional[PathLike] = None, frame: int = 0,
        landmarks: Optional[Mapping[str, Union[int, Sequence[float]]]] = None, units: Optional[str] = None,
        mocap_units: Optional[str] = None, stabilize: Union[None, str, Sequence[str]] = None,
        rigid_tolerance_mm: float = 2.0, video: Optional[PathLike] = None) -> RigReport:
    """Makes a rig file (written atomically to `out`) as `facedrive rig` does: the capture's
    frame `frame` aligned to the mesh (searched, or from `landmarks`: label -> vertex or
    (x, y, z) in mesh units), each on-skin marker on its nearest vertex. Units (mm, cm, m)
    are inferred where not given. `stabilize`: "auto" (the most rigid set), "none", or
    labels; None: auto where a rigid set is found. `blendshapes`: a basis; None: a glTF
    mesh's own morph targets; `template`: a template whose shapes are carried onto the mesh
    (as transfer does) and become its basis, beside the rig as <rig>.shapes.glb. `video`
    instead of `mocap`: a rig for that video, its features the 68 facial landmarks found on
    renders of the mesh (as `rig --video` does)."""
    d = _facedrive.rig(_path(mesh), _path(mocap), _path(out), blendshapes=_path(blendshapes), template=_path(template), frame=frame,
                       landmarks=dict(landmarks) if isinstance(landmarks, Mapping) else landmarks, units=units or "",
                       mocap_units=mocap_units or "", stabilize=_joined(stabilize),
                       rigid_tolerance_mm=rigid_tolerance_mm, video=_path(video))
    d["rotation"] = _array(d["rotation"])
    if d["transfer"] is not None:
        d["transfer"] = _transfer_report(d["transfer"])
    return RigReport(**d)


def bake(rig: PathLike, out: PathLike, *, mesh: Optional[PathLike] = None, methods: Union[str, Sequence[str]] = "all",
         geodesics: str = "marching", pbw_weights: str = "cos", grbf_kernel: str = "multiquadric",
         biharmonic_length: float = 0.0, coarse_vertices: int = COARSE_VERTICES) -> BakeReport:
    """Runs a rig file's precompute once and writes a baked rig (.fdrig) to `out`, as
    `facedrive bake` does (the same bytes). `coarse_vertices`: a denser head is solved on
    a simplified copy of this many vertices (0: always at full resolution)."""
    d = _facedrive.bake(_path(rig), _path(out), mesh=_path(mesh), methods=_joined(methods), geodesics=geodesics,
                        pbw_weights=pbw_weights, grbf_kernel=grbf_kernel, biharmonic_length=biharmonic_length,
                        coarse_vertices=coarse_vertices)
    return BakeReport(**d)


class Rig:
    """A loaded rig (load_rig): its rest mesh, features, blendshapes and tables."""

    def __init__(self, handle: "_facedrive.Rig"):
        self._handle = handle

    path = property(lambda self: self._handle.path, doc="The rig file or baked rig it was loaded from.")
    units = property(lambda self: self._handle.units, doc="The rig's units: mm, cm or m.")
    vertex_count = property(lambda self: self._handle.vertex_count)
    feature_names = property(lambda self: self._handle.feature_names, doc="The features, in the rig's order.")
    feature_vertices = property(lambda self: self._handle.feature_vertices, doc="Each feature's vertex (0-based).")
    shape_names = property(lambda self: self._handle.shape_names, doc="The blendshapes' names (empty: none).")
    default_method = property(lambda self: self._handle.default_method,
                              doc="blendshapes where the rig has a basis, else biharmonic.")
    baked_with = property(lambda self: self._handle.baked_with, doc="A baked rig's precompute settings, else None.")
    load_seconds = property(lambda self: self._handle.load_seconds)

    @property
    def rest_positions(self) -> np.ndarray:
        """(V, 3) float64: the rest mesh's vertices."""
        return _array(self._handle.rest_positions)

    @property
    def triangles(self) -> np.ndarray:
        """(T, 3) int32."""
        return _array(self._handle.triangles)

    def supports(self, method: str) -> bool:
        """Whether the tables `method` reads were built (grbf only when asked for)."""
        return self._handle.supports(method)

    def __repr__(self) -> str:
        return f"facedrive.Rig({self.path!r}, {self.vertex_count} vertices, {len(self.feature_names)} features, " \
               f"{len(self.shape_names)} shapes)"


def load_rig(path: PathLike, *, mesh: Optional[PathLike] = None, methods: Union[None, str, Sequence[str]] = None,
             geodesics: str = "marching", pbw_weights: str = "cos", grbf_kernel: str = "multiquadric",
             biharmonic_length: float = 0.0, coarse_vertices: int = COARSE_VERTICES) -> Rig:
    """A rig file (JSON; its precompute runs now) or a baked rig (.fdrig, loaded as it is).
    `methods`: whose tables to build (default: every method but grbf); `mesh` replaces a
    rig file's mesh, or is checked against a baked rig's."""
    return Rig(_facedrive.load_rig(_path(path), mesh=_path(mesh), methods=_joined(methods), geodesics=geodesics,
                                   pbw_weights=pbw_weights, grbf_kernel=grbf_kernel,
                                   biharmonic_length=biharmonic_length, coarse_vertices=coarse_vertices))


def _rig_handle(rig: Union[Rig, PathLike]) -> "_facedrive.Rig":
    return rig._handle if isinstance(rig, Rig) else load_rig(rig)._handle


def animate(rig: Union[Rig, PathLike], mocap: PathLike, *, out: Optional[PathLike] = None,
            weights_out: Optional[PathLike] = None, method: Optional[str] = None, alpha: Optional[float] = None,
            backend: str = "cpu", validation: bool = False, label_map: Optional[Mapping[str, str]] = None,
            mocap_units: Optional[str] = None, neutral_frame: int = 0, smooth: int = 0, fps: Optional[float] = None,
            max_gap: int = 10, stabilize: Union[None, str, Sequence[str]] = None, rigid_tolerance_mm: float = 2.0,
            retarget: str = "spatial", retarget_radius: str = "centre", max_jump: float = 0.1,
            max_displacement: float = 0.25, strict: bool = False, blendshape_strength: Optional[float] = None,
            blendshape_l2: Optional[float] = None, blendshape_l1: Optional[float] = None, blendshape_temporal: float = 0.0,
            blendshape_symmetry: float = 0.0, clean: str = "repair", clean_spike: float = 2.0,
            clean_jump: float = 5.0, fov: Optional[float] = None, jaw_line: str = "exclude") -> Animation:
    """Animates the whole capture `mocap` on `rig` as `facedrive animate` does, with the
    same options under the same names (`clean`: "repair", "report" or "none"; what it found
    in `cleaning`, docs/CLEANING.md). `out` (optional) is written as the command line
    writes it: .pc2, .mdd, .glb, or a folder of OBJ frames; `weights_out` a blendshape
    method's weights as CSV. `method`: None is the rig's default. `backend`: "cpu" or
    "vulkan" (FACEDRIVE_VULKAN_DEVICE, else the first GPU, else lavapipe), `validation`
    turning the Vulkan validation layer on (its messages in validation_messages). `mocap`
    may be a video or a landmark file (`track`) on a rig made for videos (`rig(video=...)`):
    `fov` its camera's vertical field of view in degrees (None: the landmark file's, else
    45, a webcam's), `jaw_line` "exclude" (default) or "fixed". `blendshape_l2` and
    `blendshape_l1` None (default): the defaults scaled as the take's cross-validation
    chooses, as the command line does without --blendshape-l2/-l1."""
    d = _facedrive.animate(_rig_handle(rig), _path(mocap), out=_path(out), weights_out=_path(weights_out),
                           method=method or "", alpha=-1.0 if alpha is None else alpha, backend=backend,
                           validation=validation, label_map=dict(label_map or {}), mocap_units=mocap_units or "",
                           neutral_frame=neutral_frame, smooth=smooth, fps=fps or 0.0, max_gap=max_gap,
                           stabilize=_joined(stabilize), rigid_tolerance_mm=rigid_tolerance_mm, retarget=retarget,
                           retarget_radius=retarget_radius, max_jump=max_jump, max_displacement=max_displacement,
                           strict=strict, blendshape_strength=blendshape_strength, blendshape_l2=blendshape_l2,
                           blendshape_l1=blendshape_l1, blendshape_temporal=blendshape_temporal,
                           blendshape_symmetry=blendshape_symmetry, clean=clean, clean_spike=clean_spike,
                           clean_jump=clean_jump, fov=fov or 0.0, jaw_line=jaw_line)
    for key in ("positions", "features"):
        d[key] = _array(d[key])
    if d["weights"] is not None:
        d["weights"] = _array(d["weights"])
    return Animation(**d)


class Animator:
    """Frame by frame on one evaluator: feature positions in (the rig's feature order and
    units, (features, 3), NaN rows where a feature is missing), vertex positions out. A
    blendshape method's solve is warm-started from the previous frame; reset() after a
    cut."""

    def __init__(self, rig: Union[Rig, PathLike], *, method: Optional[str] = None, alpha: Optional[float] = None,
                 backend: str = "cpu", validation: bool = False, blendshape_strength: float = 1.0):
        self._animator = _facedrive.Animator(_rig_handle(rig), method=method or "",
                                             alpha=-1.0 if alpha is None else alpha, backend=backend,
                                             validation=validation, blendshape_strength=blendshape_strength)

    def evaluate(self, features, normals: bool = False):
        """(V, 3) float32 positions; with normals=True a (positions, unit normals) pair."""
        result = self._animator.evaluate(features, normals)
        if normals:
            return _array(result[0]), _array(result[1])
        return _array(result)

    @property
    def weights(self) -> np.ndarray:
        """The last frame's blendshape weights (empty without a blendshape method)."""
        return np.asarray(self._animator.weights, dtype=np.float32)

    method = property(lambda self: self._animator.method)
    evaluator = property(lambda self: self._animator.evaluator, doc='e.g. "cpu (2 threads)" or "vulkan: llvmpipe ..."')
    validation_messages = property(lambda self: self._animator.validation_messages)

    def reset(self) -> None:
        """Forgets the previous frame (a cut in the take)."""
        self._animator.reset()


def compare_with_truth(predicted, truth, rest, moving_threshold: float = 0.05) -> Fidelity:
    """Predicted frames (frames, V, 3) against dense truth (frames, V, 3, or a PointCache)
    around the rest positions (V, 3); vertices moving more than `moving_threshold` (rig
    units) in some frame of the truth are the moving set."""
    if isinstance(truth, PointCache):
        truth = truth.positions
    d = _facedrive.compare_with_truth(np.asarray(predicted), np.asarray(truth), np.asarray(rest), moving_threshold)
    return Fidelity(d["all"], d["moving"], _array(d["vertex_rms"]))


def track(video: PathLike, *, out: Optional[PathLike] = None, fov: Optional[float] = None,
          fps: Optional[float] = None) -> Landmarks:
    """The 68 facial landmarks of every frame of `video` (a file FFmpeg reads, or a folder of
    PNG/JPEG frames at `fps`, default 30) as `facedrive track` finds them (dlib), written to
    `out` as its landmark file when given; a landmark file is read. `fov`: the camera's
    vertical field of view in degrees, kept with the landmarks."""
    d = _facedrive.track(_path(video), out=_path(out), fov=fov or 0.0, fps=fps or 0.0)
    d["points"] = _array(d["points"])
    return Landmarks(**d)


def is_video(path: PathLike) -> bool:
    """Whether `path` is a video (a file FFmpeg reads, or a folder of PNG/JPEG frames) or a
    landmark file, which `rig(video=...)` and `animate` take instead of markers."""
    return _facedrive.is_video(_path(path))

