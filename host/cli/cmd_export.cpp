// `facedrive export`: a point cache made earlier, as a glTF file with morph targets or an MDD cache.
#include <cstdio>
#include <memory>

#include <facedrive/core/quoted_text.h>
#include <facedrive/io/animation.h>
#include <facedrive/io/gltf_export.h>
#include <facedrive/io/mdd_cache.h>
#include <facedrive/io/point_cache.h>
#include <facedrive/io/rig_loading.h>
#include <facedrive/mesh/obj_reader.h>
#include "commands.h"
#include "gltf_options.h"

namespace fd::cli {
namespace {

struct ExportArgs {
    std::string rig, anim, out;
    double rateHz = 0.0;
    GltfExportOptions gltf;  // rate and units set when run
    bool quiet = false;
};

int runExport(const ExportArgs& args) {
    const bool mdd = hasExtension(args.out, ".mdd");
    if (!hasExtension(args.out, ".glb") && !mdd)
        return reportError(makeError(ErrorCode::InvalidInput, "--out " + quote(args.out) + ": export writes glTF binary (.glb) or MDD (.mdd) files"));
    auto rig = loadRigMesh(args.rig);
    if (!rig) return reportError(rig.error());
    const RigFile* rigFile = &rig->first;
    const Mesh* mesh = &rig->second;
    auto cache = readPointCache(args.anim);
    if (!cache) return reportError(cache.error());
    if (cache->pointCount != mesh->vertexCount())
        return reportError(makeError(ErrorCode::InvalidInput, args.anim + ": " + std::to_string(cache->pointCount) + " points per frame, the rig's mesh " +
                                                                  quote(rigFile->meshPath) + " has " + std::to_string(mesh->vertexCount()) + " vertices"));
    std::string summary = "MDD, each frame's time in seconds";
    if (mdd) {
        auto writer = MddWriter::open(args.out, mesh->vertexCount(), static_cast<int>(cache->samples.size()), args.rateHz);
        if (!writer) return reportError(writer.error());
        for (const auto& sample : cache->samples) writer->write(sample.data());
        if (auto done = writer->finish(); !done) return reportError(done.error());
    } else {
        GltfExportOptions options = args.gltf;
        options.rateHz = args.rateHz;
        options.metresPerUnit = *metresPerUnit(rigFile->units);
        auto report = writeGlb(*mesh, cache->samples, options, args.out);
        if (!report) return reportError(report.error());
        summary = gltfSummary(*report, args.gltf);
    }
    if (!args.quiet)
        std::printf("facedrive export: %zu frames at %g Hz, %d vertices\n  wrote %s (%s)\n", cache->samples.size(), args.rateHz, mesh->vertexCount(),
                    printable(args.out).c_str(), summary.c_str());
    return 0;
}

}  // namespace

Command addExportCommand(CLI::App& parent) {
    auto a = std::make_shared<ExportArgs>();
    CLI::App* app = parent.add_subcommand(
        "export", "Export a point cache of a rig's mesh as glTF (.glb: morph targets and their animation, in metres) or MDD (.mdd: with the frame times)");
    app->add_option("--rig", a->rig, "Rig file (JSON) or baked rig (.fdrig) whose mesh the cache animates")->required();
    app->add_option("--anim", a->anim, "Point cache (.pc2) of that mesh")->required();
    app->add_option("--rate", a->rateHz, "Frames per second of the cache (PC2 does not carry it)")->required()->check(CLI::PositiveNumber);
    app->add_option("--out", a->out, "FACE.glb or FACE.mdd to write (atomically)")->required();
    addGltfOptions(app, a->gltf);
    app->add_flag("--quiet", a->quiet, "Print nothing but errors");
    return {app, [a] { return runExport(*a); }};
}

}  // namespace fd::cli
