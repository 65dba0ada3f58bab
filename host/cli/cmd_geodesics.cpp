// `facedrive geodesics`: heat-method distances from chosen vertices, as CSV.
#include <memory>
#include <sstream>

#include <facedrive/core/atomic_file.h>
#include <facedrive/core/quoted_text.h>
#include <facedrive/core/text_parse.h>
#include <facedrive/geodesics/geodesics.h>
#include <facedrive/mesh/obj_reader.h>
#include "commands.h"

namespace fd::cli {
namespace {

struct GeodesicsArgs {
    std::string mesh;
    std::string from;
    std::string out;
    double timeFactor = 1.0;
    std::string boundary = "average";
    std::string method = "marching";
};

Result<std::vector<int>> parseSources(const std::string& list, int vertexCount) {
    std::vector<int> sources;
    for (std::string_view field : splitFields(list, ',')) {
        field = trim(field);
        int v = 0;
        if (!parseInt(field, v)) return makeError(ErrorCode::InvalidInput, "--from: " + quote(field) + " is not a vertex index");
        if (v < 0 || v >= vertexCount)
            return makeError(ErrorCode::InvalidInput,
                             "--from: vertex " + std::to_string(v) + " out of range (mesh has " + std::to_string(vertexCount) + " vertices, 0-based)");
        sources.push_back(v);
    }
    return sources;
}

int runGeodesics(const GeodesicsArgs& args) {
    auto mesh = loadMesh(args.mesh);
    if (!mesh) return reportError(mesh.error());
    auto sources = parseSources(args.from, mesh->vertexCount());
    if (!sources) return reportError(sources.error());
    GeodesicOptions options;
    options.method = args.method == "heat" ? GeodesicMethod::Heat : GeodesicMethod::Marching;
    options.heat.timeFactor = args.timeFactor;
    options.heat.boundary = args.boundary == "neumann" ? HeatBoundary::Neumann : args.boundary == "dirichlet" ? HeatBoundary::Dirichlet : HeatBoundary::Average;
    auto distances = computeGeodesics(*mesh, *sources, options);
    if (!distances) return reportError(distances.error());
    const Eigen::MatrixXd& d = *distances;

    auto writer = AtomicFileWriter::open(args.out);
    if (!writer) return reportError(writer.error());
    std::ostream& out = writer->stream();
    out.precision(9);
    for (int v = 0; v < d.rows(); ++v) {
        for (int s = 0; s < d.cols(); ++s) out << (s ? "," : "") << d(v, s);
        out << '\n';
    }
    if (auto done = writer->commit(); !done) return reportError(done.error());
    return 0;
}

}  // namespace

Command addGeodesicsCommand(CLI::App& parent) {
    auto args = std::make_shared<GeodesicsArgs>();
    CLI::App* app = parent.add_subcommand("geodesics", "Geodesic distances from vertices, one CSV column per source");
    app->add_option("--mesh", args->mesh, "Mesh file (OBJ)")->required();
    app->add_option("--from", args->from, "Source vertices, 0-based, comma-separated (e.g. 12,507)")->required();
    app->add_option("--out", args->out, "Output CSV: one row per mesh vertex in file order, one column per source")->required();
    app->add_option("--method", args->method, "marching (exact triangle unfolding, default) or heat (Crane et al. 2013)")
        ->check(CLI::IsMember({"marching", "heat"}))
        ->capture_default_str();
    app->add_option("--time-factor", args->timeFactor, "heat: time t = factor * h^2 (h: mean edge length)")->check(CLI::PositiveNumber)->capture_default_str();
    app->add_option("--boundary", args->boundary, "heat: boundary condition of the heat flow")
        ->check(CLI::IsMember({"average", "neumann", "dirichlet"}))
        ->capture_default_str();
    return {app, [args] { return runGeodesics(*args); }};
}

}  // namespace fd::cli
