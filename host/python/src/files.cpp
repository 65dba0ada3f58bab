// Readers (and the capture writer) of every format the command line reads.
#include <pybind11/stl.h>

#include <cmath>

#include <facedrive/capture/mocap_reader.h>
#include <facedrive/io/blendshape_files.h>
#include <facedrive/io/mesh_file.h>
#include <facedrive/io/point_cache.h>
#include <facedrive/io/weight_tracks.h>
#include "bindings.h"
#include "buffers.h"
#include "errors.h"

namespace fd::python {
namespace {

py::dict meshDict(const Mesh& mesh) {
    py::dict d;
    d["vertices"] = bufferOf<double>(mesh.vertices);
    d["triangles"] = bufferOf<int32_t>(mesh.triangles);
    return d;
}

py::dict readCapture(const std::string& path) {
    const MarkerSet capture = unwrap(readMocap(path));
    std::vector<double> positions(capture.positions.size());
    for (int k = 0; k < capture.frameCount(); ++k)
        for (Eigen::Index j = 0; j < capture.positions.cols(); ++j) positions[k * capture.positions.cols() + j] = capture.positions(k, j);
    py::dict d;
    d["labels"] = capture.labels;
    d["positions"] = Buffer(std::move(positions), {capture.frameCount(), capture.markerCount(), 3});
    d["rate_hz"] = capture.rateHz > 0 ? py::cast(capture.rateHz) : py::none();
    d["units"] = capture.units.empty() ? py::none() : py::cast(capture.units);
    d["first_frame"] = capture.firstFrame;
    d["warnings"] = capture.warnings;
    return d;
}

void writeCapture(const std::vector<std::string>& labels, const py::buffer& positions, const std::string& path, std::optional<double> rateHz,
                  const std::string& units) {
    py::ssize_t frames = 0, markers = 0;
    const std::vector<double> values = valuesFrom(positions, "positions", frames, markers);
    if (markers != static_cast<py::ssize_t>(labels.size()))
        throw py::value_error("positions: " + std::to_string(labels.size()) + " markers (one per label) are needed, this array has " + std::to_string(markers));
    MarkerSet capture;
    capture.labels = labels;
    capture.rateHz = rateHz.value_or(0.0);
    capture.units = units;
    capture.positions = Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(values.data(), frames, 3 * markers);
    unwrap(writeMocap(capture, path));
}

py::dict readBasis(const std::string& path, const std::string& meshPath) {
    const Mesh mesh = unwrap(readMeshFile(meshPath));
    const BlendshapeSet basis = unwrap(readBlendshapes(path, mesh));
    const size_t v = static_cast<size_t>(mesh.vertexCount());
    std::vector<double> deltas(basis.deltas.size() * v * 3);
    for (size_t k = 0; k < basis.deltas.size(); ++k)
        for (size_t i = 0; i < v; ++i)
            for (int c = 0; c < 3; ++c) deltas[(k * v + i) * 3 + c] = basis.deltas[k](i, c);
    py::dict d;
    d["names"] = basis.names;
    d["deltas"] = Buffer(std::move(deltas), {static_cast<py::ssize_t>(basis.deltas.size()), static_cast<py::ssize_t>(v), 3});
    return d;
}

py::dict readCache(const std::string& path) {
    PointCache cache = unwrap(readPointCache(path));
    std::vector<float> positions;
    positions.reserve(cache.samples.size() * cache.pointCount * 3);
    for (const auto& frame : cache.samples) positions.insert(positions.end(), frame.begin(), frame.end());
    py::dict d;
    d["positions"] = Buffer(std::move(positions), {static_cast<py::ssize_t>(cache.samples.size()), cache.pointCount, 3});
    d["start_frame"] = cache.startFrame;
    d["sample_rate"] = cache.sampleRate;
    return d;
}

py::dict readWeights(const std::string& path) {
    const WeightTrack track = unwrap(readWeightTrack(path));
    std::vector<double> weights(track.weights.size());
    for (Eigen::Index k = 0; k < track.weights.rows(); ++k)
        for (Eigen::Index j = 0; j < track.weights.cols(); ++j) weights[k * track.weights.cols() + j] = track.weights(k, j);
    py::dict d;
    d["names"] = track.names;
    d["times"] = track.times;
    d["weights"] = Buffer(std::move(weights), {track.weights.rows(), track.weights.cols()});
    return d;
}

}  // namespace

void bindFiles(py::module_& m) {
    m.def(
        "read_mesh", [](const std::string& path) { return meshDict(unwrap(readMeshFile(path))); }, py::arg("path"),
        "A mesh (OBJ, glTF): {'vertices': (V, 3) float64, 'triangles': (T, 3) int32}");
    m.def("read_capture", &readCapture, py::arg("path"),
          "A marker capture (C3D, TRC, CSV): labels, positions (frames, markers, 3) float64 with NaN where a sample is missing, rate_hz, units, "
          "first_frame, warnings");
    m.def("write_capture", &writeCapture, py::arg("labels"), py::arg("positions"), py::arg("path"), py::arg("rate_hz") = py::none(), py::arg("units") = "",
          "Writes a capture as CSV or TRC (by the path's extension), NaN as missing samples, atomically");
    m.def("read_blendshapes", &readBasis, py::arg("path"), py::arg("mesh"),
          "A blendshape basis (a glTF file with morph targets, an export of the mesh found by position, or a folder of OBJ shapes) for the mesh at "
          "`mesh`: names, deltas (K, V, 3) float64");
    m.def("read_point_cache", &readCache, py::arg("path"), "A PC2 point cache: positions (frames, V, 3) float32, start_frame, sample_rate");
    m.def("read_weights", &readWeights, py::arg("path"),
          "Blendshape weights per frame (the CSV of animate's weights_out, or a glTF file's first morph-target animation): names, times, weights "
          "(frames, K) float64");
}

}  // namespace fd::python
