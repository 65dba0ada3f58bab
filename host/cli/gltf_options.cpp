#include "gltf_options.h"

#include <cstdio>

namespace fd::cli {

void addMorphTargetOptions(CLI::App* app, MorphTargetOptions& options) {
    app->add_option("--targets", options.targets,
                    ".glb: principal components kept as morph targets (default: the fewest that leave at most 0.5% of the motion unexplained)")
        ->check(CLI::PositiveNumber);
    app->add_option("--max-targets", options.maxTargets, ".glb: at most this many components by default")->check(CLI::PositiveNumber)->capture_default_str();
}

std::string gltfSummary(const GltfExportReport& report, const MorphTargetOptions& options) {
    char text[256];
    int n = std::snprintf(text, sizeof text, "glTF, %d components as %d morph targets, %.3g%% of the motion unexplained", report.components,
                          report.morphTargets, 100.0 * report.unexplained);
    if (options.targets == 0 && report.unexplained > options.maxUnexplained)
        std::snprintf(text + n, sizeof text - n, ": the cap of --max-targets %d, short of %.3g%%", options.maxTargets, 100.0 * options.maxUnexplained);
    return text;
}

}  // namespace fd::cli
