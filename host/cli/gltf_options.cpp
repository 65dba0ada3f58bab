#include "gltf_options.h"

#include <cstdio>

namespace fd::cli {

void addGltfOptions(CLI::App* app, GltfExportOptions& gltf) {
    MorphTargetOptions& options = gltf.morph;
    app->add_option("--targets", options.targets,
                    ".glb: principal components kept as morph targets (default: the fewest that leave at most 0.5% of the motion unexplained)")
        ->check(CLI::PositiveNumber);
    app->add_option("--max-targets", options.maxTargets, ".glb: at most this many components by default")->check(CLI::PositiveNumber)->capture_default_str();
    app->add_flag("--no-normal-targets{false}", gltf.normalTargets, ".glb: rest normals only (half the targets' size; the moving face is lit less truly)");
}

std::string gltfSummary(const GltfExportReport& report, const GltfExportOptions& gltf) {
    const MorphTargetOptions& options = gltf.morph;
    char text[512];
    int n = report.blendshapeTargets > 0
                ? std::snprintf(text, sizeof text,
                                "glTF, the face's %d own shapes and %d corrective components as %d morph targets, %.3g%% of the motion unexplained",
                                report.blendshapeTargets, report.components, report.morphTargets, 100.0 * report.unexplained)
                : std::snprintf(text, sizeof text, "glTF, %d components as %d morph targets, %.3g%% of the motion unexplained", report.components,
                                report.morphTargets, 100.0 * report.unexplained);
    if (options.targets == 0 && report.unexplained > options.maxUnexplained)
        n += std::snprintf(text + n, sizeof text - n, ": the cap of --max-targets %d, short of %.3g%%", options.maxTargets, 100.0 * options.maxUnexplained);
    if (report.normalTargets)
        std::snprintf(text + n, sizeof text - n, "; normal targets: normals within %.2g degrees at the 95th percentile (%.2g with the rest normals alone)",
                      report.normalAngleP95, report.restNormalAngleP95);
    else
        std::snprintf(text + n, sizeof text - n, "; rest normals only%s, off by %.2g degrees at the 95th percentile",
                      gltf.normalTargets ? " (normal targets would not halve that)" : "", report.restNormalAngleP95);
    return text;
}

}  // namespace fd::cli
