# rig, bake and load_rig: the files equal the command line's byte for byte, the reports
# say what the command line prints, a baked rig animates as its rig file does.
import numpy as np
import pytest

import facedrive
from conftest import run_cli


def test_rig_file_equals_the_command_lines(demo):
    _, printed = run_cli("rig", "--mesh", demo / "face.obj", "--mocap", demo / "capture.csv", "--out", demo / "rig_cli.json")
    report = facedrive.rig(demo / "face.obj", demo / "capture.csv", demo / "rig_py.json")
    assert (demo / "rig_py.json").read_bytes() == (demo / "rig_cli.json").read_bytes()
    assert f"{len(report.features)} of 40 markers" in printed
    for name, vertex, residual in report.features:
        assert f"vertex {vertex:6d}  {residual:.3f}" in printed, name
    assert f"mesh {report.units} ({report.units_how})" in printed
    np.testing.assert_allclose(report.rotation @ report.rotation.T, np.eye(3), atol=1e-9)


def test_rig_with_a_basis_and_landmarks(demo, shapes_rig):
    rig = facedrive.load_rig(shapes_rig)
    landmarks = {name: vertex for name, vertex in zip(rig.feature_names[:4], rig.feature_vertices[:4])}
    run_cli("rig", "--mesh", demo / "face.obj", "--mocap", demo / "capture.csv", "--blendshapes", demo / "shapes", "--landmarks",
            ",".join(f"{k}:{v}" for k, v in landmarks.items()), "--out", demo / "rig_lm_cli.json", "--quiet")
    report = facedrive.rig(demo / "face.obj", demo / "capture.csv", demo / "rig_lm_py.json", blendshapes=demo / "shapes",
                           landmarks=landmarks)
    assert (demo / "rig_lm_py.json").read_bytes() == (demo / "rig_lm_cli.json").read_bytes()
    assert report.shapes == 4 and report.starts_tried == 0
    assert facedrive.load_rig(demo / "rig_lm_py.json").default_method == "blendshapes"


def test_baked_rig_equals_the_command_lines_and_animates_alike(demo, tmp_path):
    run_cli("bake", "--rig", demo / "rig.json", "--method", "biharmonic,hybrid", "--out", tmp_path / "cli.fdrig", "--quiet")
    report = facedrive.bake(demo / "rig.json", tmp_path / "py.fdrig", methods=["biharmonic", "hybrid"])
    assert (tmp_path / "py.fdrig").read_bytes() == (tmp_path / "cli.fdrig").read_bytes()
    assert report.bytes == (tmp_path / "py.fdrig").stat().st_size and report.vertices == 5379
    baked = facedrive.load_rig(tmp_path / "py.fdrig")
    assert baked.baked_with == report.precompute
    built = facedrive.load_rig(demo / "rig.json")
    np.testing.assert_array_equal(baked.rest_positions, built.rest_positions)
    a = facedrive.animate(baked, demo / "capture.csv", method="hybrid").positions
    b = facedrive.animate(built, demo / "capture.csv", method="hybrid").positions
    np.testing.assert_array_equal(a, b)


def test_a_rig_solved_on_a_simplified_copy_equals_the_command_lines(demo, tmp_path):
    run_cli("bake", "--rig", demo / "rig.json", "--coarse-vertices", "2000", "--out", tmp_path / "cli.fdrig", "--quiet")
    report = facedrive.bake(demo / "rig.json", tmp_path / "py.fdrig", coarse_vertices=2000)
    assert (tmp_path / "py.fdrig").read_bytes() == (tmp_path / "cli.fdrig").read_bytes()
    assert "coarse-vertices 2000 (solved on 2000 of 5379 points)" in report.precompute
    assert f"coarse-vertices {facedrive.COARSE_VERTICES};" in facedrive.bake(demo / "rig.json", tmp_path / "whole.fdrig").precompute
    with pytest.raises(facedrive.Error, match="coarse_vertices: a simplified copy needs at least 1000"):
        facedrive.load_rig(demo / "rig.json", coarse_vertices=10)


def test_grbf_needs_its_tables(demo):
    rig = facedrive.load_rig(demo / "rig.json")
    assert rig.supports("hybrid") and not rig.supports("grbf")
    with pytest.raises(facedrive.Error, match="grbf"):
        facedrive.animate(rig, demo / "capture.csv", method="grbf")
    assert facedrive.load_rig(demo / "rig.json", methods="grbf").supports("grbf")


def test_transfer_equals_the_command_lines(demo, tmp_path):
    # The demo face's poses carried onto the same face turned and in millimetres.
    mesh = facedrive.read_mesh(demo / "face.obj")
    with open(tmp_path / "head.obj", "w") as f:
        for x, y, z in mesh.vertices * 10:
            f.write(f"v {z!r} {y!r} {-x!r}\n")
        for a, b, c in mesh.triangles + 1:
            f.write(f"f {a} {b} {c}\n")
    (tmp_path / "cli").mkdir(), (tmp_path / "py").mkdir()
    run_cli("transfer", "--template", demo / "face.obj", "--template-blendshapes", demo / "shapes", "--mesh", tmp_path / "head.obj",
            "--out", tmp_path / "cli" / "head.glb", "--quiet")
    report = facedrive.transfer(demo / "face.obj", tmp_path / "head.obj", tmp_path / "py" / "head.glb", template_blendshapes=demo / "shapes")
    assert (tmp_path / "py" / "head.glb").read_bytes() == (tmp_path / "cli" / "head.glb").read_bytes()
    assert report.names == ["frame_0008", "frame_0016", "frame_0024", "frame_0032"]
    assert report.scale == pytest.approx(10, rel=1e-6) and report.residual_edges < 1e-3
    shapes = facedrive.read_blendshapes(tmp_path / "py" / "head.glb", tmp_path / "head.obj")
    template = facedrive.read_blendshapes(demo / "shapes", demo / "face.obj")
    turned = np.stack([template.deltas[..., 2], template.deltas[..., 1], -template.deltas[..., 0]], axis=-1) * 10
    np.testing.assert_allclose(shapes.deltas, turned, atol=1e-4 * np.abs(turned).max())  # the .glb's float32
