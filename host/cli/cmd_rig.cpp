// `facedrive rig`: make a rig file from a mesh and a capture's neutral frame.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>

#include <facedrive/core/quoted_text.h>
#include <facedrive/core/text_parse.h>
#include <facedrive/io/rig_making.h>
#include <facedrive/video/video_rig.h>
#include "commands.h"
#include "deformation_options.h"

namespace fd::cli {
namespace {

struct RigArgs {
    std::string mesh, mocap, video, texture, out, blendshapes, templatePath;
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

/// A rig for videos: the 68 landmarks found on renders of the mesh become its features.
int runVideoRig(const RigArgs& args, const RigRequest& request) {
    auto rig = video::makeVideoRig(request, args.video, args.texture);
    if (!rig) return reportError(rig.error());
    if (args.quiet) return 0;
    const MadeRig& made = rig->made;
    double spread = 0;
    for (double s : rig->landmarks.spread) spread = std::max(spread, s);
    std::printf("facedrive rig: the %zu facial landmarks on %s as features, for %s (%s)\n", rig->landmarks.features.size(), printable(args.mesh).c_str(),
                printable(args.video).c_str(), rig->videoDescription.c_str());
    std::printf("  found:      on %d of %d renders of the head (front and turned), %.3g %s apart at most between them\n", rig->landmarks.viewsWithFace,
                rig->landmarks.views, spread, made.rig.units.c_str());
    std::printf("  units:      mesh %s (%s%s)\n", made.rig.units.c_str(), made.unitsHow.c_str(), made.unitsUnsure ? " (give --units)" : "");
    if (!made.blendshapesPath.empty()) std::printf("  blendshapes: %d from %s\n", made.blendshapes, printable(made.blendshapesPath).c_str());
    std::printf("  start the take with a neutral face: its first frame with a face is the neutral one (or give --neutral-frame to animate)\n");
    std::printf("wrote %s\n", printable(args.out).c_str());
    return 0;
}

int runRig(const RigArgs& args) {
    auto landmarks = parseLandmarks(args.landmarks);
    if (!landmarks) return reportError(landmarks.error());
    RigRequest request;
    request.meshPath = args.mesh, request.capturePath = args.mocap, request.blendshapesPath = args.blendshapes, request.outPath = args.out;
    request.templatePath = args.templatePath;
    request.frame = args.frame;
    request.landmarks = *landmarks;
    request.units = args.units;
    request.captureUnits = args.capture.mocapUnits;
    request.stabilize = capturePlanOptions(args.capture).stabilize;
    if (!args.video.empty()) return runVideoRig(args, request);
    if (args.mocap.empty()) return reportError(makeError(ErrorCode::InvalidInput, "rig needs --mocap (a marker capture) or --video"));
    auto made = makeRig(request);
    if (!made) return reportError(made.error());
    if (args.quiet) return 0;
    for (const auto& w : made->captureWarnings) reportWarning(args.mocap + ": " + w);
    const RigFit& fit = made->fit;
    const SimilarityTransform& T = fit.transform;
    const std::string& units = made->rig.units;
    const std::string& captureUnits = made->captureUnits.units;
    std::printf("facedrive rig: %zu of %d markers of %s on %s as features\n", fit.features.size(), made->captureMarkers, printable(args.mocap).c_str(),
                printable(args.mesh).c_str());
    std::printf("  alignment:  %s; capture +X -> mesh %s, +Y -> %s, +Z -> %s\n",
                landmarks->empty() ? ("searched (" + std::to_string(fit.startsTried) + " starts)").c_str() : "from the landmarks",
                axisName(T.rotation.col(0)).c_str(), axisName(T.rotation.col(1)).c_str(), axisName(T.rotation.col(2)).c_str());
    std::printf("  units:      mesh %s (%s%s), capture %s (%s)\n", units.c_str(), made->unitsHow.c_str(), made->unitsUnsure ? " (give --units)" : "",
                captureUnits.c_str(), made->captureUnits.how.c_str());
    std::printf("  scale:      1 %s of the capture = %.5g %s of the mesh (%.4g times what the units say)\n", captureUnits.c_str(), T.scale * made->unitScale,
                units.c_str(), T.scale);
    std::printf("  offset:     (%.4g, %.4g, %.4g) %s\n", T.translation.x(), T.translation.y(), T.translation.z(), units.c_str());
    std::printf("  residuals:  distance from the surface in mean marker spacings (%.4g %s)\n", fit.markerSpacing, units.c_str());
    for (size_t i = 0; i < fit.features.size(); ++i)
        std::printf("    %-24s vertex %6d  %.3f\n", printable(fit.features[i].name).c_str(), fit.features[i].vertex, fit.residuals[i] / fit.markerSpacing);
    for (size_t i = 0; i < fit.offSkin.size(); ++i)
        std::printf("    %-24s off the skin %.3f: not a feature\n", printable(fit.offSkin[i]).c_str(), fit.offSkinResiduals[i] / fit.markerSpacing);
    std::printf("  stabilise:  %s\n", made->stabilization.text().c_str());
    if (made->transfer) {
        const TransferReport& t = *made->transfer;
        std::printf(
            "  template:   %zu shapes of %s carried across in %.2f s: %.0f%% of it reaches the mesh, %.3f edge lengths from it (median), "
            "%.0f%% of the mesh covered\n",
            t.names.size(), printable(args.templatePath).c_str(), t.seconds, 100 * t.reached, t.residualEdges, 100 * t.covered);
    }
    if (!made->blendshapesPath.empty()) {
        std::printf("  blendshapes: %d from %s", made->blendshapes, printable(made->blendshapesPath).c_str());
        if (!made->silentShapes.empty()) {
            std::printf("; %zu move no feature (the markers cannot call for them):", made->silentShapes.size());
            for (const auto& name : made->silentShapes) std::printf(" %s", quote(name).c_str());
        }
        std::printf("\n");
    }
    if (!made->stabilization.warning.empty()) reportWarning(made->stabilization.warning, "stabilize");
    std::printf("wrote %s\n", printable(args.out).c_str());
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
    app->add_option("--template", a->templatePath,
                    "A template face with blendshapes (a glTF file with morph targets) whose shapes, carried onto the mesh (as `facedrive transfer` "
                    "does), become the rig's basis, written beside it as RIG.shapes.glb")
        ->excludes("--blendshapes");
    app->add_option("--mocap", a->mocap, "Capture (.c3d, .trc, .csv) whose markers become the features");
    app->add_option("--video", a->video,
                    "A video (or folder of frames) the rig is for: the 68 facial landmarks, found on renders of the mesh, become the features")
        ->excludes("--mocap");
    app->add_option("--texture", a->texture,
                    "With --video: the head's colour map (PNG, JPEG), seen through a glTF mesh's UVs, on the renders the landmarks are found on")
        ->needs("--video");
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
