# The C interface (libfacedrive.so, facedrive.h) from C# with Mono, as a Unity native plugin
# calls it: host/c/csharp/Facedrive.cs and tests/csharp/FacedriveTest.cs compiled with mcs,
# frames of a real take solved and deformed into managed arrays, equal to the C++ result
# (the Python module's Animator, the same engine) bit for bit.
import os
import shutil
import subprocess

import numpy as np
import pytest

import facedrive

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCES = [os.path.join(HERE, "..", "..", "host", "c", "csharp", "Facedrive.cs"), os.path.join(HERE, "..", "csharp", "FacedriveTest.cs")]


@pytest.fixture(scope="module")
def csharp_test(tmp_path_factory):
    for tool in ("mcs", "mono"):
        if not shutil.which(tool):
            pytest.fail(f"{tool} not found (Debian: mono-mcs mono-runtime; scripts/install_deps.sh tests)")
    exe = tmp_path_factory.mktemp("csharp") / "FacedriveTest.exe"
    subprocess.run(["mcs", "-nologo", "-warnaserror", f"-out:{exe}", *SOURCES], check=True, capture_output=True, timeout=120)
    return exe


@pytest.mark.parametrize("method", ["hybrid", "blendshapes"])
def test_csharp_deforms_into_managed_arrays_as_cpp_does(csharp_test, shapes_rig, demo, tmp_path, method):
    baked = tmp_path / "face.fdrig"
    facedrive.bake(shapes_rig, baked)
    rig = facedrive.load_rig(baked)
    features = facedrive.animate(rig, demo / "capture.csv", method=method).features[::8]  # what a take's plan gives, 5 frames
    features[2, 3] = np.nan  # a feature missing in one frame
    features.astype("<f8").tofile(tmp_path / "features.f64")
    env = dict(os.environ, LD_LIBRARY_PATH=os.path.join(os.environ["FACEDRIVE_BUILD_DIR"], "host", "c"))
    done = subprocess.run(["mono", str(csharp_test), str(baked), method, str(tmp_path / "features.f64"), str(tmp_path)], env=env,
                          capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stdout + done.stderr

    v, k = len(rig.rest_positions), len(rig.shape_names)
    animator = facedrive.Animator(rig, method=method)
    frames = len(features)
    positions = np.fromfile(tmp_path / "positions.f32", "<f4").reshape(frames, v, 3)
    normals = np.fromfile(tmp_path / "normals.f32", "<f4").reshape(frames, v, 3)
    weights = np.fromfile(tmp_path / "weights.f32", "<f4").reshape(frames, -1)
    for f in range(frames):
        expected, expected_normals = animator.evaluate(features[f], normals=True)
        assert np.array_equal(positions[f], expected), f"frame {f}: positions differ from C++"
        assert np.array_equal(normals[f], expected_normals), f"frame {f}: normals differ from C++"
        if method == "blendshapes":
            assert weights.shape[1] == k and np.array_equal(weights[f], animator.weights), f"frame {f}: weights differ from C++"
    counts = (tmp_path / "rig.txt").read_text().split()
    assert counts[:4] == [str(v), str(len(rig.triangles)), str(len(rig.feature_names)), str(k)]
    assert counts[4] == "blendshapes" and counts[5] == rig.feature_names[0] and counts[6] == str(rig.feature_vertices[0])
    assert counts[7] == facedrive.__version__
