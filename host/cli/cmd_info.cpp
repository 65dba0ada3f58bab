// `facedrive info`: what is in an input file.
#include <iostream>
#include <memory>

#include "engine/mesh_check.h"
#include "engine/obj_reader.h"
#include "host/cli/commands.h"

namespace fd::cli {
namespace {

int runInfo(const std::string& path) {
    auto mesh = loadMesh(path);
    if (!mesh) return reportError(mesh.error());
    std::cout << path << ": triangle mesh\n" << formatMeshReport(describeMesh(*mesh));
    return 0;
}

}  // namespace

Command addInfoCommand(CLI::App& parent) {
    auto path = std::make_shared<std::string>();
    CLI::App* app = parent.add_subcommand("info", "Describe an input file (mesh: counts, components, boundary loops)");
    app->add_option("file", *path, "Input file (OBJ)")->required();
    return {app, [path] { return runInfo(*path); }};
}

}  // namespace fd::cli
