// `facedrive rig`: make a rig file from a mesh and a capture's neutral frame.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

#include <facedrive/core/atomic_file.h>
#include <facedrive/capture/mocap_reader.h>
#include <facedrive/mesh/obj_reader.h>
#include <facedrive/io/rig_file.h>
#include <facedrive/capture/rig_fitting.h>
#include <facedrive/core/text_parse.h>
#include "commands.h"

namespace fd::cli {
namespace {

struct RigArgs {
    std::string mesh, mocap, out;
    int frame = 0;
    std::string landmarks;
    std::string units = "cm";
    std::string mocapUnits;
    std::string stabilize;
    bool quiet = false;
};

Result<std::vector<std::pair<std::string, int>>> parseLandmarks(const std::string& text) {
    std::vector<std::pair<std::string, int>> pairs;
    if (text.empty()) return pairs;
    for (auto field : splitFields(text, ',')) {
        const std::string_view f = trim(field);
        const size_t colon = f.rfind(':');
        int vertex = 0;
        if (colon == std::string_view::npos || !parseInt(f.substr(colon + 1), vertex))
            return makeError(ErrorCode::InvalidInput, "--landmarks: '" + std::string(f) + "' is not LABEL:VERTEX");
        pairs.emplace_back(std::string(f.substr(0, colon)), vertex);
    }
    return pairs;
}

int runRig(const RigArgs& args) {
    auto mesh = loadMesh(args.mesh);
    if (!mesh) return reportError(mesh.error());
    auto capture = readMocap(args.mocap);
    if (!capture) return reportError(capture.error());
    auto landmarks = parseLandmarks(args.landmarks);
    if (!landmarks) return reportError(landmarks.error());
    const std::string captureUnits = !args.mocapUnits.empty() ? args.mocapUnits : !capture->units.empty() ? capture->units : args.units;
    RigFitOptions options;
    options.frame = args.frame;
    options.unitScale = *metresPerUnit(captureUnits) / *metresPerUnit(args.units);
    options.landmarks = *landmarks;
    auto fit = fitMarkersToMesh(*mesh, *capture, options, args.mocap);
    if (!fit) return reportError(fit.error());

    RigFile rig;
    rig.units = args.units;
    rig.features = fit->features;
    for (auto field : splitFields(args.stabilize, ',')) {
        const std::string name(trim(field));
        if (name.empty()) continue;
        if (std::none_of(rig.features.begin(), rig.features.end(), [&](const FeaturePoint& f) { return f.name == name; }))
            return reportError(makeError(ErrorCode::InvalidInput, "--stabilize: '" + name + "' is not a marker of " + args.mocap));
        rig.stabilize.push_back(name);
    }
    rig.alpha = 0.5;
    namespace fs = std::filesystem;
    const fs::path outDir = fs::absolute(args.out).parent_path();
    const std::string meshPath = fs::relative(fs::absolute(args.mesh), outDir).string();
    if (auto written = writeFileAtomically(args.out, formatRigFile(rig, meshPath)); !written) return reportError(written.error());
    if (!args.quiet) {
        std::printf("facedrive rig: %zu markers of %s on %s (scale %.4f after alignment)\n", fit->features.size(), args.mocap.c_str(), args.mesh.c_str(),
                    fit->transform.scale);
        for (size_t i = 0; i < fit->features.size(); ++i)
            std::printf("  %-20s vertex %6d  residual %.3f %s\n", fit->features[i].name.c_str(), fit->features[i].vertex, fit->residuals[i], args.units.c_str());
        std::printf("wrote %s\n", args.out.c_str());
    }
    return 0;
}

}  // namespace

Command addRigCommand(CLI::App& parent) {
    auto a = std::make_shared<RigArgs>();
    CLI::App* app = parent.add_subcommand("rig", "Make a rig: align a capture's neutral markers to a mesh and put each on its nearest vertex");
    app->add_option("--mesh", a->mesh, "Target face mesh (.obj)")->required();
    app->add_option("--mocap", a->mocap, "Capture (.c3d, .trc, .csv) whose markers become the features")->required();
    app->add_option("--out", a->out, "Rig file to write (.json)")->required();
    app->add_option("--frame", a->frame, "Capture frame (0-based) with the neutral face")->capture_default_str();
    app->add_option("--landmarks", a->landmarks, "Three or more LABEL:VERTEX pairs for the initial alignment (0-based vertices)");
    app->add_option("--units", a->units, "Units of the mesh and the rig")->check(CLI::IsMember({"mm", "cm", "m"}))->capture_default_str();
    app->add_option("--mocap-units", a->mocapUnits, "Units of the capture (default: the file's, else --units)")->check(CLI::IsMember({"mm", "cm", "m"}));
    app->add_option("--stabilize", a->stabilize, "Markers on rigid skin to record as the rig's stabilisation set, A,B,C");
    app->add_flag("--quiet", a->quiet, "Print nothing but errors");
    return {app, [a] { return runRig(*a); }};
}

}  // namespace fd::cli
