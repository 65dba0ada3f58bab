// `facedrive transfer`: a template's blendshapes carried onto a head that has none.
#include <cstdio>
#include <memory>

#include <facedrive/core/quoted_text.h>
#include <facedrive/core/text_parse.h>
#include <facedrive/io/basis_transfer.h>
#include "commands.h"

namespace fd::cli {
namespace {

struct TransferArgs {
    TransferRequest request;
    std::string landmarks;
    bool quiet = false;
};

/// TEMPLATE_VERTEX:HEAD_VERTEX, comma-separated.
Result<std::vector<std::pair<int, int>>> parsePairs(const std::string& text) {
    std::vector<std::pair<int, int>> pairs;
    if (text.empty()) return pairs;
    for (auto field : splitFields(text, ',')) {
        const std::string_view f = trim(field);
        const size_t colon = f.find(':');
        int t = 0, h = 0;
        if (colon == std::string_view::npos || !parseInt(f.substr(0, colon), t) || !parseInt(f.substr(colon + 1), h))
            return makeError(ErrorCode::InvalidInput, "--landmarks: " + quote(f) + " is not TEMPLATE_VERTEX:HEAD_VERTEX");
        pairs.emplace_back(t, h);
    }
    return pairs;
}

int runTransfer(TransferArgs& args) {
    auto pairs = parsePairs(args.landmarks);
    if (!pairs) return reportError(pairs.error());
    args.request.landmarks = *pairs;
    auto report = transferBasis(args.request);
    if (!report) return reportError(report.error());
    if (args.quiet) return 0;
    const TransferReport& r = *report;
    std::printf("facedrive transfer: %zu shapes of %s (%d vertices) onto %s (%d vertices) in %.2f s\n", r.names.size(),
                printable(args.request.templatePath).c_str(), r.templateVertices, printable(args.request.headPath).c_str(), r.headVertices, r.seconds);
    std::printf("  placed:     %s; scale %.4g\n", r.startsTried ? ("searched (" + std::to_string(r.startsTried) + " starts)").c_str() : "from the landmarks",
                r.alignment.scale);
    std::printf("  fit:        %.0f%% of the template reaches the head, %.3f head edge lengths from it (median; 90%%: %.3f; an edge is %.4g)\n",
                100 * r.reached, r.residualEdges, r.residualP90Edges, r.headEdge);
    std::printf("  covered:    %.0f%% of the head's vertices (the shapes fade to zero beyond the template)\n", 100 * r.covered);
    std::printf("  shapes:     largest displacement on the head / on the template (head units)\n");
    for (size_t k = 0; k < r.names.size(); ++k)
        std::printf("    %-24s %.4g / %.4g\n", printable(r.names[k]).c_str(), r.headMagnitude[k], r.templateMagnitude[k]);
    std::printf("wrote %s\n", printable(args.request.outPath).c_str());
    return 0;
}

}  // namespace

Command addTransferCommand(CLI::App& parent) {
    auto a = std::make_shared<TransferArgs>();
    CLI::App* app = parent.add_subcommand("transfer", "Give a head without blendshapes a template's: fit the template to it and carry each shape across");
    app->add_option("--template", a->request.templatePath,
                    "Template face with blendshapes: a glTF file with morph targets, or a mesh with --template-blendshapes")
        ->required();
    app->add_option("--template-blendshapes", a->request.templateBasis,
                    "The template's blendshapes when its file has none: a folder of OBJ shapes or a glTF export");
    app->add_option("--mesh", a->request.headPath, "The head to give them (OBJ or glTF)")->required();
    app->add_option("--out", a->request.outPath,
                    "HEAD.glb (the head with named morph targets) or a new folder of OBJ shapes; either is a basis for rig --blendshapes")
        ->required();
    app->add_option("--landmarks", a->landmarks,
                    "Template vertices placed by hand on the head, TEMPLATE_VERTEX:HEAD_VERTEX (0-based), comma-separated, three or more (default: searched)");
    app->add_option("--reach", a->request.transfer.reach,
                    "Head triangles within this distance (head units) of the fitted template take its shapes fully, beyond twice it none (default: 2 edge "
                    "lengths of the coarser mesh)")
        ->check(CLI::PositiveNumber);
    app->add_flag("--quiet", a->quiet, "Print nothing but errors");
    return {app, [a] { return runTransfer(*a); }};
}

}  // namespace fd::cli
