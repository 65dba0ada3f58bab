// `facedrive bake`: run a rig file's precompute once and write what the per-frame path needs.
#include <chrono>
#include <cstdio>
#include <memory>

#include <facedrive/core/atomic_file.h>
#include <facedrive/core/quoted_text.h>
#include <facedrive/core/text_parse.h>
#include <facedrive/io/rig_loading.h>
#include <facedrive/runtime/baked_rig.h>
#include "commands.h"
#include "deformation_options.h"

namespace fd::cli {
namespace {

struct BakeArgs {
    std::string rig, mesh, out;
    std::string methods = "all";
    DeformationArgs deformation;
    bool quiet = false;
};

Result<std::vector<DeformationMethod>> parseMethods(const std::string& text) {
    if (text == "all") return std::vector<DeformationMethod>(std::begin(kAllMethods), std::end(kAllMethods));
    std::vector<DeformationMethod> methods;
    for (auto field : splitFields(text, ',')) {
        auto m = parseMethod(trim(field));
        if (!m)
            return makeError(ErrorCode::InvalidInput,
                             "--method: " + quote(field) + " is not a method (hybrid, pbw, rbf, grbf, biharmonic, blendshapes, blendshapes-only or all)");
        methods.push_back(*m);
    }
    return methods;
}

int runBake(const BakeArgs& args) {
    auto methods = parseMethods(args.methods);
    if (!methods) return reportError(methods.error());
    auto read = readRigOrBakedRig(args.rig);
    if (!read) return reportError(read.error());
    RigFile* file = std::get_if<RigFile>(&*read);
    if (!file) return reportError(makeError(ErrorCode::InvalidInput, args.rig + " is baked already (bake takes a rig file, JSON)"));
    if (!args.mesh.empty()) file->meshPath = args.mesh;
    for (DeformationMethod m : *methods)
        if (usesBlendshapes(m) && file->blendshapesPath.empty() && args.methods != "all")
            return reportError(makeOptionError(ErrorCode::InvalidInput, "method",
                                               args.rig + " names no blendshapes for method " + methodName(m) +
                                                   " (its rig file needs a \"blendshapes\" entry: `facedrive rig --blendshapes`)"));
    if (file->blendshapesPath.empty()) std::erase_if(*methods, [](DeformationMethod m) { return usesBlendshapes(m); });  // all: those it has
    auto rig = buildRigFromFile(*file, rigOptionsFrom(args.deformation, *methods));
    if (!rig) return reportError(rig.error());
    const std::string precompute = precomputeText(args.deformation, *methods, rig->biharmonicScreeningLength);
    const auto start = std::chrono::steady_clock::now();
    const std::string baked = formatBakedRig(*file, rig->runtime, precompute);
    if (auto written = writeFileAtomically(args.out, baked); !written) return reportError(written.error());
    const double writeSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (!args.quiet) {
        const RigTimings& t = rig->timings;
        std::printf(
            "facedrive bake: %d vertices, %d features, %d blendshapes (%s)\n  precompute: %.3f s (geodesics %.3f, PBW %.3f, RBF %.4f, biharmonic %.3f, "
            "tables %.3f, blendshapes %.3f)\n"
            "  wrote %s: %.1f MB in %.3f s\n",
            rig->runtime.mesh.vertexCount(), rig->runtime.featureCount(), rig->runtime.blendshapes.shapeCount(), precompute.c_str(), t.total(), t.geodesics,
            t.pbw, t.rbf, t.biharmonic, t.tables, t.blendshapes, printable(args.out).c_str(), baked.size() / 1e6, writeSeconds);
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
