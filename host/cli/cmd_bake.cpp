// `facedrive bake`: run a rig file's precompute once and write what the per-frame path needs.
#include <cstdio>
#include <memory>

#include <facedrive/core/quoted_text.h>
#include <facedrive/io/rig_baking.h>
#include "commands.h"
#include "deformation_options.h"
#include "precompute_progress.h"

namespace fd::cli {
namespace {

struct BakeArgs {
    std::string rig, mesh, out;
    std::string methods = "all";
    DeformationArgs deformation;
    bool quiet = false;
};

int runBake(const BakeArgs& args) {
    auto report = bakeRig(args.rig, args.mesh, args.deformation.precompute, args.methods, args.out, terminalProgress());
    if (!report) return reportError(report.error());
    if (!args.quiet) {
        const RigTimings& t = report->timings;
        char copy[64] = "";  // only what ran: a head solved whole made no copy
        if (t.coarsen > 0) std::snprintf(copy, sizeof copy, "simplified copy (%d points) %.3f, ", t.solvedPoints, t.coarsen);
        std::printf(
            "facedrive bake: %d vertices, %d features, %d blendshapes (%s)\n"
            "  precompute: %.3f s (%sgeodesics %.3f, PBW %.3f, RBF %.4f, biharmonic %.3f, tables %.3f, blendshapes %.3f)\n"
            "  wrote %s: %.1f MB in %.3f s\n",
            report->vertices, report->features, report->blendshapes, report->precompute.c_str(), t.total(), copy, t.geodesics, t.pbw, t.rbf, t.biharmonic,
            t.tables, t.blendshapes, printable(args.out).c_str(), report->bytes / 1e6, report->writeSeconds);
    }
    return 0;
}

}  // namespace

Command addBakeCommand(CLI::App& parent) {
    auto a = std::make_shared<BakeArgs>();
    CLI::App* app =
        parent.add_subcommand("bake", "Run a rig's precompute once and write a baked rig (.fdrig) that every command and embedder loads in milliseconds");
    app->add_option("--rig", a->rig, "Rig file (JSON)")->required();
    app->add_option("--mesh", a->mesh, "Mesh (OBJ) instead of the one the rig file names");
    app->add_option("--out", a->out, "FACE.fdrig to write (atomically)")->required();
    app->add_option("--method", a->methods, "Methods whose tables to bake, comma-separated, or all (grbf's table is #vertices x #features floats)")
        ->capture_default_str();
    addPrecomputeOptions(app, a->deformation);
    app->add_flag("--quiet", a->quiet, "Print nothing but errors");
    return {app, [a] { return runBake(*a); }};
}

}  // namespace fd::cli
