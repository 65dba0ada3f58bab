// `facedrive demo`: the whole pipeline on the built-in face and performance.
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>

#include <facedrive/capture/capture_plan.h>
#include <facedrive/capture/mocap_csv.h>
#include <facedrive/core/atomic_file.h>
#include <facedrive/io/animation.h>
#include <facedrive/io/obj_sequence.h>
#include <facedrive/io/point_cache.h>
#include <facedrive/io/rig_file.h>
#include <facedrive/mesh/obj_reader.h>
#include <facedrive/precompute/rig.h>
#include <facedrive/preview/frame_previewer.h>
#include <facedrive/toolkit/demo_face.h>
#include "backend.h"
#include "commands.h"

namespace fd::cli {
namespace {

struct DemoArgs {
    std::string out = "facedrive_demo";
    std::string backend = "cpu";
    int frames = 120;
    int vertices = 0;  // 0: the 80-row face
    int previewSize = 320;
    bool quiet = false;
};

int runDemo(const DemoArgs& args) {
    namespace fs = std::filesystem;
    std::error_code ec;
    fs::create_directories(args.out, ec);
    if (ec || !fs::is_directory(args.out)) return reportError(makeError(ErrorCode::IoError, args.out + ": cannot create output directory"));
    const std::string dir = args.out + "/";

    const toolkit::DemoFace face = args.vertices > 0 ? toolkit::makeDemoFaceOfSize(args.vertices) : toolkit::makeDemoFace();
    const MarkerSet capture = toolkit::makeDemoCapture(face, args.frames);
    RigFile rigFile;
    rigFile.path = dir + "rig.json";
    rigFile.meshPath = dir + "face.obj";
    rigFile.features = face.features;
    rigFile.stabilize = face.stabilize;
    rigFile.alpha = 0.5;
    for (const auto& [path, text] : {std::pair{dir + "face.obj", formatObj(face.mesh.vertices, face.mesh.triangles)},
                                     std::pair{dir + "rig.json", formatRigFile(rigFile, "face.obj")}, std::pair{dir + "capture.csv", formatMocapCsv(capture)}})
        if (auto written = writeFileAtomically(path, text); !written) return reportError(written.error());

    auto built = Rig::build(face.mesh, face.features);
    if (!built) return reportError(built.error());
    const RigRuntime* rig = &built->runtime;
    // The default plan: spatial retargeting from the actor's neutral frame 0, stabilised on
    // the rig's list, the default method. Cleaning only reports: the performance is exact,
    // the report compares it with its truth, and squeezed into few frames (--frames) its
    // blinks take a frame or two, which cleaning rightly calls spikes.
    CapturePlanOptions options;
    options.clean.mode = CleaningMode::Report;
    auto plan = CapturePlan::create(*rig, rigFile, options);
    if (!plan) return reportError(plan.error());
    auto take = plan->take(capture, "built-in capture");
    if (!take) return reportError(take.error());
    const FeatureFrames* frames = &take->frames;

    // The performance is known in target space, so the retargeting can be checked.
    double retargetError = 0.0, motion = 0.0;
    for (int k = 0; k < args.frames; ++k) {
        const Eigen::MatrixX3d ideal = rig->featureRest + toolkit::demoFeatureMotion(face, args.frames > 1 ? k / double(args.frames - 1) : 0.0);
        retargetError = std::max(retargetError, (frames->positions[k] - ideal).rowwise().norm().maxCoeff());
        motion = std::max(motion, (ideal - rig->featureRest).rowwise().norm().maxCoeff());
    }
    auto backend = standalone::makeEvaluatorBackend(args.backend, rig->tables);
    if (!backend) return reportError(backend.error());
    Evaluator& evaluator = *backend->evaluator;
    // One evaluation feeds both outputs: the point cache and the OBJ frames.
    fs::remove_all(dir + "frames", ec);  // a previous run's
    auto cache = PointCacheWriter::open(dir + "demo.pc2", rig->mesh.vertexCount(), frames->frameCount());
    if (!cache) return reportError(cache.error());
    auto objs = ObjSequenceWriter::open(dir + "frames", rig->mesh.triangles);
    if (!objs) return reportError(objs.error());
    Result<void> written;
    // Four frames spread over the performance for the preview sheet.
    std::vector<std::pair<int, std::vector<float>>> previewFrames;
    const int last = frames->frameCount() - 1;
    int frameIndex = 0;
    FrameSolver solver = plan->solver(*take);
    auto stats = evaluateAnimation(solver, evaluator, *frames, [&](const std::vector<float>& p) {
        cache->write(p.data());
        if (written) written = objs->write(p.data(), rig->mesh.vertexCount());
        for (int q = 0; q < 4; ++q)
            if (frameIndex == last * q / 3 && (previewFrames.empty() || previewFrames.back().first != frameIndex)) previewFrames.emplace_back(frameIndex, p);
        ++frameIndex;
    });
    if (!stats) return reportError(stats.error());
    if (!written) return reportError(written.error());
    if (auto done = cache->finish(); !done) return reportError(done.error());
    if (auto done = objs->finish(); !done) return reportError(done.error());
    // The preview needs a Vulkan device (lavapipe will do); without one the demo still stands.
    std::string preview = "preview.png (frames";
    for (const auto& f : previewFrames) preview += " " + std::to_string(f.first);
    preview += ")";
    {
        std::unique_ptr<standalone::StandaloneDevice> own;
        standalone::StandaloneDevice* device = backend->device.get();
        if (!device) {
            auto created = standalone::StandaloneDevice::create();
            if (created) own = std::move(*created), device = own.get();
            else preview = "no preview.png (" + created.error().message + ")";
        }
        if (device)
            if (auto sheet = preview::writeSkinSheet(*device, *rig, previewFrames, dir + "preview.png", args.previewSize); !sheet)
                return reportError(sheet.error());
    }

    std::ostringstream report;
    const auto& t = built->timings;
    report << "facedrive demo: built-in face and performance\n"
           << "  face:        " << rig->mesh.vertexCount() << " vertices, " << rig->mesh.triangleCount() << " triangles, mouth and eye openings\n"
           << "  rig:         " << rig->featureCount() << " feature points; precompute " << t.total() << " s (geodesics " << t.geodesics << " s, PBW " << t.pbw
           << " s, RBF " << t.rbf << " s, biharmonic " << t.biharmonic << " s)\n"
           << "  capture:     " << capture.markerCount() << " markers, " << capture.frameCount() << " frames at " << capture.rateHz
           << " Hz, actor 8% larger and elsewhere in the volume, head motion up to 5 degrees\n"
           << "  cleaning:    " << take->cleaning.summary() << " (reported, not repaired)\n"
           << "  retargeting: stabilised on " << take->stabilization.markers.size() << " markers, spatial, largest feature error " << retargetError
           << " cm for motion up to " << motion << " cm\n"
           << "  deformation: " << methodName(kDefaultMethod) << ", " << evaluator.description() << ", " << 1e3 * stats->evaluateSeconds / stats->frames
           << " ms per frame; largest vertex displacement " << stats->maxDisplacement << " cm\n"
           << "  wrote:       " << dir << "demo.pc2 (PC2), frames/frame_0000.obj ..., face.obj, rig.json, capture.csv, report.txt, " << preview << "\n";
    if (auto written = writeFileAtomically(dir + "report.txt", report.str()); !written) return reportError(written.error());
    if (!args.quiet) std::cout << report.str();
    return 0;
}

}  // namespace

Command addDemoCommand(CLI::App& parent) {
    auto a = std::make_shared<DemoArgs>();
    CLI::App* app = parent.add_subcommand("demo", "Run the whole pipeline on the built-in face and performance (no input files)");
    app->add_option("--out", a->out, "Output directory")->capture_default_str();
    addBackendOption(app, a->backend);
    app->add_option("--frames", a->frames, "Frames of the built-in performance")->check(CLI::Range(1, 100000))->capture_default_str();
    app->add_option("--vertices", a->vertices, "The built-in face at about this many vertices (default: 5,379), e.g. for latency at scale")
        ->check(CLI::Range(100, 2000000));
    app->add_option("--preview-size", a->previewSize, "Pixels per frame of preview.png")->check(CLI::Range(16, 4096))->capture_default_str();
    app->add_flag("--quiet", a->quiet, "Print nothing but errors");
    return {app, [a] { return runDemo(*a); }};
}

}  // namespace fd::cli
