// `facedrive animate`: drive a rigged face from a capture into a point cache (PC2, MDD), a glTF file or OBJ frames.
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <memory>

#include <facedrive/capture/capture_plan.h>
#include <facedrive/capture/marker_filters.h>
#include <facedrive/capture/mocap_reader.h>
#include <facedrive/core/quoted_text.h>
#include <facedrive/io/animation.h>
#include <facedrive/io/weight_tracks.h>
#include "backend.h"
#include "commands.h"
#include "deformation_options.h"
#include "gltf_options.h"
#include "json_text.h"
#include "rig_input.h"
#include "video_input.h"

namespace fd::cli {
namespace {

struct AnimateArgs {
    std::string rig, mesh, mocap, out, weightsOut;
    std::string method;   // empty: the rig's default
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
    bool checkOptions = false;  // parse and check the options, read nothing (facedrive batch, before its takes)
};

/// The blendshape solve's line of the report: the shapes, the prior's strength and how it was chosen.
std::string blendshapesText(const PlannedTake& take, const RigRuntime& rig) {
    if (!usesBlendshapes(take.solve.method)) return "";
    std::string text = "  shapes:     " + std::to_string(rig.blendshapes.shapeCount());
    if (take.solve.method == DeformationMethod::BlendshapesOnly) return text + ", their weights alone\n";
    char line[160];
    std::snprintf(line, sizeof line, ", strength %g, L2 %g, L1 %g", take.solve.blendshapes.strength, take.solve.blendshapes.l2, take.solve.blendshapes.l1);
    text += line;
    if (const auto& chosen = take.strength; chosen && !chosen->errors.empty()) {
        // The chosen pair's error against the defaults' (the regularisers as given, the largest strength tried).
        double error = 0;
        const BlendStrengthChoice::Candidate* defaults = nullptr;
        for (const auto& c : chosen->errors) {
            if (c.strength == chosen->strength && c.regularisation == chosen->regularisation) error = c.error;
            if (c.regularisation == 1.0) defaults = &c;  // the last at scale 1
        }
        std::snprintf(line, sizeof line,
                      " (cross-validated: markers left out of %d frames, RMS error %.4g; %.4g with the regularisers as given at strength %g)", chosen->frames,
                      error, defaults ? defaults->error : 0.0, defaults ? defaults->strength : 0.0);
        text += line;
    }
    return text + "\n";
}

int runAnimate(const AnimateArgs& args) {
    if (args.checkOptions) return 0;
    const bool chatty = !args.quiet && !args.json;
    // The inputs that are quick to read first: a bad capture fails before the precompute
    // (a video is lifted onto the rig, once it is loaded).
    const bool video = video::isVideoCapture(args.mocap);
    Result<MarkerSet> capture = video ? MarkerSet() : readMocap(args.mocap);
    if (!capture) return reportError(capture.error());
    CapturePlanOptions options = capturePlanOptions(args.deformation);
    if (!args.labelMap.empty()) {
        auto map = readLabelMap(args.labelMap);
        if (!map) return reportError(map.error());
        options.labelMap = std::move(*map);
    }
    const MethodChoice choice = methodChoice(args.method);  // CLI11 has checked the name
    auto loaded = loadRigInput(args.rig, args.mesh, args.deformation, {choice.toBuild()});
    if (!loaded) return reportError(loaded.error());
    const DeformationMethod method = choice.resolve(loaded->runtime);
    const RigFile* rigFile = &loaded->file;
    if (args.compactTables)
        if (auto compacted = compactBiharmonicTables(loaded->runtime.tables); !compacted) return reportError(compacted.error());
    const RigRuntime* rig = &loaded->runtime;
    options.smoothFrames = args.smooth;
    options.resampleHz = args.fps;
    options.maxJump = args.maxJump;
    options.maxDisplacement = args.maxDisplacement;
    options.strict = args.strict;
    options.solve.method = method;
    options.solve.alpha = args.alpha >= 0.0 ? args.alpha : rigFile->alpha.value_or(0.5);
    if (video) {
        capture = videoMarkers(args.mocap, *rig, *rigFile, args.deformation, options, chatty);
        if (!capture) return reportError(capture.error());
    }
    auto plan = CapturePlan::create(*rig, *rigFile, std::move(options));
    if (!plan) return reportError(plan.error());
    auto take = plan->take(std::move(*capture), args.mocap);
    if (!take) return reportError(take.error());
    if (!args.quiet)
        for (const CaptureNotice& notice : take->notices) reportWarning(notice.message, notice.option);
    const double outputHz = take->rateHz;
    const bool gltf = hasExtension(args.out, ".glb"), mdd = hasExtension(args.out, ".mdd");
    if ((gltf || mdd) && !(outputHz > 0))
        return reportError(makeError(ErrorCode::InvalidInput, args.mocap + ": a " + (gltf ? ".glb" : ".mdd") +
                                                                  " plays at the capture's rate, and the file gives none (add a time_s column or give --fps)"));
    const FeatureFrames* frames = &take->frames;
    const double alpha = plan->options().solve.alpha;
    auto backend = standalone::makeEvaluatorBackend(args.backend, rig->tables);
    if (!backend) return reportError(backend.error());
    Evaluator& evaluator = *backend->evaluator;
    // Progress on a terminal only, on one line.
    Progress progress;
    if (chatty && ::isatty(STDERR_FILENO))
        progress = [](int done, int total) {
            if (done % 10 == 0 || done == total) std::fprintf(stderr, "\rframe %d / %d%s", done, total, done == total ? "\n" : "");
        };
    const PlausibilityLimits& limits = take->limits;
    GltfExportOptions gltfOptions = args.gltf;
    gltfOptions.rateHz = outputHz;
    gltfOptions.metresPerUnit = *metresPerUnit(rigFile->units);
    FrameSolver solver = plan->solver(*take);
    if (!args.weightsOut.empty() && !usesBlendshapes(method))
        return reportError(
            makeOptionError(ErrorCode::InvalidInput, "method", "--weights-out writes the weights of a blendshape method (blendshapes, blendshapes-only)"));
    auto stats = writeAnimation(solver, evaluator, *frames, args.out, progress, limits, gltfOptions);
    if (!stats) return reportError(stats.error());
    if (!args.weightsOut.empty())
        if (auto written = writeWeightsCsv(args.weightsOut, rig->blendshapes.names, stats->weights, outputHz); !written) return reportError(written.error());
    if (!stats->implausible.empty() && !args.quiet) {
        std::string text = std::to_string(stats->implausible.size()) + " implausible frame(s), a vertex displaced more than " +
                           std::to_string(limits.maxDisplacement) + " " + rigFile->units + " (--max-displacement " + std::to_string(args.maxDisplacement) +
                           " of the face's size):";
        for (size_t j = 0; j < std::min<size_t>(stats->implausible.size(), 10); ++j) text += " " + std::to_string(stats->implausible[j].frame);
        if (stats->implausible.size() > 10) text += " ...";
        reportWarning(text + "; check the rig's alignment and stabilisation (--strict makes this an error)");
    }
    if (args.json) {
        std::printf(
            "{\"out\":%s,\"frames\":%d,\"vertices\":%d,\"features\":%d,\"method\":\"%s\",\"alpha\":%g,\"backend\":%s,"
            "\"rate_hz\":%g,\"rig_load_s\":%.4f,\"prepare_ms_per_frame\":%.4f,\"evaluate_ms_per_frame\":%.4f,\"filled_samples\":%ld,"
            "\"missing_samples\":%ld,\"stabilize_markers\":%zu,\"max_displacement\":%.6f,\"implausible_frames\":%zu,\"marker_jumps\":%zu,"
            "\"blendshapes\":%d,\"blend_strength\":%s,\"weights_out\":%s,%s}\n",
            jsonString(args.out).c_str(), stats->frames, rig->mesh.vertexCount(), rig->featureCount(), methodName(method), alpha,
            jsonString(evaluator.description()).c_str(), outputHz, loaded->loadSeconds, 1e3 * stats->prepareSeconds / std::max(1, stats->frames),
            1e3 * stats->evaluateSeconds / std::max(1, stats->frames), frames->gaps.filledSamples, frames->gaps.missingSamples,
            take->stabilization.markers.size(), stats->maxDisplacement, stats->implausible.size(), take->jumps.size(), rig->blendshapes.shapeCount(),
            method == DeformationMethod::Blendshapes ? std::to_string(take->solve.blendshapes.strength).c_str() : "null",
            args.weightsOut.empty() ? "null" : jsonString(args.weightsOut).c_str(), cleaningJson(take->cleaning).c_str());
    } else if (chatty) {
        std::cout << "facedrive animate: " << stats->frames << " frames, " << rig->mesh.vertexCount() << " vertices, " << rig->featureCount()
                  << " features, method " << methodName(method) << " (alpha " << alpha << "), " << evaluator.description() << '\n'
                  << "  " << rigSourceText(*loaded) << '\n'
                  << "  per frame:  prepare " << 1e3 * stats->prepareSeconds / std::max(1, stats->frames) << " ms, evaluate "
                  << 1e3 * stats->evaluateSeconds / std::max(1, stats->frames) << " ms\n"
                  << "  capture:    " << frames->gaps.filledSamples << " samples filled in short gaps, " << frames->gaps.missingSamples << " left missing\n"
                  << "  cleaning:   " << (take->cleaning.mode == CleaningMode::None ? "off" : take->cleaning.summary()) << '\n'
                  << "  stabilised: " << take->stabilization.text() << '\n'
                  << blendshapesText(*take, *rig) << "  wrote " << args.out;
        if (hasExtension(args.out, ".pc2")) std::cout << " (PC2, start frame 0, sample rate 1.0, one sample per frame";
        else if (gltf) std::cout << " (" << gltfSummary(stats->gltf, args.gltf);
        else if (mdd) std::cout << " (MDD, each frame's time in seconds";
        else std::cout << " (OBJ frames";
        if (outputHz > 0) std::cout << "; " << outputHz << " Hz";
        std::cout << ")\n";
    }
    return 0;
}

}  // namespace

Command addAnimateCommand(CLI::App& parent) {
    auto a = std::make_shared<AnimateArgs>();
    CLI::App* app =
        parent.add_subcommand("animate", "Animate a rigged face from a marker capture (or a video) into a PC2 or MDD point cache, a glTF file or OBJ frames");
    optionGroup(app, help::kInput);
    addRigInputOptions(app, a->rig, a->mesh);
    app->add_option(
           "--mocap", a->mocap,
           "Marker capture: .c3d, .trc or .csv (<label>_X,_Y,_Z columns); or a video (a file or a folder of frames) or landmark file (facedrive track)")
        ->required();
    app->add_option("--label-map", a->labelMap, "JSON object renaming capture labels to rig feature names");
    app->add_option("--smooth", a->smooth, "Centred moving average of the markers over 2N+1 frames (0: off)")
        ->check(CLI::NonNegativeNumber)
        ->capture_default_str();
    optionGroup(app, help::kMethod);
    app->add_option("--method", a->method,
                    "Deformation: biharmonic (the default without blendshapes, the best measured interpolation, beyond the paper), hybrid (the paper's "
                    "PBW + RBF blend), pbw, rbf, grbf (baseline); on a rig with blendshapes: blendshapes (the default there: the face's own expressions "
                    "solved to the markers, the rest interpolated), blendshapes-only")
        ->check(CLI::IsMember(methodNames()));
    app->add_option("--alpha", a->alpha, "Blend of hybrid: 1 = pure PBW, 0 = pure RBF (default: the rig's, else 0.5)")->check(CLI::Range(0.0, 1.0));
    app->add_flag("--compact-tables", a->compactTables, "biharmonic: 16-bit weights and indices, half the table (64 bytes per vertex)");
    addBackendOption(app, a->backend);
    addDeformationOptions(app, a->deformation);
    addVideoOptions(app, a->deformation);
    optionGroup(app, help::kChecks);
    app->add_option("--max-displacement", a->maxDisplacement, "A frame is implausible when a vertex moves further than this fraction of the face's size")
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
    app->add_option("--max-jump", a->maxJump, "A marker jumps when it moves further than this fraction of the face's size between frames")
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
    app->add_flag("--strict", a->strict, "Implausible frames and marker jumps are errors: nothing is written");
    optionGroup(app, help::kOutput);
    app->add_option("--out", a->out, "OUT.pc2 or OUT.mdd (point caches), OUT.glb (glTF with morph targets), or a new folder for frame_0000.obj, ...")
        ->required();
    app->add_option("--weights-out", a->weightsOut,
                    "A blendshape method's weights per frame as CSV: frame, time_s and a column per shape, named as the basis names them");
    app->add_option("--fps", a->fps, "Resample the output to this frame rate (default: the capture's)")->check(CLI::PositiveNumber);
    addGltfOptions(app, a->gltf);
    app->add_flag("--quiet", a->quiet, "Print nothing but errors");
    app->add_flag("--json", a->json, "Print a JSON summary instead of the report");
    app->add_flag("--check-options", a->checkOptions)->group("");  // hidden: facedrive batch checks its animate options once
    optionGroup(app, help::kOther);
    return {app, [a] { return runAnimate(*a); }};
}

}  // namespace fd::cli
