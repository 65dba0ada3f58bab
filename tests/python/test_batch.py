# `facedrive batch` and facedrive.batch on a real Dask LocalCluster (worker processes on
# this machine): outputs byte for byte as one-by-one `facedrive animate` runs write them,
# a manifest that skips complete takes, a bad take reported while the batch goes on, and a
# worker killed with SIGKILL mid-take whose take runs again. (ctest runs this file as its
# own test, python_batch, beside python_module.)
import importlib
import json
import os
import shutil
import signal
import subprocess
import threading
import time

import pytest

import facedrive
from conftest import run_cli

distributed = pytest.importorskip("distributed", reason="Dask (Debian: python3-dask python3-distributed)")


@pytest.fixture(scope="module")
def library(demo, tmp_path_factory):
    """A baked rig of the demo face and a folder of takes: the demo capture three times
    (one in a subfolder, one converted to TRC) and a file that is not a capture."""
    d = tmp_path_factory.mktemp("batch")
    run_cli("bake", "--rig", demo / "rig.json", "--out", d / "face.fdrig", "--quiet")
    takes = d / "takes"
    (takes / "actor2").mkdir(parents=True)
    shutil.copy(demo / "capture.csv", takes / "line_001.csv")
    shutil.copy(demo / "capture.csv", takes / "actor2" / "line_001.csv")
    run_cli("convert", demo / "capture.csv", takes / "line_002.trc")
    (takes / "notes.csv").write_bytes(b"\x1b[31mnot,a,capture\n1,2,3\n")
    return d


def batch_cli(*args):
    done = subprocess.run([os.environ["FACEDRIVE_CLI"], "batch", *map(str, args)], capture_output=True, text=True, timeout=120)
    summary = json.loads(done.stdout) if done.stdout.strip() else None
    return done.returncode, summary, done.stderr


def one_by_one(library, take, out, *animate_args):
    run_cli("animate", "--rig", library / "face.fdrig", "--mocap", take, "--out", out, "--quiet", *animate_args)
    return out.read_bytes()


def test_batch_writes_what_animate_writes_and_skips_complete_takes(library, tmp_path):
    out = tmp_path / "out"
    code, summary, stderr = batch_cli(library / "takes", "--rig", library / "face.fdrig", "--out", out, "--workers", 2, "--", "--method", "hybrid")
    assert code == 1, stderr  # one take failed
    assert (summary["takes"], summary["done"], summary["skipped"], summary["failed"]) == (4, 3, 0, 1)
    assert summary["frames"] == 3 * 40 and summary["workers"] == 2
    [failure] = summary["failures"]
    assert failure["take"] == "notes.csv" and "notes.csv:1" in failure["error"]
    assert "\x1b" not in stderr + json.dumps(summary, ensure_ascii=False), "a file's bytes reached the terminal raw"
    for take, cache in [("line_001.csv", "line_001.pc2"), ("actor2/line_001.csv", "actor2/line_001.pc2"), ("line_002.trc", "line_002.pc2")]:
        assert (out / cache).read_bytes() == one_by_one(library, library / "takes" / take, tmp_path / "alone.pc2", "--method", "hybrid"), take
        report = json.loads((out / cache).with_suffix(".report.json").read_text())
        assert report["method"] == "hybrid" and report["out"] == str(out / cache)
        assert report["evaluator_threads"] == max(1, (os.cpu_count() or 1) // 2), "two takes at once share the cores"
    assert not (out / ".staging").exists() and not list(out.glob("**/*.partial"))

    # Run again: the complete takes are skipped, the bad one tried (and reported) again.
    code, summary, _ = batch_cli(library / "takes", "--rig", library / "face.fdrig", "--out", out, "--", "--method", "hybrid")
    assert (code, summary["done"], summary["skipped"], summary["failed"]) == (1, 0, 3, 1)
    # An output cut short is redone; other options redo every take.
    (out / "line_002.pc2").write_bytes((out / "line_002.pc2").read_bytes()[:100])
    code, summary, _ = batch_cli(library / "takes", "--rig", library / "face.fdrig", "--out", out, "--quiet", "--", "--method", "hybrid")
    assert (summary["done"], summary["skipped"]) == (1, 2)
    assert (out / "line_002.pc2").read_bytes() == one_by_one(library, library / "takes" / "line_002.trc", tmp_path / "alone.pc2", "--method", "hybrid")
    code, summary, _ = batch_cli(library / "takes", "--rig", library / "face.fdrig", "--out", out, "--quiet", "--", "--method", "pbw")
    assert (summary["done"], summary["skipped"]) == (3, 0)


def test_batch_refuses_bad_options_and_a_rig_that_is_not_baked_before_any_take(library, demo, tmp_path):
    out = tmp_path / "out"
    code, summary, stderr = batch_cli(library / "takes", "--rig", library / "face.fdrig", "--out", out, "--", "--method", "nope")
    assert code == 1 and summary is None and "--method" in stderr and "nope" in stderr, stderr
    code, summary, stderr = batch_cli(library / "takes", "--rig", demo / "rig.json", "--out", out)
    assert code == 1 and "not a baked rig" in stderr and "facedrive bake" in stderr, stderr
    assert not (out / "facedrive-batch.json").exists() and not list(out.glob("**/*.pc2"))


def test_a_worker_killed_mid_take_has_its_take_run_again(library, tmp_path):
    """SIGKILL one of two workers while it runs a take: the batch completes every take, as
    one-by-one runs write them, and the rig went to each worker once."""
    takes = tmp_path / "takes"
    takes.mkdir()
    for n in range(6):
        shutil.copy(library / "takes" / "line_001.csv", takes / f"take_{n}.csv")
    out = tmp_path / "out"
    killed = {}
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, dashboard_address=None) as cluster, distributed.Client(cluster) as client:
        result = {}
        runner = threading.Thread(target=lambda: result.update(summary=facedrive.batch(
            takes, library / "face.fdrig", out, client=client, options={"fps": 120})))
        runner.start()
        deadline = time.monotonic() + 60
        while runner.is_alive() and not killed and time.monotonic() < deadline:
            executing = client.run(lambda dask_worker: [k for k, ts in dask_worker.state.tasks.items() if ts.state == "executing"])
            busy = [address for address, keys in executing.items() if any(k.startswith("take-") for k in keys)]
            if busy:
                pid = client.run(os.getpid, workers=[busy[0]])[busy[0]]
                os.kill(pid, signal.SIGKILL)
                killed = {"address": busy[0], "take": executing[busy[0]][0]}
            time.sleep(0.01)
        runner.join(120)
        assert killed, "no take was seen running to kill its worker"
        summary = result["summary"]
        rigs = client.run(lambda: len(importlib.import_module("facedrive._batch_worker").rigs_written))
    assert (summary.takes, summary.done, summary.failed) == (6, 6, 0), (killed, summary)
    alone = one_by_one(library, takes / "take_0.csv", tmp_path / "alone.pc2", "--fps", "120")
    for n in range(6):
        assert (out / f"take_{n}.pc2").read_bytes() == alone, n
    assert all(count <= 1 for count in rigs.values()) and 1 in rigs.values(), rigs


