"""The takes of a batch and its manifest: which captures lie under a folder, where each
one's outputs go, and what a complete take recorded (so that a batch run again skips it)."""

from __future__ import annotations

import json
import os
import tempfile
from dataclasses import dataclass
from typing import Dict, List, Optional

from ._batch_worker import file_sha256

MANIFEST = "facedrive-batch.json"
MANIFEST_VERSION = 1
MARKER_EXTENSIONS = (".c3d", ".trc", ".csv")
VIDEO_EXTENSIONS = (".mp4", ".mov", ".mkv", ".webm", ".avi", ".m4v", ".y4m", ".mpg", ".mpeg", ".ts")
IMAGE_EXTENSIONS = (".png", ".jpg", ".jpeg")
FORMATS = ("pc2", "mdd", "glb", "obj")


@dataclass
class Take:
    """One capture: its path, its name relative to the batch's folder (the manifest's key),
    its outputs' paths relative to the output folder (by animate's option) and its report's."""
    path: str
    name: str
    outputs: Dict[str, str]
    report: str


def _is_frame_folder(path: str) -> bool:
    return any(f.lower().endswith(IMAGE_EXTENSIONS) for f in os.listdir(path))


def find_takes(takes: str, format: str, weights: bool, skip: Optional[str] = None) -> List[Take]:
    """Every capture under `takes` (a folder, searched recursively; or one file), in name
    order: marker files (.c3d .trc .csv, landmark CSVs among them), videos, and folders of
    PNG/JPEG frames (each one take). `skip`: a folder not to search (the outputs')."""
    if format not in FORMATS:
        raise ValueError(f"format: {format!r} is not one of {', '.join(FORMATS)}")
    root = os.path.abspath(takes)
    if not os.path.exists(root):
        raise FileNotFoundError(f"{takes}: no such file or folder")
    found = []
    if os.path.isfile(root) or _is_frame_folder(root):
        found.append(root)
        root = os.path.dirname(root)
    else:
        for folder, subfolders, files in os.walk(root):
            if skip and os.path.abspath(folder) == os.path.abspath(skip):
                subfolders[:] = []
                continue
            subfolders.sort()
            for sub in list(subfolders):
                if _is_frame_folder(os.path.join(folder, sub)):
                    found.append(os.path.join(folder, sub))
                    subfolders.remove(sub)
            found += [os.path.join(folder, f) for f in files if f.lower().endswith(MARKER_EXTENSIONS + VIDEO_EXTENSIONS)]
    result, owners = [], {}
    for path in sorted(found):
        name = os.path.relpath(path, root)
        stem = os.path.splitext(name)[0] if os.path.isfile(path) else name
        outputs = {"out": f"{stem}.{format}" if format != "obj" else stem}
        if weights:
            outputs["weights_out"] = f"{stem}.weights.csv"
        if stem in owners:
            raise ValueError(f"{owners[stem]} and {name}: both would write {outputs['out']} (rename one)")
        owners[stem] = name
        result.append(Take(path, name, outputs, f"{stem}.report.json"))
    return result


def write_atomically(path: str, text: str) -> None:
    folder = os.path.dirname(path) or "."
    os.makedirs(folder, exist_ok=True)
    fd, partial = tempfile.mkstemp(dir=folder, prefix=".", suffix=".partial")
    with os.fdopen(fd, "w") as f:
        f.write(text)
        f.flush()
        os.fsync(f.fileno())
    os.replace(partial, path)


class Manifest:
    """DIR/facedrive-batch.json: per take, the rig's and the input's SHA-256, the options,
    and every output's SHA-256, rewritten atomically after each take."""

    def __init__(self, out_dir: str):
        self.path = os.path.join(out_dir, MANIFEST)
        self.out_dir = out_dir
        self.takes: Dict[str, dict] = {}
        self.warning = ""
        if os.path.exists(self.path):
            try:
                with open(self.path) as f:
                    data = json.load(f)
                if data.get("version") != MANIFEST_VERSION or not isinstance(data.get("takes"), dict):
                    raise ValueError("not a version-1 manifest")
                self.takes = data["takes"]
            except (ValueError, OSError) as e:
                self.warning = f"{self.path}: unreadable ({e}); every take is solved again"

    @staticmethod
    def key(rig_sha256: str, take: Take, animate_args: List[str]) -> dict:
        return {"rig_sha256": rig_sha256, "input_sha256": file_sha256(take.path), "animate_args": animate_args}

    def complete(self, take: Take, key: dict) -> bool:
        """Whether the take was solved with the same rig, input and options, and every
        output is still there as it was written."""
        entry = self.takes.get(take.name)
        if not entry or any(entry.get(k) != v for k, v in key.items()):
            return False
        if sorted(entry.get("outputs", {})) != sorted(take.outputs.values()):
            return False
        for rel, sha in entry["outputs"].items():
            path = os.path.join(self.out_dir, rel)
            if not os.path.exists(path) or file_sha256(path) != sha:
                return False
        return True

    def record(self, take: Take, key: dict, result: dict) -> None:
        self.takes[take.name] = dict(key, outputs=result["outputs"], frames=result["frames"], seconds=result["seconds"])
        write_atomically(self.path, json.dumps({"version": MANIFEST_VERSION, "takes": self.takes}, indent=1, sort_keys=True))
