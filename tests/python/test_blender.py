# The Blender add-on in Debian's Blender (background mode, factory settings, the add-on
# installed as a user would): the active mesh animated from a capture into a mesh cache
# and into shape keys, at the capture's rate, its vertices at a few frames equal to what
# `facedrive animate` makes of the same mesh and capture.
import json
import os
import re
import shutil
import subprocess

import numpy as np
import pytest

import facedrive
from conftest import FRAMES, POSES, run_cli

HERE = os.path.dirname(os.path.abspath(__file__))
ADDON = os.path.join(HERE, "..", "..", "host", "blender", "facedrive_addon.py")
SCRIPTS = os.path.join(HERE, "..", "blender")


def run_blender(script, args, tmp_path):
    """tests/blender/`script` with `args` after ADDON in Blender's background mode, its user
    folders in `tmp_path`: the finished process (stdout and stderr as text)."""
    blender = shutil.which("blender")
    if blender is None:
        if os.environ.get("CI") == "true":
            pytest.fail("blender is not installed (scripts/install_deps.sh tests installs it)")
        pytest.skip("blender is not installed")
    env = {**os.environ, "BLENDER_USER_SCRIPTS": str(tmp_path / "scripts"), "BLENDER_USER_CONFIG": str(tmp_path / "config")}
    done = subprocess.run([blender, "--background", "--factory-startup", "--python-use-system-env", "--python-exit-code", "1", "--python",
                           os.path.join(SCRIPTS, script), "--", ADDON, *map(str, args)], capture_output=True, text=True, timeout=240, env=env)
    assert done.returncode == 0, done.stdout[-3000:] + done.stderr[-3000:]
    return done


def run_addon(demo, capture, tmp_path, samples, fov=45.0):
    """The add-on on the demo face from `capture` (a video's camera `fov` degrees) in
    Blender's background mode: its report."""
    run_blender("run_addon.py", [demo / "face.obj", capture, tmp_path / "blender.json", ",".join(map(str, samples)), tmp_path, fov], tmp_path)
    return json.load(open(tmp_path / "blender.json"))


def expect_the_command_lines_frames(report, pc2):
    """Both objects' evaluated vertices at the sampled frames equal the command line's cache."""
    cli = facedrive.read_point_cache(pc2).positions
    size = np.ptp(cli[0], axis=0).max()
    for output, frames in report["positions"].items():
        for k, positions in frames.items():
            # The add-on's mesh is Blender's float32 copy of face.obj: the same face to 1e-7.
            error = np.abs(np.array(positions) - cli[int(k)]).max()
            assert error < 1e-5 * size, f"{output} frame {k}: {error}"


def test_the_addon_animates_the_active_mesh_as_the_command_line_does(demo, tmp_path):
    samples = [0, 13, FRAMES - 1]
    report = run_addon(demo, demo / "capture.csv", tmp_path, samples)
    assert report["fps"] / report["fps_base"] == pytest.approx(30.0)
    assert report["frame_end"] - report["frame_start"] + 1 == FRAMES
    assert report["modifiers"] == ["MESH_CACHE"] and report["shape_keys"] == FRAMES + 1  # a basis and a key per frame

    run_cli("rig", "--mesh", demo / "face.obj", "--mocap", demo / "capture.csv", "--out", tmp_path / "rig.json", "--quiet")
    run_cli("animate", "--rig", tmp_path / "rig.json", "--mocap", demo / "capture.csv", "--out", tmp_path / "cli.pc2", "--quiet")
    expect_the_command_lines_frames(report, tmp_path / "cli.pc2")


