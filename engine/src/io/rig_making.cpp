#include <facedrive/io/rig_making.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include <facedrive/capture/mocap_reader.h>
#include <facedrive/core/atomic_file.h>
#include <facedrive/core/units.h>
#include <facedrive/io/animation.h>
#include <facedrive/io/blendshape_files.h>
#include <facedrive/io/gltf_mesh.h>
#include <facedrive/io/mesh_file.h>
#include <facedrive/mesh/mesh_topology.h>

namespace fd {

MeshUnits decideMeshUnits(const std::string& given, const Mesh& mesh, const std::string& meshPath) {
    if (!given.empty()) return {given, "given", false};
    const double diagonal = boundingBoxDiagonal(mesh.vertices);
    if (auto inferred = inferFaceUnits(diagonal)) {
        char how[96];
        std::snprintf(how, sizeof how, "inferred: the mesh spans %.3g cm", diagonal * *metresPerUnit(*inferred) * 100.0);
        return {*inferred, how, false};
    }
    const bool gltf = isGltfPath(meshPath);
    return {gltf ? "m" : "cm", std::string(gltf ? "glTF's" : "the default") + "; its size is no human head's in any unit", true};
}

Result<MadeRig> makeRig(const RigRequest& request) {
    if (request.outPath.empty()) return makeOptionError(ErrorCode::InvalidInput, "outPath", "a rig needs a file to be written to");
    if (!request.units.empty() && !metresPerUnit(request.units))
        return makeOptionError(ErrorCode::InvalidInput, "units", "\"" + request.units + "\" is not a unit (mm, cm or m)");
    auto mesh = readMeshFile(request.meshPath);
    if (!mesh) return mesh.error();
    MadeRig made;
    const MeshUnits meshUnits = decideMeshUnits(request.units, *mesh, request.meshPath);
    const std::string& units = meshUnits.units;
    made.unitsHow = meshUnits.how, made.unitsUnsure = meshUnits.unsure;
    if (!request.templatePath.empty() && !request.blendshapesPath.empty())
        return makeOptionError(ErrorCode::InvalidInput, "templatePath", "a rig takes a basis or a template to make one from, not both");
    // The basis: the one given, else a glTF mesh's own morph targets (a template's comes later).
    std::optional<BlendshapeSet> basis;
    made.blendshapesPath = request.blendshapesPath;
    if (request.templatePath.empty() && made.blendshapesPath.empty() && isGltfPath(request.meshPath)) {
        if (auto own = readBlendshapes(request.meshPath, *mesh)) made.blendshapesPath = request.meshPath, basis = std::move(*own);
    } else if (!made.blendshapesPath.empty()) {
        auto read = readBlendshapes(made.blendshapesPath, *mesh);
        if (!read) return read.error();
        basis = std::move(*read);
    }
    if (request.features.empty()) {
        auto capture = readMocap(request.capturePath);
        if (!capture) return capture.error();
        made.captureWarnings = capture->warnings;
        made.captureMarkers = capture->markerCount();
        made.captureUnits = decideCaptureUnits(request.captureUnits, *capture, request.frame, units);
        RigFitOptions options;
        options.frame = request.frame;
        made.unitScale = options.unitScale = *metresPerUnit(made.captureUnits.units) / *metresPerUnit(units);
        options.landmarks = request.landmarks;
        options.captureUp = capture->upAxis;
        auto fit = fitMarkersToMesh(*mesh, *capture, options, request.capturePath);
        if (!fit) return fit.error();
        made.fit = std::move(*fit);
        auto stabilization = chooseStabilizers(request.stabilize, {}, *capture, request.capturePath, made.captureUnits.units);
        if (!stabilization) return stabilization.error();
        made.stabilization = std::move(*stabilization);
    } else {
        made.fit.features = request.features;  // the landmarks: the head stabilises itself (its pose is fitted per frame)
        made.captureUnits = {units, "the rig's"};
    }
    // A template's shapes carried onto the mesh, written beside the rig as its basis.
    if (!request.templatePath.empty()) {
        TransferRequest transfer;
        transfer.templatePath = request.templatePath;
        transfer.headPath = request.meshPath;
        const std::string stem = hasExtension(request.outPath, ".json") ? request.outPath.substr(0, request.outPath.size() - 5) : request.outPath;
        transfer.outPath = stem + ".shapes.glb";
        auto report = transferBasis(transfer);
        if (!report) return report.error();
        made.transfer = std::move(*report);
        made.blendshapesPath = transfer.outPath;
        auto read = readBlendshapes(made.blendshapesPath, *mesh);
        if (!read) {
            std::filesystem::remove(made.blendshapesPath);
            return read.error();
        }
        basis = std::move(*read);
    }

    made.rig.path = request.outPath;
    made.rig.meshPath = request.meshPath;
    made.rig.blendshapesPath = made.blendshapesPath;
    made.rig.units = units;
    made.rig.features = made.fit.features;
    made.rig.stabilize = made.stabilization.labels;
    made.rig.alpha = 0.5;
    if (basis) {
        made.blendshapes = static_cast<int>(basis->names.size());
        made.silentShapes = silentShapes(*basis, *mesh, made.fit.features);
    }
    namespace fs = std::filesystem;
    const fs::path outDir = fs::absolute(request.outPath).parent_path();
    const auto relative = [&](const std::string& path) { return path.empty() ? path : fs::relative(fs::absolute(path), outDir).string(); };
    made.text = formatRigFile(made.rig, relative(request.meshPath), relative(made.blendshapesPath));
    if (auto written = writeFileAtomically(request.outPath, made.text); !written) {
        if (made.transfer) std::filesystem::remove(made.blendshapesPath);  // nothing half made
        return written.error();
    }
    return made;
}

}  // namespace fd
