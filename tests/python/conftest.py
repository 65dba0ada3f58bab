# Fixtures of the Python module's tests: the command line's demo face and capture (and a
# basis of four of its poses), made once per session with the real `facedrive` binary
# (FACEDRIVE_CLI), which the tests compare with. ctest sets PYTHONPATH to the build tree's
# package and FACEDRIVE_CLI.
import os
import shutil
import subprocess

import pytest

FRAMES = 40
POSES = ("frame_0008", "frame_0016", "frame_0024", "frame_0032")


def run_cli(*args, check=True):
    """Runs the facedrive binary; returns (exit code, stdout + stderr)."""
    cli = os.environ["FACEDRIVE_CLI"]
    done = subprocess.run([cli, *map(str, args)], capture_output=True, text=True, timeout=300)
    if check and done.returncode != 0:
        raise AssertionError(f"facedrive {' '.join(map(str, args))} failed:\n{done.stdout}{done.stderr}")
    return done.returncode, done.stdout + done.stderr


@pytest.fixture(scope="session")
def demo(tmp_path_factory):
    """A folder with face.obj, capture.csv, rig.json (the demo's) and shapes/ (4 poses)."""
    d = tmp_path_factory.mktemp("demo")
    run_cli("demo", "--quiet", "--frames", FRAMES, "--out", d)
    run_cli("animate", "--rig", d / "rig.json", "--mocap", d / "capture.csv", "--method", "biharmonic", "--out", d / "poses",
            "--quiet")
    (d / "shapes").mkdir()
    for pose in POSES:
        shutil.copy(d / "poses" / f"{pose}.obj", d / "shapes" / f"{pose}.obj")
    shutil.rmtree(d / "poses")
    return d


@pytest.fixture(scope="session")
def shapes_rig(demo):
    """A rig of the demo face with the 4-pose basis, made by the command line."""
    run_cli("rig", "--mesh", demo / "face.obj", "--mocap", demo / "capture.csv", "--blendshapes", demo / "shapes", "--out",
            demo / "rig_shapes.json", "--quiet")
    return demo / "rig_shapes.json"
