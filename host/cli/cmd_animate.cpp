// `facedrive animate`: drive a rigged face from a capture into a point cache.
#include <iostream>
#include <memory>

#include "engine/animation.h"
#include "engine/capture_to_features.h"
#include "engine/mocap_reader.h"
#include "engine/rig_file.h"
#include "host/cli/backend.h"
#include "host/cli/commands.h"
#include "host/cli/deformation_options.h"

namespace fd::cli {
namespace {

struct AnimateArgs {
    std::string rig, mocap, out;
    std::string method = "hybrid";
    double alpha = -1.0;  // < 0: the rig file's alpha, else 0.5
    DeformationArgs deformation;
    std::string mocapUnits;
    std::string backend = "cpu";
    bool quiet = false;
};

int runAnimate(const AnimateArgs& args) {
    auto rigFile = readRigFile(args.rig);
    if (!rigFile) return reportError(rigFile.error());
    auto capture = readMocap(args.mocap);
    if (!capture) return reportError(capture.error());
    if (!args.quiet)
        for (const auto& w : capture->warnings) std::cerr << "facedrive: warning: " << args.mocap << ": " << w << '\n';

    const DeformationMethod method = *parseMethod(args.method);
    auto rig = buildRigFromFile(*rigFile, rigOptionsFrom(args.deformation, method == DeformationMethod::Grbf));
    if (!rig) return reportError(rig.error());

    std::vector<std::string> unmatched;
    auto match = matchMarkersToFeatures(*rig, *capture, args.mocap, &unmatched);
    if (!match) return reportError(match.error());
    if (!unmatched.empty() && !args.quiet) {
        std::cerr << "facedrive: warning: " << unmatched.size() << " marker(s) of " << args.mocap << " match no rig feature:";
        for (const auto& label : unmatched) std::cerr << ' ' << label;
        std::cerr << '\n';
    }
    auto options = captureOptionsFrom(args.deformation, *rig, rigFile->stabilize);
    if (!options) return reportError(options.error());
    CaptureOptions captureOptions = *options;
    // Units: --mocap-units, else what the file says (C3D POINT:UNITS, TRC header), else the rig's.
    const std::string units = !args.mocapUnits.empty() ? args.mocapUnits : !capture->units.empty() ? capture->units : rigFile->units;
    captureOptions.unitScale = *metresPerUnit(units) / *metresPerUnit(rigFile->units);
    auto frames = captureToFeatures(*rig, *capture, *match, captureOptions, args.mocap);
    if (!frames) return reportError(frames.error());
    if (frames->gaps.missingSamples > 0 && !args.quiet)
        std::cerr << "facedrive: warning: " << frames->gaps.missingSamples << " missing samples in gaps longer than " << captureOptions.maxGapFrames
                  << " frames: those features are left out of those frames\n";

    const double alpha = args.alpha >= 0.0 ? args.alpha : rigFile->alpha.value_or(0.5);
    auto backend = makeBackend(args.backend, rig->tables);
    if (!backend) return reportError(backend.error());
    Evaluator& evaluator = *backend->evaluator;
    auto stats = writePointCacheAnimation(*rig, evaluator, *frames, method, alpha, args.out);
    if (!stats) return reportError(stats.error());
    if (!args.quiet) {
        const auto& t = rig->timings;
        std::cout << "facedrive animate: " << stats->frames << " frames, " << rig->mesh.vertexCount() << " vertices, " << rig->featureCount()
                  << " features, method " << methodName(method) << " (alpha " << alpha << "), " << evaluator.description() << '\n'
                  << "  precompute: geodesics " << t.geodesics << " s, PBW " << t.pbw << " s, RBF " << t.rbf << " s\n"
                  << "  per frame:  prepare " << 1e3 * stats->prepareSeconds / stats->frames << " ms, evaluate "
                  << 1e3 * stats->evaluateSeconds / stats->frames << " ms\n"
                  << "  wrote " << args.out << " (PC2, start frame 0, sample rate 1.0";
        if (capture->rateHz > 0) std::cout << "; capture rate " << capture->rateHz << " Hz";
        std::cout << ")\n";
        std::cout << "  capture:    " << frames->gaps.filledSamples << " samples filled in short gaps, " << frames->gaps.missingSamples
                  << " left missing; stabilised on " << captureOptions.stabilizeFeatures.size() << " features\n";
    }
    return 0;
}

}  // namespace

Command addAnimateCommand(CLI::App& parent) {
    auto a = std::make_shared<AnimateArgs>();
    CLI::App* app = parent.add_subcommand("animate", "Animate a rigged face from a marker capture into a PC2 point cache");
    app->add_option("--rig", a->rig, "Rig file (JSON)")->required();
    app->add_option("--mocap", a->mocap, "Marker capture: .c3d, .trc or .csv (<label>_X,_Y,_Z columns)")->required();
    app->add_option("--out", a->out, "Output point cache (.pc2), one sample per capture frame")->required();
    app->add_option("--method", a->method, "Deformation: hybrid (PBW + RBF blend), pbw, rbf, grbf (baseline)")
        ->check(CLI::IsMember({"hybrid", "pbw", "rbf", "grbf"}))->capture_default_str();
    app->add_option("--alpha", a->alpha, "Blend of hybrid: 1 = pure PBW, 0 = pure RBF (default: the rig's, else 0.5)")->check(CLI::Range(0.0, 1.0));
    addDeformationOptions(app, a->deformation);
    app->add_option("--mocap-units", a->mocapUnits, "Units of the capture (default: the file's for C3D/TRC, else the rig's)")
        ->check(CLI::IsMember({"mm", "cm", "m"}));
    addBackendOption(app, a->backend);
    app->add_flag("--quiet", a->quiet, "Print nothing but errors");
    return {app, [a] { return runAnimate(*a); }};
}

}  // namespace fd::cli
