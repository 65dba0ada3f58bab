# Bad input raises facedrive.Error (or ValueError/TypeError for arrays and arguments of the
# wrong kind) with the library's message naming the source and the problem; the
# interpreter goes on, and nothing is half-written.
import numpy as np
import pytest

import facedrive


def test_unreadable_files_name_themselves(tmp_path):
    (tmp_path / "face.obj").write_text("v 0 0 0\nv 1 0 0\nf 1 2 9\n")
    with pytest.raises(facedrive.Error, match="face.obj"):
        facedrive.read_mesh(tmp_path / "face.obj")
    (tmp_path / "take.c3d").write_bytes(b"\x02\x50" + bytes(100))
    with pytest.raises(facedrive.Error, match="take.c3d"):
        facedrive.read_capture(tmp_path / "take.c3d")
    with pytest.raises(facedrive.Error, match="missing.csv"):
        facedrive.read_capture(tmp_path / "missing.csv")
    (tmp_path / "cache.pc2").write_bytes(b"POINTCACHE2\x00" + bytes(7))
    with pytest.raises(facedrive.Error, match="cache.pc2"):
        facedrive.read_point_cache(tmp_path / "cache.pc2")


def test_a_truncated_baked_rig_is_refused(demo, tmp_path):
    facedrive.bake(demo / "rig.json", tmp_path / "face.fdrig", methods="biharmonic")
    data = (tmp_path / "face.fdrig").read_bytes()
    (tmp_path / "cut.fdrig").write_bytes(data[: len(data) // 2])
    with pytest.raises(facedrive.Error, match="cut.fdrig"):
        facedrive.load_rig(tmp_path / "cut.fdrig")


def test_option_errors_start_with_the_keyword(demo, tmp_path):
    with pytest.raises(facedrive.Error, match="^units: "):
        facedrive.rig(demo / "face.obj", demo / "capture.csv", tmp_path / "r.json", units="furlong")
    with pytest.raises(facedrive.Error, match="^geodesics: "):
        facedrive.load_rig(demo / "rig.json", geodesics="dijkstra")
    with pytest.raises(facedrive.Error, match="^backend: "):
        facedrive.animate(demo / "rig.json", demo / "capture.csv", backend="cuda")
    with pytest.raises(facedrive.Error, match="capture.csv: neutral frame 1000 out of range"):
        facedrive.animate(demo / "rig.json", demo / "capture.csv", neutral_frame=1000)
    with pytest.raises(facedrive.Error, match="^weights_out: "):
        facedrive.animate(demo / "rig.json", demo / "capture.csv", weights_out=tmp_path / "w.csv")
    assert not (tmp_path / "w.csv").exists() and not (tmp_path / "r.json").exists()


def test_landmarks_that_are_not_markers_or_vertices(demo, tmp_path):
    with pytest.raises(facedrive.Error, match="Nose_Tip"):
        facedrive.rig(demo / "face.obj", demo / "capture.csv", tmp_path / "r.json", landmarks={"Nose_Tip": 1, "A": 2, "B": 3})
    with pytest.raises(TypeError):
        facedrive.rig(demo / "face.obj", demo / "capture.csv", tmp_path / "r.json", landmarks=["ForeHead_M"])
    assert not (tmp_path / "r.json").exists()


def test_a_failing_take_writes_nothing(demo, tmp_path):
    with pytest.raises(facedrive.Error, match="strict"):
        facedrive.animate(demo / "rig.json", demo / "capture.csv", out=tmp_path / "x.pc2", strict=True, max_displacement=1e-6)
    assert list(tmp_path.iterdir()) == []


def test_arrays_of_the_wrong_kind(demo):
    rig = facedrive.load_rig(demo / "rig.json")
    animator = facedrive.Animator(rig)
    n = len(rig.feature_names)
    with pytest.raises(ValueError, match="features"):
        animator.evaluate(np.zeros((n, 2)))
    with pytest.raises(ValueError, match="rows"):
        animator.evaluate(np.zeros((n + 1, 3)))
    with pytest.raises(ValueError, match="float32 or float64"):
        animator.evaluate(np.zeros((n, 3), dtype=np.int64))
    features = rig.rest_positions[rig.feature_vertices].copy()
    features[3, 1] = np.inf
    with pytest.raises(facedrive.Error, match="infinite|finite"):
        animator.evaluate(features)
    # After all that, the animator still works: the rest pose gives the rest mesh.
    rest = animator.evaluate(rig.rest_positions[rig.feature_vertices][:, :].astype(np.float32).astype(np.float64))
    np.testing.assert_allclose(rest, rig.rest_positions, atol=1e-4)
    with pytest.raises(ValueError, match="frames"):
        facedrive.compare_with_truth(np.zeros((2, rig.vertex_count, 3)), np.zeros((3, rig.vertex_count, 3)), rig.rest_positions)


def test_strided_and_float32_input_reads_the_same(demo):
    rig = facedrive.load_rig(demo / "rig.json")
    take = facedrive.animate(rig, demo / "capture.csv")
    animator = facedrive.Animator(rig)
    expected = animator.evaluate(take.features[9])
    wide = np.zeros((len(rig.feature_names), 6))
    wide[:, ::2] = take.features[9]
    np.testing.assert_array_equal(facedrive.Animator(rig).evaluate(wide[:, ::2]), expected)  # a strided view
    fortran = np.asfortranarray(take.features[9])
    np.testing.assert_array_equal(facedrive.Animator(rig).evaluate(fortran), expected)
