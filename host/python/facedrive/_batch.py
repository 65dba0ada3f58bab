"""A library of takes animated with one baked rig on Dask: a LocalCluster on this machine by
default, or an existing cluster (`scheduler`). Each take is the command line's own
`facedrive animate`, run on a worker; its outputs are staged and moved into place, and a
manifest in the output folder records every complete take, so that a batch run again
skips them and redoes the rest. A take that fails is reported and the batch goes on; a
take whose worker dies is run again on another (Dask reschedules it).

    summary = facedrive.batch("takes/", "face.fdrig", "out/", weights=True)

From the command line: `facedrive batch TAKES --rig FACE.fdrig --out DIR` (docs/BATCH.md)."""

from __future__ import annotations

import argparse
import contextlib
import hashlib
import json
import logging
import os
import shutil
import subprocess
import sys
import time
from dataclasses import asdict, dataclass, field
from typing import Any, Callable, Dict, Iterator, List, Mapping, Optional, Sequence, Union

from ._batch_takes import FORMATS, Manifest, Take, find_takes, write_atomically
from ._batch_worker import STAGING, _printable, run_take

PathLike = Union[str, "os.PathLike[str]"]
RIG_MAGIC = b"\x89FDRIG\r\n"
#: animate's options that batch sets itself, per take.
RESERVED = ("rig", "mocap", "out", "weights_out", "json", "quiet", "check_options")


@dataclass
class BatchSummary:
    """What a batch did: takes found, solved now (done), complete from an earlier run
    (skipped) and failed (each with its error), in `seconds`; frames solved now."""
    takes: int
    done: int
    skipped: int
    failed: int
    failures: List[Dict[str, str]]
    seconds: float
    frames: int
    frames_per_second: float
    workers: int
    scheduler: str
    warnings: List[str] = field(default_factory=list)

    def to_json(self) -> str:
        return json.dumps(asdict(self))


def _option_flags(options: Optional[Mapping[str, Any]]) -> List[str]:
    """animate's options from keywords: blendshape_l2=0.1 is --blendshape-l2 0.1, a true
    value a flag alone, a list joined with commas, None or False left out."""
    flags: List[str] = []
    for name, value in (options or {}).items():
        if name in RESERVED:
            raise ValueError(f"options: {name} is set by batch for each take")
        if value is None or value is False:
            continue
        flags.append("--" + name.replace("_", "-"))
        if value is not True:
            flags.append(",".join(map(str, value)) if isinstance(value, (list, tuple)) else str(value))
    return flags


def _facedrive_cli(cli: Optional[PathLike]) -> str:
    """The facedrive binary: given, FACEDRIVE_CLI, the build tree's beside this package, or on PATH."""
    candidates = [cli, os.environ.get("FACEDRIVE_CLI"),
                  os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "facedrive"), shutil.which("facedrive")]
    for c in candidates:
        if c and os.path.isfile(c) and os.access(c, os.X_OK):
            return os.path.abspath(c)
    raise FileNotFoundError("the facedrive command line is not found (give cli=, set FACEDRIVE_CLI, or put it on PATH)")


def _check_options(cli: str, rig: str, take: Take, args: List[str]) -> None:
    """animate's own parser checks the options once, before any take runs (it reads and
    writes nothing then)."""
    command = [cli, "animate", "--rig", rig, "--mocap", take.path, "--out", take.outputs["out"], "--check-options", *args]
    done = subprocess.run(command, capture_output=True, text=True, errors="replace", stdin=subprocess.DEVNULL)
    if done.returncode != 0:
        raise ValueError("animate's options: " + _printable((done.stderr or done.stdout).strip()))


