// `facedrive animate`: drive a rigged face from a capture into a point cache (PC2, MDD), a glTF file or OBJ frames.
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <memory>

#include <facedrive/io/animation.h>
#include <facedrive/capture/capture_to_features.h>
#include <facedrive/capture/plausibility.h>
#include <facedrive/core/quoted_text.h>
#include <facedrive/capture/marker_filters.h>
#include <facedrive/capture/mocap_reader.h>
#include "gltf_options.h"
#include "backend.h"
#include "commands.h"
#include "deformation_options.h"
#include "json_text.h"
#include "rig_input.h"

namespace fd::cli {
namespace {

struct AnimateArgs {
    std::string rig, mesh, mocap, out;
    std::string method = methodName(kDefaultMethod);
    double alpha = -1.0;  // < 0: the rig file's alpha, else 0.5
    DeformationArgs deformation;
    std::string labelMap;
    int smooth = 0;
    double fps = 0.0;
    std::string backend = "cpu";
    double maxDisplacement = 0.25;  // of the face's size
    double maxJump = 0.1;           // of the face's size, per frame
    bool strict = false;
    bool compactTables = false;
    GltfExportOptions gltf;  // --targets, --max-targets, --no-normal-targets (.glb); rate and units set when run
    bool quiet = false;
    bool json = false;
};

int runAnimate(const AnimateArgs& args) {
    const bool chatty = !args.quiet && !args.json;
    auto capture = readMocap(args.mocap);
    if (!capture) return reportError(capture.error());
    if (!args.quiet)
        for (const auto& w : capture->warnings) reportWarning(args.mocap + ": " + w);
    if (!args.labelMap.empty()) {
        auto map = readLabelMap(args.labelMap);
        if (!map) return reportError(map.error());
        if (auto renamed = renameMarkers(*capture, *map, args.mocap); !renamed) return reportError(renamed.error());
    }
    if (args.fps > 0 && !(capture->rateHz > 0))
        return reportError(makeError(ErrorCode::InvalidInput, args.mocap + ": --fps needs the capture's rate, and the file gives none (add a time_s column)"));
    smoothMarkers(*capture, args.smooth);

    const DeformationMethod method = *parseMethod(args.method);
    auto loaded = loadRigInput(args.rig, args.mesh, args.deformation, {method});
    if (!loaded) return reportError(loaded.error());
    const RigFile* rigFile = &loaded->file;
    if (args.compactTables)
        if (auto compacted = compactBiharmonicTables(loaded->runtime.tables); !compacted) return reportError(compacted.error());
    const RigRuntime* rig = &loaded->runtime;
    std::vector<std::string> unmatched;
    auto match = matchMarkersToFeatures(*rig, *capture, args.mocap, &unmatched);
    if (!match) return reportError(match.error());
    StabilizationChoice stabilization;
    auto options = captureOptionsFrom(args.deformation, *rigFile, *capture, args.mocap, stabilization);
    if (!options) return reportError(options.error());
    if (!unmatched.empty() && !args.quiet) {
        std::string list;
        for (const auto& label : unmatched)
            if (std::find(stabilization.labels.begin(), stabilization.labels.end(), label) == stabilization.labels.end()) list += " " + quote(label);
        if (!list.empty()) reportWarning("marker(s) of " + args.mocap + " that match no rig feature and do not stabilise:" + list);
    }
    if (!stabilization.warning.empty() && !args.quiet) reportWarning(stabilization.warning + "; not stabilised");
    auto frames = captureToFeatures(*rig, *capture, *match, *options, args.mocap);
    if (!frames) return reportError(frames.error());
    if (frames->gaps.missingSamples > 0 && !args.quiet)
        reportWarning(std::to_string(frames->gaps.missingSamples) + " missing samples in gaps longer than " + std::to_string(options->maxGapFrames) +
                      " frames: those features are left out of those frames");
    // Guard rails, stated against the face's size.
    const double size = faceSize(*rig);
    const std::vector<MarkerJump> jumps = findMarkerJumps(*frames, args.maxJump * size);
    if (!jumps.empty()) {
        std::string text = std::to_string(jumps.size()) + " marker jump(s) over " + std::to_string(args.maxJump * size) + " " + rigFile->units +
                           " (--max-jump " + std::to_string(args.maxJump) + " of the face's size) between frames:";
        for (size_t j = 0; j < std::min<size_t>(jumps.size(), 10); ++j)
            text += " " + quote(rig->features[jumps[j].feature].name) + " at frame " + std::to_string(jumps[j].frame);
        if (jumps.size() > 10) text += " ...";
        if (args.strict) return reportError(makeError(ErrorCode::InvalidInput, args.mocap + ": " + text + " (--strict)"));
        if (!args.quiet) reportWarning(args.mocap + ": " + text);
    }
    const double outputHz = args.fps > 0 ? args.fps : capture->rateHz;
    const bool gltf = hasExtension(args.out, ".glb"), mdd = hasExtension(args.out, ".mdd");
    if ((gltf || mdd) && !(outputHz > 0))
        return reportError(makeError(ErrorCode::InvalidInput, args.mocap + ": a " + (gltf ? ".glb" : ".mdd") +
                                                                  " plays at the capture's rate, and the file gives none (add a time_s column or give --fps)"));
    if (args.fps > 0) *frames = resampleFeatureFrames(*frames, capture->rateHz, args.fps);

    const double alpha = args.alpha >= 0.0 ? args.alpha : rigFile->alpha.value_or(0.5);
    auto backend = makeBackend(args.backend, rig->tables);
    if (!backend) return reportError(backend.error());
    Evaluator& evaluator = *backend->evaluator;
    // Progress on a terminal only, on one line.
    Progress progress;
    if (chatty && ::isatty(STDERR_FILENO))
        progress = [](int done, int total) {
            if (done % 10 == 0 || done == total) std::fprintf(stderr, "\rframe %d / %d%s", done, total, done == total ? "\n" : "");
        };
    PlausibilityLimits limits{args.maxDisplacement * size, args.strict};
    GltfExportOptions gltfOptions = args.gltf;
    gltfOptions.rateHz = outputHz;
    gltfOptions.metresPerUnit = *metresPerUnit(rigFile->units);
    auto stats = writeAnimation(*rig, evaluator, *frames, method, alpha, args.out, progress, limits, gltfOptions);
    if (!stats) return reportError(stats.error());
    if (!stats->implausible.empty() && !args.quiet) {
        std::string text = std::to_string(stats->implausible.size()) + " implausible frame(s), a vertex displaced more than " +
                           std::to_string(limits.maxDisplacement) + " " + rigFile->units + " (--max-displacement " + std::to_string(args.maxDisplacement) +
                           " of the face's size):";
        for (size_t j = 0; j < std::min<size_t>(stats->implausible.size(), 10); ++j)
            text += " " + std::to_string(stats->implausible[j].frame);
        if (stats->implausible.size() > 10) text += " ...";
        reportWarning(text + "; check the rig's alignment and stabilisation (--strict makes this an error)");
    }
    if (args.json) {
        std::printf("{\"out\":%s,\"frames\":%d,\"vertices\":%d,\"features\":%d,\"method\":\"%s\",\"alpha\":%g,\"backend\":%s,"
                    "\"rate_hz\":%g,\"rig_load_s\":%.4f,\"prepare_ms_per_frame\":%.4f,\"evaluate_ms_per_frame\":%.4f,\"filled_samples\":%ld,"
                    "\"missing_samples\":%ld,\"stabilize_markers\":%zu,\"max_displacement\":%.6f,\"implausible_frames\":%zu,\"marker_jumps\":%zu}\n",
                    jsonString(args.out).c_str(), stats->frames, rig->mesh.vertexCount(), rig->featureCount(), methodName(method), alpha, jsonString(evaluator.description()).c_str(),
                    outputHz, loaded->loadSeconds, 1e3 * stats->prepareSeconds / std::max(1, stats->frames), 1e3 * stats->evaluateSeconds / std::max(1, stats->frames),
                    frames->gaps.filledSamples, frames->gaps.missingSamples, options->stabilizeMarkers.size(), stats->maxDisplacement,
                    stats->implausible.size(), jumps.size());
    } else if (chatty) {
        std::cout << "facedrive animate: " << stats->frames << " frames, " << rig->mesh.vertexCount() << " vertices, " << rig->featureCount()
                  << " features, method " << methodName(method) << " (alpha " << alpha << "), " << evaluator.description() << '\n'
                  << "  " << rigSourceText(*loaded) << '\n'
                  << "  per frame:  prepare " << 1e3 * stats->prepareSeconds / std::max(1, stats->frames) << " ms, evaluate "
                  << 1e3 * stats->evaluateSeconds / std::max(1, stats->frames) << " ms\n"
                  << "  capture:    " << frames->gaps.filledSamples << " samples filled in short gaps, " << frames->gaps.missingSamples
                  << " left missing\n"
                  << "  stabilised: " << stabilizationText(stabilization) << '\n'
                  << "  wrote " << args.out;
        if (hasExtension(args.out, ".pc2"))
            std::cout << " (PC2, start frame 0, sample rate 1.0, one sample per frame";
        else if (gltf)
            std::cout << " (" << gltfSummary(stats->gltf, args.gltf);
        else if (mdd)
            std::cout << " (MDD, each frame's time in seconds";
        else
            std::cout << " (OBJ frames";
        if (outputHz > 0) std::cout << "; " << outputHz << " Hz";
        std::cout << ")\n";
    }
    return 0;
}

}  // namespace

Command addAnimateCommand(CLI::App& parent) {
    auto a = std::make_shared<AnimateArgs>();
    CLI::App* app = parent.add_subcommand("animate", "Animate a rigged face from a marker capture into a PC2 or MDD point cache, a glTF file or OBJ frames");
    addRigInputOptions(app, a->rig, a->mesh);
    app->add_option("--mocap", a->mocap, "Marker capture: .c3d, .trc or .csv (<label>_X,_Y,_Z columns)")->required();
    app->add_option("--out", a->out, "OUT.pc2 or OUT.mdd (point caches), OUT.glb (glTF with morph targets), or a new folder for frame_0000.obj, ...")->required();
    app->add_option("--method", a->method, "Deformation: biharmonic (default, the best measured, beyond the paper), hybrid (the paper's PBW + RBF blend), pbw, rbf, grbf (baseline)")
        ->check(CLI::IsMember(methodNames()))->capture_default_str();
    app->add_option("--alpha", a->alpha, "Blend of hybrid: 1 = pure PBW, 0 = pure RBF (default: the rig's, else 0.5)")->check(CLI::Range(0.0, 1.0));
    addDeformationOptions(app, a->deformation);
    app->add_option("--label-map", a->labelMap, "JSON object renaming capture labels to rig feature names");
    app->add_option("--smooth", a->smooth, "Centred moving average of the markers over 2N+1 frames (0: off)")->check(CLI::NonNegativeNumber)->capture_default_str();
    app->add_option("--fps", a->fps, "Resample the output to this frame rate (default: the capture's)")->check(CLI::PositiveNumber);
    addBackendOption(app, a->backend);
    app->add_option("--max-displacement", a->maxDisplacement, "A frame is implausible when a vertex moves further than this fraction of the face's size")
        ->check(CLI::PositiveNumber)->capture_default_str();
    app->add_option("--max-jump", a->maxJump, "A marker jumps when it moves further than this fraction of the face's size between frames")
        ->check(CLI::PositiveNumber)->capture_default_str();
    app->add_flag("--strict", a->strict, "Implausible frames and marker jumps are errors: nothing is written");
    app->add_flag("--compact-tables", a->compactTables, "biharmonic: 16-bit weights and indices, half the table (64 bytes per vertex)");
    addGltfOptions(app, a->gltf);
    app->add_flag("--quiet", a->quiet, "Print nothing but errors");
    app->add_flag("--json", a->json, "Print a JSON summary instead of the report");
    return {app, [a] { return runAnimate(*a); }};
}

}  // namespace fd::cli