def test_the_addon_animates_the_active_mesh_from_a_video_as_the_command_line_does(demo, tmp_path):
    if shutil.which("ffmpeg") is None:
        pytest.skip("ffmpeg not installed: no video")
    video = tmp_path / "take.mp4"
    run_cli("render", "--rig", demo / "rig.json", "--anim", demo / "demo.pc2", "--frames", "all", "--size", "320x320", "--no-labels",
            "--out", tmp_path / "frames", "--video", video)
    samples = [0, 20, FRAMES - 1]
    report = run_addon(demo, video, tmp_path, samples, fov=28.6479)  # facedrive's render camera, set in the panel
    assert report["frame_end"] - report["frame_start"] + 1 == FRAMES
    # The command line on the mesh the add-on wrote (Blender's float32 copy of the face):
    # the same landmarks found on it, the same take.
    mesh = tmp_path / "facedrive_MESH_CACHE" / "face.obj"
    run_cli("rig", "--mesh", mesh, "--video", video, "--out", tmp_path / "video_rig.json", "--quiet")
    run_cli("animate", "--rig", tmp_path / "video_rig.json", "--mocap", video, "--fov", "28.6479", "--out", tmp_path / "cli.pc2", "--quiet")
    expect_the_command_lines_frames(report, tmp_path / "cli.pc2")
    # The field is the camera: at a webcam's 45 degrees the same video lifts to another face.
    run_cli("animate", "--rig", tmp_path / "video_rig.json", "--mocap", video, "--out", tmp_path / "webcam.pc2", "--quiet")
    webcam = facedrive.read_point_cache(tmp_path / "webcam.pc2").positions
    cli = facedrive.read_point_cache(tmp_path / "cli.pc2").positions
    assert np.abs(webcam - cli).max() > 1e-3 * np.ptp(cli[0], axis=0).max()


def test_the_addon_drives_the_heads_own_shape_keys_as_the_command_line_solves_them(demo, tmp_path):
    """A head with its own shape keys: their values keyed per frame equal animate's
    weights, and the evaluated mesh (with a corrective key per frame for what they leave,
    or the keys alone) the command line's face. A head without keys gets a template's
    (the demo's four poses in a .glb, carried across by facedrive transfer) as named keys."""
    samples = [0, 13, FRAMES - 1]
    template = tmp_path / "template.glb"
    facedrive.transfer(demo / "face.obj", demo / "face.obj", template, template_blendshapes=demo / "shapes")
    done = run_blender("drive_own_keys.py", [demo / "face.obj", demo / "shapes", template, demo / "capture.csv", tmp_path / "keys.json",
                                             ",".join(map(str, samples)), tmp_path], tmp_path)
    report = json.load(open(tmp_path / "keys.json"))
    assert report["refused"].startswith("Error: facedrive: NO_KEYS has no shape keys of its own to drive: give a Template")
    assert not report["bare_keys"]  # nothing added
    assert "Traceback" not in done.stdout + done.stderr
    for output, method in (("OWN_KEYS", "blendshapes"), ("OWN_KEYS_ONLY", "blendshapes-only"), ("TRANSFERRED", "blendshapes")):
        entry = report["objects"][output]
        own = entry["keys"][:len(POSES)]
        assert own == [(pose if output == "TRANSFERRED" else f"shape {pose}") for pose in POSES]
        # With what the keys leave: one corrective key per frame after them.
        assert len(entry["keys"]) == len(POSES) + (0 if output == "OWN_KEYS_ONLY" else FRAMES)
        assert entry["modifiers"] == []
        # The command line on what the add-on wrote (the mesh and its keys as a folder basis).
        folder = tmp_path / f"facedrive_{output}"
        run_cli("rig", "--mesh", folder / "face.obj", "--mocap", demo / "capture.csv", "--blendshapes", folder / "shapes", "--out",
                tmp_path / f"{output}.json", "--quiet")
        run_cli("animate", "--rig", tmp_path / f"{output}.json", "--mocap", demo / "capture.csv", "--method", method, "--out",
                tmp_path / f"{output}.pc2", "--weights-out", tmp_path / f"{output}.csv", "--quiet")
        weights = facedrive.read_weights(tmp_path / f"{output}.csv")
        cli = facedrive.read_point_cache(tmp_path / f"{output}.pc2").positions
        size = np.ptp(cli[0], axis=0).max()
        for k in samples:
            # Each key by the file the add-on wrote it to (its name made a file name).
            keyed = {re.sub(r"[^A-Za-z0-9_.-]", "_", name): value for name, value in zip(own, entry["values"][str(k)])}
            assert sorted(keyed) == sorted(weights.names)
            for column, name in enumerate(weights.names):
                assert keyed[name] == pytest.approx(weights.weights[k][column], abs=1e-6), (output, k, name)
            error = np.abs(np.array(entry["positions"][str(k)]) - cli[k]).max()
            assert error < 1e-5 * size, f"{output} frame {k}: {error}"