def test_batch_runs_on_a_cluster_started_with_dasks_own_commands(library, tmp_path):
    """`dask scheduler` and `dask worker` as the README starts them on other machines (here
    on the loopback); `--scheduler` points the batch at them."""
    file = tmp_path / "scheduler.json"
    servers = [subprocess.Popen(["dask", "scheduler", "--port", "0", "--no-dashboard", "--scheduler-file", str(file)],
                                stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)]
    try:
        deadline = time.monotonic() + 60
        while not file.exists() and time.monotonic() < deadline:
            time.sleep(0.1)
        servers.append(subprocess.Popen(["dask", "worker", "--scheduler-file", str(file), "--nthreads", "1", "--no-dashboard"],
                                        stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL))
        address = json.loads(file.read_text())["address"]
        with distributed.Client(address) as client:
            client.wait_for_workers(1, timeout=60)
        out = tmp_path / "out"
        code, summary, stderr = batch_cli(library / "takes" / "actor2", "--rig", library / "face.fdrig", "--out", out, "--scheduler", address)
        assert code == 0 and summary["done"] == 1 and summary["scheduler"] == address, stderr
        assert (out / "line_001.pc2").read_bytes() == one_by_one(library, library / "takes" / "actor2" / "line_001.csv", tmp_path / "alone.pc2")
    finally:
        for server in reversed(servers):
            server.terminate()
            server.wait(30)


def test_a_terminal_gets_a_progress_bar(library, tmp_path):
    """On a terminal (a pty here) the batch draws its bar on stderr as takes complete."""
    import pty
    pid, fd = pty.fork()
    if pid == 0:
        cli = os.environ["FACEDRIVE_CLI"]
        os.execv(cli, [cli, "batch", str(library / "takes" / "actor2"), "--rig", str(library / "face.fdrig"), "--out", str(tmp_path / "out"),
                       "--workers", "1"])
    text = b""
    while True:
        try:
            chunk = os.read(fd, 4096)
        except OSError:  # the child closed the terminal
            break
        if not chunk:
            break
        text += chunk
    _, status = os.waitpid(pid, 0)
    assert os.waitstatus_to_exitcode(status) == 0, text
    assert b"] 1/1 takes, 0 failed" in text, text
