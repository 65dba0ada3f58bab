# Type stubs of the compiled module (host/python/src). The facedrive package wraps it:
# use facedrive's functions, which return typed results and numpy arrays.
from typing import Any, Dict, List, Optional, Tuple

__version__: str
COARSE_VERTICES: int

class Error(RuntimeError): ...

class Buffer:
    """Numbers owned by facedrive, lent through the buffer protocol."""
    def __buffer__(self, flags: int) -> memoryview: ...

def read_mesh(path: str) -> Dict[str, Any]: ...
def read_capture(path: str) -> Dict[str, Any]: ...
def write_capture(labels: List[str], positions: Any, path: str, rate_hz: Optional[float] = ..., units: str = ...) -> None: ...
def read_blendshapes(path: str, mesh: str) -> Dict[str, Any]: ...
def read_point_cache(path: str) -> Dict[str, Any]: ...
def read_weights(path: str) -> Dict[str, Any]: ...
def rig(mesh: str, mocap: str, out: str, blendshapes: str = ..., template: str = ..., frame: int = ..., landmarks: Optional[Dict[str, Any]] = ...,
        units: str = ..., mocap_units: str = ..., stabilize: str = ..., rigid_tolerance_mm: float = ...) -> Dict[str, Any]: ...
def transfer(template: str, mesh: str, out: str, template_blendshapes: str = ..., landmarks: List[Tuple[int, int]] = ...,
             reach: float = ...) -> Dict[str, Any]: ...
def bake(rig: str, out: str, mesh: str = ..., methods: str = ..., geodesics: str = ..., pbw_weights: str = ..., grbf_kernel: str = ...,
         biharmonic_length: float = ..., coarse_vertices: int = ...) -> Dict[str, Any]: ...
def load_rig(path: str, mesh: str = ..., methods: str = ..., geodesics: str = ..., pbw_weights: str = ..., grbf_kernel: str = ...,
             biharmonic_length: float = ..., coarse_vertices: int = ...) -> Rig: ...

class Rig:
    path: str
    units: str
    vertex_count: int
    feature_names: List[str]
    feature_vertices: List[int]
    rest_positions: Buffer
    triangles: Buffer
    shape_names: List[str]
    default_method: str
    baked_with: Optional[str]
    load_seconds: float
    def supports(self, method: str) -> bool: ...

def animate(rig: Rig, mocap: str, out: str = ..., weights_out: str = ..., method: str = ..., alpha: float = ..., backend: str = ...,
            validation: bool = ..., label_map: Dict[str, str] = ..., mocap_units: str = ..., neutral_frame: int = ..., smooth: int = ...,
            fps: float = ..., max_gap: int = ..., stabilize: str = ..., rigid_tolerance_mm: float = ..., retarget: str = ...,
            retarget_radius: str = ..., max_jump: float = ..., max_displacement: float = ..., strict: bool = ...,
            blendshape_strength: Optional[float] = ..., blendshape_l2: float = ..., blendshape_l1: float = ...,
            blendshape_temporal: float = ..., blendshape_symmetry: float = ..., clean: str = ..., clean_spike: float = ...,
            clean_jump: float = ...) -> Dict[str, Any]: ...

class Animator:
    weights: List[float]
    evaluator: str
    method: str
    validation_messages: List[str]
    def __init__(self, rig: Rig, method: str = ..., alpha: float = ..., backend: str = ..., validation: bool = ...,
                 blendshape_strength: float = ...) -> None: ...
    def evaluate(self, features: Any, normals: bool = ...) -> Any: ...
    def reset(self) -> None: ...

def compare_with_truth(predicted: Any, truth: Any, rest: Any, moving_threshold: float = ...) -> Dict[str, Any]: ...
