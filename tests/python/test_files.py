# The readers and the capture writer: arrays as the files hold them (checked against a
# reading of the text formats with numpy alone), the capture writer's bytes equal to
# `facedrive convert`'s, and views of facedrive's memory rather than copies.
import numpy as np

import facedrive
from conftest import FRAMES, POSES, run_cli


def obj_vertices(path):
    return np.array([[float(x) for x in line.split()[1:4]] for line in open(path) if line.startswith("v ")])


def test_mesh_is_the_objs_vertices_and_triangles(demo):
    mesh = facedrive.read_mesh(demo / "face.obj")
    assert mesh.vertices.dtype == np.float64 and mesh.triangles.dtype == np.int32
    np.testing.assert_array_equal(mesh.vertices, obj_vertices(demo / "face.obj"))
    faces = np.array([[int(f.split("/")[0]) - 1 for f in line.split()[1:4]] for line in open(demo / "face.obj") if line.startswith("f ")])
    np.testing.assert_array_equal(mesh.triangles, faces)


def test_arrays_are_views_of_facedrives_memory(demo):
    mesh = facedrive.read_mesh(demo / "face.obj")
    assert not mesh.vertices.flags.owndata and mesh.vertices.base is not None  # the buffer, not a copy
    assert mesh.vertices.flags.c_contiguous


def test_capture_is_the_csvs_columns_with_nan_where_missing(demo, tmp_path):
    capture = facedrive.read_capture(demo / "capture.csv")
    assert capture.positions.shape == (FRAMES, len(capture.labels), 3)
    assert capture.rate_hz == 30.0
    header = open(demo / "capture.csv").readline().strip().split(",")
    table = np.genfromtxt(demo / "capture.csv", delimiter=",", skip_header=1)
    for m, label in enumerate(capture.labels[:5]):
        column = header.index(label + "_X")
        np.testing.assert_allclose(capture.positions[:, m, :], table[:, column:column + 3], rtol=1e-12)
    # A sample removed in Python is missing once written and read back.
    capture.positions[3, 2, :] = np.nan
    facedrive.write_capture(capture, tmp_path / "holey.csv")
    again = facedrive.read_capture(tmp_path / "holey.csv")
    assert np.isnan(again.positions[3, 2]).all()
    assert np.isfinite(np.delete(again.positions.reshape(-1, 3), 3 * len(capture.labels) + 2, axis=0)).all()


def test_written_capture_equals_convert_byte_for_byte(demo, tmp_path):
    (tmp_path / "cli").mkdir(), (tmp_path / "py").mkdir()
    for name in ("take.csv", "take.trc"):  # a TRC names itself inside
        run_cli("convert", demo / "capture.csv", tmp_path / "cli" / name)
        facedrive.write_capture(facedrive.read_capture(demo / "capture.csv"), tmp_path / "py" / name)
        assert (tmp_path / "py" / name).read_bytes() == (tmp_path / "cli" / name).read_bytes()


def test_basis_is_each_pose_minus_the_rest(demo):
    basis = facedrive.read_blendshapes(demo / "shapes", demo / "face.obj")
    assert basis.names == list(POSES)
    rest = obj_vertices(demo / "face.obj")
    for k, pose in enumerate(POSES):
        np.testing.assert_allclose(basis.deltas[k], obj_vertices(demo / "shapes" / f"{pose}.obj") - rest, atol=1e-12)


def test_point_cache_and_weights_read_back(demo):
    cache = facedrive.read_point_cache(demo / "demo.pc2")
    assert cache.positions.shape == (FRAMES, 5379, 3) and cache.positions.dtype == np.float32
    raw = np.fromfile(demo / "demo.pc2", dtype="<f4", offset=32).reshape(FRAMES, -1, 3)
    np.testing.assert_array_equal(cache.positions, raw)
