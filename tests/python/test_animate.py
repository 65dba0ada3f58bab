# animate and the Animator: every file equal to `facedrive animate`'s byte for byte, the
# arrays equal to what the command line wrote (the C++ evaluators' output), frame by frame
# equal to the whole take, the Vulkan evaluator (lavapipe, validation on) equal to the CPU.
import os

import numpy as np
import pytest

import facedrive
from conftest import FRAMES, POSES, run_cli


def cli_animate(rig, mocap, out, *args):
    run_cli("animate", "--rig", rig, "--mocap", mocap, "--out", out, "--quiet", *args)


@pytest.mark.parametrize("extension", ["pc2", "mdd", "glb", "obj"])
def test_every_output_equals_the_command_lines(demo, tmp_path, extension):
    name = "frames" if extension == "obj" else f"face.{extension}"
    cli_animate(demo / "rig.json", demo / "capture.csv", tmp_path / f"cli_{name}")
    take = facedrive.animate(demo / "rig.json", demo / "capture.csv", out=tmp_path / f"py_{name}")
    if extension == "obj":
        files = sorted(os.listdir(tmp_path / "cli_frames"))
        assert len(files) == FRAMES and files == sorted(os.listdir(tmp_path / "py_frames"))
        for f in files:
            assert (tmp_path / "py_frames" / f).read_bytes() == (tmp_path / "cli_frames" / f).read_bytes(), f
    else:
        assert (tmp_path / f"py_{name}").read_bytes() == (tmp_path / f"cli_{name}").read_bytes()
    assert take.positions.shape == (FRAMES, 5379, 3) and take.positions.dtype == np.float32


def test_positions_are_the_command_lines_frames(demo, tmp_path):
    cli_animate(demo / "rig.json", demo / "capture.csv", tmp_path / "cli.pc2", "--method", "hybrid", "--smooth", "1")
    take = facedrive.animate(demo / "rig.json", demo / "capture.csv", method="hybrid", smooth=1)
    np.testing.assert_array_equal(take.positions, facedrive.read_point_cache(tmp_path / "cli.pc2").positions)
    assert take.method == "hybrid" and take.alpha == 0.5 and take.rate_hz == 30.0


def test_blendshape_weights_equal_the_command_lines(demo, shapes_rig, tmp_path):
    cli_animate(shapes_rig, demo / "capture.csv", tmp_path / "cli.pc2", "--weights-out", tmp_path / "cli.csv")
    take = facedrive.animate(shapes_rig, demo / "capture.csv", weights_out=tmp_path / "py.csv")
    assert take.method == "blendshapes" and take.weights.shape == (FRAMES, len(POSES))
    assert (tmp_path / "py.csv").read_bytes() == (tmp_path / "cli.csv").read_bytes()
    np.testing.assert_array_equal(take.positions, facedrive.read_point_cache(tmp_path / "cli.pc2").positions)
    recorded = facedrive.read_weights(tmp_path / "py.csv")
    np.testing.assert_allclose(recorded.weights, take.weights, atol=5e-7)  # the CSV's digits
    assert (take.weights >= 0).all() and (take.weights <= 1).all()
    assert take.weights.max() > 0.1  # the poses are called for


@pytest.mark.parametrize("method", ["biharmonic", "hybrid", "blendshapes-only"])
def test_frame_by_frame_equals_the_whole_take(demo, shapes_rig, method):
    rig = facedrive.load_rig(shapes_rig)
    # The Animator solves with the default options: the take too, nothing chosen by the take.
    take = facedrive.animate(rig, demo / "capture.csv", method=method, blendshape_strength=1.0, blendshape_l2=0.01, blendshape_l1=0.002)
    animator = facedrive.Animator(rig, method=method)
    for k in range(FRAMES):
        np.testing.assert_array_equal(animator.evaluate(take.features[k]), take.positions[k], err_msg=f"frame {k}")
        if method == "blendshapes-only":
            np.testing.assert_array_equal(animator.weights, take.weights[k])
    positions, normals = animator.evaluate(take.features[-1], normals=True)
    np.testing.assert_allclose(np.linalg.norm(normals, axis=1), 1.0, atol=1e-5)


