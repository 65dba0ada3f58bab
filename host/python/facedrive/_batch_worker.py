"""What a Dask worker runs for one take of `facedrive batch`: the command line's own
`animate` on the worker's copy of the baked rig, its outputs staged and then moved into
place, so that a take killed halfway leaves nothing where its outputs belong.

The rig comes to each worker once (scattered by the client) and is written to the worker's
temporary folder once; every take on that worker reads that copy."""

from __future__ import annotations

import ctypes
import hashlib
import json
import os
import shutil
import signal
import subprocess
import tempfile
import time
from typing import Dict, List

#: Rigs this worker process has written to its disk, by their SHA-256 (a test counts them).
rigs_written: Dict[str, str] = {}

STAGING = ".staging"  # under the output folder: a take's outputs before they are complete


def local_rig(rig: bytes, sha256: str) -> str:
    """This worker's copy of the baked rig, written once (atomically: a rename)."""
    path = rigs_written.get(sha256)
    if path and os.path.exists(path):
        return path
    folder = os.path.join(tempfile.gettempdir(), "facedrive-batch-rigs")
    os.makedirs(folder, exist_ok=True)
    path = os.path.join(folder, f"{sha256}.fdrig")
    if not os.path.exists(path):
        fd, partial = tempfile.mkstemp(dir=folder, suffix=".partial")
        with os.fdopen(fd, "wb") as f:
            f.write(rig)
        os.replace(partial, path)
    rigs_written[sha256] = path
    return path


def file_sha256(path: str) -> str:
    """A file's SHA-256, or a folder's: its files' names and contents in order."""
    h = hashlib.sha256()
    if os.path.isdir(path):
        for name in sorted(os.listdir(path)):
            h.update(name.encode() + b"\0")
            h.update(bytes.fromhex(file_sha256(os.path.join(path, name))))
        return h.hexdigest()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def _printable(text: str) -> str:
    """A message from a file's parser may quote the file's bytes: never echo them raw."""
    return "".join(c if c.isprintable() or c == "\n" else f"\\x{ord(c):02x}" for c in text)


def _die_with_worker() -> None:
    """animate ends with the worker that started it (a killed worker's take runs again
    elsewhere; its first run must not go on beside it)."""
    libc = ctypes.CDLL(None, use_errno=True)
    libc.prctl(1, signal.SIGKILL)  # PR_SET_PDEATHSIG


def _move_into_place(staged: str, final: str) -> None:
    os.makedirs(os.path.dirname(final), exist_ok=True)
    if os.path.isdir(staged):  # OBJ frames: a folder replaces the folder of an earlier run
        if os.path.isdir(final):
            shutil.rmtree(final)
        os.rename(staged, final)
    else:
        os.replace(staged, final)


def run_take(rig: bytes, rig_sha256: str, cli: str, take: str, out_dir: str, outputs: Dict[str, str],
             animate_args: List[str], threads_by_host: Dict[str, int]) -> dict:
    """Animates `take` into `outputs` ({"out": relative path, "weights_out": ...} under
    `out_dir`); returns what the manifest records. A take that animate refuses comes back
    as {"error": ...}; it is not raised, so that Dask does not retry a bad file."""
    from distributed import get_worker
    from distributed.comm import get_address_host

    threads = threads_by_host.get(get_address_host(get_worker().address), 1)
    started = time.monotonic()
    os.makedirs(os.path.join(out_dir, STAGING), exist_ok=True)
    stage = tempfile.mkdtemp(prefix="take-", dir=os.path.join(out_dir, STAGING))
    try:
        staged = {key: os.path.join(stage, f"{key}{os.path.splitext(rel)[1]}") for key, rel in outputs.items()}
        command = [cli, "animate", "--rig", local_rig(rig, rig_sha256), "--mocap", take, "--json"]
        for key, path in staged.items():
            command += ["--" + key.replace("_", "-"), path]
        env = dict(os.environ, OMP_NUM_THREADS=str(threads))
        done = subprocess.run(command + animate_args, capture_output=True, env=env, stdin=subprocess.DEVNULL, preexec_fn=_die_with_worker)
        stderr = _printable(done.stderr.decode("utf-8", "replace")).splitlines()
        if done.returncode != 0:
            errors = [line.split("error: ", 1)[1] for line in stderr if "error: " in line] or stderr[-3:] or [f"animate exited with {done.returncode}"]
            return {"error": "\n".join(errors), "seconds": time.monotonic() - started}
        report = json.loads(done.stdout)
        hashes = {}
        for key, rel in outputs.items():
            final = os.path.join(out_dir, rel)
            hashes[rel] = file_sha256(staged[key])
            _move_into_place(staged[key], final)
            report[key] = final
        report["warnings"] = [line.split("warning: ", 1)[1] for line in stderr if "warning: " in line]
        report["evaluator_threads"] = threads
        report["seconds"] = time.monotonic() - started
        return {"outputs": hashes, "report": report, "frames": report.get("frames", 0), "seconds": report["seconds"]}
    finally:
        shutil.rmtree(stage, ignore_errors=True)
