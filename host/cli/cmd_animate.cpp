// `facedrive animate`: drive a rigged face from a capture into a point cache or OBJ frames.
#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <memory>

#include <facedrive/io/animation.h>
#include <facedrive/capture/capture_to_features.h>
#include <facedrive/capture/marker_filters.h>
#include <facedrive/capture/mocap_reader.h>
#include <facedrive/io/rig_file.h>
#include "backend.h"
#include "commands.h"
#include "deformation_options.h"
#include "json_text.h"

namespace fd::cli {
namespace {

struct AnimateArgs {
    std::string rig, mocap, out;
    std::string method = methodName(kDefaultMethod);
    double alpha = -1.0;  // < 0: the rig file's alpha, else 0.5
    DeformationArgs deformation;
    std::string labelMap;
    int smooth = 0;
    double fps = 0.0;
    std::string backend = "cpu";
    bool quiet = false;
    bool json = false;
};

int runAnimate(const AnimateArgs& args) {
    const bool chatty = !args.quiet && !args.json;
    auto rigFile = readRigFile(args.rig);
    if (!rigFile) return reportError(rigFile.error());
    auto capture = readMocap(args.mocap);
    if (!capture) return reportError(capture.error());
    if (!args.quiet)
        for (const auto& w : capture->warnings) std::cerr << "facedrive: warning: " << args.mocap << ": " << w << '\n';
    if (!args.labelMap.empty()) {
        auto map = readLabelMap(args.labelMap);
        if (!map) return reportError(map.error());
        if (auto renamed = renameMarkers(*capture, *map, args.mocap); !renamed) return reportError(renamed.error());
    }
    if (args.fps > 0 && !(capture->rateHz > 0))
        return reportError(makeError(ErrorCode::InvalidInput, args.mocap + ": --fps needs the capture's rate, and the file gives none (add a time_s column)"));
    smoothMarkers(*capture, args.smooth);

    const DeformationMethod method = *parseMethod(args.method);
    auto rig = buildRigFromFile(*rigFile, rigOptionsFrom(args.deformation, {method}));
    if (!rig) return reportError(rig.error());
    std::vector<std::string> unmatched;
    auto match = matchMarkersToFeatures(*rig, *capture, args.mocap, &unmatched);
    if (!match) return reportError(match.error());
    if (!unmatched.empty() && !args.quiet) {
        std::cerr << "facedrive: warning: " << unmatched.size() << " marker(s) of " << args.mocap << " match no rig feature:";
        for (const auto& label : unmatched) std::cerr << ' ' << label;
        std::cerr << '\n';
    }
    auto options = captureOptionsFrom(args.deformation, *rig, *rigFile, *capture);
    if (!options) return reportError(options.error());
    auto frames = captureToFeatures(*rig, *capture, *match, *options, args.mocap);
    if (!frames) return reportError(frames.error());
    if (frames->gaps.missingSamples > 0 && !args.quiet)
        std::cerr << "facedrive: warning: " << frames->gaps.missingSamples << " missing samples in gaps longer than " << options->maxGapFrames
                  << " frames: those features are left out of those frames\n";
    const double outputHz = args.fps > 0 ? args.fps : capture->rateHz;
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
    auto stats = writeAnimation(*rig, evaluator, *frames, method, alpha, args.out, progress);
    if (!stats) return reportError(stats.error());
    const auto& t = rig->timings;
    if (args.json) {
        std::printf("{\"out\":%s,\"frames\":%d,\"vertices\":%d,\"features\":%d,\"method\":\"%s\",\"alpha\":%g,\"backend\":%s,"
                    "\"rate_hz\":%g,\"precompute_s\":%.4f,\"prepare_ms_per_frame\":%.4f,\"evaluate_ms_per_frame\":%.4f,\"filled_samples\":%ld,"
                    "\"missing_samples\":%ld,\"stabilize_features\":%zu,\"max_displacement\":%.6f}\n",
                    jsonString(args.out).c_str(), stats->frames, rig->mesh.vertexCount(), rig->featureCount(), methodName(method), alpha, jsonString(evaluator.description()).c_str(),
                    outputHz, t.total(), 1e3 * stats->prepareSeconds / std::max(1, stats->frames), 1e3 * stats->evaluateSeconds / std::max(1, stats->frames),
                    frames->gaps.filledSamples, frames->gaps.missingSamples, options->stabilizeFeatures.size(), stats->maxDisplacement);
    } else if (chatty) {
        std::cout << "facedrive animate: " << stats->frames << " frames, " << rig->mesh.vertexCount() << " vertices, " << rig->featureCount()
                  << " features, method " << methodName(method) << " (alpha " << alpha << "), " << evaluator.description() << '\n'
                  << "  precompute: geodesics " << t.geodesics << " s, PBW " << t.pbw << " s, RBF " << t.rbf << " s\n"
                  << "  per frame:  prepare " << 1e3 * stats->prepareSeconds / std::max(1, stats->frames) << " ms, evaluate "
                  << 1e3 * stats->evaluateSeconds / std::max(1, stats->frames) << " ms\n"
                  << "  capture:    " << frames->gaps.filledSamples << " samples filled in short gaps, " << frames->gaps.missingSamples
                  << " left missing; stabilised on " << options->stabilizeFeatures.size() << " features\n"
                  << "  wrote " << args.out;
        if (args.out.size() >= 4 && args.out.compare(args.out.size() - 4, 4, ".pc2") == 0)
            std::cout << " (PC2, start frame 0, sample rate 1.0, one sample per frame";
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
    CLI::App* app = parent.add_subcommand("animate", "Animate a rigged face from a marker capture into a PC2 point cache or OBJ frames");
    app->add_option("--rig", a->rig, "Rig file (JSON)")->required();
    app->add_option("--mocap", a->mocap, "Marker capture: .c3d, .trc or .csv (<label>_X,_Y,_Z columns)")->required();
    app->add_option("--out", a->out, "OUT.pc2 (point cache), or a new folder for frame_0000.obj, ...")->required();
    app->add_option("--method", a->method, "Deformation: biharmonic (default, the best measured, beyond the paper), hybrid (the paper's PBW + RBF blend), pbw, rbf, grbf (baseline)")
        ->check(CLI::IsMember(methodNames()))->capture_default_str();
    app->add_option("--alpha", a->alpha, "Blend of hybrid: 1 = pure PBW, 0 = pure RBF (default: the rig's, else 0.5)")->check(CLI::Range(0.0, 1.0));
    addDeformationOptions(app, a->deformation);
    app->add_option("--label-map", a->labelMap, "JSON object renaming capture labels to rig feature names");
    app->add_option("--smooth", a->smooth, "Centred moving average of the markers over 2N+1 frames (0: off)")->check(CLI::NonNegativeNumber)->capture_default_str();
    app->add_option("--fps", a->fps, "Resample the output to this frame rate (default: the capture's)")->check(CLI::PositiveNumber);
    addBackendOption(app, a->backend);
    app->add_flag("--quiet", a->quiet, "Print nothing but errors");
    app->add_flag("--json", a->json, "Print a JSON summary instead of the report");
    return {app, [a] { return runAnimate(*a); }};
}

}  // namespace fd::cli
