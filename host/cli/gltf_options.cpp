#include "gltf_options.h"

#include <cstdio>

namespace fd::cli {

void addMorphTargetOptions(CLI::App* app, MorphTargetOptions& options) {
    app->add_option("--targets", options.targets,
                    ".glb: principal components kept as morph targets (default: the fewest that leave at most 0.5% of the motion unexplained)")
        ->check(CLI::PositiveNumber);
    app->add_option("--max-targets", options.maxTargets, ".glb: at most this many components by default")->check(CLI::PositiveNumber)->capture_default_str();
}

std::string gltfSummary(const GltfExportReport& report) {
    char text[160];
    std::snprintf(text, sizeof text, "glTF, %d components as %d morph targets, %.3g%% of the motion unexplained", report.components, report.morphTargets,
                  100.0 * report.unexplained);
    return text;
}

}  // namespace fd::cli