def test_missing_features_are_data(demo):
    rig = facedrive.load_rig(demo / "rig.json")
    take = facedrive.animate(rig, demo / "capture.csv")
    features = take.features[10].copy()
    features[[0, 5]] = np.nan
    positions = facedrive.Animator(rig).evaluate(features)
    assert np.isfinite(positions).all()


def test_vulkan_equals_cpu_under_validation(demo, shapes_rig):
    rig = facedrive.load_rig(shapes_rig)
    for method in ("biharmonic", "blendshapes"):
        cpu = facedrive.animate(rig, demo / "capture.csv", method=method)
        gpu = facedrive.animate(rig, demo / "capture.csv", method=method, backend="vulkan", validation=True)
        assert gpu.evaluator.startswith("vulkan"), gpu.evaluator
        assert gpu.validation_messages == []
        np.testing.assert_array_equal(gpu.positions, cpu.positions)  # bit for bit, as the C++ suite checks
    animator = facedrive.Animator(rig, backend="vulkan", validation=True)
    np.testing.assert_array_equal(animator.evaluate(cpu.features[7]), facedrive.Animator(rig).evaluate(cpu.features[7]))
    assert animator.validation_messages == []


def test_truth_comparison(demo):
    rig = facedrive.load_rig(demo / "rig.json")
    truth = facedrive.read_point_cache(demo / "demo.pc2")
    take = facedrive.animate(rig, demo / "capture.csv")
    same = facedrive.compare_with_truth(take.positions, take.positions, rig.rest_positions)
    assert same.all["unexplained_motion"] == 0 and same.all["max_error"] == 0
    rest = np.broadcast_to(rig.rest_positions, take.positions.shape)
    still = facedrive.compare_with_truth(rest, truth, rig.rest_positions)
    assert still.all["unexplained_motion"] == pytest.approx(1.0, abs=1e-6)  # the rest pose explains nothing
    # The demo's own output as truth: the figure `facedrive eval` prints (0, the same method).
    _, printed = run_cli("eval", "--rig", demo / "rig.json", "--mocap", demo / "capture.csv", "--truth", demo / "demo.pc2", "--method",
                         "biharmonic", "--retarget", "spatial")
    fig = facedrive.compare_with_truth(take.positions, truth, rig.rest_positions)
    assert f"{fig.all['unexplained_motion']:.4f}" in printed


def test_a_spike_is_cleaned_as_the_command_line_cleans_it(demo, tmp_path):
    capture = facedrive.read_capture(demo / "capture.csv")
    capture.positions[20, 0, 1] += 3.0  # 3 cm for one frame: a spike
    facedrive.write_capture(capture, tmp_path / "spiked.csv")
    take = facedrive.animate(demo / "rig.json", tmp_path / "spiked.csv", mocap_units="cm")
    label = capture.labels[0]
    assert take.cleaning["rejected_samples"] >= 1 and take.cleaning["markers"][label]["rejected"] == [(20, 20)]
    assert any(n.startswith("clean: ") and f"'{label}' frame 20" in n for n in take.notices), take.notices
    cli_animate(demo / "rig.json", tmp_path / "spiked.csv", tmp_path / "cli.pc2", "--mocap-units", "cm")
    np.testing.assert_array_equal(take.positions, facedrive.read_point_cache(tmp_path / "cli.pc2").positions)
    untouched = facedrive.animate(demo / "rig.json", tmp_path / "spiked.csv", mocap_units="cm", clean="none")
    assert untouched.cleaning["mode"] == "none" and untouched.cleaning["rejected_samples"] == 0
    assert np.abs(untouched.positions - take.positions).max() > 0.1
    with pytest.raises(facedrive.Error, match="clean: fix is not a cleaning"):
        facedrive.animate(demo / "rig.json", tmp_path / "spiked.csv", clean="fix")
