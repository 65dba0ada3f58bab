# facedrive-qt under Xvfb on lavapipe, the validation layer on: Qt Quick owns the Vulkan
# instance, device, queue, command buffers and render pass, facedrive records into them.
# The window's image as Qt grabs it equals facedrive's own headless render of the same frame
# (`facedrive animate` then `facedrive render`) wherever the Qt Quick UI does not cover it;
# a take played for seconds allocates nothing in facedrive's calls; no validation message,
# no object left at exit (the layer reports those when Qt destroys its device); markers live
# over OSC on the loopback drive it too.
# ctest: qt_host (FACEDRIVE_CLI, FACEDRIVE_QT).
import json
import os
import shutil
import socket
import subprocess
import threading
import time

import matplotlib.image
import numpy as np
import pytest

CLI, QT = os.environ["FACEDRIVE_CLI"], os.environ["FACEDRIVE_QT"]
SIZE, BAR = 480, 48  # the window, and the UI bar along its bottom (Main.qml)


def run(*args, timeout=120):
    done = subprocess.run([*map(str, args)], capture_output=True, text=True, timeout=timeout)
    assert done.returncode == 0, f"{' '.join(map(str, args))}:\n{done.stdout}{done.stderr}"
    return done.stdout


def qt(*args):
    """facedrive-qt in a fresh X server; its JSON summary."""
    assert shutil.which("xvfb-run"), "xvfb-run not found (Debian: xvfb xauth)"
    out = run("xvfb-run", "-a", "-s", "-screen 0 1024x768x24", QT, *args, "--validation", "--size", f"{SIZE}x{SIZE}")
    return json.loads(out.strip().splitlines()[-1])


@pytest.fixture(scope="module")
def face(tmp_path_factory):
    d = tmp_path_factory.mktemp("qt")
    run(CLI, "demo", "--quiet", "--frames", 40, "--out", d)
    run(CLI, "bake", "--rig", d / "rig.json", "--out", d / "face.fdrig", "--quiet")
    return d


@pytest.mark.parametrize("method", ["biharmonic", "hybrid"])
def test_the_window_qt_grabs_equals_facedrives_own_render(face, tmp_path, method):
    summary = qt("--rig", face / "face.fdrig", "--mocap", face / "capture.csv", "--method", method, "--frame", 25, "--grab", tmp_path / "qt.png")
    assert summary["validation_messages"] == 0 and summary["frames_drawn"] >= 4, summary
    run(CLI, "animate", "--rig", face / "face.fdrig", "--mocap", face / "capture.csv", "--method", method, "--out", tmp_path / "take.pc2", "--quiet")
    run(CLI, "render", "--rig", face / "face.fdrig", "--anim", tmp_path / "take.pc2", "--frames", 25, "--size", f"{SIZE}x{SIZE}", "--no-labels",
        "--out", tmp_path / "own")
    grabbed = np.round(matplotlib.image.imread(tmp_path / "qt.png")[..., :3] * 255).astype(int)
    own = np.round(matplotlib.image.imread(tmp_path / "own" / "frame_0025.png")[..., :3] * 255).astype(int)
    assert grabbed.shape == own.shape == (SIZE, SIZE, 3)
    face_area = np.abs(grabbed - own)[: SIZE - BAR].max(axis=2)
    assert face_area.max() <= 3, f"{(face_area > 3).sum()} pixels differ by more than 3 grey levels (at most {face_area.max()})"
    skin = (own[: SIZE - BAR] != own[0, 0]).any(axis=2)
    assert skin.mean() > 0.2, "the face is missing from facedrive's own render"
    assert (np.abs(grabbed[SIZE - BAR:] - own[SIZE - BAR:]).max(axis=2) > 3).mean() > 0.05, "the UI bar is missing from Qt's image"


def test_a_take_played_for_seconds_allocates_nothing_in_facedrives_calls(face):
    summary = qt("--rig", face / "face.fdrig", "--mocap", face / "capture.csv", "--seconds", 3)
    assert summary["allocation_counter_counts"], "the allocation counter counted nothing it was shown"
    assert summary["steady_frames"] >= 20, summary  # 30 Hz for 3 s, less what lavapipe under Xvfb drops
    assert summary["facedrive_allocations_in_steady_frames"] == 0, summary
    assert summary["validation_messages"] == 0, summary


def test_markers_live_over_osc_drive_the_face_in_qts_frame(face):
    """`facedrive stream` sends the demo take over UDP on the loopback while the window listens."""
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    url = f"udp://127.0.0.1:{port}"
    sender = threading.Thread(target=lambda: (time.sleep(2.0), run(CLI, "stream", face / "capture.csv", "--to", url, "--rate", 30)))
    sender.start()
    summary = qt("--rig", face / "face.fdrig", "--listen", url, "--seconds", 5)
    sender.join()
    assert summary["live_frames_applied"] >= 20, summary
    assert summary["steady_frames"] >= 20 and summary["facedrive_allocations_in_steady_frames"] == 0, summary
    assert summary["validation_messages"] == 0, summary
