// `facedrive eval`: deformation error against a dense ground-truth point cache.
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <memory>
#include <numeric>
#include <optional>

#include <facedrive/capture/capture_plan.h>
#include <facedrive/capture/mocap_reader.h>
#include <facedrive/core/quoted_text.h>
#include <facedrive/io/animation.h>
#include <facedrive/io/weight_tracks.h>
#include <facedrive/runtime/cpu_evaluator.h>
#include <facedrive/toolkit/fidelity.h>
#include <facedrive/toolkit/leave_one_out.h>
#include "commands.h"
#include "deformation_options.h"
#include "json_text.h"
#include "rig_input.h"
#include "video_input.h"

namespace fd::cli {
namespace {

struct EvalArgs {
    std::string rig, mesh, mocap, truth, truthWeights;
    std::string method = "all";
    double alpha = -1.0;
    DeformationArgs deformation;
    double movingThreshold = 0.05;
    bool leaveOneOut = false;
    bool json = false;
};

/// --leave-one-out: each method's figures for the real markers of a take, no truth.
int runLeaveOneOut(const EvalArgs& args, const MarkerSet& capture, const LoadedRig& loaded, const std::vector<DeformationMethod>& methods,
                   const CapturePlanOptions& planOptions) {
    if (!args.json) std::printf("%-16s | %-28s | worst markers (RMS, rig units)\n", "method", "left out: unexplained  mean");
    for (DeformationMethod method : methods) {
        CapturePlanOptions options = planOptions;
        options.solve.method = method;
        options.solve.alpha = args.alpha >= 0.0 ? args.alpha : loaded.file.alpha.value_or(0.5);
        auto plan = CapturePlan::create(loaded.runtime, loaded.file, std::move(options));
        if (!plan) return reportError(plan.error());
        auto f = toolkit::leaveOneOut(*plan, capture, args.mocap);
        if (!f) return reportError(f.error());
        if (args.json) {
            std::printf("{\"method\":\"%s\",\"frames\":%d,\"markers\":%zu,\"left_out_unexplained\":%.6f,\"left_out_mean_error\":%.6f,\"per_marker_rms\":{",
                        methodName(method), f->frames, f->perMarker.size(), f->unexplained, f->meanError);
            for (size_t k = 0; k < f->perMarker.size(); ++k)
                std::printf("%s%s:%.6f", k ? "," : "", jsonString(f->perMarker[k].first).c_str(), f->perMarker[k].second);
            std::printf("}}\n");
        } else {
            std::printf("%-16s | %13.4f %13.4f |", methodName(method), f->unexplained, f->meanError);
            for (size_t k = 0; k < std::min<size_t>(4, f->perMarker.size()); ++k)
                std::printf(" %s %.3f", printable(f->perMarker[k].first).c_str(), f->perMarker[k].second);
            std::printf("\n");
        }
        std::fflush(stdout);
    }
    if (!args.json)
        std::printf("(%d frames; each marker left out after the neutral frame in turn, its vertex compared with the method's when it sees the marker)\n",
                    capture.frameCount());
    return 0;
}

int runEval(const EvalArgs& args) {
    const bool video = video::isVideoCapture(args.mocap);  // lifted onto the rig once it is loaded
    Result<MarkerSet> capture = video ? MarkerSet() : readMocap(args.mocap);
    if (!capture) return reportError(capture.error());
    if (args.leaveOneOut == !args.truth.empty())
        return reportError(
            makeError(ErrorCode::InvalidInput, "eval compares with --truth (a dense point cache) or leaves markers out (--leave-one-out): one of them"));
    std::optional<WeightTrack> truthWeights;
    if (!args.truthWeights.empty()) {
        auto track = readWeightTrack(args.truthWeights);
        if (!track) return reportError(track.error());
        truthWeights = std::move(*track);
    }
    std::vector<DeformationMethod> methods;
    if (args.method == "all") {  // the blendshape methods too where the rig has a basis (below)
        for (DeformationMethod m : kAllMethods)
            if (!usesBlendshapes(m)) methods.push_back(m);
    } else {
        methods = {*parseMethod(args.method)};
    }

    auto loaded = loadRigInput(args.rig, args.mesh, args.deformation, methods);
    if (!loaded) return reportError(loaded.error());
    if (args.method == "all")
        for (DeformationMethod m : {DeformationMethod::Blendshapes, DeformationMethod::BlendshapesOnly})
            if (loaded->runtime.supports(m)) methods.push_back(m);
    CapturePlanOptions options = capturePlanOptions(args.deformation);
    if (video) {
        capture = videoMarkers(args.mocap, loaded->runtime, loaded->file, args.deformation, options, !args.json);
        if (!capture) return reportError(capture.error());
    }
    if (args.leaveOneOut) return runLeaveOneOut(args, *capture, *loaded, methods, options);
    auto truth = readPointCache(args.truth);
    if (!truth) return reportError(truth.error());
    const RigFile* rigFile = &loaded->file;
    const RigRuntime* rig = &loaded->runtime;
    if (truth->pointCount != rig->mesh.vertexCount())
        return reportError(makeError(ErrorCode::InvalidInput, args.truth + ": " + std::to_string(truth->pointCount) + " points, the rig's mesh has " +
                                                                  std::to_string(rig->mesh.vertexCount()) + " vertices"));
    if (static_cast<int>(truth->samples.size()) != capture->frameCount())
        return reportError(makeError(ErrorCode::InvalidInput, args.truth + ": " + std::to_string(truth->samples.size()) + " samples, " + args.mocap + " has " +
                                                                  std::to_string(capture->frameCount()) + " frames"));
    const double alpha = args.alpha >= 0.0 ? args.alpha : rigFile->alpha.value_or(0.5);
    options.solve.method = methods.front();
    options.solve.alpha = alpha;
    auto plan = CapturePlan::create(*rig, *rigFile, std::move(options));
    if (!plan) return reportError(plan.error());
    auto take = plan->take(*capture, args.mocap);
    if (!take) return reportError(take.error());
    const FeatureFrames* frames = &take->frames;
    std::vector<int> dominant(static_cast<size_t>(rig->mesh.vertexCount()));  // PBW's slot 0: the vertex's geodesic cell
    for (size_t v = 0; v < dominant.size(); ++v) dominant[v] = rig->tables.pbwFeature[3 * v];

    if (!args.json)
        std::printf("%-16s %5s | %-42s | %-42s | worst regions (RMS by dominant feature)\n", "method", "alpha", "all vertices: unexplained mean p95 max",
                    "moving vertices: unexplained mean p95 max");
    CpuEvaluator evaluator(rig->tables);
    for (DeformationMethod method : methods) {
        std::vector<std::vector<float>> predicted;
        // As a take of this method chooses it (the take's own method: already chosen).
        const bool takes = method == take->solve.method;
        std::optional<BlendStrengthChoice> strength = takes ? take->strength : std::nullopt;
        auto chosen = takes ? Result<FrameSolveOptions>(take->solve) : plan->solveFor(method, *frames, &strength);
        if (!chosen) return reportError(chosen.error());
        const FrameSolveOptions solve = *chosen;
        FrameSolver solver(*rig, solve);
        auto stats = evaluateAnimation(solver, evaluator, *frames, [&](const std::vector<float>& p) { predicted.push_back(p); });
        if (!stats) return reportError(stats.error());
        const toolkit::FidelityReport r = toolkit::compareWithTruth(predicted, *truth, rig->tables.restPositions, args.movingThreshold);
        std::optional<toolkit::WeightFigures> w;
        if (truthWeights && !stats->weights.empty()) {
            auto compared = toolkit::compareWeights(stats->weights, rig->blendshapes.names, *truthWeights, capture->rateHz, args.truthWeights);
            if (!compared) return reportError(compared.error());
            w = std::move(*compared);
        }
        // Mean per-vertex RMS error of each feature's cell, worst first.
        std::vector<double> cellError(static_cast<size_t>(rig->featureCount()), 0.0);
        std::vector<int> cellSize(cellError.size(), 0);
        for (size_t v = 0; v < dominant.size(); ++v) cellError[dominant[v]] += r.vertexRms[v], ++cellSize[dominant[v]];
        for (size_t i = 0; i < cellError.size(); ++i) cellError[i] /= std::max(1, cellSize[i]);
        std::vector<int> order(cellError.size());
        std::iota(order.begin(), order.end(), 0);
        std::sort(order.begin(), order.end(), [&](int a, int b) { return cellError[a] > cellError[b]; });
        // The blend weight exists only for hybrid and its two ends.
        const double shownAlpha = method == DeformationMethod::Hybrid ? alpha : method == DeformationMethod::Pbw ? 1.0 : 0.0;
        const bool blends = method == DeformationMethod::Hybrid || method == DeformationMethod::Pbw || method == DeformationMethod::Rbf;
        char alphaText[16] = "null";
        if (blends) std::snprintf(alphaText, sizeof alphaText, "%g", shownAlpha);
        if (args.json) {
            std::printf(
                "{\"method\":\"%s\",\"alpha\":%s,\"frames\":%d,\"vertices\":%d,\"moving_vertices\":%d,"
                "\"unexplained_motion\":%.6f,\"mean_error\":%.6f,\"p95_error\":%.6f,\"max_error\":%.6f,"
                "\"moving_unexplained_motion\":%.6f,\"moving_mean_error\":%.6f,\"moving_p95_error\":%.6f,\"moving_max_error\":%.6f,"
                "\"worst_region\":%s",
                methodName(method), alphaText, stats->frames, r.all.vertices, r.moving.vertices, r.all.unexplainedMotion, r.all.meanError, r.all.p95Error,
                r.all.maxError, r.moving.unexplainedMotion, r.moving.meanError, r.moving.p95Error, r.moving.maxError,
                jsonString(rig->features[order[0]].name).c_str());
            if (usesBlendshapes(method))
                std::printf(",\"blend_strength\":%g,\"blend_regularisation\":%g", solve.blendshapes.strength, strength ? strength->regularisation : 1.0);
            if (w) {
                std::printf(",\"weights_rms\":%.6f,\"weights_unexplained\":%.6f,\"weights_rms_per_shape\":{", w->rms, w->unexplained);
                for (size_t k = 0; k < w->perShape.size(); ++k)
                    std::printf("%s%s:%.6f", k ? "," : "", jsonString(w->perShape[k].first).c_str(), w->perShape[k].second);
                std::printf("}");
            }
            std::printf("}\n");
        } else {
            std::printf("%-16s %5s | %10.4f %10.4f %10.4f %9.4f | %10.4f %10.4f %10.4f %9.4f |", methodName(method), blends ? alphaText : "-",
                        r.all.unexplainedMotion, r.all.meanError, r.all.p95Error, r.all.maxError, r.moving.unexplainedMotion, r.moving.meanError,
                        r.moving.p95Error, r.moving.maxError);
            for (int k = 0; k < std::min<int>(3, static_cast<int>(order.size())); ++k)
                std::printf(" %s %.3f", printable(rig->features[order[k]].name).c_str(), cellError[order[k]]);
            std::printf("\n");
            if (w) {
                std::printf("%-16s weights (strength %g) against %s: RMS %.4f, unexplained %.4f over %d shapes; worst", "", solve.blendshapes.strength,
                            printable(args.truthWeights).c_str(), w->rms, w->unexplained, w->shapes);
                for (size_t k = 0; k < std::min<size_t>(5, w->perShape.size()); ++k)
                    std::printf(" %s %.3f", printable(w->perShape[k].first).c_str(), w->perShape[k].second);
                std::printf("\n");
            }
        }
    }
    if (!args.json)
        std::printf("(%d frames; errors in the rig's units (%s); moving = moves more than %g in some frame of the truth)\n", capture->frameCount(),
                    rigFile->units.c_str(), args.movingThreshold);
    return 0;
}

}  // namespace

Command addEvalCommand(CLI::App& parent) {
    auto a = std::make_shared<EvalArgs>();
    CLI::App* app = parent.add_subcommand("eval", "Measure each method against a dense ground-truth point cache");
    addRigInputOptions(app, a->rig, a->mesh);
    app->add_option("--mocap", a->mocap, "Feature trajectories (CSV), or a video or landmark file (facedrive track)")->required();
    app->add_option("--truth", a->truth, "True dense animation (PC2), one sample per capture frame");
    app->add_flag("--leave-one-out", a->leaveOneOut,
                  "No truth: leave each marker out after the neutral frame in turn and compare its vertex with the method's when it sees it "
                  "(real captures: give their --retarget and --stabilize as animate takes them)");
    std::vector<std::string> methods = methodNames();
    methods.emplace_back("all");
    app->add_option("--method", a->method, "hybrid, pbw, rbf, grbf, biharmonic, blendshapes, blendshapes-only (a rig with a basis) or all (those the rig has)")
        ->check(CLI::IsMember(methods))
        ->capture_default_str();
    app->add_option("--alpha", a->alpha, "Blend of hybrid (default: the rig's, else 0.5)")->check(CLI::Range(0.0, 1.0));
    app->add_option("--truth-weights", a->truthWeights,
                    "Recorded blendshape weights to compare the solved ones with: a glTF file's animation of its morph targets, or a weights CSV");
    a->deformation.retarget = "none";  // truth and capture share the target space
    addDeformationOptions(app, a->deformation);
    addVideoOptions(app, a->deformation);
    app->add_option("--moving-threshold", a->movingThreshold, "Displacement above which a vertex counts as moving")->capture_default_str();
    app->add_flag("--json", a->json, "One JSON object per method and line");
    return {app, [a] { return runEval(*a); }};
}

}  // namespace fd::cli
