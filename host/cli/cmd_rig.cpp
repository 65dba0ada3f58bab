// `facedrive rig`: make a rig file from a mesh and a capture's neutral frame.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

#include <facedrive/capture/capture_plan.h>
#include <facedrive/capture/mocap_reader.h>
#include <facedrive/capture/rig_fitting.h>
#include <facedrive/core/atomic_file.h>
#include <facedrive/core/quoted_text.h>
#include <facedrive/core/text_parse.h>
#include <facedrive/core/units.h>
#include <facedrive/io/blendshape_files.h>
#include <facedrive/io/gltf_mesh.h>
#include <facedrive/io/mesh_file.h>
#include <facedrive/io/rig_file.h>
#include <facedrive/mesh/mesh_topology.h>
#include "commands.h"
#include "deformation_options.h"

namespace fd::cli {
namespace {

struct RigArgs {
    std::string mesh, mocap, out, blendshapes;
    int frame = 0;
    std::string landmarks;
    std::string units;        // empty: inferred from the head's size
    DeformationArgs capture;  // --mocap-units, --stabilize, --rigid-tolerance
    bool quiet = false;
};

/// LABEL:VERTEX or LABEL:x,y,z, comma-separated: a field with a colon starts a landmark,
/// the fields after it without one are the rest of its point.
Result<std::vector<Landmark>> parseLandmarks(const std::string& text) {
    std::vector<Landmark> landmarks;
    if (text.empty()) return landmarks;
    std::vector<std::pair<std::string, std::vector<std::string>>> groups;
    for (auto field : splitFields(text, ',')) {
        const std::string_view f = trim(field);
        const size_t colon = f.rfind(':');
        if (colon != std::string_view::npos) groups.push_back({std::string(f.substr(0, colon)), {std::string(f.substr(colon + 1))}});
        else if (!groups.empty()) groups.back().second.emplace_back(f);
        else return makeError(ErrorCode::InvalidInput, "--landmarks: " + quote(f) + " is not LABEL:VERTEX or LABEL:x,y,z");
    }
    for (const auto& [label, values] : groups) {
        int vertex = 0;
        Eigen::Vector3d point;
        if (values.size() == 1 && parseInt(values[0], vertex)) {
            landmarks.emplace_back(label, vertex);
        } else if (values.size() == 3 && parseDouble(values[0], point.x()) && parseDouble(values[1], point.y()) && parseDouble(values[2], point.z()) &&
                   point.allFinite()) {
            landmarks.emplace_back(label, point);
        } else {
            std::string given = label + ":";
            for (size_t i = 0; i < values.size(); ++i) given += (i ? "," : "") + values[i];
            return makeError(ErrorCode::InvalidInput, "--landmarks: " + quote(given) + " is not LABEL:VERTEX or LABEL:x,y,z");
        }
    }
    return landmarks;
}

/// "+Y" for a unit axis vector, else the vector itself.
std::string axisName(const Eigen::Vector3d& v) {
    for (int a = 0; a < 3; ++a)
        if (std::abs(std::abs(v[a]) - 1.0) < 1e-3) return std::string(v[a] > 0 ? "+" : "-") + "XYZ"[a];
    char text[64];
    std::snprintf(text, sizeof text, "(%.3f, %.3f, %.3f)", v.x(), v.y(), v.z());
    return text;
}

/// The shapes of `basis` that move none of `features` (the markers cannot call for them).
std::vector<std::string> silentShapes(const BlendshapeSet& basis, const Mesh& mesh, const std::vector<FeaturePoint>& features) {
    std::vector<std::string> silent;
    const double still = 1e-7 * boundingBoxDiagonal(mesh.vertices);
    for (size_t k = 0; k < basis.names.size(); ++k) {
        double moves = 0;
        for (const FeaturePoint& f : features) moves = std::max(moves, basis.deltas[k].row(f.vertex).norm());
        if (!(moves > still)) silent.push_back(basis.names[k]);
    }
    return silent;
}

int runRig(const RigArgs& args) {
    auto mesh = readMeshFile(args.mesh);
    if (!mesh) return reportError(mesh.error());
    // The mesh's units: --units, else the one in which it is a human head's size, else glTF's
    // metres or the OBJ default, centimetres.
    std::string units = args.units, unitsHow = "given";
    if (units.empty()) {
        const double diagonal = boundingBoxDiagonal(mesh->vertices);
        if (auto inferred = inferFaceUnits(diagonal)) {
            char how[96];
            std::snprintf(how, sizeof how, "inferred: the mesh spans %.3g cm", diagonal * *metresPerUnit(*inferred) * 100.0);
            units = *inferred, unitsHow = how;
        } else {
            units = isGltfPath(args.mesh) ? "m" : "cm";
            unitsHow = std::string(isGltfPath(args.mesh) ? "glTF's" : "the default") + "; its size is no human head's in any unit (give --units)";
        }
    }
    // The basis: --blendshapes, else a glTF mesh's own morph targets.
    std::string basisPath = args.blendshapes;
    std::optional<BlendshapeSet> basis;
    if (basisPath.empty() && isGltfPath(args.mesh)) {
        auto own = readBlendshapes(args.mesh, *mesh);
        if (own) basisPath = args.mesh, basis = std::move(*own);
    } else if (!basisPath.empty()) {
        auto read = readBlendshapes(basisPath, *mesh);
        if (!read) return reportError(read.error());
        basis = std::move(*read);
    }
    auto capture = readMocap(args.mocap);
    if (!capture) return reportError(capture.error());
    if (!args.quiet)
        for (const auto& w : capture->warnings) reportWarning(args.mocap + ": " + w);
    auto landmarks = parseLandmarks(args.landmarks);
    if (!landmarks) return reportError(landmarks.error());
    const CaptureUnits decided = decideCaptureUnits(args.capture.mocapUnits, *capture, args.frame, units);
    const std::string& captureUnits = decided.units;
    RigFitOptions options;
    options.frame = args.frame;
    options.unitScale = *metresPerUnit(captureUnits) / *metresPerUnit(units);
    options.landmarks = *landmarks;
    options.captureUp = capture->upAxis;
    auto fit = fitMarkersToMesh(*mesh, *capture, options, args.mocap);
    if (!fit) return reportError(fit.error());

    RigFile rig;
    rig.units = units;
    rig.features = fit->features;
    auto stabilization = chooseStabilizers(capturePlanOptions(args.capture).stabilize, {}, *capture, args.mocap, captureUnits);
    if (!stabilization) return reportError(stabilization.error());
    rig.stabilize = stabilization->labels;
    rig.alpha = 0.5;
    namespace fs = std::filesystem;
    const fs::path outDir = fs::absolute(args.out).parent_path();
    const std::string meshPath = fs::relative(fs::absolute(args.mesh), outDir).string();
    const std::string writtenBasis = basis ? fs::relative(fs::absolute(basisPath), outDir).string() : "";
    if (auto written = writeFileAtomically(args.out, formatRigFile(rig, meshPath, writtenBasis)); !written) return reportError(written.error());
    if (!args.quiet) {
        const SimilarityTransform& T = fit->transform;
        const double scale = T.scale * options.unitScale;  // capture units -> mesh units
        std::printf("facedrive rig: %zu of %d markers of %s on %s as features\n", fit->features.size(), capture->markerCount(), printable(args.mocap).c_str(),
                    printable(args.mesh).c_str());
        std::printf("  alignment:  %s; capture +X -> mesh %s, +Y -> %s, +Z -> %s\n",
                    landmarks->empty() ? ("searched (" + std::to_string(fit->startsTried) + " starts)").c_str() : "from the landmarks",
                    axisName(T.rotation.col(0)).c_str(), axisName(T.rotation.col(1)).c_str(), axisName(T.rotation.col(2)).c_str());
        std::printf("  units:      mesh %s (%s), capture %s (%s)\n", units.c_str(), unitsHow.c_str(), captureUnits.c_str(), decided.how.c_str());
        std::printf("  scale:      1 %s of the capture = %.5g %s of the mesh (%.4g times what the units say)\n", captureUnits.c_str(), scale, units.c_str(),
                    T.scale);
        std::printf("  offset:     (%.4g, %.4g, %.4g) %s\n", T.translation.x(), T.translation.y(), T.translation.z(), units.c_str());
        std::printf("  residuals:  distance from the surface in mean marker spacings (%.4g %s)\n", fit->markerSpacing, units.c_str());
        for (size_t i = 0; i < fit->features.size(); ++i)
            std::printf("    %-24s vertex %6d  %.3f\n", printable(fit->features[i].name).c_str(), fit->features[i].vertex,
                        fit->residuals[i] / fit->markerSpacing);
        for (size_t i = 0; i < fit->offSkin.size(); ++i)
            std::printf("    %-24s off the skin %.3f: not a feature\n", printable(fit->offSkin[i]).c_str(), fit->offSkinResiduals[i] / fit->markerSpacing);
        std::printf("  stabilise:  %s\n", stabilization->text().c_str());
        if (basis) {
            const std::vector<std::string> silent = silentShapes(*basis, *mesh, fit->features);
            std::printf("  blendshapes: %zu from %s", basis->names.size(), printable(basisPath).c_str());
            if (!silent.empty()) {
                std::printf("; %zu move no feature (the markers cannot call for them):", silent.size());
                for (const auto& name : silent) std::printf(" %s", quote(name).c_str());
            }
            std::printf("\n");
        }
        if (!stabilization->warning.empty()) reportWarning(stabilization->warning, "stabilize");
        std::printf("wrote %s\n", printable(args.out).c_str());
    }
    return 0;
}

}  // namespace

Command addRigCommand(CLI::App& parent) {
    auto a = std::make_shared<RigArgs>();
    CLI::App* app = parent.add_subcommand("rig", "Make a rig: align a capture's neutral markers to a mesh and put each on its nearest vertex");
    app->add_option("--mesh", a->mesh, "Target face mesh: .obj, or a glTF file (.glb, .gltf) whose morph targets become the rig's blendshapes")->required();
    app->add_option(
        "--blendshapes", a->blendshapes,
        "The face's blendshapes: a glTF file with morph targets (the mesh's, or an export of it) or a folder of OBJ shapes in the mesh's vertex order");
    app->add_option("--mocap", a->mocap, "Capture (.c3d, .trc, .csv) whose markers become the features")->required();
    app->add_option("--out", a->out, "Rig file to write (.json)")->required();
    app->add_option("--frame", a->frame, "Capture frame (0-based) with the neutral face")->capture_default_str();
    app->add_option("--landmarks", a->landmarks,
                    "Three or more markers placed by hand, LABEL:VERTEX (0-based) or LABEL:x,y,z (a point in mesh units, snapped to the surface), "
                    "comma-separated (default: orientation, scale and position are searched)");
    app->add_option(
           "--units", a->units,
           "Units of the mesh and the rig (default: the one in which the mesh is a human head's size, else m for glTF as the standard says, cm for OBJ)")
        ->check(CLI::IsMember({"mm", "cm", "m"}));
    app->add_option("--mocap-units", a->capture.mocapUnits, "Units of the capture (default: the file's, else --units)")
        ->check(CLI::IsMember({"mm", "cm", "m"}));
    app->add_option("--stabilize", a->capture.stabilize, "Markers that move with the skull, A,B,C; auto (default): the most rigid set of the take; none")
        ->default_str("auto");
    app->add_option("--rigid-tolerance", a->capture.rigidToleranceMm, "--stabilize auto: markers whose distances stay within this many mm are rigid together")
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
    app->add_flag("--quiet", a->quiet, "Print nothing but errors");
    return {app, [a] { return runRig(*a); }};
}

}  // namespace fd::cli
