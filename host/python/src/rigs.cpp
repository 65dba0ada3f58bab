// Making, baking and loading rigs.
#include <pybind11/stl.h>

#include <facedrive/io/basis_transfer.h>
#include <facedrive/io/rig_baking.h>
#include <facedrive/io/rig_making.h>
#include <facedrive/video/video_rig.h>
#include "bindings.h"
#include "buffers.h"
#include "errors.h"
#include "rig_handle.h"

namespace fd::python {
namespace {

/// A label -> vertex (int) or point ((x, y, z) in mesh units) mapping as landmarks.
std::vector<Landmark> landmarksFrom(const py::object& given) {
    std::vector<Landmark> landmarks;
    if (given.is_none()) return landmarks;
    if (!py::isinstance<py::dict>(given)) throw py::type_error("landmarks: a dict of label -> vertex (int) or (x, y, z) is needed");
    for (const auto& [key, value] : given.cast<py::dict>()) {
        const std::string label = py::str(key);
        if (py::isinstance<py::int_>(value)) {
            landmarks.emplace_back(label, value.cast<int>());
        } else {
            const auto xyz = value.cast<std::vector<double>>();
            if (xyz.size() != 3) throw py::value_error("landmarks: " + label + " needs a vertex or a point of 3 numbers");
            landmarks.emplace_back(label, Eigen::Vector3d(xyz[0], xyz[1], xyz[2]));
        }
    }
    return landmarks;
}

/// A similarity's rotation and translation into `d` (its scale as each report gives it).
void putPlacement(py::dict& d, const SimilarityTransform& T) {
    d["rotation"] = bufferOf<double>(T.rotation);
    d["translation"] = std::vector<double>{T.translation.x(), T.translation.y(), T.translation.z()};
}

py::dict transferDict(const TransferReport& r) {
    py::dict d;
    d["names"] = r.names;
    d["template_vertices"] = r.templateVertices, d["head_vertices"] = r.headVertices;
    d["scale"] = r.alignment.scale;
    putPlacement(d, r.alignment);
    d["head_edge"] = r.headEdge;
    d["residual_edges"] = r.residualEdges, d["residual_p90_edges"] = r.residualP90Edges;
    d["reached"] = r.reached, d["covered"] = r.covered;
    d["template_magnitude"] = r.templateMagnitude, d["head_magnitude"] = r.headMagnitude;
    d["seconds"] = r.seconds;
    return d;
}

py::dict rigReport(const MadeRig& made) {
    const RigFit& fit = made.fit;
    py::list features, offSkin;
    for (size_t i = 0; i < fit.features.size(); ++i)
        features.append(py::make_tuple(fit.features[i].name, fit.features[i].vertex,
                                       i < fit.residuals.size() && fit.markerSpacing > 0 ? fit.residuals[i] / fit.markerSpacing : 0.0));  // landmarks: none
    for (size_t i = 0; i < fit.offSkin.size(); ++i) offSkin.append(py::make_tuple(fit.offSkin[i], fit.offSkinResiduals[i] / fit.markerSpacing));
    py::dict d;
    d["path"] = made.rig.path;
    d["features"] = features;
    d["off_skin"] = offSkin;
    d["marker_spacing"] = fit.markerSpacing;
    putPlacement(d, fit.transform);
    d["scale"] = fit.transform.scale * made.unitScale;
    d["scale_over_units"] = fit.transform.scale;
    d["starts_tried"] = fit.startsTried;
    d["units"] = made.rig.units;
    d["units_how"] = made.unitsHow;
    d["mocap_units"] = made.captureUnits.units;
    d["mocap_units_how"] = made.captureUnits.how;
    d["stabilize"] = made.stabilization.labels;
    d["stabilize_how"] = made.stabilization.how;
    d["warnings"] = made.captureWarnings;
    if (!made.stabilization.warning.empty()) d["warnings"].cast<py::list>().append(made.stabilization.warning);
    d["blendshapes"] = made.blendshapesPath.empty() ? py::none() : py::cast(made.blendshapesPath);
    d["shapes"] = made.blendshapes;
    d["silent_shapes"] = made.silentShapes;
    d["transfer"] = made.transfer ? py::object(transferDict(*made.transfer)) : py::none();
    return d;
}

py::dict makeRigFrom(const std::string& mesh, const std::string& mocap, const std::string& out, const std::string& blendshapes, const std::string& templatePath,
                     int frame, const py::object& landmarks, const std::string& units, const std::string& mocapUnits, const std::string& stabilize,
                     double rigidToleranceMm, const std::string& video) {
    if (mocap.empty() == video.empty()) throw FacedriveError("rig: give a capture (mocap) or a video (video), one of them");
    RigRequest request;
    request.meshPath = mesh, request.capturePath = mocap, request.outPath = out, request.blendshapesPath = blendshapes;
    request.templatePath = templatePath;
    request.frame = frame;
    request.landmarks = landmarksFrom(landmarks);
    request.units = units;
    request.captureUnits = mocapUnits;
    request.stabilize = parseStabilization(stabilize, rigidToleranceMm * 0.001);
    if (!video.empty()) {
        Result<video::MadeVideoRig> made = [&] {
            py::gil_scoped_release release;
            return video::makeVideoRig(request, video);
        }();
        const video::MadeVideoRig rig = unwrap(std::move(made));
        py::dict d = rigReport(rig.made);
        d["views_with_face"] = rig.landmarks.viewsWithFace;
        return d;
    }
    Result<MadeRig> made = [&] {
        py::gil_scoped_release release;
        return makeRig(request);
    }();
    py::dict d = rigReport(unwrap(std::move(made)));
    d["views_with_face"] = 0;
    return d;
}

py::dict transfer(const std::string& templatePath, const std::string& mesh, const std::string& out, const std::string& templateBlendshapes,
                  const std::vector<std::pair<int, int>>& landmarks, double reach) {
    TransferRequest request;
    request.templatePath = templatePath, request.headPath = mesh, request.outPath = out, request.templateBasis = templateBlendshapes;
    request.landmarks = landmarks;
    request.transfer.reach = reach;
    Result<TransferReport> report = [&] {
        py::gil_scoped_release release;
        return transferBasis(request);
    }();
    return transferDict(unwrap(std::move(report)));
}

PrecomputeSettings settingsFrom(const std::string& geodesics, const std::string& pbwWeights, const std::string& grbfKernel, double biharmonicLength,
                                int coarseVertices) {
    PrecomputeSettings s;
    s.geodesics = geodesics, s.pbwWeights = pbwWeights, s.grbfKernel = grbfKernel, s.biharmonicLength = biharmonicLength;
    s.coarseVertices = coarseVertices;
    unwrap(checkPrecomputeSettings(s));
    return s;
}

py::dict bake(const std::string& rig, const std::string& out, const std::string& mesh, const std::string& methods, const std::string& geodesics,
              const std::string& pbwWeights, const std::string& grbfKernel, double biharmonicLength, int coarseVertices) {
    const PrecomputeSettings settings = settingsFrom(geodesics, pbwWeights, grbfKernel, biharmonicLength, coarseVertices);
    Result<BakeReport> report = [&] {
        py::gil_scoped_release release;
        return bakeRig(rig, mesh, settings, methods, out);
    }();
    const BakeReport r = unwrap(std::move(report));
    py::dict d;
    d["vertices"] = r.vertices, d["features"] = r.features, d["shapes"] = r.blendshapes;
    d["precompute"] = r.precompute;
    d["precompute_s"] = r.timings.total();
    d["bytes"] = r.bytes;
    return d;
}

RigHandle loadRigFrom(const std::string& path, const std::string& mesh, const std::string& methods, const std::string& geodesics, const std::string& pbwWeights,
                      const std::string& grbfKernel, double biharmonicLength, int coarseVertices) {
    const PrecomputeSettings settings = settingsFrom(geodesics, pbwWeights, grbfKernel, biharmonicLength, coarseVertices);
    const std::vector<DeformationMethod> list = methods.empty() ? std::vector<DeformationMethod>{kDefaultMethod} : unwrap(parseMethodList(methods));
    Result<LoadedRig> loaded = [&] {
        py::gil_scoped_release release;
        return loadRig(path, rigOptions(settings, list), mesh);
    }();
    return RigHandle{std::make_shared<const LoadedRig>(unwrap(std::move(loaded)))};
}

std::vector<std::string> featureNames(const RigHandle& rig) {
    std::vector<std::string> names;
    for (const FeaturePoint& f : rig.runtime().features) names.push_back(f.name);
    return names;
}

}  // namespace

void bindRigs(py::module_& m) {
    m.def("rig", &makeRigFrom, py::arg("mesh"), py::arg("mocap"), py::arg("out"), py::arg("blendshapes") = "", py::arg("template") = "", py::arg("frame") = 0,
          py::arg("landmarks") = py::none(), py::arg("units") = "", py::arg("mocap_units") = "", py::arg("stabilize") = "", py::arg("rigid_tolerance_mm") = 2.0,
          py::arg("video") = "", "Makes a rig file as `facedrive rig` does (from a capture, or for a video) and returns its report");
    m.def("transfer", &transfer, py::arg("template"), py::arg("mesh"), py::arg("out"), py::arg("template_blendshapes") = "",
          py::arg("landmarks") = std::vector<std::pair<int, int>>{}, py::arg("reach") = 0.0,
          "Carries a template's blendshapes onto a head as `facedrive transfer` does and returns its report");
    m.def("bake", &bake, py::arg("rig"), py::arg("out"), py::arg("mesh") = "", py::arg("methods") = "all", py::arg("geodesics") = "marching",
          py::arg("pbw_weights") = "cos", py::arg("grbf_kernel") = "multiquadric", py::arg("biharmonic_length") = 0.0,
          py::arg("coarse_vertices") = kDefaultCoarseVertices, "Bakes a rig file as `facedrive bake` does");
    m.def("load_rig", &loadRigFrom, py::arg("path"), py::arg("mesh") = "", py::arg("methods") = "", py::arg("geodesics") = "marching",
          py::arg("pbw_weights") = "cos", py::arg("grbf_kernel") = "multiquadric", py::arg("biharmonic_length") = 0.0,
          py::arg("coarse_vertices") = kDefaultCoarseVertices, "A rig file (its precompute runs now) or a baked rig");
    py::class_<RigHandle>(m, "Rig", "A loaded rig: its mesh, features, basis and precomputed tables")
        .def_property_readonly("path", [](const RigHandle& r) { return r.file().path; })
        .def_property_readonly("units", [](const RigHandle& r) { return r.file().units; })
        .def_property_readonly("vertex_count", [](const RigHandle& r) { return r.runtime().mesh.vertexCount(); })
        .def_property_readonly("feature_names", &featureNames)
        .def_property_readonly("feature_vertices",
                               [](const RigHandle& r) {
                                   std::vector<int> v;
                                   for (const FeaturePoint& f : r.runtime().features) v.push_back(f.vertex);
                                   return v;
                               })
        .def_property_readonly("rest_positions", [](const RigHandle& r) { return bufferOf<double>(r.runtime().mesh.vertices); })
        .def_property_readonly("triangles", [](const RigHandle& r) { return bufferOf<int32_t>(r.runtime().mesh.triangles); })
        .def_property_readonly("shape_names", [](const RigHandle& r) { return r.runtime().blendshapes.names; })
        .def_property_readonly("default_method", [](const RigHandle& r) { return std::string(methodName(r.runtime().defaultMethod())); })
        .def_property_readonly("baked_with", [](const RigHandle& r) { return r.loaded->bakedWith; })
        .def_property_readonly("load_seconds", [](const RigHandle& r) { return r.loaded->loadSeconds; })
        .def("supports", [](const RigHandle& r, const std::string& method) {
            auto m = parseMethod(method);
            if (!m) throw py::value_error("method: " + method + " is not a method");
            return r.runtime().supports(*m);
        });
}

}  // namespace fd::python
