# Videos from Python: track, rig(video=...) and animate on a video, each equal to the command
# line's (the demo's performance rendered by `facedrive render`, tracked by dlib).
import shutil

import numpy as np
import pytest

import facedrive
from conftest import FRAMES, run_cli

RENDER_FOV = 28.6479  # facedrive render's camera, 0.5 rad vertically


@pytest.fixture(scope="module")
def video(demo, tmp_path_factory):
    if shutil.which("ffmpeg") is None:
        pytest.skip("ffmpeg not installed: no video to track")
    d = tmp_path_factory.mktemp("video")
    run_cli("render", "--rig", demo / "rig.json", "--anim", demo / "demo.pc2", "--frames", "all", "--size", "320x320", "--no-labels",
            "--out", d / "frames", "--video", d / "take.mp4")
    return d / "take.mp4"


def test_track_gives_the_command_lines_landmarks(video, tmp_path):
    run_cli("track", video, "--out", tmp_path / "cli.csv", "--fov", RENDER_FOV, "--quiet")
    landmarks = facedrive.track(video, out=tmp_path / "py.csv", fov=RENDER_FOV)
    assert (tmp_path / "py.csv").read_bytes() == (tmp_path / "cli.csv").read_bytes()
    assert landmarks.points.shape == (FRAMES, 68, 2) and landmarks.labels[30] == "nose_bridge_3"
    assert (landmarks.width, landmarks.height, landmarks.frames_without_face) == (320, 320, 0)
    assert landmarks.rate_hz == pytest.approx(30.0)
    again = facedrive.track(tmp_path / "cli.csv")  # a landmark file is read
    np.testing.assert_allclose(again.points, landmarks.points, atol=5e-4)


def test_a_rig_for_the_video_animates_it_as_the_command_line_does(demo, video, tmp_path):
    report = facedrive.rig(demo / "face.obj", video=video, out=tmp_path / "py_rig.json")
    assert len(report.features) == 68 and report.views_with_face == 3
    run_cli("rig", "--mesh", demo / "face.obj", "--video", video, "--out", tmp_path / "cli_rig.json", "--quiet")
    assert (tmp_path / "py_rig.json").read_text() == (tmp_path / "cli_rig.json").read_text()
    run_cli("animate", "--rig", tmp_path / "cli_rig.json", "--mocap", video, "--fov", RENDER_FOV, "--out", tmp_path / "cli.pc2", "--quiet")
    take = facedrive.animate(tmp_path / "py_rig.json", video, fov=RENDER_FOV, out=tmp_path / "py.pc2")
    assert (tmp_path / "py.pc2").read_bytes() == (tmp_path / "cli.pc2").read_bytes()
    assert take.positions.shape[0] == FRAMES


def test_bad_videos_raise_facedrives_error(demo, tmp_path):
    (tmp_path / "fake.mp4").write_text("not a video")
    with pytest.raises(facedrive.Error, match="fake.mp4.*not a video"):
        facedrive.track(tmp_path / "fake.mp4")
    with pytest.raises(facedrive.Error, match="jaw_line"):
        facedrive.animate(demo / "rig.json", tmp_path / "fake.mp4", jaw_line="sideways")