@contextlib.contextmanager
def _dask_client(scheduler: Optional[str], client, workers: Optional[int]) -> Iterator:
    """The given client; one connected to `scheduler`; else a LocalCluster of `workers`
    processes (default: one per core), one task each."""
    from distributed import Client, LocalCluster

    if client is not None:
        yield client
    elif scheduler:
        with Client(scheduler) as c:
            yield c
    else:
        n = workers or os.cpu_count() or 1
        with LocalCluster(n_workers=n, threads_per_worker=1, processes=True, dashboard_address=None,
                          silence_logs=logging.ERROR) as cluster, Client(cluster) as c:
            yield c


def _evaluator_threads(client, threads: Optional[int]) -> Dict[str, int]:
    """Per host, the evaluator threads of one take: the host's cores shared among the
    tasks its workers run at once, so that takes side by side do not oversubscribe it."""
    info = client.scheduler_info()["workers"]
    cores = client.run(os.cpu_count)
    tasks_on_host: Dict[str, int] = {}
    cores_on_host: Dict[str, int] = {}
    for address, w in info.items():
        host = w["host"]
        tasks_on_host[host] = tasks_on_host.get(host, 0) + w["nthreads"]
        cores_on_host[host] = cores.get(address) or 1
    return {host: threads or max(1, cores_on_host[host] // tasks_on_host[host]) for host in tasks_on_host}


def _progress_bar(done: int, total: int, failed: int, seconds: float) -> None:
    width = 30
    filled = width * done // max(1, total)
    sys.stderr.write(f"\r[{'#' * filled}{'.' * (width - filled)}] {done}/{total} takes, {failed} failed, {seconds:.0f} s")
    if done == total:
        sys.stderr.write("\n")
    sys.stderr.flush()


def batch(takes: PathLike, rig: PathLike, out: PathLike, *, format: str = "pc2", weights: bool = False,
          options: Optional[Mapping[str, Any]] = None, animate_args: Sequence[str] = (), scheduler: Optional[str] = None,
          client=None, workers: Optional[int] = None, threads: Optional[int] = None,
          progress: Optional[Callable[[int, int, int, float], None]] = None, cli: Optional[PathLike] = None) -> BatchSummary:
    """Animates every capture under `takes` with the baked rig `rig` into the folder `out`:
    per take its animation (`format`: pc2, mdd, glb or obj frames), with `weights` its
    blendshape weights (.weights.csv), and its report (.report.json: animate's JSON
    summary and warnings). `options` are animate's, by keyword (method="hybrid",
    blendshape_l2=0.1); `animate_args` the same as command-line flags. `scheduler`: an
    existing cluster's address (tcp://HOST:PORT), or `client` a distributed.Client; by
    default a LocalCluster of `workers` processes (one per core). `threads`: evaluator
    threads per take (default: the cores of a worker's host shared among its tasks).
    `progress(done, total, failed, seconds)` after each take."""
    started = time.monotonic()
    try:
        import distributed  # noqa: F401
    except ImportError as e:
        raise ImportError("batch runs on Dask, which is not installed (Debian: python3-dask python3-distributed)") from e
    cli = _facedrive_cli(cli)
    rig = os.path.abspath(rig)
    with open(rig, "rb") as f:
        rig_bytes = f.read()
    if not rig_bytes.startswith(RIG_MAGIC):
        raise ValueError(f"{rig}: not a baked rig (.fdrig): bake it once with `facedrive bake`, then every take loads it as it is")
    rig_sha256 = hashlib.sha256(rig_bytes).hexdigest()
    out = os.path.abspath(out)
    os.makedirs(out, exist_ok=True)
    shutil.rmtree(os.path.join(out, STAGING), ignore_errors=True)  # what takes killed in an earlier run left
    found = find_takes(os.fspath(takes), format, weights, skip=out)
    args = [*animate_args, *_option_flags(options)]
    if found:
        _check_options(cli, rig, found[0], args)
    manifest = Manifest(out)
    warnings = [manifest.warning] if manifest.warning else []
    keys = {t.name: Manifest.key(rig_sha256, t, args) for t in found}
    todo = [t for t in found if not manifest.complete(t, keys[t.name])]
    failures: List[Dict[str, str]] = []
    frames = 0
    workers_seen = 0
    address = scheduler or "LocalCluster"
    if todo:
        from distributed import as_completed
        from distributed.scheduler import KilledWorker

        with _dask_client(scheduler, client, workers) as c:
            workers_seen = len(c.scheduler_info()["workers"])
            address = c.scheduler.address if scheduler or client else f"LocalCluster ({workers_seen} workers)"
            rig_future = c.scatter(rig_bytes, broadcast=True, hash=False)
            threads_by_host = _evaluator_threads(c, threads)
            futures = {}
            for t in todo:
                future = c.submit(run_take, rig_future, rig_sha256, cli, t.path, out, t.outputs, args, threads_by_host,
                                  key=f"take-{keys[t.name]['input_sha256'][:12]}-{t.name}", pure=False)
                futures[future] = t
            for n, future in enumerate(as_completed(futures), 1):
                t = futures[future]
                try:
                    result = future.result()
                except KilledWorker:
                    result = {"error": "every worker that ran it died (Dask's allowed-failures); it may crash facedrive"}
                except Exception as e:  # a worker-side failure outside animate (a full disk, say)
                    result = {"error": _printable(f"{type(e).__name__}: {e}")}
                if "error" in result:
                    failures.append({"take": t.name, "error": result["error"]})
                else:
                    write_atomically(os.path.join(out, t.report), json.dumps(result["report"], indent=1))
                    manifest.record(t, keys[t.name], result)
                    frames += result["frames"]
                if progress:
                    progress(n, len(todo), len(failures), time.monotonic() - started)
    with contextlib.suppress(OSError):
        os.rmdir(os.path.join(out, STAGING))  # empty once every take has moved its outputs out
    seconds = time.monotonic() - started
    done = len(todo) - len(failures)
    return BatchSummary(takes=len(found), done=done, skipped=len(found) - len(todo), failed=len(failures), failures=failures,
                        seconds=seconds, frames=frames, frames_per_second=frames / seconds if seconds > 0 else 0.0,
                        workers=workers_seen, scheduler=address, warnings=warnings)


def main(argv: Optional[Sequence[str]] = None) -> int:
    """`facedrive batch` (the command line hands its arguments here): animate's options
    after `--`; the JSON summary on standard output, a progress bar on a terminal."""
    parser = argparse.ArgumentParser(prog="facedrive batch")
    parser.add_argument("takes")
    parser.add_argument("--rig", required=True)
    parser.add_argument("--out", required=True)
    parser.add_argument("--format", default="pc2", choices=FORMATS)
    parser.add_argument("--weights", action="store_true")
    parser.add_argument("--workers", type=int)
    parser.add_argument("--threads", type=int)
    parser.add_argument("--scheduler")
    parser.add_argument("--quiet", action="store_true")
    parser.add_argument("--facedrive")
    argv = list(sys.argv[1:] if argv is None else argv)
    split = argv.index("--") if "--" in argv else len(argv)
    a = parser.parse_args(argv[:split])
    animate_args = argv[split + 1:]
    bar = _progress_bar if not a.quiet and sys.stderr.isatty() else None
    try:
        summary = batch(a.takes, a.rig, a.out, format=a.format, weights=a.weights, animate_args=animate_args,
                        scheduler=a.scheduler, workers=a.workers, threads=a.threads, progress=bar, cli=a.facedrive)
    except (OSError, ValueError, ImportError) as e:
        print(f"facedrive: error: {_printable(str(e))}", file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        print("facedrive: batch interrupted: the takes finished so far are in the manifest", file=sys.stderr)
        return 130
    if not a.quiet:
        for w in summary.warnings:
            print(f"facedrive: warning: {w}", file=sys.stderr)
        for f in summary.failures:
            print(f"facedrive: error: {_printable(f['take'])}: {f['error']}", file=sys.stderr)
    print(summary.to_json())
    return 1 if summary.failed else 0


